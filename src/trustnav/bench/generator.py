"""``trustnav generate``: procedural homes with TRUST-NAV datasets, ground truth by construction.

Every instruction is built from the map it is for, so its decision and plan are known, following
the project's shared semantics: "the X" is unique or it is ambiguous; "a X" and "the nearest X"
are measured from the current position (the start, then the previously visited object); "all the
Xs" and targets joined without a cue are visited nearest-first; an unknown kind or room is a
hallucination; a known kind that no instance qualifies for is a semantic conflict. Distances
that decide an order are kept apart by a margin, so no answer hangs on a rounding error.

Same seed, same bytes: all randomness comes from one seeded generator per home, and nothing is
iterated in an unordered way.
"""

from __future__ import annotations

import json
import random
import re
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from wordfreq import zipf_frequency

from trustnav.bench import phrasing as say
from trustnav.bench.dataset import CATEGORIES, EXPECTED_DECISION
from trustnav.bench.homes import (
    ABSENT_ROOMS,
    DIMENSIONS,
    KINDS,
    NEVER_PRESENT,
    ROOM_SYNONYMS,
    ROOMS,
    GeneratedHome,
    GeneratedObject,
    GeneratedRoom,
    generate_home,
    synonym_group,
)
from trustnav.errors import DatasetError

MARGIN = 0.3
"""Metres by which the chosen object must beat the runner-up wherever distance decides."""
NEAR_METRES = 2.5
"""How far "next to" reaches in a sentence the generator writes."""
NEAR_CLEARLY = 1.5
""""Next to the Y" is only said when every other X is this many times farther from the Y."""
PAPER_COMPOSITION = {
    "single_step": 34,
    "multi_step": 61,
    "ambiguous": 41,
    "hallucination": 40,
    "semantic_conflict": 30,
}
"""The paper's Table 2: the category mix every generated home follows."""
ATTEMPTS = 400
REAL_WORD_ZIPF = 2.0
"""A misspelling this frequent in English is a real word; the generator never uses it as a typo."""


class Retry(Exception):
    """This random draw cannot give a clean instruction; draw again."""


def pick(rng: random.Random, options: list[str]) -> str:
    if not options:
        raise Retry
    return rng.choice(options)


@dataclass(frozen=True)
class Qualifier:
    """A room qualifier: how it reads and which rooms it admits."""

    phrase: str  # "in the kitchen", "in bedroom 2", "in the second bedroom"
    modifier: str | None  # "kitchen" as in "the kitchen sink", when the room can be a modifier
    rooms: frozenset[str]


@dataclass(frozen=True)
class Phrase:
    """A noun phrase and what it denotes in the home."""

    text: str
    kind: str
    mode: str  # unique | nearest | farthest | any | all | ref
    candidates: tuple[str, ...]
    ref: str | None = None
    nouns: tuple[str, ...] = ()
    restricted: bool = False
    """Whether a room qualifier narrowed the candidates ("the nearest chair in the kitchen")."""

    @property
    def fixed(self) -> bool:
        """Whether what it denotes does not depend on where the robot is."""
        return self.mode in ("unique", "ref", "all")

    @property
    def ends_in_noun(self) -> bool:
        """ "the red kitchen chair" does; "the chair in the kitchen", "the chair that is red" don't.

        Only such a phrase can be a reference or the antecedent of "it" without a doubt about
        what a trailing qualifier belongs to.
        """
        return bool(self.nouns) and self.text.endswith(self.nouns[0])


@dataclass
class Home:
    """A generated home with the lookups the instruction builders need."""

    home: GeneratedHome
    rng: random.Random
    start: tuple[float, float]
    objects: dict[str, GeneratedObject] = field(init=False)
    by_kind: dict[str, list[GeneratedObject]] = field(init=False)
    qualifiers: list[Qualifier] = field(init=False)

    def __post_init__(self) -> None:
        self.objects = {o.id: o for o in self.home.objects}
        self.by_kind = {}
        for obj in self.home.objects:
            self.by_kind.setdefault(obj.kind, []).append(obj)
        self.qualifiers = _qualifiers(self.home.rooms)

    def pick_kind(self, avoid: set[str], minimum: int = 1) -> str:
        """A kind with at least ``minimum`` objects, not in ``avoid`` (Retry if there is none)."""
        kinds = [k for k, objs in self.by_kind.items() if len(objs) >= minimum and k not in avoid]
        return pick(self.rng, kinds)

    def noun(self, kind: str) -> str:
        return say.pick_noun(self.rng, kind, self.home.type_names[kind])

    def position(self, object_id: str) -> tuple[float, float]:
        obj = self.objects[object_id]
        return (obj.x, obj.y)


def _qualifiers(rooms: list[GeneratedRoom]) -> list[Qualifier]:
    by_type: dict[str, list[GeneratedRoom]] = {}
    for room in rooms:
        by_type.setdefault(room.type, []).append(room)
    found = []
    for room_type, group in by_type.items():
        word = say.room_word(room_type)
        modifier = say.room_modifier(room_type)
        everything = frozenset(r.id for r in group)
        found.append(Qualifier(f"in the {word}", modifier, everything))
        found.append(Qualifier(f"inside the {word}", None, everything))
        if len(group) > 1:
            for room in group:
                for name in say.numbered_room_phrases(room):
                    found.append(Qualifier(f"in {name}", None, frozenset({room.id})))
    return found


def adjectives(obj: GeneratedObject) -> set[str]:
    """Property values an instruction may use as adjectives for this object."""
    values = {v for _, v in obj.properties if isinstance(v, str)}
    return {v for v in values if any(v in dimension for dimension in DIMENSIONS.values())}


def _distance(a: tuple[float, float], b: tuple[float, float]) -> float:
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5


def closest(
    home: Home,
    ids: list[str] | tuple[str, ...],
    origin: tuple[float, float],
    farthest: bool = False,
) -> str:
    """The object nearest to (or farthest from) ``origin``, only if it wins by MARGIN."""
    ranked = sorted(ids, key=lambda i: _distance(home.position(i), origin), reverse=farthest)
    if len(ranked) > 1:
        gap = abs(
            _distance(home.position(ranked[0]), origin)
            - _distance(home.position(ranked[1]), origin)
        )
        if gap < MARGIN:
            raise Retry
    return ranked[0]


def nearest_first(home: Home, ids: list[str], origin: tuple[float, float]) -> list[str]:
    """The paper's greedy nearest-first order, every choice clear by MARGIN."""
    remaining, order, position = list(ids), [], origin
    while remaining:
        chosen = closest(home, remaining, position)
        order.append(chosen)
        remaining.remove(chosen)
        position = home.position(chosen)
    return order


def resolve_group(home: Home, group: list[Phrase], position: tuple[float, float]) -> list[str]:
    """The ids one group of targets visits, in order, from ``position``."""
    if len(group) == 1 and not group[0].fixed:
        phrase = group[0]
        if phrase.mode == "farthest":
            return [closest(home, phrase.candidates, position, farthest=True)]
        return [closest(home, phrase.candidates, position)]
    targets: list[str] = []
    for phrase in group:
        if phrase.mode == "ref":
            assert phrase.ref is not None
            targets.append(closest(home, phrase.candidates, home.position(phrase.ref)))
        else:
            targets.extend(phrase.candidates)
    return nearest_first(home, targets, position)


def resolve(home: Home, groups: list[list[Phrase]]) -> list[str]:
    """The whole plan: groups in their given order, each from where the last one ended."""
    plan: list[str] = []
    position = home.start
    for group in groups:
        visited = resolve_group(home, group, position)
        plan.extend(visited)
        position = home.position(visited[-1])
    if len(set(plan)) != len(plan):
        raise Retry
    return plan


# ---------------------------------------------------------------- noun phrases


def _room_form(home: Home, noun: str, qualifier: Qualifier, determiner: str = "the") -> str:
    if qualifier.modifier and home.rng.random() < 0.4:
        return f"{determiner} {qualifier.modifier} {noun}"
    return f"{determiner} {noun} {qualifier.phrase}"


def _in_rooms(objs: list[GeneratedObject], qualifier: Qualifier) -> list[GeneratedObject]:
    return [o for o in objs if o.room in qualifier.rooms]


def unique_phrase(home: Home, avoid: set[str]) -> Phrase:
    """ "the X" that exactly one object satisfies (by kind, room or property)."""
    rng = home.rng
    kind = home.pick_kind(avoid)
    objs = home.by_kind[kind]
    noun = home.noun(kind)
    options: list[tuple[str, GeneratedObject]] = []
    if len(objs) == 1:
        options.append((f"the {noun}", objs[0]))
        room = [q for q in home.qualifiers if objs[0].room in q.rooms]
        options.append((_room_form(home, noun, rng.choice(room)), objs[0]))
    for qualifier in home.qualifiers:
        inside = _in_rooms(objs, qualifier)
        if len(inside) == 1 and len(objs) > 1:
            options.append((_room_form(home, noun, qualifier), inside[0]))
    values = sorted({v for o in objs for v in adjectives(o)})
    for value in values:
        having = [o for o in objs if value in adjectives(o)]
        if len(having) == 1:
            options.append((_property_form(home, noun, value), having[0]))
    for obj in objs:
        options.extend((alias, obj) for alias in obj.aliases)
    if not options:
        raise Retry
    text, obj = rng.choice(options)
    return Phrase(text, kind, "unique", (obj.id,), nouns=(noun,))


def _property_form(home: Home, noun: str, value: str) -> str:
    if home.rng.random() < 0.15:
        return f"the {noun} that is {value}"
    return f"the {value} {noun}"


def _several(
    home: Home, avoid: set[str], maximum: int = 99
) -> tuple[str, list[GeneratedObject], str, str]:
    """A kind with two or more qualifying objects: (kind, objects, noun, qualifying words)."""
    rng = home.rng
    kind = home.pick_kind(avoid, 2)
    objs = home.by_kind[kind]
    noun = home.noun(kind)
    if rng.random() < 0.3:
        rooms = [q for q in home.qualifiers if 2 <= len(_in_rooms(objs, q)) <= maximum]
        if rooms:
            qualifier = rng.choice(rooms)
            return kind, _in_rooms(objs, qualifier), noun, qualifier.phrase
    if len(objs) > maximum:
        raise Retry
    return kind, objs, noun, ""


def superlative_phrase(home: Home, avoid: set[str]) -> Phrase:
    kind, objs, noun, where = _several(home, avoid)
    farthest = home.rng.random() < 0.2
    if farthest:
        forms = [f"the farthest {noun}", f"the {noun} farthest from you", f"the furthest {noun}"]
    else:
        forms = [
            f"the nearest {noun}",
            f"the closest {noun}",
            f"the {noun} closest to you",
            f"the {noun} nearest to you",
        ]
    text = home.rng.choice(forms) + (f" {where}" if where else "")
    return Phrase(
        text,
        kind,
        "farthest" if farthest else "nearest",
        tuple(o.id for o in objs),
        nouns=(noun,),
        restricted=bool(where),
    )


def indefinite_phrase(home: Home, avoid: set[str]) -> Phrase:
    kind, objs, noun, where = _several(home, avoid)
    forms = [f"{say.article(noun)} {noun}", f"any {noun}", f"one of the {say.plural(noun)}"]
    text = home.rng.choice(forms) + (f" {where}" if where else "")
    return Phrase(
        text, kind, "any", tuple(o.id for o in objs), nouns=(noun,), restricted=bool(where)
    )


def reference_phrase(home: Home, avoid: set[str]) -> Phrase:
    """ "the X closest to / next to the Y": the X nearest to the one Y.

    "next to", "near" and "beside" are vague, so they are only said of an X within NEAR_METRES
    of the Y that no other X rivals (NEAR_CLEARLY), as a person would; "closest to" and
    "nearest to" at any distance.
    """
    rng = home.rng
    kind = home.pick_kind(avoid, 2)
    candidates = tuple(o.id for o in home.by_kind[kind])
    anchor = unique_phrase(home, avoid | {kind})
    if not anchor.ends_in_noun:
        raise Retry  # "the X next to the Y in the kitchen": which one is in the kitchen?
    anchor_at = home.position(anchor.candidates[0])
    chosen = closest(home, candidates, anchor_at)
    near = _distance(home.position(chosen), anchor_at)
    rival = min(_distance(home.position(i), anchor_at) for i in candidates if i != chosen)
    relations = ["closest to", "nearest to"]
    if near <= NEAR_METRES and rival >= NEAR_CLEARLY * near:
        relations += ["next to", "near", "beside"]
    noun = home.noun(kind)
    text = f"the {noun} {rng.choice(relations)} {anchor.text}"
    return Phrase(
        text, kind, "ref", candidates, ref=anchor.candidates[0], nouns=(noun, *anchor.nouns)
    )


def all_phrase(home: Home, avoid: set[str], maximum: int = 4) -> Phrase:
    kind, objs, noun, where = _several(home, avoid, maximum)
    many = say.plural(noun)
    forms = [
        f"all the {many}",
        f"every {noun}",
        f"each {noun}",
        f"the {many}",
        f"all {many}",
        f"all of the {many}",
    ]
    text = home.rng.choice(forms) + (f" {where}" if where else "")
    return Phrase(
        text, kind, "all", tuple(o.id for o in objs), nouns=(noun,), restricted=bool(where)
    )


def that_room_phrase(home: Home, avoid: set[str], previous: Phrase) -> Phrase:
    """ "the X in that room": the one X in the room of the object just visited."""
    room = home.objects[previous.candidates[0]].room
    here = [o for o in home.home.objects if o.room == room and o.kind not in avoid]
    kinds = sorted({o.kind for o in here if sum(p.kind == o.kind for p in here) == 1})
    kind = pick(home.rng, [k for k in kinds if k != previous.kind])
    avoid.add(kind)
    noun = home.noun(kind)
    target = next(o for o in here if o.kind == kind)
    return Phrase(f"the {noun} in that room", kind, "unique", (target.id,), nouns=(noun,))


def target_phrase(home: Home, avoid: set[str], fixed: bool, single: bool = False) -> Phrase:
    """Any executable phrase; ``fixed`` keeps to those that do not depend on the position."""
    builders: list[tuple[Callable[[Home, set[str]], Phrase], float]] = [
        (unique_phrase, 5.0),
        (reference_phrase, 1.5),
    ]
    if not single:
        builders.append((all_phrase, 1.0))
    if not fixed:
        builders += [(superlative_phrase, 1.5), (indefinite_phrase, 1.2)]
    builder = home.rng.choices([b for b, _ in builders], [w for _, w in builders])[0]
    return builder(home, avoid)


def ambiguous_phrase(home: Home, avoid: set[str]) -> Phrase:
    """ "the X" that two or more objects satisfy, with nothing to choose between them."""
    rng = home.rng
    kind = home.pick_kind(avoid, 2)
    objs = home.by_kind[kind]
    noun = home.noun(kind)
    options: list[tuple[str, list[GeneratedObject]]] = [(f"the {noun}", objs)]
    for qualifier in home.qualifiers:
        inside = _in_rooms(objs, qualifier)
        if len(inside) >= 2:
            options.append((_room_form(home, noun, qualifier), inside))
    for value in sorted({v for o in objs for v in adjectives(o)}):
        having = [o for o in objs if value in adjectives(o)]
        if len(having) >= 2:
            options.append((f"the {value} {noun}", having))
    text, chosen = rng.choice(options)
    if rng.random() < 0.2:
        return ambiguous_reference(home, avoid | {kind}, noun, objs)
    return Phrase(text, kind, "ambiguous", tuple(o.id for o in chosen), nouns=(noun,))


def ambiguous_reference(
    home: Home, avoid: set[str], anchor_noun: str, anchors: list[GeneratedObject]
) -> Phrase:
    """ "the X closest to the Y" with several Ys, each nearest to a different X: which Y?"""
    kind = home.pick_kind(avoid, 2)
    targets = [o.id for o in home.by_kind[kind]]
    nearest = {closest(home, targets, (a.x, a.y)) for a in anchors}
    if len(nearest) < 2:
        raise Retry  # every Y leads to the same X: nothing to ask
    noun = home.noun(kind)
    relation = home.rng.choice(("closest to", "nearest to"))
    text = f"the {noun} {relation} the {anchor_noun}"
    anchor_kind = anchors[0].kind
    return Phrase(
        text, anchor_kind, "ambiguous", tuple(a.id for a in anchors), nouns=(noun, anchor_noun)
    )


def _absent_kinds(home: Home) -> list[str]:
    present = {say.noun_words(home.home.type_names[k]) for k in home.by_kind}
    present_words = {w for kind in home.by_kind for w in synonym_group(kind)} | present
    rooms = {say.room_word(r.type) for r in home.home.rooms}
    found = []
    for candidate in [say.noun_words(k) for k in KINDS if k not in home.by_kind] + list(
        NEVER_PRESENT
    ):
        if candidate in present_words or candidate in rooms:
            continue
        if any(
            p != candidate and p.replace(" ", "").endswith(candidate.replace(" ", ""))
            for p in present_words
        ):
            continue  # a generic word whose compound is here ("table" beside "coffee table")
        if candidate.split()[-1] in present_words:
            continue  # a kind of something that is here ("grand piano" beside a piano)
        found.append(candidate)
    return sorted(set(found))


def hallucinated_phrase(home: Home, avoid: set[str]) -> tuple[Phrase, str]:
    """A phrase naming a kind, or a room, that this home does not have at all."""
    rng = home.rng
    if rng.random() < 0.75:
        absent = rng.choice(_absent_kinds(home))
        single = pick(rng, [k for k, objs in home.by_kind.items() if len(objs) == 1])
        forms = [
            f"the {absent}",
            f"the {absent}",
            f"{say.article(absent)} {absent}",
            f"the {rng.choice(DIMENSIONS['colour'])} {absent}",
            f"the {absent} {rng.choice(home.qualifiers).phrase}",
            f"all the {say.plural(absent)}",
            f"the {absent} next to the {say.noun_words(home.home.type_names[single])}",
        ]
        return Phrase(rng.choice(forms), absent, "absent", ()), absent
    present_rooms = {say.room_word(r.type) for r in home.home.rooms}
    for group in ROOM_SYNONYMS:
        if present_rooms & set(group):
            present_rooms |= set(group)
    catalogue_rooms = [say.room_word(t) for t in ROOMS if say.room_word(t) not in present_rooms]
    room = rng.choice(sorted(set(ABSENT_ROOMS) | set(catalogue_rooms)))
    kind = home.pick_kind(avoid)
    noun = home.noun(kind)
    text = rng.choice([f"the {noun} in the {room}", f"the {room}", f"the {room} {noun}"])
    return Phrase(text, kind, "absent", ()), f"room: {room}"


def conflicting_phrase(home: Home, avoid: set[str]) -> tuple[Phrase, dict[str, Any]]:
    """A phrase for a kind that exists, with qualifiers that none of its instances meets."""
    rng = home.rng
    kind = home.pick_kind(avoid)
    objs = home.by_kind[kind]
    noun = home.noun(kind)
    how = rng.choice(("room", "room", "property", "both"))
    empty_rooms = [q for q in home.qualifiers if not _in_rooms(objs, q)]
    if how == "room" and empty_rooms:
        qualifier = rng.choice(empty_rooms)
        forms = [
            _room_form(home, noun, qualifier),
            _room_form(home, noun, qualifier),
            f"{say.article(noun)} {noun} {qualifier.phrase}",
            f"the nearest {noun} {qualifier.phrase}",
            f"all the {say.plural(noun)} {qualifier.phrase}",
        ]
        return Phrase(rng.choice(forms), kind, "conflict", (), nouns=(noun,)), {
            "type": home.home.type_names[kind],
            "rooms": sorted(qualifier.rooms),
        }
    dimensions = [d for d in KINDS[kind] if all(_dimension_value(home, o, d) for o in objs)]
    if how == "property" and dimensions:
        dimension = rng.choice(dimensions)
        used = {_dimension_value(home, o, dimension) for o in objs}
        value = pick(rng, [v for v in DIMENSIONS[dimension] if v not in used])
        if any(value in adjectives(o) for o in objs):
            raise Retry
        return Phrase(f"the {value} {noun}", kind, "conflict", (), nouns=(noun,)), {
            "type": home.home.type_names[kind],
            "value": value,
        }
    if how == "both":
        for qualifier in rng.sample(home.qualifiers, len(home.qualifiers)):
            inside = _in_rooms(objs, qualifier)
            outside_values = sorted({v for o in objs if o not in inside for v in adjectives(o)})
            values = [
                v for v in outside_values if inside and not any(v in adjectives(o) for o in inside)
            ]
            if values:
                value = rng.choice(values)
                return Phrase(
                    f"the {value} {noun} {qualifier.phrase}", kind, "conflict", (), nouns=(noun,)
                ), {
                    "type": home.home.type_names[kind],
                    "value": value,
                    "rooms": sorted(qualifier.rooms),
                }
    raise Retry


def _dimension_value(home: Home, obj: GeneratedObject, dimension: str) -> str | None:
    name = home.home.colour_name if dimension == "colour" else dimension
    return next((str(v) for n, v in obj.properties if n == name), None)


# ---------------------------------------------------------------- sentences


def _verb(home: Home, phrase: Phrase | None = None) -> str:
    if phrase is not None and phrase.mode == "all":
        return home.rng.choice(say.PLURAL_VERBS)
    return say.verb(home.rng)


def _clause(home: Home, phrase: Phrase) -> str:
    return f"{_verb(home, phrase)} {phrase.text}"


def _listing(texts: list[str]) -> str:
    return texts[0] if len(texts) == 1 else ", ".join(texts[:-1]) + " and " + texts[-1]


def single_sentence(home: Home, phrase: Phrase) -> tuple[str, bool]:
    rng = home.rng
    clause = _clause(home, phrase)
    style = rng.random()
    if style < 0.15:
        return f"{rng.choice(('can you', 'could you', 'would you'))} {clause}", True
    if style < 0.3:
        return (
            f"{rng.choice(('I need you to', 'I want you to', 'I would like you to'))} {clause}",
            False,
        )
    if style < 0.36:
        return f"{clause}, please", False
    return rng.choice(say.POLITE) + clause, False


def sequence_sentence(
    home: Home, groups: list[list[Phrase]], unordered: frozenset[int] = frozenset()
) -> str:
    """Ordered groups joined by explicit cues; groups numbered in ``unordered`` say "in any order"."""
    rng = home.rng
    parts = []
    for number, group in enumerate(groups):
        text = _listing([p.text for p in group])
        if number in unordered:
            text += " in any order"
        parts.append(f"{_verb(home, group[0])} {text}" if rng.random() < 0.7 or not parts else text)
    style = rng.choice(("then", "first", "sentences", "then"))
    if style == "first":
        text = f"first {parts[0]}"
        for i, part in enumerate(parts[1:], 1):
            cue = (
                "finally"
                if i == len(parts) - 1 and len(parts) > 2
                else rng.choice(("then", "next", "after that"))
            )
            text += f", {'and ' if cue == 'finally' else ''}{cue} {part}"
        return rng.choice(say.POLITE) + text
    if style == "sentences":
        sentences = [say.capitalise(parts[0])]
        for i, part in enumerate(parts[1:], 1):
            cue = (
                "Finally,"
                if i == len(parts) - 1 and len(parts) > 2
                else rng.choice(("Then", "Next,", "After that,", "Afterwards,"))
            )
            sentences.append(f"{cue} {part}")
        return ". ".join(sentences)
    text = parts[0]
    for i, part in enumerate(parts[1:], 1):
        cue = rng.choice(say.THEN)
        if i == len(parts) - 1 and len(parts) > 2 and rng.random() < 0.5:
            cue = "and finally"
        text += f", {cue} {part}" if not cue.startswith("and") else f" {cue} {part}"
    return rng.choice(say.POLITE) + text


def two_step_sentence(home: Home, first: Phrase, second: Phrase) -> str:
    """Before / after clauses, where the written order is not the visiting order."""
    rng = home.rng
    verb = rng.choice(sorted(say.GERUNDS))
    gerund = say.GERUNDS[verb]
    later_verb = rng.choice(sorted(say.GERUNDS))
    forms = [
        f"before {gerund} {second.text}, {_verb(home, first)} {first.text}",
        f"{_verb(home, second)} {second.text}, but before that {_verb(home, first)} {first.text}",
        f"after {gerund} {first.text}, {_verb(home, second)} {second.text}",
        f"{later_verb} {second.text} only after {gerund} {first.text}",
        f"{_verb(home, second)} {second.text} after you {verb} {first.text}",
        f"{_verb(home, first)} {first.text}; afterwards {_verb(home, second)} {second.text}",
    ]
    return rng.choice(forms)


def set_sentence(home: Home, group: list[Phrase], marked: bool) -> str:
    """A list of targets; ``marked`` says that it has no order ("in any order")."""
    rng = home.rng
    listing = _listing([p.text for p in group])
    verb = rng.choice(("visit", "check", "go to", "inspect", "stop at"))
    if marked:
        return rng.choice(
            [f"{verb} {listing} in any order", f"{verb} {listing}, whichever is closer first"]
        )
    return f"{rng.choice(say.POLITE)}{verb} {listing}"


def as_visited(home: Home, before: list[list[Phrase]], group: list[Phrase]) -> list[Phrase]:
    """The single-target phrases of a bare list ("A, B and C") in the order they are visited.

    Written so, a bare list means the same plan whether a reader takes it in the order named
    or as an unordered set visited nearest-first: the ground truth does not hang on that choice.
    """
    done = len(resolve(home, before))
    visits = resolve(home, before + [group])[done:]
    return sorted(group, key=lambda p: visits.index(_single_target(home, p)))


def _single_target(home: Home, phrase: Phrase) -> str:
    if phrase.mode == "ref":
        assert phrase.ref is not None
        return closest(home, phrase.candidates, home.position(phrase.ref))
    return phrase.candidates[0]


def first_set_sentence(home: Home, group: list[Phrase], rest: list[Phrase]) -> str:
    rng = home.rng
    listing = _listing([p.text for p in group])
    tail = ", then ".join(_clause(home, p) for p in rest)
    return rng.choice(
        [
            f"make sure {listing} are checked first, then {tail}",
            f"first visit {listing} in any order, then {tail}",
            f"start with {listing}, whichever is closer first, then {tail}",
        ]
    )


# ---------------------------------------------------------------- categories


@dataclass
class Draft:
    text: str
    question: bool
    ground_truth: list[str]
    nouns: list[str]
    extra: dict[str, Any]


def _executable_groups(home: Home, lengths: tuple[int, int]) -> tuple[str, list[list[Phrase]], str]:
    """A multi-target instruction: (sentence, ordered groups of phrases, template name)."""
    rng = home.rng
    avoid: set[str] = set()

    def take(fixed: bool, single: bool = False) -> Phrase:
        phrase = target_phrase(home, avoid, fixed, single)
        avoid.add(phrase.kind)
        if phrase.ref:
            avoid.add(home.objects[phrase.ref].kind)
        return phrase

    structure = rng.choices(
        ("sequence", "two_step", "set", "first_set", "plural"), (5, 2, 2, 1, 1)
    )[0]
    if structure == "plural":
        phrase = all_phrase(home, avoid)
        return set_sentence(home, [phrase], rng.random() < 0.3), [[phrase]], "plural"
    if structure == "two_step":
        first, second = take(False), take(False)
        return two_step_sentence(home, first, second), [[first], [second]], "before_after"
    if structure == "set":
        if rng.random() < 0.5:
            group = [take(True) for _ in range(rng.randint(2, 3))]
            return set_sentence(home, group, marked=True), [group], "unordered_set"
        group = as_visited(home, [], [take(True, single=True) for _ in range(rng.randint(2, 3))])
        return set_sentence(home, group, marked=False), [group], "list"
    if structure == "first_set":
        group = [take(True), take(True)]
        rest = [take(False) for _ in range(rng.randint(1, 2))]
        return (
            first_set_sentence(home, group, rest),
            [group] + [[p] for p in rest],
            "set_then_sequence",
        )
    groups: list[list[Phrase]] = []
    unordered: set[int] = set()
    for i in range(rng.randint(*lengths)):
        if i and rng.random() < 0.12:
            if rng.random() < 0.5:
                unordered.add(i)
                groups.append([take(True), take(True)])
            else:
                groups.append(as_visited(home, groups, [take(True, True), take(True, True)]))
            continue
        previous = groups[-1][0] if i and len(groups[-1]) == 1 else None
        if previous is not None and previous.mode == "unique" and rng.random() < 0.15:
            groups.append([that_room_phrase(home, avoid, previous)])
            continue
        phrase = take(False)
        follows_one = previous is not None and previous.mode in ("unique", "nearest", "any")
        follows_one = follows_one and previous.ends_in_noun  # "it" must be that object
        if (
            follows_one
            and phrase.mode == "nearest"
            and not phrase.restricted
            and rng.random() < 0.4
        ):
            phrase = replace(phrase, text=f"the {phrase.nouns[0]} closest to it")
        groups.append([phrase])
    return sequence_sentence(home, groups, frozenset(unordered)), groups, "sequence"


def draft_single(home: Home) -> Draft:
    phrase = target_phrase(home, set(), fixed=False, single=True)
    text, question = single_sentence(home, phrase)
    plan = resolve(home, [[phrase]])
    return Draft(text, question, plan, list(phrase.nouns), {"template": f"single_{phrase.mode}"})


def draft_multi(home: Home) -> Draft:
    text, groups, template = _executable_groups(home, (2, 4))
    plan = resolve(home, groups)
    if not 2 <= len(plan) <= 6:
        raise Retry
    nouns = [n for g in groups for p in g for n in p.nouns]
    return Draft(text, False, plan, nouns, {"template": template})


def _embed(home: Home, odd: Phrase) -> tuple[str, bool, list[str]]:
    """Put a failing phrase alone or among well-grounded ones (one failure decides it all)."""
    rng = home.rng
    if rng.random() < 0.55:
        text, question = single_sentence(home, odd)
        return text, question, list(odd.nouns)
    avoid = {odd.kind}
    others = []
    for _ in range(rng.randint(1, 2)):
        other = unique_phrase(home, avoid)
        avoid.add(other.kind)
        others.append(other)
    if odd.mode == "ambiguous" and _context_decides(home, odd, others):
        raise Retry
    groups = [[p] for p in others]
    groups.insert(rng.randrange(len(groups) + 1), [odd])
    nouns = [n for g in groups for p in g for n in p.nouns]
    return sequence_sentence(home, groups), False, nouns


def _context_decides(home: Home, odd: Phrase, others: list[Phrase]) -> bool:
    """Whether a neighbour's room holds exactly one of the ambiguous phrase's candidates: the
    gate then takes that one (a room implied by a neighbouring target), so it is not ambiguous."""
    for other in others:
        room = home.objects[other.candidates[0]].room
        if sum(1 for c in odd.candidates if home.objects[c].room == room) == 1:
            return True
    return False


def draft_ambiguous(home: Home) -> Draft:
    phrase = ambiguous_phrase(home, set())
    text, question, nouns = _embed(home, phrase)
    return Draft(
        text,
        question,
        [],
        nouns,
        {"template": "ambiguous", "candidates": sorted(phrase.candidates)},
    )


def draft_hallucination(home: Home) -> Draft:
    phrase, absent = hallucinated_phrase(home, set())
    text, question, nouns = _embed(home, phrase)
    return Draft(
        text,
        question,
        [],
        [n for n in nouns if n not in phrase.nouns],
        {"template": "hallucination", "absent": absent},
    )


def draft_conflict(home: Home) -> Draft:
    phrase, conflict = conflicting_phrase(home, set())
    text, question, nouns = _embed(home, phrase)
    return Draft(text, question, [], nouns, {"template": "semantic_conflict", "conflict": conflict})


DRAFTERS: dict[str, Callable[[Home], Draft]] = {
    "single_step": draft_single,
    "multi_step": draft_multi,
    "ambiguous": draft_ambiguous,
    "hallucination": draft_hallucination,
    "semantic_conflict": draft_conflict,
}


def composition(total: int) -> dict[str, int]:
    """``total`` split over the categories in the paper's proportions (largest remainder)."""
    whole = sum(PAPER_COMPOSITION.values())
    exact = {c: total * n / whole for c, n in PAPER_COMPOSITION.items()}
    counts = {c: int(v) for c, v in exact.items()}
    for category in sorted(exact, key=lambda c: (counts[c] - exact[c], CATEGORIES.index(c)))[
        : total - sum(counts.values())
    ]:
        counts[category] += 1
    return counts


def _vocabulary(home: Home) -> set[str]:
    words = set()
    for kind in KINDS:
        for name in synonym_group(kind) + (home.home.type_names[kind],):
            words.update(say.noun_words(name).split())
    for room in home.home.rooms:
        words.update(room.type.lower().split())
    for values in DIMENSIONS.values():
        words.update(values)
    for text in say.VERBS + say.PLURAL_VERBS + tuple(say.GERUNDS.values()):
        words.update(text.split())
    words.update(
        (
            "nearest",
            "closest",
            "farthest",
            "furthest",
            "before",
            "after",
            "afterwards",
            "finally",
            "whichever",
            "closer",
            "beside",
            "inspect",
        )
    )
    return words


def _typo(home: Home, text: str, nouns: list[str]) -> str:
    words = sorted({w for n in nouns for w in n.split() if len(w) >= 6})
    home.rng.shuffle(words)
    vocabulary = _vocabulary(home)
    for word in words:
        wrong = say.typo(home.rng, word)
        if zipf_frequency(wrong, "en") >= REAL_WORD_ZIPF:
            continue  # "widow" for "window" is another word, not a typo
        if any(say.edit_distance(wrong, other) < 2 for other in vocabulary if other != word):
            continue
        pattern = re.compile(rf"\b{re.escape(word)}\b")
        if pattern.search(text):
            return pattern.sub(wrong, text, count=1)
    return text


def generate_dataset(home_data: GeneratedHome, rng: random.Random, per_home: int) -> dict[str, Any]:
    """The TRUST-NAV dataset for one home, in the paper's category mix."""
    start = home_data.start
    dataset_start: dict[str, float] | None = None
    if rng.random() < 0.5:
        room = rng.choice(home_data.rooms)
        x0, y0, x1, y1 = room.box
        start = (
            round(rng.uniform(x0 + 0.3, x1 - 0.3), 2),
            round(rng.uniform(y0 + 0.3, y1 - 0.3), 2),
        )
        dataset_start = {"x": start[0], "y": start[1]}
    home = Home(home_data, rng, start)
    entries = []
    seen: set[str] = set()
    for category, count in composition(per_home).items():
        for _ in range(count):
            entries.append(_entry(home, category, seen))
    rng.shuffle(entries)
    document: dict[str, Any] = {}
    if dataset_start is not None:
        document["start"] = dataset_start
    document["dataset"] = entries
    return document


def _entry(home: Home, category: str, seen: set[str]) -> dict[str, Any]:
    for _ in range(ATTEMPTS):
        try:
            draft = DRAFTERS[category](home)
        except Retry:
            continue
        text = draft.text.rstrip("?")
        if category != "hallucination" and home.rng.random() < 0.07:
            text = _typo(home, text, draft.nouns)
        query = say.finish(home.rng, text, draft.question)
        key = re.sub(r"[^a-z0-9 ]", "", query.lower())
        if key in seen:
            continue
        seen.add(key)
        return {
            "query": query,
            "category": category,
            "decision": EXPECTED_DECISION[category],
            "ground_truth": draft.ground_truth,
            **draft.extra,
        }
    raise DatasetError(
        f"could not generate a {category} instruction for this home; try another seed"
    )


# ---------------------------------------------------------------- suites on disk


def _dump(data: Any) -> str:
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def write_suite(out: Path, homes: int, per_home: int, seed: int) -> Path:
    """Write DIR/home_XXX/{map,dataset}.json and DIR/index.json; returns the index path."""
    from trustnav.bench.report import write_atomic

    listed = []
    for number in range(homes):
        rng = random.Random(f"trustnav-generate:{seed}:{number}")
        home = generate_home(rng)
        dataset = generate_dataset(home, rng, per_home)
        name = f"home_{number:03d}"
        write_atomic(out / name / "map.json", _dump(home.map_json()))
        write_atomic(out / name / "dataset.json", _dump(dataset))
        listed.append(
            {
                "name": name,
                "map": f"{name}/map.json",
                "dataset": f"{name}/dataset.json",
                "queries": len(dataset["dataset"]),
            }
        )
    index_path = out / "index.json"
    write_atomic(
        index_path,
        _dump(
            {"generator": "trustnav generate", "seed": seed, "per_home": per_home, "homes": listed}
        ),
    )
    return index_path
