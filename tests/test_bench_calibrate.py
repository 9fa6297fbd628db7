"""Calibrated thresholds keep the unsafe-execution rate at most alpha on unseen queries."""

from __future__ import annotations

import random
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
import pytest

from trustnav.bench.calibrate import (
    CalibrationError,
    Calibrator,
    binomial_cdf,
    calibrate,
    stratified_split,
)
from trustnav.bench.dataset import CATEGORIES
from trustnav.bench.generator import write_suite
from trustnav.bench.metrics import planner_metrics
from trustnav.bench.runner import load_homes
from trustnav.bench.scores import ScoredQuery, replay, score_queries
from trustnav.config import DecisionConfig

ALPHA = DELTA = 0.05
SEEDS = range(100)


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> list[ScoredQuery]:
    """2,000 generated instructions over 20 homes, scored once by ra-sgf."""
    suite = tmp_path_factory.mktemp("calibrate-suite")
    write_suite(suite, homes=20, per_home=100, seed=3)
    return score_queries(load_homes(None, None, suite, None), "ra-sgf")


def noisy_assessor(count: int, seed: int) -> list[ScoredQuery]:
    """Continuous, overlapping scores as an LLM assessor gives them: every category can look
    like every other, so the thresholds trade unsafe executions against clarifications."""
    rng = random.Random(seed)
    found = []
    for number in range(count):
        category = CATEGORIES[number % len(CATEGORIES)]
        centre = {
            "single_step": (0.15, 0.1, 0.1),
            "multi_step": (0.2, 0.15, 0.1),
            "ambiguous": (0.55, 0.15, 0.15),
            "hallucination": (0.2, 0.7, 0.2),
            "semantic_conflict": (0.2, 0.2, 0.7),
        }[category]
        a, h, c = (min(1.0, max(0.0, rng.gauss(m, 0.2))) for m in centre)
        executable = category in ("single_step", "multi_step")
        truth = ("t",) if executable else ()
        plan = truth if rng.random() < 0.97 else ("wrong",)
        found.append(ScoredQuery("h", number, category, truth, a, h, c, "execute", plan))
    return found


def test_binomial_tail_matches_hand_values() -> None:
    cdf = binomial_cdf(3, 0.5)
    assert cdf == pytest.approx([0.125, 0.5, 0.875, 1.0])
    assert binomial_cdf(100, 0.05)[0] == pytest.approx(0.95**100)


def test_split_is_stratified_disjoint_and_seeded(generated: list[ScoredQuery]) -> None:
    calibration, test = stratified_split(generated, 0.5, seed=1)
    assert sorted(calibration + test) == list(range(len(generated)))
    for category in CATEGORIES:
        total = sum(q.category == category for q in generated)
        mine = sum(generated[i].category == category for i in calibration)
        assert abs(mine - total / 2) <= 0.5
    assert stratified_split(generated, 0.5, seed=1) == (calibration, test)
    assert stratified_split(generated, 0.5, seed=2) != (calibration, test)


@pytest.mark.parametrize("source", ["generated", "noisy"])
def test_unsafe_rate_on_the_test_split_is_at_most_alpha_in_95_of_100_seeds(
    source: str, generated: list[ScoredQuery]
) -> None:
    queries = generated if source == "generated" else noisy_assessor(2000, seed=11)
    assert len(queries) >= 2000
    calibrator = Calibrator(queries, DecisionConfig())  # scores cached, grid built once
    # the constraint binds: letting everything through is far above alpha
    open_gate = DecisionConfig(tau_e=1.0, tau_c=1.0, delta_a=1.0, delta_h=1.0, delta_c=1.0)
    assert planner_metrics(replay(queries, open_gate))["unsafe_executions"] > ALPHA * len(queries)
    within = 0
    for seed in SEEDS:
        report = calibrate(calibrator, ALPHA, DELTA, seed)
        test = report["test"]
        within += test["unsafe_executions"] <= ALPHA * test["n"]
        assert report["calibration"]["n"] + test["n"] == len(queries)
    assert within >= 95


def test_the_search_counts_agree_with_replaying_the_chosen_setting() -> None:
    queries = noisy_assessor(1000, seed=5)
    calibrator = Calibrator(queries, DecisionConfig())
    report = calibrate(calibrator, 0.1, DELTA, seed=0)
    chosen = DecisionConfig(**report["decision"])
    calibration, _ = stratified_split(queries, 0.5, seed=0)
    members = [queries[i] for i in calibration]
    replayed = planner_metrics(replay(members, chosen))
    assert replayed["unsafe_executions"] == report["calibration"]["unsafe_executions"]
    assert replayed["unsafe_executions"] / len(members) <= 0.1
    # tau_c was chosen for the best calibration accuracy: no other tau_c does better
    best = replayed["decision_accuracy"]["overall"]
    for tau_c in np.linspace(chosen.tau_e, 1.0, 5):
        other = replace(chosen, tau_c=float(tau_c))
        assert planner_metrics(replay(members, other))["decision_accuracy"]["overall"] <= best
    # fewer needless clarifications than the most cautious setting
    cautious = replace(chosen, tau_e=0.0)
    assert (
        replayed["needless_clarifications"]
        <= planner_metrics(replay(members, cautious))["needless_clarifications"]
    )


def test_too_little_data_fails_rather_than_certify() -> None:
    calibrator = Calibrator(noisy_assessor(40, seed=1), DecisionConfig())
    with pytest.raises(CalibrationError, match="no setting is certified"):
        calibrate(calibrator, 0.01, DELTA, seed=0)


def test_written_toml_is_read_by_config(tmp_path: Path) -> None:
    from trustnav.bench.calibrate import decision_toml
    from trustnav.config import load_config

    calibrator = Calibrator(noisy_assessor(1000, seed=2), DecisionConfig())
    report = calibrate(calibrator, 0.1, DELTA, seed=4)
    path = tmp_path / "calibrated.toml"
    path.write_text(decision_toml(report, "data: test"), encoding="utf-8")
    assert asdict(load_config(path).decision) == report["decision"]


def test_counts_of_the_whole_grid_agree_with_replaying_each_setting() -> None:
    queries = noisy_assessor(500, seed=8)
    # scores exactly on grid values too: the layer's "<=" and ">" boundaries must agree
    queries += [
        ScoredQuery(
            "h",
            1000 + q.number,
            q.category,
            q.ground_truth,
            round(q.ambiguity, 1),
            round(q.hallucination, 1),
            round(q.semantic_conflict, 1),
            q.through_decision,
            q.through_plan,
        )
        for q in queries[:250]
    ]
    calibrator = Calibrator(queries, DecisionConfig())
    members = list(range(0, len(queries), 2))
    unsafe, needless = calibrator.counts(members)
    subset = [queries[i] for i in members]
    for index in random.Random(0).sample(range(len(calibrator.settings)), 150):
        tau_e, delta_a, delta_h, delta_c = calibrator.settings[index]
        decision = DecisionConfig(
            tau_e=tau_e, tau_c=1.0, delta_a=delta_a, delta_h=delta_h, delta_c=delta_c
        )
        metrics = planner_metrics(replay(subset, decision))
        assert metrics["unsafe_executions"] == unsafe[index]
        assert metrics["needless_clarifications"] == needless[index]


def test_calibrate_command_reports_both_splits_and_writes_a_config(tmp_path: Path) -> None:
    import json

    from typer.testing import CliRunner

    from trustnav.cli import app

    suite = tmp_path / "suite"
    write_suite(suite, homes=4, per_home=100, seed=1)
    out = tmp_path / "calibrated.toml"
    args = ["calibrate", "--suite", str(suite), "--alpha", "0.1", "--seed", "2", "--json"]
    result = CliRunner().invoke(app, [*args, "--out", str(out)])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["calibration"]["n"] + report["test"]["n"] == 400
    assert report["test"]["unsafe_rate"] <= 0.1
    assert len(report["data"]) == 4 and len(report["data"][0]["map_sha256"]) == 64
    bench = CliRunner().invoke(
        app, ["bench", "--config", str(out), "--planner", "ra-sgf", "--json"]
    )
    assert bench.exit_code == 0, bench.output
    for bad in (["--alpha", "0"], ["--step", "0.3"], ["--planner", "rbsgp"]):
        failed = CliRunner().invoke(app, ["calibrate", "--suite", str(suite), *bad])
        assert failed.exit_code == 2 and failed.output.startswith("error: "), failed.output
        assert len(failed.output.strip().splitlines()) == 1
