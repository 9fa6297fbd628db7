"""Typo correction that never turns an absent thing into a present one.

A word is corrected only if it is unknown to the lexicon and the map, is not a common English
word (wordfreq), and lies within a small edit distance of exactly one map word. "piano" stays
"piano" even in a home with a "pan"; "refridgerator" becomes "refrigerator".
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable
from functools import lru_cache

COMMON_WORD_ZIPF = 3.0
"""Words at least this frequent (about once per 100,000 words of English) are real words, not typos."""


def max_edits(word: str) -> int:
    if len(word) < 4:
        return 0
    return 1 if len(word) < 8 else 2


def preload() -> None:
    """Load the word frequencies now (about 0.3 s) rather than on the first typo: for servers."""
    is_common_english_word("preload")


@lru_cache(maxsize=4096)
def is_common_english_word(word: str) -> bool:
    return _zipf(word) >= COMMON_WORD_ZIPF


ENGLISH_WORD_ZIPF = 2.0
"""A word this frequent is a word of English ("wellies", 2.45), never taken for a typo of a map
word ("telly"); typos are rarer ("refridgerator" 1.28, "bycicle" 1.23, "mirrow" 0)."""


@lru_cache(maxsize=4096)
def _is_english_word(word: str) -> bool:
    return _zipf(word) >= ENGLISH_WORD_ZIPF


def _zipf(word: str) -> float:
    from wordfreq import zipf_frequency  # loaded only when a typo candidate appears

    return float(zipf_frequency(word, "en"))


def correct_typo(
    word: str, vocabulary_words: Iterable[str], preferred: Collection[str] = ()
) -> str | None:
    """The one map word ``word`` is a typo of, or None.

    A tie between map words is broken in favour of ``preferred`` words (the map's own names,
    not synonyms the lexicon adds), and otherwise left uncorrected.
    """
    limit = max_edits(word)
    if not limit or not word.isalpha():
        return None
    # rapidfuzz is loaded only when a word is unknown, so that `trustnav plan` starts fast
    from rapidfuzz import process
    from rapidfuzz.distance import OSA

    matches = process.extract(
        word,
        vocabulary_words,
        scorer=OSA.distance,  # type: ignore[arg-type]  # rapidfuzz's stub wants a float scorer
        score_cutoff=limit,
        limit=5,
    )
    if not matches:
        return None
    best_distance = matches[0][1]
    best = sorted({m[0] for m in matches if m[1] == best_distance})
    if len(best) > 1:
        best = [w for w in best if w in preferred]
    if len(best) != 1 or best[0] == word:
        return None
    if _is_english_word(word):
        return None
    return best[0]


COMPOUND_EDITS = 2
"""In a two-word kind the other word anchors the reading: up to two edits ("ironing bored")."""


def correct_in_compound(
    first: str, second: str, phrases: Iterable[tuple[str, ...]], known: Callable[[str], bool]
) -> tuple[str, str] | None:
    """The map's two-word kind that ``first second`` mishears, if exactly one is that close.

    One word must match exactly and the other differ by at most two edits ("toy chess" for a
    toy chest, "filling cabinet" for a filing cabinet); speech recognisers give real words, so
    the English-word test of :func:`correct_typo` does not apply here.
    """
    found = set()
    for phrase in phrases:
        if len(phrase) != 2 or phrase == (first, second):
            continue
        a, b = phrase
        if a == first and _close(second, b, known):
            found.add(phrase)
        elif b == second and _close(first, a, known):
            found.add(phrase)
    if len(found) != 1:
        return None
    a, b = found.pop()
    return a, b


def _close(heard: str, meant: str, known: Callable[[str], bool]) -> bool:
    """``heard`` may be a mishearing of ``meant``: long enough, near, and no word of its own."""
    if len(heard) < 4 or known(heard):
        return False
    from rapidfuzz.distance import OSA

    return OSA.distance(heard, meant) <= COMPOUND_EDITS


CLIPPING_ZIPF = 4.0
"""A clipped word ("rad", "ext") may be a rare English word itself; a word this common ("kit",
"fan", "bed") is read as itself."""
_VOWELS = frozenset("aeiou")


def expand_shortening(
    word: str, map_words: Iterable[str], marked_words: Collection[str] = ()
) -> str | None:
    """The one map word ``word`` shortens, or None: its first letters ("rad" for radiator, "ext"
    for extractor) or most of its consonants ("bthrm" for bathroom, "kchn" for kitchen).
    Written shorthand is read towards the map, like a typo, and never when it could be more than
    one word. A common word ("kit") is read as a shortening only of a word in
    ``marked_words``: the caller passes those when a full stop marks it ("rad in kit.")."""
    if not word.isalpha() or len(word) < 3:
        return None
    skeleton = not _VOWELS & set(word[1:])
    found = {m for m in map_words if len(m) >= len(word) + 2 and _shortens(word, m, skeleton)}
    if len(found) != 1:
        return None
    full = found.pop()
    if full.startswith(word) and full not in marked_words and _zipf(word) >= CLIPPING_ZIPF:
        return None
    return full


SKELETON_SHARE = 0.6
"""A word of consonants shortens a word when it keeps at least this share of them."""


def _shortens(word: str, full: str, skeleton: bool) -> bool:
    if full.startswith(word):
        return True
    if not skeleton or word[0] != full[0]:
        return False
    letters = iter(full)
    in_order = all(ch in letters for ch in word)  # the letters of word, in order, within full
    consonants = sum(ch not in _VOWELS for ch in full)
    return in_order and len(word) >= SKELETON_SHARE * consonants
