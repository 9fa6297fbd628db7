"""What a cold `trustnav plan` imports: only what the command needs (its time is measured in
benchmarks/latency.py; here, which modules load)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import trustnav
from trustnav.data import bundled_map_path

PROBE = """
import json, sys
sys.argv = ["trustnav", *json.loads(sys.argv[1])]
from trustnav.cli import app
try:
    app()
except SystemExit:
    pass
loaded = sorted({name.split(".")[0] if not name.startswith("trustnav") else name
                 for name in sys.modules})
print(json.dumps(loaded), file=sys.stderr)
"""


def modules_loaded_by(*args: str) -> set[str]:
    done = subprocess.run(
        [sys.executable, "-c", PROBE, json.dumps(args)],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    return set(json.loads(done.stderr.strip().splitlines()[-1]))


def test_every_public_name_resolves() -> None:
    for name in trustnav.__all__:
        assert getattr(trustnav, name) is not None
    with pytest.raises(AttributeError, match="no_such_name"):
        trustnav.no_such_name  # noqa: B018


@pytest.mark.parametrize(
    "extra",
    [[], ["--json"], ["--map", str(bundled_map_path()), "--start", "1,2", "--answer", "chair_k_1"]],
)
def test_plan_loads_no_other_command_no_pydantic_and_no_rich_when_piped(extra: list[str]) -> None:
    loaded = modules_loaded_by("plan", "Go to the chair", *extra)
    assert "trustnav.cli.plan" in loaded
    assert not {m for m in loaded if m.startswith("trustnav.cli.")} - {
        "trustnav.cli.common",
        "trustnav.cli.plan",
        "trustnav.cli.values",
    }
    heavy_modules = (
        "rich",
        "pydantic",
        "trustnav.service",
        "trustnav.bench",
        "trustnav.llm",
        "rapidfuzz",
    )
    for heavy in heavy_modules:
        assert not {m for m in loaded if m == heavy or m.startswith(heavy + ".")}, heavy


def test_help_still_lists_every_command() -> None:
    loaded = modules_loaded_by("--help")
    for module in ("audit", "bench", "calibrate", "llm", "plan", "serve", "sweep", "token"):
        assert f"trustnav.cli.{module}" in loaded
