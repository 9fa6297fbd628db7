"""Load a semantic map from a file or a parsed JSON value, with one-line error messages."""

from __future__ import annotations

import gc
import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from trustnav.errors import MapError
from trustnav.jsonio import describe_validation_error, read_json
from trustnav.map.model import SemanticMap


def parse_map(data: Any, source: str = "map") -> SemanticMap:
    """Validate parsed JSON as a semantic map; ``source`` names it in error messages."""
    try:
        return SemanticMap.model_validate(data)
    except ValidationError as exc:
        raise MapError(f"{source}: invalid map: {describe_validation_error(exc)}") from None


def load_map(path: str | Path) -> SemanticMap:
    """Read and validate a map file, raising :class:`MapError` that names the file and problem."""
    data = read_json(Path(path), MapError, what="map")
    return parse_map(data, source=str(path))


def map_to_json(semantic_map: SemanticMap) -> str:
    return json.dumps(semantic_map.model_dump(mode="json", exclude_none=True), indent=2)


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
