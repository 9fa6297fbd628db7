"""``trustnav serve``: the HTTP API and web page over one map, served by uvicorn.

FastAPI and uvicorn are imported inside the command, so other commands never pay for them.
"""

from __future__ import annotations

import ipaddress
import os
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from trustnav.errors import ConfigError, TrustnavError

if TYPE_CHECKING:
    from fastapi import FastAPI

    from trustnav.service.app import Gate


class LogLevel(str, Enum):
    critical = "critical"
    error = "error"
    warning = "warning"
    info = "info"
    debug = "debug"


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def check_exposure(host: str, token: str | None, insecure_local: bool) -> None:
    """No token means no server, except ``--insecure-local`` on a loopback address."""
    if token is None and not insecure_local:
        raise ConfigError(
            "no API token: set TRUSTNAV_API_TOKEN or pass --token-file "
            "(or --insecure-local to serve without one on 127.0.0.1)"
        )
    if token is None and not is_loopback(host):
        raise ConfigError(f"--insecure-local serves on loopback only, not on --host {host}")


def check_port_free(host: str, port: int) -> None:
    """Fail with one line (exit 2) before loading anything if the address cannot be bound."""
    import socket

    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except socket.gaierror as exc:
        raise ConfigError(f"--host {host}: cannot resolve ({exc.strerror})") from None
    family, kind, proto, _, address = infos[0]
    with socket.socket(family, kind, proto) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind(address)
        except OSError as exc:
            raise ConfigError(f"cannot listen on {host}:{port} ({exc.strerror})") from None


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
    from trustnav.cli import fail

    try:
        from trustnav.service.auth import load_token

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


def build_app(map_path: Path | None, config_path: Path | None, token: str | None) -> FastAPI:
    """The app over the given (or bundled) map with the RA-SGF pipeline."""
    from trustnav.config import load_config
    from trustnav.data import bundled_map_path
    from trustnav.language.typos import preload
    from trustnav.map import MapIndex, load_map
    from trustnav.service.app import create_app

    preload()  # so that the first request with a typo is not the slow one
    settings = load_config(config_path)
    semantic_map = load_map(map_path or bundled_map_path())

    def factory(index: MapIndex) -> Gate:
        from trustnav.assembly import build_ra_sgf

        return build_ra_sgf(index, settings)

    return create_app(semantic_map, factory, token)
