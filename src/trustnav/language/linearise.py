"""From clauses to ordered steps: each clause's mentions read by what the person wants done
with them (targets, statements, corrections, exclusions), and the ordering cues read into
constraints for the solver."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from enum import Enum

from trustnav.language import lexicon
from trustnav.language.clauses import Clause, Cue
from trustnav.language.discourse import (
    is_aside,
    is_statement,
    opens_with_request_verb,
    predicate_start,
    statement_opener,
)
from trustnav.language.lexicon import ENGLISH
from trustnav.language.model import (
    Choice,
    Mention,
    OrderContradiction,
    RoomRef,
    Step,
)
from trustnav.language.noun_phrases import ClauseParser, ClauseReading, names_a_detail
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
from trustnav.language.text import singular
from trustnav.language.tokens import VERBS, T, Token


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


class Exclusion(Enum):
    """How a clause ruled things out, which says whether a list after it goes on doing so."""

    SKIP = "skip"  # "skip the sofa, the lamp and the rug": each is skipped
    EXCEPT = "except"  # "every mirror except the round one and the square one"
    NOT = "not"  # "not red, white or black" goes on; "not the kitchen one, the one in the
    # utility" names the one meant
    AVOID = "avoid"  # "stay out of bedroom 1 and bedroom 2": each is kept clear of


def _exclusion_of(tokens: list[Token]) -> Exclusion | None:
    if any(t.cls is T.SKIP for t in tokens):
        return Exclusion.SKIP
    if any(t.cls is T.AVOID for t in tokens):
        return Exclusion.AVOID
    if any(t.cls is T.NEGATION and t.text in ENGLISH.exception_words for t in tokens):
        return Exclusion.EXCEPT
    return Exclusion.NOT if any(t.cls is T.NEGATION for t in tokens) else None


def _goes_on_excluding(clause: Clause, reading: ClauseReading, excluding: Exclusion) -> bool:
    """A list after an exclusion goes on ruling out: joined by "and", "or" or a comma, with no
    verb of its own; after a plain "not" only bare words go on ("not red, white or black"), or
    what "or" adds ("not the kitchen one or the one in the utility room")."""
    if clause.cue not in _LIST_CUES or clause.correction or not reading.targets:
        return False
    if any(t.cls in VERBS or t.text in _ONLY for t in clause.tokens):
        return False  # "skip the fridge, go to the oven", "forget the fridge, just the oven"
    if all(m.anaphoric for m in reading.targets) or is_statement(clause.tokens):
        return False  # "skip the dryer, it's fine"
    if excluding is Exclusion.AVOID:  # "stay out of bedroom 1 and bedroom 2", rooms only
        return not clause.after_colon and all(m.names_room_only for m in reading.targets)
    if excluding is not Exclusion.NOT:
        return True
    return clause.cue is Cue.ALTERNATIVE or not any(
        t.cls in {T.DEFINITE, T.INDEFINITE} for t in clause.tokens
    )


_LIST_CUES = frozenset({Cue.NONE, Cue.ALTERNATIVE})
"""How a list goes on, an exclusion's or a statement's: "and", "or", a comma ("she sleeps on the
double bed or the single bed")."""
_ONLY = frozenset({"just", "only"})
_BEFORE_CUES = frozenset({Cue.BEFORE_PREVIOUS, Cue.SUBORDINATE_BEFORE})
_PREVIOUS_CUES = frozenset({Cue.BEFORE_PREVIOUS, Cue.AFTER_PREVIOUS})
_ASIDE_CUES = frozenset({Cue.NONE, Cue.CONTRAST, Cue.AFTER_PREVIOUS})
"""How an aside goes on: "..., I left it there after the party" (no order among targets)."""


def _qualify_previous(reading: ClauseReading, runs: list[Run], read: Linearised) -> None:
    """ "the plants, except the one in the hall", "all the mirrors but skip the one in the
    hall": a qualifier the targets just said must not have. It applies to every target said
    together before it ("all the beds, the bunk bed too, apart from the one in bedroom 1"):
    ruling out more never sends the robot anywhere."""
    for negated in [*reading.excluded, *reading.skipped]:
        refines = (  # "and not in the study", "not red, white or black"
            negated.refines or negated.names_room_only or not negated.head and negated.modifiers
        )
        if not refines or negated.head or not (negated.room or negated.modifiers):
            continue
        groups = [reading.targets] if reading.targets else runs[-1].targets if runs else []
        named = [(g, i) for g in groups for i, m in enumerate(g) if m.head and not m.anaphoric]
        if not named and groups and groups[-1]:
            named = [(groups[-1], len(groups[-1]) - 1)]  # "correction: bed 1 not bed 2"
        if not named:
            continue
        for group, index in named:
            target = group[index]
            group[index] = replace(
                target,
                not_rooms=target.not_rooms + ((negated.room,) if negated.room else ()),
                not_modifiers=target.not_modifiers + negated.modifiers,
            )
        for said in (reading.excluded, read.excluded, reading.skipped, read.skipped):
            if negated in said:
                said.remove(negated)


_SUBORDINATE = frozenset({Cue.SUBORDINATE_BEFORE, Cue.SUBORDINATE_AFTER, Cue.AFTER_SENTENCE})


def _nearest_will_do(mention: Mention) -> Mention:
    """ "either freezer": any one of them, so the nearest."""
    if mention.quantity != "one" or mention.anaphoric:
        return mention
    return replace(mention, quantity="any")


_QUESTION_AUXILIARIES = ENGLISH.question_openers | ENGLISH.auxiliaries


def _stated_things(
    tokens: list[Token], opens_sentence: bool
) -> tuple[list[Mention], bool, RoomRef | None]:
    """What a statement or question names: its subject apart from what is said about it, and
    the known things in preference to the words no home has ("my glasses | might be on the
    red chair": the red chair)."""
    if len(tokens) > 1 and tokens[0].text in ENGLISH.wh_words:
        if tokens[1].text in _QUESTION_AUXILIARIES:
            tokens = tokens[1:]  # "why is the back door open again?": the back door
    if tokens and tokens[0].text in ENGLISH.question_openers:
        tokens = tokens[1:]
    words = tuple(t.text for t in tokens)
    opener = statement_opener(words)
    tokens = tokens[len(opener) :]  # "there's a blanket on the footstool": the footstool
    if not tokens:
        return [], False, None  # "..., I know"
    asks_which = bool(tokens) and tokens[0].text in ENGLISH.which_words  # "which bed is
    cut = None if asks_which else predicate_start(tokens, opens_sentence)  # closest to ..."
    parts = [tokens] if cut is None else [tokens[:cut], tokens[cut + 1 :]]
    readings = [ClauseParser(part).parse() for part in parts if part]
    said = [m for r in readings for m in r.targets]
    room = next((m.room for m in reversed(said) if m.room and not m.room.anaphoric), None)
    known = [m for r in readings for m in r.placed_targets() if m.head or _another_one(m)]
    if len(known) == 1 and known[0].room is None and room is not None:
        known = [replace(known[0], room=room)]  # "why is the fridge in the garage beeping?"
    if known:
        return known, True, room
    return [m for m in said if m.head], False, room


def _others_of_kind(things: list[Mention]) -> list[Mention]:
    """Each "the one in ..." of a statement read as another of the kind said before it; with
    none said before, it names nothing."""
    read: list[Mention] = []
    for thing in things:
        if thing.head:
            read.append(thing)
        elif read:
            read.append(_another(read[-1], thing))
    return read


def _another_one(mention: Mention) -> bool:
    """ "the one in the bathroom": another of the kind just named."""
    return mention.refines and bool(
        mention.room or mention.modifiers or mention.relation or mention.measures
    )


def _subject_of(clause: Clause, following: Clause | None) -> bool:
    """ "..., the kids | put something up there": the clause is the subject of a verb of doing
    that opens the next one, not a target."""
    if following is None or following.sentence != clause.sentence or following.cue is not Cue.NONE:
        return False
    first = next((t for t in following.tokens if t.cls is not T.FILLER), None)
    return (
        first is not None
        and first.cls in VERBS
        and first.text not in ENGLISH.navigation_verbs
        and not first.text.endswith("ing")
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
        if (
            not visited_later
            and read == []
            and before is not None
            and relation is not None
            and _points_back_to(relation.reference, before)
        ):  # "the chair next to the desk, then the window next to that chair": that one
            mention = replace(
                mention, relation=replace(relation, reference=None, reference_is_previous=True)
            )
        if visited_later and before is not None and mention.room is not None:
            if mention.room.anaphoric and before.room is not None and not before.room.anaphoric:
                mention = replace(mention, room=before.room)  # "the desk and the shelf in there"
        read.append(mention)
    return read


def _subject_said_before(runs: list[Run], clauses: list[Clause], at: int) -> Mention | None:
    """The one target of the clause just before, when it has no verb and this statement goes
    on from it with "or": it is the statement's subject too, no target (taken out of ``runs``)."""
    before = clauses[at - 1] if at > 0 else None
    if (
        before is None
        or before.sentence != clauses[at].sentence
        or any(t.cls in VERBS for t in before.tokens)
        or not runs
        or runs[-1].sentence != before.sentence
        or len(runs[-1].targets) != 1
        or len(runs[-1].targets[0]) != 1
    ):
        return None
    return runs.pop().targets[0][0]


def _says_where_it_is(tokens: list[Token]) -> bool:
    """ "it's in the den now", "it is now in the den", "we moved it into the den": where the
    thing just named is; "it's chilly in the study" says nothing of where anything is."""
    words = [t.text for t in tokens]
    if "it" not in words:
        return False
    at = words.index("it")
    if any(w in _MOVED for w in words[:at]):
        return True  # "we moved it to the den", "mum put it in the study"
    rest = words[at + 1 :]
    while rest and rest[0] in _BEING_NOW:
        rest = rest[1:]
    return bool(rest) and rest[0] in _PLACED_IN


_MOVED = frozenset("moved put took carried brought shifted".split())
_BEING_NOW = frozenset("is was has been now still".split())
_PLACED_IN = frozenset("in into inside".split())


def _place_said_last(runs: list[Run], room: RoomRef) -> None:
    """The target said last is in ``room``; a room it was named with must agree ("the armchair
    in the den, we moved it to the study" contradicts itself and is refused)."""
    if not runs or not runs[-1].targets or not runs[-1].targets[-1]:
        return
    group = runs[-1].targets[-1]
    said = group[-1]
    if not said.head or room.anaphoric:
        return
    if said.room is None:
        group[-1] = replace(said, room=room)
    elif said.room != room:
        group[-1] = replace(said, other_rooms=(*said.other_rooms, room))


def _one_of_the_pair(mention: Mention, runs: list[Run], stated: list[Mention]) -> Mention:
    """ "the former" / "the latter": the first or the second of the last two things said (the
    targets, else what a statement named); with no two said, it stays and is asked about."""
    which = ENGLISH.pair_references.get(mention.head[0]) if len(mention.head) == 1 else None
    if which is None:
        return mention
    said = [m for run in runs for group in run.targets for m in group if m.head] or [
        m for m in stated if m.head
    ]
    return said[-2:][which] if len(said) >= 2 else mention


def _names_its_own_target(clause: Clause, following: Clause | None) -> bool:
    """ "Go | and check the sofa": the look asked for goes on in the next clause, to a thing of
    its own."""
    return (
        following is not None
        and following.sentence == clause.sentence
        and following.cue is Cue.NONE
        and all(t.cls in _JUST_A_VERB for t in clause.tokens)
        and any(t.cls is T.KIND and not t.absent for t in following.tokens)
    )


_JUST_A_VERB = VERBS | {T.FILLER}


def _points_back_to(reference: Mention | None, said: Mention) -> bool:
    """ "that chair", "this chair", "the same chair" after a chair was the target just said."""
    words = reference.text.split() if reference is not None else []
    return (
        reference is not None
        and bool(said.head)
        and reference.head == said.head
        and bool(words)
        and (words[0] in _DEMONSTRATIVES or words[:2] == ["the", "same"])
    )


_DEMONSTRATIVES = frozenset({"that", "this"})


def _both_of_one(group: list[Mention]) -> bool:
    """ "both the armchair": "both" before one thing, and another thing follows."""
    words = group[-1].text.split() if group else []
    return (
        group[-1].count == 2 and words[:2] == ["both", "the"] and singular(words[-1]) == words[-1]
    )


def _no_verb(tokens: list[Token]) -> bool:
    return not any(t.cls in VERBS for t in tokens)


def _says_again(said: Mention, again: Mention) -> bool:
    """The same one thing named again, perhaps with more said of it ("the sink, the sink in
    the kitchen"); never two things of a kind with different qualifiers ("the chair in the
    kitchen, the chair in the den")."""

    def agree(a: object, b: object) -> bool:
        return not a or not b or a == b

    return (
        bool(again.head)
        and said.head == again.head
        and said.quantity == again.quantity
        and said.quantity in {"one", "any"}
        and agree(said.room, again.room)
        and agree(frozenset(said.modifiers), frozenset(again.modifiers))
        and agree(said.relation, again.relation)
    )


def _restates_set(mention: Mention, said_last: Mention) -> bool:
    """ "the sinks - all of them", "all the mirrors, every mirror in the house": the set just
    said, said again."""
    if said_last.quantity != "all":
        return False
    if mention.anaphoric:
        return mention.text == "them"
    return (
        mention.quantity == "all"
        and mention.head == said_last.head
        and mention.room in (None, said_last.room)
        and set(mention.modifiers) <= set(said_last.modifiers)
        and mention.relation is None
    )


def _said_in_any_order_after(runs: list[Run], any_order: set[int]) -> list[Run]:
    """ "workbench. bike. freezer. any order, whatever's nearest.": a sentence that only says
    "in any order" makes one set of what was said before it."""
    with_targets = {run.sentence for run in runs}
    after = [s for s in sorted(any_order) if s not in with_targets]
    if not after:
        return runs
    before = [run for run in runs if run.sentence < after[-1]]
    if sum(len(group) for run in before for group in run.targets) < 2:
        return runs
    merged = Run(
        cue=before[0].cue,
        sentence=before[0].sentence,
        first=False,
        as_set=True,
        targets=[group for run in before for group in run.targets],
    )
    return [merged, *(run for run in runs if run.sentence > after[-1])]


def _names_a_set_to_pick_from(clause: Clause, targets: list[Mention]) -> bool:
    """ "Of the two sinks in the bathroom, go to the nearer one": a clause opening with "of"
    that names a set and asks nothing; the next clause says which of it."""
    said = [t for t in clause.tokens if t.cls is not T.FILLER]
    return (
        bool(said)
        and said[0].text == "of"
        and len(targets) == 1
        and targets[0].quantity == "all"
        and not any(t.cls in VERBS for t in said)
    )


def _ends_with_a_name(clause: Clause) -> bool:
    """The clause ends with the name of a thing: what follows may describe it."""
    return bool(clause.tokens) and clause.tokens[-1].cls in {T.KIND, T.OBJECT_ID}


def _bare_values(tokens: list[Token]) -> tuple[str, ...]:
    """A clause of property words alone, with no article ("armchair, blue"): what they say."""
    said = [t for t in tokens if t.cls not in _SAYS_NOTHING]
    if not said or any(t.cls is not T.ADJECTIVE for t in said):
        return ()
    return tuple(t.word for t in said)


def _bare_room(tokens: list[Token]) -> bool:
    """A clause of a room's name alone ("lounge", "in the kitchen"): no verb, no thing."""
    said = [t for t in tokens if t.cls not in _SAYS_NOTHING]
    while said and (said[0].text in ENGLISH.room_prepositions or said[0].cls is T.DEFINITE):
        said = said[1:]
    return bool(said) and all(t.cls in _ROOM_WORDS for t in said)


def _right_after(run: Run, clause: Clause, opens_sentence: bool, following: Clause | None) -> bool:
    """Said of the target before it: "the small rad, lounge, check the valve" (no article, no
    cue); or ending its sentence, right after it ("the steel sink. bathroom.", "the freezer...
    in the kitchen."). "In the hall, the door" and "Then the den: ..." scope what follows."""
    same = clause.cue is Cue.NONE and run.sentence == clause.sentence
    bare = not any(
        t.cls is T.DEFINITE or t.text in ENGLISH.room_prepositions for t in clause.tokens
    )
    if same and bare:
        return True
    ends = following is None or following.sentence != clause.sentence
    next_one = opens_sentence and clause.cue in _NEXT_CUES and clause.sentence == run.sentence + 1
    return ends and (same or next_one)


_ROOM_WORDS = frozenset({T.ROOM, T.NUMBER, T.ROOM_GENERIC})
_NEXT_CUES = frozenset({Cue.NONE, Cue.SEQUENCE})
_SAYS_NOTHING = frozenset({T.FILLER, T.PUNCT})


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
    mention: Mention,
    stated: list[Mention],
    stated_room: RoomRef | None = None,
    inside: bool = True,
) -> Mention:
    """ "it" / "in there" right after a statement: the thing, or the room, it named ("the
    plumber is coming about the sink in bathroom 2, so check the toilet in there"). A bare
    "there" is the one thing the statement placed something at ("the cat naps on the red
    armchair, check on her there"); "in there" is its room. With nothing stated (no thing, no
    room) the mention comes back as it is: :func:`linearise` only asks when something was."""
    if (
        mention.anaphoric
        and mention.text == "there"
        and stated_room is not None
        and (inside or len(stated) != 1)
    ):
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


def _in_there(tokens: list[Token]) -> bool:
    """ "go in there", "into there": the room; a bare "there" may be a thing."""
    return any(
        t.text == "there" and i and tokens[i - 1].text in ENGLISH.room_prepositions
        for i, t in enumerate(tokens)
    )


def _asks(tokens: list[Token]) -> bool:
    """A request for a look with no object of its own ("go and see", "could you check?", "I
    don't suppose you could check?"); "don't check" asks for nothing."""
    return any(
        t.text in ENGLISH.looking_verbs
        and not any(b.cls is T.NEGATION for b in tokens[max(0, i - 2) : i])
        for i, t in enumerate(tokens)
    )


def linearise(clauses: list[Clause], any_order: set[int], whichever: set[int]) -> Linearised:
    """Order the clauses' targets into steps according to the cues."""
    runs: list[Run] = []
    read = Linearised()
    carried, carried_first, correcting = Cue.NONE, False, False
    stating = False  # inside a statement ("I'm out of milk and eggs"): no targets
    conditional = False  # the clause before was a condition ("if the back door is open")
    placed_it = False  # the clause before said where the target said last is now
    stated: list[Mention] = []  # what statements named: "I think the kettle is ..., check it"
    stated_known = False  # whether that is a thing this home has
    stated_either = False  # what statements named were alternatives ("on A or B")
    excluding: Exclusion | None = None  # how the clause before ruled things out, if it did
    of_set: Mention | None = None  # "Of the two sinks, ...": the set the next clause picks from
    was_stating, stating_sentence = False, -1  # the clause before was a statement
    stated_room: RoomRef | None = None  # the room a statement named
    said_last: Mention | None = None  # the last target said, whatever the order of visits
    label_room: tuple[RoomRef | None, int] | None = None  # "Dining room: ...", and its sentence
    vague: set[int] = set()  # the targets of kinds this home lacks, by id
    lost_correction = False  # a correction whose words were all dropped
    sentence = -1
    addressed = _addressed_at(clauses)
    for at, clause in enumerate(clauses):
        placed_before, placed_it = placed_it, False
        following = clauses[at + 1] if at + 1 < len(clauses) else None
        if runs and runs[-1].targets and runs[-1].targets[-1]:
            said_last = runs[-1].targets[-1][-1] if runs[-1].targets[-1][-1].head else said_last
        opens_sentence, sentence = clause.sentence != sentence, clause.sentence
        reading = ClauseParser(clause.tokens).parse()
        if clause.condition:  # "if the cat isn't on it": a condition rules nothing out
            reading.excluded, reading.skipped = [], []
        vague.update(id(m) for m in reading.vague)
        after_not = excluding is Exclusion.NOT  # "not the red one, | the blue one"
        listed = ClauseParser(clause.tokens).parse(keep_headless=True) if excluding else reading
        goes_on = excluding is not None and _goes_on_excluding(clause, listed, excluding)
        if goes_on:  # "except the round one and the square one", "not red, white or black"
            reading = listed
            ruled = (
                reading.skipped
                if excluding is Exclusion.SKIP
                else reading.avoided
                if excluding is Exclusion.AVOID
                else reading.excluded
            )
            ruled.extend(reading.targets)
            reading.targets = []
            clause = replace(clause, cue=Cue.NONE)
        read.excluded.extend(reading.excluded)
        read.skipped.extend(reading.skipped)
        if not goes_on:  # "the sinks except ...", "any chair that isn't red, ..."
            ruled_out = bool(reading.excluded or reading.skipped or reading.avoided) or any(
                m.not_modifiers or m.not_rooms for m in reading.targets
            )
            excluding = _exclusion_of(clause.tokens) if ruled_out else None
        _qualify_previous(reading, runs, read)
        stating = (
            clause.condition
            or is_statement(clause.tokens, opens_sentence)
            or was_stating
            and clause.asked
            and _no_verb(clause.tokens)  # "... ? And the kettle?"
            or (
                stating
                and not conditional  # "if possible, the bed ...": a condition ends at its break
                and not placed_before  # "the armchair, it's in the den now, and the blue one"
                and clause.cue in _LIST_CUES
                and not (clause.after_colon or correcting)  # "I change my opinion: the sink"
                and not opens_with_request_verb(clause.tokens)
            )
        )
        if stating:  # a statement names no target, but "it" may refer to what it names
            things, known, room = _stated_things(clause.tokens, opens_sentence)
            goes_on = was_stating and (
                clause.cue in _LIST_CUES
                and clause.sentence == stating_sentence
                or opens_sentence  # "Is the lamp on? And is the window open? Check both."
                and clause.sentence == stating_sentence + 1
            )
            either = clause.cue is Cue.ALTERNATIVE  # "is the white heater or the grey one on?"
            subject = (
                _subject_said_before(runs, clauses, at) if either and not was_stating else None
            )
            if subject is not None:  # "the radiator in the hall or the one in the lounge is
                things = [subject, *things]  # making a noise": both are what it is about
                known = True
            joined = goes_on and stated and things and (known and stated_known or either)
            if joined:
                things = stated + things  # "Lily drew on the mirror in the parents' room and
            things = _others_of_kind(things)  # the one in the bathroom"
            if things and (known or not stated_known or either):  # "the stove is | making"
                stated_either = bool(joined and (stated_either or either)) or subject is not None
                stated, stated_known = things, known
            stated_room = room or stated_room  # "It's freezing in the study. ... in there?"
            if room is not None and not things and _says_where_it_is(clause.tokens):
                placed_it = True
                _place_said_last(runs, room)  # "the armchair, it's in the den now"
        read.avoided.extend(  # "she's asleep in the nursery, so stay out of there"
            _stated_referent(m, [], stated_room) for m in reading.avoided
        )
        # a statement may give the first target's "it" a referent
        first_target = (bool(stated) or stated_room is not None) and all(
            m.names_room_only for r in runs for g in r.targets for m in g
        )
        refers_back = first_target or was_stating and stated_known
        targets = (
            []
            if stating
            else [
                _stated_referent(m, stated, stated_room, _in_there(clause.tokens))
                if i == 0 and refers_back and (first_target or m.anaphoric)
                else m  # "Check the bathtub. Is the mirror steamed up? Look at that too."
                for i, m in enumerate(reading.targets)
            ]
        )
        plain = [m.text for m in reading.targets] == ["them"] and not stating
        if plain and refers_back and len(stated) > 1:
            targets = list(stated)  # "is the window open and is the microwave on? check them"
        if of_set is not None:  # "Of the two sinks in the bathroom, | go to the nearer one"
            picked = len(targets) == 1 and targets[0].refines and not targets[0].head
            targets = [_refine(of_set, targets[0])] if picked else [of_set, *targets]
            of_set = None
        elif _names_a_set_to_pick_from(clause, targets):
            of_set, targets = replace(targets[0], quantity="one", count=None), []
            continue
        visited_later = clause.cue in _BEFORE_CUES or clause.first
        targets = [_one_of_the_pair(m, runs, stated) for m in targets]  # "the latter first"
        targets = _said_references(targets, said_last, visited_later)
        if said_last and all(_restates_room(m, said_last) for m in targets) and targets:
            targets = []  # "the sink in bathroom two, the second bathroom, yes"
        described = _bare_values(clause.tokens)
        if (
            described
            and not targets
            and clause.cue is Cue.NONE
            and runs
            and runs[-1].sentence == clause.sentence
            and runs[-1].targets[-1][-1].head
            and at > 0
            and _ends_with_a_name(clauses[at - 1])
        ):  # "Go to target: armchair, blue.": the blue armchair; not "which is both red and blue"
            previous = runs[-1].targets[-1][-1]
            runs[-1].targets[-1][-1] = replace(previous, modifiers=previous.modifiers + described)
            continue
        if (
            len(targets) == 1
            and targets[0].names_room_only
            and not clause.after_colon  # "the rads: bedroom 1, then bedroom 2" is a list
            and _bare_room(clause.tokens)
            and runs
            and _right_after(runs[-1], clause, opens_sentence, following)
            and runs[-1].targets[-1][-1].head
            and runs[-1].targets[-1][-1].room is None
        ):  # "the small rad, lounge, check the valve", "the steel sink. bathroom.": there
            previous = runs[-1].targets[-1][-1]
            runs[-1].targets[-1][-1] = replace(previous, room=targets[0].room)
            targets = []
        if (
            said_last is not None
            and clause.cue is Cue.NONE
            and not (correcting or clause.correction)
            and targets
            and all(_restates_set(m, said_last) for m in targets)
        ):
            targets = []  # "check the sinks - all of them": the same set
        if (
            not targets
            and not stating
            and stated
            and first_target
            and _asks(clause.tokens)
            and not _names_its_own_target(clause, following)  # "go and check the sofa"
        ):
            there = any(t.text == "there" for t in clause.tokens)
            inside = _in_there(clause.tokens) or len(stated) != 1
            if stated_room is not None and there and inside:  # "the kids were in
                targets = [Mention(text="there", room=stated_room)]  # the study; go in there"
            elif stated_either and len(stated) < 2:  # alternatives it could not tell apart
                targets = [Mention(text="which one", refines=True)]
            elif stated_either:  # "she sleeps on A or B, check which"
                runs.append(
                    Run(
                        cue=clause.cue,
                        sentence=clause.sentence,
                        first=False,
                        as_set=False,
                        targets=[[m] for m in stated],
                        choice="ask",
                    )
                )
                continue
            else:  # "is the back door locked? go and see": the back door
                targets = [_stated_referent(m, [], stated_room) for m in stated]
            if any(t.text == "both" for t in clause.tokens) and len(stated) != 2:
                targets = [Mention(text="both", refines=True)]  # "both" of one thing: ask
        if (
            targets
            and runs
            and runs[-1].sentence == clause.sentence
            and clause.cue is Cue.NONE
            and all(names_a_detail(m) and m in reading.vague for m in targets)
        ):
            targets = []  # "go to the window and check the restrictor": a part of the window
        if targets and at < addressed and all(m in reading.vague for m in targets):
            targets = []  # "Plenty of natural light throughout, robot, go to a window": talk
        if (
            targets
            and runs
            and clause.cue in _ASIDE_CUES
            and any(m in reading.vague for m in targets)
            and all(m in reading.vague or m.anaphoric for m in targets)  # "... knocks them over"
            and not any(map(_is_placeholder, targets))  # "then where they get dried": asked
            and (
                is_aside(clause.tokens)
                or was_stating
                and not conditional  # "and if it's sunny, the garden bench after": asked for
                and clause.sentence == stating_sentence
                or _subject_of(clause, following)
            )
        ):
            targets = []  # "go to the dresser, I left my earrings on it after the party"
        was_stating, stating_sentence = stating, clause.sentence
        conditional = clause.condition
        if clause.either and clause.cue is not Cue.ALTERNATIVE and len(targets) == 1:
            targets = [_nearest_will_do(targets[0])]  # "check either freezer"
        cue = clause.cue if clause.cue is not Cue.NONE else carried
        correcting = correcting or clause.correction
        if correcting and not targets and reading.targets and not stating:
            lost_correction = True  # "no wait teh fridge insted": what replaces it names nothing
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
        if (
            cue is Cue.NONE
            and not (clause.first or clause.last)
            and runs
            and runs[-1].sentence == clause.sentence
            and len(runs[-1].targets[-1]) == 1
            and _lists_members(runs[-1].targets[-1][0], targets)
        ):  # "their lamps - the kids' room lamp and then the one in the study": those two
            runs[-1].targets.pop()
            if not runs[-1].targets:
                runs.pop()
        placeholder = _placeholder_said_last(runs, clause, targets, vague)
        if placeholder is not None and cue is Cue.NONE:  # "the thingy in the kitchen, the
            correcting = True  # kettle I mean": the words found replace the placeholder
            targets = [_in_place_of(placeholder, t) for t in targets]
        in_apposition = (
            cue is Cue.NONE and clause.opens_main and bool(runs) and runs[-1].sentence == sentence
        )
        fragment = opens_sentence and clause.cue is Cue.SEQUENCE and _no_verb(clause.tokens)
        if (
            runs
            and runs[-1].targets
            and (in_apposition or fragment)  # "..., the pine wardrobe"; "a lamp? Any lamp ..."
            and not (correcting or clause.first or clause.last)
            and len(targets) == 1
            and _says_again(runs[-1].targets[-1][-1], targets[0])
        ):  # "the pine wardrobe, go to the, what is it, the pine wardrobe": one wardrobe
            runs[-1].targets[-1][-1] = _refine(runs[-1].targets[-1][-1], targets[0])
            continue
        if clause.first and len(targets) == 1 and targets[0].refines:
            named = _named_again(runs, targets[0])  # "the blue thing and the yellow thing, the
            targets = [named] if named is not None else targets  # yellow one first"
        if targets[0].refines and runs and runs[-1].targets and not correcting:
            previous = runs[-1].targets[-1][-1]
            placed_apart = clause.first or clause.last
            one_of_them = placed_apart and previous.quantity == "all" and len(targets) == 1
            if one_of_them:  # "check the desks, the white one first (last)": it, and the rest
                targets = [_another(previous, targets[0])]
            elif (
                (cue is Cue.NONE and clause.opens_main or after_not)
                and len(targets) == 1
                and previous.head
                and (previous.room is None or targets[0].room in (None, previous.room))
            ):  # "the bed, the one in bedroom 2": says more about the bed; so does "the lamp
                runs[-1].targets[-1][-1] = _refine(previous, targets[0])  # in the den. Not the
                continue  # red one, the blue one"
            else:
                targets = [_another(previous, targets[0])] + targets[1:]  # "then the one in
                # the sunroom"
        if (
            correcting
            and runs
            and runs[-1].sentence < clause.sentence
            and targets[0].head
            and not targets[0].refines
        ):  # "First the crib, then the changing table. No wait, changing table first, then
            runs.clear()  # the crib.": a correction that opens a sentence starts the request again
            correcting = False
        earlier = _named_again(runs, targets[0]) if clause.first and len(targets) == 1 else None
        if earlier is not None:
            _forget(runs, earlier)  # "..., and do the fridge first": move it, do not revisit
            runs.append(
                Run(
                    cue=cue, sentence=clause.sentence, first=True, as_set=False, targets=[[earlier]]
                )
            )
            carried, carried_first, correcting = Cue.NONE, False, False
            continue
        if cue in _ANCHOR_CUES and len(targets) > 1 and _named_before(targets[0], runs):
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
            and not (  # "X after Y, and Z after X": Z is no Y ("X after Y and W" joins)
                runs[-1].cue in _PREVIOUS_CUES
                and following is not None
                and following.cue in _PREVIOUS_CUES
                and following.sentence == clause.sentence
            )
            and not (clause.opens_main and runs[-1].cue in _SUBORDINATE)
            and not (runs[-1].last or clause.last)
            and not (clause.first and not clause.first_after_content and not runs[-1].first)
        )
        if joins:
            if len(targets) == 1 and targets[0].head and _both_of_one(runs[-1].targets[-1]):
                both = runs[-1].targets[-1][-1]  # "both the armchair and the recliner": one each
                runs[-1].targets[-1][-1] = replace(both, quantity="one", count=None)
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
    if correcting and lost_correction and runs:  # the target before it stays in doubt: ask
        read.excluded.append(Mention(text="that correction", refines=True))
    runs = _said_in_any_order_after(runs, any_order)
    ordering = _Ordering(any_order, whichever)
    for run in runs:
        ordering.add(run)
    steps, read.order_conflict = ordering.steps()
    read.steps, read.said, read.order = list(steps), ordering.mentions, ordering.all_constraints()
    read.steps = [
        replace(s, targets=tuple(map(_unnamed, s.targets)))
        if any(map(_is_placeholder, s.targets))
        else s
        for s in read.steps
    ]
    return read


def _addressed_at(clauses: list[Clause]) -> int:
    """The clause that turns to the robot after something was said ("..., robot, go to the
    window"); what comes before it names the home's things or is talk. 0 when none does."""
    for at, clause in enumerate(clauses[1:], start=1):
        first = next((t for t in clause.tokens if t.text not in {"and", "so", "now"}), None)
        if first is not None and first.text in ENGLISH.robot_names:
            return at
    return 0


def _is_placeholder(mention: Mention) -> bool:
    """ "the thingy", "that whatsit": a word said for a name that did not come."""
    return len(mention.head) == 1 and mention.head[0] in ENGLISH.placeholders


def _placeholder_said_last(
    runs: list[Run], clause: Clause, targets: list[Mention], vague: set[int]
) -> Mention | None:
    """The target said just before, if it was a placeholder, or a false start of the name
    said now that names nothing in this home ("the washing, the washing machine")."""
    if not runs or not runs[-1].targets or runs[-1].sentence != clause.sentence:
        return None
    last = runs[-1].targets[-1][-1]
    false_start = id(last) in vague and _starts(last.head, targets[0].head)
    return last if _is_placeholder(last) or false_start else None


def _starts(said: tuple[str, ...], now: tuple[str, ...]) -> bool:
    return bool(said) and len(now) > len(said) and now[: len(said)] == said


def _in_place_of(placeholder: Mention, found: Mention) -> Mention:
    """The name found for a placeholder keeps where the placeholder was said to be ("the
    whatsit in bedroom two, the desk": the desk in bedroom two)."""
    if not found.head or found.room or found.relation:
        return found
    return replace(found, room=placeholder.room, relation=placeholder.relation)


def _unnamed(mention: Mention) -> Mention:
    """A placeholder never repaired names no kind: the person is asked what it is."""
    if not _is_placeholder(mention):
        return mention
    return replace(mention, head=(), refines=True)


class _Ordering:
    """The ordering cues of the runs, read into constraints over the runs' mentions.

    Each cue is one rule (:meth:`place`); the only state is what a cue refers back to: the
    run placed last ("but before that"), the sentence's runs ("but only after Y"), an anchor
    waiting for the run it places ("after the bathtub, ...") and runs waiting for the next
    ("before Y, X").
    """

    def __init__(self, any_order: set[int], whichever: set[int]) -> None:
        self.any_order = any_order
        self.whichever = whichever
        self.last_list: dict[int, tuple[int, ...]] = {}
        """By sentence, its last list of two or more: what "whichever is closer" orders."""
        self.mentions: list[Mention] = []
        self.constraints: list[Constraint] = []
        self.lasts: set[int] = set()
        self.previous: tuple[int, ...] = ()
        self.sentence = -1
        self.in_sentence: list[int] = []
        self.waiting_anchor: Anchored | None = None
        self.deferred: list[tuple[int, ...]] = []
        self.opened: tuple[int, ...] = ()
        self.sequenced: set[tuple[int, int]] = set()
        """Pairs of mentions said one "then" the other in a sentence."""

    def add(self, run: Run) -> None:
        sequenced = run.cue is Cue.SEQUENCE and run.sentence == self.sentence
        if run.sentence != self.sentence:
            self.sentence, self.in_sentence = run.sentence, []
        anchor = self.anchor(run)
        if anchor is not None and run.cue is Cue.BEFORE_NEXT and self.previous:
            if anchor not in self.previous:  # "the umbrella stand before the dog bed" when the
                moved = self.named_before(self.previous)  # dog bed was named: no second visit
                self.constraints.append(Anchored(moved, anchor, after=False))
            return
        if anchor is not None and (run.last or run.cue in _ANCHOR_CUES):
            self.anchored(run, anchor)
            return
        if anchor is not None and self.waiting_anchor is not None and not run.last:
            self.keep_said_order(anchor, self.waiting_anchor)
            self.place(run, (anchor,))  # "before the toilet, the bathtub": moved, not revisited
            return
        nodes = self.new_nodes(run)
        if sequenced:  # "the sofa, then the armchair": said in this order, on purpose
            self.sequenced.update((p, n) for p in self.previous for n in nodes)
        if run.last:
            self.lasts.update(nodes)
            self.constraints.extend(Last(n) for n in nodes)
        elif run.cue is Cue.SUBORDINATE_BEFORE:
            self.deferred.append(nodes)  # "before Y, X": Y right after X
        else:
            self.place(run, nodes)

    def keep_said_order(self, moved: int, anchored: Anchored) -> None:
        """A target moved to the other side of one it was said in order with ("the sofa, then
        the armchair. After the armchair, the sofa."): both orders stand, so the solver finds
        them contradicting and the gate asks."""
        said = (moved, anchored.anchor) if anchored.after else (anchored.anchor, moved)
        if said in self.sequenced:
            self.constraints.append(Before(*said))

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
        elif run.cue is Cue.AFTER_PREVIOUS and self.previous and self.previous[-1] != anchor:
            said_last = self.previous[-1:]  # "the sofa and the tv, the sofa after the tv":
            moved = self.named_before(said_last)  # the sofa named again is moved
            if moved != said_last:
                self.constraints.append(Anchored(moved, anchor))
            else:
                self.waiting_anchor = Anchored((), anchor, True)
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
        elif run.cue in _PREVIOUS_CUES and previous:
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
        no_order = self.any_order | self.whichever
        if run.choice is not None:  # "the sofa or the armchair, whichever is closer"
            choice: Choice = "any" if run.sentence in no_order else run.choice
            self.constraints.append(Unordered(nodes, choice))
        elif run.as_set or run.sentence in self.any_order:
            self.constraints.append(Unordered(nodes))
        elif run.sentence in self.whichever and len(nodes) > 1:
            self.last_list[run.sentence] = nodes  # "..., then the kettle and the coffee
        return nodes  # machine, whichever is closer first": only that list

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
        key, among = mention_identity(mention), list(among)
        same = next((n for n in among if mention_identity(self.mentions[n]) == key), None)
        if same is not None or mention.room or mention.modifiers or not mention.head:
            return same
        # "the window there ..., after the window": the only window said, however qualified
        kind = [n for n in among if self.mentions[n].head == mention.head]
        return kind[0] if len(kind) == 1 and self.mentions[kind[0]].quantity == "one" else None

    def all_constraints(self) -> list[Constraint]:
        """What the cues say, with the lists "whichever is closer" leaves unordered."""
        return self.constraints + [Unordered(n) for n in self.last_list.values()]

    def steps(self) -> tuple[tuple[Step, ...], OrderContradiction | None]:
        """The steps, or the targets in the order said and how the cues contradict."""
        try:
            return solve(self.mentions, self.all_constraints()), None
        except OrderConflict as conflict:
            return tuple(Step(targets=(m,)) for m in self.mentions), conflict.contradiction


_ANCHOR_CUES = frozenset(
    {Cue.SUBORDINATE_AFTER, Cue.SUBORDINATE_BEFORE, Cue.AFTER_SENTENCE, Cue.AFTER_PREVIOUS}
)


def mention_identity(mention: Mention) -> tuple[object, ...]:
    return (mention.head, tuple(sorted(mention.modifiers)), mention.room, mention.anaphoric)


def _named_before(mention: Mention, runs: list[Run]) -> bool:
    """Whether a run names the same target as ``mention``."""
    key = mention_identity(mention)
    return any(mention_identity(m) == key for run in runs for group in run.targets for m in group)


def _lists_members(plural: Mention, targets: list[Mention]) -> bool:
    """Targets that say which of a plural just named are meant: of its kind, one each."""
    return (
        plural.quantity == "all"
        and plural.count is None
        and plural.room is None
        and bool(plural.head)
        and all(t.head == plural.head and t.quantity == "one" and not t.refines for t in targets)
    )


def _named_again(runs: list[Run], mention: Mention) -> Mention | None:
    """The target said before that ``mention`` names again: the same words, or its bare name
    when one target said had that name ("fridge and cooker in the kitchen, cooker first")."""
    said = [m for run in runs for group in run.targets for m in group]
    key = mention_identity(mention)
    same = [m for m in said if mention_identity(m) == key]
    if same:
        return same[-1]
    bare = not (mention.room or mention.modifiers or mention.anaphoric or mention.relation)
    by_name = [m for m in said if m.head == mention.head and m.quantity == mention.quantity]
    if bare and mention.head and len(by_name) == 1:
        return by_name[0]
    if mention.refines and not mention.head and mention.modifiers and not mention.room:
        described = [m for m in said if set(mention.modifiers) <= set(m.modifiers)]
        return described[0] if len(described) == 1 else None  # "..., the yellow one first"
    return None


def _forget(runs: list[Run], mention: Mention) -> None:
    """Remove an earlier mention naming the same target (it is being moved)."""
    key = mention_identity(mention)
    for run in runs:
        run.targets = [[m for m in group if mention_identity(m) != key] for group in run.targets]
        run.targets = [group for group in run.targets if group]
    runs[:] = [run for run in runs if run.targets]


def _room_alone(group: list[Mention]) -> bool:
    return len(group) == 1 and group[0].names_room_only


def _another(mention: Mention, detail: Mention) -> Mention:
    """ "Then the one in the sunroom": another object of the kind just named; "the back door,
    then the front one": a word of the kind's name swapped for the one said."""
    head, modifiers = mention.head, detail.modifiers
    for word in modifiers:
        kind = lexicon.adjective_class(word)
        if len(head) > 1 and kind is not None and lexicon.adjective_class(head[0]) == kind:
            head, modifiers = (word, *head[1:]), tuple(m for m in modifiers if m != word)
    return replace(
        mention,
        text=detail.text,
        head=head,
        room=detail.room,
        relation=detail.relation,
        modifiers=modifiers,
        holds=detail.holds,
        measures=detail.measures,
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
        measures=detail.measures or mention.measures,
        holds=detail.holds or mention.holds,
    )


def _refine(mention: Mention, detail: Mention) -> Mention:
    """Add the qualifiers of "the one in bedroom 2" to the mention it follows."""
    return replace(
        mention,
        room=detail.room or mention.room,
        relation=detail.relation or mention.relation,
        modifiers=mention.modifiers + detail.modifiers,
        not_rooms=mention.not_rooms + detail.not_rooms,
        not_modifiers=mention.not_modifiers + detail.not_modifiers,
        holds=mention.holds + detail.holds,
        measures=mention.measures + detail.measures,
    )
