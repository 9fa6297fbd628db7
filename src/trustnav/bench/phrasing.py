"""Surface forms for generated instructions: nouns, plurals, rooms, verbs, cues and noise.

Kept apart from the generator's logic so that the wording can grow without touching what the
ground truth is.
"""

from __future__ import annotations

import random

from trustnav.bench.homes import GeneratedRoom, synonym_group

ORDINALS = {1: "first", 2: "second", 3: "third", 4: "fourth"}
_IRREGULAR = {
    "shelf": "shelves",
    "bookshelf": "bookshelves",
    "couch": "couches",
    "bench": "benches",
}

VERBS = (
    "go to",
    "navigate to",
    "head to",
    "move to",
    "drive to",
    "visit",
    "check",
    "inspect",
    "proceed to",
    "approach",
    "take me to",
    "walk over to",
    "get to",
    "make your way to",
    "stop by",
    "swing by",
    "go over to",
    "take a look at",
    "pay a visit to",
    "roll over to",
)
GERUNDS = {
    "go to": "going to",
    "visit": "visiting",
    "check": "checking",
    "inspect": "inspecting",
    "head to": "heading to",
    "navigate to": "navigating to",
    "stop at": "stopping at",
}
PLURAL_VERBS = ("visit", "check", "inspect", "go to", "go round", "stop at")
POLITE = ("", "", "", "", "please ", "robot, ", "hey robot, ", "okay, ")
THEN = ("then", "next", "after that", "afterwards", "and then", "then")


def noun_words(type_name: str) -> str:
    return type_name.replace("_", " ")


def pick_noun(rng: random.Random, kind: str, type_name: str) -> str:
    """The map's own name most of the time, otherwise a synonym of it."""
    group = synonym_group(kind)
    if len(group) > 1 and rng.random() < 0.35:
        return rng.choice([g for g in group if g != noun_words(type_name)] or list(group))
    return noun_words(type_name)


def plural(noun: str) -> str:
    words = noun.split()
    last = words[-1]
    if last in _IRREGULAR:
        last = _IRREGULAR[last]
    elif last.endswith(("s", "x", "ch", "sh")):
        last += "es"
    elif last.endswith("y") and last[-2:-1] not in "aeiou":
        last = last[:-1] + "ies"
    else:
        last += "s"
    return " ".join(words[:-1] + [last])


def article(noun: str) -> str:
    return "an" if noun[0] in "aeiou" else "a"


def room_word(room_type: str) -> str:
    return room_type.lower()


def room_modifier(room_type: str) -> str:
    """The room as a noun modifier: "kitchen" sink, "living room" lamp, the "kids'" desk."""
    word = room_word(room_type)
    if word.endswith("s room"):  # "kids room" -> the kids' desk
        return word.removesuffix(" room") + "'"
    return word


def numbered_room_phrases(room: GeneratedRoom) -> list[str]:
    """Ways to name one of several rooms of a type ("bedroom 2", "the second bedroom")."""
    word = room_word(room.type)
    number = room.number
    phrases = [f"{word} {number}", f"{room.type} {number}", f"{word.replace(' ', '')}{number}"]
    if number in ORDINALS:
        phrases.append(f"the {ORDINALS[number]} {word}")
    return phrases


def verb(rng: random.Random) -> str:
    return rng.choice(VERBS)


def capitalise(text: str) -> str:
    return text[:1].upper() + text[1:]


def finish(rng: random.Random, text: str, question: bool = False) -> str:
    """Capitalise and punctuate, then sometimes lower-case it or drop the final full stop."""
    text = capitalise(text.strip()) + ("?" if question else ".")
    roll = rng.random()
    if roll < 0.12:
        text = text.lower()
    elif roll < 0.24:
        text = text.rstrip(".?")
    return text


def edit_distance(a: str, b: str) -> int:
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def typo(rng: random.Random, word: str) -> str:
    """One small slip: a swapped pair, a doubled or a dropped letter (never the first letter)."""
    i = rng.randrange(1, len(word) - 1)
    kind = rng.choice(("swap", "double", "drop"))
    if kind == "swap":
        return word[:i] + word[i + 1] + word[i] + word[i + 2 :]
    if kind == "double":
        return word[:i] + word[i] + word[i:]
    return word[:i] + word[i + 1 :]
