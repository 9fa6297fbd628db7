"""``trustnav audit``: read the audit trail of plan requests from the store."""

from __future__ import annotations

import json
import re
import time
from datetime import UTC, datetime
from typing import Annotated

import typer

from trustnav.cli.common import fail, module_app
from trustnav.errors import TrustnavError

UNITS = {"s": 1, "m": 60, "h": 3600, "d": 86400}
"""``--since 30m``: a duration back from now, in these units."""


def parse_since(text: str | None, now: float) -> float | None:
    if text is None:
        return None
    relative = re.fullmatch(r"(\d+(?:\.\d+)?)([smhd])", text.strip())
    if relative:
        return now - float(relative[1]) * UNITS[relative[2]]
    try:
        moment = datetime.fromisoformat(text.replace("Z", "+00:00"))
    except ValueError:
        fail(f"--since {text!r}: give a duration (30m, 2h, 7d) or an ISO 8601 time")
    return (moment if moment.tzinfo else moment.replace(tzinfo=UTC)).timestamp()


app = module_app()


@app.command()
def audit(
    store: Annotated[
        str | None, typer.Option("--store", help="The store serve uses (default: as serve).")
    ] = None,
    since: Annotated[
        str | None, typer.Option("--since", help="Only after this: 30m, 2h, 7d or ISO 8601.")
    ] = None,
    home: Annotated[str | None, typer.Option("--home", help="Only this home.")] = None,
    decision: Annotated[
        str | None, typer.Option("--decision", help="Only execute, clarify, reject or refused.")
    ] = None,
    limit: Annotated[int, typer.Option("--limit", min=1, help="At most this many rows.")] = 1000,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object per line.")] = False,
) -> None:
    """Show who asked for what, what the gate decided and planned, oldest first."""
    try:
        from trustnav.service.startup import default_store_path
        from trustnav.service.store import Store

        opened = Store.open(store or str(default_store_path()))
    except TrustnavError as exc:
        fail(str(exc))
    try:
        rows = opened.decisions(
            home=home, since=parse_since(since, time.time()), decision=decision, limit=limit
        )
    finally:
        opened.close()
    for row in rows:
        if as_json:
            typer.echo(json.dumps(row.to_json()))
            continue
        when = datetime.fromtimestamp(row.at, UTC).strftime("%Y-%m-%d %H:%M:%S")
        plan = " -> ".join(row.plan) or "-"
        answers = f" answers={list(row.answers)}" if row.answers else ""
        typer.echo(
            f"{when}  {row.token_name}  {row.home}@v{row.map_version}  {row.decision:<7}  "
            f"{row.instruction!r}{answers}  plan: {plan}  ({row.latency_ms:g} ms)"
        )
