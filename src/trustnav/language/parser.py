"""The deterministic parser: instruction text -> ordered steps of target mentions.

Two stages. Clauses are cut at punctuation, conjunctions and ordering cues, each remembering how
it is ordered against its neighbours (then / before / after / first / no cue). Inside a clause,
noun phrases become mentions with their head, modifiers, room qualifier and spatial relation.
Each ordering cue becomes a constraint (:mod:`trustnav.language.ordering`) and one solver orders
the targets; a list marked as having no order ("in any order", "whichever is closer first", "A
and B first") becomes one step, visited nearest-first, and so does every plural ("all the
windows").
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from enum import Enum

from trustnav.language import lexicon
from trustnav.language.discourse import (
    is_aside,
    is_statement,
    opens_with_request_verb,
    predicate_start,
    read_discourse,
)
from trustnav.language.lexicon import (
    ENGLISH,
    NAVIGATION_VERBS,
    ROBOT_WORDS,
    ROOM_PREPOSITIONS,
)
from trustnav.language.model import (
    Choice,
    Mention,
    OrderContradiction,
    ParsedInstruction,
    Quantity,
    Relation,
    RelationKind,
    RoomRef,
    Step,
    normalised,
)
from trustnav.language.ordering import (
    Anchored,
    Before,
    Constraint,
    First,
    Last,
    OrderConflict,
    Unordered,
    nodes_of,
    solve,
)
from trustnav.language.patterns import Action, Matcher, Rule, Tok, of, words
from trustnav.language.text import ARROWS, singular
from trustnav.language.tokens import NOUNISH, T, Token, tokenize
from trustnav.language.typos import is_common_english_word
from trustnav.language.vocabulary import Vocabulary


class Cue(Enum):
    NONE = "none"  # joined by "and" or a comma: the same run, in the order given
    SEQUENCE = "sequence"  # then, next, a new sentence: after the previous clause
    CONTRAST = "contrast"  # "but ...": a new step, unless a cue says otherwise
    BEFORE_PREVIOUS = "before_previous"  # "but before that": just before the previous clause
    AFTER_PREVIOUS = "after_previous"  # "X after Y": Y goes before X
    SUBORDINATE_BEFORE = "subordinate_before"  # "Before Y, X": Y goes after X
    SUBORDINATE_AFTER = "subordinate_after"  # "After Y, X" / "Once Y, X": Y, then X
    AFTER_SENTENCE = "after_sentence"  # "X, but only after Y": Y before the whole sentence
    ALTERNATIVE = "alternative"  # "A or B": one of them


@dataclass
class Clause:
    cue: Cue
    sentence: int
    tokens: list[Token] = field(default_factory=list)
    first: bool = False
    """Marked "first" ("First go to A", "A and B first"): placed before the rest."""
    first_after_content: bool = False
    """"first" came after the targets ("make sure A and B are checked first"): they form a set."""
    last: bool = False
    """Marked "last" ("go to the bathtub last"): placed after everything else."""
    either: bool = False
    """Said "either": any one of the alternatives will do."""
    correction: bool = False
    """Opened with "no", "sorry", "I mean": its targets replace the target just named."""
    after_colon: bool = False
    """Follows "kitchen:": the room before the colon qualifies these targets."""
    opens_main: bool = False
    """Cut by a comma or a verb: "Before A, go to B" / "Before A check B" starts the main clause."""


@dataclass
class Run:
    """Clauses joined with no cue ("A, B and C"): placed together, in order unless a set."""

    cue: Cue
    sentence: int
    first: bool
    as_set: bool
    targets: list[list[Mention]] = field(default_factory=list)
    last: bool = False
    either: bool = False
    choice: Choice | None = None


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
class Linearised:
    steps: list[Step] = field(default_factory=list)
    excluded: list[Mention] = field(default_factory=list)
    skipped: list[Mention] = field(default_factory=list)
    avoided: list[Mention] = field(default_factory=list)
    said: list[Mention] = field(default_factory=list)
    """The targets in the order they were said, before the ordering cues are applied."""
    order: list[Constraint] = field(default_factory=list)
    """What the ordering cues say, over ``said`` (by position)."""
    order_conflict: OrderContradiction | None = None
    farthest_first: bool = False
    """ "farthest one first": the sets of the instruction are visited farthest first."""


@dataclass
class _After:
    """Qualifiers after a noun."""

    rooms: list[RoomRef] = field(default_factory=list)
    relation: Relation | None = None
    modifiers: list[str] = field(default_factory=list)
    not_rooms: list[RoomRef] = field(default_factory=list)
    not_modifiers: list[str] = field(default_factory=list)


_PLACE_ADVERBS = frozenset("down up over out back".split())

_SWITCHES = {T.NEGATION: "excluded", T.SKIP: "skipped", T.AVOID: "avoided"}


def _qualify_previous(reading: ClauseReading, runs: list[Run], read: Linearised) -> bool:
    """ "the plants, except the one in the hall", "all the mirrors but skip the one in the
    hall": a qualifier the previous target must not have. Whether a room was ruled out so."""
    ruled_out = False
    for negated in [*reading.excluded, *reading.skipped]:
        refines = negated.refines or negated.names_room_only  # "and not in the study"
        if not refines or negated.head or not (negated.room or negated.modifiers):
            continue
        if reading.targets:
            group, index = reading.targets, len(reading.targets) - 1
        elif runs and runs[-1].targets:
            group, index = runs[-1].targets[-1], len(runs[-1].targets[-1]) - 1
        else:
            continue
        target = group[index]
        group[index] = replace(
            target,
            not_rooms=target.not_rooms + ((negated.room,) if negated.room else ()),
            not_modifiers=target.not_modifiers + negated.modifiers,
        )
        for said in (reading.excluded, read.excluded, reading.skipped, read.skipped):
            if negated in said:
                said.remove(negated)
        ruled_out = ruled_out or negated.room is not None
    return ruled_out


def _more_rooms_ruled_out(runs: list[Run], rooms: list[Mention]) -> None:
    """ "every radiator except the ones in the bedrooms and the bathrooms": the rooms after
    "and" are ruled out too, from the target just qualified."""
    group = runs[-1].targets[-1]
    target = group[-1]
    group[-1] = replace(
        target, not_rooms=target.not_rooms + tuple(m.room for m in rooms if m.room is not None)
    )


def _without_skipped(steps: list[Step], skipped: list[Mention]) -> list[Step]:
    """Drop the targets a person said to skip ("the oven, the sink... skip the oven")."""
    if not skipped:
        return steps  # the steps are frozen: nothing to copy
    keys = {_identity(m) for m in skipped}
    return [
        replace(step, targets=tuple(m for m in step.targets if _identity(m) not in keys))
        for step in steps
    ]


def _distribute_rooms(steps: list[Step]) -> list[Step]:
    """ "the windows in bedroom 1, bedroom 2 and the kids' room": each room has its windows."""
    previous: Mention | None = None
    distributed: list[Step] = []
    for step in steps:
        targets: list[Mention] = []
        for mention in step.targets:
            if mention.names_room_only and mention.quantity == "all" and previous is not None:
                # "the rug, the ottoman and the sofa, all in the den": the room is theirs
                distributed = [_placed(s, mention.room) for s in distributed]
                targets = [_placed_mention(m, mention.room) for m in targets]
                continue
            if (
                mention.names_room_only
                and previous is not None
                and previous.quantity == "all"
                and previous.room is not None
                and previous.head
            ):
                mention = replace(previous, room=mention.room, text=mention.text)
                listed = not {"one", "ones"} & set(mention.text.split())  # not "the one in C"
                if listed and not targets and distributed:  # one set: "all the lamps in A and B"
                    last = distributed.pop()
                    targets = list(last.targets)
            targets.append(mention)
            previous = mention
        unchanged = len(targets) == len(step.targets) and all(
            a is b for a, b in zip(targets, step.targets, strict=True)
        )
        distributed.append(step if unchanged else replace(step, targets=tuple(targets)))
    return distributed


def _placed_mention(mention: Mention, room: RoomRef | None) -> Mention:
    return mention if mention.room or mention.anaphoric else replace(mention, room=room)


def _placed(step: Step, room: RoomRef | None) -> Step:
    return replace(step, targets=tuple(_placed_mention(m, room) for m in step.targets))


def _names_a_target(mention: Mention, steps: list[Step]) -> bool:
    return any(_identity(m) == _identity(mention) for step in steps for m in step.targets)


_ANY_ORDER_TRIGGERS = frozenset(
    "any whatever whichever particular best efficient optimal convenient shortest quickest "
    "fastest sensible smart".split()
)
_AS_WRITTEN_TRIGGERS = frozenset("this that same given listed mentioned".split())
_NAMING = frozenset({T.KIND, T.UNKNOWN, T.ADJECTIVE, T.ROOM, T.ROOM_GENERIC, T.OBJECT_ID})
_COMPARING = frozenset("is are closer closest nearer nearest farther farthest further".split())
_PURPOSE_ENDS = frozenset({T.SEQUENCE, T.BEFORE, T.AFTER, T.FIRST})
_SUBORDINATE = frozenset({Cue.SUBORDINATE_BEFORE, Cue.SUBORDINATE_AFTER, Cue.AFTER_SENTENCE})
_END_VERBS = frozenset("finish finishing end ending".split())
_LINKERS = frozenset(
    "that which who is are that's located situated placed positioned standing sitting found "
    "lying kept sits stands facing overlooking pointing".split()
)
_START_VERBS = frozenset("start starting begin beginning".split())
_CONTAINING = frozenset("with containing where that which".split())
_CORRECTIONS = frozenset("no sorry wait oops rather mean correction scratch actually".split())
_END_LINKS = frozenset("at with by up in".split())
_NP_START = NOUNISH | {
    T.DEFINITE,
    T.INDEFINITE,
    T.ALL,
    T.NUMBER,
    T.ORDINAL,
    T.NEAREST,
    T.FARTHEST,
    T.ADJECTIVE,
    T.ROOM,
    T.ROOM_GENERIC,
}


def parse_instruction(text: str, vocabulary: Vocabulary) -> ParsedInstruction:
    """Parse ``text`` against the words of one map; never raises for any string."""
    tokens, notes = tokenize(text, vocabulary)
    discourse = read_discourse(tokens)
    notes.extend(discourse.notes)
    if discourse.cancelled:
        return ParsedInstruction(cancelled_by=discourse.taken_back, notes=tuple(notes))
    tokens, dropped_items = _list_items_dropped(discourse.tokens)
    read = _read(tokens)
    items = [read.said[n - 1] for n in dropped_items if 0 < n <= len(read.said)]
    if len(items) < len(dropped_items):  # "scrap item 5" of three: what to drop is unclear
        read.excluded.append(Mention(text="that item", refines=True))
    steps = _distribute_rooms(_without_skipped(read.steps, read.skipped + items))
    if read.farthest_first:  # "both lamps, farthest one first"
        steps = [replace(s, farthest_first=True) if _is_set(s) else s for s in steps]
    if discourse.taken_back and not any(step.targets for step in steps):  # "Forget it, I'll
        return ParsedInstruction(cancelled_by=discourse.taken_back, notes=tuple(notes))  # do it"
    return normalised(
        ParsedInstruction(
            steps=tuple(step for step in steps if step.targets),
            excluded=tuple(read.excluded)
            + tuple(m for m in read.skipped if not _names_a_target(m, read.steps)),
            avoided=tuple(read.avoided),
            order_conflict=read.order_conflict,
            notes=tuple(notes),
        )
    )


def _list_items_dropped(tokens: list[Token]) -> tuple[list[Token], list[int]]:
    """ "1) the sofa 2) the tv 3) the bookshelf. Scrap item 3": the numbers of the items the
    person drops, and the tokens without those words."""
    kept: list[Token] = []
    numbers: list[int] = []
    i = 0
    while i < len(tokens):
        window = tokens[i : i + 3]
        if (
            len(window) == 3
            and window[0].text in ENGLISH.dropping_verbs
            and window[1].text in ENGLISH.list_item_words
            and window[2].number is not None
        ):
            numbers.append(window[2].number)
            i += 3
            continue
        kept.append(tokens[i])
        i += 1
    return kept, numbers


def _is_set(step: Step) -> bool:
    return len(step.targets) > 1 or any(m.quantity == "all" for m in step.targets)


def read_order(text: str, vocabulary: Vocabulary) -> tuple[list[Mention], list[Constraint]]:
    """What the ordering cues of ``text`` say before they are solved: its target mentions in
    the order said, and the constraints over them (by position). For inspecting a reading."""
    tokens, _ = tokenize(text, vocabulary)
    read = _read(read_discourse(tokens).tokens)
    return read.said, read.order


def _read(tokens: list[Token]) -> Linearised:
    phrases = _drop_order_phrases(tokens)
    read = _linearise(_split_clauses(phrases.kept), phrases.any_order)
    read.farthest_first = phrases.farthest_first
    return read


def parse_fragment(text: str, vocabulary: Vocabulary) -> Mention | None:
    """The first mention in a short answer such as "the one in the kitchen" or "the red one"."""
    tokens, _ = tokenize(text, vocabulary)
    targets = _ClauseParser(tokens).parse(keep_headless=True).targets
    return targets[0] if targets else None


def _drop_order_phrases(tokens: list[Token]) -> _OrderPhrases:
    """Remove "in any order", "whichever is closer first" (the rules of
    ``_ORDER_PHRASE_RULES``): the kept tokens and the sentences those phrases mark."""
    state = _OrderPhrases(tokens)
    i = 0
    while i < len(tokens):
        found = _ORDER_PHRASE_MATCHER.first_match(state, tokens, i)
        if found is None:
            state.kept.append(tokens[i])
            i += 1
            continue
        rule, end = found
        rule.action(state, i, end)
        i = end
    return state


@dataclass(slots=True)
class _OrderPhrases:
    """The tokens kept so far and the sentences said to have no order."""

    tokens: list[Token]
    kept: list[Token] = field(default_factory=list)
    any_order: set[int] = field(default_factory=set)
    sentence: int = 0
    farthest_first: bool = False


def _count_sentence(s: _OrderPhrases, i: int, end: int) -> None:
    s.sentence += 1
    s.kept.append(s.tokens[i])


def _whichever_kind(s: _OrderPhrases, i: int, end: int) -> None:
    s.kept.append(Token(text="nearest", word="nearest", cls=T.NEAREST))
    s.kept.append(s.tokens[i + 1])  # "whichever sink is closer": the nearest sink


def _no_order(s: _OrderPhrases, i: int, end: int) -> None:
    s.any_order.add(s.sentence)


def _farthest_first(s: _OrderPhrases, i: int, end: int) -> None:
    s.any_order.add(s.sentence)
    s.farthest_first = True


_ORDER_WORDS_BEFORE = (
    _ANY_ORDER_TRIGGERS | _AS_WRITTEN_TRIGGERS | {"in", "the", "no", "an", "a", "of"}
)


def _in_any_order(s: _OrderPhrases, i: int, end: int) -> None:
    """ "in any order" marks the sentence; "in the order given" only goes: a look back at the
    words before "order", which are dropped with it."""
    if any(t.text in _ANY_ORDER_TRIGGERS for t in s.kept[-3:]):
        s.any_order.add(s.sentence)
    while s.kept and s.kept[-1].text in _ORDER_WORDS_BEFORE:
        s.kept.pop()


_UP_TO_A_BREAK = Tok(not_classes=frozenset({T.PUNCT, T.FIRST}), star=True)

_ORDER_PHRASE_RULES: tuple[Rule[_OrderPhrases], ...] = (
    Rule("sentence end", (words(". ! ? ;", T.PUNCT),), _count_sentence),
    Rule(
        "whichever sink is closer",
        (words("whichever"), of(T.KIND), Tok(texts=_COMPARING, star=True)),
        _whichever_kind,
    ),
    Rule("whichever is closer first", (words("whichever"), _UP_TO_A_BREAK, of(T.FIRST)), _no_order),
    Rule("whichever is closer", (words("whichever"), _UP_TO_A_BREAK), _no_order),
    Rule("nearest first", (of(T.NEAREST), words("one ones", star=True), of(T.FIRST)), _no_order),
    Rule(
        "farthest first",
        (of(T.FARTHEST), words("one ones", star=True), of(T.FIRST)),
        _farthest_first,
    ),
    Rule(
        "in any order",
        (Tok(texts=frozenset({"order", "sequence"}), not_classes=frozenset({T.PURPOSE})),),
        _in_any_order,
    ),
)
"""Phrasings that say how to order a list rather than what to visit, in the order tried."""

_ORDER_PHRASE_MATCHER = Matcher(_ORDER_PHRASE_RULES)


def _split_clauses(tokens: list[Token]) -> list[Clause]:
    """Cut the tokens into clauses by the phrasing rules of ``_CLAUSE_RULES``, in one pass."""
    splitter = _Splitter(tokens)
    i = 0
    while i < len(tokens):
        if splitter.in_purpose(tokens[i]):
            i += 1
            continue
        splitter.at = i
        found = _CLAUSE_MATCHER.first_match(splitter, tokens, i)
        if found is None:
            splitter.current.tokens.append(tokens[i])
            i += 1
            continue
        rule, end = found
        rule.action(splitter, i, end)
        i = end
    splitter.close(Cue.NONE)
    return splitter.clauses


class _Splitter:
    """The clauses cut so far and the one being filled: the state the clause rules act on."""

    def __init__(self, tokens: list[Token]) -> None:
        self.tokens = tokens
        self.clauses: list[Clause] = []
        self.sentence = 0
        self.current = Clause(Cue.NONE, 0)
        self.purpose = False
        """Inside "so that you can check the cushions": skipped to the next break."""
        self.at = 0
        """Where the rules are being tried."""

    def in_purpose(self, token: Token) -> bool:
        """Whether ``token`` belongs to a purpose clause (skipped); a break or a cue ends it.

        A mode, not a pattern: it spans any number of tokens up to whatever ends it."""
        if token.cls is T.PURPOSE:
            self.purpose = True
        if self.purpose:
            if not (token.cls is T.PUNCT and token.text not in "()" or token.cls in _PURPOSE_ENDS):
                return True
            self.purpose = False
        return False

    def has_content(self) -> bool:
        return any(t.cls in _NP_START or t.cls is T.ANAPHOR for t in self.current.tokens)

    def started(self) -> bool:
        return bool(self.clauses or self.current.tokens)

    def close(self, next_cue: Cue) -> None:
        if self.current.tokens or self.current.first:
            self.clauses.append(self.current)
            self.current = Clause(next_cue, self.sentence)
        elif next_cue is not Cue.NONE and (
            self.current.cue in {Cue.NONE, Cue.CONTRAST} or self.current.cue is Cue.SEQUENCE
        ):
            self.current.cue = next_cue  # ". But before that, ...": the specific cue wins

    def verb_opens_main(self) -> bool:
        """A verb after the clause named something, unless it follows "to" ("go to find")."""
        return self.has_content() and not _after_to(self.current)

    def after_a_target(self) -> bool:
        """Something was named before, in this clause or an earlier one ("the kettle | to
        make tea"); "I need you to make your way to X" named nothing yet."""
        return self.has_content() or any(t.cls in _NP_START for c in self.clauses for t in c.tokens)

    def after_a_copula(self) -> bool:
        """ "I'm after my winter coat": "after" is "looking for", no order."""
        return self.at > 0 and self.tokens[self.at - 1].text in _AM

    def afterwards(self) -> bool:
        """ "..., and after the tv." with nothing after the tv: "after" is "afterwards" (the tv
        next); "and after the bathtub, the towel rack" keeps "after X" as a cue."""
        if self.at == 0 or self.tokens[self.at - 1].text != "and":
            return False
        rest = []
        for token in self.tokens[self.at + 1 :]:
            if token.cls is T.PUNCT and token.text in ".!?;":
                break
            rest.append(token)
        starts = sum(t.cls in {T.DEFINITE, T.INDEFINITE, T.ALL} for t in rest)
        return starts <= 1 and not any(t.cls in {T.VERB, T.PURPOSE_VERB, T.PUNCT} for t in rest)

    def after_a_noun(self) -> bool:
        """The clause so far ends with a noun: "the back door | the front door last"."""
        tokens = self.current.tokens
        return bool(tokens) and tokens[-1].cls in {T.KIND, T.OBJECT_ID}

    def same_sentence(self) -> bool:
        return any(c.sentence == self.sentence for c in self.clauses)


# --- actions of the clause rules: (state, start, end) ------------------------------------


def _keep(s: _Splitter, i: int, end: int) -> None:
    s.current.tokens.extend(s.tokens[i:end])


def _drop(s: _Splitter, i: int, end: int) -> None:
    pass


def _correct(s: _Splitter, i: int, end: int) -> None:
    if s.has_content():
        s.close(Cue.NONE)  # "the chair no the sofa": no comma needed
    s.current.correction = True  # "the chair, no sorry, the recliner"


def _end_sentence(s: _Splitter, i: int, end: int) -> None:
    s.sentence += 1
    s.close(Cue.SEQUENCE)
    s.current.sentence = s.sentence


def _comma(s: _Splitter, i: int, end: int) -> None:
    s.close(Cue.NONE)
    s.current.opens_main = True
    s.current.after_colon = s.tokens[i].text == ":"


def _next_phrase(s: _Splitter, i: int, end: int) -> None:
    s.close(Cue.NONE)
    s.current.opens_main = True
    s.current.tokens.extend(s.tokens[i:end])


def _either(s: _Splitter, i: int, end: int) -> None:
    s.current.either = True


def _last(s: _Splitter, i: int, end: int) -> None:
    s.current.last = True


def _first(s: _Splitter, i: int, end: int) -> None:
    s.current.first = True
    if s.has_content():
        s.current.first_after_content = True
        s.close(Cue.NONE)


def _start_with(s: _Splitter, i: int, end: int) -> None:
    s.close(Cue.NONE)
    s.current.first = True


def _verb_opens(s: _Splitter, i: int, end: int) -> None:
    s.close(Cue.NONE)
    s.current.opens_main = True
    s.current.tokens.append(s.tokens[i])


def _closes(cue: Cue) -> Action[_Splitter]:
    def close(s: _Splitter, i: int, end: int) -> None:
        s.close(cue)

    return close


_BACK_REFERENCES = "that this then it so"
_AM = frozenset("am is are was were".split())
_BEFORE_CUES = frozenset({Cue.BEFORE_PREVIOUS, Cue.SUBORDINATE_BEFORE})
_ASIDE_CUES = frozenset({Cue.NONE, Cue.CONTRAST, Cue.AFTER_PREVIOUS})
"""How an aside goes on: "..., I left it there after the party" (no order among targets)."""
_RELATIVES = frozenset("that this these those which".split())
"""Not a new noun phrase after a noun: "the lamp that is next to the bed"."""
_LAST_FOLLOWERS = (T.PUNCT, T.CONJUNCTION, T.BUT, T.SEQUENCE, T.FIRST, T.BEFORE, T.AFTER)
_ON_THE_WAY = of(T.FILLER, T.VERB, T.PRONOUN, star=True)
"""Between "before" and "that": "before doing that", "before you do that"."""


def _purpose(s: _Splitter, i: int, end: int) -> None:
    s.purpose = True  # "the kettle to make grandad a cuppa": skipped to the next break


_VERB_LIKE = frozenset({T.PURPOSE_VERB, T.UNKNOWN})
"""After "to", what is not a place: "to descale it", "to water the plant"."""
_NOT_VERBS = frozenset("either both neither".split())
_A_WAY_OF_GOING = frozenset("sure your my way".split())
"""After "to make": "make your way", "make sure" go on asking, they give no reason."""

_CLAUSE_RULES: tuple[Rule[_Splitter], ...] = (
    # corrections: the person takes back the target just named
    *(  # "sorry, I mean the floor lamp", "no, not that one, the one in the sunroom"
        Rule(
            f"correction: {' '.join(p)}",
            tuple(words(w) for w in p),
            _correct,
            when=_Splitter.started,
        )
        for p in sorted(ENGLISH.correction_phrases, key=len, reverse=True)
    ),
    Rule("no + adjective is a description", (words("no"),), _keep, ahead=(of(T.ADJECTIVE),)),
    Rule(
        "correction: make it",  # "actually make it the microwave"
        (Tok(texts=_CORRECTIONS), words("make"), words("it that")),
        _correct,
        when=_Splitter.started,
    ),
    Rule("correction", (Tok(texts=_CORRECTIONS),), _correct, when=_Splitter.started),
    # punctuation
    Rule("sentence end", (words(". ! ? ;", T.PUNCT),), _end_sentence),
    Rule("comma or colon", (words(", :", T.PUNCT),), _comma),
    Rule("arrow", (Tok(texts=ARROWS, classes=frozenset({T.PUNCT})),), _closes(Cue.SEQUENCE)),
    Rule("bracket", (of(T.PUNCT),), _drop),
    # lists and alternatives
    Rule("or", (words("or", T.CONJUNCTION),), _closes(Cue.ALTERNATIVE)),
    Rule("and", (of(T.CONJUNCTION),), _closes(Cue.NONE)),
    Rule("either", (words("either"),), _either),
    Rule(
        "a noun phrase right after a noun",  # spoken lists without commas
        (Tok(classes=frozenset({T.DEFINITE, T.INDEFINITE, T.ALL}), not_texts=_RELATIVES),),
        _next_phrase,
        when=_Splitter.after_a_noun,
    ),
    # ordering cues
    Rule("last", (words("last"),), _last, ahead=(of(*_LAST_FOLLOWERS, end_ok=True),)),
    Rule("then", (of(T.SEQUENCE),), _closes(Cue.SEQUENCE)),
    Rule("first", (of(T.FIRST),), _first),
    Rule("but", (of(T.BUT),), _closes(Cue.CONTRAST)),
    Rule(
        "before that",  # "go to X before that chair" names a chair: not this rule
        (of(T.BEFORE), _ON_THE_WAY, words(_BACK_REFERENCES)),
        _closes(Cue.BEFORE_PREVIOUS),
        ahead=(Tok(not_classes=_NAMING, end_ok=True),),
    ),
    Rule(
        "before that, opening",  # "..., but before that coffee table"
        (of(T.BEFORE), _ON_THE_WAY, words(_BACK_REFERENCES)),
        _closes(Cue.BEFORE_PREVIOUS),
        when=lambda s: not s.has_content(),
    ),
    Rule("X before Y", (of(T.BEFORE),), _closes(Cue.SEQUENCE), when=_Splitter.has_content),
    Rule("before Y, X", (of(T.BEFORE),), _closes(Cue.SUBORDINATE_BEFORE)),
    Rule(
        "after that",
        (of(T.AFTER, T.ONCE), words("that this which it then")),
        _closes(Cue.SEQUENCE),
    ),
    Rule("I'm after: looking for", (of(T.AFTER),), _keep, when=_Splitter.after_a_copula),
    Rule(
        "after, (afterwards)", (of(T.AFTER),), _closes(Cue.SEQUENCE), ahead=(words(",", T.PUNCT),)
    ),
    Rule(
        "and after X (afterwards)", (of(T.AFTER),), _closes(Cue.SEQUENCE), when=_Splitter.afterwards
    ),
    Rule(
        "X after Y", (of(T.AFTER, T.ONCE),), _closes(Cue.AFTER_PREVIOUS), when=_Splitter.has_content
    ),
    Rule(
        "X, but only after Y",  # Y before all of X
        (of(T.AFTER, T.ONCE),),
        _closes(Cue.AFTER_SENTENCE),
        when=_Splitter.same_sentence,
    ),
    Rule("after Y, X", (of(T.AFTER, T.ONCE),), _closes(Cue.SUBORDINATE_AFTER)),
    Rule(
        "finish at",  # "and finish at the toilet": the last step
        (Tok(texts=_END_VERBS), Tok(texts=_END_LINKS)),
        _closes(Cue.SEQUENCE),
    ),
    Rule("start with", (Tok(texts=_START_VERBS), Tok(texts=_END_LINKS)), _start_with),
    Rule(
        "to and a verb of doing is a purpose",  # "the kettle to make tea", ", to clear the air"
        (words("to"),),
        _purpose,
        ahead=(Tok(classes=_VERB_LIKE, not_texts=_NOT_VERBS),),
        when=_Splitter.after_a_target,
    ),
    Rule(
        "to and a verb of doing is a purpose, known verb",
        (words("to"),),
        _purpose,
        ahead=(Tok(texts=ENGLISH.verbs_of_doing), Tok(not_texts=_A_WAY_OF_GOING, end_ok=True)),
        when=_Splitter.after_a_target,
    ),
    Rule(
        "a verb opens the main clause",  # "Before A check B"
        (of(T.VERB, T.PURPOSE_VERB),),
        _verb_opens,
        when=_Splitter.verb_opens_main,
    ),
)
"""Clause breaks and cues, in the order they are tried; a token no rule matches is kept."""

_CLAUSE_MATCHER = Matcher(_CLAUSE_RULES)


def _after_to(clause: Clause) -> bool:
    return bool(clause.tokens) and clause.tokens[-1].text == "to"


def _nearest_will_do(mention: Mention) -> Mention:
    """ "either freezer": any one of them, so the nearest."""
    if mention.quantity != "one" or mention.anaphoric:
        return mention
    return replace(mention, quantity="any")


def _stated_things(
    tokens: list[Token], opens_sentence: bool
) -> tuple[list[Mention], bool, RoomRef | None]:
    """What a statement or question names: its subject apart from what is said about it, and
    the known things in preference to the words no home has ("my glasses | might be on the
    red chair": the red chair)."""
    if tokens and tokens[0].text in ENGLISH.question_openers:
        tokens = tokens[1:]
    asks_which = bool(tokens) and tokens[0].text in ENGLISH.which_words  # "which bed is
    cut = None if asks_which else predicate_start(tokens, opens_sentence)  # closest to ..."
    parts = [tokens] if cut is None else [tokens[:cut], tokens[cut + 1 :]]
    readings = [_ClauseParser(part).parse() for part in parts if part]
    said = [m for r in readings for m in r.targets]
    room = next((m.room for m in reversed(said) if m.room and not m.room.anaphoric), None)
    known = [m for r in readings for m in r.placed_targets() if m.head]
    if known:
        return known, True, room
    return [m for m in said if m.head], False, room


def _subject_of(clause: Clause, following: Clause | None) -> bool:
    """ "..., the kids | put something up there": the clause is the subject of a verb of doing
    that opens the next one, not a target."""
    if following is None or following.sentence != clause.sentence or following.cue is not Cue.NONE:
        return False
    first = next((t for t in following.tokens if t.cls is not T.FILLER), None)
    return (
        first is not None
        and first.cls in {T.VERB, T.PURPOSE_VERB}
        and first.text not in ENGLISH.navigation_verbs
        and not first.text.endswith("ing")
    )


def _a_detail(mention: Mention) -> bool:
    """A part or a state of a thing ("the restrictor", "any marks", "limescale")."""
    return bool(mention.head) and (
        mention.head[-1] in ENGLISH.small_parts or mention.head[-1] in ENGLISH.defects
    )


def _said_references(
    targets: list[Mention], said_last: Mention | None, visited_later: bool
) -> list[Mention]:
    """ "it" and "in there" of a target visited before what they refer to are that target as
    said ("check the boiler, but before that the alarm next to it": the alarm next to the
    boiler); otherwise the engine takes the target visited just before."""
    read: list[Mention] = []
    for mention in targets:
        before = read[-1] if read and read[-1].head else said_last
        relation = mention.relation
        if (
            visited_later
            and before is not None
            and relation is not None
            and relation.reference_is_previous
        ):
            mention = replace(
                mention, relation=replace(relation, reference=before, reference_is_previous=False)
            )
        if visited_later and before is not None and mention.room is not None:
            if mention.room.anaphoric and before.room is not None and not before.room.anaphoric:
                mention = replace(mention, room=before.room)  # "the desk and the shelf in there"
        read.append(mention)
    return read


def _restates_room(mention: Mention, said_last: Mention) -> bool:
    room = said_last.room
    return (
        mention.names_room_only
        and room is not None
        and mention.room is not None
        and mention.room.number == room.number
        and set(mention.room.words) == set(room.words)
    )


def _stated_referent(
    mention: Mention, stated: list[Mention], stated_room: RoomRef | None = None
) -> Mention:
    """ "it" / "in there" right after a statement: the thing, or the room, it named ("the
    plumber is coming about the sink in bathroom 2, so check the toilet in there")."""
    if mention.anaphoric and mention.text == "there" and stated_room is not None:
        return Mention(
            text="there", room=stated_room
        )  # "the kids were in the study ... go in there"
    if mention.anaphoric and stated:
        return stated[-1]
    if mention.room is not None and mention.room.anaphoric:
        room = next((m.room for m in reversed(stated) if m.room and not m.room.anaphoric), None)
        if room is not None or stated_room is not None:
            return replace(mention, room=room or stated_room)
    return mention


def _asks(tokens: list[Token]) -> bool:
    """A request for a look with no object of its own ("go and see", "could you check?");
    "don't worry about that" asks for nothing."""
    return any(t.text in ENGLISH.looking_verbs for t in tokens) and not any(
        t.cls is T.NEGATION for t in tokens
    )


def _linearise(clauses: list[Clause], any_order: set[int]) -> Linearised:
    """Order the clauses' targets into steps according to the cues."""
    runs: list[Run] = []
    read = Linearised()
    carried, carried_first, correcting = Cue.NONE, False, False
    stating = False  # inside a statement ("I'm out of milk and eggs"): no targets
    stated: list[Mention] = []  # what statements named: "I think the kettle is ..., check it"
    stated_known = False  # whether that is a thing this home has
    qualified = False  # the clause before ruled a room out ("except the ones in X")
    was_stating, stating_sentence = False, -1  # the clause before was a statement
    stated_room: RoomRef | None = None  # the room a statement named
    said_last: Mention | None = None  # the last target said, whatever the order of visits
    label_room: tuple[RoomRef | None, int] | None = None  # "Dining room: ...", and its sentence
    sentence = -1
    for at, clause in enumerate(clauses):
        following = clauses[at + 1] if at + 1 < len(clauses) else None
        if runs and runs[-1].targets and runs[-1].targets[-1]:
            said_last = runs[-1].targets[-1][-1] if runs[-1].targets[-1][-1].head else said_last
        opens_sentence, sentence = clause.sentence != sentence, clause.sentence
        reading = _ClauseParser(clause.tokens).parse()
        read.excluded.extend(reading.excluded)
        read.avoided.extend(reading.avoided)
        read.skipped.extend(reading.skipped)
        qualified, ruling_out = _qualify_previous(reading, runs, read), qualified
        if (
            ruling_out
            and clause.cue is Cue.NONE
            and reading.targets
            and all(m.names_room_only for m in reading.targets)
            and runs
            and runs[-1].targets
        ):
            _more_rooms_ruled_out(runs, reading.targets)
            qualified, reading.targets = True, []
        stating = is_statement(clause.tokens, opens_sentence) or (
            stating and clause.cue is Cue.NONE and not opens_with_request_verb(clause.tokens)
        )
        if stating:  # a statement names no target, but "it" may refer to what it names
            things, known, room = _stated_things(clause.tokens, opens_sentence)
            if things and (known or not stated_known):  # "the stove is | making a noise"
                stated, stated_known = things, known
            stated_room = room or stated_room  # "It's freezing in the study. ... in there?"
        targets = (
            []
            if stating
            else [
                _stated_referent(m, stated, stated_room) if not runs and i == 0 else m
                for i, m in enumerate(reading.targets)
            ]
        )
        visited_later = clause.cue in _BEFORE_CUES or clause.first
        targets = _said_references(targets, said_last, visited_later)
        if said_last and all(_restates_room(m, said_last) for m in targets) and targets:
            targets = []  # "the sink in bathroom two, the second bathroom, yes"
        if not targets and not stating and stated and not runs and _asks(clause.tokens):
            there = any(t.text == "there" for t in clause.tokens)
            if stated_room is not None and there:  # "the kids were in
                targets = [Mention(text="there", room=stated_room)]  # the study; go in there"
            else:  # "is the back door locked? go and see": the back door
                targets = [_stated_referent(m, [], stated_room) for m in stated]
        if (
            targets
            and runs
            and runs[-1].sentence == clause.sentence
            and clause.cue is Cue.NONE
            and all(_a_detail(m) and m in reading.vague for m in targets)
        ):
            targets = []  # "go to the window and check the restrictor": a part of the window
        if (
            targets
            and runs
            and clause.cue in _ASIDE_CUES
            and all(m in reading.vague for m in targets)
            and (
                is_aside(clause.tokens)
                or was_stating
                and clause.sentence == stating_sentence
                or _subject_of(clause, following)
            )
        ):
            targets = []  # "go to the dresser, I left my earrings on it after the party"
        was_stating, stating_sentence = stating, clause.sentence
        if clause.either and clause.cue is not Cue.ALTERNATIVE and len(targets) == 1:
            targets = [_nearest_will_do(targets[0])]  # "check either freezer"
        cue = clause.cue if clause.cue is not Cue.NONE else carried
        correcting = correcting or clause.correction
        if not targets:
            if clause.either and runs and runs[-1].choice is not None:
                runs[-1].choice = "any"  # "the fridge or the oven, either is fine"
            carried = cue
            if clause.first and runs and cue is Cue.NONE and not clause.opens_main:
                runs[-1].first = True  # "visit A and B first."
            elif clause.first:
                carried_first = True  # "But first, the ironing board"
            continue
        if cue is Cue.ALTERNATIVE and runs:  # "A or B": one choice among them
            runs[-1].choice = "any" if clause.either or runs[-1].either else "ask"
            cue = Cue.NONE
        if clause.after_colon and runs and _room_alone(runs[-1].targets[-1]):
            room = runs[-1].targets.pop()[0].room  # "kitchen: bed" is the bed in the kitchen
            if not runs[-1].targets:
                runs.pop()
            targets = [t if t.room or t.anaphoric else replace(t, room=room) for t in targets]
            label_room = (room, clause.sentence)
        elif label_room is not None and label_room[1] == clause.sentence:
            targets = [  # "Dining room: sideboard first, then every chair": the room's chairs
                replace(t, room=label_room[0]) if t.quantity == "all" and not t.room else t
                for t in targets
            ]
        if targets[0].refines and runs and runs[-1].targets and not correcting:
            previous = runs[-1].targets[-1][-1]
            one_of_them_first = clause.first and previous.quantity == "all" and len(targets) == 1
            if one_of_them_first:  # "check the desks, the white one first": it, then the rest
                targets = [_another(previous, targets[0])]
            elif cue is Cue.NONE and clause.opens_main and len(targets) == 1 and previous.head:
                runs[-1].targets[-1][-1] = _refine(previous, targets[0])
                continue  # "the bed, the one in bedroom 2": says more about the bed
            else:
                targets = [_another(previous, targets[0])] + targets[1:]  # "then the one in
                # the sunroom"
        named = {_identity(m) for run in runs for group in run.targets for m in group}
        if clause.first and len(targets) == 1 and _identity(targets[0]) in named:
            _forget(runs, targets[0])  # "..., and do the fridge first": move it, do not revisit
            runs.append(
                Run(cue=cue, sentence=clause.sentence, first=True, as_set=False, targets=[targets])
            )
            carried, carried_first, correcting = Cue.NONE, False, False
            continue
        if cue in _ANCHOR_CUES and len(targets) > 1 and _identity(targets[0]) in named:
            # "and after the dryer the shelf": the dryer is the anchor, the shelf the new visit
            runs.append(
                Run(
                    cue=cue,
                    sentence=clause.sentence,
                    first=False,
                    as_set=False,
                    targets=[targets[:1]],
                )
            )
            targets, cue = targets[1:], Cue.NONE
            clause = replace(clause, opens_main=True)
        if correcting and runs and runs[-1].targets:
            previous = runs[-1].targets[-1].pop()  # "the hospital bed, no wait, Mary's chair"
            if not runs[-1].targets[-1]:
                runs[-1].targets.pop()
            if len(targets) == 1 and previous.head and not targets[0].head:
                # "the blue chair, sorry, the green one"; "the plant in the garage, no, I mean
                # the conservatory": the correction replaces what it names, keeps the rest
                targets = [_corrected(previous, targets[0])]
            runs[-1].targets.append(targets)
            correcting, carried = False, Cue.NONE
            continue
        correcting = False
        # "the shelf, and the bike first": with a comma, "first" is the bike's alone; "make
        # sure A and B are checked first" is a set
        alone_first = (
            clause.first_after_content
            and clause.opens_main
            and not any(t.text in lexicon.PARTICIPLES_OF_GOING for t in clause.tokens)
        )
        joins = (
            not alone_first
            and cue is Cue.NONE
            and runs
            and runs[-1].sentence == clause.sentence
            and not (clause.opens_main and runs[-1].cue in _SUBORDINATE)
            and not (runs[-1].last or clause.last)
            and not (clause.first and not clause.first_after_content and not runs[-1].first)
        )
        if joins:
            runs[-1].targets.append(targets)
        else:
            runs.append(
                Run(cue=cue, sentence=clause.sentence, first=False, as_set=False, targets=[targets])
            )
        run = runs[-1]
        run.last = run.last or clause.last
        run.either = run.either or clause.either
        run.first = run.first or clause.first or carried_first
        run.as_set = run.as_set or clause.first_after_content and not alone_first
        carried, carried_first = Cue.NONE, False
    ordering = _Ordering(any_order)
    for run in runs:
        ordering.add(run)
    steps, read.order_conflict = ordering.steps()
    read.steps, read.said, read.order = list(steps), ordering.mentions, ordering.constraints
    return read


class _Ordering:
    """The ordering cues of the runs, read into constraints over the runs' mentions.

    Each cue is one rule (:meth:`place`); the only state is what a cue refers back to: the
    run placed last ("but before that"), the sentence's runs ("but only after Y"), an anchor
    waiting for the run it places ("after the bathtub, ...") and runs waiting for the next
    ("before Y, X").
    """

    def __init__(self, any_order: set[int]) -> None:
        self.any_order = any_order
        self.mentions: list[Mention] = []
        self.constraints: list[Constraint] = []
        self.lasts: set[int] = set()
        self.previous: tuple[int, ...] = ()
        self.sentence = -1
        self.in_sentence: list[int] = []
        self.waiting_anchor: Anchored | None = None
        self.deferred: list[tuple[int, ...]] = []
        self.opened: tuple[int, ...] = ()

    def add(self, run: Run) -> None:
        if run.sentence != self.sentence:
            self.sentence, self.in_sentence = run.sentence, []
        anchor = self.anchor(run)
        if anchor is not None and (run.last or run.cue in _ANCHOR_CUES):
            self.anchored(run, anchor)
            return
        if anchor is not None and self.waiting_anchor is not None and not run.last:
            self.place(run, (anchor,))  # "before the toilet, the bathtub": moved, not revisited
            return
        nodes = self.new_nodes(run)
        if run.last:
            self.lasts.update(nodes)
            self.constraints.extend(Last(n) for n in nodes)
        elif run.cue is Cue.SUBORDINATE_BEFORE:
            self.deferred.append(nodes)  # "before Y, X": Y right after X
        else:
            self.place(run, nodes)

    def anchored(self, run: Run, anchor: int) -> None:
        """A run that names a target already placed is its anchor, not a second visit."""
        if anchor in self.lasts:
            return  # named last already: it stays last
        if run.last:  # "..., but the printer last"
            self.lasts.add(anchor)
            self.constraints.append(Last(anchor))
        elif run.cue is Cue.AFTER_PREVIOUS and self.previous and anchor not in self.previous:
            moved = self.named_before(self.previous)  # "X after the bathtub"
            self.constraints.append(Anchored(moved, anchor))
        else:  # "before the bathtub, X" / "after the bathtub, X": X is placed next
            after = run.cue is not Cue.SUBORDINATE_BEFORE
            self.waiting_anchor = Anchored((), anchor, after)

    def named_before(self, nodes: tuple[int, ...]) -> tuple[int, ...]:
        """The run just read, or the target it names again: "Go to the tv after the sofa" when
        the tv was named before is that tv being ordered, not a second visit to it."""
        last = len(self.mentions) - 1
        if nodes != (last,) or any(last in nodes_of(c) for c in self.constraints):
            return nodes
        earlier = self.naming(self.mentions[last], range(last))
        if earlier is None:
            return nodes
        self.mentions.pop()
        self.in_sentence = [n for n in self.in_sentence if n != last]
        self.previous = (earlier,)
        return self.previous

    def place(self, run: Run, nodes: tuple[int, ...]) -> None:
        """The constraint of a new run's cue; the first rule that applies wins."""
        previous = self.previous
        self.constraints.extend(Before(self.opened[-1], n) for n in nodes if self.opened)
        self.opened = nodes if run.cue is Cue.SUBORDINATE_AFTER else ()  # "after Y, X"
        if self.waiting_anchor is not None:
            self.constraints.append(replace(self.waiting_anchor, nodes=nodes))
        elif run.first:
            self.constraints.extend(First(n) for n in nodes)
        elif run.cue in {Cue.BEFORE_PREVIOUS, Cue.AFTER_PREVIOUS} and previous:
            self.constraints.extend(Before(n, previous[0]) for n in nodes)
            if run.cue is Cue.AFTER_PREVIOUS:  # "X after Y": X stays the run referred back to
                nodes = previous
        elif run.cue is Cue.AFTER_SENTENCE:  # "X, but only after Y"
            self.constraints.extend(Before(n, m) for n in nodes for m in self.in_sentence)
        self.waiting_anchor = None
        self.in_sentence.extend(n for n in nodes if n not in self.in_sentence)
        for later in self.deferred:
            self.constraints.append(Anchored(later, nodes[-1]))
            self.in_sentence.extend(later)
            nodes = later
        self.deferred = []
        self.previous = nodes

    def new_nodes(self, run: Run) -> tuple[int, ...]:
        mentions = [m for group in run.targets for m in group]
        start = len(self.mentions)
        self.mentions.extend(mentions)
        nodes = tuple(range(start, len(self.mentions)))
        if run.choice is not None:  # "the sofa or the armchair, whichever is closer"
            choice: Choice = "any" if run.sentence in self.any_order else run.choice
            self.constraints.append(Unordered(nodes, choice))
        elif run.as_set or run.sentence in self.any_order:
            self.constraints.append(Unordered(nodes))
        return nodes

    def anchor(self, run: Run) -> int | None:
        """The target placed before that a run of one plain mention names again, if any."""
        mentions = [m for group in run.targets for m in group]
        if len(mentions) != 1:
            return None
        waiting = {n for group in self.deferred for n in group}
        placed = (n for n in range(len(self.mentions)) if n not in waiting)
        return self.naming(mentions[0], placed)

    def naming(self, mention: Mention, among: Iterable[int]) -> int | None:
        """The first of ``among`` that plain ``mention`` ("the sofa", not "a chair", not "the
        closest chair") names again."""
        if mention.quantity != "one" or mention.relation is not None:
            return None
        key = _identity(mention)
        return next((n for n in among if _identity(self.mentions[n]) == key), None)

    def steps(self) -> tuple[tuple[Step, ...], OrderContradiction | None]:
        """The steps, or the targets in the order said and how the cues contradict."""
        try:
            return solve(self.mentions, self.constraints), None
        except OrderConflict as conflict:
            return tuple(Step(targets=(m,)) for m in self.mentions), conflict.contradiction


_ANCHOR_CUES = frozenset(
    {Cue.SUBORDINATE_AFTER, Cue.SUBORDINATE_BEFORE, Cue.AFTER_SENTENCE, Cue.AFTER_PREVIOUS}
)


def _identity(mention: Mention) -> tuple[object, ...]:
    return (mention.head, tuple(sorted(mention.modifiers)), mention.room, mention.anaphoric)


class _ClauseParser:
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
            if token.cls in _SWITCHES:
                into = getattr(reading, _SWITCHES[token.cls])
                self.i += 1
            elif token.cls is T.PURPOSE or (
                token.text == "to" and self.purpose_follows(reading.targets)
            ):
                break  # "to watch TV", "so that you can check": a purpose, not a target
            elif token.cls in _NP_START:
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
            else:
                if token.cls in {T.VERB, T.PURPOSE_VERB} or token.text in ENGLISH.carrying_verbs:
                    self.verb = None if self.takes_the_robot() else token.text
                self.i += 1
        if self.verb in ENGLISH.carrying_verbs and not keep_headless:
            reading.targets = reading.carried_away()
        return reading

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
        if _a_detail(mention) and any(m.head and m not in reading.vague for m in into):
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
        if not head or any(t.cls is not T.UNKNOWN for t in head):
            return False
        back = start - 1
        while back > 0 and self.tokens[back].text in lexicon.CHORE_PARTICLES:
            back -= 1  # "iron out your route": the verb before the particle
        before = self.tokens[back] if back >= 0 else None
        first = self.tokens[start]
        if before is not None and before.text == "for":  # "check it for mould"
            return after_target or all(is_common_english_word(t.word) for t in head)
        chore = (
            before is not None
            and before.cls is T.PURPOSE_VERB
            or (before is not None and before.cls is T.VERB and before.text not in NAVIGATION_VERBS)
        )
        bare = first.cls is T.UNKNOWN and (
            before is None or before.cls not in {T.VERB, T.PREPOSITION, T.NEAR}
        )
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
        if not targets or before is None or before.cls not in NOUNISH | {T.ROOM}:
            return False  # only right after a target: "to" + unknown word elsewhere is a place
        if nxt.text == "make":
            return after is None or after.text not in {"sure", "your", "my", "way"}
        return nxt.cls is T.UNKNOWN and after is not None and after.cls not in {T.PUNCT}

    def noun_phrase(self, with_relations: bool = True) -> Mention | None:
        start = self.i
        w = _PhraseWords(self.tokens)
        while self.i < len(self.tokens):
            found = _PHRASE_MATCHER.first_match(w, self.tokens, self.i)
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
        if not head and not w.room_words and modifiers and w.determined and not w.pronoun:
            head = [modifiers.pop()]  # "the second floor": the last word is used as a noun
        number = w.room_number if w.room_number is not None else w.ordinal
        room = _room_ref(w.room_words, number)
        if w.ordinal is not None and not w.room_words and not head:
            return None
        relation: Relation | None = None
        other_rooms: list[RoomRef] = []
        not_rooms: list[RoomRef] = []
        not_modifiers: list[str] = []
        if with_relations:
            after = self.post_modifiers(room, w.superlative)
            rooms, relation = after.rooms, after.relation
            modifiers.extend(after.modifiers)
            not_rooms, not_modifiers = after.not_rooms, after.not_modifiers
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
        if w.plural and quantity == "one":
            quantity = "all"
        text = " ".join(t.text for t in self.tokens[start : self.i])
        return Mention(
            refines=w.pronoun and not head,
            text=text,
            head=tuple(head),
            modifiers=tuple(modifiers),
            room=room,
            other_rooms=tuple(other_rooms),
            not_rooms=tuple(not_rooms),
            not_modifiers=tuple(not_modifiers),
            relation=relation,
            quantity=quantity,
            count=w.count,
        )

    def post_modifiers(self, room: RoomRef | None, superlative: RelationKind | None) -> _After:
        """What follows a noun: rooms, a relation, "that is white", "that is not in the den",
        read by the rules of ``_QUALIFIER_RULES``."""
        after = _After(rooms=[room] if room is not None else [])
        if superlative:
            after.relation = Relation(kind=superlative)
        state = _Qualifiers(self, after)
        while not state.done and self.i < len(self.tokens):
            found = _QUALIFIER_MATCHER.first_match(state, self.tokens, self.i)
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
        if token.cls in _NP_START:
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
        anaphoric = False
        k = j
        while k < len(self.tokens):
            token = self.tokens[k]
            if token.cls in {T.DEFINITE, T.INDEFINITE} or token.text in {"same", "this", "that"}:
                if words or number is not None:
                    break  # "in bedroom 1 the dresser": the next phrase begins
                if token.text in {"that", "same", "this"}:
                    anaphoric = True
            elif token.cls is T.ORDINAL or token.cls is T.NUMBER and words:
                number = token.number
            elif token.cls is T.ALL and not words and number is None:
                pass  # "in both bedrooms", "in all the bathrooms": every room so named
            elif token.cls in {T.ROOM, T.ROOM_GENERIC}:
                words.append(token.word)
            elif token.cls is T.ANAPHOR and token.text == "there":
                return RoomRef(anaphoric=True), k + 1
            else:
                break
            k += 1
        if not words:
            return None
        nxt = self.tokens[k] if k < len(self.tokens) else None
        if nxt is not None and nxt.cls in {T.KIND, T.UNKNOWN}:
            return None  # "in the kitchen sink": a kind follows, this is not a room phrase
        if anaphoric and all(w in {"room", "area", "space"} for w in words):
            return RoomRef(anaphoric=True), k
        if (
            all(w in ENGLISH.room_generic for w in words)
            and nxt is not None
            and nxt.text in _CONTAINING
        ):
            found = self.containing_object(k + 1)
            if found is not None:
                return RoomRef(words=tuple(words), containing=found[0]), found[1]
        return RoomRef(words=tuple(words), number=number), k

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
    room_words: list[str] = field(default_factory=list)
    room_number: int | None = None
    ordinal: int | None = None
    superlative: RelationKind | None = None
    rank: int = 1
    head: list[str] = field(default_factory=list)
    plural: bool = False
    pronoun: bool = False
    determined: bool = False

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


def _modifier(w: _PhraseWords, i: int, end: int) -> None:
    w.modifiers.append(w.tokens[i].word)


def _room_word(w: _PhraseWords, i: int, end: int) -> None:
    while w.modifiers and ENGLISH.adjective_class(w.modifiers[-1]) is None:
        w.room_words.insert(0, w.modifiers.pop())  # "the kids room desk", "guest room"
    w.room_words.append(w.tokens[i].word)


def _head(w: _PhraseWords, i: int, end: int) -> None:
    token = w.tokens[i]
    w.head.extend(token.phrase or (token.word,))
    w.plural = token.plural


def _object_id(w: _PhraseWords, i: int, end: int) -> None:
    w.head = [w.tokens[i].text]


def _nothing(w: _PhraseWords, i: int, end: int) -> None:
    pass


_QUALIFIERS = (T.DEFINITE, T.NUMBER, T.NEAREST, T.FARTHEST, T.ADJECTIVE, T.ROOM, T.ROOM_GENERIC)

_PHRASE_RULES: tuple[Rule[_PhraseWords], ...] = (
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
    Rule("a room's number", (of(T.NUMBER),), _room_number, when=_PhraseWords.room_without_head),
    Rule(
        "a count",  # "two chairs", "3 red chairs"
        (of(T.NUMBER),),
        _count,
        ahead=(of(*NOUNISH, T.ADJECTIVE, T.ROOM),),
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
    Rule("superlative", (of(T.NEAREST, T.FARTHEST),), _superlative),
    Rule("adjective", (of(T.ADJECTIVE),), _modifier),
    Rule("room word", (of(T.ROOM, T.ROOM_GENERIC),), _room_word),  # "the kitchen sink"
    Rule("unit", (of(T.UNIT),), _nothing),  # "the 42 inch TV": the unit comes before its noun
    # the head
    Rule("kind", (of(T.KIND, T.UNKNOWN),), _head),
    Rule("object id", (of(T.OBJECT_ID),), _object_id, ends=True),
)
"""The words of a noun phrase up to its head, in the order they are tried; a token no rule
matches ends the phrase."""

_PHRASE_MATCHER = Matcher(_PHRASE_RULES)


@dataclass(slots=True)
class _Qualifiers:
    """The qualifiers read after a noun so far: the state the qualifier rules act on.

    An action may read a sub-phrase (a room, a reference) from the parser; when that fails the
    phrase ends where the rule began (``stop``)."""

    parser: _ClauseParser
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


def _linked_adjective(q: _Qualifiers, i: int, end: int) -> None:
    q.after.modifiers.append(q.parser.tokens[i].word)  # "the wardrobe that is white"


def _place_adverb(q: _Qualifiers, i: int, end: int) -> None:
    pass  # "the cooler down in the cellar", "up in the attic"


def _in_front_of(q: _Qualifiers, i: int, end: int) -> None:
    q.after.relation = q.parser.reference("near") or q.after.relation


def _room_after_preposition(q: _Qualifiers, i: int, end: int) -> None:
    parsed = q.parser.room_phrase(end)
    if parsed is None:
        q.stop(i)
        return
    q.after.rooms.append(parsed[0])
    q.parser.i = parsed[1]


def _there(q: _Qualifiers, i: int, end: int) -> None:
    q.after.rooms.append(RoomRef(anaphoric=True))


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
    if (nxt := parser.peek()) is not None and nxt.text in {"to", "by", "of"}:
        parser.i += 1
    parsed = parser.room_phrase(parser.i)
    if parsed is not None:  # "near the kitchen": a room, not a reference object
        q.after.rooms.append(parsed[0])
        parser.i = parsed[1]
        return
    q.after.relation = parser.reference("near", skip_preposition=False) or q.after.relation


def _with_values(q: _Qualifiers, i: int, end: int) -> None:
    tokens = q.parser.tokens
    j = end
    skip = {T.FILLER, T.PREPOSITION, T.INDEFINITE, T.UNIT}
    while j < len(tokens) and tokens[j].cls in skip:
        j += 1
    words = []  # "with capacity 8", "with 4 seats", "made of oak"
    while j < len(tokens) and tokens[j].cls in {T.ADJECTIVE, T.NUMBER, T.UNIT}:
        if tokens[j].cls is not T.UNIT:
            words.append(tokens[j].word)
        j += 1
    if not words:
        q.stop(i)
        return
    q.after.modifiers.extend(words)
    q.parser.i = j


_QUALIFIER_RULES: tuple[Rule[_Qualifiers], ...] = (
    Rule("not in the den, not white", (of(T.NEGATION),), _negated),
    Rule("that is, located", (Tok(texts=_LINKERS),), _linker),
    Rule(
        "an adjective after a linker",
        (of(T.ADJECTIVE),),
        _linked_adjective,
        when=lambda q: q.after_linker,
    ),
    Rule(
        "down in, up in",
        (Tok(texts=_PLACE_ADVERBS),),
        _place_adverb,
        when=_Qualifiers.room_follows_adverb,
    ),
    Rule(
        "in front of",
        (words("in", T.PREPOSITION), words("front"), words("of")),
        _in_front_of,
        when=_Qualifiers.no_room_after_in,
    ),
    Rule(
        "a room after in or of",
        (Tok(texts=ROOM_PREPOSITIONS | {"of"}, classes=frozenset({T.PREPOSITION})),),
        _room_after_preposition,
    ),
    Rule("there", (words("there", T.ANAPHOR),), _there),
    Rule(
        "a room that ends the phrase",
        (of(T.ROOM),),
        _room_at_end,
        when=lambda q: not q.after.rooms,
    ),
    Rule("closest to, farthest from", (of(T.NEAREST, T.FARTHEST),), _superlative_after),
    Rule(
        "the reference of a relation",
        (words("to from"),),
        _reference,
        when=_Qualifiers.relation_pending,
    ),
    Rule("next to, near", (of(T.NEAR),), _near),
    Rule("with, made of", (words("with made"),), _with_values),
)
"""What may follow a noun, in the order tried; a token no rule takes ends the phrase."""

_QUALIFIER_MATCHER = Matcher(_QUALIFIER_RULES)


def _forget(runs: list[Run], mention: Mention) -> None:
    """Remove an earlier mention naming the same target (it is being moved)."""
    key = _identity(mention)
    for run in runs:
        run.targets = [[m for m in group if _identity(m) != key] for group in run.targets]
        run.targets = [group for group in run.targets if group]
    runs[:] = [run for run in runs if run.targets]


def _room_alone(group: list[Mention]) -> bool:
    return len(group) == 1 and group[0].names_room_only


def _another(mention: Mention, detail: Mention) -> Mention:
    """ "Then the one in the sunroom": another object of the kind just named."""
    return replace(
        mention,
        text=detail.text,
        room=detail.room,
        relation=detail.relation,
        modifiers=detail.modifiers,
        quantity="one",
        count=None,
    )


def _corrected(mention: Mention, detail: Mention) -> Mention:
    """The mention with what the correction names put in place of what it said before."""
    return replace(
        mention,
        text=detail.text,
        room=detail.room or mention.room,
        relation=detail.relation or mention.relation,
        modifiers=detail.modifiers or mention.modifiers,
    )


def _refine(mention: Mention, detail: Mention) -> Mention:
    """Add the qualifiers of "the one in bedroom 2" to the mention it follows."""
    return replace(
        mention,
        room=detail.room or mention.room,
        relation=detail.relation or mention.relation,
        modifiers=mention.modifiers + detail.modifiers,
    )


def _room_ref(words: list[str], number: int | None) -> RoomRef | None:
    if not words:
        return None
    return RoomRef(words=tuple(words), number=number)


def _is_target(mention: Mention) -> bool:
    described = mention.refines and bool(mention.modifiers or mention.relation)  # "the white one"
    return bool(mention.head) or mention.room is not None or mention.anaphoric or described
