"""Load a semantic map from a file or a parsed JSON value, with one-line error messages."""

from __future__ import annotations

import json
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
