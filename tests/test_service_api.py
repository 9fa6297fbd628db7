"""The HTTP API through httpx (FastAPI's TestClient), over a recording stand-in for the pipeline
and a real SQLite store.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import anyio
import pytest
from fastapi.responses import JSONResponse
from fastapi.testclient import TestClient
from service_support import AUTH, HOME, OTHER_HOME, TOKEN, EchoGate, make_app, seeded_store

from trustnav.errors import TrustnavError
from trustnav.geometry import Point
from trustnav.map import MapIndex, parse_map
from trustnav.service.app import Limits
from trustnav.service.middleware import BodyLimit
from trustnav.service.schemas import MAX_INSTRUCTION_CHARS


@pytest.fixture
def gates() -> list[EchoGate]:
    return []


@pytest.fixture
def client(gates: list[EchoGate], tmp_path: Path) -> Iterator[TestClient]:
    def factory(index: MapIndex) -> EchoGate:
        gates.append(EchoGate(index))
        return gates[-1]

    limits = Limits(max_request_bytes=4096, max_map_bytes=8192, rate_per_second=0)
    app = make_app(seeded_store(tmp_path / "store.sqlite3"), factory, limits)
    with TestClient(app, raise_server_exceptions=False) as test_client:
        plan(test_client, {"instruction": "warm up"})  # builds the default home's gate
        gates[0].calls.clear()
        yield test_client


def plan(client: TestClient, body: Any) -> Any:
    return client.post("/v1/plan", json=body, headers=AUTH)


@pytest.mark.parametrize(
    "method, path",
    [("post", "/v1/plan"), ("get", "/v1/map"), ("put", "/v1/map")],
)
@pytest.mark.parametrize(
    "headers",
    [
        {},
        {"Authorization": "Bearer wrong-token-0123456789"},
        {"Authorization": f"Basic {TOKEN}"},
        {"Authorization": f"Bearer {TOKEN}x"},
        {"Authorization": f"Bearer {TOKEN[:-1]}"},
    ],
    ids=["none", "wrong", "basic-scheme", "longer", "prefix"],
)
def test_every_v1_route_needs_the_bearer_token(
    client: TestClient, gates: list[EchoGate], method: str, path: str, headers: dict[str, str]
) -> None:
    response = client.request(method, path, json=HOME, headers=headers)
    assert response.status_code == 401
    assert response.headers["www-authenticate"] == "Bearer"
    assert "bearer token" in response.json()["detail"]
    assert gates[0].calls == []
    assert client.get("/v1/map", headers=AUTH).json()["rooms"][0]["id"] == "kitchen"


def test_health_and_page_need_no_token(client: TestClient) -> None:
    assert client.get("/healthz").json() == {"status": "ok"}
    page = client.get("/")
    assert page.status_code == 200
    assert page.headers["content-type"].startswith("text/html")
    assert "/static/app.js" in page.text


def test_plan_passes_instruction_start_and_answers_to_the_pipeline(
    client: TestClient, gates: list[EchoGate]
) -> None:
    response = plan(client, {"instruction": "go home", "start": {"x": 1.5, "y": -2}})
    assert response.status_code == 200
    body = response.json()
    assert {"decision", "plan", "answer", "risk", "candidates"} <= body.keys()
    assert set(body["risk"]) == {
        "ambiguity",
        "hallucination",
        "semantic_conflict",
        "overall",
        "flags",
    }
    assert gates[0].calls == [("go home", Point(1.5, -2.0), ())]
    plan(client, {"instruction": "go home"})
    assert gates[0].calls[-1] == ("go home", None, ())


def test_clarification_dialogue_resolves_with_a_candidate_id(client: TestClient) -> None:
    first = plan(client, {"instruction": "go to the chair"}).json()
    assert first["decision"] == "clarify"
    ids = [c["id"] for c in first["candidates"]]
    assert ids == ["chair_k", "chair_o"]
    second = plan(client, {"instruction": "go to the chair", "answers": [ids[1]]}).json()
    assert second["decision"] == "execute"
    assert second["plan"] == ["chair_o"]


@pytest.mark.parametrize(
    "body, status, where",
    [
        ({}, 422, "instruction: required field is missing"),
        ({"instruction": ""}, 422, "instruction"),
        ({"instruction": "   "}, 422, "instruction: must not be blank"),
        ({"instruction": "x" * (MAX_INSTRUCTION_CHARS + 1)}, 422, "instruction"),
        ({"instruction": 7}, 422, "instruction"),
        ({"instruction": "go", "start": {"x": 1}}, 422, "start.y"),
        ({"instruction": "go", "start": {"x": "1e999", "y": 0}}, 422, "start.x"),
        ({"instruction": "go", "answers": ["a"] * 50}, 422, "answers"),
        ({"instruction": "go", "answers": [""]}, 422, "answers[0]"),
        ({"instruction": "go", "answers": ["  "]}, 422, "answers: an answer must not be blank"),
        ({"instruction": "go", "answers": ["x" * 201]}, 422, "answers[0]"),
        ({"instruction": "go", "start": {"x": 1, "y": False}}, 422, "start.y"),
        ({"instruction": "go", "start": {"x": "1", "y": 2}}, 422, "start.x"),
        ({"instruction": "go", "robot": "r2"}, 422, "robot"),
        (["go"], 422, "request body: must be a JSON object"),
    ],
)
def test_bad_plan_requests_get_a_one_line_4xx_and_reach_no_pipeline(
    client: TestClient, gates: list[EchoGate], body: Any, status: int, where: str
) -> None:
    response = plan(client, body)
    assert response.status_code == status
    detail = response.json()["detail"]
    assert isinstance(detail, str) and "\n" not in detail
    assert where in detail
    assert gates[0].calls == []


def test_malformed_json_and_nan_are_refused(client: TestClient) -> None:
    headers = {**AUTH, "Content-Type": "application/json"}
    broken = client.post("/v1/plan", content=b'{"instruction": "go"', headers=headers)
    assert broken.status_code == 400
    assert broken.json() == {"detail": "request body is not valid JSON"}
    nan = client.post(
        "/v1/plan", content=b'{"instruction": "go", "start": {"x": NaN, "y": 0}}', headers=headers
    )
    assert nan.status_code == 422
    assert "start.x" in nan.json()["detail"]


def test_oversized_bodies_are_refused_declared_or_streamed(client: TestClient) -> None:
    big = b'{"instruction": "' + b"x" * 5000 + b'"}'
    headers = {**AUTH, "Content-Type": "application/json"}
    declared = client.post("/v1/plan", content=big, headers=headers)
    assert declared.status_code == 413
    assert "at most 4096 bytes" in declared.json()["detail"]

    def chunks() -> Iterator[bytes]:  # no Content-Length: sent chunked
        yield big[:3000]
        yield big[3000:]

    streamed = client.post("/v1/plan", content=chunks(), headers=headers)
    assert streamed.status_code == 413
    small_map_limit = client.put("/v1/map", content=b" " * 9000, headers=headers)
    assert small_map_limit.status_code == 413


def test_pipeline_errors_are_json_and_the_server_stays_healthy(client: TestClient) -> None:
    typed = plan(client, {"instruction": "bad"})
    assert typed.status_code == 422
    assert typed.json() == {"detail": "the gate cannot read this"}
    crash = plan(client, {"instruction": "explode"})
    assert crash.status_code == 500
    assert "secret" not in crash.text and "Traceback" not in crash.text
    assert crash.json()["detail"].startswith("internal error")
    assert client.get("/healthz").status_code == 200
    assert plan(client, {"instruction": "go"}).json()["decision"] == "execute"


def test_unknown_routes_and_methods_answer_json(client: TestClient) -> None:
    missing = client.get("/v1/nothing", headers=AUTH)
    assert missing.status_code == 404 and missing.json() == {"detail": "Not Found"}
    wrong = client.delete("/v1/map", headers=AUTH)
    assert wrong.status_code == 405 and "detail" in wrong.json()


def test_get_map_returns_the_map_in_service(client: TestClient) -> None:
    served = client.get("/v1/map", headers=AUTH).json()
    assert parse_map(served) == parse_map(HOME)


def test_put_map_swaps_map_and_pipeline(client: TestClient, gates: list[EchoGate]) -> None:
    response = client.put("/v1/map", json=OTHER_HOME, headers=AUTH)
    assert response.status_code == 200
    assert response.json() == {"home": "default", "map_version": 2, "rooms": 1, "objects": 1}
    assert client.get("/v1/map", headers=AUTH).json()["rooms"][0]["id"] == "garage"
    assert plan(client, {"instruction": "go"}).json()["plan"] == ["bike_g"]
    assert len(gates) == 2 and gates[1].calls and not gates[0].calls


@pytest.mark.parametrize(
    "bad_map, message",
    [
        ({"rooms": []}, "objects: required field is missing"),
        ({"rooms": [{"id": "a", "type": "A", "objects": ["ghost"]}], "objects": []}, "ghost"),
        (
            {"rooms": [], "objects": [{"id": "o", "type": "t", "position": {"x": "1", "y": 2}}]},
            "objects[0].position.x",
        ),
        ([1, 2, 3], "must be a JSON object"),
    ],
)
def test_a_bad_map_leaves_the_old_one_in_service(
    client: TestClient, gates: list[EchoGate], bad_map: Any, message: str
) -> None:
    response = client.put("/v1/map", json=bad_map, headers=AUTH)
    assert response.status_code == 422
    assert message in response.json()["detail"]
    assert client.get("/v1/map", headers=AUTH).json()["rooms"][0]["id"] == "kitchen"
    assert plan(client, {"instruction": "go"}).json()["plan"] == ["chair_k"]
    assert len(gates) == 1


def test_a_pipeline_that_fails_to_build_leaves_the_old_one(tmp_path: Path) -> None:
    def factory(index: MapIndex) -> EchoGate:
        if "garage" in index.rooms:
            raise TrustnavError("cannot build a vocabulary for this map")
        return EchoGate(index)

    store = seeded_store(tmp_path / "store.sqlite3")
    with TestClient(make_app(store, factory)) as test_client:
        response = test_client.put("/v1/map", json=OTHER_HOME, headers=AUTH)
        assert response.status_code == 422
        assert response.json() == {"detail": "cannot build a vocabulary for this map"}
        assert test_client.get("/v1/map", headers=AUTH).json()["rooms"][0]["id"] == "kitchen"
    assert store.latest_version("default") == 1


def test_requests_during_map_swaps_see_one_whole_map(client: TestClient) -> None:
    """Plans racing with PUTs each come from the old map or the new one, never a failure."""
    seen: set[str] = set()
    failures: list[int] = []

    def ask() -> None:
        for _ in range(40):
            response = plan(client, {"instruction": "go"})
            if response.status_code != 200:
                failures.append(response.status_code)
                continue
            seen.update(response.json()["plan"])

    def swap() -> None:
        for i in range(20):
            assert client.put(
                "/v1/map", json=OTHER_HOME if i % 2 == 0 else HOME, headers=AUTH
            ).is_success

    threads = [threading.Thread(target=ask) for _ in range(4)] + [threading.Thread(target=swap)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert failures == []
    assert seen <= {"chair_k", "bike_g"} and seen


def test_without_a_token_the_api_is_open(tmp_path: Path) -> None:
    app = make_app(seeded_store(tmp_path / "store.sqlite3"), EchoGate, open_access=True)
    with TestClient(app) as test_client:
        assert test_client.post("/v1/plan", json={"instruction": "go"}).status_code == 200


def test_page_and_static_files_load_nothing_from_elsewhere(client: TestClient) -> None:
    page = client.get("/")
    policy = page.headers["content-security-policy"]
    assert "default-src 'self'" in policy and "script-src 'self'" in policy
    assert page.headers["x-content-type-options"] == "nosniff"
    for asset in ("/", "/static/app.js", "/static/style.css"):
        text = client.get(asset).text
        urls = set(re.findall(r"https?://[^\s\"'`)]+", text))
        urls |= set(re.findall(r"[\"'(]//[\w-]+\.[\w.-]+", text))  # protocol-relative
        assert urls <= {"http://www.w3.org/2000/svg"}, (asset, urls)


def test_docs_are_served_offline_and_describe_the_bearer_scheme(client: TestClient) -> None:
    docs = client.get("/docs")
    assert docs.status_code == 200
    assert "cdn" not in docs.text.lower()
    spec = client.get("/openapi.json").json()
    assert spec["components"]["securitySchemes"]["HTTPBearer"]["scheme"] == "bearer"
    assert {"/v1/plan", "/v1/map", "/healthz"} <= spec["paths"].keys()
    assert set(spec["paths"]["/v1/map"]) == {"get", "put"}


def test_a_body_that_trickles_in_too_slowly_gets_408() -> None:
    """Checked at the ASGI level: the test client always sends a whole body at once."""
    reached: list[bytes] = []

    async def app(scope: Any, receive: Any, send: Any) -> None:
        reached.append((await receive())["body"])
        await JSONResponse({"ok": True})(scope, receive, send)

    async def exchange(delays: list[float]) -> list[Any]:
        pending = list(delays)

        async def receive() -> dict[str, Any]:
            await anyio.sleep(pending.pop(0))
            return {"type": "http.request", "body": b"ab", "more_body": bool(pending)}

        sent: list[Any] = []

        async def send(message: Any) -> None:
            sent.append(message)

        scope = {"type": "http", "path": "/v1/plan", "headers": [], "method": "POST"}
        await BodyLimit(app, lambda path: 100, read_timeout=0.2)(scope, receive, send)
        return sent

    slow = anyio.run(exchange, [0.0, 0.15, 0.15])
    assert slow[0]["status"] == 408 and b"within 0.2 s" in slow[1]["body"]
    assert reached == []
    quick = anyio.run(exchange, [0.0, 0.01, 0.01])
    assert quick[0]["status"] == 200
    assert reached == [b"ababab"]
