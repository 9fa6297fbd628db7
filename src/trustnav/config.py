"""Configuration: the decision layer's weights, thresholds and ceilings, and the LLM endpoint.

Defaults are the paper's (section 3.2). A TOML file given with ``--config`` may set any of them:

    [decision]
    w_a = 0.30
    tau_e = 0.30
    delta_h = 0.80

    [llm]
    model = "gpt-4o-mini"
    base_url = "http://127.0.0.1:8080/v1"
    output_mode = "auto"   # or native, json_object, tool, prompted

The TRUSTNAV_LLM_MODEL, _BASE_URL, _API_KEY and _OUTPUT_MODE environment variables override the
file's [llm] values.
"""

from __future__ import annotations

import math
import os
import tomllib
from pathlib import Path
from typing import Any, Literal, get_args

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from trustnav.errors import ConfigError
from trustnav.jsonio import describe_validation_error

_unit = Field(ge=0.0, le=1.0)

OutputMode = Literal["auto", "native", "tool", "prompted", "json_object"]
OUTPUT_MODES: tuple[OutputMode, ...] = get_args(OutputMode)


class DecisionConfig(BaseModel):
    """Weights w_a, w_h, w_c (summing to 1), soft thresholds tau_e <= tau_c, hard ceilings."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    w_a: float = Field(0.30, ge=0.0, le=1.0)
    w_h: float = Field(0.40, ge=0.0, le=1.0)
    w_c: float = Field(0.30, ge=0.0, le=1.0)
    tau_e: float = Field(0.30, ge=0.0, le=1.0)
    tau_c: float = Field(0.70, ge=0.0, le=1.0)
    delta_a: float = Field(0.40, ge=0.0, le=1.0)
    delta_h: float = Field(0.80, ge=0.0, le=1.0)
    delta_c: float = Field(0.85, ge=0.0, le=1.0)

    @model_validator(mode="after")
    def _coherent(self) -> DecisionConfig:
        total = self.w_a + self.w_h + self.w_c
        if not math.isclose(total, 1.0, abs_tol=1e-6):
            raise ValueError(f"weights w_a + w_h + w_c must sum to 1, they sum to {total:g}")
        if self.tau_e > self.tau_c:
            raise ValueError(f"tau_e ({self.tau_e:g}) must not exceed tau_c ({self.tau_c:g})")
        return self


class LlmConfig(BaseModel):
    """An OpenAI-compatible chat-completions endpoint (OpenAI, Ollama, vLLM, llama.cpp)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    model: str | None = None
    base_url: str | None = None
    api_key: str | None = Field(default=None, repr=False)
    timeout_seconds: float = Field(60.0, gt=0)
    max_retries: int = Field(3, ge=0, le=10)
    max_tool_calls: int = Field(16, ge=1, le=200)
    max_output_tokens: int = Field(1024, ge=16)
    concurrency: int = Field(4, ge=1, le=64)
    temperature: float = Field(0.0, ge=0.0, le=2.0)
    cache_dir: str | None = None
    use_cache: bool = True
    output_mode: OutputMode = "auto"
    """How structured answers are asked for: the server's JSON-schema response format (native),
    a final-answer tool call (tool), the schema in the prompt (prompted, for servers with neither),
    the prompt plus a ``json_object`` response format carrying the schema (llama.cpp's server), or
    ``auto``: the best of these that the endpoint accepts, probed once and remembered."""


class TrustnavConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    decision: DecisionConfig = Field(default_factory=DecisionConfig)
    llm: LlmConfig = Field(default_factory=LlmConfig)


_ENV_KEYS = {
    "model": "TRUSTNAV_LLM_MODEL",
    "base_url": "TRUSTNAV_LLM_BASE_URL",
    "api_key": "TRUSTNAV_LLM_API_KEY",
    "output_mode": "TRUSTNAV_LLM_OUTPUT_MODE",
}


def _environment_llm_settings(environ: dict[str, str]) -> dict[str, str]:
    settings = {key: environ[var] for key, var in _ENV_KEYS.items() if environ.get(var)}
    if "api_key" not in settings and environ.get("OPENAI_API_KEY"):
        settings["api_key"] = environ["OPENAI_API_KEY"]
    mode = settings.get("output_mode")
    if mode is not None and mode not in OUTPUT_MODES:
        raise ConfigError(
            f"TRUSTNAV_LLM_OUTPUT_MODE={mode!r}: choose one of {', '.join(OUTPUT_MODES)}"
        )
    return settings


def load_config(
    path: str | Path | None = None, environ: dict[str, str] | None = None
) -> TrustnavConfig:
    """Defaults, then the TOML file (if given), then the TRUSTNAV_LLM_* environment variables."""
    data: dict[str, Any] = {}
    source = "configuration"
    if path is not None:
        source = str(path)
        try:
            data = tomllib.loads(Path(path).read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise ConfigError(f"{path}: config file not found") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"{path}: cannot read config file ({exc})") from None
        except tomllib.TOMLDecodeError as exc:
            raise ConfigError(f"{path}: not valid TOML ({exc})") from None
    env = _environment_llm_settings(dict(os.environ if environ is None else environ))
    if env:
        llm = data.get("llm", {})
        if not isinstance(llm, dict):
            raise ConfigError(f"{source}: [llm] must be a table")
        data = {**data, "llm": {**llm, **env}}
    try:
        return TrustnavConfig.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(f"{source}: {describe_validation_error(exc)}") from None
