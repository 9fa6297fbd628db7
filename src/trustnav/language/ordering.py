"""Ordering as constraints: what the cues of an instruction say, and the solver that obeys them.

The parser reads each ordering cue into a constraint over the instruction's target mentions,
numbered in the order they were said:

- :class:`Before` ("A before B", "after A, B", "but before that"): one mention ahead of another;
- :class:`First` / :class:`Last` ("first A", "A last"): ahead of (behind) every other;
- :class:`Unordered` ("A and B in any order", "A or B", a plural): one step, no order inside;
- :class:`Anchored` ("after the bathtub, the towel rack"; "before Y, X"): mentions placed right
  next to a target already named, which is only the anchor, not a second visit.

Where no constraint speaks, mentions keep the order they were said in. :func:`solve` turns the
mentions and constraints into steps; constraints that cannot all hold ("A before B" and "B
before A", a target both first and last) raise :class:`OrderConflict` naming them: such an order
is never guessed; the instruction carries the :class:`OrderContradiction` and is not executed.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass

from trustnav.language.model import Choice, Contradiction, Mention, OrderContradiction, Step


@dataclass(frozen=True, slots=True)
class Before:
    """Mention ``earlier`` is visited before mention ``later``."""

    earlier: int
    later: int


@dataclass(frozen=True, slots=True)
class First:
    """Mention ``node`` comes before every mention not marked first."""

    node: int


@dataclass(frozen=True, slots=True)
class Last:
    """Mention ``node`` comes after every mention not marked last."""

    node: int


@dataclass(frozen=True, slots=True)
class Unordered:
    """The mentions form one step: visited nearest-first, or one of them for a ``choice``."""

    nodes: tuple[int, ...]
    choice: Choice | None = None


@dataclass(frozen=True, slots=True)
class Anchored:
    """Mentions ``nodes`` (in this order) come right after (or right before) ``anchor``."""

    nodes: tuple[int, ...]
    anchor: int
    after: bool = True


Constraint = Before | First | Last | Unordered | Anchored


def nodes_of(constraint: Constraint) -> tuple[int, ...]:
    """The mentions a constraint is about."""
    if isinstance(constraint, Before):
        return (constraint.earlier, constraint.later)
    if isinstance(constraint, First | Last):
        return (constraint.node,)
    if isinstance(constraint, Anchored):
        return (*constraint.nodes, constraint.anchor)
    return constraint.nodes


class OrderConflict(Exception):
    """The ordering cues contradict each other; ``contradiction`` says how, and which targets."""

    def __init__(self, kind: Contradiction, targets: Sequence[Mention]) -> None:
        self.contradiction = OrderContradiction(kind, tuple(dict.fromkeys(m.text for m in targets)))
        super().__init__(f"{kind}: {', '.join(self.contradiction.targets)}")


def solve(mentions: Sequence[Mention], constraints: Sequence[Constraint]) -> tuple[Step, ...]:
    """The steps that honour every constraint, otherwise in the order the mentions were said."""
    if not constraints:
        return tuple(Step(targets=(m,)) for m in mentions)
    unit_of, units, choices = _units(len(mentions), constraints)
    chains = _Chains([min(u) for u in units])

    def named(nodes: Sequence[int]) -> list[Mention]:
        return [mentions[n] for n in nodes]

    firsts: set[int] = set()
    lasts: set[int] = set()
    before: list[tuple[int, int]] = []
    for constraint in constraints:
        if isinstance(constraint, Anchored):
            moved = list(dict.fromkeys(unit_of[n] for n in constraint.nodes))
            if not chains.glue(moved, unit_of[constraint.anchor], constraint.after):
                nodes = [*constraint.nodes, constraint.anchor]
                raise OrderConflict("beside_and_elsewhere", named(nodes))
        elif isinstance(constraint, First):
            firsts.add(unit_of[constraint.node])
        elif isinstance(constraint, Last):
            lasts.add(unit_of[constraint.node])
        elif isinstance(constraint, Before):
            before.append((unit_of[constraint.earlier], unit_of[constraint.later]))
    first_chains = {chains.of[u] for u in firsts}
    last_chains = {chains.of[u] for u in lasts}
    for chain in sorted(first_chains & last_chains):
        nodes = [n for u in chains.members[chain] for n in units[u]]
        raise OrderConflict("first_and_last", named(nodes))
    edges: list[tuple[int, int]] = []
    for a, b in before:
        if chains.of[a] != chains.of[b]:
            edges.append((chains.of[a], chains.of[b]))
        elif chains.position(a) > chains.position(b):
            raise OrderConflict("each_before", named(sorted([units[a][0], units[b][0]])))
    order, stuck = _sorted(chains, edges, first_chains, last_chains)
    if stuck:
        nodes = [n for c in stuck for u in chains.members[c] for n in units[u]]
        raise OrderConflict("each_before", named(sorted(nodes)))
    return tuple(
        Step(targets=tuple(mentions[n] for n in units[u]), choice=choices.get(u))
        for chain in order
        for u in chains.members[chain]
    )


def _units(
    count: int, constraints: Sequence[Constraint]
) -> tuple[list[int], list[tuple[int, ...]], dict[int, Choice]]:
    """Merge the mentions of each :class:`Unordered` into one unit (a step); the others alone.

    Units are numbered in the order their first mention was said.
    """
    unit_of = list(range(count))
    choices: dict[int, Choice] = {}
    for constraint in constraints:
        if isinstance(constraint, Unordered) and constraint.nodes:
            merged = {unit_of[n] for n in constraint.nodes}
            into = min(merged)
            unit_of = [into if u in merged else u for u in unit_of]
            if constraint.choice is not None:
                choices[into] = constraint.choice
    number = {u: i for i, u in enumerate(dict.fromkeys(unit_of))}
    units: list[list[int]] = [[] for _ in number]
    for n, u in enumerate(unit_of):
        units[number[u]].append(n)
    renumbered = [number[u] for u in unit_of]
    return renumbered, [tuple(u) for u in units], {number[u]: c for u, c in choices.items()}


class _Chains:
    """Units glued into runs that are placed as one: an anchor and what must be right by it."""

    def __init__(self, keys: list[int]) -> None:
        self.members: list[list[int]] = [[u] for u in range(len(keys))]
        self.of = list(range(len(keys)))
        self.keys = keys
        """The first mention of each unit: where nothing else decides, the earliest said goes first."""

    def position(self, unit: int) -> int:
        return self.members[self.of[unit]].index(unit)

    def glue(self, moved: list[int], anchor: int, after: bool) -> bool:
        """Put ``moved`` right after (before) ``anchor``; False if that undoes an earlier glue."""
        target = self.of[anchor]
        if any(self.of[u] == target or len(self.members[self.of[u]]) > 1 for u in moved):
            return False
        for u in moved:
            self.members[self.of[u]] = []
            self.of[u] = target
        chain = self.members[target]
        at = chain.index(anchor) + (1 if after else 0)
        chain[at:at] = moved
        return True

    def key(self, chain: int) -> int:
        """A chain is where its anchor was said: what is glued to it moves there."""
        return self.keys[chain]


def _sorted(
    chains: _Chains, edges: list[tuple[int, int]], firsts: set[int], lasts: set[int]
) -> tuple[list[int], list[int]]:
    """Chains in an order that keeps every edge, the earliest said first; and those on a cycle.

    "First" and "last" yield to an explicit order: in "first the printer, but before that the
    washer" the washer goes before the printer.
    """
    live = [c for c, members in enumerate(chains.members) if members]
    after: dict[int, set[int]] = {c: set() for c in live}
    for a, b in edges:
        after[a].add(b)
    reach = {c: _reachable(after, c) for c in live}
    for c in live:
        if c in firsts:
            after[c] |= {d for d in live if d not in firsts and c not in reach[d]}
        if c in lasts:
            for d in live:
                if d not in lasts and d not in reach[c]:
                    after[d].add(c)
    waiting = dict.fromkeys(live, 0)
    for c in live:
        for d in after[c]:
            waiting[d] += 1
    # as early as the earliest said of what it must precede: "d before a" puts d right before a
    keys = {
        c: (min(chains.key(d) for d in {c} | _reachable(after, c)), chains.key(c)) for c in live
    }
    ready = [(keys[c], c) for c in live if waiting[c] == 0]
    heapq.heapify(ready)
    order: list[int] = []
    while ready:
        _, c = heapq.heappop(ready)
        order.append(c)
        for d in after[c]:
            waiting[d] -= 1
            if waiting[d] == 0:
                heapq.heappush(ready, (keys[d], d))
    return order, [c for c in live if waiting[c] > 0]


def _reachable(after: dict[int, set[int]], start: int) -> set[int]:
    seen: set[int] = set()
    todo = list(after[start])
    while todo:
        c = todo.pop()
        if c not in seen:
            seen.add(c)
            todo.extend(after[c])
    return seen
