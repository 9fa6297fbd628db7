"""What is said around a request: statements and questions, things carried or found at a
place, parts of things, times, idioms, corrections. Each table row has its case here, on a
home made for these tests, so that a new phrasing is a row plus a test."""

from __future__ import annotations

import pytest
from home_support import Rooms, build_home, thing

from trustnav import PlanResult, Point, build_navigator
from trustnav.language.lexicon import ENGLISH

ROOMS: Rooms = {
    "garage": (
        "Garage",
        [thing("freezer_g", "freezer", 1.0, 1.0), thing("workbench_g", "workbench", 3.0, 1.0)],
    ),
    "utility": ("Utility Room", [thing("freezer_u", "freezer", 9.0, 1.0)]),
    "kitchen": (
        "Kitchen",
        [
            thing("sink_k", "sink", 12.0, 1.0),
            thing("stove_k", "stove", 13.0, 1.0),
            thing("fridge_k", "refrigerator", 14.0, 1.0),
            thing("chair_k", "chair", 13.0, 2.0),
        ],
    ),
    "living_room": (
        "Living Room",
        [
            thing("sofa_l", "sofa", 11.0, 11.0),
            thing("tv_l", "tv", 12.0, 11.0),
            thing("chair_l_1", "chair", 12.5, 11.5, color="blue"),
            thing("chair_l_2", "chair", 16.0, 13.0, color="green"),
        ],
    ),
    "bathroom_1": ("Bathroom", [thing("mirror_b1", "mirror", 21.0, 1.0)]),
    "bathroom_2": ("Bathroom", [thing("mirror_b2", "mirror", 21.0, 11.0)]),
    "bedroom_1": ("Bedroom", [thing("lamp_b1", "lamp", 31.0, 1.0)]),
    "bedroom_2": ("Bedroom", [thing("lamp_b2", "lamp", 31.0, 11.0)]),
}
HOME = build_home(ROOMS)
GATE = build_navigator("ra-sgf", HOME)
START = Point(10.0, 6.0)


def run(instruction: str) -> PlanResult:
    return GATE.handle(instruction, START)


def outcome(instruction: str) -> tuple[str, list[str]]:
    result = run(instruction)
    return result.decision, result.plan


# --- statements and questions ------------------------------------------------------------
@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        ("The cat sleeps on the sofa, so go and check it.", ["sofa_l"]),
        ("The fridge sometimes doesn't close, so make sure it's shut.", ["fridge_k"]),
        ("My reading glasses might be on the workbench, can you check?", ["workbench_g"]),
        ("I think I left my scarf on the sofa, could you check?", ["sofa_l"]),
        (
            "The plumber will fix the sink tomorrow, so don't worry about that. Check the stove.",
            ["stove_k"],
        ),
        ("The tv has been flickering, keep an eye on it.", ["tv_l"]),
        ("A storm is due. Check the sofa, the guests will do the rest.", ["sofa_l"]),
    ],
)
def test_a_statement_sets_the_scene_and_names_no_target(instruction: str, plan: list[str]) -> None:
    assert outcome(instruction) == ("execute", plan)


@pytest.mark.parametrize("word", sorted(ENGLISH.auxiliaries))
def test_a_modal_after_the_subject_makes_a_statement(word: str) -> None:
    assert outcome(f"My keys {word} be on the workbench, can you check?") == (
        "execute",
        ["workbench_g"],
    )


@pytest.mark.parametrize("word", sorted(ENGLISH.frequency_adverbs))
def test_a_frequency_adverb_after_the_subject_makes_a_statement(word: str) -> None:
    assert outcome(f"The cat {word} sleeps on the sofa, so check it.") == ("execute", ["sofa_l"])


@pytest.mark.parametrize("word", sorted(ENGLISH.irregular_past))
def test_a_past_form_after_the_subject_makes_a_statement(word: str) -> None:
    assert outcome(f"The cat {word} a toy on the sofa, so check it.") == ("execute", ["sofa_l"])


@pytest.mark.parametrize("word", sorted(ENGLISH.participles_of_chores))
def test_a_request_in_the_passive_is_a_request(word: str) -> None:
    assert outcome(f"The stove should be {word}, then the sink.") == (
        "execute",
        ["stove_k", "sink_k"],
    )


@pytest.mark.parametrize("opener", sorted(ENGLISH.question_openers))
def test_a_question_then_a_look_goes_to_what_it_asked_about(opener: str) -> None:
    assert outcome(f"{opener} the stove on? go and see") == ("execute", ["stove_k"])


def test_a_question_about_a_thing_the_home_lacks_is_a_hallucination() -> None:
    assert outcome("is the piano in tune go and check") == ("reject", [])


@pytest.mark.parametrize("verb", sorted(ENGLISH.looking_verbs - {"go"}))
def test_a_look_asked_after_a_statement_goes_to_what_it_named(verb: str) -> None:
    assert outcome(f"The stove is making a noise, please {verb}.") == ("execute", ["stove_k"])


def test_which_question_describes_one_thing() -> None:
    assert outcome("Which chair is closest to the tv? Go to that one.") == (
        "execute",
        ["chair_l_1"],
    )


def test_a_room_named_in_a_statement_is_there() -> None:
    assert outcome(
        "The plumber is coming about the mirror in bathroom 2, so check the mirror in there."
    ) == ("execute", ["mirror_b2"])


@pytest.mark.parametrize("word", sorted(ENGLISH.so_you_asks))
def test_so_you_need_asks(word: str) -> None:
    assert outcome(f"The sink is fine, so you only {word} to check the stove.") == (
        "execute",
        ["stove_k"],
    )


@pytest.mark.parametrize("word", sorted(ENGLISH.wondering))
def test_wondering_if_you_would_asks(word: str) -> None:
    assert outcome(f"i {word} if you'd check on the stove") == ("execute", ["stove_k"])


@pytest.mark.parametrize("verb", sorted(ENGLISH.checking_whether))
def test_checking_whether_names_what_to_check(verb: str) -> None:
    assert outcome(f"{verb} whether the stove is off") == ("execute", ["stove_k"])


# --- things carried, parts, times, idioms --------------------------------------------------
@pytest.mark.parametrize("verb", sorted(ENGLISH.carrying_verbs))
def test_a_thing_carried_to_or_from_a_place_goes_to_the_place(verb: str) -> None:
    assert outcome(f"{verb} the post on the workbench") == ("execute", ["workbench_g"])


def test_a_place_the_home_lacks_is_still_a_hallucination() -> None:
    assert outcome("Hang the coats on the coat rack by the sofa.") == ("reject", [])
    assert outcome("Get the vacuum cleaner out of the garage.") == ("reject", [])


@pytest.mark.parametrize("part", ["drawers", "handle", "door", "lid", "top", "knobs"])
def test_a_part_of_a_thing_names_the_thing(part: str) -> None:
    assert outcome(f"check the {part} of the freezer in the garage") == ("execute", ["freezer_g"])


def test_parts_in_a_thing_the_home_does_not_list_name_the_thing() -> None:
    assert outcome("Run the taps in the sink for a minute.") == ("execute", ["sink_k"])


@pytest.mark.parametrize(
    "when",
    [
        "at dusk",
        "this morning",
        "on tuesday",
        "for a minute",
        "at ten o'clock",
        "tomorrow",
        "this time",
    ],
)
def test_a_time_is_never_a_thing(when: str) -> None:
    assert outcome(f"check the stove {when}") == ("execute", ["stove_k"])


def test_till_last_is_last() -> None:
    assert outcome("Leave the stove till last. First do the sink, then the fridge.") == (
        "execute",
        ["sink_k", "fridge_k", "stove_k"],
    )


@pytest.mark.parametrize(("phrase", "meaning"), sorted(ENGLISH.idioms.items()))
def test_idioms_read_as_one_word(phrase: tuple[str, ...], meaning: str) -> None:
    if meaning:
        linked = phrase[-1] in {"on", "for", "after"}  # "keep an eye on", "have a look at"
        said = f"{' '.join(phrase)} {'' if linked else 'at '}the stove"
        assert outcome(said) == ("execute", ["stove_k"])
    else:
        assert outcome(f"The sink was leaking {' '.join(phrase)}, check it.") == (
            "execute",
            ["sink_k"],
        )


def test_a_purpose_after_a_target_is_a_reason() -> None:
    assert outcome("Run the sink first, then the stove, to clear the air out of the pipes.") == (
        "execute",
        ["sink_k", "stove_k"],
    )
    assert outcome("go to the stove to make grandad a cuppa then the fridge") == (
        "execute",
        ["stove_k", "fridge_k"],
    )


# --- corrections, exclusions, references ---------------------------------------------------
@pytest.mark.parametrize("phrase", [" ".join(p) for p in ENGLISH.correction_phrases])
def test_a_correction_replaces_the_target_just_named(phrase: str) -> None:
    assert outcome(f"go to the workbench, {phrase}, the sofa") == ("execute", ["sofa_l"])


def test_an_exclusion_that_names_nothing_is_asked_about() -> None:
    assert outcome("check all the mirrors except that one")[0] == "clarify"


def test_skip_the_one_in_a_room_narrows_the_set() -> None:
    assert outcome("check all the mirrors but skip the one in bathroom 1") == (
        "execute",
        ["mirror_b2"],
    )


def test_an_anaphor_to_the_set_just_named_adds_no_visit() -> None:
    assert outcome("the mirrors in the bathrooms um check them") == (
        "execute",
        ["mirror_b1", "mirror_b2"],
    )


def test_a_routine_room_narrows_a_superlative() -> None:
    assert outcome("In the living room, check the tv, then the chair farthest from it.") == (
        "execute",
        ["tv_l", "chair_l_2"],
    )


def test_either_of_a_kind_is_the_nearest() -> None:
    assert outcome("Check either freezer.") == ("execute", ["freezer_u"])


def test_the_thing_in_each_room_is_every_rooms_thing() -> None:
    assert outcome("Switch off the lamp in each bedroom, in any order.") == (
        "execute",
        ["lamp_b1", "lamp_b2"],
    )


def test_farthest_first_orders_a_set_from_the_farthest() -> None:
    assert outcome("Visit both chairs in the living room, farthest one first.") == (
        "execute",
        ["chair_l_2", "chair_l_1"],
    )
    assert outcome("Visit both chairs in the living room, nearest one first.") == (
        "execute",
        ["chair_l_1", "chair_l_2"],
    )


def test_rooms_ruled_out_go_on_after_and() -> None:
    assert outcome("Check every chair except the ones in the kitchen and the garage.") == (
        "execute",
        ["chair_l_1", "chair_l_2"],
    )


@pytest.mark.parametrize("state", sorted(ENGLISH.state_words))
def test_an_s_before_a_state_is_is(state: str) -> None:
    assert outcome(f"The floor's {state}, so go to the sofa.") == ("execute", ["sofa_l"])


def test_an_s_before_a_thing_is_of() -> None:
    assert outcome("go to the sofa's cushions") == ("execute", ["sofa_l"])  # a part: the sofa
    assert outcome("go to the sofa's footstool")[0] == "reject"  # a thing this home lacks


def test_a_room_name_of_any_home_is_missing_when_this_home_lacks_it() -> None:
    result = run("Go to the dining area.")
    assert (result.decision, result.plan) == ("reject", [])
    assert "dining area" in result.answer


# --- round 4: lists, shorthand, details, asides ---------------------------------------------
def test_an_item_of_a_numbered_list_can_be_dropped() -> None:
    assert outcome("1) the sink 2) the stove 3) the fridge. Scrap item 3.") == (
        "execute",
        ["sink_k", "stove_k"],
    )
    assert outcome("1) the sink 2) the stove. Scrap item 5.")[0] == "clarify"


def test_lettered_lists_and_shorthand() -> None:
    assert outcome("Items: a) the sink b) the stove") == ("execute", ["sink_k", "stove_k"])
    assert outcome("Check the stove, incl. the sink, approx. 5 mins.") == (
        "execute",
        ["stove_k", "sink_k"],
    )


@pytest.mark.parametrize("detail", ["the seals", "any marks", "the filter", "for limescale"])
def test_a_detail_of_the_thing_named_is_no_target(detail: str) -> None:
    text = (
        f"check the fridge {detail}"
        if detail.startswith("for")
        else (f"Go to the fridge and check {detail}.")
    )
    assert outcome(text) == ("execute", ["fridge_k"])


def test_a_thing_missing_after_a_request_is_still_a_hallucination() -> None:
    assert outcome("Go to the fridge and check the piano.") == ("reject", [])
    assert outcome("Go to the fridge, the piano.") == ("reject", [])


@pytest.mark.parametrize(
    "aside",
    [
        "I left my earrings on it after the party",
        "my husband says he left his drill on it",
        "the kids put something up there",
    ],
)
def test_an_aside_after_a_request_names_no_target(aside: str) -> None:
    assert outcome(f"Go to the sofa, {aside}.") == ("execute", ["sofa_l"])


def test_stop_then_a_statement_cancels() -> None:
    assert outcome("Go check the stove. Stop, I do it myself.") == ("reject", [])
    assert outcome("I forget which one, go to the stove") == ("execute", ["stove_k"])


def test_a_dash_breaks_a_clause() -> None:
    assert outcome(
        "Go to the fridge, and then the sink - the kitchen always smells on Fridays."
    ) == (
        "execute",
        ["fridge_k", "sink_k"],
    )


def test_afterwards_said_as_after() -> None:
    assert outcome("Go to the stove, and after the sink.") == ("execute", ["stove_k", "sink_k"])


def test_one_of_a_set_first() -> None:
    assert outcome("Check the chairs in the living room, the green one first.") == (
        "execute",
        ["chair_l_2", "chair_l_1"],
    )


def test_the_one_nearest_a_thing_is_of_the_kind_named() -> None:
    assert outcome("Go to the chair, the one nearest the tv.") == ("execute", ["chair_l_1"])


def test_it_before_its_target_is_the_target_said() -> None:
    assert outcome("Check the tv, but before that the chair next to it.") == (
        "execute",
        ["chair_l_1", "tv_l"],
    )


def test_in_there_after_a_statement_is_the_room_it_named() -> None:
    assert outcome("It's cold in bathroom 2. Is the mirror in there clean? Go and check.") == (
        "execute",
        ["mirror_b2"],
    )


def test_a_room_said_again_adds_nothing() -> None:
    assert outcome("Go to the lamp in bedroom two, the second bedroom, yes.") == (
        "execute",
        ["lamp_b2"],
    )


def test_a_part_said_with_an_order_cue_is_a_target_of_its_own() -> None:
    assert outcome("First go to the sofa, next the shelf.") == ("reject", [])


@pytest.mark.parametrize("word", sorted(ENGLISH.wh_words))
def test_a_wh_question_names_no_target(word: str) -> None:
    assert outcome(f"{word} did I leave my phone? Check the sofa.") == ("execute", ["sofa_l"])


def test_there_after_a_statement_is_the_room_it_named() -> None:
    assert outcome(
        "The kids were in the garage all morning. Go in there and check the workbench."
    ) == (
        "execute",
        ["workbench_g"],
    )


def test_every_single_one_is_every_one() -> None:
    assert outcome("Check all the mirrors, every single one.") == (
        "execute",
        ["mirror_b1", "mirror_b2"],
    )


def test_what_someone_said_they_would_do_is_an_aside() -> None:
    assert outcome("Go to the sofa, the courier said he'd come around noon.") == (
        "execute",
        ["sofa_l"],
    )


@pytest.mark.parametrize(("texted", "meant"), sorted(ENGLISH.text_speak.items()))
def test_text_speak_reads_as_its_words(texted: str, meant: str) -> None:
    from trustnav.language.text import normalize

    assert normalize(f"go {texted} now").split() == ["go", *meant.split(), "now"]


def test_two_is_to_only_between_a_verb_and_a_noun_phrase() -> None:
    assert outcome("go 2 the sofa b4 the tv") == ("execute", ["sofa_l", "tv_l"])
    assert outcome("go to the lamp in bedroom 2") == ("execute", ["lamp_b2"])


def test_a_label_room_holds_for_the_sets_of_its_sentence() -> None:
    assert outcome("Living room: the tv first, then every chair.") == (
        "execute",
        ["tv_l", "chair_l_1", "chair_l_2"],
    )
