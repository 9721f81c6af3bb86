"""Vision accuracy and speed against the emulated camera's ground truth.

    .venv/bin/python bench/vision_bench.py [--n 100] [--seed 1] [--json]

N seeded random placements per part in the POS1 subregion, rendered by sim.camera (640x480),
`shaft_hole` a lying shaft rolled at random so the cross-hole's dark openings show anywhere
from its sides to its top (on the outline in between),
in three variants (nominal; sensor noise sigma 4 + blur 0.8 px; a light change: other light
direction and 0.6x exposure). Prints detection rate, wrong classifications, position error in
the robot frame, yaw error, the standing shaft's triangulation, the pin-hole angle and the
time per detection on one core at 640x480 and 1600x1200.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from typing import TypeVar

import cv2
import numpy as np
import pybullet as p
import structlog

from cell.vision.gears import GearDetector
from cell.vision.geometry import transform, wrap_deg
from cell.vision.parts import PartModels, load_part_models
from cell.vision.pinhole import PinHoleDetector, inspection_pose
from cell.vision.settings import PinHoleSettings, VisionSettings
from cell.vision.shaft import ShaftDetector
from cell.vision.stereo import StandingLocator, stereo_views
from plans.layout import load_layout
from sim.camera import Lighting, SensorEffects, SimCamera, camera_intrinsics
from sim.camera_scene import PlacedPart, add_gear, add_shaft, add_table

VARIANTS: dict[str, tuple[Lighting, SensorEffects]] = {
    "nominal": (Lighting(), SensorEffects()),
    "noise": (Lighting(), SensorEffects(noise_sigma=4.0, blur_sigma_px=0.8)),
    "light": (Lighting(direction=(0.5, -0.3, 0.8), gain=0.6), SensorEffects()),
}
CASES = ("shaft", "small_gear", "big_gear", "standing", "pin_hole", "pin_hole_2", "shaft_hole")
POS1_CAMERA = transform((421.0, 0.0, 477.0), np.diag([-1.0, 1.0, -1.0]))
FIXTURE_XY = (330.0, 380.0)
FIXTURE_Z = 150.0
T = TypeVar("T")


@dataclass
class Tally:
    trials: int = 0
    detected: int = 0
    wrong_class: int = 0
    pos_err: list[float] = field(default_factory=list)
    yaw_err: list[float] = field(default_factory=list)
    ms: list[float] = field(default_factory=list)

    def row(self) -> dict[str, float | int | None]:
        def stat(v: list[float], f: Callable[[list[float]], float]) -> float | None:
            return round(f(v), 3) if v else None

        return {
            "trials": self.trials,
            "detection_rate": round(self.detected / self.trials, 4) if self.trials else None,
            "wrong_class": self.wrong_class,
            "pos_median_mm": stat(self.pos_err, statistics.median),
            "pos_max_mm": stat(self.pos_err, max),
            "yaw_median_deg": stat(self.yaw_err, statistics.median),
            "yaw_max_deg": stat(self.yaw_err, max),
            "ms_median": stat(self.ms, statistics.median),
        }


def timed(fn: Callable[[], T]) -> tuple[T, float]:
    """Result and CPU milliseconds of fn (one OpenCV thread, so CPU time = one core's time;
    wall time on a shared machine would measure the other processes too)."""
    t0 = time.process_time()
    out = fn()
    return out, (time.process_time() - t0) * 1000


class Bench:
    def __init__(self, seed: int, models: PartModels, settings: VisionSettings) -> None:
        self.client = p.connect(p.DIRECT)
        add_table(self.client)
        self.rng = np.random.default_rng(seed)
        # the hole case draws from its own stream, so the other cases' placements stay those
        # of the runs before it was added (their figures compare side by side)
        self.hole_rng = np.random.default_rng([seed, 1])
        self.models = models
        self.gears = GearDetector(models, settings.gear)
        self.shaft = ShaftDetector(models, settings.shaft)
        self.standing = StandingLocator(models, settings.stereo)
        self.pin_hole = PinHoleDetector(models, settings.pin_hole)
        sub = load_layout().search_poses["POS1"].subregion
        self.centre, self.half = sub.centre_mm, (sub.size_mm[0] / 2, sub.size_mm[1] / 2)

    def _xy(self, margin: float, rng: np.random.Generator | None = None) -> tuple[float, float]:
        r = rng or self.rng
        return (
            float(self.centre[0] + r.uniform(-self.half[0] + margin, self.half[0] - margin)),
            float(self.centre[1] + r.uniform(-self.half[1] + margin, self.half[1] - margin)),
        )

    def _clear(self, part: PlacedPart) -> None:
        for b in part.bodies:
            p.removeBody(b, physicsClientId=self.client)

    def trial(self, case: str, camera: SimCamera, tally: Tally) -> None:
        tally.trials += 1
        k = camera.intrinsics
        if case in ("shaft", "shaft_hole"):
            if case == "shaft":
                x, y = self._xy(60.0)
                part = add_shaft(
                    self.client, x, y, float(self.rng.uniform(0, 360)), models=self.models
                )
            else:
                x, y = self._xy(60.0, self.hole_rng)
                yaw, tilt = (float(v) for v in self.hole_rng.uniform((0, 0), (360, 90)))
                part = add_shaft(self.client, x, y, yaw, hole_axis_deg=tilt, models=self.models)
            img = camera.render(POS1_CAMERA).bgr
            rep, ms = timed(lambda: self.shaft.detect(img, k, POS1_CAMERA, draw=False))
            tally.ms.append(ms)
            lying = [d for d in rep.items if d.orientation == "lying"]
            if lying:
                tally.detected += 1
                d = lying[0]
                tally.wrong_class += int(len(rep.items) != 1)
                tally.pos_err.append(math.hypot(d.x_mm - part.x_mm, d.y_mm - part.y_mm))
                tally.yaw_err.append(abs(wrap_deg(d.yaw_deg - part.yaw_deg)))
        elif case in ("small_gear", "big_gear"):
            x, y = self._xy(35.0)
            up = bool(self.rng.integers(0, 2))
            part = add_gear(self.client, case, x, y, step_up=up, models=self.models)
            img = camera.render(POS1_CAMERA).bgr
            grep, ms = timed(lambda: self.gears.detect(img, k, POS1_CAMERA, draw=False))
            tally.ms.append(ms)
            if grep.items:
                tally.detected += 1
                g = min(grep.items, key=lambda d: math.hypot(d.x_mm - x, d.y_mm - y))
                tally.wrong_class += int(
                    g.kind != case or g.orientation != part.orientation or len(grep.items) != 1
                )
                tally.pos_err.append(math.hypot(g.x_mm - x, g.y_mm - y))
        elif case == "standing":
            x, y = self._xy(30.0)
            part = add_shaft(self.client, x, y, 0.0, standing=True, models=self.models)
            img = camera.render(POS1_CAMERA).bgr
            first, ms_first = timed(lambda: self.shaft.detect(img, k, POS1_CAMERA, draw=False))
            cand = [d for d in first.items if d.needs_depth]
            found = None
            if cand:
                guess = (cand[0].x_mm, cand[0].y_mm)
                views = [(camera.render(c).bgr, c) for c in stereo_views(POS1_CAMERA, guess)]
                found, ms = timed(
                    lambda: self.standing.locate_in_images(
                        self.shaft.contours, k, views[0], views[1], guess
                    )
                )
                tally.ms.append(ms_first + ms)
            if found is not None:
                tally.detected += 1
                tally.wrong_class += int(not found.standing)
                tally.pos_err.append(math.hypot(found.x_mm - x, found.y_mm - y))
        else:
            part = self._pin_hole(case, camera, tally)
        self._clear(part)

    def _pin_hole(self, case: str, camera: SimCamera, tally: Tally) -> PlacedPart:
        """One look at a random hole angle (its opening within 70 deg of facing the camera;
        otherwise the cell turns the fixture 90 deg first); 'pin_hole_2' then turns the
        fixture so the hole faces the camera, as the cell does before inserting the pin, and
        measures again."""
        view_az = -90.0
        while True:
            hole = float(self.rng.uniform(0, 180))
            if abs(math.remainder(math.radians(hole - view_az), math.pi)) < math.radians(70):
                break
        shaft = self.models.shaft
        hole_z = FIXTURE_Z + shaft.length - shaft.cross_hole_from_top
        view = inspection_pose(
            FIXTURE_XY, hole_z, view_az, roll_deg=PinHoleSettings().inspection_roll_deg
        )
        k = camera.intrinsics
        looks = 2 if case == "pin_hole_2" else 1
        total_ms = 0.0
        part: PlacedPart | None = None
        found = None
        for look in range(looks):
            if part is not None:
                self._clear(part)
            part = add_shaft(
                self.client,
                *FIXTURE_XY,
                0.0,
                standing=True,
                hole_axis_deg=hole,
                z_mm=FIXTURE_Z,
                models=self.models,
            )
            img = camera.render(view).bgr
            rep, ms = timed(
                partial(self.pin_hole.detect, img, k, view, FIXTURE_XY, hole_z, draw=False)
            )
            total_ms += ms
            found = rep.items[0] if rep.items else None
            if found is None:
                break
            if look + 1 < looks:
                hole += found.turn_to(view_az)
        assert part is not None
        tally.ms.append(total_ms)
        if found is not None:
            tally.detected += 1
            tally.yaw_err.append(abs(wrap_deg(found.hole_axis_deg - hole, 180.0)))
        return part

    def timing_1600(self, n: int) -> dict[str, float]:
        cam = SimCamera(self.client, camera_intrinsics(1600, 1200))
        out: dict[str, list[float]] = {"shaft": [], "gears": []}
        for _ in range(n):
            x, y = self._xy(60.0)
            part = add_shaft(self.client, x, y, float(self.rng.uniform(0, 360)), models=self.models)
            gx, gy = self._xy(35.0)
            gear = add_gear(self.client, "big_gear", gx, gy, models=self.models)
            img = cam.render(POS1_CAMERA).bgr
            shaft_ms = timed(
                partial(self.shaft.detect, img, cam.intrinsics, POS1_CAMERA, None, draw=False)
            )[1]
            gear_ms = timed(
                partial(self.gears.detect, img, cam.intrinsics, POS1_CAMERA, draw=False)
            )[1]
            out["shaft"].append(shaft_ms)
            out["gears"].append(gear_ms)
            self._clear(part)
            self._clear(gear)
        return {k: round(statistics.median(v), 2) for k, v in out.items()}


def write_overlay(bench: Bench, path: str) -> None:
    """The console's overlay for one sample scene at 1600x1200 (for the README)."""
    parts = [
        add_shaft(bench.client, 470.0, -55.0, 150.0, models=bench.models),
        add_gear(bench.client, "small_gear", 380.0, 60.0, step_up=True, models=bench.models),
        add_gear(bench.client, "small_gear", 505.0, 75.0, step_up=False, models=bench.models),
        add_gear(bench.client, "big_gear", 370.0, -60.0, models=bench.models),
    ]
    cam = SimCamera(bench.client, camera_intrinsics(1600, 1200))
    img = cam.render(POS1_CAMERA).bgr
    shafts = bench.shaft.detect(img, cam.intrinsics, POS1_CAMERA)
    assert shafts.overlay is not None
    gears = bench.gears.detect(shafts.overlay, cam.intrinsics, POS1_CAMERA)
    assert gears.overlay is not None
    cv2.imwrite(path, cv2.resize(gears.overlay, (800, 600), interpolation=cv2.INTER_AREA))
    for part in parts:
        bench._clear(part)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    ap.add_argument("--n", type=int, default=100, help="placements per part and variant")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    ap.add_argument("--overlay", metavar="PNG", help="also save a sample overlay image here")
    args = ap.parse_args()
    if args.n < 1:
        ap.error("--n must be at least 1")
    # logs go to stderr so that --json output stays parseable
    structlog.configure(logger_factory=structlog.PrintLoggerFactory(sys.stderr))
    cv2.setNumThreads(1)
    settings = VisionSettings()
    bench = Bench(args.seed, load_part_models(), settings)
    if args.overlay:
        write_overlay(bench, args.overlay)
    results: dict[str, dict[str, dict[str, float | int | None]]] = {}
    for variant, (lighting, effects) in VARIANTS.items():
        camera = SimCamera(
            bench.client, camera_intrinsics(640, 480), lighting, effects, seed=args.seed
        )
        results[variant] = {}
        for case in CASES:
            tally = Tally()
            for _ in range(args.n):
                bench.trial(case, camera, tally)
            results[variant][case] = tally.row()
    hi = bench.timing_1600(max(3, min(10, args.n)))
    if args.json:
        print(
            json.dumps(
                {"n": args.n, "seed": args.seed, "results": results, "ms_1600x1200": hi}, indent=2
            )
        )
        return
    cols = [
        "detection_rate",
        "wrong_class",
        "pos_median_mm",
        "pos_max_mm",
        "yaw_median_deg",
        "yaw_max_deg",
        "ms_median",
    ]
    print(f"vision bench: n={args.n} per part and variant, seed={args.seed}, 640x480, 1 core")
    print(f"{'variant':8} {'case':10} " + " ".join(f"{c:>14}" for c in cols))
    for variant, cases in results.items():
        for case, row in cases.items():
            cells = " ".join(f"{'-' if row[c] is None else row[c]:>14}" for c in cols)
            print(f"{variant:8} {case:10} {cells}")
    print(f"1600x1200 median ms per detection: shaft {hi['shaft']}, gears {hi['gears']}")


if __name__ == "__main__":
    main()
