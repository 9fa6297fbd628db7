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
        "heavy = ('matplotlib', 'pydantic_ai', 'openai', 'fastapi', 'uvicorn', 'httpx')\n"
        "heavy = [m for m in heavy if m in sys.modules]\n"
        "print(heavy)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], check=False, capture_output=True, text=True, timeout=60
    )
    assert out.stdout.strip() == "[]", out.stderr


def test_answers_reply_to_the_clarification_as_the_api_does() -> None:
    assert plan_json("--answer", "chair_lr_2", "Go to the chair")["plan"] == ["chair_lr_2"]
    in_words = plan_json("--answer", "the one in the office", "Go to the chair")
    assert (in_words["decision"], in_words["plan"]) == ("execute", ["chair_of_1"])
    two = plan_json(
        "--answer", "chair_k_1", "--answer", "lamp_of_1", "go to the chair then the lamp"
    )
    assert two["plan"] == ["chair_k_1", "lamp_of_1"]


def test_an_answer_that_matches_nothing_says_so() -> None:
    result = runner.invoke(app, ["plan", "--answer", "the purple one", "Go to the chair"])
    assert result.exit_code == 0
    assert 'the answer "the purple one" matched none of the candidates' in result.stdout
    narrowed = runner.invoke(app, ["plan", "--answer", "the one in the kitchen", "Go to the chair"])
    assert "matched none" not in narrowed.stdout


@pytest.mark.parametrize(
    ("instruction", "code"),
    [("Go to the sofa", 0), ("Go to the chair", 3), ("Go to the piano", 4)],
)
def test_exit_code_tells_the_decision_apart(instruction: str, code: int) -> None:
    assert runner.invoke(app, ["plan", "--exit-code", "--json", instruction]).exit_code == code
    assert runner.invoke(app, ["plan", "--json", instruction]).exit_code == 0  # the contract


def test_version() -> None:
    from trustnav import __version__

    result = runner.invoke(app, ["--version"])
    assert (result.exit_code, result.stdout.strip()) == (0, f"trustnav {__version__}")


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        ([""], "error: the instruction is empty"),
        (["   "], "error: the instruction is empty"),
        (["x" * 1001], "error: the instruction is 1001 characters long; at most 1000"),
        (["--answer", " ", "go to the chair"], "error: --answer 1: an answer must not be blank"),
        (["--answer", "a" * 201, "go to the chair"], "error: --answer 1: at most 200 characters"),
    ],
)
def test_empty_or_too_long_text_is_bad_input(args: list[str], expected: str) -> None:
    result = runner.invoke(app, ["plan", *args])
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr.startswith(expected) and len(result.stderr.strip().splitlines()) == 1


def test_the_cli_the_api_and_the_page_share_one_length_limit() -> None:
    from trustnav.limits import MAX_INSTRUCTION_CHARS
    from trustnav.service import schemas

    assert schemas.MAX_INSTRUCTION_CHARS == MAX_INSTRUCTION_CHARS == 1000  # "x" * 1001 above
    page = (Path(schemas.__file__).parent / "static" / "index.html").read_text(encoding="utf-8")
    assert f'id="instruction" maxlength="{MAX_INSTRUCTION_CHARS}"' in page


@pytest.mark.parametrize("command", [[], ["plan"], ["bench"], ["serve"], ["map", "show"]])
def test_help_shows_flags_without_a_value(command: list[str]) -> None:
    result = runner.invoke(app, [*command, "--help"], env={"COLUMNS": "120"})
    assert result.exit_code == 0
    assert "--help" in result.stdout and "<bool>" not in result.stdout


def test_human_output_says_which_rule_decided_and_what_exists_instead() -> None:
    conflict = runner.invoke(app, ["plan", "go to the fridge in the bedroom"]).stdout
    assert "because: semantic conflict 1.00 > 0.85 (δc): reject" in conflict
    missing = runner.invoke(app, ["plan", "Go to the stove"]).stdout
    assert 'no "stove" in this home; there is an oven' in missing
    choices = runner.invoke(
        app, ["plan", "--answer", "the one in the living room", "Go to the chair"]
    )
    assert "chair_lr_1  5.1 m away" in choices.stdout
