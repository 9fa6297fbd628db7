"""The schema the LLM mention parser answers in, and its conversion to the parse model.

The LLM's answer is outside data: pydantic validates it (and gives the JSON schema the endpoint
is asked to follow). What grounding reads is the plain :mod:`trustnav.language.model`, so the
answer is converted once, here, and then normalised like the rule parser's output.
"""

from __future__ import annotations

from dataclasses import asdict

from pydantic import BaseModel, ConfigDict, Field

from trustnav.language import model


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
    several: bool = Field(False, description='"in the bedrooms", "in both bathrooms"')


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
    holds: tuple[str, ...] = Field(
        default=(), description='what it holds: "the drawer where the batteries are": ("battery",)'
    )
    measures: tuple[tuple[str, str], ...] = Field(
        default=(), description='numbers said with a unit: "the 120 cm desk": (("120", "cm"),)'
    )
    relation: Relation | None = None
    quantity: model.Quantity = Field(
        "one",
        description='"one": the (must be unique); "any": a/any (nearest will do); "all": every/plural',
    )
    count: int | None = Field(None, description='"two chairs", "both sinks": how many are meant')
    anaphoric: bool = Field(False, description='"it", "there": the previous target again')
    refines: bool = Field(
        False,
        description='"the one in bedroom 2": more about the previous target, or another of its kind',
    )


class Relation(_Frozen):
    """A spatial relation: nearest / farthest (to a reference, or to the robot), or near X."""

    kind: model.RelationKind
    reference: Mention | None = Field(
        None, description="the reference object; None means the robot's current position"
    )
    reference_is_previous: bool = Field(False, description='"closest to it": the previous target')
    rank: int = Field(1, ge=1, description='"the second closest chair": 2')


class Step(_Frozen):
    """Targets with no order among them: they are visited nearest-first."""

    targets: tuple[Mention, ...]
    choice: model.Choice | None = Field(
        None, description='"A or B": visit one of the targets ("ask" which, or "any": the nearest)'
    )


class LlmParse(_Frozen):
    # The LLM's answer: trustnav.language.model.ParsedInstruction as JSON. No docstring and the
    # old title, so the schema the endpoint sees (and the response cache's keys) is unchanged.

    model_config = ConfigDict(frozen=True, extra="forbid", title="ParsedInstruction")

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


Mention.model_rebuild()
RoomRef.model_rebuild()


def from_parsed(parsed: model.ParsedInstruction) -> LlmParse:
    """The answer an LLM would give for ``parsed`` (stand-in models in tests and benchmarks)."""
    fields = asdict(parsed)
    del fields["order_conflict"]  # an LLM answers steps; it has no contradiction to report
    for step in fields["steps"]:  # nor a farthest-first order: its schema stays as it was,
        del step["farthest_first"]  # so cached answers keep their keys
    return LlmParse.model_validate(fields)


def to_parsed(answer: LlmParse) -> model.ParsedInstruction:
    """The LLM's validated answer as the parse model grounding reads, normalised."""
    return model.normalised(
        model.ParsedInstruction(
            steps=tuple(
                model.Step(targets=tuple(_mention(m) for m in s.targets), choice=s.choice)
                for s in answer.steps
            ),
            excluded=tuple(_mention(m) for m in answer.excluded),
            avoided=tuple(_mention(m) for m in answer.avoided),
            cancelled_by=answer.cancelled_by,
            notes=answer.notes,
        )
    )


def _mention(mention: Mention) -> model.Mention:
    relation = mention.relation
    return model.Mention(
        text=mention.text,
        head=mention.head,
        modifiers=mention.modifiers,
        room=None if mention.room is None else _room(mention.room),
        other_rooms=tuple(_room(r) for r in mention.other_rooms),
        not_rooms=tuple(_room(r) for r in mention.not_rooms),
        not_modifiers=mention.not_modifiers,
        holds=mention.holds,
        measures=mention.measures,
        relation=None
        if relation is None
        else model.Relation(
            kind=relation.kind,
            reference=None if relation.reference is None else _mention(relation.reference),
            reference_is_previous=relation.reference_is_previous,
            rank=relation.rank,
        ),
        quantity=mention.quantity,
        count=mention.count,
        anaphoric=mention.anaphoric,
        refines=mention.refines,
    )


def _room(room: RoomRef) -> model.RoomRef:
    return model.RoomRef(
        words=room.words,
        number=room.number,
        anaphoric=room.anaphoric,
        containing=None if room.containing is None else _mention(room.containing),
        several=room.several,
    )
