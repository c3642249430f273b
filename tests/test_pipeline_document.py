"""Segmentation keeps exact offsets whatever the white space, and only ends sentences where it should."""

import random

from core.document import described, paragraphs, segment


def check_offsets(text: str) -> None:
    paras, sents = segment(text)
    for p in paras:
        assert text[p.start : p.end].strip() == text[p.start : p.end]
    for s in sents:
        assert text[s.start : s.end] == s.text
        assert s.text == s.text.strip() and s.text


def test_two_paragraphs_and_sentences_with_offsets() -> None:
    text = "The robot has three arms.  The first arm holds a gripper.\n\nThen,\tthe arm lifts it. It stops."
    paras, sents = segment(text)
    assert [(p.start, p.end) for p in paras] == [(0, 57), (59, len(text))]
    assert [s.text for s in sents] == [
        "The robot has three arms.",
        "The first arm holds a gripper.",
        "Then,\tthe arm lifts it.",
        "It stops.",
    ]
    assert [s.paragraph for s in sents] == [0, 0, 1, 1]
    assert [s.index for s in sents] == [0, 1, 2, 3]
    check_offsets(text)


def test_abbreviations_decimals_and_semicolons_do_not_end_sentences() -> None:
    text = "Move the tool 1.5 mm toward the peg, e.g. the red one (see Fig. 2); otherwise, stop. Then open it."
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "Move the tool 1.5 mm toward the peg, e.g. the red one (see Fig. 2); otherwise, stop.",
        "Then open it.",
    ]


def test_a_unit_or_etc_before_a_capital_ends_the_sentence() -> None:
    # "by 2 cm. The second arm ..." was one sentence, so the second step was lost in the first
    text = "The first arm lifts it by 2 cm. The second arm holds it approx. 2 cm. higher, the peg etc. Then it stops."
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "The first arm lifts it by 2 cm.",
        "The second arm holds it approx. 2 cm. higher, the peg etc.",
        "Then it stops.",
    ]
    check_offsets(text)


def test_blank_lines_with_spaces_separate_paragraphs_single_newlines_do_not() -> None:
    text = "  The robot has\ntwo arms.\n   \n\t\nThe first arm grasps the ring!\nIs it held? Yes."
    paras = paragraphs(text)
    assert len(paras) == 2
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "The robot has\ntwo arms.",
        "The first arm grasps the ring!",
        "Is it held?",
        "Yes.",
    ]
    check_offsets(text)


def test_text_without_final_period_and_empty_text() -> None:
    assert segment("") == ([], [])
    assert segment(" \n\n \n") == ([], [])
    _, sents = segment("The first arm grasps the ring")
    assert [s.text for s in sents] == ["The first arm grasps the ring"]


def test_quotes_and_brackets_after_the_period_stay_in_the_sentence() -> None:
    _, sents = segment('The camera says "done." Then the arm (the first.) moves.')
    assert [s.text for s in sents] == ['The camera says "done."', "Then the arm (the first.)", "moves."]


def test_random_white_space_keeps_exact_offsets() -> None:
    rng = random.Random(7)
    words = ["The", "first", "arm", "grasps", "the", "ring", "e.g.", "1.5", "mL", "then;", "it", "Fig."]
    gaps = [" ", "  ", "\t", " \t ", "\n", "   "]
    for _ in range(300):
        parts: list[str] = []
        for _s in range(rng.randint(1, 6)):
            n = rng.randint(1, 8)
            sent = "".join(rng.choice(words) + rng.choice(gaps) for _ in range(n)).rstrip() + rng.choice(
                [".", "!", "?", ""]
            )
            parts.append(sent)
            parts.append(rng.choice(gaps + ["\n\n", "\n \n", "\n\t\n\n"]))
        text = rng.choice(["", " ", "\n"]) + "".join(parts)
        check_offsets(text)
        _, sents = segment(text)
        joined = "".join(text[s.start : s.end] for s in sents)
        assert "".join(joined.split()) == "".join(text.split())


def test_crlf_text_still_splits_paragraphs_with_exact_offsets() -> None:
    text = "The robot has two arms.\r\n\r\nThe first arm grasps the ring.\r\nThen it lifts it.\r\n"
    paras, sents = segment(text)
    assert len(paras) == 2
    assert [s.text for s in sents] == ["The robot has two arms.", "The first arm grasps the ring.", "Then it lifts it."]
    check_offsets(text)


def test_list_markers_open_items_and_are_not_sentences() -> None:
    text = (
        "The camera finds the marker:\n"
        "1. The first arm grasps the sample.\n"
        "2) The first arm lifts it\n"
        "  (c) the second arm holds the tray\n"
        "iv. It stops.\n"
        "- Then, the arm opens.\n"
        "• Done."
    )
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "The camera finds the marker:",
        "The first arm grasps the sample.",
        "The first arm lifts it",  # an item ends where the next begins, period or not
        "the second arm holds the tray",
        "It stops.",
        "Then, the arm opens.",
        "Done.",
    ]
    check_offsets(text)
    # a number that is not a list marker stays where it is
    _, sents = segment("The arm moves 2. Then it opens 1.5 mm.\n3 rings lie on the board.")
    assert [s.text for s in sents] == ["The arm moves 2.", "Then it opens 1.5 mm.\n3 rings lie on the board."]


def test_a_step_label_is_a_marker() -> None:
    # "Step 2:" had stayed in the sentence, and the parser read the step under it as a scene
    text = "Step 1: The camera finds the ring.\nstep 2. The arm grasps it\nStep 3) It lifts it.\nStep 4 is optional."
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "The camera finds the ring.",
        "The arm grasps it",
        "It lifts it.",
        "Step 4 is optional.",
    ]
    check_offsets(text)


def test_a_number_that_opens_a_line_of_wrapped_prose_is_not_an_item() -> None:
    text = "The first arm reaches peg number\n3. Then, it places the ring on the peg."
    _, sents = segment(text)
    assert [s.text for s in sents] == ["The first arm reaches peg number\n3.", "Then, it places the ring on the peg."]
    # but a list after a heading, and every item once a list has begun, are items
    text = "Steps\n1. The arm grasps the ring\n2. It lifts the ring\nabove the board\n3. It opens."
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "Steps",
        "The arm grasps the ring",
        "It lifts the ring\nabove the board",
        "It opens.",
    ]
    # after a line that ends a sentence, any number opens an item
    _, sents = segment("The arm grasps the ring.\n4. It lifts it.")
    assert [s.text for s in sents] == ["The arm grasps the ring.", "It lifts it."]
    check_offsets(text)


def test_a_step_per_line_without_periods_and_a_heading_are_sentences_of_their_own() -> None:
    text = "Procedure:\nThe camera identifies a ring\nThen the gripper grasps the ring\r\nThe gripper lifts it\n"
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "Procedure:",
        "The camera identifies a ring",
        "Then the gripper grasps the ring",
        "The gripper lifts it",
    ]
    check_offsets(text)
    # hard-wrapped prose goes on: the line ends in a word that leaves the sentence open, or the
    # next line does not open with a capitalised word (a name such as "PSM2", a number)
    for text in (
        "The catheter is secured with a\nBabcock clamp.",
        "The ring is handed to the\nSecond arm.",
        "The ring is handed over\nPSM2 takes it.",
        "The arm moves the ring\nabove the board.",
        "The arm opens 1.5 mm\n3 rings lie on the board.",
    ):
        assert [s.text for s in segment(text)[1]] == [text]


def test_a_rule_line_under_a_heading_is_no_sentence_and_ends_the_one_before() -> None:
    # "Setup\n-----\nThe robot is a dVRK." was one sentence, "Setup ----- The robot is a dVRK."
    text = "Setup\n-----\nThe robot is a dVRK. PSM1 holds a grasper.\n\nTask\n====\nThe ECM finds the ring.\n* * *\nPSM1 grasps it."
    paras, sents = segment(text)
    assert [(s.paragraph, s.text) for s in sents] == [
        (0, "Setup"),
        (0, "The robot is a dVRK."),
        (0, "PSM1 holds a grasper."),
        (1, "Task"),
        (1, "The ECM finds the ring."),
        (1, "PSM1 grasps it."),
    ]
    check_offsets(text)
    # a bullet is still a bullet, and dashes inside a line are text
    assert [s.text for s in segment("- The arm waits.\n- The camera moves -- slowly.")[1]] == [
        "The arm waits.",
        "The camera moves -- slowly.",
    ]


def test_a_table_row_is_a_sentence_and_step_dash_labels_are_markers() -> None:
    # a table was one sentence, and "Step 1 — The camera ..." kept its label in the sentence
    text = "| Arm | Instrument |\n|-----|:---------:|\n| Arm 1 | Gripper |\n| Arm 3 | Camera |"
    assert [s.text for s in segment(text)[1]] == ["| Arm | Instrument |", "| Arm 1 | Gripper |", "| Arm 3 | Camera |"]
    check_offsets(text)
    text = "Step 1 — The camera finds a ring.\nStep 2 – The first arm grasps it.\nStep 3 - It waits."
    assert [s.text for s in segment(text)[1]] == ["The camera finds a ring.", "The first arm grasps it.", "It waits."]


def test_sub_item_markers_open_items() -> None:
    # "2a." and "2.1." had been sentences of their own ("2b."), or the end of the step before
    text = "2. Reach the ring:\n   2a. If it is close, the first arm reaches it.\n   2b. Otherwise, the second arm does.\n2.1. Lift it."
    _, sents = segment(text)
    assert [s.text for s in sents] == [
        "Reach the ring:",
        "If it is close, the first arm reaches it.",
        "Otherwise, the second arm does.",
        "Lift it.",
    ]
    check_offsets(text)


def test_a_label_alone_on_its_line_covers_its_paragraph() -> None:
    # "Task" with no colon had covered nothing, so the goal under it was read as a step
    _, sents = segment("Task\nFour rings sit on the board.\n\nSteps\nThe camera finds a ring.")
    assert sorted(described(sents, frozenset({"task"}), frozenset())) == [0, 1]
    # a short line that is no label does not end the description it is in
    _, sents = segment("Scene: the rings lie on the board.\nFour rings\nThe pegs are grey.")
    assert sorted(described(sents, frozenset({"scene"}), frozenset())) == [0, 1, 2]
