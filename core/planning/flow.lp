% flow.lp -- how a compiled procedure runs: the interpreter of the template rules.
%
% The compiler (compiler.py) turns each template K of the text into facts
%   tpl(K, Sentence, Action, Agent, Word)   Agent is an arm, or `any` when the text leaves it open
%   until(K)                                "... until C": the action repeats while C does not hold
%   ntpl(M)   loop                          M templates; `loop` when the text repeats the procedure
% and into rules for want(K,t) (the text asks for template K's action in state t), want_a(K,A,t)
% when the condition names the agent, and loop_cond(t).
%
% A flow position pos(K,t) walks through the templates in text order. After the action of step t
% it moves to the next template (a next, ○) or stays (until, U). A template whose condition
% does not hold is passed over at once (→ / ← with ¬ from otherwise). At the end of the text the
% loop restarts the flow unless its condition holds. A lifted agent is any arm that can do the
% action (poss/4 from the domain), preferring the arm that acted last. A wanted action that no
% agent can do blocks the flow: the plan then fails, and the explanation names the sentence.
% Time: state t is after step t; the action of step t is decided on state t-1.

#program base.
pos(0,0).

#program step(t).
% -- the action of step t: the one the flow wanted in state t-1, by one able agent
1 { fire(K,A,t) : ok2(K,A,t-1) } 1 :- want(K,t-1), able(K,t-1).
fired(K,t) :- fire(K,_,t).
acted(t) :- fired(_,t).
do(N,A,O,t) :- fire(K,A,t), tpl(K,_,N,_,O).
sent(t,S) :- fire(K,_,t), tpl(K,S,_,_,_).
lastag(A,t) :- fire(_,A,t).
lastag(A,t) :- lastag(A,t-1), not acted(t).

% -- where the flow is after step t
pos(K+1,t) :- fired(K,t), not until(K).
pos(K,t)   :- fired(K,t), until(K).
pos(K+1,t) :- pos(K,t), tpl(K,_,_,_,_), not want(K,t).
pos(0,t)   :- pos(M,t), ntpl(M), loop, not loop_cond(t).
ended(t)   :- pos(M,t), ntpl(M), loop_cond(t).
ended(t)   :- pos(M,t), ntpl(M), not loop.

% -- who can do the wanted action
cand(K,A,t) :- pos(K,t), tpl(K,_,N,any,O), poss(N,A,O,t).
cand(K,A,t) :- pos(K,t), tpl(K,_,_,A,_), A != any.
ok(K,A,t) :- want(K,t), cand(K,A,t), tpl(K,_,N,_,O), poss(N,A,O,t), not agent_guard(K).
ok(K,A,t) :- want_a(K,A,t), tpl(K,_,N,_,O), poss(N,A,O,t).
want(K,t) :- want_a(K,_,t).
able(K,t) :- ok(K,_,t).
blocked(K,t) :- want(K,t), not able(K,t).
pref(K,t) :- ok(K,A,t), lastag(A,t).
ok2(K,A,t) :- ok(K,A,t), lastag(A,t).
ok2(K,A,t) :- ok(K,A,t), not pref(K,t).

live(t) :- able(_,t).
done(t) :- ended(t), goal(t).

#program check(t).
#external query(t).
:- query(t), not done(t).

#show occ/2.
#show sent/2.
