"""Many homes, map versions, stale answers, bad maps and starts, limits, roles, the audit trail:
the API through FastAPI's TestClient over a real SQLite store and the stand-in gate.
"""

from __future__ import annotations

import json
import logging
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from service_support import (
    AUTH,
    HOME,
    OPERATOR,
    OPERATOR_TOKEN,
    OTHER_HOME,
    TOKEN,
    EchoGate,
    make_app,
    seeded_store,
)

from trustnav.service.app import Limits
from trustnav.service.store import Store


@pytest.fixture
def store(tmp_path: Path) -> Store:
    return seeded_store(tmp_path / "store.sqlite3", {"default": HOME, "garage": OTHER_HOME})


def client_for(store: Store, **limits: Any) -> TestClient:
    settings = {"rate_per_second": 0.0, **limits}
    return TestClient(make_app(store, EchoGate, Limits(**settings)), raise_server_exceptions=False)


@pytest.fixture
def client(store: Store) -> Iterator[TestClient]:
    with client_for(store) as test_client:
        yield test_client


def test_each_home_has_its_own_map_and_versions(client: TestClient) -> None:
    homes = client.get("/v1/homes", headers=AUTH).json()["homes"]
    assert [(h["home"], h["map_version"]) for h in homes] == [("default", 1), ("garage", 1)]
    garage = client.post("/v1/homes/garage/plan", json={"instruction": "go"}, headers=AUTH).json()
    assert (garage["plan"], garage["home"], garage["map_version"]) == (["bike_g"], "garage", 1)
    default = client.post("/v1/plan", json={"instruction": "go"}, headers=AUTH).json()
    assert (default["plan"], default["home"]) == (["chair_k"], "default")

    put = client.put("/v1/homes/garage/map", json=HOME, headers=AUTH).json()
    assert (put["home"], put["map_version"]) == ("garage", 2)
    assert client.get("/v1/homes/garage/map", headers=AUTH).headers["x-map-version"] == "2"
    assert client.get("/v1/map", headers=AUTH).json()["rooms"][0]["id"] == "kitchen"
    again = client.post("/v1/homes/garage/plan", json={"instruction": "go"}, headers=AUTH).json()
    assert (again["plan"], again["map_version"]) == (["chair_k"], 2)


def test_unknown_and_malformed_homes(client: TestClient) -> None:
    missing = client.post("/v1/homes/attic/plan", json={"instruction": "go"}, headers=AUTH)
    assert missing.status_code == 404 and "PUT one first" in missing.json()["detail"]
    assert client.get("/v1/homes/attic/map", headers=AUTH).status_code == 404
    bad = client.get("/v1/homes/..%2Fetc/map", headers=AUTH)
    assert bad.status_code in (404, 422) and "detail" in bad.json()
    new = client.put("/v1/homes/attic/map", json=OTHER_HOME, headers=AUTH)
    assert new.status_code == 200 and new.json()["map_version"] == 1


def test_answers_to_an_older_map_version_get_409(client: TestClient) -> None:
    first = client.post("/v1/plan", json={"instruction": "go to the chair"}, headers=AUTH).json()
    assert first["decision"] == "clarify" and first["map_version"] == 1
    assert client.put("/v1/map", json=OTHER_HOME, headers=AUTH).json()["map_version"] == 2
    stale = client.post(
        "/v1/plan",
        json={"instruction": "go to the chair", "answers": ["chair_o"], "map_version": 1},
        headers=AUTH,
    )
    assert stale.status_code == 409
    detail = stale.json()["detail"]
    assert "map version 1" in detail and "now version 2" in detail and "\n" not in detail
    fresh = client.post(
        "/v1/plan",
        json={"instruction": "go", "answers": ["bike_g"], "map_version": 2},
        headers=AUTH,
    )
    assert fresh.status_code == 200 and fresh.json()["plan"] == ["bike_g"]
    assert client.get("/healthz").status_code == 200


def test_a_map_version_the_store_does_not_have_is_409(client: TestClient) -> None:
    ahead = client.post(
        "/v1/plan",
        json={"instruction": "go", "answers": ["chair_k"], "map_version": 9},
        headers=AUTH,
    )
    assert ahead.status_code == 409


@pytest.mark.parametrize(
    "raw, where",
    [
        (
            b'{"rooms": [{"id": "k", "type": "K", "objects": [], "polygon": [[0, 0], [NaN, 1]]}],'
            b' "objects": []}',
            "rooms[0].polygon[1][0]",
        ),
        (b'{"rooms": [], "objects": [], "extra": {"scale": Infinity}}', "extra.scale"),
        (
            b'{"rooms": [], "objects": [{"id": "o", "type": "t", "position": {"x": -Infinity,'
            b' "y": 0}}]}',
            "objects[0].position.x",
        ),
    ],
)
def test_non_finite_numbers_anywhere_are_422_and_get_still_works(
    client: TestClient, raw: bytes, where: str
) -> None:
    headers = {**AUTH, "Content-Type": "application/json"}
    response = client.put("/v1/map", content=raw, headers=headers)
    assert response.status_code == 422
    assert response.json()["detail"].startswith(f"{where}: must be a finite number")
    served = client.get("/v1/map", headers=AUTH)
    assert served.status_code == 200 and served.json()["rooms"][0]["id"] == "kitchen"


def test_the_map_read_back_is_accepted_by_put_without_growing(store: Store) -> None:
    written = json.dumps({**HOME, "note": "caf\u00e9 \u2615", "scale": 1e5})
    limit = len(written.encode())
    with client_for(store, max_map_bytes=limit) as client:
        assert client.put(
            "/v1/map", content=written, headers={**AUTH, "Content-Type": "application/json"}
        ).is_success
        for _ in range(3):
            served = client.get("/v1/map", headers=AUTH)
            assert len(served.content) <= limit
            again = client.put(
                "/v1/map",
                content=served.content,
                headers={**AUTH, "Content-Type": "application/json"},
            )
            assert again.status_code == 200
            assert client.get("/v1/map", headers=AUTH).content == served.content


@pytest.mark.parametrize("start", [{"x": -1e6, "y": -1e6}, {"x": 1e308, "y": 0}, {"x": 0, "y": 60}])
def test_a_start_outside_the_map_is_422(client: TestClient, start: dict[str, float]) -> None:
    response = client.post("/v1/plan", json={"instruction": "go", "start": start}, headers=AUTH)
    assert response.status_code == 422
    assert response.json()["detail"].startswith("start: (")
    assert "outside the map" in response.json()["detail"]
    inside = client.post(
        "/v1/plan", json={"instruction": "go", "start": {"x": -4, "y": 7.5}}, headers=AUTH
    )
    assert inside.status_code == 200  # within the 5 m margin


def test_a_plan_over_the_stop_cap_is_rejected_with_the_reason(store: Store) -> None:
    with client_for(store, max_stops=2) as client:
        over = client.post("/v1/plan", json={"instruction": "every"}, headers=AUTH).json()
        assert (over["decision"], over["plan"]) == ("reject", [])
        assert "3 stops" in over["answer"] and "at most 2" in over["answer"]
        assert over["explanation"]["overridden"].startswith("plan refused: 3 stops")
        rows = client.get("/v1/decisions", headers=AUTH).json()["decisions"]
        assert rows[-1]["decision"] == "reject"


def test_grounding_past_its_budget_is_stopped_and_the_thread_freed(store: Store) -> None:
    with client_for(store, grounding_seconds=0.3, pipeline_threads=1) as client:
        began = time.monotonic()
        spun = client.post("/v1/plan", json={"instruction": "spin"}, headers=AUTH)
        assert spun.status_code == 422
        assert "longer than 0.3 s" in spun.json()["detail"]
        assert time.monotonic() - began < 5
        after = client.post("/v1/plan", json={"instruction": "go"}, headers=AUTH)
        assert after.status_code == 200  # the one pipeline thread is free again
        assert client.get("/readyz").status_code == 200


def test_readyz_says_not_ready_while_the_pool_is_saturated(store: Store) -> None:
    with client_for(store, grounding_seconds=1.5, pipeline_threads=1) as client:
        assert client.get("/readyz").json()["status"] == "ready"
        spinners = [
            threading.Thread(
                target=client.post,
                args=("/v1/plan",),
                kwargs={"json": {"instruction": "spin"}, "headers": AUTH},
            )
            for _ in range(2)
        ]
        for thread in spinners:
            thread.start()
        deadline = time.monotonic() + 1.0
        seen = 200
        while time.monotonic() < deadline and seen == 200:
            seen = client.get("/readyz").status_code
            time.sleep(0.02)
        assert seen == 503
        for thread in spinners:
            thread.join()
        assert client.get("/readyz").status_code == 200


def test_version_head_and_cors(store: Store) -> None:
    with client_for(store, cors_origins=("https://ops.example",)) as client:
        info = client.get("/v1/version", headers=AUTH).json()
        assert info["api"] == "1" and info["store"] == "sqlite" and info["planner"] == "ra-sgf"
        assert client.get("/v1/version").status_code == 401
        for path in ("/healthz", "/", "/readyz"):
            head = client.head(path)
            assert head.status_code == 200 and head.content == b""
        preflight = {
            "Origin": "https://ops.example",
            "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "authorization,content-type",
        }
        allowed = client.options("/v1/plan", headers=preflight)
        assert allowed.headers["access-control-allow-origin"] == "https://ops.example"
        other = client.options("/v1/plan", headers={**preflight, "Origin": "https://evil.example"})
        assert "access-control-allow-origin" not in other.headers
        assert other.status_code == 400 and other.json() == {"detail": "Disallowed CORS origin"}
    with client_for(store) as plain:
        response = plain.get("/healthz", headers={"Origin": "https://ops.example"})
        assert "access-control-allow-origin" not in response.headers


def test_roles_operator_plans_and_reads_admin_also_writes_and_audits(client: TestClient) -> None:
    assert client.post("/v1/plan", json={"instruction": "go"}, headers=OPERATOR).status_code == 200
    assert client.get("/v1/map", headers=OPERATOR).status_code == 200
    assert client.get("/v1/homes", headers=OPERATOR).status_code == 200
    for method, path in (("put", "/v1/map"), ("put", "/v1/homes/x/map"), ("get", "/v1/decisions")):
        refused = client.request(method, path, json=HOME, headers=OPERATOR)
        assert refused.status_code == 403
        assert "role 'operator' may not" in refused.json()["detail"]
    assert client.get("/v1/homes/x/map", headers=AUTH).status_code == 404  # the PUT never ran
    assert client.get("/v1/decisions", headers=AUTH).status_code == 200


def test_failed_authentication_is_throttled_per_address(store: Store) -> None:
    with client_for(store, auth_failures_per_minute=5) as client:
        wrong = {"Authorization": "Bearer not-the-token-at-all-0000"}
        codes = [client.get("/v1/map", headers=wrong).status_code for _ in range(7)]
        assert codes == [401] * 5 + [429] * 2
        throttled = client.get("/v1/map", headers=AUTH)  # even the right token, from there
        assert throttled.status_code == 429 and int(throttled.headers["retry-after"]) >= 1


def test_each_token_has_a_request_rate(store: Store) -> None:
    with client_for(store, rate_per_second=2.0) as client:
        codes = [client.get("/v1/map", headers=OPERATOR).status_code for _ in range(6)]
        assert codes[:4] == [200] * 4 and codes[-1] == 429
        limited = client.get("/v1/map", headers=OPERATOR)
        assert "retry in" in limited.json()["detail"] and limited.headers["retry-after"]
        assert client.get("/v1/map", headers=AUTH).status_code == 200  # another token


def test_every_plan_is_audited_and_the_trail_filters_and_pages(client: TestClient) -> None:
    client.post("/v1/plan", json={"instruction": "go to the chair"}, headers=OPERATOR)
    client.post(
        "/v1/plan", json={"instruction": "go to the chair", "answers": ["chair_o"]}, headers=AUTH
    )
    client.post("/v1/homes/garage/plan", json={"instruction": "go"}, headers=AUTH)
    rows = client.get("/v1/decisions", headers=AUTH).json()["decisions"]
    assert [(r["token_name"], r["home"], r["decision"]) for r in rows] == [
        ("robot", "default", "clarify"),
        ("env", "default", "execute"),
        ("env", "garage", "execute"),
    ]
    assert rows[1]["answers"] == ["chair_o"] and rows[1]["plan"] == ["chair_o"]
    assert rows[0]["findings"]["candidates"] == ["chair_k", "chair_o"]
    assert rows[0]["findings"]["risk"]["ambiguity"] == 0.6
    assert all(r["map_version"] == 1 and r["latency_ms"] >= 0 for r in rows)
    only = client.get("/v1/decisions?home=garage", headers=AUTH).json()["decisions"]
    assert [r["home"] for r in only] == ["garage"]
    clarify = client.get("/v1/decisions?decision=clarify", headers=AUTH).json()["decisions"]
    assert [r["decision"] for r in clarify] == ["clarify"]
    future = client.get(f"/v1/decisions?since={time.time() + 60}", headers=AUTH).json()
    assert future["decisions"] == []
    iso = client.get("/v1/decisions?since=2000-01-01T00:00:00Z", headers=AUTH).json()
    assert len(iso["decisions"]) == 3
    page = client.get("/v1/decisions?limit=2", headers=AUTH).json()
    assert len(page["decisions"]) == 2 and page["next_after"] == page["decisions"][-1]["id"]
    rest = client.get(f"/v1/decisions?limit=2&after={page['next_after']}", headers=AUTH).json()
    assert [r["home"] for r in rest["decisions"]] == ["garage"] and rest["next_after"] is None
    assert client.get("/v1/decisions?since=yesterday", headers=AUTH).status_code == 422
    assert client.get("/v1/decisions?decision=maybe", headers=AUTH).status_code == 422


def test_one_json_log_line_per_request_and_never_a_token(
    client: TestClient, caplog: pytest.LogCaptureFixture
) -> None:
    with caplog.at_level(logging.INFO, logger="trustnav"):
        answer = client.post("/v1/plan", json={"instruction": "go"}, headers=OPERATOR)
        client.get("/v1/map", headers={"Authorization": "Bearer wrong-token-0123456789abc"})
        client.put("/v1/map", json=OTHER_HOME, headers=AUTH)
    from trustnav.service.logs import JsonFormatter

    lines = [JsonFormatter().format(r) for r in caplog.records]
    requests = [json.loads(line) for line in lines if '"message": "request"' in line]
    assert [(r["route"], r["status"], r["token_name"]) for r in requests] == [
        ("/v1/plan", 200, "robot"),
        ("/v1/map", 401, None),
        ("/v1/map", 200, "env"),
    ]
    assert requests[0]["request_id"] == answer.headers["x-request-id"]
    assert all(r["latency_ms"] >= 0 for r in requests)
    assert any('"message": "map replaced"' in line for line in lines)
    text = "\n".join(lines)
    assert TOKEN not in text and OPERATOR_TOKEN not in text and "wrong-token" not in text


def test_a_store_that_fails_is_503_not_a_trace(store: Store) -> None:
    from sqlalchemy import create_engine

    with client_for(store) as client:
        store.engine = create_engine("sqlite:////nonexistent-dir/store.sqlite3")  # the disk went
        response = client.post("/v1/homes/garage/plan", json={"instruction": "go"}, headers=AUTH)
        assert response.status_code == 503
        assert response.json() == {"detail": "the store is not available; try again shortly"}
        assert client.get("/healthz").status_code == 200
        assert client.get("/readyz").status_code == 503


def test_refused_plan_requests_are_audited_too(store: Store) -> None:
    with client_for(store, grounding_seconds=0.3) as client:
        client.post("/v1/plan", json={"instruction": "spin"}, headers=OPERATOR)
        client.post(
            "/v1/plan", json={"instruction": "go", "start": {"x": 1e9, "y": 0}}, headers=AUTH
        )
        client.post("/v1/homes/attic/plan", json={"instruction": "go"}, headers=AUTH)
        client.put("/v1/map", json=OTHER_HOME, headers=AUTH)
        client.post(
            "/v1/plan",
            json={"instruction": "go", "answers": ["chair_k"], "map_version": 1},
            headers=AUTH,
        )
        client.post("/v1/plan", json={"instruction": ""}, headers=AUTH)  # bad input: no plan
        rows = client.get("/v1/decisions?decision=refused", headers=AUTH).json()["decisions"]
    assert [(r["token_name"], r["home"], r["findings"]["status"]) for r in rows] == [
        ("robot", "default", 422),
        ("env", "default", 422),
        ("env", "attic", 404),
        ("env", "default", 409),
    ]
    assert "longer than 0.3 s" in rows[0]["findings"]["detail"]
    assert rows[0]["instruction"] == "spin" and rows[3]["answers"] == ["chair_k"]


def test_loading_a_map_leaves_the_collector_as_it_was(client: TestClient) -> None:
    """Maps are built with the cyclic collector paused (half the time for a large map); a
    worker whose collector stayed off would grow without bound."""
    import gc

    assert gc.isenabled()
    plan = client.post("/v1/homes/garage/plan", json={"instruction": "go"}, headers=AUTH)
    assert plan.json()["plan"] == ["bike_g"]  # the garage's map was built to answer this
    assert gc.isenabled()
