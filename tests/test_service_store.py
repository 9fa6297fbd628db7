"""The store on its own (SQLite here; the same tests run on PostgreSQL in
test_service_postgres.py) and the worker's cache of homes over it."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from service_support import HOME, OTHER_HOME, EchoGate

from trustnav.errors import ConfigError, MapError
from trustnav.service.homes import Homes, canonical_map, map_bounds
from trustnav.service.store import AuditRecord, Store

HOME_TEXT = canonical_map(HOME)
OTHER_TEXT = canonical_map(OTHER_HOME)


def record(home: str, decision: str, at: float) -> AuditRecord:
    return AuditRecord(
        at=at,
        request_id="r",
        token_name="t",
        home=home,
        map_version=1,
        instruction="go",
        answers=["a"],
        decision=decision,
        plan=["x"],
        findings={"risk": {"overall": 0.1}},
        latency_ms=2.0,
    )


def check_versions_homes_and_audit(store: Store) -> None:
    assert store.latest_map("a") is None and store.homes() == []
    assert store.put_map("a", HOME_TEXT, "t").version == 1
    assert store.put_map("a", OTHER_TEXT, "t").version == 2
    assert store.put_map("b", HOME_TEXT, "t").version == 1
    latest = store.latest_map("a")
    assert latest is not None and (latest.version, latest.document) == (2, OTHER_TEXT)
    assert [(h.home, h.version) for h in store.homes()] == [("a", 2), ("b", 1)]
    store.record(record("a", "execute", 10.0))
    store.record(record("b", "reject", 20.0))
    rows = store.decisions()
    assert [(r.home, r.decision) for r in rows] == [("a", "execute"), ("b", "reject")]
    assert rows[0].answers == ["a"] and rows[0].findings == {"risk": {"overall": 0.1}}
    assert [r.home for r in store.decisions(since=15.0)] == ["b"]
    assert [r.home for r in store.decisions(decision="execute")] == ["a"]
    assert [r.home for r in store.decisions(after_id=rows[0].id or 0)] == ["b"]


def check_concurrent_puts_get_distinct_versions(store: Store) -> None:
    versions: list[int] = []

    def put() -> None:
        for _ in range(5):
            versions.append(store.put_map("race", HOME_TEXT, "t").version)

    threads = [threading.Thread(target=put) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert sorted(versions) == list(range(1, 21))


STORE_CHECKS: list[Callable[[Store], None]] = [
    check_versions_homes_and_audit,
    check_concurrent_puts_get_distinct_versions,
]


@pytest.mark.parametrize("check", STORE_CHECKS, ids=lambda c: c.__name__)
def test_sqlite_store(tmp_path: Path, check: Callable[[Store], None]) -> None:
    check(Store.open(str(tmp_path / "nested" / "store.sqlite3")))


def test_a_sqlite_store_survives_reopening(tmp_path: Path) -> None:
    path = str(tmp_path / "store.sqlite3")
    first = Store.open(path)
    first.put_map("a", HOME_TEXT, "t")
    first.record(record("a", "clarify", 1.0))
    first.close()
    again = Store.open(path)
    assert again.latest_map("a").document == HOME_TEXT  # type: ignore[union-attr]
    assert [r.decision for r in again.decisions()] == ["clarify"]


@pytest.mark.parametrize(
    "store, message",
    [
        ("mysql://x/y", "use a file path or postgresql://"),
        ("/proc/no-such-dir/store.sqlite3", "cannot"),
    ],
)
def test_bad_stores_are_one_line(store: str, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        Store.open(store)


def test_other_workers_puts_are_seen_within_the_refresh_bound(tmp_path: Path) -> None:
    store = Store.open(str(tmp_path / "store.sqlite3"))
    store.put_map("a", HOME_TEXT, "t")
    homes = Homes(store, EchoGate, refresh_seconds=0.2)
    assert homes.get("a").version == 1
    store.put_map("a", OTHER_TEXT, "another worker")
    assert homes.get("a").version == 1  # within the bound: the cached version
    assert homes.get("a", min_version=2).version == 2  # a client that saw v2 gets v2 at once
    store.put_map("a", HOME_TEXT, "another worker")
    time.sleep(0.25)
    assert homes.get("a").version == 3


def test_canonical_maps_and_bounds() -> None:
    assert json.loads(HOME_TEXT) == HOME and " " not in HOME_TEXT
    with pytest.raises(MapError, match=r"^rooms\[0\]\.polygon\[0\]\[1\]: must be a finite"):
        canonical_map(
            {**OTHER_HOME, "rooms": [{**OTHER_HOME["rooms"][0], "polygon": [[0, float("nan")]]}]}
        )
    with pytest.raises(MapError, match="invalid map"):
        canonical_map({"rooms": []})
    bounds = map_bounds(HOME)
    assert (bounds.min_x, bounds.min_y, bounds.max_x, bounds.max_y) == (-4.5, -4.5, 10.0, 8.0)


def test_seeding_the_default_home(tmp_path: Path) -> None:
    from trustnav.service.startup import ServeSettings, seed_store

    path = str(tmp_path / "store.sqlite3")
    seed_store(ServeSettings(store=path))  # an empty store gets the bundled map
    seed_store(ServeSettings(store=path))  # and keeps it
    home_file = tmp_path / "home.json"
    home_file.write_text(json.dumps(HOME, indent=2), encoding="utf-8")
    seed_store(ServeSettings(store=path, map_path=str(home_file)))
    seed_store(ServeSettings(store=path, map_path=str(home_file)))  # the same map: no new version
    seed_store(ServeSettings(store=path))
    store = Store.open(path)
    latest = store.latest_map("default")
    assert latest is not None and latest.version == 2 and latest.document == HOME_TEXT
    with pytest.raises(MapError, match="NaN is not a valid JSON number"):
        home_file.write_text('{"rooms": [], "objects": [], "start": {"x": NaN, "y": 0}}')
        seed_store(ServeSettings(store=path, map_path=str(home_file)))


def test_a_new_version_is_built_once_however_many_requests_find_it(tmp_path: Path) -> None:
    store = Store.open(str(tmp_path / "store.sqlite3"))
    store.put_map("a", HOME_TEXT, "t")
    built: list[int] = []

    def factory(index: object) -> EchoGate:
        built.append(1)
        time.sleep(0.05)
        return EchoGate(index)  # type: ignore[arg-type]

    homes = Homes(store, factory, refresh_seconds=0.0)
    homes.get("a")
    store.put_map("a", OTHER_TEXT, "another worker")
    threads = [threading.Thread(target=homes.get, args=("a",)) for _ in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert len(built) == 2 and homes.get("a").version == 2
