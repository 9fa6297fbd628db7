"""Load a semantic map from a file or a parsed JSON value, with one-line error messages."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from trustnav.errors import MapError
from trustnav.jsonio import read_json
from trustnav.map.model import SemanticMap
from trustnav.map.validate import InvalidMap, semantic_map


def parse_map(data: Any, source: str = "map") -> SemanticMap:
    """Validate parsed JSON as a semantic map; ``source`` names it in error messages."""
    try:
        return semantic_map(data)
    except InvalidMap as exc:
        raise MapError(f"{source}: invalid map: {exc}") from None


def load_map(path: str | Path) -> SemanticMap:
    """Read and validate a map file, raising :class:`MapError` that names the file and problem."""
    data = read_json(Path(path), MapError, what="map")
    return parse_map(data, source=str(path))


@contextmanager
def collector_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector while maps are built (restored after, if it was on).

    Building a large map allocates objects that all survive, and each full collection during the
    build scans everything built so far: about half the time of loading 100,000 objects. A
    process that keeps what it loaded (a server, a benchmark run) should also call
    ``gc.freeze()`` after the block, so that later full collections skip it: at 100,000 objects
    each one otherwise pauses whichever instruction triggers it for about half a second.
    ``benchmarks/latency.py`` measures both.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()
