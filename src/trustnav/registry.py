"""Planner names (as on the command line) and how to build each over a map.

Factories are named as ``module:function`` strings and imported on use, so building the default
offline planner never imports an LLM client.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable

from trustnav.config import TrustnavConfig
from trustnav.errors import UnknownPlannerError
from trustnav.map.index import MapIndex
from trustnav.navigator import Navigator

Factory = Callable[[MapIndex, TrustnavConfig], Navigator]

_FACTORIES: dict[str, str] = {
    "ra-sgf": "trustnav.assembly:build_ra_sgf",
    "nsop": "trustnav.baselines.nsop:build",
    "rbsgp": "trustnav.baselines.rbsgp:build",
    "sllmp": "trustnav.llm.baselines:build_sllmp",
    "ta-llmpa": "trustnav.llm.baselines:build_ta_llmpa",
    "ra-sgf-llm": "trustnav.llm.assembly:build_ra_sgf_llm",
    "hybrid": "trustnav.llm.assembly:build_hybrid",
    "hybrid-llm-first": "trustnav.llm.assembly:build_hybrid_llm_first",
}

OFFLINE_PLANNERS: tuple[str, ...] = ("ra-sgf", "nsop", "rbsgp")
"""Planners that need no LLM: the benchmark's default set."""

DEFAULT_PLANNER = "ra-sgf"


def planner_names() -> list[str]:
    return list(_FACTORIES)


def check_planner_name(name: str) -> str:
    if name not in _FACTORIES:
        raise UnknownPlannerError(
            f"unknown planner {name!r}; choose one of: {', '.join(_FACTORIES)}"
        )
    return name


def build_navigator(name: str, index: MapIndex, config: TrustnavConfig | None = None) -> Navigator:
    """Build the named planner over ``index``; raises :class:`UnknownPlannerError` if unknown."""
    module_name, function_name = _FACTORIES[check_planner_name(name)].split(":")
    factory: Factory = getattr(importlib.import_module(module_name), function_name)
    return factory(index, config or TrustnavConfig())
