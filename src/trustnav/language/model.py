"""The structure an instruction is parsed into: ordered steps of target mentions.

It is the contract between parsers (the deterministic one in :mod:`trustnav.language.parser`
and the LLM one of the hybrid assessor) and the grounding engine, which resolves the words to
map objects. Words are lower case and singular; nothing here refers to a map id.

These are frozen slotted dataclasses, not pydantic models: an instruction builds and copies
them many times on the hot path (change one with :func:`dataclasses.replace`). Validation
happens where data comes in from outside: the LLM's answer is read by the pydantic schema of
:mod:`trustnav.llm.parse_schema` and converted to these.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import Literal

Quantity = Literal["one", "any", "all"]
Choice = Literal["ask", "any"]
RelationKind = Literal["nearest", "farthest", "near", "direction"]
"""``direction``: "behind", "opposite", "on the left of": a side the map cannot tell (it
records no orientation), so it narrows nothing."""
Contradiction = Literal[
    "each_before", "first_and_last", "beside_and_elsewhere", "unread", "conditional", "measure"
]


ANY_THING: tuple[str, ...] = ("thing",)
"""The head of "something red", "the green thing", "whatever is yellow": a thing of any kind,
picked by what is said of it."""


@dataclass(frozen=True, slots=True)
class RoomRef:
    """Words naming a room ("kitchen", "living room", "kids"), a number, or "that room"."""

    words: tuple[str, ...] = ()
    number: int | None = None
    anaphoric: bool = False
    """ "that room", "the same room": the previous target's room."""
    containing: Mention | None = None
    """ "the room with the printer": the room of that object."""
    several: bool = False
    """ "in the bedrooms", "in both bathrooms": said of more than one room."""


@dataclass(frozen=True, slots=True)
class Mention:
    """One noun phrase that names a target (or a reference point)."""

    text: str
    """The words of the instruction this mention was read from."""
    head: tuple[str, ...] = ()
    """The object kind, e.g. ("coffee", "table"); empty for a room only."""
    modifiers: tuple[str, ...] = ()
    """Property words such as colour, material, size: ("red", "wooden")."""
    room: RoomRef | None = None
    other_rooms: tuple[RoomRef, ...] = ()
    """More room qualifiers: "the garage freezer in the kitchen"."""
    not_rooms: tuple[RoomRef, ...] = ()
    """ "the armchair that is not in the den"."""
    not_modifiers: tuple[str, ...] = ()
    """ "the lamp that is not white"."""
    holds: tuple[str, ...] = ()
    """What it is said to hold: "the drawer where the batteries are", "the box of toys"."""
    measures: tuple[tuple[str, str], ...] = ()
    """Numbers said with a unit: "the 120 cm desk" is (("120", "cm"),)."""
    relation: Relation | None = None
    quantity: Quantity = "one"
    """ "one": the (must be unique); "any": a/any (nearest will do); "all": every/plural."""
    count: int | None = None
    """ "two chairs", "both sinks": how many are meant."""
    anaphoric: bool = False
    """ "it", "there": the previous target again."""
    refines: bool = False
    """ "the one in bedroom 2": more about the previous target, or another of its kind."""

    @property
    def names_room_only(self) -> bool:
        return not self.head and not self.anaphoric and self.room is not None


@dataclass(frozen=True, slots=True)
class Relation:
    """A spatial relation: nearest / farthest (to a reference, or to the robot), or near X."""

    kind: RelationKind
    reference: Mention | None = None
    """The reference object; None means the robot's current position."""
    reference_is_previous: bool = False
    """ "closest to it": the previous target."""
    rank: int = 1
    """ "the second closest chair": 2."""


@dataclass(frozen=True, slots=True)
class Step:
    """Targets with no order among them: they are visited nearest-first."""

    targets: tuple[Mention, ...]
    choice: Choice | None = None
    """ "A or B": visit one of the targets ("ask" which, or "any": the nearest)."""
    farthest_first: bool = False
    """ "both lamps, farthest one first": the set from the farthest to the nearest."""


@dataclass(frozen=True, slots=True)
class OrderContradiction:
    """Ordering cues that cannot all hold, and the targets they are about (their words).

    ``each_before``: each is asked for before the other; ``first_and_last``: one target is asked
    for both first and last; ``beside_and_elsewhere``: asked for right next to the last of
    ``targets`` while the cues put it somewhere else too; ``unread``: order words no
    rule places (``targets`` holds those words).
    """

    kind: Contradiction
    targets: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class ParsedInstruction:
    steps: tuple[Step, ...] = ()
    excluded: tuple[Mention, ...] = ()
    """ "but not the chair"."""
    avoided: tuple[Mention, ...] = ()
    """ "avoid the garage", "without going through the kitchen"."""
    cancelled_by: str | None = None
    """ "never mind": the words that took everything asked back."""
    order_conflict: OrderContradiction | None = None
    """Ordering cues that contradict each other ("after A, B ... after B, A"): the order cannot
    be known, so nothing is executed before the person says it again."""
    notes: tuple[str, ...] = ()
    """What the parser assumed, e.g. typo fixes."""

    @property
    def cancelled(self) -> bool:
        return self.cancelled_by is not None

    @property
    def mentions(self) -> tuple[Mention, ...]:
        return tuple(m for step in self.steps for m in step.targets)


def normalised(parsed: ParsedInstruction) -> ParsedInstruction:
    """The one shape grounding reads, whichever parser produced ``parsed``.

    Words lower case and stripped, no empty word and no empty step. The rule parser's output is
    already in this shape and comes back as it is (one pass over its words, no copy); an LLM's
    answer may not be.
    """
    mentions = [*parsed.mentions, *parsed.excluded, *parsed.avoided]
    if all(step.targets for step in parsed.steps) and all(
        w and w == w.strip().lower() for m in mentions for w in _all_words(m)
    ):
        return parsed
    return replace(
        parsed,
        steps=tuple(
            replace(s, targets=tuple(_normal(m) for m in s.targets))
            for s in parsed.steps
            if s.targets
        ),
        excluded=tuple(_normal(m) for m in parsed.excluded),
        avoided=tuple(_normal(m) for m in parsed.avoided),
    )


def _all_words(mention: Mention) -> Iterator[str]:
    yield from mention.head
    yield from mention.modifiers
    yield from mention.not_modifiers
    yield from mention.holds
    rooms = (mention.room,) if mention.room else ()
    for room in (*rooms, *mention.other_rooms, *mention.not_rooms):
        yield from room.words
        if room.containing:
            yield from _all_words(room.containing)
    if mention.relation and mention.relation.reference:
        yield from _all_words(mention.relation.reference)


def _words(words: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(w.strip().lower() for w in words if w.strip())


def _room(room: RoomRef) -> RoomRef:
    containing = room.containing and _normal(room.containing)
    return replace(room, words=_words(room.words), containing=containing)


def _normal(mention: Mention) -> Mention:
    relation = mention.relation
    if relation is not None and relation.reference is not None:
        relation = replace(relation, reference=_normal(relation.reference))
    return replace(
        mention,
        head=_words(mention.head),
        modifiers=_words(mention.modifiers),
        not_modifiers=_words(mention.not_modifiers),
        holds=_words(mention.holds),
        room=mention.room and _room(mention.room),
        other_rooms=tuple(_room(r) for r in mention.other_rooms),
        not_rooms=tuple(_room(r) for r in mention.not_rooms),
        relation=relation,
    )
