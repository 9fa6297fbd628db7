"""The LLM layer every agent goes through: one endpoint, its limits, the cache and usage accounting.

An :class:`LlmTask` says what an agent is (instructions, tools, output type); :meth:`LlmClient.run`
runs it on one prompt and returns the validated output with the calls and tokens it cost, or
raises :class:`LlmError` naming the cause. Retries with backoff on 429 and 5xx and the per-request
timeout are the OpenAI SDK's own (honouring Retry-After), except for a 5xx that says the request
itself was invalid (:mod:`trustnav.llm.transport`); tool steps, output tokens and parallel
requests are bounded here. The output mode ``auto`` is resolved on the first run by probing the
endpoint (:mod:`trustnav.llm.modes`) and remembered in the response cache. Callers may come from
several threads (a benchmark run): all runs go through one background event loop, at most
``concurrency`` at a time per client.
"""

from __future__ import annotations

import asyncio
import logging
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ValidationError
from pydantic_ai import Agent, Tool
from pydantic_ai.exceptions import AgentRunError, UserError
from pydantic_ai.models import Model
from pydantic_ai.usage import RunUsage, UsageLimits

from trustnav.config import LlmConfig
from trustnav.errors import ConfigError, TrustnavError
from trustnav.llm import modes
from trustnav.llm.cache import ResponseCache, cache_key, default_cache_dir
from trustnav.llm.modes import EndpointUnreachable, ModeResult, describe
from trustnav.results import Usage

log = logging.getLogger(__name__)

OutputT = TypeVar("OutputT", bound=BaseModel)

_OUTPUT_RETRIES = 2
"""How often an agent may be told its structured answer was invalid before the run fails."""

PROBE_AGAIN_SECONDS = 60.0
"""After a probe found no usable mode, runs fail at once for this long before it probes again."""

_PROBE_RECORD_VERSION = 1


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


def _usage_of(run_usage: RunUsage, used: bool) -> Usage:
    return Usage(
        calls=run_usage.requests,
        input_tokens=run_usage.input_tokens,
        output_tokens=run_usage.output_tokens,
        llm_used=int(used),
        llm_failed=int(not used),
    )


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
        self._mode: str | None = None if settings.output_mode == "auto" else settings.output_mode
        self._mode_lock = threading.Lock()
        self._unusable: tuple[float, str] | None = None
        """When the last probe found no usable mode (monotonic time) and why."""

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
                "no LLM API key: set TRUSTNAV_LLM_API_KEY or OPENAI_API_KEY, or "
                "TRUSTNAV_LLM_BASE_URL for a server that needs none"
            )
        from pydantic_ai.models.openai import OpenAIChatModel
        from pydantic_ai.providers.openai import OpenAIProvider

        from trustnav.llm.transport import SteadyOpenAI

        openai_client = SteadyOpenAI(
            base_url=settings.base_url,
            api_key=settings.api_key or "not-needed",
            timeout=settings.timeout_seconds,
            max_retries=settings.max_retries,
        )
        model = OpenAIChatModel(
            settings.model,
            provider=OpenAIProvider(openai_client=openai_client),
            profile=modes.answers_are_bounded(settings),
        )
        cache = None
        if settings.use_cache:
            cache = ResponseCache(settings.cache_dir or default_cache_dir())
        return cls(model, settings, cache=cache, endpoint=str(openai_client.base_url))

    def run(
        self, task: LlmTask[OutputT], prompt: str, *, deps: Any = None, context: str = ""
    ) -> LlmReply[OutputT]:
        """Run ``task`` on ``prompt``; ``context`` names what its tools read, for the cache key."""
        mode = self.output_mode()
        key = self._key(task, prompt, context, mode)
        cached = self._cached(task, key)
        if cached is not None:
            return cached
        future = asyncio.run_coroutine_threadsafe(
            self._run(task, prompt, deps, mode), _event_loop()
        )
        output, usage = future.result()
        log.debug("%s: %d calls, %d input tokens", task.name, usage.calls, usage.input_tokens)
        if self.cache is not None:
            self.cache.put(
                key, {"output": output.model_dump(mode="json"), "usage": usage.to_data()}
            )
        return LlmReply(output, usage)

    def output_mode(self) -> str:
        """The output mode runs use: the configured one, or the probed best for ``auto``.

        Raises :class:`LlmError` (counted as one failed run) when the endpoint cannot be reached
        or accepts no mode; after that, runs fail at once for ``PROBE_AGAIN_SECONDS``.
        """
        with self._mode_lock:
            if self._mode is not None:
                return self._mode
            if self._unusable is not None:
                since, why = self._unusable
                if time.monotonic() - since < PROBE_AGAIN_SECONDS:
                    raise LlmError(why, Usage(llm_failed=1))
            remembered = self._remembered_mode()
            if remembered is not None:
                self._mode = remembered
                return remembered
            try:
                results = self.probe(every=False)
            except LlmError as exc:
                results, why = [], str(exc)
            best = modes.best_mode(results)
            if best is None:
                if results:
                    why = "no output mode works on this endpoint: " + "; ".join(
                        f"{r.mode}: {r.detail}" for r in results
                    )
                self._unusable = (time.monotonic(), why)
                raise LlmError(why, Usage(llm_failed=1))
            log.info("LLM output mode for %s at %s: %s", self.model.model_name, self.endpoint, best)
            self._remember_mode(best, results)
            self._mode = best
            return best

    def probe(self, *, every: bool = True) -> list[ModeResult]:
        """Ask the endpoint a tiny question in each output mode, best first (``llm check``).

        Stops at the first mode that works unless ``every``; raises :class:`LlmError` when the
        endpoint cannot be reached at all.
        """
        future = asyncio.run_coroutine_threadsafe(
            modes.probe_modes(self.model, self.settings, every=every), _event_loop()
        )
        try:
            return future.result()
        except EndpointUnreachable as exc:
            where = self.endpoint or "(local)"
            raise LlmError(f"cannot reach the LLM endpoint {where}: {exc}") from exc

    def list_models(self) -> list[str]:
        """The model ids the endpoint lists (GET /models); LlmError if it cannot be reached."""
        from openai import APIConnectionError
        from pydantic_ai.models.openai import OpenAIChatModel

        if not isinstance(self.model, OpenAIChatModel):
            return [self.model.model_name]

        async def fetch(model: OpenAIChatModel) -> list[str]:
            page = await model.client.with_options(max_retries=0).models.list()
            return [entry.id for entry in page.data]

        future = asyncio.run_coroutine_threadsafe(fetch(self.model), _event_loop())
        try:
            return future.result()
        except APIConnectionError as exc:
            raise LlmError(f"cannot reach the LLM endpoint {self.endpoint}: {exc}") from exc

    def remember_mode(self, results: list[ModeResult]) -> None:
        """Store the best mode of a full probe, so that ``auto`` need not probe again."""
        best = modes.best_mode(results)
        if best is not None:
            self._remember_mode(best, results)

    def _probe_key(self) -> str:
        return cache_key(
            {
                "probe": "output-mode",
                "version": _PROBE_RECORD_VERSION,
                "endpoint": self.endpoint,
                "model": self.model.model_name,
            }
        )

    def _remembered_mode(self) -> str | None:
        record = self.cache.get(self._probe_key()) if self.cache is not None else None
        mode = record.get("mode") if record else None
        return mode if mode in modes.PREFERENCE else None

    def _remember_mode(self, mode: str, results: list[ModeResult]) -> None:
        if self.cache is not None:
            probed = {r.mode: {"works": r.works, "detail": r.detail} for r in results}
            self.cache.put(self._probe_key(), {"mode": mode, "probed": probed})

    async def _run(
        self, task: LlmTask[OutputT], prompt: str, deps: Any, mode: str
    ) -> tuple[OutputT, Usage]:
        if self._semaphore is None:
            self._semaphore = asyncio.Semaphore(self.settings.concurrency)
        run_usage = RunUsage()
        limit = self.settings.max_tool_calls
        try:
            async with self._semaphore:
                result = await self._agent(task, mode).run(
                    prompt,
                    deps=deps,
                    usage=run_usage,
                    usage_limits=UsageLimits(request_limit=limit + 2, tool_calls_limit=limit),
                )
        except (AgentRunError, UserError, ValidationError, TimeoutError, OSError) as exc:
            raise LlmError(f"{task.name}: {describe(exc)}", _usage_of(run_usage, False)) from exc
        return result.output, _usage_of(run_usage, True)

    def _agent(self, task: LlmTask[Any], mode: str) -> Agent[Any, Any]:
        with self._agents_lock:
            known = self._agents.get(id(task))
            if known is None:
                agent = Agent(
                    self.model,
                    output_type=modes.output_spec(mode, task.output_type),
                    instructions=task.instructions,
                    tools=task.tools,
                    retries=_OUTPUT_RETRIES,
                    model_settings=modes.model_settings(mode, task.output_type, self.settings),
                    name=task.name,
                )
                # The task is kept with its agent so that its id cannot be reused by another.
                known = self._agents[id(task)] = (task, agent)
            return known[1]

    def _key(self, task: LlmTask[Any], prompt: str, context: str, mode: str) -> str:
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
                    "output_mode": mode,
                },
            }
        )

    def _cached(self, task: LlmTask[OutputT], key: str) -> LlmReply[OutputT] | None:
        record = self.cache.get(key) if self.cache is not None else None
        if record is None:
            return None
        try:
            output = task.output_type.model_validate(record["output"])
            original = Usage.from_data(record["usage"])
        except (KeyError, ValueError):  # pydantic's ValidationError is a ValueError
            return None
        return LlmReply(output, Usage(cached_calls=original.calls, llm_used=1))


def _tool_signatures(tools: Sequence[Tool[Any]]) -> list[dict[str, Any]]:
    return [{"name": tool.name, "description": tool.description} for tool in tools]
