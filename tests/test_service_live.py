"""``trustnav serve`` for real: a uvicorn process on loopback, the RA-SGF pipeline, httpx as the
client. The web page's browser tests are in test_page_browser.py.
"""

from __future__ import annotations

import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest

from trustnav import open_map
from trustnav.assembly import build_ra_sgf
from trustnav.data import bundled_dataset_path, bundled_map_path
from trustnav.errors import DatasetError, MapError
from trustnav.jsonio import read_json

TOKEN = "live-test-token-9f8e7d6c5b4a"


@dataclass
class Server:
    url: str
    process: subprocess.Popen[bytes]

    def client(self, token: str | None = TOKEN) -> httpx.Client:
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        return httpx.Client(base_url=self.url, headers=headers, timeout=30)


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def start_server(tmp: Path, *extra: str) -> Server:
    """``trustnav serve`` on a free loopback port, with the test token unless ``extra`` says."""
    token_file = tmp / "token"
    token_file.write_text(TOKEN, encoding="utf-8")
    port = free_port()
    auth = list(extra) if "--insecure-local" in extra else ["--token-file", str(token_file), *extra]
    command = [
        sys.executable, "-c", "from trustnav.cli import app; app()", "serve",
        "--port", str(port), "--log-level", "warning", *auth,
    ]
    log = (tmp / "server.log").open("wb")
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"server exited: {(tmp / 'server.log').read_text()}")
        try:
            if httpx.get(f"{url}/healthz", timeout=1).status_code == 200:
                return Server(url, process)
        except httpx.TransportError:
            time.sleep(0.1)
    process.kill()
    raise RuntimeError("server did not answer /healthz within 30 s")


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    running = start_server(tmp_path_factory.mktemp("serve"))
    yield running
    running.process.terminate()
    running.process.wait(timeout=10)


@pytest.fixture(scope="module")
def home() -> dict[str, Any]:
    data = read_json(bundled_map_path(), MapError, what="map")
    assert isinstance(data, dict)
    return data


def room_of(home: dict[str, Any], object_id: str) -> str:
    return next(r["id"] for r in home["rooms"] if object_id in r["objects"])


def type_of(home: dict[str, Any], object_id: str) -> str:
    return next(o["type"] for o in home["objects"] if o["id"] == object_id)


def test_live_api_needs_the_token(server: Server) -> None:
    with server.client(token=None) as anonymous:
        assert anonymous.get("/healthz").json() == {"status": "ok"}
        refused = anonymous.post("/v1/plan", json={"instruction": "Go to the sofa"})
        assert refused.status_code == 401
    with server.client(token="x" * len(TOKEN)) as wrong:
        assert wrong.get("/v1/map").status_code == 401


def test_insecure_local_serves_without_a_token_on_loopback(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("TRUSTNAV_API_TOKEN", raising=False)
    local = start_server(tmp_path, "--insecure-local")
    try:
        with local.client(token=None) as anonymous:
            response = anonymous.post("/v1/plan", json={"instruction": "Go to the sofa"})
            assert response.status_code == 200 and response.json()["decision"] == "execute"
    finally:
        local.process.terminate()
        local.process.wait(timeout=10)


def test_live_clarification_dialogue(server: Server, home: dict[str, Any]) -> None:
    with server.client() as client:
        first = client.post("/v1/plan", json={"instruction": "Go to the chair"}).json()
        assert first["decision"] == "clarify"
        chairs = [c["id"] for c in first["candidates"]]
        assert len(chairs) >= 2 and {type_of(home, c) for c in chairs} == {"chair"}

        chosen = chairs[-1]
        by_id = client.post(
            "/v1/plan", json={"instruction": "Go to the chair", "answers": [chosen]}
        ).json()
        assert (by_id["decision"], by_id["plan"]) == ("execute", [chosen])

        office_chairs = [c for c in chairs if room_of(home, c) == "office"]
        assert len(office_chairs) == 1
        in_words = client.post(
            "/v1/plan", json={"instruction": "Go to the chair", "answers": ["the one in the office"]}
        ).json()
        assert (in_words["decision"], in_words["plan"]) == ("execute", office_chairs)


def test_live_reject_and_start(server: Server) -> None:
    with server.client() as client:
        piano = client.post("/v1/plan", json={"instruction": "Go to the piano"}).json()
        assert piano["decision"] == "reject" and piano["plan"] == []
        assert "piano" in piano["answer"]
        for start in ({"x": 0.0, "y": 0.0}, {"x": 12.0, "y": 10.0}):
            nearest = client.post(
                "/v1/plan", json={"instruction": "Go to the nearest chair", "start": start}
            ).json()
            assert nearest["decision"] == "execute" and len(nearest["plan"]) == 1
        origin_pick = client.post(
            "/v1/plan", json={"instruction": "Go to the nearest chair", "start": {"x": 0, "y": 0}}
        ).json()["plan"]
        far_pick = client.post(
            "/v1/plan", json={"instruction": "Go to the nearest chair", "start": {"x": 12, "y": 10}}
        ).json()["plan"]
        assert origin_pick != far_pick


def test_concurrent_requests_get_the_same_answers_as_one_at_a_time(server: Server) -> None:
    """The pipeline is shared by the server's threads: under load every answer must still be
    exactly what a lone in-process pipeline gives for that instruction."""
    dataset = read_json(bundled_dataset_path(), DatasetError, what="dataset")
    queries = [entry["query"] for entry in dataset["dataset"]]
    alone = build_ra_sgf(open_map())
    expected = {q: alone.handle(q).contract() for q in queries}
    with server.client() as client, ThreadPoolExecutor(max_workers=16) as pool:
        def ask(query: str) -> tuple[str, Any]:
            return query, client.post("/v1/plan", json={"instruction": query}).json()

        served = list(pool.map(ask, queries * 2))
    mismatches = [q for q, body in served if {k: body[k] for k in expected[q]} != expected[q]]
    assert mismatches == []


def test_live_map_swap_and_bad_input(server: Server, home: dict[str, Any]) -> None:
    garage = {
        "rooms": [{"id": "garage", "type": "Garage", "objects": ["bike_g_1", "bike_g_2"]}],
        "objects": [
            {"id": "bike_g_1", "type": "bike", "position": {"x": 1.0, "y": 1.0},
             "properties": [{"name": "color", "value": "red"}]},
            {"id": "bike_g_2", "type": "bike", "position": {"x": 3.0, "y": 1.0},
             "properties": [{"name": "color", "value": "green"}]},
        ],
    }
    with server.client() as client:
        try:
            assert client.put("/v1/map", json=garage).json() == {"rooms": 1, "objects": 2}
            green = client.post("/v1/plan", json={"instruction": "go to the green bike"}).json()
            assert (green["decision"], green["plan"]) == ("execute", ["bike_g_2"])
            sofa = client.post("/v1/plan", json={"instruction": "go to the sofa"}).json()
            assert sofa["decision"] == "reject"

            broken = dict(garage, rooms=[{"id": "garage", "type": "Garage", "objects": ["car"]}])
            assert client.put("/v1/map", json=broken).status_code == 422
            assert client.get("/v1/map").json()["rooms"][0]["id"] == "garage"
        finally:
            assert client.put("/v1/map", json=home).status_code == 200

        for raw in (b"{not json", b'{"instruction": ' + b'"x' * 40000 + b'"}', b"\xff\xfe"):
            response = client.post(
                "/v1/plan", content=raw, headers={"Content-Type": "application/json"}
            )
            assert 400 <= response.status_code < 500
            assert isinstance(response.json()["detail"], str)
        with socket.create_connection(("127.0.0.1", int(server.url.rsplit(":", 1)[1]))) as raw_socket:
            raw_socket.sendall(b"NONSENSE /v1/plan HTTP/9.9\r\n\r\n")
            raw_socket.recv(1024)
        assert client.get("/healthz").status_code == 200
        assert client.post("/v1/plan", json={"instruction": "go to the sofa"}).json()["decision"] == "execute"
