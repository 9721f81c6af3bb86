"""Small PyBullet scenes for the camera's tests and the vision bench.

The sim helper's world builds the full cell; these are the same parts (dimensions from
`cell.vision.parts`) as visual primitives, posed exactly, each with its ground truth, so a
detector can be checked against the truth without running the physics. Through-holes cannot
be cut in primitives: the bores and the cross-hole are thin dark discs where the holes open.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
import pybullet as p
from scipy.spatial.transform import Rotation

from cell.vision.parts import PartModels, load_part_models

M = 1e-3
TABLE_RGBA = (0.20, 0.25, 0.20, 1.0)
METAL_RGBA = (0.78, 0.78, 0.80, 1.0)
GEAR_RGBA = (0.72, 0.72, 0.75, 1.0)
HUB_RGBA = (0.58, 0.58, 0.62, 1.0)
HOLE_RGBA = (0.06, 0.06, 0.06, 1.0)
MARKER_MM = 0.3


@dataclass(frozen=True)
class PlacedPart:
    """Ground truth of one part: x, y (mm, base frame) of its reference point, yaw (deg)."""

    kind: str
    x_mm: float
    y_mm: float
    yaw_deg: float
    orientation: str
    top_z_mm: float
    bodies: tuple[int, ...] = field(default=())
    hole_axis_deg: float = 0.0


def _quat_xyzw(matrix: npt.NDArray[np.float64]) -> list[float]:
    return [float(v) for v in Rotation.from_matrix(matrix).as_quat()]


def _body(
    client: int,
    shape: int,
    position_mm: npt.ArrayLike,
    rotation: npt.NDArray[np.float64],
    rgba: tuple[float, float, float, float],
    radius_mm: float = 0.0,
    length_mm: float = 0.0,
    half_extents_mm: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> int:
    if shape == p.GEOM_CYLINDER:
        vis = p.createVisualShape(
            shape,
            radius=radius_mm * M,
            length=length_mm * M,
            rgbaColor=list(rgba),
            physicsClientId=client,
        )
    else:
        vis = p.createVisualShape(
            shape,
            halfExtents=[h * M for h in half_extents_mm],
            rgbaColor=list(rgba),
            physicsClientId=client,
        )
    pos = (np.asarray(position_mm, dtype=np.float64) * M).tolist()
    return int(
        p.createMultiBody(
            baseMass=0,
            baseVisualShapeIndex=vis,
            basePosition=pos,
            baseOrientation=_quat_xyzw(rotation),
            physicsClientId=client,
        )
    )


def _axis_rotation(direction: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """A rotation taking local z onto `direction`."""
    d = direction / np.linalg.norm(direction)
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, d)
    s, c = float(np.linalg.norm(v)), float(z @ d)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    return np.asarray(Rotation.from_rotvec(v / s * math.atan2(s, c)).as_matrix())


def add_table(client: int, rgba: tuple[float, float, float, float] = TABLE_RGBA) -> int:
    return _body(
        client, p.GEOM_BOX, (150.0, 0.0, -10.0), np.eye(3), rgba, half_extents_mm=(700, 700, 10)
    )


def lying_shaft_tilt_rad(models: PartModels) -> float:
    """A lying shaft rests on its base's rim and its tip, so its axis dips toward the tip."""
    s = models.shaft
    return math.atan2(s.base_diameter / 2 - s.diameter / 2, s.length - s.base_height)


def add_shaft(
    client: int,
    x_mm: float,
    y_mm: float,
    yaw_deg: float,
    standing: bool = False,
    hole_axis_deg: float = 0.0,
    z_mm: float = 0.0,
    models: PartModels | None = None,
) -> PlacedPart:
    """A shaft lying (axis from base to tip along `yaw_deg`) or standing on its base at z_mm.

    The reference point is the axis' mid-length point projected on the table; for a standing
    shaft `hole_axis_deg` is the yaw of the cross-hole's axis, for a lying one its tilt from
    the table (0: across the shaft, the openings on its sides; 90: one opening on top)."""
    m = models or load_part_models()
    s = m.shaft
    yaw = math.radians(yaw_deg)
    if standing:
        axis = np.array([0.0, 0.0, 1.0])
        foot = np.array([x_mm, y_mm, z_mm])
        hole_dir = np.array(
            [math.cos(math.radians(hole_axis_deg)), math.sin(math.radians(hole_axis_deg)), 0.0]
        )
    else:
        a = lying_shaft_tilt_rad(m)
        axis = np.array([math.cos(yaw) * math.cos(a), math.sin(yaw) * math.cos(a), -math.sin(a)])
        mid_height = s.diameter / 2 * math.cos(a) + (s.length / 2) * math.sin(a)
        mid = np.array([x_mm, y_mm, z_mm + mid_height])
        foot = mid - axis * s.length / 2
        side = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
        roll = math.radians(hole_axis_deg)
        hole_dir = math.cos(roll) * side + math.sin(roll) * np.cross(axis, side)
    rot = _axis_rotation(axis)
    bodies = [
        _body(
            client,
            p.GEOM_CYLINDER,
            foot + axis * s.base_height / 2,
            rot,
            METAL_RGBA,
            radius_mm=s.base_diameter / 2,
            length_mm=s.base_height,
        ),
        _body(
            client,
            p.GEOM_CYLINDER,
            foot + axis * (s.base_height + s.length) / 2,
            rot,
            METAL_RGBA,
            radius_mm=s.diameter / 2,
            length_mm=s.length - s.base_height,
        ),
    ]
    hole_centre = foot + axis * (s.length - s.cross_hole_from_top)
    hole_rot = _axis_rotation(hole_dir)
    for sign in (1.0, -1.0):
        bodies.append(
            _body(
                client,
                p.GEOM_CYLINDER,
                hole_centre + sign * hole_dir * (s.diameter / 2 + MARKER_MM / 3),
                hole_rot,
                HOLE_RGBA,
                radius_mm=s.cross_hole_diameter / 2,
                length_mm=MARKER_MM,
            )
        )
    top = foot + axis * s.length
    if standing:
        return PlacedPart(
            "shaft",
            x_mm,
            y_mm,
            0.0,
            "standing",
            float(top[2]),
            tuple(bodies),
            hole_axis_deg % 180.0,
        )
    top_z = float(mid[2] + s.diameter / 2)
    return PlacedPart("shaft", x_mm, y_mm, yaw_deg % 360.0, "lying", top_z, tuple(bodies))


def add_gear(
    client: int,
    kind: str,
    x_mm: float,
    y_mm: float,
    step_up: bool = False,
    z_mm: float = 0.0,
    models: PartModels | None = None,
) -> PlacedPart:
    """A small gear (step up or down) or big gear lying flat with its bore centre at x, y."""
    m = models or load_part_models()
    if kind not in ("small_gear", "big_gear"):
        raise ValueError(f"unknown gear kind {kind!r}")
    g = m.small_gear if kind == "small_gear" else m.big_gear
    eye = np.eye(3)
    step_h = g.step_height if g.step_diameter > 0 else 0.0
    disc_z0 = z_mm + (0.0 if step_up or step_h == 0 else step_h)
    bodies = [
        _body(
            client,
            p.GEOM_CYLINDER,
            (x_mm, y_mm, disc_z0 + g.thickness / 2),
            eye,
            GEAR_RGBA,
            radius_mm=g.diameter / 2,
            length_mm=g.thickness,
        )
    ]
    top = disc_z0 + g.thickness
    if step_h > 0:
        hub_z0 = top if step_up else z_mm
        bodies.append(
            _body(
                client,
                p.GEOM_CYLINDER,
                (x_mm, y_mm, hub_z0 + step_h / 2),
                eye,
                HUB_RGBA,
                radius_mm=g.step_diameter / 2,
                length_mm=step_h,
            )
        )
        top_face = hub_z0 + step_h if step_up else top
    else:
        top_face = top
    bodies.append(
        _body(
            client,
            p.GEOM_CYLINDER,
            (x_mm, y_mm, top_face + MARKER_MM / 3),
            eye,
            HOLE_RGBA,
            radius_mm=g.bore_diameter / 2,
            length_mm=MARKER_MM,
        )
    )
    orientation = "flat" if step_h == 0 else ("step_up" if step_up else "step_down")
    return PlacedPart(kind, x_mm, y_mm, 0.0, orientation, float(top_face), tuple(bodies))


def add_pin(
    client: int,
    centre_mm: tuple[float, float, float],
    axis_yaw_deg: float,
    models: PartModels | None = None,
) -> int:
    """A pin lying horizontally through `centre_mm` along `axis_yaw_deg`."""
    m = models or load_part_models()
    yaw = math.radians(axis_yaw_deg)
    rot = _axis_rotation(np.array([math.cos(yaw), math.sin(yaw), 0.0]))
    return _body(
        client,
        p.GEOM_CYLINDER,
        centre_mm,
        rot,
        METAL_RGBA,
        radius_mm=m.pin_diameter / 2,
        length_mm=m.pin_length,
    )


@dataclass(frozen=True)
class Chessboard:
    """A flat chessboard target; corners are OpenCV's inner corners, row by row."""

    inner_corners: tuple[int, int]
    square_mm: float
    origin_mm: tuple[float, float, float]
    bodies: tuple[int, ...]

    def object_points(self) -> npt.NDArray[np.float64]:
        """Inner corners in the board frame (x along columns, y along rows, z=0), mm."""
        cols, rows = self.inner_corners
        grid = np.mgrid[0:cols, 0:rows].T.reshape(-1, 2) * self.square_mm
        return np.hstack([grid, np.zeros((grid.shape[0], 1))]).astype(np.float64)

    def base_points(self) -> npt.NDArray[np.float64]:
        """Inner corners in the robot base frame, mm (the board lies flat, axes along x, y)."""
        return np.asarray(self.object_points() + np.asarray(self.origin_mm), dtype=np.float64)


def add_chessboard(
    client: int,
    origin_mm: tuple[float, float, float],
    inner_corners: tuple[int, int] = (8, 6),
    square_mm: float = 20.0,
) -> Chessboard:
    """Black tiles on a white plate; `origin_mm` is the first inner corner on the tiles' top."""
    cols, rows = inner_corners
    ox, oy, oz = origin_mm
    tile_h = 0.2
    plate_w = (cols + 3) * square_mm
    plate_h = (rows + 3) * square_mm
    centre = (ox + (cols - 1) * square_mm / 2, oy + (rows - 1) * square_mm / 2, oz - tile_h - 1)
    bodies = [
        _body(
            client,
            p.GEOM_BOX,
            centre,
            np.eye(3),
            (0.95, 0.95, 0.95, 1.0),
            half_extents_mm=(plate_w / 2, plate_h / 2, 1.0),
        )
    ]
    half = square_mm / 2
    for i in range(cols + 1):
        for j in range(rows + 1):
            if (i + j) % 2:
                continue
            cx = ox + (i - 1) * square_mm + half
            cy = oy + (j - 1) * square_mm + half
            bodies.append(
                _body(
                    client,
                    p.GEOM_BOX,
                    (cx, cy, oz - tile_h / 2),
                    np.eye(3),
                    (0.05, 0.05, 0.05, 1.0),
                    half_extents_mm=(half, half, tile_h / 2),
                )
            )
    return Chessboard(inner_corners, square_mm, origin_mm, tuple(bodies))
