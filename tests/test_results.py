"""The result types: what they check, how they add up, and the CLI contract's JSON."""

from __future__ import annotations

import json
from dataclasses import fields

import pytest

from trustnav.findings import Flag
from trustnav.results import PlanResult, RiskReport, Usage


def test_usages_add_field_by_field() -> None:
    names = [f.name for f in fields(Usage)]
    one = Usage(**{name: 1 + i for i, name in enumerate(names)})
    other = Usage(**{name: 10 * (1 + i) for i, name in enumerate(names)})
    total = one + other
    assert [getattr(total, name) for name in names] == [11 * (1 + i) for i in range(len(names))]
    assert Usage.from_data(total.to_data()) == total


@pytest.mark.parametrize("data", [{"calls": "2"}, {"calls": True}, {"tokens": 1}, [1]])
def test_usage_from_data_refuses_what_it_did_not_write(data: object) -> None:
    with pytest.raises(ValueError, match="usage"):
        Usage.from_data(data)


def test_scores_are_floats_in_the_unit_interval() -> None:
    risk = RiskReport(ambiguity=1, hallucination=0, semantic_conflict=0, overall=0.3)
    assert json.dumps(risk.to_data()).startswith('{"ambiguity": 1.0, "hallucination": 0.0')
    with pytest.raises(ValueError, match="overall must be in"):
        RiskReport(ambiguity=0, hallucination=0, semantic_conflict=0, overall=1.5)
    with pytest.raises(ValueError, match="hallucination must be in"):
        RiskReport(ambiguity=0, hallucination=float("nan"), semantic_conflict=0, overall=0)


def test_the_contract_has_the_four_keys_and_a_flag_adds_to_both_lists() -> None:
    risk = RiskReport(ambiguity=0.0, hallucination=0.0, semantic_conflict=0.0, overall=0.0)
    result = PlanResult(decision="execute", answer="Going.", risk=risk, plan=["sofa_1"])
    flagged = result.with_flag(Flag.reported("note", "checked twice"))
    assert list(flagged.contract()) == ["decision", "plan", "answer", "risk"]
    assert flagged.contract()["risk"]["flags"] == ["checked twice"]
    assert [f.text for f in flagged.findings] == ["checked twice"] and result.findings == ()
    with pytest.raises(ValueError, match="decision must be one of"):
        PlanResult(decision="maybe", answer="", risk=risk)  # type: ignore[arg-type]


def test_the_service_schema_states_the_bounds_and_the_finding_fields() -> None:
    from pydantic import TypeAdapter

    from trustnav.explain import Finding

    scores = TypeAdapter(RiskReport).json_schema()["properties"]
    assert all(
        (scores[n]["minimum"], scores[n]["maximum"]) == (0.0, 1.0)
        for n in ("ambiguity", "hallucination", "semantic_conflict", "overall")
    )
    finding = TypeAdapter(Finding).json_schema()["properties"]
    assert finding["suggestion"]["description"] == 'For a missing name: "there is an oven".'
