"""The shaft's cross-hole: which way it points, so the fixture can turn it for the pin.

Inspection pose (`inspection_pose`): the shaft stands in the fixture, base clamped; the arm
holds the camera level with the hole, `distance_mm` from the shaft axis, looking straight
at the axis. The hole's nearer opening shows as a dark ellipse on the shaft; the ray through
its centroid meets the shaft's cylinder at the opening, whose direction from the axis is the
hole axis (a through-hole: modulo 180 deg). When the hole points across the line of sight
(within ~15 deg of it) its opening is too thin to see: turn the fixture 90 deg and look again.
"""

from __future__ import annotations

import math
import time

import cv2
import numpy as np
import numpy.typing as npt

from cell.vision import overlay
from cell.vision.geometry import F64, look_at, pixel_rays, project
from cell.vision.parts import PartModels
from cell.vision.results import PinHoleDetection, Report
from cell.vision.settings import PinHoleSettings
from drivers.devices.interfaces import Intrinsics


def inspection_pose(
    axis_xy: tuple[float, float], hole_z: float, azimuth_deg: float, distance_mm: float = 200.0
) -> F64:
    """Camera pose level with the hole at `hole_z`, on azimuth `azimuth_deg` from the axis."""
    a = math.radians(azimuth_deg)
    eye = (axis_xy[0] + distance_mm * math.cos(a), axis_xy[1] + distance_mm * math.sin(a), hole_z)
    return look_at(eye, (axis_xy[0], axis_xy[1], hole_z), up=(0.0, 0.0, 1.0))


def ray_cylinder(origin: F64, direction: F64, axis_xy: F64, radius: float) -> F64 | None:
    """Nearest point where a ray meets a vertical cylinder (None if it misses)."""
    o = origin[:2] - axis_xy
    d = direction[:2]
    a = float(d @ d)
    b = 2 * float(o @ d)
    c = float(o @ o) - radius * radius
    disc = b * b - 4 * a * c
    if a < 1e-12 or disc < 0:
        return None
    lam = (-b - math.sqrt(disc)) / (2 * a)
    if lam <= 0:
        return None
    return np.asarray(origin + lam * direction, dtype=np.float64)


class PinHoleDetector:
    def __init__(self, models: PartModels, settings: PinHoleSettings):
        self.models = models
        self.settings = settings

    def detect(
        self,
        image: npt.NDArray[np.uint8],
        intrinsics: Intrinsics,
        base_from_camera: F64,
        axis_xy: tuple[float, float],
        hole_z: float,
        draw: bool = True,
    ) -> Report[PinHoleDetection]:
        t0 = time.perf_counter()
        shaft = self.models.shaft
        r = shaft.diameter / 2
        centre = project(intrinsics, base_from_camera, [[axis_xy[0], axis_xy[1], hole_z]])[0]
        depth = float(np.linalg.norm(base_from_camera[:3, 3] - [axis_xy[0], axis_xy[1], hole_z]))
        px = intrinsics.fx / depth
        half_w = math.ceil(r * px) - 1
        half_h = math.ceil(1.5 * shaft.cross_hole_diameter * px)
        u0, v0 = round(centre[0]), round(centre[1])
        grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
        h, w = grey.shape
        x0, x1 = max(0, u0 - half_w), min(w, u0 + half_w + 1)
        y0, y1 = max(0, v0 - half_h), min(h, v0 + half_h + 1)
        found: list[PinHoleDetection] = []
        if x1 - x0 > 2 and y1 - y0 > 2:
            roi = grey[y0:y1, x0:x1]
            metal = float(np.percentile(roi, 75))
            dark = (roi < self.settings.dark_fraction * metal).astype(np.uint8)
            n, _, stats, cents = cv2.connectedComponentsWithStats(dark)
            min_area = self.settings.min_hole_area_px * (w / 640.0) ** 2
            if n > 1:
                k = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
                area = float(stats[k, cv2.CC_STAT_AREA])
                if area >= min_area:
                    uv = (float(cents[k][0]) + x0, float(cents[k][1]) + y0)
                    det = self._angle(uv, area, intrinsics, base_from_camera, axis_xy, px)
                    if det is not None:
                        found.append(det)
        elapsed = (time.perf_counter() - t0) * 1000
        img = None
        if draw:
            img = overlay.canvas(image)
            cv2.rectangle(img, (x0, y0), (x1, y1), overlay.CYAN, overlay.thickness(img))
            for d in found:
                overlay.cross(img, d.image_centre_px, overlay.RED)
                overlay.label(img, (x1 + 4, v0), f"hole {d.hole_axis_deg:.1f}deg", overlay.RED)
        return Report(tuple(found), img, elapsed)

    def _angle(
        self,
        uv: tuple[float, float],
        area: float,
        intrinsics: Intrinsics,
        cam: F64,
        axis_xy: tuple[float, float],
        px_per_mm: float,
    ) -> PinHoleDetection | None:
        shaft = self.models.shaft
        ray = pixel_rays(intrinsics, cam, [uv])[0]
        hit = ray_cylinder(
            cam[:3, 3], ray, np.asarray(axis_xy, dtype=np.float64), shaft.diameter / 2
        )
        if hit is None:
            return None
        out = hit[:2] - np.asarray(axis_xy)
        bearing = math.atan2(float(out[1]), float(out[0]))
        view = math.atan2(cam[1, 3] - axis_xy[1], cam[0, 3] - axis_xy[0])
        incidence = abs(math.remainder(bearing - view, math.pi))
        lateral = shaft.diameter / 2 * math.sin(incidence)
        expected = math.pi * (shaft.cross_hole_diameter / 2) ** 2 * max(math.cos(incidence), 0.05)
        ratio = area / (expected * px_per_mm**2)
        confidence = max(0.0, min(1.0, min(ratio, 1 / ratio) if ratio > 0 else 0.0))
        return PinHoleDetection(
            hole_axis_deg=math.degrees(bearing) % 180.0,
            hole_z_mm=float(hit[2]),
            offset_from_axis_mm=lateral,
            image_centre_px=uv,
            confidence=round(confidence, 3),
        )
