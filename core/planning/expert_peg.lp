% expert_peg.lp -- the expert baseline for peg transfer: a hand-written action-language encoding.
%
% Classic planning as answer set search: at every step exactly one action is chosen freely among
% those whose preconditions hold; effects and inertia give the next state; the goal (every ring on
% the peg of its colour, released) is required at the horizon. Incremental: base holds the initial
% state, step(t) the choice and the effects of step t, check(t) the goal under query(t).
% Same world facts as the template program (facts.py): arm/1, camera/1, ring/1, peg/1, target/2,
% rreach/2, preach/2, init/1. Actions are useless-move free (no reaching where the arm already is,
% no identifying the ring already in focus) and a held ring is only brought to its own peg.

#program base.
holds(F,0) :- init(F).

#program step(t).
held(R,t) :- holds(hold(_,R),t).
busy(A,t) :- holds(hold(A,_),t).
on_peg(R,t) :- holds(on(R,_),t).
placed(R,t) :- holds(on(R,P),t), target(R,P), not held(R,t).
goal(t) :- placed(R,t) : ring(R).

% -- preconditions, on state t-1
poss(identify(C,R),t)   :- t > 0, camera(C), ring(R), not placed(R,t-1), not holds(current(R),t-1).
poss(reach(A,R),t)      :- t > 0, arm(A), holds(current(R),t-1), rreach(R,A), not busy(A,t-1),
                           not held(R,t-1), not holds(at(A,R),t-1).
poss(grasp(A,R),t)      :- t > 0, holds(at(A,R),t-1), ring(R), not holds(closed(A),t-1), not held(R,t-1).
poss(extract(A,R),t)    :- t > 0, holds(hold(A,R),t-1), on_peg(R,t-1).
poss(transfer(A,R,B),t) :- t > 0, holds(hold(A,R),t-1), not on_peg(R,t-1), arm(B), B != A, not holds(closed(B),t-1).
poss(reach(A,P),t)      :- t > 0, holds(hold(A,R),t-1), not on_peg(R,t-1), target(R,P), preach(P,A),
                           not holds(at(A,P),t-1).
poss(place(A,R,P),t)    :- t > 0, holds(hold(A,R),t-1), holds(at(A,P),t-1), peg(P), not on_peg(R,t-1).
poss(open(A,gripper),t) :- t > 0, holds(closed(A),t-1).
poss(move(A,home),t)    :- t > 0, arm(A), not busy(A,t-1), not holds(at(A,home),t-1).

% -- one action per step
1 { occ(X,t) : poss(X,t) } 1 :- t > 0.

% -- control knowledge: finish the ring in focus before identifying another (sound: the rings'
%    sub-plans are independent, so every plan can be reordered into one that does this). Without
%    it, proving that no shorter plan exists takes minutes for four rings.
:- occ(identify(_,_),t), holds(current(Q),t-1), not placed(Q,t-1).

% -- effects
holds(current(R),t) :- occ(identify(_,R),t).
ab(current(Q),t)    :- occ(identify(_,R),t), holds(current(Q),t-1), Q != R.
holds(at(A,X),t)    :- occ(reach(A,X),t).
holds(at(A,home),t) :- occ(move(A,home),t).
moved(A,t) :- occ(reach(A,_),t).
moved(A,t) :- occ(move(A,_),t).
moved(B,t) :- occ(transfer(_,_,B),t).
ab(at(A,Y),t) :- moved(A,t), holds(at(A,Y),t-1).
holds(hold(A,R),t)  :- occ(grasp(A,R),t).
holds(closed(A),t)  :- occ(grasp(A,_),t).
ab(board(R),t)      :- occ(grasp(_,R),t).
ab(on(R,P),t)       :- occ(extract(_,R),t), holds(on(R,P),t-1).
holds(hold(B,R),t)  :- occ(transfer(_,R,B),t).
holds(closed(B),t)  :- occ(transfer(_,_,B),t).
holds(at(B,R),t)    :- occ(transfer(_,R,B),t).
ab(hold(A,R),t)     :- occ(transfer(A,R,_),t).
ab(closed(A),t)     :- occ(transfer(A,_,_),t).
holds(on(R,P),t)    :- occ(place(_,R,P),t).
ab(closed(A),t)     :- occ(open(A,_),t).
ab(hold(A,R),t)     :- occ(open(A,_),t), holds(hold(A,R),t-1).
holds(board(R),t)   :- occ(open(A,_),t), holds(hold(A,R),t-1), not on_peg(R,t-1).
holds(F,t) :- holds(F,t-1), not ab(F,t).

#program check(t).
#external query(t).
:- query(t), not goal(t).

#show occ/2.
