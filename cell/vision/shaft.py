"""The shaft: find its region, then fit the part model to it in the robot frame.

Two ways to find the region: the original cell's background subtraction (against the
subregion's empty-table image; a light change since that image breaks it), and a
segmentation that needs no background (brighter than the table's grey, the frame's
histogram mode, with hysteresis so the shaded sides stay in), which follows a global light
change because its threshold comes from the frame itself. The dark specks touching a part
(a hole's opening) are taken in, and each region's holes are filled, so a hole opening,
inside the silhouette or on its outline, does not move the fit.

The region's centroid and major axis are not the shaft's axis: the wide base pulls the
centroid, and the parts stand 10-40 mm proud of the table, so perspective shifts them. The
lying shaft's silhouette is predicted from the model (two cylinders, the axis dipping from
the base's rim to the tip) and its pose (x, y, yaw) adjusted until the predicted region's
centroid and axis match the measured ones (Gauss-Newton on polygon moments).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import cv2
import numpy as np
import numpy.typing as npt

from cell.vision import overlay
from cell.vision.geometry import F64, image_direction_to_yaw, pixels_to_plane, project
from cell.vision.parts import PartModels
from cell.vision.results import Report, ShaftDetection
from cell.vision.settings import Polarity, ShaftMethod, ShaftSettings, odd_kernel
from drivers.devices.interfaces import Intrinsics

_RAW = ("m00", "m10", "m01", "m20", "m11", "m02")


@dataclass(frozen=True)
class Region:
    """A connected foreground region and its second moments (pixels)."""

    centroid: tuple[float, float]
    angle_rad: float
    """Major axis direction in the image."""
    elongation: float
    area_px: float
    contour: npt.NDArray[np.int32]
    pixels: F64
    """(N, 2) x, y of the region's pixels."""


def _features(m: dict[str, float]) -> tuple[float, float, float, float, float]:
    """Centroid, major-axis angle and the two axis variances of a moment set."""
    a = m["m00"]
    cx, cy = m["m10"] / a, m["m01"] / a
    mu20 = m["m20"] / a - cx * cx
    mu02 = m["m02"] / a - cy * cy
    mu11 = m["m11"] / a - cx * cy
    angle = 0.5 * math.atan2(2 * mu11, mu20 - mu02)
    common = math.sqrt(((mu20 - mu02) / 2) ** 2 + mu11 * mu11)
    return cx, cy, angle, (mu20 + mu02) / 2 + common, max((mu20 + mu02) / 2 - common, 1e-9)


def lying_tilt_rad(models: PartModels) -> float:
    s = models.shaft
    return math.atan2(s.base_diameter / 2 - s.diameter / 2, s.length - s.base_height)


class ShaftModel2D:
    """Predicts a lying shaft's silhouette moments in the image from its pose."""

    def __init__(
        self, models: PartModels, intrinsics: Intrinsics, base_from_camera: F64, table_z: float
    ) -> None:
        s = models.shaft
        self.shaft = s
        self.tilt = lying_tilt_rad(models)
        self.mid_height = (
            table_z + s.diameter / 2 * math.cos(self.tilt) + s.length / 2 * math.sin(self.tilt)
        )
        self.intrinsics = intrinsics
        self.camera = base_from_camera
        t = np.linspace(0, 2 * math.pi, 24, endpoint=False)
        self._cos, self._sin = np.cos(t), np.sin(t)

    def _rings(self, mid: F64, d: F64, e1: F64, e2: F64, s0: float, s1: float, r: float) -> F64:
        ring = r * (self._cos[:, None] * e1 + self._sin[:, None] * e2)
        half = self.shaft.length / 2
        return np.vstack([mid + (s0 - half) * d + ring, mid + (s1 - half) * d + ring])

    def polygons(self, x: float, y: float, yaw: float, grow: float = 0.0) -> tuple[F64, F64]:
        """Image outlines of base and body; `grow` (mm) pads the silhouette all round, which
        absorbs how far the segmentation's edge sits outside (or inside) the true one."""
        a = self.tilt
        d = np.array([math.cos(a) * math.cos(yaw), math.cos(a) * math.sin(yaw), -math.sin(a)])
        e1 = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
        e2 = np.cross(d, e1)
        mid = np.array([x, y, self.mid_height])
        s = self.shaft
        base = self._rings(mid, d, e1, e2, -grow, s.base_height, s.base_diameter / 2 + grow)
        body = self._rings(mid, d, e1, e2, s.base_height, s.length + grow, s.diameter / 2 + grow)
        uv = project(self.intrinsics, self.camera, np.vstack([base, body])).astype(np.float32)
        n = base.shape[0]
        return (
            np.asarray(cv2.convexHull(uv[:n]).reshape(-1, 2), dtype=np.float64),
            np.asarray(cv2.convexHull(uv[n:]).reshape(-1, 2), dtype=np.float64),
        )

    def moments(self, x: float, y: float, yaw: float, grow: float = 0.0) -> dict[str, float]:
        base, body = self.polygons(x, y, yaw, grow)
        ma = cv2.moments(base.astype(np.float32))
        mb = cv2.moments(body.astype(np.float32))
        area, inter = cv2.intersectConvexConvex(base.astype(np.float32), body.astype(np.float32))
        mi = cv2.moments(inter.astype(np.float32)) if area > 0 and inter is not None else None
        return {k: ma[k] + mb[k] - (mi[k] if mi else 0.0) for k in _RAW}


def _hysteresis(diff: npt.NDArray[np.uint8], strong: float, weak: float) -> npt.NDArray[np.uint8]:
    """Pixels above `weak` connected to a pixel above `strong`: a metal cylinder's sides
    turn away from the light and shade down to near the table's grey, so a single threshold
    eats into the silhouette where the part is darkest (a lying shaft's tip)."""
    _, hi = cv2.threshold(diff, strong, 255, cv2.THRESH_BINARY)
    _, lo = cv2.threshold(diff, min(weak, strong), 255, cv2.THRESH_BINARY)
    n, raw = cv2.connectedComponents(lo, connectivity=8)
    labels = np.asarray(raw, dtype=np.int32)
    keep = np.where(np.bincount(labels[hi > 0], minlength=n) > 0, 255, 0).astype(np.uint8)
    keep[0] = 0
    if n > 256:
        return np.asarray(np.take(keep, labels), dtype=np.uint8)
    # a table lookup on 8-bit labels is several times faster than numpy's gather
    lut = np.zeros(256, dtype=np.uint8)
    lut[:n] = keep
    return np.asarray(cv2.LUT(cv2.convertScaleAbs(labels), lut), dtype=np.uint8)


def _with_dark_specks(
    fg: npt.NDArray[np.uint8], darkness: npt.NDArray[np.uint8], level: float, max_px: float
) -> npt.NDArray[np.uint8]:
    """`fg` plus the dark blobs (darker than the table by `level`) of up to `max_px` pixels
    that touch it. Only the window round the dark pixels next to `fg` is labelled; a blob
    reaching the window's edge is larger than a speck."""
    _, dark = cv2.threshold(darkness, level, 255, cv2.THRESH_BINARY)
    near = cv2.dilate(fg, np.ones((3, 3), dtype=np.uint8))
    seeds = np.asarray(cv2.bitwise_and(dark, near), dtype=np.uint8)
    if not seeds.any():
        return fg
    x, y, w, h = cv2.boundingRect(seeds)
    pad = math.ceil(math.sqrt(max_px)) + 2
    x0, y0 = max(0, x - pad), max(0, y - pad)
    x1, y1 = min(fg.shape[1], x + w + pad), min(fg.shape[0], y + h + pad)
    window = np.ascontiguousarray(dark[y0:y1, x0:x1], dtype=np.uint8)
    n, raw, stats, _ = cv2.connectedComponentsWithStats(window, connectivity=8)
    labels = np.asarray(raw, dtype=np.int32)
    touching = np.bincount(labels[seeds[y0:y1, x0:x1] > 0], minlength=n) > 0
    left, top = stats[:, cv2.CC_STAT_LEFT], stats[:, cv2.CC_STAT_TOP]
    right = left + stats[:, cv2.CC_STAT_WIDTH]
    bottom = top + stats[:, cv2.CC_STAT_HEIGHT]
    inside = (left > 0) & (top > 0) & (right < x1 - x0) & (bottom < y1 - y0)
    keep = touching & inside & (stats[:, cv2.CC_STAT_AREA] <= max_px)
    keep[0] = False
    out = fg.copy()
    out[y0:y1, x0:x1][keep[labels]] = 255
    return out


def _grey(image: npt.NDArray[np.uint8]) -> npt.NDArray[np.uint8]:
    if image.ndim == 3:
        return np.asarray(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY), dtype=np.uint8)
    return image


class ShaftDetector:
    def __init__(self, models: PartModels, settings: ShaftSettings, table_z_mm: float = 0.0):
        self.models = models
        self.settings = settings
        self.table_z = table_z_mm

    def mask(
        self,
        image: npt.NDArray[np.uint8],
        background: npt.NDArray[np.uint8] | None = None,
        mm_per_px: float | None = None,
    ) -> npt.NDArray[np.uint8]:
        """Foreground (parts) mask by the configured method; with the scale on the table
        (`mm_per_px`), dark specks touching a part are taken in (see `_segment`)."""
        s = self.settings
        grey = _grey(image)
        if s.method == ShaftMethod.SEGMENTATION:
            speck_px = 0.0 if mm_per_px is None else s.hole_speck_mm2 / mm_per_px**2
            return self._segment(grey, speck_px=speck_px)
        if background is None:
            raise ValueError("the background method needs the subregion's background image")
        if background.shape[:2] != image.shape[:2]:
            raise ValueError(f"background is {background.shape[:2]}, frame is {image.shape[:2]}")
        diff = cv2.absdiff(grey, _grey(background))
        _, fg = cv2.threshold(diff, s.diff_threshold, 255, cv2.THRESH_BINARY)
        return self._clean(np.asarray(fg, dtype=np.uint8))

    def _table(
        self, grey: npt.NDArray[np.uint8]
    ) -> tuple[npt.NDArray[np.uint8], npt.NDArray[np.uint8], float]:
        """The median-filtered frame, the table's grey as an image, the contrast level."""
        s = self.settings
        blur = np.asarray(cv2.medianBlur(grey, 3), dtype=np.uint8)
        # the table fills most of the view: its grey is the histogram's mode
        table = float(np.argmax(np.bincount(blur[::4, ::4].ravel(), minlength=256)))
        level = max(s.table_contrast * table, s.min_contrast_grey)
        return blur, np.full_like(blur, round(table)), level

    def _segment(
        self, grey: npt.NDArray[np.uint8], shaded_sides: bool = True, speck_px: float = 0.0
    ) -> npt.NDArray[np.uint8]:
        """Parts brighter than the table (or differing from it, by `polarity`), with their
        shaded sides (hysteresis); with 'brighter', the dark specks up to `speck_px` that
        touch a part are taken in: a hole's opening on the part, dark as no light gets in,
        where the fixture's housing and the table's painted outlines are much larger."""
        s = self.settings
        blur, flat, level = self._table(grey)
        # Brighter only: what is darker than the table (the fixture's housing, the painted
        # outlines, a shadow) is not a part and must not merge with one it touches.
        op = cv2.subtract if s.polarity == Polarity.BRIGHTER else cv2.absdiff
        diff = np.asarray(op(blur, flat), dtype=np.uint8)
        weak = s.edge_contrast_fraction * level if shaded_sides else level
        fg = _hysteresis(diff, level, weak)
        if speck_px > 0 and s.polarity == Polarity.BRIGHTER:
            darkness = np.asarray(cv2.subtract(flat, blur), dtype=np.uint8)
            fg = _with_dark_specks(fg, darkness, level, speck_px)
        return self._clean(fg)

    def _clean(self, fg: npt.NDArray[np.uint8]) -> npt.NDArray[np.uint8]:
        k = odd_kernel(self.settings.morph_kernel_px, fg.shape[1])
        kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))
        opened = cv2.morphologyEx(fg, cv2.MORPH_OPEN, kernel)
        return np.asarray(cv2.morphologyEx(opened, cv2.MORPH_CLOSE, kernel), dtype=np.uint8)

    def contours(self, image: npt.NDArray[np.uint8]) -> list[npt.NDArray[np.int32]]:
        """Outer contours of the parts in a frame, by segmentation (needs no background);
        specks under a tenth of the smallest part's area are left out. Without the shaded
        sides: these outlines are for an upright shaft's top rim, whose face is lit, and
        under sensor noise the weak threshold only roughens it."""
        found, _ = cv2.findContours(
            self._segment(_grey(image), shaded_sides=False),
            cv2.RETR_EXTERNAL,
            cv2.CHAIN_APPROX_NONE,
        )
        min_px = 0.1 * self.settings.min_area_mm2 * (image.shape[1] / 640.0) ** 2
        return [np.asarray(c, dtype=np.int32) for c in found if cv2.contourArea(c) >= min_px]

    def regions(self, fg: npt.NDArray[np.uint8], min_area_px: float) -> list[Region]:
        """Connected foreground regions, each with its holes filled (a gear's bore, a dark
        stripe of shading); a thin frame (a marking on the table) is left unfilled, so it
        cannot swallow the parts lying inside it."""
        n, labels, stats, _ = cv2.connectedComponentsWithStats(fg, connectivity=8)
        out = []
        for i in range(1, n):
            x, y, w, h, count = (int(v) for v in stats[i])
            if count < min_area_px:
                continue
            sub = np.asarray((labels[y : y + h, x : x + w] == i) * 255, dtype=np.uint8)
            found, _ = cv2.findContours(sub, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
            c = max(found, key=cv2.contourArea)
            filled = np.zeros_like(sub)
            cv2.drawContours(filled, [c], -1, 255, thickness=cv2.FILLED)
            if np.count_nonzero(filled) > 2 * count:
                filled = sub
            m = cv2.moments(filled, binaryImage=True)
            ys, xs = np.nonzero(filled)
            raw = {k: float(m[k]) for k in _RAW}
            cx, cy, ang, l1, l2 = _features(raw)
            out.append(
                Region(
                    centroid=(cx + x, cy + y),
                    angle_rad=ang,
                    elongation=math.sqrt(l1 / l2),
                    area_px=raw["m00"],
                    contour=np.asarray(c + np.array([x, y]), dtype=np.int32),
                    pixels=np.column_stack([xs + x, ys + y]).astype(np.float64),
                )
            )
        return out

    def detect(
        self,
        image: npt.NDArray[np.uint8],
        intrinsics: Intrinsics,
        base_from_camera: F64,
        background: npt.NDArray[np.uint8] | None = None,
        draw: bool = True,
    ) -> Report[ShaftDetection]:
        t0 = time.perf_counter()
        s = self.settings
        model = ShaftModel2D(self.models, intrinsics, base_from_camera, self.table_z)
        depth = base_from_camera[2, 3] - model.mid_height
        mm_per_px = depth / intrinsics.fx
        fg = self.mask(image, background, mm_per_px)
        grey = _grey(image)
        found: list[ShaftDetection] = []
        for region in self.regions(fg, s.min_area_mm2 / mm_per_px**2):
            det = self._lying(region, model, intrinsics, base_from_camera)
            if det is None:
                det = self._standing(region, grey, intrinsics, base_from_camera, mm_per_px)
            if det is not None:
                found.append(det)
        elapsed = (time.perf_counter() - t0) * 1000
        return Report(tuple(found), self._draw(image, found, model) if draw else None, elapsed)

    def _lying(
        self, region: Region, model: ShaftModel2D, intrinsics: Intrinsics, cam: F64
    ) -> ShaftDetection | None:
        s, shaft = self.settings, self.models.shaft
        if region.elongation < s.min_elongation:
            return None
        c = np.asarray(region.centroid)
        axis = np.array([math.cos(region.angle_rad), math.sin(region.angle_rad)])
        t = (region.pixels - c) @ axis
        lo, hi = float(t.min()), float(t.max())
        ends = pixels_to_plane(intrinsics, cam, [c + lo * axis, c + hi * axis], model.mid_height)
        length = float(np.linalg.norm(ends[1, :2] - ends[0, :2]))
        if abs(length - shaft.length) > s.length_tolerance_mm:
            return None
        span = hi - lo
        n_low = np.count_nonzero(t < lo + 0.15 * span)
        n_high = np.count_nonzero(t > hi - 0.15 * span)
        image_dir = region.angle_rad if n_low > n_high else region.angle_rad + math.pi
        yaw = image_direction_to_yaw(intrinsics, cam, region.centroid, image_dir, model.mid_height)
        x, y = pixels_to_plane(intrinsics, cam, [region.centroid], model.mid_height)[0, :2]
        x, y, yaw, resid, grow = self._fit(model, region, span / 2, x, y, yaw)
        # The extent measured on one plane overstates the length by the parallax of the
        # base's top (a lying base stands 40 mm high): compare the silhouette's extent
        # with the model's at the fitted pose instead.
        base_px, body_px = model.polygons(x, y, yaw, grow)
        predicted = (np.vstack([base_px, body_px]) - c) @ axis
        predicted_span = float(predicted.max() - predicted.min())
        if predicted_span > 0:
            length = shaft.length * span / predicted_span
        area_match = math.exp(-abs(grow) / 2.0)
        length_match = 1 - abs(length - shaft.length) / s.length_tolerance_mm
        confidence = max(0.0, min(1.0, area_match * math.exp(-resid) * (0.5 + 0.5 * length_match)))
        return ShaftDetection(
            orientation="lying",
            centroid_px=region.centroid,
            image_angle_deg=math.degrees(region.angle_rad),
            x_mm=float(x),
            y_mm=float(y),
            yaw_deg=math.degrees(yaw) % 360.0,
            length_mm=length,
            confidence=round(confidence, 3),
            top_z_mm=model.mid_height + shaft.diameter / 2,
        )

    def _fit(
        self,
        model: ShaftModel2D,
        region: Region,
        half_len_px: float,
        x: float,
        y: float,
        yaw: float,
    ) -> tuple[float, float, float, float, float]:
        """Gauss-Newton on (x, y, yaw, grow) matching the region's centroid, axis and area."""
        target = np.array(region.centroid)
        scale_area = 1.0 / math.sqrt(region.area_px)

        def residual(p: F64) -> F64:
            m = model.moments(float(p[0]), float(p[1]), float(p[2]), float(p[3]))
            cx, cy, ang, _, _ = _features(m)
            dang = (ang - region.angle_rad + math.pi / 2) % math.pi - math.pi / 2
            darea = (m["m00"] - region.area_px) * scale_area
            return np.array([cx - target[0], cy - target[1], dang * half_len_px, darea])

        p = np.array([x, y, yaw, 0.0])
        steps = np.array([0.5, 0.5, math.radians(0.5), 0.2])
        r = residual(p)
        for _ in range(self.settings.refine_iterations):
            jac = np.column_stack(
                [(residual(p + np.eye(4)[i] * steps[i]) - r) / steps[i] for i in range(4)]
            )
            delta, *_ = np.linalg.lstsq(jac, -r, rcond=None)
            p = p + delta
            r = residual(p)
            if np.max(np.abs(delta[:2])) < 0.01 and abs(delta[2]) < 1e-4:
                break
        return float(p[0]), float(p[1]), float(p[2]), float(np.linalg.norm(r[:3])), float(p[3])

    def _dark_centre(self, grey: npt.NDArray[np.uint8], region: Region, mm_per_px: float) -> bool:
        """Is the middle of the region much darker than the region (a bore, not a shaft top)?"""
        r = max(1, round(self.models.small_gear.bore_diameter / 4 / mm_per_px))
        u, v = round(region.centroid[0]), round(region.centroid[1])
        h, w = grey.shape
        if not (r <= u < w - r and r <= v < h - r):
            return False
        centre = float(np.mean(grey[v - r : v + r + 1, u - r : u + r + 1]))
        xs, ys = region.pixels[:, 0].astype(np.intp), region.pixels[:, 1].astype(np.intp)
        body = float(np.median(grey[ys, xs]))
        return centre < 0.5 * body

    def _standing(
        self,
        region: Region,
        grey: npt.NDArray[np.uint8],
        intrinsics: Intrinsics,
        cam: F64,
        mm_per_px: float,
    ) -> ShaftDetection | None:
        """A compact region the size of the shaft's base: perhaps an upright shaft. One view
        cannot place it (its top is 120 mm up); `StandingLocator` triangulates it."""
        shaft = self.models.shaft
        _, radius = cv2.minEnclosingCircle(region.contour)
        diameter = 2 * radius * mm_per_px
        if region.elongation >= self.settings.min_elongation:
            return None
        if not shaft.base_diameter * 0.85 <= diameter <= shaft.base_diameter + shaft.length * 0.6:
            return None
        circularity = region.area_px / (math.pi * radius * radius)
        if circularity > 0.9 and self._dark_centre(grey, region, mm_per_px):
            return None  # a round part with a dark bore in the middle is a gear
        x, y = pixels_to_plane(
            intrinsics, cam, [region.centroid], self.table_z + shaft.base_height
        )[0, :2]
        return ShaftDetection(
            orientation="standing",
            centroid_px=region.centroid,
            image_angle_deg=0.0,
            x_mm=float(x),
            y_mm=float(y),
            yaw_deg=0.0,
            length_mm=shaft.length,
            confidence=0.3,
            top_z_mm=self.table_z + shaft.length,
            needs_depth=True,
        )

    @staticmethod
    def _draw(
        image: npt.NDArray[np.uint8], found: list[ShaftDetection], model: ShaftModel2D
    ) -> npt.NDArray[np.uint8]:
        img = overlay.canvas(image)
        for d in found:
            if d.orientation == "lying":
                base, body = model.polygons(d.x_mm, d.y_mm, math.radians(d.yaw_deg))
                overlay.contour(img, base.astype(np.int32), overlay.YELLOW)
                overlay.contour(img, body.astype(np.int32), overlay.YELLOW)
                c = project(model.intrinsics, model.camera, [[d.x_mm, d.y_mm, model.mid_height]])[0]
                yaw = math.radians(d.yaw_deg)
                tip = project(
                    model.intrinsics,
                    model.camera,
                    [[d.x_mm + 50 * math.cos(yaw), d.y_mm + 50 * math.sin(yaw), model.mid_height]],
                )[0]
                ang = math.atan2(tip[1] - c[1], tip[0] - c[0])
                length = float(np.hypot(*(tip - c)))
                overlay.axis(img, (float(c[0]), float(c[1])), ang, length, overlay.RED)
                at = (float(c[0]) + 10, float(c[1]) - 10)
            else:
                overlay.cross(img, d.centroid_px, overlay.RED)
                at = d.centroid_px
            overlay.label(
                img,
                at,
                f"shaft {d.orientation} ({d.x_mm:.1f},{d.y_mm:.1f}) "
                f"{d.yaw_deg:.1f}deg {d.confidence:.2f}",
                overlay.RED,
            )
        return img
