"""What a person takes back, only says, or wants kept clear: read before any target is.

People cancel ("Go to the oven. Actually, never mind."), skip ("skip the lamp"), tell the robot
what to keep clear of ("without going through the garage") and say things that are not requests
("I'll iron my shirts later"). These rules rewrite the token stream (cancellations, avoidance)
or judge a clause (statements), from the phrase tables in :mod:`trustnav.language.lexicon`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from trustnav.language.lexicon import ENGLISH
from trustnav.language.tokens import (
    DETERMINERS,
    NAMED_THINGS,
    NOUNISH,
    VERBS,
    T,
    Token,
    join_phrases,
    matches,
)

_QUIET = frozenset({T.PUNCT, T.FILLER, T.PRONOUN})
"""What may follow an end-only cancellation ("... Stop! Thanks.")."""
_KEPT = (
    ENGLISH.request_markers
    | ENGLISH.copulas
    | ENGLISH.hedges
    | ENGLISH.wishes
    | ENGLISH.predicate_starts
    | ENGLISH.auxiliaries
    | ENGLISH.frequency_adverbs
    | ENGLISH.participles_of_going
    | ENGLISH.time_nouns  # "the dough needs ten minutes": how long, no wish
    | {"know"}
)
_LINKS = frozenset("that which who".split())
_NOUN_OPENERS = frozenset(
    {T.DEFINITE, T.INDEFINITE, T.ALL, T.KIND, T.UNKNOWN, T.ROOM, T.PRONOUN, T.ANAPHOR}
)
_OBJECT_PRONOUNS = frozenset("that this it everything all them".split())
_TAKEN_BACK_OBJECTS = _OBJECT_PRONOUNS | {"about"}  # "cancel that", "forget about it"
_NOT_REPORTERS = _OBJECT_PRONOUNS | ENGLISH.robot_words


_STATEMENT_SUBJECTS_OR_YOU = ENGLISH.statement_subjects | {"you"}
_OPENERS_BY_FIRST = {
    first: tuple(p for p in ENGLISH.statement_openers if p[0] == first)
    for first in {p[0] for p in ENGLISH.statement_openers}
}
"""First word -> the statement openers it starts, in table order: one look-up per clause."""


def statement_opener(words: tuple[str, ...] | list[str]) -> tuple[str, ...]:
    """The first statement opener ("there is", "i think") that ``words`` begin with, or ()."""
    if not words:
        return ()
    return next((p for p in _OPENERS_BY_FIRST.get(words[0], ()) if tuple(words[: len(p)]) == p), ())


@dataclass
class Discourse:
    tokens: list[Token]
    taken_back: str | None = None
    """The last cancellation as said ("never mind"): everything before it was taken back."""
    notes: list[str] = field(default_factory=list)

    @property
    def cancelled(self) -> bool:
        """Everything asked was taken back and nothing new followed."""
        return self.taken_back is not None and not _has_content(self.tokens)


def read_discourse(tokens: list[Token]) -> Discourse:
    """Apply cancellations (the last one wins), then mark idioms, avoidance phrases, times."""
    tokens, taken_back, notes = _cancel(tokens)
    tokens = _mark_times(_mark_avoidance(_read_idioms(tokens)))
    return Discourse(tokens=tokens, taken_back=taken_back, notes=notes)


def _read_idioms(tokens: list[Token]) -> list[Token]:
    """ "keep an eye on the tv" is "check the tv"; "a bit" says how much, not what."""

    def as_one_word(phrase: tuple[str, ...]) -> Token:
        meaning = ENGLISH.idioms[phrase]
        said = meaning or " ".join(phrase)
        return Token(text=said, word=said, cls=T.VERB if meaning else T.FILLER)

    return join_phrases(tokens, ENGLISH.idioms_by_first, as_one_word)


_NOT_TIME = frozenset({T.KIND, T.ROOM, T.OBJECT_ID})
_BARE_TIME_LEADS = frozenset("before after till until by".split())
_TIME_WORDS = ENGLISH.until_last | ENGLISH.times_when_bare | ENGLISH.time_nouns
"""The words :func:`_mark_times` starts from: the other tokens are passed over."""
_TIME_LEAD_INS = ENGLISH.time_lead_ins | ENGLISH.number_words.keys()


def _mark_times(tokens: list[Token]) -> list[Token]:
    """ "at dusk", "this morning", "on Tuesday", "till last": when, not what. A time and the
    words that lead into it become fillers; a map's own word ("night stand") is never a time."""
    for i, token in enumerate(tokens):
        if token.text not in _TIME_WORDS:
            continue  # each reading below starts at a word of _TIME_WORDS (add new tables there)
        if (
            token.text in ENGLISH.until_last
            and i + 1 < len(tokens)
            and tokens[i + 1].text == "last"
        ):
            token.cls = T.FILLER  # "leave the oven till last"
            continue
        if token.text in ENGLISH.times_when_bare and i and tokens[i - 1].text in _BARE_TIME_LEADS:
            token.cls = tokens[i - 1].cls = T.FILLER  # "she'd like a new one before bed"
            continue
        if token.text not in ENGLISH.time_nouns or token.cls in _NOT_TIME:
            continue
        token.cls = T.FILLER
        back = i - 1
        while back >= 0 and tokens[back].text in _TIME_LEAD_INS:
            tokens[back].cls = T.FILLER
            back -= 1
    return tokens


def _cancel(tokens: list[Token]) -> tuple[list[Token], str | None, list[str]]:
    notes: list[str] = []
    taken_back: str | None = None
    i = 0
    while i < len(tokens):
        match = _cancel_at(tokens, i) if tokens[i].text in _CANCEL_FIRSTS else None
        if match is None:
            i += 1
            continue
        end, phrase = match
        named = _named_object(tokens, end) if phrase in ENGLISH.cancel_takes_object else None
        if named is not None:  # "never mind the sofa": skip the sofa, keep the rest
            skip = Token(text="skip", word="skip", cls=T.SKIP)
            tokens = tokens[:i] + [skip] + tokens[named:]
            i += 1
            continue
        while end < len(tokens) and tokens[end].text in _TAKEN_BACK_OBJECTS:
            end += 1  # "cancel that", "forget about it"
        if _refinement_follows(tokens, end):  # "the desk in bedroom two, scratch that, the one
            no = Token(text="no", word="no", cls=T.FILLER)  # in bedroom three": a correction
            tokens = tokens[:i] + [no] + tokens[end:]
            i += 1
            continue
        taken_back = " ".join(t.text for t in tokens[i:end])
        notes.append(f'"{taken_back}" cancels what came before it')
        tokens = tokens[end:]
        i = 0
    return tokens, taken_back, notes


_CANCEL_FIRSTS = frozenset(ENGLISH.cancel_by_first) | frozenset(ENGLISH.cancel_at_end_by_first)
"""The words a cancellation phrase starts with: only there is one looked for (a phrase table
that :func:`_cancel_at` reads is listed here too)."""


def _cancel_at(tokens: list[Token], i: int) -> tuple[int, tuple[str, ...]] | None:
    """The end of a cancellation phrase starting at ``i``, and the phrase."""
    first = tokens[i].text
    said_by_someone = i > 0 and tokens[i - 1].text in _STATEMENT_SUBJECTS_OR_YOU
    for phrase in ENGLISH.cancel_by_first.get(first, ()):
        if matches(tokens, i, phrase) and not said_by_someone:  # "I forget which one"
            return i + len(phrase), phrase
    at_end = ENGLISH.cancel_at_end_by_first.get(first, ())
    if not at_end or (i > 0 and tokens[i - 1].text in _STATEMENT_SUBJECTS_OR_YOU):
        return None  # "if you don't mind"
    for phrase in at_end:
        end = i + len(phrase)
        if matches(tokens, i, phrase) and _nothing_asked_after(tokens[end:]):
            return end, phrase
    return None


def _nothing_asked_after(tokens: list[Token]) -> bool:
    """Only punctuation and fillers follow, or statements that name nothing ("..., or actually
    don't, I'll go myself in a minute")."""
    clause: list[Token] = []
    for token in [*tokens, Token(text=".", word=".", cls=T.PUNCT)]:
        if token.cls is not T.PUNCT:
            clause.append(token)
            continue
        said = [t for t in clause if t.cls not in _QUIET]
        taken_back = bool(said) and (
            _cancel_at(said, 0) is not None
            or tuple(t.text for t in said) in ENGLISH.cancel_confirmations  # "stop... leave it"
        )
        if said and not taken_back and (_names_a_thing(said) or not is_statement(clause)):
            return False
        clause = []
    return True


def _names_a_thing(tokens: list[Token]) -> bool:
    return any(t.cls in NAMED_THINGS for t in tokens)


def _refinement_follows(tokens: list[Token], j: int) -> bool:
    rest = [t.text for t in tokens[j : j + 3] if t.cls is not T.PUNCT]
    return len(rest) >= 2 and rest[0] in {"the", "that"} and rest[1] in {"one", "other"}


def _named_object(tokens: list[Token], j: int) -> int | None:
    """Where the thing named right after "never mind" / "forget" starts, if a thing is named."""
    k = j
    while k < len(tokens) and tokens[k].cls in _BEFORE_A_NOUN:
        if tokens[k].text in _OBJECT_PRONOUNS:
            return None
        k += 1
    if k < len(tokens) and tokens[k].cls in NAMED_THINGS:
        return j
    return None


_BEFORE_A_NOUN = DETERMINERS | {T.ADJECTIVE, T.ALL}
_CONTENT = NOUNISH | {T.ROOM, T.ANAPHOR}


def _has_content(tokens: list[Token]) -> bool:
    return any(t.cls in _CONTENT for t in tokens)


def _mark_avoidance(tokens: list[Token]) -> list[Token]:
    """Collapse "without going through" and friends into one AVOID token; "avoid zone:
    nursery" (an operator's label) avoids the nursery."""
    tokens = join_phrases(
        tokens,
        ENGLISH.avoid_by_first,
        lambda phrase: Token(text=" ".join(phrase), word="avoid", cls=T.AVOID),
    )
    for i in range(len(tokens) - 2, 0, -1):
        labelled = tokens[i].cls is T.ROOM_GENERIC and tokens[i + 1].text == ":"
        if labelled and tokens[i - 1].cls is T.AVOID:
            del tokens[i : i + 2]
    return tokens


def is_statement(tokens: list[Token], opens_sentence: bool = False) -> bool:
    """A clause about the speaker or the world ("I'll iron my shirts later", "it's safe now").

    It opens with a subject pronoun and holds no word of a request ("you", "please", "need"),
    or with a noun phrase and what it does; an unknown verb form ("the cat sleeps on it") is
    read as one only at the start of a sentence, where a statement sets the scene.
    """
    kept = [t for t in tokens if t.cls is not T.FILLER or t.text in _KEPT]
    words = [t.text for t in kept]
    if statement_opener(words) or _reports(tokens):
        return True
    if not words or relays_a_request(tokens):
        return False
    if len(words) > 1 and words[0] in _POSSESSIVES and _is_person(kept[1]):
        kept, words = kept[1:], words[1:]  # "my husband says he left his drill on it"
    subject = words[0] in ENGLISH.statement_subjects or _is_person(kept[0])
    if subject and any(t.text in ENGLISH.speech_verbs for t in tokens[:4]):
        return True  # "Mum always said you should talk to plants": what someone said
    if (
        _is_person(kept[0])
        and any(w in ENGLISH.wishes for w in words[1:3])
        and any(t.text in _ASKED_PARTICIPLES for t in tokens)
    ):
        return False  # "Nana wants the lamp in the living room checked": her request
    thing_first = kept[0].cls in DETERMINERS and words[0] not in _OBJECT_PRONOUNS
    at = predicate_start(kept, opens_sentence) if thing_first else None
    if at is not None and not any(w in ENGLISH.addressing for w in words[:at]):
        return _describes(kept, opens_sentence)  # "my niece's folder should be on the desk"
    if opens_with_request_verb(tokens):
        return False
    asks_about = words[0] in ENGLISH.question_openers or (  # "is the back door locked?"
        words[0] in ENGLISH.wh_words and len(words) > 1 and words[1] in _QUESTION_AUXILIARIES
    )  # "where did I leave my phone?"
    if asks_about and len(words) > 1:
        return not any(w in ENGLISH.request_markers for w in words)
    if not subject:
        return _describes(kept, opens_sentence)
    if words[0] in ENGLISH.asked_people and _asks_someone(tokens):
        return False  # "perhaps someone could see to the clock": a request
    if any(w in ENGLISH.request_markers for w in words) or _wishes_to_go(kept):
        return False
    if len(words) > 1 and words[1] in ENGLISH.hedges:  # "I guess the sofa" names a target
        said = kept[2:]  # "I think a coat hanger fell down", "I think I left it there"
        return (
            any(w in ENGLISH.copulas for w in words[2:])
            or (len(words) > 2 and words[2] in ENGLISH.statement_subjects)
            or (bool(said) and _describes(said, opens_sentence=True))
        )
    return True


_POSSESSIVES = frozenset("my our your his her their the".split())


def _is_person(token: Token) -> bool:
    """A word for someone ("dad", "the tenant"), unless this home names a room after them
    ("Dad's Study": "Dad's armchair" is the armchair there)."""
    return token.cls is T.PRONOUN and token.text in ENGLISH.people_words


_RELAYING = ENGLISH.speech_verbs | frozenset("wants asked asks".split())


def relays_a_request(tokens: list[Token]) -> bool:
    """ "Dad says check the front door", "Mia wants you to look at the toy box", "she asked me
    to see to the lamps": a request passed on is a request; "he says he left it" is not."""
    said = [t for t in tokens if t.cls is not T.FILLER or t.text in _RELAYING]
    for i, token in enumerate(said[:4]):
        if token.text in _RELAYING:
            rest = said[i + 1 :]
            at = next((j for j, t in enumerate(rest) if t.text not in ENGLISH.relay_links), None)
            if at is None or rest[at].text.endswith("ed"):
                return False
            to_verb = at > 0 and rest[at - 1].text == "to" and rest[at].cls is T.UNKNOWN
            looks = rest[at].text in ENGLISH.looking_verbs  # not "you should talk to plants"
            return looks or to_verb  # "wants you to stand next to the bench"
    return False


def _reports(tokens: list[Token]) -> bool:
    """ "Checked the boiler at 6, fine", "Tom has done the bins": what was done already."""
    at = 0
    while at < min(len(tokens), 3) and (
        tokens[at].cls in _UNKNOWN_OR_PRONOUN
        and tokens[at].text not in _NOT_REPORTERS
        or tokens[at].text in _REPORT_LEADS
    ):
        at += 1
    return at < len(tokens) and tokens[at].text in ENGLISH.report_words


_UNKNOWN_OR_PRONOUN = frozenset({T.UNKNOWN, T.PRONOUN})
_REPORT_LEADS = frozenset("has have had already just".split())


def _asks_someone(tokens: list[Token]) -> bool:
    said = [t.text for t in tokens if t.text not in {"perhaps", "maybe", "possibly"}]
    return len(said) > 1 and said[1] in _ASKING_MODALS


_ASKING_MODALS = frozenset("could would can will might".split())


def _describes(tokens: list[Token], opens_sentence: bool) -> bool:
    """ "The match is on later", "the bulb keeps flickering", "the cat sleeps on the sofa": a
    noun phrase and what it does, with no verb before it that asks for anything."""
    if tokens[0].cls not in _NOUN_OPENERS:
        return False
    at = predicate_start(tokens, opens_sentence)
    if at is None:
        return False
    wish = next(
        (j for j in range(at, min(at + 2, len(tokens))) if tokens[j].text in ENGLISH.wishes), None
    )
    if wish is not None and not _a_time_follows(tokens, wish + 1):
        return False  # "both bikes in the garage need a look", "the washer might want checking"
    # "the sink should be checked", "the sofa is to be cleaned": a request in the passive
    return not any(t.text in _ASKED_PARTICIPLES for t in tokens[at + 1 : at + 4])


_ASKED_PARTICIPLES = ENGLISH.participles_of_going | ENGLISH.participles_of_chores
_HOW_LONG = frozenset({T.NUMBER, T.INDEFINITE, T.FILLER})


def _a_time_follows(tokens: list[Token], j: int) -> bool:
    """ "the dough needs ten minutes": how long, not a wish for the dough."""
    while j < len(tokens) and tokens[j].cls in _HOW_LONG:
        if tokens[j].text in ENGLISH.time_nouns:
            return True
        j += 1
    return False


def predicate_start(tokens: list[Token], opens_sentence: bool) -> int | None:
    """Where what is said about a clause's first noun phrase begins ("the fridge | sometimes
    doesn't close", "the back door | locked"), or None when a verb or a break comes first."""
    seen_noun = tokens[0].cls in _SUBJECT_WORDS  # "grandpa is asleep": a bare noun subject
    for i in range(1, len(tokens)):
        token, before = tokens[i], tokens[i - 1]
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        if seen_noun and before.text not in _LINKS:
            if _says_what_it_does(token, before, after, opens_sentence):
                return i
            if token.cls is T.UNKNOWN and before.cls is T.KIND and token.text.endswith(_STATES):
                return i  # "is the back door locked", "is the shower dripping"
        if token.cls is T.VERB or token.cls is T.PUNCT:
            return None
        if seen_noun and token.text == "where" and token.cls is T.PRONOUN:
            return None  # "the cupboard where we keep the glasses": a thing, by what it holds
        seen_noun = seen_noun or token.cls in _SUBJECT_WORDS
    return None


_STATES = ("ed", "ing")
_SUBJECT_WORDS = NOUNISH | {T.ROOM, T.ADJECTIVE}  # "the guests will do those"
_SAID_ABOUT = ENGLISH.predicate_starts | ENGLISH.auxiliaries | ENGLISH.frequency_adverbs
_ORDER_WORDS = frozenset({T.AFTER, T.BEFORE})
_AFTER_A_VERB = frozenset(
    {T.PREPOSITION, T.NEAR, T.DEFINITE, T.INDEFINITE, T.FILLER, T.PUNCT, T.ANAPHOR, T.PRONOUN}
)


def _says_what_it_does(
    token: Token, before: Token, after: Token | None, opens_sentence: bool
) -> bool:
    """A verb right after the subject: a modal, an auxiliary, a frequency adverb, a past form,
    or an unknown word in -s after a singular noun and before what a verb takes ("the cat
    sleeps on the sofa", "the sink drains slowly")."""
    if (
        token.text in _SAID_ABOUT
        or token.text in ENGLISH.irregular_past
        or token.text in ENGLISH.speech_verbs
    ):
        return True
    if token.cls is not T.UNKNOWN or len(token.text) < 4 or not opens_sentence:
        return False
    if token.text.endswith("ed"):
        return True  # "the power flickered", "the cat knocked things over"
    return (
        token.text.endswith("s")
        and before.cls in NOUNISH
        and not before.plural
        and (after is None or after.cls in _AFTER_A_VERB or after.text.endswith(_STATES))
        and not (after is not None and after.cls in _ORDER_WORDS)  # "the printer comes after
    )  # the desk" orders; "the cat knocks them over", "the bowl gets knocked over" say


def is_aside(tokens: list[Token]) -> bool:
    """Someone or something doing something, said after a request ("my mother-in-law arrives
    tomorrow", "I left my earrings on it", "the kids put something up there"): no verb opens
    it, it speaks to no one, and a verb follows its subject. What it names is context."""
    kept = [t for t in tokens if t.cls is not T.FILLER or t.text in _KEPT]
    if not kept or opens_with_request_verb(tokens) or kept[0].cls not in _ASIDE_SUBJECTS:
        return False
    words = [t.text for t in kept]
    if any(w in ENGLISH.addressing or w in ENGLISH.wishes for w in words):
        return False  # "the piano needs a look" asks for it
    if any(t.text in _ASKED_PARTICIPLES for t in kept):
        return False  # "the piano should be checked"
    for i in range(1, len(kept)):
        token, before = kept[i], kept[i - 1]
        after = kept[i + 1] if i + 1 < len(kept) else None
        if token.cls in VERBS or _says_what_it_does(token, before, after, opens_sentence=True):
            return True
    return False


_QUESTION_AUXILIARIES = ENGLISH.question_openers | ENGLISH.auxiliaries
_ASIDE_SUBJECTS = frozenset({T.DEFINITE, T.INDEFINITE, T.PRONOUN, T.UNKNOWN, T.KIND, T.ANAPHOR})


def _wishes_to_go(tokens: list[Token]) -> bool:
    """ "I need to check the printer": a wish followed by a verb of going is a request."""
    for i, token in enumerate(tokens):
        if token.text in ENGLISH.wishes:
            return any(
                t.cls is T.VERB and t.text not in ENGLISH.verbs_of_doing
                for t in tokens[i + 1 : i + 4]
            )
    return False


def opens_with_request_verb(tokens: list[Token]) -> bool:
    """A request: "you" / "please", or a first word that is a verb of going ("go to the oven");
    "knocking all night" after "it's been" goes on with the statement."""
    if any(t.text in ENGLISH.request_markers for t in tokens):
        return True  # "..., could you check it"
    first = next((t for t in tokens if t.cls is not T.FILLER), None)
    if first is None or first.cls not in VERBS or first.text.endswith("ing"):
        return False  # "(it's) looking droopy": a request opens with the verb's plain form
    return first.text in ENGLISH.navigation_verbs or first.text in ENGLISH.verb_nouns
