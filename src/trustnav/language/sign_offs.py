"""Messages written as letters: emoticons and the sign-off at the end
("Thanks :) Priya", "Cheers - J", "Sent from my phone") ask for nothing and name no thing, so
they are taken off before the text is read; a subject line ("Re: printer -") becomes a
statement of what the message is about. A word the map or the lexicon knows is never taken
for a name: "Go to the fridge. Sofa." keeps the sofa."""

from __future__ import annotations

import re

from trustnav.language.lexicon import ENGLISH

_NAME = r"(?:[A-Z][a-z'\-]*\.?)"
_EMOTICON = re.compile(r"(?<!\w)(?:[:;=]-?[)(DPp]|<3|\^\^|\^_\^)(?!\w)")
_CLOSING = re.compile(
    r"(?:^|(?<=[.!?,;:\-\u2013\u2014(])\s*|(?<=\s))("
    + "|".join(re.escape(c) for c in ENGLISH.sign_off_closings)
    + r")\b[\s,.!:\-\u2013\u2014]*"
    + rf"((?:{_NAME}[\s,]*){{0,3}})[\s.!]*$",
    re.IGNORECASE,
)
_LINE = re.compile(
    r"[\s.,!-]*\b(?:"
    + "|".join(re.escape(s) for s in ENGLISH.sign_off_lines)
    + r")(?:\s+[\w'\-]+){1,3}[\s.!]*$",
    re.IGNORECASE,
)
_SUBJECT = re.compile(
    r"^\s*(?:" + "|".join(sorted(ENGLISH.subject_lines)) + r")\s*:\s*([^:\-\u2013\u2014]{0,40}?)\s*"
    r"(?:\s[-\u2013\u2014]+\s|[:\u2013\u2014])",
    re.IGNORECASE,
)
_LAST_SENTENCE = re.compile(rf"(?<=[.!?])\s+((?:{_NAME}\s*){{1,3}})[.!]*\s*$")


def without_sign_off(text: str, map_words: frozenset[str]) -> str:
    """``text`` without its emoticons and sign-off; its subject line said as what the message
    is about ("Re: printer - it's jammed, take a look": it is the printer)."""
    if ":" in text:  # each pattern is tried only where its mark is (most instructions have none)
        text = _without_speakers(text)
        text = _SUBJECT.sub(
            lambda m: f"It is about the {m.group(1)}. " if m.group(1) else "", text, 1
        )
    if any(mark in text for mark in _EMOTICON_MARKS):
        text = _EMOTICON.sub(" . ", text)  # a smiley ends what it follows
    if "sent" in text.lower():
        text = _LINE.sub("", text)
    patterns = (_CLOSING, _LAST_SENTENCE) if _may_close(text) else (_LAST_SENTENCE,)
    for pattern in patterns:
        found = pattern.search(text)
        if found is None:
            continue
        names = found.group(found.lastindex or 0)
        if all(_is_a_name(w, map_words) for w in re.findall(r"[A-Za-z'\-]+", names)):
            closing = found.group(1).lower() if pattern is _CLOSING else ""
            if closing and names.strip() == "" and closing not in ENGLISH.sign_off_closes_alone:
                continue  # "go to the best one" ends in no name: "best" is no closing there
            before = text[: found.start()]
            text = before.rstrip() + (" ." if before.strip() else "")
    return text


_EMOTICON_MARKS = ":;=<^"
_WORD = re.compile(r"\w+")
_CLOSING_STARTS = frozenset(_WORD.findall(c.casefold())[0] for c in ENGLISH.sign_off_closings)
"""The first word of each closing ("kind" of "kind regards")."""


def _may_close(text: str) -> bool:
    """Whether ``text`` has a word a closing starts with: one set look-up per word, where a
    pattern of every closing would be tried at every position. (``casefold`` matches what
    ``re.IGNORECASE`` does, so no closing that ``_CLOSING`` finds is missed.)"""
    return not _CLOSING_STARTS.isdisjoint(_WORD.findall(text.casefold()))


_SPEAKER = re.compile(r"^[ \t]*([A-Z][A-Za-z'\-]{0,20})[ \t]*:[ \t]*", re.MULTILINE)
_MY_ROOM = re.compile(r"\bmy room\b", re.IGNORECASE)
_TO_THE_ROBOT = re.compile(r"\s*(?:robot|rbt|bot)\b", re.IGNORECASE)


def _without_speakers(text: str) -> str:
    """A chat pasted as one message ("Sam: can the robot check the oven\nJo: and the fridge
    after"): the speakers' names are who said it, never where to go ("Sam" names no room even
    in a home with Sam's Room). Lines of a chat, or a name speaking to the robot."""
    found = list(_SPEAKER.finditer(text))
    speakers = [m for m in found if m.group(1).lower() not in _ROOM_OR_LIST_WORDS]
    if not speakers or len(speakers) < len(found):
        return text
    addressed = _TO_THE_ROBOT.match(text, speakers[0].end()) is not None
    if len(speakers) < 2 and not addressed:
        return text
    lines = []
    for line in text.split("\n"):
        said = _SPEAKER.match(line)
        if said is None:
            lines.append(line)
            continue
        own = f"{said.group(1)}'s room"  # "Jo: check the lamp in my room": Jo's room
        lines.append(" . " + _MY_ROOM.sub(own, line[said.end() :]))
    return "\n".join(lines)  # each line said is a sentence of its own


_ROOM_OR_LIST_WORDS = (
    ENGLISH.room_nouns
    | ENGLISH.room_generic
    | ENGLISH.subject_lines
    | {w for group in ENGLISH.room_synonyms for name in group for w in name.split()}
    | {"note", "notes", "job", "ticket", "todo", "tasks", "task", "list", "ps"}
)
"""Words before a colon that label a list or a room ("Kitchen: sink", "Job 114: ..."), not a
speaker."""


def _is_a_name(word: str, map_words: frozenset[str]) -> bool:
    lower = word.lower().strip(".'")
    if lower in ENGLISH.family_words:
        return True
    return word[:1].isupper() and lower not in ENGLISH.known_words and lower not in map_words
