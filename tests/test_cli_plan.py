"""The `trustnav plan` and `trustnav map show` commands: the contract other programs rely on."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from trustnav.cli import app

runner = CliRunner()
RISK_KEYS = {"ambiguity", "hallucination", "semantic_conflict", "overall", "flags"}


def plan_json(*args: str) -> dict:
    result = runner.invoke(app, ["plan", "--json", *args])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_json_has_exactly_the_contract_keys() -> None:
    out = plan_json("Visit the sofa and then inspect the refrigerator.")
    assert set(out) == {"decision", "plan", "answer", "risk"}
    assert set(out["risk"]) == RISK_KEYS
    assert out["decision"] == "execute"
    assert out["plan"] == ["sofa_lr_1", "refrigerator_k_1"]


def test_start_changes_what_is_nearest() -> None:
    assert plan_json("go to the nearest chair")["plan"] == ["chair_of_1"]
    assert plan_json("--start", "10,6", "go to the nearest chair")["plan"] == ["chair_k_2"]


def test_custom_map(tmp_path: Path) -> None:
    path = tmp_path / "flat.json"
    path.write_text(
        json.dumps(
            {
                "rooms": [{"id": "den", "type": "Den", "objects": ["piano_1"]}],
                "objects": [
                    {
                        "id": "piano_1",
                        "type": "piano",
                        "position": {"x": 1, "y": 1},
                        "properties": [],
                    }
                ],
            }
        )
    )
    assert plan_json("--map", str(path), "go to the piano")["plan"] == ["piano_1"]
    assert plan_json("--map", str(path), "go to the sofa")["decision"] == "reject"


def test_human_output_names_decision_plan_and_scores() -> None:
    result = runner.invoke(app, ["plan", "Go to the chair"])
    assert result.exit_code == 0
    assert "decision: clarify" in result.stdout
    assert "ambiguity 0.83" in result.stdout


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (["--map", "/no/such/map.json"], "/no/such/map.json: map file not found"),
        (["--start", "1"], "--start: expected X,Y"),
        (["--start", "a,b"], "--start: expected X,Y with numbers"),
        (["--start", "nan,1"], "--start: X,Y must be finite numbers"),
        (["--planner", "magic"], "unknown planner 'magic'"),
        (["--config", "/no/such.toml"], "/no/such.toml: config file not found"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args: list[str], expected: str) -> None:
    result = runner.invoke(app, ["plan", *args, "go to the sofa"])
    assert result.exit_code == 2
    assert expected in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert result.stdout == ""


def test_an_invalid_map_file_is_one_line_and_exit_2(tmp_path: Path) -> None:
    path = tmp_path / "bad.json"
    path.write_text(
        '{"rooms": [], "objects": [{"id": "a", "type": "t", "position": {"x": "1", "y": 0}}]}'
    )
    result = runner.invoke(app, ["plan", "--map", str(path), "go to the t"])
    assert result.exit_code == 2
    assert (
        result.stderr.strip()
        == f"error: {path}: invalid map: objects[0].position.x: Input should be a valid number"
    )


def test_map_show_summarises_the_home() -> None:
    result = runner.invoke(app, ["map", "show"])
    assert result.exit_code == 0
    assert "8 rooms, 59 objects" in result.stdout
    assert "refrigerator_k_1" in result.stdout


def test_the_installed_console_script_runs_without_a_traceback(tmp_path: Path) -> None:
    script = Path(sys.executable).with_name("trustnav")
    ok = subprocess.run(
        [str(script), "plan", "--json", "Go to the piano"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert ok.returncode == 0 and json.loads(ok.stdout)["decision"] == "reject"
    (tmp_path / "m.json").write_text("{oops")
    bad = subprocess.run(
        [str(script), "plan", "--map", str(tmp_path / "m.json"), "x"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert (
        bad.returncode == 2
        and "Traceback" not in bad.stderr
        and "not valid JSON (line 1" in bad.stderr
    )


def test_plan_does_not_import_heavy_modules() -> None:
    code = (
        "import sys, trustnav.cli as c\n"
        "from typer.testing import CliRunner\n"
        "CliRunner().invoke(c.app, ['plan', '--json', 'go to the sofa'])\n"
        "heavy = [m for m in ('matplotlib', 'pydantic_ai', 'openai', 'fastapi', 'uvicorn', 'httpx') if m in sys.modules]\n"
        "print(heavy)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], check=False, capture_output=True, text=True, timeout=60
    )
    assert out.stdout.strip() == "[]", out.stderr
