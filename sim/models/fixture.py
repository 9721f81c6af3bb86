"""The four-DOF flexible fixture: housing, turntable (axis B), four jaws (axis A) and the
two finger pairs' carriages (axes C and D), wired as drivers/galil/io_map.py says.

Joint positions count from home upward, away from the axis' home switch: the jaws' from
closed (home: A's forward switch, so A's encoder counts down as they open), the carriages'
from their reverse switches. Every linear joint runs `switch_overtravel` past both
switches before its hard stop: room to brake from a jog, as the thesis's #INIT and
#FIXING need. The body's frame sits at the layout's fixture position: the centre between
the jaws at the height of their top faces. The turntable turns about that frame's z axis
and carries the jaws, so a clamped part turns with it. Jaw pair x closes along the
turntable's x axis, pair y along its y axis; each jaw is its own prismatic joint, all four
driven by axis A, self-centring (see sim/fixture_plant.py). The carriages are not seen and
touch nothing: the sources do not say what C and D move (see docs/sim.md, assumptions).

The turntable is hollow, as rotary tables commonly are: a central bore runs through it and
the housing, so a shaft can stand tip down through a gear fixed on the plate (the
alternative sequence inserts the shaft base up into the clamped small gear; its body
reaches 85 mm below the plate).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from drivers.galil.io_map import (
    FIXTURE,
    FIXTURE_FINGER_AXES,
    FIXTURE_JAW_AXIS,
    FIXTURE_ROTATION_AXIS,
)
from sim.models.urdf import Box, Cylinder, Joint, Link, Rgba, Robot, ring

HOUSING_RGBA: Rgba = (0.2, 0.3, 0.45, 1.0)
TURNTABLE_RGBA: Rgba = (0.5, 0.5, 0.52, 1.0)
JAW_RGBA: Rgba = (0.15, 0.15, 0.15, 1.0)
BORE_RGBA: Rgba = (0.06, 0.06, 0.06, 1.0)
BORE_SEGMENTS = 12
MARK_MM = 0.3


@dataclass(frozen=True)
class FixtureGeometry:
    """Fixture dimensions in mm (housing footprint from the layout)."""

    housing_size: tuple[float, float, float] = (343.0, 550.0, 150.0)
    jaw_height: float = 20.0
    turntable_thickness: float = 5.0
    turntable_radius: float = 90.0
    closed_half_gap: float = 5.0
    """Jaw face to centre at position 0 (home: jaws closed, on A's forward switch)."""
    travel: float = FIXTURE.axis(FIXTURE_JAW_AXIS).travel
    switch_overtravel: float = 2.0
    """mm from each switch of a linear axis to its hard stop."""
    jaw_thickness: float = 15.0
    jaw_width: float = 20.0
    jaw_mass: float = 0.3
    rotation_travel: float = FIXTURE.axis(FIXTURE_ROTATION_AXIS).travel
    rotation_overtravel: float = 1.0
    """The forward switch sits this far beyond 210 deg (so 210 deg is a working position)."""
    bore_diameter: float = 30.0
    """The hollow turntable's through-bore, down through the housing to the table: room
    for the shaft's 16 mm body with 7 mm all round, and still under the base's 40 mm and
    the gears' bores' support (a part fixed on the plate rests on the rim around it)."""

    @property
    def plate_top_z(self) -> float:
        """Turntable top relative to the fixture frame (the jaws' top face)."""
        return -self.jaw_height

    def half_gap(self, position_mm: float) -> float:
        """Jaw face to centre at a jaw position (mm from home; opening counts up)."""
        return self.closed_half_gap + position_mm


JAWS = (("x", "x_pos", 0.0), ("x", "x_neg", 180.0), ("y", "y_pos", 90.0), ("y", "y_neg", 270.0))
"""(pair, jaw name, direction of the jaw from the centre in deg about the turntable z)."""


def bored_plate(size_x: float, size_y: float, height: float, z: float, bore: float) -> list[Box]:
    """A rectangular block (centred on x = y = 0 at height `z`) with a round through-bore:
    a ring of boxes around the bore (flats at its radius), inside a frame of four boxes
    whose square opening the ring covers."""
    r = bore / 2
    half = r + 5.0
    if not (half < size_x / 2 and half < size_y / 2):
        raise ValueError(f"a {bore} mm bore does not fit in a {size_x} x {size_y} mm plate")
    boxes = ring(r, half * math.sqrt(2.0) + 1.0, height, z, BORE_SEGMENTS)
    side_y = (size_y / 2 - half) / 2 + half
    side_x = (size_x / 2 - half) / 2 + half
    for sign in (1.0, -1.0):
        boxes.append(Box((size_x, size_y / 2 - half, height), xyz_mm=(0, sign * side_y, z)))
        boxes.append(Box((size_x / 2 - half, 2 * half, height), xyz_mm=(sign * side_x, 0, z)))
    return boxes


def _turntable(g: FixtureGeometry) -> Link:
    """Seen as a disc with its bore; collides as the square plate inscribed in it, made of
    boxes. A part resting on a cylinder primitive floats about 1 mm above it (the contact
    margin of PyBullet's convex cylinder), which put the clamped shaft's cross-hole that far
    above where the cell aims the pin; a box's contact face is exact."""
    link = Link("turntable", mass_kg=1.0)
    side = g.turntable_radius * math.sqrt(2.0)
    thickness = g.turntable_thickness
    link.collision += bored_plate(side, side, thickness, thickness / 2, g.bore_diameter)
    link.visual.append(
        (Cylinder(g.turntable_radius, thickness, xyz_mm=(0, 0, thickness / 2)), TURNTABLE_RGBA)
    )
    # No light gets into the bore: a dark disc on the plate, as on the gears' bores.
    mark = Cylinder(g.bore_diameter / 2, MARK_MM, xyz_mm=(0, 0, thickness + MARK_MM / 2))
    link.visual.append((mark, BORE_RGBA))
    return link


def build_fixture(g: FixtureGeometry, jaw_force_n: float) -> Robot:
    robot = Robot("flexfixture")
    sx, sy, sz = g.housing_size
    housing_top = g.plate_top_z - g.turntable_thickness
    housing_h = sz - g.jaw_height - g.turntable_thickness
    housing = Link("housing")
    z = housing_top - housing_h / 2
    housing.collision += bored_plate(sx, sy, housing_h, z, g.bore_diameter)
    housing.visual.append((Box((sx, sy, housing_h), xyz_mm=(0, 0, z)), HOUSING_RGBA))
    robot.add(housing)
    rot = FIXTURE.axis(FIXTURE_ROTATION_AXIS)
    robot.add(
        _turntable(g),
        Joint(
            f"rotate_{rot.letter}",
            "revolute",
            "housing",
            "turntable",
            xyz_mm=(0.0, 0.0, housing_top),
            lower=0.0,
            upper=g.rotation_travel + g.rotation_overtravel + 0.5,
            effort=7.5,
            velocity=rot.max_speed,
        ),
    )
    spec = FIXTURE.axis(FIXTURE_JAW_AXIS)
    for _, name, direction in JAWS:
        jaw = Link(f"jaw_{name}", mass_kg=g.jaw_mass).solid(
            Box(
                (g.jaw_thickness, g.jaw_width, g.jaw_height),
                xyz_mm=(g.jaw_thickness / 2, 0.0, g.jaw_height / 2),
            ),
            JAW_RGBA,
        )
        robot.add(
            jaw,
            Joint(
                f"slide_{name}",
                "prismatic",
                "turntable",
                jaw.name,
                xyz_mm=(
                    g.closed_half_gap * math.cos(math.radians(direction)),
                    g.closed_half_gap * math.sin(math.radians(direction)),
                    g.turntable_thickness,
                ),
                rpy_deg=(0.0, 0.0, direction),
                axis=(1.0, 0.0, 0.0),
                lower=-g.switch_overtravel,
                upper=spec.travel + g.switch_overtravel,
                effort=jaw_force_n,
                velocity=spec.max_speed,
            ),
        )
    for letter in FIXTURE_FINGER_AXES:
        carriage = FIXTURE.axis(letter)
        robot.add(
            Link(f"fingers_{letter}", mass_kg=0.1),
            Joint(
                f"slide_{letter}",
                "prismatic",
                "turntable",
                f"fingers_{letter}",
                axis=(1.0, 0.0, 0.0),
                lower=-g.switch_overtravel,
                upper=carriage.travel + g.switch_overtravel,
                effort=jaw_force_n,
                velocity=carriage.max_speed,
            ),
        )
    return robot
