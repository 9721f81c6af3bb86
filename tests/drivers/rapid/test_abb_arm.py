"""AbbArm, the Arm interface over the RAPID client, against the emulated controller."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import pytest

from drivers.devices.abb_arm import AbbArm, ArmNotConnected, TargetNotReached
from drivers.devices.interfaces import Arm, JointTarget, Pose
from drivers.rapid import irb140
from drivers.rapid.client import MotionStopped
from drivers.rapid.commands import InvalidTarget
from drivers.rapid.irb140 import Config, Joints, Quat, Vec3
from drivers.rapid.settings import ArmSettings, RapidSettings
from drivers.rapid.speeddata import SpeedData
from sim.arm_plant import KinematicArm, TargetError
from sim.rapid_server import RapidServer, RapidServerSettings

HOME = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)


class WallInTheWay(KinematicArm):
    """Refuses linear moves below z = 300 mm, as a plant with an obstacle would."""

    async def move_linear(
        self, position_mm: Vec3, quaternion: Quat, config: Config, speed: SpeedData
    ) -> None:
        if position_mm[2] < 300.0:
            raise TargetError("collision with the table")
        await super().move_linear(position_mm, quaternion, config, speed)


@pytest.fixture
async def plant() -> WallInTheWay:
    return WallInTheWay((10.0, 10.0, 10.0, 10.0, 60.0, 10.0))


@pytest.fixture
async def arm(plant: WallInTheWay) -> AsyncIterator[AbbArm]:
    async with RapidServer(plant, RapidServerSettings(port=0)) as server:
        settings = ArmSettings(rapid=RapidSettings(port=server.port), home_joints=HOME)
        yield AbbArm(settings)


def test_implements_the_arm_interface() -> None:
    assert isinstance(AbbArm(), Arm)


async def test_commands_before_connect_are_refused(arm: AbbArm) -> None:
    with pytest.raises(ArmNotConnected):
        await arm.move_joints(JointTarget(HOME))


async def test_connect_learns_the_joints_from_the_query(arm: AbbArm, plant: WallInTheWay) -> None:
    await arm.connect()
    assert arm.connected
    assert arm.last_joints == pytest.approx(plant.joints(), abs=1e-3)
    assert plant.motions == 0


async def test_initialise_homes_the_arm(arm: AbbArm, plant: WallInTheWay) -> None:
    await arm.connect()
    await arm.initialise()
    pose = await arm.current_pose()
    assert pose.position_mm == pytest.approx((450, 0, 647), abs=1e-3)
    assert plant.joints() == HOME


async def test_moves_report_the_tcp(arm: AbbArm, plant: WallInTheWay) -> None:
    await arm.connect()
    target: Joints = (20.0, 30.0, -20.0, 0.0, 60.0, -30.0)
    pose = await arm.move_joints(JointTarget(target))
    assert pose.position_mm == pytest.approx(irb140.forward(target).position_mm, abs=1e-3)
    assert arm.last_joints == target
    pose = await arm.move_linear(Pose((450, 50, 400), (0, 0, 1, 0)))
    assert pose.position_mm == pytest.approx((450, 50, 400), abs=1e-3)
    assert irb140.forward(plant.joints()).position_mm == pytest.approx((450, 50, 400))
    pose = await arm.move_linear_to_joints(JointTarget(HOME))
    assert pose.position_mm == pytest.approx((450, 0, 647), abs=1e-3)


async def test_refused_target_is_reported_not_ignored(arm: AbbArm, plant: WallInTheWay) -> None:
    await arm.connect()
    before = plant.joints()
    with pytest.raises(TargetNotReached, match="refused or could not reach") as info:
        await arm.move_linear(Pose((450, 0, 200), (0, 0, 1, 0)))
    assert plant.joints() == before
    assert info.value.reported.position_mm == pytest.approx(
        irb140.forward(before).position_mm, abs=1e-3
    )


async def test_out_of_range_joints_never_reach_the_controller(
    arm: AbbArm, plant: WallInTheWay
) -> None:
    await arm.connect()
    with pytest.raises(InvalidTarget, match="axis 5"):
        await arm.move_joints(JointTarget((0, 0, 0, 0, 125, 0)))
    assert plant.motions == 0
    assert arm.last_joints is not None


async def test_stop_interrupts_a_move_and_keeps_track_of_the_arm() -> None:
    plant = KinematicArm(HOME, time_scale=1.0)
    async with RapidServer(plant, RapidServerSettings(port=0)) as server:
        arm = AbbArm(ArmSettings(rapid=RapidSettings(port=server.port)))
        await arm.connect()
        move = asyncio.ensure_future(arm.move_joints(JointTarget((180, 0, 0, 0, 90, 0))))
        await asyncio.wait_for(plant.motion_started.wait(), 2.0)
        await arm.stop()
        with pytest.raises(MotionStopped) as info:
            await asyncio.wait_for(move, 2.0)
        assert 0.0 < plant.joints()[0] < 180.0
        assert arm.last_joints == pytest.approx(plant.joints(), abs=1e-2)
        assert info.value.reply.position_mm == pytest.approx(
            irb140.forward(plant.joints()).position_mm, abs=1e-3
        )
