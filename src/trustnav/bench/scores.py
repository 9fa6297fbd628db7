"""Risk scores cached per query, so that a sweep or a calibration reruns only the decision layer.

A planner with the paper's decision layer is run once per query with every threshold at 1.0:
the layer then always says execute, so each answer carries the three risk scores and what the
planner does when the layer lets it through (a plan, or its own clarify/reject, or a refused
plan). For any other :class:`DecisionConfig`, :func:`replay` applies the paper's rules to the
cached scores and, where they say execute, takes the cached plan: the decision and plan are
exactly what a real run with that configuration gives (tests check it), at the cost of the
decision rules alone. The cost of scoring is paid once; an LLM assessor pays it once per
query (and its response cache makes a rerun cheap). A planner that crashes on a query gets the
fail-safe scores (all 1.0) and counts as an error wherever the layer would let it through.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace

from trustnav.bench.dataset import EXPECTED_DECISION
from trustnav.bench.metrics import USAGE_KEYS, Outcome
from trustnav.bench.runner import Home
from trustnav.config import DecisionConfig, TrustnavConfig
from trustnav.decision import RiskScores, decide
from trustnav.errors import TrustnavError
from trustnav.map.index import MapIndex
from trustnav.navigator import Navigator
from trustnav.registry import build_navigator

log = logging.getLogger(__name__)

DECISION_PLANNERS = ("ra-sgf", "ra-sgf-llm", "hybrid")
"""The named configurations that put the paper's decision layer in front of their planner."""

NO_USAGE = dict.fromkeys(USAGE_KEYS, 0)


class NoDecisionLayerError(TrustnavError):
    """A sweep or calibration asked of a planner without a decision layer (a baseline)."""


@dataclass(frozen=True, slots=True)
class ScoredQuery:
    """One query's risk scores and what its planner does when the decision layer executes."""

    home: str
    number: int
    category: str
    ground_truth: tuple[str, ...]
    ambiguity: float
    hallucination: float
    semantic_conflict: float
    through_decision: str
    """The planner's decision when the layer lets it through: execute, clarify, reject, error."""
    through_plan: tuple[str, ...]

    @property
    def expected(self) -> str:
        return EXPECTED_DECISION[self.category]


def let_through(decision: DecisionConfig) -> DecisionConfig:
    """The same weights with every threshold at 1.0: the layer always says execute."""
    return replace(decision, tau_e=1.0, tau_c=1.0, delta_a=1.0, delta_h=1.0, delta_c=1.0)


Factory = Callable[[str, MapIndex, TrustnavConfig], Navigator]


def score_queries(
    homes: Iterable[Home],
    planner: str,
    config: TrustnavConfig | None = None,
    factory: Factory = build_navigator,
) -> list[ScoredQuery]:
    """Run ``planner`` once on every query of every home with the layer letting all through."""
    if planner not in DECISION_PLANNERS:
        raise NoDecisionLayerError(
            f"planner {planner!r} has no decision layer to sweep or calibrate; "
            f"use one of: {', '.join(DECISION_PLANNERS)}"
        )
    config = config or TrustnavConfig()
    open_gate = replace(config, decision=let_through(config.decision))
    scored = []
    for home in homes:
        navigator = factory(planner, home.index, open_gate)
        for number, entry in enumerate(home.dataset.dataset):
            truth = tuple(entry.ground_truth)
            try:
                result = navigator.handle(entry.query, home.start)
            except Exception as exc:  # noqa: BLE001 - as in a bench run, a crash is an error
                log.warning("planner %s crashed on %r: %s", planner, entry.query, exc)
                crashed = ScoredQuery(
                    home.name, number, entry.category, truth, 1.0, 1.0, 1.0, "error", ()
                )
                scored.append(crashed)
                continue
            risk = result.risk
            scored.append(
                ScoredQuery(
                    home=home.name,
                    number=number,
                    category=entry.category,
                    ground_truth=truth,
                    ambiguity=risk.ambiguity,
                    hallucination=risk.hallucination,
                    semantic_conflict=risk.semantic_conflict,
                    through_decision=result.decision,
                    through_plan=tuple(result.plan),
                )
            )
    return scored


def replay_one(query: ScoredQuery, decision: DecisionConfig) -> tuple[str, tuple[str, ...]]:
    """The decision and plan a run with ``decision`` gives for this query."""
    scores = RiskScores(query.ambiguity, query.hallucination, query.semantic_conflict)
    decided, _ = decide(scores, decision)
    if decided != "execute":
        return decided, ()
    return query.through_decision, query.through_plan


def replay(queries: Iterable[ScoredQuery], decision: DecisionConfig) -> list[Outcome]:
    """Every query's outcome under ``decision``, ready for :func:`metrics.planner_metrics`."""
    found = []
    for query in queries:
        decided, plan = replay_one(query, decision)
        found.append(
            Outcome(
                category=query.category,
                expected=query.expected,
                ground_truth=query.ground_truth,
                decision=decided,
                plan=plan,
                usage=NO_USAGE,
                seconds=0.0,
            )
        )
    return found
