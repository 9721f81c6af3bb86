"""A kinematic stand-in for the physics: ideal servos, limit switches, contact inputs.

Each fitted axis follows its set-point exactly while the servo is on and stays where it
is while off. Limit switches trip at home (0) and `travel` counts away from it: an axis
homes at its reverse switch and runs up to +travel, or (listed in `home_forward`) homes at
its forward switch and runs down to -travel. Hard stops `overtravel` counts beyond the
switches keep a runaway bounded. A `Contact`
is something an axis runs into (a part between the fingers, the part in the jaws): the
axis cannot pass it, and the contact's input reads 0 (active low) while it touches.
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
        home_forward: Iterable[str] = (),
    ) -> None:
        self.travel = dict(travel)
        forward = set(home_forward)
        self._range = {
            a: (-span, 0.0) if a in forward else (0.0, span) for a, span in self.travel.items()
        }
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
        """A plant with the axes, travels and home switches of `drivers.galil.io_map`
        (GRIPPER, FIXTURE).

        The hard stops sit 5 mm (or degrees) beyond the switches, room for an axis to brake.
        """
        overtravel = {a.letter: 5.0 * a.counts_per_unit for a in wiring.axes}
        travel = {a.letter: float(a.travel_counts) for a in wiring.axes}
        forward = [a.letter for a in wiring.axes if a.home_switch == "forward"]
        return cls(travel, start, contacts, overtravel=overtravel, home_forward=forward)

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
        return self._positions[axis] >= self._range[axis][1]

    def reverse_limit(self, axis: str) -> bool:
        return self._positions[axis] <= self._range[axis][0]

    def digital_input(self, n: int) -> int:
        for contact in self.contacts:
            if contact.input == n and contact.touching(self._positions[contact.axis]):
                return 0
        return 1

    def set_output(self, n: int, level: int) -> None:
        self.outputs[n] = level

    def step(self, dt: float) -> None:
        """Move every servoed axis to its set-point, as far as stops and contacts allow."""
        for axis, (low, high) in self._range.items():
            if not self._servo[axis]:
                continue
            beyond = self.overtravel[axis]
            goal = min(max(self._set_points[axis], low - beyond), high + beyond)
            here = self._positions[axis]
            for contact in self.contacts:
                if contact.axis != axis:
                    continue
                if contact.direction > 0 and here <= contact.position:
                    goal = min(goal, contact.position)
                elif contact.direction < 0 and here >= contact.position:
                    goal = max(goal, contact.position)
            self._positions[axis] = goal
