"""The checker on whole documents with the real pipeline: shipped texts, round trips, context rules."""

from __future__ import annotations

from pathlib import Path

import pytest

from core import ltl
from core.check import CATALOGUE, check
from core.types import Diagnostic, DocumentResult

pytestmark = pytest.mark.model

TEXTS = sorted((Path(__file__).parent.parent / "texts").glob("*.txt"))
SETUP = (
    "The robot has three arms. The first arm and the second arm are equipped with grippers, "
    "and a camera is mounted on the third arm.\n\n"
)
LEAD = "The camera identifies a ring. "


@pytest.fixture(scope="module")
def analyzer():  # type: ignore[no-untyped-def]
    from core.pipeline import Analyzer

    return Analyzer()


def run(analyzer, text: str) -> DocumentResult:  # type: ignore[no-untyped-def]
    return check(analyzer.analyze(text), analyzer)


def flagged(doc: DocumentResult, rule: str) -> list[str]:
    """The text each ``rule`` diagnostic of ``doc`` points at, in order."""
    return [doc.text[d.start : d.end] for d in doc.all_diagnostics if d.rule == rule]


def in_last_sentence(doc: DocumentResult) -> list[Diagnostic]:
    last = doc.sentences[-1]
    return [d for d in doc.all_diagnostics if last.start <= d.start <= last.end]


@pytest.mark.parametrize("path", TEXTS, ids=[p.name for p in TEXTS])
def test_shipped_texts_have_no_error(analyzer, path: Path) -> None:  # type: ignore[no-untyped-def]
    doc = run(analyzer, path.read_text(encoding="utf-8"))
    errors = [(d.rule, d.line, d.column, d.message) for d in doc.all_diagnostics if d.severity == "error"]
    assert errors == []
    assert doc.sentences and all(d.rule in CATALOGUE for d in doc.all_diagnostics)


ROUND_TRIPS = [
    # a stop of an -ing form, in the method's words (it had gone unflagged after "when", and the
    # rewrite had been "lifts" with "once" kept: a lift after the state)
    ("The first arm lifts the flap. It stops lifting when the ROI is visible.", "loop-connector", None),
    (
        "The first arm lifts the flap and stops lifting once the ROI is visible.",
        "loop-connector",
        "The first arm lifts the flap until the ROI is visible.",
    ),
    (
        "The first arm lifts the flap, stopping raising when the ROI is visible.",
        "loop-connector",
        "The first arm lifts the flap until the ROI is visible.",
    ),
    # a state that picks the things of a step is its condition (it had gone unflagged, and the step
    # was done whatever the state)
    (
        "A ring sitting on a peg is extracted by the first arm.",
        "condition-connector",
        "If the ring is on a peg, it is extracted by the first arm.",
    ),
    (
        "The first arm extracts any ring that is on a peg.",
        "condition-connector",
        "The first arm extracts the ring if it is on a peg.",
    ),
    # the negation of "some ring is not" is "every ring is" (it had been "until some ring is on ...")
    (
        "The procedure is repeated while some ring is not on its target peg.",
        "loop-connector",
        "The procedure is repeated until every ring is on its target peg.",
    ),
    # the state of a thing's part picks the things of a step (it had been a scene: no step)
    (
        "A ring whose target peg is out of reach is handed to the other arm.",
        "condition-connector",
        "If the target peg of the ring is out of reach, the ring is handed to the other arm.",
    ),
    # a step given as what the cycle starts with (the step had been lost, and nothing was flagged)
    (
        "Each cycle starts with the camera identifying a ring and its target peg.",
        "verb-form",
        "The camera identifies a ring and its target peg.",
    ),
    # after a condition, the step a relative orders stays in its branch (", and then")
    (
        "If the target peg is far from the gripper, the gripper hands the ring over, after which the other arm"
        " reaches the target peg.",
        "sequence-connector",
        "If the target peg is far from the gripper, the gripper hands the ring over, and then the other arm"
        " reaches the target peg.",
    ),
    # a relative that orders the steps; the parse reads it so (it had lost the steps after it)
    (
        "The camera identifies a ring, after which the first arm reaches it.",
        "sequence-connector",
        "The camera identifies a ring; then the first arm reaches it.",
    ),
    # "while ... and neither A nor B has been reached": the negation of "neither" is "or" (the
    # rewrite had been "neither ... has not been reached")
    (
        "The first arm lifts the tissue while the region of interest is hidden and neither the maximum height nor"
        " the maximum force has been reached.",
        "loop-connector",
        "The first arm lifts the tissue until the region of interest is visible or the maximum height or the maximum"
        " force has been reached.",
    ),
    # a checklist's question, read as the condition of its line's step
    ("Ring on a peg? Extract it.", "condition-connector", "If ring on a peg, extract it."),
    # "in that case" after "unless" is the exception: the fix of the "unless" takes it in
    (
        "Unless the ring is closer to the second arm, the first arm reaches it; in that case the second arm reaches it.",
        "condition-connector",
        "If the ring is not closer to the second arm, the first arm reaches it; otherwise, the second arm reaches it.",
    ),
    # "in which case" after "if" is the same case (its rewrite had been "; otherwise,", the opposite)
    (
        "The first arm reaches the ring if it is close to the first arm, in which case the second arm waits.",
        "condition-connector",
        "The first arm reaches the ring if it is close to the first arm; if it is close to the first arm, the second"
        " arm waits.",
    ),
    # a connector that the parse as written reads as a verb ("the ring provided"): no finding
    (
        "Provided the ring sits on a peg, the first arm extracts it.",
        "condition-connector",
        "If the ring sits on a peg, the first arm extracts it.",
    ),
    # a limit not to pass, in the method's words (the extract reads it so; it had lost the limit)
    (
        "The first arm lifts the flap until the ROI is visible, but never past the height limit.",
        "loop-connector",
        "The first arm lifts the flap until the ROI is visible, or until the height limit is reached.",
    ),
    (
        "The first arm lifts the flap without exceeding the force limit.",
        "loop-connector",
        "The first arm lifts the flap until the force limit is reached.",
    ),
    # a state with no verb had been read as a thing ("until roi"), and no rule named it
    (
        "The first arm lifts the tissue until the ROI visible.",
        "missing-verb",
        "The first arm lifts the tissue until the ROI is visible.",
    ),
    (
        "If the ring on a peg, the first arm extracts it.",
        "missing-verb",
        "If the ring is on a peg, the first arm extracts it.",
    ),
    # in the writer's words: the rewrite had read "the first arm" for "arm 1"
    (
        "If the ring close to arm 1, arm 1 reaches it.",
        "missing-verb",
        "If the ring is close to arm 1, arm 1 reaches it.",
    ),
    ("The first arm grasped the ring.", "tense", "The first arm grasps the ring."),
    ("The first arm had reached the ring.", "tense", "The first arm reaches the ring."),
    ("The grippers will open.", "tense", "The grippers open."),
    ("Then, the ring will be placed on the peg by the gripper.", "tense", None),
    ("The gripper should grasp the ring.", "modal", "The gripper grasps the ring."),
    ("The first arm can reach it.", "modal", "The first arm reaches it."),
    ("The gripper must not release the ring.", "modal", "The gripper does not release the ring."),
    ("The gripper is grasping the ring.", "verb-form", "The gripper grasps the ring."),
    ("The surgeon keeps pulling the ring until it is on the peg.", "verb-form", None),
    ("When the ring is close to the first arm, the first arm reaches it.", "condition-connector", None),
    ("Whenever the ring is on a peg, the gripper extracts it.", "condition-connector", None),
    ("Unless the ring is close to the first arm, the second arm reaches it.", "condition-connector", None),
    (
        "If the ring is close to the first arm, the first arm reaches it; else, the second arm reaches it.",
        "condition-connector",
        "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it.",
    ),
    ("After the ring is grasped, the gripper lifts it.", "sequence-connector", None),
    ("Afterwards, the arm moves to the home position.", "sequence-connector", None),
    ("Next, the gripper grasps the ring.", "sequence-connector", "Then, the gripper grasps the ring."),
    ("As soon as the peg is reached, the gripper places the ring.", "sequence-connector", None),
    ("The gripper lifts the ring while the peg is not visible.", "loop-connector", None),
    # a quantified subject is negated as a whole: it had been "if all rings are not on their pegs",
    # which says that no ring is
    (
        "The first arm grasps the ring unless all rings are on their pegs.",
        "condition-connector",
        "The first arm grasps the ring if not all rings are on their pegs.",
    ),
    ("The gripper keeps lifting the ring.", "loop-connector", None),
    ("Then, teh gripper grasps the ring.", "spelling", "Then, the gripper grasps the ring."),
    # "in that case" after a state that may hold: the whole condition is rewritten (it had not been
    # flagged, and the step under it had been done always)
    (
        "The target peg may be out of this gripper's reach; in that case the ring is handed to the other gripper.",
        "condition-connector",
        "If the target peg is out of this gripper's reach, the ring is handed to the other gripper.",
    ),
    # connectors the parse reads as "if" and "otherwise" are still flagged where they are written
    (
        "Provided that the ring is on a peg, the first arm extracts it.",
        "condition-connector",
        "If the ring is on a peg, the first arm extracts it.",
    ),
    (
        "The first arm extracts the ring on condition that it is on a peg.",
        "condition-connector",
        "The first arm extracts the ring if it is on a peg.",
    ),
    (
        "If the ring is close to the first arm, the first arm reaches it; in any other case, the second arm does.",
        "condition-connector",
        "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm does.",
    ),
    ("Whilst the ROI is hidden, the gripper lifts the tissue.", "loop-connector", None),
    (
        "In the case where the ring is on a peg, the first arm extracts it.",
        "condition-connector",
        "If the ring is on a peg, the first arm extracts it.",
    ),
    # the rewrite of an inverted condition had been "the arm 's reach" and "the ring not is reachable"
    (
        "Should the target peg be out of the arm's reach, the ring is handed over to the other arm.",
        "condition-connector",
        "If the target peg is out of the arm's reach, the ring is handed over to the other arm.",
    ),
    (
        "Should the ring not be reachable, the second arm reaches it.",
        "condition-connector",
        "If the ring is not reachable, the second arm reaches it.",
    ),
    # a negated verb other than "be": it had been "If the ring still not moves"
    (
        "Should the ring still not move, the first arm extracts it.",
        "condition-connector",
        "If the ring still does not move, the first arm extracts it.",
    ),
    # "become" tagged as a participle after the modal: it had gone unflagged
    (
        "Should the ROI not become visible, the gripper pulls the tissue toward the centre.",
        "condition-connector",
        "If the ROI does not become visible, the gripper pulls the tissue toward the centre.",
    ),
    # ordinals past "third" had gone unflagged ("Second," and "Third," were)
    ("Fourth, the gripper lifts the ring.", "sequence-connector", "Then, the gripper lifts the ring."),
    ("Fifth, the arm opens the gripper.", "sequence-connector", "Then, the arm opens the gripper."),
    ("Last, the arm moves to the home position.", "sequence-connector", "Then, the arm moves to the home position."),
    ("At last, the arm opens the gripper.", "sequence-connector", "Then, the arm opens the gripper."),
    # an arrow between steps (read as ", then") had gone unflagged
    (
        "The first arm reaches the ring → the first arm grasps it.",
        "sequence-connector",
        "The first arm reaches the ring, then the first arm grasps it.",
    ),
    # "there are" negated: it had been "until there are not rings that are not on their pegs"
    (
        "The procedure is repeated as long as there are rings that are not on their pegs.",
        "loop-connector",
        "The procedure is repeated until all rings are on their pegs.",
    ),
    (
        "The procedure is repeated while there is a ring which is not on its peg.",
        "loop-connector",
        "The procedure is repeated until every ring is on its peg.",
    ),
    (
        "The procedure is repeated while there is a ring on the board.",
        "loop-connector",
        "The procedure is repeated until there is no ring on the board.",
    ),
    # "After," for "afterwards": it had no fix
    ("After, the first arm reaches the ring.", "sequence-connector", "Then, the first arm reaches the ring."),
    # "except when" is "unless": it had passed, and the transfer was done always
    (
        "The gripper transfers the ring to the other arm, except when the target peg is close to it.",
        "condition-connector",
        "The gripper transfers the ring to the other arm, if the target peg is not close to it.",
    ),
]


@pytest.mark.parametrize(("sentence", "rule", "fixed"), ROUND_TRIPS, ids=[f"{r}:{s[:30]}" for s, r, _ in ROUND_TRIPS])
def test_suggestion_round_trip(analyzer, sentence: str, rule: str, fixed: str | None) -> None:  # type: ignore[no-untyped-def]
    text = SETUP + LEAD + sentence
    doc = run(analyzer, text)
    hits = [d for d in in_last_sentence(doc) if d.rule == rule]
    assert hits, f"{rule} did not fire on {sentence!r}: {doc.all_diagnostics}"
    d = hits[0]
    assert d.severity == CATALOGUE[rule].severity
    assert d.suggestion is not None
    new_text = text[: d.start] + d.suggestion + text[d.end :]
    if fixed is not None:
        assert new_text == SETUP + LEAD + fixed
    after = run(analyzer, new_text)
    assert [x for x in in_last_sentence(after) if x.rule == rule] == []


def test_diagnostic_positions_are_exact(analyzer) -> None:  # type: ignore[no-untyped-def]
    text = SETUP + "The camera identifies a ring.\n  Then,   the gripper   grasped the ring."
    doc = run(analyzer, text)
    (d,) = [d for d in doc.all_diagnostics if d.rule == "tense"]
    assert text[d.start : d.end] == "grasped"
    line_text = text.split("\n")[d.line - 1]
    assert line_text[d.column - 1 :].startswith("grasped")
    assert d.message == '"grasped" is past tense; write "grasps"'


def test_otherwise_needs_a_condition_here_or_in_the_previous_sentence(analyzer) -> None:  # type: ignore[no-untyped-def]
    bad = run(analyzer, SETUP + "The first arm reaches the ring. Otherwise, the second arm reaches it.")
    assert [d.rule for d in in_last_sentence(bad)] == ["otherwise-without-condition"]
    ok = run(
        analyzer,
        SETUP
        + "If the ring is close to the first arm, the first arm reaches it. Otherwise, the second arm reaches it.",
    )
    assert [d for d in ok.all_diagnostics if d.rule == "otherwise-without-condition"] == []
    same = run(
        analyzer,
        SETUP
        + "If the ring is close to the first arm, the first arm reaches it; otherwise, the second arm reaches it.",
    )
    assert same.all_diagnostics == []


def test_unknown_agents_are_warnings_on_the_phrase(analyzer) -> None:  # type: ignore[no-untyped-def]
    text = SETUP + LEAD + "The fourth arm grasps the ring. The surgeon cuts the thread with the scalpel."
    doc = run(analyzer, text)
    found = [(d.rule, d.severity, text[d.start : d.end]) for d in doc.all_diagnostics]
    assert ("unknown-agent", "warning", "The fourth arm") in found
    # an arm named by number keeps its span as written, though it is parsed as "the fourth arm"
    numbered = run(analyzer, SETUP + LEAD + "Then arm #4 grasps the ring.")
    assert flagged(numbered, "unknown-agent") == ["arm #4"]
    assert any(r == "unknown-agent" and "scalpel" in span for r, _, span in found)
    known = run(analyzer, SETUP + LEAD + "The camera arm locates the peg. The gripper grasps the ring.")
    assert [d for d in known.all_diagnostics if d.rule == "unknown-agent"] == []


def test_unresolved_pronoun_is_a_warning(analyzer) -> None:  # type: ignore[no-untyped-def]
    text = SETUP + "The camera identifies it."
    doc = run(analyzer, text)
    (d,) = doc.all_diagnostics
    assert (d.rule, d.severity, text[d.start : d.end]) == ("unresolved-pronoun", "warning", "it")
    assert run(analyzer, SETUP + LEAD + "The first arm reaches it.").all_diagnostics == []


def test_a_pronoun_subject_after_an_ambiguous_alias_is_no_unresolved_pronoun(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "it" is the gripper: which arm that is stays open (Agent), but the pronoun has its antecedent
    doc = run(analyzer, SETUP + LEAD + "The gripper lifts the tissue. Then, it releases the tissue.")
    assert [d.rule for d in doc.all_diagnostics] == []
    assert doc.sentences[-1].actions[0].extra.get("ambiguous_agent") is True


def test_no_action_fires_on_a_step_without_a_verb_only(analyzer) -> None:  # type: ignore[no-untyped-def]
    doc = run(analyzer, SETUP + LEAD + "Then, the ring on the peg.")
    assert [d.rule for d in in_last_sentence(doc)] == ["no-action"]
    calm = run(analyzer, SETUP + LEAD + "A board holds four pegs. If the ring is not visible, the camera moves.")
    assert [d for d in calm.all_diagnostics if d.severity == "error"] == []


@pytest.mark.parametrize(
    ("sentence", "span"),
    [
        ("Then, the first arm does not release the ring.", "does not release"),
        ("The first arm never releases the ring.", "never releases"),
        ("Do not open the gripper.", "Do not open"),
        ("The ring is not squeezed by the gripper.", "is not squeezed"),
        ("No arm releases the ring.", "No arm"),
        ("The surgeon does not use the first arm to grasp the ring.", "does not use"),
        ("The surgeon does not make the second arm release the ring.", "does not make"),
        ("The gripper does not keep lifting the ring.", "does not keep lifting"),
        ("The first arm releases nothing.", "nothing"),
    ],
)
def test_a_negated_action_is_an_error_and_its_template_says_not(analyzer, sentence: str, span: str) -> None:  # type: ignore[no-untyped-def]
    text = SETUP + LEAD + sentence
    doc = run(analyzer, text)
    hits = [d for d in in_last_sentence(doc) if d.rule == "negated-action"]
    assert [(d.severity, text[d.start : d.end], d.suggestion) for d in hits] == [("error", span, None)]
    (action,) = doc.sentences[-1].actions
    assert "¬" in ltl.unicode(action.template)  # never the opposite: the action as if it were done


def test_not_in_a_condition_or_a_scene_is_no_negated_action(analyzer) -> None:  # type: ignore[no-untyped-def]
    doc = run(analyzer, SETUP + LEAD + "The ring is not round. If the ring is not visible, the camera moves.")
    assert [d for d in doc.all_diagnostics if d.rule == "negated-action"] == []
    template = doc.sentences[-1].actions[0].template  # move(camera) ← ¬visible(ring)
    assert isinstance(template, ltl.Implies) and not isinstance(template.consequent, ltl.Not)


def test_a_quantity_in_a_step_is_a_warning_on_the_phrase(analyzer) -> None:  # type: ignore[no-untyped-def]
    steps = (
        "The first arm lifts the tissue by 2 cm. The second arm holds the ring for 5 seconds. The first arm lifts"
        " the tissue until the exposure is 70%. The first arm reaches peg 3. The camera identifies 4 rings."
    )
    text = SETUP + "The pegs are 3 cm apart.\n\n" + LEAD + steps
    doc = run(analyzer, text)
    hits = [(d.severity, text[d.start : d.end]) for d in doc.all_diagnostics if d.rule == "quantity"]
    # the scene measures things, and peg 3 and 4 rings are no quantities
    assert hits == [("warning", "by 2 cm"), ("warning", "for 5 seconds"), ("warning", "70%")]
    assert ltl.unicode(doc.sentences[-5].actions[0].template) == "lift(first_arm, tissue)"  # what it warns of


def test_repeating_some_steps_is_a_warning_the_whole_procedure_repeats(analyzer) -> None:  # type: ignore[no-untyped-def]
    steps = (
        "Steps 2 to 5 are repeated until the kidney is visible. The last two steps are repeated until all rings"
        " are placed. Repeat the previous steps until every ring is on its peg. The procedure is repeated until"
        " all rings are on their pegs. Then, go back to step 1. Then, go back to step 2."
    )
    text = SETUP + LEAD + steps
    doc = run(analyzer, text)
    hits = [(d.severity, text[d.start : d.end]) for d in doc.all_diagnostics if d.rule == "partial-repeat"]
    # (going back to step 1 is the whole procedure again: it had been flagged)
    assert hits == [("warning", "Steps 2 to 5"), ("warning", "last two steps"), ("warning", "step 2")]
    # a step's own label is not the steps it repeats: "Step 6" was flagged too
    labelled = run(analyzer, SETUP + LEAD + "Step 6: Repeat steps 1 to 5 until all rings are on their pegs.")
    assert flagged(labelled, "partial-repeat") == ["steps 1 to 5"]
    # all the steps before the repeat of a numbered list are the whole procedure (it had been flagged)
    numbered = (
        SETUP + "1. The camera identifies a ring.\n2. The first arm grasps it.\n3. Repeat steps 1 to 2 for each ring.\n"
    )
    assert flagged(run(analyzer, numbered), "partial-repeat") == []
    assert flagged(run(analyzer, numbered.replace("1 to 2", "2 to 2")), "partial-repeat") == ["steps 2 to 2"]
    # so are the steps of "Step 1:" ... "Step 3:" labels, repeated after the last (it had been flagged)
    steps_labelled = (
        SETUP + "Step 1: The camera identifies a ring.\nStep 2: The first arm grasps it.\nStep 3: The first arm opens"
        " the gripper.\nSteps 1–3 are repeated until all rings are on their pegs.\n"
    )
    assert flagged(run(analyzer, steps_labelled), "partial-repeat") == []
    assert flagged(run(analyzer, steps_labelled.replace("1–3 are", "1–2 are")), "partial-repeat") == ["Steps 1–2"]
    # and of "Step 1 —" labels (with a dash)
    dashed = steps_labelled.replace(":", " —").replace("Steps 1–3", "Steps 1 to 3")
    assert "Step 2 — The first arm" in dashed
    assert flagged(run(analyzer, dashed), "partial-repeat") == []
    assert ltl.unicode(doc.sentences[-6].actions[0].template) == "repeat(procedure) U visible(kidney)"


def test_a_count_of_repeats_is_a_warning_the_procedure_repeats_until_its_goal(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "three times" was dropped without a word: the template is repeat(procedure) U goal, or one lift
    steps = (
        "The procedure is repeated three times. The whole sequence is repeated twice. The procedure is repeated"
        " until all rings are on their pegs. The first arm lifts the ring three times."
    )
    text = SETUP + LEAD + steps
    doc = run(analyzer, text)
    hits = [(d.severity, text[d.start : d.end]) for d in doc.all_diagnostics if d.rule == "repeat-count"]
    assert hits == [("warning", "three times"), ("warning", "twice"), ("warning", "three times")]
    assert ltl.unicode(doc.sentences[-4].actions[0].template) == "repeat(procedure) U goal"


def test_an_arm_the_setup_docks_nothing_on_is_a_warning(analyzer) -> None:  # type: ignore[no-untyped-def]
    # three arms counted, two docked: the second arm carries nothing, which used to pass without a word
    text = (
        "The robot has three arms. The first arm holds a gripper, and the third arm holds a camera.\n\n"
        "The second arm grasps the ring."
    )
    doc = run(analyzer, text)
    assert [(d.rule, d.severity) for d in doc.diagnostics] == [("undocked-arm", "warning")]
    assert "second arm" in doc.diagnostics[0].message
    assert run(analyzer, SETUP + LEAD).diagnostics == ()  # every arm docked: nothing to say


def test_a_sentence_whose_analysis_fails_is_an_error_not_a_scene(monkeypatch: pytest.MonkeyPatch) -> None:
    from core.pipeline import Analyzer

    analyzer = Analyzer()
    real = analyzer._analyser.analyse

    def analyse(parsed):  # type: ignore[no-untyped-def]
        if "needle" in parsed.text:
            raise RecursionError("maximum recursion depth exceeded")
        return real(parsed)

    monkeypatch.setattr(analyzer._analyser, "analyse", analyse)
    doc = run(analyzer, SETUP + LEAD + "The first arm grasps the needle. Then, the first arm lifts the ring.")
    broken, fine = doc.sentences[-2:]
    assert broken.actions == () and fine.actions
    (d,) = [d for d in doc.all_diagnostics if d.rule == "analysis-error"]
    assert d.severity == "error" and "RecursionError" in d.message
    assert (d.start, d.end) == (broken.start, broken.end)


def test_a_participle_joined_to_a_present_passive_is_no_past_tense(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "lifted" shares "is": it was an error (past tense, write "lifts")
    doc = run(analyzer, SETUP + LEAD + "The ring is grasped, lifted and placed on the peg by the first arm.")
    assert in_last_sentence(doc) == []
    doc = run(analyzer, SETUP + LEAD + "The first arm grasped the ring and lifted it.")
    assert [d.rule for d in in_last_sentence(doc)] == ["tense", "tense"]
    # the tagger's past tense of a regular verb, after "and" ("write places" had been the fix)
    doc = run(analyzer, SETUP + LEAD + "The ring is then carried to the target peg and placed on it.")
    assert in_last_sentence(doc) == []
    doc = run(analyzer, SETUP + LEAD + "The ring is grasped and the first arm placed it on the peg.")
    assert [d.rule for d in in_last_sentence(doc)] == ["tense"]


def test_a_loop_heading_is_no_step_without_an_action(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "Loop:" and "Repeat:" over the loop's steps had been "no main action in this step"
    for heading in ("Loop:", "Main loop:", "Repeat:"):
        doc = run(analyzer, SETUP + heading + "\nThe camera identifies a ring.\nThe first arm grasps it.\n")
        assert [d.rule for d in doc.all_diagnostics] == [], heading


def test_setup_rule_when_the_first_paragraph_declares_no_arms(analyzer) -> None:  # type: ignore[no-untyped-def]
    text = "The gripper grasps the ring. Then, the gripper lifts it."
    doc = run(analyzer, text)
    setup = [d for d in doc.diagnostics if d.rule == "setup"]
    assert len(setup) == 1 and setup[0].severity == "error" and (setup[0].line, setup[0].column) == (1, 1)
    assert run(analyzer, SETUP + LEAD).diagnostics == ()


def test_planner_problems_become_unknown_condition_warnings(analyzer) -> None:  # type: ignore[no-untyped-def]
    text = SETUP + "If the ring is shiny, the first arm reaches it."
    doc = analyzer.analyze(text)
    problem = {"sentence": 2, "message": "the planner does not know what `shiny(ring)` means", "atom": "shiny(ring)"}
    out = check(doc, analyzer, problems=[problem])
    (d,) = out.all_diagnostics
    assert d.rule == "unknown-condition" and d.severity == "warning"
    assert text[d.start : d.end] == "shiny" and "shiny(ring)" in d.message
    # a problem that is not about a condition of the sentence is a planner warning on the sentence
    (p,) = check(
        doc, analyzer, problems=[(2, "the planner does not know how to `fly(ring)`", "fly(ring)")]
    ).all_diagnostics
    assert p.rule == "planner" and text[p.start : p.end] == doc.sentences[2].text
    assert check(doc, analyzer, problems=[(99, "x")]).all_diagnostics == []


def test_the_planners_own_problems_are_accepted(analyzer) -> None:  # type: ignore[no-untyped-def]
    compile_templates = pytest.importorskip("core.planning").compile_templates
    text = SETUP + "The camera identifies a ring. If the ring is shiny, the first arm reaches it."
    doc = analyzer.analyze(text)
    problems = compile_templates(doc, "peg").problems
    out = check(doc, analyzer, problems=problems)
    rules = {(d.rule, text[d.start : d.end]) for d in out.all_diagnostics}
    assert ("unknown-condition", "shiny") in rules


@pytest.mark.parametrize(
    ("sentence", "span"),
    [
        ("The first arm reaches the ring if needed.", "if needed"),
        ("If necessary, the first arm grasps the ring.", "If necessary"),
        ("If still unsuccessful, the second arm grasps the ring.", "If still unsuccessful"),
        ("In case of failure, the second arm grasps the ring.", "In case of failure"),
    ],
)
def test_a_condition_that_names_no_state_is_a_warning(analyzer, sentence: str, span: str) -> None:  # type: ignore[no-untyped-def]
    # the planner cannot read "needed" from the world: the step under it never ran, without a word
    doc = run(analyzer, SETUP + LEAD + sentence)
    assert flagged(doc, "vague-condition") == [span]
    assert [d.severity for d in doc.all_diagnostics] == ["warning"]
    # a condition of the scene, a loop's end, an "if so" that restates the one before: no warning
    for fine in (
        "If the ring is on a peg, the first arm grasps it.",
        "The procedure is repeated.",
        "If the ring is far away, the first arm reaches it. If so, the first arm grasps it.",
    ):
        assert flagged(run(analyzer, SETUP + LEAD + fine), "vague-condition") == []


def test_a_vague_condition_is_said_once_with_the_planners_problem(analyzer) -> None:  # type: ignore[no-untyped-def]
    compile_templates = pytest.importorskip("core.planning").compile_templates
    text = SETUP + "The camera identifies a ring. The first arm reaches it if needed."
    doc = analyzer.analyze(text)
    out = check(doc, analyzer, problems=compile_templates(doc, "peg").problems)
    assert [(d.rule, text[d.start : d.end]) for d in out.all_diagnostics] == [("vague-condition", "if needed")]


def test_a_ten_thousand_word_sentence_is_checked_not_hung_on() -> None:
    """The checker's own work on one sentence is bounded (the parse of 10,000 words takes ~2 s)."""
    import time

    from core import nlp
    from core.check.base import vocab_of
    from core.check.sentence import MAX_CHECKED_TOKENS, sentence_facts
    from core.profile import default_profile

    long = "Then, " + " ".join(["the gripper grasped the ring and"] * 1667) + " lifts it."
    doc = nlp.load()(long)
    assert len(doc) > 10_000
    t = time.perf_counter()
    facts = sentence_facts(doc, vocab_of(default_profile()))
    elapsed = time.perf_counter() - t
    rules = [f.rule for f in facts.findings]
    assert "long-sentence" in rules and "tense" in rules  # checked, within the first tokens
    (warning,) = [f for f in facts.findings if f.rule == "long-sentence"]
    assert f"first {MAX_CHECKED_TOKENS} tokens" in warning.message and warning.end == len(long)
    assert elapsed < 10  # generous for a loaded CI machine; it is well under a second alone


def test_a_measure_the_parser_made_the_object_is_warned_of_and_not_the_object(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "lifts the ring 2 cm" was lift(first_arm, cm); "waits 2 s." was wait(first_arm, s.) with no
    # warning (the tokenizer keeps the final period on the unit)
    text = SETUP + LEAD + "The first arm lifts the ring 2 cm. The first arm waits 2 s."
    doc = run(analyzer, text)
    hits = flagged(doc, "quantity")
    assert hits == ["2 cm", "2 s"]
    got = [ltl.unicode(a.template) for s in doc.sentences[-2:] for a in s.actions]
    assert got == ["lift(first_arm, ring)", "wait(first_arm)"]


def test_an_approximate_measure_is_warned_of_and_not_the_object(analyzer) -> None:  # type: ignore[no-untyped-def]
    # the tagger did not know "approx." and "ca.": "lifts the ring approx. 2 cm above the peg" was
    # lift(first_arm, approx) with no quantity warning
    text = SETUP + LEAD + "The first arm lifts the ring approx. 2 cm above the peg. The first arm waits ca. 2 s."
    doc = run(analyzer, text)
    hits = flagged(doc, "quantity")
    assert [h.split()[-2:] for h in hits] == [["2", "cm"], ["2", "s"]]
    got = [ltl.unicode(a.template) for s in doc.sentences[-2:] for a in s.actions]
    assert got == ["lift(first_arm, ring)", "wait(first_arm)"]


def test_an_arm_with_instruments_of_two_kinds_is_a_warning(analyzer) -> None:  # type: ignore[no-untyped-def]
    # a setup read wrong looked like this: every arm got the gripper and the camera, and nothing
    # said so ("Two carry grippers, the other one a camera", which now docks as written)
    text = (
        "The robot has two arms. The first arm holds a gripper and a camera. The second arm holds a gripper."
        "\n\nThe first arm grasps the ring."
    )
    doc = run(analyzer, text)
    hits = [(d.rule, d.severity) for d in doc.diagnostics]
    assert hits == [("crowded-arm", "warning")]
    assert "gripper and camera on the first arm" in doc.diagnostics[0].message
    text = "The robot has three arms. Two carry grippers, the other one a camera.\n\nThe first arm grasps the ring."
    doc = run(analyzer, text)
    assert doc.diagnostics == ()
    assert [a.instruments for a in doc.setup.arms] == [("gripper",), ("gripper",), ("camera",)]
    # the ECM's "endoscope camera" is one kind of instrument, and the shipped setups are clean
    dvrk = (
        "The robot has two patient-side manipulators, PSM1 and PSM2, each with a needle driver, and an endoscope"
        " camera manipulator (ECM) that holds an endoscope.\n\nPSM1 grasps the needle."
    )
    assert run(analyzer, dvrk).diagnostics == ()
    assert run(analyzer, SETUP + LEAD).diagnostics == ()


def test_a_handover_with_an_undeclared_arm_keeps_the_warning_on_that_arm(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "Arm 4 takes the ring from the second arm" became the second arm's transfer, and the
    # unknown-agent warning named "the second arm" (which the setup declares)
    text = SETUP + LEAD + "Arm 4 takes the ring from the second arm. The first arm takes the ring from arm 4."
    doc = run(analyzer, text)
    hits = flagged(doc, "unknown-agent")
    assert hits == ["Arm 4"]
    got = [ltl.unicode(a.template) for s in doc.sentences[-2:] for a in s.actions]
    assert got == ["grasp(Agent, ring)", "grasp(first_arm, ring)"]


def test_a_remark_is_no_step_and_says_what_it_holds(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "Note: the lift is slow." was a step, identify(Agent) ("note" is a synonym of "notice");
    # "Tip: the second arm waits." was a scene with a no-action error, and "Warning: the camera must
    # keep ..." a step with a modal error
    text = (
        SETUP
        + LEAD
        + (
            "Note: the lift is slow. Warning: the camera must keep the tissue in view. Tip: the second arm waits. "
            "Caution:  teh tissue tears easily."
        )
    )
    doc = run(analyzer, text)
    remarks = doc.sentences[-4:]
    assert [s.kind for s in remarks] == ["descriptive"] * 4
    assert all(s.actions == () for s in remarks)
    found = [(d.rule, text[d.start : d.end]) for s in remarks for d in s.diagnostics]
    assert found == [("remark", "Warning:"), ("remark", "Tip:"), ("spelling", "teh")]
    tip = remarks[2].diagnostics[0]
    assert tip.severity == "info" and '"waits" is not extracted' in tip.message


def test_a_labelled_description_holds_no_step_up_to_the_next_label(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "Task description: ... Each must go to the peg of its colour." was a step, move(Agent, peg),
    # which no plan could do before a ring was held
    text = (
        SETUP
        + "Task description: three rings sit on the left pegs. Each must go to the peg of its colour.\n"
        + "Procedure:\nThe camera identifies a ring.\nNote: the first arm waits.\n\n"
        + "Scene:\n\nThe first arm grasps the ring.\n\nThe first arm grasps the ring."
    )
    doc = run(analyzer, text)
    kinds = [(s.text, s.kind) for s in doc.sentences if s.kind != "setup"]
    assert kinds == [
        ("Task description: three rings sit on the left pegs.", "descriptive"),
        ("Each must go to the peg of its colour.", "descriptive"),
        ("Procedure:", "descriptive"),
        ("The camera identifies a ring.", "procedural"),
        ("Note: the first arm waits.", "descriptive"),
        ("Scene:", "descriptive"),
        ("The first arm grasps the ring.", "descriptive"),  # under a heading alone in its paragraph
        ("The first arm grasps the ring.", "procedural"),
    ]
    assert flagged(doc, "scene-action") == ["go", "grasps"]
    note = next(d for d in doc.all_diagnostics if d.rule == "scene-action")
    assert note.severity == "info" and note.message.startswith('"Task description" makes this a description')


def test_a_step_that_drops_its_label_is_a_step_again(analyzer) -> None:  # type: ignore[no-untyped-def]
    doc = run(analyzer, SETUP + LEAD + "The second arm waits. Step 2: the first arm grasps the ring.")
    assert [[ltl.unicode(t) for t in s.templates] for s in doc.sentences[-2:]] == [
        ["wait(second_arm)"],
        ["grasp(first_arm, ring)"],
    ]
    assert not doc.all_diagnostics


def test_a_jump_to_a_step_is_a_repeat_with_a_warning(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "go back to step 2" was move(Agent), with no word said
    text = SETUP + LEAD + "If the ring is not on its peg, go back to step 2. The first arm returns to step 3."
    doc = run(analyzer, text)
    got = [ltl.unicode(t) for s in doc.sentences[-2:] for t in s.templates]
    assert got == ["repeat(procedure) U goal ← ¬on(ring, peg)", "repeat(procedure) U goal"]
    hits = flagged(doc, "partial-repeat")
    assert hits == ["step 2", "step 3"]


def test_stopping_an_action_is_an_iteration_to_rewrite(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "stops lifting once the force is maximal" was ○ lift(first_arm), the opposite of what it says,
    # with no word said
    text = SETUP + LEAD + "The first arm stops lifting once the force is maximal."
    doc = run(analyzer, text)
    (d,) = [d for d in doc.all_diagnostics if d.rule == "loop-connector"]
    assert (text[d.start : d.end], d.suggestion) == ("stops lifting once", "lifts until")


def test_a_stop_of_an_ing_form_read_as_until_is_still_flagged(analyzer) -> None:  # type: ignore[no-untyped-def]
    # the extract reads it as the lift until the ROI is visible; the checker still flags the -ing
    # form as written (the parse it reads has "until" in its place)
    text = SETUP + "The first arm lifts the flap and stops lifting once the ROI is visible."
    doc = run(analyzer, text)
    assert [ltl.unicode(t) for t in doc.sentences[-1].templates] == ["lift(first_arm, flap) U visible(roi)"]
    assert flagged(doc, "loop-connector") == ["and stops lifting once"]


def test_doing_two_things_at_the_same_time_is_flagged_and_keeps_the_step(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "At the same time," / "Simultaneously," / "In parallel," said nothing: the templates are steps
    # one after the other, so the plan did them in turn, with no word said
    text = (
        SETUP
        + LEAD
        + (
            "At the same time, the second arm opens its gripper. Simultaneously, the camera follows the ring. "
            "The first arm and the second arm grasp the ring in parallel."
        )
    )
    doc = run(analyzer, text)
    hits = flagged(doc, "sequence-connector")
    assert hits == ["At the same time", "Simultaneously", "in parallel"]
    got = [ltl.unicode(t) for s in doc.sentences[-3:] for t in s.templates]
    assert got == [
        "open(second_arm, gripper)",
        "identify(third_arm, ring)",
        "grasp(first_arm, ring) ∧ grasp(second_arm, ring)",
    ]


def test_where_is_a_condition_only_where_it_opens_a_clause(analyzer) -> None:  # type: ignore[no-untyped-def]
    # a fronted "Where X, ..." is a condition in other words (it had passed, its condition lost); a
    # "where" inside its clause says a place
    text = (
        SETUP
        + LEAD
        + "Where the target peg is too far for the first arm, it passes the ring to the second arm. "
        + "The second arm places the ring where the peg is. Then it moves back to where it started."
    )
    doc = run(analyzer, text)
    assert flagged(doc, "condition-connector") == ["Where"]
    assert not [d for d in doc.all_diagnostics if d.rule == "unresolved-pronoun"]


def test_keep_going_until_is_fixed_as_a_repeat(analyzer) -> None:  # type: ignore[no-untyped-def]
    # the fix of "Keep going until ..." was "Go until ...", a move to nowhere; the sentence is a repeat
    text = SETUP + LEAD + "Keep going until the ring is on its peg."
    doc = run(analyzer, text)
    (d,) = [d for d in doc.all_diagnostics if d.rule == "verb-form"]
    assert (text[d.start : d.end], d.suggestion) == ("Keep going", "Repeat")
    fixed = run(analyzer, text[: d.start] + d.suggestion + text[d.end :])
    assert [ltl.unicode(t) for t in fixed.sentences[-1].templates] == ["repeat(procedure) U on(ring, peg)"]
    assert [ltl.unicode(t) for t in doc.sentences[-1].templates] == ["repeat(procedure) U on(ring, peg)"]


@pytest.mark.parametrize(
    ("sentence", "fixed"),
    [
        # it had offered "until the ring is visible and the maximum force is not reached" (negating
        # the first state only), and then no rewrite at all
        (
            "The arm lifts the ring while the ring is not visible and the maximum force is not reached.",
            "The arm lifts the ring until the ring is visible or the maximum force is reached.",
        ),
        # the parser hung the second state on the main verb: "is not reached" had been flagged as
        # a negated action, and the rewrite had left it out
        (
            "The arm keeps lifting the ring while the ring is hidden and the maximum force is not reached.",
            "The arm keeps lifting the ring until the ring is visible or the maximum force is reached.",
        ),
        ("The arm lifts the ring while the ring is not visible.", "The arm lifts the ring until the ring is visible."),
    ],
)
def test_while_over_two_states_is_until_either_ends(analyzer, sentence: str, fixed: str) -> None:  # type: ignore[no-untyped-def]
    text = SETUP + LEAD + sentence
    doc = run(analyzer, text)
    assert not [d for d in in_last_sentence(doc) if d.rule == "negated-action"]
    (d,) = [d for d in in_last_sentence(doc) if d.rule == "loop-connector" and d.suggestion and "until" in d.suggestion]
    new_text = text[: d.start] + d.suggestion + text[d.end :]
    assert new_text == SETUP + LEAD + fixed
    templates = [ltl.unicode(t) for t in analyzer.analyze(text).sentences[-1].templates]
    assert [ltl.unicode(t) for t in analyzer.analyze(new_text).sentences[-1].templates] == templates


def test_in_that_case_with_no_state_before_it_is_a_condition_connector(analyzer) -> None:  # type: ignore[no-untyped-def]
    doc = run(analyzer, SETUP + LEAD + "In that case, the gripper extracts it.")
    hits = [d for d in in_last_sentence(doc) if d.rule == "condition-connector"]
    assert [(d.message, d.suggestion) for d in hits] == [
        ('"In that case" introduces a condition; write "if" or "in case"', None)
    ]


def test_unless_then_in_which_case_is_fixed_into_if_not_and_otherwise(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "in which case" had been a condition in(ring, case), not flagged, and the second grasp done always
    text = (
        SETUP
        + LEAD
        + "The first arm grasps the ring unless it is closer to the second arm, in which case the second arm grasps it."
    )
    for which in (0, -1):
        # the "unless" fix takes in its case ("if not A, in which case" would be the negated case);
        # so does fixing the case first
        fixed = text
        for _ in range(2):
            hits = [d for d in in_last_sentence(run(analyzer, fixed)) if d.rule == "condition-connector"]
            if not hits:
                break
            d = hits[which]
            assert d.suggestion is not None
            fixed = fixed[: d.start] + d.suggestion + fixed[d.end :]
        assert fixed.endswith(
            "The first arm grasps the ring if it is not closer to the second arm; otherwise, the second arm grasps it."
        )
    text = fixed
    doc = run(analyzer, text)
    assert [d for d in in_last_sentence(doc) if d.rule == "condition-connector"] == []
    assert [ltl.unicode(a.template) for a in doc.sentences[-1].actions] == [
        "grasp(first_arm, ring) ← ¬close_to(ring, second_arm)",
        "grasp(second_arm, ring) ← close_to(ring, second_arm)",
    ]


def test_a_yes_no_question_is_flagged_as_a_condition(analyzer) -> None:  # type: ignore[no-untyped-def]
    # it had been "no main action in this step", which said nothing of the condition it is
    doc = run(analyzer, SETUP + LEAD + "Is the ring closer to the first arm? If so, the first arm reaches it.")
    hits = [d for d in doc.all_diagnostics if d.rule in ("condition-connector", "no-action")]
    assert [d.rule for d in hits][:1] == ["condition-connector"]
    assert "If the ring is closer to the first arm, ..." in hits[0].message
    assert all(d.rule != "no-action" for d in hits)


def test_how_long_a_step_takes_is_no_step_but_is_named(analyzer) -> None:  # type: ignore[no-untyped-def]
    # "Each transfer should take less than 5 seconds" had been grasp(Agent) ("take" as a taking),
    # which no planner knows; it is no step, and the limit of time it sets is not in any template
    doc = run(analyzer, SETUP + LEAD + "Each transfer should take less than 5 seconds.")
    assert (doc.sentences[-1].kind, doc.sentences[-1].actions) == ("descriptive", ())
    assert [(d.rule, doc.text[d.start : d.end]) for d in in_last_sentence(doc)] == [("quantity", "5 seconds")]
    # a scene may still measure things
    doc = run(analyzer, SETUP + LEAD + "The pegs are 3 cm apart.")
    assert [d.rule for d in in_last_sentence(doc)] == []


def test_a_step_that_fails_is_a_vague_condition(analyzer) -> None:  # type: ignore[no-untyped-def]
    # it had passed the checker, and the planner knew no fail(grasp)
    doc = run(analyzer, SETUP + LEAD + "The first arm grasps it. If the grasp fails, the first arm grasps it again.")
    assert [(d.rule, doc.text[d.start : d.end]) for d in in_last_sentence(doc)] == [
        ("vague-condition", "If the grasp fails")
    ]
