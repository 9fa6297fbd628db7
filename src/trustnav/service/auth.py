"""Bearer-token authentication for the /v1 routes.

The token comes from ``TRUSTNAV_API_TOKEN`` or a token file; it is compared in constant time so
that response timing does not reveal how much of a guess was right.
"""

import hmac
from collections.abc import Awaitable, Callable, Mapping
from pathlib import Path
from typing import Annotated

from fastapi import Depends, HTTPException, status
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from trustnav.errors import ConfigError

TOKEN_ENV = "TRUSTNAV_API_TOKEN"
MIN_TOKEN_CHARS = 16


def load_token(token_file: Path | None, environ: Mapping[str, str]) -> str | None:
    """The configured token (the file wins over the environment), or None if there is none."""
    if token_file is not None:
        try:
            token = token_file.read_text(encoding="utf-8").strip()
        except FileNotFoundError:
            raise ConfigError(f"{token_file}: token file not found") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"{token_file}: cannot read token file ({exc})") from None
        source = str(token_file)
        if not token:
            raise ConfigError(f"{token_file}: token file is empty")
    else:
        token = environ.get(TOKEN_ENV, "").strip()
        source = TOKEN_ENV
        if not token:
            return None
    if len(token) < MIN_TOKEN_CHARS:
        raise ConfigError(f"{source}: the API token must be at least {MIN_TOKEN_CHARS} characters")
    if any(c.isspace() for c in token) or not token.isascii():
        raise ConfigError(f"{source}: the API token must be printable ASCII without spaces")
    return token


def bearer_check(token: str | None) -> Callable[..., Awaitable[None]]:
    """A FastAPI dependency: 401 unless ``Authorization: Bearer <token>`` matches.

    With no token configured (``--insecure-local``) every request passes. The scheme object makes
    the OpenAPI document, and so the /docs page, offer an "Authorize" button.
    """
    expected = token.encode("ascii") if token else None
    scheme = HTTPBearer(auto_error=False, description="The server's API token.")
    Credentials = Annotated[HTTPAuthorizationCredentials | None, Depends(scheme)]

    # No ``from __future__ import annotations`` in this module: FastAPI must see ``scheme``.
    async def check(credentials: Credentials) -> None:
        if expected is None:
            return
        given = credentials.credentials.encode("utf-8", "replace") if credentials else b""
        if not hmac.compare_digest(given, expected):
            raise HTTPException(
                status_code=status.HTTP_401_UNAUTHORIZED,
                detail="missing or wrong bearer token (send Authorization: Bearer <token>)",
                headers={"WWW-Authenticate": "Bearer"},
            )

    return check
