"""Cutting an instruction's tokens into clauses, each remembering how it is ordered against
its neighbours (then / before / after / first / no cue): one pass of the clause rules."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from trustnav.language.lexicon import ENGLISH
from trustnav.language.patterns import Action, Matcher, Rule, Tok, of, words
from trustnav.language.text import ARROWS
from trustnav.language.tokens import DETERMINERS_OR_ALL, NP_START, VERBS, T, Token


class Cue(Enum):
    __hash__ = object.__hash__  # members are singletons; Enum's own hash of the name is slow

    NONE = "none"  # joined by "and" or a comma: the same run, in the order given
    SEQUENCE = "sequence"  # then, next, a new sentence: after the previous clause
    CONTRAST = "contrast"  # "but ...": a new step, unless a cue says otherwise
    BEFORE_PREVIOUS = "before_previous"  # "but before that": just before the previous clause
    AFTER_PREVIOUS = "after_previous"  # "X after Y": Y goes before X
    SUBORDINATE_BEFORE = "subordinate_before"  # "Before Y, X": Y goes after X
    SUBORDINATE_AFTER = "subordinate_after"  # "After Y, X" / "Once Y, X": Y, then X
    AFTER_SENTENCE = "after_sentence"  # "X, but only after Y": Y before the whole sentence
    ALTERNATIVE = "alternative"  # "A or B": one of them
    BEFORE_NEXT = "before_next"  # "X before Y": Y after X; X just before Y if Y was named before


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
    asked: bool = False
    """Ends with a question mark: "And the kettle?" goes on asking what the question before did."""
    condition: bool = False
    """Opened by "if" / "in case": it names no target, but sets the scene as a statement does."""
    opens_main: bool = False
    """Cut by a comma or a verb: "Before A, go to B" / "Before A check B" starts the main clause."""


_NAMING = frozenset({T.KIND, T.UNKNOWN, T.ADJECTIVE, T.ROOM, T.ROOM_GENERIC, T.OBJECT_ID})
_PURPOSE_ENDS = frozenset({T.SEQUENCE, T.BEFORE, T.AFTER, T.FIRST})
_NAMED_KINDS = frozenset({T.KIND, T.OBJECT_ID})
_PLAIN_CUES = frozenset({Cue.NONE, Cue.CONTRAST, Cue.SEQUENCE})
"""The cues a more specific one replaces (". But before that, ...")."""
_END_VERBS = frozenset("finish finishing end ending".split())
_START_VERBS = frozenset("start starting begin beginning".split())
_CORRECTIONS = frozenset("no sorry wait oops rather mean correction scratch actually".split())
_END_LINKS = frozenset("at with by up in".split())


def split_clauses(tokens: list[Token]) -> list[Clause]:
    """Cut the tokens into clauses by the phrasing rules of ``CLAUSE_RULES``, in one pass."""
    splitter = _Splitter(tokens)
    i = 0
    while i < len(tokens):
        if splitter.in_purpose(tokens[i]):
            i += 1
            continue
        splitter.at = i
        found = CLAUSE_MATCHER.first_match(splitter, tokens, i)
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
        return any(t.cls in NP_START or t.cls is T.ANAPHOR for t in self.current.tokens)

    def started(self) -> bool:
        return bool(self.clauses or self.current.tokens)

    def close(self, next_cue: Cue) -> None:
        if self.current.tokens or self.current.first:
            self.clauses.append(self.current)
            self.current = Clause(next_cue, self.sentence)
        elif next_cue is not Cue.NONE and (self.current.cue in _PLAIN_CUES):
            self.current.cue = next_cue  # ". But before that, ...": the specific cue wins

    def verb_opens_main(self) -> bool:
        """A verb after the clause named something, unless it follows "to" ("go to find") or
        "where we" ("the cupboard where we keep the glasses": what the cupboard holds)."""
        return (
            self.has_content()
            and not _after_to(self.current)
            and not _after_where(self.current)
            and not (self.current.condition and _verb_of_the_condition(self.current))
        )

    def after_a_target(self) -> bool:
        """Something was named before, in this clause or an earlier one ("the kettle | to
        make tea"); "I need you to make your way to X" named nothing yet."""
        return self.has_content() or any(t.cls in NP_START for c in self.clauses for t in c.tokens)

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
        starts = sum(t.cls in DETERMINERS_OR_ALL for t in rest)
        return starts <= 1 and not any(t.cls in VERBS or t.cls is T.PUNCT for t in rest)

    def after_a_noun(self) -> bool:
        """The clause so far ends with a noun: "the back door | the front door last"."""
        tokens = self.current.tokens
        return bool(tokens) and tokens[-1].cls in _NAMED_KINDS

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


def _corrects_the_one_before(s: _Splitter, i: int, end: int) -> None:
    s.current.correction = True


def _end_sentence(s: _Splitter, i: int, end: int) -> None:
    s.current.asked = s.tokens[i].text == "?"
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


def _condition(s: _Splitter, i: int, end: int) -> None:
    """A condition is a clause of its own ("go to it if the back door is open")."""
    s.close(Cue.NONE)
    s.current.condition = True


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
_BACK_REFERENCES_ALL = "that this these those it them"
_AM = frozenset("am is are was were".split())
_RELATIVES = frozenset("that this these those which".split())
"""Not a new noun phrase after a noun: "the lamp that is next to the bed"."""
_LAST_FOLLOWERS = (T.PUNCT, T.CONJUNCTION, T.BUT, T.SEQUENCE, T.FIRST, T.BEFORE, T.AFTER, T.FILLER)
_ON_THE_WAY = of(T.FILLER, T.VERB, T.PRONOUN, star=True)
"""Between "before" and "that": "before doing that", "before you do that"."""


def _purpose(s: _Splitter, i: int, end: int) -> None:
    s.purpose = True  # "the kettle to make grandad a cuppa": skipped to the next break


_VERB_LIKE = frozenset({T.PURPOSE_VERB, T.UNKNOWN})
"""After "to", what is not a place: "to descale it", "to water the plant"."""
_NOT_VERBS = frozenset("either both neither".split())
_A_WAY_OF_GOING = frozenset("sure your my way".split())
"""After "to make": "make your way", "make sure" go on asking, they give no reason."""

CLAUSE_RULES: tuple[Rule[_Splitter], ...] = (
    # corrections: the person takes back the target just named
    Rule(
        "I mean, before an order word",  # "then, I mean after that, the wardrobe": the order
        (words("i"), words("mean meant")),  # word is corrected, not the target
        _drop,
        ahead=(of(T.AFTER, T.SEQUENCE, T.BEFORE, T.FIRST, T.ONCE),),
    ),
    Rule(
        "X, I mean",  # "the blue one, the blue armchair I mean": it replaces the one before
        (words("i"), words("mean meant")),
        _corrects_the_one_before,
        ahead=(of(T.PUNCT, T.CONJUNCTION, end_ok=True),),
        when=_Splitter.has_content,
    ),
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
        "actually before a break",  # "skip the bin actually - then the chair": no correction
        (words("actually"),),
        _drop,
        ahead=(of(T.PUNCT, end_ok=True),),
        when=_Splitter.has_content,
    ),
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
    Rule("a condition", (of(T.CONDITION),), _condition),  # "if the back door is open, ..."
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
    Rule(
        "a subject right after a noun",  # "go to the kids desk i left my pens"
        (words("i we he she they"),),
        _next_phrase,
        when=_Splitter.after_a_noun,
    ),
    Rule(
        "there is, after something named",  # "In the room with the piano there's a bookshelf"
        (words("there"), words("is are was were")),
        _next_phrase,
        when=_Splitter.has_content,
    ),
    # ordering cues
    *(
        Rule(  # "Go to the tv first; the one after that is the sofa"
            f"the one {which} that is",
            (
                words("the"),
                words("one"),
                of(cls),
                words("that this it"),
                words("is should will must would", star=True),
                words("be", star=True),
            ),
            _closes(cue),
        )
        for which, cls, cue in (
            ("after", T.AFTER, Cue.SEQUENCE),
            ("before", T.BEFORE, Cue.BEFORE_PREVIOUS),
        )
    ),
    Rule("at last (finally)", (words("at"), words("last")), _closes(Cue.SEQUENCE)),
    Rule("last", (words("last"),), _last, ahead=(of(*_LAST_FOLLOWERS, end_ok=True),)),
    Rule("then", (of(T.SEQUENCE),), _closes(Cue.SEQUENCE)),
    Rule("first", (of(T.FIRST),), _first),
    Rule("but", (of(T.BUT),), _closes(Cue.CONTRAST)),
    Rule(
        "before either",  # "the kettle; after that, the fridge; but before either, the oven"
        (
            of(T.BEFORE),
            words("either both"),
            words("of", star=True),
            words("them those", star=True),
        ),
        _start_with,
        ahead=(Tok(not_classes=_NAMING, end_ok=True),),
    ),
    Rule(
        "before all of that",  # "..., and before any of that, the kettle": the kettle first
        (of(T.BEFORE), words("any all"), words("of", star=True), words(_BACK_REFERENCES_ALL)),
        _start_with,
        ahead=(Tok(not_classes=_NAMING, end_ok=True),),
    ),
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
    Rule("X before Y", (of(T.BEFORE),), _closes(Cue.BEFORE_NEXT), when=_Splitter.has_content),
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
        "after to (afterwards)",  # "the TV, after to the balcony table": then the table
        (of(T.AFTER),),
        _closes(Cue.SEQUENCE),
        ahead=(words("to"),),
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

CLAUSE_MATCHER = Matcher(CLAUSE_RULES)


def _after_to(clause: Clause) -> bool:
    return bool(clause.tokens) and clause.tokens[-1].text == "to"


def _verb_of_the_condition(clause: Clause) -> bool:
    """ "if you can't find the remote", "if it's going to rain": the verb is the condition's."""
    return bool(clause.tokens) and clause.tokens[-1].text in _LEADS_TO_A_VERB


_LEADS_TO_A_VERB = frozenset(
    "can could will would should not do does did you we i they he she it is are was were am be "
    "has have had".split()
)


def _after_where(clause: Clause) -> bool:
    said = clause.tokens[-2:]
    return len(said) == 2 and said[0].text == "where" and said[0].cls is said[1].cls is T.PRONOUN
