"""``trustnav serve``: the HTTP API and web page, served by uvicorn over the store."""

from __future__ import annotations

import os
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from trustnav.cli.common import fail, module_app
from trustnav.errors import TrustnavError

STORE_HELP = (
    "Where the maps and the audit trail live: an SQLite file, or a postgresql:// URL "
    "(default: trustnav/store.sqlite3 in $XDG_DATA_HOME, else in ~/.local/share)."
)


class LogLevel(StrEnum):
    critical = "critical"
    error = "error"
    warning = "warning"
    info = "info"
    debug = "debug"


app = module_app()


@app.command()
def serve(
    map_path: Annotated[
        Path | None,
        typer.Option(
            "--map",
            help="Map JSON for the default home (an empty store gets the bundled smart home).",
        ),
    ] = None,
    store: Annotated[str | None, typer.Option("--store", help=STORE_HELP)] = None,
    host: Annotated[str, typer.Option("--host", help="Address to listen on.")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", min=1, max=65535, help="TCP port.")] = 8000,
    workers: Annotated[
        int, typer.Option("--workers", min=1, max=64, help="Worker processes sharing the store.")
    ] = 1,
    planner: Annotated[
        str, typer.Option("--planner", help="Registered planner answering requests.")
    ] = "ra-sgf",
    token_file: Annotated[
        Path | None,
        typer.Option(
            "--token-file", help="File holding one full-rights token (else TRUSTNAV_API_TOKEN)."
        ),
    ] = None,
    tokens: Annotated[
        Path | None,
        typer.Option("--tokens", help="TOML file of named tokens with roles (trustnav token add)."),
    ] = None,
    insecure_local: Annotated[
        bool,
        typer.Option("--insecure-local", help="Allow no token; then serve on loopback only."),
    ] = False,
    config: Annotated[
        Path | None, typer.Option("--config", help="TOML file of decision and LLM settings.")
    ] = None,
    cors_origin: Annotated[
        list[str] | None,
        typer.Option(
            "--cors-origin", help="An origin allowed to call the API from a browser (repeatable)."
        ),
    ] = None,
    max_stops: Annotated[
        int, typer.Option("--max-stops", min=1, help="Most stops an executed plan may have.")
    ] = 100,
    grounding_seconds: Annotated[
        float, typer.Option("--grounding-seconds", min=0.1, help="Time budget of one plan request.")
    ] = 5.0,
    rate_limit: Annotated[
        float, typer.Option("--rate-limit", min=0, help="Requests per second per token (0: none).")
    ] = 50.0,
    header_timeout: Annotated[
        float,
        typer.Option(
            "--header-timeout", min=0.5, help="Seconds a client has to send its request headers."
        ),
    ] = 10.0,
    max_connections: Annotated[
        int, typer.Option("--max-connections", min=1, help="Open connections per worker.")
    ] = 1024,
    forwarded_allow_ips: Annotated[
        str | None,
        typer.Option(
            "--forwarded-allow-ips",
            help="Proxies whose X-Forwarded-For is believed (comma-separated; default: none).",
        ),
    ] = None,
    log_level: Annotated[
        LogLevel, typer.Option("--log-level", case_sensitive=False, help="Server log level.")
    ] = LogLevel.info,
) -> None:
    """Serve the gate over HTTP: /v1/homes/{home}/plan and /map, /v1/plan, /v1/map, /v1/homes,
    /v1/decisions, /healthz, /readyz, /docs and a web page. Logs are JSON lines on stderr."""
    try:
        import logging.config

        from trustnav.registry import check_planner_name
        from trustnav.service.auth import load_token, load_token_entries
        from trustnav.service.logs import logging_config
        from trustnav.service.startup import (
            SETTINGS_ENV,
            ServeSettings,
            build_app,
            check_exposure,
            check_port_free,
            default_store_path,
            seed_store,
        )

        check_planner_name(planner)
        log_config = logging_config(log_level.value)
        logging.config.dictConfig(log_config)
        token = load_token(token_file, os.environ)
        entries = load_token_entries(tokens) if tokens else []
        check_exposure(host, token, insecure_local, len(entries))
        check_port_free(host, port)
        settings = ServeSettings(
            store=store or str(default_store_path()),
            map_path=str(map_path) if map_path else None,
            config_path=str(config) if config else None,
            planner=planner,
            token_file=str(token_file) if token_file else None,
            tokens_path=str(tokens) if tokens else None,
            insecure_local=insecure_local,
            limits={
                "max_stops": max_stops,
                "grounding_seconds": grounding_seconds,
                "rate_per_second": rate_limit,
                "cors_origins": list(cors_origin or []),
            },
        )
        seed_store(settings)
        served: object = build_app(settings)  # with --workers, a check that each worker can too
        if workers > 1:
            os.environ[SETTINGS_ENV] = settings.to_env()
            served = "trustnav.service.startup:app_from_env"
    except TrustnavError as exc:
        fail(str(exc))
    from trustnav.service.server import run

    run(
        served,
        host=host,
        port=port,
        workers=workers,
        log_config=log_config,
        header_timeout=header_timeout,
        max_connections=max_connections,
        forwarded_allow_ips=forwarded_allow_ips,
    )
