"""The ``trustnav`` command line (the contract is in the project's DESIGN brief).

Every user error ends in one line on stderr and exit code 2; heavy modules (plotting, LLM
clients, the web server) are imported inside the commands that need them.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, NoReturn

import typer

from trustnav.errors import TrustnavError

if TYPE_CHECKING:
    from trustnav.geometry import Point
    from trustnav.map.index import MapIndex

app = typer.Typer(
    help="Risk-aware semantic grounding for robot navigation: execute, clarify or reject.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
map_app = typer.Typer(help="Inspect semantic maps.", no_args_is_help=True)
app.add_typer(map_app, name="map")

MapOption = Annotated[
    Path | None, typer.Option("--map", help="Semantic map JSON (default: the bundled smart home).")
]
StartOption = Annotated[
    str | None, typer.Option("--start", help="Robot start as X,Y in metres (overrides the map's).")
]
ConfigOption = Annotated[
    Path | None, typer.Option("--config", help="TOML file with \\[decision] and \\[llm] settings.")
]


def fail(message: str) -> NoReturn:
    """Print one line on stderr and exit 2: the CLI's answer to every bad input."""
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code=2)


def parse_start(text: str | None) -> Point | None:
    from trustnav.geometry import Point

    if text is None:
        return None
    try:
        return Point.parse(text)
    except ValueError as exc:
        fail(f"--start: {exc}")


def open_index(path: Path | None) -> MapIndex:
    from trustnav import open_map

    return open_map(path)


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


def main() -> None:  # pragma: no cover - the console script calls app directly
    app()


from trustnav.service.commands import serve

app.command()(serve)


from trustnav.bench.commands import bench, generate

app.command()(bench)
app.command()(generate)
