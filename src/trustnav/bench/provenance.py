"""What produced a report: trustnav's version, the settings, and digests of the data.

Recorded in metrics.json and results.json so that a figure can be traced to its inputs. Planner
settings name the model and the host of the LLM endpoint, never a key.
"""

from __future__ import annotations

import hashlib
from dataclasses import asdict
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from trustnav.bench.runner import Home
from trustnav.config import TrustnavConfig


def sha256_of(path: Path | None) -> str | None:
    if path is None:
        return None
    digest = hashlib.sha256()
    with path.open("rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def data_digests(homes: list[Home]) -> list[dict[str, Any]]:
    """Per home: its name, start, and the SHA-256 of its map and dataset files."""
    return [
        {
            "name": home.name,
            "map_sha256": sha256_of(home.map_path),
            "dataset_sha256": sha256_of(home.dataset_path),
            "start": [home.start.x, home.start.y],
        }
        for home in homes
    ]


def planner_settings(config: TrustnavConfig) -> dict[str, Any]:
    """The LLM settings that shape answers: model and endpoint host, never the key."""
    llm = config.llm
    return {
        "model": llm.model,
        "base_url_host": urlsplit(llm.base_url).hostname if llm.base_url else None,
        "temperature": llm.temperature,
        "output_mode": llm.output_mode,
        "max_tool_calls": llm.max_tool_calls,
    }


def provenance(homes: list[Home], config: TrustnavConfig, planners: list[str]) -> dict[str, Any]:
    from trustnav import __version__

    return {
        "trustnav_version": __version__,
        "planners": planners,
        "decision": asdict(config.decision),
        "planner_settings": planner_settings(config),
        "data": data_digests(homes),
    }
