"""Token patterns: phrasing rules as rows of a table, matched in their declared order.

A rule names a phrasing ("before that", "start with"), the tokens that make it, the tokens that
must follow without being consumed, and what the parser does when it is seen. The first rule
whose pattern matches at a position wins, so the order of a table is part of its meaning. Rules
are indexed by what their first element can match (its words, or else its token classes), so a
token costs one dictionary look-up, not a scan of the table.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Generic, TypeVar

from trustnav.language.tokens import T, Token

State = TypeVar("State")


@dataclass(frozen=True, slots=True)
class Tok:
    """One element of a pattern: a token whose word and class pass these tests.

    ``texts`` / ``classes`` restrict what matches (None: anything); ``not_texts`` /
    ``not_classes`` exclude. ``star`` matches zero or more such tokens, greedily and without
    backtracking. ``end_ok`` lets the element match the end of the clause (no token at all).
    ``plural`` restricts the token's grammatical number.
    """

    texts: frozenset[str] | None = None
    classes: frozenset[T] | None = None
    not_texts: frozenset[str] = frozenset()
    not_classes: frozenset[T] = frozenset()
    star: bool = False
    end_ok: bool = False
    plural: bool | None = None
    """If set, the token's number must be this ("of the two beds": a plural)."""

    def accepts(self, token: Token) -> bool:
        return (
            (self.texts is None or token.text in self.texts)
            and (self.classes is None or token.cls in self.classes)
            and token.text not in self.not_texts
            and token.cls not in self.not_classes
            and (self.plural is None or token.plural is self.plural)
        )


def words(text: str, *classes: T, star: bool = False, end_ok: bool = False) -> Tok:
    """An element matching one of the space-separated words (of the given classes, if any)."""
    return Tok(
        texts=frozenset(text.split()),
        classes=frozenset(classes) or None,
        star=star,
        end_ok=end_ok,
    )


def of(*classes: T, star: bool = False, end_ok: bool = False) -> Tok:
    """An element matching a token of one of the classes."""
    return Tok(classes=frozenset(classes), star=star, end_ok=end_ok)


Action = Callable[[State, int, int], None]
"""What a rule does: called with the parser state, the match's start and its end (exclusive)."""
Guard = Callable[[State], bool]


@dataclass(frozen=True, slots=True)
class Rule(Generic[State]):
    """A named phrasing: ``pattern`` is consumed, ``ahead`` must follow and is left in place."""

    name: str
    pattern: tuple[Tok, ...]
    action: Action[State]
    ahead: tuple[Tok, ...] = ()
    when: Guard[State] | None = None
    """An extra condition on the parser state; when it fails, the next rule is tried."""
    ends: bool = False
    """The phrase being read ends after this rule (with an empty pattern: before ``ahead``)."""

    def end(self, tokens: Sequence[Token], i: int) -> int | None:
        """Where the consumed part ends if the rule's tokens match at ``i``, else None."""
        j = _match(self.pattern, tokens, i)
        if j is None or _match(self.ahead, tokens, j) is None:
            return None
        return j


def _match(elements: tuple[Tok, ...], tokens: Sequence[Token], i: int) -> int | None:
    for element in elements:
        if element.star:
            while i < len(tokens) and element.accepts(tokens[i]):
                i += 1
        elif i < len(tokens):
            if not element.accepts(tokens[i]):
                return None
            i += 1
        elif not element.end_ok:
            return None
    return i


_Candidate = tuple["Rule[State]", "Guard[State] | None", tuple[Tok, ...], int, tuple[Tok, ...], int]
"""A rule that may match at a token: its guard, what is left of its pattern to test and from
where (after the token), and what is left of its lookahead and from where (after the end)."""


class Matcher(Generic[State]):
    """The rules of one table, indexed by their first element; the first that matches wins."""

    def __init__(self, rules: Iterable[Rule[State]]) -> None:
        self.rules = tuple(rules)
        if len({rule.name for rule in self.rules}) != len(self.rules):
            raise ValueError("every rule of a table needs its own name")
        self._texts = frozenset(
            w for rule in self.rules if (first := _first(rule)).texts for w in first.texts
        )
        self._candidates: dict[tuple[str | None, T], tuple[_Candidate[State], ...]] = {}

    def candidates(self, token: Token) -> tuple[_Candidate[State], ...]:
        """The rules that may match at ``token``, in table order (cached per word and class)."""
        key = (token.text if token.text in self._texts else None, token.cls)
        found = self._candidates.get(key)
        if found is None:
            found = tuple(_candidate(r) for r in self.rules if _may_start(_first(r), *key))
            self._candidates[key] = found
        return found

    def first_match(
        self, state: State, tokens: Sequence[Token], i: int
    ) -> tuple[Rule[State], int] | None:
        """The first rule whose guard and tokens hold at ``i``, and where its match ends.

        Guards are pure tests of the state, so they are asked first: they are the cheaper test."""
        token = tokens[i]  # the cache looked up here: this runs for every token of a phrase
        found = self._candidates.get((token.text if token.text in self._texts else None, token.cls))
        if found is None:
            found = self.candidates(token)
        for rule, when, rest, skip, ahead, ahead_skip in found:
            if when is not None and not when(state):
                continue
            end = _match(rest, tokens, i + skip) if rest else i + skip
            if end is None:
                continue
            if not ahead or _match(ahead, tokens, end + ahead_skip) is not None:
                return rule, end
        return None


def _candidate(rule: Rule[State]) -> _Candidate[State]:
    """The index decides a first element exactly unless it excludes words; for the others only
    the rest of the pattern (or, for a rule that consumes nothing, of the lookahead) is tested."""
    skip = 0 if _first(rule).not_texts else 1
    if rule.pattern:
        return rule, rule.when, rule.pattern[skip:], skip, rule.ahead, 0
    return rule, rule.when, (), 0, rule.ahead[skip:], skip


def _first(rule: Rule[State]) -> Tok:
    """The element a rule's match starts with; a rule that consumes nothing must end the phrase
    (or a loop over the tokens would never move)."""
    elements = rule.pattern + rule.ahead
    if not elements or elements[0].star:
        raise ValueError(f"rule {rule.name!r} must start with one plain token")
    if not rule.pattern and not rule.ends:
        raise ValueError(f"rule {rule.name!r} consumes nothing, so it must end the phrase")
    return elements[0]


def _may_start(element: Tok, text: str | None, cls: T) -> bool:
    """Whether a token of this class, and of this word (None: a word no rule names), may match."""
    if element.texts is not None and (text is None or text not in element.texts):
        return False
    if text is not None and text in element.not_texts:
        return False
    classes_ok = element.classes is None or cls in element.classes
    return classes_ok and cls not in element.not_classes
