"""The deterministic parser: instruction text -> ordered steps of target mentions.

The stages, one module each: tokens (:mod:`~trustnav.language.tokens`), what the person takes
back or says in passing (:mod:`~trustnav.language.discourse`), phrases about the order of a list
(:mod:`~trustnav.language.order_phrases`), clauses cut at punctuation, conjunctions and ordering
cues (:mod:`~trustnav.language.clauses`), the noun phrases of each clause
(:mod:`~trustnav.language.noun_phrases`), and the clauses read into targets and ordering
constraints, solved into steps (:mod:`~trustnav.language.linearise`,
:mod:`~trustnav.language.ordering`). A list marked as having no order ("in any order", "A and B
first") becomes one step, visited nearest-first, and so does every plural ("all the windows").
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace

from trustnav.language.clauses import split_clauses
from trustnav.language.discourse import read_discourse
from trustnav.language.lexicon import ENGLISH
from trustnav.language.linearise import Linearised, linearise, mention_identity
from trustnav.language.model import (
    Mention,
    OrderContradiction,
    ParsedInstruction,
    RoomRef,
    Step,
    normalised,
)
from trustnav.language.noun_phrases import ClauseParser
from trustnav.language.order_phrases import drop_order_phrases
from trustnav.language.ordering import Constraint
from trustnav.language.tokens import T, Token, phrase_at, tokenize
from trustnav.language.vocabulary import Vocabulary


def _without_skipped(steps: list[Step], skipped: list[Mention]) -> list[Step]:
    """Drop the targets a person said to skip ("the oven, the sink... skip the oven")."""
    if not skipped:
        return steps  # the steps are frozen: nothing to copy
    keys = {mention_identity(m) for m in skipped}
    return [
        replace(step, targets=tuple(m for m in step.targets if mention_identity(m) not in keys))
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
    return any(
        mention_identity(m) == mention_identity(mention) for step in steps for m in step.targets
    )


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
    named = any(m.head or m.room for step in steps for m in step.targets)
    if discourse.taken_back and not named:  # "Forget it, I'll do it", "never mind, Dad's
        return ParsedInstruction(
            cancelled_by=discourse.taken_back, notes=tuple(notes)
        )  # found them"
    return normalised(
        ParsedInstruction(
            steps=tuple(step for step in steps if step.targets),
            excluded=tuple(read.excluded)
            + tuple(m for m in read.skipped if not _names_a_target(m, read.steps)),
            avoided=tuple(read.avoided),
            order_conflict=read.order_conflict
            or _order_unread(tokens, steps)
            or _chosen_by_a_condition(tokens, steps)
            or _measure_unread(tokens, steps),
            notes=tuple(notes),
        )
    )


def _order_unread(tokens: list[Token], steps: list[Step]) -> OrderContradiction | None:
    """Order words no rule places ("in between", "but not before"), said of two or more
    targets: the order is asked about, never guessed."""
    if sum(len(step.targets) for step in steps) < 2 and not any(map(_is_set, steps)):
        return None
    said = _said(  # "go round the sofa" is unread; "go round the freezers" visits them all
        tokens,
        ENGLISH.order_words_unread_by_first,
        lambda at: not _plural_at(tokens, at),
    )
    return OrderContradiction("unread", said) if said else None


def _chosen_by_a_condition(tokens: list[Token], steps: list[Step]) -> OrderContradiction | None:
    """ "If the back door is open go to it, otherwise the front door": which targets are meant
    depends on what the gate cannot see, so it asks ("she won't settle otherwise" chooses
    nothing: nothing follows it)."""
    if not steps:
        return None
    said = _said(
        tokens,
        ENGLISH.conditional_choices_by_first,
        lambda at: at < len(tokens) and tokens[at].text not in _ENDS,
    )
    return OrderContradiction("conditional", said) if said else None


def _measure_unread(tokens: list[Token], steps: list[Step]) -> OrderContradiction | None:
    """ "every lamp over 50 watts": a threshold on a measure, which this reading does not apply;
    asked about, never every one visited."""
    if not steps:
        return None
    said = _said(
        tokens,
        ENGLISH.measure_comparisons_by_first,
        lambda at: at < len(tokens) and _is_number(tokens[at]),
        with_next=True,
    )
    return OrderContradiction("measure", said) if said else None


def _said(
    tokens: list[Token],
    by_first: Mapping[str, tuple[tuple[str, ...], ...]],
    then: Callable[[int], bool],
    with_next: bool = False,
) -> tuple[str, ...]:
    """The words of the first phrase of a table said in ``tokens`` where ``then`` accepts the
    index right after it (``len(tokens)`` at the end), or ()."""
    for i in range(len(tokens)):
        phrase = phrase_at(tokens, i, by_first)
        if phrase is None:
            continue
        after = i + len(phrase)
        if then(after):
            return (" ".join(t.text for t in tokens[i : after + (1 if with_next else 0)]),)
    return ()


def _plural_at(tokens: list[Token], at: int) -> bool:
    """Whether the noun phrase starting at ``at`` ends in a plural ("the dining chairs")."""
    return any(t.plural for t in tokens[at : at + 3] if t.cls is T.KIND)


_ENDS = frozenset(". ! ?".split())


def _is_number(token: Token) -> bool:
    return token.text.replace(".", "", 1).isdigit() or token.text in ENGLISH.number_words


def _list_items_dropped(tokens: list[Token]) -> tuple[list[Token], list[int]]:
    """ "1) the sofa 2) the tv 3) the bookshelf. Scrap item 3": the numbers of the items the
    person drops, and the tokens without those words."""
    if all(t.text not in ENGLISH.dropping_verbs for t in tokens):
        return list(tokens), []  # nothing is dropped (most instructions): one test per word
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
    phrases = drop_order_phrases(tokens)
    read = linearise(split_clauses(phrases.kept), phrases.any_order, phrases.whichever)
    read.farthest_first = phrases.farthest_first
    if phrases.undecided and read.order_conflict is None:
        read.order_conflict = OrderContradiction("conditional", ("whichever",))
    return read


def parse_fragment(text: str, vocabulary: Vocabulary) -> Mention | None:
    """The first mention in a short answer such as "the one in the kitchen" or "the red one"."""
    tokens, _ = tokenize(text, vocabulary)
    targets = ClauseParser(tokens).parse(keep_headless=True).targets
    return targets[0] if targets else None
