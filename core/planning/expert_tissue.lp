% expert_tissue.lp -- the expert baseline for tissue retraction: a hand-written action-language encoding.
%
% At every step exactly one action is chosen freely among those whose preconditions hold: the
% camera may select any untried point far enough from the attachment points (rank/2), an arm that
% reaches the selected point may go there, grasp, lift (up to maxh, until the force limit),
% move the flap toward the centre, or release it. The goal is the planner's model of ROI
% visibility (vis/3, from tissue_model.py) at the horizon. Incremental: base/step(t)/check(t).

#program base.
holds(F,0) :- init(F).

#program step(t).
grasped(t) :- holds(grasp(_,_),t).
busy(A,t) :- holds(grasp(A,_),t).
level(H,t) :- holds(height(H),t).
level(0,t) :- not holds(height(_),t).
force_reached(t) :- holds(grasp(_,P),t), level(H,t), force(P,F), H >= F.
visible(t) :- holds(grasp(_,P),t), level(H,t), vis(P,V,0), H >= V.
visible(t) :- holds(grasp(_,P),t), level(H,t), holds(moved,t), vis(P,V,1), H >= V.
visible(t) :- init_visible, t = 0.
goal(t) :- visible(t).

% -- preconditions, on state t-1
poss(select(C,P),t)       :- t > 0, camera(C), rank(P,_), not holds(tried(P),t-1), not holds(sel(P),t-1), not grasped(t-1).
poss(reach(A,P),t)        :- t > 0, holds(sel(P),t-1), preach(P,A), not busy(A,t-1), not holds(at(A,P),t-1).
poss(grasp(A,P),t)        :- t > 0, holds(at(A,P),t-1), holds(sel(P),t-1), not grasped(t-1).
poss(lift(A,tissue),t)    :- t > 0, busy(A,t-1), level(H,t-1), maxh(M), H < M, not force_reached(t-1).
poss(move(A,tissue),t)    :- t > 0, busy(A,t-1), level(H,t-1), H > 0, not holds(moved,t-1).
poss(release(A,tissue),t) :- t > 0, busy(A,t-1).

% -- one action per step
1 { occ(X,t) : poss(X,t) } 1 :- t > 0.

% -- effects
holds(sel(P),t)      :- occ(select(_,P),t).
ab(sel(Q),t)         :- occ(select(_,P),t), holds(sel(Q),t-1), Q != P.
holds(at(A,P),t)     :- occ(reach(A,P),t).
ab(at(A,Q),t)        :- occ(reach(A,P),t), holds(at(A,Q),t-1), Q != P.
holds(grasp(A,P),t)  :- occ(grasp(A,P),t).
holds(height(H+1),t) :- occ(lift(_,_),t), level(H,t-1).
ab(height(H),t)      :- occ(lift(_,_),t), holds(height(H),t-1).
holds(moved,t)       :- occ(move(_,_),t).
holds(tried(P),t)    :- occ(release(A,_),t), holds(grasp(A,P),t-1).
ab(grasp(A,P),t)     :- occ(release(A,_),t), holds(grasp(A,P),t-1).
ab(height(H),t)      :- occ(release(_,_),t), holds(height(H),t-1).
ab(moved,t)          :- occ(release(_,_),t).
holds(F,t) :- holds(F,t-1), not ab(F,t).

#program check(t).
#external query(t).
:- query(t), not goal(t).

#show occ/2.
