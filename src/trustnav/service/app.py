"""The FastAPI application: the routes, the map in service, and JSON error replies.

One pipeline serves one map. ``PUT /v1/map`` validates a new map and builds its pipeline off to
the side, then swaps both in with one assignment, so a request sees either the old map or the
new one, and a bad map leaves the old one in service.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from importlib.resources import files
from typing import Any, Protocol

import anyio
from fastapi import APIRouter, Depends, FastAPI, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles
from fastapi_offline import FastAPIOffline
from starlette.exceptions import HTTPException as StarletteHTTPException

from trustnav.config import DecisionConfig
from trustnav.errors import TrustnavError
from trustnav.explain import explain
from trustnav.geometry import Point
from trustnav.map.index import MapIndex
from trustnav.map.model import SemanticMap
from trustnav.results import PlanResult
from trustnav.service.auth import bearer_check
from trustnav.service.middleware import BodyLimit, SecurityHeaders
from trustnav.service.schemas import ErrorBody, Health, MapSummary, PlanRequest, PlanResponse

log = logging.getLogger(__name__)

MAX_REQUEST_BYTES = 64 * 1024
MAX_MAP_BYTES = 4 * 1024 * 1024
PIPELINE_THREADS = 4
"""Grounding is CPU work under the GIL: a few threads keep the event loop free without the
convoy that dozens of threads contending for the GIL cause under load."""
STATIC_DIR = files("trustnav.service") / "static"


class Gate(Protocol):
    """What the service needs of a pipeline: one instruction, with its clarification answers."""

    def handle(
        self, instruction: str, start: Point | None = None, answers: Sequence[str] = ()
    ) -> PlanResult: ...


GateFactory = Callable[[MapIndex], Gate]


@dataclass(frozen=True)
class Loaded:
    """A map, its index and its pipeline: always replaced together."""

    index: MapIndex
    gate: Gate
    document: dict[str, Any]


class MapSlot:
    """Holds the map in service; readers take a snapshot, writers swap in a fully built one."""

    def __init__(self, semantic_map: SemanticMap, factory: GateFactory) -> None:
        self._factory = factory
        self._writer = threading.Lock()
        self._current = self._load(semantic_map)

    def _load(self, semantic_map: SemanticMap) -> Loaded:
        index = MapIndex.build(semantic_map)
        return Loaded(
            index=index,
            gate=self._factory(index),
            document=semantic_map.model_dump(mode="json", exclude_none=True),
        )

    @property
    def current(self) -> Loaded:
        return self._current

    def replace(self, semantic_map: SemanticMap) -> Loaded:
        """Build the new pipeline first (raising leaves the old one), then swap it in."""
        with self._writer:  # one rebuild at a time bounds the memory a burst of PUTs can take
            loaded = self._load(semantic_map)
            self._current = loaded
        log.info(
            "map replaced: %d rooms, %d objects", len(loaded.index.rooms), len(loaded.index.objects)
        )
        return loaded


def create_app(
    semantic_map: SemanticMap,
    factory: GateFactory,
    token: str | None,
    *,
    max_request_bytes: int = MAX_REQUEST_BYTES,
    max_map_bytes: int = MAX_MAP_BYTES,
    pipeline_threads: int = PIPELINE_THREADS,
    decision: DecisionConfig | None = None,
) -> FastAPI:
    """The service over ``semantic_map``; ``token=None`` leaves /v1 open (loopback use only)."""
    slot = MapSlot(semantic_map, factory)
    rules = decision or DecisionConfig.model_validate({})  # what explanations are computed from
    workers = anyio.CapacityLimiter(pipeline_threads)
    app = FastAPIOffline(
        title="trustnav",
        summary="Risk-aware gate between an instruction and a home robot: execute, clarify or reject.",
        version="1",
        redoc_url=None,
    )
    _add_error_handlers(app)

    errors: dict[int | str, dict[str, Any]] = {
        code: {"model": ErrorBody} for code in (400, 401, 413, 422, 500)
    }
    api = APIRouter(prefix="/v1", dependencies=[Depends(bearer_check(token))], responses=errors)

    @api.post("/plan", response_model=PlanResponse, tags=["gate"])
    async def plan(body: PlanRequest) -> PlanResponse:
        """Decide execute, clarify or reject for one instruction, and plan it when executing.

        A clarify reply lists its candidates; send the same instruction again with the chosen
        candidate id (or a phrase such as "the one in the kitchen") appended to ``answers``.
        """
        start = body.start.point() if body.start else None
        loaded = slot.current
        try:
            result = await anyio.to_thread.run_sync(
                loaded.gate.handle, body.instruction, start, tuple(body.answers), limiter=workers
            )
        except TrustnavError as exc:
            raise HTTPException(status_code=422, detail=str(exc)) from None
        why = explain(result, loaded.index, rules)
        return PlanResponse.model_validate({**dict(result), "explanation": why})

    @api.get("/map", tags=["map"])
    async def get_map() -> JSONResponse:
        """The map in service, in the paper's JSON format (what PUT /v1/map accepts)."""
        return JSONResponse(slot.current.document)

    @api.put("/map", response_model=MapSummary, tags=["map"])
    def put_map(new_map: SemanticMap) -> MapSummary:
        """Validate a map and put it in service; on any error the old map stays."""
        try:
            loaded = slot.replace(new_map)
        except TrustnavError as exc:
            raise HTTPException(status_code=422, detail=str(exc)) from None
        return MapSummary(rooms=len(loaded.index.rooms), objects=len(loaded.index.objects))

    app.include_router(api)

    @app.get("/healthz", response_model=Health, tags=["service"])
    async def healthz() -> Health:
        return Health()

    @app.get("/", include_in_schema=False)
    async def page() -> FileResponse:
        return FileResponse(str(STATIC_DIR / "index.html"), media_type="text/html")

    app.mount("/static", StaticFiles(directory=str(STATIC_DIR)), name="static")

    def limit_for(path: str) -> int:
        return max_map_bytes if path == "/v1/map" else max_request_bytes

    app.add_middleware(BodyLimit, limit_for=limit_for)
    app.add_middleware(SecurityHeaders)
    return app


def _add_error_handlers(app: FastAPI) -> None:
    """Every error is ``{"detail": "<one line>"}``; an unexpected one never shows a trace."""

    async def http_error(request: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, StarletteHTTPException)
        return JSONResponse(
            {"detail": str(exc.detail)}, status_code=exc.status_code, headers=exc.headers
        )

    async def invalid_request(request: Request, exc: Exception) -> JSONResponse:
        assert isinstance(exc, RequestValidationError)
        problems = list(exc.errors())
        if any(p.get("type") == "json_invalid" for p in problems):
            return JSONResponse({"detail": "request body is not valid JSON"}, status_code=400)
        return JSONResponse({"detail": describe_problems(problems)}, status_code=422)

    async def unexpected(request: Request, exc: Exception) -> JSONResponse:
        log.error("unexpected error on %s %s", request.method, request.url.path, exc_info=exc)
        return JSONResponse(
            {"detail": "internal error; the server log has the details"}, status_code=500
        )

    app.add_exception_handler(StarletteHTTPException, http_error)
    app.add_exception_handler(RequestValidationError, invalid_request)
    app.add_exception_handler(Exception, unexpected)


def describe_problems(problems: list[Any]) -> str:
    """``start.x: must be a finite number (and 1 more)``: the first problem, where it is."""
    first = problems[0]
    where = "".join(
        f"[{part}]" if isinstance(part, int) else f".{part}"
        for part in first.get("loc", ())
        if part != "body"
    ).lstrip(".")
    message = str(first.get("msg", "invalid value")).removeprefix("Value error, ")
    if first.get("type") == "missing":
        message = "required field is missing"
    if not where and first.get("type") in {"model_attributes_type", "dict_type"}:
        message = "must be a JSON object (sent with Content-Type: application/json)"
    text = f"{where}: {message}" if where else f"request body: {message}"
    if len(problems) > 1:
        text += f" (and {len(problems) - 1} more)"
    return text
