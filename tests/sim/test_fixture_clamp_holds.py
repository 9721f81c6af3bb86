"""A part the fixture clamps stays where the jaws squared it (data sheet: +/-0.05 mm), through
the loads of the assembly, while the controller still sees the jaws blocked on it.

The clamp is the fixture's program at work: `#FIXING` closes the jaws until their position
error shows the block, `#RELEASE` opens them. Loads are real forces in the physics step
(pushed at the shaft's tip) and real gears let fall onto the shaft.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pybullet as p
import pytest
from simcell_helpers import make_engine

from drivers.devices.settings import FixtureSettings
from drivers.galil.io_map import FIXTURE, FIXTURE_JAW_AXIS, FIXTURE_ROTATION_AXIS
from drivers.galil.program import load_program
from sim.engine import SimEngine
from sim.galil.controller import DmcController
from sim.models.urdf import MM

M = npt.NDArray[np.float64]

PROGRAM = Path(__file__).resolve().parents[2] / "drivers" / "galil" / "programs" / "fixture.dmc"
HOLD_MM = 0.05
"""Data sheet: the jaws hold to +/-0.05 mm."""
HOLD_DEG = 0.1
"""The same over the base's 40 mm: 0.05 mm / 20 mm is 0.14 deg; a little tighter."""
OPEN_MM = 25.0
"""Pre-open jaw position: 10 mm clear of the shaft's base on each side."""


class Fixture:
    """The fixture's DMC program on the emulated controller, stepped with the physics."""

    def __init__(self, engine: SimEngine) -> None:
        self.engine = engine
        self.controller = DmcController(engine.fixture, name="fixture")
        engine.tickers.append(self.controller)
        assert self.controller.download(list(load_program(PROGRAM).lines)) == b":"
        self.clamp_error = FixtureSettings().clamp_error_counts
        jaw = FIXTURE.axis(FIXTURE_JAW_AXIS)
        open_counts = jaw.away_sign * round(OPEN_MM * jaw.counts_per_unit)
        variables = f"OPEN={open_counts};FING=80000;CLAMPTE={self.clamp_error};ANGLE=0"
        self.controller.execute(variables)

    async def run(self, label: str, output: int, sim_s: float) -> None:
        self.controller.execute(f"XQ {label}")
        assert await step_until(self.engine, lambda: self.controller.output(output) == 1, sim_s)

    def error(self, axis: str) -> float:
        """|_TE|: the axis' position error, in counts, as the program reads it."""
        c = self.controller
        return abs(c.axes[axis].position_error(c.encoder(axis)))


async def step_until(engine: SimEngine, predicate: Callable[[], bool], sim_s: float) -> bool:
    end = engine.now + sim_s
    while not predicate() and engine.now < end:
        await engine.run_for(0.02)
    return predicate()


def in_plate(engine: SimEngine) -> M:
    """The shaft's pose in the turntable's frame."""
    w = engine.world
    plate = w.link_matrix(w.fixture, w.fixture_links["turntable"])
    result: M = np.linalg.inv(plate) @ w.part_matrix("shaft")
    return result


def off(reference: M, now: M) -> tuple[float, float]:
    """(mm, deg) between two poses."""
    d = np.linalg.inv(reference) @ now
    cos = max(-1.0, min(1.0, (float(np.trace(d[:3, :3])) - 1.0) / 2.0))
    return float(np.linalg.norm(d[:3, 3])), math.degrees(math.acos(cos))


async def clamped_shaft(engine: SimEngine) -> tuple[Fixture, M]:
    """#INIT, the shaft stood 0.7 mm off centre between the open jaws, #FIXING; the shaft's
    clamped pose in the turntable's frame."""
    fixture = Fixture(engine)
    await fixture.run("#INIT", FIXTURE.outputs["prefixing_done"], 5.0)
    w = engine.world
    fx, fy, fz = engine.layout.fixture.position_mm
    plate = fz - w.fixture_geometry.jaw_height
    w.add_part("shaft", "shaft", (fx + 0.7, fy - 0.4, plate + 0.1), (1.0, 0.0, 0.0, 0.0))
    await engine.run_for(0.3)
    await fixture.run("#FIXING", FIXTURE.outputs["fixing_done"], 3.0)
    assert engine.fixture.clamped_part == "shaft"
    return fixture, in_plate(engine)


async def push(engine: SimEngine, force_n: tuple[float, float, float], sim_s: float) -> float:
    """Push the shaft's tip with a world-frame force; the largest vertical or sideways
    force the clamp carried meanwhile (N)."""
    w = engine.world
    body = w.parts["shaft"].body
    attachment = engine.attachments.find("fixture", "shaft")
    assert attachment is not None
    carried = 0.0
    for _ in range(round(sim_s / w.dt)):
        tip = w.part_matrix("shaft") @ np.array([0.0, 0.0, w.dims.shaft.length, 1.0])
        w.wake(body)  # a part at rest sleeps, and a sleeping body takes no force
        p.applyExternalForce(
            body, -1, force_n, [float(v) * MM for v in tip[:3]], p.WORLD_FRAME, w.client
        )
        engine.step()
        state = p.getConstraintState(attachment.constraint, physicsClientId=w.client)
        carried = max(carried, max(abs(float(v)) for v in state[:3]))
    return carried


@pytest.mark.parametrize(
    "force_n",
    [(0.0, 0.0, -800.0), (150.0, 100.0, 0.0), (120.0, -120.0, -600.0)],
    ids=["down", "sideways", "down_and_sideways"],
)
async def test_a_clamped_shaft_holds_its_pose_under_a_push_at_its_tip(
    force_n: tuple[float, float, float],
) -> None:
    engine = make_engine(None)
    try:
        _, clamped = await clamped_shaft(engine)
        carried = await push(engine, force_n, 1.0)
        under_load = off(clamped, in_plate(engine))
        await engine.run_for(0.5)
        after = off(clamped, in_plate(engine))
        # The push reached the clamp: it carried (about) the push's largest component.
        assert carried >= 0.9 * max(abs(v) for v in force_n)
        assert under_load[0] < HOLD_MM and under_load[1] < HOLD_DEG
        assert after[0] < HOLD_MM and after[1] < HOLD_DEG
        assert engine.fixture.clamped_part == "shaft"
    finally:
        engine.close()


async def test_gears_seated_on_a_clamped_shaft_leave_it_where_it_was_clamped() -> None:
    engine = make_engine(None)
    try:
        _, clamped = await clamped_shaft(engine)
        w = engine.world
        fx, fy, _ = engine.layout.fixture.position_mm
        tip_z = float((w.link_matrix(w.fixture, w.fixture_links["turntable"]) @ clamped)[2, 3])
        tip_z += w.dims.shaft.length
        worst = (0.0, 0.0)
        # Each let go coaxially just above the tip: it slides down and seats.
        for kind, quaternion in (
            ("small_gear", (0.0, 1.0, 0.0, 0.0)),
            ("big_gear", (1.0, 0.0, 0.0, 0.0)),
        ):
            w.add_part(kind, kind, (fx, fy, tip_z + 3.0), quaternion)
            for _ in range(round(2.0 / w.dt)):
                engine.step()
                now = off(clamped, in_plate(engine))
                worst = (max(worst[0], now[0]), max(worst[1], now[1]))
            assert engine.assembly.seated_on(kind) == "shaft"
        assert worst[0] < HOLD_MM and worst[1] < HOLD_DEG
    finally:
        engine.close()


async def test_the_program_sees_the_jaws_blocked_on_the_clamped_shaft() -> None:
    engine = make_engine(None)
    try:
        fixture, _ = await clamped_shaft(engine)
        radius = engine.world.dims.shaft.base_diameter / 2
        meets = radius - engine.world.fixture_geometry.closed_half_gap
        # #FIXING stopped A on its error, the jaws where they met the base, off the home
        # (forward) switch.
        assert fixture.error("A") > fixture.clamp_error
        assert engine.fixture.jaw_mm() == pytest.approx(meets, abs=0.2)
        assert not engine.fixture.forward_limit("A")
        at = engine.fixture.jaw_mm()
        # Jogged on (closing: toward A's forward switch), the set-point runs away and the
        # jaws stay on the part.
        fixture.controller.execute("JG 200000;BG A")
        await engine.run_for(0.5)
        assert engine.fixture.jaw_mm() == pytest.approx(at, abs=0.02)
        assert fixture.error("A") > 5 * fixture.clamp_error
        assert engine.fixture.clamped_part == "shaft"
    finally:
        engine.close()


async def test_release_opens_the_jaws_and_the_shaft_stands_free_on_the_plate() -> None:
    engine = make_engine(None)
    try:
        fixture, clamped = await clamped_shaft(engine)
        await fixture.run("#RELEASE", FIXTURE.outputs["released"], 3.0)
        assert engine.fixture.clamped_part is None
        assert engine.fixture.jaw_mm() == pytest.approx(OPEN_MM, abs=0.05)
        await engine.run_for(0.5)
        # Free, the shaft stands on the plate again (it neither sank into it nor moved).
        assert off(clamped, in_plate(engine))[0] < 0.1
        assert engine.attachments.of_part("shaft") == []
        # Closed again, the jaws meet the base and clamp it: they collide with it again.
        await fixture.run("#FIXING", FIXTURE.outputs["fixing_done"], 3.0)
        assert engine.fixture.clamped_part == "shaft"
    finally:
        engine.close()


async def test_motors_off_release_the_clamped_shaft() -> None:
    engine = make_engine(None)
    try:
        fixture, _ = await clamped_shaft(engine)
        fixture.controller.execute("MO A")
        assert await step_until(engine, lambda: engine.fixture.clamped_part is None, 0.5)
    finally:
        engine.close()


async def test_the_turntable_turns_the_clamped_shaft_with_it() -> None:
    engine = make_engine(None)
    try:
        fixture, clamped = await clamped_shaft(engine)
        before = engine.world.part_matrix("shaft")
        rotation = FIXTURE.axis(FIXTURE_ROTATION_AXIS)
        fixture.controller.execute(f"ANGLE={90 * rotation.counts_per_unit}")
        await fixture.run("#ROTATE", FIXTURE.outputs["rotate_done"], 3.0)
        now = engine.world.part_matrix("shaft")
        turned = math.degrees(
            math.atan2(float(now[1, 0]), float(now[0, 0]))
            - math.atan2(float(before[1, 0]), float(before[0, 0]))
        )
        assert (turned + 360.0) % 360.0 == pytest.approx(90.0, abs=0.5)
        held = off(clamped, in_plate(engine))
        assert held[0] < HOLD_MM and held[1] < HOLD_DEG
        assert engine.fixture.clamped_part == "shaft"
    finally:
        engine.close()
