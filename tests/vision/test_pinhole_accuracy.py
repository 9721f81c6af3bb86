"""How well the cross-hole's axis is measured face-on, where the pin takes it from.

The pin enters within about 2.3 deg of the hole's axis; the fixture turns the hole to within
`pin_hole_tolerance_deg` = 2 deg of the camera's line, and the pin follows the last look.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest
from pydantic import ValidationError

from cell.vision.parts import PartModels
from cell.vision.pinhole import PinHoleDetector, inspection_pose
from cell.vision.results import PinHoleDetection
from cell.vision.settings import PinHoleSettings
from sim.camera import SimCamera
from sim.camera_scene import add_shaft

FIXTURE_XY = (330.0, 380.0)
FIXTURE_Z = 150.0
AZIMUTH = -90.0


def _look(
    client: int, camera: SimCamera, models: PartModels, hole_deg: float, shift_mm: float
) -> PinHoleDetection | None:
    """The shaft `shift_mm` off the planned axis, square to the line of sight (along the
    image's u), its hole at `hole_deg`; what the detector makes of the rolled look."""
    a = math.radians(AZIMUTH)
    across = (-math.sin(a), math.cos(a))
    placed = add_shaft(
        client,
        FIXTURE_XY[0] + shift_mm * across[0],
        FIXTURE_XY[1] + shift_mm * across[1],
        0.0,
        standing=True,
        hole_axis_deg=hole_deg,
        z_mm=FIXTURE_Z,
    )
    settings = PinHoleSettings()
    hole_z = FIXTURE_Z + models.shaft.length - models.shaft.cross_hole_from_top
    view = inspection_pose(FIXTURE_XY, hole_z, AZIMUTH, roll_deg=settings.inspection_roll_deg)
    report = PinHoleDetector(models, settings).detect(
        camera.render(view).bgr, camera.intrinsics, view, FIXTURE_XY, hole_z, draw=False
    )
    for body in placed.bodies:
        p.removeBody(body, physicsClientId=client)
    assert len(report.items) <= 1
    return report.items[0] if report.items else None


@pytest.mark.parametrize("shift_mm", [0.0, 0.15, -0.45, 0.8])
def test_hole_axis_error_over_a_sweep_of_angles(
    client: int, camera: SimCamera, models: PartModels, shift_mm: float
) -> None:
    """Within 8 deg of face-on, the shaft up to 0.8 mm off the planned axis: the bearing is
    within 0.8 deg of the truth (the planned axis alone read 0.5 deg centred, 1.9 deg at
    0.15 mm, 3.8 at 0.45, 6.5 at 0.8), and the shaft's offset is seen to 0.06 mm."""
    errors = []
    for off in np.arange(-8.0, 8.01, 2.0):
        hole = (AZIMUTH + off) % 180.0
        found = _look(client, camera, models, hole, shift_mm)
        assert found is not None
        errors.append(abs((found.hole_axis_deg - hole + 90.0) % 180.0 - 90.0))
        assert found.axis_shift_mm == pytest.approx(shift_mm, abs=0.06)
    assert max(errors) <= 0.8, [round(e, 2) for e in errors]


def test_shaft_far_off_the_planned_axis_is_not_trusted(
    client: int, camera: SimCamera, models: PartModels
) -> None:
    """3 mm off (beyond `max_axis_shift_mm`): the edges found are not taken for the axis."""
    found = _look(client, camera, models, AZIMUTH % 180.0, 3.0)
    assert found is not None and found.axis_shift_mm is None


def test_silhouette_band_must_be_ordered() -> None:
    with pytest.raises(ValidationError, match="silhouette_band_mm"):
        PinHoleSettings(silhouette_band_mm=(7.0, 3.5))
