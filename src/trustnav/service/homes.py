"""The homes this worker serves: each home's newest map from the store, with its pipeline built.

Pipelines are built on first use and kept (up to ``capacity`` homes, least recently used out).
A worker asks the store for a home's newest version at most every ``refresh_seconds``, so a PUT
made through another worker or replica is served everywhere within that bound; a PUT through
this worker, or a request naming a newer version, is seen at once.
"""

from __future__ import annotations

import json
import logging
import math
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from trustnav.errors import MapError
from trustnav.geometry import Point
from trustnav.map.index import MapIndex
from trustnav.map.loader import collector_paused, parse_map
from trustnav.results import PlanResult
from trustnav.service.store import Store

log = logging.getLogger(__name__)


class Gate(Protocol):
    """What the service needs of a pipeline: one instruction, with its clarification answers."""

    def handle(
        self, instruction: str, start: Point | None = None, answers: Sequence[str] = ()
    ) -> PlanResult: ...


GateFactory = Callable[[MapIndex], Gate]


class UnknownHomeError(LookupError):
    """No map has been put for this home."""


@dataclass(frozen=True)
class Bounds:
    """The box the map's objects, rooms and start span, grown by a margin on every side."""

    min_x: float
    min_y: float
    max_x: float
    max_y: float

    def contains(self, point: Point) -> bool:
        return self.min_x <= point.x <= self.max_x and self.min_y <= point.y <= self.max_y

    def describe(self) -> str:
        return f"x {self.min_x:g}..{self.max_x:g}, y {self.min_y:g}..{self.max_y:g}"


START_MARGIN_METRES = 5.0
"""How far outside the map's own extent a start may be (a robot in the drive, on a landing)."""


def map_bounds(document: dict[str, Any], margin: float = START_MARGIN_METRES) -> Bounds:
    xs: list[float] = []
    ys: list[float] = []
    for obj in document.get("objects", []):
        xs.append(obj["position"]["x"])
        ys.append(obj["position"]["y"])
    for room in document.get("rooms", []):
        for x, y in room.get("polygon") or []:
            xs.append(x)
            ys.append(y)
    if isinstance(document.get("start"), dict):
        xs.append(document["start"]["x"])
        ys.append(document["start"]["y"])
    if not xs:
        xs, ys = [0.0], [0.0]
    return Bounds(min(xs) - margin, min(ys) - margin, max(xs) + margin, max(ys) + margin)


@dataclass(frozen=True)
class Loaded:
    """One version of one home: its map text, index, pipeline and bounds, replaced together."""

    home: str
    version: int
    document: str
    index: MapIndex
    gate: Gate
    bounds: Bounds
    checked_at: float = field(default=0.0, compare=False)


class Homes:
    """The per-worker cache of built homes over the shared store."""

    def __init__(
        self,
        store: Store,
        factory: GateFactory,
        *,
        capacity: int = 32,
        refresh_seconds: float = 1.0,
    ) -> None:
        self.store = store
        self.factory = factory
        self.capacity = capacity
        self.refresh_seconds = refresh_seconds
        self._loaded: OrderedDict[str, Loaded] = OrderedDict()
        self._lock = threading.Lock()
        self._builder = threading.Lock()  # one pipeline build at a time bounds memory and work

    def build(self, home: str, version: int, document: str) -> Loaded:
        """Parse and index a map and build its pipeline (raises MapError/TrustnavError)."""
        with self._builder:
            return self._build(home, version, document)

    def _build(self, home: str, version: int, document: str) -> Loaded:
        data = json.loads(document)
        with collector_paused():  # a large map builds in half the time (benchmarks/latency.py)
            index = MapIndex.build(parse_map(data))
        gate = self.factory(index)
        return Loaded(home, version, document, index, gate, map_bounds(data), time.monotonic())

    def fresh(self, home: str, min_version: int | None = None) -> Loaded | None:
        """The cached map of ``home`` if it needs no look-up in the store (never blocks on I/O)."""
        with self._lock:
            cached = self._loaded.get(home)
            if cached is not None:
                self._loaded.move_to_end(home)
        if (
            cached is not None
            and time.monotonic() - cached.checked_at < self.refresh_seconds
            and (min_version is None or cached.version >= min_version)
        ):
            return cached
        return None

    def get(self, home: str, min_version: int | None = None) -> Loaded:
        """The newest map of ``home`` this worker knows, refreshed from the store when stale."""
        cached = self.fresh(home, min_version)
        if cached is not None:
            return cached
        now = time.monotonic()
        with self._lock:
            cached = self._loaded.get(home)
        latest = self.store.latest_version(home)
        if latest is None:
            raise UnknownHomeError(home)
        if cached is not None and cached.version == latest:
            return self._keep(cached, now)
        with self._builder:  # many requests may find the same new version: build it once
            with self._lock:
                current = self._loaded.get(home)
            if current is not None and current.version >= latest:
                return self._keep(current, now)
            stored = self.store.latest_map(home)
            if stored is None:
                raise UnknownHomeError(home)
            return self._keep(self._build(home, stored.version, stored.document), now)

    def adopt(self, loaded: Loaded) -> None:
        """Serve a map this worker has just built and stored (a PUT)."""
        self._keep(loaded, time.monotonic())
        log.info(
            "map replaced",
            extra={
                "home": loaded.home,
                "map_version": loaded.version,
                "rooms": len(loaded.index.rooms),
                "objects": len(loaded.index.objects),
            },
        )

    def _keep(self, loaded: Loaded, now: float) -> Loaded:
        checked = Loaded(
            loaded.home,
            loaded.version,
            loaded.document,
            loaded.index,
            loaded.gate,
            loaded.bounds,
            now,
        )
        with self._lock:
            current = self._loaded.get(loaded.home)
            if current is None or current.version <= checked.version:
                self._loaded[loaded.home] = checked
                self._loaded.move_to_end(loaded.home)
            while len(self._loaded) > self.capacity:
                self._loaded.popitem(last=False)
        return checked


def non_finite_path(value: Any, where: str = "") -> str | None:
    """The path of the first NaN or infinity in a JSON value (``rooms[0].polygon[2][1]``)."""
    if isinstance(value, float):
        return None if math.isfinite(value) else (where or "value")
    if isinstance(value, dict):
        for key, item in value.items():
            found = non_finite_path(item, f"{where}.{key}" if where else str(key))
            if found:
                return found
    elif isinstance(value, list):
        for i, item in enumerate(value):
            found = non_finite_path(item, f"{where}[{i}]")
            if found:
                return found
    return None


def canonical_map(data: Any) -> str:
    """The map as the store keeps it and GET returns it: compact JSON, keys as sent.

    Raises MapError for a non-finite number, naming where it is, since JSON cannot carry one.
    """
    if not isinstance(data, dict):
        raise MapError("map: must be a JSON object with rooms and objects")
    where = non_finite_path(data)
    if where is not None:
        raise MapError(f"{where}: must be a finite number (not NaN or Infinity)")
    parse_map(data)
    return json.dumps(data, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
