"""Emulated-cell speed: sim seconds per wall second during arm motion, with and without
camera frames, and the time per rendered frame at 320x240 and 640x480, in one run.

    .venv/bin/python bench/sim_bench.py [--seconds 10] [--json]

Targets (issue 4): >= 20x real time without rendering; <= 150 ms per 640x480 frame. The
speed is also given per CPU second of this process: on a shared machine the wall-clock
figure falls with the load, the CPU figure is what an idle core would give.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import logging
import time

import structlog

from drivers.rapid.speeddata import FLEXCELL_SPEED
from plans.layout import load_layout
from sim.camera import SimCamera, camera_intrinsics
from sim.engine import SimEngine
from sim.part_dims import load_part_dims
from sim.scenario import builtin_scenario
from sim.settings import SimSettings

TARGET_SPEED = 20.0
TARGET_FRAME_MS = 150.0
POSES = ((0.0, 0.0, 0.0, 0.0, 90.0, 0.0), (-90.0, 20.0, 10.0, 0.0, 60.0, 0.0))


def _engine() -> SimEngine:
    return SimEngine(SimSettings(), load_layout(), load_part_dims(), builtin_scenario("plain"), 1)


async def _arm_motion_speed(
    seconds: float, frame_every_s: float | None
) -> tuple[float, float, int]:
    """Sim s per wall s and per CPU s while the arm shuttles between two poses; frames
    rendered meanwhile."""
    engine = _engine()
    camera = SimCamera(engine.world.client, camera_intrinsics(640, 480))
    frames = 0
    try:

        async def shuttle() -> None:
            k = 0
            while True:
                await engine.arm.move_abs_joints(POSES[k % 2], FLEXCELL_SPEED)
                k += 1

        task = asyncio.create_task(shuttle())
        next_frame = engine.now
        start_wall, start_cpu, start_sim = time.perf_counter(), time.process_time(), engine.now
        while engine.now - start_sim < seconds:
            engine.step()
            if frame_every_s is not None and engine.now >= next_frame:
                camera.render(engine.world.camera_matrix())
                frames += 1
                next_frame += frame_every_s
            if engine.steps % engine.settings.physics.max_steps_per_yield == 0:
                await asyncio.sleep(0)
        wall = time.perf_counter() - start_wall
        cpu = time.process_time() - start_cpu
        task.cancel()
        sim = engine.now - start_sim
        return sim / wall, sim / cpu, frames
    finally:
        engine.close()


def _frame_ms(width: int, height: int, count: int) -> float:
    engine = _engine()
    try:
        camera = SimCamera(engine.world.client, camera_intrinsics(width, height))
        pose = engine.world.camera_matrix()
        camera.render(pose)
        start = time.perf_counter()
        for _ in range(count):
            camera.render(pose)
        return (time.perf_counter() - start) / count * 1000.0
    finally:
        engine.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seconds", type=float, default=10.0, help="sim seconds per speed run")
    parser.add_argument("--frames", type=int, default=10, help="frames per resolution")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args()
    structlog.configure(wrapper_class=structlog.make_filtering_bound_logger(logging.WARNING))

    bare, bare_cpu, _ = asyncio.run(_arm_motion_speed(args.seconds, None))
    with_frames, with_frames_cpu, frames = asyncio.run(_arm_motion_speed(args.seconds, 0.5))
    small = _frame_ms(320, 240, args.frames)
    large = _frame_ms(640, 480, args.frames)
    figures = {
        "sim_speed_x_no_frames": round(bare, 2),
        "sim_speed_x_per_cpu_s_no_frames": round(bare_cpu, 2),
        "sim_speed_x_with_frames_2hz_640x480": round(with_frames, 2),
        "sim_speed_x_per_cpu_s_with_frames_2hz_640x480": round(with_frames_cpu, 2),
        "frames_rendered": frames,
        "frame_ms_320x240": round(small, 1),
        "frame_ms_640x480": round(large, 1),
        "target_speed_x": TARGET_SPEED,
        "target_frame_ms_640x480": TARGET_FRAME_MS,
    }
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    rows = [
        (
            "arm motion, no frames",
            f"{bare:.1f}x real time",
            f">= {TARGET_SPEED:.0f}x",
            bare >= TARGET_SPEED,
        ),
        ("  per CPU second", f"{bare_cpu:.1f}x", "-", True),
        ("arm motion, 640x480 frame every 0.5 s", f"{with_frames:.1f}x real time", "-", True),
        ("  per CPU second", f"{with_frames_cpu:.1f}x", "-", True),
        ("frame 320x240", f"{small:.1f} ms", "-", True),
        (
            "frame 640x480",
            f"{large:.1f} ms",
            f"<= {TARGET_FRAME_MS:.0f} ms",
            large <= TARGET_FRAME_MS,
        ),
    ]
    print(f"{'measure':40s} {'figure':>18s} {'target':>10s}  ok")
    for name, figure, target, ok in rows:
        print(f"{name:40s} {figure:>18s} {target:>10s}  {'yes' if ok else 'NO'}")


if __name__ == "__main__":
    main()
