"""The English word lists are data: each word has one job, so that no rule silently wins."""

from __future__ import annotations

from collections import Counter
from itertools import combinations
from types import ModuleType

import pytest

from trustnav.language import english
from trustnav.language.lexicon import ENGLISH, Lexicon, LexiconError


def _repeated(items: list[str]) -> list[str]:
    return sorted(p for p, n in Counter(items).items() if n > 1)


@pytest.mark.parametrize("groups", ["kind_synonyms", "room_synonyms"])
def test_no_phrase_is_in_two_synonym_groups(groups: str) -> None:
    assert _repeated([p for group in getattr(ENGLISH, groups) for p in set(group)]) == []


def test_no_phrase_names_both_a_kind_and_a_room() -> None:
    kinds = {p for group in ENGLISH.kind_synonyms for p in group}
    rooms = {p for group in ENGLISH.room_synonyms for p in group}
    assert sorted(kinds & rooms) == []


def test_no_compound_is_listed_twice() -> None:
    assert _repeated(list(ENGLISH.known_compounds)) == []


MEANINGFUL = [
    "sequence_cues",
    "first_cues",
    "any_order_words",
    "determiners_definite",
    "determiners_indefinite",
    "quantifiers_all",
    "prepositions",
    "conjunctions",
    "pronouns_anaphoric",
    "negations",
    "navigation_verbs",
    "purpose_verbs",
    "nearest_words",
    "farthest_words",
    "skip_words",
    "room_nouns",
    "household_nouns",
]


@pytest.mark.parametrize("name", MEANINGFUL)
def test_fillers_never_overlap_a_word_class_that_carries_meaning(name: str) -> None:
    assert sorted(ENGLISH.filler & getattr(ENGLISH, name)) == []


FIXED_CLASSES = [
    "sequence_cues",
    "sequence_ordinal_adverbs",
    "first_cues",
    "negations",
    "skip_words",
    "determiners_definite",
    "determiners_indefinite",
    "quantifiers_all",
    "nearest_words",
    "farthest_words",
    "pronouns_anaphoric",
    "conjunctions",
]
"""The tables that give a word its token class: a word in two would take the first silently."""


@pytest.mark.parametrize(("a", "b"), list(combinations(FIXED_CLASSES, 2)))
def test_the_word_classes_are_disjoint(a: str, b: str) -> None:
    assert sorted(getattr(ENGLISH, a) & getattr(ENGLISH, b)) == []


def test_a_verb_is_of_navigation_or_of_purpose_not_both() -> None:
    assert sorted(ENGLISH.navigation_verbs & ENGLISH.purpose_verbs) == []


def test_each_adjective_describes_one_attribute() -> None:
    for (a, x), (b, y) in combinations(ENGLISH.adjective_classes.items(), 2):
        assert sorted(x & y) == [], (a, b)


def test_a_canonical_adjective_is_its_own_canonical_form_and_keeps_the_class() -> None:
    for word, canonical in ENGLISH.adjective_canonical.items():
        assert ENGLISH.canonical_adjective(canonical) == canonical, word
        assert ENGLISH.adjective_class(word) == ENGLISH.adjective_class(canonical), word


ROOM_AND_THING = {"staircase", "cellar", "sauna"}
"""Words that name a room and also a thing inside one ("the sauna in the basement")."""


def test_room_nouns_and_household_nouns_share_only_the_words_that_are_both() -> None:
    assert ENGLISH.room_nouns & ENGLISH.household_nouns == ROOM_AND_THING


def test_the_ordering_cues_are_disjoint() -> None:
    assert not ENGLISH.sequence_cues & ENGLISH.first_cues


def test_homophones_never_map_a_word_to_itself_or_to_another_misheard_word() -> None:
    assert all(heard != meant for heard, meant in ENGLISH.homophones.items())
    assert not set(ENGLISH.homophones) & set(ENGLISH.homophones.values())


def test_a_typo_fix_never_rewrites_a_word_the_lexicon_knows() -> None:
    assert sorted(set(ENGLISH.common_typos) & ENGLISH.known_words) == []


def test_exclusive_value_groups_use_canonical_adjectives() -> None:
    for group in ENGLISH.exclusive_values:
        assert all(ENGLISH.canonical_adjective(w) == w for w in group), group


def test_exclusive_value_groups_share_only_a_word_with_two_opposites() -> None:
    shared = [a & b for a, b in combinations(ENGLISH.exclusive_values, 2) if a & b]
    assert shared == [{"short"}]  # short is the opposite of tall and of long


def test_the_look_ups_are_built_from_the_tables() -> None:
    assert ENGLISH.adjective_class("wooden") == "material"
    assert ENGLISH.adjective_class("huge") == "size"
    assert ENGLISH.comparatives["biggest"] == ("size", 1)  # compared, not matched
    assert ENGLISH.synonym_words("television") == {"tv", "telly"}
    assert ENGLISH.cancel_by_first["never"] == (("never", "mind"),)
    assert "espresso" in ENGLISH.noun_parts  # a word of "espresso machine"
    assert {"whichever", "don't"} <= ENGLISH.known_words


def test_a_language_module_without_a_table_is_refused_with_its_name() -> None:
    partial = ModuleType("klingon")
    for name in dir(english):
        if name.isupper() and name != "HOMOPHONES":
            setattr(partial, name, getattr(english, name))
    with pytest.raises(LexiconError, match="klingon lacks the table HOMOPHONES"):
        Lexicon.from_module(partial)
