"""What every ``trustnav`` command shares: the app, the common options and the one-line failure.

Every user error ends in one line on stderr and exit code 2; heavy modules (plotting, LLM
clients, the web server) are imported inside the commands that need them. Each command module
has its own ``app``; the top level imports and builds a module only when one of its commands is
asked for (``COMMAND_MODULES``), so that ``trustnav plan`` pays for no other command.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, NoReturn

import typer
import typer.main
from typer.core import TyperCommand, TyperGroup

from trustnav.cli.values import convert_plainly

if TYPE_CHECKING:
    from trustnav.geometry import Point
    from trustnav.map.index import MapIndex


class _Params:
    """What every command and group does with its parameters: help shows an on/off flag as
    ``--json``, not ``--json <bool>`` (it takes no value), and plain values (flags, text, paths)
    are converted without pydantic (cli/values.py)."""

    def get_params(self, ctx: Any) -> list[Any]:
        params: list[Any] = super().get_params(ctx)  # type: ignore[misc]
        convert_plainly(params)
        for param in params:
            if getattr(param, "is_bool_flag", False):
                param.metavar = ""
        return params


class FlagCommand(_Params, TyperCommand):
    pass


class FlagGroup(_Params, TyperGroup):
    pass


class _Typer(typer.Typer):
    """A Typer whose commands all use :class:`FlagCommand` unless they ask for another class."""

    def command(self, *args: Any, cls: Any = None, **kwargs: Any) -> Any:
        return super().command(*args, cls=cls or FlagCommand, **kwargs)


COMMAND_MODULES = {
    "audit": "audit",
    "bench": "bench",
    "generate": "bench",
    "calibrate": "calibrate",
    "plan": "plan",
    "planners": "plan",
    "serve": "serve",
    "sweep": "sweep",
    "map": "plan",
    "llm": "llm",
    "token": "token",
}
"""Every top-level command (in the order ``--help`` lists them) and its module in this package."""


class RootGroup(FlagGroup):
    """The top level: a command's module is imported and built the first time it is asked for."""

    def list_commands(self, ctx: Any) -> list[str]:
        return list(COMMAND_MODULES)

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        if cmd_name not in self.commands:
            # An unknown name loads them all, so that the error can suggest the closest one.
            wanted = [COMMAND_MODULES[cmd_name]] if cmd_name in COMMAND_MODULES else None
            for module in dict.fromkeys(wanted or COMMAND_MODULES.values()):
                self._load(module)
        return super().get_command(ctx, cmd_name)

    def _load(self, module: str) -> None:
        built = typer.main.get_command(importlib.import_module(f"trustnav.cli.{module}").app)
        commands = built.commands if isinstance(built, TyperGroup) else {built.name: built}
        for name, command in commands.items():
            self.add_command(command, name)


def module_app() -> typer.Typer:
    """The ``app`` a command module registers its commands on (see :class:`RootGroup`)."""
    return _Typer(cls=FlagGroup, add_completion=False)


app = _Typer(
    cls=RootGroup,
    help="Risk-aware semantic grounding for robot navigation: execute, clarify or reject.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def command_group(parent: typer.Typer, name: str, help: str) -> typer.Typer:
    """A sub-command group (``trustnav map ...``) whose flags show as the top level's do."""
    group = _Typer(cls=FlagGroup, help=help, no_args_is_help=True)
    parent.add_typer(group, name=name)
    return group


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
