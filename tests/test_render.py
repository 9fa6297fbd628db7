"""Plain output (stdout not a terminal) prints exactly what rich would print there."""

from __future__ import annotations

import io
import json

import pytest
from rich.console import Console

import trustnav
from trustnav.data import bundled_dataset_path
from trustnav.geometry import Point
from trustnav.render import PlainConsole, default_console, print_map, print_result

INDEX = trustnav.open_map()
GATE = trustnav.build_navigator("ra-sgf", INDEX)
SETTINGS = trustnav.load_config(None)
BUNDLED = [e["query"] for e in json.loads(bundled_dataset_path().read_text())["dataset"]]
AWKWARD = [
    "Go to the chair\tthen the sofa",  # a tab: rich expands it
    "go to the :fire: sofa",  # an emoji code: rich replaces it
    "go to the sofa\r",  # a control code: rich drops it
    "Go to the chair   ",
    "去 the chair, then the 冰箱",
    "go to the " + "very " * 40 + "red chair",  # longer than a terminal line
    "[bold]go[/] to the sofa",  # markup in the instruction is text
]


def rich_text(render: object) -> str:
    buffer = io.StringIO()
    render(Console(file=buffer, width=80))  # type: ignore[operator]
    return buffer.getvalue()


def plain_text(render: object, capsys: pytest.CaptureFixture[str]) -> str:
    capsys.readouterr()
    render(PlainConsole())  # type: ignore[operator]
    return capsys.readouterr().out


@pytest.mark.parametrize("instruction", BUNDLED + AWKWARD)
def test_plan_result_reads_the_same(instruction: str, capsys: pytest.CaptureFixture[str]) -> None:
    result = GATE.handle(instruction, Point(0.2, 4.0))

    def render(console: object) -> None:
        print_result(result, INDEX, SETTINGS.decision, console, unmatched_answer="the blue one")  # type: ignore[arg-type]

    assert plain_text(render, capsys) == rich_text(render)


def test_map_summary_reads_the_same(capsys: pytest.CaptureFixture[str]) -> None:
    def render(console: object) -> None:
        print_map(INDEX, console)  # type: ignore[arg-type]

    assert plain_text(render, capsys) == rich_text(render)


def test_rich_only_on_a_terminal(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("TTY_COMPATIBLE", raising=False)
    monkeypatch.delenv("FORCE_COLOR", raising=False)
    assert isinstance(default_console(), PlainConsole)  # pytest captures stdout: not a terminal
    monkeypatch.setenv("FORCE_COLOR", "1")
    assert isinstance(default_console(), Console)
    monkeypatch.setenv("TTY_COMPATIBLE", "0")
    assert isinstance(default_console(), PlainConsole)
