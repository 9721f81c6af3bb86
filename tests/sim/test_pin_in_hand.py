"""The pin in the hand: the pads square it however the first of them to touch leaned it in
its holder's bore, it stays square through the lift, and the cross-hole takes it without
a blow that tips it in the fingers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from simcell_helpers import GRIP_Z, frame, gripper_counts, make_engine, rotation_onto, tool_down
from test_fixture_squares import clamp_leaning_shaft
from test_grasp import _arm_to

from drivers.galil.io_map import FINGER_ROTATION_DEG, GRIPPER
from sim import assembly_geometry as ag
from sim.engine import SimEngine
from sim.scenario import builtin_scenario, pin_in_holder_pose

ACROSS_DEG = 0.05
"""Lean of the pin toward either facing pad once they hold it: none, they squeeze it flat."""
ALONG_DEG = 1.3
"""Lean along the pads (about their closing line), which two facing pads do not square: no
more than the holder's bore let the pin lean (test_pin_holder_and_hole.HOLDER_LEAN_DEG)."""
PUSHED_DEG = 0.5
"""The first pad pushed the pin over in the bore by at least this before the second came."""
FIRST_PAD_AHEAD_MM = 8.0
"""Finger B starts this much further closed than A, so it touches the pin alone first."""
FINGERTIP_DOWN_MM = 9.0
"""Fingertips this far down the pin from its top, as the planned grasp puts them."""
AIM_DEG = 1.4
"""The hand's yaw off the cross-hole's axis as it pushes (the demo's runs: 0.1-1.9 deg among
those the hole takes, 1.8 deg + 0.5 deg slack)."""
AIM_OFF_MM = 0.6
"""The pin's middle off the hole's axis at the start of the push (the lead-in: 0.75 mm)."""
SHORT_MM = 3.0
"""The push ends with the pin's middle this short of the shaft's axis, the fingertips clear
of the shaft (they hold 9 mm of the pin, 7 mm stand out of a centred one)."""
TURN_SLACK_DEG = 0.5
"""The pin's turn in the fingers beyond its angle to the hole as the push began: the hand,
still aimed off the hole, drags it on the walls as it goes in (0.41 deg measured with the
rigid clamp, where the shaft no longer yields to it)."""
KNOCK_DEG = 1.0
"""The clamped shaft's tilt the entering pin may cause: the hand's push on the walls moves it
by a few tenths of a degree in the clamp; the blow of the pin's end on the hole's edge, when
the rules judged the pin only once that end was on it, tipped it by over 2 deg."""


def _tilt_deg(a: np.ndarray, b: np.ndarray) -> float:
    return math.degrees(math.acos(min(1.0, abs(float(a @ b)))))


async def _close_stopping_at_touch(e: SimEngine, axes: tuple[str, ...], sim_s: float) -> float:
    """Close the fingers as #START2 does, each stopped at its first touch; the pin's largest
    lean (world) while only some of them touched it."""
    stopped: set[str] = set()
    lean = 0.0
    end = e.now + sim_s
    for axis in axes:
        e.gripper.command(axis, gripper_counts(axis, GRIPPER.axis(axis).travel + 0.2), True)
    while e.now < end and e.gripper.held_part is None:
        for axis in axes:
            pad = GRIPPER.inputs[f"tactile_{axis.lower()}"]
            if axis not in stopped and e.gripper.digital_input(pad) == 0:
                e.gripper.command(axis, e.gripper.position(axis), True)
                stopped.add(axis)
        if stopped:
            lean = max(lean, _tilt_deg(e.world.part_matrix("pin")[:3, 2], np.array([0, 0, 1.0])))
        await e.run_for(e.world.dt)
    return lean


async def _grasp_pin(e: SimEngine) -> tuple[np.ndarray, np.ndarray, float]:
    """Fingers A and B (configuration 3) closed on the pin in its holder, B first; the grip
    point, the tool's rotation and the pin's largest lean before A touched it."""
    w = e.world
    pin = w.part_matrix("pin")
    top = pin[:3, 3] + pin[:3, 2] * w.dims.pin.length / 2 * np.sign(pin[2, 2])
    down = FINGERTIP_DOWN_MM - w.gripper_geometry.fingertip_beyond_centre
    grip = top - np.array([0.0, 0.0, down])
    rot = tool_down(0.0)
    e.gripper.command("D", gripper_counts("D", FINGER_ROTATION_DEG[3]), True)
    open_mm = w.gripper_geometry.open_radius - (w.dims.pin.diameter / 2 + 7.0)
    e.gripper.command("A", gripper_counts("A", open_mm), True)
    e.gripper.command("B", gripper_counts("B", open_mm + FIRST_PAD_AHEAD_MM), True)
    await _arm_to(e, grip + np.array([0.0, 0.0, GRIP_Z + 60.0]), rot)
    await e.run_for(11.0)  # the fingers' preshape at 14.5 mm/s
    await _arm_to(e, grip + np.array([0.0, 0.0, GRIP_Z]), rot)
    lean = await _close_stopping_at_touch(e, ("A", "B"), 3.0)
    assert e.gripper.held_part == "pin"
    await e.run_for(0.3)
    await _arm_to(e, grip + np.array([0.0, 0.0, GRIP_Z + 100.0]), rot)
    await e.run_for(0.3)
    assert w.part_matrix("pin")[2, 3] > top[2] + 60.0  # out of the holder, in the hand
    return grip, rot, lean


async def test_the_pads_square_a_pin_the_first_of_them_leaned_in_its_bore() -> None:
    e = make_engine(builtin_scenario("plain"))
    try:
        w = e.world
        squared: list[tuple[float, float]] = []

        def leans() -> None:
            """(toward a pad, along the pads) in degrees: A and B close along tool y."""
            if e.gripper.held_part == "pin" and not squared:
                axis = w.flange_matrix()[:3, :3].T @ w.part_matrix("pin")[:3, 2]
                squared.append(
                    (math.degrees(math.asin(abs(axis[1]))), math.degrees(math.asin(abs(axis[0]))))
                )

        e.after_step.append(leans)
        _, _, lean = await _grasp_pin(e)
        assert lean > PUSHED_DEG
        across, along = squared[0]
        assert across < ACROSS_DEG and along < ALONG_DEG
        axis = w.flange_matrix()[:3, :3].T @ w.part_matrix("pin")[:3, 2]
        lifted = (math.degrees(math.asin(abs(axis[1]))), math.degrees(math.asin(abs(axis[0]))))
        assert lifted == pytest.approx((across, along), abs=0.05)
    finally:
        e.close()


async def test_a_pin_entering_off_the_holes_axis_is_not_tipped_in_the_fingers() -> None:
    e = make_engine(None)
    try:
        w = e.world
        shaft = await clamp_leaning_shaft(e, 0.0)
        position, quaternion = pin_in_holder_pose(e.layout, w.dims, 20.0)
        w.add_part("pin", "pin", position, quaternion)
        await e.run_for(0.5)
        await _grasp_pin(e)
        flange_from_pin = np.linalg.inv(w.flange_matrix()) @ w.part_matrix("pin")
        hole = shaft[:3, 3] + shaft[:3, 2] * w.dims.shaft.cross_hole_z
        axis = shaft[:3, 0]
        # Pushed away from the robot's base, tool x up, the hand's yaw AIM_DEG off the hole.
        direction = axis if float(axis[:2] @ hole[:2]) >= 0 else -axis
        yaw = math.radians(AIM_DEG)
        turn = np.array(
            [[math.cos(yaw), -math.sin(yaw), 0.0], [math.sin(yaw), math.cos(yaw), 0.0], [0, 0, 1]]
        )
        tool_z = turn @ direction
        tool_x = np.array([0.0, 0.0, 1.0])
        rot = np.column_stack([tool_x, np.cross(tool_z, tool_x), tool_z])
        # Straighten the pin's small lean in the hand: aimed by the tool, as the cycle aims it.
        pin_axis = rot @ flange_from_pin[:3, 2]
        square = tool_z if float(pin_axis @ tool_z) > 0 else -tool_z
        rot = rotation_onto(pin_axis, square) @ rot
        side = np.cross(np.array([0.0, 0.0, 1.0]), direction)
        end = hole - direction * SHORT_MM + side * AIM_OFF_MM
        insert = frame(rot, end - rot @ flange_from_pin[:3, 3])
        stand = insert[:3, 3] - tool_z * 40.0
        await _arm_to(e, stand + np.array([0.0, 0.0, 100.0]), rot)
        await _arm_to(e, stand, rot)
        await e.run_for(0.3)
        in_hand_before = np.linalg.inv(w.flange_matrix()) @ w.part_matrix("pin")
        standing = w.part_matrix("shaft")
        _, aim, _ = ag.pin_relation(standing, w.part_matrix("pin"), w.dims.shaft.cross_hole_z)
        assert aim > AIM_DEG - 0.1  # the pin does come at the hole that far off its axis
        worst_hand = 0.0
        worst_knock = 0.0

        def watch() -> None:
            nonlocal worst_hand, worst_knock
            now = np.linalg.inv(w.flange_matrix()) @ w.part_matrix("pin")
            worst_hand = max(worst_hand, _tilt_deg(now[:3, 2], in_hand_before[:3, 2]))
            worst_knock = max(
                worst_knock, _tilt_deg(w.part_matrix("shaft")[:3, 2], standing[:3, 2])
            )

        e.after_step.append(watch)
        await _arm_to(e, insert[:3, 3], rot)
        await e.run_for(0.2)
        e.after_step.remove(watch)
        # The hole turned the pin onto its axis in the fingers (the hand's aim error), no more.
        assert worst_hand < aim + TURN_SLACK_DEG
        assert worst_knock < KNOCK_DEG
        for axis_name in "BC":
            e.gripper.command(axis_name, e.gripper.position(axis_name), False)
        await e.run_for(0.3)
        assert e.attachments.find("shaft", "pin") is not None
    finally:
        e.close()
