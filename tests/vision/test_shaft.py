from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from cell.vision.geometry import F64, project, wrap_deg
from cell.vision.parts import PartModels
from cell.vision.settings import ShaftMethod, ShaftSettings
from cell.vision.shaft import ShaftDetector
from sim.camera import Lighting, SensorEffects, SimCamera, camera_intrinsics
from sim.camera_scene import add_gear, add_shaft

PLACEMENTS = [(480.0, -40.0, 35.0), (380.0, 70.0, 200.0)]


def _assert_found(found: tuple, truth: list[tuple[float, float, float]], tol_mm: float) -> None:  # type: ignore[type-arg]
    lying = [d for d in found if d.orientation == "lying"]
    assert len(lying) == len(truth)
    for x, y, yaw in truth:
        d = min(lying, key=lambda s: math.hypot(s.x_mm - x, s.y_mm - y))
        assert math.hypot(d.x_mm - x, d.y_mm - y) < tol_mm
        assert abs(wrap_deg(d.yaw_deg - yaw)) < 1.0
        assert abs(d.length_mm - 120.0) < 10.0


@pytest.mark.parametrize("method", list(ShaftMethod))
def test_lying_shafts_both_methods(
    client: int, camera: SimCamera, models: PartModels, pos1: F64, method: ShaftMethod
) -> None:
    background = camera.render(pos1).bgr
    for x, y, yaw in PLACEMENTS:
        add_shaft(client, x, y, yaw)
    det = ShaftDetector(models, ShaftSettings(method=method))
    report = det.detect(camera.render(pos1).bgr, camera.intrinsics, pos1, background=background)
    _assert_found(report.items, PLACEMENTS, 1.0)
    assert report.overlay is not None


def test_segmentation_survives_a_light_change_that_breaks_background_subtraction(
    client: int, models: PartModels, pos1: F64
) -> None:
    k = camera_intrinsics(640, 480)
    background = SimCamera(client, k).render(pos1).bgr
    add_shaft(client, 450.0, 20.0, 120.0)
    dim = SimCamera(client, k, Lighting(direction=(0.4, 0.3, 0.85), gain=0.55), seed=1)
    frame = dim.render(pos1).bgr
    seg = ShaftDetector(models, ShaftSettings()).detect(frame, k, pos1)
    _assert_found(seg.items, [(450.0, 20.0, 120.0)], 1.5)
    bg = ShaftDetector(models, ShaftSettings(method=ShaftMethod.BACKGROUND))
    broken = bg.detect(frame, k, pos1, background=background).items
    assert not any(math.hypot(d.x_mm - 450.0, d.y_mm - 20.0) < 1.5 for d in broken)


def test_noise_and_blur(client: int, models: PartModels, pos1: F64) -> None:
    add_shaft(client, 420.0, -60.0, 300.0)
    cam = SimCamera(
        client,
        camera_intrinsics(640, 480),
        effects=SensorEffects(noise_sigma=6.0, blur_sigma_px=1.2),
        seed=5,
    )
    report = ShaftDetector(models, ShaftSettings()).detect(
        cam.render(pos1).bgr, cam.intrinsics, pos1
    )
    _assert_found(report.items, [(420.0, -60.0, 300.0)], 1.5)


def test_gears_are_not_shafts(
    client: int, camera: SimCamera, models: PartModels, pos1: F64
) -> None:
    add_gear(client, "big_gear", 450.0, 40.0)
    found = (
        ShaftDetector(models, ShaftSettings())
        .detect(camera.render(pos1).bgr, camera.intrinsics, pos1)
        .items
    )
    assert all(d.orientation != "lying" for d in found)


def test_synthetic_bar_gives_its_axis_angle(models: PartModels, pos1: F64) -> None:
    """A cv2-drawn silhouette of the model: centroid and yaw come back."""
    from cell.vision.shaft import ShaftModel2D

    k = camera_intrinsics(640, 480)
    model = ShaftModel2D(models, k, pos1, 0.0)
    base, body = model.polygons(430.0, 25.0, math.radians(65.0))
    img = np.full((480, 640, 3), 50, np.uint8)
    for poly in (base, body):
        cv2.fillConvexPoly(
            img, np.round(poly * 16).astype(np.int32), (210, 210, 210), cv2.LINE_AA, 4
        )
    found = ShaftDetector(models, ShaftSettings()).detect(img, k, pos1).items
    _assert_found(found, [(430.0, 25.0, 65.0)], 0.5)


def test_background_method_needs_a_background(
    camera: SimCamera, models: PartModels, pos1: F64
) -> None:
    det = ShaftDetector(models, ShaftSettings(method=ShaftMethod.BACKGROUND))
    with pytest.raises(ValueError, match="background"):
        det.detect(camera.render(pos1).bgr, camera.intrinsics, pos1)
    assert project(camera.intrinsics, pos1, [[421.0, 0.0, 0.0]]).shape == (1, 2)


@pytest.mark.parametrize("hole_tilt_deg", [40.0, 50.0])
@pytest.mark.parametrize("placement", [(480.0, -40.0, 35.0), (450.0, 20.0, 120.0)])
def test_cross_hole_opening_on_the_outline(
    client: int,
    camera: SimCamera,
    models: PartModels,
    pos1: F64,
    placement: tuple[float, float, float],
    hole_tilt_deg: float,
) -> None:
    """Rolled so the hole's dark opening sits on the silhouette's edge: left out of a
    'brighter' segmentation it bites a notch out of the region (0.7-0.8 mm off along the
    axis); taken in as a dark speck touching the part, it does not."""
    add_shaft(client, *placement, hole_axis_deg=hole_tilt_deg)
    found = (
        ShaftDetector(models, ShaftSettings())
        .detect(camera.render(pos1).bgr, camera.intrinsics, pos1)
        .items
    )
    _assert_found(found, [placement], 0.6)
