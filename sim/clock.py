"""The sim clock: the one time base of the emulated cell.

Only the physics loop advances it, one fixed step at a time; everything else (arm
trajectories, emulated controllers, waits in tests) awaits it. Futures are resolved on the
event loop's thread, the one that runs the physics.
"""

from __future__ import annotations

import asyncio
import heapq
import itertools
from collections.abc import Callable


class SimClock:
    def __init__(self) -> None:
        self._now = 0.0
        self._timers: list[tuple[float, int, asyncio.Future[None]]] = []
        self._conditions: list[tuple[Callable[[], bool], asyncio.Future[None]]] = []
        self._seq = itertools.count()

    @property
    def now(self) -> float:
        """Sim seconds since the world was built."""
        return self._now

    def advance(self, dt: float) -> None:
        """Move time on by one step and wake whatever became due (the physics loop only)."""
        if dt <= 0:
            raise ValueError(f"a clock step must be positive, got {dt}")
        self._now += dt
        while self._timers and self._timers[0][0] <= self._now + 1e-12:
            _, _, fut = heapq.heappop(self._timers)
            if not fut.done():
                fut.set_result(None)
        if self._conditions:
            pending = []
            for predicate, fut in self._conditions:
                if fut.done():
                    continue
                if predicate():
                    fut.set_result(None)
                else:
                    pending.append((predicate, fut))
            self._conditions = pending

    @property
    def awaited(self) -> bool:
        """Someone waits for sim time to pass (a motion, a settle, a test's condition)."""
        return bool(self._timers) or bool(self._conditions)

    async def sleep_until(self, t: float) -> None:
        if t <= self._now:
            return
        fut: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        heapq.heappush(self._timers, (t, next(self._seq), fut))
        await fut

    async def sleep(self, seconds: float) -> None:
        await self.sleep_until(self._now + seconds)

    async def until(self, predicate: Callable[[], bool]) -> None:
        """Return once `predicate()` holds after a physics step (at once if it holds now)."""
        if predicate():
            return
        fut: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        self._conditions.append((predicate, fut))
        await fut
