"""uvicorn, hardened: a deadline for request headers, a connection cap, JSON for its own errors.

uvicorn's keep-alive timer stops at a connection's first byte, so a client that sends one header
line every few seconds would hold its connection (and, past ``limit_concurrency``, make every
other request a plain-text 503). Here each connection must finish its request headers within
``header_timeout`` seconds of connecting or of its previous response; beyond ``max_connections``
(uvicorn's ``limit_concurrency``, counted here in connections only) a new connection is answered
503 (one JSON line) and closed.
"""

from __future__ import annotations

import asyncio
import json
import os
from typing import Any

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol

HEADER_TIMEOUT = 10.0
MAX_CONNECTIONS = 1024
HEADER_TIMEOUT_ENV = "TRUSTNAV_HEADER_TIMEOUT"


def raw_json_response(status: int, reason: str, detail: str, extra: str = "") -> bytes:
    body = json.dumps({"detail": detail}).encode()
    head = (
        f"HTTP/1.1 {status} {reason}\r\ncontent-type: application/json\r\n"
        f"content-length: {len(body)}\r\nconnection: close\r\n{extra}\r\n"
    )
    return head.encode("ascii") + body


class GuardedH11Protocol(H11Protocol):
    """uvicorn's h11 protocol with the header deadline and the connection cap."""

    def __init__(self, config: Any, *args: Any, **kwargs: Any) -> None:
        super().__init__(config, *args, **kwargs)
        self.header_timeout = float(os.environ.get(HEADER_TIMEOUT_ENV, HEADER_TIMEOUT))
        self.max_connections: int = config.limit_concurrency or MAX_CONNECTIONS
        self.limit_concurrency = None  # in-flight requests are bounded by the app's own queue
        self._header_timer: asyncio.TimerHandle | None = None

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        if len(self.connections) > self.max_connections:
            self.logger.warning("connection refused: %d connections open", len(self.connections))
            transport.write(
                raw_json_response(
                    503,
                    "Service Unavailable",
                    "too many open connections; try again shortly",
                    "retry-after: 1\r\n",
                )
            )
            transport.close()
            return
        self._arm_header_timer()

    def handle_events(self) -> None:
        super().handle_events()
        if self.conn.their_state is not h11.IDLE:
            self._cancel_header_timer()

    def on_response_complete(self) -> None:
        super().on_response_complete()
        if not self.transport.is_closing():
            self._arm_header_timer()

    def connection_lost(self, exc: Exception | None) -> None:
        self._cancel_header_timer()
        super().connection_lost(exc)

    def send_400_response(self, msg: str) -> None:
        self.transport.write(raw_json_response(400, "Bad Request", msg))
        self.transport.close()

    def _arm_header_timer(self) -> None:
        self._cancel_header_timer()
        self._header_timer = self.loop.call_later(self.header_timeout, self._headers_too_slow)

    def _cancel_header_timer(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def _headers_too_slow(self) -> None:
        self._header_timer = None
        if self.transport.is_closing() or self.conn.their_state is not h11.IDLE:
            return
        if self.conn.trailing_data[0]:  # a request has begun: tell the client why it ends
            detail = f"request headers not received within {self.header_timeout:g} s"
            self.transport.write(raw_json_response(408, "Request Timeout", detail))
        self.transport.close()


def run(
    app: object,
    *,
    host: str,
    port: int,
    workers: int,
    log_config: dict[str, Any],
    header_timeout: float = HEADER_TIMEOUT,
    max_connections: int = MAX_CONNECTIONS,
    forwarded_allow_ips: str | None = None,
) -> None:
    """Serve ``app``: an app object (one process), or for ``workers`` > 1 the import string of
    a factory (``module:function``) that each worker process calls. X-Forwarded-For is believed
    only from ``forwarded_allow_ips`` (none by default), so that a client cannot pick the
    address its failed authentications are counted against."""
    import uvicorn

    os.environ[HEADER_TIMEOUT_ENV] = str(header_timeout)  # read by every worker's protocol
    uvicorn.run(
        app,  # type: ignore[arg-type]
        factory=isinstance(app, str),
        host=host,
        port=port,
        workers=workers,
        http=GuardedH11Protocol,
        log_config=log_config,
        access_log=False,
        server_header=False,
        timeout_keep_alive=5,
        limit_concurrency=max_connections,  # this protocol counts connections only
        proxy_headers=forwarded_allow_ips is not None,
        forwarded_allow_ips=forwarded_allow_ips,
    )
