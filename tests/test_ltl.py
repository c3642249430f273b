"""The formula AST renders as the method writes templates, in Unicode, Spot syntax and lifted form."""

from core.ltl import And, Atom, Implies, Next, Not, Or, Until, Var, atoms, lift, operators, spot, unicode

REACH = Atom("reach", ("first_arm", "ring"))
CLOSE = Atom("close_to", ("ring", "first_arm"))


def test_implication_renders_action_from_condition() -> None:
    f = Implies(CLOSE, REACH)
    assert unicode(f) == "reach(first_arm, ring) ← close_to(ring, first_arm)"
    assert spot(f) == '"close_to(ring,first_arm)" -> "reach(first_arm,ring)"'


def test_otherwise_negates_condition() -> None:
    f = Implies(Not(CLOSE), Atom("reach", ("second_arm", "ring")))
    assert unicode(f) == "reach(second_arm, ring) ← ¬close_to(ring, first_arm)"
    assert spot(f) == '!"close_to(ring,first_arm)" -> "reach(second_arm,ring)"'


def test_until_with_disjunction_is_parenthesised() -> None:
    cond = Or((Atom("reached", ("max_height",)), Atom("reached", ("max_force",)), Atom("visible", ("roi",))))
    f = Until(Atom("lift", (Var("Agent"), "tissue")), cond)
    assert unicode(f) == "lift(Agent, tissue) U (reached(max_height) ∨ reached(max_force) ∨ visible(roi))"
    assert spot(f) == '"lift(Agent,tissue)" U ("reached(max_height)" | "reached(max_force)" | "visible(roi)")'


def test_next_of_implication_keeps_scope() -> None:
    f = Next(Implies(Atom("on", ("ring", "peg")), Atom("extract", ("first_arm", "ring"))))
    assert unicode(f) == "○ (extract(first_arm, ring) ← on(ring, peg))"
    assert spot(f) == 'X ("on(ring,peg)" -> "extract(first_arm,ring)")'
    assert operators(f) == ["next", "implies"]


def test_lift_replaces_only_agents() -> None:
    f = Next(And((Atom("grasp", ("first_arm", "ring")), Atom("close_to", ("ring", "second_arm")))))
    lifted = lift(f, {"first_arm", "second_arm"})
    assert unicode(lifted) == "○ (grasp(Agent, ring) ∧ close_to(ring, Agent))"
    assert [a.name for a in atoms(lifted)] == ["grasp", "close_to"]
