"""Normalising and splitting raw instruction text into words, and English singular forms.

Any string is accepted: unicode is folded (NFKC), control characters become spaces, and the
result is lower case. Nothing here knows about maps.
"""

from __future__ import annotations

import re
import unicodedata
from functools import lru_cache

from trustnav.language.lexicon import ENGLISH

MAX_INSTRUCTION_CHARS = 2000
"""Longer input is refused rather than parsed: no real instruction is longer, and cutting it
could drop the very step that makes it unsafe."""

_TOKEN = re.compile(r"->|=>|\u2192|>|\d+\.\d+|[a-z0-9_\-]+(?:'[a-z]+)?|[.,;:!?()]")
_DECIMAL = re.compile(r"\d+\.\d+")
ARROWS = frozenset({"->", "=>", "\u2192", ">"})
"""Operators type "sofa -> fridge": an arrow orders what it joins."""
_LINE_BREAK = re.compile(r"[ \t]*\n\s*")
_DASH = re.compile(r"\s[-\u2013\u2014]+\s|\u2013|\u2014")
_ABBREVIATION = re.compile(
    r"(?<![\w.])("
    + "|".join(re.escape(a) for a in sorted(ENGLISH.abbreviations, key=len, reverse=True))
    + r")(?![\w])",
    re.IGNORECASE,
)
_TEXT_SPEAK = re.compile(
    r"(?<![\w'])(" + "|".join(re.escape(w) for w in ENGLISH.text_speak) + r")(?![\w'])"
)
_TEXTED_TO = re.compile(
    r"\b(" + "|".join(sorted(ENGLISH.to_after)) + r")\s+2\s+(?=(?:the|my|a|an|your|our|his|her|"
    r"their|it|me|him|them)\b)"
)
_ITS = re.compile(r"\bits(?=\s+(?:" + "|".join(sorted(ENGLISH.its_before)) + r")\b)")
_ITS_OPENING = re.compile(r"(^|[,.;:!?]\s*|\b(?:and|but|so|because|cause|cos)\s+)its\b")
""""..., its yucky in there": "its" opening a clause is "it's" (a possessive opens none)."""
_TAG = re.compile(r"\[[^\]\n]{0,40}\]")
""""[Reminder] water the plant", "[Alert] freezer door open": an app's tag names nothing."""
_NUMBER_SIGN = re.compile(r"\bno\.\s*(?=\d)", re.IGNORECASE)
""""room no. 3": a number sign before a number only; "the study... no. the desk" says no."""
_COUNT = re.compile(r"(?<![\w])x ?\d+\b")
""""all sinks x4", "bulbs x3": how many, said in a ticket's shorthand; the words say which."""
_DICTATED = re.compile(
    r"\b("
    + "|".join(re.escape(m) for m in sorted(ENGLISH.dictated_marks, key=len, reverse=True))
    + r")\b"
)
_NUMBER_WORD = r"(?:\d+|" + "|".join(sorted(ENGLISH.number_words, key=len, reverse=True)) + ")"
_NUMBERED_ITEM = re.compile(r"\bnumber (" + _NUMBER_WORD + r")\s+(?=(?:the|a|an|my|your)\b)")
_NUMBER_SAID = re.compile(r"\bnumber (?=" + _NUMBER_WORD + r"\b)")
_PAUSE = r"(?:\.\.\.+|\u2026)?\s*(?:(?:um+|uh+|er+|erm+|hmm+)\s+)*"
DISFLUENCIES: tuple[tuple[str, re.Pattern[str], str], ...] = (
    ("a stutter", re.compile(r"\b([a-z]{1,3})(?:-\1)*-(?=\1)"), ""),  # "k-k-kitchen"
    (
        "a word cut off and said again",  # "the ward- the wardrobe", "tumble dry- dryer"
        re.compile(r"\b([a-z]{2,})-\s+(?:(?:um+|uh+|er+|erm+)\s+)*(?=(?:(?:the|a|an)\s+)?\1)"),
        "",
    ),
    (
        "a false start before a pause",
        re.compile(r"\b([a-z]{2,})(?:\.\.\.+|\u2026)\s*(?=\1[a-z])"),
        "",
    ),
    (  # "in the in the office", "the front... the front door", "the the sink"
        "words said again",
        re.compile(r"\b((?:[a-z']{2,}\s+){0,2}[a-z']{2,})\s*" + _PAUSE + r"\s*\1\b"),
        r"\1",
    ),
)
"""How speech is disfluent, as a recogniser writes it down: each row a name, where it is, and
what it is read as. Words said again are read once, however often they were said."""
_ORDINAL_SUFFIX = re.compile(r"^\d+(st|nd|rd|th)$")
_LETTERS_DIGITS = re.compile(r"[a-z]+|[0-9]+")
_SEPARATORS = re.compile(r"[_\-]+")

CONTRACTIONS = {
    "o'clock": "oclock",
    "i'll": "i will",
    "i'm": "i am",
    "i've": "i have",
    "i'd": "i would",
    "we'll": "we will",
    "we're": "we are",
    "we've": "we have",
    "you're": "you are",
    "you'll": "you will",
    "you've": "you have",
    "you'd": "you would",
    "they're": "they are",
    "it's": "it is",
    "that's": "that is",
    "there's": "there is",
    "he's": "he is",
    "she's": "she is",
    "he'd": "he would",
    "she'd": "she would",
    "they'd": "they would",
    "we'd": "we would",
    "it'd": "it would",
    "can't": "can not",
    "couldn't": "could not",
    "wouldn't": "would not",
    "shouldn't": "should not",
    "didn't": "did not",
    "doesn't": "does not",
    "haven't": "have not",
    "hasn't": "has not",
    "weren't": "were not",
    "mustn't": "must not",
    "won't": "will not",
    "isn't": "is not",
    "aren't": "are not",
    "wasn't": "was not",
    "thats": "that is",
    "isnt": "is not",
    "arent": "are not",
    "whats": "what is",
    "what's": "what is",
    "where's": "where is",
    "who's": "who is",
    "how's": "how is",
}
"""Contractions spelt out, so that the subject and verb of a statement stay visible."""

_IRREGULAR_PLURALS = {
    "shelves": "shelf",
    "knives": "knife",
    "children": "child",
    "people": "person",
    "men": "man",
    "women": "woman",
    "feet": "foot",
    "mice": "mouse",
    "teeth": "tooth",
    "leaves": "leaf",
    "halves": "half",
    "wives": "wife",
    "lives": "life",
    "loaves": "loaf",
    "scarves": "scarf",
    "wolves": "wolf",
    "calves": "calf",
    "dice": "die",
    "geese": "goose",
    "bookshelves": "bookshelf",
    "radii": "radius",
    "cacti": "cactus",
    "kids": "kid",
    "tvs": "tv",
    "pcs": "pc",
    "wcs": "wc",
}
_UNCHANGED_S = frozenset(
    """glass grass class boss bus gas lens canvas atlas chaos series species news cactus
    radius status bonus campus virus iris tennis chassis its this his hers yes plus always
    towards afterwards backwards upwards downwards forwards sometimes perhaps whereas
    besides across thus us is was has does goes analysis basis axis ethernet mattress
    dress cross moss press chess compass christmas upstairs downstairs outdoors indoors
    overseas perhaps lens gas""".split()
)


def normalize(text: str) -> str:
    """Fold unicode, replace control characters by spaces, lower-case; a dash between words
    ("the fridge - the kitchen smells") breaks a clause as a comma does."""
    text = unicodedata.normalize("NFKC", text)
    if "\n" in text:  # a line break ends what it follows, as a comma does ("Kitchen: sink\n...")
        text = _LINE_BREAK.sub(" , ", text)
    text = _DASH.sub(" , ", text)
    if "[" in text:
        text = _TAG.sub(" , ", text)
    if "." in text:
        text = _NUMBER_SIGN.sub("number ", text)
    if "." in text or "/" in text or "incl" in text or "approx" in text:
        text = _ABBREVIATION.sub(lambda m: f" {ENGLISH.abbreviations[m.group(1).lower()]} ", text)
    if not text.isprintable():  # printable text has no character of a "C" category
        text = "".join(" " if unicodedata.category(ch).startswith("C") else ch for ch in text)
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    return _fluent(_read_dictation(_read_text_speak(text.lower())))


def _item(found: re.Match[str]) -> str:
    said = found.group(1)
    return f"{ENGLISH.number_words.get(said, said)}) "


def _repeats(text: str) -> bool:
    """Whether a word comes again within the next three, as in every repeat the table reads."""
    words = text.split()
    return any(w in words[i + 1 : i + 4] for i, w in enumerate(words) if len(w) > 1)


def _read_dictation(text: str) -> str:
    """Punctuation said aloud ("the sofa comma then the fridge full stop") as its marks, and
    "number two" as the number ("bedroom number two"; "number one the sofa" is item 1)."""
    if "number" in text:
        text = _NUMBER_SAID.sub("", _NUMBERED_ITEM.sub(_item, text))
    return _DICTATED.sub(_mark, text)


def _mark(found: re.Match[str]) -> str:
    said = found.group(1)
    if said == "period" and _AFTER_A_DETERMINER.search(found.string, 0, found.start()):
        return said  # "for a period of time"
    return f" {ENGLISH.dictated_marks[said]} "


_AFTER_A_DETERMINER = re.compile(r"\b(?:a|the|this|that)\s+$")


def _fluent(text: str) -> str:
    """The words a person meant, without the stutters, restarts and repeats of speech."""
    if "-" not in text and "." not in text and "\u2026" not in text and not _repeats(text):
        return text  # most instructions: nothing to read again
    for _name, pattern, meant in DISFLUENCIES:
        before = None
        while before != text:  # "the the the sofa": repeats are read once however many
            before, text = text, pattern.sub(meant, text)
    return text


def _read_text_speak(text: str) -> str:
    """ "go 2 the fridge b4 the tv pls": texting read as the words it stands for."""
    if "2" in text:  # each pattern is tried only where its word is
        text = _TEXTED_TO.sub(lambda m: f"{m.group(1)} to ", text)
    if "x" in text:
        text = _COUNT.sub(" ", text)
    if "its" in text:
        text = _ITS_OPENING.sub(r"\1it's", _ITS.sub("it's", text))
    return _TEXT_SPEAK.sub(lambda m: f" {ENGLISH.text_speak[m.group(0)]} ", text)


def split_words(text: str, object_ids: frozenset[str] = frozenset()) -> list[str]:
    """Words and punctuation of normalised text; map object ids (lower case) stay whole."""
    words: list[str] = []
    raws = _TOKEN.findall(text)
    for at, raw in enumerate(raws):
        if raw in object_ids or raw in ".,;:!?()" or raw in ARROWS or _DECIMAL.fullmatch(raw):
            words.append(raw)
            continue
        if raw in CONTRACTIONS:  # "i'll iron my shirts later" is a statement, not a request
            words.extend(CONTRACTIONS[raw].split())
            continue
        if raw.endswith("'s"):
            raw = raw[:-2]
            if at + 1 < len(raws) and _says_a_state(raws[at + 1]):
                words.extend([*_SEPARATORS.split(raw), "is"])  # "the baby's asleep"
                continue
        elif "'" in raw and not raw.startswith(("don", "let")):
            raw = raw.split("'")[0]
        for part in _SEPARATORS.split(raw) if "_" in raw or "-" in raw else (raw,):
            if not part:
                continue
            if part.isalpha() or part.isdigit() or "'" in part or _ORDINAL_SUFFIX.match(part):
                words.append(part)
            else:
                words.extend(_LETTERS_DIGITS.findall(part))
    return words


def _says_a_state(word: str) -> bool:
    """After "X's", a word that says how X is ("the floor's wet"): the "'s" is "is"."""
    return (
        word in ENGLISH.state_words
        or word in ENGLISH.determiners_indefinite  # "the kitchen's a mess": never "of"
        or (len(word) > 4 and word.endswith(("ing", "ed")))
    )


@lru_cache(maxsize=65536)
def singular(word: str) -> str:
    """A conservative English singular: ``chairs`` -> ``chair``, ``boxes`` -> ``box``."""
    if word in _IRREGULAR_PLURALS:
        return _IRREGULAR_PLURALS[word]
    if len(word) <= 3 or not word.isalpha() or word in _UNCHANGED_S:
        return word
    if word.endswith(("ss", "us", "is")) and not word.endswith("eaus"):
        return word  # "glass", "status", "axis"; but "bureaus", "plateaus"
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "sses", "zzes")):
        return word[:-2]
    if word.endswith("s"):
        return word[:-1]
    return word


def words_of_label(label: str) -> tuple[str, ...]:
    """Words of a map label in any style: ``CoffeeTable``, ``coffee_table``, ``Bedroom 2``."""
    spaced = re.sub(
        r"(?<=[a-z])(?=[A-Z])|(?<=[A-Za-z])(?=[0-9])|(?<=[0-9])(?=[A-Za-z])", " ", label
    )
    return tuple(singular(w) for w in split_words(normalize(spaced)) if w not in ".,;:!?()")
