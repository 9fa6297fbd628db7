"""Thresholds chosen from data with a finite-sample guarantee on unsafe executions.

The method is Learn-then-Test (Angelopoulos, Bates, Candès, Jordan and Lei, "Learn then Test:
Calibrating Predictive Algorithms to Achieve Risk Control", 2021, arXiv:2110.01052), the
framework KnowNo (Ren et al., 2023) builds on for asking for help:

1. The labelled queries are split, stratified by category, into a calibration and a test part.
2. A grid of decision-layer settings, fixed before looking at the data, is searched: tau_e,
   delta_a, delta_h and delta_c on a regular grid plus the base configuration's own values
   (the weights stay those of the base configuration). For each setting the loss of a query
   is 1 if it is an unsafe execution.
3. Each setting is a hypothesis "its unsafe-execution rate exceeds alpha", tested on the
   calibration part with the exact binomial p-value P(Binomial(n, alpha) <= unsafe count), and
   the family is controlled at level delta by Bonferroni's correction.
4. Among the settings that pass, the one with the fewest needless clarifications on the
   calibration part is chosen (ties: the one closest to the base configuration). tau_c cannot
   change either count (it only tells clarify from reject), so it is chosen afterwards, among
   values >= tau_e, for the best decision accuracy on the calibration part.

Guarantee: with probability at least 1 - delta over the draw of the calibration data, the
chosen setting's unsafe-execution rate on new queries from the same distribution is at most
alpha. If no setting passes, calibration fails rather than return an uncertified one.

Scores come from ``scores`` (computed once); queries with the same scores and the same outcome
when let through are grouped, so that each split costs a few matrix products.
"""

from __future__ import annotations

import itertools
import math
import random
from collections import defaultdict
from dataclasses import asdict, dataclass, replace
from typing import Any

import numpy as np
import numpy.typing as npt

from trustnav.bench.metrics import planner_metrics
from trustnav.bench.scores import ScoredQuery, replay
from trustnav.config import DecisionConfig
from trustnav.decision import RiskScores, overall_risk
from trustnav.errors import TrustnavError

METHOD = "Learn-then-Test (Angelopoulos et al., 2021), binomial p-values, Bonferroni"
SEARCHED = ("tau_e", "delta_a", "delta_h", "delta_c")


class CalibrationError(TrustnavError):
    """No setting of the grid can be certified on the calibration data."""


def binomial_cdf(n: int, p: float) -> npt.NDArray[np.float64]:
    """P(Binomial(n, p) <= k) for k = 0..n."""
    if p <= 0.0:
        return np.ones(n + 1)
    if p >= 1.0:
        return np.concatenate([np.zeros(n), [1.0]])
    k = np.arange(n + 1)
    log_choose = np.array(
        [math.lgamma(n + 1) - math.lgamma(i + 1) - math.lgamma(n - i + 1) for i in range(n + 1)]
    )
    log_pmf = log_choose + k * math.log(p) + (n - k) * math.log1p(-p)
    return np.minimum(np.cumsum(np.exp(log_pmf)), 1.0)


def stratified_split(
    queries: list[ScoredQuery], fraction: float, seed: int
) -> tuple[list[int], list[int]]:
    """Indices of the calibration and test parts: ``fraction`` of each category calibrates."""
    by_category: dict[str, list[int]] = defaultdict(list)
    for position, query in enumerate(queries):
        by_category[query.category].append(position)
    rng = random.Random(f"trustnav-calibrate:{seed}")
    calibration, test = [], []
    for category in sorted(by_category):
        members = by_category[category][:]
        rng.shuffle(members)
        cut = round(fraction * len(members))
        calibration += members[:cut]
        test += members[cut:]
    return sorted(calibration), sorted(test)


def threshold_grid(step: float) -> list[float]:
    count = round(1.0 / step)
    if count < 1 or not math.isclose(count * step, 1.0):
        raise CalibrationError(f"--step {step:g} must divide 1 (e.g. 0.1, 0.05)")
    return [round(i * step, 10) for i in range(count + 1)]


@dataclass
class Calibrator:
    """The grid and the query groups (same scores, same outcome when let through), built once;
    each split then costs a histogram and its cumulative sums."""

    queries: list[ScoredQuery]
    base: DecisionConfig
    step: float = 0.1

    def __post_init__(self) -> None:
        # a regular grid plus the base configuration's own values: fixed before the data
        self.axes = [
            np.array(sorted({*threshold_grid(self.step), getattr(self.base, name)}))
            for name in SEARCHED
        ]
        self.settings = np.array(list(itertools.product(*self.axes)))
        groups: dict[tuple[Any, ...], int] = {}
        self.group_of = np.empty(len(self.queries), dtype=np.int64)
        for position, query in enumerate(self.queries):
            self.group_of[position] = groups.setdefault(self._key(query), len(groups))
        keys = list(groups)
        self.scores = np.array([k[:3] for k in keys], dtype=float).reshape(-1, 3)
        through = [k[3] for k in keys]
        expected = [k[5] for k in keys]
        truth_executes = np.array([e == "execute" for e in expected])
        ran = np.array([t == "execute" for t in through])
        plan_ok = np.array([k[4] for k in keys])
        self.unsafe_if_run = (ran & ~(truth_executes & plan_ok)).astype(float)
        self.needless_if_run = (truth_executes & np.isin(through, ["clarify", "reject"])).astype(
            float
        )
        self.needless_if_held = truth_executes.astype(float)
        self.correct_if_run = np.array([t == e for t, e in zip(through, expected, strict=True)])
        self.expected = np.array(expected)
        # R exactly as the decision layer computes it, so that boundaries (R == tau_e) agree
        self.risk = np.array(
            [overall_risk(RiskScores(*k[:3]), self.base) for k in keys], dtype=float
        )
        # A group runs under a setting iff each of (R, s_a, s_h, s_c) is <= its threshold
        # (tau_e, delta_a, delta_h, delta_c), i.e. iff the setting's grid index is >= the
        # group's "first passing index" on every axis: counts over all settings are a 4-D
        # histogram at those indices, summed cumulatively along each axis.
        passing = np.column_stack([self.risk, self.scores])
        self.first_passing = tuple(
            np.searchsorted(axis, passing[:, i]) for i, axis in enumerate(self.axes)
        )

    @staticmethod
    def _key(query: ScoredQuery) -> tuple[Any, ...]:
        """What the outcome of a query depends on, whatever the setting."""
        scores = (query.ambiguity, query.hallucination, query.semantic_conflict)
        plan_ok = query.through_plan == query.ground_truth
        return (*scores, query.through_decision, plan_ok, query.expected)

    def sizes(self, members: list[int]) -> npt.NDArray[np.float64]:
        groups = len(self.unsafe_if_run)
        return np.bincount(self.group_of[members], minlength=groups).astype(float)

    def over_runs(self, weights: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        """For every setting (in ``settings`` order), the sum of ``weights`` of the groups
        the decision layer lets through."""
        shape = tuple(len(axis) for axis in self.axes)
        histogram = np.zeros(shape)
        inside = np.all(
            [first < side for first, side in zip(self.first_passing, shape, strict=True)], axis=0
        )
        where = tuple(axis[inside] for axis in self.first_passing)
        np.add.at(histogram, where, weights[inside])
        for axis in range(len(SEARCHED)):
            histogram = np.cumsum(histogram, axis=axis)
        return histogram.reshape(-1)

    def counts(self, members: list[int]) -> tuple[npt.NDArray[np.float64], ...]:
        """Unsafe executions and needless clarifications of every setting on ``members``."""
        sizes = self.sizes(members)
        unsafe = self.over_runs(self.unsafe_if_run * sizes)
        held_needless = float(self.needless_if_held @ sizes)
        needless = held_needless + self.over_runs(
            (self.needless_if_run - self.needless_if_held) * sizes
        )
        return np.rint(unsafe), np.rint(needless)

    def choose(self, members: list[int], alpha: float, delta: float) -> DecisionConfig:
        """The certified setting with the fewest needless clarifications on ``members``."""
        unsafe, needless = self.counts(members)
        n = len(members)
        p_values = binomial_cdf(n, alpha)[unsafe.astype(np.int64)]
        certified = np.flatnonzero(p_values <= delta / len(self.settings))
        if not len(certified):
            raise CalibrationError(
                f"no setting is certified at alpha={alpha:g}, delta={delta:g} on {n} "
                "calibration queries; use more data, a coarser --step, a larger --alpha or a "
                "larger --delta"
            )
        base = np.array([getattr(self.base, name) for name in SEARCHED])
        distance = np.abs(self.settings[certified] - base).sum(axis=1)
        best = certified[np.lexsort((distance, needless[certified]))[0]]
        chosen = dict(zip(SEARCHED, (float(v) for v in self.settings[best]), strict=True))
        return self._best_tau_c(chosen, members)

    def _best_tau_c(self, chosen: dict[str, float], members: list[int]) -> DecisionConfig:
        """tau_c >= tau_e with the best decision accuracy on ``members`` (ties: nearest base).

        Only queries the layer holds back can change (clarify against reject), so the count of
        correct decisions is computed per group for every candidate at once."""
        sizes = self.sizes(members)
        s_a, s_h, s_c = self.scores.T
        ceiling = (s_h > chosen["delta_h"]) | (s_c > chosen["delta_c"])
        ambiguous = ~ceiling & (s_a > chosen["delta_a"])
        runs = ~ceiling & ~ambiguous & (self.risk <= chosen["tau_e"])
        soft = ~ceiling & ~ambiguous & ~runs
        best: tuple[float, float, float] | None = None
        for tau_c in sorted({*threshold_grid(self.step), self.base.tau_c}):
            if tau_c < chosen["tau_e"]:
                continue
            clarifies = ambiguous | (soft & (self.risk <= tau_c))
            rejects = ceiling | (soft & (self.risk > tau_c))
            correct = np.where(
                runs,
                self.correct_if_run,
                (clarifies & (self.expected == "clarify"))
                | (rejects & (self.expected == "reject")),
            )
            key = (-float(correct.astype(float) @ sizes), abs(tau_c - self.base.tau_c), tau_c)
            if best is None or key < best:
                best = key
        tau_c = best[2] if best else 1.0
        return replace(self.base, **chosen, tau_c=tau_c)


def split_report(queries: list[ScoredQuery], decision: DecisionConfig) -> dict[str, Any]:
    metrics = planner_metrics(replay(queries, decision))
    n = metrics["n"]
    return {
        "n": n,
        "decision_accuracy": metrics["decision_accuracy"],
        "unsafe_executions": metrics["unsafe_executions"],
        "unsafe_rate": round(metrics["unsafe_executions"] / n, 6) if n else None,
        "needless_clarifications": metrics["needless_clarifications"],
    }


def calibrate(
    calibrator: Calibrator, alpha: float, delta: float, seed: int, fraction: float = 0.5
) -> dict[str, Any]:
    """Split, choose, and report both parts; ``decision`` is the chosen configuration."""
    if not 0.0 < alpha < 1.0 or not 0.0 < delta < 1.0:
        raise CalibrationError("--alpha and --delta must lie strictly between 0 and 1")
    if not 0.0 < fraction < 1.0:
        raise CalibrationError("--calibration-fraction must lie strictly between 0 and 1")
    calibration, test = stratified_split(calibrator.queries, fraction, seed)
    decision = calibrator.choose(calibration, alpha, delta)
    return {
        "method": METHOD,
        "alpha": alpha,
        "delta": delta,
        "seed": seed,
        "grid": {
            "searched": list(SEARCHED),
            "step": calibrator.step,
            "settings": len(calibrator.settings),
        },
        "decision": asdict(decision),
        "calibration": split_report([calibrator.queries[i] for i in calibration], decision),
        "test": split_report([calibrator.queries[i] for i in test], decision),
    }


def decision_toml(report: dict[str, Any], provenance: str) -> str:
    """The chosen thresholds as a ``--config`` file (a [decision] table, nothing else)."""
    lines = [
        f"# Written by trustnav calibrate: {report['method']}.",
        f"# alpha = {report['alpha']:g}, delta = {report['delta']:g}, seed = {report['seed']}; "
        f"{provenance}",
        f"# calibration: {report['calibration']['n']} queries, "
        f"{report['calibration']['unsafe_executions']} unsafe; test: {report['test']['n']} "
        f"queries, {report['test']['unsafe_executions']} unsafe.",
        "[decision]",
    ]
    lines += [f"{name} = {value!r}" for name, value in report["decision"].items()]
    return "\n".join(lines) + "\n"
