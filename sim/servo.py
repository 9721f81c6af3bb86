"""One emulated servo axis on a PyBullet joint: position loop, force limit, switches.

The DMC controller hands each axis its set-point every tick (`MotorPlant.command`); the
amplifier and motor here turn the position error into a joint velocity, never faster than
the data-sheet speed and never pushing harder than the axis' force (or torque) limit, which
itself grows with the error as a P servo's would. A blocked axis therefore stops where it
is blocked while its set-point runs on: the position error the programs watch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import pybullet as p

from drivers.galil.io_map import AxisSpec
from sim.models.urdf import MM


class PlantTuning(Protocol):
    """The servo figures a plant's settings share (gripper and fixture)."""

    @property
    def servo_gain_per_s(self) -> float: ...
    @property
    def limp_friction_n(self) -> float: ...
    @property
    def limit_tolerance(self) -> float: ...


@dataclass(frozen=True)
class ServoTuning:
    gain_per_s: float
    stiffness_per_unit: float
    """Force (N or N m) per mm (or deg) of position error."""
    max_force: float
    limp_friction: float
    limit_tolerance: float

    @classmethod
    def of(cls, plant: PlantTuning, stiffness_per_unit: float, max_force: float) -> ServoTuning:
        return cls(
            gain_per_s=plant.servo_gain_per_s,
            stiffness_per_unit=stiffness_per_unit,
            max_force=max_force,
            limp_friction=plant.limp_friction_n,
            limit_tolerance=plant.limit_tolerance,
        )


@dataclass
class ServoAxis:
    spec: AxisSpec
    joints: tuple[int, ...]
    """The PyBullet joints this axis drives (one set-point for all of them)."""
    rotary: bool
    tuning: ServoTuning
    forward_switch_overtravel: float = 0.0
    """How far past the end of travel the switch away from home sits (the forward one unless
    the axis homes forward; a rotary axis whose last working position is its full travel
    must not stand on its switch there)."""
    setpoint_counts: float = 0.0
    servo_on: bool = True
    _position: float = field(default=0.0, init=False)
    """Actual position in axis units (mm or deg) away from home, read after each physics
    step; the joints count the same way."""

    def to_joint(self, units: float) -> float:
        return math.radians(units) if self.rotary else units * MM

    def from_joint(self, value: float) -> float:
        return math.degrees(value) if self.rotary else value / MM

    @property
    def position_units(self) -> float:
        return self._position

    @property
    def position_counts(self) -> float:
        """The encoder reading: whole counts, as a quadrature encoder gives them (positions
        away from home take the axis' `away_sign`)."""
        return float(self.spec.away_sign * round(self._position * self.spec.counts_per_unit))

    @property
    def home_limit(self) -> bool:
        return self._position <= self.tuning.limit_tolerance

    @property
    def far_limit(self) -> bool:
        """The switch at the other end of travel."""
        end = self.spec.travel + self.forward_switch_overtravel
        return self._position >= end - self.tuning.limit_tolerance

    @property
    def reverse_limit(self) -> bool:
        return self.home_limit if self.spec.home_switch == "reverse" else self.far_limit

    @property
    def forward_limit(self) -> bool:
        return self.far_limit if self.spec.home_switch == "reverse" else self.home_limit

    def start_at(self, client: int, body: int, units: float) -> None:
        for joint in self.joints:
            p.resetJointState(body, joint, self.to_joint(units), 0.0, physicsClientId=client)
        self._position = units
        self.setpoint_counts = self.spec.away_sign * units * self.spec.counts_per_unit

    def drive(self) -> tuple[float, float]:
        """The joint velocity demand (joint units/s) and force limit for this step.

        From the encoder read after the last physics step: nothing moves the joints between
        that read and the next step. All joints of the axis get the same demand and limit,
        from the error of their mean position: the jaws of a self-centring pair (or fingers B
        and C on one rotation drive) share one motor, so they push equally hard.
        """
        t = self.tuning
        if not self.servo_on:
            return 0.0, t.limp_friction
        error = self.spec.away_sign * self.setpoint_counts / self.spec.counts_per_unit
        error -= self._position
        speed = max(-self.spec.max_speed, min(self.spec.max_speed, t.gain_per_s * error))
        force = min(t.max_force, t.stiffness_per_unit * abs(error) + t.limp_friction)
        return self.to_joint(speed), force

    def read(self, joint_values: list[float]) -> None:
        """Update the encoder from this axis' joint positions (after stepSimulation)."""
        self._position = self.from_joint(sum(joint_values) / len(joint_values))
