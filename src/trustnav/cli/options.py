"""Options the benchmark-side commands share (sweep, calibrate): one definition each."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

DecisionPlannerOption = Annotated[
    str, typer.Option("--planner", help="A planner with a decision layer.")
]
BenchMapOption = Annotated[Path | None, typer.Option("--map", help="Semantic map JSON.")]
DatasetOption = Annotated[
    Path | None, typer.Option("--dataset", help="TRUST-NAV dataset JSON (default: bundled).")
]
SuiteOption = Annotated[
    Path | None, typer.Option("--suite", help="A directory made by `trustnav generate`.")
]
BenchStartOption = Annotated[str | None, typer.Option("--start", help="Start X,Y.")]
