% peg.lp -- commonsense knowledge of peg transfer, read by the template program.
%
% The world: gripper arms (arm/1) and a camera (camera/1); rings (ring/1) with their target peg
% (target/2) in the order the camera sees them (order/2); pegs (peg/1); who reaches what (rreach/2 for rings where they lie, preach/2 for
% pegs); the initial state (init/1). Fluents: at(Arm,Place) (home, a ring, a peg), hold(Arm,Ring),
% closed(Arm) (gripper closed), on(Ring,Peg), board(Ring), current(Ring) (the ring the camera
% identified: the one the procedure is working on).
%
% This file says what each action needs and does, and what the words and condition atoms of a
% procedure mean in a state. It does not say in which order to act: that is the text's job.
% Actions of step t are decided on state t-1 (decide) and change it into state t (step: what
% the action ends, state: effects and inertia).

#program base.
holds(F,0) :- init(F).

% the words and condition atoms this domain gives a meaning to (the compiler checks templates
% against these; an atom outside them is reported with its sentence)
knows(identify,ring). knows(reach,ring). knows(reach,peg). knows(grasp,ring). knows(extract,ring).
knows(transfer,ring). knows(place,ring). knows(open,gripper). knows(move,home). knows(release,ring).
knows(wait,none). knows(close,gripper).
defines(close_to(ring,arm)). defines(close_to(peg,arm)). defines(on(ring,peg)). defines(on(ring,board)).
defines(held(ring)). defines(held(ring,arm)). defines(placed(ring)). defines(reached(peg)). defines(reached(ring)).
defines(reached(home)). defines(visible(ring)). defines(visible(peg)). defines(open(gripper)).
defines(open(arm)).  % "if the gripper is open": the condition names the gripper's arm
defines(identified(ring)). defines(identified(peg)).  % "as soon as the ring is found (identified)"
defines_all(on(ring,peg)). defines_all(placed(ring)). defines_all(transferred(ring)).
% "A1 grasps it" in a text that never sends an arm to the ring, "places it on the target peg" in
% one that never sends an arm to the peg: the arm goes there first (the approach rules, kept only
% for such a text: approaches(Action, Word, where the arm goes), and approach_ring / approach_peg)
approaches(grasp,ring,ring). approaches(place,ring,peg).
arrives(reach,ring). arrives(reach,peg). arrives(move,ring). arrives(move,peg).
% "moves to the target peg", "goes to the peg": an arm moving to a peg reaches it. A ring is read
% on the state (poss/occ of move below): "moves to the ring" reaches it, and "carries (brings,
% moves) the ring to the peg", by the arm that holds it, reaches the ring's target peg
means(move,peg,reach).
% "if the ring is on a peg, the PSM pulls it up (lifts it)": lifting a ring is lifting it off its peg
means(lift,ring,extract).
knows(move,ring).
% identifying a ring identifies its target peg, the peg of its colour (target/2): "the camera
% identifies a ring and its target peg" asks for one action
entails(identify,ring,peg).
% ... and where to grasp it: "finds a ring; computes its grasping point"
entails(identify,ring,point).
% "the camera selects a ring": choosing the ring to work on is identifying it
means(select,ring,identify).

#program decide(t).
% -- what the words denote in state t
denotes(ring,R,t) :- holds(current(R),t).
denotes(peg,P,t)  :- holds(current(R),t), target(R,P).
held(R,t) :- holds(hold(_,R),t).
busy(A,t) :- holds(hold(A,_),t).
onpeg(R,t) :- holds(on(R,_),t).
at_peg(A,t) :- holds(at(A,P),t), peg(P).
placed(R,t) :- holds(on(R,P),t), target(R,P), not held(R,t).
unplaced(t) :- ring(R), not placed(R,t).
goal(t) :- not unplaced(t).
% "a ring": the camera takes the rings still to place in the order it lists them (order/2)
inhand(R,t) :- holds(current(R),t), held(R,t).
waiting(R,t) :- ring(R), not placed(R,t), not inhand(R,t).
later(I+1,t) :- waiting(R,t), order(R,I).
later(I+1,t) :- later(I,t), order(_,I).
next_ring(R,t) :- waiting(R,t), order(R,I), not later(I,t).

% -- condition atoms, about the ring in hand (cond/2) or about every ring (cond_all/2, loops).
%    Once the ring in hand is on its target peg and let go, "the ring" of a condition is the ring
%    to work on next: "When a ring is not on its target peg, the camera identifies it" asks it of
%    that ring (of the ring just placed, it had stopped the flow after the first ring)
cdenotes(ring,R,t) :- denotes(ring,R,t), not placed(R,t).
cdenotes(ring,R,t) :- holds(current(C),t), placed(C,t), next_ring(R,t).
cdenotes(peg,P,t)  :- cdenotes(ring,R,t), target(R,P).
cond(close_to(ring,A),t) :- cdenotes(ring,R,t), rreach(R,A).
cond(close_to(peg,A),t)  :- cdenotes(peg,P,t), preach(P,A).
cond(on(ring,peg),t)     :- cdenotes(ring,R,t), onpeg(R,t).
cond(on(ring,board),t)   :- cdenotes(ring,R,t), holds(board(R),t).
cond(placed(ring),t)     :- cdenotes(ring,R,t), target(R,P), holds(on(R,P),t).  % on its target peg, held or not
cond(held(ring),t)       :- cdenotes(ring,R,t), held(R,t).
cond(held(ring,A),t)     :- cdenotes(ring,R,t), holds(hold(A,R),t).
cond(reached(peg),t)     :- cdenotes(peg,P,t), holds(at(_,P),t).
cond(reached(ring),t)    :- cdenotes(ring,R,t), holds(at(_,R),t).
cond(reached(home),t)    :- arm(A), holds(at(A,home),t).
cond(visible(ring),t)    :- denotes(ring,_,t).
cond(visible(peg),t)     :- denotes(peg,_,t).
cond(identified(ring),t) :- denotes(ring,_,t).  % the ring the camera has identified is the current one
cond(identified(peg),t)  :- denotes(peg,_,t).
cond(open(gripper),t)    :- arm(A), not holds(closed(A),t).
cond(open(A),t)          :- arm(A), not holds(closed(A),t).
cond_all(on(ring,peg),t) :- goal(t).
cond_all(placed(ring),t) :- goal(t).
cond_all(transferred(ring),t) :- goal(t).  % "until all rings have been transferred"

% -- what an action named in the text needs, in state t (the agent is lifted: any arm that can)
poss(identify,C,ring,t) :- camera(C), next_ring(_,t).
% an arm can get to the ring in focus (free, and the ring within its reach), or, holding it, to
% its target peg: reach's and move's (poss rules are kept only for the text's own actions, so the
% two share these rather than one another's)
to_ring(A,t) :- arm(A), denotes(ring,R,t), rreach(R,A), not busy(A,t), not held(R,t).
to_peg(A,t)  :- denotes(peg,P,t), denotes(ring,R,t), holds(hold(A,R),t), not onpeg(R,t), preach(P,A).
poss(reach,A,ring,t)    :- to_ring(A,t).
poss(grasp,A,ring,t)    :- arm(A), denotes(ring,R,t), holds(at(A,R),t), not holds(closed(A),t), not held(R,t).
% "A1 grasps it" with no reach before it: an arm that can get to the ring goes there first (the
% approach of step(t) below), then grasps; so does "places it on the target peg" for the arm that
% holds the ring and can get to its target peg
poss(grasp,A,ring,t)    :- to_ring(A,t), not holds(closed(A),t).   %only approach_ring
% "reaches the ring and closes its gripper": closing the gripper at the ring grasps it
poss(close,A,gripper,t) :- arm(A), denotes(ring,R,t), holds(at(A,R),t), not holds(closed(A),t), not held(R,t).
poss(extract,A,ring,t)  :- denotes(ring,R,t), holds(hold(A,R),t), onpeg(R,t).
poss(transfer,A,ring,t) :- denotes(ring,R,t), holds(hold(A,R),t), not onpeg(R,t),
                           arm(B), B != A, not holds(closed(B),t).
poss(reach,A,peg,t)     :- to_peg(A,t).
poss(place,A,ring,t)    :- denotes(ring,R,t), holds(hold(A,R),t), holds(at(A,P),t), peg(P), not onpeg(R,t).
poss(place,A,ring,t)    :- to_peg(A,t).   %only approach_peg
% placing a ring where it already is changes nothing, as in the validator and the simulator: "places
% the ring on the peg, then releases the ring onto the peg" (the release is read as place + let go)
poss(place,A,ring,t)    :- denotes(ring,R,t), holds(hold(A,R),t), holds(at(A,P),t), holds(on(R,P),t).
poss(open,A,gripper,t)  :- arm(A), holds(closed(A),t).
% opening again when every gripper is open changes nothing, as in the validator and the simulator:
% "drops the ring onto the peg. Then, the arm opens the gripper" (the drop already let go)
poss(open,A,gripper,t)  :- arm(A), not closed_any(t).
closed_any(t) :- holds(closed(_),t).
% ... and the flow passes over it (flow.lp, skip/2): no step in the plan
noop(open,gripper,t) :- not closed_any(t).
% identifying the ring that is in focus already (the ring to work on next) changes nothing: "The
% camera keeps track of the rings. It identifies a ring ..." had identified each ring twice
noop(identify,ring,t) :- holds(current(R),t), next_ring(R,t).
% ... and so does identifying it while an arm holds it: "The first arm grasps the ring. The camera
% then identifies the ring." (it had turned the focus to the next ring, and no plan was found)
noop(identify,ring,t) :- holds(current(R),t), inhand(R,t).
poss(release,A,ring,t)  :- denotes(ring,R,t), holds(hold(A,R),t).
poss(move,A,ring,t)     :- to_ring(A,t).
poss(move,A,ring,t)     :- to_peg(A,t).
% an arm already at home may be sent home, as the validator and the simulator allow: "both arms go
% back to their home positions" when one never left it (it blocked the whole flow)
poss(move,A,home,t)     :- arm(A), not busy(A,t).
% "the third arm waits", "the first arm stays at the home position": any arm, at any time; it changes nothing
poss(wait,A,none,t)     :- arm(A).
poss(wait,C,none,t)     :- camera(C).

#program start.
% -- actions of the text already done in a sensed state (the flow resumes after them)
achieved(grasp,ring)   :- holds(current(R),0), holds(hold(_,R),0).
achieved(close,gripper) :- holds(current(R),0), holds(hold(_,R),0).
achieved(extract,ring) :- holds(current(R),0), holds(hold(_,R),0), not holds(on(R,_),0).
achieved(reach,peg)    :- holds(current(R),0), target(R,P), holds(hold(A,R),0), holds(at(A,P),0).
achieved(place,ring)   :- holds(current(R),0), target(R,P), holds(hold(_,R),0), holds(on(R,P),0).

#program step(t).
% -- the concrete action of step t (entities resolved on state t-1)
occ(identify(C,R),t) :- do(identify,C,ring,t), next_ring(R,t-1).
occ(reach(A,X),t)      :- do(reach,A,O,t), denotes(O,X,t-1).
% an approach: the arm asked to grasp the ring (to place it) is not at it (at a peg) yet; it
% reaches the ring (the ring's target peg) in this step, and the flow stays at the template
approach(t)            :- do(grasp,A,ring,t), denotes(ring,R,t-1), not holds(at(A,R),t-1).   %only approach_ring
approach(t)            :- do(place,A,ring,t), not over_peg(A,t).   %only approach_peg
over_peg(A,t)          :- do(place,A,ring,t), holds(at(A,P),t-1), peg(P).   %only approach_peg
occ(reach(A,R),t)      :- do(grasp,A,ring,t), denotes(ring,R,t-1), approach(t).   %only approach_ring
occ(reach(A,P),t)      :- do(place,A,ring,t), denotes(peg,P,t-1), approach(t).   %only approach_peg
occ(grasp(A,R),t)      :- do(grasp,A,ring,t), denotes(ring,R,t-1), not approach(t).
occ(grasp(A,R),t)      :- do(close,A,gripper,t), denotes(ring,R,t-1).
occ(extract(A,R),t)    :- do(extract,A,ring,t), denotes(ring,R,t-1).
occ(transfer(A,R,B),t) :- do(transfer,A,ring,t), denotes(ring,R,t-1), arm(B), B != A.
occ(place(A,R,P),t)    :- do(place,A,ring,t), denotes(ring,R,t-1), holds(at(A,P),t-1), peg(P), not approach(t).
occ(open(A,gripper),t) :- do(open,A,gripper,t).
occ(open(A,gripper),t) :- do(release,A,ring,t).
occ(move(A,home),t)    :- do(move,A,home,t).
occ(reach(A,R),t)      :- do(move,A,ring,t), denotes(ring,R,t-1), not holds(hold(A,R),t-1).
occ(reach(A,P),t)      :- do(move,A,ring,t), denotes(ring,R,t-1), holds(hold(A,R),t-1), denotes(peg,P,t-1).
occ(wait(A),t)         :- do(wait,A,none,t).

% -- what the action of step t ends and makes true: time-independent tables of the ground
%    actions (base), read by two generic rules (one rule per step instead of one per effect:
%    grounding cost is per rule and step, so the tables are grounded once)
ab(F,t) :- occ(X,t), wipes(X,K), kind(F,K), holds(F,t-1).
% opening the gripper drops a ring that is not on a peg onto the board (read on state t-1 here,
% so that state(t) never reads state t-1 negatively and grounds in one call with decide(t)), or,
% held above a peg, down that peg: "moves it over the target peg and releases it"
lands(R,t) :- occ(open(A,gripper),t), holds(hold(A,R),t-1), not onpeg(R,t-1), not at_peg(A,t-1).
drops_on(R,P,t) :- occ(open(A,gripper),t), holds(hold(A,R),t-1), not onpeg(R,t-1), holds(at(A,P),t-1), peg(P).
% a ring grasped on the board is still on it until its arm carries it away (or hands it over):
% "The ring is then lifted from its peg, unless it lies on the board" reads on(ring, board) after
% the grasp
carried(R,t) :- occ(reach(A,_),t), holds(hold(A,R),t-1).
carried(R,t) :- occ(move(A,home),t), holds(hold(A,R),t-1).
carried(R,t) :- occ(transfer(_,R,_),t).
ab(board(R),t) :- carried(R,t), holds(board(R),t-1).

#program state(t).
% -- effects and inertia
holds(F,t) :- occ(X,t), adds(X,F).
holds(board(R),t) :- lands(R,t).
holds(on(R,P),t) :- drops_on(R,P,t).
holds(F,t) :- holds(F,t-1), not ab(F,t).

#program base.
% -- the effects of each ground action: adds(X,F) makes F true; wipes(X,K) ends every fluent of
%    kind K (kind/2) that held before (the add wins when the action re-asserts it)
place(X) :- ring(X). place(X) :- peg(X). place(home).
kind(at(A,X),at(A)) :- arm(A), place(X).
kind(at(A,X),at(A)) :- init(at(A,X)).
kind(current(R),current) :- ring(R).
kind(on(R,P),on(R)) :- ring(R), peg(P).
kind(hold(A,R),hold(A)) :- arm(A), ring(R).
kind(closed(A),closed(A)) :- arm(A).
kind(board(R),board(R)) :- ring(R).
adds(identify(C,R),current(R)) :- camera(C), ring(R).
wipes(identify(C,R),current) :- camera(C), ring(R).
adds(reach(A,X),at(A,X)) :- arm(A), place(X).
wipes(reach(A,X),at(A)) :- arm(A), place(X).
adds(move(A,home),at(A,home)) :- arm(A).
wipes(move(A,home),at(A)) :- arm(A).
adds(grasp(A,R),hold(A,R)) :- arm(A), ring(R).
adds(grasp(A,R),closed(A)) :- arm(A), ring(R).
wipes(extract(A,R),on(R)) :- arm(A), ring(R).
adds(transfer(A,R,B),hold(B,R)) :- arm(A), arm(B), A != B, ring(R).
adds(transfer(A,R,B),closed(B)) :- arm(A), arm(B), A != B, ring(R).
adds(transfer(A,R,B),at(B,R)) :- arm(A), arm(B), A != B, ring(R).
wipes(transfer(A,R,B),hold(A)) :- arm(A), arm(B), A != B, ring(R).
wipes(transfer(A,R,B),closed(A)) :- arm(A), arm(B), A != B, ring(R).
wipes(transfer(A,R,B),at(B)) :- arm(A), arm(B), A != B, ring(R).
adds(place(A,R,P),on(R,P)) :- arm(A), ring(R), peg(P).
wipes(open(A,gripper),closed(A)) :- arm(A).
wipes(open(A,gripper),hold(A)) :- arm(A).
