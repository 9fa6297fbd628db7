"""What a listener knows at each point of an instruction: where the robot is, what was just
named, which room the routine is in, and the person's answers still to apply.

Scope lifetime (the README's "How instructions are read" says the same):
- a room the person names (on a target, "in the garage"; or alone before the routine, "In the
  attic, ...") becomes the scope, marked *named*;
- every target grounded outside the scope moves it to that target's room, marked *implied*;
- another named room replaces it; nothing else ends it before the instruction does.
Context only ever narrows a mention that has several candidates, and only when it leaves
exactly one; see :func:`trustnav.grounding.engine.ground`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from trustnav.findings import Finding
from trustnav.geometry import Point
from trustnav.language.model import Mention


@dataclass(frozen=True, slots=True)
class Scope:
    rooms: tuple[str, ...]
    named: bool
    """True: a room the person named; False: the room the last target is in."""
    routine: bool = False
    """Named alone for what follows ("In the den, check all the lamps"): plurals keep to it."""


@dataclass
class Context:
    position: Point
    """Where the robot is at this point of the plan (superlatives are measured from here)."""
    previous: str | None = None
    """The last object grounded: what "it" and "that room" refer to."""
    scope: Scope | None = None
    upcoming: tuple[Mention, ...] = ()
    """Mentions still to come: the next target's room is context too."""
    answers: list[str] = field(default_factory=list)
    """The person's clarification answers, one per ambiguity, in the order they are met."""
    notes: list[Finding] = field(default_factory=list)
    looks_ahead: bool = True
    """False while trying an upcoming mention, so that the look-ahead does not recurse."""
    visited: frozenset[str] = frozenset()
    """What the plan visits so far: context never picks one of these again."""

    def trial(self) -> Context:
        """A copy for trying a mention without consuming answers or recording notes."""
        return Context(
            position=self.position,
            previous=self.previous,
            scope=self.scope,
            looks_ahead=False,
            visited=self.visited,
        )
