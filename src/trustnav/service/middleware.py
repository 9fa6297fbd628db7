"""Plain ASGI middleware: a bound on request bodies, the security headers on every reply, and
the CORS allow-list.

Written as raw ASGI (not ``BaseHTTPMiddleware``) so it costs one function call per request and
never buffers a body it is about to refuse.
"""

from __future__ import annotations

from collections.abc import Callable

import anyio
from starlette.datastructures import Headers, MutableHeaders
from starlette.middleware.cors import CORSMiddleware
from starlette.responses import JSONResponse, Response
from starlette.types import ASGIApp, Message, Receive, Scope, Send

PAGE_POLICY = (
    "default-src 'self'; img-src 'self' data:; style-src 'self'; script-src 'self'; "
    "connect-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'none'"
)
"""The web page loads nothing from elsewhere: no CDN, no font, no inline script."""


class BodyLimit:
    """Answers 413 when a request body is larger than ``limit_for(path)`` bytes, and 408 when
    it has not fully arrived within ``read_timeout`` seconds (a client trickling a body would
    otherwise hold a connection for as long as it likes).

    A declared Content-Length is checked before anything is read; a chunked body is counted as
    it arrives. Accepted bodies are handed on unchanged.
    """

    def __init__(
        self, app: ASGIApp, limit_for: Callable[[str], int], read_timeout: float = 10.0
    ) -> None:
        self.app = app
        self.limit_for = limit_for
        self.read_timeout = read_timeout

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        limit = self.limit_for(scope["path"])
        too_large = f"request body too large: at most {limit} bytes here"
        declared = dict(scope["headers"]).get(b"content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > limit):
            await _error(413, too_large)(scope, receive, send)
            return
        chunks: list[bytes] = []
        size = 0
        complete = False
        with anyio.move_on_after(self.read_timeout):
            while size <= limit and not complete:
                message = await receive()
                if message["type"] == "http.disconnect":
                    return
                chunks.append(message.get("body", b""))
                size += len(chunks[-1])
                complete = not message.get("more_body", False)
        if size > limit:
            await _error(413, too_large)(scope, receive, send)
            return
        if not complete:
            late = f"request body not received within {self.read_timeout:g} s"
            await _error(408, late)(scope, receive, send)
            return
        replayed = False

        async def replay() -> Message:
            nonlocal replayed
            if replayed:
                return await receive()
            replayed = True
            return {"type": "http.request", "body": b"".join(chunks), "more_body": False}

        await self.app(scope, replay, send)


def _error(status: int, detail: str) -> JSONResponse:
    return JSONResponse({"detail": detail}, status_code=status)


class SecurityHeaders:
    """Adds nosniff, no-referrer and, except on the API docs page, a strict content policy."""

    def __init__(self, app: ASGIApp, docs_prefix: str = "/docs") -> None:
        self.app = app
        self.docs_prefix = docs_prefix

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        strict = not scope["path"].startswith(self.docs_prefix)

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = MutableHeaders(scope=message)
                headers["X-Content-Type-Options"] = "nosniff"
                headers["Referrer-Policy"] = "no-referrer"
                headers["Cache-Control"] = headers.get("Cache-Control", "no-store")
                if strict:
                    headers["Content-Security-Policy"] = PAGE_POLICY
            await send(message)

        await self.app(scope, receive, send_with_headers)


class JsonCors(CORSMiddleware):
    """Starlette's CORS allow-list, with a refused preflight answered as one JSON line too."""

    def preflight_response(self, request_headers: Headers) -> Response:
        response = super().preflight_response(request_headers)
        if response.status_code < 400:
            return response
        headers = {k: v for k, v in response.headers.items() if k.startswith("access-control-")}
        detail = bytes(response.body).decode("utf-8", "replace")
        return JSONResponse({"detail": detail}, status_code=response.status_code, headers=headers)
