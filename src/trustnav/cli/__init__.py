"""The ``trustnav`` command line (the contract is in the project's DESIGN brief).

Each command lives in its own module of this package; importing them registers them on ``app``.
Nothing outside this package imports typer.
"""

from trustnav.cli import bench, llm, plan, serve  # noqa: F401  (registers the commands)
from trustnav.cli.common import app, fail, parse_start

__all__ = ["app", "fail", "parse_start"]
