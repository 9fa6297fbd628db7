"""Output mode ``auto``, errors that are not retried, and ``trustnav llm check``.

The endpoint is a real HTTP server on loopback that behaves like llama-cpp-python's: it answers a
JSON-schema response format with a 500 whose body is a validation error, honours ``json_object``,
cannot call tools, and answers free text without a response format.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Iterator
from dataclasses import replace
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import pytest
from pydantic import BaseModel
from typer.testing import CliRunner

from trustnav.cli import app
from trustnav.config import LlmConfig, load_config
from trustnav.errors import ConfigError
from trustnav.llm.cache import ResponseCache
from trustnav.llm.client import LlmClient, LlmError, LlmTask

VALIDATION_500 = {
    "error": {
        "message": "1 validation error:\n  {'type': 'literal_error', 'loc': ('body', "
        "'response_format', 'type'), 'msg': \"Input should be 'text' or 'json_object'\"}",
        "type": "internal_server_error",
    }
}
SINK_THEN_SOFA = {
    "steps": [
        {
            "targets": [
                {"text": "the kitchen sink", "head": ["sink"], "room": {"words": ["kitchen"]}}
            ]
        },
        {"targets": [{"text": "the sofa", "head": ["sofa"]}]},
    ]
}


class Answer(BaseModel):
    value: int


TASK = LlmTask(name="answer", instructions="Answer with a number.", output_type=Answer)


def completion(content: str) -> dict[str, object]:
    message = {"role": "assistant", "content": content}
    return {
        "id": "chatcmpl-1",
        "object": "chat.completion",
        "created": 0,
        "model": "fake-model",
        "choices": [{"index": 0, "message": message, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 9, "completion_tokens": 3, "total_tokens": 12},
    }


class LlamaLikeServer:
    """GET /v1/models and POST /v1/chat/completions, the way llama-cpp-python's server answers."""

    def __init__(self) -> None:
        self.requests: list[dict[str, Any]] = []
        server = self

        class Handler(BaseHTTPRequestHandler):
            def do_GET(self) -> None:
                body = {"object": "list", "data": [{"id": "fake-model", "object": "model"}]}
                self.reply(200, body)

            def do_POST(self) -> None:
                request = json.loads(self.rfile.read(int(self.headers.get("content-length", 0))))
                server.requests.append(request)
                self.reply(*server.answer(request))

            def reply(self, status: int, body: dict[str, object]) -> None:
                payload = json.dumps(body).encode()
                self.send_response(status)
                self.send_header("content-type", "application/json")
                self.send_header("retry-after-ms", "10")
                self.send_header("content-length", str(len(payload)))
                self.end_headers()
                self.wfile.write(payload)

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    def answer(self, request: dict[str, Any]) -> tuple[int, dict[str, object]]:
        kind = (request.get("response_format") or {}).get("type")
        if kind == "json_schema":
            return 500, VALIDATION_500
        if kind != "json_object":
            return 200, completion("The answer is five.")  # no tool call, no JSON
        text = json.dumps(request["messages"])
        if "Add the two numbers" in text:
            return 200, completion('{"total": 5}')
        if "home robot's navigation instruction" in text:
            return 200, completion(json.dumps(SINK_THEN_SOFA))
        return 200, completion('{"value": 5}')

    def sent(self, kind: str | None) -> int:
        return sum((r.get("response_format") or {}).get("type") == kind for r in self.requests)


@pytest.fixture
def server() -> Iterator[LlamaLikeServer]:
    fake = LlamaLikeServer()
    fake.thread.start()
    yield fake
    fake.httpd.shutdown()
    fake.httpd.server_close()


def settings(server: LlamaLikeServer, cache: Path | None, **more: object) -> LlmConfig:
    values: dict[str, object] = {"model": "fake-model", "base_url": server.base_url}
    values |= {"cache_dir": str(cache)} if cache else {"use_cache": False}
    return LlmConfig(**(values | more))


def test_auto_picks_the_best_mode_the_server_accepts(server: LlamaLikeServer) -> None:
    client = LlmClient.from_config(settings(server, None, max_retries=3))
    reply = client.run(TASK, "five?")
    assert reply.output.value == 5 and reply.usage.llm_used == 1
    assert client.output_mode() == "json_object"
    assert server.sent("json_schema") == 1, "a 500 that says the request is invalid is not retried"
    client.run(TASK, "six?")
    assert server.sent("json_schema") == 1, "the probe runs once per client"
    last = server.requests[-1]
    assert last["response_format"]["type"] == "json_object"
    assert last["max_tokens"] == LlmConfig().max_output_tokens, "llama.cpp reads max_tokens"


def test_the_probed_mode_is_remembered_in_the_cache(server: LlamaLikeServer, tmp_path) -> None:
    LlmClient.from_config(settings(server, tmp_path)).run(TASK, "five?")
    probes = len(server.requests)
    again = LlmClient.from_config(settings(server, tmp_path))
    assert again.output_mode() == "json_object"
    again.run(TASK, "seven?")
    assert len(server.requests) == probes + 1, "no probe the second time, only the question"


def test_a_configured_mode_is_used_without_probing(server: LlamaLikeServer) -> None:
    client = LlmClient.from_config(settings(server, None, output_mode="native", max_retries=3))
    with pytest.raises(LlmError, match="500"):
        client.run(TASK, "five?")
    assert len(server.requests) == 1, "not retried, and no probe"


def test_an_unreachable_endpoint_fails_fast_after_one_probe() -> None:
    unreachable = LlmConfig(model="m", base_url="http://127.0.0.1:9/v1", max_retries=0)
    client = LlmClient.from_config(replace(unreachable, use_cache=False))
    with pytest.raises(LlmError, match="cannot reach"):
        client.run(TASK, "five?")
    with pytest.raises(LlmError, match="cannot reach") as again:
        client.run(TASK, "five?")
    assert (again.value.usage.calls, again.value.usage.llm_failed) == (0, 1)


def test_no_usable_mode_is_one_error_naming_every_mode(server: LlamaLikeServer) -> None:
    server.answer = lambda request: (500, VALIDATION_500)  # type: ignore[method-assign]
    client = LlmClient.from_config(settings(server, None, max_retries=3))
    with pytest.raises(LlmError, match="no output mode works") as caught:
        client.run(TASK, "five?")
    for mode in ("native", "json_object", "tool", "prompted"):
        assert mode in str(caught.value)
    assert len(server.requests) == 4, "one request per mode, none retried"


def test_output_mode_from_the_environment_and_the_toml(tmp_path) -> None:
    assert load_config(environ={}).llm.output_mode == "auto"
    env = {"TRUSTNAV_LLM_OUTPUT_MODE": "json_object"}
    assert load_config(environ=env).llm.output_mode == "json_object"
    toml = tmp_path / "trustnav.toml"
    toml.write_text('[llm]\noutput_mode = "tool"\n', encoding="utf-8")
    assert load_config(toml, environ={}).llm.output_mode == "tool"
    assert load_config(toml, environ=env).llm.output_mode == "json_object"
    with pytest.raises(ConfigError, match="TRUSTNAV_LLM_OUTPUT_MODE='jason'.*auto"):
        load_config(environ={"TRUSTNAV_LLM_OUTPUT_MODE": "jason"})


def test_a_cached_answer_counts_as_used(server: LlamaLikeServer, tmp_path) -> None:
    client = LlmClient.from_config(settings(server, tmp_path))
    client.run(TASK, "five?")
    cached = client.run(TASK, "five?").usage
    assert (cached.calls, cached.cached_calls, cached.llm_used) == (0, 1, 1)
    assert ResponseCache(tmp_path).get("missing") is None


# --- trustnav llm check -------------------------------------------------------------------

ENV = {
    "TRUSTNAV_LLM_MODEL": "",
    "TRUSTNAV_LLM_BASE_URL": "",
    "TRUSTNAV_LLM_API_KEY": "",
    "TRUSTNAV_LLM_OUTPUT_MODE": "",
    "OPENAI_API_KEY": "",
}


def run_check(env: dict[str, str], tmp_path: Path) -> Any:
    environment = ENV | {"XDG_CACHE_HOME": str(tmp_path)} | env
    return CliRunner().invoke(app, ["llm", "check"], env=environment)


def test_llm_check_prints_the_modes_and_the_sample_parse(server: LlamaLikeServer, tmp_path) -> None:
    env = {"TRUSTNAV_LLM_MODEL": "fake-model", "TRUSTNAV_LLM_BASE_URL": server.base_url}
    result = run_check(env, tmp_path)
    assert result.exit_code == 0, result.output
    lines = {line.split()[0]: line for line in result.output.splitlines() if line.strip()}
    assert "fake-model" in lines["models"]
    assert "fails" in lines["native"] and "Input should be" in lines["native"]
    assert "works" in lines["json_object"]
    assert "fails" in lines["tool"] and "prompted" in lines
    assert lines["using"].split()[1] == "json_object"
    assert "sink in kitchen" in lines["parse"] and "sofa" in lines["parse"]
    assert lines["grounded"].split()[1:] == ["execute:", "sink_k_1,", "sofa_lr_1"]
    assert len(result.output.splitlines()) <= 24, "one screen"
    probes = len(server.requests)
    LlmClient.from_config(settings(server, tmp_path / "trustnav" / "llm")).run(TASK, "five?")
    assert len(server.requests) == probes + 1, "the checked mode is remembered in the cache"


@pytest.mark.parametrize(
    ("env", "message"),
    [
        ({}, "no LLM model configured"),
        ({"TRUSTNAV_LLM_MODEL": "m", "TRUSTNAV_LLM_BASE_URL": "http://127.0.0.1:9/v1"}, "reach"),
    ],
)
def test_llm_check_exits_2_with_one_line_when_unusable(
    env: dict[str, str], message: str, tmp_path
) -> None:
    result = run_check(env, tmp_path)
    assert result.exit_code == 2
    assert len(result.output.strip().splitlines()) == 1
    assert message in result.output and "Traceback" not in result.output


def test_llm_check_exits_2_when_no_mode_works(server: LlamaLikeServer, tmp_path) -> None:
    server.answer = lambda request: (500, VALIDATION_500)  # type: ignore[method-assign]
    env = {"TRUSTNAV_LLM_MODEL": "fake-model", "TRUSTNAV_LLM_BASE_URL": server.base_url}
    result = run_check(env, tmp_path)
    assert result.exit_code == 2
    assert len(result.output.strip().splitlines()) == 1
    assert "no output mode works" in result.output


def test_llm_check_exits_2_when_the_configured_mode_fails(
    server: LlamaLikeServer, tmp_path
) -> None:
    env = {
        "TRUSTNAV_LLM_MODEL": "fake-model",
        "TRUSTNAV_LLM_BASE_URL": server.base_url,
        "TRUSTNAV_LLM_OUTPUT_MODE": "native",
    }
    result = run_check(env, tmp_path)
    assert result.exit_code == 2
    assert len(result.output.strip().splitlines()) == 1
    assert "'native' fails" in result.output and 'output_mode = "auto"' in result.output
