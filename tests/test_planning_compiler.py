"""Template compiler: a template goes in, the sorted ASP rules come out (table tests), and atoms the
domain does not define come back as problems with their sentence."""

from __future__ import annotations

import pytest

from core import ltl
from core.ltl import And, Atom, Implies, Next, Not, Or, Until, Var
from core.planning import compile_templates

A = Var("Agent")

CASES = [
    (
        "plain action",
        Atom("identify", ("third_arm", "ring")),
        ["ntpl(1).", "plain(0).", "tpl(0,4,identify,third_arm,ring)."],
    ),
    (
        "next with lifted agent",
        Next(Atom("grasp", (A, "ring"))),
        ["ntpl(1).", "plain(0).", "tpl(0,4,grasp,any,ring)."],
    ),
    (
        "if: fires when the condition holds",
        Implies(Atom("close_to", ("ring", "first_arm")), Atom("reach", ("first_arm", "ring"))),
        ["ntpl(1).", "tpl(0,4,reach,first_arm,ring).", "want(0,t) :- cond(close_to(ring,first_arm),t)."],
    ),
    (
        "otherwise: the negated condition",
        Implies(Not(Atom("close_to", ("ring", "first_arm"))), Atom("reach", ("second_arm", "ring"))),
        ["ntpl(1).", "tpl(0,4,reach,second_arm,ring).", "want(0,t) :- not cond(close_to(ring,first_arm),t)."],
    ),
    (
        "condition naming the lifted agent",
        Implies(Not(Atom("close_to", ("peg", A))), Atom("transfer", (A, "ring"))),
        [
            "agent_guard(0).",
            "ntpl(1).",
            "ok(0,A,t) :- poss(transfer,A,ring,t), agent(A), not cond(close_to(peg,A),t).",
            "tpl(0,4,transfer,any,ring).",
        ],
    ),
    (
        "until a disjunction",
        Until(
            Atom("lift", (A, "tissue")),
            Or((Atom("reached", ("max_height",)), Atom("visible", ("roi",)))),
        ),
        [
            "c_0_1(t) :- cond(reached(max_height),t).",
            "c_0_1(t) :- cond(visible(roi),t).",
            "ntpl(1).",
            "tpl(0,4,lift,any,tissue).",
            "until(0).",
            "want(0,t) :- not c_0_1(t).",
        ],
    ),
    (
        "loop with its condition, read for every object",
        Until(Atom("repeat", ("procedure",)), Atom("on", ("ring", "peg"))),
        ["loop.", "loop_cond(t) :- cond_all(on(ring,peg),t).", "ntpl(0)."],
    ),
    (
        "loop without a condition runs until the goal",
        Atom("repeat", ("procedure",)),
        ["loop.", "loop_cond(t) :- goal(t).", "ntpl(0)."],
    ),
    (
        "coordinated actions become two steps",
        And((Next(Atom("open", (A, "gripper"))), Next(Atom("move", (A, "home"))))),
        ["ntpl(2).", "plain(0).", "plain(1).", "tpl(0,4,open,any,gripper).", "tpl(1,4,move,any,home)."],
    ),
]


@pytest.mark.parametrize(("label", "template", "rules"), CASES, ids=[c[0] for c in CASES])
def test_template_compiles_to_rules(label: str, template: ltl.Formula, rules: list[str]) -> None:
    task = "tissue" if "tissue" in str(template) else "peg"
    out = compile_templates([(4, template)], task)
    if not out.flow and out.loop is not None:
        # a loop alone has no action: the compiler says so, and still writes the loop rules
        assert any("no action" in p.message for p in out.problems)
    else:
        assert out.problems == ()
    assert sorted(out.rules) == sorted(rules)


def test_conjunctive_condition_is_one_body() -> None:
    f = Implies(And((Atom("on", ("ring", "peg")), Not(Atom("held", ("ring",))))), Atom("extract", (A, "ring")))
    out = compile_templates([(2, f)], "peg")
    assert "want(0,t) :- cond(on(ring,peg),t), not cond(held(ring),t)." in out.rules


def test_unknown_condition_atom_is_reported_with_its_sentence() -> None:
    f = Implies(Atom("shiny", ("ring",)), Atom("grasp", (A, "ring")))
    out = compile_templates([(0, Atom("identify", ("third_arm", "ring"))), (3, f)], "peg")
    assert [(p.sentence, p.message) for p in out.problems] == [
        (3, "the planner does not know what `shiny(ring)` means")
    ]


def test_unknown_action_is_reported() -> None:
    out = compile_templates([(1, Atom("polish", ("first_arm", "ring")))], "peg")
    assert out.problems[0].sentence == 1
    assert "does not know how to `polish(ring)`" in out.problems[0].message


def test_every_rule_keeps_its_sentence() -> None:
    pairs = [(5, Atom("identify", ("third_arm", "ring"))), (7, Next(Atom("grasp", (A, "ring"))))]
    out = compile_templates(pairs, "peg")
    assert [ft.sentence for ft in out.flow] == [5, 7]
    assert "% s7:" in out.asp
