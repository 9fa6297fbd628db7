"""``trustnav token add``: make a random token, store only its hash, print it once."""

from __future__ import annotations

import os
import secrets
from pathlib import Path
from typing import Annotated

import typer

from trustnav.cli.common import command_group, fail, module_app
from trustnav.errors import TrustnavError

app = module_app()
token_app = command_group(app, "token", "Manage the API tokens of `trustnav serve --tokens`.")


@token_app.command("add")
def add(
    name: Annotated[str, typer.Argument(help="Who uses it (a robot, a person, a script).")],
    role: Annotated[
        str,
        typer.Option(
            "--role", help="operator (plan, read maps) or admin (also put maps, read the audit)."
        ),
    ],
    tokens: Annotated[
        Path, typer.Option("--tokens", help="The tokens file (created with mode 600).")
    ] = Path("tokens.toml"),
) -> None:
    """Add a token NAME with a role to the tokens file and print the token (only this once)."""
    from trustnav.service.auth import (
        NAME_PATTERN,
        RIGHTS,
        TokenEntry,
        format_entry,
        load_token_entries,
        token_digest,
    )

    if role not in RIGHTS:
        fail(f"--role {role!r}: choose one of {', '.join(RIGHTS)}")
    if not NAME_PATTERN.match(name):
        fail(f"NAME {name!r}: use letters, digits, '.', '_' or '-' (at most 64)")
    try:
        existing = load_token_entries(tokens) if tokens.exists() else []
    except TrustnavError as exc:
        fail(str(exc))
    if any(entry.name == name for entry in existing):
        fail(f"{tokens}: a token named {name!r} exists already")
    token = secrets.token_urlsafe(32)
    entry = TokenEntry(name, role, token_digest(token))
    try:
        descriptor = os.open(tokens, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o600)
        with os.fdopen(descriptor, "a", encoding="utf-8") as handle:
            handle.write(("\n" if existing else "") + format_entry(entry))
    except OSError as exc:
        fail(f"{tokens}: cannot write ({exc.strerror})")
    typer.echo(token)
    typer.echo(f"added {name!r} ({role}) to {tokens}; the token is shown only now", err=True)
