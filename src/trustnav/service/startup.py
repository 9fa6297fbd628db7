"""Start-up checks and app assembly for ``trustnav serve`` (no typer here).

FastAPI and uvicorn are imported inside the functions, so other commands never pay for them.
"""

from __future__ import annotations

import ipaddress
from pathlib import Path
from typing import TYPE_CHECKING

from trustnav.errors import ConfigError

if TYPE_CHECKING:
    from fastapi import FastAPI

    from trustnav.service.app import Gate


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

    return create_app(semantic_map, factory, token, decision=settings.decision)
