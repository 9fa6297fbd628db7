"""Metamorphic checks: how an instruction is typed must not change what the robot does.

Every TRUST-NAV instruction of the bundled home, rewritten in lower or upper case, without
punctuation, or wrapped in polite words, gets the same decision and plan as the original.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable

import pytest

from trustnav import Point, build_navigator, open_map
from trustnav.data import bundled_dataset_path

DATA = json.loads(bundled_dataset_path().read_text())
START = Point(DATA["start"]["x"], DATA["start"]["y"])
NAVIGATOR = build_navigator("ra-sgf", open_map())


def polite(prefix: str) -> Callable[[str], str]:
    return lambda q: prefix + q[0].lower() + q[1:]


VARIANTS: dict[str, Callable[[str], str]] = {
    "lower case": str.lower,
    "upper case": str.upper,
    "no punctuation": lambda q: re.sub(r"[.,;!?]", "", q),
    "please": polite("Please "),
    "robot": polite("Robot, "),
    "question": lambda q: "Could you " + q[0].lower() + q[1:].rstrip(".!") + "?",
    "extra spaces": lambda q: "  " + q.replace(" ", "   ") + "  ",
}


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_typing_style_does_not_change_the_outcome(variant: str) -> None:
    rewrite = VARIANTS[variant]
    changed = []
    for entry in DATA["dataset"]:
        original = NAVIGATOR.handle(entry["query"], START)
        rewritten = NAVIGATOR.handle(rewrite(entry["query"]), START)
        if (rewritten.decision, rewritten.plan) != (original.decision, original.plan):
            changed.append(
                f"{rewrite(entry['query'])!r}: {original.decision} {original.plan} -> "
                f"{rewritten.decision} {rewritten.plan}"
            )
    assert not changed, "\n".join(changed)
