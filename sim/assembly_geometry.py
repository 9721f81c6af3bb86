"""Where the parts are relative to the shaft: the geometry the assembly rules and the ground
truth both judge by (mm, degrees, base frame).

Tolerances come from the part dimensions. A bore of diameter D on a shaft of diameter d
has the radial clearance c = (D - d) / 2 (0.25 mm for 16.5 on 16); the 45 deg chamfers on
the shaft's tip (1 mm) and the bore's edges (0.5 mm), part dimensions in the plan file,
guide a bore whose axis lies within c + both chamfers (1.75 mm) of the shaft's onto it; the
cross-hole's 0.5 mm countersink guides a pin within its clearance + 0.5 mm. Once on the
shaft a bore's axis cannot be farther off than the clearance; the ring model's polygonal
bore adds the corner slack r_bore * (1 / cos(pi / n) - 1) (0.072 mm for 24 segments). A gear of
thickness t on the shaft can tilt at most atan(2c / t) (2.9 deg for 10 mm).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sim.models.parts import RING_SEGMENTS
from sim.part_dims import GearDims, PartDims

Matrix = npt.NDArray[np.float64]


@dataclass(frozen=True)
class AxisRelation:
    """A part's axis against the shaft's."""

    lateral_mm: float
    """Distance of the part's axis point from the shaft axis line."""
    tilt_deg: float
    """Angle between the axes (0..90, either direction)."""
    axial_mm: float
    """The part's reference point along the shaft axis, from the base's bottom face."""
    same_direction: bool
    """The part's z points the same way as the shaft's (base to tip)."""


def relation(shaft: Matrix, part: Matrix) -> AxisRelation:
    a = shaft[:3, 2]
    o = shaft[:3, 3]
    z = part[:3, 2]
    c = part[:3, 3] - o
    axial = float(c @ a)
    lateral = float(np.linalg.norm(c - axial * a))
    dot = float(z @ a)
    tilt = math.degrees(math.acos(min(1.0, abs(dot))))
    return AxisRelation(lateral, tilt, axial, dot > 0)


def rotation_onto(a: Matrix, b: Matrix) -> Matrix:
    """The smallest rotation taking unit vector a onto unit vector b (|a - b| small)."""
    v = np.cross(a, b)
    s, c = float(np.linalg.norm(v)), float(a @ b)
    if s < 1e-12:
        return np.eye(3)
    k = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]]) / s
    angle = math.atan2(s, c)
    result: Matrix = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)
    return result


def radial_clearance(bore_diameter: float, shaft_diameter: float) -> float:
    return (bore_diameter - shaft_diameter) / 2


def on_shaft_lateral_tolerance(g: GearDims, dims: PartDims) -> float:
    """Largest bore-to-shaft axis offset of a gear that is really on the shaft."""
    r = g.bore_diameter / 2
    corner = r * (1 / math.cos(math.pi / RING_SEGMENTS) - 1)
    return radial_clearance(g.bore_diameter, dims.shaft.diameter) + corner


def lead_in(g: GearDims, dims: PartDims) -> float:
    """Lateral reach of the chamfers where a bore meets the shaft's tip (45 deg each)."""
    return dims.shaft.tip_chamfer + g.bore_chamfer


def guide_lateral_tolerance(g: GearDims, dims: PartDims) -> float:
    return radial_clearance(g.bore_diameter, dims.shaft.diameter) + lead_in(g, dims)


def pin_guide_tolerance(dims: PartDims) -> float:
    """Pin axis to hole axis at which the hole's countersink still guides the pin in."""
    return radial_clearance(dims.shaft.cross_hole_diameter, dims.pin.diameter) + (
        dims.shaft.cross_hole_chamfer
    )


def max_tilt_deg(g: GearDims, dims: PartDims) -> float:
    c = radial_clearance(g.bore_diameter, dims.shaft.diameter)
    return math.degrees(math.atan2(2 * c, g.thickness))


def lower_face(rel: AxisRelation, g: GearDims) -> float:
    """Axial position of the gear's face nearer the shaft's base."""
    return rel.axial_mm if rel.same_direction else rel.axial_mm - g.height


def pin_relation(shaft: Matrix, pin: Matrix, hole_z: float) -> tuple[float, float, float]:
    """(pin axis to hole axis distance, tilt deg, pin middle to shaft axis along the pin)."""
    hole_point = shaft[:3, 3] + shaft[:3, 2] * hole_z
    hole_axis = shaft[:3, 0]
    pin_axis = pin[:3, 2]
    d = pin[:3, 3] - hole_point
    along_hole = float(d @ hole_axis)
    off_axis = float(np.linalg.norm(d - along_hole * hole_axis))
    tilt = math.degrees(math.acos(min(1.0, abs(float(pin_axis @ hole_axis)))))
    return off_axis, tilt, abs(along_hole)
