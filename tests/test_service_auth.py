"""Where the API token comes from, and when the server refuses to start."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from trustnav.cli import app
from trustnav.errors import ConfigError
from trustnav.service.auth import TOKEN_ENV, load_token
from trustnav.service.startup import check_exposure, is_loopback

GOOD = "s3cret-token-abcdefghij"


def test_token_comes_from_the_environment_or_is_absent() -> None:
    assert load_token(None, {TOKEN_ENV: f"  {GOOD}\n"}) == GOOD
    assert load_token(None, {}) is None
    assert load_token(None, {TOKEN_ENV: "   "}) is None


def test_a_token_file_wins_over_the_environment(tmp_path: Path) -> None:
    path = tmp_path / "token"
    path.write_text(GOOD + "\n", encoding="utf-8")
    path.chmod(0o600)
    assert load_token(path, {TOKEN_ENV: "another-token-0123456789"}) == GOOD


@pytest.mark.parametrize(
    "content, message",
    [
        ("", "token file is empty"),
        ("short", "at least 16"),
        ("has a space in it ok", "without spaces"),
    ],
)
def test_bad_token_files_are_refused_with_the_reason(
    tmp_path: Path, content: str, message: str
) -> None:
    path = tmp_path / "token"
    path.write_text(content, encoding="utf-8")
    path.chmod(0o600)
    with pytest.raises(ConfigError, match=message):
        load_token(path, {})


def test_a_missing_token_file_is_named(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="token file not found"):
        load_token(tmp_path / "nope", {})


@pytest.mark.parametrize("host", ["127.0.0.1", "127.8.9.10", "::1", "localhost"])
def test_insecure_local_is_allowed_on_loopback(host: str) -> None:
    assert is_loopback(host)
    check_exposure(host, None, insecure_local=True)


@pytest.mark.parametrize("host", ["0.0.0.0", "192.0.2.7", "::", "example.org"])
def test_insecure_local_is_refused_elsewhere(host: str) -> None:
    assert not is_loopback(host)
    with pytest.raises(ConfigError, match="loopback only"):
        check_exposure(host, None, insecure_local=True)
    check_exposure(host, GOOD, insecure_local=False)


def test_no_token_and_no_insecure_flag_refuses_to_start() -> None:
    with pytest.raises(ConfigError, match="no API token"):
        check_exposure("127.0.0.1", None, insecure_local=False)


@pytest.mark.parametrize(
    "args, env, message",
    [
        ([], {}, "no API token"),
        (["--insecure-local", "--host", "0.0.0.0"], {}, "loopback only"),
        ([], {TOKEN_ENV: "tiny"}, "at least 16"),
        (["--map", "/nonexistent/map.json"], {TOKEN_ENV: GOOD}, "map file not found"),
    ],
)
def test_serve_refuses_bad_setups_with_one_line_and_exit_2(
    args: list[str],
    env: dict[str, str],
    message: str,
    monkeypatch: pytest.MonkeyPatch,
    tmp_path: Path,
) -> None:
    monkeypatch.delenv(TOKEN_ENV, raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))  # the default store goes there
    result = CliRunner().invoke(app, ["serve", *args], env=env)
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and message in lines[0]


def test_a_port_in_use_is_one_line_and_exit_2() -> None:
    import socket

    from typer.testing import CliRunner

    from trustnav.cli import app

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        result = CliRunner().invoke(app, ["serve", "--insecure-local", "--port", str(port)])
    assert result.exit_code == 2
    assert (
        result.stderr.strip()
        == f"error: cannot listen on 127.0.0.1:{port} (Address already in use)"
    )


def test_the_default_store_is_under_the_users_data_directory(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    from trustnav.service.startup import default_store_path

    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    assert default_store_path() == tmp_path / "trustnav" / "store.sqlite3"
    monkeypatch.delenv("XDG_DATA_HOME")
    assert default_store_path() == Path.home() / ".local" / "share" / "trustnav" / "store.sqlite3"
    help_text = CliRunner().invoke(app, ["serve", "--help"]).output
    squeezed = "".join(c for c in help_text if not c.isspace() and c != "\u2502")  # rich's box
    assert "(default:trustnav/store.sqlite3in$XDG_DATA_HOME,elsein~/.local/share)" in squeezed
