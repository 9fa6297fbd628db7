"""``trustnav serve``: the HTTP API and web page, served by uvicorn."""

from __future__ import annotations

import os
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from trustnav.cli.common import app, fail
from trustnav.errors import TrustnavError


class LogLevel(str, Enum):
    critical = "critical"
    error = "error"
    warning = "warning"
    info = "info"
    debug = "debug"


@app.command()
def serve(
    map_path: Annotated[
        Path | None,
        typer.Option("--map", help="Semantic map JSON (default: the bundled smart home)."),
    ] = None,
    host: Annotated[str, typer.Option("--host", help="Address to listen on.")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", min=1, max=65535, help="TCP port.")] = 8000,
    token_file: Annotated[
        Path | None,
        typer.Option("--token-file", help="File holding the API token (else TRUSTNAV_API_TOKEN)."),
    ] = None,
    insecure_local: Annotated[
        bool,
        typer.Option("--insecure-local", help="Allow no token; then serve on loopback only."),
    ] = False,
    config: Annotated[
        Path | None, typer.Option("--config", help="TOML file of decision and LLM settings.")
    ] = None,
    log_level: Annotated[
        LogLevel, typer.Option("--log-level", case_sensitive=False, help="Server log level.")
    ] = LogLevel.info,
) -> None:
    """Serve the gate over HTTP: POST /v1/plan, GET/PUT /v1/map, /healthz, /docs and a web page."""
    try:
        from trustnav.service.auth import load_token
        from trustnav.service.startup import build_app, check_exposure, check_port_free

        token = load_token(token_file, os.environ)
        check_exposure(host, token, insecure_local)
        check_port_free(host, port)
        app = build_app(map_path, config, token)
    except TrustnavError as exc:
        fail(str(exc))
    import uvicorn

    uvicorn.run(
        app,
        host=host,
        port=port,
        log_level=log_level.value,
        server_header=False,
        timeout_keep_alive=5,
        limit_concurrency=256,
    )
