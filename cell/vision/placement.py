"""After a fixture action: is the part where the plan says?

- Gear on the shaft (camera above the fixture, looking down): the gear's rim is fitted at
  the height the plan puts it and its centre compared with the shaft axis.
- Pin in the shaft (the pin-hole inspection view, looking across the pin): the pin shows
  beyond the shaft's outline on both sides at the hole's height; a row just above the pin
  (shaft only) is the reference for what the background looks like there.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
import numpy.typing as npt

from cell.vision.gears import GearDetector
from cell.vision.geometry import F64, project
from cell.vision.parts import PartModels
from cell.vision.results import PlacementCheck
from cell.vision.settings import GearSettings, PlacementSettings
from drivers.devices.interfaces import Intrinsics


def check_gear_on_shaft(
    image: npt.NDArray[np.uint8],
    intrinsics: Intrinsics,
    base_from_camera: F64,
    models: PartModels,
    gear_settings: GearSettings,
    settings: PlacementSettings,
    kind: str,
    axis_xy: tuple[float, float],
    gear_bottom_z: float,
    orientation: str | None = None,
) -> PlacementCheck:
    """Gear `kind` resting with its lowest face at `gear_bottom_z` (the way up the plan put
    it, `orientation`, when given), centred on `axis_xy`?"""
    detector = GearDetector(models, gear_settings, gear_bottom_z, orientation)
    report = detector.detect(image, intrinsics, base_from_camera, draw=False)
    gears = [g for g in report.items if g.kind == kind]
    if not gears:
        return PlacementCheck(False, math.inf, (math.nan, math.nan), f"no {kind} seen", 0.0)
    g = min(gears, key=lambda d: math.hypot(d.x_mm - axis_xy[0], d.y_mm - axis_xy[1]))
    dx, dy = g.x_mm - axis_xy[0], g.y_mm - axis_xy[1]
    off = math.hypot(dx, dy)
    ok = off <= settings.concentric_tolerance_mm
    detail = f"{kind} centre {off:.2f} mm from the shaft axis"
    return PlacementCheck(ok, off, (dx, dy), detail, g.confidence)


def check_pin(
    image: npt.NDArray[np.uint8],
    intrinsics: Intrinsics,
    base_from_camera: F64,
    models: PartModels,
    settings: PlacementSettings,
    axis_xy: tuple[float, float],
    hole_z: float,
) -> PlacementCheck:
    """Pin through the cross-hole, seen from the side across the pin?"""
    shaft = models.shaft
    grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
    h, w = grey.shape
    pin_r = models.pin_diameter / 2
    ref_z = hole_z + pin_r + (shaft.cross_hole_from_top - pin_r) / 2
    pts = project(
        intrinsics,
        base_from_camera,
        [[axis_xy[0], axis_xy[1], hole_z], [axis_xy[0], axis_xy[1], ref_z]],
    )
    depth = float(np.linalg.norm(base_from_camera[:3, 3] - [axis_xy[0], axis_xy[1], hole_z]))
    px = intrinsics.fx / depth
    u0, v_pin, v_ref = float(pts[0, 0]), round(pts[0, 1]), round(pts[1, 1])
    reach = int((models.pin_length / 2 + 5) * px)
    x0, x1 = max(0, round(u0) - reach), min(w, round(u0) + reach + 1)
    band = max(1, int(pin_r * px * 0.4))
    if not (v_ref - 1 >= 0 and v_pin + band < h and x1 - x0 > 2):
        return PlacementCheck(False, math.inf, (math.nan, math.nan), "pin outside the image", 0.0)
    pin_rows = grey[v_pin - band : v_pin + band + 1, x0:x1].astype(np.float32).mean(axis=0)
    ref_row = grey[v_ref - 1 : v_ref + 2, x0:x1].astype(np.float32).mean(axis=0)
    diff = np.abs(pin_rows - ref_row) > settings.pin_contrast_grey
    cols = np.arange(x0, x1) - u0
    shaft_px = shaft.diameter / 2 * px + 1
    left = cols[diff & (cols < -shaft_px)]
    right = cols[diff & (cols > shaft_px)]
    lp = (float(-left.min()) / px - shaft.diameter / 2) if left.size else 0.0
    rp = (float(right.max()) / px - shaft.diameter / 2) if right.size else 0.0
    expected = (models.pin_length - shaft.diameter) / 2
    need = settings.pin_min_protrusion_mm
    ok = lp >= need and rp >= need
    off = abs((rp - lp) / 2)
    detail = f"pin shows {lp:.1f} mm left and {rp:.1f} mm right of the shaft"
    conf = max(0.0, 1 - abs((lp + rp) / 2 - expected) / expected) if ok else 0.0
    return PlacementCheck(ok, off, (off, 0.0), detail, round(conf, 3))
