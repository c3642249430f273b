% flow.lp -- how a compiled procedure runs: the interpreter of the template rules.
%
% The compiler (compiler.py) turns each template K of the text into facts
%   tpl(K, Sentence, Action, Agent, Word)   Agent is an arm, or `any` when the text leaves it open
%   until(K)                                "... until C": the action repeats while C does not hold
%   agent_guard(K)                          the condition names the (lifted) agent
%   plain(K)                                no condition: the template always asks for its action
%   ntpl(M)   loop                          M templates; `loop` when the text repeats the procedure
%   gpos(K,C) / gneg(K,C)                   the condition is the single atom C / its negation
%   ustop(K,C)                              C is one of the atoms that end "... until C1 or C2"
% and, for any other condition, into rules for want(K,t) (the text asks for template K's action
% in state t: its condition holds), ok(K,A,t) for conditions that name the agent, and loop_cond(t).
%
% A flow position pos(K,t) walks through the templates in text order. After the action of step t
% it moves to the next template (a next, ○) or stays (until, U). A template whose condition
% does not hold is passed over at once (→ / ← with ¬ from otherwise). At the end of the text the
% loop restarts the flow unless its condition holds. A lifted agent is an arm that can do the
% action (poss/4 from the domain): the arm that acted last if it can, else the first in arm order.
% A wanted action that no agent can do blocks the flow: the plan then fails, and the explanation
% names the sentence. Time: state t is after step t; the action of step t is decided on state t-1.
%
% Each time step is grounded in two ground calls: step(t) (the action of step t and what it
% undoes), then state(t) and decide(t) together (effects and inertia, then what the text asks for
% next); start (where the flow begins) goes with the call of decide(0). Within a call, no atom
% depends negatively on an atom of its own recursive component (state(t) reads state t-1 only
% positively; whatever needs state t-1 negatively is in step(t)), and want/ok depend on the
% state, never on the flow position, so each call is stratified: the grounder computes the plan
% as facts and the solver only confirms it (solver.solve_flow). Grounding costs about 25 us per
% non-ground rule and call (a fact costs ~1 us), so what does not change with time is written
% as facts by the compiler, and a statement marked `%only F` is kept only when the compiled text
% uses feature F (compiler.focused_program): a text without a loop never grounds the loop rules.

#program base.
#defined approach/1.
#defined noop/3.
agent(A) :- arm(A).      %only agent_guard
agent(A) :- camera(A).   %only agent_guard
% who wins a tie between arms that can both do a lifted action (the lower rank)
outranks(first_arm,second_arm). outranks(first_arm,third_arm). outranks(second_arm,third_arm).
% The time-independent tables of the flow come from the compiler as facts (compiler.py, tables):
%   cand(K,N,A,O)  agent A may do template K's action N on O (every agent when the text leaves
%                  it open); after(K,J) where the flow goes once K acted (K+1, or K for until);
%   tact(K,N,O), tk(K), tsent(K,S). Facts cost far less to ground than rules deriving them.

#program start.
% -- where the flow starts (grounded once, before decide(0)): at the first template, or, in a
%    sensed state where some actions of the text are already done (achieved/3 from the domain:
%    the flap is held, the ring is grasped), right after the last of them in text order
started(K) :- achieved(N,O), tpl(K,_,N,_,O).
passed(K) :- started(K), started(K2), K2 > K.
resume(K) :- started(K), not passed(K).
resumed :- resume(_).
pos(0,0)   :- not resumed.
pos(K+1,0) :- resume(K), not until(K).
pos(K,0)   :- resume(K), until(K).
done(0) :- goal(0).   % nothing to do when the goal already holds (start is grounded with decide(0))

#program step(t).
% -- the action of step t: the one the flow stopped at in state t-1, by the picked agent
fire(K,A,t) :- pick(K,A,t-1).
acted(t) :- fire(_,_,t).
do(N,A,O,t) :- fire(K,A,t), tact(K,N,O).
sent(t,S) :- fire(K,_,t), tsent(K,S).

#program state(t).
lastag(A,t) :- fire(_,A,t).
lastag(A,t) :- lastag(A,t-1), not acted(t).

#program decide(t).
% -- where the flow is after step t
% an approach (approach/1, from the domain): the arm first went to what the action needs, and the
% action itself is still to come, so the flow stays where it is
pos(J,t)   :- fire(K,_,t), after(K,J).                    %only noapproach
pos(J,t)   :- fire(K,_,t), after(K,J), not approach(t).    %only approach
pos(K,t)   :- fire(K,_,t), approach(t).                    %only approach
pos(K+1,t) :- pos(K,t), tk(K), not want(K,t).
pos(0,t)   :- pos(M,t), ntpl(M), loop, not loop_cond(t).   %only loop
% a wanted action that would change nothing (noop/3 from the domain: opening when every gripper
% is open) is passed over as if done: "drops the ring onto the peg. Then, the arm opens the
% gripper" (the drop let go already) had planned a second open
skip(K,t)  :- pos(K,t), want(K,t), tact(K,N,O), noop(N,O,t).
pos(J,t)   :- skip(K,t), after(K,J), J != K.
pos(K+1,t) :- skip(K,t), after(K,K).
at(K,t)    :- pos(K,t), want(K,t), not skip(K,t).
ended(t)   :- pos(M,t), ntpl(M), loop_cond(t).             %only loop
ended(t)   :- pos(M,t), ntpl(M), not loop.                 %only noloop

% -- when the text asks for template K's action: always (plain), when a single condition atom
%    holds (gpos) or does not (gneg), while none of its until atoms holds (ustop), or by the
%    compiler's own rules for other conditions (want/2, ok/3)
want(K,t) :- plain(K).                                     %only plain
want(K,t) :- gpos(K,C), cond(C,t).                         %only gpos
want(K,t) :- gneg(K,C), not cond(C,t).                     %only gneg
stop(K,t) :- ustop(K,C), cond(C,t).                        %only ustop
want(K,t) :- ustop(K,_), not stop(K,t).                    %only ustop
want(K,t) :- ok(K,_,t), agent_guard(K).                    %only agent_guard

% -- who can do a template's action in state t (ok/3 for conditions that name the agent comes
%    from the compiler and never depends on the flow position)
can(K,A,t) :- at(K,t), ok(K,A,t).                          %only agent_guard
can(K,A,t) :- at(K,t), cand(K,N,A,O), poss(N,A,O,t).
% (a template at which the flow stands with no agent that can act, at(K,t) without can(K,_,t),
%  blocks the flow: planner.explain reads that from the atoms)
pref(K,t) :- can(K,A,t), lastag(A,t).
earlier(K,A,t) :- can(K,A,t), can(K,B,t), outranks(B,A).
pick(K,A,t) :- can(K,A,t), lastag(A,t).
pick(K,A,t) :- can(K,A,t), not pref(K,t), not earlier(K,A,t).
done(t) :- ended(t), goal(t).

#program check(t).
#external query(t).
:- query(t), not done(t).

#show occ/2.
#show sent/2.
