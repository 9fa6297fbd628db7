"""The one renderer of findings: a finding's code and data in, the sentence a person reads out.

One row per code. Each row names the data keys it reads, so a finding's facts and its words
cannot drift apart; lists are cut here (a clarification shows six candidates, a conflict five
rooms), never in the engine.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from trustnav.findings.model import Code, Finding

Data = Mapping[str, Any]

SHOWN_CANDIDATES = 6
"""A question lists this many candidates, with "..." when there are more."""
SHOWN_ROOMS = 5
"""A room conflict names this many rooms, with "..." when there are more."""


def _cut(names: Sequence[str], limit: int) -> str:
    return ", ".join(names[:limit]) + (", ..." if len(names) > limit else "")


def _unmatched(data: Data) -> str:
    """The lead-in when the person's answer did not pick one, so a question never just repeats."""
    answer, outcome = data.get("answer"), data.get("answer_outcome")
    if outcome == "none":
        return f'your answer "{answer}" matches none of them; '
    if outcome == "same":
        return f'your answer "{answer}" does not tell them apart; '
    return ""


def _several(d: Data) -> str:
    shown = ", ".join(d["labels"][:SHOWN_CANDIDATES])
    more = ", ..." if d["count"] > SHOWN_CANDIDATES else ""
    return f'{_unmatched(d)}{d["count"]} objects match "{d["mention"]}": {shown}{more}'


def _several_references(d: Data) -> str:
    shown = ", ".join(d["labels"][:SHOWN_CANDIDATES])
    return (
        f'{_unmatched(d)}{d["count"]} objects match "{d["reference"]}", '
        f'the reference of "{d["mention"]}": {shown}'
    )


def _which_of_choice(d: Data) -> str:
    missing = "; ".join(render(f) for f in d["missing"])
    return f'"{d["mention"]}": which one? {", ".join(d["labels"])}' + (
        f" ({missing})" if missing else ""
    )


def _kind_not_in_room(d: Data) -> str:
    found_in = _cut(d["found_in"], SHOWN_ROOMS)
    return f'"{d["kind"]}" exists, but in {found_in}, not in {_cut(d["asked"], SHOWN_ROOMS)}'


def _absent_variant(d: Data) -> str:
    return f'no "{d["words"]}" in this home (there is: {", ".join(d["similar"])})'


MESSAGES: dict[Code, Callable[[Data], str]] = {
    Code.CANCELLED: lambda d: (
        f'the instruction was cancelled ("{d["said"]}"); nothing will be done'
    ),
    Code.ABSENT_KIND: lambda d: f'no "{d["words"]}" in this home',
    Code.ABSENT_VARIANT: _absent_variant,
    Code.ABSENT_ROOM: lambda d: f'no room "{d["words"]}" in this home',
    Code.ABSENT_ROOM_NUMBER: lambda d: (
        f"no {d['words']} in this home (there is: {', '.join(d['rooms'])})"
    ),
    Code.KIND_NOT_IN_ROOM: _kind_not_in_room,
    Code.ALL_IN_UNWANTED_ROOM: lambda d: f"every {d['kind']} is in {d['room']}",
    Code.TWO_ROOMS: lambda d: (
        f'"{d["mention"]}" names two different rooms: '
        f"{', '.join(d['first'])} and {', '.join(d['second'])}"
    ),
    Code.VALUES_CLASH: lambda d: (
        f'"{d["mention"]}": {" and ".join(d["values"])} cannot both describe one object'
    ),
    Code.VALUE_DIFFERS: lambda d: (
        f"no {d['kind']} is {d['word']} ({'; '.join(f'{i}: {v}' for i, v in d['recorded'])})"
    ),
    Code.VALUE_NOT_KNOWN: lambda d: f"no {d['kind']} is known to be {d['word']}",
    Code.VALUE_NOT_FOUND: lambda d: f'no {d["kind"]} is "{d["word"]}"',
    Code.NOTHING_LEFT: lambda d: f'nothing is left of "{d["mention"]}" after the exclusions',
    Code.IN_AVOIDED_ROOM: lambda d: (
        f'"{d["mention"]}" is in {", ".join(d["rooms"])}, which you asked to avoid '
        f"({', '.join(d['said'])})"
    ),
    Code.TOO_FEW: lambda d: f'"{d["mention"]}" asks for {d["count"]}, but only {d["found"]} match',
    Code.RANK_TOO_HIGH: lambda d: f'"{d["mention"]}": there are only {d["found"]}',
    Code.NOT_NEAR: lambda d: (
        f"no {d['kind']} is near {d['reference']} (closest: {d['closest']}, {d['distance']:.1f} m)"
    ),
    Code.NOTHING_NEAR: lambda d: (
        f'nothing matching "{d["mention"]}" is near any of {d["references"]} objects'
    ),
    Code.CHOICE_FAILED: lambda d: f'"{d["mention"]}": ' + "; ".join(render(f) for f in d["parts"]),
    Code.SEVERAL: _several,
    Code.SEVERAL_REFERENCES: _several_references,
    Code.WHICH_OF_CHOICE: _which_of_choice,
    Code.NO_REFERENT: lambda d: f'"{d["mention"]}" does not refer to anything before it',
    Code.EXCLUSION_UNCLEAR: lambda d: f'"{d["mention"]}": which one should be left out?',
    Code.AVOIDANCE_UNCLEAR: lambda d: f'"{d["mention"]}": which place should be kept clear of?',
    Code.FARTHEST_ORDER_UNCLEAR: lambda d: (
        f'"farthest first": {", ".join(d["objects"])} in order of distance from here, or each '
        "time the farthest from the one before?"
    ),
    Code.IT_REFERS_TO_NOTHING: lambda d: f'"{d["mention"]}": "it" refers to nothing before it',
    Code.WHICH_ROOM: lambda d: f'"{d["mention"]}": which room is "that room"?',
    Code.UNNAMED_ROOM: lambda d: f'"{d["mention"]}": which room do you mean?',
    Code.IN_NO_ROOM: lambda d: f'"{d["mention"]}" is in no room',
    Code.PREVIOUS_IN_NO_ROOM: lambda d: f"{d['object']} is in no room",
    Code.ROOM_ONLY: lambda d: (
        f'"{d["mention"]}" names a room ({", ".join(d["rooms"])}), not an object: '
        "which object there?"
    ),
    Code.NO_KIND: lambda d: f'"{d["mention"]}" does not say what to go to',
    Code.BUILDING_PART: lambda d: (
        f'"{d["mention"]}" is part of the building, not an object on the map: which object there?'
    ),
    Code.NOTHING_TO_GO_TO: lambda d: "found nothing in the instruction to go to",
    Code.ORDER_CONFLICT: lambda d: (
        ORDER_OPENINGS.get(d["contradiction"], "the order contradicts itself: ")
        + ORDER_CONTRADICTIONS[d["contradiction"]].format(
            " and ".join(f'"{t}"' for t in d["targets"])
        )
        + ORDER_CLOSINGS.get(
            d["contradiction"], "; please say the whole instruction again in the order you want"
        )
    ),
    Code.TOO_LONG: lambda d: (
        f"the instruction is {d['length']} characters long; "
        f"at most {d['limit']} are read, please say it in fewer words"
    ),
    Code.UNCHECKED: lambda d: f'"{d["word"]}" is not recorded for {d["kind"]}; not checked',
    Code.READ_AS: lambda d: f'read "{d["heard"]}" as "{d["meant"]}"',
    Code.SAID_CANCELS: lambda d: f'"{d["said"]}" cancels what came before it',
    Code.READ_AS_SUB_KIND: lambda d: f'"{d["mention"]}": read as {" or ".join(d["kinds"])}',
    Code.CHOSE_NEAREST: lambda d: f'"{d["mention"]}": chose the nearest, {d["object"]}',
    Code.CONTEXT_CHOSE: lambda d: (
        f'"{d["mention"]}": {d["object"]}, the one in {d["room"]} ({CONTEXT_REASONS[d["by"]]})'
    ),
    Code.PART_LEFT_OUT: lambda d: f'"{d["mention"]}" is not on the map; left out',
    Code.PART_DOES_NOT_NARROW: lambda d: f'"{d["mention"]}" is not on the map; it does not narrow',
    Code.ROUTE_NOT_CHECKED: lambda d: (
        f'the route is not checked against "avoid {", ".join(d["said"])}": no target is there, '
        "but the navigation stack must keep the path clear of it"
    ),
    Code.PARSER_NOTE: lambda d: str(d["text"]),
    Code.PLAN_REFUSED: lambda d: f"plan refused: {d['problem']}",
    Code.ASSESSMENT_FAILED: lambda d: f"risk assessment failed ({d['cause']}); not executed",
    Code.LLM_PARSE_NOT_USED: lambda d: (
        f"LLM parse not used ({d['problem']}); the built-in parser read it"
    ),
    Code.REPORTED: lambda d: str(d["text"]),
}

ORDER_CONTRADICTIONS: dict[str, str] = {
    "each_before": "{} are each asked for before the other",
    "first_and_last": "{} is asked for both first and last",
    "beside_and_elsewhere": "{}: one is asked for right next to the other, and elsewhere too",
    "unread": "{} places a target in a way this reading cannot follow",
    "conditional": "{} makes the choice of target depend on something I cannot check",
    "measure": "{} compares a measure that I cannot check",
}
ORDER_OPENINGS: dict[str, str] = {
    "unread": "the order is unclear: ",
    "conditional": "the plan is unclear: ",
    "measure": "the request is unclear: ",
}
"""How the message opens, where it is not "the order contradicts itself: "."""
ORDER_CLOSINGS: dict[str, str] = {
    "conditional": "; please say which to go to",
    "measure": "; please say which one you mean",
}
"""How the message ends, where it is not "please say the whole instruction again ..."."""
"""How ordering cues contradict (the ``contradiction`` of an ``ORDER_CONFLICT``)."""

CONTEXT_REASONS: dict[str, str] = {
    "room_named": "the room named",
    "room_named_before": "the room named before",
    "previous_target": "the room of the previous target",
    "next_target": "the room of the next target",
}
"""Why context picked one candidate (the ``by`` of a ``CONTEXT_CHOSE`` note)."""


def render(finding: Finding) -> str:
    """The sentence for a finding; a finding about a relation's reference says so."""
    text = MESSAGES[finding.code](finding.data)
    reference_of = finding.data.get("reference_of")
    return f'{text} (the reference of "{reference_of}")' if reference_of else text
