"""Template compiler: a template goes in, the sorted ASP rules come out (table tests), and atoms the
domain does not define come back as problems with their sentence."""

from __future__ import annotations

import re

import pytest

from core import ltl
from core.ltl import And, Atom, Implies, Next, Not, Or, Until, Var
from core.planning import compile_templates
from core.planning.compiler import CompiledProgram, focused_program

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
        ["gpos(0,close_to(ring,first_arm)).", "ntpl(1).", "tpl(0,4,reach,first_arm,ring)."],
    ),
    (
        "otherwise: the negated condition",
        Implies(Not(Atom("close_to", ("ring", "first_arm"))), Atom("reach", ("second_arm", "ring"))),
        ["gneg(0,close_to(ring,first_arm)).", "ntpl(1).", "tpl(0,4,reach,second_arm,ring)."],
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
            "ntpl(1).",
            "tpl(0,4,lift,any,tissue).",
            "until(0).",
            "ustop(0,reached(max_height)).",
            "ustop(0,visible(roi)).",
        ],
    ),
    (
        "a condition with an until: rules of its own",
        Implies(
            Atom("held", ("tissue",)),
            Until(Atom("lift", (A, "tissue")), Atom("reached", ("max_height",))),
        ),
        [
            "ntpl(1).",
            "tpl(0,4,lift,any,tissue).",
            "until(0).",
            "want(0,t) :- cond(held(tissue),t), not cond(reached(max_height),t).",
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
    (
        "identifying a ring identifies its target peg: one step",
        And((Atom("identify", ("third_arm", "ring")), Atom("identify", ("third_arm", "peg")))),
        ["ntpl(1).", "plain(0).", "tpl(0,4,identify,third_arm,ring)."],
    ),
    (
        # "if the ring is on a peg, the PSM pulls it up": the peg planner knew no lift(ring)
        "lifting a ring on a peg is its extraction",
        Implies(Atom("on", ("ring", "peg")), Atom("lift", (A, "ring"))),
        ["gpos(0,on(ring,peg)).", "ntpl(1).", "tpl(0,4,extract,any,ring)."],
    ),
    (
        # "locates the flap and a point to grasp": the planner knew no identify(tissue)
        "choosing a point on the tissue finds the tissue: one step",
        And((Atom("identify", ("third_arm", "tissue")), Atom("identify", ("third_arm", "point")))),
        ["ntpl(1).", "plain(0).", "tpl(0,4,identify,third_arm,point)."],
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


def test_flow_tables_are_facts_from_the_compiler() -> None:
    pairs = [
        (2, Atom("select", ("third_arm", "point"))),
        (3, Until(Atom("lift", (A, "tissue")), Atom("reached", ("max_height",)))),
    ]
    out = compile_templates(pairs, "tissue")
    assert sorted(out.tables) == sorted(
        [
            "cand(0,select,third_arm,point).",
            "tact(0,select,point).",
            "tk(0).",
            "tsent(0,2).",
            "after(0,1).",
            # a lifted agent: any of the robot's arms; an until template stays where it is
            "cand(1,lift,first_arm,tissue).",
            "cand(1,lift,second_arm,tissue).",
            "cand(1,lift,third_arm,tissue).",
            "tact(1,lift,tissue).",
            "tk(1).",
            "tsent(1,3).",
            "after(1,1).",
        ]
    )
    assert out.features == {"plain", "ustop", "noloop", "noapproach"}


def test_focused_program_keeps_only_the_flow_rules_the_text_uses() -> None:
    def code(c: CompiledProgram) -> str:
        return "\n".join(line.split("%", 1)[0] for line in focused_program("peg", c).splitlines())

    plain = compile_templates([(0, Atom("identify", ("third_arm", "ring")))], "peg")
    text = code(plain)
    assert "loop_cond" not in text and "gneg" not in text and "ok(K" not in text
    assert "ended(t)   :- pos(M,t), ntpl(M), not loop." in text
    looped = compile_templates(
        [
            (0, Implies(Not(Atom("held", ("ring",))), Atom("identify", ("third_arm", "ring")))),
            (1, Atom("repeat", ("procedure",))),
        ],
        "peg",
    )
    text = code(looped)
    assert "not loop_cond(t)" in text and "not cond(C,t)" in text and "plain(K)" not in text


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


def test_a_joined_object_the_domain_does_not_know_is_reported() -> None:
    # "the first arm grasps the ring and the needle": the needle is not dropped without a word
    f = And((Atom("grasp", ("first_arm", "ring")), Atom("grasp", ("first_arm", "needle"))))
    out = compile_templates([(2, f)], "peg")
    assert [(p.sentence, p.message) for p in out.problems] == [
        (2, "the planner does not know how to `grasp(needle)` in the peg task")
    ]
    # a peg is implied only by the identified ring, not by any action on it
    f = And((Atom("reach", ("first_arm", "ring")), Atom("reach", ("first_arm", "peg"))))
    assert len(compile_templates([(2, f)], "peg").flow) == 2


def test_every_rule_keeps_its_sentence() -> None:
    pairs = [(5, Atom("identify", ("third_arm", "ring"))), (7, Next(Atom("grasp", (A, "ring"))))]
    out = compile_templates(pairs, "peg")
    assert [ft.sentence for ft in out.flow] == [5, 7]
    assert "% s7:" in out.asp


def test_the_approach_rules_are_kept_only_for_a_text_that_sends_no_arm() -> None:
    # "A1 grasps it" with no reach anywhere in the text: the arm goes to the ring first; a text that
    # reaches the ring itself keeps the program it had (the approach rules cost grounding time)
    A = Var("Agent")
    grasp_only = compile_templates([(2, Atom("grasp", (A, "ring"))), (3, Atom("place", (A, "ring")))], "peg")
    reached = compile_templates([(2, Atom("reach", (A, "ring"))), (3, Atom("grasp", (A, "ring")))], "peg")
    rule = re.compile(r"^approach\(t\)\s*:-", re.MULTILINE)
    assert "approach" in grasp_only.features and rule.search(focused_program("peg", grasp_only))
    assert {"approach_ring", "approach_peg"} <= grasp_only.features
    assert "noapproach" in reached.features and not rule.search(focused_program("peg", reached))
    # per place an arm goes to: a text that reaches the target peg but never the ring approaches
    # only the ring (all approaches had been off)
    peg_only = compile_templates(
        [(2, Atom("grasp", (A, "ring"))), (3, Atom("reach", (A, "peg"))), (4, Atom("place", (A, "ring")))], "peg"
    )
    assert "approach_ring" in peg_only.features and "approach_peg" not in peg_only.features
    program = focused_program("peg", peg_only)
    assert "do(grasp,A,ring,t), denotes(ring,R,t-1), not holds(at(A,R),t-1)" in program
    assert "do(place,A,ring,t), not over_peg(A,t)" not in program
