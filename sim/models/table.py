"""The table (top at the layout's table_z), its subregion markings, pin holder and output place.

Markings are visual only (thin dark lines a fraction of a millimetre above the top), so they
show in the camera image without changing the physics.
"""

from __future__ import annotations

from dataclasses import dataclass

from plans.layout import CellLayout, Rect
from sim.models.urdf import Box, Joint, Link, Rgba, Robot, ring

TABLE_RGBA: Rgba = (0.30, 0.36, 0.30, 1.0)
MARK_RGBA: Rgba = (0.12, 0.12, 0.12, 1.0)
OUTPUT_RGBA: Rgba = (0.7, 0.55, 0.1, 1.0)
HOLDER_RGBA: Rgba = (0.35, 0.2, 0.15, 1.0)


@dataclass(frozen=True)
class TableGeometry:
    thickness: float = 20.0
    line_width: float = 3.0
    line_height: float = 0.3
    pin_bore: float = 4.8
    """Diameter of the pin holder's drilled bore (a 4.5 mm pin stands in it). The pin is
    picked by a taught motion, so the holder is what puts it where the fingers expect it:
    0.3 mm of clearance over the bore's depth lets it lean at most ~1 deg, within the
    cross-hole's 1.8 deg. A sloppy 7 mm square hole let the first pad to touch tip the pin
    7.5 deg in the holder, and the fingers then carried it into the shaft that way."""
    pin_hole_depth: float = 20.0
    pin_bore_segments: int = 16


def _outline(rect: Rect, z: float, g: TableGeometry) -> list[Box]:
    (cx, cy), (sx, sy) = rect.centre_mm, rect.size_mm
    w, h = g.line_width, g.line_height
    zc = z + h / 2
    return [
        Box((sx + w, w, h), xyz_mm=(cx, cy + sy / 2, zc)),
        Box((sx + w, w, h), xyz_mm=(cx, cy - sy / 2, zc)),
        Box((w, sy + w, h), xyz_mm=(cx + sx / 2, cy, zc)),
        Box((w, sy + w, h), xyz_mm=(cx - sx / 2, cy, zc)),
    ]


def build_table(layout: CellLayout, g: TableGeometry) -> Robot:
    robot = Robot("table")
    z = layout.table_z_mm
    (tx, ty), (sx, sy) = layout.table_centre_mm, layout.table_size_mm
    top = Link("top").solid(
        Box((sx, sy, g.thickness), xyz_mm=(tx, ty, z - g.thickness / 2)), TABLE_RGBA
    )
    for pose in layout.search_poses.values():
        top.visual += [(box, MARK_RGBA) for box in _outline(pose.subregion, z, g)]
    out = layout.output
    out_rect = Rect(centre_mm=out.position_mm[:2], size_mm=out.size_mm[:2])
    top.visual += [(box, OUTPUT_RGBA) for box in _outline(out_rect, z, g)]
    robot.add(top)

    holder = layout.pin_holder
    hx, hy, htop = holder.position_mm
    side = max(holder.size_mm[0], holder.size_mm[1])
    height = htop - z
    floor = height - g.pin_hole_depth
    link = Link("pin_holder")
    link.solid(Box((side, side, floor), xyz_mm=(0, 0, floor / 2)), HOLDER_RGBA)
    wz = floor + g.pin_hole_depth / 2
    for box in ring(g.pin_bore / 2, side / 2, g.pin_hole_depth, wz, g.pin_bore_segments):
        link.solid(box, HOLDER_RGBA)
    robot.add(link, Joint("top_pin_holder", "fixed", "top", "pin_holder", xyz_mm=(hx, hy, z)))
    return robot
