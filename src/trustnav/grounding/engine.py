"""Grounding: resolve each mention of a parsed instruction to map objects, with evidence.

For every mention the engine narrows the objects of its kind by room, properties, exclusions and
spatial relation, then applies its quantity ("the" must leave exactly one). What is left, or why
nothing is, becomes a :class:`MentionGrounding`. Steps are grounded in visiting order, so
"nearest" and "it" refer to where the robot is at that point of the plan.
"""

from __future__ import annotations

import heapq
import re
from collections.abc import Callable, Collection, Iterable, Sequence
from dataclasses import replace
from itertools import chain

from trustnav.findings import Code, Finding, Status
from trustnav.geometry import Point
from trustnav.grounding.context import Context, Scope
from trustnav.grounding.model import GroundedInstruction, MentionGrounding
from trustnav.language import lexicon
from trustnav.language.model import (
    ANY_THING,
    Mention,
    OrderContradiction,
    ParsedInstruction,
    RoomRef,
    Step,
)
from trustnav.language.vocabulary import Phrase, Vocabulary, phrase_of
from trustnav.map.route import nearest_first

TIE_METRES = 0.01
"""Two candidates closer than this to the reference distance are a tie: ask, don't guess."""
NEAR_METRES = 3.0
""""Next to X" / "near X": within 3 m of X (room scale); farther is not near."""
NEAR_CLEAR_RATIO = 1.3
"""For "next to X" the nearest candidate must be clearly nearer than the second one."""
OFFERED = 10
"""A clarification lists at most this many candidates, the nearest first."""
ROOMS_NAMED = 5
"""A room conflict names this many rooms where the kind is (more are "...")."""

_FAILURE_RANK: dict[Status, int] = {
    Status.GROUNDED: 0,
    Status.AMBIGUOUS: 1,
    Status.UNRESOLVED: 2,
    Status.CONFLICT: 3,
    Status.HALLUCINATION: 4,
    Status.CANCELLED: 5,
}
"""Which failure of "A or B" speaks for the choice: a missing or impossible thing before a
question (a choice with a piano in it is refused, not asked about)."""


class _Failure(Exception):
    """A mention cannot be grounded; carries the finding and the candidates to offer."""

    def __init__(self, finding: Finding, candidates: Sequence[str] = ()):
        super().__init__(finding.code)
        self.finding = finding
        self.status = finding.status
        self.candidates = tuple(candidates)


def _fail(code: Code, status: Status, candidates: Sequence[str] = (), **data: object) -> _Failure:
    return _Failure(Finding(code, status, data), candidates)


def _note(code: Code, **data: object) -> Finding:
    return Finding(code, Status.GROUNDED, data)


def ground(
    parsed: ParsedInstruction,
    vocabulary: Vocabulary,
    start: Point,
    answers: Sequence[str] = (),
) -> GroundedInstruction:
    """Ground every target of ``parsed`` from ``start``; ``answers`` resolve ambiguities in turn.

    Steps are grounded in visiting order, with a :class:`Context` carried from one mention to
    the next: the robot's position, the last target, the room the routine is in.
    """
    if parsed.cancelled:
        return _cancelled(parsed)
    grounder = _Grounder(vocabulary)
    context = Context(position=start, answers=list(answers))
    grounder.set_exclusions(parsed, context)
    groundings: list[MentionGrounding] = list(grounder.unclear)
    plan: list[str] = []
    mentions = [m for step in parsed.steps for m in step.targets]
    seen = 0
    room_sent_to: Mention | None = None  # "go to the kitchen and check the sink"
    last_visit: frozenset[str] = frozenset()  # the ids the previous step visited
    for step in parsed.steps:
        step_start = context.position
        chosen: list[str] = []
        if step.choice is not None:
            seen += len(step.targets)
            context.upcoming = tuple(mentions[seen:])
            results = [grounder.resolve_choice(step, context)]
        else:
            results = []
            for mention in step.targets:
                seen += 1
                context.upcoming = tuple(mentions[seen:])
                followed = seen < len(mentions) and not mentions[seen].names_room_only
                if mention.names_room_only and followed:
                    rooms = grounder.room_hint(mention)
                    if rooms is not None:
                        context.scope, room_sent_to = (
                            Scope(rooms, named=True, routine=True),
                            mention,
                        )
                        continue
                if len(mentions) > 1 and grounder.is_bare_building_part(mention):
                    context.notes.append(_note(Code.PART_LEFT_OUT, mention=mention.text))
                    continue  # "the high chair in the corner"
                context.position = step_start
                result = grounder.resolve(mention, context)
                results.append(result)
                if room_sent_to is not None and not _inside(result, context.scope, vocabulary):
                    # the next target is not in that room: the room stands as a target itself
                    results.append(grounder.resolve(room_sent_to, context))
                room_sent_to = None
                grounder.move_scope(mention, result, context)
        for result in results:
            groundings.append(result)
            if result.mention.anaphoric and set(result.chosen) <= last_visit:
                continue  # "the windows in the sunroom, check them": the same visit
            chosen.extend(i for i in result.chosen if i not in chosen)
            if result.chosen:
                context.previous = result.chosen[-1]
        last_visit = frozenset(chosen) or last_visit
        ordered = (
            _farthest_first(vocabulary, chosen, step_start)
            if step.farthest_first
            else nearest_first(vocabulary.index, chosen, step_start)
        )
        if step.farthest_first and ordered != _farthest_each_time(vocabulary, chosen, step_start):
            groundings.append(_farthest_order_unclear(ordered))  # two readings, two orders
        if plan and ordered and plan[-1] == ordered[0]:
            ordered = ordered[1:]
        plan.extend(ordered)
        context.visited = frozenset(plan)
        context.position = vocabulary.index.objects[plan[-1]].position if plan else step_start
    notes = _parser_notes(parsed) + tuple(context.notes) + grounder.route_notes(plan)
    if parsed.order_conflict is not None:  # the cues contradict: ask, never guess the order
        groundings.append(_order_conflict(parsed.order_conflict))
    return GroundedInstruction(
        parsed=parsed, groundings=tuple(groundings), plan=tuple(plan), notes=notes
    )


def _farthest_each_time(vocabulary: Vocabulary, ids: list[str], origin: Point) -> list[str]:
    """ "farthest one first" read the other way: each time the farthest left from where the
    robot is."""
    objects, left, at, order = vocabulary.index.objects, list(ids), origin, []
    while left:
        far = max(left, key=lambda i: (objects[i].position.distance_to(at), i))
        order.append(far)
        left.remove(far)
        at = objects[far].position
    return order


def _farthest_order_unclear(ordered: list[str]) -> MentionGrounding:
    """ "every sink, farthest one first": farthest from the start, or each time from the one
    before? Where the two orders differ, the gate asks."""
    return MentionGrounding(
        mention=Mention(text="farthest first"),
        status=Status.UNRESOLVED,
        finding=Finding(
            Code.FARTHEST_ORDER_UNCLEAR, Status.UNRESOLVED, {"objects": tuple(ordered)}
        ),
    )


def _farthest_first(vocabulary: Vocabulary, ids: list[str], origin: Point) -> list[str]:
    objects = vocabulary.index.objects
    return sorted(ids, key=lambda i: (-objects[i].position.distance_to(origin), i))


def _cancelled(parsed: ParsedInstruction) -> GroundedInstruction:
    said = parsed.cancelled_by or "cancel"
    grounding = MentionGrounding(
        mention=Mention(text=said),
        status=Status.CANCELLED,
        finding=Finding(Code.CANCELLED, Status.CANCELLED, {"said": said}),
    )
    return GroundedInstruction(
        parsed=parsed, groundings=(grounding,), plan=(), notes=_parser_notes(parsed)
    )


def _order_conflict(contradiction: OrderContradiction) -> MentionGrounding:
    data = {"contradiction": contradiction.kind, "targets": contradiction.targets}
    return MentionGrounding(
        mention=Mention(text=" ".join(contradiction.targets)),
        status=Status.UNRESOLVED,
        finding=Finding(Code.ORDER_CONFLICT, Status.UNRESOLVED, data),
    )


_READ_AS = re.compile(r'^read "(?P<heard>[^"]*)" as "(?P<meant>[^"]*)"$')


def _parser_notes(parsed: ParsedInstruction) -> tuple[Finding, ...]:
    """The parser's notes as findings (a word read as a map word counts as an assumption)."""
    found = []
    for text in parsed.notes:
        read = _READ_AS.match(text)
        found.append(
            _note(Code.READ_AS, **read.groupdict()) if read else _note(Code.PARSER_NOTE, text=text)
        )
    return tuple(found)


def _answer_outcome(narrowed: list[str], candidates: list[str]) -> str | None:
    """How a person's answer that did not pick one failed, so the question never just repeats."""
    if not narrowed:
        return "none"
    if len(narrowed) == len(candidates):
        return "same"
    return None


def _first(favoured: list[str], candidates: list[str]) -> list[str]:
    return list(dict.fromkeys(favoured + candidates))


def _unmatched(
    recorded: bool,
    said: str,
    unchecked: str,
    candidates: list[str],
    kind_name: str,
    notes: list[Finding],
) -> list[str]:
    """No candidate matches what was said of it: a conflict where the map records that kind of
    thing for them, else it cannot decide (unknown is not false) and the candidates stay."""
    if recorded:
        raise _fail(
            Code.VALUE_NOT_FOUND,
            Status.CONFLICT,
            kind=kind_name,
            word=said,
            objects=tuple(candidates),
        )
    notes.append(_note(Code.UNCHECKED, word=unchecked, kind=kind_name))
    return candidates


def _is_measure(word: str) -> bool:
    return word.replace(".", "", 1).isdigit()


def _names_one_by_relation(mention: Mention) -> bool:
    relation = mention.relation
    return relation is not None and (
        relation.reference is not None or relation.kind in {"nearest", "farthest"}
    )


def _check_values(mention: Mention) -> None:
    """Two values that cannot describe one object ("the red blue chair") contradict."""
    if len(mention.modifiers) < 2:
        return  # one value contradicts nothing
    words = [lexicon.canonical_adjective(w) for w in mention.modifiers]
    for group in lexicon.EXCLUSIVE_VALUES:
        clash = sorted({w for w in words if w in group})
        if len(clash) > 1:
            raise _fail(Code.VALUES_CLASH, Status.CONFLICT, mention=mention.text, values=clash)


def _inside(result: MentionGrounding, scope: Scope | None, vocabulary: Vocabulary) -> bool:
    if scope is None or not result.chosen:
        return True
    return all(vocabulary.index.objects[i].room_id in scope.rooms for i in result.chosen)


class _Grounder:
    def __init__(self, vocabulary: Vocabulary) -> None:
        self.vocabulary = vocabulary
        self.index = vocabulary.index
        self.excluded: frozenset[str] = frozenset()
        """Objects the person ruled out ("but not the chair")."""
        self.avoided_rooms: dict[str, str] = {}
        """Rooms to keep clear of -> how the person said it ("avoid the garage")."""
        self.avoided_ids: dict[str, str] = {}
        self.unclear: list[MentionGrounding] = []
        """Exclusions that name nothing: the person is asked what to leave out."""

    # --- context -------------------------------------------------------------------------
    def in_context(
        self, mention: Mention, candidates: list[str], context: Context, notes: list[Finding]
    ) -> list[str]:
        """Narrow several candidates by the routine's room, or the next target's room.

        Only a mention with no room, relation or quantity of its own is narrowed, and only to
        exactly one candidate; otherwise the candidates the context favours come first.
        """
        scope = context.scope
        if mention.relation is not None and mention.room is None and scope and scope.routine:
            # "In the study, check the desk, then the window farthest from it": the study's
            return self.in_rooms_of(candidates, set(scope.rooms)) or candidates
        if mention.room is not None or mention.relation is not None or mention.anaphoric:
            return candidates
        if mention.quantity == "any" or not candidates:
            return candidates
        if len(candidates) == 1:  # the plain kind elsewhere, or the routine room's sub-kind?
            outside = (
                scope is not None
                and scope.named
                and (self.index.objects[candidates[0]].room_id not in scope.rooms)
            )
            scoped = self.sub_kinds_in(mention, scope.rooms) if scope and outside else []
            if not scoped or mention.quantity != "one":
                return candidates
            # "In the cellar, ... the cooler": the cellar's wine cooler, not the garage's cooler
            return self.favour(mention, _first(scoped, candidates), scoped, "room_named", notes)
        if mention.quantity == "all":  # "In the den, check all the lamps"
            if scope is not None and scope.routine:
                inside = self.in_rooms_of(candidates, set(scope.rooms))
                return inside or candidates
            return candidates
        others = [  # "the sink, then the sink": context never picks what the plan visits already
            c for c in candidates if c != context.previous and c not in context.visited
        ]
        before = self.in_rooms_of(others, set(scope.rooms)) if scope else []
        if scope is not None and scope.named:  # a sub-kind only for a room the person named:
            before = before or self.sub_kinds_in(mention, scope.rooms)  # "the table, then the
        # sofa" with a coffee and a dining table and no plain one asks which table
        if scope is not None and scope.named and before:
            return self.favour(mention, candidates, before, "room_named_before", notes)
        after_rooms = self.next_rooms(context, mention)
        after = self.in_rooms_of(others, set(after_rooms)) if after_rooms else []
        if after_rooms and self.next_room_named(context):  # "the couch, the lamp and the
            after = after or self.sub_kinds_in(mention, after_rooms)  # window in the den"
        if len({self.vocabulary.object_kind.get(c) for c in candidates}) > 1:
            # "the table" with a coffee and a dining table: the kind itself is unsaid, and only
            # a room the person names may settle it, not a neighbour's room
            before = before if scope is not None and scope.named else []
            after = after if self.next_room_named(context) else []
        if len(before) == 1 and len(after) == 1 and before != after:
            return _first(before + after, candidates)  # the neighbours disagree: ask
        if before:
            return self.favour(mention, candidates, before, "previous_target", notes)
        if after:
            return self.favour(mention, candidates, after, "next_target", notes)
        return candidates

    def favour(
        self,
        mention: Mention,
        candidates: list[str],
        chosen: list[str],
        by: str,
        notes: list[Finding],
    ) -> list[str]:
        if len(chosen) == 1:
            room = self.index.room_name_of(chosen[0])
            notes.append(
                _note(
                    Code.CONTEXT_CHOSE,
                    mention=mention.text,
                    object=chosen[0],
                    objects=(chosen[0],),
                    room=room,
                    by=by,
                )
            )
            return chosen
        return _first(chosen, candidates)

    def sub_kinds_in(self, mention: Mention, rooms: tuple[str, ...]) -> list[str]:
        """The room's objects of the kinds the head names ("lamp": its floor lamp), that fit
        the mention's properties ("the brown chair": the study's brown armchair)."""
        if not mention.head:
            return []
        try:
            keys, prefix = self.kinds(mention.head)
            if prefix:
                return []
            found = self.in_rooms(self.sub_kinds(mention.head, keys), set(rooms))
            for word in mention.modifiers:
                found = self.matching(word, found)
        except _Failure:
            return []
        return found

    def matching(self, word: str, candidates: list[str]) -> list[str]:
        """The candidates that record ``word`` as a property value (none may: then no one)."""
        vocabulary = self.vocabulary
        word = lexicon.canonical_adjective(word)
        accepted = {word} | lexicon.VALUE_FAMILIES.get(word, frozenset())
        return [
            c for c in candidates if any(c in vocabulary.value_objects.get(w, ()) for w in accepted)
        ]

    def next_rooms(self, context: Context, mention: Mention) -> tuple[str, ...]:
        """The room of the next target that names one or is grounded to one object; never one
        of the same kind ("the sink, then the one in the kitchen" is another sink)."""
        if not context.looks_ahead:
            return ()
        for upcoming in context.upcoming:
            if upcoming.anaphoric or upcoming.refines or upcoming.head == mention.head:
                return ()
            if upcoming.room is not None:
                return self.room_hint(upcoming) or ()
            trial = self.resolve(upcoming, context.trial())
            if trial.status is Status.GROUNDED and len(trial.chosen) == 1:
                room = self.index.objects[trial.chosen[0]].room_id
                return (room,) if room else ()
            if trial.status is not Status.AMBIGUOUS:
                return ()
        return ()

    def next_room_named(self, context: Context) -> bool:
        """Whether the next target names its room (not only lies in one)."""
        return next((m.room is not None for m in context.upcoming), False)

    def move_scope(self, mention: Mention, result: MentionGrounding, context: Context) -> None:
        """A named room becomes the scope; a target outside the scope moves it to its room."""
        if result.status is not Status.GROUNDED or not result.chosen:
            return
        rooms = tuple(
            dict.fromkeys(r for i in result.chosen if (r := self.index.objects[i].room_id))
        )
        if not rooms:
            return
        if mention.room is not None and not mention.room.anaphoric:
            context.scope = Scope(rooms, named=True)
        elif context.scope is None or not set(rooms) <= set(context.scope.rooms):
            if len(rooms) == 1:
                context.scope = Scope(rooms, named=False)

    # --- what the person ruled out -----------------------------------------------------
    def set_exclusions(self, parsed: ParsedInstruction, context: Context) -> None:
        self.excluded = self.excluded_ids(parsed.excluded, context)
        for mention in parsed.avoided:
            try:
                if mention.names_room_only:
                    rooms = self.rooms(mention.room, context, mention)  # type: ignore[arg-type]
                    self.avoided_rooms.update((r, mention.text) for r in rooms)
                else:
                    found = self.candidates(mention, context, [])
                    self.avoided_ids.update((i, mention.text) for i in found)
            except _Failure as failure:
                if failure.status is Status.UNRESOLVED:  # "stay out of there": which room?
                    finding = Finding(
                        Code.AVOIDANCE_UNCLEAR, Status.UNRESOLVED, {"mention": mention.text}
                    )
                    self.unclear.append(
                        MentionGrounding(mention=mention, status=Status.UNRESOLVED, finding=finding)
                    )
                elif failure.status is Status.HALLUCINATION:  # "steer clear of the stairs gate"
                    self.unclear.append(  # in a home without one: the map is not the home
                        MentionGrounding(  # the person sees, so nothing is done on it
                            mention=mention, status=Status.HALLUCINATION, finding=failure.finding
                        )
                    )

    def keep_clear(self, mention: Mention, candidates: list[str]) -> list[str]:
        """Candidates outside what the person said to avoid; a conflict if none is left."""
        if not self.avoided_rooms and not self.avoided_ids:
            return candidates
        kept = [
            c
            for c in candidates
            if c not in self.avoided_ids and self.index.objects[c].room_id not in self.avoided_rooms
        ]
        if kept:
            return kept
        said = {
            self.avoided_ids.get(c) or self.avoided_rooms.get(self.index.objects[c].room_id or "")
            for c in candidates
        }
        raise _fail(
            Code.IN_AVOIDED_ROOM,
            Status.CONFLICT,
            mention=mention.text,
            objects=tuple(candidates),
            rooms=sorted({self.index.room_name_of(c) for c in candidates}),
            said=sorted(w for w in said if w),
        )

    def route_notes(self, plan: list[str]) -> tuple[Finding, ...]:
        """Avoidance is honoured for targets; the route between them is the robot's to plan."""
        if not plan or not (self.avoided_rooms or self.avoided_ids):
            return ()
        said = sorted(set(self.avoided_rooms.values()) | set(self.avoided_ids.values()))
        return (_note(Code.ROUTE_NOT_CHECKED, said=said),)

    # --- whole mentions ----------------------------------------------------------------
    def resolve(self, mention: Mention, context: Context) -> MentionGrounding:
        reference = mention.relation.reference if mention.relation else None
        if reference is not None and mention.head and self.is_building_part(mention.head):
            # "the corner of the kitchen by the fridge": the fridge is where to go
            mention = replace(reference, room=reference.room or mention.room)
        elif reference is not None and reference.head and self.is_building_part(reference.head):
            # "the lamp by the wall in the office": the wall cannot narrow, its room can
            context.notes.append(_note(Code.PART_DOES_NOT_NARROW, mention=reference.text))
            mention = replace(mention, relation=None, room=mention.room or reference.room)
        notes: list[Finding] = []
        try:
            candidates = self.candidates(mention, context, notes)
            candidates = [c for c in candidates if c not in self.excluded]
            if not candidates:
                raise _fail(Code.NOTHING_LEFT, Status.CONFLICT, mention=mention.text)
            # "the sink nearest the bathtub, but stay out of the bathroom" and "the nearest
            # window, but stay out of the living room" name one thing each, and it may be in
            # the room to avoid: chosen first, then checked; "a sink, but avoid the bathroom"
            # is one elsewhere
            if _names_one_by_relation(mention):
                candidates = self.in_context(mention, candidates, context, notes)
                chosen = self.keep_clear(mention, self.choose(mention, candidates, context, notes))
            else:
                candidates = self.keep_clear(mention, candidates)
                candidates = self.in_context(mention, candidates, context, notes)
                chosen = self.choose(mention, candidates, context, notes)
        except _Failure as failure:
            return MentionGrounding(
                mention=mention,
                status=failure.status,
                candidates=failure.candidates,
                finding=failure.finding,
                notes=tuple(notes),
            )
        return MentionGrounding(
            mention=mention, status=Status.GROUNDED, chosen=tuple(chosen), notes=tuple(notes)
        )

    def resolve_choice(self, step: Step, context: Context) -> MentionGrounding:
        """ "A or B": one of the alternatives. "Either" lets the robot take the nearest;
        otherwise, or if only some of them are here, the person is asked."""
        start = context.position
        results = []
        for mention in step.targets:
            context.position = start
            results.append(self.resolve(mention, context))
        context.position = start
        text = " or ".join(m.text for m in step.targets)
        choice = Mention(text=text, head=("choice",))
        found = [r for r in results if r.status is Status.GROUNDED]
        if not found:
            worst = max(results, key=lambda r: _FAILURE_RANK[r.status])
            parts = tuple(r.finding for r in results if r.finding is not None)
            return MentionGrounding(
                mention=choice,
                status=worst.status,
                candidates=worst.candidates,
                finding=Finding(
                    Code.CHOICE_FAILED, worst.status, {"mention": text, "parts": parts}
                ),
            )
        options = self.by_distance(list(dict.fromkeys(r.chosen[0] for r in found)), start)
        if context.answers and len(options) > 1:
            options = self.apply_answer(context.answers.pop(0), options, context) or options
        if (
            len(options) == 1
            and len(found) == len(results)
            or step.choice == "any"
            and len(found) == len(results)
        ):
            return MentionGrounding(mention=choice, status=Status.GROUNDED, chosen=(options[0],))
        missing = tuple(r.finding for r in results if r.finding is not None)
        question = Finding(
            Code.WHICH_OF_CHOICE,
            Status.AMBIGUOUS,
            {
                "mention": text,
                "objects": tuple(options),
                "labels": tuple(self.label(i) for i in options),
                "missing": missing,
            },
        )
        return MentionGrounding(
            mention=choice, status=Status.AMBIGUOUS, candidates=tuple(options), finding=question
        )

    def excluded_ids(self, mentions: Sequence[Mention], context: Context) -> frozenset[str]:
        """What the person ruled out. A thing the home lacks rules nothing out; words that name
        nothing ("but not that one" with nothing before it) must be asked about, never dropped."""
        found: set[str] = set()
        for mention in mentions:
            try:
                found.update(self.candidates(mention, context, []))
            except _Failure as failure:
                if failure.status is Status.UNRESOLVED:
                    self.unclear.append(
                        MentionGrounding(
                            mention=mention,
                            status=Status.UNRESOLVED,
                            finding=Finding(
                                Code.EXCLUSION_UNCLEAR, Status.UNRESOLVED, {"mention": mention.text}
                            ),
                        )
                    )
        return frozenset(found)

    def candidates(self, mention: Mention, context: Context, notes: list[Finding]) -> list[str]:
        """Objects that meet the mention's kind, room, properties and relation (not quantity)."""
        if mention.anaphoric:
            if context.previous is None:
                raise _fail(Code.NO_REFERENT, Status.UNRESOLVED, mention=mention.text)
            return [context.previous]
        object_id = (
            self.vocabulary.object_id_by_lower("_".join(mention.head))
            if len(mention.head) == 1
            else None
        )
        if object_id is not None:
            return [object_id]
        if mention.names_room_only:
            rooms = self.rooms(mention.room, context, mention)  # type: ignore[arg-type]
            inside = [i for r in rooms for i in self.index.rooms[r].object_ids]
            if len(inside) == 1:
                return inside
            raise _fail(
                Code.ROOM_ONLY,
                Status.UNRESOLVED,
                self.by_distance(inside, context.position),
                mention=mention.text,
                rooms=[self.index.rooms[r].name for r in rooms],
            )
        if not mention.head:
            raise _fail(Code.NO_KIND, Status.UNRESOLVED, mention=mention.text)
        if self.is_building_part(mention.head):
            raise _fail(Code.BUILDING_PART, Status.UNRESOLVED, mention=mention.text)
        _check_values(mention)
        try:
            return self.candidates_of_kind(mention, context, notes, sub_kinds=False)
        except _Failure as failure:
            placed = mention.room is not None  # what the person rules out never widens
            if (
                failure.status is not Status.CONFLICT
                or not placed
                or mention.modifiers
                or mention.holds
            ):
                raise
            try:  # "the lamp in the den" is the den's floor lamp if nothing of the plain kind fits
                found = self.candidates_of_kind(mention, context, notes, sub_kinds=True)
            except _Failure:
                raise failure from None
            if not found:
                raise
            kinds = sorted({self.kind_name(c) for c in found})
            notes.append(_note(Code.READ_AS_SUB_KIND, mention=mention.text, kinds=kinds))
            return found

    def candidates_of_kind(
        self, mention: Mention, context: Context, notes: list[Finding], sub_kinds: bool
    ) -> list[str]:
        """Candidates of the mention's own kind, or (``sub_kinds``) of the kinds it is the head of."""
        listed: list[str] | None = None  # candidates already narrowed to a list
        try:
            keys, prefix = self.kinds(mention.head)
        except _Failure:
            listed, keys, prefix = self.objects_called(mention.head), frozenset(), ()
            if not listed:
                raise
        if sub_kinds:
            keys = self.sub_kinds(mention.head, keys) if not prefix else frozenset()
            if not keys:
                return []
        kind_name = " ".join(mention.head[len(prefix) :])

        def everywhere() -> list[str]:
            return listed if listed is not None else self.of_kinds(keys)

        if prefix:  # what kind of thing first ("shoe cabinet"), then where it is
            known = tuple(mention.head) in self.vocabulary.absent_phrases
            listed = everywhere()
            for word in prefix:
                listed = self.apply_modifier(
                    word, listed, kind_name, notes, compound=True, known_compound=known
                )
        rooms = self.room_filter(mention, context)
        if rooms is None:
            candidates = everywhere()
        else:
            candidates = (
                self.in_rooms(keys, rooms) if listed is None else self.in_rooms_of(listed, rooms)
            )
            if not candidates:
                raise self.room_conflict(kind_name, everywhere(), rooms)
        for ref in mention.not_rooms:  # "the armchair that is not in the den"
            unwanted = set(self.rooms(ref, context, mention))
            candidates = [c for c in candidates if self.index.objects[c].room_id not in unwanted]
            if not candidates:
                raise _fail(
                    Code.ALL_IN_UNWANTED_ROOM,
                    Status.CONFLICT,
                    kind=kind_name,
                    room=" ".join(ref.words),
                )
        where = kind_name
        if rooms is not None and mention.room is not None:  # "no lamp in Living Room is green"
            where = (
                f"{kind_name} in {', '.join(sorted(self.index.rooms[r].name for r in rooms)[:3])}"
            )
        for word in mention.modifiers:
            if tuple(mention.head) == ANY_THING:  # "something purple": what records it, only
                candidates = self.recording(word, candidates)
                continue
            candidates = self.apply_modifier(word, candidates, where, notes, compound=False)
        if mention.holds:
            candidates = self.holding(mention.holds, candidates, where, notes)
        for value, unit in mention.measures:  # "the 120 cm desk"
            candidates = self.measured(float(value), unit, candidates, where, notes)
        for word in mention.not_modifiers:  # "the lamp that is not white"
            try:
                having = set(self.apply_modifier(word, candidates, where, [], compound=False))
            except _Failure:
                continue  # none of them is: nothing to leave out
            candidates = [c for c in candidates if c not in having]
            if not candidates:  # "the bathroom mirror, except the round one and the square one"
                raise _fail(Code.NOTHING_LEFT, Status.CONFLICT, mention=mention.text)
        return candidates

    def sub_kinds(self, head: Phrase, keys: frozenset[str]) -> frozenset[str]:
        """Kinds that ``head`` is the general word of ("floor lamp" for "lamp"), but ``keys``."""
        found = {
            key
            for key in self.vocabulary.head_words.get(head[-1], frozenset())
            if tuple(key.split())[-len(head) :] == tuple(head)
            and key.split()[0] not in lexicon.NOT_SUB_KIND_MODIFIERS  # a dog bed is no bed
        }
        if len(head) == 1:
            found.update(
                key
                for sub, general in lexicon.SUB_KINDS.items()
                if general == head[0]
                for key in self.vocabulary.kind_phrases.get((sub,), frozenset())
            )
        return frozenset(found - keys)

    def is_bare_building_part(self, mention: Mention) -> bool:
        return (
            bool(mention.head)
            and self.is_building_part(mention.head)
            and not (mention.relation or mention.room)
        )

    def is_building_part(self, head: Phrase) -> bool:
        return (
            head[-1] in lexicon.BUILDING_PARTS and tuple(head) not in self.vocabulary.kind_phrases
        )

    def kind_name(self, object_id: str) -> str:
        return self.vocabulary.kind_names[self.vocabulary.object_kind[object_id]]

    def choose(
        self, mention: Mention, candidates: list[str], context: Context, notes: list[Finding]
    ) -> list[str]:
        """Apply the relation and the quantity: which of the candidates to visit."""
        relation = mention.relation
        if relation is not None:
            candidates = self.apply_relation(mention, candidates, context)
        if mention.quantity == "all":
            if mention.count is not None and mention.count != len(candidates):
                if mention.count > len(candidates):
                    raise _fail(
                        Code.TOO_FEW,
                        Status.CONFLICT,
                        mention=mention.text,
                        count=mention.count,
                        found=len(candidates),
                        objects=tuple(candidates),
                    )
                return self.disambiguate(mention, candidates, context)
            return candidates
        if len(candidates) == 1:
            return candidates
        if mention.quantity == "any" and self.room_left_open(mention, candidates):
            return self.disambiguate(mention, candidates, context)  # "something red in the
        if mention.quantity == "any":  # bedroom" with two bedrooms: which bedroom?
            wanted = mention.count or 1  # "any two windows": the two nearest
            if wanted > len(candidates):
                raise _fail(
                    Code.TOO_FEW,
                    Status.CONFLICT,
                    mention=mention.text,
                    count=wanted,
                    found=len(candidates),
                    objects=tuple(candidates),
                )
            nearest = sorted(candidates, key=self.nearer_first(context.position))[:wanted]
            notes.append(
                _note(
                    Code.CHOSE_NEAREST,
                    mention=mention.text,
                    object=", ".join(nearest),
                    objects=tuple(nearest),
                )
            )
            return nearest
        return self.disambiguate(mention, candidates, context)

    def recording(self, word: str, candidates: list[str]) -> list[str]:
        """The candidates that record ``word``; a thing of no kind named is known by nothing
        else, so none recording it is a conflict, never an unchecked guess."""
        return self.matching(word, candidates) or _unmatched(
            True, word, word, candidates, "thing", []
        )

    def room_left_open(self, mention: Mention, candidates: list[str]) -> bool:
        """ "something red in the bedroom" said of one room in a home with two, and candidates
        in both: with no kind named either, the nearest would be a guess ("a chair in the
        bedroom" takes the nearest chair of either)."""
        room = mention.room
        return (
            tuple(mention.head) == ANY_THING
            and room is not None
            and not (room.several or room.anaphoric or room.number is not None)
            and len({self.index.objects[c].room_id for c in candidates}) > 1
        )

    def in_rooms(self, keys: frozenset[str], rooms: set[str]) -> list[str]:
        """Objects of the kinds ``keys`` inside ``rooms``, walking whichever is smaller."""
        vocabulary, by_room = self.vocabulary, self.index.by_room
        if sum(len(by_room.get(r, ())) for r in rooms) < sum(
            len(vocabulary.kind_objects[k]) for k in keys
        ):
            members = [vocabulary.kind_members[k] for k in sorted(keys)]
            return [
                i for r in sorted(rooms) for i in by_room.get(r, ()) if any(i in m for m in members)
            ]
        objects = self.index.objects
        return [i for i in self.of_kinds(keys) if objects[i].room_id in rooms]

    def of_kinds(self, keys: frozenset[str]) -> list[str]:
        """The objects of the kinds ``keys``, kind by kind in key order, each once."""
        objects = self.vocabulary.kind_objects
        if len(keys) == 1:  # most heads name one kind: its objects as they are
            (key,) = keys
            return list(dict.fromkeys(objects[key]))
        return list(dict.fromkeys(chain.from_iterable(objects[k] for k in sorted(keys))))

    def in_rooms_of(self, candidates: list[str], rooms: set[str]) -> list[str]:
        return [c for c in candidates if self.index.objects[c].room_id in rooms]

    def disambiguate(self, mention: Mention, candidates: list[str], context: Context) -> list[str]:
        """Use the person's answer to a clarification, if there is one left; else it is ambiguous.

        Without an answer only the nearest few are ordered: they are all a person is offered.
        """
        answer: str | None = None
        outcome: str | None = None
        if context.answers:
            ordered = self.by_distance(candidates, context.position)
            answer = context.answers.pop(0)
            narrowed = self.apply_answer(answer, ordered, context)
            if len(narrowed) == 1:
                return narrowed
            outcome = _answer_outcome(narrowed, ordered)
            ordered = narrowed or ordered
            count = len(ordered)
        else:
            ordered = heapq.nsmallest(OFFERED, candidates, key=self.nearer_first(context.position))
            count = len(candidates)
        raise _fail(
            Code.SEVERAL,
            Status.AMBIGUOUS,
            ordered,
            mention=mention.text,
            count=count,
            objects=tuple(ordered),
            labels=tuple(self.label(i) for i in ordered[:OFFERED]),
            answer=answer,
            answer_outcome=outcome,
        )

    def apply_answer(self, answer: str, candidates: list[str], context: Context) -> list[str]:
        from trustnav.language.parser import parse_fragment

        lowered = answer.strip().lower()
        exact = [c for c in candidates if c.lower() == lowered]
        if exact:
            return exact
        fragment = parse_fragment(answer, self.vocabulary)
        if fragment is None:
            return candidates
        narrowed = candidates
        try:
            if fragment.head:  # "the sofa" among a sofa and an armchair
                keys = self.kinds(fragment.head)[0]
                narrowed = [
                    c for c in narrowed if self.vocabulary.object_kind[c] in keys
                ] or narrowed
            if fragment.room is not None:
                rooms = set(self.rooms(fragment.room, context, fragment))
                narrowed = [c for c in narrowed if self.index.objects[c].room_id in rooms]
            for word in fragment.modifiers + tuple(fragment.head[:-1]):
                narrowed = self.apply_modifier(word, narrowed, "it", [], compound=False)
            if fragment.relation is not None and narrowed:
                narrowed = self.apply_relation(fragment, narrowed, context)
        except _Failure:
            return []
        return narrowed

    # --- kinds -------------------------------------------------------------------------
    def kinds(self, head: Phrase) -> tuple[frozenset[str], Phrase]:
        """Kind keys of a head phrase, and the leading words that are modifiers, not kind.

        "coffee table" is a kind if the map has it; otherwise "table" is the kind and "coffee"
        must qualify it (a property value, a room) or the phrase names something absent.
        """
        head = tuple(map(lexicon.canonical_adjective, head))
        phrases = self.vocabulary.kind_phrases
        if head == ANY_THING and head not in phrases:  # "something red": of any kind
            return frozenset(self.vocabulary.kind_objects), ()
        if len(head) > 1 and head not in phrases and (joined := ("".join(head),)) in phrases:
            return phrases[joined], ()  # "bird cage", "birdcage"
        for k in range(len(head)):
            suffix = head[k:]
            if suffix in phrases:  # the map's own name for a kind wins over compounds of it
                keys = phrases[suffix]
                same = self.vocabulary.noun_first.get(suffix[0]) if len(suffix) == 1 else None
                return (keys | same if same else keys), head[:k]
        last = head[-1]
        if last in self.vocabulary.head_words:
            return self.vocabulary.head_words[last], head[:-1]
        raise _fail(Code.ABSENT_KIND, Status.HALLUCINATION, words=" ".join(head))

    def objects_called(self, head: Phrase) -> list[str]:
        """Objects a property value names: "the fern" for a plant recorded as kind: fern.

        Colours, materials, sizes and shapes never name an object ("a glass" is not glass).
        """
        found: frozenset[str] | None = None
        for word in head:
            word = lexicon.canonical_adjective(word)
            if lexicon.adjective_class(word) in lexicon.FACTUAL_ATTRIBUTES:
                return []
            having = self.vocabulary.value_objects.get(word, frozenset())
            found = having if found is None else found & having
        return sorted(found or ())

    def apply_modifier(
        self,
        word: str,
        candidates: list[str],
        kind_name: str,
        notes: list[Finding],
        compound: bool,
        known_compound: bool = False,
    ) -> list[str]:
        """Keep the candidates a modifier word fits: a property value, a room, or else fail."""
        if word in lexicon.COMPARATIVES:
            return self.compare(word, candidates, kind_name, notes)
        vocabulary = self.vocabulary
        word = lexicon.canonical_adjective(word)
        valued = set(self.matching(word, candidates))
        named_as = {word} | lexicon.synonym_words(word)  # "television stand" for a "tv_stand"
        kind = vocabulary.object_kind  # "double bed" for "bed_double"
        matched = [c for c in candidates if c in valued or not named_as.isdisjoint(kind[c].split())]
        if matched:
            return matched
        room_ids = vocabulary.rooms_with_word.get(word, frozenset()) if word.isalpha() else ()
        if room_ids:
            inside = [c for c in candidates if self.index.objects[c].room_id in room_ids]
            if not inside:
                raise self.room_conflict(kind_name, candidates, room_ids)
            return inside
        attribute = lexicon.adjective_class(word)
        if compound and known_compound:  # "high chair" is a kind of its own, not a tall chair
            raise _fail(Code.ABSENT_KIND, Status.HALLUCINATION, words=f"{word} {kind_name}")
        if attribute is not None:
            recorded = [
                c for c in candidates if attribute in vocabulary.object_value_words.get(c, {})
            ]
            if recorded and len(recorded) == len(candidates):
                values = tuple(
                    (c, ", ".join(sorted(vocabulary.object_value_words[c][attribute])))
                    for c in recorded[:4]
                )
                raise _fail(
                    Code.VALUE_DIFFERS,
                    Status.CONFLICT,
                    kind=kind_name,
                    word=word,
                    recorded=values,
                    objects=tuple(candidates),
                )
            if recorded or self.kind_records(candidates, attribute):
                raise _fail(
                    Code.VALUE_NOT_KNOWN,
                    Status.CONFLICT,
                    kind=kind_name,
                    word=word,
                    objects=tuple(candidates),
                )
            # unknown is not false: no object of this kind records it, so it cannot decide
            notes.append(_note(Code.UNCHECKED, word=word, kind=kind_name))
            return candidates
        if word in vocabulary.value_objects or _is_measure(word):  # a known value, a measure
            raise _fail(
                Code.VALUE_NOT_FOUND,
                Status.CONFLICT,
                kind=kind_name,
                word=word,
                objects=tuple(candidates),
            )
        if compound and word not in lexicon.OTHER_ADJECTIVES:
            similar = sorted({vocabulary.kind_names[vocabulary.object_kind[c]] for c in candidates})
            raise _fail(
                Code.ABSENT_VARIANT,
                Status.HALLUCINATION,
                words=f"{word} {kind_name}",
                similar=similar,
            )
        notes.append(_note(Code.UNCHECKED, word=word, kind=kind_name))
        return candidates

    def measured(
        self, value: float, unit: str, candidates: list[str], kind_name: str, notes: list[Finding]
    ) -> list[str]:
        """ "the 120 cm desk", "the 6 foot wardrobe": the candidates with a recorded measure of
        that dimension within the tolerance, whatever unit the map uses. None recording the
        dimension: it cannot decide (unknown is not false); recorded, but none close: a conflict."""
        dimension, scale = lexicon.ENGLISH.unit_scales[unit]
        said = value * scale
        recorded = {c: self.measures_of(c, dimension) for c in candidates}
        close = [
            c
            for c in candidates
            if any(abs(m - said) <= lexicon.ENGLISH.measure_tolerance * said for m in recorded[c])
        ]
        if close:
            return close
        words = f"{value:g} {unit}"
        return _unmatched(any(recorded.values()), words, words, candidates, kind_name, notes)

    def measures_of(self, object_id: str, dimension: str) -> list[float]:
        """The object's recorded measures of a dimension, in its base unit."""
        numbers = self.vocabulary.object_numbers[object_id]
        return [m.value for m in numbers if m.dimension and m.dimension == dimension]

    def holding(
        self, words: tuple[str, ...], candidates: list[str], kind_name: str, notes: list[Finding]
    ) -> list[str]:
        """ "the drawer where the batteries are": the candidates that record every word among
        their values. None does: a conflict if the kind records what its objects hold (a
        contents property), else the words cannot decide (unknown is not false)."""
        said = " ".join(words)
        held = candidates
        for word in words:
            held = self.matching(word, held)
        if held:
            return held
        recorded = self.kind_records(candidates, "contents")
        return _unmatched(recorded, f"with {said}", said, candidates, kind_name, notes)

    def compare(
        self, word: str, candidates: list[str], kind_name: str, notes: list[Finding]
    ) -> list[str]:
        """ "the bigger of the two beds": the one whose recorded value ranks first, when every
        candidate records one and one ranks alone; otherwise the word cannot decide."""
        attribute, direction = lexicon.COMPARATIVES[word]
        ranks = lexicon.VALUE_RANKS.get(attribute, {})
        ranked: dict[str, float] = {}
        for c in candidates:
            values = self.vocabulary.object_value_words.get(c, {}).get(attribute, frozenset())
            known = [ranks[v] for v in values if v in ranks]
            if known:
                ranked[c] = direction * max(known)
        if len(ranked) < len(candidates):  # "the widest desk": on a measure each records
            measured = self.compared_measure(attribute, candidates)
            ranked = {c: direction * v for c, v in measured.items()}
        if len(candidates) > 1 and len(ranked) == len(candidates):
            best = max(ranked.values())
            first = [c for c in candidates if ranked[c] == best]
            if len(first) == 1:
                return first
        notes.append(_note(Code.UNCHECKED, word=word, kind=kind_name))
        return candidates

    def compared_measure(self, attribute: str, candidates: list[str]) -> dict[str, float]:
        """The one numeric property every candidate records that an attribute compares: one
        named for it ("height_cm" for taller, "width_m" for wider), or, for size, the only one
        they all record ("screen_inches", "capacity_l"); {} if there is no such one."""
        named: dict[str, dict[str, float]] = {}
        for c in candidates:
            for measure in self.vocabulary.object_numbers[c]:
                named.setdefault(measure.name, {})[c] = measure.value
        shared = [n for n, values in named.items() if len(values) == len(candidates)]
        fitting = [n for n in shared if attribute in n] or (shared if attribute == "size" else [])
        return named[fitting[0]] if len(fitting) == 1 else {}

    def kind_records(self, candidates: list[str], attribute: str) -> bool:
        """Whether any object of the candidates' kinds, anywhere, records ``attribute``."""
        vocabulary = self.vocabulary
        kinds = {vocabulary.object_kind[c] for c in candidates}
        return any(
            attribute in vocabulary.object_value_words.get(i, {})
            for kind in kinds
            for i in vocabulary.kind_objects[kind]
        )

    # --- rooms -------------------------------------------------------------------------
    def room_filter(self, mention: Mention, context: Context) -> set[str] | None:
        """The rooms a mention names; two that share no room are a contradiction."""
        if mention.room is None:
            return None
        rooms = set(self.rooms(mention.room, context, mention))
        for other in mention.other_rooms:  # "the garage freezer in the kitchen"
            also = set(self.rooms(other, context, mention))
            if not rooms & also:
                first, second = (
                    sorted(self.index.rooms[r].name for r in group) for group in (rooms, also)
                )
                raise _fail(
                    Code.TWO_ROOMS,
                    Status.CONFLICT,
                    mention=mention.text,
                    first=first,
                    second=second,
                )
            rooms &= also
        return rooms

    def room_hint(self, mention: Mention) -> tuple[str, ...] | None:
        """The rooms of "go to the kitchen and check the sink", if they exist."""
        try:
            return self.rooms(mention.room, Context(position=Point(0, 0)), mention)  # type: ignore[arg-type]
        except _Failure:
            return None

    def rooms(self, ref: RoomRef, context: Context, mention: Mention) -> tuple[str, ...]:
        if ref.containing is not None:  # "the room with the printer"
            inside = self.candidates(ref.containing, context, [])
            rooms = tuple(dict.fromkeys(r for i in inside if (r := self.index.objects[i].room_id)))
            if any(w not in lexicon.ROOM_GENERIC for w in ref.words):  # "the bedroom with ..."
                named = set(self.rooms(replace(ref, containing=None), context, mention))
                rooms = tuple(r for r in rooms if r in named)
            if not rooms:
                raise _fail(Code.IN_NO_ROOM, Status.UNRESOLVED, mention=ref.containing.text)
            return rooms
        if ref.anaphoric:
            scope = context.scope
            if context.previous is None and scope is not None and scope.named:
                if len(scope.rooms) == 1:  # "Kids' room - could you go to the lamp in there?"
                    return scope.rooms
            if context.previous is None:
                raise _fail(Code.WHICH_ROOM, Status.UNRESOLVED, mention=mention.text)
            room_id = self.index.objects[context.previous].room_id
            if room_id is None:
                raise _fail(
                    Code.PREVIOUS_IN_NO_ROOM,
                    Status.UNRESOLVED,
                    object=context.previous,
                    objects=(context.previous,),
                )
            said = tuple(w for w in ref.words if w not in lexicon.ROOM_GENERIC)
            if said and room_id not in self.rooms(RoomRef(words=said), context, mention):
                raise _fail(Code.WHICH_ROOM, Status.UNRESOLVED, mention=mention.text)
            return (room_id,)
        words = tuple(w for w in ref.words if w not in lexicon.ROOM_GENERIC)
        if not words:  # "the one in my room": a word for any room picks none
            raise _fail(Code.UNNAMED_ROOM, Status.UNRESOLVED, mention=mention.text)
        wanted = set(phrase_of(" ".join(words))) or set(words)
        matching = self.vocabulary.rooms_named(wanted)
        spoken = " ".join(ref.words)
        if not matching:
            raise _fail(Code.ABSENT_ROOM, Status.HALLUCINATION, words=spoken)
        if ref.number is not None:
            numbered = [
                r for r in matching if r.number == ref.number or str(ref.number) in r.identifiers
            ]
            counts_own_kind = any(r.number == 1 for r in matching)  # bedroom_1, bedroom_2 ...
            if not numbered and not counts_own_kind and ref.number <= len(matching):
                numbered = [matching[ref.number - 1]]  # "the second bedroom" of room_3, room_4
            if not numbered:
                raise _fail(
                    Code.ABSENT_ROOM_NUMBER,
                    Status.HALLUCINATION,
                    words=f"{spoken} {ref.number}",
                    rooms=[self.index.rooms[r.id].name for r in matching],
                )
            matching = numbered
        return tuple(r.id for r in matching)

    def room_conflict(
        self, kind_name: str, candidates: list[str], rooms: Collection[str]
    ) -> _Failure:
        where: set[str] = set()
        for object_id in candidates:  # name a few rooms, not all of a huge map
            where.add(self.index.room_name_of(object_id))
            if len(where) > ROOMS_NAMED:
                break
        return _fail(
            Code.KIND_NOT_IN_ROOM,
            Status.CONFLICT,
            kind=kind_name,
            found_in=sorted(where),
            asked=sorted(self.index.rooms[r].name for r in rooms),
            objects=tuple(candidates[:OFFERED]),
        )

    # --- space -------------------------------------------------------------------------
    def apply_relation(
        self, mention: Mention, candidates: list[str], context: Context
    ) -> list[str]:
        relation = mention.relation
        assert relation is not None
        if relation.kind == "direction":
            return self.on_a_side(mention, candidates, context)
        reference_id: str | None = None
        if relation.reference_is_previous:
            if context.previous is None:
                raise _fail(Code.IT_REFERS_TO_NOTHING, Status.UNRESOLVED, mention=mention.text)
            reference_id = context.previous
        elif relation.reference is not None:
            if relation.kind == "near":
                return self.near_any(mention, relation.reference, candidates, context)
            reference_id = self.reference(relation.reference, mention, context)
        if relation.kind == "near" and reference_id is not None:
            return self.near_one(mention, candidates, reference_id)
        origin = self.index.objects[reference_id].position if reference_id else context.position
        pool = [c for c in candidates if c != reference_id] or candidates
        distance = self.distances(pool, origin)
        ordered = sorted(pool, key=lambda i: (distance[i], i))
        if relation.kind == "farthest":
            ordered.reverse()
        if relation.rank > 1:  # "the second closest chair"
            if relation.rank > len(ordered):
                raise _fail(
                    Code.RANK_TOO_HIGH, Status.CONFLICT, mention=mention.text, found=len(ordered)
                )
            ordered = ordered[relation.rank - 1 :]
        best_distance = distance[ordered[0]]
        tied = [c for c in ordered if abs(distance[c] - best_distance) <= TIE_METRES]
        if len(tied) > 1 and mention.quantity == "one":
            return self.disambiguate(mention, tied, context)
        return ordered[: mention.count or 1] if mention.quantity == "all" else ordered[:1]

    def on_a_side(self, mention: Mention, candidates: list[str], context: Context) -> list[str]:
        """ "the lamp behind the sofa": the map records no side, so only the room of the thing
        named narrows (one candidate goes, with a flag; several ask); that thing must still be
        in the home."""
        reference = mention.relation.reference if mention.relation else None
        context.notes.append(_note(Code.UNCHECKED, word=mention.text, kind="the sides of things"))
        if reference is None or not reference.head:
            return candidates
        try:
            reference_id = self.reference(reference, mention, context)
        except _Failure as failure:
            if failure.status is Status.HALLUCINATION:
                raise
            return candidates
        room = self.index.objects[reference_id].room_id  # a side of a thing is in its room
        return [c for c in candidates if self.index.objects[c].room_id == room] or candidates

    def near_one(self, mention: Mention, candidates: list[str], reference_id: str) -> list[str]:
        """Candidates next to one object: the nearest, if it is within reach and clearly nearest."""
        origin = self.index.objects[reference_id].position
        pool = [c for c in candidates if c != reference_id] or candidates
        distance = self.distances(pool, origin)
        ordered = sorted(pool, key=lambda i: (distance[i], i))
        near = [c for c in ordered if distance[c] <= NEAR_METRES]
        if not near:
            kind = self.vocabulary.kind_names[self.vocabulary.object_kind[ordered[0]]]
            raise _fail(
                Code.NOT_NEAR,
                Status.CONFLICT,
                kind=kind,
                reference=reference_id,
                closest=ordered[0],
                distance=distance[ordered[0]],
                objects=(reference_id, ordered[0]),
            )
        if mention.quantity == "all":
            return near
        limit = distance[near[0]] * NEAR_CLEAR_RATIO + TIE_METRES
        return [c for c in near if distance[c] <= limit]  # one, or the close rivals

    def near_any(
        self, mention: Mention, reference: Mention, candidates: list[str], context: Context
    ) -> list[str]:
        """ "The desk near the window": next to the one window, or alone next to one of several."""
        references = self.reference_candidates(reference, mention, context)
        references = self.in_context(reference, references, context, context.notes)
        if reference.quantity == "any" and len(references) > 1:
            references = self.by_distance(references, context.position)[:1]
        if len(references) == 1:
            return self.near_one(mention, candidates, references[0])
        near = [c for c in candidates if any(self.is_near(c, r) for r in references if r != c)]
        if not near:
            raise _fail(
                Code.NOTHING_NEAR,
                Status.CONFLICT,
                mention=mention.text,
                references=len(references),
                objects=tuple(references[:OFFERED]),
            )
        return near

    def reference_candidates(
        self, reference: Mention, mention: Mention, context: Context
    ) -> list[str]:
        try:
            return self.candidates(reference, context, [])
        except _Failure as failure:
            raise _Failure(
                failure.finding.about_reference_of(mention.text), failure.candidates
            ) from None

    def reference(self, reference: Mention, mention: Mention, context: Context) -> str:
        """The one object a relation is measured from; its failure is the mention's failure."""
        candidates = self.reference_candidates(reference, mention, context)
        candidates = self.in_context(reference, candidates, context, context.notes)
        if len(candidates) == 1:
            return candidates[0]
        if reference.quantity == "any":
            return self.by_distance(candidates, context.position)[0]
        ordered = self.by_distance(candidates, context.position)
        answer: str | None = None
        outcome: str | None = None
        if context.answers:  # "which window?" is answered like any other question
            answer = context.answers.pop(0)
            narrowed = self.apply_answer(answer, ordered, context)
            if len(narrowed) == 1:
                return narrowed[0]
            outcome = _answer_outcome(narrowed, ordered)
            ordered = narrowed or ordered
        raise _fail(
            Code.SEVERAL_REFERENCES,
            Status.AMBIGUOUS,
            ordered,
            mention=mention.text,
            reference=reference.text,
            count=len(ordered),
            objects=tuple(ordered),
            labels=tuple(self.label(i) for i in ordered[:OFFERED]),
            answer=answer,
            answer_outcome=outcome,
        )

    def is_near(self, object_id: str, reference_id: str) -> bool:
        a, b = self.index.objects[object_id], self.index.objects[reference_id]
        return a.position.distance_to(b.position) <= NEAR_METRES

    def distances(self, object_ids: Iterable[str], origin: Point) -> dict[str, float]:
        """How far each object is from ``origin``, where the distances are read more than once
        (the sort, then the tie or the reach test)."""
        objects = self.index.objects
        return {i: objects[i].position.distance_to(origin) for i in object_ids}

    def nearer_first(self, origin: Point) -> Callable[[str], tuple[float, str]]:
        """The sort key of objects by distance from ``origin``, ties by id."""
        objects = self.index.objects
        return lambda i: (objects[i].position.distance_to(origin), i)

    def by_distance(self, object_ids: Sequence[str], origin: Point) -> list[str]:
        return sorted(object_ids, key=self.nearer_first(origin))

    def label(self, object_id: str) -> str:
        values = self.vocabulary.object_value_words.get(object_id, {})
        details = [self.index.room_name_of(object_id)]
        details.extend(
            sorted(w for key in ("color", "material", "size", "shape") for w in values.get(key, ()))
        )
        return f"{object_id} ({', '.join(details)})"
