"""Each reading of a word by its neighbours (``tokens._NEIGHBOUR_RULES``) has a case here, and
the triggers that let a rule be skipped are exact: skipping changes no token of any home."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from trustnav import load_map
from trustnav.data import bundled_dataset_path, bundled_map_path
from trustnav.language import tokens as tokens_module
from trustnav.language.tokens import T, Token, tokenize
from trustnav.language.vocabulary import Vocabulary
from trustnav.map import MapIndex, parse_map

HOMES = Path(__file__).parent / "homes"


def _object(oid: str, kind: str, x: float) -> dict[str, object]:
    return {"id": oid, "type": kind, "position": {"x": x, "y": 1.0}, "properties": []}


HOME = {
    "rooms": [
        {"id": "wc", "type": "WC", "objects": ["toilet_1", "bed_1"]},
        {"id": "bedroom_a", "type": "Bedroom", "objects": ["desk_a"]},
        {"id": "bedroom_b", "type": "Bedroom", "objects": ["desk_b", "tv_1", "sofa_1"]},
    ],
    "objects": [
        _object("toilet_1", "toilet", 1.0),
        _object("bed_1", "bed", 2.0),
        _object("desk_a", "desk", 3.0),
        _object("desk_b", "desk", 4.0),
        _object("tv_1", "tv", 5.0),
        _object("sofa_1", "sofa", 6.0),
    ],
}
"""A WC (a room named by a kind's synonym) and bedrooms told apart by a letter."""


@pytest.fixture(scope="module")
def vocabulary() -> Vocabulary:
    return Vocabulary.build(MapIndex.build(parse_map(HOME)))


CASES: list[tuple[str, str, str, T | int | None]] = [
    # the class the rule gives the word (None: the rule drops it; a number: how many times the
    # rule makes the word stand)
    ("a number before a unit qualifies", "go to the 42 inch tv", "42", T.ADJECTIVE),
    ("purpose openers, prior to", "go to the sofa because it is late", "because", T.PURPOSE),
    ("a list's numbering", "1) kettle 2) sofa", "1", T.FILLER),
    ("a shade before a colour", "the light blue chair", "light", T.ADJECTIVE),
    ("a label before a colon", "spring round: the sofa", "spring", T.FILLER),
    ("a verb-noun in the verb slot", "stand next to the sofa", "stand", T.VERB),
    ("an unknown word used as a verb", "scoot over to the sofa", "scoot", T.VERB),
    ("an intensifier before a relation", "the lamp right by the sofa", "right", None),
    ("most far, more close", "the sofa that is the most far", "farthest", T.FARTHEST),
    ("phrases that rule out", "the sofa you can leave out", "leave out", T.SKIP),
    ("show them", "show them the sofa", "them", None),
    ("do before a noun phrase", "after the sofa do the fridge", "do", T.VERB),
    ("numbers of rooms in a list", "the lamps in bedrooms 1 and 2", "bedrooms", 2),
    ("one after a room with no number", "the desk then the kitchen one", "one", T.PRONOUN),
    ("a describing word before a thing", "the heated sofa", "heated", T.ADJECTIVE),
    ("the thing described", "the thing you sit on", "thing", T.UNKNOWN),
    ("a room's own name after a room preposition", "the bed in the wc", "wc", T.ROOM),
    ("a letter after a room names it", "the desk in bedroom b", "b", T.ROOM),
    ("a thing by its properties", "go to something white", "something", T.KIND),
]


def _classes(tokens: list[Token]) -> dict[str, T]:
    return {t.text: t.cls for t in tokens}


def _gives(tokens: list[Token], word: str, cls: T | int | None) -> bool:
    if isinstance(cls, int) and not isinstance(cls, T):
        return sum(t.text == word for t in tokens) == cls
    return _classes(tokens).get(word) is cls


@pytest.mark.parametrize(("rule", "text", "word", "cls"), CASES, ids=[c[0] for c in CASES])
def test_each_neighbour_rule_changes_its_word(
    monkeypatch: pytest.MonkeyPatch,
    vocabulary: Vocabulary,
    rule: str,
    text: str,
    word: str,
    cls: T | int | None,
) -> None:
    assert _gives(tokenize(text, vocabulary)[0], word, cls)
    without = tuple(r for r in tokens_module._NEIGHBOUR_RULES if r.name != rule)
    monkeypatch.setattr(tokens_module, "_NEIGHBOUR_RULES", without)
    assert not _gives(tokenize(text, vocabulary)[0], word, cls)  # the row does it


def test_every_neighbour_rule_has_a_case() -> None:
    assert sorted(r.name for r in tokens_module._NEIGHBOUR_RULES) == sorted(c[0] for c in CASES)


def _homes() -> list[tuple[Path, Path]]:
    found = [(bundled_map_path(), bundled_dataset_path())]
    found += [(d / "map.json", d / "dataset.json") for d in sorted(HOMES.iterdir())]
    return [(m, d) for m, d in found if m.exists() and d.exists()]


def _shape(tokens: list[Token]) -> list[tuple[object, ...]]:
    return [(t.text, t.word, t.cls, t.plural, t.number, t.phrase) for t in tokens]


def test_skipping_a_rule_whose_trigger_is_absent_changes_no_token(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    homes = []
    for map_path, dataset_path in _homes():
        vocabulary = Vocabulary.build(MapIndex.build(load_map(map_path)))
        queries = [e["query"] for e in json.loads(dataset_path.read_text())["dataset"]]
        homes.append((vocabulary, queries, [_shape(tokenize(q, vocabulary)[0]) for q in queries]))
    monkeypatch.setattr(tokens_module._NeighbourRule, "triggered", lambda *_: True)
    for vocabulary, queries, triggered in homes:
        assert [_shape(tokenize(q, vocabulary)[0]) for q in queries] == triggered
