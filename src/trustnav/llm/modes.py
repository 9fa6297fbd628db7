"""Output modes: how a structured answer is asked of an endpoint, and which one it supports.

Servers differ: OpenAI and vLLM take a JSON-schema response format, llama.cpp's server only a
``json_object`` one (with the schema alongside, which it uses to constrain sampling), some only
tool calls, and some nothing but the prompt. ``auto`` asks the endpoint a tiny question once in
each mode, best first, and uses the first mode whose answer is valid.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

from pydantic import BaseModel, Field
from pydantic_ai import Agent, NativeOutput, PromptedOutput, ToolOutput
from pydantic_ai.exceptions import (
    AgentRunError,
    ModelConnectionError,
    ModelHTTPError,
    ModelTimeoutError,
    UnexpectedModelBehavior,
    UserError,
)
from pydantic_ai.models import Model
from pydantic_ai.profiles.openai import OpenAIModelProfile
from pydantic_ai.settings import ModelSettings
from pydantic_ai.usage import UsageLimits

from trustnav.config import LlmConfig

PREFERENCE: tuple[str, ...] = ("native", "json_object", "tool", "prompted")
"""Best first: the server enforces the schema, then constrains to JSON, then a tool call's
arguments, then nothing but the prompt."""

_WRAPPERS: dict[str, Callable[[type[BaseModel]], Any]] = {
    "native": NativeOutput,
    "tool": ToolOutput,
    "prompted": PromptedOutput,
    "json_object": PromptedOutput,
}

PROBE_TOKENS = 64
"""Output tokens a probe may use: its answer is a one-field JSON object."""


def output_spec(mode: str, output_type: type[BaseModel]) -> Any:
    """The pydantic-ai output wrapper that asks for ``output_type`` in ``mode``."""
    return _WRAPPERS[mode](output_type)


def model_settings(mode: str, output_type: type[BaseModel], settings: LlmConfig) -> ModelSettings:
    result = ModelSettings(temperature=settings.temperature, max_tokens=settings.max_output_tokens)
    if mode == "json_object":
        # llama.cpp's server constrains its sampling to a schema given this way.
        result["extra_body"] = {
            "response_format": {"type": "json_object", "schema": output_type.model_json_schema()}
        }
    return result


class ProbeAnswer(BaseModel):
    total: int = Field(description="the sum of the two numbers")


_PROBE_INSTRUCTIONS = "Add the two numbers you are given and answer with their sum."
_PROBE_PROMPT = "2 + 3"


@dataclass(frozen=True)
class ModeResult:
    mode: str
    works: bool
    seconds: float
    detail: str
    """The answer (when it works) or why the mode failed."""


class EndpointUnreachable(Exception):
    """The probe could not connect at all: no mode can be judged."""


def answers_are_bounded(settings: LlmConfig) -> OpenAIModelProfile | None:
    """The model profile that makes the token limit reach a server other than OpenAI's.

    OpenAI takes the limit as ``max_completion_tokens`` (its o-series only so); llama.cpp's
    server reads only ``max_tokens`` and would otherwise generate to the end of its context.
    Every OpenAI-compatible server known here (vLLM, Ollama, llama.cpp) reads ``max_tokens``.
    """
    base_url = settings.base_url or ""
    own = not base_url or "api.openai.com" in base_url
    return None if own else OpenAIModelProfile(openai_chat_supports_max_completion_tokens=False)


def describe(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return f"{type(exc).__name__}: {text[:300]}"


_VALIDATION_MESSAGE = re.compile(r"""'msg': (?:"([^"]+)"|'([^']+)')""")


def why_mode_failed(exc: BaseException) -> str:
    """A short reason a person can act on: the server's own message, or what the model did."""
    if isinstance(exc, ModelHTTPError):
        body = exc.body
        if isinstance(body, dict):
            body = body.get("message") or body.get("error") or body
        text = " ".join(str(body).split())
        found = _VALIDATION_MESSAGE.search(text)
        message = next(g for g in found.groups() if g) if found else text
        return f"HTTP {exc.status_code}: {message[:200]}"
    if isinstance(exc, UnexpectedModelBehavior):
        return "the answer was not valid output for the schema"
    if isinstance(exc, ModelTimeoutError):
        return "no answer in time"
    return describe(exc)


async def probe_mode(model: Model, mode: str, settings: LlmConfig) -> ModeResult:
    """Ask the tiny question once in ``mode``: no retry, no correction, a few tokens.

    The configured timeout applies: a small model on a busy CPU may take many seconds even for
    this, and a mode that merely waited in the server's queue must not be judged broken.
    """
    tiny = replace(settings, max_output_tokens=PROBE_TOKENS)
    options = model_settings(mode, ProbeAnswer, tiny)
    options["max_retries"] = 0
    agent = Agent(
        model,
        output_type=output_spec(mode, ProbeAnswer),
        instructions=_PROBE_INSTRUCTIONS,
        retries=0,
        model_settings=options,
        name=f"probe-{mode}",
    )
    began = time.perf_counter()
    try:
        result = await agent.run(_PROBE_PROMPT, usage_limits=UsageLimits(request_limit=1))
    except ModelTimeoutError as exc:
        return ModeResult(mode, False, time.perf_counter() - began, why_mode_failed(exc))
    except ModelConnectionError as exc:
        raise EndpointUnreachable(describe(exc)) from exc
    except (AgentRunError, UserError, ValueError, OSError) as exc:
        return ModeResult(mode, False, time.perf_counter() - began, why_mode_failed(exc))
    seconds = time.perf_counter() - began
    return ModeResult(mode, True, seconds, result.output.model_dump_json())


async def probe_modes(model: Model, settings: LlmConfig, *, every: bool) -> list[ModeResult]:
    """Probe the modes best first; stop at the first that works unless ``every``."""
    results: list[ModeResult] = []
    for mode in PREFERENCE:
        results.append(await probe_mode(model, mode, settings))
        if results[-1].works and not every:
            break
    return results


def best_mode(results: list[ModeResult]) -> str | None:
    return next((r.mode for r in results if r.works), None)
