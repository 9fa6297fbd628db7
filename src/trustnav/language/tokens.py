"""Classify the words of an instruction: what each word does in a navigation sentence.

Classification uses the map's vocabulary (so that "coffee table" is one kind and "office" a room
word in *this* home) and the lexicon (so that absent things, verbs and cues are recognised).
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from enum import Enum

from trustnav.language.lexicon import ENGLISH
from trustnav.language.model import ANY_THING
from trustnav.language.sign_offs import without_sign_off
from trustnav.language.text import ARROWS, normalize, singular, split_words
from trustnav.language.typos import correct_in_compound, correct_typo, expand_shortening
from trustnav.language.vocabulary import Phrase, Vocabulary


class T(Enum):
    """Token classes."""

    __hash__ = object.__hash__  # members are singletons; Enum's own hash of the name is slow

    PUNCT = "punct"
    OBJECT_ID = "object_id"
    KIND = "kind"  # a kind of object (present in the map, or a known household noun)
    ROOM = "room"  # a word naming a room (present or not)
    ROOM_GENERIC = "room_generic"  # "room", "area"
    ADJECTIVE = "adjective"
    DEFINITE = "definite"
    INDEFINITE = "indefinite"
    ALL = "all"
    NUMBER = "number"
    ORDINAL = "ordinal"
    NEAREST = "nearest"
    FARTHEST = "farthest"
    NEAR = "near"
    PREPOSITION = "preposition"
    CONJUNCTION = "conjunction"
    ANAPHOR = "anaphor"
    PRONOUN = "pronoun"
    NEGATION = "negation"
    SKIP = "skip"  # "skip the lamp": drop that target
    AVOID = "avoid"  # "avoid the garage", "without going through the kitchen"
    VERB = "verb"
    PURPOSE_VERB = "purpose_verb"
    SEQUENCE = "sequence"
    FIRST = "first"
    BEFORE = "before"
    AFTER = "after"
    ONCE = "once"
    BUT = "but"
    UNIT = "unit"  # "inch" in "42 inch TV"
    PURPOSE = "purpose"  # "so that", "in order to": what follows is why, not where
    CONDITION = "condition"  # "if", "in case": what follows sets the scene, names no target
    FILLER = "filler"
    UNKNOWN = "unknown"


NOUNISH = frozenset({T.KIND, T.UNKNOWN, T.OBJECT_ID})
NP_START = NOUNISH | {
    T.DEFINITE,
    T.INDEFINITE,
    T.ALL,
    T.NUMBER,
    T.ORDINAL,
    T.NEAREST,
    T.FARTHEST,
    T.ADJECTIVE,
    T.ROOM,
    T.ROOM_GENERIC,
}
"""The classes a noun phrase can begin with."""
VERBS = frozenset({T.VERB, T.PURPOSE_VERB})
DETERMINERS = frozenset({T.DEFINITE, T.INDEFINITE})
DETERMINERS_OR_ALL = DETERMINERS | {T.ALL}
NAMED_THINGS = frozenset({T.KIND, T.ROOM, T.OBJECT_ID})
"""Sets of classes tested on the hot path, built once (an enum member's look-up is slow)."""
_PURPOSE_OPENERS = frozenset(
    {
        ("so", "that"),
        ("so", "as"),
        ("so", "i"),
        ("so", "you"),
        ("order", "to"),
        ("order", "that"),
        ("purpose", "of"),
        ("such", "that"),
        *(("as", w) for w in ("the", "per", "my", "a", "it", "he", "she", "they", "we", "i")),
        *(("since", w) for w in ("the", "my", "it", "he", "she", "they", "we", "i")),
    }
)
_CUE_CONTEXT = frozenset({T.BUT, T.CONJUNCTION, T.PUNCT, T.SEQUENCE})
_NOUN_STARTS = frozenset(
    {T.KIND, T.UNKNOWN, T.ROOM, T.ROOM_GENERIC, T.ADJECTIVE, T.NEAREST, T.FARTHEST}
)


@dataclass(slots=True)
class Token:
    text: str
    """The words as written (lower case)."""
    word: str
    """Canonical form: singular, typo fixed; for a multi-word kind, its words joined by spaces."""
    cls: T
    plural: bool = False
    number: int | None = None
    phrase: Phrase = ()
    absent: bool = False
    """A kind of household thing this map does not have ("towels" in a home with none)."""


def tokenize(text: str, vocabulary: Vocabulary) -> tuple[list[Token], list[str]]:
    """Tokens of ``text`` and notes on what was assumed (typo fixes)."""
    typos = ENGLISH.common_typos
    words: list[str] = []
    text = normalize(without_sign_off(text, vocabulary.known_words))
    stretched = _STRETCHED.search(text) is not None  # one search: most texts hold no such word
    for word in split_words(text, vocabulary.object_ids):
        if stretched and _STRETCHED.search(word):
            word = _unstretched(word, vocabulary)
        if word in typos:
            words.extend(typos[word].split())
        else:
            words.append(word)
    notes: list[str] = []
    words = _hear(words, vocabulary, notes)
    canonical: list[str] = []
    plurals: list[bool] = []
    unknown = vocabulary.memo(_is_unknown)
    for at, word in enumerate(words):
        form = singular(word)
        plurals.append(form != word)
        if unknown(word, form):
            fixed = correct_typo(form, vocabulary.known_words, vocabulary.own_words)
            # "rad in kit.": a full stop marks shorthand for a room; not "the drum kit."
            stopped = at + 1 < len(words) and words[at + 1] == "."
            placed = at == 0 or words[at - 1] in _ROOM_SLOT
            marked = vocabulary.room_words if stopped and placed else ()
            fixed = fixed or expand_shortening(form, vocabulary.own_words, marked)
            if fixed:
                notes.append(f'read "{word}" as "{fixed}"')
                form = fixed
        canonical.append(form)
    tokens = _group_phrases(words, canonical, plurals, vocabulary)
    for i, token in enumerate(tokens):
        if token.text in _CONTEXTUAL_WORDS or token.cls is T.ORDINAL:
            _contextual(tokens, i)
    texts = {t.text for t in tokens}
    classes = {t.cls for t in tokens}
    for rule in _NEIGHBOUR_RULES:  # each runs only where its trigger occurs
        if rule.triggered(texts, classes):
            tokens = rule.run(tokens, vocabulary) or tokens
            classes |= rule.creates
    return tokens, notes


def _hear(words: list[str], vocabulary: Vocabulary, notes: list[str]) -> list[str]:
    """Read misheard words towards the map's words, never away from one the map has.

    "bedroom for" is bedroom 4, "the flour lamp" a floor lamp, "fire place" the fireplace,
    "toy chess" the toy chest; a word the map itself uses is never changed.
    """
    heard: list[str] = []
    homophones, misheard = ENGLISH.homophones, vocabulary.memo(_misheard_pair)
    i = 0
    while i < len(words):
        word = words[i]
        after = words[i + 1] if i + 1 < len(words) else ""
        spelt = _spelt_out(words, i, vocabulary)
        if spelt is not None:  # "the k e t t l e", "the tee vee"
            notes.append(f'read "{" ".join(words[i : spelt[1]])}" as "{spelt[0]}"')
            heard.append(spelt[0])
            i = spelt[1]
            continue
        floor = _FLOOR_PHRASES.get((word, after))
        if floor is not None and floor in vocabulary.room_words:
            heard.append(floor)  # "the first-floor bathroom" where the rooms say their floor
            i += 2
            continue
        if after:
            fixed = misheard(word, after)
            if fixed is not None:
                notes.append(f'read "{word} {after}" as "{" ".join(fixed)}"')
                heard.extend(fixed)
                i += 2
                continue
        if word in homophones:
            word = _homophone(word, heard[-1] if heard else "", after, vocabulary, notes)
        room = _numbered_room_shortened(word, after, vocabulary)
        if room is not None:  # "rad in bed 2": bedroom 2
            notes.append(f'read "{word} {after}" as "{room} {after}"')
            word = room
        heard.append(word)
        i += 1
    return heard


def _spelt_out(words: list[str], i: int, vocabulary: Vocabulary) -> tuple[str, int] | None:
    """A word of the map spelt letter by letter, or by the letters' names, from ``i``: the word
    and where the spelling ends; None if the letters spell no word of the map."""
    letters = []
    j = i
    while j < len(words) and (len(words[j]) == 1 and words[j].isalpha() or words[j] in _NAMES):
        letters.append(_NAMES.get(words[j], words[j]))
        j += 1
    spelt = "".join(letters)
    if (
        len(letters) < 2
        or spelt not in vocabulary.own_words
        and (spelt,) not in vocabulary.kind_phrases
    ):
        return None
    return spelt, j


_NAMES = ENGLISH.letter_names
_FLOOR_PHRASES = {
    phrase: floor
    for floor, phrases in ENGLISH.floor_names.items()
    for phrase in phrases
    if len(phrase) == 2
}


def _split_by_the_recogniser(word: str, after: str, joined: str, vocabulary: Vocabulary) -> bool:
    """ "the wash ing machine": a word of the map's names heard as a word and a piece that is
    no word at all ("ing"); two words of their own ("book shelf") are the other rule's."""
    return (
        len(after) <= 3
        and joined in vocabulary.own_words
        and not _is_known(after)
        and after not in vocabulary.known_words
        and not after.isdigit()
    )


def _misheard_pair(word: str, after: str, vocabulary: Vocabulary) -> tuple[str, ...] | None:
    """The words of the map that two words heard stand for ("fire place": the fireplace,
    "toy chess": the toy chest), or None (read once per pair and home: see ``memo``)."""
    kinds = vocabulary.kind_phrases
    joined = word + after
    if (
        (joined,) in kinds
        and (word, after) not in kinds
        and not ((word,) in kinds and (after,) in kinds)
    ) or _split_by_the_recogniser(word, after, joined, vocabulary):
        return (joined,)
    pair = (singular(word), singular(after))
    if (
        (pair[0] in vocabulary.own_pair_words or pair[1] in vocabulary.own_pair_words)
        and pair not in kinds
        and pair not in vocabulary.absent_phrases
    ):
        return correct_in_compound(*pair, vocabulary.own_pairs, _is_known)
    return None


def _numbered_room_shortened(word: str, number: str, vocabulary: Vocabulary) -> str | None:
    """The room word that ``word`` shortens when a number follows and the home numbers rooms of
    that word ("bed 2" in a home with Bedrooms 1 and 2; "bed 3" names a bedroom it lacks): no
    home numbers its beds for people, it numbers rooms."""
    numbered = number.isdigit() or number in ENGLISH.number_words
    if not numbered or len(word) < 3 or word in vocabulary.room_words:
        return None
    found = {
        w
        for room in vocabulary.rooms
        if room.number is not None
        for w in room.words
        if w.startswith(word) and w != word
    }
    return found.pop() if len(found) == 1 else None


def _is_known(word: str) -> bool:
    """A word the lexicon gives a meaning to: never read as a mishearing of another."""
    return word in ENGLISH.known_words or ENGLISH.adjective_class(word) is not None


def _homophone(word: str, before: str, after: str, vocabulary: Vocabulary, notes: list[str]) -> str:
    meant = ENGLISH.homophones.get(word)
    if meant is None:
        return word
    if meant in ENGLISH.number_words:  # only a room's number: "bedroom for", "bathroom too"
        number = str(ENGLISH.number_words[meant])
        numbered = {w for r in vocabulary.rooms if number in r.identifiers for w in r.words}
        if before not in numbered or after in _PHRASE_OPENERS:
            return word  # "go on the bathroom to the toilet": "to" leads on to a noun
    elif word in vocabulary.known_words or meant not in vocabulary.known_words:
        return word
    notes.append(f'read "{word}" as "{meant}"')
    return meant


_PHRASE_OPENERS = ENGLISH.determiners_definite | ENGLISH.determiners_indefinite
_STRETCHED = re.compile(r"([a-z])\1{2,}")


def _unstretched(word: str, vocabulary: Vocabulary) -> str:
    """ "pleeease", "GOOO", "sooo": a letter held for emphasis, read as the word it stretches
    (each held letter kept twice, else once, whichever makes a word)."""
    for times in (2, 1):
        form = _STRETCHED.sub(r"\1" * times, word)
        if _is_word(form, vocabulary) or _is_word(singular(form), vocabulary):
            return form
    return word


def _adverb(word: str) -> bool:
    """ "quickly", "gently": read as adverbs; a short word in -ly is a name ("Lily", "Emily")
    as often as not, and the short adverbs ("only", "early") are in the word tables."""
    return word.endswith("ly") and len(word) > 5


def _is_unknown(word: str, form: str, vocabulary: Vocabulary) -> bool:
    if _is_word(word, vocabulary) or not word.isalpha() or word in vocabulary.object_ids:
        return False  # a known word first: it is the common case
    return not (_adverb(word) or form != word and _is_word(form, vocabulary))


def _is_word(word: str, vocabulary: Vocabulary) -> bool:
    return (
        word in ENGLISH.known_words
        or word in vocabulary.known_words
        or word in vocabulary.room_words
    )


def _is_decimal(word: str) -> bool:
    whole, dot, fraction = word.partition(".")
    return bool(dot) and whole.isdigit() and fraction.isdigit()


def _head_at(phrase: Phrase) -> int:
    """Where a kind's head word is: the last, or the one before "of" ("chest of drawers" is one
    chest, "chests of drawers" several)."""
    return phrase.index("of") - 1 if "of" in phrase[1:] else len(phrase) - 1


def _group_phrases(
    words: list[str], canonical: list[str], plurals: list[bool], vocabulary: Vocabulary
) -> list[Token]:
    """Join multi-word kinds ("coffee table", "chest of drawers") into one token, longest first."""
    tokens: list[Token] = []
    i = 0
    longest = max(vocabulary.max_phrase_length, 1)
    canonical_adjectives = ENGLISH.adjective_canonical
    adjusted = [canonical_adjectives.get(w, w) for w in canonical]
    starts = vocabulary.phrase_starts
    classified = vocabulary.memo(_classify)
    while i < len(words):
        may_start = canonical[i] in starts or adjusted[i] in starts
        for n in range(min(longest, len(words) - i) if may_start else 1, 1, -1):
            phrase = tuple(adjusted[i : i + n])
            if tuple(canonical[i : i + n]) in vocabulary.room_phrases:  # "the half bath"
                tokens.extend(
                    Token(text=w, word=c, cls=T.ROOM)
                    for w, c in zip(words[i : i + n], canonical[i : i + n], strict=True)
                )
                i += n
                break
            if phrase in vocabulary.kind_phrases or phrase in vocabulary.absent_phrases:
                tokens.append(
                    Token(
                        text=" ".join(words[i : i + n]),
                        word=" ".join(phrase),
                        cls=T.KIND,
                        plural=plurals[i + _head_at(phrase)],
                        phrase=phrase,
                        absent=phrase not in vocabulary.kind_phrases,
                    )
                )
                i += n
                break
        else:
            k = classified(words[i], canonical[i], plurals[i])  # read once per home: a copy,
            tokens.append(  # as the neighbour rules change tokens in place
                Token(k.text, k.word, k.cls, k.plural, k.number, k.phrase, k.absent)
            )
            i += 1
    return tokens


def _classify(word: str, form: str, plural: bool, vocabulary: Vocabulary) -> Token:
    """The class of a word alone, tested in a fixed order: punctuation, ids, numbers, the
    function words, then the map's kinds, rooms and values before the lexicon's."""

    def token(cls: T) -> Token:
        return Token(text=word, word=form, cls=cls)

    if word in _PUNCTUATION:
        return token(T.PUNCT)
    if word in vocabulary.object_ids:
        return token(T.OBJECT_ID)
    if word.isdigit():
        return Token(text=word, word=form, cls=T.NUMBER, number=int(word))
    if _is_decimal(word):  # "the 1.6 m desk": a measure, compared with what the map records
        return Token(text=word, word=f"{float(word):g}", cls=T.ADJECTIVE)
    if word in ENGLISH.ordinal_words:
        return Token(text=word, word=form, cls=T.ORDINAL, number=ENGLISH.ordinal_words[word])
    if word in ENGLISH.number_words:
        return Token(text=word, word=form, cls=T.NUMBER, number=ENGLISH.number_words[word])
    fixed = _FIXED_CLASS_OF.get(word)
    if fixed is not None:
        return token(fixed)
    adjective = ENGLISH.canonical_adjective(form)
    if (form,) in vocabulary.kind_phrases:
        return Token(text=word, word=form, cls=T.KIND, plural=plural, phrase=(form,))
    if form in vocabulary.room_words or word in vocabulary.room_words:
        return token(T.ROOM)
    if adjective in vocabulary.value_objects:
        return Token(text=word, word=adjective, cls=T.ADJECTIVE)
    if form in vocabulary.property_words or form in {"size", "sized"}:
        return token(T.UNIT)  # "capacity" in "the table with capacity 8", "king-size"
    if (
        ENGLISH.adjective_class(adjective)
        or adjective in ENGLISH.other_adjectives
        or word in ENGLISH.comparatives
    ):
        return Token(text=word, word=adjective, cls=T.ADJECTIVE)
    if form in ENGLISH.room_nouns:
        return token(T.ROOM)
    if form in ENGLISH.room_generic:
        return token(T.ROOM_GENERIC)
    if (form,) in vocabulary.absent_phrases:
        return Token(text=word, word=form, cls=T.KIND, plural=plural, phrase=(form,), absent=True)
    if form in ENGLISH.people_words:
        return token(T.PRONOUN)  # "my husband wants you to ...": a person, never a thing
    if word in ENGLISH.navigation_verbs:
        return token(T.VERB)
    if word in ENGLISH.purpose_verbs:
        return token(T.PURPOSE_VERB)
    if word in ENGLISH.filler or word in ENGLISH.pronouns_other or _adverb(word):
        return token(T.PRONOUN if word in ENGLISH.pronouns_other else T.FILLER)
    if word in ENGLISH.known_words and form not in _NOUN_WORDS:
        return token(T.FILLER)  # a placeholder ("the thingy") stays a noun, of no known kind
    return Token(text=word, word=form, cls=T.UNKNOWN, plural=plural, phrase=(form,))


_FIXED_CLASSES: tuple[tuple[T, frozenset[str]], ...] = (
    (T.SEQUENCE, ENGLISH.sequence_cues | ENGLISH.sequence_ordinal_adverbs),
    (T.FIRST, ENGLISH.first_cues),
    (T.BEFORE, frozenset({"before"})),
    (T.AFTER, frozenset({"after"})),
    (T.ONCE, frozenset({"once"})),
    (T.BUT, frozenset({"but"})),
    (T.NEGATION, ENGLISH.negations),
    (T.SKIP, ENGLISH.skip_words),
    (T.DEFINITE, ENGLISH.determiners_definite),
    (T.INDEFINITE, ENGLISH.determiners_indefinite),
    (T.ALL, ENGLISH.quantifiers_all),
    (T.NEAREST, ENGLISH.nearest_words),
    (T.FARTHEST, ENGLISH.farthest_words),
    (T.ANAPHOR, ENGLISH.pronouns_anaphoric),
    (T.CONJUNCTION, ENGLISH.conjunctions),
    (T.NEAR, ENGLISH.near_words - {"next", "close", "at", "on", "by"}),
    (T.PREPOSITION, ENGLISH.prepositions),
)
_FIXED_CLASS_OF: dict[str, T] = {
    word: cls for cls, words in reversed(_FIXED_CLASSES) for word in words
}
"""Word -> its class: the first table listing a word gives it (later rows are written first)."""
_PUNCTUATION = frozenset(".,;:!?()") | ARROWS
_NOUN_WORDS = ENGLISH.noun_parts | ENGLISH.placeholders
"""Known words that stay nouns (of no kind this home has), built once: a union per word is slow."""


_CONTEXTUAL_WORDS = frozenset("next close round around by at on that this her first".split())
"""The words :func:`_contextual` reads by their neighbours (and the ordinals)."""


def _contextual(tokens: list[Token], i: int) -> None:
    """Words whose role depends on their neighbours: next, close, first, second, by, at, on."""
    token = tokens[i]
    after = tokens[i + 1] if i + 1 < len(tokens) else None
    before = tokens[i - 1] if i > 0 else None
    word = token.text
    if word in {"next", "close"} and after is not None and after.text in {"to", "by"}:
        token.cls = T.NEAR
    elif word == "close" and token.cls is not T.NEAR:
        token.cls = T.VERB
    elif word in {"round", "around"} and before is not None and before.cls is T.VERB:
        token.cls = T.PREPOSITION  # "go round the mirrors"
    elif word in {"by", "at", "on"}:
        followed = before is not None and before.text == "followed"
        token.cls = (
            T.SEQUENCE if followed else (T.NEAR if _after_noun(tokens, i) else T.PREPOSITION)
        )
    elif token.cls is T.ORDINAL and (after is None or after.cls not in _NOUN_STARTS):
        token.cls = T.FIRST if token.number == 1 else T.SEQUENCE
    elif (
        word in {"that", "this"}
        and before is not None
        and (before.cls is T.VERB or before.text == "at" and i > 1 and tokens[i - 2].cls is T.VERB)
        and (after is None or after.cls in _AFTER_A_PRONOUN and after.text not in _COPULAS)
    ):  # "check that after", "look at that too"
        token.text, token.word, token.cls = "it", "it", T.ANAPHOR  # "check that after"
    elif word == "her" and (after is None or after.cls in _AFTER_AN_OBJECT_PRONOUN):
        token.cls = T.PRONOUN  # "check on her there": the cat, not "her" of a thing
    elif word == "first" and (before is None or before.cls in _CUE_CONTEXT):
        token.cls = T.FIRST  # "sofa but first toilet": no article, so a cue, not "the first X"


_COPULAS = ENGLISH.copulas
_AFTER_A_PRONOUN = frozenset(
    {T.PUNCT, T.AFTER, T.BEFORE, T.SEQUENCE, T.FIRST, T.FILLER, T.CONJUNCTION}
)
_AFTER_AN_OBJECT_PRONOUN = frozenset(
    {T.ANAPHOR, T.PUNCT, T.PREPOSITION, T.NEAR, T.INDEFINITE, T.FILLER, T.SEQUENCE, T.CONJUNCTION}
)
_SHADES = frozenset("light dark pale bright deep".split())
_MOTION_PARTICLES = frozenset(
    "to into over toward towards up down past around round across through onto".split()
)


def _used_as_verb(tokens: list[Token], i: int) -> bool:
    """An unknown word that no determiner or adjective leads into, followed by a determiner or
    a preposition, is a verb: nouns in instructions come after "the", "a", "to"."""
    before = tokens[i - 1] if i > 0 else None
    after = tokens[i + 1] if i + 1 < len(tokens) else None
    placed = before is not None and before.cls in _PLACED_BY
    if placed and after is not None and after.cls in DETERMINERS:
        return True  # "in bedroom 2 straighten the chair": no noun is followed by "the"
    if before is not None and before.cls in {
        T.DEFINITE,
        T.INDEFINITE,
        T.ALL,
        T.ADJECTIVE,
        T.NUMBER,
        T.ORDINAL,
        T.NEAREST,
        T.FARTHEST,
        T.KIND,
        T.UNKNOWN,
        T.ROOM,
        T.PREPOSITION,
        T.NEAR,
    }:
        return False
    if after is None:
        return False
    if after.text == ":" and before is None:
        return True  # "nav: sofa, fridge": a label before the list
    if after.cls is T.PREPOSITION or after.text in _PARTICLES:
        at_head = before is None or before.cls in _VERB_SLOT_AFTER
        return after.text in _MOTION_PARTICLES or at_head and after.text in ENGLISH.chore_particles
    if after.cls in _NEAR_OR_ANAPHOR:  # "hide behind the curtain", "and squish them",
        return before is None or before.cls in _VERB_SLOT_OR_VERB  # "go shut it"
    return after.cls in DETERMINERS_OR_ALL or after.cls is T.PRONOUN


_PLACED_BY = frozenset({T.ROOM, T.NUMBER})
_NEAR_OR_ANAPHOR = frozenset({T.NEAR, T.ANAPHOR})
_VERB_SLOT_AFTER = frozenset({T.PUNCT, T.CONJUNCTION, T.SEQUENCE, T.FIRST, T.BUT, T.FILLER})
_VERB_SLOT_OR_VERB = _VERB_SLOT_AFTER | {T.VERB}
_VERB_COMPLEMENTS = frozenset(
    {T.PREPOSITION, T.NEAR, T.DEFINITE, T.INDEFINITE, T.ALL, T.PRONOUN, T.ANAPHOR, T.VERB}
)
_PLACING = frozenset("in at inside".split())
_ROOM_SLOT = frozenset({"in", "(", ",", ".", ":", ";"})
"""Where a room is named in shorthand: "rad in kit.", "(kit.)", a ticket line opening "kit."."""
_TO_VERB = frozenset("you me us need needs want wants like going have has got able".split())
"""Words after which "to" is the sign of a verb, not a preposition: "you need to stand by"."""
_PARTICLES = frozenset("up down out over on by next near beside yourself still back".split())


HEADER_WORDS = 5
_NO_LABEL = frozenset({T.ROOM, T.OBJECT_ID, T.FIRST, T.NEAREST, T.FARTHEST, T.SEQUENCE})
_ASKING_WORDS = frozenset(p[0] for p in ENGLISH.avoid_phrases) | ENGLISH.skip_words


def _header(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """A few words before a colon that opens the instruction, naming no room or thing here."""
    colon = next((i for i, t in enumerate(tokens[: HEADER_WORDS + 1]) if t.text == ":"), None)
    if colon is None or colon == 0:
        return []
    words = tokens[:colon]
    here = [t for t in words if t.cls is T.KIND and t.phrase in vocabulary.kind_phrases]
    if here or any(t.cls in _NO_LABEL or t.text in _ASKING_WORDS for t in words):
        return []  # "Farthest one first:" says how to order, "Avoid zone:" what to keep clear of
    return words


def _in_verb_slot(tokens: list[Token], i: int) -> bool:
    """At the head of a clause and followed by what a verb takes: "stand next to", "plant
    yourself by", "light up the hall". A noun there would need an article or a list around it."""
    before = tokens[i - 1] if i > 0 else None
    infinitive = before is not None and before.text == "to" and tokens[i - 2].text in _TO_VERB
    if (
        before is not None
        and before.cls not in _VERB_SLOT_AFTER
        and before.text not in {"you", "go", "come"}  # "go stand next to the workbench"
        and not infinitive  # "he wants you to stand next to the bench"
    ):
        return False
    if before is not None and before.text in {")", "(", ":"}:
        return False
    after = tokens[i + 1] if i + 1 < len(tokens) else None
    if after is None or before is not None and before.text in ARROWS:
        return False
    if tokens[i].cls is T.KIND and after.text in _PLACING:
        return False  # "table in dining room": the map's own kind, placed
    return after.cls in _VERB_COMPLEMENTS or after.text in _PARTICLES


def _after_room_preposition(tokens: list[Token], i: int) -> bool:
    j = i - 1
    while j >= 0 and tokens[j].cls is T.DEFINITE:
        j -= 1
    return j >= 0 and tokens[j].text in ENGLISH.room_prepositions


_NOUNS_AND_ROOMS = NOUNISH | {T.ROOM, T.ROOM_GENERIC, T.NUMBER}


def _after_noun(tokens: list[Token], i: int) -> bool:
    return i > 0 and tokens[i - 1].cls in _NOUNS_AND_ROOMS


def _number_before_unit(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for number, unit in itertools.pairwise(tokens):
        is_unit = unit.cls is T.UNIT or unit.text in ENGLISH.units
        measured = number.cls is T.NUMBER or _is_decimal(number.text)  # "1.7 litre kettle"
        if measured and is_unit and unit is not tokens[-1]:
            number.cls, number.word = (
                T.ADJECTIVE,
                str(  # "42 inch TV", "four drawers": the
                    ENGLISH.number_words.get(number.text, number.text)  # number qualifies
                ),
            )
            unit.cls = T.UNIT


def _purpose_openers(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    for i, token in enumerate(tokens):
        following = tokens[i + 1].text if i + 1 < len(tokens) else ""
        before = tokens[i - 1].text if i > 0 else ""
        if (token.text, following) == ("so", "you") and _asks_after(tokens, i + 2):
            token.cls = T.FILLER  # "so you only need to check the window": a request
        elif token.text in {"if", "whether"} and (
            (before in ENGLISH.wondering and following == "you")
            or (before in ENGLISH.checking_whether and following in ENGLISH.determiners_definite)
        ):
            token.cls = T.FILLER  # "I wonder if you'd check ...", "check whether the dryer ..."
        elif (
            token.text in {"if", "while"}
            and not _idiom_at(tokens, i)  # "while you're at it" says nothing
            and (
                following in ENGLISH.asked_people
                or any(
                    t.text.split()[0] in ENGLISH.polite_frames for t in tokens[max(0, i - 4) : i]
                )
            )
        ):
            token.text = token.word = "please"  # "it'd be lovely if you checked the oven"
            token.cls = T.FILLER
        elif token.text in {"if", "whether"} and before in ENGLISH.looking_verbs:
            token.cls = T.PURPOSE  # "go to the bed and see if the bottle's in it": what to see
        elif (opener := phrase_at(tokens, i, ENGLISH.condition_openers_by_first)) is not None:
            token.cls = T.CONDITION  # "if the back door is open", "in case the bath is running"
            for said in tokens[i + 1 : i + len(opener)]:
                said.text = ""
        elif token.text == "as" and any(t.text == "same" for t in tokens[max(0, i - 3) : i]):
            token.cls = T.PREPOSITION  # "in the same room as the bathtub": the bathtub's room
        elif (
            (token.text, following) in _PURPOSE_OPENERS
            or token.text == "because"
            or token.text in ENGLISH.subordinators
        ):
            token.cls = T.PURPOSE
        elif token.text == "prior" and following == "to":
            token.cls, token.text, tokens[i + 1].text = T.BEFORE, "before", ""  # "prior to X"
    return [t for t in tokens if t.text]


def _idiom_at(tokens: list[Token], i: int) -> bool:
    return phrase_at(tokens, i, ENGLISH.idioms_by_first) is not None


def matches(tokens: list[Token], i: int, phrase: tuple[str, ...]) -> bool:
    """Whether the words of ``tokens`` from ``i`` are ``phrase``."""
    return tuple([t.text for t in tokens[i : i + len(phrase)]]) == phrase


def phrase_at(
    tokens: list[Token], i: int, by_first: Mapping[str, tuple[Phrase, ...]]
) -> Phrase | None:
    """The first phrase of a table (indexed by its first word) that starts at ``i``, if any."""
    starting = by_first.get(tokens[i].text)
    return next((p for p in starting if matches(tokens, i, p)), None) if starting else None


def join_phrases(
    tokens: list[Token],
    by_first: Mapping[str, tuple[Phrase, ...]],
    joined: Callable[[Phrase], Token],
) -> list[Token]:
    """Each phrase of a table (indexed by its first word) replaced by the one token it reads as."""
    if all(t.text not in by_first for t in tokens):
        return list(tokens)  # no phrase starts here (most instructions): one test per word
    read: list[Token] = []
    i = 0
    while i < len(tokens):
        phrase = phrase_at(tokens, i, by_first)
        if phrase is None:
            read.append(tokens[i])
            i += 1
            continue
        read.append(joined(phrase))
        i += len(phrase)
    return read


def _asks_after(tokens: list[Token], j: int) -> bool:
    """After "so you": a word of asking ("need", "should"), past fillers ("only", "just")."""
    while j < len(tokens) and tokens[j].text in ENGLISH.so_you_fillers:
        j += 1
    return j < len(tokens) and tokens[j].text in ENGLISH.so_you_asks


def _list_numbering(tokens: list[Token], vocabulary: Vocabulary) -> None:
    bracket_open = False
    for i, (number, mark) in enumerate(itertools.pairwise(tokens)):
        if number.text in _BRACKETS:
            bracket_open = number.text == "("
        if mark.text not in _LIST_MARKS:
            continue  # only a word before ")" or "." may number a list
        before = tokens[i - 1].cls if i else T.PUNCT
        opens = (
            before is T.PUNCT or before is T.KIND or mark.text == ")"
        )  # "3) ..." has no other use
        marker = number.cls is T.NUMBER or (len(number.text) == 1 and number.text in _LIST_LETTERS)
        if marker and opens and not bracket_open:
            number.cls = T.FILLER  # "1) kettle", "2. fridge", "a) the bath": a list's numbering
            if mark.text == ")":
                mark.cls = T.SEQUENCE  # "1) the blue armchair 2) the red one": in that order


_LIST_LETTERS = frozenset("abcdefgh")
_LIST_MARKS = frozenset({")", "."})
_BRACKETS = frozenset("()")


def _shade_of_colour(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for shade, colour in itertools.pairwise(tokens):
        if shade.text in _SHADES and ENGLISH.adjective_class(colour.word) == "color":
            shade.cls, shade.word, shade.phrase = T.ADJECTIVE, shade.text, ()  # "light blue"


def _label(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for token in _header(tokens, vocabulary):
        token.cls = T.FILLER  # "Sunday tidy: ...", "Bedtime routine: ...": a label, not a target


def _verb_noun_as_verb(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for i, token in enumerate(tokens):
        if token.text in ENGLISH.verb_nouns and _in_verb_slot(tokens, i):
            token.cls = T.VERB  # "stand next to the dresser", "light up the hall"


def _unknown_as_verb(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for i, token in enumerate(tokens):
        if token.cls is T.UNKNOWN and _used_as_verb(tokens, i):
            token.cls = T.VERB  # "scoot over to the sofa", "dust the shelf": an unknown verb


def _describing_words(tokens: list[Token], vocabulary: Vocabulary) -> None:
    """ "the heated towel rail", "the original Victorian mirror": a word no table knows, shaped
    like an adjective, before a thing this home has describes it (the map cannot confirm it:
    not a compound kind the home lacks)."""
    for i in range(len(tokens) - 2, -1, -1):
        token, after = tokens[i], tokens[i + 1]
        if (
            token.cls is T.UNKNOWN
            and len(token.text) >= _DESCRIBING_LENGTH
            and token.text.endswith(ENGLISH.adjective_endings)
            and token.word not in _NO_DESCRIBING_WORDS
            and (after.cls is T.KIND and not after.absent or after.cls is T.ADJECTIVE)
            and not _records_free_values(after, vocabulary)
        ):
            token.cls = T.ADJECTIVE


_DESCRIBING_LENGTH = 6
_NO_DESCRIBING_WORDS = ENGLISH.noun_parts | ENGLISH.not_sub_kind_modifiers


def _thing_described(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """ "the thing you boil water in", "the thing for toast": a thing described, not named; a
    placeholder, asked about unless its name is said ("the thing in the kitchen, the kettle")."""
    read = list(tokens)
    i = 0
    while (i := i + 1) < len(read) - 1:
        token, before, after = read[i], read[i - 1], read[i + 1]
        described = (  # "the box with the camping gear": a box where the home has boxes
            token.text in _THINGS and before.cls is T.DEFINITE and not _of_the_map(token)
        )
        where = token.text == "where" and (before.text in _TO_A_PLACE or before.cls is T.SEQUENCE)
        if where or described and after.text in _USE_STARTS:
            end = _description_end(read, i + 1)
            kind = _kind_of_use(read[i + 1 : end], vocabulary)
            if kind is not None:  # "the thing you boil water in": the kettle
                read[i:end] = [kind]  # the use said is no target, nor a break before a room
                continue
        if (
            where
            or described
            and after.text in _DESCRIPTION_STARTS
            and not _named_by_its_use(read, i + 1)
        ):  # described, but by nothing the table of uses knows: asked about, never dropped
            token.cls, token.word, token.phrase = T.UNKNOWN, "thingy", ("thingy",)
    return read


def _of_the_map(token: Token) -> bool:
    return token.cls is T.KIND and not token.absent


def _thing_by_its_properties(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """ "something red", "the green thing", "all the metal things", "whatever is yellow": a
    thing of any kind, picked by a property said next to it; "something" and "anything" take
    the nearest, "everything" all, "whatever" the one it describes."""
    read: list[Token] = []
    skip = -1
    for i, token in enumerate(tokens):
        if i == skip:
            continue  # "whatever is yellow": the thing yellow, no statement
        before = tokens[i - 1] if i else None
        after = tokens[i + 1 : i + 3]
        word = token.text
        described = (
            word in _THING_WORDS
            and before is not None
            and before.cls is T.ADJECTIVE
            or word in _SOME_THINGS
            and bool(after)
            and (
                after[0].cls is T.ADJECTIVE
                or after[0].text == "made"  # "something made of glass"
                or len(after) > 1
                and after[0].text in {"is", "are"}
                and after[1].cls is T.ADJECTIVE
            )
        )
        if not described or token.cls not in {T.PRONOUN, T.UNKNOWN}:
            read.append(token)
            continue
        if word in _SOME_THINGS:
            cls, said = _SOME_THINGS[word]  # the rule runs last: nothing drops an unsaid word
            read.append(Token(text="", word=said, cls=cls))
            if after[0].text in {"is", "are"}:
                skip = i + 1
        read.append(
            Token(
                text=word,
                word=" ".join(ANY_THING),
                cls=T.KIND,
                plural=word == "things",
                phrase=ANY_THING,
            )
        )
    return read


_THING_WORDS = frozenset({"thing", "things", "stuff"})
_SOME_THINGS = {
    "something": (T.INDEFINITE, "a"),
    "anything": (T.INDEFINITE, "any"),
    "everything": (T.ALL, "every"),
    "whatever": (T.DEFINITE, "the"),
}


def _description_end(tokens: list[Token], j: int) -> int:
    """Where a description ends: at a break, or where a room places the thing ("the machine
    that makes coffee in the bathroom": the room is no part of the use)."""
    while j < len(tokens) and tokens[j].cls not in _DESCRIPTION_ENDS and not _room_at(tokens, j):
        j += 1
    return j


def _room_at(tokens: list[Token], j: int) -> bool:
    if tokens[j].text not in ENGLISH.room_prepositions:
        return False
    rest = [t for t in tokens[j + 1 : j + 3] if t.cls is not T.DEFINITE]
    return bool(rest) and rest[0].cls is T.ROOM


def _kind_of_use(said: list[Token], vocabulary: Vocabulary) -> Token | None:
    """The kind a description of use names: the first row whose words are all said before any
    purpose ("the thing you sit on to watch TV" is no TV: asked about)."""
    purpose = next(
        (
            j
            for j, t in enumerate(said)
            if t.cls is T.PURPOSE or t.text == "to" and j and said[j - 1].cls is not T.DEFINITE
        ),
        len(said),
    )
    said = said[:purpose]
    words = {t.word for t in said} | {t.text for t in said}
    for needed, kinds in ENGLISH.uses:
        if needed <= words:
            present = [k for k in kinds if tuple(k.split()) in vocabulary.kind_phrases]
            name = (present or list(kinds))[0]
            phrase = tuple(name.split())
            absent = phrase not in vocabulary.kind_phrases
            return Token(text=name, word=name, cls=T.KIND, phrase=phrase, absent=absent)
    return None


_TO_A_PLACE = frozenset("to at by".split())
_USE_STARTS = frozenset("you we i that which for to you'd".split())
_DESCRIPTION_ENDS = frozenset({T.PUNCT, T.SEQUENCE, T.CONJUNCTION, T.BUT})


def _named_by_its_use(tokens: list[Token], j: int) -> bool:
    """ "the thing for toast": what it is for names a kind of the map, which is meant."""
    if tokens[j].text != "for":
        return False
    for token in tokens[j + 1 :]:
        if token.cls in _DESCRIPTION_ENDS:
            return False
        if token.cls is T.KIND and not token.absent:
            return True
    return False


_THINGS = frozenset({"thing", "things", "stuff", "machine", "box"})
_DESCRIPTION_STARTS = frozenset(
    "you we i that which where for with on in by near next under you'd you'll".split()
)


def _records_free_values(kind: Token, vocabulary: Vocabulary) -> bool:
    """Whether things of this kind record a property whose values no table knows (a brand, a
    model): then an unknown word before it may be one ("the Tefal iron"), and is checked."""
    keys = vocabulary.kind_phrases.get(kind.phrase, frozenset())
    return any(
        attribute not in ENGLISH.factual_attributes
        for key in keys
        for object_id in vocabulary.kind_objects.get(key, ())
        for attribute in vocabulary.object_value_words.get(object_id, {})
    )


def _one_after_a_room(tokens: list[Token], vocabulary: Vocabulary) -> None:
    numbered = {w for r in vocabulary.rooms if r.number is not None for w in r.words}
    for i, one in enumerate(tokens):
        if one.text != "one" or i == 0:
            continue
        room = tokens[i - 1]
        if room.cls is T.ROOM and room.word not in numbered:
            one.cls = T.PRONOUN  # "then the study one": the one in the study (no study 1)
        elif room.cls is T.NUMBER and i > 1 and tokens[i - 2].cls is T.ROOM:
            one.cls = T.PRONOUN  # "the bedroom 2 one": the one in bedroom 2


def _merged_pairs(
    tokens: list[Token], merged: Callable[[Token, Token], Token | None]
) -> list[Token]:
    """The tokens with each pair that ``merged`` reads as one token replaced by it."""
    read: list[Token] = []
    for token in tokens:
        one = merged(read[-1], token) if read else None
        if one is None:
            read.append(token)
        else:
            read[-1] = one
    return read


def _ruling_out(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """ "leave out the sofa", "don't bother with the sofa", "everything apart from the bike":
    each phrase of the exclusion table becomes one skip or exception token; "Leave the plant."
    (a thing left alone) skips it."""

    def ruling(phrase: Phrase) -> Token:
        if ENGLISH.exclusion_phrases[phrase] == "skip":
            return Token(text=" ".join(phrase), word="skip", cls=T.SKIP)
        return Token(text="except", word="except", cls=T.NEGATION)

    read = join_phrases(tokens, ENGLISH.exclusion_by_first, ruling)
    for i, token in enumerate(read):
        if token.text == "leave" and _left_alone(read, i + 1):
            read[i] = Token(text="leave", word="skip", cls=T.SKIP)
    return read


def _left_alone(tokens: list[Token], j: int) -> bool:
    """A thing named after "leave" and nothing after it but "alone" or "be" (no place, no time:
    "leave the post on the chair", "leave the oven till last" carry or order)."""
    while j < len(tokens) and tokens[j].cls in {T.DEFINITE, T.ADJECTIVE}:
        j += 1
    if j >= len(tokens) or tokens[j].cls not in {T.KIND, T.OBJECT_ID}:
        return False
    while j < len(tokens) and tokens[j].cls in {T.KIND, T.OBJECT_ID}:
        j += 1
    return j == len(tokens) or tokens[j].cls is T.PUNCT or tokens[j].text in {"alone", "be"}


def _show_them(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """ "robot, show them the shower": the people shown are no target; go to the shower."""

    def show(before: Token, token: Token) -> Token | None:
        if before.text != "show" or token.text not in _AUDIENCE:
            return None
        return Token(text="show", word="show", cls=T.VERB)

    return _merged_pairs(tokens, show)


_AUDIENCE = frozenset("them us me him her everyone everybody".split())


def _most_far(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """ "the most close", "the more far one": a superlative said with "most" / "more"."""

    def superlative(before: Token, token: Token) -> Token | None:
        degree = _DEGREES.get(token.text)
        if degree is None or before.text not in {"most", "more"}:
            return None
        return Token(text=degree[0], word=degree[0], cls=degree[1])

    return _merged_pairs(tokens, superlative)


_DEGREES = {
    **{w: ("farthest", T.FARTHEST) for w in ("far", "distant")},
    **{w: ("nearest", T.NEAREST) for w in ("close", "near", "nearby")},
}


def _room_numbers(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """ "the lamps in bedrooms 1 and 2": the room word said again before each number, so that
    each room is named ("bedroom 1 and bedroom 2")."""
    read: list[Token] = []
    room: Token | None = None
    for i, token in enumerate(tokens):
        if token.cls is T.ROOM:
            room = token
        elif token.cls is T.NUMBER and room is not None and i >= 2:
            joiner, before = tokens[i - 1], tokens[i - 2]
            if joiner.text in _LIST_JOINERS and before.cls is T.NUMBER:
                read.append(Token(text=room.text, word=room.word, cls=T.ROOM, phrase=room.phrase))
        elif token.text not in _LIST_JOINERS:
            room = None
        read.append(token)
    return read


_LIST_JOINERS = frozenset({"and", "or", ",", "&"})


def _do_a_thing(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for do, after in itertools.pairwise(tokens):
        if do.text == "do" and after.cls in DETERMINERS_OR_ALL:
            do.cls = T.VERB  # "after the tub do the toilet": do (a chore) to the toilet


def _intensifier_before_near(tokens: list[Token], vocabulary: Vocabulary) -> list[Token]:
    """ "the one right by it", "directly behind the sofa": the relation, said more strongly."""
    return [
        word
        for word, near in itertools.zip_longest(tokens, tokens[1:])
        if not (
            word.text in _INTENSIFIERS
            and near is not None
            and (near.cls is T.NEAR or near.text in _NEAR_WORDS)
        )
    ]


_INTENSIFIERS = frozenset("right directly straight just".split())
_NEAR_WORDS = ENGLISH.near_words | {"in", "inside", "under", "underneath", "above", "over"}


def _room_name_after_in(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for i, token in enumerate(tokens):
        if (
            token.cls is T.KIND
            and token.word in vocabulary.room_words
            and _after_room_preposition(tokens, i)
        ):
            token.cls = T.ROOM  # "the bed in the WC": after "in", a room's own name is the room


def _room_letter(tokens: list[Token], vocabulary: Vocabulary) -> None:
    for previous, token in itertools.pairwise(tokens):
        letter = ENGLISH.phonetic_letters.get(token.text, token.text)
        if previous.cls is T.ROOM and letter in vocabulary.room_identifiers:
            token.cls, token.word = T.ROOM, letter  # "Bedroom B", "bedroom bravo": its letter


@dataclass(frozen=True, slots=True)
class _NeighbourRule:
    """A reading of words by their neighbours, run over the tokens when its trigger occurs.

    The trigger: some token has one of ``words`` and some token one of ``classes`` (either
    may be left empty); where it is absent the rule could change nothing, so it is skipped.
    ``creates`` are the classes it may give, which can trigger a later rule. A rule may return
    a new token list (when it drops tokens)."""

    name: str
    run: Callable[[list[Token], Vocabulary], list[Token] | None]
    words: frozenset[str] = frozenset()
    classes: frozenset[T] = frozenset()
    creates: frozenset[T] = frozenset()

    def triggered(self, texts: set[str], classes: set[T]) -> bool:
        return not (self.words and self.words.isdisjoint(texts)) and not (
            self.classes and self.classes.isdisjoint(classes)
        )


_NEIGHBOUR_RULES = (
    _NeighbourRule(
        "a number before a unit qualifies",  # a whole number or a decimal ("1.7 litre"):
        _number_before_unit,  # no single trigger word or class, so it always runs
        creates=frozenset({T.ADJECTIVE, T.UNIT}),
    ),
    _NeighbourRule(
        "purpose openers, prior to",
        _purpose_openers,
        words=frozenset({w for w, _ in _PURPOSE_OPENERS} | {"because", "prior"})
        | ENGLISH.subordinators
        | frozenset(ENGLISH.condition_openers_by_first),
        creates=frozenset({T.PURPOSE, T.BEFORE, T.CONDITION}),
    ),
    _NeighbourRule(
        "a list's numbering",
        _list_numbering,
        words=frozenset({")", "."}),
        creates=frozenset({T.FILLER, T.SEQUENCE}),
    ),
    _NeighbourRule(
        "a shade before a colour",
        _shade_of_colour,
        words=_SHADES,
        creates=frozenset({T.ADJECTIVE}),
    ),
    _NeighbourRule("a label before a colon", _label, words=frozenset({":"})),
    _NeighbourRule(
        "a verb-noun in the verb slot",
        _verb_noun_as_verb,
        words=ENGLISH.verb_nouns,
        creates=frozenset({T.VERB}),
    ),
    _NeighbourRule(
        "an unknown word used as a verb",
        _unknown_as_verb,
        classes=frozenset({T.UNKNOWN}),
        creates=frozenset({T.VERB}),
    ),
    _NeighbourRule(
        "a describing word before a thing",
        _describing_words,
        classes=frozenset({T.UNKNOWN}),
        creates=frozenset({T.ADJECTIVE}),
    ),
    _NeighbourRule(
        "the thing described",
        _thing_described,
        words=_THINGS | {"where"},
        creates=frozenset({T.KIND}),
    ),
    _NeighbourRule(
        "one after a room with no number",
        _one_after_a_room,
        words=frozenset({"one"}),
        classes=frozenset({T.ROOM}),
        creates=frozenset({T.PRONOUN}),
    ),
    _NeighbourRule(
        "phrases that rule out",
        _ruling_out,
        words=frozenset(p[0] for p in ENGLISH.exclusion_phrases),
        creates=frozenset({T.SKIP, T.NEGATION}),
    ),
    _NeighbourRule(
        "numbers of rooms in a list",
        _room_numbers,
        classes=frozenset({T.ROOM}),
        creates=frozenset({T.ROOM}),
    ),
    _NeighbourRule(
        "do before a noun phrase",
        _do_a_thing,
        words=frozenset({"do"}),
        creates=frozenset({T.VERB}),
    ),
    _NeighbourRule(
        "show them",
        _show_them,
        words=frozenset({"show"}),
        creates=frozenset({T.VERB}),
    ),
    _NeighbourRule(
        "most far, more close",
        _most_far,
        words=frozenset({"most", "more"}),
        creates=frozenset({T.NEAREST, T.FARTHEST}),
    ),
    _NeighbourRule(
        "an intensifier before a relation",
        _intensifier_before_near,
        words=_INTENSIFIERS,
    ),
    _NeighbourRule(
        "a room's own name after a room preposition",
        _room_name_after_in,
        words=ENGLISH.room_prepositions,
        classes=frozenset({T.KIND}),
        creates=frozenset({T.ROOM}),
    ),
    _NeighbourRule(
        "a letter after a room names it",
        _room_letter,
        classes=frozenset({T.ROOM}),
        creates=frozenset({T.ROOM}),
    ),
    _NeighbourRule(
        "a thing by its properties",
        _thing_by_its_properties,
        words=_THING_WORDS | frozenset(_SOME_THINGS),
        creates=frozenset({T.KIND, T.INDEFINITE, T.ALL, T.DEFINITE}),
    ),
)
"""Readings by neighbours, in the order they apply: each sees what the rules before it gave."""
