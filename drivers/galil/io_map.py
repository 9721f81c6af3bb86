"""How the gripper and fixture are wired to their DMC-21x3 controllers.

One table of axes, scales, inputs and outputs, read by the controller programs' host side
(the device classes), by the emulated controllers and by the PyBullet models, so the
three can never disagree. The figures follow CELL_REFERENCE; where it is silent the choice
is written here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class AxisSpec:
    letter: str
    role: str
    counts_per_unit: float
    """Encoder counts per mm (linear) or per degree (rotary)."""
    travel: float
    """Full travel in mm or degrees from home (position 0)."""
    max_speed: float
    """Data-sheet speed in mm/s or deg/s."""
    home_switch: Literal["reverse", "forward"] = "reverse"
    """The limit switch the axis homes to; position 0 is defined there."""

    @property
    def away_sign(self) -> int:
        """The sign of positions away from home: travel runs from 0 to away_sign * travel."""
        return 1 if self.home_switch == "reverse" else -1

    @property
    def travel_counts(self) -> int:
        return round(self.travel * self.counts_per_unit)

    @property
    def max_speed_counts(self) -> int:
        return round(self.max_speed * self.counts_per_unit)


@dataclass(frozen=True)
class ControllerMap:
    name: str
    axes: tuple[AxisSpec, ...]
    inputs: dict[str, int]
    outputs: dict[str, int]

    def axis(self, letter: str) -> AxisSpec:
        for spec in self.axes:
            if spec.letter == letter:
                return spec
        raise KeyError(f"{self.name} has no axis {letter!r}")


# Gripper: A is the finger fixed to the palm, B and C the two rotating fingers (all three
# close along their 145 mm course, full course in 10 s), D turns B and C symmetrically about
# the palm (0 deg: both beside each other, facing A; 90 deg: facing each other).
GRIPPER = ControllerMap(
    name="gripper",
    axes=(
        AxisSpec("A", "fixed finger", counts_per_unit=100.0, travel=145.0, max_speed=14.5),
        AxisSpec("B", "rotating finger 1", counts_per_unit=100.0, travel=145.0, max_speed=14.5),
        AxisSpec("C", "rotating finger 2", counts_per_unit=100.0, travel=145.0, max_speed=14.5),
        AxisSpec("D", "finger rotation", counts_per_unit=100.0, travel=90.0, max_speed=45.0),
    ),
    # Tactile pads: digital inputs, active low (read 0 while the pad is pressed).
    inputs={"tactile_a": 1, "tactile_b": 2, "tactile_c": 3},
    outputs={
        "init_done": 1,
        "pregrasp_ready": 4,
        "grasp_done": 5,
        "motors_off": 6,
        "light": 8,
    },
)

# Finger rotation (axis D, degrees) for each finger configuration of CELL_REFERENCE.
FINGER_ROTATION_DEG: dict[int, float] = {1: 0.0, 2: 60.0, 3: 90.0}

# Fixture, wired as the thesis's program drives it (Listing E.3, shared/thesis/fixture_E3.dmc):
# - A, the driving module's linear move: it opens and closes the holders, whose four jaws
#   clamp the part self-centred (#FIXING clamps with A alone). It homes at its forward
#   switch, jaws closed (#INIT jogs A positive), and opens toward negative counts. The
#   listing opens it by 500000 counts from home; taken as the data sheet's 50 mm run of
#   every holder, that is 10000 counts/mm (its 70000 counts/s jog is then 7 mm/s, under
#   the 20 mm/s of a 50 mm run in 2.5 s).
# - C and D, the two finger pairs: the listing homes them at their reverse switches and
#   moves them only together, 80000 counts open at #INIT and 80000 more at #RELEASE. The
#   sources give neither their scale nor their run; assumed the holders' (10000 counts/mm,
#   50 mm, 20 mm/s), so #INIT sets them 8 mm and #RELEASE 16 mm out.
# - B, the rotation (up to 210 deg at 360 deg/s, 7.5 N m): the data sheet's driving module
#   turns, but the listing never moves B and uses A, C and D for the rest, so rotation is
#   on the one axis left. 100 counts/deg is FlexCell's choice (the sources give none).
FIXTURE = ControllerMap(
    name="fixture",
    axes=(
        AxisSpec(
            "A",
            "jaws (holders)",
            counts_per_unit=10000.0,
            travel=50.0,
            max_speed=20.0,
            home_switch="forward",
        ),
        AxisSpec("B", "rotation", counts_per_unit=100.0, travel=210.0, max_speed=360.0),
        AxisSpec("C", "finger pair 1", counts_per_unit=10000.0, travel=50.0, max_speed=20.0),
        AxisSpec("D", "finger pair 2", counts_per_unit=10000.0, travel=50.0, max_speed=20.0),
    ),
    inputs={},
    outputs={"fixing_done": 1, "released": 2, "prefixing_done": 3, "rotate_done": 4},
)

FIXTURE_JAW_AXIS = "A"
FIXTURE_ROTATION_AXIS = "B"
FIXTURE_FINGER_AXES = ("C", "D")
