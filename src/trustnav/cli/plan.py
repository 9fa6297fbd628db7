"""``trustnav plan``, ``trustnav planners`` and ``trustnav map show``."""

from __future__ import annotations

import inspect
import json
from typing import Annotated, Any

import typer

from trustnav.cli.common import (
    ConfigOption,
    MapOption,
    StartOption,
    command_group,
    fail,
    module_app,
    open_index,
    parse_start,
)
from trustnav.errors import TrustnavError
from trustnav.limits import MAX_ANSWER_CHARS, MAX_ANSWERS, MAX_INSTRUCTION_CHARS

app = module_app()
map_app = command_group(app, "map", "Inspect semantic maps.")

EXIT_CODES = {"execute": 0, "clarify": 3, "reject": 4}
"""With ``--exit-code``: what a script branches on (2 stays "bad input", as for every command)."""


@app.command()
def plan(
    instruction: Annotated[
        str, typer.Argument(help='What the robot should do, e.g. "Go to the sofa".')
    ],
    map_path: MapOption = None,
    start: StartOption = None,
    answer: Annotated[
        list[str] | None,
        typer.Option(
            "--answer",
            help="Reply to the clarification question, as the API's answers: a candidate id or "
            'words such as "the one in the kitchen" (repeatable, oldest first).',
        ),
    ] = None,
    planner: Annotated[
        str, typer.Option("--planner", help="Planner name (see `trustnav planners`).")
    ] = "ra-sgf",
    config: ConfigOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON.")] = False,
    exit_code: Annotated[
        bool,
        typer.Option(
            "--exit-code", help="Exit 0, 3 or 4 for execute, clarify or reject (default: 0)."
        ),
    ] = False,
    no_cache: Annotated[
        bool, typer.Option("--no-cache", help="Bypass the LLM response cache.")
    ] = False,
) -> None:
    """Decide whether to execute, clarify or reject an instruction, and plan it."""
    answers = tuple(answer or ())
    check_text(instruction, answers)
    from trustnav.config import load_config
    from trustnav.registry import build_navigator, check_planner_name

    try:
        check_planner_name(planner)
        settings = load_config(config)
        if no_cache:
            from trustnav.llm.cache import without_cache

            settings = without_cache(settings)
        index = open_index(map_path)
        origin = parse_start(start)
        navigator = build_navigator(planner, index, settings)
        if not answers:
            result, before = navigator.handle(instruction, origin), None
        elif "answers" in inspect.signature(navigator.handle).parameters:
            gate: Any = navigator  # the RA-SGF pipelines take answers; the Navigator protocol not
            result = gate.handle(instruction, origin, answers)
            # The question before the last answer, to tell a person when that answer matched
            # nothing; scripts reading --json do not pay for it.
            before = None if as_json else gate.handle(instruction, origin, answers[:-1])
        else:
            fail(f"--answer: planner {planner!r} never asks, so it takes no answers")
    except TrustnavError as exc:
        fail(str(exc))
    if as_json:
        typer.echo(json.dumps(result.contract(), ensure_ascii=False))
    else:
        from trustnav.explain import answer_matched
        from trustnav.render import print_result

        unmatched = answers[-1] if before and not answer_matched(before, result) else None
        print_result(result, index, settings.decision, unmatched_answer=unmatched)
    if exit_code:
        raise typer.Exit(code=EXIT_CODES[result.decision])


def check_text(instruction: str, answers: tuple[str, ...]) -> None:
    """The API's limits (trustnav.limits), refused in one line as the API's 422 does."""
    if not instruction.strip():
        fail('the instruction is empty; say what the robot should do, e.g. "Go to the sofa"')
    if len(instruction) > MAX_INSTRUCTION_CHARS:
        fail(
            f"the instruction is {len(instruction)} characters long; "
            f"at most {MAX_INSTRUCTION_CHARS} are accepted"
        )
    if len(answers) > MAX_ANSWERS:
        fail(f"--answer: at most {MAX_ANSWERS} answers, got {len(answers)}")
    for number, text in enumerate(answers, 1):
        if not text.strip():
            fail(f"--answer {number}: an answer must not be blank")
        if len(text) > MAX_ANSWER_CHARS:
            fail(f"--answer {number}: at most {MAX_ANSWER_CHARS} characters, got {len(text)}")


@app.command()
def planners() -> None:
    """List the planner names accepted by --planner."""
    from trustnav.registry import OFFLINE_PLANNERS, planner_names

    for name in planner_names():
        typer.echo(f"{name}\t{'offline' if name in OFFLINE_PLANNERS else 'needs an LLM endpoint'}")


@map_app.command("show")
def map_show(map_path: MapOption = None) -> None:
    """Print a readable summary of a map: rooms, objects and their properties."""
    try:
        index = open_index(map_path)
    except TrustnavError as exc:
        fail(str(exc))
    from trustnav.render import print_map

    print_map(index)
