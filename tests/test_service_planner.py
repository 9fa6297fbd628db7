"""``serve --planner NAME``: any registered planner answers the API."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from service_support import AUTH, make_app, seeded_store
from typer.testing import CliRunner

from trustnav.cli import app
from trustnav.config import TrustnavConfig, load_config
from trustnav.data import bundled_map_path
from trustnav.errors import MapError
from trustnav.jsonio import read_json
from trustnav.service.app import Limits
from trustnav.service.startup import gate_factory

GOOD = "planner-test-token-7a6b5c4d3e2f"


def bundled_store(tmp_path: Path) -> object:
    return seeded_store(
        tmp_path / "s.sqlite3", {"default": read_json(bundled_map_path(), MapError, what="map")}
    )


@pytest.mark.parametrize("planner", ["nsop", "rbsgp"])
def test_a_baseline_planner_serves_and_refuses_answers(tmp_path: Path, planner: str) -> None:
    store = bundled_store(tmp_path)
    factory = gate_factory(planner, TrustnavConfig())
    with TestClient(make_app(store, factory, Limits(rate_per_second=0))) as client:  # type: ignore[arg-type]
        sofa = client.post("/v1/plan", json={"instruction": "Go to the sofa"}, headers=AUTH)
        assert sofa.status_code == 200 and sofa.json()["decision"] == "execute"
        answered = client.post(
            "/v1/plan", json={"instruction": "Go to the chair", "answers": ["x"]}, headers=AUTH
        )
        assert answered.status_code == 422
        assert answered.json()["detail"] == f"answers: planner {planner!r} does not take answers"


class FailingLlm(BaseHTTPRequestHandler):
    """An OpenAI-compatible endpoint that is always overloaded; it counts what it was asked."""

    calls: list[str] = []

    def do_POST(self) -> None:
        FailingLlm.calls.append(self.path)
        self.send_response(503)
        self.send_header("Content-Type", "application/json")
        self.end_headers()
        self.wfile.write(b'{"error": {"message": "overloaded"}}')

    def log_message(self, *args: object) -> None:
        pass


@pytest.fixture
def llm_url() -> Iterator[str]:
    server = ThreadingHTTPServer(("127.0.0.1", 0), FailingLlm)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/v1"
    server.shutdown()


def test_the_hybrid_planner_serves_through_its_llm(tmp_path: Path, llm_url: str) -> None:
    """hybrid asks its LLM first; with the LLM down it falls back to the deterministic parser."""
    config = tmp_path / "llm.toml"
    config.write_text(
        f'[llm]\nmodel = "stub"\nbase_url = "{llm_url}"\nmax_retries = 0\nuse_cache = false\n'
        "timeout_seconds = 5\n",
        encoding="utf-8",
    )
    factory = gate_factory("hybrid", load_config(config))
    with TestClient(
        make_app(bundled_store(tmp_path), factory, Limits(rate_per_second=0))
    ) as client:  # type: ignore[arg-type]
        FailingLlm.calls.clear()
        reply = client.post("/v1/plan", json={"instruction": "Go to the sofa"}, headers=AUTH)
        assert reply.status_code == 200
        assert FailingLlm.calls and FailingLlm.calls[0].endswith("/chat/completions")
        assert reply.json()["decision"] == "execute" and reply.json()["home"] == "default"


@pytest.mark.parametrize(
    "args, message",
    [
        (["--planner", "nope"], "unknown planner 'nope'"),
        (["--planner", "hybrid"], "no LLM model configured"),
    ],
)
def test_serve_refuses_a_planner_it_cannot_build(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, args: list[str], message: str
) -> None:
    for name in (
        "TRUSTNAV_LLM_MODEL",
        "TRUSTNAV_LLM_BASE_URL",
        "TRUSTNAV_LLM_API_KEY",
        "OPENAI_API_KEY",
    ):
        monkeypatch.delenv(name, raising=False)
    result = CliRunner().invoke(
        app,
        ["serve", "--store", str(tmp_path / "s.sqlite3"), "--port", "1", *args],
        env={"TRUSTNAV_API_TOKEN": GOOD},
    )
    assert result.exit_code == 2
    errors = [line for line in result.output.splitlines() if line.startswith("error:")]
    assert len(errors) == 1 and message in errors[0], result.output


def test_serve_with_workers_checks_the_planner_before_forking(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    for name in ("TRUSTNAV_LLM_MODEL", "TRUSTNAV_LLM_BASE_URL", "TRUSTNAV_LLM_API_KEY"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    result = CliRunner().invoke(
        app,
        [
            "serve",
            "--store",
            str(tmp_path / "s.sqlite3"),
            "--port",
            "1",
            "--workers",
            "2",
            "--planner",
            "hybrid",
        ],
        env={"TRUSTNAV_API_TOKEN": GOOD},
    )
    assert result.exit_code == 2 and "no LLM model configured" in result.output
