"""Finger configurations: which one a part needs, and where each pad closes.

Gripper model (tool frame: x, y across the palm, z out of the flange, pointing down in a
grasp), as the emulated gripper is built (`sim/models/gripper.py`), with the finger letters of
`drivers.galil.io_map`. Finger C is fixed to the palm on the +x side and closes along -x
through the gripper axis. Fingers A and B sit opposite C and turn symmetrically by the
configuration's rotation theta (`FINGER_ROTATION_DEG`: 0, 60, 90 deg) to 180 -/+ theta,
closing toward the axis: at 0 deg they sit side by side facing C (config 1, long parts), at
60 deg the three pads are 120 deg apart (config 2, round parts), at 90 deg A and B face each
other and C stays open (config 3, two fingers, small parts: the thesis's #START2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from cell.grasp.settings import GraspSettings, GripperGeometry
from drivers.devices.interfaces import FingerConfig
from drivers.galil.io_map import FINGER_ROTATION_DEG, FIXED_FINGER, TURNING_FINGERS
from plans.model import Shape

Vector = npt.NDArray[np.float64]

FINGER_COUNT: dict[FingerConfig, int] = {
    FingerConfig.LONG: 3,
    FingerConfig.CIRCULAR: 3,
    FingerConfig.SMALL: 2,
}


def choose_config(
    shape: Shape, width_mm: float, height_mm: float, length_mm: float, settings: GraspSettings
) -> FingerConfig:
    """The configuration of CELL_REFERENCE for a part's shape and size as it lies.

    `width_mm` is the part's extent across the grasp, `height_mm` its height above its
    support, `length_mm` its longest extent on the table.
    """
    small = settings.small_part_max_mm
    if shape is Shape.PIN or (width_mm < small and height_mm < small and length_mm < small):
        return FingerConfig.SMALL
    if length_mm >= settings.long_part_min_aspect * width_mm:
        return FingerConfig.LONG
    if shape is Shape.BOX:
        # A block is held on two opposite faces; configuration 1 puts one pad on one face
        # and two on the other.
        return FingerConfig.LONG
    return FingerConfig.CIRCULAR


@dataclass(frozen=True)
class FingerLine:
    """One pad's closing line in the base frame (horizontal)."""

    name: str
    origin: Vector
    """The point of the closing line at the gripper centre height nearest the gripper axis."""
    push: Vector
    """Unit direction the pad moves (and pushes the part) while closing."""

    @property
    def lateral(self) -> Vector:
        """Unit vector across the pad, horizontal (z x push)."""
        out: Vector = np.cross(np.array([0.0, 0.0, 1.0]), self.push)
        return out

    def preshape_centre(self, opening_mm: float, gripper: GripperGeometry) -> Vector:
        """Where the pad's middle is with the fingers preshaped to `opening_mm`."""
        back = opening_mm / 2.0 + gripper.finger_thickness_mm / 2.0
        out: Vector = self.origin - back * self.push
        return out


def tool_axes(yaw_deg: float) -> tuple[Vector, Vector]:
    """Tool x and y in the base frame for a tool pointing down turned by `yaw_deg`."""
    a = math.radians(yaw_deg)
    return np.array([math.cos(a), math.sin(a), 0.0]), np.array([math.sin(a), -math.cos(a), 0.0])


def finger_lines(
    config: FingerConfig,
    yaw_deg: float,
    centre: tuple[float, float, float],
    gripper: GripperGeometry,
) -> tuple[FingerLine, ...]:
    """The closing lines of the fingers a configuration uses."""
    x, y = tool_axes(yaw_deg)
    c = np.asarray(centre, dtype=np.float64)
    theta = math.radians(FINGER_ROTATION_DEG[int(config)])
    offset = gripper.pair_offset_mm if config is FingerConfig.LONG else 0.0
    # The pair comes from 180 - theta and 180 + theta (tool frame), both toward the axis.
    first, second = TURNING_FINGERS
    a = FingerLine(first, c + offset * y, math.cos(theta) * x - math.sin(theta) * y)
    b = FingerLine(second, c - offset * y, math.cos(theta) * x + math.sin(theta) * y)
    if FINGER_COUNT[config] == 2:
        return (a, b)
    return (FingerLine(FIXED_FINGER, c.copy(), -x), a, b)


def symmetry_period_deg(config: FingerConfig) -> float:
    """Yaw after which a configuration's pad pattern repeats on a round part."""
    return 180.0 if FINGER_COUNT[config] == 2 else 120.0


def finger_travel_mm(opening_mm: float, gripper: GripperGeometry) -> float:
    """Preshape position of each finger from home for an opening (gap between pads)."""
    return gripper.pad_home_radius_mm - opening_mm / 2.0


def course_problems(size_mm: float, opening_mm: float, gripper: GripperGeometry) -> list[str]:
    """Why the fingers cannot preshape to `opening_mm` and close on `size_mm` (empty: fine)."""
    problems: list[str] = []
    widest = 2.0 * gripper.pad_home_radius_mm
    narrowest = 2.0 * (gripper.pad_home_radius_mm - gripper.finger_course_mm)
    if opening_mm > widest:
        problems.append(
            f"size outside the finger course: needs a {opening_mm:.1f} mm opening, the "
            f"fingers open to {widest:.1f} mm"
        )
    if size_mm < narrowest:
        problems.append(
            f"size outside the finger course: the part is {size_mm:.1f} mm across, the "
            f"fingers close to {narrowest:.1f} mm"
        )
    return problems
