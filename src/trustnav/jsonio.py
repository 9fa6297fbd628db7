"""Reading JSON files and turning validation errors into one line a person can act on."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

from trustnav.errors import TrustnavError

if TYPE_CHECKING:  # pydantic is imported by the loaders that validate with it, not by this one
    from pydantic import ValidationError


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a valid JSON number")


def read_json(path: Path, error: type[TrustnavError], what: str) -> Any:
    """Parse a JSON file; every failure becomes ``error`` naming the file (and line, if known)."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise error(f"{path}: {what} file not found") from None
    except IsADirectoryError:
        raise error(f"{path}: is a directory, expected a {what} JSON file") from None
    except UnicodeDecodeError:
        raise error(f"{path}: not a UTF-8 text file") from None
    except OSError as exc:
        raise error(f"{path}: cannot read {what} file ({exc.strerror})") from None
    try:
        return json.loads(text, parse_constant=_reject_constant)
    except json.JSONDecodeError as exc:
        raise error(
            f"{path}: not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})"
        ) from None
    except ValueError as exc:
        raise error(f"{path}: not valid JSON ({exc})") from None


def describe_validation_error(exc: ValidationError) -> str:
    """The first validation problem as ``location: message`` (plus a count of the others)."""
    errors = exc.errors(include_url=False)
    first = errors[0]
    location = "".join(
        f"[{part}]" if isinstance(part, int) else (f".{part}" if i else str(part))
        for i, part in enumerate(first["loc"])
    )
    message = first["msg"].removeprefix("Value error, ")
    if first["type"] == "missing":
        message = "required field is missing"
    text = f"{location}: {message}" if location else message
    if len(errors) > 1:
        text += f" (and {len(errors) - 1} more problem{'s' if len(errors) > 2 else ''})"
    return text
