"""The deterministic parser: instruction text -> ordered steps of target mentions.

Two stages. Clauses are cut at punctuation, conjunctions and ordering cues, each remembering how
it is ordered against its neighbours (then / before / after / first / no cue). Inside a clause,
noun phrases become mentions with their head, modifiers, room qualifier and spatial relation.
Targets are visited in the order given, moved by the cues; a list marked as having no order
("in any order", "whichever is closer first", "A and B first") becomes one step, visited
nearest-first, and so does every plural ("all the windows").
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import Enum

from trustnav.language import lexicon
from trustnav.language.discourse import (
    is_statement,
    opens_with_request_verb,
    predicate_start,
    read_discourse,
)
from trustnav.language.lexicon import NAVIGATION_VERBS, ROBOT_WORDS, ROOM_PREPOSITIONS
from trustnav.language.model import (
    Choice,
    Mention,
    ParsedInstruction,
    Quantity,
    Relation,
    RoomRef,
    Step,
)
from trustnav.language.text import ARROWS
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

    def steps(self, any_order: set[int]) -> list[Step]:
        mentions = tuple(m for group in self.targets for m in group)
        if self.choice is not None:  # "the sofa or the armchair, whichever is closer"
            choice = "any" if self.sentence in any_order else self.choice
            return [Step(targets=mentions, choice=choice)]
        if self.as_set or self.sentence in any_order:
            return [Step(targets=mentions)]
        return [Step(targets=(m,)) for m in mentions]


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


def _qualify_previous(reading: ClauseReading, runs: list[Run], read: Linearised) -> None:
    """ "the plants, except the one in the hall", "all the mirrors but skip the one in the
    hall": a qualifier the previous target must not have."""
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
        group[index] = target.model_copy(
            update={
                "not_rooms": target.not_rooms + ((negated.room,) if negated.room else ()),
                "not_modifiers": target.not_modifiers + negated.modifiers,
            }
        )
        for said in (reading.excluded, read.excluded, reading.skipped, read.skipped):
            if negated in said:
                said.remove(negated)


def _without_skipped(steps: list[Step], skipped: list[Mention]) -> list[Step]:
    """Drop the targets a person said to skip ("the oven, the sink... skip the oven")."""
    if not skipped:
        return steps  # the steps are frozen: nothing to copy
    keys = {_identity(m) for m in skipped}
    return [
        step.model_copy(
            update={"targets": tuple(m for m in step.targets if _identity(m) not in keys)}
        )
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
                mention = previous.model_copy(update={"room": mention.room, "text": mention.text})
                listed = not {"one", "ones"} & set(mention.text.split())  # not "the one in C"
                if listed and not targets and distributed:  # one set: "all the lamps in A and B"
                    last = distributed.pop()
                    targets = list(last.targets)
            targets.append(mention)
            previous = mention
        unchanged = len(targets) == len(step.targets) and all(
            a is b for a, b in zip(targets, step.targets, strict=True)
        )
        distributed.append(
            step if unchanged else step.model_copy(update={"targets": tuple(targets)})
        )
    return distributed


def _placed_mention(mention: Mention, room: RoomRef | None) -> Mention:
    return (
        mention if mention.room or mention.anaphoric else mention.model_copy(update={"room": room})
    )


def _placed(step: Step, room: RoomRef | None) -> Step:
    return step.model_copy(
        update={"targets": tuple(_placed_mention(m, room) for m in step.targets)}
    )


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
    tokens, any_order = _drop_order_phrases(discourse.tokens)
    clauses = _split_clauses(tokens)
    read = _linearise(clauses, any_order)
    steps = _distribute_rooms(_without_skipped(read.steps, read.skipped))
    if discourse.taken_back and not any(step.targets for step in steps):  # "Forget it, I'll
        return ParsedInstruction(cancelled_by=discourse.taken_back, notes=tuple(notes))  # do it"
    return ParsedInstruction(
        steps=tuple(step for step in steps if step.targets),
        excluded=tuple(read.excluded)
        + tuple(m for m in read.skipped if not _names_a_target(m, read.steps)),
        avoided=tuple(read.avoided),
        notes=tuple(notes),
    )


def parse_fragment(text: str, vocabulary: Vocabulary) -> Mention | None:
    """The first mention in a short answer such as "the one in the kitchen" or "the red one"."""
    tokens, _ = tokenize(text, vocabulary)
    targets = _ClauseParser(tokens).parse(keep_headless=True).targets
    return targets[0] if targets else None


def _drop_order_phrases(tokens: list[Token]) -> tuple[list[Token], set[int]]:
    """Remove "in any order", "whichever is closer first"; return the sentences they mark."""
    kept: list[Token] = []
    any_order: set[int] = set()
    sentence = 0
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token.cls is T.PUNCT and token.text in ".!?;":
            sentence += 1
        if token.text == "whichever" and i + 1 < len(tokens) and tokens[i + 1].cls is T.KIND:
            # "whichever sink is closer": the nearest sink
            kept.append(Token(text="nearest", word="nearest", cls=T.NEAREST))
            kept.append(tokens[i + 1])
            i += 2
            while i < len(tokens) and tokens[i].text in _COMPARING:
                i += 1
            continue
        if token.text == "whichever":
            any_order.add(sentence)
            j = i + 1
            while j < len(tokens) and tokens[j].cls is not T.PUNCT and tokens[j].cls is not T.FIRST:
                j += 1
            i = j + 1 if j < len(tokens) and tokens[j].cls is T.FIRST else j
            continue
        if token.text in {"order", "sequence"} and token.cls is not T.PURPOSE:
            window = [t.text for t in kept[-3:]]
            if any(w in _ANY_ORDER_TRIGGERS for w in window):
                any_order.add(sentence)
            while kept and kept[-1].text in _ANY_ORDER_TRIGGERS | _AS_WRITTEN_TRIGGERS | {
                "in",
                "the",
                "no",
                "an",
                "a",
                "of",
            }:
                kept.pop()
            i += 1
            continue
        kept.append(token)
        i += 1
    return kept, any_order


def _split_clauses(tokens: list[Token]) -> list[Clause]:
    clauses: list[Clause] = []
    sentence = 0
    current = Clause(Cue.NONE, sentence)

    def has_content(clause: Clause) -> bool:
        return any(t.cls in _NP_START or t.cls is T.ANAPHOR for t in clause.tokens)

    def close(next_cue: Cue) -> None:
        nonlocal current
        if current.tokens or current.first:
            clauses.append(current)
            current = Clause(next_cue, sentence)
        elif next_cue is not Cue.NONE and (
            current.cue in {Cue.NONE, Cue.CONTRAST} or current.cue is Cue.SEQUENCE
        ):
            current.cue = next_cue  # ". But before that, ...": the specific cue wins

    i = 0
    purpose = False  # inside "so that you can check the cushions": skipped to the next break
    while i < len(tokens):
        token = tokens[i]
        following = tokens[i + 1] if i + 1 < len(tokens) else None
        cls = token.cls
        if cls is T.PURPOSE or _purpose_opens(
            token, following, has_content(current) or bool(clauses)
        ):
            purpose = True  # "so that you can ...", "to make grandad a cuppa"
        if purpose:
            if not (cls is T.PUNCT and token.text not in "()" or cls in _PURPOSE_ENDS):
                i += 1
                continue
            purpose = False
        said = _correction_length(tokens, i)
        if said and (clauses or current.tokens):
            if has_content(current):
                close(Cue.NONE)  # "the chair no the sofa": no comma needed
            current.correction = True  # "the chair, no sorry, the recliner"
            i += said
            if (
                i + 1 < len(tokens)
                and tokens[i].text == "make"
                and tokens[i + 1].text in {"it", "that"}
            ):
                i += 2  # "actually make it the microwave"
            continue
        if cls is T.PUNCT:
            if token.text in ".!?;":
                sentence += 1
                close(Cue.SEQUENCE)
                current.sentence = sentence
            elif token.text in ",:":
                close(Cue.NONE)
                current.opens_main = True
                current.after_colon = token.text == ":"
            elif token.text in ARROWS:
                close(Cue.SEQUENCE)
        elif cls is T.CONJUNCTION:
            close(Cue.ALTERNATIVE if token.text == "or" else Cue.NONE)
        elif token.text == "either":
            current.either = True
        elif token.text == "last" and (
            following is None
            or following.cls
            in {T.PUNCT, T.CONJUNCTION, T.BUT, T.SEQUENCE, T.FIRST, T.BEFORE, T.AFTER}
        ):
            current.last = True  # "go to the bathtub last"
        elif cls is T.SEQUENCE:
            close(Cue.SEQUENCE)
        elif cls is T.FIRST:
            current.first = True
            if has_content(current):
                current.first_after_content = True
                close(Cue.NONE)
        elif cls is T.BUT:
            close(Cue.CONTRAST)
        elif cls is T.BEFORE:
            j = i + 1  # "before that", "before doing that", "before you do that"
            while j < len(tokens) and tokens[j].cls in {T.FILLER, T.VERB, T.PRONOUN}:
                j += 1
            if (
                j < len(tokens)
                and tokens[j].text in {"that", "this", "then", "it", "so"}
                and (
                    j + 1 == len(tokens)
                    or tokens[j + 1].cls not in _NAMING  # "go to X before that chair" names a chair
                    or not has_content(current)  # "..., but before that coffee table"
                )
            ):
                i = j
                close(Cue.BEFORE_PREVIOUS)
            elif has_content(current):
                close(Cue.SEQUENCE)
            else:
                close(Cue.SUBORDINATE_BEFORE)
        elif cls in {T.AFTER, T.ONCE}:
            if following is not None and following.text in {"that", "this", "which", "it", "then"}:
                i += 1
                close(Cue.SEQUENCE)
            elif has_content(current):
                close(Cue.AFTER_PREVIOUS)
            elif any(c.sentence == sentence for c in clauses):
                close(Cue.AFTER_SENTENCE)  # "X, but only after Y": Y before all of X
            else:
                close(Cue.SUBORDINATE_AFTER)
        elif token.text in _END_VERBS and following is not None and following.text in _END_LINKS:
            close(Cue.SEQUENCE)  # "and finish at the toilet": the last step
            i += 1
        elif token.text in _START_VERBS and following is not None and following.text in _END_LINKS:
            close(Cue.NONE)
            current.first = True  # "start with the sofa"
            i += 1
        elif cls in {T.VERB, T.PURPOSE_VERB} and has_content(current) and not _after_to(current):
            close(Cue.NONE)
            current.opens_main = True
            current.tokens.append(token)
        else:
            current.tokens.append(token)
        i += 1
    close(Cue.NONE)
    return clauses


def _not_a_choice(clause: Clause) -> bool:
    return clause.cue is not Cue.ALTERNATIVE


def _nearest_will_do(mention: Mention) -> Mention:
    """ "either freezer": any one of them, so the nearest."""
    if mention.quantity != "one" or mention.anaphoric:
        return mention
    return mention.model_copy(update={"quantity": "any"})


def _stated_things(tokens: list[Token], opens_sentence: bool) -> tuple[list[Mention], bool]:
    """What a statement or question names: its subject apart from what is said about it, and
    the known things in preference to the words no home has ("my glasses | might be on the
    red chair": the red chair)."""
    if tokens and tokens[0].text in lexicon.QUESTION_OPENERS:
        tokens = tokens[1:]
    asks_which = bool(tokens) and tokens[0].text in lexicon.WHICH_WORDS  # "which bed is
    cut = None if asks_which else predicate_start(tokens, opens_sentence)  # closest to ..."
    parts = [tokens] if cut is None else [tokens[:cut], tokens[cut + 1 :]]
    readings = [_ClauseParser(part).parse() for part in parts if part]
    known = [m for r in readings for m in r.placed_targets() if m.head]
    if known:
        return known, True
    return [m for r in readings for m in r.targets if m.head], False


def _stated_referent(mention: Mention, stated: list[Mention]) -> Mention:
    """ "it" / "in there" right after a statement: the thing, or the room, it named ("the
    plumber is coming about the sink in bathroom 2, so check the toilet in there")."""
    if not stated:
        return mention
    if mention.anaphoric:
        return stated[-1]
    if mention.room is not None and mention.room.anaphoric:
        room = next((m.room for m in reversed(stated) if m.room and not m.room.anaphoric), None)
        if room is not None:
            return mention.model_copy(update={"room": room})
    return mention


def _purpose_opens(token: Token, following: Token | None, after_content: bool) -> bool:
    """ "to" and a verb of doing after a target: why, not where ("the kettle to make tea")."""
    return (
        after_content
        and token.text == "to"
        and following is not None
        and (following.cls in _VERB_LIKE or following.text in lexicon.VERBS_OF_DOING)
    )


_VERB_LIKE = frozenset({T.PURPOSE_VERB, T.UNKNOWN, T.FILLER})
"""After "to", what is not a place: "to clear the air", "to descale it"."""


def _asks(tokens: list[Token]) -> bool:
    """A request for a look with no object of its own ("go and see", "could you check?");
    "don't worry about that" asks for nothing."""
    return any(t.text in lexicon.LOOKING_VERBS for t in tokens) and not any(
        t.cls is T.NEGATION for t in tokens
    )


def _correction_length(tokens: list[Token], i: int) -> int:
    """How many words at ``i`` take back the target just named: a phrase of the table ("I
    mean", "not that one"), or one word of correction; 0 if none does."""
    for phrase in lexicon.CORRECTION_PHRASES:
        if tuple(t.text for t in tokens[i : i + len(phrase)]) == phrase:
            return len(phrase)
    following = tokens[i + 1] if i + 1 < len(tokens) else None
    return 1 if _corrects(tokens[i], following) else 0


def _corrects(token: Token, following: Token | None) -> bool:
    """ "no", "sorry", "I mean": the person takes back the target just named ("no red chair" aside)."""
    if token.text not in _CORRECTIONS:
        return False
    return not (token.text == "no" and following is not None and following.cls is T.ADJECTIVE)


def _after_to(clause: Clause) -> bool:
    return bool(clause.tokens) and clause.tokens[-1].text == "to"


def _linearise(clauses: list[Clause], any_order: set[int]) -> Linearised:
    """Order the clauses' targets into steps according to the cues."""
    runs: list[Run] = []
    read = Linearised()
    carried, carried_first, correcting = Cue.NONE, False, False
    stating = False  # inside a statement ("I'm out of milk and eggs"): no targets
    stated: list[Mention] = []  # what statements named: "I think the kettle is ..., check it"
    stated_known = False  # whether that is a thing this home has
    sentence = -1
    for clause in clauses:
        opens_sentence, sentence = clause.sentence != sentence, clause.sentence
        reading = _ClauseParser(clause.tokens).parse()
        read.excluded.extend(reading.excluded)
        read.avoided.extend(reading.avoided)
        read.skipped.extend(reading.skipped)
        _qualify_previous(reading, runs, read)
        stating = is_statement(clause.tokens, opens_sentence) or (
            stating and clause.cue is Cue.NONE and not opens_with_request_verb(clause.tokens)
        )
        if stating:  # a statement names no target, but "it" may refer to what it names
            things, known = _stated_things(clause.tokens, opens_sentence)
            if things and (known or not stated_known):  # "the stove is | making a noise"
                stated, stated_known = things, known
        targets = (
            []
            if stating
            else [
                _stated_referent(m, stated) if not runs and i == 0 else m
                for i, m in enumerate(reading.targets)
            ]
        )
        if not targets and not stating and stated and not runs and _asks(clause.tokens):
            targets = list(stated)  # "is the back door locked? go and see": the back door
        if clause.either and _not_a_choice(clause) and len(targets) == 1:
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
            targets = [
                t if t.room or t.anaphoric else t.model_copy(update={"room": room}) for t in targets
            ]
        if targets[0].refines and runs and runs[-1].targets and not correcting:
            previous = runs[-1].targets[-1][-1]
            if cue is Cue.NONE and clause.opens_main and len(targets) == 1 and previous.head:
                runs[-1].targets[-1][-1] = _refine(previous, targets[0])
                continue  # "the bed, the one in bedroom 2": says more about the bed
            targets = [_another(previous, targets[0])] + targets[
                1:
            ]  # "then the one in the sunroom"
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
    read.steps = _place(runs, any_order)
    return read


def _place(runs: list[Run], any_order: set[int]) -> list[Step]:
    """Put each run's steps where its cue says, relative to the runs before it.

    A run that only names a target already placed is an anchor, not a new visit: "after the
    bathtub, the towel rack" puts the towel rack right after the bathtub; "the fridge last"
    moves the fridge to the end.
    """
    blocks: list[list[Step]] = []
    deferred: list[list[Step]] = []
    final: list[list[Step]] = []  # "last": after everything else
    last: int | None = None
    front = 0  # blocks moved to the front by "first"
    sentence, sentence_start = -1, 0
    anchor_after: int | None = None
    anchor_before: int | None = None
    for run in runs:
        if run.sentence != sentence:
            sentence, sentence_start = run.sentence, len(blocks)
        block = run.steps(any_order)
        cue = run.cue
        anchor = _anchor(block, blocks + final)
        if anchor is not None and (run.last or cue in _ANCHOR_CUES):
            if anchor < len(blocks) and len(blocks[anchor]) > 1:  # free the named step
                pieces = [[step] for step in blocks[anchor]]
                blocks[anchor : anchor + 1] = pieces
                last = None if last is None else last + (len(pieces) - 1 if last > anchor else 0)
                anchor = _anchor(block, blocks)
            if anchor is None or anchor >= len(blocks):  # named last already
                continue
            if run.last:
                final.append(blocks.pop(anchor))
                last = None if not blocks else min(last or 0, len(blocks) - 1)
            elif cue is Cue.AFTER_PREVIOUS and last is not None and last != anchor:
                moved = blocks.pop(last)
                anchor = anchor - 1 if last < anchor else anchor
                blocks.insert(anchor + 1, moved)
                last = anchor + 1
            elif cue is Cue.SUBORDINATE_BEFORE:
                anchor_before = anchor
            else:
                anchor_after = anchor
            continue
        if run.last:
            final.append(block)
            continue
        if cue is Cue.SUBORDINATE_BEFORE:
            deferred.append(block)
            continue
        if anchor_after is not None:
            blocks.insert(anchor_after + 1, block)
            last = anchor_after + 1
        elif anchor_before is not None:
            blocks.insert(anchor_before, block)
            last = anchor_before
        elif run.first:
            blocks.insert(front, block)
            last, front = front, front + 1
        elif cue is Cue.BEFORE_PREVIOUS and last is not None:
            blocks.insert(last, block)
        elif cue is Cue.AFTER_PREVIOUS and last is not None:
            blocks.insert(last, block)
            last += 1
        elif cue is Cue.AFTER_SENTENCE:
            blocks.insert(sentence_start, block)
            last = sentence_start
        else:
            blocks.append(block)
            last = len(blocks) - 1
        anchor_after = anchor_before = None
        for later in deferred:
            blocks.insert(last + 1, later)
            last += 1
        deferred = []
    blocks.extend(deferred)
    blocks.extend(final)
    return [step for block in blocks for step in block]


_ANCHOR_CUES = frozenset(
    {Cue.SUBORDINATE_AFTER, Cue.SUBORDINATE_BEFORE, Cue.AFTER_SENTENCE, Cue.AFTER_PREVIOUS}
)


def _anchor(block: list[Step], blocks: list[list[Step]]) -> int | None:
    """The index of the placed block that ``block`` (one plain mention) names again, if any."""
    mentions = [m for step in block for m in step.targets]
    if len(mentions) != 1 or mentions[0].quantity != "one" or mentions[0].relation is not None:
        return None
    key = _identity(mentions[0])
    for index, placed in enumerate(blocks):
        if any(_identity(m) == key for step in placed for m in step.targets):
            return index
    return None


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
                    if keep_headless or not self.names_no_thing(start):  # "except that one"
                        self.place(mention, start, into, reading)  # is asked about
            elif token.cls is T.ANAPHOR and token.text in {"it", "them"}:
                self.i += 1
                into.append(Mention(text=token.text, anaphoric=True))
            else:
                if token.cls in {T.VERB, T.PURPOSE_VERB} or token.text in lexicon.CARRYING_VERBS:
                    self.verb = token.text
                self.i += 1
        if self.verb in lexicon.CARRYING_VERBS and not keep_headless:
            reading.targets = reading.carried_away()
        return reading

    def place(
        self, mention: Mention, start: int, into: list[Mention], reading: ClauseReading
    ) -> None:
        """Add a mention; note whether its kind is a word no home has, and where it is."""
        unknown = {
            w
            for t in self.tokens[start : self.i]
            if t.cls is T.UNKNOWN or t.absent
            for w in t.word.split()
        }
        before = self.tokens[start - 1] if start > 0 else None
        if (
            before is not None
            and into
            and into[-1].head
            and into[-1].head[-1] in lexicon.PARTS_OF_THINGS
            and mention.head
            and (before.text == "of" or before.text in {"in", "on"} and into[-1] in reading.vague)
        ):
            into[-1] = mention  # "the drawers of the oak desk", "the taps in the bathtub"
            return
        either = (before is not None and before.text == "either") or self.tokens[
            start
        ].text == "either"
        span = self.tokens[start : self.i]
        if mention.room is not None and any(t.cls is T.ALL for t in span[1:]):
            mention = mention.model_copy(update={"quantity": "all"})  # "the lamp in each bedroom"
        if either and mention.quantity == "one":
            mention = mention.model_copy(update={"quantity": "any"})  # "either freezer"
        if not unknown & set(mention.head):
            into.append(mention)
            return
        reference = mention.relation.reference if mention.relation else None
        place = None
        if reference is not None and reference.head and unknown <= set(mention.head):
            place = reference.model_copy(update={"room": reference.room or mention.room})
        if place is not None and mention.head[-1] in lexicon.PARTS_OF_THINGS:
            into.append(place)  # "run the taps in the bathtub": go to the bathtub
            return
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
            return linker.text in lexicon.AUXILIARIES  # "the stove should be hoovered"
        if before is None or before.text not in lexicon.PREDICATE_STARTS:
            return False
        return linker is None or linker.text not in _LINKERS

    def names_no_thing(self, start: int) -> bool:
        """Words that are English but no household thing, where no object is asked for: at the
        head of a clause with no article ("Evening check."), or as what a chore is done to
        ("change the sheets"). A thing nobody has heard of is still a hallucination."""
        head = [t for t in self.tokens[start : self.i] if t.cls in NOUNISH]
        if not head or any(t.cls is not T.UNKNOWN for t in head):
            return False
        back = start - 1
        while back > 0 and self.tokens[back].text in lexicon.CHORE_PARTICLES:
            back -= 1  # "iron out your route": the verb before the particle
        before = self.tokens[back] if back >= 0 else None
        first = self.tokens[start]
        if before is not None and before.text == "for":
            return all(is_common_english_word(t.word) for t in head)  # "check it for mould"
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
        quantity: Quantity = "one"
        count: int | None = None
        modifiers: list[str] = []
        room_words: list[str] = []
        room_number: int | None = None
        ordinal: int | None = None
        superlative: str | None = None
        rank = 1
        head: list[str] = []
        plural = False
        pronoun = False
        determined = False
        while (token := self.peek()) is not None:
            cls = token.cls
            if cls is T.DEFINITE:
                if head or room_words:
                    break
                determined = True
            elif cls is T.INDEFINITE:
                quantity = "any"
                determined = True
            elif cls is T.ALL:
                quantity = "all"
                if token.text == "both":
                    count = 2
            elif cls is T.NUMBER:
                nxt = self.peek(1)
                if head:
                    break  # "1) kettle 2) microwave": the next item's number
                if token.text == "one" and nxt is not None and nxt.text == "of":
                    quantity = "any"
                    self.i += 1
                elif room_words and not head:
                    room_number = token.number
                elif nxt is not None and nxt.cls in NOUNISH | {T.ADJECTIVE, T.ROOM}:
                    count = token.number
                elif token.text == "one":  # "the one in the kitchen": a pronoun
                    pronoun = True
                else:
                    break
            elif cls is T.ORDINAL:
                ordinal = token.number
            elif cls in {T.NEAREST, T.FARTHEST}:
                if head:
                    break
                superlative = "nearest" if cls is T.NEAREST else "farthest"
                rank, ordinal = ordinal or 1, None  # "the second closest chair"
            elif cls is T.ADJECTIVE:
                if head:
                    break
                modifiers.append(token.word)
            elif cls in {T.ROOM, T.ROOM_GENERIC}:
                if head:
                    break
                while modifiers and lexicon.adjective_class(modifiers[-1]) is None:
                    room_words.insert(0, modifiers.pop())  # "the kids room desk", "guest room"
                room_words.append(token.word)
            elif cls in {T.KIND, T.UNKNOWN}:
                head.extend(token.phrase or (token.word,))
                plural = token.plural
            elif cls is T.OBJECT_ID:
                if head or room_words:
                    break
                head = [token.text]
                self.i += 1
                break
            elif cls is T.UNIT:
                if head:
                    break  # a unit comes before its noun: "the 42 inch TV"
            elif cls is T.PRONOUN and token.text in {"one", "ones"}:
                plural = token.text == "ones"
                pronoun = True
            else:
                break
            self.i += 1
        if self.i == start:
            self.i += 1
            return None
        if not head and not room_words and modifiers and determined and not pronoun:
            head = [modifiers.pop()]  # "the second floor": the last word is used as a noun
        room = _room_ref(room_words, room_number if room_number is not None else ordinal)
        if ordinal is not None and not room_words and not head:
            return None
        relation: Relation | None = None
        other_rooms: list[RoomRef] = []
        not_rooms: list[RoomRef] = []
        not_modifiers: list[str] = []
        if with_relations:
            after = self.post_modifiers(room, superlative)
            rooms, relation = after.rooms, after.relation
            modifiers.extend(after.modifiers)
            not_rooms, not_modifiers = after.not_rooms, after.not_modifiers
            if not head and room is not None and len(rooms) > 1:
                # "the sauna in the kitchen": a room word used for a thing inside a room
                head = [w for w in room.words if w not in lexicon.ROOM_GENERIC]
                rooms = rooms[1:]
            room = rooms[0] if rooms else None
            other_rooms = rooms[1:]  # "the garage freezer in the kitchen": both must hold
        elif superlative:
            relation = Relation(kind=superlative)
        if relation is not None and rank > 1 and relation.kind != "near":
            relation = relation.model_copy(update={"rank": rank})
        if plural and quantity == "one":
            quantity = "all"
        text = " ".join(t.text for t in self.tokens[start : self.i])
        return Mention(
            refines=pronoun and not head,
            text=text,
            head=tuple(head),
            modifiers=tuple(modifiers),
            room=room,
            other_rooms=tuple(other_rooms),
            not_rooms=tuple(not_rooms),
            not_modifiers=tuple(not_modifiers),
            relation=relation,
            quantity=quantity,
            count=count,
        )

    def post_modifiers(self, room: RoomRef | None, superlative: str | None) -> _After:
        """What follows a noun: rooms, a relation, "that is white", "that is not in the den"."""
        after = _After(rooms=[room] if room is not None else [])
        if superlative:
            after.relation = Relation(kind=superlative)
        modifiers = after.modifiers
        after_linker = False
        while (token := self.peek()) is not None:
            relation = after.relation
            if token.cls is T.NEGATION and self.negated_qualifier(after):
                continue
            if token.text in _LINKERS:
                self.i += 1  # "the sofa (that is) located in the living room"
                after_linker = True
                continue
            if token.cls is T.ADJECTIVE and after_linker:  # "the wardrobe that is white"
                modifiers.append(token.word)
                self.i += 1
                continue
            if token.text in _PLACE_ADVERBS and self.room_follows(self.i + 1):
                self.i += 1  # "the cooler down in the cellar", "up in the attic"
                continue
            if token.cls is T.PREPOSITION and token.text in ROOM_PREPOSITIONS | {"of"}:
                parsed = self.room_phrase(self.i + 1)
                if parsed is None:
                    if token.text == "in" and self._front_of():
                        self.i += 3
                        after.relation = self.reference("near") or relation
                        continue
                    break
                after.rooms.append(parsed[0])
                self.i = parsed[1]
            elif token.cls is T.ANAPHOR and token.text == "there":
                after.rooms.append(RoomRef(anaphoric=True))
                self.i += 1
            elif token.cls is T.ROOM and not after.rooms and (parsed := self.room_phrase(self.i)):
                if parsed[1] < len(self.tokens):
                    break  # only a room that ends the phrase: "bed (bedroom 2)", "sink bathroom"
                after.rooms.append(parsed[0])
                self.i = parsed[1]
            elif token.cls in {T.NEAREST, T.FARTHEST}:
                self.i += 1
                kind = "nearest" if token.cls is T.NEAREST else "farthest"
                after.relation = self.reference(kind) or Relation(kind=kind)
            elif (
                relation is not None
                and relation.reference is None
                and not relation.reference_is_previous
                and token.text in {"to", "from"}
            ):
                found = self.reference(relation.kind)
                if found is None:
                    break
                after.relation = found
            elif token.cls is T.NEAR:
                self.i += 1
                if (nxt := self.peek()) is not None and nxt.text in {"to", "by", "of"}:
                    self.i += 1
                parsed = self.room_phrase(self.i)
                if parsed is not None:
                    after.rooms.append(parsed[0])
                    self.i = parsed[1]
                    continue
                after.relation = self.reference("near", skip_preposition=False) or relation
            elif token.text in {"with", "made"}:
                j = self.i + 1
                skip = {T.FILLER, T.PREPOSITION, T.INDEFINITE, T.UNIT}
                while j < len(self.tokens) and self.tokens[j].cls in skip:
                    j += 1
                words = []  # "with capacity 8", "with 4 seats", "made of oak"
                while j < len(self.tokens) and self.tokens[j].cls in {
                    T.ADJECTIVE,
                    T.NUMBER,
                    T.UNIT,
                }:
                    if self.tokens[j].cls is not T.UNIT:
                        words.append(self.tokens[j].word)
                    j += 1
                if not words:
                    break
                modifiers.extend(words)
                self.i = j
            else:
                break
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

    def reference(self, kind: str, skip_preposition: bool = True) -> Relation | None:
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
                        mention = mention.model_copy(update={"room": parsed[0]})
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
            all(w in lexicon.ROOM_GENERIC for w in words)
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
    return mention.model_copy(
        update={
            "text": detail.text,
            "room": detail.room,
            "relation": detail.relation,
            "modifiers": detail.modifiers,
            "quantity": "one",
            "count": None,
        }
    )


def _corrected(mention: Mention, detail: Mention) -> Mention:
    """The mention with what the correction names put in place of what it said before."""
    return mention.model_copy(
        update={
            "text": detail.text,
            "room": detail.room or mention.room,
            "relation": detail.relation or mention.relation,
            "modifiers": detail.modifiers or mention.modifiers,
        }
    )


def _refine(mention: Mention, detail: Mention) -> Mention:
    """Add the qualifiers of "the one in bedroom 2" to the mention it follows."""
    return mention.model_copy(
        update={
            "room": detail.room or mention.room,
            "relation": detail.relation or mention.relation,
            "modifiers": mention.modifiers + detail.modifiers,
        }
    )


def _room_ref(words: list[str], number: int | None) -> RoomRef | None:
    if not words:
        return None
    return RoomRef(words=tuple(words), number=number)


def _is_target(mention: Mention) -> bool:
    described = mention.refines and bool(mention.modifiers or mention.relation)  # "the white one"
    return bool(mention.head) or mention.room is not None or mention.anaphoric or described
