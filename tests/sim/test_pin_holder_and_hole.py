"""The pin where the cell keeps it and where it ends: upright in its holder whatever pushes
it, and, once let go with its middle inside the cross-hole, fixed to the shaft."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest
from simcell_helpers import make_engine
from test_fixture_squares import clamp_leaning_shaft

from drivers.rapid.irb140 import quat_from_matrix
from sim import assembly_geometry as ag
from sim.operator import Operator, OperatorError
from sim.scenario import builtin_scenario

HOLDER_LEAN_DEG = 1.3
"""The 4.8 mm bore (a 16-gon: 4.9 mm across its corners) leaves the 4.5 mm pin 0.4 mm over
its 20 mm depth: 1.1 deg at most (the cross-hole allows 1.8)."""
PUSH_N = 2.0
"""About what a pad presses with when it stops on its first touch (tactile threshold 1 N)."""


def _tilt_deg(matrix: np.ndarray) -> float:
    return math.degrees(math.acos(min(1.0, abs(float(matrix[2, 2])))))


async def test_a_pad_pushing_the_pin_cannot_tip_it_in_its_holder() -> None:
    engine = make_engine(builtin_scenario("plain"))
    try:
        w = engine.world
        body = w.parts["pin"].body
        worst = 0.0
        for direction in ((1.0, 0.0), (0.0, 1.0), (-0.7071, 0.7071)):
            for _ in range(int(0.3 / w.dt)):
                m = w.part_matrix("pin")
                top = m[:3, 3] + m[:3, 2] * (w.dims.pin.length / 2 - 1.0)
                force = (PUSH_N * direction[0], PUSH_N * direction[1], 0.0)
                p.applyExternalForce(
                    body, -1, force, tuple(top / 1000.0), p.WORLD_FRAME, physicsClientId=w.client
                )
                engine.step()
                worst = max(worst, _tilt_deg(w.part_matrix("pin")))
        assert worst < HOLDER_LEAN_DEG
        assert worst > 0.05  # it was pushed: the bore, not stiction, kept it upright
    finally:
        engine.close()


async def test_a_pin_let_go_in_the_cross_hole_leaning_in_its_corners_is_seated() -> None:
    engine = make_engine(None)
    try:
        w = engine.world
        d = w.dims
        w.add_part("shaft", "shaft", (300.0, -250.0, w.layout.table_z_mm), (1.0, 0.0, 0.0, 0.0))
        await engine.run_for(0.2)
        shaft = w.part_matrix("shaft")
        hole = shaft[:3, 3] + shaft[:3, 2] * d.shaft.cross_hole_z
        # Along the hole (the shaft's x), 2.4 deg off it towards a corner of the square
        # channel: more than a round hole's 1.8 deg + slack, as PyBullet lets a pin lie.
        lean = math.radians(2.4)
        axis = np.array([math.cos(lean), math.sin(lean) * 0.7071, math.sin(lean) * 0.7071])
        z = axis / np.linalg.norm(axis)
        x = np.cross([0.0, 1.0, 0.0], z)
        x /= np.linalg.norm(x)
        rotation = np.column_stack([x, np.cross(z, x), z])
        centre = hole + np.array([1.5, 0.0, 0.0])
        w.add_part("pin", "pin", tuple(float(v) for v in centre), quat_from_matrix(rotation))
        # The rules alone, before PyBullet pushes the pin about: they judge it as it lies.
        engine.assembly.step(w.dt)
        assert engine.attachments.find("shaft", "pin") is not None
        pin = w.part_matrix("pin")
        assert _tilt_deg(pin) > 85.0  # lying along the hole, not standing
        assert abs(float(pin[:3, 2] @ shaft[:3, 0])) > math.cos(math.radians(0.01))
    finally:
        engine.close()


async def test_the_operator_pushes_a_pin_that_missed_through_the_clamped_shafts_hole() -> None:
    engine = make_engine(None)
    try:
        w = engine.world
        w.add_part("pin", "pin", (300.0, -250.0, w.layout.table_z_mm + 3.0), (1.0, 0.0, 0.0, 0.0))
        operator = Operator(engine)
        with pytest.raises(OperatorError, match="no shaft in the fixture"):
            operator.insert_pin("pin")
        shaft = await clamp_leaning_shaft(engine, 0.5)
        operator.insert_pin("pin")
        await engine.run_for(0.2)
        assert engine.attachments.find("shaft", "pin") is not None
        off_axis, tilt, along = ag.pin_relation(
            w.part_matrix("shaft"), w.part_matrix("pin"), w.dims.shaft.cross_hole_z
        )
        assert off_axis < 0.1 and tilt < 0.1 and along < 0.1
        assert float(np.linalg.norm(w.part_matrix("shaft")[:3, 3] - shaft[:3, 3])) < 0.1
        # Seated 3 mm off centre (the check wants 4 mm showing each side): slid back.
        engine.attachments.detach_part_from("shaft", "pin")
        m = w.part_matrix("pin")
        off = m[:3, 3] + m[:3, 2] * 3.0
        w.set_body_pose(
            w.parts["pin"].body, tuple(float(v) for v in off), quat_from_matrix(m[:3, :3])
        )
        engine.assembly.step(w.dt)
        assert engine.attachments.find("shaft", "pin") is not None
        operator.insert_pin("pin")
        await engine.run_for(0.2)
        assert engine.attachments.find("shaft", "pin") is not None
        _, _, along = ag.pin_relation(
            w.part_matrix("shaft"), w.part_matrix("pin"), w.dims.shaft.cross_hole_z
        )
        assert along < 0.1
    finally:
        engine.close()
