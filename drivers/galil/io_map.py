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


# Gripper (Listing E.2 of the thesis, gripper_E2.dmc; data sheet: thesis Table 2.2).
#
# Fingers: one fixed to the palm, two that turn symmetrically about it (axis D), all three
# closing along a 145 mm course in 10 s, at most 14.5 mm/s (Table 2.2). Which letter is
# which the thesis never says; its program fixes it: the two-finger grasp #START2 closes A
# and B and switches C off (MOC), and the disk and shaft pregrasps move A and B only, so A
# and B are the turning pair, facing each other in configuration 3, and C the fixed finger.
# A and B also close in opposite directions (#START2: JG -spd,spd), as a mirrored pair.
#
# Homing and closing (#INIT: JG spd,-spd,-spd,-spd, IF (_LFA=1);BG A, IF (_LRB=1);BG B...;
# DP 0,0,0,0): A homes at its forward switch and closes toward negative counts; B, C at their
# reverse switches and close toward positive counts (#START2/#START3: JG -spd,spd,spd). D
# homes at its reverse switch (#INIT) and turns the pair from there.
#
# Scale: the thesis jogs every axis at spd=8000 counts/s; for the fingers that is their top
# speed, 14.5 mm/s, so 8000/14.5 = 551.7 counts/mm and the course is 80000 counts. Its
# pregrasps then close A by 18.1-29.0 mm and B by 18.1-23.6 mm from fully open (PA
# -10000,13000; -16000,13000; -10000,10000): within the course and wider than every part.
# The thesis gives no figure for D: it is taken as the same motor as the fingers, 8000
# counts/s at FlexCell's 45 deg/s (90 deg in 2 s), i.e. 177.8 counts/deg, 16000 counts.
JOG_COUNTS_PER_S = 8000.0
"""The thesis's `spd`: every axis' jog speed, its top speed."""
FINGER_SPEED = 14.5
FINGER_COURSE = 145.0
ROTATION_SPEED = 45.0

GRIPPER = ControllerMap(
    name="gripper",
    axes=(
        AxisSpec(
            "A",
            "turning finger 1",
            counts_per_unit=JOG_COUNTS_PER_S / FINGER_SPEED,
            travel=FINGER_COURSE,
            max_speed=FINGER_SPEED,
            home_switch="forward",
        ),
        AxisSpec(
            "B",
            "turning finger 2",
            counts_per_unit=JOG_COUNTS_PER_S / FINGER_SPEED,
            travel=FINGER_COURSE,
            max_speed=FINGER_SPEED,
        ),
        AxisSpec(
            "C",
            "fixed finger",
            counts_per_unit=JOG_COUNTS_PER_S / FINGER_SPEED,
            travel=FINGER_COURSE,
            max_speed=FINGER_SPEED,
        ),
        AxisSpec(
            "D",
            "finger rotation",
            counts_per_unit=JOG_COUNTS_PER_S / ROTATION_SPEED,
            travel=90.0,
            max_speed=ROTATION_SPEED,
        ),
    ),
    # Tactile pads: digital inputs, active low (read 0 while the pad is pressed); #START2 and
    # #START3 stop finger A on input 1, B on 2, C on 3.
    inputs={"tactile_a": 1, "tactile_b": 2, "tactile_c": 3},
    outputs={
        "init_done": 1,
        "pregrasp_ready": 4,
        "grasp_done": 5,
        "motors_off": 6,
        "light": 8,
    },
)

FINGERS = ("A", "B", "C")
TURNING_FINGERS = ("A", "B")
"""The pair axis D turns: A to 180 - D deg, B to 180 + D deg about the palm from C's side."""
FIXED_FINGER = "C"
GRASP_FINGERS: dict[int, tuple[str, ...]] = {2: TURNING_FINGERS, 3: FINGERS}
"""The fingers a grasp closes: #START2 the pair (facing each other, configuration 3), #START3
all three."""

# Finger rotation (axis D, degrees) for each finger configuration of CELL_REFERENCE:
# 0 the pair side by side facing C (long parts), 60 the three pads 120 deg apart (round
# parts), 90 the pair facing each other (two fingers, small parts). The thesis gives no angles.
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
