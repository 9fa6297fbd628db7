"""The ``trustnav`` command line (the contract is in the project's DESIGN brief).

Each command lives in its own module of this package; importing them registers them on ``app``.
Nothing outside this package imports typer.
"""

from trustnav.cli import (  # noqa: F401  (importing them registers the commands)
    audit,
    bench,
    calibrate,
    llm,
    plan,
    serve,
    sweep,
    token,
)
from trustnav.cli.common import app, fail, parse_start

__all__ = ["app", "fail", "parse_start"]
