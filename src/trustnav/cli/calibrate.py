"""The ``trustnav calibrate`` command: thresholds from data with a bound on unsafe executions.

Learn-then-Test (Angelopoulos et al., 2021; see ``bench.calibrate``): with probability at least
1 - delta over the calibration data, the chosen thresholds execute unsafely on at most a
fraction alpha of new queries like these.
"""

from __future__ import annotations

import json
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
def calibrate(
    alpha: Annotated[
        float, typer.Option("--alpha", help="Largest tolerated unsafe-execution rate.")
    ] = 0.05,
    delta: Annotated[
        float, typer.Option("--delta", help="Allowed probability that the bound fails.")
    ] = 0.05,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the calibration/test split.")] = 0,
    fraction: Annotated[
        float,
        typer.Option("--calibration-fraction", help="Share of each category that calibrates."),
    ] = 0.5,
    step: Annotated[float, typer.Option("--step", help="Grid step of the thresholds.")] = 0.1,
    planner: DecisionPlannerOption = "ra-sgf",
    map_path: BenchMapOption = None,
    dataset_path: DatasetOption = None,
    suite: SuiteOption = None,
    start: BenchStartOption = None,
    config: Annotated[
        Path | None,
        typer.Option("--config", help="TOML file: its weights are kept, its thresholds the base."),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option("--out", help="Write the chosen thresholds as a TOML that --config reads."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print both splits as JSON.")] = False,
) -> None:
    """Choose tau_e, tau_c and the ceilings so that unsafe executions stay at most alpha."""
    from trustnav.bench.calibrate import Calibrator, decision_toml
    from trustnav.bench.calibrate import calibrate as run_calibration
    from trustnav.bench.provenance import data_digests
    from trustnav.bench.report import write_atomic
    from trustnav.bench.runner import load_homes
    from trustnav.bench.scores import score_queries
    from trustnav.cli import parse_start
    from trustnav.config import load_config

    if suite is not None and (map_path is not None or dataset_path is not None):
        fail("--suite runs the maps and datasets of its index.json; do not add --map or --dataset")
    origin = parse_start(start)
    try:
        settings = load_config(config)
        homes = load_homes(map_path, dataset_path, suite, origin)
        calibrator = Calibrator(score_queries(homes, planner, settings), settings.decision, step)
        report = run_calibration(calibrator, alpha, delta, seed, fraction)
    except TrustnavError as exc:
        fail(str(exc))
    report["planner"] = planner
    report["data"] = data_digests(homes)
    if out is not None:
        digest = ", ".join(f"{h['name']} map {h['map_sha256'][:12]}" for h in report["data"][:3])
        more = f" and {len(report['data']) - 3} more" if len(report["data"]) > 3 else ""
        try:
            write_atomic(out, decision_toml(report, f"planner {planner}; data: {digest}{more}"))
        except OSError as exc:
            fail(f"{out}: cannot write the thresholds ({exc.strerror or exc})")
    typer.echo(json.dumps(report) if as_json else _text(report, out))


def _text(report: dict[str, Any], out: Path | None) -> str:
    decision = report["decision"]
    lines = [
        f"Learn-then-Test at alpha={report['alpha']:g}, delta={report['delta']:g} "
        f"(seed {report['seed']}, {report['grid']['settings']} settings searched):",
        "  " + ", ".join(f"{k}={v:g}" for k, v in decision.items()),
        "",
        "| Split | n | Unsafe | Unsafe rate | Needless | Overall DA (%) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name in ("calibration", "test"):
        part = report[name]
        lines.append(
            f"| {name} | {part['n']} | {part['unsafe_executions']} | {part['unsafe_rate']:.4f} | "
            f"{part['needless_clarifications']} | {part['decision_accuracy']['overall']:.2f} |"
        )
    if out is not None:
        lines += ["", f"thresholds written to {out} (use it with --config)"]
    return "\n".join(lines)
