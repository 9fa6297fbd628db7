"""The ``trustnav`` command line (the contract is in the project's DESIGN brief).

Each command lives in its own module of this package, imported only when the command is run
(``common.COMMAND_MODULES``). Nothing outside this package imports typer.
"""

from trustnav.cli.common import app, fail, parse_start

__all__ = ["app", "fail", "parse_start"]
