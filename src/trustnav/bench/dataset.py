"""The TRUST-NAV dataset format: loading and checking it against the map it is meant for.

A dataset that disagrees with its map would make every figure computed from it meaningless, so
each problem stops the run with one line naming the file, the entry and what is wrong.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, ValidationInfo, field_validator

from trustnav.errors import DatasetError
from trustnav.geometry import Point
from trustnav.jsonio import describe_validation_error, read_json
from trustnav.map.index import MapIndex
from trustnav.results import DECISIONS, Decision

Category = Literal["single_step", "multi_step", "ambiguous", "hallucination", "semantic_conflict"]
CATEGORIES: tuple[Category, ...] = (
    "single_step",
    "multi_step",
    "ambiguous",
    "hallucination",
    "semantic_conflict",
)
EXPECTED_DECISION: dict[str, Decision] = {
    "single_step": "execute",
    "multi_step": "execute",
    "ambiguous": "clarify",
    "hallucination": "reject",
    "semantic_conflict": "reject",
}


_CATEGORY_SPELLINGS = {
    "single": "single_step",
    "singlestep": "single_step",
    "multi": "multi_step",
    "multistep": "multi_step",
    "ambiguity": "ambiguous",
    "conflict": "semantic_conflict",
    "hallucinated": "hallucination",
}


class Entry(BaseModel):
    """One instruction with its expected decision and ground-truth plan (extra keys are kept)."""

    model_config = ConfigDict(extra="allow", frozen=True)

    query: str = Field(min_length=1)
    category: Category
    decision: Decision
    ground_truth: list[str] = Field(default_factory=list)

    @field_validator("category", "decision", mode="before")
    @classmethod
    def _known(cls, value: Any, info: ValidationInfo) -> Any:
        known = CATEGORIES if info.field_name == "category" else DECISIONS
        if isinstance(value, str):  # "Single-Step", "semantic conflict", "Execute" are the same
            spelled = "_".join(value.strip().lower().replace("-", " ").split())
            value = _CATEGORY_SPELLINGS.get(spelled, spelled)
        if isinstance(value, str) and value not in known:
            raise ValueError(
                f"unknown {info.field_name} {value!r}; expected one of: {', '.join(known)}"
            )
        return value


class Position(BaseModel):
    """The dataset's robot start, checked as a map's positions are."""

    model_config = ConfigDict(extra="allow", frozen=True)

    x: float = Field(strict=True, allow_inf_nan=False)
    y: float = Field(strict=True, allow_inf_nan=False)

    def point(self) -> Point:
        return Point(self.x, self.y)


class Dataset(BaseModel):
    model_config = ConfigDict(extra="allow", frozen=True)

    start: Position | None = None
    dataset: list[Entry]

    def start_point(self) -> Point | None:
        return self.start.point() if self.start else None


def parse_dataset(data: Any, source: str) -> Dataset:
    try:
        return Dataset.model_validate(data)
    except ValidationError as exc:
        raise DatasetError(f"{source}: invalid dataset: {describe_validation_error(exc)}") from None


def check_against_map(dataset: Dataset, index: MapIndex, source: str) -> None:
    """Category and decision agree; execute entries have a plan; every id exists in the map."""
    for number, entry in enumerate(dataset.dataset):
        where = f"{source}: dataset[{number}] ({entry.query!r})"
        expected = EXPECTED_DECISION[entry.category]
        if entry.decision != expected:
            raise DatasetError(
                f"{where}: category {entry.category!r} needs decision {expected!r}, "
                f"not {entry.decision!r}"
            )
        if expected == "execute" and not entry.ground_truth:
            raise DatasetError(f"{where}: an execute entry needs a non-empty ground_truth")
        unknown = [i for i in entry.ground_truth if i not in index.objects]
        if unknown:
            raise DatasetError(f"{where}: ground_truth id {unknown[0]!r} is not in the map")


def load_dataset(path: str | Path, index: MapIndex) -> Dataset:
    """Read, validate and check a dataset file; raises :class:`DatasetError` on any problem."""
    source = str(path)
    dataset = parse_dataset(read_json(Path(path), DatasetError, what="dataset"), source)
    check_against_map(dataset, index, source)
    return dataset


def read_suite_index(suite: Path) -> list[tuple[str, Path, Path]]:
    """(name, map path, dataset path) of every home listed in ``suite``/index.json."""
    index_path = suite / "index.json"
    data = read_json(index_path, DatasetError, what="suite index")
    homes = data.get("homes") if isinstance(data, dict) else None
    if not isinstance(homes, list) or not homes:
        raise DatasetError(f'{index_path}: expected a non-empty "homes" list')
    found = []
    for number, item in enumerate(homes):
        if not isinstance(item, dict) or not all(
            isinstance(item.get(k), str) for k in ("name", "map", "dataset")
        ):
            raise DatasetError(
                f'{index_path}: homes[{number}] needs "name", "map" and "dataset" strings'
            )
        found.append((item["name"], suite / item["map"], suite / item["dataset"]))
    return found
