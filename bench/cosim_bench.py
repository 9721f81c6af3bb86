"""The co-simulation's lockstep cost: physics steps with the gripper's DMC-21x3 in-process
and in its own process across the world bus, side by side in one run.

    .venv/bin/python bench/cosim_bench.py [--steps 1200] [--json]

In-process: SimEngine with a DmcController ticking in `engine.tickers` (as SimCell).
Split: WorldServer in this process, `flexcell sim gripper` as a child process; the
controller is kept engaged by a host `WT` (a waiting command), so every step waits for its
tick; then the same number of steps with it idle (not lockstepped: only `sync` pushes).
Reported: wall us per step for each, and the bus round trip per lockstepped tick as the
world measures it (send tick -> ticked applied).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import logging
import re
import sys
import time

import structlog

from plans.layout import load_layout
from sim.cosim.world_server import WorldServer
from sim.engine import SimEngine
from sim.galil.controller import DmcController
from sim.part_dims import load_part_dims
from sim.scenario import builtin_scenario
from sim.settings import PortSettings, SimSettings

ANNOUNCED = re.compile(rb"^gripper\s+127\.0\.0\.1:(\d+)")
WARM_UP_STEPS = 960
"""Steps before any measurement: the parts come to rest (contacts cost most while they
settle), so each figure is taken on the same quiet scene."""


def in_process_us(steps: int) -> float:
    engine = SimEngine(SimSettings(), load_layout(), load_part_dims(), builtin_scenario("plain"), 3)
    try:
        controller = DmcController(engine.gripper, name="gripper")
        engine.tickers = [controller]
        for _ in range(WARM_UP_STEPS):
            engine.step()
        command = controller.submit(f"WT {steps * 10}")  # ms: outlasts the run
        started = time.perf_counter()
        for _ in range(steps):
            engine.step()
        elapsed = time.perf_counter() - started
        assert not command.done
        return 1e6 * elapsed / steps
    finally:
        engine.close()


async def split_us(steps: int) -> dict[str, float]:
    settings = SimSettings(speed="max", ports=PortSettings(bus=0))
    world = WorldServer(settings, builtin_scenario("plain"), seed=3, run_physics=False)
    await world.start()
    proc = await asyncio.create_subprocess_exec(
        sys.executable,
        "-c",
        "from cell.cli import main; main()",
        "sim",
        "gripper",
        "--world",
        f"127.0.0.1:{world.port}",
        "--port",
        "0",
        stdout=asyncio.subprocess.PIPE,
        stderr=asyncio.subprocess.DEVNULL,
    )
    try:
        assert proc.stdout is not None
        port = 0
        while not port:
            line = await asyncio.wait_for(proc.stdout.readline(), 60)
            if not line:
                raise RuntimeError("the gripper process exited before it announced its port")
            if match := ANNOUNCED.match(line):
                port = int(match.group(1))
        await world.step(WARM_UP_STEPS)
        _, writer = await asyncio.open_connection("127.0.0.1", port)
        link = world.controllers["gripper"]
        writer.write(f"WT {steps * 10}\r".encode())
        await writer.drain()
        async with asyncio.timeout(60):
            # The WT reaches the device, which asks the world to tick it: a message from
            # another process, with nothing here to await but the loop serving the socket.
            while not link.engaged:  # noqa: ASYNC110
                await asyncio.sleep(0.001)
        ticks0, rtt0 = link.stats.ticks, link.stats.round_trip_s
        started = time.perf_counter()
        await world.step(steps)
        engaged = time.perf_counter() - started
        ticks = link.stats.ticks - ticks0
        round_trip = link.stats.round_trip_s - rtt0
        assert ticks == steps, (ticks, steps)
        writer.close()  # the handle closes: its waiting WT is withdrawn, the controller idles
        async with asyncio.timeout(60):
            while link.engaged:
                await world.step()
        started = time.perf_counter()
        await world.step(steps)
        idle = time.perf_counter() - started
        return {
            "split_engaged_us_per_step": 1e6 * engaged / steps,
            "split_idle_us_per_step": 1e6 * idle / steps,
            "round_trip_us_per_tick": 1e6 * round_trip / ticks,
        }
    finally:
        proc.terminate()
        await proc.wait()
        await world.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1200)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    structlog.configure(wrapper_class=structlog.make_filtering_bound_logger(logging.WARNING))
    figures = asyncio.run(split_us(args.steps))
    figures["in_process_us_per_step"] = in_process_us(args.steps)
    figures["engaged_vs_in_process"] = (
        figures["split_engaged_us_per_step"] / figures["in_process_us_per_step"]
    )
    if args.json:
        print(json.dumps({k: round(v, 2) for k, v in figures.items()}))
        return
    for name, value in figures.items():
        print(f"{name:28s} {value:10.1f}")


if __name__ == "__main__":
    main()
