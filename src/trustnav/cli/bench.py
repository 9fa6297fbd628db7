"""The ``trustnav bench`` and ``trustnav generate`` commands.

Heavy work (plotting) is imported only when a report is written; every user error is one line
on stderr and exit 2, as for every other command.
"""

from __future__ import annotations

import gc
import json
import time
from pathlib import Path
from typing import Annotated, Any

import typer

from trustnav.cli.common import fail, module_app
from trustnav.errors import TrustnavError

PlannerOption = Annotated[
    list[str] | None,
    typer.Option("--planner", help="Planner to run (repeatable; default: every offline planner)."),
]

app = module_app()


@app.command()
def bench(
    map_path: Annotated[
        Path | None, typer.Option("--map", help="Semantic map JSON (default: the bundled home).")
    ] = None,
    dataset_path: Annotated[
        Path | None, typer.Option("--dataset", help="TRUST-NAV dataset JSON (default: bundled).")
    ] = None,
    suite: Annotated[
        Path | None,
        typer.Option("--suite", help="A directory made by `trustnav generate`: run every home."),
    ] = None,
    start: Annotated[
        str | None, typer.Option("--start", help="Start X,Y (overrides the dataset's and map's).")
    ] = None,
    planner: PlannerOption = None,
    out: Annotated[
        Path | None,
        typer.Option("--out", help="Write results, metrics, tables and plots into this directory."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the metrics as JSON.")] = False,
    resume: Annotated[
        bool, typer.Option("--resume", help="Continue the interrupted run journaled in --out.")
    ] = False,
    jobs: Annotated[
        int, typer.Option("--jobs", min=1, help="Queries at once for planners that call an LLM.")
    ] = 4,
    config: Annotated[
        Path | None,
        typer.Option("--config", help="TOML file with \\[decision] and \\[llm] settings."),
    ] = None,
    no_cache: Annotated[
        bool, typer.Option("--no-cache", help="Bypass the LLM response cache.")
    ] = False,
    shard: Annotated[
        str | None,
        typer.Option("--shard", help="Run only shard K/N of the queries (merge with --merge)."),
    ] = None,
    merge: Annotated[
        list[Path] | None,
        typer.Option(
            "--merge",
            help="Merge the journals of these shard --out directories into one report in --out "
            "(repeatable; give the same --map/--dataset/--suite/--planner as the shards).",
        ),
    ] = None,
    reference: Annotated[
        str | None,
        typer.Option(
            "--reference",
            help="Add published figures as rows and hatched bars marked 'published' (paper).",
        ),
    ] = None,
) -> None:
    """Run planners over a TRUST-NAV dataset and report the paper's metrics."""
    from trustnav.bench.metrics import compute_metrics, contract_view
    from trustnav.bench.reference import load_reference
    from trustnav.bench.runner import (
        Runner,
        load_homes,
        merge_journals,
        parse_shard,
        results_document,
    )
    from trustnav.cli import parse_start
    from trustnav.config import load_config
    from trustnav.map.loader import collector_paused
    from trustnav.registry import OFFLINE_PLANNERS, check_planner_name

    if suite is not None and (map_path is not None or dataset_path is not None):
        fail(
            "--suite runs the maps and datasets of its index.json; "
            "do not combine it with --map or --dataset"
        )
    if resume and out is None:
        fail("--resume continues the run journaled in --out DIR; give --out")
    if merge and (out is None or resume or shard is not None):
        fail("--merge DIR... writes one report into --out DIR; do not add --resume or --shard")
    try:
        part = parse_shard(shard) if shard is not None else None
    except ValueError as exc:
        fail(str(exc))
    origin = parse_start(start)
    planners = list(dict.fromkeys(planner or OFFLINE_PLANNERS))
    began = time.perf_counter()
    try:
        published = load_reference(reference) if reference is not None else None
        for name in planners:
            check_planner_name(name)
        settings = load_config(config)
        if no_cache:
            from trustnav.llm.cache import without_cache

            settings = without_cache(settings)
        with collector_paused():
            homes = load_homes(map_path, dataset_path, suite, origin)
        gc.freeze()  # the homes live as long as the run: later full collections skip them
        if merge:
            records = merge_journals(merge, homes, planners)
        else:
            runner = Runner(
                planners, settings, jobs=jobs, journal_dir=out, resume=resume, shard=part
            )
            records = _run_with_progress(runner, homes)
    except TrustnavError as exc:
        fail(str(exc))
    except OSError as exc:
        fail(f"{out}: cannot write the run's journal ({exc.strerror or exc})")
    except KeyboardInterrupt:
        if out is not None:
            typer.echo(f"interrupted; continue with --resume --out {out}", err=True)
        raise typer.Exit(code=130) from None
    documents = results_document(homes, records, planners)
    entries = [entry for document in documents for entry in document["dataset"]]
    metrics = compute_metrics(entries, planners)
    wall = time.perf_counter() - began
    if out is not None:
        from trustnav.bench.report import write_report

        results: Any = documents[0] if suite is None else {"suite": str(suite), "homes": documents}
        run = {
            "homes": len(homes),
            "queries": len(entries),
            "planners": planners,
            "wall_seconds": round(wall, 3),
        }
        if part is not None:
            run["shard"] = list(part)
        try:
            from trustnav.bench.provenance import provenance

            facts = provenance(homes, settings, planners)
            write_report(out, results, metrics, run, published, facts)
        except OSError as exc:
            fail(f"{out}: cannot write the report ({exc.strerror or exc})")
    if as_json:
        view = contract_view(metrics)
        if published is not None:
            view["published"] = contract_view(published["planners"])["planners"]
            view["published_source"] = published["source"]
        typer.echo(json.dumps(view))
    else:
        from rich.console import Console

        from trustnav.bench.report import rich_tables

        console = Console()
        for table in rich_tables(metrics, published):
            console.print(table)
        if published is not None:
            console.print(f"* published: {published['source']}.")
    from trustnav.bench.metrics import llm_summary

    for line in llm_summary(metrics):
        typer.echo(line, err=True)
    typer.echo(
        f"{len(entries)} queries x {len(planners)} planners in {wall:.2f} s"
        + (f"; report in {out}" if out is not None else ""),
        err=True,
    )


def _run_with_progress(runner: Any, homes: list[Any]) -> Any:
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    console = Console(stderr=True)
    columns = (TextColumn("bench"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=console, transient=True) as progress:
        task = progress.add_task("bench", total=runner.total(homes))
        return runner.run(homes, progress=lambda n: progress.advance(task, n))


@app.command()
def generate(
    homes: Annotated[int, typer.Option("--homes", min=1, help="Number of homes.")] = 20,
    per_home: Annotated[
        int, typer.Option("--per-home", min=5, help="Instructions per home (all five categories).")
    ] = 100,
    seed: Annotated[int, typer.Option("--seed", help="Random seed: same seed, same files.")] = 0,
    out: Annotated[Path, typer.Option("--out", help="Output directory.")] = Path("generated"),
) -> None:
    """Generate procedural homes with TRUST-NAV datasets (ground truth by construction)."""
    from trustnav.bench.generator import write_suite

    try:
        index_path = write_suite(out, homes=homes, per_home=per_home, seed=seed)
    except OSError as exc:
        fail(f"{out}: cannot write the generated benchmark ({exc.strerror or exc})")
    except TrustnavError as exc:
        fail(str(exc))
    typer.echo(f"{homes} homes x {per_home} instructions written; index: {index_path}")
