"""The carry from the lift to over the fixture keeps the hanging part clear of the housing.

The case is the plain scenario's fix_shaft (seed 3): the shaft taken lying by its body, the
tool nearly horizontal, so the shaft hangs below the gripper. A single joint move from the
lift straight to the approach swept it 38 mm into the fixture's housing on the way (the
emulated gripper's finger was pushed open and, with realistic motion times, the part lost).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cell.settings import Settings
from cell.supervisor.motions import Frame3, Held, Motions
from drivers.devices.interfaces import Pose
from drivers.rapid import irb140
from plans.loader import load_layout, load_plan

PLAN = Path(__file__).parents[2] / "plans" / "shaft_gear_pin.yaml"
# Recorded in the emulated cell at the end of fix_shaft's lift (plain, seed 3).
LIFT_JOINTS = (1.338061817567, 23.271564134371, 33.457154075869, 0.0, 33.27128179, -43.862132228)
SHAFT_AT_LIFT = (
    (462.54459023475647, -31.86933323740959, 176.07071995735168),
    (0.6444050817594823, -0.3842248496915814, -0.6416128509594196, -0.15951897995461967),
)
APPROACH_JOINTS = (49.0283, 45.0611, 47.3901, 0.0001, -99.294, 90.0)
"""Where the old carry went: the approach over the fixture, solved nearest in move time."""


@pytest.fixture(scope="module")
def motions() -> Motions:
    plan = load_plan(PLAN)
    s = Settings()
    return Motions(
        load_layout(),
        s.supervisor.motion,
        s.grasp.gripper.centre_offset_mm,
        s.vision.mount.offset_mm,
        plan.part_map,
    )


def flange_at(joints: tuple[float, ...]) -> Pose:
    pose = irb140.forward(joints)
    return Pose(pose.position_mm, pose.quaternion)


@pytest.fixture(scope="module")
def held(motions: Motions) -> Held:
    position, quaternion = SHAFT_AT_LIFT
    part = Frame3(irb140.matrix_from_quat(quaternion), np.array(position))
    return Held.at_grasp(motions.parts["shaft"], part, flange_at(LIFT_JOINTS))


def test_the_direct_joint_move_to_the_approach_sweeps_the_shaft_through_the_housing(
    motions: Motions, held: Held
) -> None:
    assert motions.carry_gap(held, LIFT_JOINTS, APPROACH_JOINTS) < -30.0


def test_the_carry_keeps_the_hanging_shaft_over_the_housing(motions: Motions, held: Held) -> None:
    clearance = motions.s.transfer_clearance_mm
    lift = motions.lifted_clear(held, flange_at(LIFT_JOINTS))
    assert motions.lowest_point(held, lift)[2] >= motions.fixture_top_z + clearance - 1e-6
    start = motions.nearest_in_front(lift, LIFT_JOINTS)[0]
    approach = flange_at(APPROACH_JOINTS)
    carry = motions.carry(held, start, approach)
    assert carry is not None
    joints, over = carry
    assert motions.carry_gap(held, start, joints) >= clearance - 1e-6
    # In front of axis 1, as the fixture is; over the approach, then straight down to it.
    assert not irb140.configuration(joints)[3] & 4
    assert over.position_mm[:2] == approach.position_mm[:2]
    assert over.position_mm[2] >= approach.position_mm[2]
    x, y, top = over.position_mm
    for z in np.linspace(top, approach.position_mm[2], 9):
        lowest = motions.lowest_point(held, Pose((x, y, float(z)), approach.quaternion))
        assert lowest[2] >= motions.fixture_top_z + clearance - 1e-6


def test_no_joint_target_has_the_arm_reaching_over_backwards(motions: Motions) -> None:
    # Over the fixture (azimuth 49 deg) at the transfer height, this orientation is reached
    # only with axis 1 at -131 deg, the arm over its back: never a target.
    approach = flange_at(APPROACH_JOINTS)
    x, y, _ = approach.position_mm
    raised = Pose((x, y, 300.0), approach.quaternion)
    every = irb140.inverse_all(raised.position_mm, raised.quaternion)
    assert every
    assert all(math.isclose(j[0], -131.0, abs_tol=0.1) for j in every)
    assert motions.nearest_in_front(raised, LIFT_JOINTS) == []
    for pose in (approach, flange_at(LIFT_JOINTS)):
        found = motions.nearest_in_front(pose, LIFT_JOINTS)
        assert found
        assert all(not irb140.configuration(joints)[3] & 4 for joints in found)
