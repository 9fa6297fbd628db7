"""Published figures to set beside a run: the paper's Table 3 and Table 4, all five methods.

Transcribed by hand from the paper's LaTeX source (risk-aware-semantic-grounding.tex, Table 3
``tab:planning_accuracy`` and Table 4 ``tab:decision_accuracy``; TRUST-NAV, 206 queries, every
method run with GPT-5.4-mini). The published RA-SGF is the LLM configuration, so its row is
keyed ``ra-sgf-llm``. The paper reports no unsafe-execution counts.
"""

from __future__ import annotations

from typing import Any

from trustnav.errors import TrustnavError

PAPER_SOURCE = (
    "Risk-Aware Semantic Grounding Framework (RA-SGF) paper, "
    "risk-aware-semantic-grounding.tex: Table 3 (tab:planning_accuracy) and "
    "Table 4 (tab:decision_accuracy); TRUST-NAV, 206 queries, GPT-5.4-mini"
)

_PLANNING = ("single_step", "multi_step")
_DECISION = (
    "single_step",
    "multi_step",
    "ambiguous",
    "hallucination",
    "semantic_conflict",
    "overall",
)

PAPER_TABLE_3: dict[str, tuple[float, ...]] = {
    "nsop": (35.29, 0.00),
    "rbsgp": (58.82, 14.75),
    "sllmp": (97.06, 80.33),
    "ta-llmpa": (100.00, 65.57),
    "ra-sgf-llm": (91.18, 42.62),
}
"""Planning accuracy (%): single-step, multi-step."""

PAPER_TABLE_4: dict[str, tuple[float, ...]] = {
    "nsop": (55.88, 65.57, 0.00, 82.50, 13.33, 46.60),
    "rbsgp": (85.29, 100.00, 0.00, 77.50, 13.33, 60.68),
    "sllmp": (97.06, 93.44, 78.05, 67.50, 86.67, 84.95),
    "ta-llmpa": (100.00, 78.69, 58.54, 92.50, 86.67, 82.04),
    "ra-sgf-llm": (91.18, 72.13, 87.80, 82.50, 96.67, 83.98),
}
"""Decision accuracy (%): single step, multi step, ambiguous, hallucination, conflict, overall."""

PAPER_COUNTS = {
    "single_step": 34,
    "multi_step": 61,
    "ambiguous": 41,
    "hallucination": 40,
    "semantic_conflict": 30,
}
"""The paper's Table 2: queries per category."""


def _paper() -> dict[str, dict[str, Any]]:
    rows = {}
    for planner, planning in PAPER_TABLE_3.items():
        decision = dict(zip(_DECISION, PAPER_TABLE_4[planner], strict=True))
        rows[planner] = {
            "n": sum(PAPER_COUNTS.values()),
            "planning_accuracy": dict(zip(_PLANNING, planning, strict=True)),
            "decision_accuracy": decision,
            "ADR": decision["ambiguous"],
            "HRR": decision["hallucination"],
            "SCR": decision["semantic_conflict"],
            "unsafe_executions": None,
            "counts": dict(PAPER_COUNTS),
        }
    return rows


REFERENCES = {"paper": (PAPER_SOURCE, _paper)}


class UnknownReferenceError(TrustnavError):
    """A ``--reference`` name that ships no published figures."""


def reference_names() -> list[str]:
    return list(REFERENCES)


def load_reference(name: str) -> dict[str, Any]:
    """``{"name", "source", "planners": {planner: metrics-shaped published values}}``."""
    if name not in REFERENCES:
        raise UnknownReferenceError(
            f"unknown reference {name!r}; choose one of: {', '.join(REFERENCES)}"
        )
    source, rows = REFERENCES[name]
    return {"name": name, "source": source, "planners": rows()}
