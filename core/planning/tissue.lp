% tissue.lp -- commonsense knowledge of tissue retraction, read by the template program.
%
% The world: gripper arms (arm/1) and a camera (camera/1); grasp points p(I,J) on the flap; who
% reaches which point (preach/2), the camera's order of choice among the points far enough
% from the APs (rank/2: nearest the ROI first); the planner's model of the flap, computed from the geometry
% in tissue_model.py: force(P,H) (the force limit is reached at lift level H when lifting at P),
% vis(P,H,M) (the ROI becomes visible at level H, M = 1 after moving toward the centre, 0 before);
% maxh/1; the initial state init/1 and init_visible when the ROI is already seen.
% Fluents: sel(P) (the point the camera selected), at(Arm,P), grasp(Arm,P), height(H), moved,
% tried(P) (a point already lifted without success).
%
% "A grasping point far from the attachment points" is the first untried point in rank order.

#program base.
holds(F,0) :- init(F).
holds(height(0),0) :- not init(height(_)).   % the flap lies flat unless the scenario says otherwise
% maxrank/1 (the last rank) comes with the scenario facts

knows(close,gripper). knows(select,point). knows(reach,point). knows(grasp,tissue). knows(grasp,point). knows(lift,tissue).
knows(move,tissue). knows(release,tissue). knows(open,gripper). knows(identify,point). knows(locate,roi). knows(wait,none).
defines(close_to(point,arm)). defines(visible(roi)). defines(reached(max_height)).
defines(reached(max_force)). defines(held(tissue)). defines(held(tissue,arm)). defines(reached(point)).
defines(open(arm)).  % "if the gripper is open": it holds nothing
defines(selected(point)). defines(identified(point)).  % "as soon as the point is selected (found)"
defines_all(visible(roi)).
% "pulls (pushes) the tissue toward the centre of the flap": pulling or pushing the held tissue is its move
means(pull,tissue,move). means(push,tissue,move).
% "moves the tissue to the centre" (the destination read as the move's object): the move toward
% the centre of the flap is the task's move of the tissue
synonym(centre,tissue). synonym(center,tissue). synonym(middle,tissue).
% "the first arm grasps the tissue at the point" in a text that never sends an arm to the point:
% the arm goes there first (the approach rules, kept only for such a text)
approaches(grasp,tissue,point). approaches(grasp,point,point). arrives(reach,point). arrives(move,point).
% "moves to the grasping point": an arm moving to the point reaches it
means(move,point,reach).
% "retracts (peels) the flap until the ROI is exposed": retracting the tissue is lifting it
means(retract,tissue,lift).
% "the camera locates (finds, identifies) the region of interest": the text's identify, the domain's locate
means(identify,roi,locate).
% "the camera identifies (finds, locates) the flap": the flap lies over the region of interest, so
% finding it is the camera's locate step (it was an action the planner did not know)
knows(identify,tissue).
% the flap is the tissue retracted: "grasps the flap at the point and lifts it"; it is a flap of
% fat ("grasps the fat at the point")
synonym(flap,tissue). synonym(fat,tissue).
% choosing a point on the flap finds the flap too: "the camera locates the flap and a point to grasp"
entails(identify,point,tissue). entails(select,point,tissue).
% the region the retraction exposes: "until the target area (site, region, structure) becomes visible",
% "until the target is exposed"
synonym(area,roi). synonym(site,roi). synonym(region,roi). synonym(structure,roi). synonym(target,roi).
% ... but the site (spot, location) an arm reaches or grasps, or the camera selects, is a grasp point:
% "The camera chooses a grasp site ... The arm closest to the site approaches it"
object_synonym(site,point). object_synonym(spot,point). object_synonym(location,point).
% what a flap of fat hides in the task is its region of interest, named by the organ: "until the
% kidney (vessel, ureter, tumour) can be seen"
synonym(kidney,roi). synonym(liver,roi). synonym(organ,roi). synonym(vessel,roi). synonym(artery,roi).
synonym(vein,roi). synonym(ureter,roi). synonym(nerve,roi). synonym(tumour,roi). synonym(tumor,roi).
synonym(lesion,roi).

#program decide(t).
% -- the camera's choice: the first untried point in rank order
lower(K+1,t) :- rank(P,K), not holds(tried(P),t).
lower(K+1,t) :- lower(K,t), maxrank(M), K < M.
best(P,t) :- rank(P,K), not holds(tried(P),t), not lower(K,t).

% -- the state in words: "the point" is the selected one, sel(P); the lift level is height(H)
grasped(t) :- holds(grasp(_,_),t).
busy(A,t) :- holds(grasp(A,_),t).
force_reached(t) :- holds(grasp(_,P),t), holds(height(H),t), force(P,F), H >= F.
% the ROI is visible (the goal): a condition atom whatever the text says
cond(visible(roi),t) :- holds(grasp(_,P),t), holds(height(H),t), vis(P,V,0), H >= V.   %always
cond(visible(roi),t) :- holds(grasp(_,P),t), holds(height(H),t), holds(moved,t), vis(P,V,1), H >= V.   %always
goal(t) :- cond(visible(roi),t).

% -- condition atoms
cond(close_to(point,A),t)  :- holds(sel(P),t), preach(P,A).
cond(reached(max_height),t) :- grasped(t), holds(height(H),t), maxh(H).
cond(reached(max_force),t) :- force_reached(t).
cond(held(tissue),t)       :- grasped(t).
cond(held(tissue,A),t)     :- busy(A,t).
cond(reached(point),t)     :- holds(sel(P),t), holds(at(_,P),t).
cond(selected(point),t)    :- holds(sel(_),t).
cond(identified(point),t)  :- holds(sel(_),t).
cond(open(A),t)            :- arm(A), not busy(A,t).
cond_all(visible(roi),t)   :- cond(visible(roi),t).

% -- what an action named in the text needs, in state t
poss(select,C,point,t)   :- camera(C), best(_,t).
poss(identify,C,point,t) :- camera(C), best(_,t).
poss(locate,C,roi,t)     :- camera(C).
poss(identify,C,tissue,t) :- camera(C).
poss(reach,A,point,t)    :- arm(A), holds(sel(P),t), preach(P,A), not busy(A,t).
poss(grasp,A,tissue,t)   :- arm(A), holds(sel(P),t), holds(at(A,P),t), not grasped(t).
poss(grasp,A,point,t)    :- arm(A), holds(sel(P),t), holds(at(A,P),t), not grasped(t).
% "goes to the point and closes its grasper": closing the gripper there grasps the tissue
poss(close,A,gripper,t)  :- arm(A), holds(sel(P),t), holds(at(A,P),t), not grasped(t).
% "the first arm grasps the tissue at the point" with no reach before it: an arm that can get to
% the selected point goes there first (the approach of step(t) below), then grasps
poss(grasp,A,tissue,t)   :- arm(A), holds(sel(P),t), preach(P,A), not busy(A,t), not grasped(t).   %only approach
poss(grasp,A,point,t)    :- arm(A), holds(sel(P),t), preach(P,A), not busy(A,t), not grasped(t).   %only approach
poss(lift,A,tissue,t)    :- busy(A,t), holds(height(H),t), maxh(M), H < M, not force_reached(t).
poss(move,A,tissue,t)    :- busy(A,t), holds(height(H),t), H > 0, not holds(moved,t).
poss(release,A,tissue,t) :- busy(A,t).
% "the gripper opens", "the arm opens its gripper": an arm that holds the flap lets go of it
poss(open,A,gripper,t)   :- busy(A,t).
% "the second arm waits": any arm, at any time; it changes nothing (a held flap stays where it is)
poss(wait,A,none,t)      :- arm(A).
poss(wait,C,none,t)      :- camera(C).

#program start.
cond(visible(roi),0) :- init_visible.   %always
% -- actions of the text already done in a sensed state (the flow resumes after them)
achieved(grasp,tissue) :- holds(grasp(_,_),0).
achieved(close,gripper) :- holds(grasp(_,_),0).
achieved(lift,tissue)  :- holds(grasp(_,_),0), holds(height(H),0), H > 0.
achieved(move,tissue)  :- holds(grasp(_,_),0), holds(moved,0).

#program step(t).
% -- the concrete action of step t (simple/4: the actions that need nothing of the state)
occ(select(C,P),t)  :- do(select,C,point,t), best(P,t-1).
occ(select(C,P),t)  :- do(identify,C,point,t), best(P,t-1).
occ(reach(A,P),t)   :- do(reach,A,point,t), holds(sel(P),t-1).
% an approach: the arm asked to grasp is not at the selected point; it reaches the point in this
% step, and the flow stays at the template (flow.lp)
approach(t)         :- do(grasp,A,_,t), holds(sel(P),t-1), not holds(at(A,P),t-1).   %only approach
occ(reach(A,P),t)   :- do(grasp,A,_,t), holds(sel(P),t-1), approach(t).   %only approach
occ(grasp(A,P),t)   :- do(grasp,A,_,t), holds(at(A,P),t-1), not approach(t).
occ(grasp(A,P),t)   :- do(close,A,gripper,t), holds(at(A,P),t-1).
occ(X,t) :- do(N,A,O,t), simple(N,A,O,X).   %always

% -- what the action of step t ends: a time-independent table (base) read by one generic rule
%    (grounding cost is per rule and step, so the table is grounded once)
ab(F,t) :- occ(X,t), wipes(X,K), kind(F,K), holds(F,t-1).

#program state(t).
% -- effects and inertia (every rule reads state t-1 positively only: see flow.lp)
holds(F,t) :- occ(X,t), adds(X,F).
holds(height(H+1),t) :- occ(lift(_,_),t), holds(height(H),t-1).
holds(tried(P),t)   :- occ(release(A,_),t), holds(grasp(A,P),t-1).
holds(F,t) :- holds(F,t-1), not ab(F,t).

#program base.
% -- the effects of each ground action: adds(X,F) makes F true; wipes(X,K) ends every fluent of
%    kind K (kind/2) that held before (the add wins when the action re-asserts it)
simple(locate,C,roi,locate(C,roi)) :- camera(C).
simple(identify,C,tissue,locate(C,roi)) :- camera(C).
simple(wait,A,none,wait(A)) :- arm(A).
simple(wait,C,none,wait(C)) :- camera(C).
simple(lift,A,tissue,lift(A,tissue)) :- arm(A).
simple(move,A,tissue,move(A,tissue)) :- arm(A).
simple(release,A,tissue,release(A,tissue)) :- arm(A).
simple(open,A,gripper,release(A,tissue)) :- arm(A).
level_value(0..H) :- maxh(H).
kind(sel(P),sel) :- point(P).
kind(at(A,P),at(A)) :- arm(A), point(P).
kind(grasp(A,P),grasp(A)) :- arm(A), point(P).
kind(height(H),height) :- level_value(H).
kind(height(H),height) :- init(height(H)).
kind(moved,moved).
adds(select(C,P),sel(P)) :- camera(C), point(P).
wipes(select(C,P),sel) :- camera(C), point(P).
adds(reach(A,P),at(A,P)) :- arm(A), point(P).
wipes(reach(A,P),at(A)) :- arm(A), point(P).
adds(grasp(A,P),grasp(A,P)) :- arm(A), point(P).
adds(move(A,tissue),moved) :- arm(A).
wipes(lift(A,tissue),height) :- arm(A).
wipes(release(A,tissue),grasp(A)) :- arm(A).
wipes(release(A,tissue),height) :- arm(A).
adds(release(A,tissue),height(0)) :- arm(A).
wipes(release(A,tissue),moved) :- arm(A).
