"""Typed findings: what grounding (or an assessor) found, as a code and the facts behind it.

The engine records *what* it found (``Code.ABSENT_KIND`` with the words "piano"); the risk
layer reads the code for its dimension and severity (:mod:`trustnav.risk.severity`), one
renderer writes the English (:mod:`trustnav.findings.messages`), and the explanation reads ids and
words from ``data``. Nothing reads an English message back.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum, StrEnum
from typing import Any


class Status(Enum):
    """How a mention was grounded; a finding carries the status it gives its mention."""

    GROUNDED = "grounded"  # the mention names exactly the objects chosen (notes carry this)
    AMBIGUOUS = "ambiguous"  # several candidates and nothing to choose between them
    UNRESOLVED = "unresolved"  # "it" with nothing before it, a room-only target
    HALLUCINATION = "hallucination"  # no such thing (or room) in this home
    CONFLICT = "conflict"  # such things exist, but none meets the qualifiers
    CANCELLED = "cancelled"  # the person took the request back ("never mind")


class Code(StrEnum):
    """Every kind of finding. The data keys each one carries are listed with its message in
    :data:`trustnav.findings.messages.MESSAGES`."""

    # the person took it back
    CANCELLED = "cancelled"
    # nothing of that name here
    ABSENT_KIND = "absent_kind"
    ABSENT_VARIANT = "absent_variant"
    ABSENT_ROOM = "absent_room"
    ABSENT_ROOM_NUMBER = "absent_room_number"
    # such things exist, but not like that
    KIND_NOT_IN_ROOM = "kind_not_in_room"
    ALL_IN_UNWANTED_ROOM = "all_in_unwanted_room"
    TWO_ROOMS = "two_rooms"
    VALUES_CLASH = "values_clash"
    VALUE_DIFFERS = "value_differs"
    VALUE_NOT_KNOWN = "value_not_known"
    VALUE_NOT_FOUND = "value_not_found"
    NOTHING_LEFT = "nothing_left"
    IN_AVOIDED_ROOM = "in_avoided_room"
    TOO_FEW = "too_few"
    RANK_TOO_HIGH = "rank_too_high"
    NOT_NEAR = "not_near"
    NOTHING_NEAR = "nothing_near"
    CHOICE_FAILED = "choice_failed"
    # which one?
    SEVERAL = "several"
    SEVERAL_REFERENCES = "several_references"
    WHICH_OF_CHOICE = "which_of_choice"
    NO_REFERENT = "no_referent"
    EXCLUSION_UNCLEAR = "exclusion_unclear"
    AVOIDANCE_UNCLEAR = "avoidance_unclear"
    FARTHEST_ORDER_UNCLEAR = "farthest_order_unclear"
    IT_REFERS_TO_NOTHING = "it_refers_to_nothing"
    WHICH_ROOM = "which_room"
    UNNAMED_ROOM = "unnamed_room"
    IN_NO_ROOM = "in_no_room"
    PREVIOUS_IN_NO_ROOM = "previous_in_no_room"
    ROOM_ONLY = "room_only"
    NO_KIND = "no_kind"
    BUILDING_PART = "building_part"
    NOTHING_TO_GO_TO = "nothing_to_go_to"
    ORDER_CONFLICT = "order_conflict"
    TOO_LONG = "too_long"
    # notes: assumptions and choices made on the way
    UNCHECKED = "unchecked"
    READ_AS = "read_as"
    SAID_CANCELS = "said_cancels"
    READ_AS_SUB_KIND = "read_as_sub_kind"
    CHOSE_NEAREST = "chose_nearest"
    CONTEXT_CHOSE = "context_chose"
    PART_LEFT_OUT = "part_left_out"
    PART_DOES_NOT_NARROW = "part_does_not_narrow"
    ROUTE_NOT_CHECKED = "route_not_checked"
    PARSER_NOTE = "parser_note"
    # outside grounding: the pipeline, the LLM agents
    PLAN_REFUSED = "plan_refused"
    ASSESSMENT_FAILED = "assessment_failed"
    LLM_PARSE_NOT_USED = "llm_parse_not_used"
    REPORTED = "reported"


@dataclass(frozen=True, slots=True)
class Finding:
    """One finding: its code, the status it gives its mention, and the facts for the message."""

    code: Code
    status: Status = Status.GROUNDED
    data: Mapping[str, Any] = field(default_factory=dict)

    @property
    def mention(self) -> str | None:
        """The words of the instruction the finding is about, if it is about a mention."""
        value = self.data.get("mention")
        return value if isinstance(value, str) else None

    @property
    def objects(self) -> tuple[str, ...]:
        """Map ids the finding is about: candidates, or objects in conflict, or the chosen one."""
        return tuple(self.data.get("objects", ()))

    def about_reference_of(self, mention: str) -> Finding:
        """The same finding, said of the reference of ``mention`` ("the window" of "the chair
        closest to the window")."""
        return Finding(self.code, self.status, {**self.data, "reference_of": mention})
