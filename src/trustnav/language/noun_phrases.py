"""Noun phrases of one clause: mentions with their head, modifiers, room qualifier and
spatial relation, read by the noun-phrase and qualifier rules."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from trustnav.language import lexicon
from trustnav.language.lexicon import (
    ENGLISH,
    NAVIGATION_VERBS,
    ROBOT_WORDS,
    ROOM_PREPOSITIONS,
)
from trustnav.language.model import (
    Mention,
    Quantity,
    Relation,
    RelationKind,
    RoomRef,
)
from trustnav.language.patterns import Matcher, Rule, Tok, of, words
from trustnav.language.text import singular
from trustnav.language.tokens import DETERMINERS, NOUNISH, NP_START, VERBS, T, Token
from trustnav.language.typos import is_common_english_word


@dataclass
class ClauseReading:
    """The mentions of one clause, by what the person wants done with them."""

    targets: list[Mention] = field(default_factory=list)
    excluded: list[Mention] = field(default_factory=list)
    """ "but not the chair", "except the red one": they narrow other targets."""
    skipped: list[Mention] = field(default_factory=list)
    """ "skip the dryer": that target is dropped."""
    avoided: list[Mention] = field(default_factory=list)
    """ "avoid the garage": not to be entered."""
    vague: list[Mention] = field(default_factory=list)
    """Targets of a kind this home does not have ("my reading glasses", "the towels"): things
    said about, carried to or found at the known things beside them, unless none is named."""
    landmarks: dict[int, Mention] = field(default_factory=dict)
    """For a vague target placed at a known thing ("the post on the chair"): that thing, by the
    id of the vague mention."""

    def known_targets(self) -> list[Mention]:
        """What the clause names that this home has."""
        vague = {id(m) for m in self.vague}
        return [m for m in self.targets if id(m) not in vague]

    def placed_targets(self) -> list[Mention]:
        """The known targets, a thing this home lacks counted by where it is ("I left my scarf
        on the chair": the chair)."""
        vague = {id(m) for m in self.vague}
        return [
            self.landmarks.get(id(m), m)
            for m in self.targets
            if id(m) not in vague or id(m) in self.landmarks
        ]

    def carried_away(self) -> list[Mention]:
        """The targets of a clause of carrying: its object, if this home has no such thing, is
        what is carried; the place it is carried to or from is where to go ("put the post on
        the chair", "get the towels out of the cupboard"). A place the home lacks stays."""
        if not self.targets or all(self.targets[0] is not m for m in self.vague):
            return self.targets
        carried, rest = self.targets[0], self.targets[1:]
        place = self.landmarks.get(id(carried))
        if place is not None:
            return [place, *rest]
        if all(m.names_room_only for m in rest):  # "get the hoover out of the utility room":
            return self.targets  # the hoover must be there
        return rest


@dataclass
class _After:
    """Qualifiers after a noun."""

    rooms: list[RoomRef] = field(default_factory=list)
    relation: Relation | None = None
    modifiers: list[str] = field(default_factory=list)
    not_rooms: list[RoomRef] = field(default_factory=list)
    not_modifiers: list[str] = field(default_factory=list)
    holds: list[str] = field(default_factory=list)


_PLACE_ADVERBS = frozenset("down up over out back".split())

_DESCRIBED = frozenset({T.KIND, T.UNKNOWN, T.ADJECTIVE, T.OBJECT_ID})
_ONES = frozenset({"one", "ones"})
_NEGATED_STARTS = NP_START | {T.PREPOSITION, T.NEAR, T.ANAPHOR, T.NEGATION, T.PUNCT}
_SWITCHES = {T.NEGATION: "excluded", T.SKIP: "skipped", T.AVOID: "avoided"}
_LEADING_INTO = frozenset({T.VERB, T.PREPOSITION, T.NEAR})
_NOUNISH_OR_ROOM = NOUNISH | {T.ROOM}
_ROOM_WORDS = frozenset({T.ROOM, T.ROOM_GENERIC})
_KIND_OR_UNKNOWN = frozenset({T.KIND, T.UNKNOWN})
_SIZE_WORDS = frozenset({T.ADJECTIVE, T.NUMBER, T.UNIT})

_LINKERS = frozenset(
    "that which who is are that's located situated placed positioned standing sitting found "
    "lying kept sits stands facing overlooking pointing".split()
)
_CONTAINING = frozenset("with containing where that which".split())


def names_a_detail(mention: Mention) -> bool:
    """A part or a state of a thing ("the restrictor", "any marks", "the door seals", "the
    wall bracket"); "the window seal" names its whole, the window."""
    return bool(mention.head) and (
        (mention.head[-1] in ENGLISH.small_parts or mention.head[-1] in ENGLISH.defects)
        and all(w in _PART_WORDS for w in mention.head[:-1])
    )


_PART_WORDS = ENGLISH.parts_of_things | ENGLISH.building_parts | ENGLISH.defects
_PARTS = ENGLISH.parts_of_things | ENGLISH.small_parts | ENGLISH.defects


def _whole_of_part(head: tuple[str, ...], unknown: set[str], nouns: list[Token]) -> tuple[str, ...]:
    """ "window seal", "fridge door seal", "wardrobe door": a known thing and the parts of it
    said after it name that thing, when the words together name no kind of this home."""
    end = len(nouns)
    while end > 1 and nouns[end - 1].word in _PARTS and len(nouns[end - 1].phrase) < 2:
        end -= 1
    whole = nouns[:end]
    if end == len(nouns) or any(t.cls is T.UNKNOWN or t.absent for t in whole):
        return head  # "the window seat" is a kind of its own; "the piano lid" names no piano
    words = tuple(w for t in whole for w in t.word.split())
    return words if head[: len(words)] == words else head


class ClauseParser:
    """Noun phrases of one clause, left to right."""

    def __init__(self, tokens: list[Token]) -> None:
        self.tokens = tokens
        self.i = 0
        self.verb: str | None = None
        """The clause's last verb so far: "put" makes what follows a thing carried."""

    def peek(self, offset: int = 0) -> Token | None:
        j = self.i + offset
        return self.tokens[j] if 0 <= j < len(self.tokens) else None

    def parse(self, keep_headless: bool = False) -> ClauseReading:
        reading = ClauseReading()
        into = reading.targets  # where the next mention goes: negation, skip or avoid switch it
        while (token := self.peek()) is not None:
            if token.cls in _SWITCHES and (token.cls is not T.NEGATION or self.negates_a_phrase()):
                into = getattr(reading, _SWITCHES[token.cls])
                self.i += 1
            elif token.cls is T.PURPOSE or (
                token.text == "to" and self.purpose_follows(reading.targets)
            ):
                break  # "to watch TV", "so that you can check": a purpose, not a target
            elif token.cls in NP_START:
                if self.after_predicate():
                    break  # "check the window is shut": what follows says how it is
                start = self.i
                mention = self.noun_phrase()
                ruled_out = into is not reading.targets and mention is not None and mention.refines
                if mention is not None and (keep_headless or _is_target(mention) or ruled_out):
                    named = any(m not in reading.vague for m in reading.targets)
                    if keep_headless or not self.names_no_thing(start, named):  # "except that one"
                        self.place(mention, start, into, reading)  # is asked about
            elif token.cls is T.ANAPHOR and token.text in {"it", "them"}:
                self.i += 1
                into.append(Mention(text=token.text, anaphoric=True))
            elif token.text == "there" and into is reading.avoided:
                self.i += 1  # "stay out of there": the room just named
                into.append(Mention(text="there", room=RoomRef(anaphoric=True)))
            else:
                if token.cls in VERBS or token.text in ENGLISH.carrying_verbs:
                    self.verb = None if self.takes_the_robot() else token.text
                self.i += 1
        if self.verb in ENGLISH.carrying_verbs and not keep_headless:
            reading.targets = reading.carried_away()
        if into is reading.skipped and not reading.skipped and reading.targets:
            reading.skipped, reading.targets = reading.targets, []  # "the sofa you can skip"
        return reading

    def negates_a_phrase(self) -> bool:
        """ "not the red one", "except in the den", "I don't like the red one": what follows
        is ruled out. "I'm not sure she turned it off", "something's not right in there": the
        negation is of a verb or a state, and what follows is no exclusion."""
        j = self.i + 1
        while j < len(self.tokens) and self.tokens[j].cls is T.FILLER:
            j += 1
        if j >= len(self.tokens):
            return False
        token = self.tokens[j]
        following = self.tokens[j + 1] if j + 1 < len(self.tokens) else None
        if token.cls is T.ADJECTIVE and (
            following is None or following.cls not in _DESCRIBED and following.text not in _ONES
        ):
            return False  # "not right in there": a state
        return token.cls in _NEGATED_STARTS

    def takes_the_robot(self) -> bool:
        """ "take me to the X", "bring yourself to the X": a verb of going, nothing carried."""
        after = self.peek(1)
        return after is not None and (
            after.text in ENGLISH.robot_words or after.text in {"us", "to"}
        )

    def place(
        self, mention: Mention, start: int, into: list[Mention], reading: ClauseReading
    ) -> None:
        """Add a mention; note whether its kind is a word no home has, and where it is."""
        span = self.tokens[start : self.i]
        unknown = {w for t in span if t.cls is T.UNKNOWN or t.absent for w in t.word.split()}
        # an adjective read as the head ("the kids") names no kind either
        as_head = {w for t in span if t.cls is T.ADJECTIVE for w in (t.word, singular(t.text))}
        before = self.tokens[start - 1] if start > 0 else None
        if (
            before is not None
            and into
            and into[-1].head
            and into[-1].head[-1] in ENGLISH.parts_of_things
            and mention.head
            and (before.text == "of" or before.text in {"in", "on"} and into[-1] in reading.vague)
        ):
            into[-1] = mention  # "the drawers of the oak desk", "the taps in the bathtub"
            return
        either = (before is not None and before.text == "either") or self.tokens[
            start
        ].text == "either"
        if mention.room is not None and any(t.cls is T.ALL for t in span[1:]):
            mention = replace(mention, quantity="all")  # "the lamp in each bedroom"
        if either and mention.quantity == "one":
            mention = replace(mention, quantity="any")  # "either freezer"
        whole = _whole_of_part(mention.head, unknown, [t for t in span if t.cls in NOUNISH])
        if whole != mention.head:
            mention = replace(mention, head=whole)  # "the window seal": the window
        if not (unknown | as_head) & set(mention.head):
            into.append(mention)
            return
        reference = mention.relation.reference if mention.relation else None
        place = None
        if reference is not None and reference.head and unknown <= set(mention.head):
            place = replace(reference, room=reference.room or mention.room)
        if place is not None and mention.head[-1] in ENGLISH.small_parts:
            into.append(place)  # "run the taps in the bathtub": go to the bathtub
            return
        if names_a_detail(mention) and any(m.head and m not in reading.vague for m in into):
            return  # "check the oven, incl. the fan", "the sofa for scuffs": said of the target
        if mention.quantity == "any" and any(m.head and m not in reading.vague for m in into):
            return  # "give the mirror a wipe": what is done, not where
        into.append(mention)
        reading.vague.append(mention)
        if place is not None:
            reading.landmarks[id(mention)] = place

    def after_predicate(self) -> bool:
        """Right after "is", "keeps", "needs" (not "that is"): the rest describes, not names."""
        before, linker = self.peek(-1), self.peek(-2)
        if before is not None and before.text == "be" and linker is not None:
            return linker.text in ENGLISH.auxiliaries  # "the stove should be hoovered"
        if before is None or before.text not in lexicon.PREDICATE_STARTS:
            return False
        return linker is None or linker.text not in _LINKERS

    def names_no_thing(self, start: int, after_target: bool = False) -> bool:
        """Words that are English but no household thing, where no object is asked for: at the
        head of a clause with no article ("Evening check."), or as what a chore is done to
        ("change the sheets"), or after "for" once a target is named ("inspect the shower for
        limescale"). A thing nobody has heard of is still a hallucination."""
        head = [t for t in self.tokens[start : self.i] if t.cls in NOUNISH]
        if not head or any(t.cls is not T.UNKNOWN or t.word in ENGLISH.placeholders for t in head):
            return False  # a placeholder ("the thingy") stands for a thing: asked about
        back = start - 1
        while back > 0 and self.tokens[back].text in lexicon.CHORE_PARTICLES:
            back -= 1  # "iron out your route": the verb before the particle
        if back >= 0 and self.tokens[back].cls in {T.KIND, T.OBJECT_ID, T.ROOM}:
            back = start - 1  # "the sofa in kit": "in" places the sofa, it is no particle
        before = self.tokens[back] if back >= 0 else None
        first = self.tokens[start]
        if before is not None and before.text == "for":  # "check it for mould"
            return after_target or all(is_common_english_word(t.word) for t in head)
        chore = (
            before is not None
            and before.cls is T.PURPOSE_VERB
            or (before is not None and before.cls is T.VERB and before.text not in NAVIGATION_VERBS)
        )
        bare = first.cls is T.UNKNOWN and (before is None or before.cls not in _LEADING_INTO)
        if not (bare or chore and first.cls is T.DEFINITE or chore and first.cls is T.UNKNOWN):
            return False
        return all(is_common_english_word(t.word) for t in head)

    def purpose_follows(self, targets: list[Mention]) -> bool:
        """After "to": a verb of doing, not of going ("to make some tea", "to boil water")."""
        nxt, after = self.peek(1), self.peek(2)
        if nxt is None:
            return False
        if nxt.cls is T.PURPOSE_VERB:
            return True
        before = self.peek(-1)
        if not targets or before is None or before.cls not in _NOUNISH_OR_ROOM:
            return False  # only right after a target: "to" + unknown word elsewhere is a place
        if nxt.text == "make":
            return after is None or after.text not in {"sure", "your", "my", "way"}
        return nxt.cls is T.UNKNOWN and after is not None and after.cls is not T.PUNCT

    def noun_phrase(self, with_relations: bool = True) -> Mention | None:
        start = self.i
        w = _PhraseWords(self.tokens)
        while self.i < len(self.tokens):
            found = PHRASE_MATCHER.first_match(w, self.tokens, self.i)
            if found is None:
                break
            rule, end = found
            rule.action(w, self.i, end)
            self.i = end
            if rule.ends:
                break
        if self.i == start:
            self.i += 1
            return None
        head, modifiers, quantity = w.head, w.modifiers, w.quantity
        described = w.pronoun  # "the red one"
        if not head and not w.room_words and modifiers and w.determined and not w.pronoun:
            if all(lexicon.adjective_class(m) in lexicon.FACTUAL_ATTRIBUTES for m in modifiers):
                described = True  # "the red chair, then the blue": the blue one
            else:
                head = [modifiers.pop()]  # "the second floor": the last word is used as a noun
        number = w.room_number if w.room_number is not None else w.ordinal
        room = _room_ref(w.room_words, number)
        if w.ordinal is not None and not w.room_words and not head:
            return None
        if room is not None and not head and with_relations:
            room = self.room_containing(room)  # "In the room with the piano, check ..."
        relation: Relation | None = None
        other_rooms: list[RoomRef] = []
        not_rooms: list[RoomRef] = []
        not_modifiers: list[str] = []
        holds: list[str] = []
        if with_relations:
            after = self.post_modifiers(room, w.superlative)
            rooms, relation = after.rooms, after.relation
            modifiers.extend(after.modifiers)
            not_rooms, not_modifiers, holds = after.not_rooms, after.not_modifiers, after.holds
            if not head and room is not None and len(rooms) > 1:
                # "the sauna in the kitchen": a room word used for a thing inside a room
                head = [word for word in room.words if word not in ENGLISH.room_generic]
                rooms = rooms[1:]
            room = rooms[0] if rooms else None
            other_rooms = rooms[1:]  # "the garage freezer in the kitchen": both must hold
        elif w.superlative:
            relation = Relation(kind=w.superlative)
        if relation is not None and w.rank > 1 and relation.kind != "near":
            relation = replace(relation, rank=w.rank)
        if w.plural and quantity == "one" and not w.picks_one:
            quantity = "all"
        text = " ".join(t.text for t in self.tokens[start : self.i] if t.text)
        return Mention(
            refines=described and not head,
            text=text,
            head=tuple(head),
            modifiers=tuple(modifiers),
            room=room,
            other_rooms=tuple(other_rooms),
            not_rooms=tuple(not_rooms),
            not_modifiers=tuple(not_modifiers),
            holds=tuple(holds),
            measures=tuple(w.measures),
            relation=relation,
            quantity=quantity,
            count=None if w.picks_one else w.count,
        )

    def post_modifiers(self, room: RoomRef | None, superlative: RelationKind | None) -> _After:
        """What follows a noun: rooms, a relation, "that is white", "that is not in the den",
        read by the rules of ``QUALIFIER_RULES``."""
        after = _After(rooms=[room] if room is not None else [])
        if superlative:
            after.relation = Relation(kind=superlative)
        state = _Qualifiers(self, after)
        while not state.done and self.i < len(self.tokens):
            found = QUALIFIER_MATCHER.first_match(state, self.tokens, self.i)
            if found is None:
                break
            rule, end = found
            start, self.i = self.i, end
            rule.action(state, start, end)
        return after

    def room_follows(self, j: int) -> bool:
        token = self.tokens[j] if j < len(self.tokens) else None
        return (
            token is not None
            and token.text in ROOM_PREPOSITIONS
            and (self.room_phrase(j + 1) is not None)
        )

    def negated_qualifier(self, after: _After) -> bool:
        """ "not in the den", "not white": a qualifier the target must not have; consumed."""
        nxt = self.peek(1)
        if nxt is None:
            return False
        if nxt.cls is T.PREPOSITION and nxt.text in ROOM_PREPOSITIONS:
            parsed = self.room_phrase(self.i + 2)
            found = parsed is not None
            while parsed is not None:  # "not in bedroom 1 or bedroom 2"
                after.not_rooms.append(parsed[0])
                self.i = parsed[1]
                joiner = self.peek()
                more = joiner is not None and joiner.text in {"or", "nor", "and"}
                parsed = self.room_phrase(self.i + 1) if more else None
            if found:
                return True
        if nxt.cls is T.ADJECTIVE:
            after.not_modifiers.append(nxt.word)
            self.i += 2
            return True
        return False

    def _front_of(self) -> bool:
        a, b = self.peek(1), self.peek(2)
        return a is not None and b is not None and a.text == "front" and b.text == "of"

    def reference(self, kind: RelationKind, skip_preposition: bool = True) -> Relation | None:
        """The reference point after "closest to", "next to", "farthest from"."""
        if (
            skip_preposition
            and (token := self.peek()) is not None
            and token.text in {"to", "from", "of"}
        ):
            self.i += 1
        token = self.peek()
        if token is None:
            return None
        if token.cls is T.ANAPHOR and token.text in {"it", "them"}:
            self.i += 1
            return Relation(kind=kind, reference_is_previous=True)
        if token.text == "there" and kind != "near":
            self.i += 1  # "the smoke alarm farthest from there": from where the robot then is
            return Relation(kind=kind)
        if (
            token.text in ROBOT_WORDS
            or token.text in {"my", "your"}
            and self._robot_position_follows()
        ):
            self.i += 1
            while (nxt := self.peek()) is not None and nxt.text in {
                "position",
                "location",
                "current",
                "robot",
                "are",
                "where",
            }:
                self.i += 1
            return Relation(kind=kind)
        if token.cls in NP_START:
            saved = self.i
            mention = self.noun_phrase(with_relations=False)
            if mention is not None and mention.head:
                room = self.peek()
                if (
                    room is not None
                    and room.cls is T.PREPOSITION
                    and room.text in ROOM_PREPOSITIONS
                ):
                    parsed = self.room_phrase(self.i + 1)
                    if parsed is not None:
                        mention = replace(mention, room=parsed[0])
                        self.i = parsed[1]
                return Relation(kind=kind, reference=mention)
            self.i = saved
        return None

    def _robot_position_follows(self) -> bool:
        nxt = self.peek(1)
        return nxt is not None and nxt.text in {"position", "location", "current"}

    def room_phrase(self, j: int) -> tuple[RoomRef, int] | None:
        """A room after a preposition: "the kitchen", "bedroom 2", "the second bedroom", "that room"."""
        words: list[str] = []
        number: int | None = None
        anaphoric = several = False
        k = j
        while k < len(self.tokens):
            token = self.tokens[k]
            if token.cls in DETERMINERS or token.text in {"same", "this", "that"}:
                if words or number is not None:
                    break  # "in bedroom 1 the dresser": the next phrase begins
                if token.text in {"that", "same", "this"}:
                    anaphoric = True
            elif token.cls is T.ORDINAL or token.cls is T.NUMBER and words:
                number = token.number
            elif token.cls is T.ALL and not words and number is None:
                several = True  # "in both bedrooms", "in all the bathrooms": every room so named
            elif token.text in ENGLISH.room_empty_modifiers and token.cls is not T.ROOM:
                pass  # "in the main bathroom" (unless a room of this home is named "main")
            elif token.cls in _ROOM_WORDS:
                words.append(token.word)
                several = several or token.plural
            elif token.cls is T.ANAPHOR and token.text == "there":
                return RoomRef(anaphoric=True), k + 1
            else:
                break
            k += 1
        if not words:
            return None
        nxt = self.tokens[k] if k < len(self.tokens) else None
        if nxt is not None and nxt.cls in _KIND_OR_UNKNOWN:
            return None  # "in the kitchen sink": a kind follows, this is not a room phrase
        generic = all(w in ENGLISH.room_generic for w in words)
        if anaphoric and nxt is not None and nxt.text == "as":  # "the same room as the bathtub"
            found = self.containing_object(k + 1)
            if found is not None and generic:
                return RoomRef(words=tuple(words), containing=found[0]), found[1]
        if generic and not anaphoric and nxt is not None:  # "the room the washer is in"
            placed = self.room_it_is_in(k)
            if placed is not None:
                return placed
        if anaphoric and all(w in {"room", "area", "space"} for w in words):
            return RoomRef(anaphoric=True), k
        if anaphoric:  # "the sink of the same bathroom": the room just named, which is one
            return RoomRef(words=tuple(words), anaphoric=True), k
        if nxt is not None and nxt.text in _CONTAINING:
            found = self.containing_object(k + 1)
            generic = all(w in ENGLISH.room_generic for w in words)
            if found is not None and (generic or self.names_a_kind(k + 1, found[1])):
                # "the room with the printer", "the bedroom with the single bed"
                return RoomRef(words=tuple(words), number=number, containing=found[0]), found[1]
        return RoomRef(words=tuple(words), number=number, several=several), k

    def room_it_is_in(self, k: int) -> tuple[RoomRef, int] | None:
        """ "the room the washing machine is in", "the room it's in": the room of that thing."""
        token = self.tokens[k]
        if token.cls is T.ANAPHOR and token.text == "it":
            end = k + 1
            room: RoomRef | None = RoomRef(anaphoric=True)
        elif token.cls in DETERMINERS:
            found = self.containing_object(k)
            if found is None:
                return None
            end, room = found[1], RoomRef(words=("room",), containing=found[0])
        else:
            return None
        while end < len(self.tokens) and self.tokens[end].text in {"is", "are", "stands"}:
            end += 1
        if end < len(self.tokens) and self.tokens[end].text == "in" and room is not None:
            return room, end + 1
        return None

    def room_containing(self, room: RoomRef) -> RoomRef:
        """A room named by what it holds, read on from here: "the room with the piano"."""
        nxt = self.peek()
        if nxt is None or nxt.text not in _CONTAINING:
            return room
        found = self.containing_object(self.i + 1)
        generic = all(w in ENGLISH.room_generic for w in room.words)
        if found is None or not (generic or self.names_a_kind(self.i + 1, found[1])):
            return room
        self.i = found[1]
        return replace(room, containing=found[0])

    def names_a_kind(self, start: int, end: int) -> bool:
        """Whether the words name a kind of thing this home has."""
        return any(t.cls is T.KIND and not t.absent for t in self.tokens[start:end])

    def containing_object(self, j: int) -> tuple[Mention, int] | None:
        """The object of "the room with the printer" / "the room where the bed is"."""
        saved = self.i
        self.i = j
        while (token := self.peek()) is not None and token.text in {
            "has",
            "have",
            "contains",
            "is",
            "are",
        }:
            self.i += 1
        mention = self.noun_phrase(with_relations=False)
        while (token := self.peek()) is not None and token.text in {"is", "are", "stands"}:
            self.i += 1
        end, self.i = self.i, saved
        return (mention, end) if mention is not None and mention.head else None


@dataclass(slots=True)
class _PhraseWords:
    """What the words before a noun phrase's qualifiers say: the state the phrase rules act on."""

    tokens: list[Token]
    quantity: Quantity = "one"
    count: int | None = None
    modifiers: list[str] = field(default_factory=list)
    measures: list[tuple[str, str]] = field(default_factory=list)
    room_words: list[str] = field(default_factory=list)
    room_number: int | None = None
    ordinal: int | None = None
    superlative: RelationKind | None = None
    rank: int = 1
    head: list[str] = field(default_factory=list)
    plural: bool = False
    pronoun: bool = False
    determined: bool = False
    picks_one: bool = False
    """ "the bigger of the two beds": one of a set, however many it holds."""

    def has_head(self) -> bool:
        return bool(self.head)

    def named(self) -> bool:
        return bool(self.head or self.room_words)

    def room_without_head(self) -> bool:
        return bool(self.room_words) and not self.head


def _definite(w: _PhraseWords, i: int, end: int) -> None:
    w.determined = True


def _indefinite(w: _PhraseWords, i: int, end: int) -> None:
    w.quantity, w.determined = "any", True


def _every(w: _PhraseWords, i: int, end: int) -> None:
    w.quantity = "all"
    if w.tokens[i].text == "both":
        w.count = 2


def _one_of(w: _PhraseWords, i: int, end: int) -> None:
    w.quantity = "any"


def _room_number(w: _PhraseWords, i: int, end: int) -> None:
    w.room_number = w.tokens[i].number


def _count(w: _PhraseWords, i: int, end: int) -> None:
    w.count = w.tokens[i].number


def _one(w: _PhraseWords, i: int, end: int) -> None:
    w.pronoun = True


def _ones(w: _PhraseWords, i: int, end: int) -> None:
    w.pronoun, w.plural = True, w.tokens[i].text == "ones"


def _ordinal(w: _PhraseWords, i: int, end: int) -> None:
    w.ordinal = w.tokens[i].number


def _superlative(w: _PhraseWords, i: int, end: int) -> None:
    w.superlative = "nearest" if w.tokens[i].cls is T.NEAREST else "farthest"
    w.rank, w.ordinal = w.ordinal or 1, None  # "the second closest chair"


def _superlative_of(w: _PhraseWords, i: int, end: int) -> None:
    _superlative(w, i, end)
    w.quantity = "any"


def _one_that_is(w: _PhraseWords, i: int, end: int) -> None:
    _modifier(w, i, end)
    w.quantity = "one"
    w.picks_one = True


def _modifier(w: _PhraseWords, i: int, end: int) -> None:
    word, after = w.tokens[i].word, w.tokens[i + 1] if i + 1 < len(w.tokens) else None
    if after is not None and after.cls is T.UNIT and after.word in ENGLISH.unit_scales:
        if word.replace(".", "", 1).isdigit():  # "the 120 cm desk": a measure, in its unit
            w.measures.append((word, after.word))
            return
    w.modifiers.append(word)


def _room_word(w: _PhraseWords, i: int, end: int) -> None:
    while (
        w.modifiers
        and ENGLISH.adjective_class(w.modifiers[-1]) is None
        and w.modifiers[-1] not in ENGLISH.comparatives  # "the cheaper of the two lounge chairs"
    ):
        w.room_words.insert(0, w.modifiers.pop())  # "the kids room desk", "guest room"
    w.room_words.append(w.tokens[i].word)


def _head(w: _PhraseWords, i: int, end: int) -> None:
    token = w.tokens[i]
    w.head.extend(token.phrase or (token.word,))
    # "the straighteners" are one pair, not every pair
    w.plural = token.plural and token.text.split()[-1] not in ENGLISH.plural_only


def _object_id(w: _PhraseWords, i: int, end: int) -> None:
    w.head = [w.tokens[i].text]


def _nothing(w: _PhraseWords, i: int, end: int) -> None:
    pass


_QUALIFIERS = (T.DEFINITE, T.NUMBER, T.NEAREST, T.FARTHEST, T.ADJECTIVE, T.ROOM, T.ROOM_GENERIC)

PHRASE_RULES: tuple[Rule[_PhraseWords], ...] = (
    # where a phrase ends: after its head, what would qualify a noun starts the next phrase
    Rule(
        "after the head, a qualifier starts the next phrase",  # "1) kettle 2) microwave"
        (),
        _nothing,
        ahead=(of(*_QUALIFIERS, T.UNIT, T.OBJECT_ID),),
        when=_PhraseWords.has_head,
        ends=True,
    ),
    Rule(
        "after a room word, a determiner or an id starts the next phrase",
        (),
        _nothing,
        ahead=(of(T.DEFINITE, T.OBJECT_ID),),
        when=_PhraseWords.named,
        ends=True,
    ),
    # determiners and quantities
    Rule("definite", (of(T.DEFINITE),), _definite),
    Rule("indefinite", (of(T.INDEFINITE),), _indefinite),
    Rule("all, every, both", (of(T.ALL),), _every),
    Rule("one of", (words("one", T.NUMBER), words("of")), _one_of),
    Rule("two of", (of(T.NUMBER), words("of")), _count),  # "two of the chairs": which two?
    Rule(
        "one before a floor",  # "then the one upstairs": another of the kind, on that floor
        (words("one", T.NUMBER),),
        _one,
        ahead=(Tok(texts=frozenset(ENGLISH.floor_names), classes=frozenset({T.ROOM})),),
    ),
    Rule("a room's number", (of(T.NUMBER),), _room_number, when=_PhraseWords.room_without_head),
    Rule(
        "a count",  # "two chairs", "3 red chairs"
        (of(T.NUMBER),),
        _count,
        ahead=(of(*NOUNISH, T.ADJECTIVE, T.ROOM),),
    ),
    Rule(
        "a count of the nearest",  # "the two nearest plants" ("the one nearest" is a pronoun)
        (Tok(classes=frozenset({T.NUMBER}), not_texts=frozenset({"one"})),),
        _count,
        ahead=(of(T.NEAREST, T.FARTHEST),),
    ),
    Rule("one, a pronoun", (words("one", T.NUMBER),), _one),  # "the one in the kitchen"
    Rule("a number that counts nothing", (), _nothing, ahead=(of(T.NUMBER),), ends=True),
    Rule("one, ones", (words("one ones", T.PRONOUN),), _ones),
    Rule(
        "after 'the one', a superlative qualifies what follows",  # "the one nearest the fridge"
        (),
        _nothing,
        ahead=(of(T.NEAREST, T.FARTHEST), of(T.DEFINITE, T.INDEFINITE)),
        when=lambda w: w.pronoun and not w.has_head(),
        ends=True,
    ),
    # qualifiers before the head
    Rule("ordinal", (of(T.ORDINAL),), _ordinal),
    Rule(
        "the nearest of",  # "the nearer of the two beds": one of them, the nearest
        (of(T.NEAREST, T.FARTHEST), words("of")),
        _superlative_of,
    ),
    Rule("superlative", (of(T.NEAREST, T.FARTHEST),), _superlative),
    Rule(
        "the bigger of",  # "the bigger of the two beds": one of them, the one that is so
        (Tok(texts=frozenset(ENGLISH.comparatives)), words("of")),
        _one_that_is,
        ahead=(
            words("the"),
            of(T.NUMBER, T.ADJECTIVE, T.ROOM, star=True),
            Tok(classes=frozenset({T.KIND}), plural=True),
        ),
    ),
    Rule("adjective", (of(T.ADJECTIVE),), _modifier),
    Rule("room word", (of(T.ROOM, T.ROOM_GENERIC),), _room_word),  # "the kitchen sink"
    Rule("unit", (of(T.UNIT),), _nothing),  # "the 42 inch TV": the unit comes before its noun
    # the head
    Rule("kind", (of(T.KIND, T.UNKNOWN),), _head),
    Rule("object id", (of(T.OBJECT_ID),), _object_id, ends=True),
)
"""The words of a noun phrase up to its head, in the order they are tried; a token no rule
matches ends the phrase."""

PHRASE_MATCHER = Matcher(PHRASE_RULES)


@dataclass(slots=True)
class _Qualifiers:
    """The qualifiers read after a noun so far: the state the qualifier rules act on.

    An action may read a sub-phrase (a room, a reference) from the parser; when that fails the
    phrase ends where the rule began (``stop``)."""

    parser: ClauseParser
    after: _After
    after_linker: bool = False
    done: bool = False

    def stop(self, at: int) -> None:
        self.parser.i, self.done = at, True

    def relation_pending(self) -> bool:
        """A superlative or "near" waiting for its reference: "closest" ... "to the oven"."""
        relation = self.after.relation
        return (
            relation is not None
            and relation.reference is None
            and not relation.reference_is_previous
        )

    def property_word_follows(self) -> bool:
        """A colour, size, material or shape right after the noun, not opening another noun
        phrase ("the chair red of the dining room"; not "the chair, red chair")."""
        tokens, i = self.parser.tokens, self.parser.i
        word = tokens[i].word
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        factual = lexicon.adjective_class(word) in lexicon.FACTUAL_ATTRIBUTES
        return factual and (after is None or after.cls not in _KIND_OR_UNKNOWN)

    def material_follows(self) -> bool:
        tokens, i = self.parser.tokens, self.parser.i
        return i + 1 < len(tokens) and lexicon.adjective_class(tokens[i + 1].word) == "material"

    def room_follows_adverb(self) -> bool:
        return self.parser.room_follows(self.parser.i + 1)  # "down in the cellar"

    def no_room_after_in(self) -> bool:
        return self.parser.room_phrase(self.parser.i + 1) is None


def _negated(q: _Qualifiers, i: int, end: int) -> None:
    q.parser.i = i
    if not q.parser.negated_qualifier(q.after):
        q.stop(i)


def _linker(q: _Qualifiers, i: int, end: int) -> None:
    q.after_linker = True  # "the sofa (that is) located in the living room"


def _material(q: _Qualifiers, i: int, end: int) -> None:
    q.after.modifiers.append(q.parser.tokens[i + 1].word)


def _linked_adjective(q: _Qualifiers, i: int, end: int) -> None:
    q.after.modifiers.append(q.parser.tokens[i].word)  # "the wardrobe that is white"


def _place_adverb(q: _Qualifiers, i: int, end: int) -> None:
    pass  # "the cooler down in the cellar", "up in the attic"


def _in_front_of(q: _Qualifiers, i: int, end: int) -> None:
    q.after.relation = q.parser.reference("near") or q.after.relation


def _room_of_a_part(q: _Qualifiers, i: int, end: int) -> None:
    _room_after_preposition(q, end - 1, end)


def _room_after_preposition(q: _Qualifiers, i: int, end: int) -> None:
    parsed = q.parser.room_phrase(end)
    if parsed is None:
        q.stop(i)
        return
    q.after.rooms.append(parsed[0])
    q.parser.i = parsed[1]


def _there(q: _Qualifiers, i: int, end: int) -> None:
    q.after.rooms.append(RoomRef(anaphoric=True))


def _floor_after(q: _Qualifiers, i: int, end: int) -> None:
    q.after.rooms.append(RoomRef(words=(q.parser.tokens[i].word,)))
    q.parser.i = end


def _room_at_end(q: _Qualifiers, i: int, end: int) -> None:
    parsed = q.parser.room_phrase(i)
    if parsed is None or parsed[1] < len(q.parser.tokens):
        q.stop(i)  # only a room that ends the phrase: "bed (bedroom 2)", "sink bathroom"
        return
    q.after.rooms.append(parsed[0])
    q.parser.i = parsed[1]


def _superlative_after(q: _Qualifiers, i: int, end: int) -> None:
    kind: RelationKind = "nearest" if q.parser.tokens[i].cls is T.NEAREST else "farthest"
    q.after.relation = q.parser.reference(kind) or Relation(kind=kind)


def _linked_superlative(q: _Qualifiers, i: int, end: int) -> None:
    kind: RelationKind = "nearest" if q.parser.tokens[i + 1].cls is T.NEAREST else "farthest"
    q.after.relation = q.parser.reference(kind) or Relation(kind=kind)


def _reference(q: _Qualifiers, i: int, end: int) -> None:
    q.parser.i = i  # ``reference`` reads the "to" / "from" itself
    relation = q.after.relation
    found = q.parser.reference(relation.kind) if relation is not None else None
    if found is None:
        q.done = True  # where ``reference`` stopped: after the preposition it read
        return
    q.after.relation = found


def _near(q: _Qualifiers, i: int, end: int) -> None:
    parser = q.parser
    if parser.tokens[i].text in ENGLISH.direction_words:
        _side(q, i, end)
        return
    if (nxt := parser.peek()) is not None and nxt.text in {"to", "by", "of"}:
        parser.i += 1
    parsed = parser.room_phrase(parser.i)
    if parsed is not None:  # "near the kitchen": a room, not a reference object
        q.after.rooms.append(parsed[0])
        parser.i = parsed[1]
        return
    q.after.relation = parser.reference("near", skip_preposition=False) or q.after.relation


def _side(q: _Qualifiers, i: int, end: int) -> None:
    """ "behind the sofa", "opposite the desk", "on the left (of the tv)": a side, with the
    thing it is the side of, if one is said."""
    parser = q.parser
    if (nxt := parser.peek()) is not None and nxt.text in {"from", "of", "to"}:
        parser.i += 1  # "across from the bed", "to the left of the tv"
    q.after.relation = parser.reference("direction", skip_preposition=False) or Relation(
        kind="direction"
    )


def _the_rest_is_past(q: _Qualifiers, i: int, end: int) -> None:
    q.parser.i = len(q.parser.tokens)
    q.done = True


def _nothing_more(q: _Qualifiers, i: int, end: int) -> None:
    q.parser.i = end


_THRESHOLD_STARTS = frozenset(p[0] for p in ENGLISH.measure_comparisons)


def _with_values(q: _Qualifiers, i: int, end: int) -> None:
    tokens = q.parser.tokens
    start = _skipped(tokens, end, _BEFORE_VALUES)
    content = _content_words(tokens, start)
    said_of_it = _said_of_it(tokens, content[1]) if content else ""
    if content and said_of_it:  # "the box with the camping gear in it": what it holds
        q.after.holds.extend(content[0])
        q.parser.i = content[1] + _SAID_OF_IT_LENGTH[said_of_it]
        return
    j = start
    words = []  # "with capacity 8", "with 4 seats", "made of oak", "with the newspapers"
    while j < len(tokens) and tokens[j].cls in _SIZE_WORDS:
        if tokens[j].cls is T.NUMBER and tokens[j].number is not None:
            words.append(str(tokens[j].number))  # "with four drawers": 4, as a map records it
        elif tokens[j].cls is not T.UNIT:
            words.append(tokens[j].word)
        j += 1
    if not words:
        q.stop(i)
        return
    q.after.modifiers.extend(words)
    q.parser.i = j


def _of_contents(q: _Qualifiers, i: int, end: int) -> None:
    """ "the box of old photos", "the basket of toys": what it holds, recorded by the map;
    words that go on to a noun ("the drawers of the oak desk") name another thing."""
    words, j = _values_after_of(q.parser.tokens, end)
    q.after.holds.extend(words)
    q.parser.i = j


def _values_after_of(tokens: list[Token], j: int) -> tuple[list[str], int]:
    j = _skipped(tokens, j, frozenset({T.DEFINITE}))
    words = []
    while j < len(tokens) and tokens[j].cls is T.ADJECTIVE:
        words.append(tokens[j].word)
        j += 1
    return words, j


def _contents_follow_of(q: _Qualifiers) -> bool:
    tokens = q.parser.tokens
    words, j = _values_after_of(tokens, q.parser.i + 1)
    return bool(words) and not (j < len(tokens) and tokens[j].cls in _NOUN_OR_ROOM_WORDS)


def _where_it_is_kept(q: _Qualifiers, i: int, end: int) -> None:
    """ "the drawer where the batteries are", "the cupboard where we keep the cleaning
    supplies": what it holds. Said of a kind that records nothing, it cannot decide."""
    tokens = q.parser.tokens
    j = end
    if j < len(tokens) and tokens[j].cls is T.PRONOUN:  # "where we keep ..."
        if j + 1 >= len(tokens) or tokens[j + 1].text not in ENGLISH.keeping_verbs:
            q.stop(i)
            return
        j += 2
    content = _content_words(tokens, _skipped(tokens, j, _BEFORE_VALUES))
    if content is None:
        q.stop(i)
        return
    words, j = content
    while j < len(tokens) and tokens[j].text in ENGLISH.keeping_verbs | _BEING:
        j += 1  # "where the batteries are kept", "where the photos go"
    q.after.holds.extend(words)
    q.parser.i = j


def _skipped(tokens: list[Token], j: int, skip: frozenset[T]) -> int:
    while j < len(tokens) and tokens[j].cls in skip:
        j += 1
    return j


def _content_words(tokens: list[Token], j: int) -> tuple[list[str], int] | None:
    """The words of what a thing holds, from ``j``: values the map records, or nouns it does
    not (the gate says they were not checked)."""
    words = []
    while j < len(tokens) and tokens[j].cls in _CONTENT_WORDS and tokens[j].text not in _BEING:
        if tokens[j].cls is not T.UNIT:
            words.append(tokens[j].word)
        j += 1
    return (words, j) if words else None


def _said_of_it(tokens: list[Token], j: int) -> str:
    """How "in it" / "on it" is said after what a thing holds, if it is: "with the mugs in it",
    "with the plants on", "with the camping gear in, go there"; "" if it is not."""
    if j >= len(tokens) or tokens[j].text not in {"on", "in", "inside"}:
        return ""
    nxt = tokens[j + 1] if j + 1 < len(tokens) else None
    if nxt is not None and nxt.text in {"it", "them"}:
        return "it"
    if nxt is None or nxt.cls in _AFTER_A_BARE_IN:  # "with the plants on in the study"
        return "bare"
    return ""


_SAID_OF_IT_LENGTH = {"it": 2, "bare": 1}
_BEFORE_VALUES = frozenset({T.FILLER, T.PREPOSITION, T.INDEFINITE, T.UNIT, T.DEFINITE})
_CONTENT_WORDS = _SIZE_WORDS | {T.UNKNOWN, T.KIND}
_AFTER_A_BARE_IN = frozenset(
    {T.PUNCT, T.PREPOSITION, T.SEQUENCE, T.CONJUNCTION, T.BUT, T.VERB, T.FILLER}
)
_NOUN_OR_ROOM_WORDS = _NOUNISH_OR_ROOM | _ROOM_WORDS
_BEING = frozenset("are is go goes live lives belong belongs sit sits get gets".split())


QUALIFIER_RULES: tuple[Rule[_Qualifiers], ...] = (
    Rule("not in the den, not white", (of(T.NEGATION),), _negated),
    Rule(
        "that used to be",  # "the rug that used to be under the table": the past, no qualifier
        (words("that which"), words("used"), words("to")),
        _the_rest_is_past,
    ),
    Rule("that is, located", (Tok(texts=_LINKERS),), _linker),
    Rule(
        "an adjective after a linker",
        (of(T.ADJECTIVE),),
        _linked_adjective,
        when=lambda q: q.after_linker,
    ),
    Rule(
        "a property word after the noun",  # "the chair red", "the wardrobe white" (translated)
        (of(T.ADJECTIVE),),
        _linked_adjective,
        when=_Qualifiers.property_word_follows,
    ),
    Rule(
        "of a material",  # "the bookshelf of wood"
        (words("of"), of(T.ADJECTIVE)),
        _material,
        when=_Qualifiers.material_follows,
    ),
    Rule(
        "down in, up in",
        (Tok(texts=_PLACE_ADVERBS),),
        _place_adverb,
        when=_Qualifiers.room_follows_adverb,
    ),
    Rule(
        "over 50 watts",  # a threshold, asked about (the parser marks it): no target of its own
        (
            Tok(texts=_THRESHOLD_STARTS),
            words("than least most to", star=True),
            of(T.NUMBER, T.ADJECTIVE),
            of(T.UNIT, T.UNKNOWN, T.ADJECTIVE, star=True),
        ),
        _nothing_more,
    ),
    Rule(
        "in front of",
        (words("in", T.PREPOSITION), words("front"), words("of")),
        _in_front_of,
        when=_Qualifiers.no_room_after_in,
    ),
    Rule(
        "of what it holds",  # "the box of old photos": values the map records
        (words("of"),),
        _of_contents,
        when=_contents_follow_of,
    ),
    Rule(
        "in the corner of a room",  # "the bin in the corner of the office": the office's bin
        (
            words("in at", T.PREPOSITION, T.NEAR),
            words("the"),
            Tok(texts=ENGLISH.building_parts),
            words("of"),
        ),
        _room_of_a_part,
    ),
    Rule(
        "a room after in or of",
        (Tok(texts=ROOM_PREPOSITIONS | {"of"}, classes=frozenset({T.PREPOSITION})),),
        _room_after_preposition,
    ),
    Rule("there", (words("there", T.ANAPHOR),), _there),
    Rule(
        "a floor after the noun",  # "the bed downstairs instead", "the one upstairs, then"
        (Tok(texts=frozenset(ENGLISH.floor_names), classes=frozenset({T.ROOM})),),
        _floor_after,
        when=lambda q: not q.after.rooms,
    ),
    Rule(
        "a room that ends the phrase",
        (of(T.ROOM),),
        _room_at_end,
        when=lambda q: not q.after.rooms,
    ),
    Rule("closest to, farthest from", (of(T.NEAREST, T.FARTHEST),), _superlative_after),
    Rule(
        "is the closest one",  # "which chair is the closest one?", "the window that is the
        (words("the"), of(T.NEAREST, T.FARTHEST), words("one away", star=True)),  # farthest away"
        _linked_superlative,
        when=lambda q: q.after_linker,
    ),
    Rule(
        "the reference of a relation",
        (words("to from"),),
        _reference,
        when=_Qualifiers.relation_pending,
    ),
    Rule(
        "on the left of",  # "the chair on the left", "the plant to the right of the tv"
        (words("on to", T.NEAR, T.PREPOSITION), words("the"), words("left right")),
        _side,
    ),
    Rule("next to, near", (of(T.NEAR),), _near),
    Rule("with, made of", (words("with made"),), _with_values),
    Rule("where it is kept", (words("where"),), _where_it_is_kept),
)
"""What may follow a noun, in the order tried; a token no rule takes ends the phrase."""

QUALIFIER_MATCHER = Matcher(QUALIFIER_RULES)


def _room_ref(words: list[str], number: int | None) -> RoomRef | None:
    if not words:
        return None
    return RoomRef(words=tuple(words), number=number)


def _is_target(mention: Mention) -> bool:
    described = mention.refines and bool(  # "the white one", "the 300 litre one"
        mention.modifiers or mention.relation or mention.measures or mention.holds
    )
    return bool(mention.head) or mention.room is not None or mention.anaphoric or described
