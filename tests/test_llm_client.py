"""The LLM layer: usage accounting, the response cache, limits, concurrency, retries and timeouts.

The retry and timeout tests talk to a real HTTP server on loopback that speaks the OpenAI
chat-completions API, through the real OpenAI client the product uses.
"""

from __future__ import annotations

import asyncio
import json
import subprocess
import sys
import threading
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest
from pydantic import BaseModel
from pydantic_ai import RunContext, Tool
from pydantic_ai.messages import ModelMessage, ModelResponse, TextPart, ToolCallPart
from pydantic_ai.models.function import AgentInfo, FunctionModel
from typer.testing import CliRunner

from trustnav.cli import app
from trustnav.config import LlmConfig
from trustnav.errors import ConfigError
from trustnav.llm.cache import ResponseCache
from trustnav.llm.client import LlmClient, LlmError, LlmTask


class Answer(BaseModel):
    value: int


TASK = LlmTask(name="answer", instructions="Answer with a number.", output_type=Answer)


def replying(*texts: str) -> tuple[FunctionModel, list[str]]:
    """A model that answers the given texts in turn (the last one again), recording its prompts."""
    prompts: list[str] = []

    def respond(messages: list[ModelMessage], info: AgentInfo) -> ModelResponse:
        prompts.append(str(messages[-1].parts[-1].content))  # type: ignore[union-attr]
        return ModelResponse(parts=[TextPart(texts[min(len(prompts), len(texts)) - 1])])

    return FunctionModel(respond), prompts


def test_run_returns_validated_output_and_usage() -> None:
    model, prompts = replying('{"value": 7}')
    reply = LlmClient(model, LlmConfig(output_mode="native")).run(TASK, "seven?")
    assert reply.output == Answer(value=7)
    assert reply.usage.calls == 1
    assert reply.usage.input_tokens > 0 and reply.usage.output_tokens > 0
    assert prompts == ["seven?"]


def test_invalid_output_is_retried_then_fails_with_usage(tmp_path) -> None:
    model, prompts = replying("not json at all")
    client = LlmClient(model, LlmConfig(output_mode="native"), cache=ResponseCache(tmp_path))
    with pytest.raises(LlmError, match="answer") as caught:
        client.run(TASK, "seven?")
    assert len(prompts) == 3  # the first answer and two corrections
    assert caught.value.usage.calls == 3
    assert not list(tmp_path.rglob("*.json")), "a failure must not be cached"


def test_a_corrected_answer_is_accepted() -> None:
    model, _ = replying('{"value": "seven"}', '{"value": 7}')
    reply = LlmClient(model, LlmConfig(output_mode="native")).run(TASK, "seven?")
    assert reply.output.value == 7
    assert reply.usage.calls == 2


def test_cache_makes_a_rerun_free_and_is_keyed_by_prompt_and_parameters(tmp_path) -> None:
    model, prompts = replying('{"value": 7}')
    cache = ResponseCache(tmp_path)
    client = LlmClient(model, LlmConfig(output_mode="native"), cache=cache)
    first = client.run(TASK, "seven?")
    again = client.run(TASK, "seven?")
    assert again.output == first.output
    assert again.usage.calls == 0 and again.usage.cached_calls == 1
    assert len(prompts) == 1
    client.run(TASK, "eight?")
    LlmClient(model, LlmConfig(output_mode="native", temperature=0.5), cache=cache).run(
        TASK, "seven?"
    )
    assert len(prompts) == 3
    other_task = LlmTask(name="answer", instructions="Answer briefly.", output_type=Answer)
    client.run(other_task, "seven?")
    assert len(prompts) == 4


def test_corrupt_cache_entry_is_a_miss(tmp_path) -> None:
    model, prompts = replying('{"value": 7}')
    client = LlmClient(model, LlmConfig(output_mode="native"), cache=ResponseCache(tmp_path))
    client.run(TASK, "seven?")
    for path in tmp_path.rglob("*.json"):
        path.write_text("{broken", encoding="utf-8")
    assert client.run(TASK, "seven?").output.value == 7
    assert len(prompts) == 2


def looping_tool(ctx: RunContext[None]) -> str:
    """A tool the model keeps calling."""
    return "again"


def test_tool_steps_are_bounded() -> None:
    def always_call(messages: list[ModelMessage], info: AgentInfo) -> ModelResponse:
        return ModelResponse(parts=[ToolCallPart("looping_tool", {})])

    task = LlmTask(
        name="looper",
        instructions="Use the tool.",
        output_type=Answer,
        tools=(Tool(looping_tool, takes_ctx=True),),
    )
    client = LlmClient(
        FunctionModel(always_call), LlmConfig(output_mode="native", max_tool_calls=3)
    )
    with pytest.raises(LlmError, match="limit") as caught:
        client.run(task, "go")
    assert 3 <= caught.value.usage.calls <= 5


def test_concurrent_runs_are_bounded() -> None:
    active = 0
    peak = 0
    lock = threading.Lock()

    async def slow(messages: list[ModelMessage], info: AgentInfo) -> ModelResponse:
        nonlocal active, peak
        with lock:
            active += 1
            peak = max(peak, active)
        await asyncio.sleep(0.05)
        with lock:
            active -= 1
        return ModelResponse(parts=[TextPart('{"value": 1}')])

    client = LlmClient(FunctionModel(slow), LlmConfig(output_mode="native", concurrency=2))
    with ThreadPoolExecutor(max_workers=6) as pool:
        replies = list(pool.map(lambda i: client.run(TASK, f"q{i}"), range(12)))
    assert [r.output.value for r in replies] == [1] * 12
    assert peak == 2


def test_from_config_needs_a_model_and_a_key_or_url() -> None:
    with pytest.raises(ConfigError, match="TRUSTNAV_LLM_MODEL"):
        LlmClient.from_config(LlmConfig())
    with pytest.raises(ConfigError, match="API key"):
        LlmClient.from_config(LlmConfig(model="gpt-x"))
    client = LlmClient.from_config(LlmConfig(model="m", base_url="http://127.0.0.1:9/v1"))
    assert client.model.model_name == "m"


# --- against a real HTTP server on loopback ---------------------------------------------


def completion(content: str) -> dict[str, object]:
    return {
        "id": "chatcmpl-1",
        "object": "chat.completion",
        "created": 0,
        "model": "scripted",
        "choices": [
            {
                "index": 0,
                "message": {"role": "assistant", "content": content},
                "finish_reason": "stop",
            }
        ],
        "usage": {"prompt_tokens": 11, "completion_tokens": 3, "total_tokens": 14},
    }


class ScriptedServer:
    """Answers POST /v1/chat/completions from a script of (status, body, delay) steps."""

    def __init__(self, steps: list[tuple[int, dict[str, object], float]]) -> None:
        self.steps = steps
        self.requests: list[dict[str, object]] = []
        server = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:
                length = int(self.headers.get("content-length", 0))
                server.requests.append(json.loads(self.rfile.read(length)))
                step = server.steps[min(len(server.requests), len(server.steps)) - 1]
                status, body, delay = step
                threading.Event().wait(delay)
                payload = json.dumps(body).encode()
                try:
                    self.send_response(status)
                    self.send_header("content-type", "application/json")
                    self.send_header("retry-after-ms", "10")
                    self.send_header("content-length", str(len(payload)))
                    self.end_headers()
                    self.wfile.write(payload)
                except OSError:
                    pass  # the client gave up (the timeout test)

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"


@pytest.fixture
def serve() -> Iterator:
    servers: list[ScriptedServer] = []

    def start(steps: list[tuple[int, dict[str, object], float]]) -> ScriptedServer:
        server = ScriptedServer(steps)
        server.thread.start()
        servers.append(server)
        return server

    yield start
    for server in servers:
        server.httpd.shutdown()
        server.httpd.server_close()


ERROR = {"error": {"message": "busy", "type": "server_error"}}


def test_429_and_5xx_are_retried_with_backoff(serve) -> None:
    server = serve([(429, ERROR, 0), (503, ERROR, 0), (200, completion('{"value": 5}'), 0)])
    settings = LlmConfig(
        model="scripted",
        base_url=server.base_url,
        max_retries=3,
        use_cache=False,
        output_mode="native",
    )
    reply = LlmClient.from_config(settings).run(TASK, "five?")
    assert reply.output.value == 5
    assert len(server.requests) == 3
    assert reply.usage.input_tokens == 11 and reply.usage.output_tokens == 3
    sent = server.requests[-1]
    assert sent["model"] == "scripted"
    assert sent["response_format"]["type"] == "json_schema"  # type: ignore[index]


def test_persistent_server_errors_fail_after_the_retries(serve) -> None:
    server = serve([(500, ERROR, 0)])
    settings = LlmConfig(
        model="scripted",
        base_url=server.base_url,
        max_retries=2,
        use_cache=False,
        output_mode="native",
    )
    with pytest.raises(LlmError, match="500"):
        LlmClient.from_config(settings).run(TASK, "five?")
    assert len(server.requests) == 3


def test_a_slow_server_times_out(serve) -> None:
    server = serve([(200, completion('{"value": 5}'), 2.0)])
    settings = LlmConfig(
        model="scripted",
        base_url=server.base_url,
        timeout_seconds=0.2,
        max_retries=0,
        use_cache=False,
        output_mode="native",
    )
    with pytest.raises(LlmError, match="(?i)time"):
        LlmClient.from_config(settings).run(TASK, "five?")


def test_an_unreachable_server_is_an_llm_error() -> None:
    settings = LlmConfig(
        model="m", base_url="http://127.0.0.1:9/v1", max_retries=0, use_cache=False
    )
    with pytest.raises(LlmError):
        LlmClient.from_config(settings).run(TASK, "five?")


def test_the_cache_works_against_a_real_endpoint(serve, tmp_path) -> None:
    server = serve([(200, completion('{"value": 5}'), 0)])
    settings = LlmConfig(
        model="scripted",
        base_url=server.base_url,
        cache_dir=str(tmp_path),
        output_mode="native",
    )
    LlmClient.from_config(settings).run(TASK, "five?")
    again = LlmClient.from_config(settings).run(TASK, "five?")
    assert again.output.value == 5 and again.usage.cached_calls == 1
    assert len(server.requests) == 1


def test_json_object_mode_sends_the_schema_the_way_llama_cpp_reads_it(serve) -> None:
    server = serve([(200, completion('{"value": 5}'), 0)])
    settings = LlmConfig(
        model="scripted",
        base_url=server.base_url,
        output_mode="json_object",
        max_output_tokens=64,
        use_cache=False,
    )
    assert LlmClient.from_config(settings).run(TASK, "five?").output.value == 5
    sent = server.requests[0]
    assert sent["response_format"] == {"type": "json_object", "schema": Answer.model_json_schema()}
    assert sent["max_tokens"] == 64
    assert "value" in json.dumps(sent["messages"])  # the schema is in the prompt as well


def test_the_offline_plan_command_never_imports_an_llm_client() -> None:
    code = (
        "import sys\n"
        "from typer.testing import CliRunner\n"
        "from trustnav.cli import app\n"
        "result = CliRunner().invoke(app, ['plan', '--json', 'Go to the sofa'])\n"
        "assert result.exit_code == 0, result.output\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in {'pydantic_ai', 'openai'}))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


ENV_KEYS = ("TRUSTNAV_LLM_MODEL", "TRUSTNAV_LLM_BASE_URL", "TRUSTNAV_LLM_API_KEY")


def test_plan_no_cache_bypasses_the_response_cache(serve, tmp_path) -> None:
    plan_json = json.dumps({"decision": "execute", "plan": ["sofa_lr_1"], "answer": "ok"})
    server = serve([(200, completion(plan_json), 0)])
    config = tmp_path / "trustnav.toml"
    config.write_text(
        f'[llm]\nmodel = "scripted"\nbase_url = "{server.base_url}"\n'
        f'cache_dir = "{tmp_path / "cache"}"\noutput_mode = "native"\n',
        encoding="utf-8",
    )
    args = ["plan", "--json", "--planner", "sllmp", "--config", str(config), "Go to the sofa"]
    runner = CliRunner()
    for extra in ([], [], ["--no-cache"]):
        result = runner.invoke(app, args + extra, env=dict.fromkeys(ENV_KEYS, ""))
        assert result.exit_code == 0, result.output
        assert json.loads(result.output)["plan"] == ["sofa_lr_1"]
    assert len(server.requests) == 2  # the second run came from the cache
