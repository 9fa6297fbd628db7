"""The runner: journaled answers survive an interruption; --resume neither loses nor repeats."""

from __future__ import annotations

import json
import threading
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from trustnav.bench.dataset import parse_dataset
from trustnav.bench.runner import JOURNAL_NAME, Home, Runner, results_document
from trustnav.config import TrustnavConfig
from trustnav.errors import DatasetError
from trustnav.geometry import Point
from trustnav.map.index import MapIndex
from trustnav.map.loader import parse_map
from trustnav.results import PlanResult, RiskReport

MAP = {
    "rooms": [{"id": "kitchen", "type": "Kitchen", "objects": ["oven_1", "sink_1"]}],
    "objects": [
        {"id": "oven_1", "type": "oven", "position": {"x": 1.0, "y": 0.0}},
        {"id": "sink_1", "type": "sink", "position": {"x": 3.0, "y": 0.0}},
    ],
}
QUERIES = 12


def home() -> Home:
    index = MapIndex.build(parse_map(MAP))
    dataset = parse_dataset(
        {
            "dataset": [
                {
                    "query": f"go to the oven {i}",
                    "category": "single_step",
                    "decision": "execute",
                    "ground_truth": ["oven_1"],
                }
                for i in range(QUERIES)
            ]
        },
        "test",
    )
    return Home.make("home", index, dataset, Point(0.0, 0.0))


@dataclass
class Fake:
    """Answers execute [oven_1]; interrupts (like Ctrl-C) or crashes on chosen calls."""

    interrupt_after: int | None = None
    crash_on: str | None = None
    name: str = "fake"
    asked: list[str] = field(default_factory=list)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def handle(self, instruction: str, start: Point | None = None) -> PlanResult:
        with self.lock:
            if self.interrupt_after is not None and len(self.asked) >= self.interrupt_after:
                raise KeyboardInterrupt
            self.asked.append(instruction)
        if instruction == self.crash_on:
            raise ValueError("boom")
        risk = RiskReport(ambiguity=0, hallucination=0, semantic_conflict=0, overall=0)
        return PlanResult(decision="execute", plan=["oven_1"], answer="ok", risk=risk)


def runner_for(fake: Fake, out: Path, resume: bool = False, jobs: int = 1) -> Runner:
    return Runner(
        ["fake"],
        TrustnavConfig(),
        jobs=jobs,
        journal_dir=out,
        resume=resume,
        factory=lambda name, index, config: fake,
    )


def journal_queries(out: Path) -> list[int]:
    lines = (out / JOURNAL_NAME).read_text().splitlines()[1:]
    return [json.loads(line)["query"] for line in lines]


@pytest.mark.parametrize("jobs", [1, 3])
def test_interrupted_run_resumes_without_loss_or_repetition(tmp_path: Path, jobs: int) -> None:
    first = Fake(interrupt_after=5)
    with pytest.raises(KeyboardInterrupt):
        runner_for(first, tmp_path, jobs=jobs).run([home()])
    done = journal_queries(tmp_path)
    assert len(done) == len(first.asked) == 5  # every answer given before the interrupt is kept

    second = Fake()
    records = runner_for(second, tmp_path, resume=True, jobs=jobs).run([home()])
    assert len(second.asked) == QUERIES - 5  # only what was missing is asked again
    assert sorted(journal_queries(tmp_path)) == list(range(QUERIES))  # each query exactly once
    asked_again = {int(q.rsplit(" ", 1)[1]) for q in second.asked}
    assert asked_again.isdisjoint(done)
    assert len(records.records) == QUERIES


def test_a_torn_last_line_is_dropped_and_that_query_asked_again(tmp_path: Path) -> None:
    with pytest.raises(KeyboardInterrupt):
        runner_for(Fake(interrupt_after=4), tmp_path).run([home()])
    journal = tmp_path / JOURNAL_NAME
    journal.write_text(journal.read_text() + '{"home": "home", "planner": "fa')
    again = Fake()
    runner_for(again, tmp_path, resume=True).run([home()])
    assert len(again.asked) == QUERIES - 4
    assert sorted(journal_queries(tmp_path)) == list(range(QUERIES))


def test_a_crash_on_one_query_is_recorded_as_that_query_error(tmp_path: Path) -> None:
    target = home()
    records = runner_for(Fake(crash_on="go to the oven 3"), tmp_path).run([target])
    crashed = records.get("home", "fake", 3)
    assert crashed is not None and crashed["result"]["decision"] == "error"
    assert "ValueError: boom" in crashed["error"]
    assert records.get("home", "fake", 4)["result"]["decision"] == "execute"
    document = results_document([target], records, ["fake"])[0]
    assert document["dataset"][3]["result"][0]["result"]["decision"] == "error"
    assert document["dataset"][0]["result"][0]["result"]["plan"] == ["oven_1"]


def test_resume_refuses_a_journal_of_another_run(tmp_path: Path) -> None:
    runner_for(Fake(), tmp_path).run([home()])
    other = home()
    moved = Home("home", other.index, other.dataset, Point(5.0, 5.0))
    with pytest.raises(DatasetError, match="cannot resume"):
        runner_for(Fake(), tmp_path, resume=True).run([moved])


def test_without_resume_a_new_run_starts_from_scratch(tmp_path: Path) -> None:
    runner_for(Fake(), tmp_path).run([home()])
    fresh = Fake()
    runner_for(fresh, tmp_path).run([home()])
    assert len(fresh.asked) == QUERIES
    assert sorted(journal_queries(tmp_path)) == list(range(QUERIES))
