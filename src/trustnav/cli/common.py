"""What every ``trustnav`` command shares: the app, the common options and the one-line failure.

Every user error ends in one line on stderr and exit code 2; heavy modules (plotting, LLM
clients, the web server) are imported inside the commands that need them.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, NoReturn

import typer
from typer.core import TyperCommand, TyperGroup

if TYPE_CHECKING:
    from trustnav.geometry import Point
    from trustnav.map.index import MapIndex


class _FlagHelp:
    """Help that shows an on/off flag as ``--json``, not ``--json <bool>``: it takes no value."""

    def get_params(self, ctx: Any) -> list[Any]:
        params: list[Any] = super().get_params(ctx)  # type: ignore[misc]
        for param in params:
            if getattr(param, "is_bool_flag", False):
                param.metavar = ""
        return params


class FlagCommand(_FlagHelp, TyperCommand):
    pass


class FlagGroup(_FlagHelp, TyperGroup):
    pass


class _Typer(typer.Typer):
    """A Typer whose commands all use :class:`FlagCommand` unless they ask for another class."""

    def command(self, *args: Any, cls: Any = None, **kwargs: Any) -> Any:
        return super().command(*args, cls=cls or FlagCommand, **kwargs)


app = _Typer(
    cls=FlagGroup,
    help="Risk-aware semantic grounding for robot navigation: execute, clarify or reject.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def command_group(name: str, help: str) -> typer.Typer:
    """A sub-command group (``trustnav map ...``) whose flags show as the top level's do."""
    group = _Typer(cls=FlagGroup, help=help, no_args_is_help=True)
    app.add_typer(group, name=name)
    return group


map_app = command_group("map", "Inspect semantic maps.")


def _print_version(wanted: bool) -> None:
    if wanted:
        from trustnav import __version__

        typer.echo(f"trustnav {__version__}")
        raise typer.Exit()


@app.callback()
def main(
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_print_version, is_eager=True, help="Print the version and exit."
        ),
    ] = False,
) -> None:
    """Risk-aware semantic grounding for robot navigation: execute, clarify or reject."""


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
