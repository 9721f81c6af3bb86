"""A kinematic stand-in for the physics: ideal servos, limit switches, contact inputs.

Each fitted axis follows its set-point exactly while the servo is on and stays where it
is while off. Limit switches trip at 0 (home) and at the axis' travel, signed: an axis
homed at its reverse switch has a positive travel (forward switch there), one homed at its
forward switch a negative one (reverse switch there). Hard stops `overtravel` counts beyond
the switches keep a runaway bounded. A `Contact` is something an axis runs into (a part
between the fingers, the part in the jaws): the axis cannot pass it, and the contact's
input reads 0 (active low) while it touches.
Used by the emulator's tests and by `flexcell`'s driver tests when PyBullet is not needed.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from drivers.galil.io_map import ControllerMap


@dataclass
class Contact:
    axis: str
    position: float
    """Counts (encoder frame) where the axis meets the obstacle."""
    direction: int = 1
    """+1: the obstacle blocks motion toward higher counts; -1 toward lower counts."""
    input: int | None = None
    """Digital input that reads 0 while the axis touches the obstacle."""
    tolerance: float = 0.5

    def touching(self, position: float) -> bool:
        return (position - self.position) * self.direction >= -self.tolerance


class KinematicPlant:
    def __init__(
        self,
        travel: Mapping[str, float],
        start: Mapping[str, float] | None = None,
        contacts: Iterable[Contact] = (),
        overtravel: float | Mapping[str, float] = 500.0,
        inputs: int = 8,
    ) -> None:
        self.travel = dict(travel)
        self._positions = {a: float((start or {}).get(a, 0.0)) for a in self.travel}
        self._set_points = dict(self._positions)
        self._servo = dict.fromkeys(self.travel, False)
        self.contacts = list(contacts)
        self.overtravel = (
            dict(overtravel)
            if isinstance(overtravel, Mapping)
            else dict.fromkeys(self.travel, float(overtravel))
        )
        self.inputs = inputs
        self.outputs: dict[int, int] = {}

    @classmethod
    def for_controller(
        cls,
        wiring: ControllerMap,
        start: Mapping[str, float] | None = None,
        contacts: Iterable[Contact] = (),
    ) -> KinematicPlant:
        """A plant with the axes and travels of `drivers.galil.io_map` (GRIPPER, FIXTURE).

        Each axis homes at the switch the table names. The hard stops sit 5 mm (or degrees)
        beyond the switches, room for an axis to brake.
        """
        overtravel = {a.letter: 5.0 * a.counts_per_unit for a in wiring.axes}
        travel = {a.letter: float(a.away_sign * a.travel_counts) for a in wiring.axes}
        return cls(travel, start, contacts, overtravel=overtravel)

    @property
    def axes(self) -> tuple[str, ...]:
        return tuple(self.travel)

    def command(self, axis: str, position_counts: float, servo_on: bool) -> None:
        self._set_points[axis] = position_counts
        self._servo[axis] = servo_on

    def servo_on(self, axis: str) -> bool:
        """Whether the last command closed the loop on `axis`."""
        return self._servo[axis]

    def position(self, axis: str) -> float:
        return self._positions[axis]

    def forward_limit(self, axis: str) -> bool:
        return self._positions[axis] >= max(0.0, self.travel[axis])

    def reverse_limit(self, axis: str) -> bool:
        return self._positions[axis] <= min(0.0, self.travel[axis])

    def digital_input(self, n: int) -> int:
        for contact in self.contacts:
            if contact.input == n and contact.touching(self._positions[contact.axis]):
                return 0
        return 1

    def set_output(self, n: int, level: int) -> None:
        self.outputs[n] = level

    def step(self, dt: float) -> None:
        """Move every servoed axis to its set-point, as far as stops and contacts allow."""
        for axis, travel in self.travel.items():
            if not self._servo[axis]:
                continue
            beyond = self.overtravel[axis]
            low, high = min(0.0, travel) - beyond, max(0.0, travel) + beyond
            goal = min(max(self._set_points[axis], low), high)
            here = self._positions[axis]
            for contact in self.contacts:
                if contact.axis != axis:
                    continue
                if contact.direction > 0 and here <= contact.position:
                    goal = min(goal, contact.position)
                elif contact.direction < 0 and here >= contact.position:
                    goal = max(goal, contact.position)
            self._positions[axis] = goal
