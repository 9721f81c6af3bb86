"""Typed results of the detectors: each carries a confidence; each report an overlay image."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Generic, TypeVar

import numpy as np
import numpy.typing as npt

from cell.vision.geometry import gripper_quaternion

T = TypeVar("T")


@dataclass(frozen=True)
class GearDetection:
    kind: str
    """'small_gear' or 'big_gear'."""
    orientation: str
    """'step_up', 'step_down' (small gear) or 'flat' (big gear)."""
    centre_px: tuple[float, float]
    radius_px: float
    x_mm: float
    y_mm: float
    top_z_mm: float
    radius_mm: float
    confidence: float
    step_contrast: float = 0.0

    @property
    def grasp_quaternion(self) -> tuple[float, float, float, float]:
        return gripper_quaternion(0.0)


@dataclass(frozen=True)
class ShaftDetection:
    orientation: str
    """'lying' or 'standing'."""
    centroid_px: tuple[float, float]
    image_angle_deg: float
    x_mm: float
    y_mm: float
    yaw_deg: float
    """Direction from the base to the tip (lying), base frame."""
    length_mm: float
    confidence: float
    top_z_mm: float = 0.0
    needs_depth: bool = False
    """True when one view cannot tell a standing shaft's position: use two views."""

    @property
    def grasp_quaternion(self) -> tuple[float, float, float, float]:
        return gripper_quaternion(self.yaw_deg)


@dataclass(frozen=True)
class PinHoleDetection:
    hole_axis_deg: float
    """Yaw of the cross-hole's axis in the base frame, in [0, 180)."""
    hole_z_mm: float
    """Height of the hole's axis in the base frame: where the ray through the opening's
    centroid meets the shaft (the camera is level with the hole, so the opening shows
    symmetric about the axis's height whatever its angle)."""
    offset_from_axis_mm: float
    image_centre_px: tuple[float, float]
    confidence: float
    axis_shift_mm: float | None = None
    """Where the image shows the shaft's axis, across the line of sight from the planned
    axis (mm, + along the image's u); the bearing is taken from the axis seen. None: its
    edges were not seen, and the planned axis was used."""

    def turn_to(self, target_axis_deg: float) -> float:
        """Fixture rotation (deg, smallest) that brings the hole axis onto `target_axis_deg`."""
        return (target_axis_deg - self.hole_axis_deg + 90.0) % 180.0 - 90.0


@dataclass(frozen=True)
class StandingDetection:
    x_mm: float
    y_mm: float
    top_z_mm: float
    reprojection_px: float
    standing: bool
    confidence: float


@dataclass(frozen=True)
class PlacementCheck:
    ok: bool
    offset_mm: float
    """Distance of the part from where it should be (gear to shaft axis, or to the plan)."""
    offset_xy_mm: tuple[float, float]
    detail: str
    confidence: float


@dataclass(frozen=True)
class Report(Generic[T]):
    """What one detector call found, the console's overlay and how long it took."""

    items: tuple[T, ...]
    overlay: npt.NDArray[np.uint8] | None = field(default=None, repr=False)
    elapsed_ms: float = 0.0

    @property
    def found(self) -> bool:
        return bool(self.items)
