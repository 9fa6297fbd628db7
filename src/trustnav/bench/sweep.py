"""Threshold sweeps and ablations of the decision layer over cached risk scores.

A sweep is a grid over any of the layer's parameters (w_a, w_h, w_c, tau_e, tau_c, delta_a,
delta_h, delta_c), each setting scored by decision accuracy per category, unsafe executions and
needless clarifications (see ``metrics``). The ablations remove one part of the layer at a time
from a base configuration: each risk signal (its weight set to 0, the other weights rescaled to
sum 1, its ceiling lifted to 1.0 so that it never fires), the hard ceilings (every delta 1.0),
the soft thresholds (tau_e = tau_c = 1.0: execute unless a ceiling fires). Scores come from
``scores``: computed once per query, so every setting costs only the decision rules.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass, replace
from typing import Any

from trustnav.bench.metrics import planner_metrics
from trustnav.bench.scores import ScoredQuery, replay
from trustnav.config import DecisionConfig, InvalidSetting
from trustnav.errors import ConfigError

PARAMETERS = ("w_a", "w_h", "w_c", "tau_e", "tau_c", "delta_a", "delta_h", "delta_c")
WEIGHTS = ("w_a", "w_h", "w_c")
MAX_SETTINGS = 100_000


def parse_values(text: str) -> list[float]:
    """``0.1,0.2,0.5`` or ``START:STOP:STEP`` (STOP included) into values in [0, 1]."""
    try:
        if ":" in text:
            start, stop, step = (float(v) for v in text.split(":"))
            if step <= 0:
                raise ValueError("STEP must be positive")
            count = math.floor((stop - start) / step + 1e-9) + 1
            values = [round(start + i * step, 10) for i in range(max(count, 0))]
        else:
            values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError as exc:
        raise ConfigError(
            f"grid values {text!r}: write V1,V2,... or START:STOP:STEP ({exc})"
        ) from None
    if not values or not all(0.0 <= v <= 1.0 for v in values):
        raise ConfigError(f"grid values {text!r}: give at least one value, each in [0, 1]")
    return values


def parse_grid(specs: Iterable[str]) -> dict[str, list[float]]:
    """``["tau_e=0.1:0.5:0.1", "delta_a=0.3,0.4"]`` into {parameter: values}."""
    grid: dict[str, list[float]] = {}
    for spec in specs:
        name, sep, values = spec.partition("=")
        name = name.strip()
        if not sep or name not in PARAMETERS:
            raise ConfigError(
                f"--grid {spec!r}: write NAME=VALUES with NAME one of {', '.join(PARAMETERS)}"
            )
        if name in grid:
            raise ConfigError(f"--grid {spec!r}: {name} is given twice")
        grid[name] = parse_values(values)
    return grid


def with_weights(base: DecisionConfig, update: dict[str, float]) -> dict[str, float]:
    """``update`` with the weights it does not set rescaled so that the three sum to 1."""
    given = {k: v for k, v in update.items() if k in WEIGHTS}
    free = [k for k in WEIGHTS if k not in given]
    if not given or not free:
        return update
    rest = 1.0 - sum(given.values())
    old = sum(getattr(base, k) for k in free)
    scaled = {k: (rest * getattr(base, k) / old if old else rest / len(free)) for k in free}
    return {**update, **scaled}


def setting(base: DecisionConfig, update: dict[str, float]) -> DecisionConfig | None:
    """``base`` with ``update`` applied (weights kept summing to 1), or None if incoherent."""
    try:
        return replace(base, **with_weights(base, update))
    except InvalidSetting:
        return None


@dataclass(frozen=True)
class Setting:
    label: str
    decision: DecisionConfig


def grid_settings(base: DecisionConfig, grid: dict[str, list[float]]) -> tuple[list[Setting], int]:
    """Every coherent point of the grid (labelled by what it sets) and how many were skipped."""
    names = list(grid)
    total = math.prod(len(v) for v in grid.values())
    if total > MAX_SETTINGS:
        raise ConfigError(f"the grid has {total} settings; at most {MAX_SETTINGS} are swept")
    found, skipped = [], 0
    for values in itertools.product(*(grid[n] for n in names)):
        update = dict(zip(names, values, strict=True))
        decision = setting(base, update)
        if decision is None:
            skipped += 1
            continue
        found.append(Setting(" ".join(f"{k}={v:g}" for k, v in update.items()), decision))
    return found, skipped


SIGNALS = {
    "ambiguity": ("w_a", "delta_a"),
    "hallucination": ("w_h", "delta_h"),
    "semantic conflict": ("w_c", "delta_c"),
}


def ablations(base: DecisionConfig) -> list[Setting]:
    """The base configuration and, one at a time, each part of the layer removed."""
    found = [Setting("base", base)]
    for signal, (weight, ceiling) in SIGNALS.items():
        decision = setting(base, {weight: 0.0, ceiling: 1.0})
        if decision is not None:
            found.append(Setting(f"without {signal}", decision))
    ceilings = {"delta_a": 1.0, "delta_h": 1.0, "delta_c": 1.0}
    found.append(Setting("without hard ceilings", replace(base, **ceilings)))
    soft = {"tau_e": 1.0, "tau_c": 1.0}
    found.append(Setting("without soft thresholds", replace(base, **soft)))
    return found


def evaluate(queries: list[ScoredQuery], settings: Iterable[Setting]) -> list[dict[str, Any]]:
    """Per setting: its parameters, decision accuracy per category, unsafe and needless counts."""
    rows = []
    for one in settings:
        metrics = planner_metrics(replay(queries, one.decision))
        rows.append(
            {
                "label": one.label,
                "decision": asdict(one.decision),
                "n": metrics["n"],
                "decision_accuracy": metrics["decision_accuracy"],
                "unsafe_executions": metrics["unsafe_executions"],
                "needless_clarifications": metrics["needless_clarifications"],
            }
        )
    return rows


def pareto_front(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The settings no other setting beats on both unsafe executions and needless clarifications."""
    points = sorted(rows, key=lambda r: (r["needless_clarifications"], r["unsafe_executions"]))
    front: list[dict[str, Any]] = []
    for row in points:
        if not front or row["unsafe_executions"] < front[-1]["unsafe_executions"]:
            front.append(row)
    return front


def markdown_table(rows: list[dict[str, Any]], title: str) -> str:
    headers = [
        "Setting",
        "Single",
        "Multi",
        "Ambig.",
        "Halluc.",
        "Conflict",
        "Overall",
        "Unsafe",
        "Needless",
    ]
    keys = (
        "single_step",
        "multi_step",
        "ambiguous",
        "hallucination",
        "semantic_conflict",
        "overall",
    )
    lines = [
        f"**{title}**",
        "",
        "| " + " | ".join(headers) + " |",
        "|---|" + "---:|" * (len(headers) - 1),
    ]
    for row in rows:
        accuracy = row["decision_accuracy"]
        cells = ["n/a" if accuracy[k] is None else f"{accuracy[k]:.2f}" for k in keys]
        cells += [str(row["unsafe_executions"]), str(row["needless_clarifications"])]
        lines.append(f"| {row['label']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
