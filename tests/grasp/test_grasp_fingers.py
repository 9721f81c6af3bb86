"""Finger configuration per part, pad layout per configuration, the finger course."""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pytest
from grasp_located import big_gear, lying_shaft, pin_in_holder, small_gear, standing_shaft

from cell.grasp.fingers import course_problems, finger_lines, finger_travel_mm
from cell.grasp.model import LocatedPart, MeasuredSize, Orientation
from cell.grasp.planner import plan_grasp
from cell.grasp.settings import GripperGeometry
from drivers.devices.interfaces import FingerConfig
from plans.model import Part, Shape
from sim.models.gripper import GripperGeometry as SimGripper

GRIPPER = GripperGeometry()


@pytest.mark.parametrize(
    ("located", "config", "fingers"),
    [
        (lying_shaft(), FingerConfig.LONG, 3),
        (standing_shaft(), FingerConfig.CIRCULAR, 3),
        (small_gear(), FingerConfig.CIRCULAR, 3),
        (big_gear(), FingerConfig.CIRCULAR, 3),
        (pin_in_holder(), FingerConfig.SMALL, 2),
    ],
    ids=["shaft-lying", "shaft-standing", "small-gear", "big-gear", "pin"],
)
def test_configuration_per_part(
    parts: Mapping[str, Part], located: LocatedPart, config: FingerConfig, fingers: int
) -> None:
    plan = plan_grasp(located, parts[located.part])
    assert plan.config is config
    assert plan.fingers == fingers
    assert all(c.config is config for c in plan.candidates)


def test_a_small_disk_takes_two_fingers() -> None:
    washer = Part(
        name="washer",
        shape=Shape.DISK,
        dimensions={"diameter": 24.0, "thickness": 4.0},
        mass_kg=0.01,
        orientations=("flat",),
    )
    located = LocatedPart(
        "washer", Shape.DISK, 450.0, 0.0, 4.0, 0.0, MeasuredSize(24.0), Orientation.FLAT
    )
    plan = plan_grasp(located, washer)
    assert (plan.config, plan.fingers) == (FingerConfig.SMALL, 2)


def _angles(config: FingerConfig, yaw: float) -> list[float]:
    lines = finger_lines(config, yaw, (0.0, 0.0, 0.0), GRIPPER)
    # the direction each pad comes from (opposite its push), as an angle in the base frame
    return sorted(math.degrees(math.atan2(-ln.push[1], -ln.push[0])) % 360.0 for ln in lines)


def test_circular_configuration_spaces_the_pads_120_deg() -> None:
    angles = _angles(FingerConfig.CIRCULAR, 0.0)
    assert np.allclose(np.diff([*angles, angles[0] + 360.0]), 120.0)


def test_small_configuration_opposes_two_pads() -> None:
    lines = finger_lines(FingerConfig.SMALL, 30.0, (0.0, 0.0, 0.0), GRIPPER)
    # The turning pair, as the thesis's #START2 closes it.
    assert [ln.name for ln in lines] == ["A", "B"]
    assert np.allclose(lines[0].push, -lines[1].push)


def test_long_configuration_puts_a_and_b_side_by_side_facing_c() -> None:
    c, a, b = finger_lines(FingerConfig.LONG, 0.0, (0.0, 0.0, 0.0), GRIPPER)
    assert (c.name, a.name, b.name) == ("C", "A", "B")
    assert np.allclose(a.push, -c.push) and np.allclose(b.push, -c.push)
    assert math.isclose(float(np.linalg.norm(a.origin - b.origin)), 2 * GRIPPER.pair_offset_mm)


def test_course_limits_both_ways() -> None:
    widest = 2 * GRIPPER.pad_home_radius_mm
    narrowest = 2 * (GRIPPER.pad_home_radius_mm - GRIPPER.finger_course_mm)
    assert course_problems(100.0, 110.0, GRIPPER) == []
    assert "open to" in course_problems(widest, widest + 1.0, GRIPPER)[0]
    assert "close to" in course_problems(narrowest - 0.5, narrowest + 9.5, GRIPPER)[0]


def test_finger_travel_is_measured_from_home() -> None:
    assert finger_travel_mm(2 * GRIPPER.pad_home_radius_mm, GRIPPER) == 0.0
    assert math.isclose(finger_travel_mm(55.0, GRIPPER), GRIPPER.pad_home_radius_mm - 27.5)


def test_gripper_model_matches_the_emulated_gripper() -> None:
    sim = SimGripper()
    ours = GripperGeometry()
    assert ours.centre_offset_mm == sim.grip_centre_z
    assert ours.pad_home_radius_mm == sim.open_radius
    assert ours.finger_course_mm == sim.course
    assert ours.pad_width_mm == sim.pad_width
    assert ours.pad_length_mm == sim.pad_length
    assert ours.fingertip_beyond_centre_mm == sim.fingertip_beyond_centre
    assert ours.palm_length_mm == sim.palm_length
    assert ours.finger_width_mm == sim.finger_width
    assert ours.finger_thickness_mm == sim.finger_thickness + sim.pad_thickness
    assert ours.max_finger_force_n == sim.finger_force
