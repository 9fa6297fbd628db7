"""Tokens: strength rules, private files, the TOML tokens file, ``trustnav token add`` and
``trustnav audit``."""

from __future__ import annotations

import json
import stat
from pathlib import Path

import pytest
from service_support import HOME, seeded_store
from typer.testing import CliRunner

from trustnav.cli import app
from trustnav.errors import ConfigError
from trustnav.service.auth import (
    Authenticator,
    check_token_strength,
    load_token,
    load_token_entries,
)
from trustnav.service.store import AuditRecord


@pytest.mark.parametrize(
    "token, problem",
    [
        ("a" * 16, "repeats one character"),
        ("a" * 40, "repeats one character"),
        ("abababababababab", "repeats one character"),
        ("abcdabcdabcdabcd", "too predictable"),
        ("short-token", "at least 16"),
        ("with a space inside it", "without spaces"),
    ],
)
def test_weak_tokens_are_refused_with_the_reason(token: str, problem: str) -> None:
    with pytest.raises(ConfigError, match=problem):
        check_token_strength(token, "TRUSTNAV_API_TOKEN")
    with pytest.raises(ConfigError, match="TRUSTNAV_API_TOKEN"):
        load_token(None, {"TRUSTNAV_API_TOKEN": token})


def test_generated_tokens_pass(tmp_path: Path) -> None:
    tokens = tmp_path / "tokens.toml"
    result = CliRunner().invoke(
        app, ["token", "add", "kitchen-robot", "--role", "operator", "--tokens", str(tokens)]
    )
    assert result.exit_code == 0
    token = result.stdout.strip()
    assert check_token_strength(token, "x") == token


def test_token_files_readable_by_others_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "token"
    path.write_text("a-perfectly-random-Token-8x2Q", encoding="utf-8")
    path.chmod(0o644)
    with pytest.raises(ConfigError, match=r"readable by other users \(mode 644\); run chmod 600"):
        load_token(path, {})
    tokens = tmp_path / "tokens.toml"
    tokens.write_text("", encoding="utf-8")
    tokens.chmod(0o640)
    with pytest.raises(ConfigError, match="readable by other users"):
        load_token_entries(tokens)


def test_token_add_writes_a_hash_prints_the_token_once_and_it_works(tmp_path: Path) -> None:
    tokens = tmp_path / "tokens.toml"
    runner = CliRunner()
    first = runner.invoke(app, ["token", "add", "ops", "--role", "admin", "--tokens", str(tokens)])
    second = runner.invoke(
        app, ["token", "add", "r2", "--role", "operator", "--tokens", str(tokens)]
    )
    assert first.exit_code == 0 and second.exit_code == 0
    admin_token, operator_token = first.stdout.strip(), second.stdout.strip()
    assert stat.S_IMODE(tokens.stat().st_mode) == 0o600
    text = tokens.read_text(encoding="utf-8")
    assert admin_token not in text and operator_token not in text
    entries = load_token_entries(tokens)
    assert [(e.name, e.role) for e in entries] == [("ops", "admin"), ("r2", "operator")]
    auth = Authenticator(entries)
    assert auth.identify(admin_token).role == "admin"  # type: ignore[union-attr]
    assert auth.identify(operator_token).name == "r2"  # type: ignore[union-attr]
    assert auth.identify(operator_token + "x") is None
    again = runner.invoke(app, ["token", "add", "ops", "--role", "admin", "--tokens", str(tokens)])
    assert again.exit_code == 2 and "exists already" in again.stderr
    bad_role = runner.invoke(app, ["token", "add", "x", "--role", "root", "--tokens", str(tokens)])
    assert bad_role.exit_code == 2 and "choose one of operator, admin" in bad_role.stderr


@pytest.mark.parametrize(
    "content, message",
    [
        ("[[token]]\nname = 'a'\nrole = 'admin'\n", "needs exactly the keys"),
        ("[[token]]\nname = 'a'\nrole = 'root'\nsha256 = '" + "0" * 64 + "'\n", "role must be"),
        ("[[token]]\nname = 'a b'\nrole = 'admin'\nsha256 = '" + "0" * 64 + "'\n", "name must"),
        ("[[token]]\nname = 'a'\nrole = 'admin'\nsha256 = 'plaintext'\n", "64 lower-case hex"),
        ("token = [", "not valid TOML"),
    ],
)
def test_bad_tokens_files_name_the_problem(tmp_path: Path, content: str, message: str) -> None:
    tokens = tmp_path / "tokens.toml"
    tokens.write_text(content, encoding="utf-8")
    tokens.chmod(0o600)
    with pytest.raises(ConfigError, match=message):
        load_token_entries(tokens)


def test_audit_prints_the_trail_with_filters(tmp_path: Path) -> None:
    path = tmp_path / "store.sqlite3"
    store = seeded_store(path, {"default": HOME})
    for i, (decision, at) in enumerate([("execute", 1000.0), ("reject", 2e9)]):
        store.record(
            AuditRecord(
                at=at,
                request_id=f"r{i}",
                token_name="robot",
                home="default",
                map_version=1,
                instruction=f"go {i}",
                answers=[],
                decision=decision,
                plan=["chair_k"][: 1 - i],
                findings={},
                latency_ms=1.5,
            )
        )
    store.close()
    runner = CliRunner()
    everything = runner.invoke(app, ["audit", "--store", str(path), "--json"])
    assert everything.exit_code == 0
    rows = [json.loads(line) for line in everything.stdout.splitlines()]
    assert [(r["instruction"], r["decision"]) for r in rows] == [
        ("go 0", "execute"),
        ("go 1", "reject"),
    ]
    recent = runner.invoke(app, ["audit", "--store", str(path), "--since", "7d"])
    assert recent.exit_code == 0
    assert recent.stdout.count("\n") == 1 and "reject" in recent.stdout and "robot" in recent.stdout
    iso = runner.invoke(app, ["audit", "--store", str(path), "--since", "2000-01-01", "--json"])
    assert len(iso.stdout.splitlines()) == 1
    bad = runner.invoke(app, ["audit", "--store", str(path), "--since", "last week"])
    assert bad.exit_code == 2 and "--since 'last week'" in bad.stderr
