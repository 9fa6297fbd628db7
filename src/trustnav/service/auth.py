"""Who may call the /v1 routes: bearer tokens with a role, checked against stored hashes.

Tokens come from a TOML file of entries (``--tokens``; name, role and the SHA-256 of the token,
never the token) or, for one full-rights token, from ``TRUSTNAV_API_TOKEN`` or ``--token-file``.
Tokens are random and long (``trustnav token add`` makes them), so a plain SHA-256 is enough: a
slow password hash would protect guessable secrets, and these are not guessable.
"""

from __future__ import annotations

import hashlib
import hmac
import math
import os
import re
import stat
import tomllib
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from trustnav.errors import ConfigError

TOKEN_ENV = "TRUSTNAV_API_TOKEN"
MIN_TOKEN_CHARS = 16
MIN_TOKEN_BITS = 64.0

Role = Literal["operator", "admin"]
Right = Literal["plan", "read_map", "write_map", "read_audit"]

RIGHTS: dict[str, frozenset[str]] = {
    "operator": frozenset({"plan", "read_map"}),
    "admin": frozenset({"plan", "read_map", "write_map", "read_audit"}),
}
"""What each role may do: operators plan and read maps; admins also put maps and read the audit."""

NAME_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$")


@dataclass(frozen=True)
class Principal:
    """The caller of one request, as the audit trail and the logs name it."""

    name: str
    role: str

    def may(self, right: str) -> bool:
        return right in RIGHTS[self.role]


@dataclass(frozen=True)
class TokenEntry:
    name: str
    role: str
    sha256: str


def token_digest(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


def _entropy_bits(token: str) -> float:
    """The token's length times the Shannon entropy of its characters: repeats score low."""
    counts = Counter(token)
    per_char = -sum(n / len(token) * math.log2(n / len(token)) for n in counts.values())
    return per_char * len(token)


WEAK_TOKEN_RULES: tuple[tuple[Callable[[str], bool], str], ...] = (
    (lambda t: len(t) >= MIN_TOKEN_CHARS, f"must be at least {MIN_TOKEN_CHARS} characters"),
    (
        lambda t: t.isascii() and not any(c.isspace() for c in t),
        "must be printable ASCII without spaces",
    ),
    (
        lambda t: max(Counter(t).values()) <= len(t) // 4,
        "repeats one character too often (use `trustnav token add` to make a random one)",
    ),
    (
        lambda t: _entropy_bits(t) >= MIN_TOKEN_BITS,
        f"is too predictable (under {MIN_TOKEN_BITS:g} bits; use `trustnav token add`)",
    ),
)
"""A token is refused with the first rule it breaks."""


def check_token_strength(token: str, source: str) -> str:
    for passes, problem in WEAK_TOKEN_RULES:
        if not passes(token):
            raise ConfigError(f"{source}: the API token {problem}")
    return token


def check_private(path: Path) -> None:
    """A secret file that others may read is refused: its owner should fix the mode first."""
    if os.name != "posix":
        return
    mode = path.stat().st_mode
    if mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise ConfigError(
            f"{path}: readable by other users (mode {stat.S_IMODE(mode):o}); run chmod 600 {path}"
        )


def load_token(token_file: Path | None, environ: Mapping[str, str]) -> str | None:
    """The single full-rights token (the file wins over the environment), or None."""
    if token_file is not None:
        try:
            check_private(token_file)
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
    return check_token_strength(token, source)


def load_token_entries(path: Path) -> list[TokenEntry]:
    """The ``[[token]]`` entries of a tokens file; one ConfigError naming the first problem."""
    try:
        check_private(path)
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ConfigError(f"{path}: tokens file not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML ({exc})") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: cannot read tokens file ({exc})") from None
    raw = data.get("token", [])
    if not isinstance(raw, list):
        raise ConfigError(f"{path}: 'token' must be an array of tables ([[token]])")
    entries: list[TokenEntry] = []
    for i, item in enumerate(raw):
        where = f"{path}: token[{i}]"
        if not isinstance(item, dict) or set(item) != {"name", "role", "sha256"}:
            raise ConfigError(f"{where}: needs exactly the keys name, role and sha256")
        name, role, digest = item["name"], item["role"], item["sha256"]
        if not isinstance(name, str) or not NAME_PATTERN.match(name):
            raise ConfigError(f"{where}: name must be letters, digits, '.', '_' or '-'")
        if role not in RIGHTS:
            raise ConfigError(f"{where}: role must be one of {', '.join(RIGHTS)}, not {role!r}")
        if not isinstance(digest, str) or not re.fullmatch(r"[0-9a-f]{64}", digest):
            raise ConfigError(f"{where}: sha256 must be 64 lower-case hex digits")
        if any(e.name == name for e in entries):
            raise ConfigError(f"{where}: the name {name!r} is used twice")
        entries.append(TokenEntry(name, role, digest))
    return entries


def format_entry(entry: TokenEntry) -> str:
    return f'[[token]]\nname = "{entry.name}"\nrole = "{entry.role}"\nsha256 = "{entry.sha256}"\n'


class Authenticator:
    """Maps a presented bearer token to its principal; ``open_access`` lets everyone in."""

    def __init__(self, entries: Sequence[TokenEntry], open_access: bool = False) -> None:
        self.entries = list(entries)
        self.open_access = open_access

    @classmethod
    def from_setup(
        cls, env_token: str | None, entries: Sequence[TokenEntry], insecure_local: bool
    ) -> Authenticator:
        """The env/file token (named ``env``, admin) plus the tokens file's entries."""
        combined = list(entries)
        if env_token is not None:
            combined.insert(0, TokenEntry("env", "admin", token_digest(env_token)))
        return cls(combined, open_access=not combined and insecure_local)

    def identify(self, presented: str | None) -> Principal | None:
        if self.open_access:
            return Principal("local", "admin")
        if not presented:
            return None
        digest = token_digest(presented).encode("ascii")
        found: TokenEntry | None = None
        for entry in self.entries:  # every entry compared, in constant time each
            if hmac.compare_digest(digest, entry.sha256.encode("ascii")):
                found = entry
        return Principal(found.name, found.role) if found else None
