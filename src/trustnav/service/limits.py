"""Bounds on what one client can take: request rates per key, and time per grounding.

Both are per worker process (a replica set enforces them per replica).
"""

from __future__ import annotations

import ctypes
import threading
import time
from collections import OrderedDict
from collections.abc import Iterator
from contextlib import contextmanager


class RateLimiter:
    """A token bucket per key: ``burst`` requests at once, refilled at ``per_second``.

    ``take`` answers 0 when the request may go on, else the seconds to wait. At most ``max_keys``
    buckets are kept (the least recently used go), so a flood of new keys cannot grow memory.
    """

    def __init__(self, per_second: float, burst: float, max_keys: int = 10_000) -> None:
        self.per_second = per_second
        self.burst = burst
        self.max_keys = max_keys
        self._buckets: OrderedDict[str, tuple[float, float]] = OrderedDict()
        self._lock = threading.Lock()

    def take(self, key: str, now: float | None = None) -> float:
        now = time.monotonic() if now is None else now
        with self._lock:
            level, then = self._buckets.pop(key, (self.burst, now))
            level = min(self.burst, level + (now - then) * self.per_second)
            wait = 0.0 if level >= 1.0 else (1.0 - level) / self.per_second
            self._buckets[key] = (level - 1.0 if wait == 0.0 else level, now)
            while len(self._buckets) > self.max_keys:
                self._buckets.popitem(last=False)
        return wait

    def exhausted(self, key: str, now: float | None = None) -> float:
        """The wait ``take`` would answer, without taking anything."""
        now = time.monotonic() if now is None else now
        with self._lock:
            level, then = self._buckets.get(key, (self.burst, now))
        level = min(self.burst, level + (now - then) * self.per_second)
        return 0.0 if level >= 1.0 else (1.0 - level) / self.per_second


class GroundingTimeout(BaseException):
    """Raised inside a pipeline thread that ran past its time budget.

    A BaseException, like KeyboardInterrupt, so that a pipeline's own ``except Exception``
    (which turns a failing assessor into a reject) does not swallow it."""


class Watchdog:
    """Interrupts a pipeline call that runs past its deadline.

    Grounding is pure Python on a worker thread, which cannot be cancelled from outside; the
    watchdog raises :class:`GroundingTimeout` in that thread (CPython's asynchronous exception),
    which unwinds it at its next bytecode and frees the thread for the next request.
    """

    def __init__(self, tick: float = 0.05) -> None:
        self.tick = tick
        self._deadlines: dict[int, float] = {}
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None

    @contextmanager
    def deadline(self, seconds: float) -> Iterator[None]:
        ident = threading.get_ident()
        with self._lock:
            self._deadlines[ident] = time.monotonic() + seconds
            if self._thread is None:
                self._thread = threading.Thread(target=self._watch, name="deadlines", daemon=True)
                self._thread.start()
        try:
            yield
        finally:
            with self._lock:
                fired = self._deadlines.pop(ident, None) is None
            if fired:  # an interrupt that has not landed yet must not hit later code
                _set_async_exc(ident, None)

    def _watch(self) -> None:
        while True:
            time.sleep(self.tick)
            now = time.monotonic()
            with self._lock:
                late = [ident for ident, at in self._deadlines.items() if at <= now]
                for ident in late:
                    del self._deadlines[ident]
                    _set_async_exc(ident, GroundingTimeout)


def _set_async_exc(ident: int, exc: type[BaseException] | None) -> None:
    ctypes.pythonapi.PyThreadState_SetAsyncExc(
        ctypes.c_ulong(ident), ctypes.py_object(exc) if exc is not None else None
    )
