"""Each row of the disfluency table (``text.DISFLUENCIES``) has speech that makes it fire and
what it is read as; words that only look disfluent are left as they are."""

from __future__ import annotations

import pytest

from trustnav import build_navigator, load_map
from trustnav.data import bundled_map_path
from trustnav.geometry import Point
from trustnav.language import text
from trustnav.language.text import normalize
from trustnav.map import MapIndex

CASES = [
    ("a stutter", "g-go to the k-k-kitchen sink", "go to the kitchen sink"),
    ("a word cut off and said again", "go to the ward- the wardrobe", "go to the wardrobe"),
    (
        "a false start before a pause",
        "go to the bath... bathroom mirror",
        "go to the bathroom mirror",
    ),
    ("words said again", "the tv in the in the living room", "the tv in the living room"),
]


@pytest.mark.parametrize(("rule", "said", "meant"), CASES, ids=[c[0] for c in CASES])
def test_each_disfluency_rule_reads_speech_as_meant(rule: str, said: str, meant: str) -> None:
    pattern = next(p for name, p, _ in text.DISFLUENCIES if name == rule)
    assert pattern.search(said)
    assert normalize(said) == meant


def test_every_disfluency_rule_has_a_case() -> None:
    assert sorted(name for name, _, _ in text.DISFLUENCIES) == sorted(c[0] for c in CASES)


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("the the the sofa", "the sofa"),
        ("the front... the front door", "the front door"),
        ("the tumble dry- dryer", "the tumble dryer"),
    ],
)
def test_repeats_and_restarts_are_read_once(said: str, meant: str) -> None:
    assert normalize(said) == meant


@pytest.mark.parametrize(
    "said",
    [
        "the x-ray machine",
        "the t-shirt drawer",
        "the shower, shower first",  # a list said again is the order rules' to read
        "the sink in the utility, the utility room sink i mean",
        "the bedroom 2 2",
    ],
)
def test_words_that_only_look_disfluent_are_kept(said: str) -> None:
    assert normalize(said) == said


def test_disfluent_speech_reaches_the_object_meant() -> None:
    index = MapIndex.build(load_map(bundled_map_path()))
    gate = build_navigator("ra-sgf", index)
    start = index.start or Point(0.0, 0.0)
    plain = gate.handle("go to the kitchen sink", start)
    assert plain.decision == "execute"
    for said in ("g-go to the k-k-kitchen s-sink", "go to the the kit- kitchen sink"):
        assert gate.handle(said, start).plan == plain.plan


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("go to the sofa comma then the fridge full stop", "go to the sofa , then the fridge ."),
        ("the bed in bedroom number two period", "the bed in bedroom two ."),
        ("number one the sofa number two the tv", "1) the sofa 2) the tv"),
        ("the armchair open bracket the red one close bracket", "the armchair ( the red one )"),
        ("new line kitchen colon sink", ", kitchen : sink"),
        ("what she calls quote the big telly unquote", "what she calls the big telly"),
    ],
)
def test_punctuation_said_to_dictation_is_read_as_its_marks(said: str, meant: str) -> None:
    assert " ".join(normalize(said).split()) == meant


def test_a_period_of_time_is_no_full_stop() -> None:
    assert normalize("for a period of time") == "for a period of time"


def test_a_word_spelt_out_is_read_where_it_spells_a_word_of_the_map() -> None:
    index = MapIndex.build(load_map(bundled_map_path()))
    gate = build_navigator("ra-sgf", index)
    start = index.start or Point(0.0, 0.0)
    for said, plain_words in (
        ("go to the f r i d g e", "go to the fridge"),
        ("the tee vee", "the tv"),
    ):
        spelt, plain = gate.handle(said, start), gate.handle(plain_words, start)
        assert (spelt.decision, spelt.plan) == (plain.decision, plain.plan)
