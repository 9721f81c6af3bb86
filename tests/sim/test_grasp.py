"""Honest grasps and mounts: contact decides, not the command."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest
from simcell_helpers import gripper_counts

from drivers.galil.io_map import GRIPPER
from drivers.rapid.irb140 import quat_from_matrix
from drivers.rapid.speeddata import V500
from sim.assembly_geometry import guide_lateral_tolerance
from sim.engine import SimEngine
from sim.truth import GroundTruth

COURSE = GRIPPER.axis("A").travel


async def _arm_to(engine: SimEngine, position: np.ndarray, rotation: np.ndarray) -> None:
    task = asyncio.ensure_future(
        engine.arm.move_linear(tuple(position), quat_from_matrix(rotation), (0, 0, 0, 0), V500)
    )
    while not task.done():
        await engine.run_for(0.05)
    task.result()


async def _step_until(engine: SimEngine, predicate, sim_s: float) -> bool:  # type: ignore[no-untyped-def]
    """Step until predicate() holds or sim_s of sim time passed; whether it held."""
    end = engine.now + sim_s
    while not predicate() and engine.now < end:
        await engine.run_for(0.02)
    return bool(predicate())


def _down(axis: np.ndarray) -> np.ndarray:
    x = np.cross([0.0, 0.0, 1.0], axis)
    x /= np.linalg.norm(x)
    z = np.array([0.0, 0.0, -1.0])
    return np.column_stack([x, np.cross(z, x), z])


async def grasp_shaft(e: SimEngine) -> tuple[np.ndarray, np.ndarray]:
    """Arm over the plain scenario's shaft, the fingers closing on it; the grip point and
    the tool's rotation."""
    s = GroundTruth(e).part_matrix("shaft")
    grip = s[:3, 3] + s[:3, 2] * 60.0 + np.array([0.0, 0.0, 2.0])
    rot = _down(s[:3, 2])
    for axis in "ABC":
        e.gripper.command(axis, gripper_counts(axis, 120.0), True)
    await _arm_to(e, grip + np.array([0, 0, 131.0 + 80.0]), rot)
    await e.run_for(8.0)
    await _arm_to(e, grip + np.array([0, 0, 131.0]), rot)
    for axis in "ABC":
        e.gripper.command(axis, gripper_counts(axis, COURSE), True)
    return grip, rot


async def test_closed_gripper_lifts_the_shaft_and_drops_it_when_released(
    plain_engine: SimEngine,
) -> None:
    e, truth = plain_engine, GroundTruth(plain_engine)
    grip, rot = await grasp_shaft(e)
    assert await _step_until(e, lambda: e.gripper.held_part == "shaft", 12.0)
    await e.run_for(1.0)
    assert all(e.gripper.digital_input(n) == 0 for n in (1, 2, 3))
    before = truth.part("shaft").position_mm[2]
    await _arm_to(e, grip + np.array([0, 0, 131.0 + 150.0]), rot)
    await e.run_for(0.5)
    assert truth.part("shaft").position_mm[2] == pytest.approx(before + 150.0, abs=2.0)
    for axis in "ABC":
        e.gripper.command(axis, e.gripper.position(axis), False)
    await e.run_for(1.5)
    assert e.gripper.held_part is None
    assert truth.part("shaft").position_mm[2] < 40.0


async def test_closing_on_air_trips_no_tactile_input(empty_engine: SimEngine) -> None:
    e = empty_engine
    for axis in "ABC":
        e.gripper.command(axis, gripper_counts(axis, COURSE + 5.0), True)
    # Every finger at the end of its course: A on its reverse switch, B and C forward.
    g = e.gripper
    ends = ((g.reverse_limit, "A"), (g.forward_limit, "B"), (g.forward_limit, "C"))
    assert await _step_until(e, lambda: all(limit(a) for limit, a in ends), 15.0)
    await e.run_for(0.5)
    assert [e.gripper.digital_input(n) for n in (1, 2, 3)] == [1, 1, 1]
    assert e.gripper.held_part is None


# Offsets as fractions of the lead-in tolerance the part dimensions give (clearance + the
# tip's and the bore's chamfers): inside it the chamfers guide the bore on, beyond it not.
@pytest.mark.parametrize(("of_guide", "mounted"), [(0.0, True), (0.8, True), (1.4, False)])
async def test_gear_mounts_only_when_its_bore_is_aligned(
    empty_engine: SimEngine, of_guide: float, mounted: bool
) -> None:
    e = empty_engine
    w = e.world
    offset_mm = of_guide * guide_lateral_tolerance(w.dims.small_gear, w.dims)
    w.add_part("shaft", "shaft", (100.0, -300.0, 0.5), (1.0, 0.0, 0.0, 0.0))
    await e.run_for(0.5)
    s = w.part_matrix("shaft")
    # Plain face up (step toward the base), released 30 mm above the shaft's tip.
    w.add_part(
        "small_gear", "small_gear", (s[0, 3] + offset_mm, s[1, 3], 165.0), (0.0, 1.0, 0.0, 0.0)
    )
    await e.run_for(2.0)
    truth = GroundTruth(e)
    assert truth.mounted_on_shaft("small_gear") is mounted
    lower_face = truth.part("small_gear").position_mm[2] - w.dims.small_gear.height
    if mounted:
        assert lower_face == pytest.approx(s[2, 3] + w.dims.shaft.base_height, abs=0.5)
    else:
        # Jammed on the tip or fallen beside the shaft: anywhere but down on the base.
        rel_z = lower_face - s[2, 3]
        assert not (w.dims.shaft.base_height - 1.0 < rel_z < w.dims.shaft.base_height + 5.0)
