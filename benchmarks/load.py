"""Load test of ``trustnav serve`` on loopback: many concurrent clients, bounded in count and time.

    python benchmarks/load.py                      # starts its own server on a free loopback port
    python benchmarks/load.py --clients 64 --requests 5000 --seconds 60
    python benchmarks/load.py --store postgresql://user@127.0.0.1:5432/db --workers 2
    python benchmarks/load.py --url http://127.0.0.1:8000 --token-file token   # a running server

The workload is the bundled TRUST-NAV dataset's instructions, sent round-robin by each client
(execute, clarify and reject alike), after one uncounted warm-up pass over all of them; every
request is also written to the store's audit trail. Reports latency p50/p90/p99/max, throughput
and errors (any status other than 200, or a transport failure). Client and server share this
machine's cores, so the figures are a floor for a server with a machine to itself. The server
it starts has no per-token rate limit (``--rate-limit 0``): the load comes from one token.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import secrets
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

import httpx

from trustnav.data import bundled_dataset_path
from trustnav.service.startup import is_loopback


@dataclass
class Tally:
    latencies: list[float] = field(default_factory=list)
    errors: Counter[str] = field(default_factory=Counter)
    decisions: Counter[str] = field(default_factory=Counter)


def instructions() -> list[str]:
    data = json.loads(bundled_dataset_path().read_text(encoding="utf-8"))
    return [entry["query"] for entry in data["dataset"]]


class Connection:
    """One keep-alive HTTP/1.1 connection, written by hand: a Python HTTP client library costs
    more CPU per request than the server does, and would measure itself instead of the server."""

    def __init__(self, host: str, port: int, token: str) -> None:
        self.host, self.port = host, port
        self.head = (
            f"POST /v1/plan HTTP/1.1\r\nHost: {host}:{port}\r\nAuthorization: Bearer {token}\r\n"
            "Content-Type: application/json\r\n"
        ).encode()
        self.streams: tuple[asyncio.StreamReader, asyncio.StreamWriter] | None = None

    async def plan(self, body: bytes) -> tuple[int, bytes]:
        if self.streams is None:
            self.streams = await asyncio.open_connection(self.host, self.port)
        reader, writer = self.streams
        writer.write(self.head + b"Content-Length: %d\r\n\r\n" % len(body) + body)
        await writer.drain()
        status_line = await reader.readline()
        if not status_line:
            raise ConnectionError("server closed the connection")
        length = 0
        while (line := await reader.readline()) not in (b"\r\n", b""):
            name, _, value = line.partition(b":")
            if name.strip().lower() == b"content-length":
                length = int(value)
        return int(status_line.split()[1]), await reader.readexactly(length)

    def close(self) -> None:
        if self.streams is not None:
            self.streams[1].close()
            self.streams = None


async def client_loop(
    connection: Connection,
    bodies: list[bytes],
    offset: int,
    budget: list[int],
    deadline: float,
    tally: Tally,
) -> None:
    i = offset
    try:
        while budget[0] > 0 and time.monotonic() < deadline:
            budget[0] -= 1
            body = bodies[i % len(bodies)]
            i += 1
            began = time.perf_counter()
            try:
                status, payload = await connection.plan(body)
            except (OSError, asyncio.IncompleteReadError, ValueError) as exc:
                tally.errors[type(exc).__name__] += 1
                connection.close()
                continue
            tally.latencies.append(time.perf_counter() - began)
            if status == 200:
                tally.decisions[json.loads(payload)["decision"]] += 1
            else:
                tally.errors[f"HTTP {status}"] += 1
    finally:
        connection.close()


async def run_load(
    url: str, token: str, clients: int, requests: int, seconds: float
) -> dict[str, object]:
    bodies = [json.dumps({"instruction": q}).encode() for q in instructions()]
    parts = urlsplit(url)
    host, port = parts.hostname or "127.0.0.1", parts.port or 80
    tally = Tally()
    warm = Connection(host, port, token)
    for body in bodies:  # warm-up, not counted: first-use costs (typo lookup tables) are paid once
        await warm.plan(body)
    warm.close()
    budget = [requests]
    began = time.perf_counter()
    deadline = time.monotonic() + seconds
    await asyncio.gather(
        *(
            client_loop(Connection(host, port, token), bodies, k * 7, budget, deadline, tally)
            for k in range(clients)
        )
    )
    elapsed = time.perf_counter() - began
    ms = sorted(1000 * s for s in tally.latencies)
    done = len(ms)

    def pct(q: float) -> float:
        return round(ms[min(done - 1, int(q * done))], 2) if done else 0.0

    return {
        "clients": clients,
        "requests": requests - budget[0],
        "seconds": round(elapsed, 2),
        "throughput_rps": round(done / elapsed, 1) if elapsed else 0.0,
        "latency_ms": {
            "p50": pct(0.50),
            "p90": pct(0.90),
            "p99": pct(0.99),
            "max": round(ms[-1], 2) if ms else 0.0,
            "mean": round(statistics.fmean(ms), 2) if ms else 0.0,
        },
        "errors": dict(tally.errors),
        "decisions": dict(tally.decisions),
    }


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def start_server(
    workdir: Path, token: str, store: str | None, workers: int
) -> tuple[str, subprocess.Popen[bytes]]:
    token_file = workdir / "token"
    token_file.write_text(token, encoding="utf-8")
    token_file.chmod(0o600)
    port = free_port()
    process = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "from trustnav.cli import app; app()",
            "serve",
            "--port",
            str(port),
            "--token-file",
            str(token_file),
            "--log-level",
            "warning",
            "--rate-limit",
            "0",
            "--store",
            store or str(workdir / "store.sqlite3"),
            "--workers",
            str(workers),
        ],
    )
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise SystemExit("the server exited before answering /healthz")
        try:
            if httpx.get(f"{url}/healthz", timeout=1).status_code == 200:
                return url, process
        except httpx.TransportError:
            time.sleep(0.1)
    process.kill()
    raise SystemExit("the server did not answer /healthz within 30 s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--url", help="a running server on loopback (default: start one)")
    parser.add_argument("--token-file", type=Path, help="its API token (with --url)")
    parser.add_argument("--clients", type=int, default=32, help="concurrent clients (1-256)")
    parser.add_argument(
        "--requests", type=int, default=3000, help="total requests (at most 100000)"
    )
    parser.add_argument("--seconds", type=float, default=60.0, help="time bound (at most 600)")
    parser.add_argument("--store", help="the started server's store (default: a new SQLite file)")
    parser.add_argument("--workers", type=int, default=1, help="the started server's workers")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    args = parser.parse_args()
    if not (1 <= args.clients <= 256 and 1 <= args.requests <= 100_000 and 0 < args.seconds <= 600):
        parser.error("keep --clients in 1-256, --requests in 1-100000, --seconds in (0, 600]")
    if args.url:
        host = urlsplit(args.url).hostname or ""
        if not is_loopback(host):
            parser.error(f"--url must be a loopback address, not {host!r}")
        if args.token_file is None:
            parser.error("--url needs --token-file")
        token = args.token_file.read_text(encoding="utf-8").strip()
        report = asyncio.run(run_load(args.url, token, args.clients, args.requests, args.seconds))
    else:
        token = secrets.token_urlsafe(24)
        with tempfile.TemporaryDirectory() as workdir:
            url, process = start_server(Path(workdir), token, args.store, args.workers)
            try:
                report = asyncio.run(
                    run_load(url, token, args.clients, args.requests, args.seconds)
                )
            finally:
                process.terminate()
                process.wait(timeout=10)
    if args.json:
        print(json.dumps(report, indent=2))
        return
    latency = report["latency_ms"]
    assert isinstance(latency, dict)
    print(
        f"{report['requests']} requests from {report['clients']} clients in {report['seconds']} s: "
        f"{report['throughput_rps']} req/s\n"
        f"latency ms: p50 {latency['p50']}  p90 {latency['p90']}  p99 {latency['p99']}  "
        f"max {latency['max']}\nerrors: {report['errors'] or 0}\ndecisions: {report['decisions']}"
    )


if __name__ == "__main__":
    main()
