"""The structure an instruction is parsed into: ordered steps of target mentions.

It is the contract between parsers (the deterministic one in :mod:`trustnav.language.parser`
and the LLM one of the hybrid assessor) and the grounding engine, which resolves the words to
map objects. Words are lower case and singular; nothing here refers to a map id.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

Quantity = Literal["one", "any", "all"]
Choice = Literal["ask", "any"]
RelationKind = Literal["nearest", "farthest", "near"]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class RoomRef(_Frozen):
    """Words naming a room ("kitchen", "living room", "kids"), a number, or "that room"."""

    words: tuple[str, ...] = ()
    number: int | None = None
    anaphoric: bool = Field(
        False, description='"that room", "the same room": the previous target\'s room'
    )
    containing: Mention | None = Field(
        None, description='"the room with the printer": the room of that object'
    )


class Mention(_Frozen):
    """One noun phrase that names a target (or a reference point)."""

    text: str = Field(description="the words of the instruction this mention was read from")
    head: tuple[str, ...] = Field(
        default=(), description='the object kind, e.g. ("coffee", "table"); empty for a room only'
    )
    modifiers: tuple[str, ...] = Field(
        default=(), description='property words such as colour, material, size: ("red", "wooden")'
    )
    room: RoomRef | None = None
    other_rooms: tuple[RoomRef, ...] = Field(
        default=(), description='more room qualifiers: "the garage freezer in the kitchen"'
    )
    not_rooms: tuple[RoomRef, ...] = Field(
        default=(), description='"the armchair that is not in the den"'
    )
    not_modifiers: tuple[str, ...] = Field(default=(), description='"the lamp that is not white"')
    relation: Relation | None = None
    quantity: Quantity = Field(
        "one",
        description='"one": the (must be unique); "any": a/any (nearest will do); "all": every/plural',
    )
    count: int | None = Field(None, description='"two chairs", "both sinks": how many are meant')
    anaphoric: bool = Field(False, description='"it", "there": the previous target again')
    refines: bool = Field(
        False,
        description='"the one in bedroom 2": more about the previous target, or another of its kind',
    )

    @property
    def names_room_only(self) -> bool:
        return not self.head and not self.anaphoric and self.room is not None


class Relation(_Frozen):
    """A spatial relation: nearest / farthest (to a reference, or to the robot), or near X."""

    kind: RelationKind
    reference: Mention | None = Field(
        None, description="the reference object; None means the robot's current position"
    )
    reference_is_previous: bool = Field(False, description='"closest to it": the previous target')
    rank: int = Field(1, ge=1, description='"the second closest chair": 2')


class Step(_Frozen):
    """Targets with no order among them: they are visited nearest-first."""

    targets: tuple[Mention, ...]
    choice: Choice | None = Field(
        None, description='"A or B": visit one of the targets ("ask" which, or "any": the nearest)'
    )


class ParsedInstruction(_Frozen):
    steps: tuple[Step, ...] = ()
    excluded: tuple[Mention, ...] = Field(default=(), description='"but not the chair"')
    avoided: tuple[Mention, ...] = Field(
        default=(), description='"avoid the garage", "without going through the kitchen"'
    )
    cancelled_by: str | None = Field(
        None, description='"never mind": the words that took everything asked back'
    )
    notes: tuple[str, ...] = Field(
        default=(), description="what the parser assumed, e.g. typo fixes"
    )

    @property
    def cancelled(self) -> bool:
        return self.cancelled_by is not None

    @property
    def mentions(self) -> tuple[Mention, ...]:
        return tuple(m for step in self.steps for m in step.targets)


Mention.model_rebuild()
RoomRef.model_rebuild()
