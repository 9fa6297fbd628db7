"""Ordering: the order of the plan on the bundled home (start 0.2, 4.0); what each cue is read
into (a constraint); how the solver turns constraints into steps; and contradictions."""

from __future__ import annotations

import pytest

from trustnav import build_navigator, open_map
from trustnav.language.model import Mention, OrderContradiction
from trustnav.language.ordering import (
    Anchored,
    Before,
    Constraint,
    First,
    Last,
    OrderConflict,
    Unordered,
    solve,
)
from trustnav.language.parser import parse_instruction, read_order
from trustnav.language.vocabulary import Vocabulary

HOME = build_navigator("ra-sgf", open_map())


@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        # as named
        ("Go to the bathtub and the sofa", ["bathtub_bt_1", "sofa_lr_1"]),
        ("Go to the bathtub, the tv and the sofa", ["bathtub_bt_1", "tv_lr_1", "sofa_lr_1"]),
        ("Visit the sofa and then inspect the refrigerator.", ["sofa_lr_1", "refrigerator_k_1"]),
        (
            "go to the printer. then the toilet. finally the sofa",
            ["printer_of_1", "toilet_bt_1", "sofa_lr_1"],
        ),
        ("Go to the oven next the tv", ["oven_k_1", "tv_lr_1"]),
        # moved by cues
        ("Go to the fridge, but first check the oven", ["oven_k_1", "refrigerator_k_1"]),
        ("Go to the bathtub after the toilet", ["toilet_bt_1", "bathtub_bt_1"]),
        ("Go to the fridge after checking the oven", ["oven_k_1", "refrigerator_k_1"]),
        ("Before going to the bed in bedroom 1, check the TV", ["tv_lr_1", "bed_b1_1"]),
        ("After you check the sink in the bathroom, go to the sofa", ["sink_bt_1", "sofa_lr_1"]),
        ("Once you have seen the printer, go to the sofa", ["printer_of_1", "sofa_lr_1"]),
        ("Go to the toilet before the dresser", ["toilet_bt_1", "dresser_b1_1"]),
        (
            "Visit the TV, then the fridge, but before that the sofa",
            ["tv_lr_1", "sofa_lr_1", "refrigerator_k_1"],
        ),
        (
            "Visit the microwave before the oven, but only after the trash can.",
            ["trash_can_k_1", "microwave_k_1", "oven_k_1"],
        ),
        (
            "Check the smoke detector, then the bathtub, and finish at the toilet",
            ["smoke_detector_co_1", "bathtub_bt_1", "toilet_bt_1"],
        ),
        ("Start with the printer, then go to the sofa", ["printer_of_1", "sofa_lr_1"]),
        # sets with no order: nearest-first from where the robot is
        (
            "Go to the toilet, the bathtub and the washing machine in any order",
            ["bathtub_bt_1", "washing_machine_bt_1", "toilet_bt_1"],
        ),
        (
            "Visit the bathtub and the printer, whichever is closer first",
            ["printer_of_1", "bathtub_bt_1"],
        ),
        (
            "Make sure the bathtub and the printer are checked first, then go to the sofa",
            ["printer_of_1", "bathtub_bt_1", "sofa_lr_1"],
        ),
        (
            "Go to the sofa, but make sure the bathtub and the printer are checked first",
            ["printer_of_1", "bathtub_bt_1", "sofa_lr_1"],
        ),
        ("Check all the windows in bedroom 2", ["window_b2_2", "window_b2_1"]),
        ("Visit the tv and the sofa in this order", ["tv_lr_1", "sofa_lr_1"]),
        ("Go to the bathtub last, first the sofa", ["sofa_lr_1", "bathtub_bt_1"]),
        # operator shorthand
        ("sofa -> fridge -> bed in bedroom 2", ["sofa_lr_1", "refrigerator_k_1", "bed_b2_1"]),
        ("sofa > tv > toilet", ["sofa_lr_1", "tv_lr_1", "toilet_bt_1"]),
        ("1. sofa 2. fridge 3. toilet", ["sofa_lr_1", "refrigerator_k_1", "toilet_bt_1"]),
        ("sofa_lr_1 then fridge", ["sofa_lr_1", "refrigerator_k_1"]),
        ("bed (bedroom 2)", ["bed_b2_1"]),
        ("1) bathtub 2) microwave 3) sofa", ["bathtub_bt_1", "microwave_k_1", "sofa_lr_1"]),
        ("sofa but first toilet", ["toilet_bt_1", "sofa_lr_1"]),
        (
            "check the oven, the sofa and the printer, and do the printer first",
            ["printer_of_1", "oven_k_1", "sofa_lr_1"],
        ),
        ("go to the bathtub, then whichever chair is closer", ["bathtub_bt_1", "chair_k_2"]),
        (
            "Go to the printer. But before that, check the bathtub.",
            ["bathtub_bt_1", "printer_of_1"],
        ),
        ("Go to the dresser. But first, the oven.", ["oven_k_1", "dresser_b1_1"]),
        ("go to the sofa; before that the bathtub", ["bathtub_bt_1", "sofa_lr_1"]),
        ("Check the printer. Before doing that, check the sofa.", ["sofa_lr_1", "printer_of_1"]),
        (
            "Prior to visiting the bathtub, please inspect the washing machine.",
            ["washing_machine_bt_1", "bathtub_bt_1"],
        ),
        (
            "Navigate to the microwave, but prior to that, visit the oven.",
            ["oven_k_1", "microwave_k_1"],
        ),
        (
            "Navigate to the coffee machine; however, before that, go to the sink in the kitchen.",
            ["sink_k_1", "coffee_machine_k_1"],
        ),
        # a target named again is an anchor, not a second visit
        (
            "Visit the printer, the tv and the bathtub, but the printer last",
            ["tv_lr_1", "bathtub_bt_1", "printer_of_1"],
        ),
        (
            "Before the bathtub, go to the toilet, and after the bathtub go to the washing machine",
            ["toilet_bt_1", "bathtub_bt_1", "washing_machine_bt_1"],
        ),
        ("Go to the oven, and after the oven the sofa", ["oven_k_1", "sofa_lr_1"]),
        (
            "Go to the tv, the sofa and the fridge. Go to the tv after the fridge.",
            ["sofa_lr_1", "refrigerator_k_1", "tv_lr_1"],
        ),
        (
            "go to the fridge last then the sofa then the bathtub",
            ["sofa_lr_1", "bathtub_bt_1", "refrigerator_k_1"],
        ),
        (
            "go to the bathtub last and the tv first then the sofa",
            ["tv_lr_1", "sofa_lr_1", "bathtub_bt_1"],
        ),
    ],
)
def test_plan_order(instruction: str, plan: list[str]) -> None:
    result = HOME.handle(instruction)
    assert (result.decision, result.plan) == ("execute", plan), result.risk.flags


# --- cue -> constraint: what each ordering cue is read into, before it is solved ---------------

VOCABULARY = Vocabulary.build(open_map())


def described(mentions: list[Mention], constraint: Constraint) -> str:
    """A constraint in words: "the oven < the fridge", "first the oven", "{a, b}"."""
    text = [m.text for m in mentions]
    if isinstance(constraint, Before):
        return f"{text[constraint.earlier]} < {text[constraint.later]}"
    if isinstance(constraint, First):
        return f"first {text[constraint.node]}"
    if isinstance(constraint, Last):
        return f"last {text[constraint.node]}"
    if isinstance(constraint, Unordered):
        inside = "{" + ", ".join(text[n] for n in constraint.nodes) + "}"
        return inside if constraint.choice is None else f"{constraint.choice} one of {inside}"
    side = "after" if constraint.after else "before"
    return f"{', '.join(text[n] for n in constraint.nodes)} right {side} {text[constraint.anchor]}"


@pytest.mark.parametrize(
    ("instruction", "constraints"),
    [
        # in the order said: these cues confirm it and add nothing
        ("Go to the sofa and the tv", []),
        ("Go to the sofa, then the tv", []),
        ("Go to the sofa, next the tv", []),
        ("Go to the sofa. After that, the tv", []),
        ("Go to the sofa, and finally the tv", []),
        ("Go to the toilet before the dresser", []),
        ("sofa -> tv", []),
        # moved by a cue
        ("Go to the fridge, but first check the oven", ["first the oven"]),
        ("Go to the bathtub last, then the sofa", ["last the bathtub"]),
        ("Go to the bathtub after the toilet", ["the toilet < the bathtub"]),
        ("After you check the sink, go to the sofa", ["the sink < the sofa"]),
        ("Visit the TV, then the fridge, but before that the sofa", ["the sofa < the fridge"]),
        (
            "Visit the microwave before the oven, but only after the trash can.",
            ["the trash can < the microwave", "the trash can < the oven"],
        ),
        ("Before going to the bed, check the TV", ["the bed right after the tv"]),
        # no order among them
        (
            "Go to the toilet, the bathtub and the sink in any order",
            ["{the toilet, the bathtub, the sink}"],
        ),
        (
            "Visit the bathtub and the printer, whichever is closer first",
            ["{the bathtub, the printer}"],
        ),
        ("Go to the sofa or the tv", ["ask one of {the sofa, the tv}"]),
        ("Go to the sofa or the tv, whichever is closer", ["any one of {the sofa, the tv}"]),
        # a target named again is an anchor, not a second visit
        ("Visit the printer, the tv and the bathtub, but the printer last", ["last the printer"]),
        ("Go to the oven, and after the oven the sofa", ["the sofa right after the oven"]),
        (
            "Go to the sofa and the tv. Go to the fridge after the sofa.",
            ["the fridge right after the sofa"],
        ),
        (
            "Go to the tv, the sofa and the fridge. Go to the tv after the fridge.",
            ["the tv right after the fridge"],
        ),
        (
            "Before the bathtub, go to the toilet, and after the bathtub go to the sink",
            ["the bathtub right after the toilet", "the sink right after the bathtub"],
        ),
    ],
)
def test_cue_is_read_into_constraints(instruction: str, constraints: list[str]) -> None:
    mentions, order = read_order(instruction, VOCABULARY)
    assert [described(mentions, c) for c in order] == constraints


# --- constraints -> steps: the solver ----------------------------------------------------------

LETTERS = "abcd"


def solved(constraints: list[Constraint]) -> str:
    """The steps for mentions a, b, c, d: "a c b d", a step of several as "[a c]"."""
    steps = solve([Mention(text=x, head=(x,)) for x in LETTERS], constraints)
    words = [" ".join(m.text for m in step.targets) for step in steps]
    return " ".join(w if " " not in w else f"[{w}]" for w in words)


@pytest.mark.parametrize(
    ("constraints", "order"),
    [
        ([], "a b c d"),
        ([Before(3, 0)], "d a b c"),
        ([Before(2, 1)], "a c b d"),
        ([First(2)], "c a b d"),
        ([First(3), First(1)], "b d a c"),
        ([Last(0)], "b c d a"),
        ([Last(2), Last(0)], "b d a c"),
        ([First(1), Last(2)], "b a d c"),
        ([Unordered((0, 2))], "[a c] b d"),
        ([Unordered((1, 3)), Before(3, 0)], "[b d] a c"),
        ([Anchored((3,), 0)], "a d b c"),
        ([Anchored((2, 3), 0)], "a c d b"),
        ([Anchored((0,), 2, after=False)], "b a c d"),
        ([Anchored((3,), 1), Anchored((0,), 3)], "b d a c"),
        # "first" and "last" yield to an explicit order
        ([First(1), Before(3, 1)], "d b a c"),
        ([Last(0), Before(0, 1)], "c d a b"),
    ],
)
def test_constraints_are_solved_into_steps(constraints: list[Constraint], order: str) -> None:
    assert solved(constraints) == order


def test_a_choice_is_one_step_that_keeps_its_choice() -> None:
    steps = solve([Mention(text=x) for x in LETTERS], [Unordered((1, 2), "any")])
    assert [(len(s.targets), s.choice) for s in steps] == [(1, None), (2, "any"), (1, None)]


@pytest.mark.parametrize(
    ("constraints", "kind", "targets"),
    [
        ([Before(0, 1), Before(1, 0)], "each_before", ("a", "b")),
        ([Before(0, 1), Before(1, 2), Before(2, 0)], "each_before", ("a", "b", "c")),
        ([First(2), Last(2)], "first_and_last", ("c",)),
        ([Anchored((1,), 0), Before(1, 0)], "each_before", ("a", "b")),
        ([Anchored((1,), 0), Anchored((1,), 2)], "beside_and_elsewhere", ("b", "c")),
        ([Anchored((1,), 1)], "beside_and_elsewhere", ("b",)),
    ],
)
def test_contradicting_constraints_are_refused_saying_how(
    constraints: list[Constraint], kind: str, targets: tuple[str, ...]
) -> None:
    with pytest.raises(OrderConflict) as raised:
        solve([Mention(text=x) for x in LETTERS], constraints)
    assert raised.value.contradiction == OrderContradiction(kind, targets)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("instruction", "kind", "targets", "reason"),
    [
        (
            "After the sofa, go to the tv. After the tv, go to the sofa.",
            "each_before",
            ("the sofa", "the tv"),
            '"the sofa" and "the tv" are each asked for before the other',
        ),
        (
            "After the sofa, go to the tv. Before the sofa, go to the tv.",
            "each_before",
            ("the sofa", "the tv"),
            '"the sofa" and "the tv" are each asked for before the other',
        ),
        (
            "Go to the sofa after the tv. Go to the tv after the sofa.",
            "each_before",
            ("the sofa", "the tv"),
            '"the sofa" and "the tv" are each asked for before the other',
        ),
        (
            "Before the bathtub, go to the toilet. Before the toilet, go to the bathtub.",
            "beside_and_elsewhere",
            ("the bathtub", "the toilet"),
            '"the bathtub" and "the toilet": one is asked for right next to the other',
        ),
        (
            "Go to the sofa first, then the tv, and the sofa last",
            "first_and_last",
            ("the sofa",),
            '"the sofa" is asked for both first and last',
        ),
    ],
)
def test_contradicting_cues_are_never_executed(
    instruction: str, kind: str, targets: tuple[str, ...], reason: str
) -> None:
    parsed = parse_instruction(instruction, VOCABULARY)
    assert parsed.order_conflict == OrderContradiction(kind, targets)  # type: ignore[arg-type]
    result = HOME.handle(instruction)
    assert (result.decision, result.plan) == ("clarify", [])
    assert any(f"the order contradicts itself: {reason}" in flag for flag in result.risk.flags)
