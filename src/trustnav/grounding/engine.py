"""Grounding: resolve each mention of a parsed instruction to map objects, with evidence.

For every mention the engine narrows the objects of its kind by room, properties, exclusions and
spatial relation, then applies its quantity ("the" must leave exactly one). What is left, or why
nothing is, becomes a :class:`MentionGrounding`. Steps are grounded in visiting order, so
"nearest" and "it" refer to where the robot is at that point of the plan.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass, field

from trustnav.geometry import Point
from trustnav.grounding.model import (
    GroundedInstruction,
    MentionGrounding,
    Status,
    unchecked_note,
)
from trustnav.language import lexicon
from trustnav.language.model import Mention, ParsedInstruction, RoomRef, Step
from trustnav.language.vocabulary import Phrase, Vocabulary, phrase_of
from trustnav.map.route import nearest_first

TIE_METRES = 0.01
"""Two candidates closer than this to the reference distance are a tie: ask, don't guess."""
NEAR_METRES = 3.0
""""Next to X" / "near X": within 3 m of X (room scale); farther is not near."""
NEAR_CLEAR_RATIO = 1.3
OFFERED = 10
"""A clarification lists at most this many candidates, the nearest first."""
"""For "next to X" the nearest candidate must be clearly nearer than the second one."""


class _Failure(Exception):
    """A mention cannot be grounded; carries the finding."""

    def __init__(
        self, status: Status, reason: str, severity: float, candidates: Sequence[str] = ()
    ):
        super().__init__(reason)
        self.status = status
        self.reason = reason
        self.severity = severity
        self.candidates = tuple(candidates)


@dataclass
class _State:
    position: Point
    previous: str | None = None
    room_hint: tuple[str, ...] | None = None
    hint_ignored: bool = False
    answers: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


def ground(
    parsed: ParsedInstruction,
    vocabulary: Vocabulary,
    start: Point,
    answers: Sequence[str] = (),
) -> GroundedInstruction:
    """Ground every target of ``parsed`` from ``start``; ``answers`` resolve ambiguities in turn."""
    grounder = _Grounder(vocabulary)
    state = _State(position=start, answers=list(answers))
    excluded = grounder.excluded_ids(parsed.excluded, state)
    groundings: list[MentionGrounding] = []
    plan: list[str] = []
    mentions = [m for step in parsed.steps for m in step.targets]
    seen = 0
    room_sent_to: Mention | None = None  # "go to the kitchen and check the sink"
    for step in parsed.steps:
        step_start = state.position
        chosen: list[str] = []
        if step.choice is not None:
            seen += len(step.targets)
            results = [grounder.resolve_choice(step, state, excluded)]
        else:
            results = []
            for mention in step.targets:
                seen += 1
                followed = seen < len(mentions) and not mentions[seen].names_room_only
                if mention.names_room_only and followed:
                    hint = grounder.room_hint(mention)
                    if hint is not None:
                        state.room_hint, room_sent_to = hint, mention
                        continue
                state.position = step_start
                results.append(grounder.resolve(mention, state, excluded))
                if room_sent_to is not None and state.hint_ignored:
                    # the next target is not in that room: the room stands as a target itself
                    results.append(grounder.resolve(room_sent_to, state, excluded))
                state.room_hint, state.hint_ignored, room_sent_to = None, False, None
        for result in results:
            groundings.append(result)
            chosen.extend(i for i in result.chosen if i not in chosen)
            if result.chosen:
                state.previous = result.chosen[-1]
        ordered = nearest_first(vocabulary.index, chosen, step_start)
        if plan and ordered and plan[-1] == ordered[0]:
            ordered = ordered[1:]
        plan.extend(ordered)
        state.position = vocabulary.index.objects[plan[-1]].position if plan else step_start
    return GroundedInstruction(
        parsed=parsed,
        groundings=tuple(groundings),
        plan=tuple(plan),
        notes=tuple(parsed.notes) + tuple(state.notes),
    )


class _Grounder:
    def __init__(self, vocabulary: Vocabulary) -> None:
        self.vocabulary = vocabulary
        self.index = vocabulary.index

    # --- whole mentions ----------------------------------------------------------------
    def resolve(
        self, mention: Mention, state: _State, excluded: frozenset[str]
    ) -> MentionGrounding:
        notes: list[str] = []
        try:
            candidates = self.candidates(mention, state, notes)
            candidates = [c for c in candidates if c not in excluded]
            if not candidates:
                raise _Failure(
                    Status.CONFLICT,
                    f'nothing is left of "{mention.text}" after the exclusions',
                    0.9,
                )
            chosen = self.choose(mention, candidates, state, notes)
        except _Failure as failure:
            return MentionGrounding(
                mention=mention,
                status=failure.status,
                candidates=failure.candidates,
                reason=failure.reason,
                severity=failure.severity,
                notes=tuple(notes),
            )
        return MentionGrounding(
            mention=mention, status=Status.GROUNDED, chosen=tuple(chosen), notes=tuple(notes)
        )

    def resolve_choice(
        self, step: Step, state: _State, excluded: frozenset[str]
    ) -> MentionGrounding:
        """ "A or B": one of the alternatives. "Either" lets the robot take the nearest;
        otherwise, or if only some of them are here, the person is asked."""
        start = state.position
        results = []
        for mention in step.targets:
            state.position = start
            results.append(self.resolve(mention, state, excluded))
        state.position = start
        text = " or ".join(m.text for m in step.targets)
        choice = Mention(text=text, head=("choice",))
        found = [r for r in results if r.status is Status.GROUNDED]
        if not found:
            worst = max(results, key=lambda r: (r.status is not Status.AMBIGUOUS, r.severity))
            return MentionGrounding(
                mention=choice,
                status=worst.status,
                candidates=worst.candidates,
                reason=f'"{text}": ' + "; ".join(r.reason for r in results),
                severity=worst.severity,
            )
        options = self.by_distance(list(dict.fromkeys(r.chosen[0] for r in found)), start)
        if state.answers and len(options) > 1:
            options = self.apply_answer(state.answers.pop(0), options, state) or options
        if (
            len(options) == 1
            and len(found) == len(results)
            or step.choice == "any"
            and len(found) == len(results)
        ):
            return MentionGrounding(mention=choice, status=Status.GROUNDED, chosen=(options[0],))
        missing = [r.reason for r in results if r.status is not Status.GROUNDED]
        listing = ", ".join(self.label(i) for i in options)
        reason = f'"{text}": which one? {listing}' + (f" ({'; '.join(missing)})" if missing else "")
        return MentionGrounding(
            mention=choice,
            status=Status.AMBIGUOUS,
            candidates=tuple(options),
            reason=reason,
            severity=max(0.5, 1.0 - 1.0 / max(len(options), 2)),
        )

    def excluded_ids(self, mentions: Sequence[Mention], state: _State) -> frozenset[str]:
        found: set[str] = set()
        for mention in mentions:
            try:
                found.update(self.candidates(mention, state, []))
            except _Failure:
                continue
        return frozenset(found)

    def candidates(self, mention: Mention, state: _State, notes: list[str]) -> list[str]:
        """Objects that meet the mention's kind, room, properties and relation (not quantity)."""
        if mention.anaphoric:
            if state.previous is None:
                raise _Failure(
                    Status.UNRESOLVED, f'"{mention.text}" does not refer to anything before it', 1.0
                )
            return [state.previous]
        object_id = (
            self.vocabulary.object_id_by_lower("_".join(mention.head))
            if len(mention.head) == 1
            else None
        )
        if object_id is not None:
            return [object_id]
        if mention.names_room_only:
            rooms = self.rooms(mention.room, state, mention)  # type: ignore[arg-type]
            inside = [i for r in rooms for i in self.index.rooms[r].object_ids]
            names = ", ".join(self.index.rooms[r].name for r in rooms)
            if len(inside) == 1:
                return inside
            raise _Failure(
                Status.UNRESOLVED,
                f'"{mention.text}" names a room ({names}), not an object: which object there?',
                1.0,
                self.by_distance(inside, state.position),
            )
        if not mention.head:
            raise _Failure(Status.UNRESOLVED, f'"{mention.text}" does not say what to go to', 1.0)
        listed: list[str] | None = None  # candidates already narrowed to a list
        try:
            keys, prefix = self.kinds(mention.head)
        except _Failure:
            listed, keys, prefix = self.objects_called(mention.head), frozenset(), ()
            if not listed:
                raise
        kind_name = " ".join(mention.head[len(prefix) :])

        def everywhere() -> list[str]:
            if listed is not None:
                return listed
            objects = self.vocabulary.kind_objects
            return list(dict.fromkeys(i for key in sorted(keys) for i in objects[key]))

        if prefix:  # what kind of thing first ("shoe cabinet"), then where it is
            known = tuple(mention.head) in self.vocabulary.absent_phrases
            listed = everywhere()
            for word in prefix:
                listed = self.apply_modifier(
                    word, listed, kind_name, notes, compound=True, known_compound=known
                )
        rooms = self.room_filter(mention, state)
        if rooms is None:
            candidates = everywhere()
        else:
            candidates = (
                self.in_rooms(keys, rooms) if listed is None else self.in_rooms_of(listed, rooms)
            )
            if not candidates:
                if mention.room is None and state.room_hint is not None:
                    candidates = everywhere()  # a room the robot was sent to is a hint only
                    state.hint_ignored = True
                else:
                    raise _Failure(
                        Status.CONFLICT, self.room_conflict(kind_name, everywhere(), rooms), 1.0
                    )
        where = kind_name
        if rooms is not None and mention.room is not None:  # "no lamp in Living Room is green"
            where = (
                f"{kind_name} in {', '.join(sorted(self.index.rooms[r].name for r in rooms)[:3])}"
            )
        for word in mention.modifiers:
            candidates = self.apply_modifier(word, candidates, where, notes, compound=False)
        return candidates

    def choose(
        self, mention: Mention, candidates: list[str], state: _State, notes: list[str]
    ) -> list[str]:
        """Apply the relation and the quantity: which of the candidates to visit."""
        relation = mention.relation
        if relation is not None:
            candidates = self.apply_relation(mention, candidates, state)
        if mention.quantity == "all":
            if mention.count is not None and mention.count != len(candidates):
                if mention.count > len(candidates):
                    raise _Failure(
                        Status.CONFLICT,
                        f'"{mention.text}" asks for {mention.count}, but only {len(candidates)} match',
                        0.9,
                    )
                return self.disambiguate(mention, candidates, state)
            return candidates
        if len(candidates) == 1:
            return candidates
        if mention.quantity == "any":
            nearest = min(candidates, key=lambda i: (self.distance(i, state.position), i))
            notes.append(f'"{mention.text}": chose the nearest, {nearest}')
            return [nearest]
        return self.disambiguate(mention, candidates, state)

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
        objects = vocabulary.kind_objects
        found = dict.fromkeys(i for k in sorted(keys) for i in objects[k])
        return [i for i in found if self.index.objects[i].room_id in rooms]

    def in_rooms_of(self, candidates: list[str], rooms: set[str]) -> list[str]:
        return [c for c in candidates if self.index.objects[c].room_id in rooms]

    def disambiguate(self, mention: Mention, candidates: list[str], state: _State) -> list[str]:
        """Use the person's answer to a clarification, if there is one left; else it is ambiguous.

        Without an answer only the nearest few are ordered: they are all a person is offered.
        """
        if state.answers:
            ordered = self.by_distance(candidates, state.position)
            narrowed = self.apply_answer(state.answers.pop(0), ordered, state)
            if len(narrowed) == 1:
                return narrowed
            ordered = narrowed or ordered
            count = len(ordered)
        else:
            ordered = heapq.nsmallest(
                OFFERED, candidates, key=lambda i: (self.distance(i, state.position), i)
            )
            count = len(candidates)
        listing = ", ".join(self.label(i) for i in ordered[:6]) + (", ..." if count > 6 else "")
        raise _Failure(
            Status.AMBIGUOUS,
            f'{count} objects match "{mention.text}": {listing}',
            1.0 - 1.0 / count,
            ordered,
        )

    def apply_answer(self, answer: str, candidates: list[str], state: _State) -> list[str]:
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
                rooms = set(self.rooms(fragment.room, state, fragment))
                narrowed = [c for c in narrowed if self.index.objects[c].room_id in rooms]
            for word in fragment.modifiers + tuple(fragment.head[:-1]):
                narrowed = self.apply_modifier(word, narrowed, "it", [], compound=False)
            if fragment.relation is not None and narrowed:
                narrowed = self.apply_relation(fragment, narrowed, state)
        except _Failure:
            return []
        return narrowed

    # --- kinds -------------------------------------------------------------------------
    def kinds(self, head: Phrase) -> tuple[frozenset[str], Phrase]:
        """Kind keys of a head phrase, and the leading words that are modifiers, not kind.

        "coffee table" is a kind if the map has it; otherwise "table" is the kind and "coffee"
        must qualify it (a property value, a room) or the phrase names something absent.
        """
        head = tuple(lexicon.canonical_adjective(w) for w in head)
        phrases = self.vocabulary.kind_phrases
        joined = ("".join(head),)
        if len(head) > 1 and head not in phrases and joined in phrases:  # "bird cage", "birdcage"
            return phrases[joined], ()
        for k in range(len(head)):
            suffix = head[k:]
            if suffix in phrases:  # the map's own name for a kind wins over compounds of it
                same = (
                    self.vocabulary.noun_first.get(suffix[0], frozenset())
                    if len(suffix) == 1
                    else frozenset()
                )
                return phrases[suffix] | same, head[:k]
        last = head[-1]
        if last in self.vocabulary.head_words:
            return self.vocabulary.head_words[last], head[:-1]
        raise _Failure(Status.HALLUCINATION, f'no "{" ".join(head)}" in this home', 1.0)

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
        notes: list[str],
        compound: bool,
        known_compound: bool = False,
    ) -> list[str]:
        """Keep the candidates a modifier word fits: a property value, a room, or else fail."""
        vocabulary = self.vocabulary
        word = lexicon.canonical_adjective(word)
        accepted = {word} | lexicon.VALUE_FAMILIES.get(word, frozenset())
        named_as = {word} | lexicon.synonym_words(word)  # "television stand" for a "tv_stand"
        matched = [
            c
            for c in candidates
            if any(c in vocabulary.value_objects.get(w, ()) for w in accepted)
            or named_as & set(vocabulary.object_kind[c].split())  # "double bed" for "bed_double"
        ]
        if matched:
            return matched
        room_ids = {r.id for r in vocabulary.rooms_named({word})} if word.isalpha() else set()
        if room_ids:
            inside = [c for c in candidates if self.index.objects[c].room_id in room_ids]
            if not inside:
                raise _Failure(
                    Status.CONFLICT, self.room_conflict(kind_name, candidates, room_ids), 1.0
                )
            return inside
        attribute = lexicon.adjective_class(word)
        if compound and known_compound:  # "high chair" is a kind of its own, not a tall chair
            raise _Failure(Status.HALLUCINATION, f'no "{word} {kind_name}" in this home', 1.0)
        if attribute is not None:
            recorded = [
                c for c in candidates if attribute in vocabulary.object_value_words.get(c, {})
            ]
            if recorded and len(recorded) == len(candidates):
                values = "; ".join(
                    f"{c}: {', '.join(sorted(vocabulary.object_value_words[c][attribute]))}"
                    for c in recorded[:4]
                )
                raise _Failure(Status.CONFLICT, f"no {kind_name} is {word} ({values})", 0.95)
            if attribute in lexicon.FACTUAL_ATTRIBUTES or word in vocabulary.value_objects:
                raise _Failure(Status.CONFLICT, f"no {kind_name} is known to be {word}", 0.9)
            notes.append(unchecked_note(word, kind_name))
            return [c for c in candidates if c not in recorded]
        if word in vocabulary.value_objects or word.isdigit():  # a known value, or a measure
            raise _Failure(Status.CONFLICT, f'no {kind_name} is "{word}"', 0.9)
        if compound and word not in lexicon.OTHER_ADJECTIVES:
            similar = ", ".join(
                sorted({vocabulary.kind_names[vocabulary.object_kind[c]] for c in candidates})
            )
            raise _Failure(
                Status.HALLUCINATION,
                f'no "{word} {kind_name}" in this home (there is: {similar})',
                0.9,
            )
        notes.append(unchecked_note(word, kind_name))
        return candidates

    # --- rooms -------------------------------------------------------------------------
    def room_filter(self, mention: Mention, state: _State) -> set[str] | None:
        if mention.room is not None:
            return set(self.rooms(mention.room, state, mention))
        if state.room_hint is not None:
            return set(state.room_hint)
        return None

    def room_hint(self, mention: Mention) -> tuple[str, ...] | None:
        """The rooms of "go to the kitchen and check the sink", if they exist."""
        try:
            return self.rooms(mention.room, _State(position=Point(0, 0)), mention)  # type: ignore[arg-type]
        except _Failure:
            return None

    def rooms(self, ref: RoomRef, state: _State, mention: Mention) -> tuple[str, ...]:
        if ref.containing is not None:  # "the room with the printer"
            inside = self.candidates(ref.containing, state, [])
            rooms = tuple(dict.fromkeys(r for i in inside if (r := self.index.objects[i].room_id)))
            if not rooms:
                raise _Failure(Status.UNRESOLVED, f'"{ref.containing.text}" is in no room', 1.0)
            return rooms
        if ref.anaphoric:
            if state.previous is None:
                raise _Failure(
                    Status.UNRESOLVED, f'"{mention.text}": which room is "that room"?', 1.0
                )
            room_id = self.index.objects[state.previous].room_id
            if room_id is None:
                raise _Failure(Status.UNRESOLVED, f"{state.previous} is in no room", 1.0)
            return (room_id,)
        words = tuple(w for w in ref.words if w not in lexicon.ROOM_GENERIC) or ref.words
        wanted = set(phrase_of(" ".join(words))) or set(words)
        matching = self.vocabulary.rooms_named(wanted)
        spoken = " ".join(ref.words)
        if not matching:
            raise _Failure(Status.HALLUCINATION, f'no room "{spoken}" in this home', 0.9)
        if ref.number is not None:
            numbered = [
                r for r in matching if r.number == ref.number or str(ref.number) in r.identifiers
            ]
            counts_own_kind = any(r.number == 1 for r in matching)  # bedroom_1, bedroom_2 ...
            if not numbered and not counts_own_kind and ref.number <= len(matching):
                numbered = [matching[ref.number - 1]]  # "the second bedroom" of room_3, room_4
            if not numbered:
                names = ", ".join(self.index.rooms[r.id].name for r in matching)
                raise _Failure(
                    Status.HALLUCINATION,
                    f"no {spoken} {ref.number} in this home (there is: {names})",
                    0.9,
                )
            matching = numbered
        return tuple(r.id for r in matching)

    def room_conflict(self, kind_name: str, candidates: list[str], rooms: set[str]) -> str:
        where: set[str] = set()
        for object_id in candidates:  # name a few rooms, not all of a huge map
            where.add(self.index.room_name_of(object_id))
            if len(where) > 5:
                break
        listed = ", ".join(sorted(where)[:5]) + (", ..." if len(where) > 5 else "")
        wanted = sorted(self.index.rooms[r].name for r in rooms)
        asked = ", ".join(wanted[:5]) + (", ..." if len(wanted) > 5 else "")
        return f'"{kind_name}" exists, but in {listed}, not in {asked}'

    # --- space -------------------------------------------------------------------------
    def apply_relation(self, mention: Mention, candidates: list[str], state: _State) -> list[str]:
        relation = mention.relation
        assert relation is not None
        reference_id: str | None = None
        if relation.reference_is_previous:
            if state.previous is None:
                raise _Failure(
                    Status.UNRESOLVED, f'"{mention.text}": "it" refers to nothing before it', 1.0
                )
            reference_id = state.previous
        elif relation.reference is not None:
            if relation.kind == "near":
                return self.near_any(mention, relation.reference, candidates, state)
            reference_id = self.reference(relation.reference, mention, state)
        if relation.kind == "near" and reference_id is not None:
            return self.near_one(mention, candidates, reference_id)
        origin = self.index.objects[reference_id].position if reference_id else state.position
        ordered = self.by_distance(
            [c for c in candidates if c != reference_id] or candidates, origin
        )
        if relation.kind == "farthest":
            ordered.reverse()
        if relation.rank > 1:  # "the second closest chair"
            if relation.rank > len(ordered):
                raise _Failure(
                    Status.CONFLICT, f'"{mention.text}": there are only {len(ordered)}', 0.9
                )
            ordered = ordered[relation.rank - 1 :]
        best_distance = self.distance(ordered[0], origin)
        tied = [c for c in ordered if abs(self.distance(c, origin) - best_distance) <= TIE_METRES]
        if len(tied) > 1 and mention.quantity == "one":
            return self.disambiguate(mention, tied, state)
        return ordered[: mention.count or 1] if mention.quantity == "all" else ordered[:1]

    def near_one(self, mention: Mention, candidates: list[str], reference_id: str) -> list[str]:
        """Candidates next to one object: the nearest, if it is within reach and clearly nearest."""
        origin = self.index.objects[reference_id].position
        ordered = self.by_distance(
            [c for c in candidates if c != reference_id] or candidates, origin
        )
        near = [c for c in ordered if self.is_near(c, reference_id)]
        if not near:
            kind = self.vocabulary.kind_names[self.vocabulary.object_kind[ordered[0]]]
            distance = self.distance(ordered[0], origin)
            raise _Failure(
                Status.CONFLICT,
                f"no {kind} is near {reference_id} (closest: {ordered[0]}, {distance:.1f} m)",
                0.9,
            )
        if mention.quantity == "all":
            return near
        limit = self.distance(near[0], origin) * NEAR_CLEAR_RATIO + TIE_METRES
        return [c for c in near if self.distance(c, origin) <= limit]  # one, or the close rivals

    def near_any(
        self, mention: Mention, reference: Mention, candidates: list[str], state: _State
    ) -> list[str]:
        """ "The desk near the window": next to the one window, or alone next to one of several."""
        references = self.reference_candidates(reference, mention, state)
        if reference.quantity == "any" and len(references) > 1:
            references = self.by_distance(references, state.position)[:1]
        if len(references) == 1:
            return self.near_one(mention, candidates, references[0])
        near = [c for c in candidates if any(self.is_near(c, r) for r in references if r != c)]
        if not near:
            raise _Failure(
                Status.CONFLICT,
                f'nothing matching "{mention.text}" is near any of {len(references)} objects',
                0.9,
            )
        return near

    def reference_candidates(
        self, reference: Mention, mention: Mention, state: _State
    ) -> list[str]:
        try:
            return self.candidates(reference, state, [])
        except _Failure as failure:
            raise _Failure(
                failure.status,
                f'{failure.reason} (the reference of "{mention.text}")',
                failure.severity,
                failure.candidates,
            ) from None

    def reference(self, reference: Mention, mention: Mention, state: _State) -> str:
        """The one object a relation is measured from; its failure is the mention's failure."""
        candidates = self.reference_candidates(reference, mention, state)
        if len(candidates) == 1:
            return candidates[0]
        if reference.quantity == "any":
            return self.by_distance(candidates, state.position)[0]
        ordered = self.by_distance(candidates, state.position)
        listing = ", ".join(self.label(i) for i in ordered[:6])
        raise _Failure(
            Status.AMBIGUOUS,
            f'{len(ordered)} objects match "{reference.text}", the reference of "{mention.text}": {listing}',
            1.0 - 1.0 / len(ordered),
            ordered,
        )

    def is_near(self, object_id: str, reference_id: str) -> bool:
        a, b = self.index.objects[object_id], self.index.objects[reference_id]
        return a.position.distance_to(b.position) <= NEAR_METRES

    def distance(self, object_id: str, origin: Point) -> float:
        return self.index.objects[object_id].position.distance_to(origin)

    def by_distance(self, object_ids: Sequence[str], origin: Point) -> list[str]:
        return sorted(object_ids, key=lambda i: (self.distance(i, origin), i))

    def label(self, object_id: str) -> str:
        values = self.vocabulary.object_value_words.get(object_id, {})
        details = [self.index.room_name_of(object_id)]
        details.extend(
            sorted(w for key in ("color", "material", "size", "shape") for w in values.get(key, ()))
        )
        return f"{object_id} ({', '.join(details)})"
