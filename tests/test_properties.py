"""Properties that hold for any instruction on any valid map (hypothesis)."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from trustnav import Point, build_navigator, open_map
from trustnav.map import MapIndex, parse_map
from trustnav.results import DECISIONS, PlanResult

KIND_WORDS = [
    "chair",
    "table",
    "sofa",
    "lamp",
    "window",
    "desk",
    "sink",
    "bed",
    "tv",
    "piano",
    "coffee table",
    "coffee machine",
    "shoe rack",
    "Fridge",
    "TV",
    "BookCase",
    "x",
]
ROOM_WORDS = ["kitchen", "bedroom", "Bedroom 2", "office", "LivingRoom", "hall", "garage", "r"]
VALUES = st.one_of(
    st.sampled_from(["red", "wood", "large", "round", "kids", "oak", ""]),
    st.integers(-5, 100),
    st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False),
    st.text(max_size=12),
)
INSTRUCTION_WORDS = st.sampled_from(
    KIND_WORDS
    + ROOM_WORDS
    + "go to the a any all then and after before first next closest "
    "farthest to it that room in near not but , . ? red wooden 2 second me you next by of one".split()
)


@st.composite
def semantic_maps(draw: st.DrawFn) -> MapIndex:
    count = draw(st.integers(0, 25))
    ids = [f"o{i}" for i in range(count)]
    objects = [
        {
            "id": object_id,
            "type": draw(st.one_of(st.sampled_from(KIND_WORDS), st.text(min_size=1, max_size=10))),
            "position": {"x": draw(st.floats(-50, 50)), "y": draw(st.floats(-50, 50))},
            "properties": [
                {
                    "name": draw(st.sampled_from(["color", "material", "size", "owner", "n"])),
                    "value": draw(VALUES),
                }
                for _ in range(draw(st.integers(0, 2)))
            ],
        }
        for object_id in ids
    ]
    room_count = draw(st.integers(0, 4))
    rooms = [
        {"id": f"room_{r}", "type": draw(st.sampled_from(ROOM_WORDS)), "objects": []}
        for r in range(room_count)
    ]
    for object_id in ids:
        owner = draw(st.integers(-1, room_count - 1))
        if owner >= 0:
            rooms[owner]["objects"].append(object_id)
    return MapIndex.build(parse_map({"rooms": rooms, "objects": objects}))


instructions = st.one_of(
    st.text(max_size=200),
    st.lists(INSTRUCTION_WORDS, max_size=30).map(" ".join),
    st.just(""),
    st.just("go to the chair " * 700),  # more than 10,000 characters
    st.text(alphabet=st.characters(categories=["Cc", "Cf", "Zs", "So"]), max_size=50),
)


def check(result: PlanResult, index: MapIndex) -> None:
    assert result.decision in DECISIONS
    for score in (
        result.risk.ambiguity,
        result.risk.hallucination,
        result.risk.semantic_conflict,
        result.risk.overall,
    ):
        assert 0.0 <= score <= 1.0
    if result.decision == "execute":
        assert result.plan and all(object_id in index.objects for object_id in result.plan)
    else:
        assert result.plan == []
    assert result.answer


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(instruction=instructions)
def test_any_instruction_on_the_bundled_home(instruction: str) -> None:
    index = open_map()
    check(build_navigator("ra-sgf", index).handle(instruction, Point(0.2, 4.0)), index)


@settings(
    max_examples=200,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(
    index=semantic_maps(), instruction=instructions, x=st.floats(-100, 100), y=st.floats(-100, 100)
)
def test_any_instruction_on_any_valid_map(
    index: MapIndex, instruction: str, x: float, y: float
) -> None:
    navigator = build_navigator("ra-sgf", index)
    check(navigator.handle(instruction, Point(x, y)), index)


@settings(max_examples=100, deadline=None)
@given(index=semantic_maps(), answers=st.lists(st.text(max_size=30), max_size=3))
def test_clarification_answers_never_break_the_pipeline(
    index: MapIndex, answers: list[str]
) -> None:
    navigator = build_navigator("ra-sgf", index)
    check(navigator.handle("go to the chair", None, answers=answers), index)  # type: ignore[call-arg]
