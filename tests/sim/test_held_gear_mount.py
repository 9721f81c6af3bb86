"""A gear carried onto the shaft in the fingers, as the supervisor mounts it: a linear move
at the arm's speed from above the tip to near the seat, then the fingers let go.

The bore's leading edge arriving within the chamfers' lead-in (clearance + tip and bore
chamfers) of the shaft's axis is guided on and slides down to its seat, even a little
tilted in the hand; arriving beyond it, it jams on the tip.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt
import pytest
from simcell_helpers import frame, grasp_flange, gripper_counts, shifted, tool_down

from drivers.rapid.irb140 import quat_from_matrix
from drivers.rapid.speeddata import V500
from sim import assembly_geometry as ag
from sim.engine import SimEngine
from sim.truth import GroundTruth

M = npt.NDArray[np.float64]

SHAFT_AT = (300.0, -250.0)
CIRCULAR_DEG = 60.0
"""Axis D at 60 deg: the fingers 120 deg apart around a disk."""
OPEN_MM = 114.5
"""Pads 32.5 mm from the axis: 20 mm wider than the small gear."""


async def _arm_to(engine: SimEngine, flange: M) -> None:
    x, y, z = (float(v) for v in flange[:3, 3])
    task = asyncio.ensure_future(
        engine.arm.move_linear((x, y, z), quat_from_matrix(flange[:3, :3]), (0, 0, 0, 0), V500)
    )
    while not task.done():
        await engine.run_for(0.02)
    task.result()


async def _step_until(engine: SimEngine, predicate: Callable[[], bool], sim_s: float) -> bool:
    end = engine.now + sim_s
    while not predicate() and engine.now < end:
        await engine.run_for(0.02)
    return predicate()


def _tilted(rotation: M, tilt_deg: float) -> M:
    t = math.radians(tilt_deg)
    about_x = np.array(
        [[1.0, 0.0, 0.0], [0.0, math.cos(t), -math.sin(t)], [0.0, math.sin(t), math.cos(t)]]
    )
    result: M = about_x @ rotation
    return result


async def _grasp_small_gear(e: SimEngine) -> None:
    """Pick the small gear, plain face up, with three fingers that stop where they touch
    (as the gripper program does)."""
    w, truth = e.world, GroundTruth(e)
    g = w.dims.small_gear
    w.add_part("small_gear", "small_gear", (450.0, 0.0, g.height + 0.5), (0.0, 1.0, 0.0, 0.0))
    await e.run_for(0.5)
    e.gripper.command("D", gripper_counts("D", CIRCULAR_DEG), True)
    for axis in "ABC":
        e.gripper.command(axis, gripper_counts(axis, OPEN_MM), True)
    await e.run_for(4.0)
    m = truth.part_matrix("small_gear")
    lower = m[:3, 3] + m[:3, 2] * g.height
    grip = grasp_flange(tool_down(0.0), (m[0, 3], m[1, 3], lower[2] + g.step_height + 9.0))
    await _arm_to(e, shifted(grip, (0.0, 0.0, 100.0)))
    await _arm_to(e, grip)
    for axis in "ABC":
        e.gripper.command(axis, gripper_counts(axis, w.gripper_geometry.course), True)
    assert await _step_until(e, lambda: e.gripper.held_part == "small_gear", 12.0)
    assert await _step_until(e, lambda: all(e.gripper.pad_pressed(a) for a in "ABC"), 5.0)
    for axis in "ABC":
        e.gripper.command(axis, e.gripper.position(axis), True)
    await e.run_for(0.5)
    await _arm_to(e, shifted(grip, (0.0, 0.0, 320.0 - grip[2, 3])))


async def _mount(e: SimEngine, leading_edge_mm: float, tilt_deg: float) -> None:
    """Carry the held gear down over the clamped shaft, its bore's leading edge that far
    off the axis (toward +y) and its axis tilted in the hand, then let go and retract."""
    w, truth = e.world, GroundTruth(e)
    g, d = w.dims.small_gear, w.dims
    flange_from_gear = np.linalg.inv(truth.flange_matrix()) @ truth.part_matrix("small_gear")
    s = truth.part_matrix("shaft")
    held = truth.part_matrix("small_gear")
    rotation = _tilted(held[:3, :3], tilt_deg)
    # Plain face up: the frame is on the top face, the leading edge g.height along its z.
    edge_from_origin = rotation[:, 2] * g.height

    def flange_at(lower_face: float) -> M:
        edge = s[:3, 3] + s[:3, 2] * lower_face + np.array([0.0, leading_edge_mm, 0.0])
        flange: M = frame(rotation, edge - edge_from_origin) @ np.linalg.inv(flange_from_gear)
        return flange

    await _arm_to(e, flange_at(d.shaft.length + 15.0))
    await e.run_for(0.5)
    # The palm stays clear of the tip: let go with the gear 25 mm above its seat.
    place = flange_at(d.shaft.base_height + 25.0)
    await _arm_to(e, place)
    for axis in "ABC":
        e.gripper.command(axis, e.gripper.position(axis), False)
    await e.run_for(0.5)
    await _arm_to(e, shifted(place, (0.0, 0.0, 60.0)))
    await e.run_for(1.5)


@pytest.mark.parametrize(
    ("of_guide", "tilt_deg", "mounted"),
    [(0.0, 0.0, True), (0.8, 1.0, True), (0.95, 1.0, True), (0.95, 2.0, True), (1.3, 0.5, False)],
)
async def test_held_gear_slides_onto_the_shaft_within_the_lead_in(
    empty_engine: SimEngine, of_guide: float, tilt_deg: float, mounted: bool
) -> None:
    e = empty_engine
    w = e.world
    w.add_part("shaft", "shaft", (*SHAFT_AT, 0.0), (1.0, 0.0, 0.0, 0.0))
    await e.run_for(0.3)
    # Clamped, as in the fixture: fixed where it stands.
    e.attachments.attach("fixture", "shaft", w.table, -1, 3000.0)
    await _grasp_small_gear(e)
    guide = ag.guide_lateral_tolerance(w.dims.small_gear, w.dims)
    await _mount(e, of_guide * guide, tilt_deg)
    truth = GroundTruth(e)
    assert truth.held_by_gripper() is None
    assert truth.mounted_on_shaft("small_gear") is mounted
    rel = ag.relation(truth.part_matrix("shaft"), truth.part_matrix("small_gear"))
    lower = ag.lower_face(rel, w.dims.small_gear)
    if mounted:
        assert lower == pytest.approx(w.dims.shaft.base_height, abs=0.5)
        assert rel.tilt_deg <= ag.max_tilt_deg(w.dims.small_gear, w.dims)
    else:
        # Jammed on the tip or knocked off: anywhere but down on the base.
        assert not (w.dims.shaft.base_height - 1.0 < lower < w.dims.shaft.base_height + 5.0)
