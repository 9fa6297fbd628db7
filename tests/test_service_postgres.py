"""The store on a real PostgreSQL server (Debian's package), started by the test on loopback:
the store checks, ``serve --workers 2``, and two replicas sharing maps and the audit trail.

Skipped only where PostgreSQL's server programs or the psycopg driver are not installed
(``.ci/run`` installs both).
"""

from __future__ import annotations

import glob
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from test_service_fleet import SMALL, stop
from test_service_live import start_server
from test_service_store import STORE_CHECKS

from trustnav.service.store import Store

psycopg = pytest.importorskip("psycopg", reason="psycopg is not installed (pip install psycopg)")


def server_programs() -> Path | None:
    found = shutil.which("initdb")
    if found:
        return Path(found).resolve().parent
    versions = sorted(glob.glob("/usr/lib/postgresql/*/bin/initdb"))
    return Path(versions[-1]).parent if versions else None


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.fixture(scope="module")
def postgres() -> Iterator[str]:
    """A throw-away cluster on 127.0.0.1; yields the admin URL (trust auth, loopback only)."""
    programs = server_programs()
    if programs is None:
        pytest.skip("PostgreSQL is not installed (apt-get install postgresql)")
    user = None
    if os.geteuid() == 0:  # initdb refuses root: run the server as Debian's postgres user
        try:
            user = pwd.getpwnam("postgres")
        except KeyError:
            pytest.skip("running as root and there is no 'postgres' user to run the server")
    workdir = Path(tempfile.mkdtemp(prefix="trustnav-pg-"))
    if user is not None:
        os.chown(workdir, user.pw_uid, user.pw_gid)
    data = workdir / "data"
    run_as = {"user": user.pw_uid, "group": user.pw_gid} if user else {}
    subprocess.run(
        [str(programs / "initdb"), "-D", str(data), "-U", "trustnav", "--auth=trust", "-E", "UTF8"],
        check=True,
        capture_output=True,
        timeout=120,
        **run_as,  # type: ignore[arg-type]
    )
    port = free_port()
    log = (workdir / "server.log").open("wb")
    process = subprocess.Popen(
        [
            str(programs / "postgres"),
            "-D",
            str(data),
            "-h",
            "127.0.0.1",
            "-p",
            str(port),
            "-k",
            str(workdir),
            "-c",
            "fsync=on",
            "-c",
            "max_connections=200",
        ],
        stdout=log,
        stderr=subprocess.STDOUT,
        **run_as,  # type: ignore[arg-type]
    )
    url = f"postgresql://trustnav@127.0.0.1:{port}/postgres"
    deadline = time.monotonic() + 30
    while True:
        try:
            psycopg.connect(
                url.replace("postgresql://", "postgresql://", 1), connect_timeout=1
            ).close()
            break
        except psycopg.OperationalError:
            if process.poll() is not None or time.monotonic() > deadline:
                process.kill()
                pytest.fail(f"PostgreSQL did not start: {(workdir / 'server.log').read_text()}")
            time.sleep(0.2)
    try:
        yield url
    finally:
        process.terminate()
        process.wait(timeout=30)
        shutil.rmtree(workdir, ignore_errors=True)


@pytest.fixture
def database(postgres: str, request: pytest.FixtureRequest) -> str:
    """A fresh database per test, so that tests do not see each other's rows."""
    name = "t_" + "".join(c if c.isalnum() else "_" for c in request.node.name)[:50].lower()
    with psycopg.connect(postgres, autocommit=True) as admin:
        admin.execute(f'DROP DATABASE IF EXISTS "{name}"')
        admin.execute(f'CREATE DATABASE "{name}"')
    return postgres.rsplit("/", 1)[0] + "/" + name


def own_dir(tmp_path: Path, name: str) -> Path:
    """A directory per server, for its token file and log."""
    path = tmp_path / name
    path.mkdir()
    return path


@pytest.mark.parametrize("check", STORE_CHECKS, ids=lambda c: c.__name__)
def test_postgresql_store(database: str, check: Callable[[Store], None]) -> None:
    store = Store.open(database)
    assert store.kind == "postgresql"
    try:
        check(store)
    finally:
        store.close()


def test_two_replicas_and_two_workers_share_maps_and_audit(database: str, tmp_path: Path) -> None:
    first = start_server(
        own_dir(tmp_path, "a"),
        "--store",
        database,
        "--workers",
        "2",
    )
    second = start_server(own_dir(tmp_path, "b"), "--store", database)
    try:
        with first.client() as one, second.client() as two:
            assert one.put("/v1/homes/cabin/map", json=SMALL).json()["map_version"] == 1
            assert two.get("/v1/homes/cabin/map").json()["rooms"][0]["id"] == "hall"
            sofa = two.post("/v1/homes/cabin/plan", json={"instruction": "go to the sofa"}).json()
            assert (sofa["plan"], sofa["map_version"]) == (["sofa_1"], 1)
            assert two.put("/v1/homes/cabin/map", json=SMALL).json()["map_version"] == 2
            time.sleep(1.2)  # the refresh bound
            for _ in range(6):  # new connections reach both of the first replica's workers
                with first.client() as fresh:
                    reply = fresh.post(
                        "/v1/homes/cabin/plan", json={"instruction": "go to the sofa"}
                    )
                    assert reply.json()["map_version"] == 2
            rows = one.get("/v1/decisions?home=cabin").json()["decisions"]
            assert [r["map_version"] for r in rows] == [1, 2, 2, 2, 2, 2, 2]
            assert {h["home"] for h in two.get("/v1/homes").json()["homes"]} == {"cabin", "default"}
    finally:
        stop(first)
        stop(second)
    restarted = start_server(own_dir(tmp_path, "c"), "--store", database)
    try:
        with restarted.client() as client:
            assert client.get("/v1/homes/cabin/map").headers["x-map-version"] == "2"
            assert len(client.get("/v1/decisions").json()["decisions"]) == 7
    finally:
        stop(restarted)
