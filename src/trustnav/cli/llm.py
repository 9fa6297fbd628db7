"""``trustnav llm check``: is the configured LLM endpoint usable, and how will it be used?"""

from __future__ import annotations

from typing import Annotated

import typer

from trustnav.cli.common import (
    ConfigOption,
    MapOption,
    command_group,
    fail,
    module_app,
    open_index,
)
from trustnav.errors import TrustnavError

app = module_app()
llm_app = command_group(app, "llm", "Inspect the configured LLM endpoint.")

_DETAIL_CHARS = 90


@llm_app.command("check")
def check(
    config: ConfigOption = None,
    map_path: MapOption = None,
    instruction: Annotated[
        str | None,
        typer.Option("--instruction", help="The sample instruction the LLM parses."),
    ] = None,
) -> None:
    """Probe the endpoint: reachable, models, output modes, latency, one sample parse.

    Exits 2 with one line when the endpoint is unusable.
    """
    from trustnav.config import load_config
    from trustnav.llm.check import SAMPLE_INSTRUCTION, check_endpoint, describe_parse

    try:
        settings = load_config(config)
        index = open_index(map_path)
        report = check_endpoint(settings, index, instruction or SAMPLE_INSTRUCTION)
    except TrustnavError as exc:
        fail(str(exc))
    listed = ", ".join(report.listed) if report.listed is not None else report.listing_problem
    lines = [
        f"endpoint     {report.endpoint}",
        f"model        {report.model}",
        "reachable    yes",
        f"models       {listed or '(none listed)'}",
        "output modes (best first)",
    ]
    for result in report.modes:
        mark = "works" if result.works else "fails"
        detail = "" if result.works else f"  {result.detail[:_DETAIL_CHARS]}"
        lines.append(f"  {result.mode:<12}{mark}  {result.seconds:5.2f} s{detail}")
    chosen = next(r for r in report.modes if r.mode == report.mode)
    how = "auto: the best that works" if report.configured_mode == "auto" else "configured"
    lines.append(f"using        {report.mode} ({how})")
    lines.append(f"latency      {chosen.seconds:.2f} s for a tiny request")
    sample = report.sample
    lines.append(f'sample       "{sample.instruction}" ({sample.seconds:.2f} s)')
    if sample.parsed is None:
        lines.append(f"  parse      not usable: {sample.problem[: _DETAIL_CHARS * 2]}")
    else:
        lines.append(f"  parse      {describe_parse(sample.parsed)}")
        plan = f": {', '.join(sample.plan)}" if sample.plan else ""
        lines.append(f"  grounded   {sample.decision}{plan}")
    typer.echo("\n".join(lines))
