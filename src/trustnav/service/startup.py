"""Start-up for ``trustnav serve`` (no typer here): checks, the store's seed, the app, uvicorn.

Every worker process builds its app from the same :class:`ServeSettings` (passed to workers as
JSON in an environment variable; it holds paths and numbers, never a token). FastAPI and uvicorn
are imported inside the functions, so other commands never pay for them.
"""

from __future__ import annotations

import gc
import inspect
import ipaddress
import json
import logging
import os
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from trustnav.errors import ConfigError, TrustnavError

if TYPE_CHECKING:
    from fastapi import FastAPI

    from trustnav.config import TrustnavConfig
    from trustnav.geometry import Point
    from trustnav.map.index import MapIndex
    from trustnav.results import PlanResult
    from trustnav.service.homes import Gate
    from trustnav.service.store import Store

log = logging.getLogger(__name__)

SETTINGS_ENV = "TRUSTNAV_SERVE_SETTINGS"


def default_store_path() -> Path:
    """``$XDG_DATA_HOME/trustnav/store.sqlite3`` (``~/.local/share/...`` when unset)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "trustnav" / "store.sqlite3"


@dataclass(frozen=True)
class ServeSettings:
    store: str
    map_path: str | None = None
    config_path: str | None = None
    planner: str = "ra-sgf"
    token_file: str | None = None
    tokens_path: str | None = None
    insecure_local: bool = False
    default_home: str = "default"
    limits: dict[str, Any] = field(default_factory=dict)

    def to_env(self) -> str:
        return json.dumps(asdict(self))

    @classmethod
    def from_env(cls, environ: dict[str, str] | os._Environ[str] = os.environ) -> ServeSettings:
        return cls(**json.loads(environ[SETTINGS_ENV]))


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def check_exposure(host: str, token: str | None, insecure_local: bool, tokens: int = 0) -> None:
    """No token means no server, except ``--insecure-local`` on a loopback address."""
    if token is None and not tokens and not insecure_local:
        raise ConfigError(
            "no API token: set TRUSTNAV_API_TOKEN, pass --token-file or --tokens "
            "(or --insecure-local to serve without one on 127.0.0.1)"
        )
    if token is None and not tokens and not is_loopback(host):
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


class AnswerlessGate:
    """A planner without clarification dialogue (a baseline): answers are refused, not ignored."""

    def __init__(self, navigator: Any, name: str) -> None:
        self.navigator = navigator
        self.name = name

    def handle(
        self, instruction: str, start: Point | None = None, answers: Sequence[str] = ()
    ) -> PlanResult:
        if answers:
            raise TrustnavError(f"answers: planner {self.name!r} does not take answers")
        result: PlanResult = self.navigator.handle(instruction, start)
        return result


def gate_factory(planner: str, settings: TrustnavConfig) -> Any:
    """A function that builds the named planner over a map, as a service gate."""
    from trustnav.registry import build_navigator, check_planner_name

    check_planner_name(planner)

    def factory(index: MapIndex) -> Gate:
        navigator = build_navigator(planner, index, settings)
        if "answers" in inspect.signature(navigator.handle).parameters:
            return navigator  # type: ignore[return-value]
        return AnswerlessGate(navigator, planner)

    return factory


def seed_store(settings: ServeSettings) -> None:
    """Create the store if needed and give the default home a map.

    ``--map FILE`` becomes the default home's next version unless it is that version already;
    without it, an empty store gets the bundled smart-home map.
    """
    from trustnav.data import bundled_map_path
    from trustnav.errors import MapError
    from trustnav.jsonio import read_json
    from trustnav.service.homes import canonical_map
    from trustnav.service.store import Store

    store = Store.open(settings.store)
    try:
        current = store.latest_map(settings.default_home)
        if settings.map_path is None and current is not None:
            return
        path = Path(settings.map_path) if settings.map_path else bundled_map_path()
        document = canonical_map(read_json(path, MapError, what="map"))
        if current is None or current.document != document:
            stored = store.put_map(settings.default_home, document, "serve --map")
            log.info(
                "map seeded",
                extra={
                    "home": settings.default_home,
                    "map_version": stored.version,
                    "source": str(path),
                },
            )
    finally:
        store.close()


def build_app(settings: ServeSettings) -> FastAPI:
    """One worker's app: the store, the tokens, the planner, the limits."""
    from trustnav.config import load_config
    from trustnav.language.typos import preload
    from trustnav.service.app import Limits, create_app
    from trustnav.service.auth import Authenticator, load_token, load_token_entries
    from trustnav.service.store import Store

    preload()  # so that the first request with a typo is not the slow one
    token = load_token(Path(settings.token_file) if settings.token_file else None, os.environ)
    entries = load_token_entries(Path(settings.tokens_path)) if settings.tokens_path else []
    auth = Authenticator.from_setup(token, entries, settings.insecure_local)
    limits = Limits(
        **{**settings.limits, "cors_origins": tuple(settings.limits.get("cors_origins", ()))}
    )
    config = load_config(Path(settings.config_path) if settings.config_path else None)
    factory = gate_factory(settings.planner, config)
    store: Store = Store.open(settings.store)
    app = create_app(
        store,
        factory,
        auth,
        limits,
        planner=settings.planner,
        default_home=settings.default_home,
        decision=config.decision,
    )
    gc.freeze()  # what startup built lives as long as the worker: full collections skip it
    log.info(
        "worker ready",
        extra={"store": store.kind, "planner": settings.planner, "pid": os.getpid()},
    )
    return app


def app_from_env() -> FastAPI:
    """The uvicorn factory each worker process calls (``--workers N``)."""
    return build_app(ServeSettings.from_env())
