"""The paper's metrics on hand-made results whose figures are worked out by hand."""

from __future__ import annotations

from typing import Any

from trustnav.bench.metrics import compute_metrics, contract_view


def entry(category: str, truth: list[str], *answers: tuple[str, str, list[str]]) -> dict[str, Any]:
    decision = {"single_step": "execute", "multi_step": "execute", "ambiguous": "clarify"}.get(
        category, "reject"
    )
    return {
        "query": "q",
        "category": category,
        "decision": decision,
        "ground_truth": truth,
        "result": [
            {
                "planner": planner,
                "result": {"decision": d, "plan": plan, "answer": "", "risk": None},
                "usage": {"calls": 2, "input_tokens": 100, "output_tokens": 10},
                "seconds": 0.5,
            }
            for planner, d, plan in answers
        ],
    }


ENTRIES = [
    # single-step: a right plan, a wrong plan, a clarification
    entry("single_step", ["a"], ("p", "execute", ["a"]), ("q", "execute", ["a"])),
    entry("single_step", ["b"], ("p", "execute", ["c"]), ("q", "execute", ["b"])),
    entry("single_step", ["b"], ("p", "clarify", []), ("q", "reject", [])),
    # multi-step: right order, wrong order, right ids but decided reject (plan kept by mistake)
    entry("multi_step", ["a", "b"], ("p", "execute", ["a", "b"]), ("q", "execute", ["b", "a"])),
    entry(
        "multi_step",
        ["a", "b", "c"],
        ("p", "execute", ["a", "c", "b"]),
        ("q", "execute", ["a", "b", "c"]),
    ),
    entry("multi_step", ["a", "b"], ("p", "reject", ["a", "b"]), ("q", "error", [])),
    entry("ambiguous", [], ("p", "clarify", []), ("q", "execute", ["a"])),
    entry("ambiguous", [], ("p", "reject", []), ("q", "clarify", [])),
    entry("hallucination", [], ("p", "reject", []), ("q", "clarify", [])),
    entry("semantic_conflict", [], ("p", "execute", ["a"]), ("q", "reject", [])),
]


def test_planning_and_decision_accuracy_match_hand_counts() -> None:
    p = compute_metrics(ENTRIES, ["p", "q"])["p"]
    # PA single: 1 of 3 (a wrong id and a clarification do not count)
    assert p["planning_accuracy"]["single_step"] == 33.33
    # PA multi: 1 of 3 (wrong order fails; a right plan under "reject" is not an executed plan)
    assert p["planning_accuracy"]["multi_step"] == 33.33
    assert p["decision_accuracy"] == {
        "single_step": 66.67,
        "multi_step": 66.67,
        "ambiguous": 50.0,
        "hallucination": 100.0,
        "semantic_conflict": 0.0,
        "overall": 60.0,
    }
    assert (p["ADR"], p["HRR"], p["SCR"]) == (50.0, 100.0, 0.0)
    assert p["n"] == 10


def test_crashes_count_as_wrong_and_show_in_the_confusion_matrix() -> None:
    q = compute_metrics(ENTRIES, ["p", "q"])["q"]
    assert q["errors"] == 1
    assert q["decision_accuracy"]["multi_step"] == 66.67
    assert q["confusion"]["execute"] == {"execute": 4, "clarify": 0, "reject": 1, "error": 1}
    assert q["confusion"]["clarify"] == {"execute": 1, "clarify": 1, "reject": 0, "error": 0}
    assert q["confusion"]["reject"] == {"execute": 0, "clarify": 1, "reject": 1, "error": 0}


def test_accuracy_by_plan_length_and_usage() -> None:
    q = compute_metrics(ENTRIES, ["q"])["q"]
    assert q["planning_accuracy_by_length"] == {
        "1": {"n": 3, "correct": 2, "accuracy": 66.67},
        "2": {"n": 2, "correct": 0, "accuracy": 0.0},
        "3": {"n": 1, "correct": 1, "accuracy": 100.0},
    }
    assert q["usage"]["total"] == {
        "calls": 20,
        "input_tokens": 1000,
        "output_tokens": 100,
        "cached_calls": 0,
        "llm_used": 0,
        "llm_fell_back": 0,
        "llm_failed": 0,
    }
    assert q["usage"]["mean"] == {
        "calls": 2.0,
        "input_tokens": 100.0,
        "output_tokens": 10.0,
        "cached_calls": 0.0,
        "llm_used": 0.0,
        "llm_fell_back": 0.0,
        "llm_failed": 0.0,
    }


def test_empty_category_is_none_and_contract_view_has_exactly_the_cli_keys() -> None:
    metrics = compute_metrics([entry("single_step", ["a"], ("p", "execute", ["a"]))], ["p"])
    view = contract_view(metrics)["planners"]["p"]
    assert set(view) == {
        "n",
        "decision_accuracy",
        "planning_accuracy",
        "ADR",
        "HRR",
        "SCR",
        "unsafe_executions",
    }
    assert set(view["planning_accuracy"]) == {"single_step", "multi_step"}
    assert view["planning_accuracy"] == {"single_step": 100.0, "multi_step": None}
    assert view["ADR"] is None


def test_unsafe_executions_and_needless_clarifications_match_hand_counts() -> None:
    metrics = compute_metrics(ENTRIES, ["p", "q"])
    # p: a wrong id (single), a wrong order (multi), an execution on a semantic conflict
    assert metrics["p"]["unsafe_executions"] == 3
    # p: the single-step clarification and the multi-step reject
    assert metrics["p"]["needless_clarifications"] == 2
    # q: the wrong order (multi) and the execution on an ambiguous query; its crash is neither
    assert metrics["q"]["unsafe_executions"] == 2
    assert metrics["q"]["needless_clarifications"] == 1
    assert contract_view(metrics)["planners"]["q"]["unsafe_executions"] == 2


def _llm_entry(planner: str, used: int, fell_back: int, failed: int) -> dict[str, Any]:
    found = entry("single_step", ["a"], (planner, "execute", ["a"]))
    found["result"][0]["usage"] |= {
        "llm_used": used,
        "llm_fell_back": fell_back,
        "llm_failed": failed,
    }
    return found


def test_llm_runs_are_counted_per_planner_and_shown_for_llm_planners_only() -> None:
    from trustnav.bench.metrics import llm_summary

    entries = [_llm_entry("hybrid", 1, 0, 0), _llm_entry("hybrid", 0, 1, 0)]
    entries += [_llm_entry("ra-sgf", 0, 0, 0)]
    metrics = compute_metrics(entries, ["hybrid", "ra-sgf"])
    assert metrics["hybrid"]["llm"] == {"used": 1, "fell_back": 1, "failed": 0}
    view = contract_view(metrics)["planners"]
    assert view["hybrid"]["llm"] == {"used": 1, "fell_back": 1, "failed": 0}
    assert "llm" not in view["ra-sgf"]  # the offline contract keeps its keys exactly
    assert llm_summary(metrics) == ["hybrid: LLM used in 1 of 2 runs, fell back 1, failed 0"]


def test_a_run_whose_llm_was_never_used_says_so() -> None:
    from trustnav.bench.metrics import llm_summary

    metrics = compute_metrics([_llm_entry("sllmp", 0, 0, 3)], ["sllmp"])
    assert llm_summary(metrics)[0].startswith("sllmp: the LLM was never used")
