"""A device process joins the world, serves its protocol, and exits non-zero without it."""

from __future__ import annotations

import asyncio
import re
import sys

from cosim_kit import world_settings

from drivers.galil.io_map import GRIPPER
from sim.cosim.world_server import WorldServer
from sim.scenario import builtin_scenario

FLEXCELL = [sys.executable, "-c", "from cell.cli import main; main()"]
ANNOUNCED = re.compile(rb"^(rapid|gripper|fixture|camera)\s+127\.0\.0\.1:(\d+)", re.MULTILINE)


async def start(*args: str) -> asyncio.subprocess.Process:
    return await asyncio.create_subprocess_exec(
        *FLEXCELL, *args, stdout=asyncio.subprocess.PIPE, stderr=asyncio.subprocess.PIPE
    )


async def announced(proc: asyncio.subprocess.Process) -> tuple[str, int]:
    assert proc.stdout is not None
    while True:
        line = await proc.stdout.readline()
        assert line, "the device exited before it announced its port"
        match = ANNOUNCED.match(line)
        if match:
            return match.group(1).decode(), int(match.group(2))


async def test_a_gripper_process_serves_the_dmc_protocol_and_exits_when_the_world_goes() -> None:
    world = WorldServer(world_settings(), builtin_scenario("plain"), seed=3)
    await world.start()
    at_power_up = world.engine.gripper.position("A")  # counts; nothing moves it meanwhile
    proc = await start("sim", "gripper", "--world", f"127.0.0.1:{world.port}", "--port", "0")
    try:
        name, port = await asyncio.wait_for(announced(proc), 60)
        assert name == "gripper"
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(b"SP 1000;PA 300,0,0;BG A;AM A;WT 1000;TPA\r")
        reply = b""
        for _ in range(6):  # SP, PA, BG, AM, WT, then TPA's value
            reply += await asyncio.wait_for(reader.readuntil(b":"), 60)
        encoder = float(reply.rstrip(b":").rsplit(b":", 1)[-1])
        # The finger arrived (its servo holds within 0.05 mm), in the world, through the bus.
        holds = 0.05 * GRIPPER.axis("A").counts_per_unit
        assert abs(encoder - 300) < holds
        assert abs(world.engine.gripper.position("A") - at_power_up - 300) < holds
        writer.close()
        await world.close()
        assert await asyncio.wait_for(proc.wait(), 60) == 1
        assert proc.stderr is not None
        err = (await proc.stderr.read()).decode()
        assert "gripper: lost the world link" in err
        assert "the world is shutting down" in err
    finally:
        await world.close()
        if proc.returncode is None:
            proc.kill()
            await proc.wait()


async def test_a_device_without_a_world_gives_up_after_its_timeout() -> None:
    server = await asyncio.start_server(lambda r, w: w.close(), "127.0.0.1", 0)
    port = server.sockets[0].getsockname()[1]
    server.close()
    await server.wait_closed()  # nothing listens there now
    proc = await start(
        "sim", "robot", "--world", f"127.0.0.1:{port}", "--port", "0", "--connect-timeout", "1"
    )
    try:
        assert await asyncio.wait_for(proc.wait(), 60) == 1
        assert proc.stderr is not None
        err = (await proc.stderr.read()).decode()
        assert f"robot: cannot join the world: no world at 127.0.0.1:{port} after 1 s" in err
    finally:
        if proc.returncode is None:
            proc.kill()
            await proc.wait()


async def test_a_bad_world_address_is_refused_before_anything_starts() -> None:
    proc = await start("sim", "fixture", "--world", "localhost-2390")
    assert await asyncio.wait_for(proc.wait(), 60) == 2
    assert proc.stderr is not None
    assert b"is not HOST:PORT" in await proc.stderr.read()
