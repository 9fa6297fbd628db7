"""What the grounding engine decides, and why, for the cases users throw at it.

Most cases run on the bundled home; the synonym, compound-noun and room-naming rules also run on
a small home with a different vocabulary, so that no rule is only true of one map.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from trustnav import PlanResult, Point, build_navigator, open_map
from trustnav.map import MapIndex, parse_map

HOME = build_navigator("ra-sgf", open_map())
START = Point(0.2, 4.0)


def run(instruction: str, start: Point = START, answers: tuple[str, ...] = ()) -> PlanResult:
    return HOME.handle(instruction, start, answers=answers)  # type: ignore[call-arg]


def flags(result: PlanResult) -> str:
    return " | ".join(result.risk.flags)


# --- the five categories --------------------------------------------------------------
def test_a_unique_target_executes() -> None:
    result = run("Go to the sofa in the living room.")
    assert (result.decision, result.plan) == ("execute", ["sofa_lr_1"])
    assert result.risk.overall == 0.0


def test_several_candidates_ask_and_name_them() -> None:
    result = run("Go to the chair")
    assert result.decision == "clarify"
    assert result.risk.ambiguity > 0.4
    assert {c.id for c in result.candidates} == set(open_map().by_type["chair"])
    assert '6 objects match "the chair"' in flags(result)
    assert "chair_k_1 (Kitchen" in result.answer


def test_an_absent_thing_is_rejected_by_name() -> None:
    result = run("Go to the piano")
    assert result.decision == "reject"
    assert result.risk.hallucination == 1.0
    assert 'no "piano" in this home' in result.answer


def test_an_absent_room_is_rejected() -> None:
    result = run("Go to the sofa in the garage")
    assert result.decision == "reject"
    assert 'no room "garage"' in flags(result)


def test_an_impossible_combination_is_a_conflict_that_says_where_it_is() -> None:
    result = run("Go to the refrigerator in bedroom 1")
    assert result.decision == "reject"
    assert result.risk.semantic_conflict > 0.85
    assert '"refrigerator" exists, but in Kitchen, not in Bedroom 1' in result.answer


def test_a_property_that_contradicts_the_map_is_a_conflict() -> None:
    result = run("Go to the blue sofa")
    assert result.decision == "reject"
    assert "sofa_lr_1: grey" in flags(result)


def test_an_absent_thing_placed_in_a_room_is_never_dropped() -> None:
    result = run("Go to the sauna in the kitchen, then the sofa")
    assert result.decision == "reject" and 'no "sauna"' in result.answer


def test_one_failing_step_decides_for_the_whole_instruction() -> None:
    assert run("Go to the sofa and then the piano").decision == "reject"
    assert run("Go to the sofa and then the chair").decision == "clarify"
    assert run("Go to the fridge in the office, then the sofa").decision == "reject"


# --- qualifiers ---------------------------------------------------------------------
@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        ("go to the kitchen sink", ["sink_k_1"]),
        ("Go to the sink in the bathroom", ["sink_bt_1"]),
        ("go to the office chair", ["chair_of_1"]),
        ("Go to the wardrobe in Bedroom 2", ["wardrobe_b2_1"]),
        ("go to the wardrobe in bedroom2", ["wardrobe_b2_1"]),
        ("Go to the wardrobe in the second bedroom", ["wardrobe_b2_1"]),
        ("Go to the red chair", ["chair_k_2"]),
        ("Go to the round table", ["table_k_1"]),
        ("go to the metal bookshelf", ["bookshelf_of_1"]),
        ("Go to the wooden table in the kitchen", ["table_k_1"]),
    ],
)
def test_room_and_property_qualifiers_pick_one(instruction: str, plan: list[str]) -> None:
    result = run(instruction)
    assert (result.decision, result.plan) == ("execute", plan), flags(result)


@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        ("Go to the television", ["tv_lr_1"]),
        ("go to the couch", ["sofa_lr_1"]),
        ("Go to the fridge", ["refrigerator_k_1"]),
        ("Go to the closet in bedroom 1", ["wardrobe_b1_1"]),
        ("Go to the wash basin in the bathroom", ["sink_bt_1"]),
        ("go to the bookcase in the office", ["bookshelf_of_1"]),
        ("GO TO THE REFRIGERATOR", ["refrigerator_k_1"]),
        ("go to the refridgerator", ["refrigerator_k_1"]),
        ("go to the sofaa", ["sofa_lr_1"]),
    ],
)
def test_synonyms_case_and_typos(instruction: str, plan: list[str]) -> None:
    result = run(instruction)
    assert (result.decision, result.plan) == ("execute", plan), flags(result)


def test_a_typo_between_two_map_words_prefers_the_maps_own_name() -> None:
    # "cabint" is one edit from "cabinet" and from "cabin" (the lexicon's "shower cabin", a
    # synonym of the shower): the map's own word wins.
    home = MapIndex.build(
        parse_map(
            {
                "rooms": [],
                "objects": [
                    {"id": "cab", "type": "cabinet", "position": {"x": 1, "y": 1}},
                    {"id": "sh", "type": "shower", "position": {"x": 3, "y": 1}},
                ],
            }
        )
    )
    result = build_navigator("ra-sgf", home).handle("go to the cabint", Point(0, 0))
    assert result.plan == ["cab"]


def test_a_typo_fix_is_flagged() -> None:
    assert 'read "refridgerator" as "refrigerator"' in flags(run("go to the refridgerator"))


@pytest.mark.parametrize("thing", ["pianoo", "xylophone", "patio", "ramp", "trampoline"])
def test_typo_tolerance_never_turns_an_absent_thing_into_a_present_one(thing: str) -> None:
    assert run(f"Go to the {thing}").decision == "reject"


def test_a_room_label_before_a_colon_is_a_demand() -> None:
    assert run("kitchen: bed").decision == "reject"  # the beds are in the bedrooms


def test_a_known_compound_is_its_own_kind() -> None:
    assert 'no "high chair"' in run("Go to the high chair").answer  # not "a tall chair"
    assert run("Go to the bedside lamp").plan == ["lamp_b1_1"]  # the lamp recorded as bedside


def test_compound_nouns_are_not_conflated() -> None:
    assert run("go to the coffee machine").plan == ["coffee_machine_k_1"]
    assert run("go to the coffee table").plan == ["coffee_table_lr_1"]
    server = run("go to the server rack")
    assert server.decision == "reject" and "server rack" in flags(server)
    assert run("Go to the dining table").decision == "reject"


# --- quantity, space and reference ---------------------------------------------------
def test_a_or_any_lets_the_robot_choose_the_nearest() -> None:
    assert run("Go to a chair").plan == ["chair_of_1"]
    assert run("go to any window", start=Point(11.0, 7.0)).plan == ["window_bt_1"]


def test_plurals_and_all_visit_every_match_nearest_first() -> None:
    assert run("Check all the windows in bedroom 2").plan == ["window_b2_2", "window_b2_1"]
    assert run("Check both sinks").plan == ["sink_k_1", "sink_bt_1"]


def test_superlatives_are_measured_from_where_the_robot_is() -> None:
    assert run("Go to the closest chair").plan == ["chair_of_1"]
    assert run("Go to the closest chair", start=Point(8.5, 6.0)).plan == ["chair_k_2"]
    assert run("Go to the closest chair", start=Point(8.0, 6.0)).decision == "clarify"  # a tie
    assert run("Go to the farthest window").plan == ["window_b2_1"]
    assert run("Go to the bathtub, then the nearest chair").plan == ["bathtub_bt_1", "chair_k_2"]


def test_superlatives_with_a_reference_object() -> None:
    assert run("Go to the chair closest to the printer").plan == ["chair_of_1"]
    assert run("Go to the window closest to the bathtub").plan == ["window_bt_1"]
    assert run("go to the sofa and then to the lamp closest to it").plan == [
        "sofa_lr_1",
        "lamp_lr_1",
    ]


def test_next_to_needs_a_clear_winner_nearby() -> None:
    assert run("go to the chair next to the desk in bedroom 2").plan == ["chair_b2_1"]
    two = run("Go to the chair next to the kitchen table")
    assert two.decision == "clarify"  # both kitchen chairs stand at the table
    far = run("Go to the bathtub next to the printer")
    assert far.decision == "reject" and "near" in flags(far)


def test_that_room_refers_to_the_previous_target() -> None:
    result = run("go to the desk in bedroom 2 and then the toy box in that room")
    assert result.plan == ["desk_b2_1", "toy_box_b2_1"]
    assert run("Go to the sofa, then the bathtub in that room").decision == "reject"


def test_a_reference_that_is_absent_rejects() -> None:
    result = run("Go to the chair next to the piano")
    assert result.decision == "reject" and "piano" in result.answer


def test_a_room_alone_asks_which_object_there() -> None:
    result = run("Go to the kitchen")
    assert result.decision == "clarify"
    offered = {c.id for c in result.candidates}
    assert offered < set(open_map().by_room["kitchen"]) and len(offered) == 10  # the 10 nearest


def test_a_room_the_robot_is_sent_to_narrows_the_next_target() -> None:
    assert run("go to the bathroom and check the sink").plan == ["sink_bt_1"]


def test_exclusions_remove_candidates() -> None:
    result = run("go to the table, not the kitchen table")
    assert result.plan == ["table_lr_1"]


def test_nothing_to_go_to_asks() -> None:
    for text in ["", "   ", "hello", "please", "go go go"]:
        result = run(text)
        assert result.decision == "clarify", text
        assert result.risk.ambiguity == 1.0


def test_a_or_b_asks_unless_either_will_do() -> None:
    asked = run("Go to the sofa or the armchair")
    assert asked.decision == "clarify"
    assert {c.id for c in asked.candidates} == {"sofa_lr_1", "armchair_lr_1"}
    assert run("go to either the sofa or the armchair").plan == ["armchair_lr_1"]  # the nearer
    assert run("Go to the piano or the sofa").decision == "clarify"  # only one is here: ask
    assert run("Go to the piano or the guitar").decision == "reject"
    assert run("Go to the sofa or the armchair", answers=("the sofa",)).plan == ["sofa_lr_1"]


def test_the_room_with_an_object() -> None:
    assert run("Go to the lamp in the room with the printer").plan == ["lamp_of_1"]
    assert run("Go to the window in the room where the bathtub is").plan == ["window_bt_1"]
    assert run("Go to the chair in the room with the piano").decision == "reject"


def test_a_property_value_can_name_an_object() -> None:
    assert run("Go to the fern").plan == ["plant_co_1"]  # plant_co_1 is recorded as kind: fern


def test_a_room_the_next_target_is_not_in_is_not_silently_dropped() -> None:
    result = run("Go to the kitchen, then the sofa")
    assert result.decision == "clarify" and "names a room (Kitchen)" in result.answer


# --- clarification answers -----------------------------------------------------------
def test_answers_resolve_a_clarification() -> None:
    assert run("Go to the chair", answers=("chair_lr_2",)).plan == ["chair_lr_2"]
    assert run("Go to the chair", answers=("the one in the office",)).plan == ["chair_of_1"]
    narrowed = run("Go to the chair", answers=("the one in the kitchen",))
    assert narrowed.decision == "clarify" and {c.id for c in narrowed.candidates} == {
        "chair_k_1",
        "chair_k_2",
    }
    assert (
        run("Go to the chair", answers=("the one in the kitchen", "the red one")).decision
        == "clarify"
    )
    assert run("Go to the chair", answers=("the red one",)).plan == ["chair_k_2"]


# --- a home with another vocabulary ---------------------------------------------------
STUDIO = parse_map(
    {
        "start": {"x": 0, "y": 0},
        "rooms": [
            {"id": "main_space", "type": "LivingRoom", "objects": ["couch_1", "tv_1", "shelf_1"]},
            {"id": "bedroom_a", "type": "Bedroom", "objects": ["closet_a", "bed_a"]},
            {"id": "bedroom_b", "type": "Bedroom", "objects": ["closet_b", "bed_b"]},
            {"id": "hall", "type": "Hallway", "objects": ["shoe_rack_1"]},
        ],
        "objects": [
            {
                "id": "couch_1",
                "type": "Couch",
                "position": {"x": 2, "y": 2},
                "properties": [
                    {"name": "fabric", "value": "velvet"},
                    {"name": "colour", "value": "green"},
                ],
            },
            {"id": "tv_1", "type": "Television", "position": {"x": 2, "y": 4}, "properties": []},
            {"id": "shelf_1", "type": "BookCase", "position": {"x": 3, "y": 1}, "properties": []},
            {"id": "closet_a", "type": "closet", "position": {"x": 6, "y": 1}, "properties": []},
            {"id": "closet_b", "type": "closet", "position": {"x": 9, "y": 1}, "properties": []},
            {
                "id": "bed_a",
                "type": "bed",
                "position": {"x": 6, "y": 3},
                "properties": [{"name": "owner", "value": "kids"}],
            },
            {"id": "bed_b", "type": "bed", "position": {"x": 9, "y": 3}, "properties": []},
            {
                "id": "shoe_rack_1",
                "type": "shoe_rack",
                "position": {"x": 0.5, "y": 0.5},
                "properties": [],
            },
        ],
    }
)
OTHER = build_navigator("ra-sgf", MapIndex.build(STUDIO))


@pytest.mark.parametrize(
    ("instruction", "decision", "plan"),
    [
        ("Go to the sofa", "execute", ["couch_1"]),
        ("go to the TV", "execute", ["tv_1"]),
        ("go to the bookshelf", "execute", ["shelf_1"]),
        ("Go to the wardrobe", "clarify", []),
        ("Go to the wardrobe in bedroom b", "execute", ["closet_b"]),
        ("go to the closet in Bedroom A", "execute", ["closet_a"]),
        ("Go to the kids' bed", "execute", ["bed_a"]),
        ("Go to the green couch", "execute", ["couch_1"]),
        ("Go to the velvet sofa", "execute", ["couch_1"]),
        ("Go to the leather sofa", "reject", []),
        ("Go to the server rack", "reject", []),
        ("Go to the rack", "execute", ["shoe_rack_1"]),
        ("Go to the refrigerator", "reject", []),
        ("Go to the bed in the kitchen", "reject", []),
        ("Visit the couch, then the bed in bedroom b", "execute", ["couch_1", "bed_b"]),
    ],
)
def test_the_same_rules_hold_in_a_home_with_other_words(
    instruction: str, decision: str, plan: list[str]
) -> None:
    result = OTHER.handle(instruction)
    assert (result.decision, result.plan) == (decision, plan), " | ".join(result.risk.flags)


NOUN_FIRST = build_navigator(
    "ra-sgf", open_map(Path(__file__).parent / "homes" / "noun_first_types.json")
)


@pytest.mark.parametrize(
    ("instruction", "decision", "plan"),
    [
        ("go to the bed", "clarify", []),  # bed_double and bed_single
        ("go to the double bed", "execute", ["b1"]),
        ("go to the single bed in bedroom2", "execute", ["b2"]),
        ("go to the chair", "clarify", []),  # chair_office and chair2
        ("go to the office chair", "execute", ["c1"]),
        ("go to the floor lamp", "execute", ["l1"]),
        ("go to the sink", "clarify", []),  # kitchen_sink and bathroom_sink
        ("go to the sink in the bathroom", "execute", ["s2"]),
        ("go to the bed in bedroom 1", "execute", ["b1"]),
    ],
)
def test_types_named_noun_first_or_numbered(
    instruction: str, decision: str, plan: list[str]
) -> None:
    result = NOUN_FIRST.handle(instruction)
    assert (result.decision, result.plan) == (decision, plan), " | ".join(result.risk.flags)


@pytest.mark.parametrize(
    ("instruction", "plan"),
    [
        ("Go to the sofa, no sorry, the armchair", ["armchair_lr_1"]),
        (
            "Go to the printer and then to the bathtub, no wait, to the toilet",
            ["printer_of_1", "toilet_bt_1"],
        ),
        ("erm, go to the fridge please dear", ["refrigerator_k_1"]),
        ("Go to the oven, then come back to the sofa", ["oven_k_1", "sofa_lr_1"]),
        ("Go to the second closest chair", ["chair_lr_1"]),
        ("Go to the bed, the one in bedroom 2", ["bed_b2_1"]),
        ("Go to the sink in the kitchen, then the one in the bathroom", ["sink_k_1", "sink_bt_1"]),
        ("Go to the fridge or the oven, either is fine", ["oven_k_1"]),
        ("Visit every mirror in the house", ["mirror_eh_1", "mirror_bt_1"]),
        ("Go to the biggest mirror", ["mirror_eh_1"]),
        ("go to the toy box", ["toy_box_b2_1"]),
        ("go to the toybox", ["toy_box_b2_1"]),
        ("go to the sofa no the armchair then the tv", ["armchair_lr_1", "tv_lr_1"]),
        ("go to the red chair no the white one", ["chair_k_1"]),
        ("go to the tv with 55 inch screen", ["tv_lr_1"]),
        ("go to the 55 inch tv", ["tv_lr_1"]),
        ("go to 2 places the oven and the sofa", ["oven_k_1", "sofa_lr_1"]),
        ("Go to the sofa in the living room so that you can check the cushions.", ["sofa_lr_1"]),
        ("Go to the oven in order to check the temperature", ["oven_k_1"]),
        ("Go to the sofa because I left my keys there", ["sofa_lr_1"]),
        ("kitchen: sink", ["sink_k_1"]),
        ("go to the fridge. actually make it the microwave", ["microwave_k_1"]),
        ("go to the coffee machine to make some coffee", ["coffee_machine_k_1"]),
    ],
)
def test_the_way_people_actually_talk(instruction: str, plan: list[str]) -> None:
    result = run(instruction)
    assert (result.decision, result.plan) == ("execute", plan), flags(result)
