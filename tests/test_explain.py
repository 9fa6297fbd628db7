"""trustnav.explain: the deciding rule, the findings per mention, what tells candidates apart."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from trustnav import open_map
from trustnav.assembly import build_ra_sgf
from trustnav.config import DecisionConfig
from trustnav.decision import RiskScores, decide
from trustnav.explain import answer_matched, apply_rules, explain, nearest_kind
from trustnav.map.index import MapIndex
from trustnav.pipeline import Pipeline, plan_refused
from trustnav.results import PlanResult, RiskReport

DEFAULTS = DecisionConfig()


@pytest.fixture(scope="module")
def index() -> MapIndex:
    return open_map()


@pytest.fixture(scope="module")
def gate(index: MapIndex) -> Pipeline:
    return build_ra_sgf(index)


def result_with(
    a: float, h: float, c: float, decision: str = "execute", **extra: object
) -> PlanResult:
    overall = overall_of(a, h, c)
    return PlanResult(
        decision=decision,  # type: ignore[arg-type]
        answer="",
        risk=RiskReport(
            ambiguity=a, hallucination=h, semantic_conflict=c, overall=overall, **extra
        ),  # type: ignore[arg-type]
    )


def overall_of(a: float, h: float, c: float) -> float:
    return DEFAULTS.w_a * a + DEFAULTS.w_h * h + DEFAULTS.w_c * c


unit = st.floats(0.0, 1.0)


@given(a=unit, h=unit, c=unit, tau_e=unit, tau_c=unit, deltas=st.tuples(unit, unit, unit))
def test_the_deciding_rule_gives_the_decision_layers_decision(
    a: float, h: float, c: float, tau_e: float, tau_c: float, deltas: tuple[float, float, float]
) -> None:
    config = DecisionConfig(
        tau_e=min(tau_e, tau_c),
        tau_c=max(tau_e, tau_c),
        delta_a=deltas[0],
        delta_h=deltas[1],
        delta_c=deltas[2],
    )
    result = result_with(a, h, c)
    checks = apply_rules(result, config)
    assert checks[-1].held and not any(check.held for check in checks[:-1])
    assert checks[-1].decision == decide(RiskScores(a, h, c), config)[0]


def test_a_conflict_says_which_rule_and_which_objects(index: MapIndex, gate: Pipeline) -> None:
    result = gate.handle("go to the fridge in the bedroom")
    why = explain(result, index, DEFAULTS)
    assert why.rule == "semantic conflict 1.00 > 0.85 (δc): reject"
    assert [check.text for check in why.checks] == [
        "hallucination 0.00 ≤ 0.80",
        "semantic conflict 1.00 > 0.85 (δc): reject",
    ]
    (finding,) = why.findings
    fridges = [i for i, o in index.objects.items() if o.type == "refrigerator"]
    assert (finding.kind, finding.mention, finding.objects) == (
        "semantic_conflict",
        "fridge",
        fridges,
    )


def test_a_missing_name_gets_the_nearest_existing_one(index: MapIndex, gate: Pipeline) -> None:
    why = explain(gate.handle("Go to the stove"), index, DEFAULTS)
    (finding,) = why.findings
    assert finding.kind == "hallucination" and finding.suggestion == "there is an oven"
    assert finding.suggested == [i for i, o in index.objects.items() if o.type == "oven"]
    assert nearest_kind("piano", index) is None  # "plant" is spelt alike but is no stand-in


def test_execute_lists_the_ceilings_it_passed(index: MapIndex, gate: Pipeline) -> None:
    why = explain(gate.handle("Go to the sofa, then the fridge"), index, DEFAULTS)
    assert why.rule == "overall risk 0.00 ≤ 0.30 (τe): execute"
    assert [c.threshold for c in why.checks] == ["delta_h", "delta_c", "delta_a", "tau_e"]
    assert {m.threshold for m in why.marks["overall"]} == {"tau_e", "tau_c"}
    assert [m.value for m in why.marks["semantic_conflict"]] == [0.85]


def test_numbers_that_differ_never_print_equal() -> None:
    why = explain(result_with(0.0, 0.0, 0.851, "reject"), open_map(), DEFAULTS)
    assert why.rule == "semantic conflict 0.851 > 0.850 (δc): reject"


def test_a_refused_plan_says_what_overrode_the_rules(index: MapIndex) -> None:
    refused = result_with(0.0, 0.0, 0.0, "reject").with_flag(
        plan_refused("sofa_9 is not in this map")
    )
    why = explain(refused, index, DEFAULTS)
    assert why.overridden == "plan refused: sofa_9 is not in this map"
    assert refused.risk.flags == ["plan refused: sofa_9 is not in this map"]
    assert [f.kind for f in why.findings] == ["refused"]
    assert why.rule.endswith("then plan refused: sofa_9 is not in this map: reject")
    assert why.findings[0].kind == "refused"


def test_choices_name_only_what_differs(index: MapIndex, gate: Pipeline) -> None:
    everywhere = explain(gate.handle("Go to the chair"), index, DEFAULTS).choices
    assert len({c.label for c in everywhere}) == len(everywhere)
    same_room = gate.handle("Go to the chair", answers=["the one in the living room"])
    labels = [c.label for c in explain(same_room, index, DEFAULTS).choices]
    # two brown wooden chairs in one room: only the distance tells them apart
    assert len(labels) == 2 and all(
        label.endswith(" m away") and "·" not in label for label in labels
    )
    assert labels[0] != labels[1]


def test_an_answer_that_matches_nothing_is_noticed(gate: Pipeline) -> None:
    before = gate.handle("Go to the chair")
    assert not answer_matched(before, gate.handle("Go to the chair", answers=["the purple one"]))
    assert answer_matched(
        before, gate.handle("Go to the chair", answers=["the one in the kitchen"])
    )
    assert answer_matched(before, gate.handle("Go to the chair", answers=["chair_k_1"]))


@pytest.mark.parametrize(
    ("instruction", "kind", "mention"),
    [
        ("go to the garage", "hallucination", "garage"),
        ("go to the bedroom 5", "hallucination", "bedroom 5"),
        ("go to the sofa or the chair", "ambiguity", "the sofa or the chair"),
        ("go to the purple chair", "semantic_conflict", "chair"),
        ("go to the metal desk", "semantic_conflict", "desk"),
    ],
)
def test_the_engines_typed_findings_name_the_mention_and_its_objects(
    index: MapIndex, gate: Pipeline, instruction: str, kind: str, mention: str
) -> None:
    """What each finding is about comes from its code and data, not from its words."""
    first = explain(gate.handle(instruction), index, DEFAULTS).findings[0]
    assert (first.kind, first.mention) == (kind, mention)
    if kind == "semantic_conflict":
        assert first.objects and all(index.objects[i].type == mention for i in first.objects)
