"""Phrasings that say how to order a list rather than what to visit ("in any order",
"whichever is closer first", "farthest one first"): found and taken out before clauses are cut."""

from __future__ import annotations

from dataclasses import dataclass, field

from trustnav.language.patterns import Matcher, Rule, Tok, of, words
from trustnav.language.tokens import T, Token

_ANY_ORDER_TRIGGERS = frozenset(
    "any whatever whichever particular best efficient optimal convenient shortest quickest "
    "fastest sensible smart".split()
)
_AS_WRITTEN_TRIGGERS = frozenset("this that same given listed mentioned".split())
_COMPARING = frozenset(
    "is are closer closest nearer nearest farther farthest further furthest".split()
)


def drop_order_phrases(tokens: list[Token]) -> OrderPhrases:
    """Remove "in any order", "whichever is closer first" (the rules of
    ``ORDER_PHRASE_RULES``): the kept tokens and the sentences those phrases mark."""
    state = OrderPhrases(tokens)
    i = 0
    while i < len(tokens):
        state.at = i
        found = ORDER_PHRASE_MATCHER.first_match(state, tokens, i)
        if found is None:
            state.kept.append(tokens[i])
            i += 1
            continue
        rule, end = found
        rule.action(state, i, end)
        i = end
    return state


@dataclass(slots=True)
class OrderPhrases:
    """The tokens kept so far and the sentences said to have no order."""

    tokens: list[Token]
    kept: list[Token] = field(default_factory=list)
    any_order: set[int] = field(default_factory=set)
    whichever: set[int] = field(default_factory=set)
    """Sentences with "whichever is closer (first)": the list it follows has no order."""
    sentence: int = 0
    farthest_first: bool = False
    undecided: bool = False
    """ "whichever has the remote on it": a choice the gate cannot make."""
    at: int = 0
    """Where the rules are being tried."""


def _count_sentence(s: OrderPhrases, i: int, end: int) -> None:
    s.sentence += 1
    s.kept.append(s.tokens[i])


def _whichever_kind(s: OrderPhrases, i: int, end: int) -> None:
    """ "whichever sink is closer": the nearest sink; "whichever window is farthest away": the
    farthest window."""
    far = any(t.text in _FARTHER for t in s.tokens[i + 2 : end])
    word, cls = ("farthest", T.FARTHEST) if far else ("nearest", T.NEAREST)
    after = s.tokens[end] if end < len(s.tokens) else None
    then = s.tokens[end + 1].text if end + 1 < len(s.tokens) else ""
    named = after is not None and (
        after.cls in {T.DEFINITE, T.INDEFINITE} or after.text in _TO and then not in _WHERE_I_AM
    )
    if after is not None and named:
        s.kept.append(s.tokens[i + 1])  # "whichever plant is nearest the washer": the plant
        s.kept.append(Token(text=word, word=word, cls=cls))  # nearest to the washer
        if after.text not in _TO:
            s.kept.append(Token(text="to", word="to", cls=T.PREPOSITION))
        return
    s.kept.append(Token(text=word, word=word, cls=cls))
    s.kept.append(s.tokens[i + 1])


_TO = frozenset({"to", "from"})
_WHERE_I_AM = frozenset("there here you me".split())
""""whichever window is closest from there": from where the robot is then, no reference."""


_FARTHER = frozenset("farther farthest further furthest".split())


def _by_distance(tokens: list[Token], at: int) -> bool:
    """ "whichever is closer", "whichever you like": a choice by distance, or left to the
    robot; "whichever has the ice cream in it" is neither."""
    said = []
    for token in tokens[at + 1 :]:
        if token.cls in {T.PUNCT, T.FIRST}:
            break
        said.append(token.text)
    return not said or any(w in _DISTANCE for w in said) or set(said) <= _LEFT_TO_THE_ROBOT


_DISTANCE = frozenset(
    "closer closest nearer nearest nearby near farther farthest further furthest quicker "
    "quickest shorter shortest easier easiest handier handiest convenient".split()
)
_LEFT_TO_THE_ROBOT = (
    frozenset(
        "you like want prefer fancy choose pick think one ones is are it that this most order "
        "sequence way works suits".split()
    )
    | _ANY_ORDER_TRIGGERS
)


def _undecided(s: OrderPhrases, i: int, end: int) -> None:
    """ "whichever wardrobe has my jacket in it": the wardrobe, which one undecided (asked);
    after a list or a set, which of them is asked."""
    kind = s.tokens[i + 1] if i + 1 < end else None
    if kind is not None and kind.cls is T.KIND:
        s.kept.extend([Token(text="the", word="the", cls=T.DEFINITE), kind])
    else:  # "the two bookshelves - whichever has the remote on it": which of them is asked
        s.undecided = True


def _no_order(s: OrderPhrases, i: int, end: int) -> None:
    s.any_order.add(s.sentence)


def _whichever_first(s: OrderPhrases, i: int, end: int) -> None:
    s.whichever.add(s.sentence)


def _farthest_first(s: OrderPhrases, i: int, end: int) -> None:
    s.any_order.add(s.sentence)
    s.farthest_first = True


_ORDER_WORDS_BEFORE = (
    _ANY_ORDER_TRIGGERS | _AS_WRITTEN_TRIGGERS | {"in", "the", "no", "an", "a", "of"}
)


def _in_any_order(s: OrderPhrases, i: int, end: int) -> None:
    """ "in any order" marks the sentence; "in the order given" only goes: a look back at the
    words before "order", which are dropped with it."""
    if any(t.text in _ANY_ORDER_TRIGGERS for t in s.kept[-3:]):
        s.any_order.add(s.sentence)
    while s.kept and s.kept[-1].text in _ORDER_WORDS_BEFORE:
        s.kept.pop()


_UP_TO_A_BREAK = Tok(not_classes=frozenset({T.PUNCT, T.FIRST}), star=True)

ORDER_PHRASE_RULES: tuple[Rule[OrderPhrases], ...] = (
    Rule("sentence end", (words(". ! ? ;", T.PUNCT),), _count_sentence),
    Rule(
        "whichever sink is closer",
        (words("whichever"), of(T.KIND), Tok(texts=_COMPARING, star=True)),
        _whichever_kind,
        when=lambda s: _by_distance(s.tokens, s.at + 1),
    ),
    Rule(
        "whichever is closer first",
        (words("whichever"), _UP_TO_A_BREAK, of(T.FIRST)),
        _whichever_first,
    ),
    Rule(
        "whichever is closer",
        (words("whichever"), _UP_TO_A_BREAK),
        _whichever_first,
        when=lambda s: _by_distance(s.tokens, s.at),
    ),
    Rule(  # "whichever has the ice cream in it", "whichever one is free": a choice the gate
        "whichever, by what cannot be seen",  # cannot make; "A or B" is asked about
        (words("whichever"), _UP_TO_A_BREAK),
        _undecided,
    ),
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

ORDER_PHRASE_MATCHER = Matcher(ORDER_PHRASE_RULES)
