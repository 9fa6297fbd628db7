"""What a map can be called: its object kinds, room names and property values as words.

Built once per map from the :class:`MapIndex` and the map-independent lexicon. The parser uses
it to recognise multi-word kinds and room words; the grounding engine uses it to turn words into
candidate objects; prompts of the LLM agents use its word lists (bounded by the map's variety,
not its size).
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache, partial
from typing import Any

from trustnav.language.lexicon import ENGLISH
from trustnav.language.text import words_of_label
from trustnav.map.index import MapIndex, RoomEntry

Phrase = tuple[str, ...]


def _reads_as_words(object_id: str, kind_phrases: dict[Phrase, set[str]]) -> bool:
    """An id that is a kind's name or an English word ("fridge", "front_door", "tv") is read
    as those words, so that "the fridge in the bedroom" is checked against the map like any
    other kind; only ids that are no words ("sink_k_1") name their object directly."""
    return tuple(object_id.split("_")) in kind_phrases or object_id in ENGLISH.known_words


@lru_cache(maxsize=65536)
def phrase_of(text: str) -> Phrase:
    """The canonical words of a phrase: singular, lower case, adjectives canonical."""
    return tuple(ENGLISH.canonical_adjective(w) for w in words_of_label(text))


def _number_of(words: Phrase) -> int | None:
    numbers = [int(w) for w in words if w.isdigit()]
    return numbers[-1] if numbers else None


_ROOM_NAMES_OF_ANY_HOME = frozenset(
    tuple(name.split()) for group in ENGLISH.room_synonyms for name in group if " " in name
)
"""Room names read as one room even in a home without one ("the utility room": missing)."""


@dataclass(frozen=True)
class RoomVocabulary:
    id: str
    words: frozenset[str]
    """Every word that can name this room: from its id, its type and their synonyms."""
    identifiers: frozenset[str]
    """Numbers and single letters that tell rooms of one type apart ("2" in bedroom_2)."""
    number: int | None


@dataclass(frozen=True)
class Vocabulary:
    index: MapIndex
    kind_phrases: dict[Phrase, frozenset[str]]
    """A phrase (own name, synonym or alias) -> the kind keys it names."""
    kind_objects: dict[str, tuple[str, ...]]
    """Kind key -> object ids of that kind."""
    kind_members: dict[str, frozenset[str]]
    """Kind key -> the same ids as a set, for membership tests."""
    kind_names: dict[str, str]
    """Kind key -> how to say it ("coffee table")."""
    head_words: dict[str, frozenset[str]]
    """Last word of a kind's name -> kind keys ("rack" -> shoe rack), for "the rack"."""
    noun_first: dict[str, frozenset[str]]
    """A noun leading a kind's name -> kind keys ("chair" -> chair office): the same kind of thing."""
    absent_phrases: frozenset[Phrase]
    """Household things and rooms the lexicon knows that this map does not have."""
    rooms: tuple[RoomVocabulary, ...]
    room_words: frozenset[str]
    room_phrases: frozenset[Phrase]
    """Multi-word room names ("half bath", "living room"): read as one room, before any kind."""
    room_identifiers: frozenset[str]
    """Single letters that tell rooms apart ("Bedroom B")."""
    value_objects: dict[str, frozenset[str]]
    """A property value word -> objects having it."""
    object_kind: dict[str, str]
    property_words: frozenset[str]
    """Words of property names ("capacity", "screen inches"): they say which value follows."""
    object_value_words: dict[str, dict[str, frozenset[str]]]
    object_numbers: dict[str, tuple[Measure, ...]]
    """Object id -> its numeric properties, each in its unit's base ("width_m" 1.2 -> 1.2 m)."""
    """Object id -> attribute class (color, material, ... or the property name) -> value words."""
    object_ids: frozenset[str]
    """Lower-case object ids, so that an instruction may name an object directly."""
    id_of_lower: dict[str, str]
    rooms_with_word: dict[str, frozenset[str]]
    room_by_id: dict[str, RoomVocabulary]
    room_order: dict[str, int]
    """A room word or identifier -> ids of the rooms it can name."""
    known_words: frozenset[str]
    own_words: frozenset[str]
    """The words of the map's own type names, room names and values (no synonyms)."""
    """Every word of the map's vocabulary: the targets a typo may be corrected to."""
    max_phrase_length: int
    phrase_starts: frozenset[str]
    """First words of the multi-word kind, absent and room phrases: where grouping may start."""
    own_pairs: tuple[Phrase, ...]
    """The map's own two-word kind names (not the lexicon's synonyms): what a misheard pair of
    words may be read as."""
    own_pair_words: frozenset[str]
    """The words of ``own_pairs``: a pair of words with neither is not misheard."""
    memos: dict[Callable[..., Any], Callable[..., Any]] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )
    """The caches of :meth:`memo`, kept with the vocabulary (and dropped with it)."""

    @classmethod
    def build(cls, index: MapIndex) -> Vocabulary:
        kind_phrases: dict[Phrase, set[str]] = defaultdict(set)
        kind_objects: dict[str, list[str]] = defaultdict(list)
        kind_names: dict[str, str] = {}
        object_kind: dict[str, str] = {}
        own_phrases: set[Phrase] = set()
        for entry in index.objects.values():
            phrase = _kind_phrase(entry.type)
            key = " ".join(phrase)
            kind_objects[key].append(entry.id)
            kind_names.setdefault(key, key)
            object_kind[entry.id] = key
            kind_phrases[phrase].add(key)
            own_phrases.add(phrase)
            for alias in entry.aliases:
                alias_phrase = phrase_of(alias)
                if alias_phrase:  # an alias names this object, not its whole kind
                    alias_key = f"{key} called {' '.join(alias_phrase)}"
                    kind_phrases[alias_phrase].add(alias_key)
                    kind_objects[alias_key].append(entry.id)
                    kind_names.setdefault(alias_key, key)
        synonym_groups = [tuple(phrase_of(p) for p in group) for group in ENGLISH.kind_synonyms]
        for key in list(kind_objects):
            phrase = tuple(key.split())
            for group in synonym_groups:
                if phrase in group:  # a synonym names a kind unless the map has that kind itself
                    for synonym in group:
                        if synonym not in own_phrases:
                            kind_phrases[synonym].add(key)
        for phrase in list(own_phrases):
            if len(phrase) > 1 and ("".join(phrase),) not in kind_phrases:  # "birdcage", bird_cage
                kind_phrases[("".join(phrase),)].add(" ".join(phrase))
        head_words: dict[str, set[str]] = defaultdict(set)
        noun_first: dict[str, set[str]] = defaultdict(set)
        for phrase in own_phrases:
            head_words[phrase[-1]].add(" ".join(phrase))
            for word in phrase[:-1]:  # "bed_double", "chair_office": the noun may come first
                if word in ENGLISH.household_nouns and ENGLISH.is_postmodifier(phrase[-1]):
                    noun_first[word].add(" ".join(phrase))
        for word, keys in noun_first.items():
            head_words[word].update(keys)

        own_room_words = {w for room in index.rooms.values() for w in _own_room_words(room)}
        rooms = tuple(_room_vocabulary(index, room_id, own_room_words) for room_id in index.rooms)
        room_words = frozenset(w for room in rooms for w in room.words)

        value_objects: dict[str, set[str]] = defaultdict(set)
        object_value_words: dict[str, dict[str, frozenset[str]]] = {}
        object_numbers: dict[str, tuple[Measure, ...]] = {}
        for entry in index.objects.values():
            object_numbers[entry.id] = tuple(_measures(entry.properties))
            by_class: dict[str, set[str]] = defaultdict(set)
            for name, value in entry.properties:
                if isinstance(value, bool):
                    continue
                words = _value_words(value)
                if not words:
                    continue
                attribute = _attribute_of(name, words)
                for word in words:
                    value_objects[word].add(entry.id)
                    by_class[attribute].add(word)
            object_value_words[entry.id] = {k: frozenset(v) for k, v in by_class.items()}

        present = set(kind_phrases)
        absent: set[Phrase] = set()
        for group in synonym_groups:
            absent.update(p for p in group if p not in present)
        absent.update(phrase_of(p) for p in ENGLISH.known_compounds)
        absent.update(phrase_of(w) for w in ENGLISH.household_nouns)
        absent -= present
        known_words = (
            {w for phrase in kind_phrases for w in phrase} | set(room_words) | set(value_objects)
        )
        room_phrases = (
            frozenset(
                said
                for room in index.rooms.values()
                for label in (room.id, room.type, room.name)
                if len(phrase := tuple(w for w in phrase_of(label) if w.isalpha() and len(w) > 1))
                > 1
                for said in _said_with_synonyms(phrase)
            )
            | _ROOM_NAMES_OF_ANY_HOME
        )
        lengths = [len(p) for p in present | absent | room_phrases] or [1]
        own_pairs = tuple(
            p for p, keys in kind_phrases.items() if len(p) == 2 and " ".join(p) in keys
        )
        return cls(
            index=index,
            kind_phrases={p: frozenset(k) for p, k in kind_phrases.items()},
            kind_objects={k: tuple(v) for k, v in kind_objects.items()},
            kind_members={k: frozenset(v) for k, v in kind_objects.items()},
            kind_names=kind_names,
            head_words={w: frozenset(k) for w, k in head_words.items()},
            noun_first={w: frozenset(k) for w, k in noun_first.items()},
            absent_phrases=frozenset(p for p in absent if p),
            rooms=rooms,
            room_words=room_words,
            room_phrases=room_phrases,
            room_identifiers=frozenset(w for r in rooms for w in r.identifiers if w.isalpha()),
            value_objects={w: frozenset(v) for w, v in value_objects.items()},
            object_kind=object_kind,
            object_value_words=object_value_words,
            object_numbers=object_numbers,
            property_words=frozenset(
                w
                for entry in index.objects.values()
                for name, _ in entry.properties
                for w in phrase_of(name)
                if w.isalpha() and (w,) not in kind_phrases and w not in room_words
            ),
            object_ids=frozenset(
                i.lower() for i in index.objects if not _reads_as_words(i.lower(), kind_phrases)
            ),
            id_of_lower={i.lower(): i for i in index.objects},
            rooms_with_word=_rooms_by_word(rooms),
            room_by_id={room.id: room for room in rooms},
            room_order={room.id: n for n, room in enumerate(rooms)},
            known_words=frozenset(w for w in known_words if w.isalpha() and len(w) > 2),
            own_words=frozenset(
                {w for phrase in own_phrases for w in phrase}
                | {w for room in index.rooms.values() for w in _own_room_words(room)}
                | set(value_objects)
            ),
            max_phrase_length=max(lengths),
            phrase_starts=frozenset(p[0] for p in present | absent | room_phrases if len(p) > 1),
            own_pairs=own_pairs,
            own_pair_words=frozenset(w for pair in own_pairs for w in pair),
        )

    # --- what the LLM prompts show -------------------------------------------------------
    def kinds(self) -> list[str]:
        return sorted(self.kind_names.values())

    def room_names(self) -> list[str]:
        return [room.name for room in self.index.rooms.values()]

    def property_values(self) -> list[str]:
        return sorted(self.value_objects)

    def object_id_by_lower(self, lowered: str) -> str | None:
        """The object an id names; an id that reads as words ("fridge") names none."""
        return self.id_of_lower.get(lowered) if lowered in self.object_ids else None

    def memo(self, function: Callable[..., Any]) -> Callable[..., Any]:
        """``function`` with this vocabulary as its ``vocabulary`` argument, memoised: for pure
        functions of the home's words, read once per home (what a word is, a pair misheard)."""
        found = self.memos.get(function)
        if found is None:
            found = lru_cache(maxsize=MEMO_SIZE)(partial(function, vocabulary=self))
            self.memos[function] = found
        return found

    def rooms_named(self, words: set[str]) -> list[RoomVocabulary]:
        """Rooms that every one of ``words`` can name, in map order."""
        return list(self.memo(_rooms_named)(frozenset(words)))


MEMO_SIZE = 65536
"""Entries each of a vocabulary's memos keeps (the distinct words of what a home hears)."""


def _rooms_named(words: frozenset[str], vocabulary: Vocabulary) -> tuple[RoomVocabulary, ...]:
    found: frozenset[str] | None = None
    for word in words:
        ids = vocabulary.rooms_with_word.get(word, frozenset())
        found = ids if found is None else found & ids
    if not found:
        return ()
    rooms = (vocabulary.room_by_id[i] for i in found)
    return tuple(sorted(rooms, key=lambda r: vocabulary.room_order[r.id]))


@dataclass(frozen=True, slots=True)
class Measure:
    """A numeric property of an object: its name, the dimension its unit measures ("" for a
    count such as "seats"), and the value in that dimension's base unit."""

    name: str
    dimension: str
    value: float


def _measures(properties: tuple[tuple[str, object], ...]) -> Iterator[Measure]:
    for name, value in properties:
        if isinstance(value, bool):
            continue
        try:
            number = float(str(value))
        except ValueError:
            continue
        unit = _unit_of(name)
        dimension, scale = ENGLISH.unit_scales[unit] if unit else ("", 1.0)
        yield Measure(name.strip().lower(), dimension, number * scale)


def _unit_of(property_name: str) -> str | None:
    """The unit a property records in: the last word of its name that is one."""
    words = [w for w in re.split(r"[^a-z]+", property_name.lower()) if w]
    return next((w for w in reversed(words) if w in ENGLISH.unit_scales), None)


def _value_words(value: object) -> Phrase:
    """The words of a property value; a number is one word ("1.2", not "1" and "2", so that
    "the 2 metre desk" is no desk 1.2 m wide)."""
    said = str(value).strip()
    try:
        number = float(said)
    except ValueError:
        return phrase_of(said)
    return (f"{number:g}",) if said else ()


def _kind_phrase(object_type: str) -> Phrase:
    """The words of an object type, without numbering ("chair2" is a chair)."""
    words = tuple(w for w in phrase_of(object_type) if not w.isdigit())
    return words or (object_type.strip().lower(),)


def _attribute_of(property_name: str, value_words: Phrase) -> str:
    """Which attribute a property records: by its name, else by what its value looks like."""
    name = property_name.strip().lower()
    if name in ENGLISH.property_name_classes:
        return ENGLISH.property_name_classes[name]
    for word in value_words:
        attribute = ENGLISH.adjective_class(word)
        if attribute:
            return attribute
    return re.sub(r"\W+", "_", name) or "property"


def _rooms_by_word(rooms: tuple[RoomVocabulary, ...]) -> dict[str, frozenset[str]]:
    found: dict[str, set[str]] = defaultdict(set)
    for room in rooms:
        for word in room.words | room.identifiers:
            found[word].add(room.id)
    return {word: frozenset(ids) for word, ids in found.items()}


def _said_with_synonyms(phrase: Phrase) -> Iterator[Phrase]:
    """A room's name, and the name with its last word said another way ("downstairs loo")."""
    yield phrase
    for synonym in ENGLISH.synonyms_of.get(phrase[-1], ()):
        yield (*phrase[:-1], synonym)


def _says(words: Phrase, phrase: Phrase) -> bool:
    """Whether ``phrase`` is said in ``words``, its words in a row."""
    n = len(phrase)
    return any(words[i : i + n] == phrase for i in range(len(words) - n + 1))


def _own_room_words(room: RoomEntry) -> Phrase:
    return phrase_of(room.id) + phrase_of(room.type) + phrase_of(room.name)


def _room_vocabulary(index: MapIndex, room_id: str, owned: set[str]) -> RoomVocabulary:
    """A room's words; a synonym joins only if no room of the map is called by it itself."""
    room = index.rooms[room_id]
    own = _own_room_words(room)
    words = {w for w in own if w.isalpha() and len(w) > 1}
    identifiers = {w for w in own if w.isdigit() or len(w) == 1}
    type_phrase = tuple(w for w in phrase_of(room.type) if not w.isdigit())
    id_phrase = tuple(w for w in phrase_of(room.id) if w.isalpha() and len(w) > 1)
    for group in ENGLISH.room_synonyms:
        phrases = [phrase_of(p) for p in group]
        if type_phrase in phrases or id_phrase in phrases:
            for phrase in phrases:
                words.update(w for w in phrase if w not in owned or w in own)
    if len(type_phrase) > 1:  # "the downstairs loo" for a Downstairs Toilet
        words.update(ENGLISH.synonyms_of.get(type_phrase[-1], ()))
    words.update(
        floor
        for floor, phrases in ENGLISH.floor_names.items()
        if any(_says(own, phrase) for phrase in phrases)
    )
    return RoomVocabulary(
        id=room.id,
        words=frozenset(words),
        identifiers=frozenset(identifiers),
        number=_number_of(own),
    )
