"""Messages as people write them: letters with greetings and sign-offs, asides about the house,
restated sets, self-repairs and the order words around them. Each table row has its case here,
on a home made for these tests, so that a new phrasing is a row plus a test."""

from __future__ import annotations

import pytest
from home_support import Rooms, build_home, thing

from trustnav import Point, build_navigator
from trustnav.language.lexicon import ENGLISH
from trustnav.language.parser import parse_instruction
from trustnav.language.text import normalize, singular, split_words
from trustnav.language.vocabulary import Vocabulary
from trustnav.navigator import Navigator

ROOMS: Rooms = {
    "hallway": (
        "Hallway",
        [
            thing("front_door_h", "front_door", 1.0, 1.0),
            thing("umbrella_stand_h", "umbrella_stand", 2.0, 1.0),
            thing("dog_bed_h", "dog_bed", 3.0, 1.0),
            thing("coat_rack_h", "coat_rack", 4.0, 1.0),
        ],
    ),
    "kitchen": (
        "Kitchen",
        [
            thing("fridge_k", "fridge", 10.0, 1.0),
            thing("oven_k", "oven", 11.0, 1.0),
            thing("kettle_k", "kettle", 12.0, 1.0),
            thing("sink_k", "sink", 13.0, 1.0),
            thing("window_k", "window", 14.0, 1.0),
        ],
    ),
    "utility": (
        "Utility Room",
        [
            thing("freezer_u", "freezer", 20.0, 1.0),
            thing("back_door_u", "back_door", 21.0, 1.0),
            thing("sink_u", "sink", 22.0, 1.0),
        ],
    ),
    "living_room": (
        "Living Room",
        [
            thing("sofa_l", "sofa", 1.0, 10.0, color="grey"),
            thing("armchair_l_1", "armchair", 2.0, 10.0, color="blue"),
            thing("armchair_l_2", "armchair", 3.0, 10.0, color="red"),
            thing("piano_l", "piano", 4.0, 10.0),
            thing("bookshelf_l", "bookshelf", 5.0, 10.0),
            thing("window_l", "window", 6.0, 10.0),
        ],
    ),
    "dining": (
        "Dining Room",
        [
            thing("dining_table_d", "dining_table", 10.0, 10.0),
            thing("chair_d_1", "chair", 9.0, 10.0),
            thing("chair_d_2", "chair", 11.0, 10.0),
            thing("sideboard_d", "sideboard", 12.0, 11.0),
            thing("window_d", "window", 13.0, 10.0),
        ],
    ),
    "kids_room": (
        "Kids Room",
        [thing("desk_lamp_kr", "desk_lamp", 20.0, 10.0), thing("window_kr", "window", 30.0, 30.0)],
    ),
    "bathroom": (
        "Bathroom",
        [
            thing("bathtub_b", "bathtub", 1.0, 20.0),
            thing("toilet_b", "toilet", 2.0, 20.0),
            thing("mirror_b", "mirror", 3.0, 20.0),
            thing("sink_b", "sink", 4.0, 20.0),
        ],
    ),
    "wet_room": (
        "Wet Room",
        [thing("toilet_w", "toilet", 10.0, 20.0), thing("mirror_w", "mirror", 11.0, 20.0)],
    ),
    "bedroom_1": (
        "Bedroom",
        [thing("bed_b1", "bed", 20.0, 20.0, size="double"), thing("lamp_b1", "lamp", 21.0, 20.0)],
    ),
    "bedroom_2": (
        "Bedroom",
        [thing("bed_b2", "bed", 20.0, 25.0, size="single"), thing("lamp_b2", "lamp", 21.0, 25.0)],
    ),
}
HOME = build_home(ROOMS)
GATE = build_navigator("ra-sgf", HOME)
VOCABULARY = Vocabulary.build(HOME)
START = Point(0.0, 0.0)


def outcome(instruction: str) -> tuple[str, list[str]]:
    result = GATE.handle(instruction, START)
    return result.decision, result.plan


# --- letters: greetings, subject lines, sign-offs ------------------------------------------
@pytest.mark.parametrize("closing", ENGLISH.sign_off_closings)
def test_a_sign_off_and_the_name_after_it_name_nothing(closing: str) -> None:
    assert outcome(f"Hi robot, go to the fridge please. {closing.title()}, Priya") == (
        "execute",
        ["fridge_k"],
    )


@pytest.mark.parametrize("closing", ENGLISH.sign_off_closings)
def test_a_sign_off_in_capitals_is_one_too(closing: str) -> None:
    assert outcome(f"go to the fridge please {closing.upper()} Priya") == ("execute", ["fridge_k"])


@pytest.mark.parametrize("name", sorted(ENGLISH.family_words))
def test_a_message_signed_by_family_names_nothing(name: str) -> None:
    assert outcome(f"Could you check the kettle? Love, {name.title()}") == ("execute", ["kettle_k"])


@pytest.mark.parametrize("line", ENGLISH.sign_off_lines)
def test_a_line_the_device_adds_names_nothing(line: str) -> None:
    assert outcome(f"go to the oven pls. {line.capitalize()} phone") == ("execute", ["oven_k"])


def test_a_last_sentence_of_names_alone_is_a_signature() -> None:
    assert outcome("Go to the oven, then the fridge. Priya") == ("execute", ["oven_k", "fridge_k"])


def test_a_word_of_the_map_is_never_taken_for_a_name() -> None:
    assert outcome("Go to the fridge. Sofa.") == ("execute", ["fridge_k", "sofa_l"])


@pytest.mark.parametrize("subject", sorted(ENGLISH.subject_lines))
def test_a_subject_line_says_what_the_message_is_about(subject: str) -> None:
    said = f"{subject.title()}: kettle - it's making a noise again :( could you take a look?"
    assert outcome(said) == ("execute", ["kettle_k"])


def test_a_subject_line_is_no_target_of_its_own() -> None:
    assert outcome("Re: lamps - go to the lamp in bedroom 2 please.") == ("execute", ["lamp_b2"])


@pytest.mark.parametrize("ps", ["P.S.", "PS", "p.s."])
def test_a_postscript_orders_against_what_was_named(ps: str) -> None:
    said = f"Go to the dog bed, then the coat rack. {ps} could you do the umbrella stand before the dog bed?"
    assert outcome(said) == ("execute", ["umbrella_stand_h", "dog_bed_h", "coat_rack_h"])


# --- order words ---------------------------------------------------------------------------
def test_before_any_of_that_is_first() -> None:
    said = "Go to the freezer, and before any of that have a look at the kettle, if you don't mind."
    assert outcome(said) == ("execute", ["kettle_k", "freezer_u"])


@pytest.mark.parametrize(
    ("said", "window"),
    [
        ("Head to whichever window is farthest away.", "window_kr"),
        ("Head to whichever window is closer.", "window_l"),
    ],
)
def test_whichever_takes_the_comparison_said(said: str, window: str) -> None:
    assert outcome(said) == ("execute", [window])


def test_a_list_numbering_orders_its_items() -> None:
    assert outcome("Hi robot: 1) the blue armchair 2) the red one.") == (
        "execute",
        ["armchair_l_1", "armchair_l_2"],
    )


def test_the_only_window_said_is_the_anchor_of_after_the_window() -> None:
    said = "Go to the dining table and then to the window there. The sideboard as well, after the window."
    assert outcome(said) == ("execute", ["dining_table_d", "window_d", "sideboard_d"])


def test_the_front_one_after_the_back_door_is_the_front_door() -> None:
    said = "The front door, and then, you know, the back door. Front one first, I mean."
    assert outcome(said) == ("execute", ["front_door_h", "back_door_u"])


# --- negation of a state or a verb ---------------------------------------------------------
def test_a_state_negated_in_an_aside_rules_nothing_out() -> None:
    said = "Check the toilet in the bathroom, then the mirror, Dad says something's not right in there."
    assert outcome(said) == ("execute", ["toilet_b", "mirror_b"])


def test_a_verb_negated_in_an_aside_rules_nothing_out() -> None:
    said = "Check the oven, Mum left a pie in and I'm not sure she turned it off."
    assert outcome(said) == ("execute", ["oven_k"])


def test_a_dislike_still_rules_out() -> None:
    assert outcome("Go to an armchair, I don't like the red one.") == ("execute", ["armchair_l_1"])


# --- statements and what they name ---------------------------------------------------------
@pytest.mark.parametrize(
    "opener", [" ".join(p) for p in ENGLISH.statement_openers if p[0] == "there"]
)
def test_there_is_a_thing_on_a_place_names_the_place(opener: str) -> None:
    said = f"{opener.capitalize()} a blanket on the sofa, could you go to it?"
    assert outcome(said) == ("execute", ["sofa_l"])


def test_a_statement_after_a_room_names_what_it_is() -> None:
    said = "In the room with the piano there's a bookshelf I think, go to it"
    assert outcome(said) == ("execute", ["bookshelf_l"])


@pytest.mark.parametrize(
    "someone", sorted(ENGLISH.statement_subjects - {"i", "we", "it", "he", "she", "they"})
)
def test_someone_is_a_subject(someone: str) -> None:
    said = f"Go to the bathtub, just to check {someone}'s left the plug in again."
    assert outcome(said) == ("execute", ["bathtub_b"])


@pytest.mark.parametrize("word", sorted(ENGLISH.its_before))
def test_its_before_a_verb_is_it_is(word: str) -> None:
    assert outcome(f"could you go to the sofa please its {word} dark") == ("execute", ["sofa_l"])


def test_parts_of_the_things_named_are_no_targets() -> None:
    assert outcome("Check every armchair, the cushions need plumping.") == (
        "execute",
        ["armchair_l_1", "armchair_l_2"],
    )


@pytest.mark.parametrize("time", sorted(ENGLISH.times_when_bare))
def test_a_bare_time_word_is_a_time(time: str) -> None:
    assert outcome(f"Go to the sofa, she'd like a new book before {time}.") == (
        "execute",
        ["sofa_l"],
    )


def test_a_cancellation_then_what_the_speaker_will_do_cancels() -> None:
    said = "Go to the, um, the toilet, or actually don't, I'll go myself in a minute."
    assert outcome(said)[0] == "reject"


def test_a_cancellation_then_only_references_cancels() -> None:
    said = "Could you check the kettle? Actually never mind, Dad's found them, they were in his pocket."
    assert outcome(said)[0] == "reject"


# --- rooms named by reference or by what they hold -----------------------------------------
def test_a_room_named_first_is_what_in_there_means() -> None:
    assert outcome("Hi! Kids' room - could you go to the lamp in there?") == (
        "execute",
        ["desk_lamp_kr"],
    )


@pytest.mark.parametrize(
    ("said", "plan"),
    [
        ("go to the lamp in the bedroom with the single bed", ["lamp_b2"]),
        ("In the room with the piano, check the window", ["window_l"]),
    ],
)
def test_a_room_named_by_what_it_holds(said: str, plan: list[str]) -> None:
    assert outcome(said) == ("execute", plan)


def test_a_word_for_any_room_is_asked_about() -> None:
    assert outcome("Go to the lamp in my room.")[0] == "clarify"


def test_around_is_near() -> None:
    decision, plan = outcome("check every chair around the dining table")
    assert (decision, sorted(plan)) == ("execute", ["chair_d_1", "chair_d_2"])


# --- sets said again -----------------------------------------------------------------------
@pytest.mark.parametrize(
    "said",
    [
        "check the sinks - all of them, any order",
        "All the sinks, every sink in the house.",
        "Both sinks, no, all three sinks, yes, all the sinks, go to all of them.",
    ],
)
def test_a_set_said_again_is_visited_once(said: str) -> None:
    decision, plan = outcome(said)
    assert (decision, sorted(plan)) == ("execute", ["sink_b", "sink_k", "sink_u"])


def test_both_the_one_and_the_other_is_each_once() -> None:
    decision, plan = outcome(
        "In the living room, check both the armchair and the sofa, in any order."
    )
    assert decision == "clarify"  # two armchairs: which one
    decision, plan = outcome("check both the piano and the sofa, in any order")
    assert (decision, sorted(plan)) == ("execute", ["piano_l", "sofa_l"])


def test_both_with_one_kind_is_still_both() -> None:
    decision, plan = outcome("both toilet please")
    assert (decision, sorted(plan)) == ("execute", ["toilet_b", "toilet_w"])


# --- self-repairs: placeholders, a name found, a word searched for --------------------------
@pytest.mark.parametrize("placeholder", sorted(ENGLISH.placeholders))
def test_a_placeholder_never_named_is_asked_about(placeholder: str) -> None:
    assert outcome(f"Go to the kettle and then the {placeholder}.")[0] == "clarify"


@pytest.mark.parametrize("placeholder", sorted(ENGLISH.placeholders))
def test_the_name_said_after_a_placeholder_takes_its_place(placeholder: str) -> None:
    said = f"The {placeholder} in the kitchen, the kettle I mean, can you pop over to it?"
    assert outcome(said) == ("execute", ["kettle_k"])


def test_a_placeholder_keeps_where_it_was_said_to_be() -> None:
    assert outcome("The whatsit in bedroom 2, the lamp, that's it, go to the lamp.") == (
        "execute",
        ["lamp_b2"],
    )


def test_a_name_said_again_is_one_target() -> None:
    said = "The oven, go to the, what is it, the oven, you know."
    assert outcome(said) == ("execute", ["oven_k"])


def test_two_things_of_a_kind_with_different_rooms_stay_two() -> None:
    assert outcome("go to the lamp in bedroom 1, the lamp in bedroom 2") == (
        "execute",
        ["lamp_b1", "lamp_b2"],
    )


def test_i_mean_after_a_name_replaces_the_one_before() -> None:
    said = "Go to the sofa. Then the blue one, the blue armchair I mean. Then the piano."
    assert outcome(said) == ("execute", ["sofa_l", "armchair_l_1", "piano_l"])


def test_i_mean_before_an_order_word_corrects_the_order() -> None:
    said = "First the bed in bedroom 1, then, I mean after that, the lamp there."
    assert outcome(said) == ("execute", ["bed_b1", "lamp_b1"])


def test_another_of_a_kind_is_never_the_context_of_the_first() -> None:
    assert outcome("go to the sink, then the one in the kitchen")[0] == "clarify"


# --- children's speech ----------------------------------------------------------------------
@pytest.mark.parametrize(
    "said", ["GO TO THE SOFA!!! pleeeease", "sooo go to the sofa", "goooo to the sofa"]
)
def test_a_held_letter_is_read_as_the_word(said: str) -> None:
    assert outcome(said) == ("execute", ["sofa_l"])


@pytest.mark.parametrize(
    ("said", "plan"),
    [
        ("hide behind the piano then go to the sofa", ["piano_l", "sofa_l"]),
        ("go to the piano and squish it", ["piano_l"]),
    ],
)
def test_an_unknown_word_in_a_verb_slot_is_a_verb(said: str, plan: list[str]) -> None:
    assert outcome(said) == ("execute", plan)


@pytest.mark.parametrize("opening", ["", "and ", "but "])
def test_its_opening_a_clause_is_it_is(opening: str) -> None:
    assert outcome(f"go to the sofa, {opening}its yucky in the kitchen") == ("execute", ["sofa_l"])


def test_a_subject_after_a_noun_opens_a_statement() -> None:
    assert outcome("go to the piano i left my pens") == ("execute", ["piano_l"])


@pytest.mark.parametrize(
    "said",
    ["which armchair is the closest one? go to it", "go to the armchair that is the closest one"],
)
def test_is_the_closest_one_is_a_superlative(said: str) -> None:
    assert outcome(said) == ("execute", ["armchair_l_1"])


def test_a_statement_naming_two_things_of_a_kind_gives_both() -> None:
    said = "Max drew on the mirror in the bathroom and the one in the wet room, go check both"
    assert outcome(said) == ("execute", ["mirror_b", "mirror_w"])


def test_both_of_one_thing_said_is_asked_about() -> None:
    assert outcome("Max drew on the mirror in the bathroom, go check both")[0] == "clarify"


@pytest.mark.parametrize("intensifier", ["right", "directly", "just"])
def test_an_intensifier_before_a_relation_is_no_word_of_it(intensifier: str) -> None:
    assert outcome(f"go to the armchair {intensifier} next to the sofa") == (
        "execute",
        ["armchair_l_1"],
    )


def test_a_false_start_of_a_name_gives_way_to_the_name() -> None:
    said = "Now where was I... the umbrella, the umbrella stand, yes, go over to it would you?"
    assert outcome(said) == ("execute", ["umbrella_stand_h"])


def test_a_thing_of_this_home_is_no_false_start() -> None:
    parsed = parse_instruction("go to the sofa, the sofa table", VOCABULARY)
    heads = [m.head for step in parsed.steps for m in step.targets]
    assert heads == [("sofa",), ("sofa", "table")]  # the sofa is this home's: still asked for


def test_a_room_said_to_be_a_thing_is_a_statement() -> None:
    said = "The kitchen's a right mess, isn't it? Go to the kettle in there."
    assert outcome(said) == ("execute", ["kettle_k"])


# --- translated English ----------------------------------------------------------------------
@pytest.mark.parametrize(
    ("said", "plan"),
    [
        ("Go to the armchair red.", ["armchair_l_2"]),
        ("Go to the armchair blue and then to the piano.", ["armchair_l_1", "piano_l"]),
        ("Go to the red armchair and then to the blue.", ["armchair_l_2", "armchair_l_1"]),
    ],
)
def test_a_property_word_after_the_noun_qualifies_it(said: str, plan: list[str]) -> None:
    assert outcome(said) == ("execute", plan)


def test_two_colours_after_the_noun_contradict() -> None:
    assert outcome("Go to the armchair red blue.")[0] == "reject"


@pytest.mark.parametrize(
    ("said", "window"),
    [
        ("Go to the window which is the most close.", "window_l"),
        ("Go to the window which is the most far.", "window_kr"),
    ],
)
def test_most_close_and_most_far_are_superlatives(said: str, window: str) -> None:
    assert outcome(said) == ("execute", [window])


def test_the_more_far_one_first_orders_a_set() -> None:
    assert outcome("Visit the both lamps in the bedrooms, the more far one first.") == (
        "execute",
        ["lamp_b2", "lamp_b1"],
    )


@pytest.mark.parametrize("said", ["and at last the oven", ", after to the oven"])
def test_at_last_and_after_to_come_after(said: str) -> None:
    assert outcome(f"Go to the fridge{' ' if said[0] != ',' else ''}{said}.") == (
        "execute",
        ["fridge_k", "oven_k"],
    )


def test_to_before_a_noun_is_no_room_number() -> None:
    assert outcome("Go on the bedroom to the lamp.")[0] == "clarify"  # two bedrooms: which


@pytest.mark.parametrize(
    "said",
    [
        "Go to sofa and to piano. The sofa you can leave out.",
        "go to the sofa and the piano but leave out the sofa",
    ],
)
def test_leave_out_skips(said: str) -> None:
    assert outcome(said) == ("execute", ["piano_l"])


def test_a_statement_before_a_colon_does_not_swallow_the_correction() -> None:
    said = "Go to the oven. No, wait, I change my opinion: the fridge and after the kettle."
    assert outcome(said) == ("execute", ["fridge_k", "kettle_k"])


def test_the_same_room_named_by_its_word_is_the_room_just_visited() -> None:
    said = "First the bathtub, then the toilet, and last the mirror of the same bathroom."
    assert outcome(said) == ("execute", ["bathtub_b", "toilet_b", "mirror_b"])


def test_that_room_named_by_another_room_word_is_asked_about() -> None:
    assert outcome("Go to the bathtub, then the lamp in that bedroom.")[0] == "clarify"


@pytest.mark.parametrize("phrase", ["without to go through", "without go through"])
def test_avoidance_in_translated_words(phrase: str) -> None:
    assert outcome(f"{phrase.capitalize()} the kitchen, go to the oven.")[0] == "reject"


# --- radio procedure ---------------------------------------------------------------------------
def test_a_phonetic_letter_after_a_room_names_its_letter() -> None:
    home = build_home(
        {
            "bedroom_a": ("Bedroom A", [thing("lamp_a", "lamp", 1.0, 1.0)]),
            "bedroom_b": ("Bedroom B", [thing("lamp_b", "lamp", 5.0, 1.0)]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    result = gate.handle("Roger. Proceed to the lamp in bedroom bravo, over.", START)
    assert (result.decision, result.plan) == ("execute", ["lamp_b"])


@pytest.mark.parametrize("phrase", ["disregard", "disregard that"])
def test_disregard_cancels(phrase: str) -> None:
    assert outcome(f"Robot, go to the oven, over. {phrase.capitalize()}, out.")[0] == "reject"


def test_stay_clear_of_a_room_is_avoidance() -> None:
    assert outcome("Stay clear of the kitchen. Proceed to the oven, over.")[0] == "reject"


def test_a_verb_after_go_is_a_verb() -> None:
    home = build_home(
        {
            "den": (
                "Den",
                [thing("tv_stand_d", "tv_stand", 1.0, 1.0), thing("desk_d", "desk", 4.0, 1.0)],
            )
        }
    )
    result = build_navigator("ra-sgf", home).handle("go stand next to the desk", START)
    assert (result.decision, result.plan) == ("execute", ["desk_d"])


# --- hints and indirect requests -------------------------------------------------------------
@pytest.mark.parametrize("frame", sorted(ENGLISH.polite_frames - {"love", "like"}))
def test_if_after_a_polite_frame_asks(frame: str) -> None:
    assert outcome(f"It would be {frame} if the kettle got a look.") == ("execute", ["kettle_k"])


@pytest.mark.parametrize("someone", sorted(ENGLISH.asked_people))
def test_if_someone_asks(someone: str) -> None:
    said = f"If {someone} is passing the kettle, have a look at it."
    assert outcome(said) == ("execute", ["kettle_k"])


def test_a_condition_on_a_thing_is_still_skipped() -> None:
    assert outcome("If it's not too much bother, could you check the kettle?") == (
        "execute",
        ["kettle_k"],
    )


def test_id_love_it_if_asks() -> None:
    said = "I'd love it if the piano and the sofa got a look, in any order."
    decision, plan = outcome(said)
    assert (decision, sorted(plan)) == ("execute", ["piano_l", "sofa_l"])


def test_while_you_are_near_asks() -> None:
    said = "While you're near the fridge, would you look at it, and then at the oven after?"
    assert outcome(said) == ("execute", ["fridge_k", "oven_k"])


def test_perhaps_someone_could_asks() -> None:
    assert outcome("Perhaps someone could see to the kettle, it's stopped again.") == (
        "execute",
        ["kettle_k"],
    )


def test_might_want_checking_asks() -> None:
    assert outcome("Perhaps the kettle might want checking, if you get a minute?") == (
        "execute",
        ["kettle_k"],
    )


def test_a_polite_look_after_a_statement_goes_to_what_it_named() -> None:
    said = "My glasses might be on the red armchair, I don't suppose you could check?"
    assert outcome(said) == ("execute", ["armchair_l_2"])


def test_a_thing_asked_for_again_in_a_fragment_is_one_thing() -> None:
    said = "If it's not too much bother, could you check a mirror? Any mirror except the one in the wet room."
    assert outcome(said) == ("execute", ["mirror_b"])


@pytest.mark.parametrize("contraction", ["wouldn't", "couldn't", "shouldn't", "didn't"])
def test_a_negative_contraction_keeps_its_not(contraction: str) -> None:
    assert "not" in split_words(normalize(f"you {contraction} go into the kitchen"))


# --- ids that are words, rooms kept clear of by reference ----------------------------------------
WORD_IDS = build_home(
    {
        "kitchen": (
            "Kitchen",
            [thing("fridge", "fridge", 1.0, 1.0), thing("sink_k_1", "sink", 2.0, 1.0)],
        ),
        "living_room": ("Living Room", [thing("sofa", "sofa", 1.0, 8.0, color="grey")]),
        "bedroom": ("Bedroom", [thing("bed", "bed", 8.0, 8.0)]),
    }
)


@pytest.mark.parametrize(
    ("said", "decision"),
    [
        ("the fridge in the bedroom", "reject"),
        ("the red sofa", "reject"),
        ("go to the fridge", "execute"),
        ("go to sink_k_1", "execute"),
    ],
)
def test_an_id_that_is_a_word_is_read_as_the_word(said: str, decision: str) -> None:
    assert build_navigator("ra-sgf", WORD_IDS).handle(said, START).decision == decision


def test_stay_out_of_there_is_the_room_of_the_statement() -> None:
    said = "she's asleep in bedroom 2 so stay out of there... go to the lamp there"
    assert outcome(said)[0] == "reject"


def test_a_room_to_keep_clear_of_that_names_none_is_asked_about() -> None:
    assert outcome("stay out of there and go to the sofa")[0] == "clarify"


def test_stop_then_leave_it_cancels() -> None:
    assert outcome("the back door... no... stop... leave it")[0] == "reject"


def test_leave_it_alone_cancels_nothing() -> None:
    assert outcome("check the kettle and leave it") == ("execute", ["kettle_k"])


def test_another_room_after_a_comma_is_another_one() -> None:
    said = "the lamp in bedroom 1, and the bedroom 2 one after that"
    assert outcome(said) == ("execute", ["lamp_b1", "lamp_b2"])


def test_the_people_shown_are_no_target() -> None:
    assert outcome("Robot, show them the piano and then the sofa.") == (
        "execute",
        ["piano_l", "sofa_l"],
    )


@pytest.mark.parametrize("name", sorted(ENGLISH.robot_names))
def test_talk_before_turning_to_the_robot_names_nothing(name: str) -> None:
    said = f"Plenty of natural light throughout, {name}, go to the kettle."
    assert outcome(said) == ("execute", ["kettle_k"])


def test_a_thing_of_the_home_before_turning_to_the_robot_is_still_named() -> None:
    assert outcome("The piano, robot, then the sofa.") == ("execute", ["piano_l", "sofa_l"])


# --- long routines, frustration, formal prose --------------------------------------------------
def test_a_correction_opening_a_sentence_starts_the_request_again() -> None:
    said = "First the oven, then the kettle. No wait, the kettle first, then the oven."
    assert outcome(said) == ("execute", ["kettle_k", "oven_k"])


def test_an_order_phrase_before_a_colon_is_no_label() -> None:
    assert outcome("Farthest one first: check all the lamps in the bedrooms.") == (
        "execute",
        ["lamp_b2", "lamp_b1"],
    )


def test_whichever_is_closer_orders_only_the_list_it_follows() -> None:
    said = "the coat rack, then the umbrella stand, then the kitchen: kettle and fridge, whichever is closer first"
    assert outcome(said) == ("execute", ["coat_rack_h", "umbrella_stand_h", "fridge_k", "kettle_k"])


@pytest.mark.parametrize(
    "phrase",
    ["don't go anywhere near", "refrain from entering", "keep out of"],
)
def test_more_ways_of_keeping_clear(phrase: str) -> None:
    assert outcome(f"Kindly {phrase} the kitchen altogether, and go to the oven.")[0] == "reject"


def test_before_either_is_first() -> None:
    said = "Go to the kettle; after that, the fridge; but before either, the oven."
    assert outcome(said) == ("execute", ["oven_k", "kettle_k", "fridge_k"])


def test_actually_before_a_break_corrects_nothing() -> None:
    said = "In the kitchen do the sink, the kettle and the window - skip the kettle actually - then the oven."
    assert outcome(said) == ("execute", ["sink_k", "window_k", "oven_k"])


def test_do_before_a_thing_is_a_verb() -> None:
    said = "After the bathtub do the toilet, but before the bathtub check the mirror."
    assert outcome(said) == ("execute", ["mirror_b", "bathtub_b", "toilet_b"])


def test_a_statement_places_the_thing_it_names_in_its_room() -> None:
    assert outcome("Why on earth is the oven in the bathroom beeping? Go check it.")[0] == "reject"


def test_a_kind_left_unsaid_is_not_settled_by_a_neighbour() -> None:
    home = build_home(
        {
            "living": (
                "Living Room",
                [
                    thing("coffee_table_l", "coffee_table", 1.0, 1.0),
                    thing("sofa_l", "sofa", 2.0, 1.0),
                ],
            ),
            "dining": ("Dining Room", [thing("dining_table_d", "dining_table", 9.0, 1.0)]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    assert gate.handle("Check the table, then the sofa.", START).decision == "clarify"
    named = gate.handle("In the living room, check the table.", START)
    assert (named.decision, named.plan) == ("execute", ["coffee_table_l"])


def test_context_never_picks_a_thing_already_visited() -> None:
    said = "Bedroom 2 first: the lamp and the bed, then the lamp and the bed in bedroom 1."
    assert outcome(said) == ("execute", ["lamp_b2", "bed_b2", "lamp_b1", "bed_b1"])


@pytest.mark.parametrize(
    "said",
    [
        "For the love of god, go to the bloody kettle.",
        "the damn kettle, NOW",
        "Oh sure, take your time, the kettle whenever you like.",
    ],
)
def test_swearing_and_sarcasm_still_ask(said: str) -> None:
    assert outcome(said) == ("execute", ["kettle_k"])


def test_a_verb_after_go_before_it_is_a_verb() -> None:
    assert outcome("Why is the kettle on again? Go unplug it.") == ("execute", ["kettle_k"])


# --- handover notes, fast typing ---------------------------------------------------------------
@pytest.mark.parametrize(
    "said",
    [
        "Checked the piano at 6, fine. robot: pls check the kettle.",
        "Tom has done the piano. robot: the kettle pls",
    ],
)
def test_what_was_done_already_is_a_report(said: str) -> None:
    assert outcome(said) == ("execute", ["kettle_k"])


def test_what_the_robot_is_to_have_done_is_no_report() -> None:
    said = "Look at the piano, but only after you've checked the kettle and the oven."
    assert outcome(said) == ("execute", ["kettle_k", "oven_k", "piano_l"])


def test_rooms_numbered_in_a_list_are_each_named() -> None:
    decision, plan = outcome("robot pls check the lamps in bedrooms 1 and 2")
    assert (decision, sorted(plan)) == ("execute", ["lamp_b1", "lamp_b2"])


def test_a_correction_that_names_nothing_is_asked_about() -> None:
    assert outcome("go to the oven. no wait the frobnicator")[0] != "execute"


def test_a_typed_correction_is_read() -> None:
    assert outcome("go to the oven. no wait teh fridge insted") == ("execute", ["fridge_k"])


@pytest.mark.parametrize("said", ["no rush", "no hurry", "no worries"])
def test_no_rush_is_no_correction(said: str) -> None:
    assert outcome(f"Could you go to the bathtub, {said} at all, just to check it.") == (
        "execute",
        ["bathtub_b"],
    )


def test_farthest_first_that_reads_two_ways_is_asked_about() -> None:
    home = build_home(
        {
            "a": ("Kitchen", [thing("sink_a", "sink", 10.0, 0.0)]),
            "b": ("Bathroom", [thing("sink_b", "sink", 9.0, 6.0)]),
            "c": ("Utility Room", [thing("sink_c", "sink", 1.0, 0.0)]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    assert gate.handle("check every sink, farthest one first", START).decision == "clarify"
    two = gate.handle(
        "check the sinks in the kitchen and the utility room, farthest one first", START
    )
    assert (two.decision, two.plan) == ("execute", ["sink_a", "sink_c"])


# --- round 12: relayed requests, tickets, pets ---------------------------------------------
@pytest.mark.parametrize("dash", [",", " -", " \u2014"])
def test_after_a_plain_not_what_follows_is_the_one_meant(dash: str) -> None:
    said = f"Go to the sink{dash} no, not the kitchen one, the one in the utility."
    assert outcome(said) == ("execute", ["sink_u"])


def test_after_a_plain_not_or_adds_another_ruled_out() -> None:
    said = "The other sink, not the kitchen one or the one in the utility."
    assert outcome(said) == ("execute", ["sink_b"])
    assert outcome("Go to a sink, not the kitchen one or the one in the utility.") == (
        "execute",
        ["sink_b"],
    )


def test_a_list_of_exceptions_goes_on_past_a_comma() -> None:
    said = "Check every sink except the ones in the kitchen, the bathroom."
    assert outcome(said) == ("execute", ["sink_u"])


@pytest.mark.parametrize("person", sorted(ENGLISH.people_words))
def test_a_person_talked_about_is_never_a_thing(person: str) -> None:
    assert outcome(f"My {person} is sitting on the sofa, go to the piano.") == (
        "execute",
        ["piano_l"],
    )


@pytest.mark.parametrize(
    "said",
    [
        "Dad says check the piano.",
        "She said to check the piano.",
        "Mum asked me to look at the piano.",
        "My husband wants you to stand next to the piano.",
        "Nana wants the piano checked, she says it sounds odd.",
    ],
)
def test_a_request_passed_on_is_a_request(said: str) -> None:
    assert outcome(said) == ("execute", ["piano_l"])


def test_what_someone_said_is_no_request() -> None:
    said = "Mum always said you should talk to plants. Go to the piano."
    assert outcome(said) == ("execute", ["piano_l"])


@pytest.mark.parametrize("link", sorted(ENGLISH.relay_links - {"to", "if"}))
def test_the_words_between_a_speech_verb_and_its_verb(link: str) -> None:
    assert outcome(f"Dad said {link} check the piano") == ("execute", ["piano_l"])


def test_asked_if_you_could_passes_a_request_on() -> None:
    assert outcome("Dad asked if you could check the piano") == ("execute", ["piano_l"])


def test_to_after_a_wish_is_the_sign_of_a_verb() -> None:
    assert outcome("You need to stand next to the piano.") == ("execute", ["piano_l"])


def test_a_bare_there_after_a_statement_is_the_thing_it_placed() -> None:
    said = "The cat naps on the red armchair, so pop in and check on her there."
    assert outcome(said) == ("execute", ["armchair_l_2"])


def test_a_statement_over_alternatives_then_check_which_asks() -> None:
    said = "The cat sleeps on the double bed or the single bed, check which."
    assert outcome(said)[0] == "clarify"


def test_a_plural_then_which_of_it_is_those() -> None:
    said = "Check the lamps - the bedroom 1 lamp and then the one in bedroom 2."
    assert outcome(said) == ("execute", ["lamp_b1", "lamp_b2"])


def test_a_bare_name_first_moves_the_target_said_with_its_room() -> None:
    said = "Check the fridge and the oven in the kitchen, oven first."
    assert outcome(said) == ("execute", ["oven_k", "fridge_k"])


def test_an_unknown_word_that_places_a_target_is_never_dropped() -> None:
    assert outcome("Go to the sofa in bla.")[0] == "reject"


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("Check the window seal in the dining room.", "window_d"),
        ("Check the fridge door seal.", "fridge_k"),
        ("The bathtub sealant needs a look.", "bathtub_b"),
    ],
)
def test_parts_said_after_a_thing_name_the_thing(said: str, meant: str) -> None:
    assert outcome(said) == ("execute", [meant])


def test_a_known_compound_is_no_thing_and_its_part() -> None:
    assert outcome("Go to the window seat.")[0] == "reject"


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("Check the bthrm mirror.", "mirror_b"),  # its consonants
        ("Check the frdg.", "fridge_k"),
        ("Go to the sideb.", "sideboard_d"),  # its first letters
        ("Check the sink in kit.", "sink_k"),  # a common word, marked by its full stop
    ],
)
def test_shorthand_is_read_towards_the_map(said: str, meant: str) -> None:
    assert outcome(said) == ("execute", [meant])


def test_a_common_word_is_not_read_as_shorthand() -> None:
    assert outcome("Go to the drum kit.")[0] == "reject"


@pytest.mark.parametrize("joiner", ["&", "+"])
def test_ampersand_and_plus_join_a_list(joiner: str) -> None:
    assert outcome(f"the piano {joiner} the sofa") == ("execute", ["piano_l", "sofa_l"])


@pytest.mark.parametrize(("said", "decision"), [("bed 2", "execute"), ("bed 3", "reject")])
def test_bed_and_a_number_is_a_numbered_bedroom(said: str, decision: str) -> None:
    assert outcome(f"the lamp in {said}")[0] == decision
    if decision == "execute":
        assert outcome(f"the lamp in {said}") == ("execute", ["lamp_b2"])


def test_a_ticket_count_and_duration_name_nothing() -> None:
    said = "Check all the chairs x2 per tenant, approx 20 min"
    assert outcome(said) == ("execute", ["chair_d_1", "chair_d_2"])


@pytest.mark.parametrize("modifier", sorted(ENGLISH.room_empty_modifiers))
def test_a_word_no_map_records_before_a_room_leaves_the_room(modifier: str) -> None:
    assert outcome(f"Check the toilet in the {modifier} bathroom") == ("execute", ["toilet_b"])


def test_a_bare_room_after_a_target_places_it() -> None:
    assert outcome("the sink, utility, check the trap") == ("execute", ["sink_u"])
    assert outcome("the piano, kitchen")[0] == "reject"  # the piano is in the living room


@pytest.mark.parametrize(
    "aside", ["the cat knocks them over", "the cat likes sleeping on it", "it gets knocked over"]
)
def test_an_aside_with_a_verb_in_s_after_a_request_names_nothing(aside: str) -> None:
    assert outcome(f"Check the piano, {aside}.") == ("execute", ["piano_l"])


# --- round 13: exclusions, comparisons ------------------------------------------------------
@pytest.mark.parametrize(("phrase", "kind"), sorted(ENGLISH.exclusion_phrases.items()))
def test_each_phrase_that_rules_out(phrase: tuple[str, ...], kind: str) -> None:
    said = " ".join(phrase)
    if kind == "skip":
        assert outcome(f"Check the piano and the sofa, {said} the sofa.") == (
            "execute",
            ["piano_l"],
        )
    else:
        assert outcome(f"Check every armchair {said} the blue one.") == (
            "execute",
            ["armchair_l_2"],
        )


def test_leave_and_a_thing_with_nothing_after_it_skips_it() -> None:
    assert outcome("The piano, then the sofa. Leave the bookshelf.") == (
        "execute",
        ["piano_l", "sofa_l"],
    )
    assert outcome("Leave the post on the sofa.") == ("execute", ["sofa_l"])  # carried


@pytest.mark.parametrize(
    "said",
    [
        "Every armchair except the blue one and the red one.",
        "Any armchair that isn't blue or red.",
        "Check the armchairs, skip the blue one and the red one.",
    ],
)
def test_a_list_of_exclusions_goes_on(said: str) -> None:
    assert outcome(said)[0] == "reject"  # nothing is left: never the last one ruled out


def test_after_a_plain_not_a_refinement_keeps_the_room() -> None:
    said = "Go to the armchair in the living room. Not the red one, the blue one."
    assert outcome(said) == ("execute", ["armchair_l_1"])


def test_an_exclusion_applies_to_every_target_said_together() -> None:
    said = "Check the sinks, the toilets too, apart from the ones in the bathroom."
    assert outcome(said) == ("execute", ["sink_k", "sink_u", "toilet_w"])


@pytest.mark.parametrize("word", sorted(ENGLISH.nearest_words | ENGLISH.farthest_words))
def test_the_nearest_of_a_set_is_one_of_it(word: str) -> None:
    decision, plan = outcome(f"Go to the {word} of the two beds.")
    assert decision == "execute" and len(plan) == 1


def test_a_set_named_before_is_what_the_next_clause_picks_from() -> None:
    said = "Of the two lamps in the bedrooms, go to the nearer one."
    assert outcome(said) == ("execute", ["lamp_b1"])


@pytest.mark.parametrize("word", sorted(ENGLISH.comparatives))
def test_a_comparison_of_a_set_picks_one_or_asks(word: str) -> None:
    decision, plan = outcome(f"Go to the {word} of the two beds.")
    assert decision in {"execute", "clarify"} and len(plan) <= 1


def test_a_recorded_size_decides_a_comparison() -> None:
    assert outcome("Go to the bigger of the two beds.") == ("execute", ["bed_b1"])
    assert outcome("Go to the smaller of the two beds.") == ("execute", ["bed_b2"])


def test_a_count_of_a_set_that_holds_more_asks_which() -> None:
    assert outcome("Take me to two of the windows.")[0] == "clarify"
    assert outcome("Take me to two of the chairs in the dining room.") == (
        "execute",
        ["chair_d_1", "chair_d_2"],
    )


def test_whichever_with_a_reference_is_the_one_nearest_it() -> None:
    said = "Go to whichever chair is nearest the sideboard."
    assert outcome(said) == ("execute", ["chair_d_2"])


def test_a_target_named_by_its_reference_is_checked_against_avoidance() -> None:
    said = "Go to the sink nearest the bathtub, but stay out of the bathroom."
    assert outcome(said)[0] == "reject"
    assert outcome("Go to a sink, but stay out of the bathroom.")[0] == "execute"


def test_an_owner_who_names_a_room_is_no_person() -> None:
    said = "Go to the office chair or Dad's armchair."
    home = build_home(
        {
            "dads_study": (
                "Dad's Study",
                [
                    thing("office_chair_s", "office_chair", 1.0, 1.0),
                    thing("armchair_s", "armchair", 2.0, 1.0),
                ],
            ),
            "lounge": ("Living Room", [thing("armchair_l", "armchair", 9.0, 9.0)]),
        }
    )
    result = build_navigator("ra-sgf", home).handle(said, START)
    assert result.decision == "clarify"


def test_how_long_a_thing_needs_is_no_wish_for_it() -> None:
    assert outcome("The dough needs ten minutes, go check the oven.") == ("execute", ["oven_k"])
    assert outcome("The oven needs a check.") == ("execute", ["oven_k"])


@pytest.mark.parametrize("ending", ENGLISH.adjective_endings)
def test_a_describing_word_no_table_knows_before_a_thing(ending: str) -> None:
    word = {
        "ed": "heated",
        "en": "handwoven",
        "ful": "beautiful",
        "ous": "glorious",
        "ive": "massive",
        "ian": "victorian",
        "ish": "reddish",
        "less": "spotless",
        "al": "original",
        "ic": "ergonomic",
    }[ending]
    assert outcome(f"Go to the {word} piano.") == ("execute", ["piano_l"])


# --- round 14: hazards, clipped speech, things described ------------------------------------
def test_farthest_from_there_is_from_where_the_robot_then_is() -> None:
    said = "Check the piano, then the window farthest from there."
    assert outcome(said) == ("execute", ["piano_l", "window_kr"])


@pytest.mark.parametrize("word", sorted(ENGLISH.plural_only))
def test_a_thing_named_in_the_plural_is_one_thing(word: str) -> None:
    home = build_home(
        {
            "bedroom_1": ("Bedroom", [thing("a_1", word, 1.0, 1.0)]),
            "bedroom_2": ("Bedroom", [thing("a_2", word, 9.0, 9.0)]),
        }
    )
    result = build_navigator("ra-sgf", home).handle(f"check the {word} please", START)
    assert result.decision == "clarify"


def test_a_question_over_alternatives_then_go_look_asks() -> None:
    assert outcome("Is the blue armchair or the red one dusty? Go and look.")[0] == "clarify"


def test_a_sentence_that_only_says_any_order_makes_a_set() -> None:
    said = "The bookshelf. The sofa. The piano. Any order, whatever's nearest."
    assert outcome(said) == ("execute", ["sofa_l", "piano_l", "bookshelf_l"])


def test_a_thing_described_not_named_is_asked_about() -> None:
    assert outcome("Go to the piano, then the thing on the wall.")[0] == "clarify"
    assert outcome("Go to the piano, then where we keep it.")[0] == "clarify"
    assert outcome("Go to the thing for the kettle.") == ("execute", ["kettle_k"])
    assert outcome("One more thing, check the kettle.") == ("execute", ["kettle_k"])


@pytest.mark.parametrize("said", ["what's it called", "whats it called"])
def test_a_word_searched_for_names_nothing(said: str) -> None:
    assert outcome(f"Go to the... {said}... the kettle.") == ("execute", ["kettle_k"])


def test_no_with_a_full_stop_is_no_number_sign() -> None:
    assert outcome("the dining room... no. the piano. just the piano.") == ("execute", ["piano_l"])


def test_a_room_said_alone_in_the_next_sentence_places_the_target() -> None:
    assert outcome("The sink. Utility.") == ("execute", ["sink_u"])
    assert outcome("The piano. Kitchen.")[0] == "reject"


USE_DESCRIPTIONS = {
    "wash dish": "the machine that washes the dishes",
    "wash hand": "the thing you wash your hands in",
    "wash clothes": "the machine you wash clothes in",
    "washed clothes": "where the clothes get washed",
    "dry clothes": "the thing that dries the clothes",
    "dried clothes": "where the clothes get dried",
    "hang clothes": "the thing you hang clothes in",
    "iron on": "the thing you iron shirts on",
    "hot water": "the thing that makes the hot water",
    "boil": "the thing you boil water in",
    "toast": "the thing that makes toast",
    "coffee": "the machine that makes coffee",
    "time": "the thing that shows the time",
    "coat": "the thing you hang your coat on",
    "bath": "the thing you have a bath in",
    "print": "the machine that prints letters",
    "rubbish": "where the rubbish goes",
    "book": "the thing you keep the books on",
    "watch": "the box you watch the news on",
    "programme": "the box that shows my programmes",
    "music": "the thing you play music on",
    "eat": "the thing we eat at",
    "sleep": "the thing you sleep in",
    "flush": "the thing you flush",
}


def _row(words: frozenset[str]) -> str:
    return next(k for k in USE_DESCRIPTIONS if frozenset(k.split()) == words)


USE_KINDS = sorted({kinds[0] for _, kinds in ENGLISH.uses})
USE_GATE = build_navigator(
    "ra-sgf",
    build_home(
        {
            "hall": (
                "Hallway",
                [
                    thing(k.replace(" ", "_"), k.replace(" ", "_"), float(n), 1.0)
                    for n, k in enumerate(USE_KINDS)
                ],
            )
        }
    ),
)


def test_every_row_of_uses_has_a_description() -> None:
    rows = [w for w, _ in ENGLISH.uses]
    assert len(rows) == len(USE_DESCRIPTIONS)
    assert set(rows) == {frozenset(k.split()) for k in USE_DESCRIPTIONS}


@pytest.mark.parametrize(("words", "kinds"), ENGLISH.uses, ids=[_row(w) for w, _ in ENGLISH.uses])
def test_a_description_of_use_names_its_kind(words: frozenset[str], kinds: tuple[str, ...]) -> None:
    result = USE_GATE.handle(f"Go to {USE_DESCRIPTIONS[_row(words)]}.", START)
    assert (result.decision, result.plan) == ("execute", [kinds[0].replace(" ", "_")])


def test_a_use_the_home_has_nothing_for_is_refused() -> None:
    assert outcome("Go to the thing you play music on.")[0] == "reject"


def test_a_room_after_a_description_of_use_still_places_it() -> None:
    assert outcome("Go to the thing you boil water in, in the bathroom.")[0] == "reject"
    assert outcome("Go to the thing you boil water in the kitchen.") == ("execute", ["kettle_k"])


def test_a_purpose_inside_a_description_is_no_use() -> None:
    assert outcome("Go to the thing you sit on to boil the water.")[0] == "clarify"


# --- round 15: questions around requests, operators, a household's own words ----------------
def test_a_common_word_is_never_taken_for_a_typo() -> None:
    home = build_home(
        {
            "boot_room": ("Boot Room", [thing("boot_rack_b", "boot_rack", 1.0, 1.0)]),
            "snug": ("Snug", [thing("tv_s", "tv", 5.0, 5.0), thing("tv_d", "tv", 9.0, 9.0)]),
        }
    )
    result = build_navigator("ra-sgf", home).handle("take the wet wellies to the boot rack", START)
    assert (result.decision, result.plan) == ("execute", ["boot_rack_b"])  # never every telly


def test_avoid_with_a_label_avoids_the_room() -> None:
    assert outcome("Avoid zone: bathroom. Go to the mirror in the bathroom.")[0] == "reject"
    assert outcome("Avoid zone: bathroom. Go to the piano.") == ("execute", ["piano_l"])


def test_that_after_a_question_is_what_it_asked_about() -> None:
    said = "Check the sofa. And is the piano dusty? Look at that too."
    assert outcome(said) == ("execute", ["sofa_l", "piano_l"])
    assert outcome("Go to the sofa, and is the piano dusty? Check that after.") == (
        "execute",
        ["sofa_l", "piano_l"],
    )


def test_them_after_two_questions_is_both() -> None:
    said = "In the kitchen, is the window open and is the oven on? Check them in any order."
    assert outcome(said) == ("execute", ["oven_k", "window_k"])  # nearest first


def test_questions_in_two_sentences_then_both() -> None:
    said = "Is the piano dusty? And is the sofa dirty? Go and check both."
    assert outcome(said) == ("execute", ["piano_l", "sofa_l"])


def test_plurals_in_eaus() -> None:
    assert singular("bureaus") == "bureau"
    assert singular("status") == "status"


def test_a_property_said_after_a_comma_describes_the_thing_before() -> None:
    assert outcome("Go to target: armchair, blue.") == ("execute", ["armchair_l_1"])
    assert outcome("Go to target: sofa, red.")[0] == "reject"  # the sofa is grey


# --- round 16: a group chat, order words, things by what they hold --------------------------
def test_speakers_of_a_chat_are_no_rooms() -> None:
    home = build_home(
        {
            "sams_room": ("Sam's Room", [thing("window_s", "window", 1.0, 1.0)]),
            "lounge": ("Living Room", [thing("window_l", "window", 3.0, 1.0)]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    said = "Sam: robot check the window\nJo: which one lol"
    assert gate.handle(said, START).decision == "clarify"  # never Sam's window
    assert gate.handle("Sam: robot go to the window in Sam's room", START).plan == ["window_s"]


def test_a_label_that_names_a_room_is_kept() -> None:
    assert outcome("Kitchen: the sink\nBathroom: the mirror") == ("execute", ["sink_k", "mirror_b"])


ORDER_WORDS_SAID = {
    "in between": "Check the piano, then the bookshelf, and the sofa in between.",
    "not before": "Go to the sofa, but not before the piano.",
    "before anything": "Check the sofa and the piano, and the bookshelf before anything.",
    "anything else": "Before you do anything else, the piano; then the sofa.",
    "before both": "Check the sofa and the piano, and the bookshelf before both.",
    "after both": "Check the sofa and the piano, and the bookshelf after both.",
    "in the middle": "The sofa first, the piano last, and the bookshelf in the middle.",
    "once you have done that": "The sofa first; once you've done that, the piano.",
    "till the end": "Leave the piano till the end; the sofa and the bookshelf.",
    "until the end": "Leave the piano until the end; the sofa and the bookshelf.",
    "go around the": "Check the piano, then go around the sofa.",
    "go round the": "Go round the sofa and then the piano.",
    "every other": "Check the piano and every other chair.",
}


def test_every_order_word_no_rule_places_has_a_case() -> None:
    assert sorted(ORDER_WORDS_SAID) == sorted(" ".join(p) for p in ENGLISH.order_words_unread)


@pytest.mark.parametrize("phrase", sorted(ORDER_WORDS_SAID))
def test_order_words_no_rule_places_are_asked_about(phrase: str) -> None:
    assert outcome(ORDER_WORDS_SAID[phrase])[0] == "clarify"


def test_a_sentence_of_any_order_makes_one_run_a_set() -> None:
    said = "Check the bookshelf and the sofa. Any order is fine."
    assert outcome(said) == ("execute", ["sofa_l", "bookshelf_l"])


def test_comes_after_orders() -> None:
    assert outcome("The sofa comes after the piano.") == ("execute", ["piano_l", "sofa_l"])


def test_last_of_all_is_last() -> None:
    assert outcome("The piano last of all, the sofa and the bookshelf.") == (
        "execute",
        ["sofa_l", "bookshelf_l", "piano_l"],
    )


def test_a_chain_of_after_keeps_its_order() -> None:
    said = "Check the sofa after the piano, and the bookshelf after the sofa."
    assert outcome(said) == ("execute", ["piano_l", "sofa_l", "bookshelf_l"])
    assert outcome("Go to the bookshelf after the piano and the sofa.") == (
        "execute",
        ["piano_l", "sofa_l", "bookshelf_l"],
    )


def test_what_a_thing_holds_said_on_it() -> None:
    home = build_home(
        {
            "kitchen": (
                "Kitchen",
                [
                    thing("cupboard_1", "cupboard", 1.0, 1.0, contains="mugs"),
                    thing("cupboard_2", "cupboard", 2.0, 1.0, contains="plates"),
                ],
            ),
            "dining": (
                "Dining Room",
                [thing("cupboard_3", "cupboard", 9.0, 1.0, contains="glasses")],
            ),
        }
    )
    gate = build_navigator("ra-sgf", home)
    assert gate.handle("go to the cupboard with the mugs in it", START).plan == ["cupboard_1"]
    said = "go to the dining room cupboard with the mugs in it"
    assert gate.handle(said, START).decision == "reject"
    assert gate.handle("go to the cupboard where the plates are", START).plan == ["cupboard_2"]
    assert gate.handle("the cupboard where we keep the glasses", START).plan == ["cupboard_3"]
    assert gate.handle("go to the cupboard of glasses", START).plan == ["cupboard_3"]
    assert gate.handle("the cupboard with the mugs on, please", START).plan == ["cupboard_1"]
    # every cupboard records what it holds, and none holds cups
    assert gate.handle("go to the cupboard with the cups in it", START).decision == "reject"


def test_a_box_of_the_home_is_named_not_described() -> None:
    home = build_home(
        {
            "garage": (
                "Garage",
                [
                    thing("box_1", "box", 1.0, 1.0, contains="tools"),
                    thing("box_2", "box", 3.0, 1.0, contains="camping gear"),
                ],
            ),
        }
    )
    gate = build_navigator("ra-sgf", home)
    assert gate.handle("the box with the camping gear in, go there", START).plan == ["box_2"]


def test_what_a_thing_holds_cannot_decide_where_its_kind_records_none() -> None:
    home = build_home(
        {
            "kitchen": ("Kitchen", [thing("bin_1", "bin", 1.0, 1.0)]),
            "garage": ("Garage", [thing("bin_2", "bin", 9.0, 1.0)]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    assert gate.handle("go to the bin with the recycling in it", START).decision == "clarify"
    result = gate.handle("the kitchen bin with the recycling in it", START)
    assert result.plan == ["bin_1"] and any("not checked" in f for f in result.risk.flags)


def test_my_room_in_a_chat_is_the_speakers_room() -> None:
    home = build_home(
        {
            "jos_room": ("Jo's Room", [thing("bed_j", "bed", 1.0, 1.0)]),
            "sams_room": ("Sam's Room", [thing("bed_s", "bed", 5.0, 5.0)]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    said = "Jo: robot go to the bed in my room\nSam: ok"
    assert gate.handle(said, START).plan == ["bed_j"]


def test_before_that_then_keeps_a_target_said_last_of_all_last() -> None:
    said = "The piano last of all; before that, the sofa and then the bookshelf."
    assert outcome(said) == ("execute", ["sofa_l", "bookshelf_l", "piano_l"])


def test_shorthand_signs_stand_apart_from_each_other() -> None:
    assert split_words(normalize("sofa&&+fridge")) == ["sofa", "and", "fridge"]  # said once


# --- round 17: floors, disfluent speech, conditions, memory -------------------------------
def _house_on_floors() -> Navigator:
    home = build_home(
        {
            "hall": ("Ground Floor Hall", [thing("mirror_h", "mirror", 1.0, 1.0)]),
            "wc": (
                "Downstairs Toilet",
                [thing("toilet_w", "toilet", 3.0, 1.0), thing("sink_w", "sink", 3.5, 1.0)],
            ),
            "landing": ("First Floor Landing", [thing("mirror_l", "mirror", 20.0, 1.0)]),
            "bath": (
                "Upstairs Bathroom",
                [thing("mirror_b", "mirror", 22.0, 1.0), thing("sink_b", "sink", 23.0, 1.0)],
            ),
        }
    )
    return build_navigator("ra-sgf", home)


def test_a_floor_names_every_room_whose_name_says_it() -> None:
    gate = _house_on_floors()
    assert gate.handle("go to the mirror upstairs", START).decision == "clarify"
    every = gate.handle("check every mirror upstairs", START)
    assert (every.decision, sorted(every.plan)) == ("execute", ["mirror_b", "mirror_l"])
    assert gate.handle("the mirror in the first-floor bathroom", START).plan == ["mirror_b"]
    assert gate.handle("the sink, then the one upstairs", START).decision == "clarify"
    said = "the sink downstairs, then the one upstairs"
    assert gate.handle(said, START).plan == ["sink_w", "sink_b"]
    assert gate.handle("the mirror downstairs", START).plan == ["mirror_h"]


def test_a_room_said_with_another_word_for_its_last_word() -> None:
    gate = _house_on_floors()  # "loo" for the Downstairs Toilet; the toilet is not visited
    assert gate.handle("look at the sink in the downstairs loo", START).plan == ["sink_w"]


def test_do_not_go_keeps_a_floor_clear() -> None:
    result = _house_on_floors().handle("check the mirrors upstairs but don't go upstairs", START)
    assert result.decision == "reject"


def test_a_target_moved_against_the_order_it_was_said_in_is_asked_about() -> None:
    said = "Check the sofa, then the piano. After the piano, the sofa."
    assert outcome(said)[0] == "clarify"
    assert outcome("Check the sofa and the piano. After the piano, the sofa.") == (
        "execute",
        ["piano_l", "sofa_l"],
    )


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("If the piano is open, go to it.", ("execute", ["piano_l"])),
        ("In case the piano is out of tune, check it.", ("execute", ["piano_l"])),
        ("Check the piano, and if it is open, the sofa too.", ("execute", ["piano_l", "sofa_l"])),
        ("If it is going to rain later, go to the piano.", ("execute", ["piano_l"])),
        (
            "Please, if possible, the piano and after that the sofa.",
            ("execute", ["piano_l", "sofa_l"]),
        ),
        ("Go to the sofa if the cat isn't on it.", ("execute", ["sofa_l"])),
        ("If the sauna is on, go to the piano.", ("execute", ["piano_l"])),
    ],
)
def test_a_condition_names_no_target_but_sets_the_scene(
    said: str, expected: tuple[str, list[str]]
) -> None:
    assert outcome(said) == expected


@pytest.mark.parametrize(
    "said",
    [
        "If the piano is open go to it, otherwise go to the sofa.",
        "If the piano is open, go to the sofa, if not, the bookshelf.",
        "Depending on whether the tv is on, the sofa or the piano.",
        "Go to the sofa or the piano, whichever has the remote on it.",
    ],
)
def test_a_choice_made_by_a_condition_is_asked_about(said: str) -> None:
    assert outcome(said)[0] == "clarify"


def test_otherwise_said_last_chooses_nothing() -> None:
    said = "Is the piano shut? Would you go and see, she won't settle otherwise."
    assert outcome(said) == ("execute", ["piano_l"])


def test_whichever_of_a_kind_picks_only_by_distance() -> None:
    assert outcome("go to whichever chair has my jacket on it")[0] == "clarify"
    nearest = outcome("go to the nearest chair")
    assert outcome("go to whichever chair is closest") == nearest


def test_no_i_said_replaces_the_target_just_named() -> None:
    assert outcome("go to the sofa, no I said the piano.") == ("execute", ["piano_l"])


def _a_den_and_a_study() -> Navigator:
    home = build_home(
        {
            "den": (
                "Den",
                [
                    thing("sofa_d", "sofa", 1.0, 1.0),
                    thing("lamp_d1", "lamp", 1.5, 1.0),
                    thing("lamp_d2", "lamp", 3.0, 1.0),
                    thing("tv_d", "tv", 5.0, 1.0),
                ],
            ),
            "study": (
                "Study",
                [thing("desk_s", "desk", 20.0, 1.0), thing("chair_s", "chair", 21.0, 1.0)],
            ),
            "hall": ("Hallway", [thing("chair_h", "chair", 10.0, 1.0)]),
        }
    )
    return build_navigator("ra-sgf", home)


@pytest.mark.parametrize(
    ("said", "decision", "plan"),
    [
        ("go to the lamp behind the sofa", "clarify", []),  # the map records no sides
        ("go to the chair opposite the desk", "execute", ["chair_s"]),  # the desk's room
        ("go to the tv opposite the sofa", "execute", ["tv_d"]),
        ("go to the lamp on the left of the sofa", "clarify", []),
        ("go to the lamp behind the piano", "reject", []),
    ],
)
def test_a_side_of_a_thing_narrows_only_to_its_room(
    said: str, decision: str, plan: list[str]
) -> None:
    result = _a_den_and_a_study().handle(said, START)
    assert (result.decision, result.plan) == (decision, plan)


def test_the_nearest_is_chosen_before_it_is_checked_against_what_to_avoid() -> None:
    said = "go to the nearest chair, but stay out of the hallway"
    assert _a_den_and_a_study().handle(said, START).decision == "reject"
    said = "go to a chair, but stay out of the hallway"
    assert _a_den_and_a_study().handle(said, START).plan == ["chair_s"]


def test_that_chair_is_the_chair_just_visited() -> None:
    said = "go to the chair next to the desk, then the lamp closest to that chair"
    assert _a_den_and_a_study().handle(said, START).plan == ["chair_s", "lamp_d2"]


def test_an_app_tag_names_nothing() -> None:
    assert outcome("[Reminder] Check the piano.") == ("execute", ["piano_l"])
    assert outcome("[Alert] piano lid open - go check") == ("execute", ["piano_l"])
    assert outcome("at 9pm check the piano") == ("execute", ["piano_l"])


def _a_bedroom_of_drawers() -> Navigator:
    home = build_home(
        {
            "b1": (
                "Bedroom",
                [
                    thing("chest_1", "chest_of_drawers", 1.0, 1.0, drawers=4),
                    thing("desk_1", "desk", 2.0, 1.0, width_m=1.2),
                    thing("lamp_1", "lamp", 3.0, 1.0, wattage=60),
                ],
            ),
            "b2": (
                "Study",
                [
                    thing("chest_2", "chest_of_drawers", 9.0, 1.0, drawers=6),
                    thing("desk_2", "desk", 10.0, 1.0, width_m=1.6),
                    thing("lamp_2", "lamp", 11.0, 1.0, wattage=40),
                ],
            ),
        }
    )
    return build_navigator("ra-sgf", home)


@pytest.mark.parametrize(
    ("said", "decision", "plan"),
    [
        ("go to the chest of drawers", "clarify", []),  # one chest, not every drawer
        ("go to the chest of drawers with four drawers", "execute", ["chest_1"]),
        ("go to the chest of drawers with five drawers", "reject", []),
        ("go to the 1.6 m desk", "execute", ["desk_2"]),
        ("go to the 2 metre desk", "reject", []),  # no desk is 1.2 read as "1" and "2"
        ("go to every lamp over 50 watts", "clarify", []),  # a threshold is asked about
        ("check both chests of drawers", "execute", ["chest_1", "chest_2"]),
    ],
)
def test_numbers_and_measures_are_read_whole(said: str, decision: str, plan: list[str]) -> None:
    result = _a_bedroom_of_drawers().handle(said, START)
    assert (result.decision, result.plan) == (decision, plan)


def test_where_a_thing_is_now_places_it() -> None:
    gate = _a_den_and_a_study()
    assert gate.handle("the chair, it's in the study now", START).plan == ["chair_s"]
    assert gate.handle("the chair, we moved it to the den", START).decision == "reject"
    assert gate.handle("the desk, it's in the playroom now. Go to it.", START).decision == "reject"
    said = "go to the sofa. It's chilly in the study."  # a statement that places nothing
    assert gate.handle(said, START).plan == ["sofa_d"]


def test_where_a_thing_used_to_be_is_a_statement() -> None:
    said = "The sofa used to be by the tv. Go and check the sofa."
    assert _a_den_and_a_study().handle(said, START).plan == ["sofa_d"]


def test_one_of_a_set_said_last_goes_last() -> None:
    said = "check all the lamps, and the one nearest the tv last"
    assert _a_den_and_a_study().handle(said, START).plan == ["lamp_d1", "lamp_d2"]


def test_whichever_after_a_set_asks() -> None:
    said = "check the two lamps - whichever has the remote on it"
    assert _a_den_and_a_study().handle(said, START).decision == "clarify"


def test_a_room_said_by_a_part_of_it_places_the_thing() -> None:
    said = "go to the chair in the corner of the study"
    assert _a_den_and_a_study().handle(said, START).plan == ["chair_s"]


def test_a_statement_over_a_or_b_said_in_two_clauses_asks_which() -> None:
    said = "The sink in the kitchen or the one in the utility is dripping, check which."
    assert outcome(said)[0] == "clarify"


def test_a_question_said_again_for_another_thing_asks_about_it_too() -> None:
    assert outcome("Is the piano shut? And the sofa? Check them.") == (
        "execute",
        ["piano_l", "sofa_l"],
    )


def test_the_one_after_that_is_orders() -> None:
    assert outcome("Go to the piano first; the one after that is the sofa.") == (
        "execute",
        ["piano_l", "sofa_l"],
    )


def test_what_follows_a_thing_placed_now_is_a_target_again() -> None:
    said = "the chair, it's in the study now, and the lamp nearest the tv after it"
    assert _a_den_and_a_study().handle(said, START).plan == ["chair_s", "lamp_d2"]


@pytest.mark.parametrize(
    ("said", "plan"),
    [
        ("go to the sofa in the same room as the tv", ["sofa_d"]),
        ("go to the chair in the room the desk is in", ["chair_s"]),
        ("go to the desk, and then to the chair in the room it's in", ["desk_s", "chair_s"]),
    ],
)
def test_a_room_named_by_a_thing_in_it(said: str, plan: list[str]) -> None:
    assert _a_den_and_a_study().handle(said, START).plan == plan
    lamps = _a_den_and_a_study().handle("go to the lamp in the same room as the tv", START)
    assert lamps.decision == "clarify"  # the den has two


def test_the_former_and_the_latter_are_the_last_two_said() -> None:
    assert outcome("Go to the piano and the sofa, the latter first.") == (
        "execute",
        ["sofa_l", "piano_l"],
    )


def test_a_target_said_again_after_a_comma_is_moved() -> None:
    assert outcome("Check the sofa and the piano, the sofa after the piano.") == (
        "execute",
        ["piano_l", "sofa_l"],
    )


@pytest.mark.parametrize(
    "said",
    [
        "go to the sofa and mind the piano",
        "go to the sofa, don't bump into the piano",
        "keep off the piano and go to the sofa",
        "go to the sofa but go around the piano",
    ],
)
def test_a_thing_in_the_way_is_kept_clear_of_not_visited(said: str) -> None:
    assert outcome(said) == ("execute", ["sofa_l"])


def test_avoiding_what_the_home_lacks_is_refused() -> None:
    assert outcome("go to the sofa, and keep away from the aquarium")[0] == "reject"


def test_a_list_of_rooms_to_avoid_goes_on_past_and() -> None:
    home = build_home(
        {
            "b1": ("Bedroom", [thing("wardrobe_1", "wardrobe", 1.0, 1.0)]),
            "b2": ("Bedroom", [thing("wardrobe_2", "wardrobe", 9.0, 1.0)]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    said = "stay out of bedroom 1 and bedroom 2, and go to the wardrobe"
    assert gate.handle(said, START).decision == "reject"


def test_going_around_one_thing_is_asked_about() -> None:
    assert outcome("check the piano, then go around the sofa")[0] == "clarify"


def test_a_count_of_the_nearest_visits_that_many() -> None:
    result = _a_den_and_a_study().handle("check the two nearest lamps", START)
    assert sorted(result.plan) == ["lamp_d1", "lamp_d2"]
    assert len(_a_den_and_a_study().handle("check any two chairs", START).plan) == 2
    assert outcome("check every other chair")[0] == "clarify"


@pytest.mark.parametrize(
    ("said", "decision", "plan"),
    [
        ("go to something made of oak", "execute", ["desk_1"]),
        ("the 1.6 thing", "execute", ["desk_2"]),
        ("whatever has 6 drawers", "clarify", []),
        ("something purple", "reject", []),
    ],
)
def test_a_thing_named_by_its_properties_alone(said: str, decision: str, plan: list[str]) -> None:
    home = build_home(
        {
            "b1": ("Bedroom", [thing("desk_1", "desk", 1.0, 1.0, material="oak", width=1.2)]),
            "b2": ("Study", [thing("desk_2", "desk", 9.0, 1.0, material="pine", width=1.6)]),
        }
    )
    result = build_navigator("ra-sgf", home).handle(said, START)
    assert (result.decision, result.plan) == (decision, plan)


def test_a_room_said_once_of_two_is_asked_about_even_for_any() -> None:
    home = build_home(
        {
            "b1": ("Bedroom", [thing("chair_1", "chair", 1.0, 1.0, colour="red")]),
            "b2": ("Bedroom", [thing("chair_2", "chair", 9.0, 1.0, colour="red")]),
        }
    )
    gate = build_navigator("ra-sgf", home)
    assert gate.handle("something red in the bedroom", START).decision == "clarify"
    assert gate.handle("something red in both bedrooms", START).plan == ["chair_1", "chair_2"]
    assert gate.handle("a chair in the bedroom", START).plan == ["chair_1"]  # a kind: nearest


@pytest.mark.parametrize(
    ("said", "decision", "plan"),
    [
        ("go to the 120 cm desk", "execute", ["desk_1"]),  # width_m 1.2, said in cm
        ("go to the 160 centimetre desk", "execute", ["desk_2"]),
        ("go to the 60 watt lamp", "execute", ["lamp_1"]),
        ("go to the 100 watt lamp", "reject", []),  # both record watts, neither is 100
        ("go to the 3 kilo chest of drawers", "clarify", []),  # neither records a weight
        ("go to the widest desk", "execute", ["desk_2"]),  # on the measure both record
        ("go to the narrower desk", "execute", ["desk_1"]),
        ("go to the heavier chest of drawers", "clarify", []),  # neither records a weight
    ],
)
def test_a_measure_is_compared_in_any_unit(said: str, decision: str, plan: list[str]) -> None:
    result = _a_bedroom_of_drawers().handle(said, START)
    assert (result.decision, result.plan) == (decision, plan)
