"""``trustnav plan``, ``trustnav planners`` and ``trustnav map show``."""

from __future__ import annotations

import json
from typing import Annotated

import typer

from trustnav.cli.common import (
    ConfigOption,
    MapOption,
    StartOption,
    app,
    fail,
    map_app,
    open_index,
    parse_start,
)
from trustnav.errors import TrustnavError


@app.command()
def plan(
    instruction: Annotated[
        str, typer.Argument(help='What the robot should do, e.g. "Go to the sofa".')
    ],
    map_path: MapOption = None,
    start: StartOption = None,
    planner: Annotated[
        str, typer.Option("--planner", help="Planner name (see `trustnav planners`).")
    ] = "ra-sgf",
    config: ConfigOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON.")] = False,
    no_cache: Annotated[
        bool, typer.Option("--no-cache", help="Bypass the LLM response cache.")
    ] = False,
) -> None:
    """Decide whether to execute, clarify or reject an instruction, and plan it."""
    from trustnav.config import load_config
    from trustnav.llm.cache import without_cache
    from trustnav.registry import build_navigator, check_planner_name

    try:
        check_planner_name(planner)
        settings = load_config(config)
        if no_cache:
            settings = without_cache(settings)
        index = open_index(map_path)
        origin = parse_start(start)
        navigator = build_navigator(planner, index, settings)
        result = navigator.handle(instruction, origin)
    except TrustnavError as exc:
        fail(str(exc))
    if as_json:
        typer.echo(json.dumps(result.contract(), ensure_ascii=False))
        return
    from trustnav.render import print_result

    print_result(result, index)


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
