"""The emulated IRC5 running the thesis's server (Listing D.2) as it is, and FlexCell's
client set to that server never misfeeding it."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import pytest

from drivers.rapid import irb140
from drivers.rapid.client import MotionOutcomeUnknown, RapidClient
from drivers.rapid.commands import MoveAbsJ, MoveL, MoveLJoints, Query
from drivers.rapid.protocol import ServerProgram, cartesian_message, reply_strings
from drivers.rapid.settings import RapidSettings
from drivers.rapid.speeddata import V500, V1000, SpeedData
from sim.arm_plant import KinematicArm
from sim.rapid_server import RapidServer, RapidServerSettings
from sim.rapid_stock import LinearMove, StockProgram, Undefined

POS1 = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)
A = (10.0, 20.0, -30.0, 40.0, 50.0, 60.0)
TILTED = (-55.0, -36.0, -4.0, -84.0, -60.0, -41.0)
"""A reachable pose whose FlexCell-format type-3 message is 82 characters, the 80th '1'."""
TIMEOUT_S = 5.0


@pytest.fixture
def arm() -> KinematicArm:
    return KinematicArm(POS1)


@pytest.fixture
async def stock(arm: KinematicArm) -> AsyncIterator[RapidServer]:
    settings = RapidServerSettings(port=0, program="stock", receive_timeout_s=0.2)
    async with RapidServer(arm, settings) as server:
        yield server


def client_for(server: RapidServer, program: ServerProgram = "stock") -> RapidClient:
    return RapidClient(RapidSettings(port=server.port, server=program, reply_timeout_s=2.0))


async def exchange(server: RapidServer, message: bytes) -> bytes:
    reader, writer = await asyncio.open_connection("127.0.0.1", server.port)
    writer.write(message)
    await writer.drain()
    data = await asyncio.wait_for(reader.read(), TIMEOUT_S)
    writer.close()
    await writer.wait_closed()
    return data


def pose_reply(joints: irb140.Joints) -> bytes:
    pose = irb140.forward(joints)
    return b"".join(reply_strings(pose.position_mm, pose.quaternion, pose.config))


async def test_a_command_cut_at_80_characters_reruns_the_previous_joint_target(
    stock: RapidServer, arm: KinematicArm
) -> None:
    client = client_for(stock)
    await client.execute(MoveAbsJ(A))
    await client.execute(MoveL((450.0, 0.0, 647.0), (0.0, 0.0, 1.0, 0.0)), from_joints=A)
    assert arm.joints() != A
    target = irb140.forward(TILTED)
    long = cartesian_message(target.position_mm, target.quaternion, target.config)
    assert len(long) == 82 and long[79:80] == b"1"

    reply = await exchange(stock, long)

    # The 80 characters end in '1': move_type 1, the joints unreadable, jointpos1 as it was.
    assert arm.joints() == A
    assert reply == pose_reply(A)
    assert stock.motions[-1].instruction == "MoveAbsJ"
    assert stock.events == []


async def test_the_stock_client_sends_the_same_target_within_80_characters(
    stock: RapidServer, arm: KinematicArm
) -> None:
    client = client_for(stock)
    await client.execute(MoveAbsJ(A))
    target = irb140.forward(TILTED)
    reply = await client.execute(MoveL(target.position_mm, target.quaternion), from_joints=A)
    assert len(stock.motions[-1].command) <= 80
    reached = irb140.forward(arm.joints())
    assert reached.position_mm == pytest.approx(target.position_mm, abs=0.01)
    assert irb140.quat_angle_deg(reached.quaternion, target.quaternion) <= 0.001
    # ConfL\On: the configuration sent is that of the solution the path from A reaches.
    from_a = irb140.inverse(target.position_mm, target.quaternion, seed=A)
    assert reply.config == irb140.configuration(from_a) != target.config


async def test_speeds_and_configuration_monitoring_as_the_listing_has_them(
    stock: RapidServer,
) -> None:
    client = client_for(stock)
    await client.execute(MoveAbsJ(A))
    await client.execute(MoveLJoints((10.0, 25.0, -30.0, 40.0, 50.0, 60.0)), from_joints=A)
    start = (10.0, 25.0, -30.0, 40.0, 50.0, 60.0)
    pose = irb140.forward((12.0, 25.0, -28.0, 40.0, 50.0, 60.0))
    await client.execute(MoveL(pose.position_mm, pose.quaternion), from_joints=start)
    assert [(m.instruction, m.speed, m.conf_l) for m in stock.motions] == [
        ("MoveAbsJ", V1000, True),
        ("MoveL", V500, True),
        ("MoveL", V500, True),
    ]


async def test_flexcell_server_runs_everything_at_v500_without_confl(arm: KinematicArm) -> None:
    async with RapidServer(arm, RapidServerSettings(port=0)) as server:
        client = client_for(server, "flexcell")
        await client.execute(MoveAbsJ(A))
        await client.execute(MoveLJoints(POS1))
        await client.execute(MoveL((450.0, 0.0, 600.0), (0.0, 0.0, 1.0, 0.0)))
    assert [(m.instruction, m.speed, m.conf_l) for m in server.motions] == [
        ("MoveAbsJ", V500, False),
        ("MoveL", V500, False),
        ("MoveL", V500, False),
    ]


async def test_a_configuration_the_path_does_not_reach_stops_the_program(
    stock: RapidServer, arm: KinematicArm
) -> None:
    # From POS1 a MoveL reaches the flange-down pose in configuration (0, 0, 0, 0).
    reply = await exchange(stock, b"[450,0,600][0,0,1,0][0,0,2,0]3")
    assert reply == b""
    assert arm.motions == 0
    event = await asyncio.wait_for(stock.wait_for_event("program_stopped"), TIMEOUT_S)
    assert "ConfL" in event.message
    with pytest.raises(OSError):
        await asyncio.open_connection("127.0.0.1", stock.port)


async def test_the_client_refuses_a_linear_joint_move_that_changes_configuration(
    stock: RapidServer,
) -> None:
    # Axis 6 at 100 deg is quadrant 1; the straight path from POS1 keeps it in quadrant 0.
    target = (0.0, 0.0, 0.0, 0.0, 90.0, 100.0 - 360.0)
    with pytest.raises(Exception, match="ConfL"):
        await client_for(stock).execute(MoveLJoints(target), from_joints=POS1)
    assert stock.commands_served == 0


async def test_a_client_closing_without_sending_ends_the_program(stock: RapidServer) -> None:
    _, writer = await asyncio.open_connection("127.0.0.1", stock.port)
    writer.close()
    await writer.wait_closed()
    await asyncio.wait_for(stock.program_ended.wait(), TIMEOUT_S)
    assert [e.kind for e in stock.events] == ["ERR_SOCK_CLOSED", "program_stopped"]
    with pytest.raises(OSError):
        await asyncio.open_connection("127.0.0.1", stock.port)


async def test_a_motion_after_the_program_ended_is_not_sent(stock: RapidServer) -> None:
    _, writer = await asyncio.open_connection("127.0.0.1", stock.port)
    writer.close()
    await asyncio.wait_for(stock.program_ended.wait(), TIMEOUT_S)
    with pytest.raises(Exception, match="cannot connect"):
        await client_for(stock).execute(MoveAbsJ(A))


async def test_a_silent_client_is_waited_for_again_and_then_served(
    stock: RapidServer, arm: KinematicArm
) -> None:
    reader, writer = await asyncio.open_connection("127.0.0.1", stock.port)
    await asyncio.wait_for(stock.wait_for_event("ERR_SOCK_TIMEOUT"), TIMEOUT_S)
    writer.write(b"[10,20,-30,40,50,60]1")
    await writer.drain()
    reply = await asyncio.wait_for(reader.read(), TIMEOUT_S)
    writer.close()
    await writer.wait_closed()
    assert reply == pose_reply(A)
    assert stock.program_running


async def test_the_query_is_an_undefined_movement_type_and_answers_the_pose(
    stock: RapidServer, arm: KinematicArm
) -> None:
    reply = await client_for(stock).execute(Query())
    assert reply.position_mm == pytest.approx((450.0, 0.0, 647.0))
    assert [(e.number, e.kind) for e in stock.events] == [(4800, "undefined_movement_type")]
    assert arm.motions == 0


async def test_a_motion_error_stops_the_program_and_answers_nobody(
    stock: RapidServer, arm: KinematicArm
) -> None:
    client = client_for(stock)
    await client.execute(MoveAbsJ(A))
    with pytest.raises(MotionOutcomeUnknown, match="0 of 3 reply strings"):
        await client.send_raw(b"[0,0,0,0,0,401]1", timeout_s=TIMEOUT_S)
    assert arm.joints() == A
    event = await asyncio.wait_for(stock.wait_for_event("program_stopped"), TIMEOUT_S)
    assert "axis 6" in event.message


def test_stale_values_across_commands() -> None:
    program = StockProgram()
    assert isinstance(program.interpret("hello"), Undefined)  # move_type starts at 0
    first = program.interpret("[1,2,3,4,5,6]1")
    assert first == program.interpret("[1,2,3,4,5,6]1 ")  # ' ' is no number: type 1 kept
    assert program.interpret("[7,8,9,10,11,12]") == first  # ']' neither; joints unreadable
    moved = program.interpret("[500,0,400][0,0,1,0][0,0,0,0]3")
    assert isinstance(moved, LinearMove)
    # Three quaternion values: StrToVal fails on the orientation only; the new position runs
    # with the previous orientation.
    mixed = program.interpret("[600,0,400][0,0,1][0,0,0,0]3")
    assert mixed == LinearMove((600.0, 0.0, 400.0), moved.quaternion, moved.robconf)


class TurnsAxis6Round(KinematicArm):
    """Ends a MoveL with axis 6 a full turn further than the path's solution."""

    async def move_linear(
        self,
        position_mm: irb140.Vec3,
        quaternion: irb140.Quat,
        config: irb140.Config,
        speed: SpeedData,
    ) -> None:
        await super().move_linear(position_mm, quaternion, config, speed)
        j = self.joints()
        await self.move_abs_joints((j[0], j[1], j[2], j[3], j[4], j[5] + 360.0), speed)


async def test_a_move_ending_in_another_configuration_stops_the_program() -> None:
    settings = RapidServerSettings(port=0, program="stock")
    async with RapidServer(TurnsAxis6Round(POS1), settings) as server:
        client = client_for(server)
        with pytest.raises(MotionOutcomeUnknown):
            await client.execute(MoveL((450.0, 0.0, 600.0), (0.0, 0.0, 1.0, 0.0)), from_joints=POS1)
        event = await asyncio.wait_for(server.wait_for_event("program_stopped"), TIMEOUT_S)
        assert "ended in configuration (0, 0, 4, 0)" in event.message
