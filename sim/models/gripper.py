"""The three-finger flexible gripper on the IRB 140's flange, with its camera and light.

Tool frame = flange frame (tool0): z out of the flange. The fixed finger's (C's) closing
line lies along tool +x; the turning pair (A and B, `drivers.galil.io_map.TURNING_FINGERS`)
sits opposite it at D = 0 and turns symmetrically about the tool z axis with axis D (A to
180 - D deg, B to 180 + D deg), so D = 60 spaces the three fingers 120 deg apart and D = 90
makes A and B face each other. Every finger closes radially toward the tool z axis, so every
configuration is self-centring on it. A finger's slide joint reads mm from home (0, fully
open); the encoder's sign is the servo's (`sim.servo`). (The real pair sits side by side at
D = 0; here it shares one closing line - see the README, "The emulated cell".)
"""

from __future__ import annotations

from dataclasses import dataclass

from drivers.galil.io_map import FINGERS, FIXED_FINGER, GRIPPER, TURNING_FINGERS
from sim.models.urdf import Box, Cylinder, Joint, Link, Rgba, Robot

FINGER_RGBA: Rgba = (0.25, 0.25, 0.28, 1.0)
PAD_RGBA: Rgba = (0.1, 0.1, 0.1, 1.0)
PALM_RGBA: Rgba = (0.55, 0.55, 0.6, 1.0)
CAMERA_RGBA: Rgba = (0.05, 0.05, 0.05, 1.0)
LIGHT_RGBA: Rgba = (0.95, 0.95, 0.85, 1.0)


@dataclass(frozen=True)
class GripperGeometry:
    """Gripper dimensions in mm, tool frame."""

    palm_radius: float = 45.0
    palm_length: float = 60.0
    """Flange to the palm's finger face."""
    grip_centre_z: float = 131.0
    """TCP (flange) to the gripper centre point, along tool z (CELL_REFERENCE)."""
    open_radius: float = 147.0
    """Pad surface to tool z axis at finger position 0 (home, fully open)."""
    course: float = GRIPPER.axis(FIXED_FINGER).travel
    overtravel: float = 1.5
    """Mechanical travel beyond the forward limit switch (the switch trips at `course`)."""
    rotation_overtravel: float = 1.0
    """Axis D's forward switch sits this far beyond 90 deg, so configuration 3 (90 deg) is
    not on the switch; the mechanical stop is half a degree further."""
    finger_thickness: float = 10.0
    finger_width: float = 16.0
    fingertip_beyond_centre: float = 8.0
    """Fingertip beyond the gripper centre point along tool z."""
    pad_thickness: float = 2.0
    pad_width: float = 14.0
    pad_length: float = 20.0
    """Pads span from the fingertip back toward the palm."""
    camera_offset: tuple[float, float, float] = (29.0, 0.0, 170.0)
    """Camera centre in the tool frame: 170 mm along z, 29 mm along x from the gripper axis."""
    light_offset: tuple[float, float, float] = (-29.0, 0.0, 165.0)
    finger_mass: float = 0.08
    pad_mass: float = 0.005
    palm_mass: float = 1.2
    finger_force: float = 30.0
    """Max force per finger, N (the data sheet's 30 N)."""

    @property
    def closed_radius(self) -> float:
        return self.open_radius - self.course

    @property
    def pad_centre_z(self) -> float:
        """Pad centre along tool z (relative to the flange)."""
        return self.grip_centre_z + self.fingertip_beyond_centre - self.pad_length / 2

    def pad_radius(self, position_mm: float) -> float:
        """Pad surface to tool z axis at a finger position (mm from home)."""
        return self.open_radius - position_mm


def _finger_links(g: GripperGeometry, finger: str) -> tuple[Link, Link]:
    """The finger (body) and its pad, in a frame whose x points radially outward.

    The frame's origin is on the pad surface at the gripper centre point's height."""
    tip = g.fingertip_beyond_centre
    root = g.palm_length - g.grip_centre_z
    length = tip - root
    body = Link(f"finger_{finger}", mass_kg=g.finger_mass).solid(
        Box(
            (g.finger_thickness, g.finger_width, length),
            xyz_mm=(g.pad_thickness + g.finger_thickness / 2, 0.0, (tip + root) / 2),
        ),
        FINGER_RGBA,
    )
    pad = Link(f"pad_{finger}", mass_kg=g.pad_mass).solid(
        Box(
            (g.pad_thickness, g.pad_width, g.pad_length),
            xyz_mm=(g.pad_thickness / 2, 0.0, tip - g.pad_length / 2),
        ),
        PAD_RGBA,
    )
    return body, pad


def add_gripper(robot: Robot, parent: str, g: GripperGeometry) -> None:
    """Attach palm, fingers, pads, camera and light to `parent` (the flange link)."""
    palm = Link("palm", mass_kg=g.palm_mass).solid(
        Cylinder(g.palm_radius, g.palm_length, xyz_mm=(0.0, 0.0, g.palm_length / 2)), PALM_RGBA
    )
    robot.add(palm, Joint("flange_palm", "fixed", parent, "palm"))
    speed = GRIPPER.axis(FIXED_FINGER).max_speed
    rotation = GRIPPER.axis("D")
    for finger in FINGERS:
        if finger == FIXED_FINGER:
            carrier = "palm"
        else:
            carrier = f"carrier_{finger}"
            rail = Link(carrier, mass_kg=0.01)
            rail.visual.append(
                (
                    Box(
                        (g.open_radius + g.finger_thickness, 12.0, 4.0),
                        xyz_mm=((g.open_radius + g.finger_thickness) / 2, 0.0, g.palm_length - 2),
                    ),
                    PALM_RGBA,
                )
            )
            robot.add(
                rail,
                Joint(
                    f"rotate_{finger}",
                    "revolute",
                    "palm",
                    carrier,
                    rpy_deg=(0.0, 0.0, 180.0),
                    axis=(0.0, 0.0, -1.0 if finger == TURNING_FINGERS[0] else 1.0),
                    lower=0.0,
                    upper=rotation.travel + g.rotation_overtravel + 0.5,
                    effort=20.0,
                    velocity=rotation.max_speed,
                ),
            )
        body, pad = _finger_links(g, finger)
        robot.add(
            body,
            Joint(
                f"slide_{finger}",
                "prismatic",
                carrier,
                body.name,
                xyz_mm=(g.open_radius, 0.0, g.grip_centre_z),
                axis=(-1.0, 0.0, 0.0),
                lower=0.0,
                upper=g.course + g.overtravel,
                effort=g.finger_force,
                velocity=speed,
            ),
        )
        robot.add(pad, Joint(f"pad_{finger}_mount", "fixed", body.name, pad.name))
    camera = Link("camera", mass_kg=0.05)
    # The housing sits behind the lens (toward the flange), outside the camera's view.
    camera.visual.append((Cylinder(10.0, 16.0, xyz_mm=(0.0, 0.0, -8.0)), CAMERA_RGBA))
    robot.add(camera, Joint("palm_camera", "fixed", "palm", "camera", xyz_mm=g.camera_offset))
    light = Link("light", mass_kg=0.02)
    light.visual.append((Cylinder(8.0, 6.0, xyz_mm=(0.0, 0.0, -3.0)), LIGHT_RGBA))
    robot.add(light, Joint("palm_light", "fixed", "palm", "light", xyz_mm=g.light_offset))
