"""A DMC-21x3 across the bus drives its plant exactly as the in-process one does.

The same host commands, given between the same two physics steps, to an in-process cell
(SimEngine + DmcController, as SimCell builds it) and to the split one (WorldServer + a
LockstepDevice over TCP): every encoder of the gripper and the fixture must be the same
double after every step, and every reply the same bytes, through a program run, idle
stretches (the controller not lockstepped, catching up on its clock) and queries.
"""

from __future__ import annotations

from cosim_kit import COSIM, address
from simcell_helpers import make_engine

from sim.cosim.connection import WorldLink
from sim.cosim.galil_link import LockstepDevice
from sim.cosim.protocol import Ping, Pong
from sim.cosim.world_server import WorldServer
from sim.engine import SimEngine
from sim.galil.controller import DmcController, HostCommand
from sim.scenario import builtin_scenario

GRIP = [
    "#GRIP",
    "SP 1000,1000,1000",
    "PA 600,600,600",
    "BG ABC",
    "AM ABC",
    "WT 50",
    "PA 200,300,400",
    "BG ABC",
    "AM ABC",
    'MG "gripped"',
    "EN",
]
# The fixture's jaws (A) open 0.4 mm (A counts down as they open), the turntable (B) turns.
CLAMP = ["#CLAMP", "SP 10000,10000", "PR -4000,4000", "BG AB", "AM AB", "EN"]

SCHEDULE: dict[int, list[tuple[str, str]]] = {
    0: [("gripper", "XQ #GRIP")],
    3: [("fixture", "XQ #CLAMP"), ("gripper", "TP")],
    40: [("gripper", "MG _TPA, _TPB")],
    400: [("gripper", "QR"), ("fixture", "TP")],
    470: [("fixture", "PR 500,-500;BG AB"), ("gripper", "MG TIME")],
    471: [("fixture", "AM AB;TP")],
    700: [("gripper", "QR"), ("fixture", "QR")],
    759: [("gripper", "MG TIME"), ("fixture", "MG TIME")],
}
STEPS = 760


def encoders(engine: SimEngine) -> list[float]:
    return [engine.gripper.position(a) for a in engine.gripper.axes] + [
        engine.fixture.position(a) for a in engine.fixture.axes
    ]


async def test_a_program_over_the_bus_lands_where_the_in_process_cell_lands(
    stepped_world: WorldServer,
) -> None:
    world = stepped_world
    reference = make_engine(builtin_scenario("plain"), seed=3)
    try:
        ref = {
            "gripper": DmcController(reference.gripper, name="gripper"),
            "fixture": DmcController(reference.fixture, name="fixture"),
        }
        reference.tickers = list(ref.values())
        devices: dict[str, LockstepDevice] = {}
        for role in ("gripper", "fixture"):
            link = await WorldLink.connect(address(world), role, COSIM, inputs=8)  # type: ignore[arg-type]
            devices[role] = LockstepDevice(link)
            devices[role].start()
        for device in devices.values():
            await flush(device)
        assert world.engine.steps == reference.steps
        assert encoders(world.engine) == encoders(reference)
        start = encoders(reference)
        for role, program in (("gripper", GRIP), ("fixture", CLAMP)):
            assert ref[role].download(program) == b":"
            assert devices[role].controller.download(program) == b":"

        answered: list[tuple[int, str, HostCommand, HostCommand]] = []
        engaged_steps = 0
        for step in range(STEPS):
            for role, line in SCHEDULE.get(step, []):
                answered.append(
                    (step, line, ref[role].submit(line), devices[role].controller.submit(line))
                )
                await flush(devices[role])
            engaged_steps += any(link.engaged for link in world.controllers.values())
            await world.step()
            reference.step()
            assert encoders(world.engine) == encoders(reference), f"after step {step}"

        for step, line, expected, got in answered:
            assert expected.done and got.done, (step, line)
            assert got.reply == expected.reply, (step, line)
        moved = encoders(reference)
        # The fingers and the jaws did move (the jaws from their 10 mm start, -100000).
        assert abs(moved[0] - start[0]) > 150 and moved[4] < -103_000
        for role in ("gripper", "fixture"):  # both ticked on the last step: caught up
            assert devices[role].controller.time == ref[role].time
            assert devices[role].controller.variables == ref[role].variables
        # Lockstepped only while something ran: idle stretches were not waited for.
        assert 0 < engaged_steps < STEPS - 200
        assert world.controllers["gripper"].stats.syncs > 0
    finally:
        reference.close()


async def flush(device: LockstepDevice) -> None:
    """Everything the device sent so far has reached the world (one bus round trip)."""
    link = device.link
    await link.request(Ping(id=link.next_id()), Pong)
