"""The alternative sequence's insertion, in the physics: a shaft let go base up over the
small gear clamped step up in the fixture goes down through the gear's bore and the hollow
turntable below it, and its base comes to rest on the gear's step, which seats the gear on
the shaft; carried and turned over, the shaft takes the gear with it.

A shaft whose tip arrives beyond the chamfers' lead-in (clearance + tip and bore chamfers)
stops on the gear instead.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import pybullet as p
import pytest
from simcell_helpers import make_engine

from drivers.galil.io_map import FIXTURE, FIXTURE_JAW_AXIS
from sim import assembly_geometry as ag
from sim.engine import SimEngine
from sim.models.urdf import MM

JAW = FIXTURE.axis(FIXTURE_JAW_AXIS)
OPEN_MM = 45.0
DROP_MM = 5.0
"""The shaft's tip this far above the gear's top when it is let go."""


async def _step_until(engine: SimEngine, predicate: Callable[[], bool], sim_s: float) -> bool:
    end = engine.now + sim_s
    while not predicate() and engine.now < end:
        await engine.run_for(0.02)
    return predicate()


async def _clamp_gear_step_up(engine: SimEngine) -> float:
    """The small gear clamped step up on the plate; the plate's height (mm)."""
    w = engine.world
    engine.fixture.command(JAW.letter, JAW.away_sign * OPEN_MM * JAW.counts_per_unit, True)
    await engine.run_for(3.0)
    fx, fy, fz = engine.layout.fixture.position_mm
    plate = fz - w.fixture_geometry.jaw_height
    w.add_part("small_gear", "small_gear", (fx + 1.0, fy, plate + 0.5), (1.0, 0.0, 0.0, 0.0))
    await engine.run_for(0.5)
    engine.fixture.command(JAW.letter, 0, True)
    assert await _step_until(engine, lambda: engine.fixture.clamped_part == "small_gear", 4.0)
    return plate


async def _let_shaft_go(engine: SimEngine, plate: float, off_axis_mm: float) -> None:
    """The shaft base up over the gear, its axis `off_axis_mm` from the gear's."""
    w = engine.world
    g = w.dims.small_gear
    gear = w.part_matrix("small_gear")
    tip_z = plate + g.height + DROP_MM
    origin = (
        float(gear[0, 3]) + off_axis_mm,
        float(gear[1, 3]),
        tip_z + w.dims.shaft.length,
    )
    w.add_part("shaft", "shaft", origin, (0.0, 1.0, 0.0, 0.0))
    await engine.run_for(2.0)


def _gear_on_shaft(engine: SimEngine) -> tuple[ag.AxisRelation, float]:
    w = engine.world
    rel = ag.relation(w.part_matrix("shaft"), w.part_matrix("small_gear"))
    return rel, ag.lower_face(rel, w.dims.small_gear)


@pytest.mark.slow(seconds=5)
async def test_a_shaft_let_go_off_axis_within_the_lead_in_seats_the_clamped_gear() -> None:
    engine = make_engine(None)
    try:
        w = engine.world
        d = w.dims
        plate = await _clamp_gear_step_up(engine)
        guide = ag.guide_lateral_tolerance(d.small_gear, d)
        await _let_shaft_go(engine, plate, 0.8 * guide)
        shaft = w.part_matrix("shaft")
        tip_z = float(shaft[2, 3] + shaft[2, 2] * d.shaft.length)
        # Down through the gear and the turntable's bore: 85 mm of body below the plate.
        assert tip_z < plate - (d.shaft.length - d.shaft.base_height - d.small_gear.height) + 1.0
        assert engine.assembly.seated_on("small_gear") == "shaft"
        rel, lower = _gear_on_shaft(engine)
        assert rel.lateral_mm <= ag.on_shaft_lateral_tolerance(d.small_gear, d) + 0.1
        assert lower == pytest.approx(
            d.shaft.base_height, abs=engine.settings.assembly.seat_contact_mm
        )
        assert not rel.same_direction, "the step faces the base"
    finally:
        engine.close()


@pytest.mark.slow(seconds=5)
async def test_a_shaft_beyond_the_lead_in_stops_on_the_gear() -> None:
    engine = make_engine(None)
    try:
        w = engine.world
        d = w.dims
        plate = await _clamp_gear_step_up(engine)
        guide = ag.guide_lateral_tolerance(d.small_gear, d)
        await _let_shaft_go(engine, plate, guide + 1.0)
        assert engine.assembly.seated_on("small_gear") is None
        shaft = w.part_matrix("shaft")
        tip_z = float(shaft[2, 3] + shaft[2, 2] * d.shaft.length)
        assert tip_z > plate
    finally:
        engine.close()


@pytest.mark.slow(seconds=5)
async def test_the_seated_gear_goes_with_the_shaft_when_it_is_turned_over() -> None:
    engine = make_engine(None)
    try:
        w = engine.world
        c = w.client
        d = w.dims
        plate = await _clamp_gear_step_up(engine)
        await _let_shaft_go(engine, plate, 0.0)
        assert engine.assembly.seated_on("small_gear") == "shaft"
        # A hand on the shaft (a fixed constraint to the world at its centre of mass).
        body = w.parts["shaft"].body
        com, orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
        hand = p.createConstraint(
            body,
            -1,
            -1,
            -1,
            p.JOINT_FIXED,
            [0, 0, 0],
            [0, 0, 0],
            com,
            childFrameOrientation=orn,
            physicsClientId=c,
        )
        p.changeConstraint(hand, maxForce=500.0, physicsClientId=c)
        engine.fixture.command(JAW.letter, JAW.away_sign * OPEN_MM * JAW.counts_per_unit, True)
        assert await _step_until(engine, lambda: engine.fixture.clamped_part is None, 4.0)
        # Up clear of the fixture, then a half turn about a level axis, over 1.5 s.
        steps = 150
        for k in range(1, steps + 1):
            f = k / steps
            lift = min(1.0, 2.0 * f) * 150.0 * MM
            turn = p.getQuaternionFromEuler([math.pi * max(0.0, 2.0 * f - 1.0), 0.0, 0.0])
            target = p.multiplyTransforms([0, 0, 0], turn, [0, 0, 0], orn)[1]
            p.changeConstraint(
                hand,
                jointChildPivot=[com[0], com[1], com[2] + lift],
                jointChildFrameOrientation=target,
                maxForce=500.0,
                physicsClientId=c,
            )
            await engine.run_for(0.01)
        await engine.run_for(0.5)
        shaft = w.part_matrix("shaft")
        assert float(shaft[2, 2]) > math.cos(math.radians(2.0)), "the base is down now"
        assert engine.assembly.seated_on("small_gear") == "shaft"
        rel, lower = _gear_on_shaft(engine)
        assert rel.lateral_mm <= ag.on_shaft_lateral_tolerance(d.small_gear, d) + 0.1
        assert lower == pytest.approx(
            d.shaft.base_height, abs=engine.settings.assembly.seat_tolerance_mm
        )
        gear_z = float(w.part_matrix("small_gear")[2, 3])
        assert gear_z > float(shaft[2, 3]), "the gear above the base"
    finally:
        engine.close()
