from __future__ import annotations

import math

import numpy as np
import pytest

from cell.vision.gears import GearDetector
from cell.vision.geometry import F64, look_at, project, transform
from cell.vision.parts import PartModels
from cell.vision.pinhole import PinHoleDetector, inspection_pose
from cell.vision.placement import check_gear_on_shaft, check_pin
from cell.vision.settings import (
    GearSettings,
    PinHoleSettings,
    PlacementSettings,
    ShaftSettings,
    StereoSettings,
)
from cell.vision.shaft import ShaftDetector
from cell.vision.stereo import StandingLocator, stereo_views, triangulate
from sim.camera import SimCamera, camera_intrinsics
from sim.camera_scene import add_gear, add_pin, add_shaft

FIXTURE_XY = (330.0, 380.0)
FIXTURE_Z = 150.0


def test_triangulation_of_a_known_point() -> None:
    k = camera_intrinsics(640, 480)
    a = look_at((380.0, 0.0, 480.0), (450.0, 20.0, 0.0))
    b = look_at((520.0, 40.0, 470.0), (450.0, 20.0, 0.0))
    point = np.array([455.0, 12.0, 118.0])
    xyz, err = triangulate(
        k, a, b, tuple(project(k, a, [point])[0]), tuple(project(k, b, [point])[0])
    )
    np.testing.assert_allclose(xyz, point, atol=1e-6)
    assert err < 1e-6


@pytest.mark.parametrize("xy", [(440.0, 30.0), (380.0, -70.0)])
def test_standing_shaft_located_and_classified_from_two_views(
    client: int, camera: SimCamera, models: PartModels, pos1: F64, xy: tuple[float, float]
) -> None:
    add_shaft(client, xy[0], xy[1], 0.0, standing=True)
    shaft = ShaftDetector(models, ShaftSettings())
    first = shaft.detect(camera.render(pos1).bgr, camera.intrinsics, pos1).items
    cand = [d for d in first if d.needs_depth]
    assert len(cand) == 1 and cand[0].orientation == "standing"
    guess = (cand[0].x_mm, cand[0].y_mm)
    views = [(camera.render(c).bgr, c) for c in stereo_views(pos1, guess)]
    locator = StandingLocator(models, StereoSettings())
    found = locator.locate_in_images(shaft.contours, camera.intrinsics, views[0], views[1], guess)
    assert found is not None and found.standing
    assert math.hypot(found.x_mm - xy[0], found.y_mm - xy[1]) < 1.0
    assert abs(found.top_z_mm - models.shaft.length) < 2.0


def test_lying_shaft_is_not_standing(
    client: int, camera: SimCamera, models: PartModels, pos1: F64
) -> None:
    add_shaft(client, 430.0, 10.0, 70.0)
    shaft = ShaftDetector(models, ShaftSettings())
    views = [(camera.render(c).bgr, c) for c in stereo_views(pos1, (430.0, 10.0))]
    locator = StandingLocator(models, StereoSettings())
    found = locator.locate_in_images(
        shaft.contours, camera.intrinsics, views[0], views[1], (430.0, 10.0)
    )
    assert found is None or not found.standing


@pytest.mark.parametrize("hole_deg", [15.0, 60.0, 95.0, 130.0, 170.0])
def test_pin_hole_angle(
    client: int, camera: SimCamera, models: PartModels, hole_deg: float
) -> None:
    add_shaft(client, *FIXTURE_XY, 0.0, standing=True, hole_axis_deg=hole_deg, z_mm=FIXTURE_Z)
    hole_z = FIXTURE_Z + models.shaft.length - models.shaft.cross_hole_from_top
    view = inspection_pose(FIXTURE_XY, hole_z, azimuth_deg=-90.0)
    report = PinHoleDetector(models, PinHoleSettings()).detect(
        camera.render(view).bgr, camera.intrinsics, view, FIXTURE_XY, hole_z
    )
    assert len(report.items) == 1
    err = (report.items[0].hole_axis_deg - hole_deg + 90) % 180 - 90
    assert abs(err) < 3.0
    assert abs(report.items[0].turn_to(hole_deg)) < 3.0


@pytest.mark.parametrize(
    ("hole_deg", "dz"), [(90.0, -0.6), (90.0, 0.8), (60.0, 0.5), (125.0, -1.5)]
)
def test_pin_hole_height_is_measured(
    client: int, camera: SimCamera, models: PartModels, hole_deg: float, dz: float
) -> None:
    """A shaft standing `dz` off its planned height: the hole is found where it really is."""
    add_shaft(client, *FIXTURE_XY, 0.0, standing=True, hole_axis_deg=hole_deg, z_mm=FIXTURE_Z + dz)
    planned = FIXTURE_Z + models.shaft.length - models.shaft.cross_hole_from_top
    view = inspection_pose(FIXTURE_XY, planned, azimuth_deg=-90.0)
    report = PinHoleDetector(models, PinHoleSettings()).detect(
        camera.render(view).bgr, camera.intrinsics, view, FIXTURE_XY, planned
    )
    assert len(report.items) == 1
    assert report.items[0].hole_z_mm == pytest.approx(planned + dz, abs=0.15)


def test_pin_hole_edge_on_is_not_guessed(
    client: int, camera: SimCamera, models: PartModels
) -> None:
    add_shaft(client, *FIXTURE_XY, 0.0, standing=True, hole_axis_deg=0.0, z_mm=FIXTURE_Z)
    hole_z = FIXTURE_Z + models.shaft.length - models.shaft.cross_hole_from_top
    view = inspection_pose(FIXTURE_XY, hole_z, azimuth_deg=-90.0)
    report = PinHoleDetector(models, PinHoleSettings()).detect(
        camera.render(view).bgr, camera.intrinsics, view, FIXTURE_XY, hole_z
    )
    assert report.items == ()


# Offsets clear of the 1.5 mm tolerance by more than the fit's error (a few hundredths of
# a mm here): on the boundary itself pass or fail is a coin toss.
@pytest.mark.parametrize("offset", [(0.0, 0.0), (1.1, -0.8), (3.0, 1.0)])
def test_gear_on_shaft_offset(
    client: int, camera: SimCamera, models: PartModels, offset: tuple[float, float]
) -> None:
    bottom = FIXTURE_Z + 40.0
    add_shaft(client, *FIXTURE_XY, 0.0, standing=True, z_mm=FIXTURE_Z)
    add_gear(client, "big_gear", FIXTURE_XY[0] + offset[0], FIXTURE_XY[1] + offset[1], z_mm=bottom)
    cam = transform(
        (FIXTURE_XY[0] - 29.0, FIXTURE_XY[1], bottom + 330.0), np.diag([-1.0, 1.0, -1.0])
    )
    check = check_gear_on_shaft(
        camera.render(cam).bgr,
        camera.intrinsics,
        cam,
        models,
        GearSettings(),
        PlacementSettings(),
        "big_gear",
        FIXTURE_XY,
        bottom,
    )
    assert check.offset_mm == pytest.approx(math.hypot(*offset), abs=0.5)
    assert check.ok == (math.hypot(*offset) <= PlacementSettings().concentric_tolerance_mm)


def test_pin_in_place_or_missing(client: int, camera: SimCamera, models: PartModels) -> None:
    add_shaft(client, *FIXTURE_XY, 0.0, standing=True, hole_axis_deg=0.0, z_mm=FIXTURE_Z)
    hole_z = FIXTURE_Z + models.shaft.length - models.shaft.cross_hole_from_top
    view = inspection_pose(FIXTURE_XY, hole_z, azimuth_deg=-90.0)
    args = (camera.intrinsics, view, models, PlacementSettings(), FIXTURE_XY, hole_z)
    assert not check_pin(camera.render(view).bgr, *args).ok
    add_pin(client, (FIXTURE_XY[0], FIXTURE_XY[1], hole_z), 0.0)
    present = check_pin(camera.render(view).bgr, *args)
    assert present.ok and present.offset_mm < 1.0
    assert GearDetector(models, GearSettings()).settings.canny_high == 120.0
