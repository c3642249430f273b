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
defines(close_to(ring,arm)). defines(close_to(peg,arm)). defines(on(ring,peg)). defines(on(ring,board)).
defines(held(ring)). defines(held(ring,arm)). defines(reached(peg)). defines(reached(ring)).
defines(reached(home)). defines(visible(ring)). defines(visible(peg)). defines(open(gripper)).
defines_all(on(ring,peg)). defines_all(placed(ring)).

#program decide(t).
% -- what the words denote in state t
denotes(ring,R,t) :- holds(current(R),t).
denotes(peg,P,t)  :- holds(current(R),t), target(R,P).
denotes(gripper,gripper,t).
denotes(home,home,t).
held(R,t) :- holds(hold(_,R),t).
busy(A,t) :- holds(hold(A,_),t).
placed(R,t) :- holds(on(R,P),t), target(R,P), not held(R,t).
goal(t) :- placed(R,t) : ring(R).
% "a ring": the camera takes the rings still to place in the order it lists them (order/2)
waiting(R,t) :- ring(R), not placed(R,t), not holds(current(R),t).
waiting(R,t) :- holds(current(R),t), not placed(R,t), not held(R,t).
later(I+1,t) :- waiting(R,t), order(R,I).
later(I+1,t) :- later(I,t), order(_,I).
next_ring(R,t) :- waiting(R,t), order(R,I), not later(I,t).

% -- condition atoms, about the ring in hand (cond/2) or about every ring (cond_all/2, loops)
cond(close_to(ring,A),t) :- denotes(ring,R,t), rreach(R,A).
cond(close_to(peg,A),t)  :- denotes(peg,P,t), preach(P,A).
cond(on(ring,peg),t)     :- denotes(ring,R,t), holds(on(R,_),t).
cond(on(ring,board),t)   :- denotes(ring,R,t), holds(board(R),t).
cond(held(ring),t)       :- denotes(ring,R,t), held(R,t).
cond(held(ring,A),t)     :- denotes(ring,R,t), holds(hold(A,R),t).
cond(reached(peg),t)     :- denotes(peg,P,t), holds(at(_,P),t).
cond(reached(ring),t)    :- denotes(ring,R,t), holds(at(_,R),t).
cond(reached(home),t)    :- arm(A), holds(at(A,home),t).
cond(visible(ring),t)    :- denotes(ring,_,t).
cond(visible(peg),t)     :- denotes(peg,_,t).
cond(open(gripper),t)    :- arm(A), not holds(closed(A),t).
cond_all(on(ring,peg),t) :- goal(t).
cond_all(placed(ring),t) :- goal(t).

% -- what an action named in the text needs, in state t (the agent is lifted: any arm that can)
poss(identify,C,ring,t) :- camera(C), next_ring(_,t).
poss(reach,A,ring,t)    :- arm(A), denotes(ring,R,t), rreach(R,A), not busy(A,t), not held(R,t).
poss(grasp,A,ring,t)    :- arm(A), denotes(ring,R,t), holds(at(A,R),t), not holds(closed(A),t), not held(R,t).
poss(extract,A,ring,t)  :- denotes(ring,R,t), holds(hold(A,R),t), holds(on(R,_),t).
poss(transfer,A,ring,t) :- denotes(ring,R,t), holds(hold(A,R),t), not holds(on(R,_),t),
                           arm(B), B != A, not holds(closed(B),t).
poss(reach,A,peg,t)     :- denotes(peg,P,t), denotes(ring,R,t), holds(hold(A,R),t), not holds(on(R,_),t), preach(P,A).
poss(place,A,ring,t)    :- denotes(ring,R,t), holds(hold(A,R),t), holds(at(A,P),t), peg(P), not holds(on(R,_),t).
poss(open,A,gripper,t)  :- arm(A), holds(closed(A),t).
poss(release,A,ring,t)  :- denotes(ring,R,t), holds(hold(A,R),t).
poss(move,A,home,t)     :- arm(A), not busy(A,t), not holds(at(A,home),t).

#program start.
% -- actions of the text already done in a sensed state (the flow resumes after them)
achieved(grasp,ring)   :- holds(current(R),0), holds(hold(_,R),0).
achieved(extract,ring) :- holds(current(R),0), holds(hold(_,R),0), not holds(on(R,_),0).
achieved(reach,peg)    :- holds(current(R),0), target(R,P), holds(hold(A,R),0), holds(at(A,P),0).
achieved(place,ring)   :- holds(current(R),0), target(R,P), holds(hold(_,R),0), holds(on(R,P),0).

#program step(t).
% -- the concrete action of step t (entities resolved on state t-1)
occ(identify(C,R),t) :- do(identify,C,ring,t), next_ring(R,t-1).
occ(reach(A,X),t)      :- do(reach,A,O,t), denotes(O,X,t-1), O != gripper.
occ(grasp(A,R),t)      :- do(grasp,A,ring,t), denotes(ring,R,t-1).
occ(extract(A,R),t)    :- do(extract,A,ring,t), denotes(ring,R,t-1).
occ(transfer(A,R,B),t) :- do(transfer,A,ring,t), denotes(ring,R,t-1), arm(B), B != A.
occ(place(A,R,P),t)    :- do(place,A,ring,t), denotes(ring,R,t-1), holds(at(A,P),t-1), peg(P).
occ(open(A,gripper),t) :- do(open,A,gripper,t).
occ(open(A,gripper),t) :- do(release,A,ring,t).
occ(move(A,home),t)    :- do(move,A,home,t).

% -- what the action of step t ends
ab(current(Q),t)    :- occ(identify(_,R),t), holds(current(Q),t-1), Q != R.
moved(A,t) :- occ(reach(A,_),t).
moved(A,t) :- occ(move(A,_),t).
moved(B,t) :- occ(transfer(_,_,B),t).
ab(at(A,Y),t) :- moved(A,t), holds(at(A,Y),t-1).
ab(board(R),t)      :- occ(grasp(_,R),t).
ab(on(R,P),t)       :- occ(extract(_,R),t), holds(on(R,P),t-1).
ab(hold(A,R),t)     :- occ(transfer(A,R,_),t).
ab(closed(A),t)     :- occ(transfer(A,_,_),t).
ab(closed(A),t)     :- occ(open(A,_),t).
ab(hold(A,R),t)     :- occ(open(A,_),t), holds(hold(A,R),t-1).

#program state(t).
% -- effects and inertia
holds(current(R),t) :- occ(identify(_,R),t).
holds(at(A,X),t)    :- occ(reach(A,X),t).
holds(at(A,home),t) :- occ(move(A,home),t).
holds(hold(A,R),t)  :- occ(grasp(A,R),t).
holds(closed(A),t)  :- occ(grasp(A,_),t).
holds(hold(B,R),t)  :- occ(transfer(_,R,B),t).
holds(closed(B),t)  :- occ(transfer(_,_,B),t).
holds(at(B,R),t)    :- occ(transfer(_,R,B),t).
holds(on(R,P),t)    :- occ(place(_,R,P),t).
holds(board(R),t)   :- occ(open(A,_),t), holds(hold(A,R),t-1), not holds(on(R,_),t-1), not occ(place(A,R,_),t).
holds(F,t) :- holds(F,t-1), not ab(F,t).
