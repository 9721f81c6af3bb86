"""Where the pads found the part: the in-hand correction the bores and the pin rely on."""

from __future__ import annotations

import math

import pytest

from cell.supervisor.motions import tactile_centre

HOME = 147.0


def _travel(rotation_deg: float, centre: tuple[float, float], radius: float) -> list[float]:
    """How far each finger (A, B, C) travels from home to touch a round part: A and B the
    turning pair, C the fixed finger (`drivers.galil.io_map`)."""
    t = math.radians(rotation_deg)
    pushes = [(math.cos(t), -math.sin(t)), (math.cos(t), math.sin(t)), (-1.0, 0.0)]
    return [HOME - radius + centre[0] * px + centre[1] * py for px, py in pushes]


@pytest.mark.parametrize("rotation", [60.0, 90.0])
def test_three_pads_give_the_disk_centre_and_radius(rotation: float) -> None:
    found = tactile_centre(rotation, tuple(_travel(rotation, (0.8, -0.5), 22.5)), HOME)
    assert found == pytest.approx((0.8, -0.5, 22.5), abs=1e-9)


def test_two_facing_pads_give_the_offset_along_their_line() -> None:
    # Configuration 3: A and B face each other across tool y; a pin 1.8 mm toward A's side.
    a, b, _ = _travel(90.0, (0.0, 1.8), 2.25)
    cx, cy, radius = tactile_centre(90.0, (a, b), HOME) or (math.nan,) * 3
    assert (cx, cy, radius) == pytest.approx((0.0, 1.8, 2.25), abs=1e-9)


def test_two_pads_that_do_not_face_each_other_tell_nothing() -> None:
    assert tactile_centre(60.0, (140.0, 141.0), HOME) is None
