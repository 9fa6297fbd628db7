"""Sweeps replay the decision layer on cached scores: the same answers as real runs, far cheaper."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from trustnav.bench.generator import write_suite
from trustnav.bench.runner import Home, load_homes
from trustnav.bench.scores import NoDecisionLayerError, replay_one, score_queries
from trustnav.bench.sweep import ablations, grid_settings, pareto_front, parse_grid, setting
from trustnav.cli import app
from trustnav.config import DecisionConfig, TrustnavConfig
from trustnav.errors import ConfigError
from trustnav.registry import build_navigator

CONFIGS = [
    DecisionConfig(),
    DecisionConfig(delta_a=1.0, tau_e=0.6, tau_c=0.9),  # lets ambiguity through
    DecisionConfig(tau_e=0.0, tau_c=0.2, delta_h=0.2, delta_c=0.2),  # strict
    DecisionConfig(w_a=0.6, w_h=0.2, w_c=0.2, delta_a=1.0, delta_h=1.0, delta_c=1.0),
]


@pytest.fixture(scope="module")
def homes(tmp_path_factory: pytest.TempPathFactory) -> list[Home]:
    suite = tmp_path_factory.mktemp("suite")
    write_suite(suite, homes=3, per_home=40, seed=7)
    return load_homes(None, None, None, None) + load_homes(None, None, suite, None)


@pytest.mark.parametrize("decision", CONFIGS)
def test_replay_gives_what_a_real_run_with_that_config_gives(
    homes: list[Home], decision: DecisionConfig
) -> None:
    queries = score_queries(homes, "ra-sgf")
    assert len(queries) == sum(len(h.dataset.dataset) for h in homes)
    config = TrustnavConfig(decision=decision)
    position = 0
    for home in homes:
        navigator = build_navigator("ra-sgf", home.index, config)
        for entry in home.dataset.dataset:
            real = navigator.handle(entry.query, home.start)
            assert replay_one(queries[position], decision) == (real.decision, tuple(real.plan))
            position += 1


def test_a_baseline_has_no_decision_layer_to_sweep(homes: list[Home]) -> None:
    with pytest.raises(NoDecisionLayerError, match="use one of: ra-sgf"):
        score_queries(homes[:1], "nsop")


def test_grid_values_weights_and_incoherent_settings() -> None:
    grid = parse_grid(["tau_e=0.2:0.6:0.2", "tau_c=0.5,0.9"])
    assert grid == {"tau_e": [0.2, 0.4, 0.6], "tau_c": [0.5, 0.9]}
    settings, skipped = grid_settings(DecisionConfig(), grid)
    assert skipped == 1  # tau_e=0.6 > tau_c=0.5
    assert [s.label for s in settings][:2] == ["tau_e=0.2 tau_c=0.5", "tau_e=0.2 tau_c=0.9"]
    # a weight set alone: the other two keep their ratio (0.4 : 0.3) and the sum is 1
    one = setting(DecisionConfig(), {"w_a": 0.65})
    assert one is not None and (one.w_h, one.w_c) == pytest.approx((0.2, 0.15))
    for bad in (["tau_x=0.1"], ["tau_e"], ["tau_e=1.5"], ["tau_e=a,b"], ["tau_e=0.1", "tau_e=0.2"]):
        with pytest.raises(ConfigError):
            parse_grid(bad)


def test_ablations_remove_one_part_each() -> None:
    found = {s.label: s.decision for s in ablations(DecisionConfig())}
    assert found["base"] == DecisionConfig()
    no_h = found["without hallucination"]
    assert (no_h.w_h, no_h.delta_h) == (0.0, 1.0)
    assert no_h.w_a == pytest.approx(0.5) and no_h.w_c == pytest.approx(0.5)
    ceilings = found["without hard ceilings"]
    assert (ceilings.delta_a, ceilings.delta_h, ceilings.delta_c) == (1.0, 1.0, 1.0)
    assert (found["without soft thresholds"].tau_e, found["without soft thresholds"].tau_c) == (
        1.0,
        1.0,
    )


def test_pareto_front_keeps_only_the_unbeaten() -> None:
    rows = [
        {"label": label, "needless_clarifications": n, "unsafe_executions": u}
        for label, n, u in [("a", 0, 9), ("b", 1, 9), ("c", 2, 3), ("d", 2, 1), ("e", 5, 1)]
    ]
    assert [r["label"] for r in pareto_front(rows)] == ["a", "d"]


def test_sweep_command_writes_the_table_json_and_trade_off_figure(tmp_path: Path) -> None:
    args = ["sweep", "--grid", "delta_a=0.2,1.0", "--ablations", "--out", str(tmp_path), "--json"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    assert [r["label"] for r in document["grid"]] == ["delta_a=0.2", "delta_a=1"]
    base = document["ablations"][0]
    assert base["label"] == "base" and base["unsafe_executions"] == 0
    # letting every ambiguity through must execute some ambiguous instruction unsafely
    assert document["grid"][1]["unsafe_executions"] > base["unsafe_executions"]
    assert {"tradeoff.png", "tradeoff.pdf", "tradeoff.svg", "sweep.json", "sweep.md"} <= {
        p.name for p in tmp_path.iterdir()
    }
    bad = CliRunner().invoke(app, ["sweep", "--grid", "delta_a=0.2", "--planner", "nsop"])
    assert bad.exit_code == 2 and "no decision layer" in bad.output
