"""The English word lists are data: each word has one job, so that no rule silently wins."""

from __future__ import annotations

from collections import Counter

import pytest

from trustnav.language import lexicon


@pytest.mark.parametrize("groups", ["KIND_SYNONYMS", "ROOM_SYNONYMS"])
def test_no_phrase_is_in_two_synonym_groups(groups: str) -> None:
    counts = Counter(p for group in getattr(lexicon, groups) for p in set(group))
    assert [p for p, n in counts.items() if n > 1] == []


MEANINGFUL = [
    "SEQUENCE_CUES",
    "FIRST_CUES",
    "DETERMINERS_DEFINITE",
    "DETERMINERS_INDEFINITE",
    "QUANTIFIERS_ALL",
    "PREPOSITIONS",
    "CONJUNCTIONS",
    "PRONOUNS_ANAPHORIC",
    "NEGATIONS",
    "NAVIGATION_VERBS",
    "PURPOSE_VERBS",
    "NEAREST_WORDS",
    "FARTHEST_WORDS",
    "SKIP_WORDS",
]


@pytest.mark.parametrize("name", MEANINGFUL)
def test_fillers_never_overlap_a_word_class_that_carries_meaning(name: str) -> None:
    assert sorted(lexicon.FILLER & getattr(lexicon, name)) == []


def test_the_ordering_cues_are_disjoint() -> None:
    assert not lexicon.SEQUENCE_CUES & lexicon.FIRST_CUES


def test_homophones_never_map_a_word_to_itself() -> None:
    assert all(heard != meant for heard, meant in lexicon.HOMOPHONES.items())


def test_exclusive_value_groups_use_canonical_adjectives() -> None:
    for group in lexicon.EXCLUSIVE_VALUES:
        assert all(lexicon.canonical_adjective(w) == w for w in group), group
