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
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Literal, get_args

from trustnav.errors import ConfigError

OutputMode = Literal["auto", "native", "tool", "prompted", "json_object"]
OUTPUT_MODES: tuple[OutputMode, ...] = get_args(OutputMode)


class InvalidSetting(ValueError):
    """A setting out of its range (``name`` set) or settings that disagree (``name`` None)."""

    def __init__(self, name: str | None, problem: str) -> None:
        super().__init__(f"{name}: {problem}" if name else problem)
        self.name = name
        self.problem = problem


@dataclass(frozen=True)
class Limit:
    """What one setting may be: its kind and, for numbers, its bounds."""

    kind: type | tuple[type, ...]
    low: float | None = None
    high: float | None = None
    above: bool = False
    """The low bound is excluded (``> low``, not ``>= low``)."""

    def check(self, name: str, value: Any) -> Any:
        """The value as the setting holds it (numbers as floats where floats are asked for)."""
        kinds = self.kind if isinstance(self.kind, tuple) else (self.kind,)
        allowed = (*kinds, int) if float in kinds else kinds  # 1 is a number too
        if isinstance(value, bool) and bool not in kinds or not isinstance(value, allowed):
            wanted = " or ".join(_KIND_WORDS[k] for k in kinds)
            raise InvalidSetting(name, f"must be {wanted}, got {value!r}")
        if isinstance(value, bool) or not isinstance(value, int | float):
            return value
        if float in kinds:
            value = float(value)
            if not math.isfinite(value):
                raise InvalidSetting(name, f"must be a finite number, got {value!r}")
        if self.low is not None and (value <= self.low if self.above else value < self.low):
            raise InvalidSetting(
                name, f"must be {'above' if self.above else 'at least'} {self.low:g}, got {value:g}"
            )
        if self.high is not None and value > self.high:
            raise InvalidSetting(name, f"must be at most {self.high:g}, got {value:g}")
        return value


_KIND_WORDS = {
    float: "a number",
    int: "a whole number",
    bool: "true or false",
    str: "a string",
    type(None): "unset",
}
_UNIT = Limit(float, 0.0, 1.0)
_TEXT = Limit((str, type(None)))


def _check_limits(settings: Any, limits: dict[str, Limit]) -> None:
    for name, limit in limits.items():
        object.__setattr__(settings, name, limit.check(name, getattr(settings, name)))


@dataclass(frozen=True, slots=True)
class DecisionConfig:
    """Weights w_a, w_h, w_c (summing to 1), soft thresholds tau_e <= tau_c, hard ceilings."""

    w_a: float = 0.30
    w_h: float = 0.40
    w_c: float = 0.30
    tau_e: float = 0.30
    tau_c: float = 0.70
    delta_a: float = 0.40
    delta_h: float = 0.80
    delta_c: float = 0.85

    def __post_init__(self) -> None:
        _check_limits(self, {f.name: _UNIT for f in fields(self)})
        total = self.w_a + self.w_h + self.w_c
        if not math.isclose(total, 1.0, abs_tol=1e-6):
            raise InvalidSetting(
                None, f"weights w_a + w_h + w_c must sum to 1, they sum to {total:g}"
            )
        if self.tau_e > self.tau_c:
            raise InvalidSetting(
                None, f"tau_e ({self.tau_e:g}) must not exceed tau_c ({self.tau_c:g})"
            )


_LLM_LIMITS = {
    "model": _TEXT,
    "base_url": _TEXT,
    "api_key": _TEXT,
    "timeout_seconds": Limit(float, 0.0, above=True),
    "max_retries": Limit(int, 0, 10),
    "max_tool_calls": Limit(int, 1, 200),
    "max_output_tokens": Limit(int, 16),
    "concurrency": Limit(int, 1, 64),
    "temperature": Limit(float, 0.0, 2.0),
    "cache_dir": _TEXT,
    "use_cache": Limit(bool),
    "output_mode": Limit(str),
}


@dataclass(frozen=True, slots=True)
class LlmConfig:
    """An OpenAI-compatible chat-completions endpoint (OpenAI, Ollama, vLLM, llama.cpp)."""

    model: str | None = None
    base_url: str | None = None
    api_key: str | None = field(default=None, repr=False)
    timeout_seconds: float = 60.0
    max_retries: int = 3
    max_tool_calls: int = 16
    max_output_tokens: int = 1024
    concurrency: int = 4
    temperature: float = 0.0
    cache_dir: str | None = None
    use_cache: bool = True
    output_mode: OutputMode = "auto"
    """How structured answers are asked for: the server's JSON-schema response format (native),
    a final-answer tool call (tool), the schema in the prompt (prompted, for servers with neither),
    the prompt plus a ``json_object`` response format carrying the schema (llama.cpp's server), or
    ``auto``: the best of these that the endpoint accepts, probed once and remembered."""

    def __post_init__(self) -> None:
        _check_limits(self, _LLM_LIMITS)
        if self.output_mode not in OUTPUT_MODES:
            raise InvalidSetting(
                "output_mode", f"choose one of {', '.join(OUTPUT_MODES)}, not {self.output_mode!r}"
            )


@dataclass(frozen=True, slots=True)
class TrustnavConfig:
    decision: DecisionConfig = field(default_factory=DecisionConfig)
    llm: LlmConfig = field(default_factory=LlmConfig)


_SECTIONS: dict[str, type[DecisionConfig] | type[LlmConfig]] = {
    "decision": DecisionConfig,
    "llm": LlmConfig,
}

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


def config_from_data(data: dict[str, Any], source: str = "configuration") -> TrustnavConfig:
    """Settings from a parsed TOML document; :class:`ConfigError` names the first bad one."""
    sections: dict[str, Any] = {}
    for section, values in data.items():
        kind = _SECTIONS.get(section)
        if kind is None:
            raise ConfigError(f"{source}: {section}: unknown section; use [decision] or [llm]")
        if not isinstance(values, dict):
            raise ConfigError(f"{source}: [{section}] must be a table")
        known = {f.name for f in fields(kind)}
        for name in values:
            if name not in known:
                raise ConfigError(
                    f"{source}: {section}.{name}: unknown setting; known: {', '.join(sorted(known))}"
                )
        try:
            sections[section] = kind(**values)
        except InvalidSetting as exc:
            where = f"{section}.{exc.name}" if exc.name else section
            raise ConfigError(f"{source}: {where}: {exc.problem}") from None
    return TrustnavConfig(**sections)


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
    return config_from_data(data, source)
