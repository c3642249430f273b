"""The rule catalogue: every diagnostic the checker can give, with a stable id, in one place.

The command line, the editor's help screen, the docs and the tests all refer to these entries, the
way spaCy keeps its error codes in one module. A rule's vocabulary (which connectors are forbidden,
what replaces them) lives in the domain profile, not here: this module only says what a rule means.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from core.types import Severity


@dataclass(frozen=True)
class Rule:
    """One language constraint the checker enforces."""

    id: str  # stable, used in output and in tests, e.g. "tense"
    severity: Severity
    message: str  # str.format template filled by the rule, e.g. '"{found}" is {what}; write "{fix}"'
    explanation: str  # a few sentences for the help screen
    example: str  # a sentence that breaks the rule
    fixed_example: str  # the same sentence, fixed
    rewrite: str | None = None  # how the suggestion rewrites the span, None when the checker cannot

    def format(self, **fields: Any) -> str:
        return self.message.format(**fields)


_RULES = (
    Rule(
        id="tense",
        severity="error",
        message='"{found}" is {what}; write "{fix}"',
        explanation=(
            "An action is written in the present tense or the imperative. Past, perfect and future "
            "forms do not say what the robot does at each step."
        ),
        example="The first arm grasped the ring.",
        fixed_example="The first arm grasps the ring.",
        rewrite="the verb group in the present tense, agreeing with its subject (or the imperative)",
    ),
    Rule(
        id="modal",
        severity="error",
        message='"{found}" carries the modal "{modal}"; write "{fix}"',
        explanation=(
            "Modals (should, must, can, could, may, might, would) make an action optional or "
            "uncertain. A procedure states what happens: drop the modal and write the present tense."
        ),
        example="The camera should identify a ring.",
        fixed_example="The camera identifies a ring.",
        rewrite="the verb group without the modal, in the present tense",
    ),
    Rule(
        id="negated-action",
        severity="error",
        message='"{found}" negates the action; a step says what the robot does',
        explanation=(
            'A step says what the robot does. "not" or "never" on the main action ("does not release", '
            '"never squeezes", "do not open") makes it a prohibition: its template is the negation '
            "of the action, which no plan step can carry out. Write the action the robot does "
            'instead. "not" stays allowed in conditions ("if the ring is not visible").'
        ),
        example="Then, the first arm does not release the ring.",
        fixed_example="Then, the first arm places the ring on the peg.",
    ),
    Rule(
        id="verb-form",
        severity="error",
        message='"{found}" makes an -ing form the main action; write "{fix}"',
        explanation=(
            "The main action is a finite verb in the present tense (or the imperative), never an "
            '-ing form: "is identifying" becomes "identifies", "keeps pulling" becomes "pulls".'
        ),
        example="The camera is identifying a ring.",
        fixed_example="The camera identifies a ring.",
        rewrite="the -ing verb as a present-tense finite verb",
    ),
    Rule(
        id="condition-connector",
        severity="error",
        message='"{found}" introduces {what}; {advice}',
        explanation=(
            'A condition is introduced only by "if" or "in case", and its alternative by "otherwise". '
            '"When", "whenever", "unless", "provided that", "in that case" and the like are not understood, '
            'nor is an inverted condition ("Should the ring fall, ...").'
        ),
        example="When the needle is close to the first arm, the first arm grasps it.",
        fixed_example="If the needle is close to the first arm, the first arm grasps it.",
        rewrite='"if" or "in case"; "unless X" becomes "if not X", "Should X be Y" "If X is Y"',
    ),
    Rule(
        id="sequence-connector",
        severity="error",
        message='"{found}" orders the steps; {advice}',
        explanation=(
            'The order of steps is given only by "then" (the next step) and "once" (after a state is '
            'reached). "After", "before", "afterwards", "subsequently", "next" and the like are not '
            'understood, and neither are steps at the same time ("simultaneously", "in parallel"): '
            "the templates are steps one after the other."
        ),
        example="Afterwards, the arm moves to the home position.",
        fixed_example="Then, the arm moves to the home position.",
        rewrite='"then" or "once" where the order stays the same; none for "before"',
    ),
    Rule(
        id="loop-connector",
        severity="error",
        message='"{found}" gives an iteration; {advice}',
        explanation=(
            'An iteration is given only by "until" (an action goes on until a condition holds) and by '
            '"repeat" ("the procedure repeats until ..."). "While", "as long as", "keep ... -ing", '
            '"stop ... -ing" and "again and again" are not understood: "stops lifting once X" is '
            '"lifts until X".'
        ),
        example="The gripper lifts the tissue while the region of interest is not visible.",
        fixed_example="The gripper lifts the tissue until the region of interest is visible.",
        rewrite=(
            '"until" with the condition negated ("while X is hidden" -> "until X is visible", '
            '"while X is on the peg" -> "until X is not on the peg")'
        ),
    ),
    Rule(
        id="verification",
        severity="error",
        message='"{found}" asks for a state to hold, which is no step; {advice}',
        explanation=(
            'A step says what the robot does. "Make sure", "ensure", "verify", "check whether" and the '
            "like ask for a state to hold, which the robot cannot do as such: write the state as the "
            "condition of the steps it decides, or write the step that brings it about."
        ),
        example="Make sure that the ring is on its peg.",
        fixed_example="If the ring is not on its peg, the gripper places it on the peg.",
    ),
    Rule(
        id="otherwise-without-condition",
        severity="error",
        message='"{found}" has no "if" or "in case" before it in this or the previous sentence',
        explanation=(
            '"Otherwise" negates the condition of an "if" or "in case" in the same or the previous '
            "sentence. Without one there is nothing to negate."
        ),
        example="The first arm reaches the ring. Otherwise, the second arm reaches it.",
        fixed_example=(
            "If the ring is close to the first arm, the first arm reaches it. Otherwise, the second arm reaches it."
        ),
    ),
    Rule(
        id="unknown-agent",
        severity="warning",
        message='"{found}" is not declared in the setup{declared}',
        explanation=(
            "Every arm or instrument that acts must be declared in the first paragraph, with the "
            "instrument docked on it. An undeclared one cannot be mapped to an arm."
        ),
        example="The fourth arm grasps the ring.",
        fixed_example="The first arm grasps the ring.",
    ),
    Rule(
        id="unresolved-pronoun",
        severity="warning",
        message='"{found}" refers to nothing before it; name the {role} instead',
        explanation=(
            'A pronoun ("it", "they", "them") stands for the nearest earlier phrase in the same role. '
            "With no such phrase before it, the object or agent stays unknown."
        ),
        example="The camera identifies it.",
        fixed_example="The camera identifies a ring.",
    ),
    Rule(
        id="no-action",
        severity="error",
        message="{what}; write the step with a present-tense verb, e.g. {hint}",
        explanation=(
            "A sentence that reads as a step (it has a connector such as then, if or until, or it "
            "names an arm or an instrument) needs a main action: a verb in the present tense or the "
            "imperative."
        ),
        example="Then, the ring on the peg.",
        fixed_example="Then, the gripper places the ring on the peg.",
    ),
    Rule(
        id="setup",
        severity="error",
        message="{what}",
        explanation=(
            "The first paragraph describes the robot: its arms, numbered by ordinals, and the "
            'instrument docked on each ("The first arm and the second arm are equipped with '
            'grippers, and a camera is mounted on the third arm."). Agents are resolved through it.'
        ),
        example="The robot picks up the ring.",
        fixed_example=(
            "The robot has three arms. The first arm and the second arm are equipped with grippers, "
            "and a camera is mounted on the third arm.\n\nThe first arm picks up the ring."
        ),
    ),
    Rule(
        id="undocked-arm",
        severity="warning",
        message='the setup docks no instrument on the {arm}; say what it carries, e.g. "the {arm} holds a gripper"',
        explanation=(
            "Every arm of the setup carries an instrument, and agents are resolved through them (the "
            "gripper, the camera). An arm with none is usually a docking clause the setup could not "
            "read: write it as a plain clause, one arm and its instrument."
        ),
        example="The robot has three arms. The first arm holds a gripper. The third arm holds a camera.",
        fixed_example=(
            "The robot has three arms. The first and the second arm hold grippers. The third arm holds a camera."
        ),
    ),
    Rule(
        id="crowded-arm",
        severity="warning",
        message=(
            "the setup docks {instruments} on the {arm}; an arm carries one kind of instrument: write one "
            'clause for each arm, e.g. "the {arm} holds a gripper"'
        ),
        explanation=(
            "An arm holds one instrument, and agents are resolved through it. Instruments of different "
            "kinds on one arm usually mean that two docking clauses were read as one, so that every arm "
            "got every instrument: write the arms and their instruments one clause each."
        ),
        example="The robot has three arms. Two carry grippers, the other one a camera.",
        fixed_example=(
            "The robot has three arms. The first and second arms carry grippers. The third arm carries a camera."
        ),
    ),
    Rule(
        id="unknown-condition",
        severity="warning",
        message="{found}",
        explanation=(
            "The planner knows a fixed set of conditions (close to, on, visible, reached, held). A "
            "condition outside that set compiles but can never be read from the world, so the rule "
            "that depends on it never fires."
        ),
        example="If the ring is shiny, the first arm reaches it.",
        fixed_example="If the ring is close to the first arm, the first arm reaches it.",
    ),
    Rule(
        id="vague-condition",
        severity="warning",
        message='"{found}" names no state of the scene that the robot can observe; say what must hold, e.g. "if the ring is on a peg"',
        explanation=(
            'A condition says which state of the scene decides the branch: "if the ring is on a '
            'peg", "in case the point is out of reach". "If needed", "if possible", "if unsuccessful" '
            'or "when ready" name no thing and no state, so the planner cannot read them from the '
            "world and the step that depends on them never runs."
        ),
        example="If needed, the second arm grasps the tissue.",
        fixed_example="If the first arm cannot reach the point, the second arm grasps the tissue.",
    ),
    Rule(
        id="planner",
        severity="warning",
        message="{found}",
        explanation=(
            "The sentence is valid language, but the planner of the chosen task cannot use its "
            "template: an action it does not know for this task, an arm the scenario lacks, or a "
            'construction it cannot execute (alternative actions joined by "or").'
        ),
        example="If the ring is on a peg, the gripper paints the ring.",
        fixed_example="If the ring is on a peg, the gripper extracts the ring.",
    ),
    Rule(
        id="repeat-count",
        severity="warning",
        message='"{found}": templates have no counter; a repeat goes on until a condition',
        explanation=(
            "A loop's template is `repeat(procedure) U condition` and a step's is one action: neither "
            'counts, so "twice" or "three times" is dropped (the procedure repeats until its goal, the '
            "step is done once). Say what has to hold for the repeats to stop."
        ),
        example="The procedure is repeated three times.",
        fixed_example="The procedure is repeated until all rings are on their pegs.",
    ),
    Rule(
        id="partial-repeat",
        severity="warning",
        message='"{found}": a repeat starts the whole procedure again, not only some of its steps',
        explanation=(
            "A repeat restarts the procedure from its first step: templates have no step numbers, so "
            '"steps 2 to 5", "the last two steps" and the like are read as the whole procedure, and so is '
            'a jump ("go back to step 2"). To repeat some steps only, make them the whole procedure and '
            "describe what comes before them in the scene."
        ),
        example="Steps 2 to 5 are repeated until the kidney is visible.",
        fixed_example="The procedure is repeated until the kidney is visible.",
    ),
    Rule(
        id="quantity",
        severity="warning",
        message=(
            '"{found}" is not in the template: a step has no quantities; give the limit as a condition '
            'the planner can read ("until ... is reached")'
        ),
        explanation=(
            "A template says what is done, not how far, how long or how hard: the language has no "
            'numbers with units ("by 2 cm", "for 5 seconds", "at 30 degrees"), and the analysis '
            "drops them. Give the limit as a condition the planner can read from the world, or leave "
            "the amount to the scenario."
        ),
        example="The gripper lifts the tissue by 2 cm.",
        fixed_example="The gripper lifts the tissue until the maximum height is reached.",
    ),
    Rule(
        id="analysis-error",
        severity="error",
        message="this sentence could not be analysed ({error}); its actions are missing: please report it",
        explanation=(
            "The analysis of one sentence failed inside automate. The rest of the document is "
            "analysed as usual, but this sentence has no actions or templates until the fault is "
            "fixed; rewording it usually works around it. This is a bug in automate, not in the text."
        ),
        example="(any sentence that trips an internal error)",
        fixed_example="(the same sentence, reworded)",
    ),
    Rule(
        id="missing-verb",
        severity="warning",
        message='"{found}" has no verb; write "{fix}"',
        explanation=(
            'A condition, or the end of a loop, is a clause with its verb: "until the ROI is '
            'visible", "if the ring is on a peg". Written as a note ("until ROI visible", "if ring on '
            'peg"), the analysis reads it with "is", but the text says less than it means and the '
            "other rules cannot check it."
        ),
        example="The first arm lifts the tissue until the ROI visible.",
        fixed_example="The first arm lifts the tissue until the ROI is visible.",
        rewrite="the state with its verb",
    ),
    Rule(
        id="spelling",
        severity="info",
        message='"{found}" looks like a typo; write "{fix}"',
        explanation=(
            'A misspelt word the domain profile knows ("teh", "fisrt", "gripepr"), or an action verb '
            'spelt wrong ("identifes": no word WordNet knows, one letter from a verb of the profile). The '
            "analysis reads it as meant, but the text is clearer spelt right."
        ),
        example="The fisrt arm grasps teh ring.",
        fixed_example="The first arm grasps the ring.",
        rewrite="the word spelt right",
    ),
    Rule(
        id="remark",
        severity="info",
        message='"{label}" makes this a remark for the reader, not a step: {what} is not extracted',
        explanation=(
            'A sentence that opens with "Note:", "Caution:", "Tip:" or the like is a remark: it says '
            "something to the reader, and no action or template is taken from it. When the remark "
            "holds an action the robot is meant to do, drop the label to make it a step."
        ),
        example="Tip: the second arm waits at the home position.",
        fixed_example="The second arm waits at the home position.",
    ),
    Rule(
        id="scene-action",
        severity="info",
        message='"{label}" makes this a description of the scene, not a step: "{verb}" is not extracted',
        explanation=(
            'A paragraph that opens with "Scene:", "Task description:", "Environment:" or the like '
            "describes the scene, up to its end or the next label: no action or template is taken from "
            "it. When a sentence there is a step the robot is meant to do, move it to the procedure."
        ),
        example="Scene: three rings lie on the left pegs. Each ring goes to the peg of its colour.",
        fixed_example="Scene: three rings lie on the left pegs, and each has a peg of its colour.",
    ),
    Rule(
        id="long-sentence",
        severity="info",
        message="this sentence has {words} words; {what}",
        explanation=(
            "Very long sentences are hard to read and slow to analyse. Beyond a limit the checker "
            "looks only at the beginning of the sentence: split it into steps."
        ),
        example="The gripper grasps the ring and lifts it and moves it and ... (hundreds of words).",
        fixed_example="The gripper grasps the ring. Then, the gripper lifts it.",
    ),
)

CATALOGUE: dict[str, Rule] = {r.id: r for r in _RULES}
