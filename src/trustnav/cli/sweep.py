"""The ``trustnav sweep`` command: the decision layer over a grid of settings, and ablations.

Risk scores are computed once per query (``bench.scores``); each setting reruns only the
decision rules. Plotting is imported only when a report is written.
"""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path
from typing import Annotated, Any

import typer

from trustnav.cli.common import fail, module_app
from trustnav.cli.options import (
    BenchMapOption,
    BenchStartOption,
    DatasetOption,
    DecisionPlannerOption,
    SuiteOption,
)
from trustnav.errors import TrustnavError

app = module_app()


@app.command()
def sweep(
    grid: Annotated[
        list[str] | None,
        typer.Option(
            "--grid",
            help="NAME=V1,V2,... or NAME=START:STOP:STEP, NAME one of w_a w_h w_c tau_e tau_c "
            "delta_a delta_h delta_c (repeatable; the grid is every combination).",
        ),
    ] = None,
    ablations: Annotated[
        bool,
        typer.Option(
            "--ablations",
            help="Also remove each risk signal, the hard ceilings and the soft thresholds.",
        ),
    ] = False,
    planner: DecisionPlannerOption = "ra-sgf",
    map_path: BenchMapOption = None,
    dataset_path: DatasetOption = None,
    suite: SuiteOption = None,
    start: BenchStartOption = None,
    config: Annotated[
        Path | None,
        typer.Option("--config", help="TOML file; its \\[decision] is the base of the sweep."),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option("--out", help="Write sweep.json, sweep.md and the trade-off figure here."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the settings as JSON.")] = False,
) -> None:
    """Decision accuracy, unsafe executions and needless clarifications per threshold setting."""
    from trustnav.bench.runner import load_homes
    from trustnav.bench.scores import score_queries
    from trustnav.bench.sweep import ablations as ablation_settings
    from trustnav.bench.sweep import evaluate, grid_settings, parse_grid
    from trustnav.cli import parse_start
    from trustnav.config import load_config

    if not grid and not ablations:
        fail("give --grid NAME=VALUES (repeatable) and/or --ablations")
    if suite is not None and (map_path is not None or dataset_path is not None):
        fail("--suite runs the maps and datasets of its index.json; do not add --map or --dataset")
    origin = parse_start(start)
    try:
        settings = load_config(config)
        base = settings.decision
        points, skipped = grid_settings(base, parse_grid(grid or []))
        homes = load_homes(map_path, dataset_path, suite, origin)
        queries = score_queries(homes, planner, settings)
    except TrustnavError as exc:
        fail(str(exc))
    grid_rows = evaluate(queries, points) if grid else []
    ablation_rows = evaluate(queries, ablation_settings(base)) if ablations else []
    executable = sum(q.expected == "execute" for q in queries)
    document: dict[str, Any] = {
        "planner": planner,
        "queries": len(queries),
        "executable": executable,
        "base": asdict(base),
        "grid": grid_rows,
        "skipped": skipped,
        "ablations": ablation_rows,
    }
    text = _tables(grid_rows, ablation_rows, skipped)
    if out is not None:
        _write(out, document, text, planner)
    typer.echo(json.dumps(document) if as_json else text)


def _tables(grid_rows: list[Any], ablation_rows: list[Any], skipped: int) -> str:
    from trustnav.bench.sweep import markdown_table

    parts = []
    if grid_rows:
        note = f" ({skipped} incoherent settings skipped)" if skipped else ""
        parts.append(markdown_table(grid_rows, f"Sweep: decision accuracy (%) and counts{note}"))
    if ablation_rows:
        parts.append(markdown_table(ablation_rows, "Ablations: decision accuracy (%) and counts"))
    return "\n".join(parts)


def _write(out: Path, document: dict[str, Any], text: str, planner: str) -> None:
    from trustnav.bench.names import display_name
    from trustnav.bench.plots import plot_tradeoff
    from trustnav.bench.report import write_atomic, write_json

    try:
        write_json(out / "sweep.json", document)
        write_atomic(out / "sweep.md", text)
        plot_tradeoff(
            out,
            document["grid"],
            document["ablations"],
            document["executable"],
            document["queries"],
            f"{display_name(planner)}: unsafe executions vs needless clarifications",
        )
    except OSError as exc:
        fail(f"{out}: cannot write the sweep report ({exc.strerror or exc})")
