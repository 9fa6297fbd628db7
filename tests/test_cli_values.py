"""Command-line values converted without pydantic (cli/values.py) arrive as typer gave them."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from typer.testing import CliRunner

from trustnav.cli.common import module_app

app = module_app()
seen: dict[str, object] = {}


@app.command()
def probe(
    text: str,
    path: Annotated[Path | None, typer.Option("--path")] = None,
    existing: Annotated[Path | None, typer.Option("--existing", exists=True)] = None,
    words: Annotated[list[str] | None, typer.Option("--word")] = None,
    count: Annotated[int, typer.Option("--count")] = 1,
    loud: Annotated[bool, typer.Option("--loud")] = False,
) -> None:
    seen.update(text=text, path=path, existing=existing, words=words, count=count, loud=loud)


@app.command()
def other() -> None:
    """A second command, so that ``probe`` is a sub-command as trustnav's commands are."""


runner = CliRunner()


def test_text_lists_paths_and_flags_arrive_as_typer_gives_them(tmp_path: Path) -> None:
    args = ["probe", "hello", "--path", "a/b.json", "--word", "x", "--word", "y", "--loud"]
    result = runner.invoke(app, [*args, "--existing", str(tmp_path), "--count", "3"])
    assert result.exit_code == 0, result.output
    assert seen == {
        "text": "hello",
        "path": Path("a/b.json"),
        "existing": tmp_path,
        "words": ["x", "y"],
        "count": 3,
        "loud": True,
    }


def words_of(output: str) -> str:
    """The error's words, without the box rich draws around them."""
    return " ".join(output.replace("│", " ").split())


def test_typer_still_checks_paths_and_numbers(tmp_path: Path) -> None:
    missing = runner.invoke(app, ["probe", "x", "--existing", str(tmp_path / "nope")])
    assert missing.exit_code == 2 and "does not exist" in words_of(missing.output)
    not_a_number = runner.invoke(app, ["probe", "x", "--count", "many"])
    assert not_a_number.exit_code == 2 and "--count" in words_of(not_a_number.output)
