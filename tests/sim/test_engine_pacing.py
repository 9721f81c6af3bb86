"""At speed "max" the physics runs flat out only while something awaits sim time."""

from __future__ import annotations

import asyncio
import time

from sim.engine import SimEngine


async def test_idle_cell_keeps_real_time_and_a_wait_runs_flat_out(
    empty_engine: SimEngine,
) -> None:
    engine = empty_engine
    stop = asyncio.Event()
    task = asyncio.create_task(engine.run("max", stop))
    try:
        # Nothing waits: host time passes at its real rate on the sim clock too. (Measuring
        # the pacing over an interval, not waiting for a state.)
        sim0, wall0 = engine.now, time.perf_counter()
        await asyncio.sleep(0.3)
        idle_sim, idle_wall = engine.now - sim0, time.perf_counter() - wall0
        assert idle_sim <= idle_wall + 0.05
        # A wait for sim time: the loop steps without pacing until it is over.
        sim1, wall1 = engine.now, time.perf_counter()
        await asyncio.wait_for(engine.clock.sleep(3.0), timeout=120.0)
        busy_sim, busy_wall = engine.now - sim1, time.perf_counter() - wall1
        assert busy_sim >= 3.0
        assert busy_sim / busy_wall > idle_sim / idle_wall
    finally:
        stop.set()
        await task
