"""Device physics at data-sheet figures, through the emulated controllers' own commands."""

from __future__ import annotations

import asyncio
import math

import numpy as np
import pytest
from simcell_helpers import gripper_counts

from drivers.galil.io_map import FIXTURE, GRIPPER
from drivers.rapid.irb140 import quat_from_matrix
from drivers.rapid.speeddata import V500
from sim.arm_plant import TargetError
from sim.engine import SimEngine
from sim.galil.controller import DmcController


async def _until(engine: SimEngine, predicate, timeout_s: float) -> float:  # type: ignore[no-untyped-def]
    """Step the engine until predicate() holds; returns the sim time it took."""
    start = engine.now
    await asyncio.wait_for(_run_until(engine, predicate), timeout=60.0)
    elapsed = engine.now - start
    assert elapsed <= timeout_s, f"took {elapsed:.2f} s of sim time"
    return elapsed


async def _run_until(engine: SimEngine, predicate) -> None:  # type: ignore[no-untyped-def]
    while not predicate():
        await engine.run_for(0.02)


async def _move_arm(engine: SimEngine, coro) -> float:  # type: ignore[no-untyped-def]
    """Run an arm motion to completion; returns how long the arm moved, in sim time."""
    moving: list[float] = []

    def watch() -> None:
        if engine.arm.moving:
            moving.append(engine.now)

    engine.after_step.append(watch)
    task = asyncio.ensure_future(coro)
    while not task.done():
        await engine.run_for(0.05)
    engine.after_step.remove(watch)
    task.result()
    # Each entry is the start of a step the arm moved in.
    return len(moving) * engine.world.dt


async def test_finger_full_course_takes_ten_seconds(empty_engine: SimEngine) -> None:
    controller = DmcController(empty_engine.gripper, name="gripper")
    empty_engine.tickers.append(controller)
    start = empty_engine.gripper.finger_mm("A")
    course = GRIPPER.axis("A")
    controller.execute(f"SH A;SP {course.max_speed_counts};AC 1000000;DC 1000000")
    # Finger A closes toward negative counts, from its forward switch (0, fully open).
    controller.execute(f"PA {round(gripper_counts('A', course.travel))};BG A")
    elapsed = await _until(
        empty_engine,
        lambda: empty_engine.gripper.finger_mm("A") >= course.travel - 0.01,
        timeout_s=20.0,
    )
    full_course_s = elapsed * course.travel / (course.travel - start)
    assert full_course_s == pytest.approx(10.0, rel=0.02)


async def test_fingers_never_exceed_their_speed(empty_engine: SimEngine) -> None:
    controller = DmcController(empty_engine.gripper, name="gripper")
    empty_engine.tickers.append(controller)
    controller.execute("SH B;SP 25000;AC 1000000;PR 5000;BG B")
    start, t0 = empty_engine.gripper.finger_mm("B"), empty_engine.now
    await empty_engine.run_for(1.0)
    speed = (empty_engine.gripper.finger_mm("B") - start) / (empty_engine.now - t0)
    assert speed <= GRIPPER.axis("B").max_speed * 1.02


async def test_fixture_jaws_full_travel_in_two_and_a_half_seconds(empty_engine: SimEngine) -> None:
    controller = DmcController(empty_engine.fixture, name="fixture")
    empty_engine.tickers.append(controller)
    jaw = FIXTURE.axis("A")
    # Closed: home is A's forward switch; the jaws open toward negative counts.
    controller.execute(f"SH A;AC 10240000;DC 10240000;SP {jaw.max_speed_counts}")
    controller.execute(f"JG {jaw.max_speed_counts};BG A")
    await _until(empty_engine, lambda: empty_engine.fixture.forward_limit("A"), timeout_s=5.0)
    await empty_engine.run_for(0.2)
    closed = empty_engine.fixture.jaw_mm()
    # Braked past the switch (0.2 mm, and the switch is seen up to a 1/240 s step late),
    # well short of the hard stop 2 mm past it.
    assert -0.5 < closed < 0.0
    # Open past the full run: the reverse switch at its end stops the jaws.
    controller.execute(f"PA {jaw.away_sign * (jaw.travel_counts + 10_000)};BG A")
    elapsed = await _until(
        empty_engine, lambda: empty_engine.fixture.reverse_limit("A"), timeout_s=5.0
    )
    assert elapsed == pytest.approx(2.5, rel=0.03)
    assert empty_engine.fixture.reverse_limit("A") and not empty_engine.fixture.forward_limit("A")


async def test_linear_move_keeps_a_straight_tcp_path(empty_engine: SimEngine) -> None:
    arm = empty_engine.arm
    await _move_arm(empty_engine, arm.move_abs_joints((0.0, 0.0, 0.0, 0.0, 90.0, 0.0), V500))
    start, quat, config = arm.tcp_pose()
    goal = (start[0] - 100.0, start[1] + 150.0, start[2] - 200.0)
    deviations: list[float] = []
    a, b = np.array(start), np.array(goal)

    def sample() -> None:
        x = np.array(arm.tcp_pose()[0])
        s = float(np.clip((x - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1))
        deviations.append(float(np.linalg.norm(x - (a + s * (b - a)))))

    empty_engine.after_step.append(sample)
    await _move_arm(empty_engine, arm.move_linear(goal, quat, config, V500))
    empty_engine.after_step.remove(sample)
    assert np.allclose(arm.tcp_pose()[0], goal, atol=0.01)
    assert max(deviations) < 0.1


async def test_unreachable_target_moves_nothing(empty_engine: SimEngine) -> None:
    arm = empty_engine.arm
    before = arm.joints()
    with pytest.raises(TargetError):
        await arm.move_abs_joints((0.0, 0.0, 100.0, 0.0, 0.0, 0.0), V500)
    with pytest.raises(TargetError):
        await arm.move_linear((2000.0, 0.0, 500.0), quat_from_matrix(np.eye(3)), (0, 0, 0, 0), V500)
    assert arm.joints() == before
    assert not arm.moving


def test_fixture_rotation_range_matches_data_sheet(empty_engine: SimEngine) -> None:
    assert math.isclose(empty_engine.world.fixture_geometry.rotation_travel, 210.0)
