"""Command-line values of the plain kinds (flags, text, lists of text, paths) without pydantic.

typer converts every value that is not an on/off flag with a pydantic ``TypeAdapter``, built the
first time the option is used: a cold ``trustnav plan`` then imports pydantic's model machinery
and builds a schema per option, about 70 ms of work for values whose conversion is the identity
or ``Path(text)``. :func:`convert_plainly` gives each parameter of such a kind a converter that
does just that, with typer's own checks for paths (``exists=...`` and the like); any other kind,
and any value that is not text, is left to typer's converter as before.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

try:
    from typer._click import Context
    from typer._coercion import RuntimeParam, build_runtime_param
    from typer._param_types import coerce_cli_path
    from typer.core import _TyperParameter
except ImportError:  # an older typer, which converts without pydantic: nothing to replace
    CONVERTERS_FOUND = False
else:
    CONVERTERS_FOUND = True

PLAIN_KINDS: tuple[Any, ...] = (bool, str, list[str], Path)


if CONVERTERS_FOUND:

    @dataclass(frozen=True)
    class PlainValue(RuntimeParam):
        """A flag or a text as itself, a list of texts as a list, a path as ``Path`` (checked as
        typer checks it)."""

        def _coerce_value(self, value: Any, param: _TyperParameter, ctx: Context) -> Any:
            kind = self.annotation
            if (kind is str and isinstance(value, str)) or (
                kind is bool and isinstance(value, bool)
            ):
                return value
            if kind is Path and isinstance(value, str):
                info = self.parameter_info
                return coerce_cli_path(Path(value), info, path_type=Path, param=param, ctx=ctx)
            texts = isinstance(value, list | tuple) and all(isinstance(v, str) for v in value)
            if kind == list[str] and texts:
                return list(value)
            typer_converter = build_runtime_param(param.type_descriptor)
            return typer_converter._coerce_value(value, param=param, ctx=ctx)


def convert_plainly(params: Iterable[Any]) -> None:
    """Give every parameter of a plain kind (and no parser of its own) a :class:`PlainValue`."""
    if not CONVERTERS_FOUND:
        return
    for param in params:
        if not isinstance(param, _TyperParameter) or param._runtime_param is not None:
            continue
        descriptor = param.type_descriptor
        info = descriptor.parameter_info
        plain = descriptor.annotation in PLAIN_KINDS and info.parser is None
        if plain and descriptor.file_annotation is None and info.path_type is None:
            param._runtime_param = PlainValue(info, descriptor.annotation)
