"""The shaft's cross-hole: which way it points, so the fixture can turn it for the pin.

Inspection pose (`inspection_pose`): the shaft stands in the fixture, base clamped; the arm
holds the camera level with the hole, `distance_mm` from the shaft axis, looking straight
at the axis. The hole's nearer opening shows as a dark ellipse on the shaft; the ray through
its centroid meets the shaft's cylinder at the opening, whose direction from the axis is the
hole axis (a through-hole: modulo 180 deg). When the hole points across the line of sight
(within ~15 deg of it) its opening is too thin to see: turn the fixture 90 deg and look again.

The axis is taken where the image shows it: the shaft's edges in rows just above and below
the opening (`shaft_axis_u`). Face-on, the bearing is the opening's sideways offset from the
axis over the shaft's radius, so an axis assumed 0.3 mm off (a shaft clamped off centre or
leaning, the arm's pose) would read 2 deg off; the edges bound that by their pixel.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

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
    axis_xy: tuple[float, float],
    hole_z: float,
    azimuth_deg: float,
    distance_mm: float = 200.0,
    roll_deg: float = 0.0,
) -> F64:
    """Camera pose level with the hole at `hole_z`, on azimuth `azimuth_deg` from the axis,
    rolled `roll_deg` about its line of sight."""
    a = math.radians(azimuth_deg)
    eye = (axis_xy[0] + distance_mm * math.cos(a), axis_xy[1] + distance_mm * math.sin(a), hole_z)
    pose = look_at(eye, (axis_xy[0], axis_xy[1], hole_z), up=(0.0, 0.0, 1.0))
    c, s = math.cos(math.radians(roll_deg)), math.sin(math.radians(roll_deg))
    roll = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    pose[:3, :3] = pose[:3, :3] @ roll
    return pose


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
        grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
        h, w = grey.shape
        seen = self.shaft_axis_u(grey, float(centre[0]), float(centre[1]), depth, intrinsics)
        shift: float | None = None
        # The axis moved `s` mm level and square to the line of sight moves, along the
        # hole's row, `s * px * per_mm` pixels (1 / cos(roll) for a rolled camera).
        x_cam, y_cam, z_cam = (base_from_camera[:3, i] for i in range(3))
        across = np.array([-z_cam[1], z_cam[0], 0.0]) / math.hypot(z_cam[0], z_cam[1])
        across = across if float(across @ x_cam) >= 0 else -across
        per_mm = float(across @ x_cam) - float(across @ y_cam) * x_cam[2] / y_cam[2]
        if seen is not None:
            s_mm = (seen - float(centre[0])) / (px * per_mm)
            if abs(s_mm) <= self.settings.max_axis_shift_mm:
                shift = s_mm
                axis_xy = (axis_xy[0] + s_mm * across[0], axis_xy[1] + s_mm * across[1])
                centre = np.array([seen, centre[1]])
        u0, v0 = round(centre[0]), round(centre[1])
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
                        found.append(replace(det, axis_shift_mm=shift))
        elapsed = (time.perf_counter() - t0) * 1000
        img = None
        if draw:
            img = overlay.canvas(image)
            cv2.rectangle(img, (x0, y0), (x1, y1), overlay.CYAN, overlay.thickness(img))
            for d in found:
                overlay.cross(img, d.image_centre_px, overlay.RED)
                overlay.label(img, (x1 + 4, v0), f"hole {d.hole_axis_deg:.1f}deg", overlay.RED)
        return Report(tuple(found), img, elapsed)

    def shaft_axis_u(
        self,
        grey: npt.NDArray[np.generic],
        u_planned: float,
        v_hole: float,
        depth_mm: float,
        intrinsics: Intrinsics,
    ) -> float | None:
        """Image column of the shaft's axis in the hole's row: a line through the midpoints of
        its two edges over the rows of `silhouette_band_mm` above and below the hole (None:
        too few rows show both).

        Each edge is the strongest grey step within `silhouette_search_fraction` of the half
        width either side of where the planned axis puts it, at sub-pixel position (a
        parabola through the step's neighbours); a row counts when its two edges are the
        shaft's expected width apart, within `silhouette_width_tolerance`."""
        st = self.settings
        r = self.models.shaft.diameter / 2
        px = intrinsics.fy / depth_mm
        # The silhouette's tangent lines: r / sqrt(D^2 - r^2) either side of the axis.
        half = intrinsics.fx * r / math.sqrt(max(depth_mm**2 - r**2, 1.0))
        reach = st.silhouette_search_fraction * half
        h, w = grey.shape
        lo, hi = st.silhouette_band_mm
        rows = [
            v
            for sign in (-1.0, 1.0)
            for v in range(
                round(v_hole + sign * lo * px), round(v_hole + sign * hi * px), int(sign)
            )
            if 0 <= v < h
        ]
        mids: list[tuple[float, float]] = []
        for v in rows:
            row = grey[v].astype(np.float64)
            steps = np.abs(np.diff(row))
            metal = float(
                np.median(
                    row[max(0, round(u_planned - half / 2)) : round(u_planned + half / 2) + 1]
                )
            )
            edges = []
            for guess in (u_planned - half, u_planned + half):
                a = max(1, math.floor(guess - reach))
                b = min(w - 2, math.ceil(guess + reach))
                if b <= a:
                    break
                k = a + int(np.argmax(steps[a:b]))
                if steps[k] < st.silhouette_min_contrast * max(metal, 1.0):
                    break
                # steps[k] lies between pixels k and k + 1.
                y0, y1, y2 = steps[k - 1], steps[k], steps[k + 1]
                curve = y0 - 2 * y1 + y2
                edges.append(k + 0.5 + (0.5 * (y0 - y2) / curve if curve < 0 else 0.0))
            if len(edges) == 2 and abs((edges[1] - edges[0]) / (2 * half) - 1) <= (
                st.silhouette_width_tolerance
            ):
                mids.append((v, (edges[0] + edges[1]) / 2))
        if not rows or len(mids) < st.silhouette_min_rows * len(rows):
            return None
        # A line through the midpoints, at the hole's row: a leaning shaft's axis crosses
        # the rows aslant, and pixel steps on edges that cross columns average out.
        vs, us = np.asarray(mids, dtype=np.float64).T
        return float(np.polyfit(vs - v_hole, us, 1)[1])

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
