"""Gears: the original Hough pipeline, then a metric rim fit and the step-side check.

Original cell: grey, equalise, median filter, Canny, Hough circles, radius band per gear.
FlexCell keeps that for candidates, then fits the rim in the robot frame: every rim edge
point is back-projected onto the top rim's plane on the side away from the camera's nadir,
and anywhere down the side wall on the side toward it, where the wall shows, so the
perspective shift of a thick disc off the optical axis does not bias the centre; the fit
starts from the circle most points agree on, so an edge touching the rim from outside (the
table's painted outlines, a neighbour) does not drag it. The small gear's raised hub shows
as a concentric circle: a grey-level step across the hub radius says "step side up".
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import cv2
import numpy as np
import numpy.typing as npt

from cell.vision import overlay
from cell.vision.circlefit import fit_circle
from cell.vision.geometry import F64, pixels_to_plane, project
from cell.vision.parts import GearModel, PartModels
from cell.vision.results import GearDetection, Report
from cell.vision.settings import Equalisation, GearSettings, odd_kernel
from drivers.devices.interfaces import Intrinsics


@dataclass(frozen=True)
class _Hypothesis:
    kind: str
    orientation: str
    top_z: float
    bottom_z: float
    model: GearModel


def _hypotheses(models: PartModels, table_z: float) -> list[_Hypothesis]:
    sg, bg = models.small_gear, models.big_gear
    return [
        _Hypothesis("small_gear", "step_up", table_z + sg.thickness, table_z, sg),
        _Hypothesis(
            "small_gear",
            "step_down",
            table_z + sg.thickness + sg.step_height,
            table_z + sg.step_height,
            sg,
        ),
        _Hypothesis("big_gear", "flat", table_z + bg.thickness, table_z, bg),
    ]


def _resize(image: npt.NDArray[np.uint8], scale: float) -> npt.NDArray[np.uint8]:
    if scale == 1.0:
        return image
    small = cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    return np.asarray(small, dtype=np.uint8)


def _grey(image: npt.NDArray[np.uint8]) -> npt.NDArray[np.uint8]:
    if image.ndim == 3:
        return np.asarray(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY), dtype=np.uint8)
    return image


@dataclass(frozen=True)
class _EdgeRoi:
    points: F64
    """Edge pixels (x, y), image coordinates."""
    magnitude: npt.NDArray[np.float32]
    origin: tuple[int, int]

    def subpixel(self, pts: F64, centre: tuple[float, float]) -> F64:
        """Move each edge pixel to the gradient peak along the radial direction (parabola)."""
        n = pts - np.asarray(centre)
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
        local = pts - np.asarray(self.origin, dtype=np.float64)
        samples = []
        for k in (-1.0, 0.0, 1.0):
            q = (local + k * n).astype(np.float32)
            samples.append(
                cv2.remap(self.magnitude, q[:, 0:1], q[:, 1:2], cv2.INTER_LINEAR).ravel()
            )
        m_minus, m0, m_plus = (np.asarray(a, dtype=np.float64) for a in samples)
        denom = m_minus - 2 * m0 + m_plus
        with np.errstate(divide="ignore", invalid="ignore"):
            offset = np.where(denom < -1e-6, 0.5 * (m_minus - m_plus) / denom, 0.0)
        return np.asarray(pts + np.clip(offset, -1.0, 1.0)[:, None] * n, dtype=np.float64)


def _depth_to_plane(intrinsics: Intrinsics, base_from_camera: F64, z_mm: float) -> float:
    centre = (intrinsics.cx, intrinsics.cy)
    point = pixels_to_plane(intrinsics, base_from_camera, [centre], z_mm)[0]
    return float((base_from_camera[:3, :3].T @ (point - base_from_camera[:3, 3]))[2])


def expected_radius_px(
    intrinsics: Intrinsics, base_from_camera: F64, radius_mm: float, z_mm: float
) -> float:
    """Image radius of a horizontal circle at height z_mm near the optical axis."""
    return radius_mm * intrinsics.fx / _depth_to_plane(intrinsics, base_from_camera, z_mm)


def radius_bands(
    intrinsics: Intrinsics,
    base_from_camera: F64,
    models: PartModels,
    settings: GearSettings,
    table_z: float = 0.0,
) -> dict[str, tuple[float, float]]:
    """Pixel radius band per gear kind, from the model, the intrinsics and the camera height.

    With the original cell's camera (1600x1200, 0.5 m) these come out near its 50-70 px
    (small) and 70-90 px (big); the bands meet halfway if the tolerance makes them overlap.
    """
    radii: dict[str, list[float]] = {}
    for h in _hypotheses(models, table_z):
        r = expected_radius_px(intrinsics, base_from_camera, h.model.radius, h.top_z)
        radii.setdefault(h.kind, []).append(r)
    tol = settings.band_tolerance
    small = (min(radii["small_gear"]) * (1 - tol), max(radii["small_gear"]) * (1 + tol))
    big = (min(radii["big_gear"]) * (1 - tol), max(radii["big_gear"]) * (1 + tol))
    if small[1] > big[0]:
        mid = (max(radii["small_gear"]) + min(radii["big_gear"])) / 2
        small, big = (small[0], mid), (mid, big[1])
    return {"small_gear": small, "big_gear": big}


def _rim_points(
    points: F64, centre: tuple[float, float], radius: float, band: float
) -> tuple[F64, float]:
    """The outermost edge point per angular bin near the circle, and the rim's coverage."""
    d = points - np.asarray(centre)
    dist = np.hypot(d[:, 0], d[:, 1])
    keep = np.abs(dist - radius) < band
    if np.count_nonzero(keep) < 8:
        return np.empty((0, 2)), 0.0
    d, dist, pts = d[keep], dist[keep], points[keep]
    n_bins = max(36, int(2 * math.pi * radius / 1.5))
    ang = np.arctan2(d[:, 1], d[:, 0])
    bins = ((ang + math.pi) / (2 * math.pi) * n_bins).astype(np.int64) % n_bins
    order = np.lexsort((dist, bins))
    last = np.ones(order.size, dtype=bool)
    last[:-1] = bins[order][1:] != bins[order][:-1]
    return pts[order[last]], float(np.unique(bins).size / n_bins)


def _circumcircles(a: F64, b: F64, c: F64) -> tuple[F64, F64]:
    """Centres (M, 2) and radii (M,) of the circles through point triplets (M, 2) each;
    collinear triplets get an infinite radius."""
    ab, ac = b - a, c - a
    d = 2.0 * (ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0])
    sq_b, sq_c = (ab * ab).sum(axis=1), (ac * ac).sum(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ux = (ac[:, 1] * sq_b - ab[:, 1] * sq_c) / d
        uy = (ab[:, 0] * sq_c - ac[:, 0] * sq_b) / d
    radius = np.where(np.abs(d) > 1e-9, np.hypot(ux, uy), np.inf)
    return np.column_stack([ux, uy]) + a, np.asarray(radius, dtype=np.float64)


def _rim_targets(
    top: F64, bottom: F64, centres: F64, radii: F64
) -> tuple[F64, F64, npt.NDArray[np.bool_]]:
    """For circles (M, 2), (M,) and rim edge points (N, 2) back-projected onto the rim's
    top and bottom planes: where each point meets the gear's outline (M, N, 2), how far
    from the circle that is (M, N) and whether it lies on the wall (M, N).

    On the side away from the camera's nadir the outline is the top rim. On the side facing
    it the side wall shows between the top and the bottom rim, a band a few pixels wide
    that the median filter blurs, so the edge found there lies anywhere on the wall: a
    point is on the outline if the stretch of its ray down the wall, from the top plane to
    the bottom plane, meets the circle; otherwise its nearer end is the target."""
    ox = top[None, :, 0] - centres[:, 0:1]
    oy = top[None, :, 1] - centres[:, 1:2]
    sx, sy = bottom[:, 0] - top[:, 0], bottom[:, 1] - top[:, 1]
    r = radii[:, None]
    e_top = np.hypot(ox, oy) - r
    e_bottom = np.hypot(ox + sx, oy + sy) - r
    with np.errstate(divide="ignore", invalid="ignore"):
        down_wall = np.clip(e_top / (e_top - e_bottom), 0.0, 1.0)
    faces_camera = ox * sx + oy * sy < 0
    down_wall = np.where(faces_camera & np.isfinite(down_wall), down_wall, 0.0)
    tx, ty = ox + down_wall * sx, oy + down_wall * sy
    residuals = np.abs(np.hypot(tx, ty) - r)
    targets = np.stack([tx, ty], axis=2) + centres[:, None]
    return targets, residuals, (down_wall > 0) & (down_wall < 1)


def _consensus_circle(
    top: F64, bottom: F64, radius_mm: float, settings: GearSettings
) -> tuple[float, float, float]:
    """The circle of about the model's radius that most rim points lie on.

    Circles through random triplets of points (fixed seed: one frame, one answer), in each
    plane, are scored by the points within `rim_outlier_mm` of them. A least-squares
    start would be dragged outward by any edge just outside the rim that the outermost-edge
    rule took instead of it (a painted outline touching the gear, a neighbour), and the
    outlier cut that follows cannot undo a bias that large."""
    n = top.shape[0]
    rng = np.random.default_rng(0)
    idx = rng.integers(0, n, size=(settings.rim_consensus_samples, 3))
    centres, radii = [], []
    for pts in (top, bottom):
        plane_centres, plane_radii = _circumcircles(pts[idx[:, 0]], pts[idx[:, 1]], pts[idx[:, 2]])
        centres.append(plane_centres)
        radii.append(plane_radii)
    centre, radius = np.concatenate(centres), np.concatenate(radii)
    plausible = np.abs(radius - radius_mm) <= settings.radius_tolerance_mm
    if not plausible.any():
        x, y, r, _ = fit_circle(top)
        return x, y, r
    centre, radius = centre[plausible], radius[plausible]
    _, res, _ = _rim_targets(top, bottom, centre, radius)
    # MSAC: an inlier costs its squared residual, an outlier the cut's, so of the circles
    # most points agree on the one they agree with best wins.
    cost = np.minimum(res, settings.rim_outlier_mm) ** 2
    best = int(np.argmin(cost.sum(axis=1)))
    return float(centre[best, 0]), float(centre[best, 1]), float(radius[best])


def _metric_fit(
    rim_px: F64,
    intrinsics: Intrinsics,
    base_from_camera: F64,
    hyp: _Hypothesis,
    settings: GearSettings,
) -> tuple[float, float, float, float]:
    """Centre x, y, radius (mm) and RMS residual of the rim in the base frame.

    Every edge point is back-projected onto the rim's top and bottom planes and fitted
    where it meets the gear's outline (`_rim_targets`), so the perspective shift of a thick
    disc off the optical axis does not bias the centre. Starting from the circle most
    points agree on, points off it by more than `rim_outlier_mm` and three robust sigmas
    (the edges of what touches the rim: the fixture's jaws round a gear on the shaft, a
    neighbour, the table's painted outlines) are left out."""
    top = pixels_to_plane(intrinsics, base_from_camera, rim_px, hyp.top_z)[:, :2]
    bottom = pixels_to_plane(intrinsics, base_from_camera, rim_px, hyp.bottom_z)[:, :2]
    x, y, r = _consensus_circle(top, bottom, hyp.model.radius, settings)
    keep = np.ones(top.shape[0], dtype=bool)
    for _ in range(settings.rim_fit_iterations):
        targets, res, on_wall = _rim_targets(top, bottom, np.array([[x, y]]), np.array([r]))
        sigma = 1.4826 * float(np.median(res[0]))
        inliers = res[0] < max(settings.rim_outlier_mm, 3 * sigma)
        if np.count_nonzero(inliers) >= max(8, res.shape[1] // 2):
            keep = inliers
        # A point whose wall stretch the circle already crosses is satisfied: left in, it
        # would hold the circle where it is while the rest pull it into place.
        active = keep & ~on_wall[0]
        fitted = fit_circle(targets[0][active if np.count_nonzero(active) >= 8 else keep])
        moved = max(abs(fitted[0] - x), abs(fitted[1] - y), abs(fitted[2] - r))
        x, y, r = fitted[:3]
        if moved < 1e-4:
            break
    _, res, _ = _rim_targets(top, bottom, np.array([[x, y]]), np.array([r]))
    return x, y, r, float(np.sqrt(np.mean(res[0][keep] ** 2)))


def step_contrast(
    grey: npt.NDArray[np.uint8],
    centre: tuple[float, float],
    hub_radius_px: float,
    bore_radius_px: float,
    outer_radius_px: float,
) -> float:
    """Relative grey-level jump across the hub radius, less the typical jump elsewhere on
    the face (0 when the face is plain: light falling across the face changes its grey
    smoothly, a hub's edge changes it at one radius)."""
    r0, r1 = bore_radius_px * 1.25, outer_radius_px * 0.9
    size = math.ceil(r1) + 1
    h, w = grey.shape
    x0, y0 = int(centre[0]) - size, int(centre[1]) - size
    x1, y1 = int(centre[0]) + size + 1, int(centre[1]) + size + 1
    if x0 < 0 or y0 < 0 or x1 > w or y1 > h or r1 - r0 < 6:
        return 0.0
    roi = grey[y0:y1, x0:x1].astype(np.float64)
    yy, xx = np.mgrid[y0:y1, x0:x1]
    d = np.hypot(xx - centre[0], yy - centre[1])
    keep = (d >= r0) & (d < r1)
    ring = np.floor(d[keep]).astype(np.intp)
    counts = np.bincount(ring)
    sums = np.bincount(ring, weights=roi[keep])
    valid = counts > 0
    radii = np.nonzero(valid)[0]
    profile = sums[valid] / counts[valid]
    if radii.size < 6:
        return 0.0
    gap = max(2, round(hub_radius_px * 0.12))
    jumps = np.abs(profile[gap:] - profile[:-gap])
    mid_r = (radii[gap:] + radii[:-gap]) / 2
    near = np.abs(mid_r - hub_radius_px) <= 1.5
    far = np.abs(mid_r - hub_radius_px) > gap + 1.5
    if not near.any() or not far.any():
        return 0.0
    level = max(float(np.median(profile)), 1.0)
    return max(0.0, float(jumps[near].max() - np.median(jumps[far])) / level)


class GearDetector:
    """Finds the small and the big gears in a frame taken looking down on the table."""

    def __init__(
        self,
        models: PartModels,
        settings: GearSettings,
        table_z_mm: float = 0.0,
        orientation: str | None = None,
    ):
        """`orientation` (step_up, step_down, flat), when known, fixes the height the rim is
        judged at instead of reading it from the hub's contrast: on the shaft the shaft's
        own top edge lies near the hub's radius and can pass for the hub's edge."""
        self.models = models
        self.settings = settings
        self.table_z = table_z_mm
        self.orientation = orientation

    def detect(
        self,
        image: npt.NDArray[np.uint8],
        intrinsics: Intrinsics,
        base_from_camera: F64,
        draw: bool = True,
    ) -> Report[GearDetection]:
        t0 = time.perf_counter()
        s = self.settings
        width = image.shape[1]
        grey = _grey(image)
        scale = min(1.0, s.hough_width_px / width)
        k_small = odd_kernel(s.median_kernel_px, round(width * scale))
        kernel = odd_kernel(s.median_kernel_px, width)
        if s.equalisation == Equalisation.STRETCH:
            med = cv2.medianBlur(_resize(grey, scale), k_small)
            lo, hi, _, _ = cv2.minMaxLoc(med)
            alpha = 255.0 / max(hi - lo, 1.0)
            med = np.asarray(cv2.convertScaleAbs(med, alpha=alpha, beta=-lo * alpha), np.uint8)
            full, gain = grey, (alpha, -lo * alpha)
        else:
            if s.equalisation == Equalisation.GLOBAL:
                full = np.asarray(cv2.equalizeHist(grey), dtype=np.uint8)
            else:
                clahe = cv2.createCLAHE(clipLimit=s.clahe_clip, tileGridSize=(8, 8))
                full = np.asarray(clahe.apply(grey), dtype=np.uint8)
            med = cv2.medianBlur(_resize(full, scale), k_small)
            gain = (1.0, 0.0)
        bands = radius_bands(intrinsics, base_from_camera, self.models, s, self.table_z)
        r_min = bands["small_gear"][0] * scale
        r_max = bands["big_gear"][1] * scale
        circles = cv2.HoughCircles(
            med,
            cv2.HOUGH_GRADIENT,
            dp=1.0,
            minDist=1.5 * r_min,
            param1=s.canny_high,
            param2=s.hough_accumulator,
            minRadius=int(r_min),
            maxRadius=math.ceil(r_max),
        )
        found: list[GearDetection] = []
        if circles is not None:
            for u, v, r in circles[0]:
                centre = ((float(u) + 0.5) / scale - 0.5, (float(v) + 0.5) / scale - 0.5)
                radius = float(r) / scale
                edges = self._edges(full, gain, centre, radius * (1 + s.band_tolerance) + 8, kernel)
                det = self._verify(grey, edges, centre, radius, bands, intrinsics, base_from_camera)
                if det is not None and not any(
                    math.hypot(det.x_mm - o.x_mm, det.y_mm - o.y_mm) < o.radius_mm for o in found
                ):
                    found.append(det)
        elapsed = (time.perf_counter() - t0) * 1000
        return Report(tuple(found), self._draw(image, found) if draw else None, elapsed)

    def _edges(
        self,
        eq: npt.NDArray[np.uint8],
        gain: tuple[float, float],
        centre: tuple[float, float],
        half: float,
        kernel: int,
    ) -> _EdgeRoi:
        """Canny edge pixels and the gradient magnitude in a square around a circle."""
        h, w = eq.shape
        pad = kernel
        x0 = max(0, int(centre[0] - half) - pad)
        y0 = max(0, int(centre[1] - half) - pad)
        x1 = min(w, int(centre[0] + half) + pad + 1)
        y1 = min(h, int(centre[1] + half) + pad + 1)
        roi = cv2.medianBlur(np.ascontiguousarray(eq[y0:y1, x0:x1]), kernel)
        if gain != (1.0, 0.0):
            roi = cv2.convertScaleAbs(roi, alpha=gain[0], beta=gain[1])
        edges = cv2.Canny(roi, self.settings.canny_low, self.settings.canny_high)
        gx = cv2.Sobel(roi, cv2.CV_32F, 1, 0, ksize=3)
        gy = cv2.Sobel(roi, cv2.CV_32F, 0, 1, ksize=3)
        ys, xs = np.nonzero(edges)
        return _EdgeRoi(
            np.column_stack([xs + x0, ys + y0]).astype(np.float64),
            np.asarray(cv2.magnitude(gx, gy), dtype=np.float32),
            (x0, y0),
        )

    def _verify(
        self,
        grey: npt.NDArray[np.uint8],
        edges: _EdgeRoi,
        centre: tuple[float, float],
        radius: float,
        bands: dict[str, tuple[float, float]],
        intrinsics: Intrinsics,
        base_from_camera: F64,
    ) -> GearDetection | None:
        s = self.settings
        band = s.refine_band_px * grey.shape[1] / 640.0
        # Hough's centre is good to a few pixels, its radius is coarse: measure the rim
        # coverage at each kind's expected radius and fit the kind whose rim is really there.
        best: tuple[float, str, F64] | None = None
        for kind, (lo, hi) in bands.items():
            expected = (lo + hi) / 2
            rim, coverage = _rim_points(edges.points, centre, expected, (hi - lo) / 2 + band)
            if best is None or coverage > best[0]:
                best = (coverage, kind, rim)
        assert best is not None
        coverage, kind, rim = best
        if coverage < s.min_edge_coverage:
            return None
        rim = edges.subpixel(rim, centre)
        hyps = [h for h in _hypotheses(self.models, self.table_z) if h.kind == kind]
        known = [h for h in hyps if h.orientation == self.orientation]
        hyp = (known or hyps)[0]
        x, y, r, rms = _metric_fit(rim, intrinsics, base_from_camera, hyp, s)
        contrast = 0.0
        if kind == "small_gear" and not known:
            m = hyp.model
            hub_z = self.table_z + m.thickness + m.step_height
            c_uv = project(intrinsics, base_from_camera, [[x, y, hub_z]])[0]
            hub_px = expected_radius_px(intrinsics, base_from_camera, m.step_diameter / 2, hub_z)
            bore_px = expected_radius_px(intrinsics, base_from_camera, m.bore_diameter / 2, hub_z)
            contrast = step_contrast(
                grey, (float(c_uv[0]), float(c_uv[1])), hub_px, bore_px, radius * 0.95
            )
            if contrast < s.step_min_contrast:
                hyp = hyps[1]
                x, y, r, rms = _metric_fit(rim, intrinsics, base_from_camera, hyp, s)
        if abs(r - hyp.model.radius) > s.radius_tolerance_mm:
            return None
        c_uv = project(intrinsics, base_from_camera, [[x, y, hyp.top_z]])[0]
        r_px = expected_radius_px(intrinsics, base_from_camera, r, hyp.top_z)
        fit_quality = math.exp(-rms / 1.0)
        size_quality = 1.0 - abs(r - hyp.model.radius) / s.radius_tolerance_mm
        return GearDetection(
            kind=kind,
            orientation=hyp.orientation,
            centre_px=(float(c_uv[0]), float(c_uv[1])),
            radius_px=r_px,
            x_mm=x,
            y_mm=y,
            top_z_mm=hyp.top_z,
            radius_mm=r,
            confidence=round(
                max(0.0, min(1.0, coverage * fit_quality * (0.5 + 0.5 * size_quality))), 3
            ),
            step_contrast=contrast,
        )

    @staticmethod
    def _draw(image: npt.NDArray[np.uint8], found: list[GearDetection]) -> npt.NDArray[np.uint8]:
        img = overlay.canvas(image)
        for g in found:
            colour = overlay.GREEN if g.kind == "big_gear" else overlay.CYAN
            overlay.circle(img, g.centre_px, g.radius_px, colour)
            if g.orientation == "step_up":
                overlay.circle(img, g.centre_px, g.radius_px * 0.62, overlay.YELLOW)
            text = f"{g.kind} {g.orientation} ({g.x_mm:.1f},{g.y_mm:.1f}) {g.confidence:.2f}"
            overlay.label(
                img, (g.centre_px[0] - g.radius_px, g.centre_px[1] - g.radius_px - 6), text, colour
            )
        return img


def pick_gear(
    found: tuple[GearDetection, ...], kind: str, prefer: str | None = None
) -> GearDetection | None:
    """The original's choice among candidates of one kind: the smaller circle for the small
    gear, the larger for the big one; among small gears, the one in orientation `prefer`."""
    cands = [g for g in found if g.kind == kind]
    if prefer is not None and any(g.orientation == prefer for g in cands):
        cands = [g for g in cands if g.orientation == prefer]
    if not cands:
        return None
    key = (lambda g: g.radius_mm) if kind == "small_gear" else (lambda g: -g.radius_mm)
    return min(cands, key=key)
