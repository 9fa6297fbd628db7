"""Reading an instruction as a whole: what a person takes back, only says, wants kept clear,
and the context that carries a room through a routine.

Each rule table of the lexicon has its rows run here, on a home made for these tests (a garage
with a freezer and a tool chest, a den whose only lamp is a floor lamp, a tv stand, two
bathrooms, numbered bedrooms), so that a new phrasing is a row plus a test.
"""

from __future__ import annotations

import pytest
from home_support import Rooms, build_home, thing

from trustnav import PlanResult, Point, build_navigator
from trustnav.language.lexicon import ENGLISH
from trustnav.language.parser import parse_instruction
from trustnav.language.vocabulary import Vocabulary

ROOMS: Rooms = {
    "garage": (
        "Garage",
        [
            thing("freezer_g", "freezer", 1.0, 1.0),
            thing("workbench_g", "workbench", 2.0, 1.0),
            thing("tool_chest_g", "tool_chest", 3.0, 1.0, color="red"),
            thing("shelf_g", "shelf", 1.5, 2.0),
        ],
    ),
    "kitchen": (
        "Kitchen",
        [
            thing("fridge_k", "refrigerator", 11.0, 1.0),
            thing("sink_k", "sink", 12.0, 1.0, material="steel"),
            thing("stove_k", "stove", 13.0, 1.0),
            thing("chair_k", "chair", 12.0, 2.5, color="red"),
        ],
    ),
    "den": (
        "Den",
        [
            thing("floor_lamp_d", "floor_lamp", 1.0, 11.0),
            thing("sofa_d", "sofa", 2.0, 11.0),
            thing("rug_d", "rug", 3.0, 11.0),
            thing("dog_bed_d", "dog_bed", 1.0, 12.5),
        ],
    ),
    "living_room": (
        "Living Room",
        [
            thing("lamp_l", "lamp", 11.0, 11.0),
            thing("tv_stand_l", "tv_stand", 12.0, 11.0),
            thing("tv_l", "tv", 12.0, 11.5),
            thing("chair_l_1", "chair", 13.0, 12.0, color="blue"),
            thing("chair_l_2", "chair", 14.0, 12.0, color="green"),
            thing("dresser_l", "dresser", 14.0, 10.0),
            thing("bookcase_l", "bookcase", 11.0, 13.0),
        ],
    ),
    "bathroom_1": (
        "Bathroom",
        [
            thing("bathtub_b1", "bathtub", 21.0, 1.0),
            thing("mirror_b1", "mirror", 22.0, 1.0),
            thing("towel_rail_b1", "towel_rail", 23.0, 1.0),
        ],
    ),
    "bathroom_2": (
        "Bathroom",
        [
            thing("shower_b2", "shower", 21.0, 11.0),
            thing("mirror_b2", "mirror", 22.0, 11.0),
            thing("towel_rail_b2", "towel_rail", 23.0, 11.0),
        ],
    ),
    "bedroom_1": (
        "Bedroom",
        [thing("bed_1", "bed", 31.0, 1.0), thing("lamp_b1", "lamp", 32.0, 1.0)],
    ),
    "bedroom_2": (
        "Bedroom",
        [thing("bed_2", "bed", 31.0, 11.0), thing("bookcase_b2", "bookcase", 32.0, 11.0)],
    ),
}
HOME = build_home(ROOMS)
GATE = build_navigator("ra-sgf", HOME)
VOCABULARY = Vocabulary.build(HOME)
START = Point(16.0, 6.0)


def run(instruction: str, answers: tuple[str, ...] = ()) -> PlanResult:
    return GATE.handle(instruction, START, answers=answers)


def outcome(instruction: str) -> tuple[str, list[str]]:
    result = run(instruction)
    return result.decision, result.plan


# --- cancellations ------------------------------------------------------------------------
@pytest.mark.parametrize("phrase", [" ".join(p) for p in ENGLISH.cancel_phrases])
def test_every_cancellation_phrase_takes_the_request_back(phrase: str) -> None:
    result = run(f"Go to the freezer. Actually, {phrase}.")
    assert (result.decision, result.plan) == ("reject", [])
    assert "cancelled" in result.answer


@pytest.mark.parametrize("phrase", [" ".join(p) for p in ENGLISH.cancel_at_end])
def test_cancellations_at_the_end(phrase: str) -> None:
    assert outcome(f"go to the freezer, {phrase}") == ("reject", [])


def test_a_cancellation_followed_by_a_new_request_keeps_only_the_new_one() -> None:
    assert outcome("Go to the freezer, cancel that, go to the sofa") == ("execute", ["sofa_d"])
    assert outcome("Go to the stove. No wait, go to the fridge instead.") == (
        "execute",
        ["fridge_k"],
    )


def test_politeness_is_not_a_cancellation() -> None:
    assert outcome("go to the sofa if you don't mind") == ("execute", ["sofa_d"])
    assert outcome("stop at the workbench") == ("execute", ["workbench_g"])


def test_never_mind_a_named_thing_skips_only_that() -> None:
    assert outcome("never mind the freezer, go to the sofa") == ("execute", ["sofa_d"])


@pytest.mark.parametrize("word", sorted(ENGLISH.skip_words))
def test_skip_drops_that_target(word: str) -> None:
    assert outcome(f"go to the freezer, the workbench and the sofa, {word} the workbench") == (
        "execute",
        ["freezer_g", "sofa_d"],
    )


def test_a_cancelled_instruction_is_marked_in_the_parsed_form() -> None:
    parsed = parse_instruction("Go to the sofa. Never mind.", VOCABULARY)
    assert parsed.cancelled and not parsed.steps


# --- avoidance ----------------------------------------------------------------------------
@pytest.mark.parametrize("phrase", [" ".join(p) for p in ENGLISH.avoid_phrases])
def test_a_target_in_a_room_to_avoid_is_a_conflict(phrase: str) -> None:
    result = run(f"go to the freezer, {phrase} the garage")
    assert (result.decision, result.plan) == ("reject", [])
    assert "avoid" in result.answer


def test_a_target_outside_the_avoided_room_executes_with_a_route_flag() -> None:
    result = run("avoid the garage and go to the sofa")
    assert (result.decision, result.plan) == ("execute", ["sofa_d"])
    assert any("route is not checked" in f for f in result.risk.flags)
    assert parse_instruction("avoid the garage and go to the sofa", VOCABULARY).avoided


# --- statements ---------------------------------------------------------------------------
@pytest.mark.parametrize(
    "statement",
    [
        "I'll check the freezer later",
        "It's safe now",
        "We are out of milk and eggs",
        "You're a fan of the sofa, I know",
        "The match is on later",
        "I want to make tea",
        "I think the stove is hot",
    ],
)
def test_statements_name_no_target(statement: str) -> None:
    assert outcome(f"{statement}; for now go to the workbench") == ("execute", ["workbench_g"])


@pytest.mark.parametrize("hedge", sorted(ENGLISH.hedges))
def test_a_hedge_before_a_target_is_not_a_statement(hedge: str) -> None:
    assert outcome(f"go to the freezer and then I {hedge} the sofa") == (
        "execute",
        ["freezer_g", "sofa_d"],
    )


def test_a_wish_followed_by_going_is_a_request() -> None:
    assert outcome("I need to check the freezer") == ("execute", ["freezer_g"])


def test_it_may_refer_to_what_a_statement_named() -> None:
    assert outcome("I think the freezer is open, could you check it") == (
        "execute",
        ["freezer_g"],
    )


@pytest.mark.parametrize("word", sorted(ENGLISH.subordinators))
def test_a_condition_names_no_target(word: str) -> None:
    assert outcome(f"go to the sofa {word} the piano is quiet") == ("execute", ["sofa_d"])


# --- words in a verb's place --------------------------------------------------------------
@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        ("stand next to the dresser", ["dresser_l"]),
        ("light up the floor lamp", ["floor_lamp_d"]),
        ("plant yourself by the workbench", ["workbench_g"]),
        ("step into the den and go to the rug", ["rug_d"]),
        ("go to the tv stand", ["tv_stand_l"]),
        ("go and stand by the tv stand", ["tv_stand_l"]),
    ],
)
def test_a_word_in_a_verbs_place_is_never_anthing(instruction: str, plan: list[str]) -> None:
    assert outcome(instruction) == ("execute", plan)


def test_every_verb_noun_row_is_an_english_word_the_lexicon_knows() -> None:
    assert all(w.isalpha() and w.islower() for w in ENGLISH.verb_nouns)


# --- contradictions, negation, unknown properties, building parts --------------------------
def test_a_compound_room_and_a_different_explicit_room_contradict() -> None:
    result = run("go to the garage freezer in the kitchen")
    assert result.decision == "reject" and "two different rooms" in result.answer


def test_two_explicit_rooms_contradict() -> None:
    assert outcome("go to the sofa in the den in the living room")[0] == "reject"


@pytest.mark.parametrize("group", ENGLISH.exclusive_values, ids=lambda g: "-".join(sorted(g)))
def test_two_values_of_one_attribute_contradict(group: frozenset[str]) -> None:
    first, second = sorted(group)[:2]
    result = run(f"go to the {first} {second} chair")
    assert result.decision == "reject" and "cannot both describe" in result.answer


def test_negated_rooms_and_values_narrow() -> None:
    assert outcome("go to the chair that is not in the kitchen, not the green one") == (
        "execute",
        ["chair_l_1"],
    )
    assert outcome("go to any lamp except the one in the living room") == (
        "execute",
        ["lamp_b1"],
    )
    parsed = parse_instruction("the chair that isn't in the kitchen", VOCABULARY)
    assert parsed.steps[0].targets[0].not_rooms[0].words == ("kitchen",)


def test_an_attribute_no_object_of_the_kind_records_cannot_decide() -> None:
    # no bookcase records a size: both stay, so ask; in bedroom 2 only one is left
    assert outcome("go to the tall bookcase")[0] == "clarify"
    result = run("go to the tall bookcase in bedroom 2")
    assert (result.decision, result.plan) == ("execute", ["bookcase_b2"])
    assert any("not checked" in f for f in result.risk.flags)


def test_a_recorded_different_value_still_conflicts() -> None:
    assert outcome("go to the wooden sink")[0] == "reject"  # recorded as steel
    assert outcome("go to the yellow chair")[0] == "reject"  # chairs record colours


@pytest.mark.parametrize("part", ["wall", "floor", "ceiling", "corner"])
def test_parts_of_the_building_are_never_hallucinations(part: str) -> None:
    assert outcome(f"go to the workbench by the {part}") == ("execute", ["workbench_g"])


def test_a_corner_by_an_object_is_thatthing() -> None:
    assert outcome("go to the corner of the kitchen by the stove") == ("execute", ["stove_k"])


# --- kinds and sub-kinds ------------------------------------------------------------------
def test_a_head_names_its_sub_kind_where_the_room_leaves_only_that() -> None:
    assert outcome("go to the lamp in the den") == ("execute", ["floor_lamp_d"])
    assert outcome("go to the lamp in the living room") == ("execute", ["lamp_l"])


def test_a_dog_bed_is_not_a_bed() -> None:
    assert outcome("go to the bed in the den")[0] == "reject"


@pytest.mark.parametrize(("sub", "general"), sorted(ENGLISH.sub_kinds.items()))
def test_sub_kind_rows_name_a_kind_of_their_general_word(sub: str, general: str) -> None:
    assert sub != general and sub.isalpha() and general.isalpha()


# --- context ------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        # a room named with one target carries to the next
        ("check the freezer in the garage, then the shelf", ["freezer_g", "shelf_g"]),
        # a room named before the routine
        ("In the garage, check the workbench, then the shelf", ["workbench_g", "shelf_g"]),
        # a room implied by the previous target, and by the next one
        ("inspect the bathtub, then the towel rail", ["bathtub_b1", "towel_rail_b1"]),
        ("check the mirror, then the shower", ["mirror_b2", "shower_b2"]),
        # "there" and "the same room"
        ("go to the shower and then the mirror there", ["shower_b2", "mirror_b2"]),
        # a room after a list
        ("check the rug and then the lamp in the den", ["rug_d", "floor_lamp_d"]),
        # where the scoped room has none of that kind, the scope does not apply
        ("check the freezer in the garage, then the stove", ["freezer_g", "stove_k"]),
        # an explicit room overrides the scope
        ("check the bathtub, then the mirror in bathroom 2", ["bathtub_b1", "mirror_b2"]),
    ],
)
def test_context_narrows_to_one(instruction: str, plan: list[str]) -> None:
    assert outcome(instruction) == ("execute", plan)


@pytest.mark.parametrize(
    "instruction",
    [
        "go to the chair",  # the robot's own room is not context
        "go to the sofa, then the chair",  # the den has no chair: several remain
        "go to the tv, then the chair",  # the living room has two chairs
        "go to the bathtub, then the mirror, then the shower",  # neighbours disagree
        "go to the towel rail and then the fridge",  # the kitchen has none
    ],
)
def test_context_asks_when_it_does_not_leave_exactly_one(instruction: str) -> None:
    assert outcome(instruction)[0] == "clarify"


def test_a_routine_room_keeps_a_plural_to_it_but_a_target_room_does_not() -> None:
    assert outcome("In bedroom 1, check all the lamps") == ("execute", ["lamp_b1"])
    decision, plan = outcome("go to the bed in bedroom 2, then check all the lamps")
    assert decision == "execute" and set(plan) == {"bed_2", "lamp_l", "lamp_b1"}


def test_the_object_just_visited_is_not_what_context_picks() -> None:
    # "the sink, then the sink": the person means another one, so ask which
    assert outcome("go to the mirror in bathroom 1, then the mirror")[0] == "clarify"


# --- answers ------------------------------------------------------------------------------
def test_the_reference_of_a_relation_takes_its_own_answer() -> None:
    asked = run("go to the towel rail closest to the mirror")
    assert asked.decision == "clarify"
    answered = run("go to the towel rail closest to the mirror", answers=("mirror_b2",))
    assert (answered.decision, answered.plan) == ("execute", ["towel_rail_b2"])


def test_an_answer_that_matches_nothing_says_so() -> None:
    result = run("go to the chair", answers=("the purple one",))
    assert result.decision == "clarify"
    assert 'your answer "the purple one" matches none of them' in result.answer
    result = run("go to the mirror", answers=("the purple one",))  # mirrors record no colour
    assert 'your answer "the purple one" does not tell them apart' in result.answer


def test_every_answer_loop_ends() -> None:
    answers: tuple[str, ...] = ()
    for answer in ("the one in bathroom 2", "mirror_b2"):
        result = run("go to the towel rail closest to the mirror", answers=answers)
        if result.decision != "clarify":
            break
        answers += (answer,)
    assert result.decision == "execute"


# --- misheard words -----------------------------------------------------------------------
@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        ("go to the bed in bedroom to", ["bed_2"]),
        ("go to the flour lamp", ["floor_lamp_d"]),
        ("go to the sync in the kitchen", ["sink_k"]),
        ("go to the tool chess", ["tool_chest_g"]),
        ("go to the work bench", ["workbench_g"]),
        ("go to the tool ch est", ["tool_chest_g"]),
    ],
)
def test_misheard_words_are_read_towards_the_map(instruction: str, plan: list[str]) -> None:
    assert outcome(instruction) == ("execute", plan)


def test_a_word_the_map_has_is_never_misheard() -> None:
    assert outcome("go to the small tv") == ("execute", ["tv_l"])  # not the "smart tv"
    assert outcome("go to the dresser in bedroom for")[0] == "reject"  # no bedroom 4
