"""The callgrind output parser of benchmarks/instructions.py (the benchmark itself runs valgrind
and is not run here)."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"

SAMPLE = """# callgrind format
version: 1
creator: callgrind-3.22.0
pid: 4242
cmd:  python benchmarks/instructions.py --child none --repeats 0
part: 1

positions: line
events: Ir
summary: 3549511099

fl=(1) ???
fn=(1) 0x0000000000001100
0 12

totals: 3549511099
"""


def test_reads_the_total_instructions(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.syspath_prepend(str(BENCHMARKS))
    instructions = importlib.import_module("instructions")
    path = tmp_path / "callgrind.out"
    path.write_text(SAMPLE, encoding="utf-8")
    assert instructions.callgrind_instructions(path) == 3549511099
    path.write_text(SAMPLE.replace("summary: 3549511099\n", "").replace("totals:", "summary:"))
    assert instructions.callgrind_instructions(path) == 3549511099
    path.write_text("events: Ir\n")
    with pytest.raises(ValueError, match="no 'totals:'"):
        instructions.callgrind_instructions(path)
