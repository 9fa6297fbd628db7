"""The decision layer: the paper's rule order, defaults and configuration."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from trustnav.config import DecisionConfig, load_config
from trustnav.decision import RiskScores, decide, overall_risk
from trustnav.errors import ConfigError

PAPER = DecisionConfig()


def test_paper_defaults() -> None:
    assert (PAPER.w_a, PAPER.w_h, PAPER.w_c) == (0.30, 0.40, 0.30)
    assert (PAPER.tau_e, PAPER.tau_c) == (0.30, 0.70)
    assert (PAPER.delta_a, PAPER.delta_h, PAPER.delta_c) == (0.40, 0.80, 0.85)


def test_the_papers_example_a_hallucination_is_rejected_not_clarified() -> None:
    scores = RiskScores(ambiguity=0.0, hallucination=0.9, semantic_conflict=0.0)
    assert overall_risk(scores, PAPER) == pytest.approx(0.36)
    assert decide(scores, PAPER)[0] == "reject"


@pytest.mark.parametrize(
    ("a", "h", "c", "expected"),
    [
        (0.0, 0.0, 0.0, "execute"),
        (0.0, 0.0, 0.86, "reject"),  # conflict ceiling
        (0.0, 0.0, 0.85, "execute"),  # at the ceiling, not over it: R = 0.255
        (0.41, 0.0, 0.0, "clarify"),  # ambiguity ceiling
        (0.9, 0.81, 0.0, "reject"),  # hard rejection comes before the ambiguity ceiling
        (0.4, 0.5, 0.3, "clarify"),  # R = 0.41: soft band
        (0.4, 0.8, 0.85, "clarify"),  # every score at its ceiling, none over: R = 0.695
        (0.4, 0.8, 0.85 - 1e-9, "clarify"),
        (0.0, 0.8, 0.8, "clarify"),  # R = 0.56
    ],
)
def test_rules_apply_in_the_papers_order(a: float, h: float, c: float, expected: str) -> None:
    assert decide(RiskScores(a, h, c), PAPER)[0] == expected


@given(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1))
def test_decision_follows_the_equation_for_any_scores(a: float, h: float, c: float) -> None:
    scores = RiskScores(a, h, c)
    decision, risk = decide(scores, PAPER)
    assert 0.0 <= risk <= 1.0
    if h > 0.8 or c > 0.85:
        assert decision == "reject"
    elif a > 0.4:
        assert decision == "clarify"
    elif risk <= 0.3:
        assert decision == "execute"
    else:
        assert decision == ("clarify" if risk <= 0.7 else "reject")


def test_scores_outside_unit_interval_are_refused() -> None:
    with pytest.raises(ValueError, match="ambiguity score must be in"):
        RiskScores(1.5, 0, 0)


def test_whole_numbers_are_numbers_and_thresholds_are_held_as_floats(tmp_path: Path) -> None:
    path = tmp_path / "only_h.toml"
    path.write_text("[decision]\nw_a = 0\nw_h = 1\nw_c = 0\ntau_c = 1\n")
    config = load_config(path, environ={}).decision
    assert (config.w_h, config.tau_c) == (1.0, 1.0) and isinstance(config.w_h, float)


def test_thresholds_are_configurable_from_toml(tmp_path: Path) -> None:
    path = tmp_path / "strict.toml"
    path.write_text("[decision]\ndelta_a = 0.9\ntau_e = 0.5\n")
    config = load_config(path, environ={}).decision
    assert decide(RiskScores(0.6, 0.0, 0.0), PAPER)[0] == "clarify"
    assert decide(RiskScores(0.6, 0.0, 0.0), config)[0] == "execute"  # R = 0.18 <= 0.5


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("[decision]\nw_a = 0.5\n", "weights w_a + w_h + w_c must sum to 1"),
        ("[decision]\ntau_e = 0.8\n", "tau_e (0.8) must not exceed tau_c (0.7)"),
        ("[decision]\ndelta_h = 2\n", "decision.delta_h"),
        ("[decision]\nunknown = 1\n", "decision.unknown: unknown setting"),
        ('[decision]\ntau_c = "high"\n', "decision.tau_c: must be a number, got 'high'"),
        ("[llm]\nmax_retries = 11\n", "llm.max_retries: must be at most 10, got 11"),
        ("[llm]\ntimeout_seconds = 0\n", "llm.timeout_seconds: must be above 0"),
        ("[llm]\nuse_cache = 1\n", "llm.use_cache: must be true or false"),
        ('[llm]\noutput_mode = "fast"\n', "llm.output_mode: choose one of auto"),
        ("[planner]\nname = 1\n", "planner: unknown section"),
        ("decision = 1\n", "[decision] must be a table"),
        ("[decision\n", "not valid TOML"),
    ],
)
def test_a_bad_config_names_the_file_and_key(tmp_path: Path, text: str, expected: str) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ConfigError) as caught:
        load_config(path, environ={})
    assert expected in str(caught.value) and str(path) in str(caught.value)


def test_llm_settings_come_from_the_environment() -> None:
    config = load_config(None, environ={"TRUSTNAV_LLM_MODEL": "m", "OPENAI_API_KEY": "k"})
    assert (config.llm.model, config.llm.api_key) == ("m", "k")
    config = load_config(None, environ={"TRUSTNAV_LLM_API_KEY": "a", "OPENAI_API_KEY": "k"})
    assert config.llm.api_key == "a"
