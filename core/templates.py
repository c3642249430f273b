"""The LTL template of an action, from its connectors (``core.ltl`` AST).

*if / in case* → ``condition → action`` (rendered ``action ← condition``); *otherwise* →
``¬condition → action`` with the condition of the if in the same or the previous sentence;
*then / once* → ``○ action``; *until* → ``action U condition``; a repeat of the procedure without
an until → ``repeat(procedure) U goal``. Nesting, outermost first: ○, →, U.
"""

from __future__ import annotations

from core import ltl

GOAL = ltl.Atom("goal")


def action_atom(action: str, agent: str | None, obj: str | None, with_agent: bool = True) -> ltl.Atom:
    args: list[ltl.Term] = []
    if with_agent:
        args.append(agent if agent is not None else ltl.Var("Agent"))
    if obj is not None:
        args.append(obj)
    return ltl.Atom(action, tuple(args))


def build_template(
    atom: ltl.Formula,
    condition: ltl.Formula | None = None,
    next_: bool = False,
    until: ltl.Formula | None = None,
    loop: bool = False,
) -> ltl.Formula:
    f: ltl.Formula = atom
    if until is not None:
        f = ltl.Until(f, simplify(until))
    elif loop:
        f = ltl.Until(f, GOAL)
    if condition is not None:
        f = ltl.Implies(simplify(condition), f)
    if next_:
        f = ltl.Next(f)
    return f


def simplify(f: ltl.Formula) -> ltl.Formula:
    """Remove double negations ("otherwise" of "if ... not ..."), also through a conjunction or
    disjunction of negations: "as long as the ROI is hidden and the force is not reached", until
    ¬(¬visible(roi) ∧ ¬reached(max_force)), reads visible(roi) ∨ reached(max_force)."""
    if isinstance(f, ltl.Not) and isinstance(f.operand, ltl.Not):
        return simplify(f.operand.operand)
    if (
        isinstance(f, ltl.Not)
        and isinstance(f.operand, (ltl.And, ltl.Or))
        and all(isinstance(o, ltl.Not) for o in f.operand.operands)
    ):
        flipped = tuple(simplify(o.operand) for o in f.operand.operands if isinstance(o, ltl.Not))
        return ltl.Or(flipped) if isinstance(f.operand, ltl.And) else ltl.And(flipped)
    if isinstance(f, ltl.And):
        return ltl.And(tuple(simplify(o) for o in f.operands))
    if isinstance(f, ltl.Or):
        return ltl.Or(tuple(simplify(o) for o in f.operands))
    return f
