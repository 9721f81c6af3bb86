"""A located part's solid as the contact model sees it, in the robot base frame (mm).

Three kinds cover the product: a stack of coaxial vertical cylinders (gears lying flat, the
shaft standing, the pin in its holder), a stepped cylinder lying on its side (the shaft),
and a block (boxes). Each carries its centre of mass (the reference point of the wrenches),
its characteristic length (largest distance from the centre of mass to its surface, which
GraspIt! divides torques by) and the bands a pad must not cover.

A lying shaft rests on its base's rim and on its tip, so its axis drops from the base
toward the tip; the axis height at each station follows that line. The tilt (about 7 deg
for the product's shaft) is ignored in the contact normals: it is far inside the friction
cone and the pads are compliant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from cell.grasp.model import LocatedPart, Orientation
from plans.model import Part, Shape

Vector = npt.NDArray[np.float64]


class GeometryError(ValueError):
    """The part model and the located part do not describe a solid the planner knows."""


@dataclass(frozen=True)
class Section:
    """A cylinder section: from `start` to `end` along the axis (mm), radius (mm)."""

    start: float
    end: float
    radius: float

    @property
    def length(self) -> float:
        return self.end - self.start

    @property
    def volume(self) -> float:
        return math.pi * self.radius**2 * self.length


@dataclass(frozen=True)
class Band:
    """A stretch along the axis a pad must not cover, with what it is."""

    start: float
    end: float
    what: str


@dataclass(frozen=True)
class VerticalRound:
    """Coaxial vertical sections (z ranges, base frame) about the axis at `centre_xy`."""

    centre_xy: Vector
    sections: tuple[Section, ...]
    bands: tuple[Band, ...]
    support_z: float
    top_z: float


@dataclass(frozen=True)
class LyingRound:
    """Sections along a horizontal axis from `origin` (the base end) in direction `axis`."""

    origin_xy: Vector
    axis: Vector
    sections: tuple[Section, ...]
    bands: tuple[Band, ...]
    support_z: float
    top_z: float

    def axis_height(self, s: float) -> float:
        """z of the axis at station s: the line resting on the widest section and the tip."""
        widest = max(self.sections, key=lambda sec: sec.radius)
        tip = self.sections[-1]
        if s <= widest.end or tip is widest:
            return self.support_z + widest.radius
        run = tip.end - widest.end
        drop = (widest.radius - tip.radius) * (s - widest.end) / run
        return self.support_z + widest.radius - drop

    def point(self, s: float) -> Vector:
        xy = self.origin_xy + s * self.axis
        return np.array([xy[0], xy[1], self.axis_height(s)])


@dataclass(frozen=True)
class Block:
    """A box lying on a face: centre on the table, long axis `axis`, size (mm)."""

    centre_xy: Vector
    axis: Vector
    length: float
    width: float
    height: float
    support_z: float

    @property
    def top_z(self) -> float:
        return self.support_z + self.height


Solid = VerticalRound | LyingRound | Block


@dataclass(frozen=True)
class PlacedPart:
    """A solid with the mass properties the wrench space needs."""

    solid: Solid
    centre_of_mass: tuple[float, float, float]
    characteristic_length_mm: float


def _dim(part: Part, key: str, default: float | None = None) -> float:
    if key in part.dimensions:
        return float(part.dimensions[key])
    if default is not None:
        return default
    known = ", ".join(sorted(part.dimensions))
    raise GeometryError(f"part {part.name!r} has no dimension {key!r} (has: {known})")


def _sections_com(sections: tuple[Section, ...]) -> float:
    total = sum(s.volume for s in sections)
    return sum(s.volume * (s.start + s.end) / 2.0 for s in sections) / total


def _round_max_radius(sections: tuple[Section, ...], com: float) -> float:
    return max(
        math.hypot(sec.radius, end - com) for sec in sections for end in (sec.start, sec.end)
    )


def _vertical(
    located: LocatedPart, sections: tuple[Section, ...], bands: tuple[Band, ...]
) -> PlacedPart:
    centre = np.array([located.x_mm, located.y_mm])
    com_z = _sections_com(sections)
    solid = VerticalRound(
        centre_xy=centre,
        sections=sections,
        bands=bands,
        support_z=located.support_z_mm,
        top_z=max(s.end for s in sections),
    )
    return PlacedPart(
        solid, (located.x_mm, located.y_mm, com_z), _round_max_radius(sections, com_z)
    )


def _shaft_stations(part: Part) -> tuple[tuple[Section, ...], tuple[Band, ...]]:
    """The shaft from its base end: base section, body section, the cross-hole band."""
    length = _dim(part, "length")
    radius = _dim(part, "diameter") / 2.0
    base_radius = _dim(part, "base_diameter", 2.0 * radius) / 2.0
    base_height = _dim(part, "base_height", 0.0)
    sections = [Section(0.0, base_height, base_radius)] if base_height > 0 else []
    sections.append(Section(base_height, length, radius))
    bands: list[Band] = []
    if "cross_hole_diameter" in part.dimensions:
        hole = _dim(part, "cross_hole_diameter")
        at = length - _dim(part, "cross_hole_from_top")
        bands.append(Band(at - hole / 2.0, at + hole / 2.0, "the cross-hole"))
    return tuple(sections), tuple(bands)


def _disk_sections(part: Part, located: LocatedPart) -> tuple[Section, ...]:
    support = located.support_z_mm
    thickness = _dim(part, "thickness")
    radius = _dim(part, "diameter") / 2.0
    step_height = _dim(part, "step_height", 0.0)
    step_radius = _dim(part, "step_diameter", 0.0) / 2.0
    if step_height <= 0 or step_radius <= 0:
        return (Section(support, support + thickness, radius),)
    if located.orientation is Orientation.STEP_DOWN:
        return (
            Section(support, support + step_height, step_radius),
            Section(support + step_height, support + step_height + thickness, radius),
        )
    if located.orientation is Orientation.STEP_UP:
        return (
            Section(support, support + thickness, radius),
            Section(support + thickness, support + thickness + step_height, step_radius),
        )
    raise GeometryError(
        f"{part.name} has a step: orientation must be step_up or step_down, "
        f"not {located.orientation.value}"
    )


def _lying_shaft(part: Part, located: LocatedPart) -> PlacedPart:
    sections, bands = _shaft_stations(part)
    length = sections[-1].end
    yaw = math.radians(located.yaw_deg)
    axis = np.array([math.cos(yaw), math.sin(yaw)])
    origin = np.array([located.x_mm, located.y_mm]) - axis * (length / 2.0)
    widest = max(s.radius for s in sections)
    solid = LyingRound(
        origin_xy=origin,
        axis=axis,
        sections=sections,
        bands=bands,
        support_z=located.support_z_mm,
        top_z=located.support_z_mm + 2.0 * widest,
    )
    s_com = _sections_com(sections)
    com = solid.point(s_com)
    return PlacedPart(
        solid,
        (float(com[0]), float(com[1]), float(com[2])),
        _round_max_radius(sections, s_com),
    )


def _box(part: Part, located: LocatedPart) -> PlacedPart:
    length, width, height = _dim(part, "length"), _dim(part, "width"), _dim(part, "height")
    yaw = math.radians(located.yaw_deg)
    solid = Block(
        centre_xy=np.array([located.x_mm, located.y_mm]),
        axis=np.array([math.cos(yaw), math.sin(yaw)]),
        length=length,
        width=width,
        height=height,
        support_z=located.support_z_mm,
    )
    com = (located.x_mm, located.y_mm, located.support_z_mm + height / 2.0)
    return PlacedPart(solid, com, math.sqrt(length**2 + width**2 + height**2) / 2.0)


def place(part: Part, located: LocatedPart, pin_stand_out_mm: float | None = None) -> PlacedPart:
    """The located part's solid from its model, or a GeometryError saying what is wrong.

    `pin_stand_out_mm`: how much of each end of a pin stands out of what it goes into; the
    rest of it, below its top's stretch, is a band the pads must not cover.
    """
    if part.shape is not located.shape:
        raise GeometryError(
            f"located {located.part!r} as a {located.shape.value}, but the model of "
            f"{part.name!r} is a {part.shape.value}"
        )
    if located.orientation.value not in part.orientations:
        raise GeometryError(
            f"{part.name} cannot lie {located.orientation.value} "
            f"(model orientations: {', '.join(part.orientations)})"
        )
    support = located.support_z_mm
    if part.shape is Shape.DISK:
        return _vertical(located, _disk_sections(part, located), ())
    if part.shape is Shape.PIN:
        # The pin stands in its holder: only its top is exposed, so it is placed from
        # the located top down; the holder is the surface the fingertips must clear.
        length = _dim(part, "length")
        if located.top_z_mm - support > length:
            raise GeometryError(
                f"pin top {located.top_z_mm:.1f} mm is {located.top_z_mm - support:.1f} mm "
                f"above its support, more than its length {length:.1f} mm"
            )
        radius = _dim(part, "diameter") / 2.0
        top = located.top_z_mm
        inserted = (
            ()
            if pin_stand_out_mm is None
            else (
                Band(top - length, top - pin_stand_out_mm, "the length that goes into the shaft"),
            )
        )
        return _vertical(located, (Section(top - length, top, radius),), inserted)
    if part.shape is Shape.CYLINDER:
        if located.orientation is Orientation.LYING:
            return _lying_shaft(part, located)
        if located.orientation is Orientation.STANDING:
            sections, bands = _shaft_stations(part)
            return _vertical(
                located,
                tuple(Section(s.start + support, s.end + support, s.radius) for s in sections),
                tuple(Band(b.start + support, b.end + support, b.what) for b in bands),
            )
        raise GeometryError(f"a cylinder lies or stands, not {located.orientation.value}")
    return _box(part, located)


def part_extent(placed: PlacedPart) -> tuple[float, float, float]:
    """(width, height, length) of the part as it lies, for the configuration choice."""
    solid = placed.solid
    if isinstance(solid, VerticalRound):
        diameter = 2.0 * max(sec.radius for sec in solid.sections)
        return diameter, solid.top_z - solid.support_z, diameter
    if isinstance(solid, LyingRound):
        diameter = 2.0 * max(sec.radius for sec in solid.sections)
        return diameter, solid.top_z - solid.support_z, solid.sections[-1].end
    return solid.width, solid.height, solid.length
