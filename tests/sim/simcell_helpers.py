"""Motion helpers for driving the emulated cell through the drivers' device classes.

The tests place the arm from ground-truth part poses (they test the sim, not vision):
"put the flange where the held part ends up at this pose" and "grasp here, tool down".
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from drivers.devices.abb_arm import AbbArm
from drivers.devices.galil_fixture import GalilFixture
from drivers.devices.galil_gripper import GalilGripper
from drivers.devices.interfaces import JointTarget, Pose
from drivers.devices.settings import FixtureSettings, GripperSettings
from drivers.galil.io_map import GRIPPER
from drivers.rapid import irb140
from drivers.rapid.settings import ArmSettings, RapidSettings
from plans.layout import load_layout
from sim.cell import SimCell
from sim.engine import SimEngine
from sim.part_dims import load_part_dims
from sim.scenario import Scenario
from sim.settings import PortSettings, SimSettings

M = npt.NDArray[np.float64]
GRIP_Z = 131.0


def gripper_counts(axis: str, units: float) -> float:
    """A gripper axis `units` mm (deg) from home, in its encoder counts (finger A counts
    down from its forward switch: `drivers.galil.io_map`)."""
    spec = GRIPPER.axis(axis)
    return spec.away_sign * units * spec.counts_per_unit


def make_engine(scenario: Scenario | None, seed: int = 1) -> SimEngine:
    """A physics engine without servers (the plants driven directly)."""
    return SimEngine(SimSettings(), load_layout(), load_part_dims(), scenario, seed)


def ephemeral_settings() -> SimSettings:
    return SimSettings(speed="max", ports=PortSettings(rapid=0, gripper=0, fixture=0, camera=0))


SLACK_S = 120.0
"""Extra time on every driver wait: on a SimTimeLoop it is sim time and costs nothing unless
a wait fails; on a plain loop (wall clock) it covers a loaded machine."""


def devices(cell: SimCell) -> tuple[AbbArm, GalilGripper, GalilFixture]:
    ports = cell.ports
    arm = AbbArm(ArmSettings(rapid=RapidSettings(port=ports["rapid"], timeout_margin_s=SLACK_S)))
    gripper = GalilGripper(GripperSettings(port=ports["gripper"], timeout_margin_s=SLACK_S))
    fixture = GalilFixture(FixtureSettings(port=ports["fixture"], timeout_margin_s=SLACK_S))
    return arm, gripper, fixture


def tool_down(yaw_rad: float) -> M:
    """Tool z down, tool x at `yaw_rad` in the table plane."""
    x = np.array([math.cos(yaw_rad), math.sin(yaw_rad), 0.0])
    z = np.array([0.0, 0.0, -1.0])
    return np.column_stack([x, np.cross(z, x), z])


def frame(rotation: M, position: npt.ArrayLike) -> M:
    t = np.eye(4)
    t[:3, :3] = rotation
    t[:3, 3] = np.asarray(position, dtype=np.float64)
    return t


def grasp_flange(rotation: M, grip_point: npt.ArrayLike) -> M:
    """Flange pose that puts the gripper centre point at `grip_point`."""
    return frame(rotation, np.asarray(grip_point) - rotation[:, 2] * GRIP_Z)


def rotation_onto(a: npt.ArrayLike, b: npt.ArrayLike) -> M:
    """The smallest rotation taking direction a onto direction b."""
    a = np.asarray(a, dtype=np.float64) / np.linalg.norm(a)
    b = np.asarray(b, dtype=np.float64) / np.linalg.norm(b)
    v = np.cross(a, b)
    s, c = float(np.linalg.norm(v)), float(a @ b)
    if s < 1e-12:
        return np.eye(3) if c > 0 else -np.eye(3) + 2 * np.outer(_perp(a), _perp(a))
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]]) / s
    angle = math.atan2(s, c)
    result: M = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)
    return result


def _perp(a: M) -> M:
    p: M = np.cross(a, [1.0, 0.0, 0.0])
    if np.linalg.norm(p) < 1e-6:
        p = np.cross(a, [0.0, 1.0, 0.0])
    result: M = p / np.linalg.norm(p)
    return result


def joints_for(flange: M, seed: tuple[float, ...]) -> tuple[float, ...]:
    q = irb140.quat_from_matrix(flange[:3, :3])
    x, y, z = (float(v) for v in flange[:3, 3])
    return irb140.inverse((x, y, z), q, seed=seed)


def pose_of(flange: M, seed: tuple[float, ...]) -> Pose:
    q = irb140.quat_from_matrix(flange[:3, :3])
    joints = joints_for(flange, seed)
    pos = flange[:3, 3]
    return Pose((float(pos[0]), float(pos[1]), float(pos[2])), q, irb140.configuration(joints))


async def joint_move(arm: AbbArm, flange: M) -> None:
    seed = arm.last_joints or (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)
    await arm.move_joints(JointTarget(joints_for(flange, seed)))  # type: ignore[arg-type]


async def linear_move(arm: AbbArm, flange: M) -> None:
    seed = arm.last_joints or (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)
    await arm.move_linear(pose_of(flange, seed))


def shifted(flange: M, offset: npt.ArrayLike) -> M:
    out = flange.copy()
    out[:3, 3] = out[:3, 3] + np.asarray(offset, dtype=np.float64)
    return out
