"""``trustnav serve`` as a fleet service, for real on loopback: restarts, slow and bad clients,
a 50,000-object map, stale answers, NaN maps and several workers over one SQLite store."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
import pytest
from test_service_live import TOKEN, Server, start_server

SMALL = {
    "rooms": [{"id": "hall", "type": "Hall", "objects": ["lamp_1", "lamp_2", "sofa_1"]}],
    "objects": [
        {"id": "lamp_1", "type": "lamp", "position": {"x": 1.0, "y": 1.0}},
        {"id": "lamp_2", "type": "lamp", "position": {"x": 4.0, "y": 1.0}},
        {"id": "sofa_1", "type": "sofa", "position": {"x": 2.0, "y": 3.0}},
    ],
}


def stop(server: Server) -> None:
    server.process.terminate()
    server.process.wait(timeout=20)


@pytest.fixture
def served(tmp_path: Path) -> Iterator[Server]:
    running = start_server(tmp_path, "--header-timeout", "2")
    yield running
    stop(running)


def port_of(server: Server) -> int:
    return int(server.url.rsplit(":", 1)[1])


def test_a_restart_serves_the_same_maps_and_keeps_the_audit(tmp_path: Path) -> None:
    store = tmp_path / "fleet.sqlite3"
    first = start_server(tmp_path, "--store", str(store))
    try:
        with first.client() as client:
            assert client.put("/v1/homes/cabin/map", json=SMALL).json()["map_version"] == 1
            sofa = client.post("/v1/homes/cabin/plan", json={"instruction": "go to the sofa"})
            assert sofa.json()["plan"] == ["sofa_1"]
            chair = client.post("/v1/plan", json={"instruction": "Go to the chair"}).json()
            before_homes = client.get("/v1/homes").json()
            before_maps = {
                h["home"]: client.get(f"/v1/homes/{h['home']}/map").content
                for h in before_homes["homes"]
            }
    finally:
        stop(first)
    again = start_server(tmp_path, "--store", str(store))
    try:
        with again.client() as client:
            assert client.get("/v1/homes").json() == before_homes
            for home, content in before_maps.items():
                assert client.get(f"/v1/homes/{home}/map").content == content
            rows = client.get("/v1/decisions").json()["decisions"]
            assert [(r["home"], r["instruction"], r["decision"]) for r in rows] == [
                ("cabin", "go to the sofa", "execute"),
                ("default", "Go to the chair", chair["decision"]),
            ]
            assert client.post(
                "/v1/homes/cabin/plan", json={"instruction": "go to the sofa"}
            ).json()["plan"] == ["sofa_1"]
    finally:
        stop(again)
    audit = subprocess.run(
        [
            sys.executable,
            "-c",
            "from trustnav.cli import app; app()",
            "audit",
            "--store",
            str(store),
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    homes = [json.loads(line)["home"] for line in audit.stdout.splitlines()]
    assert homes == ["cabin", "default", "cabin"]  # the two before the restart, one after


def test_slow_header_clients_do_not_stall_the_service(served: Server) -> None:
    """260 connections that each send one header line every 0.5 s: normal requests go on."""
    slow: list[socket.socket] = []
    for _ in range(260):
        connection = socket.create_connection(("127.0.0.1", port_of(served)), timeout=5)
        connection.sendall(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\n")
        connection.setblocking(False)
        slow.append(connection)
    answers: list[int] = []
    stop_trickle = threading.Event()

    def trickle() -> None:
        for _ in range(12):  # bounded: 6 s at most
            if stop_trickle.wait(0.5):
                return
            for connection in slow:
                try:
                    connection.send(b"X-Slow: 1\r\n")
                except OSError:
                    pass

    trickler = threading.Thread(target=trickle)
    trickler.start()
    try:
        with served.client() as client:
            for _ in range(10):
                began = time.monotonic()
                response = client.post("/v1/plan", json={"instruction": "Go to the sofa"})
                answers.append(response.status_code)
                assert time.monotonic() - began < 5
                time.sleep(0.2)
        time.sleep(2.5)  # past the 2 s header deadline
        closed, timed_out = 0, 0
        for connection in slow:
            connection.setblocking(True)
            connection.settimeout(3)
            try:
                data = connection.recv(4096)
            except OSError:
                data = b""
            closed += 1
            if data.startswith(b"HTTP/1.1 408"):
                timed_out += 1
                assert json.loads(data.split(b"\r\n\r\n", 1)[1])["detail"].startswith(
                    "request headers not received within 2 s"
                )
    finally:
        stop_trickle.set()
        trickler.join()
        for connection in slow:
            connection.close()
    assert answers == [200] * 10
    assert closed == 260 and timed_out >= 250
    with served.client() as client:
        assert client.get("/healthz").status_code == 200


def test_the_servers_own_errors_are_one_json_line(tmp_path: Path) -> None:
    capped = start_server(tmp_path, "--max-connections", "20", "--header-timeout", "2")
    try:
        with socket.create_connection(("127.0.0.1", port_of(capped))) as raw:
            raw.sendall(b"GET /healthz HTTP/1.1\r\nno colon in this header\r\n\r\n")
            reply = raw.recv(4096)
        assert reply.startswith(b"HTTP/1.1 400")
        assert b"application/json" in reply
        assert "detail" in json.loads(reply.split(b"\r\n\r\n", 1)[1])
        held = [socket.create_connection(("127.0.0.1", port_of(capped))) for _ in range(25)]
        try:
            time.sleep(0.3)
            refused = []
            for connection in held[20:]:
                connection.settimeout(2)
                refused.append(connection.recv(4096))
            assert all(r.startswith(b"HTTP/1.1 503") for r in refused)
            assert json.loads(refused[0].split(b"\r\n\r\n", 1)[1])["detail"].startswith(
                "too many open connections"
            )
        finally:
            for connection in held:
                connection.close()
        time.sleep(0.3)
        with capped.client() as client:
            assert (
                client.post("/v1/plan", json={"instruction": "Go to the sofa"}).status_code == 200
            )
    finally:
        stop(capped)


def big_map(path: Path) -> None:
    types = ["lamp", "chair", "table", "book", "plant", "cup", "box", "shelf", "rug", "vase"]
    rooms: list[dict[str, Any]] = [
        {"id": f"room_{r}", "type": "Room", "objects": []} for r in range(50)
    ]
    objects = []
    for i in range(50_000):
        object_id = f"{types[i % 10]}_{i}"
        position = {"x": (i * 37) % 1000 / 10, "y": (i * 91) % 1000 / 10}
        objects.append({"id": object_id, "type": types[i % 10], "position": position})
        rooms[i % 50]["objects"].append(object_id)
    path.write_text(json.dumps({"rooms": rooms, "objects": objects}), encoding="utf-8")


def test_all_the_lamps_of_a_50k_object_map_is_bounded(tmp_path: Path) -> None:
    big_map(tmp_path / "big.json")
    server = start_server(
        tmp_path, "--map", str(tmp_path / "big.json"), "--grounding-seconds", "1.5"
    )
    try:
        with server.client() as client, ThreadPoolExecutor(max_workers=4) as pool:
            began = time.monotonic()
            lamps = list(
                pool.map(
                    lambda _: client.post("/v1/plan", json={"instruction": "visit all the lamps"}),
                    range(4),
                )
            )
            assert time.monotonic() - began < 15
            assert [r.status_code for r in lamps] == [422] * 4
            assert "longer than 1.5 s" in lamps[0].json()["detail"]
            assert client.get("/readyz").status_code == 200
            one = client.post("/v1/plan", json={"instruction": "go to lamp_10"})
            assert one.status_code == 200
    finally:
        stop(server)
    capped = start_server(tmp_path, "--max-stops", "1", "--store", str(tmp_path / "s2.sqlite3"))
    try:
        with capped.client() as client:
            two = client.post("/v1/plan", json={"instruction": "Go to the sofa, then the fridge"})
            assert two.status_code == 200
            assert two.json()["decision"] == "reject" and "at most 1" in two.json()["answer"]
    finally:
        stop(capped)


def test_stale_answers_and_nan_maps_live(served: Server) -> None:
    with served.client() as robot, served.client() as admin:
        first = robot.post("/v1/plan", json={"instruction": "Go to the chair"}).json()
        assert first["decision"] == "clarify"
        chosen = first["candidates"][0]["id"]
        original = admin.get("/v1/map").content
        assert admin.put("/v1/map", json=SMALL).status_code == 200
        stale = robot.post(
            "/v1/plan",
            json={
                "instruction": "Go to the chair",
                "answers": [chosen],
                "map_version": first["map_version"],
            },
        )
        assert stale.status_code == 409 and "send the instruction again" in stale.json()["detail"]
        nan = admin.put(
            "/v1/map",
            content=b'{"rooms": [{"id": "h", "type": "H", "objects": [], "polygon": [[NaN, 0]]}],'
            b' "objects": []}',
            headers={"Content-Type": "application/json"},
        )
        assert nan.status_code == 422 and "rooms[0].polygon[0][0]" in nan.json()["detail"]
        assert admin.get("/v1/map").status_code == 200
        assert (
            admin.put(
                "/v1/map", content=original, headers={"Content-Type": "application/json"}
            ).status_code
            == 200
        )
        assert (
            robot.post("/v1/plan", json={"instruction": "Go to the sofa"}).json()["decision"]
            == "execute"
        )


def test_two_workers_share_one_store(tmp_path: Path) -> None:
    """A PUT through one worker is served by every worker within the refresh bound (1 s)."""
    server = start_server(tmp_path, "--workers", "2")
    try:
        children = Path(f"/proc/{server.process.pid}/task/{server.process.pid}/children")
        if children.exists():
            assert len(children.read_text().split()) >= 2  # the workers and spawn's tracker

        def versions(home: str, n: int) -> set[int]:
            found: set[int] = set()
            for _ in range(n):  # a new connection each time, so both workers answer
                with server.client() as fresh:
                    reply = fresh.post(
                        f"/v1/homes/{home}/plan", json={"instruction": "go to the sofa"}
                    )
                    assert reply.status_code == 200
                    found.add(reply.json()["map_version"])
            return found

        with server.client() as admin:
            assert admin.put("/v1/homes/shared/map", json=SMALL).json()["map_version"] == 1
            assert versions("shared", 20) == {1}  # both workers now hold version 1
            assert admin.put("/v1/homes/shared/map", json=SMALL).json()["map_version"] == 2
        time.sleep(1.2)
        assert versions("shared", 20) == {2}
    finally:
        stop(server)


def test_the_live_log_is_json_lines_without_tokens(tmp_path: Path) -> None:
    server = start_server(tmp_path, "--log-level", "info")
    try:
        with server.client() as client:
            client.post("/v1/plan", json={"instruction": "Go to the sofa"})
            client.put("/v1/homes/cabin/map", json=SMALL)
        with server.client(token="wrong-token-abcdefghij0123") as stranger:
            stranger.get("/v1/map")
    finally:
        stop(server)
    text = (tmp_path / "server.log").read_text(encoding="utf-8")
    lines = [json.loads(line) for line in text.splitlines() if line.strip()]
    requests = [
        (r["route"], r["status"], r["token_name"]) for r in lines if r["message"] == "request"
    ]
    assert ("/v1/plan", 200, "env") in requests
    assert ("/v1/homes/cabin/map", 200, "env") in requests
    assert ("/v1/map", 401, None) in requests
    assert any(r["message"] == "map replaced" and r["home"] == "cabin" for r in lines)
    assert any(r["message"] == "worker ready" for r in lines)
    assert TOKEN not in text and "wrong-token" not in text


def test_a_forged_forwarded_for_does_not_escape_the_auth_throttle(served: Server) -> None:
    codes = []
    with httpx.Client(base_url=served.url, timeout=10) as stranger:
        for i in range(12):
            headers = {
                "Authorization": "Bearer guess-0123456789abcdef",
                "X-Forwarded-For": f"10.0.0.{i}",
            }
            codes.append(stranger.get("/v1/map", headers=headers).status_code)
    assert codes[:10] == [401] * 10 and codes[10:] == [429, 429]
