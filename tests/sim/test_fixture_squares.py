"""The fixture's self-centring jaws stand a leaning part upright as they clamp it."""

from __future__ import annotations

import math

import numpy as np
from simcell_helpers import make_engine

from drivers.galil.io_map import FIXTURE, FIXTURE_JAW_AXIS
from drivers.rapid.irb140 import quat_from_matrix
from plans.layout import load_layout
from sim.engine import SimEngine
from sim.part_dims import load_part_dims
from sim.settings import SimSettings

LEAN_DEG = 4.0
UPRIGHT_DEG = 0.2
CENTRED_MM = 0.2
"""What is left of the lean and the offset once clamped (the clamp holds the squared pose)."""


async def clamp_leaning_shaft(engine: SimEngine, lean_deg: float) -> np.ndarray:
    w = engine.world
    g = w.fixture_geometry
    jaw = FIXTURE.axis(FIXTURE_JAW_AXIS)
    counts_per_mm = jaw.away_sign * jaw.counts_per_unit
    radius = w.dims.shaft.base_diameter / 2
    # Jaws open 0.5 mm beyond the base: they meet it within a few physics steps, before
    # gravity has stood the shaft up by itself.
    opening = radius - g.closed_half_gap + 0.5
    engine.fixture.command(FIXTURE_JAW_AXIS, opening * counts_per_mm, True)
    await engine.run_for(3.0)
    fx, fy, fz = engine.layout.fixture.position_mm
    plate = fz - g.jaw_height
    t = math.radians(lean_deg)
    lean = np.array([[1, 0, 0], [0, math.cos(t), -math.sin(t)], [0, math.sin(t), math.cos(t)]])
    w.add_part("shaft", "shaft", (fx, fy, plate + radius * math.sin(t)), quat_from_matrix(lean))
    engine.fixture.command(FIXTURE_JAW_AXIS, 0, True)
    await engine.run_for(1.0)
    assert engine.fixture.clamped_part == "shaft"
    return w.part_matrix("shaft")


async def test_a_leaning_shaft_is_clamped_upright_and_centred() -> None:
    engine = make_engine(None)
    try:
        clamped = await clamp_leaning_shaft(engine, LEAN_DEG)
        tilt = math.degrees(math.acos(float(clamped[2, 2])))
        assert tilt < UPRIGHT_DEG
        fx, fy, _ = engine.layout.fixture.position_mm
        assert float(np.hypot(clamped[0, 3] - fx, clamped[1, 3] - fy)) < CENTRED_MM
    finally:
        engine.close()


async def test_a_part_leaning_past_what_the_jaws_square_is_clamped_as_it_is() -> None:
    settings = SimSettings()
    fixture = settings.fixture.model_copy(update={"square_max_tilt_deg": LEAN_DEG / 2})
    engine = SimEngine(
        settings.model_copy(update={"fixture": fixture}), load_layout(), load_part_dims()
    )
    try:
        clamped = await clamp_leaning_shaft(engine, LEAN_DEG)
        tilt = math.degrees(math.acos(float(clamped[2, 2])))
        assert tilt > LEAN_DEG / 2
    finally:
        engine.close()
