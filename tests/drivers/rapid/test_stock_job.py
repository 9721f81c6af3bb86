"""The arm's part of a job through the driver against the emulated stock server (Listing D.2).

Joint moves to the search poses, a linear descent and a linear return to joints, the
pin-hole inspection views (camera level with the hole, rolled 6 deg: four-component
quaternions) and a tilted approach whose FlexCell-format message is 82 characters.
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from dataclasses import dataclass

import numpy as np
import pytest

from cell.supervisor.motions import quat_from_matrix
from cell.vision.pinhole import inspection_pose
from cell.vision.settings import VisionSettings
from drivers.devices.abb_arm import AbbArm, TargetNotReached
from drivers.devices.interfaces import JointTarget, Pose
from drivers.rapid import irb140
from drivers.rapid.compact import STOCK_MESSAGE_MAX
from drivers.rapid.protocol import ServerProgram, cartesian_message
from drivers.rapid.settings import ArmSettings, RapidSettings
from drivers.rapid.speeddata import V500, V1000
from sim.arm_plant import KinematicArm
from sim.rapid_server import RapidServer, RapidServerSettings

HOME = (0.0, 0.0, 0.0, 0.0, 30.0, 0.0)
POS1 = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)
POS2 = (-45.0, 0.0, 0.0, 0.0, 90.0, 0.0)
POS3 = (-90.0, 0.0, 0.0, 0.0, 90.0, 0.0)
FIXTURE_XY = (330.0, 380.0)
HOLE_Z_MM = 231.5
TILTED = (-55.0, -36.0, -4.0, -84.0, -60.0, -41.0)
NEAR_TILTED = (-50.0, -30.0, -4.0, -84.0, -60.0, -41.0)


@dataclass(frozen=True)
class Step:
    kind: str
    """joints (MoveAbsJ), linear_to_joints (type 2) or linear (type 3)."""
    joints: irb140.Joints | None = None
    pose: Pose | None = None


def inspection_view(azimuth_deg: float) -> Pose:
    camera = inspection_pose(FIXTURE_XY, HOLE_Z_MM, azimuth_deg, 200.0, 6.0)
    rotation = camera[:3, :3]
    flange = camera[:3, 3] - rotation @ np.array(VisionSettings().mount.offset_mm)
    x, y, z = (float(v) for v in flange)
    return Pose((x, y, z), quat_from_matrix(rotation))


def configured(pose: Pose, start: irb140.Joints) -> tuple[Pose, irb140.Joints]:
    """The pose with the configuration a straight path from `start` reaches, and its joints."""
    joints = irb140.inverse(pose.position_mm, pose.quaternion, seed=start)
    return Pose(pose.position_mm, pose.quaternion, irb140.configuration(joints)), joints


def job() -> list[Step]:
    steps = [Step("joints", joints=j) for j in (HOME, POS1, POS2, POS3)]
    above = irb140.forward(POS3)
    x, y, z = above.position_mm
    steps.append(Step("linear", pose=Pose((x, y, z - 100.0), above.quaternion, above.config)))
    steps.append(Step("linear_to_joints", joints=POS3))
    first, second = inspection_view(-90.0), inspection_view(-60.0)
    first_joints = irb140.inverse(first.position_mm, first.quaternion, seed=HOME)
    steps.append(Step("joints", joints=first_joints))
    second_pose, second_joints = configured(second, first_joints)
    steps.append(Step("linear", pose=second_pose))
    closer = Pose(
        (second.position_mm[0] - 20.0, second.position_mm[1], second.position_mm[2]),
        second.quaternion,
    )
    steps.append(Step("linear", pose=configured(closer, second_joints)[0]))
    steps.append(Step("joints", joints=NEAR_TILTED))
    tilted = irb140.forward(TILTED)
    tilted_pose = Pose(tilted.position_mm, tilted.quaternion)
    steps.append(Step("linear", pose=configured(tilted_pose, NEAR_TILTED)[0]))
    steps.append(Step("joints", joints=HOME))
    return steps


async def run(arm: AbbArm, steps: list[Step]) -> None:
    await arm.connect()
    for step in steps:
        if step.kind == "joints":
            assert step.joints is not None
            await arm.move_joints(JointTarget(step.joints))
        elif step.kind == "linear_to_joints":
            assert step.joints is not None
            await arm.move_linear_to_joints(JointTarget(step.joints))
        else:
            assert step.pose is not None
            await arm.move_linear(step.pose)


@pytest.fixture
async def stock() -> AsyncIterator[RapidServer]:
    settings = RapidServerSettings(port=0, program="stock", receive_timeout_s=1.0)
    async with RapidServer(KinematicArm(HOME), settings) as server:
        yield server


def driver(server: RapidServer, program: ServerProgram) -> AbbArm:
    rapid = RapidSettings(port=server.port, server=program, reply_timeout_s=2.0)
    return AbbArm(ArmSettings(rapid=rapid))


def test_the_job_has_targets_the_flexcell_format_writes_over_80_characters() -> None:
    lengths = [
        len(cartesian_message(s.pose.position_mm, s.pose.quaternion, s.pose.config))
        for s in job()
        if s.pose is not None
    ]
    assert max(lengths) > STOCK_MESSAGE_MAX
    views = [inspection_view(a) for a in (-90.0, -60.0)]
    assert all(sum(abs(q) > 0.01 for q in v.quaternion) == 4 for v in views)


async def test_the_arms_part_of_a_job_runs_through_the_stock_server(stock: RapidServer) -> None:
    steps = job()
    arm = driver(stock, "stock")
    await run(arm, steps)

    plant = stock.plant
    assert plant.joints() == HOME
    assert all(len(m.command) <= STOCK_MESSAGE_MAX for m in stock.motions)
    expected = [("MoveAbsJ", V1000) if s.kind == "joints" else ("MoveL", V500) for s in steps]
    assert [(m.instruction, m.speed) for m in stock.motions] == expected
    # Only the connect's pose query is something the listing does not know.
    assert [(e.number, e.kind) for e in stock.events] == [(4800, "undefined_movement_type")]
    assert stock.program_running


async def test_a_client_set_to_flexcell_is_caught_on_the_stale_target(stock: RapidServer) -> None:
    arm = driver(stock, "flexcell")
    with pytest.raises(TargetNotReached, match="refused or could not reach"):
        await run(arm, job())
    # The 82-character message was cut at 80; the server re-ran the previous joint move.
    assert stock.motions[-1].instruction == "MoveAbsJ"
    assert stock.plant.joints() == NEAR_TILTED
