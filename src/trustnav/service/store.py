"""The service's store: every home's maps (each PUT a new numbered version) and the audit trail.

SQLAlchemy Core over SQLite (a file, created on first start; the default) or PostgreSQL (shared
by several replicas). A map write is committed before the call returns, so a 200 to a PUT means
the map survives a restart. Versions count up from 1 per home; two writers racing for the same
number are serialised by the row of ``homes`` that each PUT increments in its transaction.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sqlalchemy import (
    Column,
    Engine,
    Float,
    Integer,
    MetaData,
    String,
    Table,
    Text,
    create_engine,
    event,
    insert,
    select,
    update,
)
from sqlalchemy.engine import make_url
from sqlalchemy.exc import ArgumentError, IntegrityError, SQLAlchemyError

from trustnav.errors import ConfigError

log = logging.getLogger(__name__)

HOME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$"
"""A home id: what may appear in ``/v1/homes/{home}/...`` (no slashes, no spaces)."""

metadata = MetaData()

homes_table = Table(
    "homes",
    metadata,
    Column("home", String(64), primary_key=True),
    Column("version", Integer, nullable=False),
    Column("updated_at", Float, nullable=False),
)
"""Each home's newest version: updating its row is what serialises concurrent PUTs."""

maps = Table(
    "maps",
    metadata,
    Column("home", String(64), primary_key=True),
    Column("version", Integer, primary_key=True, autoincrement=False),
    Column("document", Text, nullable=False),
    Column("created_at", Float, nullable=False),
    Column("author", String(64), nullable=False),
)

decisions = Table(
    "decisions",
    metadata,
    Column("id", Integer, primary_key=True, autoincrement=True),
    Column("at", Float, nullable=False, index=True),
    Column("request_id", String(32), nullable=False),
    Column("token_name", String(64), nullable=False),
    Column("home", String(64), nullable=False, index=True),
    Column("map_version", Integer, nullable=False),
    Column("instruction", Text, nullable=False),
    Column("answers", Text, nullable=False),
    Column("decision", String(16), nullable=False, index=True),
    Column("plan", Text, nullable=False),
    Column("findings", Text, nullable=False),
    Column("latency_ms", Float, nullable=False),
)

WRITE_RETRIES = 5


@dataclass(frozen=True)
class StoredMap:
    home: str
    version: int
    document: str
    """The map as compact JSON text, exactly what GET returns."""
    created_at: float


@dataclass(frozen=True)
class HomeSummary:
    home: str
    version: int
    updated_at: float


@dataclass(frozen=True)
class AuditRecord:
    """One plan request as the audit trail keeps it."""

    at: float
    request_id: str
    token_name: str
    home: str
    map_version: int
    instruction: str
    answers: Sequence[str]
    decision: str
    plan: Sequence[str]
    findings: dict[str, Any]
    latency_ms: float
    id: int | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "at": self.at,
            "request_id": self.request_id,
            "token_name": self.token_name,
            "home": self.home,
            "map_version": self.map_version,
            "instruction": self.instruction,
            "answers": list(self.answers),
            "decision": self.decision,
            "plan": list(self.plan),
            "findings": self.findings,
            "latency_ms": self.latency_ms,
        }


def engine_url(store: str) -> str:
    """A SQLAlchemy URL from ``--store``: a path (SQLite) or a ``postgresql://`` URL."""
    if store.startswith(("postgresql://", "postgres://")):
        return "postgresql+psycopg://" + store.split("://", 1)[1]
    if "://" in store:
        if store.startswith(("sqlite://", "postgresql+")):
            return store
        raise ConfigError(
            f"--store {store.split('://')[0]}://...: use a file path or postgresql://"
        )
    path = Path(store).expanduser()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(
            f"--store {store}: cannot create its directory ({exc.strerror})"
        ) from None
    return f"sqlite:///{path}"


def _sqlite_pragmas(sync: str) -> Any:
    """WAL lets readers run beside the writer; ``sync`` is how hard a commit is pushed to disk."""

    def on_connect(connection: Any, _record: Any) -> None:
        cursor = connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute(f"PRAGMA synchronous={sync}")
        cursor.execute("PRAGMA busy_timeout=10000")
        cursor.close()

    return on_connect


class Store:
    """Maps and audit rows in one database; safe to share between threads and processes.

    On SQLite, maps are written through connections with ``synchronous=FULL`` (the commit is on
    disk before a PUT's 200, power loss included); audit rows and reads use ``NORMAL``, which in
    WAL mode survives a crash of the process but may lose the last rows to a power loss: an
    fsync per plan request would cost 3 ms each and cap the whole service near 300 requests a
    second. PostgreSQL commits durably either way.
    """

    def __init__(self, engine: Engine, map_engine: Engine | None = None) -> None:
        self.engine = engine
        self.map_engine = map_engine or engine
        self.kind = engine.dialect.name

    @classmethod
    def open(cls, store: str) -> Store:
        """Open (and on first use create) the store; one clear ConfigError if it cannot."""
        url = engine_url(store)
        try:
            engine = create_engine(url, pool_pre_ping=url.startswith("postgresql"))
        except ImportError:
            raise ConfigError(
                f"--store {_safe(url)}: the PostgreSQL driver is missing "
                "(pip install 'trustnav[postgresql]')"
            ) from None
        except ArgumentError as exc:
            raise ConfigError(f"--store {_safe(url)}: {exc}") from None
        map_engine = None
        if engine.dialect.name == "sqlite":
            event.listen(engine, "connect", _sqlite_pragmas("NORMAL"))
            map_engine = create_engine(url)
            event.listen(map_engine, "connect", _sqlite_pragmas("FULL"))
        try:
            metadata.create_all(engine)
        except SQLAlchemyError as exc:
            reason = str(getattr(exc, "orig", exc)).strip().splitlines()[0]
            raise ConfigError(f"--store {_safe(url)}: cannot open the store ({reason})") from None
        return cls(engine, map_engine)

    def close(self) -> None:
        self.engine.dispose()
        self.map_engine.dispose()

    def put_map(self, home: str, document: str, author: str) -> StoredMap:
        """Store ``document`` as the next version of ``home``; committed when this returns."""
        for _ in range(WRITE_RETRIES):
            now = time.time()
            try:
                with self.map_engine.begin() as connection:
                    version = connection.execute(
                        update(homes_table)
                        .where(homes_table.c.home == home)
                        .values(version=homes_table.c.version + 1, updated_at=now)
                        .returning(homes_table.c.version)
                    ).scalar()
                    if version is None:  # the home's first map
                        version = 1
                        connection.execute(
                            insert(homes_table).values(home=home, version=1, updated_at=now)
                        )
                    connection.execute(
                        insert(maps).values(
                            home=home,
                            version=version,
                            document=document,
                            created_at=now,
                            author=author,
                        )
                    )
                return StoredMap(home, version, document, now)
            except IntegrityError:  # another writer created the home first: increment instead
                continue
        raise ConfigError(f"home {home!r}: too many concurrent map writes, try again")

    def latest_map(self, home: str) -> StoredMap | None:
        with self.engine.connect() as connection:
            row = connection.execute(
                select(maps.c.version, maps.c.document, maps.c.created_at)
                .where(maps.c.home == home)
                .order_by(maps.c.version.desc())
                .limit(1)
            ).first()
        return StoredMap(home, row.version, row.document, row.created_at) if row else None

    def latest_version(self, home: str) -> int | None:
        with self.engine.connect() as connection:
            version = connection.execute(
                select(homes_table.c.version).where(homes_table.c.home == home)
            ).scalar()
        return int(version) if version is not None else None

    def homes(self) -> list[HomeSummary]:
        with self.engine.connect() as connection:
            rows = connection.execute(select(homes_table).order_by(homes_table.c.home)).all()
        return [HomeSummary(row.home, row.version, row.updated_at) for row in rows]

    def record(self, entry: AuditRecord) -> None:
        with self.engine.begin() as connection:
            connection.execute(
                insert(decisions).values(
                    at=entry.at,
                    request_id=entry.request_id,
                    token_name=entry.token_name,
                    home=entry.home,
                    map_version=entry.map_version,
                    instruction=entry.instruction,
                    answers=json.dumps(list(entry.answers)),
                    decision=entry.decision,
                    plan=json.dumps(list(entry.plan)),
                    findings=json.dumps(entry.findings),
                    latency_ms=entry.latency_ms,
                )
            )

    def decisions(
        self,
        *,
        home: str | None = None,
        since: float | None = None,
        decision: str | None = None,
        after_id: int = 0,
        limit: int = 100,
    ) -> list[AuditRecord]:
        """Audit rows oldest first, with ids above ``after_id`` (the page cursor)."""
        query = select(decisions).where(decisions.c.id > after_id)
        if home is not None:
            query = query.where(decisions.c.home == home)
        if since is not None:
            query = query.where(decisions.c.at >= since)
        if decision is not None:
            query = query.where(decisions.c.decision == decision)
        query = query.order_by(decisions.c.id).limit(limit)
        with self.engine.connect() as connection:
            rows = connection.execute(query).all()
        return [
            AuditRecord(
                id=row.id,
                at=row.at,
                request_id=row.request_id,
                token_name=row.token_name,
                home=row.home,
                map_version=row.map_version,
                instruction=row.instruction,
                answers=json.loads(row.answers),
                decision=row.decision,
                plan=json.loads(row.plan),
                findings=json.loads(row.findings),
                latency_ms=row.latency_ms,
            )
            for row in rows
        ]


def _safe(url: str) -> str:
    """The URL without its password, for messages and logs."""
    try:
        return make_url(url).render_as_string(hide_password=True)
    except ArgumentError:
        return "<unparsable URL>"
