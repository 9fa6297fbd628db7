"""Run planners over datasets, one query at a time, journaling every answer as it arrives.

The journal is an append-only JSON-lines file: a header with a fingerprint of what is being run,
then one line per (home, planner, query). A run that is interrupted loses at most the line being
written (a torn last line is ignored), and ``resume=True`` skips every query already journaled.
Offline planners run serially (they are fast); the others run ``jobs`` queries at a time.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import time
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from trustnav.bench.dataset import Dataset, load_dataset, read_suite_index
from trustnav.bench.metrics import USAGE_KEYS
from trustnav.config import TrustnavConfig
from trustnav.data import bundled_dataset_path
from trustnav.errors import DatasetError
from trustnav.geometry import ORIGIN, Point
from trustnav.map.index import MapIndex
from trustnav.navigator import Navigator
from trustnav.registry import OFFLINE_PLANNERS, build_navigator

log = logging.getLogger(__name__)

JOURNAL_NAME = "journal.jsonl"


@dataclass(frozen=True)
class Home:
    """One map with the dataset written for it and the start every query begins from."""

    name: str
    index: MapIndex
    dataset: Dataset
    start: Point
    map_path: Path | None = None
    dataset_path: Path | None = None
    """The files read, for the report's provenance (None for homes built in memory)."""

    @classmethod
    def make(
        cls,
        name: str,
        index: MapIndex,
        dataset: Dataset,
        start: Point | None,
        paths: tuple[Path, Path] | None = None,
    ) -> Home:
        """``start`` (e.g. from --start) wins over the dataset's, which wins over the map's."""
        origin = start or dataset.start_point() or index.start or ORIGIN
        map_path, dataset_path = paths or (None, None)
        return cls(name, index, dataset, origin, map_path, dataset_path)


Key = tuple[str, str, int]
"""(home name, planner name, query number)."""


@dataclass
class RunRecords:
    """Every journaled answer, by (home, planner, query)."""

    records: dict[Key, dict[str, Any]] = field(default_factory=dict)

    def get(self, home: str, planner: str, number: int) -> dict[str, Any] | None:
        return self.records.get((home, planner, number))


def fingerprint(homes: list[Home]) -> str:
    """A hash of the maps, datasets and starts: resuming a different run is refused."""
    digest = hashlib.sha256()
    for home in homes:
        payload = {
            "name": home.name,
            "map": home.index.source.to_data(),
            "dataset": home.dataset.model_dump(mode="json"),
            "start": [home.start.x, home.start.y],
        }
        digest.update(json.dumps(payload, sort_keys=True).encode())
    return digest.hexdigest()


def run_query(navigator: Navigator, query: str, start: Point) -> dict[str, Any]:
    """One planner answer as a journal record; a crash becomes a recorded error, never execute."""
    began = time.perf_counter()
    try:
        result = navigator.handle(query, start)
    except Exception as exc:  # noqa: BLE001 - a crashing planner must not end the run
        log.warning("planner %s crashed on %r: %s", navigator.name, query, exc)
        return {
            "result": {
                "decision": "error",
                "plan": [],
                "answer": f"planner crashed: {type(exc).__name__}: {exc}",
                "risk": None,
            },
            "usage": dict.fromkeys(USAGE_KEYS, 0),
            "seconds": round(time.perf_counter() - began, 6),
            "error": f"{type(exc).__name__}: {exc}",
        }
    return {
        "result": result.contract(),
        "usage": {key: getattr(result.usage, key) for key in USAGE_KEYS},
        "seconds": round(time.perf_counter() - began, 6),
    }


Shard = tuple[int, int]
"""(K, N): this process answers the queries whose position in the run is K-1 modulo N."""


def parse_shard(text: str) -> Shard:
    """``"2/4"`` into (2, 4); raises ValueError with what to write instead."""
    part, sep, total = text.partition("/")
    try:
        k, n = int(part), int(total)
    except ValueError:
        k = n = 0
    if not sep or not 1 <= k <= n:
        raise ValueError(f"--shard {text!r}: write K/N with 1 <= K <= N, e.g. 2/4")
    return k, n


@dataclass(frozen=True)
class JournalFile:
    """A journal as read back: its header and its records (a torn line is skipped)."""

    path: Path
    header: dict[str, Any]
    records: dict[Key, dict[str, Any]]

    @property
    def shard(self) -> Shard | None:
        found = self.header.get("shard")
        return (int(found[0]), int(found[1])) if found else None


def read_journal(path: Path) -> JournalFile:
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise DatasetError(f"{path}: no journal here; give the --out DIR of a bench run") from None
    try:
        header = json.loads(lines[0]) if lines else {}
    except json.JSONDecodeError:
        header = {}
    records = {}
    for line in lines[1:]:
        try:
            record = json.loads(line)
        except json.JSONDecodeError:
            log.warning("%s: ignoring a torn journal line", path)
            continue
        records[(record["home"], record["planner"], record["query"])] = record
    return JournalFile(path, header if isinstance(header, dict) else {}, records)


class Journal:
    """The append-only record of a run; see the module docstring."""

    def __init__(
        self, path: Path, run_fingerprint: str, resume: bool, shard: Shard | None = None
    ) -> None:
        self.path = path
        self.records = RunRecords()
        if resume and path.exists():
            self._read(run_fingerprint, shard)
            self._file: TextIO = path.open("a", encoding="utf-8")
        else:
            path.parent.mkdir(parents=True, exist_ok=True)
            self._file = path.open("w", encoding="utf-8")
            os.chmod(path, 0o644)  # readable by others, whatever the umask
            header: dict[str, Any] = {"fingerprint": run_fingerprint}
            if shard is not None:
                header["shard"] = list(shard)
            self._write(header)

    def _read(self, run_fingerprint: str, shard: Shard | None) -> None:
        found = read_journal(self.path)
        if found.header.get("fingerprint") != run_fingerprint or found.shard != shard:
            raise DatasetError(
                f"{self.path}: cannot resume, this journal is of another run (different maps, "
                "datasets, start or shard); run without --resume or use another --out"
            )
        self.records.records.update(found.records)
        with self.path.open("rb+") as handle:  # drop a torn last line before appending
            data = handle.read()
            if data and not data.endswith(b"\n"):
                handle.truncate(data.rfind(b"\n") + 1)

    def _write(self, record: dict[str, Any]) -> None:
        self._file.write(json.dumps(record, ensure_ascii=False) + "\n")
        self._file.flush()

    def add(self, record: dict[str, Any]) -> None:
        self._write(record)
        self.records.records[(record["home"], record["planner"], record["query"])] = record

    def close(self) -> None:
        self._file.close()


class MemoryJournal:
    """A journal that keeps records in memory only (a run without an output directory)."""

    def __init__(self) -> None:
        self.records = RunRecords()

    def add(self, record: dict[str, Any]) -> None:
        self.records.records[(record["home"], record["planner"], record["query"])] = record

    def close(self) -> None:
        pass


Progress = Callable[[int], None]
"""Called with the number of queries just finished."""


@dataclass
class Runner:
    """Runs ``planners`` on every home; ``journal_dir`` makes the run durable and resumable."""

    planners: list[str]
    config: TrustnavConfig = field(default_factory=TrustnavConfig)
    jobs: int = 1
    journal_dir: Path | None = None
    resume: bool = False
    factory: Callable[[str, MapIndex, TrustnavConfig], Navigator] = build_navigator
    """Builds a planner by name over a map (the registry; tests pass their own)."""
    shard: Shard | None = None
    """Answer only this shard's queries (``bench --shard K/N``; merged by ``merge_journals``)."""

    def mine(self, homes: list[Home]) -> dict[str, list[int]]:
        """Per home, the numbers of the queries this run answers (all of them, or its shard's)."""
        found: dict[str, list[int]] = {}
        position = 0
        for home in homes:
            numbers = range(len(home.dataset.dataset))
            if self.shard is None:
                found[home.name] = list(numbers)
            else:
                k, n = self.shard
                found[home.name] = [i for i in numbers if (position + i) % n == k - 1]
            position += len(numbers)
        return found

    def total(self, homes: list[Home]) -> int:
        return len(self.planners) * sum(len(v) for v in self.mine(homes).values())

    def run(self, homes: list[Home], progress: Progress = lambda n: None) -> RunRecords:
        journal: Journal | MemoryJournal = (
            Journal(self.journal_dir / JOURNAL_NAME, fingerprint(homes), self.resume, self.shard)
            if self.journal_dir is not None
            else MemoryJournal()
        )
        mine = self.mine(homes)
        try:
            progress(len(journal.records.records))
            for home in homes:
                for planner in self.planners:
                    self._run_planner(home, mine[home.name], planner, journal, progress)
        finally:
            journal.close()
        return journal.records

    def _run_planner(
        self,
        home: Home,
        numbers: list[int],
        planner: str,
        journal: Journal | MemoryJournal,
        progress: Progress,
    ) -> None:
        pending = [
            (number, home.dataset.dataset[number].query)
            for number in numbers
            if journal.records.get(home.name, planner, number) is None
        ]
        if not pending:
            return
        navigator = self.factory(planner, home.index, self.config)
        for number, record in self._answers(navigator, planner, pending, home.start):
            journal.add({"home": home.name, "planner": planner, "query": number, **record})
            progress(1)

    def _answers(
        self, navigator: Navigator, planner: str, pending: list[tuple[int, str]], start: Point
    ) -> Iterator[tuple[int, dict[str, Any]]]:
        if planner in OFFLINE_PLANNERS or self.jobs <= 1:
            for number, query in pending:
                yield number, run_query(navigator, query, start)
            return
        pool = ThreadPoolExecutor(max_workers=self.jobs)
        futures: dict[Future[dict[str, Any]], int] = {
            pool.submit(run_query, navigator, query, start): number for number, query in pending
        }
        given: set[int] = set()
        try:
            for future in as_completed(futures):
                yield futures[future], future.result()
                given.add(futures[future])
        except GeneratorExit:
            pool.shutdown(wait=True, cancel_futures=True)
            raise
        except BaseException:
            # An interrupt: let running queries finish and keep every answer that arrived.
            pool.shutdown(wait=True, cancel_futures=True)
            for future, number in futures.items():
                finished = future.done() and not future.cancelled()
                if number not in given and finished and future.exception() is None:
                    yield number, future.result()
            raise
        pool.shutdown(wait=True)


def merge_journals(directories: list[Path], homes: list[Home], planners: list[str]) -> RunRecords:
    """The records of several shards' journals as one run's; refuses journals of another run,
    a query answered in two of them, and a merge that leaves answers missing."""
    run_fingerprint = fingerprint(homes)
    merged = RunRecords()
    came_from: dict[Key, Path] = {}
    for directory in directories:
        journal = read_journal(directory / JOURNAL_NAME)
        if journal.header.get("fingerprint") != run_fingerprint:
            raise DatasetError(
                f"{journal.path}: this journal is of another run (different maps, datasets or "
                "start); give the same --map/--dataset/--suite/--start as the shards"
            )
        for key, record in journal.records.items():
            if key in came_from:
                raise DatasetError(
                    f"{journal.path}: {key[0]} query {key[2]} ({key[1]}) is also answered in "
                    f"{came_from[key]}; merge each shard once"
                )
            came_from[key] = journal.path
            merged.records[key] = record
    missing = [
        (home.name, planner, number)
        for home in homes
        for planner in planners
        for number in range(len(home.dataset.dataset))
        if (home.name, planner, number) not in merged.records
    ]
    if missing:
        name, planner, number = missing[0]
        raise DatasetError(
            f"the merged journals lack {len(missing)} answers (first: {name} query {number}, "
            f"planner {planner}); run or --resume the missing shards and merge them all"
        )
    return merged


def results_document(
    homes: list[Home], records: RunRecords, planners: list[str]
) -> list[dict[str, Any]]:
    """Per home, the dataset in the DESIGN.md results format: each entry plus its "result" list."""
    documents = []
    for home in homes:
        entries = []
        for number, entry in enumerate(home.dataset.dataset):
            answers = []
            for planner in planners:
                record = records.get(home.name, planner, number)
                if record is None:
                    continue
                answer = {
                    "planner": planner,
                    "result": record["result"],
                    "usage": record["usage"],
                    "seconds": record["seconds"],
                }
                if "error" in record:
                    answer["error"] = record["error"]
                answers.append(answer)
            entries.append({**entry.model_dump(mode="json"), "result": answers})
        documents.append(
            {"home": home.name, "start": {"x": home.start.x, "y": home.start.y}, "dataset": entries}
        )
    return documents


def load_homes(
    map_path: Path | None, dataset_path: Path | None, suite: Path | None, start: Point | None
) -> list[Home]:
    """The homes to run: one map and dataset (bundled by default), or every home of a suite."""
    from trustnav import open_map

    if suite is None:
        from trustnav.data import bundled_map_path

        index = open_map(map_path)
        dataset_file = dataset_path or bundled_dataset_path()
        dataset = load_dataset(dataset_file, index)
        paths = (map_path or bundled_map_path(), dataset_file)
        return [Home.make("home", index, dataset, start, paths)]
    homes = []
    for name, home_map, home_dataset in read_suite_index(suite):
        index = open_map(home_map)
        dataset = load_dataset(home_dataset, index)
        homes.append(Home.make(name, index, dataset, start, (home_map, home_dataset)))
    return homes
