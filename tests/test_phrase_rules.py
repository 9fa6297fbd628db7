"""Each row of the noun-phrase table (``noun_phrases.PHRASE_RULES``) has a phrase that makes it fire
and the mention it reads; a new way of saying a thing is a row plus a case here."""

from __future__ import annotations

import dataclasses
import json
from typing import Any

import pytest

from trustnav.data import bundled_map_path
from trustnav.language import noun_phrases
from trustnav.language.tokens import tokenize
from trustnav.language.vocabulary import Vocabulary
from trustnav.map import MapIndex
from trustnav.map.loader import parse_map


@pytest.fixture(scope="module")
def vocabulary() -> Vocabulary:
    """The bundled home's words, and a landing whose name says its floor."""
    data = json.loads(bundled_map_path().read_text(encoding="utf-8"))
    data["rooms"].append({"id": "landing", "type": "Upstairs Landing", "objects": ["plant_up"]})
    data["objects"].append({"id": "plant_up", "type": "plant", "position": {"x": 30, "y": 30}})
    return Vocabulary.build(MapIndex.build(parse_map(data)))


@pytest.fixture
def fired(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The names of the phrase rules that match, in the order they do."""
    names: list[str] = []
    first_match = noun_phrases.PHRASE_MATCHER.first_match

    def recording(state: Any, tokens: Any, i: int) -> Any:
        found = first_match(state, tokens, i)
        if found is not None:
            names.append(found[0].name)
        return found

    monkeypatch.setattr(noun_phrases.PHRASE_MATCHER, "first_match", recording)
    return names


def _plain(value: Any) -> Any:
    """A parsed value as plain data without its defaults, whether the parse model is made of
    pydantic models or of dataclasses."""
    if hasattr(value, "model_dump"):
        return value.model_dump(exclude_defaults=True)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            f.name: _plain(v)
            for f in dataclasses.fields(value)
            if (v := getattr(value, f.name)) != f.default
        }
    if isinstance(value, tuple):
        return tuple(_plain(v) for v in value)
    return value


CASES: list[tuple[str, str, dict[str, Any]]] = [
    (
        "after the head, a qualifier starts the next phrase",
        "kettle 2",
        {"text": "kettle", "head": ("kettle",)},
    ),
    (
        "after a room word, a determiner or an id starts the next phrase",
        "the kitchen the sofa",
        {"text": "the kitchen", "room": {"words": ("kitchen",)}},
    ),
    ("definite", "the sofa", {"text": "the sofa", "head": ("sofa",)}),
    ("indefinite", "a chair", {"text": "a chair", "head": ("chair",), "quantity": "any"}),
    (
        "all, every, both",
        "both chairs",
        {"text": "both chairs", "head": ("chair",), "quantity": "all", "count": 2},
    ),
    (
        "one of",
        "one of the chairs",
        {"text": "one of the chairs", "head": ("chair",), "quantity": "any"},
    ),
    (
        "two of",
        "two of the chairs",
        {"text": "two of the chairs", "head": ("chair",), "quantity": "all", "count": 2},
    ),
    (
        "the nearest of",
        "the nearest of the chairs",
        {
            "text": "the nearest of the chairs",
            "head": ("chair",),
            "relation": {"kind": "nearest"},
            "quantity": "any",
        },
    ),
    (
        "the bigger of",
        "the bigger of the two chairs",
        {"text": "the bigger of the two chairs", "head": ("chair",), "modifiers": ("bigger",)},
    ),
    (
        "a room's number",
        "bedroom 2",
        {"text": "bedroom 2", "room": {"words": ("bedroom",), "number": 2}},
    ),
    (
        "a count",
        "two chairs",
        {"text": "two chairs", "head": ("chair",), "quantity": "all", "count": 2},
    ),
    (
        "a count of the nearest",
        "the two nearest chairs",
        {
            "text": "the two nearest chairs",
            "head": ("chair",),
            "quantity": "all",
            "count": 2,
            "relation": {"kind": "nearest"},
        },
    ),
    (
        "one before a floor",
        "the one upstairs",
        {"text": "the one upstairs", "refines": True, "room": {"words": ("upstairs",)}},
    ),
    (
        "one, a pronoun",
        "the one in the kitchen",
        {"text": "the one in the kitchen", "room": {"words": ("kitchen",)}, "refines": True},
    ),
    ("a number that counts nothing", "the 3", {"text": "the"}),
    (
        "after 'the one', a superlative qualifies what follows",
        "the one nearest the fridge",
        {
            "text": "the one nearest the fridge",
            "refines": True,
            "relation": {
                "kind": "nearest",
                "reference": {"text": "the fridge", "head": ("fridge",)},
            },
        },
    ),
    (
        "one, ones",
        "the red ones",
        {"text": "the red ones", "modifiers": ("red",), "quantity": "all", "refines": True},
    ),
    (
        "ordinal",
        "the second bedroom",
        {"text": "the second bedroom", "room": {"words": ("bedroom",), "number": 2}},
    ),
    (
        "superlative",
        "the second closest chair",
        {
            "text": "the second closest chair",
            "head": ("chair",),
            "relation": {"kind": "nearest", "rank": 2},
        },
    ),
    (
        "adjective",
        "the red chair",
        {"text": "the red chair", "head": ("chair",), "modifiers": ("red",)},
    ),
    (
        "room word",
        "the kids room desk",
        {"text": "the kids room desk", "head": ("desk",), "room": {"words": ("kid", "room")}},
    ),
    (
        "unit",
        "the 42 inch tv",
        {"text": "the 42 inch tv", "head": ("tv",), "measures": (("42", "inch"),)},
    ),
    ("kind", "the coffee table", {"text": "the coffee table", "head": ("coffee", "table")}),
    ("object id", "mirror_eh_1 please", {"text": "mirror_eh_1", "head": ("mirror_eh_1",)}),
]


@pytest.mark.parametrize(("rule", "text", "mention"), CASES, ids=[c[0] for c in CASES])
def test_each_phrase_rule_fires_and_reads_its_mention(
    vocabulary: Vocabulary, fired: list[str], rule: str, text: str, mention: dict[str, Any]
) -> None:
    found = noun_phrases.ClauseParser(tokenize(text, vocabulary)[0]).noun_phrase()
    assert rule in fired
    assert found is not None and _plain(found) == mention


def test_every_phrase_rule_has_a_case() -> None:
    assert sorted(r.name for r in noun_phrases.PHRASE_RULES) == sorted(c[0] for c in CASES)


QUALIFIER_CASES: list[tuple[str, str, dict[str, Any]]] = [
    (
        "not in the den, not white",
        "the armchair not in the kitchen",
        {"head": ("armchair",), "not_rooms": ({"words": ("kitchen",)},)},
    ),
    ("that used to be", "the rug that used to be under the sofa", {"head": ("rug",)}),
    (
        "that is, located",
        "the sofa located in the kitchen",
        {"head": ("sofa",), "room": {"words": ("kitchen",)}},
    ),
    (
        "an adjective after a linker",
        "the wardrobe that is white",
        {"head": ("wardrobe",), "modifiers": ("white",)},
    ),
    (
        "down in, up in",
        "the sofa down in the kitchen",
        {"head": ("sofa",), "room": {"words": ("kitchen",)}},
    ),
    (
        "in front of",
        "the chair in front of the tv",
        {
            "head": ("chair",),
            "relation": {"kind": "near", "reference": {"text": "the tv", "head": ("tv",)}},
        },
    ),
    (
        "in the corner of a room",
        "the sofa in the corner of the kitchen",
        {"head": ("sofa",), "room": {"words": ("kitchen",)}},
    ),
    (
        "a room after in or of",
        "the sofa in the kitchen",
        {"head": ("sofa",), "room": {"words": ("kitchen",)}},
    ),
    ("there", "the lamp there", {"head": ("lamp",), "room": {"anaphoric": True}}),
    (
        "a floor after the noun",
        "the plant upstairs",
        {"head": ("plant",), "room": {"words": ("upstairs",)}},
    ),
    (
        "a room that ends the phrase",
        "the sink bathroom",
        {"head": ("sink",), "room": {"words": ("bathroom",)}},
    ),
    (
        "a property word after the noun",
        "the wardrobe white",
        {"head": ("wardrobe",), "modifiers": ("white",)},
    ),
    (
        "of a material",
        "the bookshelf of wood",
        {"head": ("bookshelf",), "modifiers": ("wood",)},
    ),
    (
        "is the closest one",
        "the chair that is the farthest one",
        {"head": ("chair",), "relation": {"kind": "farthest"}},
    ),
    (
        "closest to, farthest from",
        "the chair farthest from the door",
        {
            "head": ("chair",),
            "relation": {"kind": "farthest", "reference": {"text": "the door", "head": ("door",)}},
        },
    ),
    (
        "the reference of a relation",
        "the closest chair to the tv",
        {
            "head": ("chair",),
            "relation": {"kind": "nearest", "reference": {"text": "the tv", "head": ("tv",)}},
        },
    ),
    (
        "on the left of",
        "the lamp on the left of the sofa",
        {
            "head": ("lamp",),
            "relation": {
                "kind": "direction",
                "reference": {"text": "the sofa", "head": ("sofa",)},
            },
        },
    ),
    (
        "next to, near",
        "the lamp next to the sofa",
        {
            "head": ("lamp",),
            "relation": {"kind": "near", "reference": {"text": "the sofa", "head": ("sofa",)}},
        },
    ),
    ("over 50 watts", "the lamp over 50 watts", {"head": ("lamp",)}),
    ("with, made of", "the table made of oak", {"head": ("table",), "modifiers": ("oak",)}),
    ("of what it holds", "the plant of ferns", {"head": ("plant",), "holds": ("fern",)}),
    (
        "where it is kept",
        "the wardrobe where we keep the blankets",
        {"head": ("wardrobe",), "holds": ("blanket",)},
    ),
]


@pytest.mark.parametrize(
    ("text", "mention"),
    [
        ("the table with the books on it", {"head": ("table",), "holds": ("book",)}),
        ("the wardrobe with the coats in", {"head": ("wardrobe",), "holds": ("coat",)}),
        (
            "the wardrobe with the coats on in the kitchen",
            {"head": ("wardrobe",), "holds": ("coat",), "room": {"words": ("kitchen",)}},
        ),
        ("the wardrobe where the coats are", {"head": ("wardrobe",), "holds": ("coat",)}),
        ("the drawers of the oak desk", {"head": ("drawer",)}),
    ],
)
def test_what_a_thing_holds_is_read_apart_from_its_properties(
    vocabulary: Vocabulary, text: str, mention: dict[str, Any]
) -> None:
    found = noun_phrases.ClauseParser(tokenize(text, vocabulary)[0]).noun_phrase()
    assert found is not None
    plain = _plain(found)
    assert {k: plain.get(k) for k in mention} == mention


@pytest.fixture
def qualifiers_fired(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The names of the qualifier rules that match, in the order they do."""
    names: list[str] = []
    first_match = noun_phrases.QUALIFIER_MATCHER.first_match

    def recording(state: Any, tokens: Any, i: int) -> Any:
        found = first_match(state, tokens, i)
        if found is not None:
            names.append(found[0].name)
        return found

    monkeypatch.setattr(noun_phrases.QUALIFIER_MATCHER, "first_match", recording)
    return names


@pytest.mark.parametrize(
    ("rule", "text", "mention"), QUALIFIER_CASES, ids=[c[0] for c in QUALIFIER_CASES]
)
def test_each_qualifier_rule_fires_and_qualifies_the_mention(
    vocabulary: Vocabulary,
    qualifiers_fired: list[str],
    rule: str,
    text: str,
    mention: dict[str, Any],
) -> None:
    found = noun_phrases.ClauseParser(tokenize(text, vocabulary)[0]).noun_phrase()
    assert rule in qualifiers_fired
    assert found is not None
    assert _plain(found) == {"text": text, **mention}


def test_every_qualifier_rule_has_a_case() -> None:
    assert sorted(r.name for r in noun_phrases.QUALIFIER_RULES) == sorted(
        c[0] for c in QUALIFIER_CASES
    )


def test_a_room_that_does_not_end_the_phrase_is_not_this_phrase_s(vocabulary: Vocabulary) -> None:
    found = noun_phrases.ClauseParser(
        tokenize("the sink bathroom please", vocabulary)[0]
    ).noun_phrase()
    assert found is not None and found.room is None and found.text == "the sink"


def test_a_relation_without_its_reference_keeps_only_its_kind(vocabulary: Vocabulary) -> None:
    found = noun_phrases.ClauseParser(tokenize("the closest chair to", vocabulary)[0]).noun_phrase()
    assert found is not None and found.relation is not None
    assert (found.relation.kind, found.relation.reference, found.text) == (
        "nearest",
        None,
        "the closest chair to",
    )


def test_a_word_no_rule_takes_ends_the_phrase(vocabulary: Vocabulary) -> None:
    found = noun_phrases.ClauseParser(tokenize("the sofa please", vocabulary)[0]).noun_phrase()
    assert found is not None and found.text == "the sofa"
