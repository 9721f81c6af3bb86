"""Candidate grasps: where the gripper centre goes and how it is turned, before judging.

Round parts: yaws every `disk_yaw_step_deg` over the pad pattern's symmetry, centred on the
yaw the arm arrives with; flat sections at a few fingertip heights above the lowest allowed,
upright ones up the section. Lying shaft: both sides of the axis, stations along it. Blocks:
every 45 deg, across the width also stations along the length.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cell.grasp.fingers import symmetry_period_deg
from cell.grasp.geometry import Block, LyingRound, PlacedPart, Section, VerticalRound
from cell.grasp.model import LocatedPart
from cell.grasp.poses import wrap_deg
from cell.grasp.settings import GraspSettings
from drivers.devices.interfaces import FingerConfig


@dataclass(frozen=True)
class GraspFrame:
    """One candidate's gripper placement before it is judged."""

    yaw_deg: float
    centre: tuple[float, float, float]
    grasp_size_mm: float
    grasp_radius_mm: float


def measured_or_nominal(measured: float | None, nominal: float, tolerance: float) -> float:
    """The measured size when it is a measurement of this section, else the model's."""
    if measured is None or abs(measured - nominal) > tolerance:
        return nominal
    return measured


def _grasped_section(sections: tuple[Section, ...]) -> Section:
    """The section the pads close on: the longest (a gear's body, a shaft's body)."""
    return max(sections, key=lambda sec: sec.length)


def _yaws_about(reference: float, period: float, step: float) -> list[float]:
    count = max(1, round(period / step))
    return [wrap_deg(reference - period / 2.0 + k * period / count) for k in range(count)]


def _vertical_frames(
    solid: VerticalRound,
    located: LocatedPart,
    config: FingerConfig,
    ref: float,
    s: GraspSettings,
) -> list[GraspFrame]:
    section = _grasped_section(solid.sections)
    size = measured_or_nominal(located.size.width_mm, 2 * section.radius, s.size_tolerance_mm)
    g = s.gripper
    lowest = max(section.start, solid.support_z + s.clearance_mm)
    if section.length <= g.pad_length_mm:
        tips = [lowest + dz for dz in s.fingertip_offsets_mm]
    else:
        # Up the section from its bottom (those below the support are shown rejected),
        # plus the deepest fingertip the support allows and the deepest above each band.
        count = math.floor((section.end - section.start) / s.upright_height_step_mm) + 1
        above_bands = {b.end + s.feature_clearance_mm for b in solid.bands if b.end > lowest}
        tips = sorted(
            {section.start + k * s.upright_height_step_mm for k in range(count)}
            | {lowest}
            | above_bands
        )
        tips = [t for t in tips if t <= section.end - s.min_contact_length_mm]
    heights = [t + g.fingertip_beyond_centre_mm for t in tips]
    cx, cy = float(solid.centre_xy[0]), float(solid.centre_xy[1])
    yaws = _yaws_about(ref, symmetry_period_deg(config), s.disk_yaw_step_deg)
    return [GraspFrame(yaw, (cx, cy, z), size, section.radius) for z in heights for yaw in yaws]


def _lying_frames(solid: LyingRound, located: LocatedPart, s: GraspSettings) -> list[GraspFrame]:
    section = _grasped_section(solid.sections)
    size = measured_or_nominal(located.size.width_mm, 2 * section.radius, s.size_tolerance_mm)
    axis_deg = math.degrees(math.atan2(float(solid.axis[1]), float(solid.axis[0])))
    length = solid.sections[-1].end
    frames = []
    for offset in s.axial_offsets_mm:
        point = solid.point(length / 2.0 + offset)
        centre = (float(point[0]), float(point[1]), float(point[2]))
        for side in (90.0, -90.0):
            frames.append(GraspFrame(wrap_deg(axis_deg + side), centre, size, section.radius))
    return frames


def _block_frames(solid: Block, located: LocatedPart, s: GraspSettings) -> list[GraspFrame]:
    axis_deg = math.degrees(math.atan2(float(solid.axis[1]), float(solid.axis[0])))
    z = solid.support_z + solid.height / 2.0
    frames = []
    for k in range(8):
        yaw = wrap_deg(axis_deg + 45.0 * k)
        turn = math.radians(45.0 * k)
        extent = abs(solid.length * math.cos(turn)) + abs(solid.width * math.sin(turn))
        across_width = k % 4 == 2
        measured = {0: located.size.length_mm, 2: located.size.width_mm}.get(k % 4)
        size = measured_or_nominal(measured, extent, s.size_tolerance_mm)
        # Only across the width do B and C spread along the block, so only there does a
        # shift along its length give a different grasp.
        offsets = s.axial_offsets_mm if across_width else (0.0,)
        for offset in offsets:
            xy = solid.centre_xy + offset * solid.axis
            frames.append(GraspFrame(yaw, (float(xy[0]), float(xy[1]), z), size, size / 2.0))
    return frames


def grasp_frames(
    placed: PlacedPart, located: LocatedPart, config: FingerConfig, ref: float, s: GraspSettings
) -> list[GraspFrame]:
    """Every candidate placement of the gripper for the placed part."""
    solid = placed.solid
    if isinstance(solid, VerticalRound):
        return _vertical_frames(solid, located, config, ref, s)
    if isinstance(solid, LyingRound):
        return _lying_frames(solid, located, s)
    return _block_frames(solid, located, s)
