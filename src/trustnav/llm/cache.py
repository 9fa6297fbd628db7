"""On-disk cache of LLM answers, so that a rerun of a benchmark is reproducible and free.

An entry is keyed by everything the answer depends on: the model and endpoint, the agent's
instructions, tools and output schema, the prompt, what the tools read (a map fingerprint) and
the sampling parameters. One JSON file per key, written atomically, so concurrent runs can share
a cache directory.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import tempfile
from dataclasses import replace
from pathlib import Path
from typing import Any

from trustnav.config import TrustnavConfig

log = logging.getLogger(__name__)


def default_cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "trustnav" / "llm"


def cache_key(parts: dict[str, Any]) -> str:
    """A stable hex digest of ``parts`` (JSON with sorted keys)."""
    text = json.dumps(parts, sort_keys=True, ensure_ascii=False, default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


class ResponseCache:
    """Maps a key to the JSON-able record stored for it; unreadable entries count as misses."""

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)

    def _path(self, key: str) -> Path:
        return self.directory / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict[str, Any] | None:
        path = self._path(key)
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as exc:
            log.warning("ignoring unreadable LLM cache entry %s: %s", path, exc)
            return None
        return record if isinstance(record, dict) else None

    def put(self, key: str, record: dict[str, Any]) -> None:
        path = self._path(key)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            with tempfile.NamedTemporaryFile(
                "w", encoding="utf-8", dir=path.parent, suffix=".tmp", delete=False
            ) as handle:
                json.dump(record, handle, ensure_ascii=False)
            os.replace(handle.name, path)
        except OSError as exc:
            # A cache that cannot be written costs money on the next run, never correctness.
            log.warning("could not write LLM cache entry %s: %s", path, exc)


def without_cache(config: TrustnavConfig) -> TrustnavConfig:
    """The same configuration with the response cache bypassed (the ``--no-cache`` option)."""
    return replace(config, llm=replace(config.llm, use_cache=False))
