"""What the service tests share: two small homes, a recording stand-in gate, an app over a store.

The stand-in answers from the map it was built for, so a test can tell which map served a
request; the real pipeline is exercised by test_service_live.py.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from fastapi import FastAPI

from trustnav.errors import TrustnavError
from trustnav.geometry import Point
from trustnav.map import MapIndex
from trustnav.results import Candidate, PlanResult, RiskReport
from trustnav.service.app import Limits, create_app
from trustnav.service.auth import Authenticator, TokenEntry, token_digest
from trustnav.service.homes import canonical_map
from trustnav.service.store import Store

TOKEN = "test-token-0123456789abcdef"
AUTH = {"Authorization": f"Bearer {TOKEN}"}
OPERATOR_TOKEN = "operator-token-5f4e3d2c1b0a"
OPERATOR = {"Authorization": f"Bearer {OPERATOR_TOKEN}"}

HOME: dict[str, Any] = {
    "start": {"x": 0.5, "y": 0.5},
    "rooms": [
        {"id": "kitchen", "type": "Kitchen", "objects": ["chair_k", "fridge_k"]},
        {"id": "office", "type": "Office", "objects": ["chair_o"]},
    ],
    "objects": [
        {"id": "chair_k", "type": "chair", "position": {"x": 1.0, "y": 1.0}},
        {"id": "fridge_k", "type": "fridge", "position": {"x": 2.0, "y": 1.0}},
        {"id": "chair_o", "type": "chair", "position": {"x": 5.0, "y": 3.0}},
    ],
}
OTHER_HOME: dict[str, Any] = {
    "rooms": [{"id": "garage", "type": "Garage", "objects": ["bike_g"]}],
    "objects": [{"id": "bike_g", "type": "bike", "position": {"x": 9.0, "y": 9.0}}],
}

NO_RISK = RiskReport(ambiguity=0.0, hallucination=0.0, semantic_conflict=0.0, overall=0.0)


class EchoGate:
    """Clarifies "chair" until answered; executes the answer or the first object of its map;
    "every" executes every object; "spin" never returns by itself."""

    def __init__(self, index: MapIndex) -> None:
        self.index = index
        self.calls: list[tuple[str, Point | None, tuple[str, ...]]] = []

    def handle(
        self, instruction: str, start: Point | None = None, answers: Sequence[str] = ()
    ) -> PlanResult:
        self.calls.append((instruction, start, tuple(answers)))
        if instruction == "explode":
            raise RuntimeError("secret internal detail")
        if instruction == "bad":
            raise TrustnavError("the gate cannot read this")
        if instruction == "spin":
            while True:
                pass
        if instruction == "every":
            return PlanResult(
                decision="execute", plan=list(self.index.objects), answer="All.", risk=NO_RISK
            )
        if "chair" in instruction and not answers:
            chairs = self.index.by_type["chair"]
            return PlanResult(
                decision="clarify",
                answer="Which chair?",
                risk=replace(NO_RISK, ambiguity=0.6),
                candidates=[
                    Candidate(id=c, type="chair", room="?", description=c, distance=1.0)
                    for c in chairs
                ],
            )
        target = answers[-1] if answers else next(iter(self.index.objects))
        return PlanResult(decision="execute", plan=[target], answer="Going.", risk=NO_RISK)


def seeded_store(path: Path, homes: dict[str, dict[str, Any]] | None = None) -> Store:
    store = Store.open(str(path))
    for home, document in (homes or {"default": HOME}).items():
        store.put_map(home, canonical_map(json.loads(json.dumps(document))), "test")
    return store


def make_app(
    store: Store,
    factory: Callable[[MapIndex], Any],
    limits: Limits | None = None,
    *,
    token: str | None = TOKEN,
    open_access: bool = False,
) -> FastAPI:
    entries = [TokenEntry("robot", "operator", token_digest(OPERATOR_TOKEN))]
    if open_access:
        auth = Authenticator([], open_access=True)
    else:
        auth = Authenticator.from_setup(token, entries, insecure_local=False)
    return create_app(store, factory, auth, limits or Limits())
