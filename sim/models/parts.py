"""URDFs of the parts, from the plan's dimensions (sim.part_dims).

Frames: the shaft's origin is the centre of its base's bottom face, z along the axis, the
cross-hole's axis along x. A gear's origin is the centre of its plain face, z through the
face into the gear (the small gear's step is on the far face, z from thickness to
thickness + step_height). The pin's origin is its centre, z along its axis.

Bores are real holes: rings of boxes whose polygonal bore has its flats at the bore
radius, so a gear slides down the shaft only when its bore is aligned with it. The
cross-hole is a channel cut through the shaft, cross_hole_diameter wide and high.
"""

from __future__ import annotations

import math

from sim.models.urdf import Box, Cylinder, Link, Rgba, Robot, ring
from sim.part_dims import GearDims, PartDims, PinDims, ShaftDims

SHAFT_RGBA: Rgba = (0.78, 0.78, 0.80, 1.0)
GEAR_RGBA: Rgba = (0.72, 0.72, 0.75, 1.0)
HUB_RGBA: Rgba = (0.58, 0.58, 0.62, 1.0)
PIN_RGBA: Rgba = (0.85, 0.65, 0.25, 1.0)
RING_SEGMENTS = 12
HOLE_RGBA: Rgba = (0.06, 0.06, 0.06, 1.0)
MARK_MM = 0.3

PART_KINDS = ("shaft", "small_gear", "big_gear", "pin")


def _mass_link(name: str, mass: float, com_z: float) -> Link:
    return Link(name, mass_kg=mass, com_mm=(0.0, 0.0, com_z))


def shaft_robot(d: ShaftDims, name: str = "shaft") -> Robot:
    r = d.diameter / 2
    hole_half = d.cross_hole_diameter / 2
    z_hole = d.cross_hole_z
    base_v = math.pi * (d.base_diameter / 2) ** 2 * d.base_height
    body_v = math.pi * r**2 * (d.length - d.base_height)
    com = (base_v * d.base_height / 2 + body_v * (d.length + d.base_height) / 2) / (base_v + body_v)
    link = _mass_link(name, d.mass, com)
    link.solid(
        Cylinder(d.base_diameter / 2, d.base_height, xyz_mm=(0, 0, d.base_height / 2)), SHAFT_RGBA
    )
    # Collision: the body cut by the channel. Visual: one round body with the openings as
    # dark discs (no light gets into a 5 mm hole), as a camera sees a real shaft; pieces
    # would each be shaded as a short cylinder and show false edges.
    low = z_hole - hole_half - d.base_height
    link.collision.append(Cylinder(r, low, xyz_mm=(0, 0, d.base_height + low / 2)))
    high = d.length - (z_hole + hole_half)
    link.collision.append(Cylinder(r, high, xyz_mm=(0, 0, d.length - high / 2)))
    # Beside the channel: the circle's parts with |y| > hole_half, as two boxes each side
    # whose outer corners lie on the circle (nothing may stand out of the shaft's radius).
    y_split = (hole_half + r) / 2 + (r - hole_half) / 8
    for y0, y1 in ((hole_half, y_split), (y_split, r - (r - hole_half) / 6)):
        half_x = math.sqrt(r**2 - y1**2)
        for sign in (1.0, -1.0):
            link.collision.append(
                Box((2 * half_x, y1 - y0, 2 * hole_half), xyz_mm=(0, sign * (y0 + y1) / 2, z_hole))
            )
    body = d.length - d.base_height
    link.visual.append((Cylinder(r, body, xyz_mm=(0, 0, d.base_height + body / 2)), SHAFT_RGBA))
    for sign in (1.0, -1.0):
        link.visual.append(
            (
                Cylinder(hole_half, MARK_MM, xyz_mm=(sign * r, 0.0, z_hole), rpy_deg=(0, 90, 0)),
                HOLE_RGBA,
            )
        )
    return Robot(name, links=[link])


def gear_robot(d: GearDims, name: str) -> Robot:
    r_in = d.bore_diameter / 2
    disk_v = math.pi * ((d.diameter / 2) ** 2 - r_in**2) * d.thickness
    hub_v = math.pi * ((d.step_diameter / 2) ** 2 - r_in**2) * d.step_height if d.step_height else 0
    com = (disk_v * d.thickness / 2 + hub_v * (d.thickness + d.step_height / 2)) / (disk_v + hub_v)
    link = _mass_link(name, d.mass, com)
    # Collision: rings of boxes (a real bore). Visual: round discs, the bore a dark disc on
    # each face, so the camera sees circles, not the collision polygon.
    link.collision += ring(r_in, d.diameter / 2, d.thickness, d.thickness / 2, RING_SEGMENTS)
    link.visual.append(
        (Cylinder(d.diameter / 2, d.thickness, xyz_mm=(0, 0, d.thickness / 2)), GEAR_RGBA)
    )
    top = d.thickness
    if d.step_height > 0:
        z = d.thickness + d.step_height / 2
        link.collision += ring(r_in, d.step_diameter / 2, d.step_height, z, RING_SEGMENTS)
        link.visual.append(
            (Cylinder(d.step_diameter / 2, d.step_height, xyz_mm=(0, 0, z)), HUB_RGBA)
        )
        top = d.height
    for z in (-MARK_MM / 2, top + MARK_MM / 2):
        link.visual.append((Cylinder(r_in, MARK_MM, xyz_mm=(0, 0, z)), HOLE_RGBA))
    return Robot(name, links=[link])


def pin_robot(d: PinDims, name: str = "pin") -> Robot:
    link = _mass_link(name, d.mass, 0.0).solid(Cylinder(d.diameter / 2, d.length), PIN_RGBA)
    return Robot(name, links=[link])


def part_robot(kind: str, dims: PartDims, name: str) -> Robot:
    if kind == "shaft":
        return shaft_robot(dims.shaft, name)
    if kind == "small_gear":
        return gear_robot(dims.small_gear, name)
    if kind == "big_gear":
        return gear_robot(dims.big_gear, name)
    if kind == "pin":
        return pin_robot(dims.pin, name)
    raise ValueError(f"unknown part kind {kind!r} (known: {', '.join(PART_KINDS)})")
