"""trustnav: a risk-aware gate between a person's instruction and a home robot's navigation.

>>> import trustnav
>>> index = trustnav.open_map()                      # the bundled smart home
>>> gate = trustnav.build_navigator("ra-sgf", index)
>>> result = gate.handle("Go to the chair", trustnav.Point(0.2, 4.0))
>>> result.decision
'clarify'

The names below are imported on first use, so that ``import trustnav.cli`` (and a cold
``trustnav plan``) pays for a module only when it is needed.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from trustnav.config import DecisionConfig, LlmConfig, TrustnavConfig, load_config
    from trustnav.errors import (
        ConfigError,
        DatasetError,
        MapError,
        TrustnavError,
        UnknownPlannerError,
    )
    from trustnav.geometry import Point
    from trustnav.map import MapIndex, SemanticMap, load_map
    from trustnav.registry import build_navigator, planner_names
    from trustnav.results import PlanResult, RiskReport

__version__ = "0.1.0"

_HOMES = {
    "trustnav.config": ("DecisionConfig", "LlmConfig", "TrustnavConfig", "load_config"),
    "trustnav.errors": (
        "ConfigError",
        "DatasetError",
        "MapError",
        "TrustnavError",
        "UnknownPlannerError",
    ),
    "trustnav.geometry": ("Point",),
    "trustnav.map": ("MapIndex", "SemanticMap", "load_map"),
    "trustnav.registry": ("build_navigator", "planner_names"),
    "trustnav.results": ("PlanResult", "RiskReport"),
}
_MODULE_OF = {name: module for module, names in _HOMES.items() for name in names}


def __getattr__(name: str) -> Any:
    if name not in _MODULE_OF:
        raise AttributeError(f"module 'trustnav' has no attribute {name!r}")
    value = getattr(importlib.import_module(_MODULE_OF[name]), name)
    globals()[name] = value
    return value


def open_map(path: str | Path | None = None) -> MapIndex:
    """Load and index a map file (the bundled smart home when ``path`` is None)."""
    from trustnav.data import bundled_map_path
    from trustnav.map import MapIndex, load_map

    return MapIndex.build(load_map(path or bundled_map_path()))


__all__ = [
    "ConfigError",
    "DatasetError",
    "DecisionConfig",
    "LlmConfig",
    "MapError",
    "MapIndex",
    "PlanResult",
    "Point",
    "RiskReport",
    "SemanticMap",
    "TrustnavConfig",
    "TrustnavError",
    "UnknownPlannerError",
    "build_navigator",
    "load_config",
    "load_map",
    "open_map",
    "planner_names",
]
