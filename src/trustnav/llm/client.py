"""The LLM layer every agent goes through: one endpoint, its limits, the cache and usage accounting.

An :class:`LlmTask` says what an agent is (instructions, tools, output type); :meth:`LlmClient.run`
runs it on one prompt and returns the validated output with the calls and tokens it cost, or
raises :class:`LlmError` naming the cause. Retries with backoff on 429 and 5xx and the per-request
timeout are the OpenAI SDK's own (honouring Retry-After); tool steps, output tokens and parallel
requests are bounded here. Callers may come from several threads (a benchmark run): all runs go
through one background event loop, at most ``concurrency`` at a time per client.
"""

from __future__ import annotations

import asyncio
import logging
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ValidationError
from pydantic_ai import Agent, NativeOutput, PromptedOutput, Tool, ToolOutput
from pydantic_ai.exceptions import AgentRunError, UserError
from pydantic_ai.models import Model
from pydantic_ai.settings import ModelSettings
from pydantic_ai.usage import RunUsage, UsageLimits

from trustnav.config import LlmConfig
from trustnav.errors import ConfigError, TrustnavError
from trustnav.llm.cache import ResponseCache, cache_key, default_cache_dir
from trustnav.results import Usage

log = logging.getLogger(__name__)

OutputT = TypeVar("OutputT", bound=BaseModel)

_OUTPUT_RETRIES = 2
"""How often an agent may be told its structured answer was invalid before the run fails."""


class LlmError(TrustnavError):
    """An LLM run failed: unreachable server, timeout, limit reached or invalid output."""

    def __init__(self, message: str, usage: Usage | None = None) -> None:
        super().__init__(message)
        self.usage = usage or Usage()


@dataclass(frozen=True)
class LlmTask(Generic[OutputT]):
    """What an agent is: its instructions, its tools and the type of its answer."""

    name: str
    instructions: str
    output_type: type[OutputT]
    tools: tuple[Tool[Any], ...] = ()


@dataclass(frozen=True)
class LlmReply(Generic[OutputT]):
    output: OutputT
    usage: Usage


_loop: asyncio.AbstractEventLoop | None = None
_loop_lock = threading.Lock()


def _event_loop() -> asyncio.AbstractEventLoop:
    """The one event loop, on its own daemon thread, that runs every client's requests.

    Shared by the process rather than owned by a client, so that HTTP connections are never left
    behind on a stopped loop when a client (say, of a replaced map) is dropped.
    """
    global _loop
    with _loop_lock:
        if _loop is None:
            _loop = asyncio.new_event_loop()
            threading.Thread(target=_loop.run_forever, name="trustnav-llm", daemon=True).start()
        return _loop


def _usage_of(run_usage: RunUsage) -> Usage:
    return Usage(
        calls=run_usage.requests,
        input_tokens=run_usage.input_tokens,
        output_tokens=run_usage.output_tokens,
    )


def _describe(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return f"{type(exc).__name__}: {text[:300]}"


class LlmClient:
    """Runs :class:`LlmTask` s on one model with the limits of an :class:`LlmConfig`."""

    def __init__(
        self,
        model: Model,
        settings: LlmConfig,
        cache: ResponseCache | None = None,
        endpoint: str = "",
    ) -> None:
        self.model = model
        self.settings = settings
        self.cache = cache
        self.endpoint = endpoint
        self._agents: dict[int, tuple[LlmTask[Any], Agent[Any, Any]]] = {}
        self._agents_lock = threading.Lock()
        self._semaphore: asyncio.Semaphore | None = None

    @classmethod
    def from_config(cls, settings: LlmConfig) -> LlmClient:
        """A client for the configured OpenAI-compatible endpoint; ConfigError if none is set."""
        if not settings.model:
            raise ConfigError(
                "no LLM model configured: set TRUSTNAV_LLM_MODEL (and TRUSTNAV_LLM_BASE_URL for a "
                "local server) or [llm] model in the --config file"
            )
        if not settings.api_key and not settings.base_url:
            raise ConfigError(
                "no LLM API key: set TRUSTNAV_LLM_API_KEY or OPENAI_API_KEY, or TRUSTNAV_LLM_BASE_URL "
                "for a server that needs none"
            )
        from openai import AsyncOpenAI
        from pydantic_ai.models.openai import OpenAIChatModel
        from pydantic_ai.providers.openai import OpenAIProvider

        openai_client = AsyncOpenAI(
            base_url=settings.base_url,
            api_key=settings.api_key or "not-needed",
            timeout=settings.timeout_seconds,
            max_retries=settings.max_retries,
        )
        model = OpenAIChatModel(
            settings.model, provider=OpenAIProvider(openai_client=openai_client)
        )
        cache = None
        if settings.use_cache:
            cache = ResponseCache(settings.cache_dir or default_cache_dir())
        return cls(model, settings, cache=cache, endpoint=str(openai_client.base_url))

    def run(
        self, task: LlmTask[OutputT], prompt: str, *, deps: Any = None, context: str = ""
    ) -> LlmReply[OutputT]:
        """Run ``task`` on ``prompt``; ``context`` names what its tools read, for the cache key."""
        key = self._key(task, prompt, context)
        cached = self._cached(task, key)
        if cached is not None:
            return cached
        future = asyncio.run_coroutine_threadsafe(self._run(task, prompt, deps), _event_loop())
        output, usage = future.result()
        log.debug("%s: %d calls, %d input tokens", task.name, usage.calls, usage.input_tokens)
        if self.cache is not None:
            self.cache.put(
                key, {"output": output.model_dump(mode="json"), "usage": usage.model_dump()}
            )
        return LlmReply(output, usage)

    async def _run(self, task: LlmTask[OutputT], prompt: str, deps: Any) -> tuple[OutputT, Usage]:
        if self._semaphore is None:
            self._semaphore = asyncio.Semaphore(self.settings.concurrency)
        run_usage = RunUsage()
        limit = self.settings.max_tool_calls
        try:
            async with self._semaphore:
                result = await self._agent(task).run(
                    prompt,
                    deps=deps,
                    usage=run_usage,
                    usage_limits=UsageLimits(request_limit=limit + 2, tool_calls_limit=limit),
                )
        except (AgentRunError, UserError, ValidationError, TimeoutError, OSError) as exc:
            raise LlmError(f"{task.name}: {_describe(exc)}", _usage_of(run_usage)) from exc
        return result.output, _usage_of(run_usage)

    def _agent(self, task: LlmTask[Any]) -> Agent[Any, Any]:
        with self._agents_lock:
            known = self._agents.get(id(task))
            if known is None:
                agent = Agent(
                    self.model,
                    output_type=self._output_spec(task.output_type),
                    instructions=task.instructions,
                    tools=task.tools,
                    retries=_OUTPUT_RETRIES,
                    model_settings=self._model_settings(task.output_type),
                    name=task.name,
                )
                # The task is kept with its agent so that its id cannot be reused by another.
                known = self._agents[id(task)] = (task, agent)
            return known[1]

    def _output_spec(self, output_type: type[BaseModel]) -> Any:
        wrappers: dict[str, Callable[[type[BaseModel]], Any]] = {
            "native": NativeOutput,
            "tool": ToolOutput,
            "prompted": PromptedOutput,
            "json_object": PromptedOutput,
        }
        return wrappers[self.settings.output_mode](output_type)

    def _model_settings(self, output_type: type[BaseModel]) -> ModelSettings:
        settings = ModelSettings(
            temperature=self.settings.temperature, max_tokens=self.settings.max_output_tokens
        )
        if self.settings.output_mode == "json_object":
            # llama.cpp's server constrains its sampling to a schema given this way; it reads
            # max_tokens, not max_completion_tokens.
            settings["extra_body"] = {
                "response_format": {
                    "type": "json_object",
                    "schema": output_type.model_json_schema(),
                },
                "max_tokens": self.settings.max_output_tokens,
            }
        return settings

    def _key(self, task: LlmTask[Any], prompt: str, context: str) -> str:
        return cache_key(
            {
                "endpoint": self.endpoint,
                "model": self.model.model_name,
                "task": task.name,
                "instructions": task.instructions,
                "tools": _tool_signatures(task.tools),
                "output": task.output_type.model_json_schema(),
                "prompt": prompt,
                "context": context,
                "parameters": {
                    "temperature": self.settings.temperature,
                    "max_output_tokens": self.settings.max_output_tokens,
                    "max_tool_calls": self.settings.max_tool_calls,
                    "output_mode": self.settings.output_mode,
                },
            }
        )

    def _cached(self, task: LlmTask[OutputT], key: str) -> LlmReply[OutputT] | None:
        record = self.cache.get(key) if self.cache is not None else None
        if record is None:
            return None
        try:
            output = task.output_type.model_validate(record["output"])
            original = Usage.model_validate(record["usage"])
        except (KeyError, ValidationError):
            return None
        return LlmReply(output, Usage(cached_calls=original.calls))


def _tool_signatures(tools: Sequence[Tool[Any]]) -> list[dict[str, Any]]:
    return [{"name": tool.name, "description": tool.description} for tool in tools]
