"""Each row of the clause-splitting table has a sentence that makes it fire, and the clauses it
cuts: a new phrasing is a row in ``clauses.CLAUSE_RULES`` plus a case here.

A clause is written ``cue|words|flags`` (flags: first, last, either, correction, main for a
clause opened by a comma or a verb, colon); the rows of the matcher itself are tested at the end.
"""

from __future__ import annotations

from typing import Any

import pytest

from trustnav import load_map
from trustnav.data import bundled_map_path
from trustnav.language import clauses, order_phrases
from trustnav.language.clauses import CLAUSE_RULES, Clause, split_clauses
from trustnav.language.patterns import Matcher, Rule, of, words
from trustnav.language.tokens import T, Token, tokenize
from trustnav.language.vocabulary import Vocabulary
from trustnav.map import MapIndex


@pytest.fixture(scope="module")
def vocabulary() -> Vocabulary:
    return Vocabulary.build(MapIndex.build(load_map(bundled_map_path())))


@pytest.fixture
def fired(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The names of the clause rules that match, in the order they do."""
    names: list[str] = []
    first_match = clauses.CLAUSE_MATCHER.first_match

    def recording(state: Any, tokens: Any, i: int) -> Any:
        found = first_match(state, tokens, i)
        if found is not None:
            names.append(found[0].name)
        return found

    monkeypatch.setattr(clauses.CLAUSE_MATCHER, "first_match", recording)
    return names


FLAGS = {
    "first": "first",
    "last": "last",
    "either": "either",
    "correction": "correction",
    "opens_main": "main",
    "after_colon": "colon",
    "condition": "if",
}


def _shape(clause: Clause) -> str:
    flags = ",".join(short for name, short in FLAGS.items() if getattr(clause, name))
    return f"{clause.cue.value}|{' '.join(t.text for t in clause.tokens)}|{flags}"


CASES: list[tuple[str, str, list[str]]] = [
    (
        "the one after that is",
        "go to the tv, the one after that is the sofa",
        ["none|go to the tv|", "sequence|the sofa|main"],
    ),
    (
        "the one before that is",
        "go to the tv, and the one before that should be the sofa",
        ["none|go to the tv|", "before_previous|the sofa|main"],
    ),
    (
        "a condition",
        "go to it if the back door is open",
        ["none|go to it|", "none|the back door is open|if"],
    ),
    (
        "I'm after: looking for",
        "i am after my coat in the wardrobe",
        ["none|i am after my coat in the wardrobe|"],
    ),
    (
        "after, (afterwards)",
        "the closest chair, and after, the closest window",
        ["none|the closest chair|", "sequence|the closest window|main"],
    ),
    (
        "and after X (afterwards)",
        "go to the armchair and after the tv.",
        ["none|go to the armchair|", "sequence|the tv|"],
    ),
    (
        "a noun phrase right after a noun",
        "check the front door the back door last",
        ["none|check the front door|", "none|the back door|last,main"],
    ),
    (
        "correction: i mean",
        "the desk lamp, i mean the floor lamp",
        ["none|the desk lamp|", "none|the floor lamp|correction,main"],
    ),
    (
        "correction: i meant",
        "the desk lamp i meant the sofa",
        ["none|the desk lamp|", "none|the sofa|correction"],
    ),
    (
        "correction: not that one",
        "the desk lamp not that one the sofa",
        ["none|the desk lamp|", "none|the sofa|correction"],
    ),
    (
        "correction: no i said",
        "the desk lamp no i said the sofa",
        ["none|the desk lamp|", "none|the sofa|correction"],
    ),
    (
        "correction: i said",
        "the desk lamp, i said the sofa",
        ["none|the desk lamp|", "none|the sofa|correction,main"],
    ),
    (
        "correction: not that",
        "the desk lamp, not that, the sofa",
        ["none|the desk lamp|", "none|the sofa|correction,main"],
    ),
    (
        "to and a verb of doing is a purpose",
        "go to the kettle to clear the air, then the sofa",
        ["none|go to the kettle|", "sequence|the sofa|main"],
    ),
    (
        "to and a verb of doing is a purpose, known verb",
        "go to the kettle to make tea then the sofa",
        ["none|go to the kettle|", "sequence|the sofa|"],
    ),
    (
        "no + adjective is a description",
        "go to the sofa, no red chair",
        ["none|go to the sofa|", "none|no red chair|main"],
    ),
    (
        "correction: make it",
        "go to the tv, actually make it the sofa",
        ["none|go to the tv|", "none|the sofa|correction,main"],
    ),
    (
        "correction",
        "go to the chair no the sofa",
        ["none|go to the chair|", "none|the sofa|correction"],
    ),
    (
        "sentence end",
        "go to the sofa. the fridge",
        ["none|go to the sofa|", "sequence|the fridge|"],
    ),
    ("comma or colon", "kitchen: the fridge", ["none|kitchen|", "none|the fridge|main,colon"]),
    ("arrow", "sofa -> fridge", ["none|sofa|", "sequence|fridge|"]),
    ("bracket", "go to the bed (bedroom 2)", ["none|go to the bed bedroom 2|"]),
    ("or", "the sofa or the fridge", ["none|the sofa|", "alternative|the fridge|"]),
    ("and", "the sofa and the fridge", ["none|the sofa|", "none|the fridge|"]),
    (
        "either",
        "either the sofa or the fridge",
        ["none|the sofa|either", "alternative|the fridge|"],
    ),
    ("last", "go to the bed last", ["none|go to the bed|last"]),
    ("then", "go to the sofa then the fridge", ["none|go to the sofa|", "sequence|the fridge|"]),
    ("first", "first go to the sofa", ["none|go to the sofa|first"]),
    ("but", "the sofa but the fridge", ["none|the sofa|", "contrast|the fridge|"]),
    (
        "before that",
        "go to the sofa. before doing that, the fridge",
        ["none|go to the sofa|", "before_previous|the fridge|main"],
    ),
    (
        "actually before a break",
        "go to the sofa actually, then the fridge",
        ["none|go to the sofa|", "sequence|the fridge|main"],
    ),
    (
        "before either",
        "go to the sofa and the tv, but before either, the fridge",
        ["none|go to the sofa|", "none|the tv|", "contrast||first,main", "none|the fridge|main"],
    ),
    (
        "at last (finally)",
        "go to the sofa and at last the fridge",
        ["none|go to the sofa|", "sequence|the fridge|"],
    ),
    (
        "after to (afterwards)",
        "go to the sofa, after to the fridge",
        ["none|go to the sofa|", "sequence|to the fridge|main"],
    ),
    (
        "I mean, before an order word",
        "go to the bed, then, i mean after that, the wardrobe",
        ["none|go to the bed|", "sequence|the wardrobe|main"],
    ),
    (
        "X, I mean",
        "go to the sofa, the blue armchair i mean",
        ["none|go to the sofa|", "none|the blue armchair|correction,main"],
    ),
    (
        "a subject right after a noun",
        "go to the kids desk i left my pens",
        ["none|go to the kids desk|", "none|i left my pens|main"],
    ),
    (
        "there is, after something named",
        "go to the sofa there is a cat on it",
        ["none|go to the sofa|", "none|there is a cat on it|main"],
    ),
    (
        "before all of that",
        "go to the sofa, and before any of that the fridge",
        ["none|go to the sofa|", "none|the fridge|first,main"],
    ),
    (
        "before that, opening",
        "go to the sofa, but before that coffee table",
        ["none|go to the sofa|", "before_previous|coffee table|main"],
    ),
    (
        "X before Y",
        "go to the sofa before the fridge",
        ["none|go to the sofa|", "before_next|the fridge|"],
    ),
    (
        "before Y, X",
        "before the fridge, go to the sofa",
        ["subordinate_before|the fridge|", "none|go to the sofa|main"],
    ),
    (
        "after that",
        "go to the sofa, after that the fridge",
        ["none|go to the sofa|", "sequence|the fridge|main"],
    ),
    (
        "X after Y",
        "go to the sofa after the fridge",
        ["none|go to the sofa|", "after_previous|the fridge|"],
    ),
    (
        "X, but only after Y",
        "go to the sofa, but only after the fridge",
        ["none|go to the sofa|", "contrast|only|main", "after_sentence|the fridge|"],
    ),
    (
        "after Y, X",
        "after the fridge, go to the sofa",
        ["subordinate_after|the fridge|", "none|go to the sofa|main"],
    ),
    (
        "finish at",
        "go to the sofa and finish at the fridge",
        ["none|go to the sofa|", "sequence|the fridge|"],
    ),
    ("start with", "start with the sofa", ["none|the sofa|first"]),
    (
        "a verb opens the main clause",
        "go to the sofa check the fridge",
        ["none|go to the sofa|", "none|check the fridge|main"],
    ),
]


@pytest.mark.parametrize(("rule", "text", "clauses"), CASES, ids=[c[0] for c in CASES])
def test_each_clause_rule_fires_and_cuts_its_clauses(
    vocabulary: Vocabulary, fired: list[str], rule: str, text: str, clauses: list[str]
) -> None:
    found = split_clauses(tokenize(text, vocabulary)[0])
    assert rule in fired
    assert [_shape(c) for c in found] == clauses


def test_every_clause_rule_has_a_case() -> None:
    assert sorted(r.name for r in CLAUSE_RULES) == sorted(c[0] for c in CASES)


def test_a_purpose_clause_is_skipped_up_to_the_next_break(vocabulary: Vocabulary) -> None:
    text = "go to the sofa so that you can check the cushions, then the fridge"
    found = split_clauses(tokenize(text, vocabulary)[0])
    assert [_shape(c) for c in found] == ["none|go to the sofa|", "sequence|the fridge|main"]


def test_a_named_thing_after_before_that_is_a_target_not_a_back_reference(
    vocabulary: Vocabulary, fired: list[str]
) -> None:
    found = split_clauses(tokenize("go to the sofa before that coffee table", vocabulary)[0])
    assert "before that" not in fired
    assert [_shape(c) for c in found][1] == "before_next|that coffee table|"


def test_correction_needs_something_to_correct(vocabulary: Vocabulary, fired: list[str]) -> None:
    split_clauses(tokenize("wait by the sofa", vocabulary)[0])
    assert not any(name.startswith("correction") for name in fired)


ORDER_CASES: list[tuple[str, str, str, set[int]]] = [
    ("sentence end", "go to the sofa. the fridge in any order", "go to the sofa . the fridge", {1}),
    (
        "whichever sink is closer",
        "go to whichever sink is closer",
        "go to nearest sink",
        set(),
    ),
    (
        "whichever is closer first",
        "the sofa or the fridge, whichever is closer first, then the tv",
        "the sofa or the fridge , , then the tv",
        {0},
    ),
    (
        "whichever is closer",
        "the sofa and the fridge, whichever is closer",
        "the sofa and the fridge ,",
        {0},
    ),
    (
        "whichever, by what cannot be seen",
        "the sofa or the fridge, whichever has the remote on it",
        "the sofa or the fridge ,",
        set(),
    ),
    (
        "in any order",
        "visit the sofa and the fridge in any order",
        "visit the sofa and the fridge",
        {0},
    ),
    ("nearest first", "visit all the chairs, nearest one first", "visit all the chairs ,", {0}),
    ("farthest first", "visit all the chairs, farthest one first", "visit all the chairs ,", {0}),
]


@pytest.mark.parametrize(
    ("rule", "text", "kept", "sentences"), ORDER_CASES, ids=[c[0] for c in ORDER_CASES]
)
def test_each_order_phrase_rule_fires(
    monkeypatch: pytest.MonkeyPatch,
    vocabulary: Vocabulary,
    rule: str,
    text: str,
    kept: str,
    sentences: set[int],
) -> None:
    names: list[str] = []
    first_match = order_phrases.ORDER_PHRASE_MATCHER.first_match

    def recording(state: Any, tokens: Any, i: int) -> Any:
        found = first_match(state, tokens, i)
        if found is not None:
            names.append(found[0].name)
        return found

    monkeypatch.setattr(order_phrases.ORDER_PHRASE_MATCHER, "first_match", recording)
    phrases = order_phrases.drop_order_phrases(tokenize(text, vocabulary)[0])
    assert rule in names
    unordered = phrases.any_order | phrases.whichever  # "whichever" leaves its list unordered
    assert (" ".join(t.text for t in phrases.kept), unordered) == (kept, sentences)
    assert phrases.farthest_first == (rule == "farthest first")


def test_every_order_phrase_rule_has_a_case() -> None:
    assert sorted(r.name for r in order_phrases.ORDER_PHRASE_RULES) == sorted(
        c[0] for c in ORDER_CASES
    )


def test_the_order_given_is_dropped_without_marking_the_sentence(vocabulary: Vocabulary) -> None:
    phrases = order_phrases.drop_order_phrases(
        tokenize("visit the sofa and the fridge in the order given", vocabulary)[0]
    )
    assert " ".join(t.text for t in phrases.kept) == "visit the sofa and the fridge given"
    assert phrases.any_order == set()


# --- the matcher ------------------------------------------------------------------------


def _tokens(*spec: tuple[str, T]) -> list[Token]:
    return [Token(text=text, word=text, cls=cls) for text, cls in spec]


def test_the_first_rule_in_table_order_wins() -> None:
    noted: list[str] = []
    rules: list[Rule[list[str]]] = [
        Rule("specific", (words("then"),), lambda s, i, e: s.append("specific")),
        Rule("general", (of(T.SEQUENCE),), lambda s, i, e: s.append("general")),
    ]
    for table in (rules, rules[::-1]):
        found = Matcher(table).first_match(noted, _tokens(("then", T.SEQUENCE)), 0)
        assert found is not None
        found[0].action(noted, 0, found[1])
    assert noted == ["specific", "general"]


def test_a_star_is_greedy_and_lookahead_is_not_consumed() -> None:
    rule: Rule[None] = Rule(
        "before that",
        (words("before"), of(T.FILLER, star=True), words("that")),
        lambda s, i, e: None,
        ahead=(of(T.KIND, end_ok=True),),
    )
    tokens = _tokens(("before", T.BEFORE), ("um", T.FILLER), ("that", T.DEFINITE))
    assert rule.end(tokens, 0) == 3  # the end of the clause satisfies ``end_ok``
    assert rule.end([*tokens, Token("sofa", "sofa", T.KIND)], 0) == 3
    assert rule.end([*tokens, Token(",", ",", T.PUNCT)], 0) is None


def test_a_failing_guard_passes_to_the_next_rule() -> None:
    rules: list[Rule[bool]] = [
        Rule("guarded", (of(T.VERB),), lambda s, i, e: None, when=lambda s: s),
        Rule("fallback", (of(T.VERB),), lambda s, i, e: None),
    ]
    tokens = _tokens(("go", T.VERB))
    for state, name in ((True, "guarded"), (False, "fallback")):
        found = Matcher(rules).first_match(state, tokens, 0)
        assert found is not None and found[0].name == name


def test_a_table_rejects_two_rules_of_one_name_and_a_rule_that_starts_with_a_star() -> None:
    plain: Rule[None] = Rule("a", (of(T.VERB),), lambda s, i, e: None)
    with pytest.raises(ValueError, match="own name"):
        Matcher([plain, plain])
    with pytest.raises(ValueError, match="one plain token"):
        Matcher([Rule("b", (of(T.VERB, star=True),), lambda s, i, e: None)])
