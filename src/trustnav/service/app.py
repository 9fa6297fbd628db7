"""The FastAPI application: routes for many homes, roles, limits and JSON error replies.

Maps live in the store, one numbered version per PUT; each worker builds a home's pipeline on
first use (``homes.Homes``). A PUT validates the map and builds its pipeline off to the side,
commits it to the store, then serves it; a bad map leaves the old one in service. Every plan
request is answered with the home and map version that produced it, and kept in the audit trail.
"""

# No ``from __future__ import annotations``: FastAPI must resolve the dependency aliases defined
# inside create_app (Plan, ReadMap, ...), which string annotations would hide from it.
import json
import logging
import time
import uuid
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from datetime import datetime
from importlib.metadata import PackageNotFoundError
from importlib.metadata import version as package_version
from importlib.resources import files
from typing import Annotated, Any

import anyio
from fastapi import APIRouter, Depends, FastAPI, HTTPException, Path, Query, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from fastapi.staticfiles import StaticFiles
from fastapi_offline import FastAPIOffline
from sqlalchemy.exc import SQLAlchemyError
from starlette.exceptions import HTTPException as StarletteHTTPException

from trustnav.config import DecisionConfig
from trustnav.errors import TrustnavError
from trustnav.explain import Explanation, explain
from trustnav.pipeline import plan_refused
from trustnav.results import DECISIONS, PlanResult
from trustnav.service.auth import Authenticator, Principal
from trustnav.service.homes import GateFactory, Homes, Loaded, UnknownHomeError, canonical_map
from trustnav.service.limits import GroundingTimeout, RateLimiter, Watchdog
from trustnav.service.logs import RequestLog
from trustnav.service.middleware import BodyLimit, JsonCors, SecurityHeaders
from trustnav.service.schemas import (
    DecisionEntry,
    DecisionPage,
    ErrorBody,
    Health,
    HomeEntry,
    HomeList,
    MapSummary,
    PlanRequest,
    PlanResponse,
    Readiness,
    VersionInfo,
)
from trustnav.service.store import HOME_PATTERN, AuditRecord, Store

log = logging.getLogger(__name__)

STATIC_DIR = files("trustnav.service") / "static"
DEFAULT_HOME = "default"
AUDITED_REFUSALS = (404, 409, 422)
"""Plan requests refused after authentication are audited too (decision ``refused``)."""
AUDIT_DECISIONS = (*DECISIONS, "refused")


@dataclass(frozen=True)
class Limits:
    """Every bound the service enforces; each has a ``serve`` option of the same name."""

    max_request_bytes: int = 64 * 1024
    max_map_bytes: int = 4 * 1024 * 1024
    pipeline_threads: int = 4
    """Grounding is CPU work under the GIL: a few threads keep the event loop free without the
    convoy that dozens of threads contending for the GIL cause under load."""
    max_waiting: int = 256
    """Plan requests queued for a pipeline thread beyond this are answered 503 at once."""
    max_stops: int = 100
    grounding_seconds: float = 5.0
    rate_per_second: float = 50.0
    """Requests per second per token (0: no limit), with bursts of twice as many."""
    auth_failures_per_minute: float = 10.0
    refresh_seconds: float = 1.0
    cors_origins: tuple[str, ...] = field(default_factory=tuple)


def _package_version() -> str:
    try:
        return package_version("trustnav")
    except PackageNotFoundError:
        return "unknown"


def create_app(
    store: Store,
    factory: GateFactory,
    auth: Authenticator,
    limits: Limits | None = None,
    *,
    planner: str = "ra-sgf",
    default_home: str = DEFAULT_HOME,
    decision: DecisionConfig | None = None,
) -> FastAPI:
    """The service over ``store``; the default home is what /v1/plan and /v1/map address.

    ``decision`` is the decision layer's configuration, which explanations are computed from.
    """
    limits = limits or Limits()
    rules = decision or DecisionConfig()
    homes = Homes(store, factory, refresh_seconds=limits.refresh_seconds)
    try:  # built now, so that a planner that cannot be built fails at start-up, not per request
        homes.get(default_home)
    except UnknownHomeError:
        pass
    threads = anyio.CapacityLimiter(limits.pipeline_threads)
    watchdog = Watchdog()
    failures = RateLimiter(limits.auth_failures_per_minute / 60, limits.auth_failures_per_minute)
    rates = RateLimiter(limits.rate_per_second or 1.0, 2 * limits.rate_per_second or 1.0)
    app = FastAPIOffline(
        title="trustnav",
        summary="A risk-aware gate between an instruction and a robot: execute, clarify or reject.",
        version="1",
        redoc_url=None,
    )
    _add_error_handlers(app)
    scheme = HTTPBearer(auto_error=False, description="An API token (`trustnav token add`).")

    def require(right: str) -> Callable[..., Awaitable[Principal]]:
        async def check(
            request: Request,
            credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(scheme)],
        ) -> Principal:
            address = request.client.host if request.client else "unknown"
            wait = failures.exhausted(address)
            if wait:
                raise _too_many(f"too many failed authentications from {address}", wait)
            principal = auth.identify(credentials.credentials if credentials else None)
            if principal is None:
                failures.take(address)
                raise HTTPException(
                    status_code=401,
                    detail="missing or wrong bearer token (send Authorization: Bearer <token>)",
                    headers={"WWW-Authenticate": "Bearer"},
                )
            request.state.token_name = principal.name
            if not principal.may(right):
                raise HTTPException(
                    status_code=403, detail=f"role {principal.role!r} may not {right}"
                )
            if limits.rate_per_second and (wait := rates.take(principal.name)):
                raise _too_many(f"token {principal.name!r} is over its request rate", wait)
            return principal

        return check

    errors: dict[int | str, dict[str, Any]] = {
        code: {"model": ErrorBody} for code in (400, 401, 403, 404, 409, 413, 422, 429, 503)
    }
    api = APIRouter(prefix="/v1", responses=errors)
    HomeId = Annotated[str, Path(pattern=HOME_PATTERN, description="A home id.")]

    async def loaded_home(home: str, min_version: int | None = None) -> Loaded:
        cached = homes.fresh(home, min_version)  # the common case: no thread, no store
        if cached is not None:
            return cached
        try:
            return await anyio.to_thread.run_sync(homes.get, home, min_version)
        except UnknownHomeError:
            raise HTTPException(404, f"home {home!r} has no map; PUT one first") from None

    def cap(result: PlanResult) -> PlanResult:
        """An executed plan over the stop limit becomes a reject that says why."""
        if result.decision != "execute" or len(result.plan) <= limits.max_stops:
            return result
        refused = plan_refused(
            f"{len(result.plan)} stops, over this server's limit of {limits.max_stops}"
        )
        capped = PlanResult(
            decision="reject",
            answer=f"This plan has {len(result.plan)} stops; this server executes at most "
            f"{limits.max_stops}. Name fewer targets.",
            risk=result.risk,
            findings=result.findings,
        )
        return capped.with_flag(refused)

    def run_gate(loaded: Loaded, body: PlanRequest) -> tuple[PlanResult, Explanation]:
        start = body.start.point() if body.start else None
        with watchdog.deadline(limits.grounding_seconds):
            result = loaded.gate.handle(body.instruction, start, tuple(body.answers))
        result = cap(result)
        return result, explain(result, loaded.index, rules)

    async def decide(home: str, body: PlanRequest) -> tuple[Loaded, PlanResult, Explanation]:
        """The gate's answer for one request, or the HTTPException that refuses it."""
        loaded = await loaded_home(home, body.map_version)
        if body.answers and body.map_version is not None and body.map_version != loaded.version:
            raise HTTPException(
                409,
                f"the answers refer to map version {body.map_version} of home {home!r}, which is "
                f"now version {loaded.version}; send the instruction again without answers",
            )
        if body.start and not loaded.bounds.contains(body.start.point()):
            raise HTTPException(
                422,
                f"start: ({body.start.x:g}, {body.start.y:g}) is outside the map of home "
                f"{home!r} ({loaded.bounds.describe()}, margin included)",
            )
        if threads.statistics().tasks_waiting >= limits.max_waiting:
            raise HTTPException(503, "the gate is busy; try again shortly", {"Retry-After": "1"})
        try:
            result, why = await anyio.to_thread.run_sync(run_gate, loaded, body, limiter=threads)
        except GroundingTimeout:
            raise HTTPException(
                422,
                f"instruction: grounding took longer than {limits.grounding_seconds:g} s "
                "(the server's limit); name fewer or more specific targets",
            ) from None
        except TrustnavError as exc:
            raise HTTPException(status_code=422, detail=str(exc)) from None
        return loaded, result, why

    async def plan_for(home: str, body: PlanRequest, request: Request, who: Principal) -> Any:
        """Decide, and keep the request in the audit trail: answered, or refused and why."""
        began = time.perf_counter()
        entry = {
            "request_id": request.state.request_id,
            "token_name": who.name,
            "home": home,
            "instruction": body.instruction,
            "answers": body.answers,
        }
        try:
            loaded, result, why = await decide(home, body)
        except HTTPException as exc:
            if exc.status_code in AUDITED_REFUSALS:
                refused = AuditRecord(
                    at=time.time(),
                    map_version=body.map_version or 0,
                    decision="refused",
                    plan=[],
                    findings={"status": exc.status_code, "detail": exc.detail},
                    latency_ms=round(1000 * (time.perf_counter() - began), 2),
                    **entry,
                )
                await anyio.to_thread.run_sync(store.record, refused)
            raise
        record = AuditRecord(
            at=time.time(),
            map_version=loaded.version,
            decision=result.decision,
            plan=result.plan,
            findings={
                "risk": result.risk.to_data(),
                "candidates": [c.id for c in result.candidates],
            },
            latency_ms=round(1000 * (time.perf_counter() - began), 2),
            **entry,
        )
        await anyio.to_thread.run_sync(store.record, record)
        return PlanResponse(
            decision=result.decision,
            plan=result.plan,
            answer=result.answer,
            risk=result.risk,
            candidates=result.candidates,
            usage=result.usage,
            explanation=why,
            home=home,
            map_version=loaded.version,
        )

    async def map_of(home: str) -> Response:
        loaded = await loaded_home(home)
        return Response(
            loaded.document,
            media_type="application/json",
            headers={"X-Map-Version": str(loaded.version)},
        )

    async def put_map_of(home: str, request: Request, who: Principal) -> MapSummary:
        try:
            data = json.loads(await request.body())
        except (ValueError, UnicodeDecodeError, RecursionError):
            raise HTTPException(400, "request body is not valid JSON") from None

        def store_and_serve() -> Loaded:
            try:
                document = canonical_map(data)
            except RecursionError:
                raise HTTPException(422, "map: nested too deeply to be a map") from None
            size = len(document.encode("utf-8"))
            if size > limits.max_map_bytes:
                raise HTTPException(
                    413, f"the map is {size} bytes as JSON; at most {limits.max_map_bytes} here"
                )
            built = homes.build(home, 0, document)  # raises before anything is stored
            stored = store.put_map(home, document, who.name)
            loaded = Loaded(home, stored.version, document, built.index, built.gate, built.bounds)
            homes.adopt(loaded)
            return loaded

        try:
            loaded = await anyio.to_thread.run_sync(store_and_serve)
        except TrustnavError as exc:
            raise HTTPException(status_code=422, detail=str(exc)) from None
        return MapSummary(
            home=home,
            map_version=loaded.version,
            rooms=len(loaded.index.rooms),
            objects=len(loaded.index.objects),
        )

    Plan = Annotated[Principal, Depends(require("plan"))]
    ReadMap = Annotated[Principal, Depends(require("read_map"))]
    WriteMap = Annotated[Principal, Depends(require("write_map"))]
    ReadAudit = Annotated[Principal, Depends(require("read_audit"))]
    map_body = {"requestBody": {"required": True, "content": {"application/json": {}}}}

    @api.post("/plan", response_model=PlanResponse, tags=["gate"])
    async def plan(body: PlanRequest, request: Request, who: Plan) -> Any:
        """Decide execute, clarify or reject for one instruction in the default home.

        A clarify reply lists its candidates; send the same instruction again with the chosen
        candidate id (or a phrase such as "the one in the kitchen") appended to ``answers`` and
        the reply's ``map_version``.
        """
        return await plan_for(default_home, body, request, who)

    @api.post("/homes/{home}/plan", response_model=PlanResponse, tags=["gate"])
    async def plan_home(home: HomeId, body: PlanRequest, request: Request, who: Plan) -> Any:
        """As /v1/plan, in the named home."""
        return await plan_for(home, body, request, who)

    @api.get("/map", tags=["map"])
    async def get_map(who: ReadMap) -> Response:
        """The default home's map in the paper's JSON format (what PUT accepts)."""
        return await map_of(default_home)

    @api.get("/homes/{home}/map", tags=["map"])
    async def get_home_map(home: HomeId, who: ReadMap) -> Response:
        return await map_of(home)

    @api.put("/map", response_model=MapSummary, tags=["map"], openapi_extra=map_body)
    async def put_map(request: Request, who: WriteMap) -> MapSummary:
        """Validate a map and make it the default home's next version (admin)."""
        return await put_map_of(default_home, request, who)

    @api.put("/homes/{home}/map", response_model=MapSummary, tags=["map"], openapi_extra=map_body)
    async def put_home_map(home: HomeId, request: Request, who: WriteMap) -> MapSummary:
        return await put_map_of(home, request, who)

    @api.get("/homes", response_model=HomeList, tags=["map"])
    async def list_homes(who: ReadMap) -> HomeList:
        found = await anyio.to_thread.run_sync(store.homes)
        return HomeList(
            homes=[
                HomeEntry(home=h.home, map_version=h.version, updated_at=h.updated_at)
                for h in found
            ]
        )

    @api.get("/decisions", response_model=DecisionPage, tags=["audit"])
    async def list_decisions(
        who: ReadAudit,
        home: Annotated[str | None, Query(pattern=HOME_PATTERN)] = None,
        since: Annotated[str | None, Query(description="Unix time or ISO 8601")] = None,
        decision: Annotated[
            str | None, Query(pattern="^(" + "|".join(AUDIT_DECISIONS) + ")$")
        ] = None,
        after: Annotated[int, Query(ge=0, description="The previous page's next_after")] = 0,
        limit: Annotated[int, Query(ge=1, le=1000)] = 100,
    ) -> DecisionPage:
        """The audit trail, oldest first (admin)."""
        rows = await anyio.to_thread.run_sync(
            lambda: store.decisions(
                home=home, since=parse_since(since), decision=decision, after_id=after, limit=limit
            )
        )
        return DecisionPage(
            decisions=[DecisionEntry(**row.to_json()) for row in rows],
            next_after=rows[-1].id if len(rows) == limit else None,
        )

    @api.get("/version", response_model=VersionInfo, tags=["service"])
    async def version(who: ReadMap) -> VersionInfo:
        return VersionInfo(version=_package_version(), planner=planner, store=store.kind)

    app.include_router(api)

    @app.head("/healthz", include_in_schema=False)
    @app.get("/healthz", response_model=Health, tags=["service"])
    async def healthz() -> Health:
        """The process answers (liveness)."""
        return Health()

    @app.head("/readyz", include_in_schema=False)
    @app.get("/readyz", response_model=Readiness, tags=["service"])
    async def readyz() -> JSONResponse:
        """Ready unless every pipeline thread is busy and requests wait, or the store is down."""
        stats = threads.statistics()
        body = Readiness(busy_threads=stats.borrowed_tokens, waiting=stats.tasks_waiting)
        saturated = stats.borrowed_tokens >= stats.total_tokens and stats.tasks_waiting > 0
        if saturated:
            return JSONResponse(
                {
                    "detail": f"not ready: all {stats.total_tokens} pipeline threads are busy and "
                    f"{stats.tasks_waiting} requests wait"
                },
                status_code=503,
                headers={"Retry-After": "1"},
            )
        try:
            await anyio.to_thread.run_sync(store.latest_version, default_home)
        except Exception as exc:  # noqa: BLE001  (any store failure means: not ready)
            log.warning("store not reachable", extra={"error": type(exc).__name__})
            return JSONResponse({"detail": "not ready: the store does not answer"}, status_code=503)
        return JSONResponse(body.model_dump())

    @app.head("/", include_in_schema=False)
    @app.get("/", include_in_schema=False)
    async def page() -> FileResponse:
        return FileResponse(str(STATIC_DIR / "index.html"), media_type="text/html")

    app.mount("/static", StaticFiles(directory=str(STATIC_DIR)), name="static")

    def limit_for(path: str) -> int:
        is_map = path == "/v1/map" or (path.startswith("/v1/homes/") and path.endswith("/map"))
        return limits.max_map_bytes if is_map else limits.max_request_bytes

    app.add_middleware(BodyLimit, limit_for=limit_for)
    if limits.cors_origins:
        app.add_middleware(
            JsonCors,
            allow_origins=list(limits.cors_origins),
            allow_methods=["GET", "POST", "PUT"],
            allow_headers=["Authorization", "Content-Type"],
            expose_headers=["X-Request-ID", "Retry-After"],
        )
    app.add_middleware(SecurityHeaders)
    app.add_middleware(RequestLog, new_id=lambda: uuid.uuid4().hex[:16])
    return app


def parse_since(text: str | None) -> float | None:
    """``since`` as Unix seconds or ISO 8601 (``2026-12-15T10:00:00Z``); 422 otherwise."""
    if text is None:
        return None
    try:
        return float(text)
    except ValueError:
        pass
    try:
        return datetime.fromisoformat(text.replace("Z", "+00:00")).timestamp()
    except ValueError:
        raise HTTPException(422, f"since: {text!r} is neither Unix time nor ISO 8601") from None


def _too_many(detail: str, wait: float) -> HTTPException:
    seconds = max(1, int(wait + 0.999))
    return HTTPException(429, f"{detail}; retry in {seconds} s", {"Retry-After": str(seconds)})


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

    async def store_down(request: Request, exc: Exception) -> JSONResponse:
        log.error("store error on %s %s", request.method, request.url.path, exc_info=exc)
        return JSONResponse(
            {"detail": "the store is not available; try again shortly"},
            status_code=503,
            headers={"Retry-After": "5"},
        )

    async def unexpected(request: Request, exc: Exception) -> JSONResponse:
        log.error("unexpected error on %s %s", request.method, request.url.path, exc_info=exc)
        return JSONResponse(
            {"detail": "internal error; the server log has the details"}, status_code=500
        )

    app.add_exception_handler(StarletteHTTPException, http_error)
    app.add_exception_handler(RequestValidationError, invalid_request)
    app.add_exception_handler(SQLAlchemyError, store_down)
    app.add_exception_handler(Exception, unexpected)


def describe_problems(problems: list[Any]) -> str:
    """``start.x: must be a finite number (and 1 more)``: the first problem, where it is."""
    first = problems[0]
    where = "".join(
        f"[{part}]" if isinstance(part, int) else f".{part}"
        for part in first.get("loc", ())
        if part not in ("body", "path", "query")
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
