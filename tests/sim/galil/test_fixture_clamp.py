"""fixture.dmc's clamp detection against a servo that lags, as the PyBullet jaws do.

`sim.servo` drives each jaw at gain x position error, capped at the data-sheet speed, so a
free jaw follows its reference with an error of about speed / gain. `#FIXING` takes a
position error above CLAMPTE as "clamped": the host's default must stay clear of that lag.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from dmc_rig import Rig

from drivers.devices.settings import FixtureSettings
from drivers.galil.io_map import FIXTURE, FIXTURE_JAW_AXIS
from drivers.galil.program import load_program
from sim.galil.controller import DmcController
from sim.settings import FixturePlantSettings

PROGRAM = Path(__file__).resolve().parents[3] / "drivers" / "galil" / "programs" / "fixture.dmc"
PHYSICS_STEP = 1 / 240
"""The PyBullet cell's step, on which controller and plant tick."""
JAW = FIXTURE_JAW_AXIS


class LaggingPlant:
    """Axes driven as `sim.servo.ServoAxis` drives them: speed = gain x error, capped.

    Hard stops at home (0) and at the full run, on the side the axis' `away_sign` gives;
    a part, if given, stops the jaws (axis A) where they meet it (counts, encoder frame).
    """

    def __init__(self, gain_per_s: float, part_at: float | None = None) -> None:
        self.gain_per_s = gain_per_s
        self.part_at = part_at
        self._positions = dict.fromkeys((a.letter for a in FIXTURE.axes), 0.0)
        self._set_points = dict(self._positions)
        self._servo = dict.fromkeys(self._positions, True)

    @property
    def axes(self) -> tuple[str, ...]:
        return tuple(self._positions)

    def command(self, axis: str, position_counts: float, servo_on: bool) -> None:
        self._set_points[axis] = position_counts
        self._servo[axis] = servo_on

    def position(self, axis: str) -> float:
        return self._positions[axis]

    def _home(self, axis: str) -> bool:
        # sim.servo's switch trips within its limit tolerance of home.
        tolerance = FixturePlantSettings().limit_tolerance * FIXTURE.axis(axis).counts_per_unit
        return abs(self._positions[axis]) <= tolerance

    def _far(self, axis: str) -> bool:
        return abs(self._positions[axis]) >= FIXTURE.axis(axis).travel_counts

    def forward_limit(self, axis: str) -> bool:
        forward_home = FIXTURE.axis(axis).home_switch == "forward"
        return self._home(axis) if forward_home else self._far(axis)

    def reverse_limit(self, axis: str) -> bool:
        forward_home = FIXTURE.axis(axis).home_switch == "forward"
        return self._far(axis) if forward_home else self._home(axis)

    def home_limit(self, axis: str) -> bool:
        return self._home(axis)

    def digital_input(self, n: int) -> int:
        return 1

    def set_output(self, n: int, level: int) -> None:
        pass

    def step(self, dt: float) -> None:
        for axis, here in self._positions.items():
            if not self._servo[axis]:
                continue
            spec = FIXTURE.axis(axis)
            limit = spec.max_speed_counts
            speed = max(-limit, min(limit, self.gain_per_s * (self._set_points[axis] - here)))
            # Work in counts away from home: 0 (closed) .. travel.
            away = spec.away_sign * (here + speed * dt)
            low = 0.0
            if axis == JAW and self.part_at is not None:
                part = spec.away_sign * self.part_at
                low = part if spec.away_sign * here >= part else 0.0
            away = min(max(away, low), float(spec.travel_counts))
            self._positions[axis] = spec.away_sign * away


def _rig(plant: LaggingPlant) -> Rig:
    rig = Rig(plant, DmcController(plant, name="fixture"))  # type: ignore[arg-type]
    assert rig.controller.download(list(load_program(PROGRAM).lines)) == b":"
    settings = FixtureSettings()
    jaw = FIXTURE.axis(JAW)
    opening = jaw.away_sign * round(settings.preopen_mm * jaw.counts_per_unit)
    rig.ok(f"OPEN={opening};FING=0;CLAMPTE={settings.clamp_error_counts};ANGLE=0")
    rig.ok("XQ #INIT")
    rig.run_until(lambda: rig.controller.output(3) == 1, 10.0, dt=PHYSICS_STEP)
    return rig


def _close(rig: Rig, seconds: float) -> float:
    """Run #FIXING for up to `seconds`; return the largest |_TE| of the moving, free jaws.

    Read between the controller's tick and the plant's step, as the program reads it.
    """
    rig.ok("XQ #FIXING")
    worst = 0.0
    plant = rig.plant
    assert isinstance(plant, LaggingPlant)
    sign = FIXTURE.axis(JAW).away_sign
    for _ in range(round(seconds / PHYSICS_STEP)):
        rig.controller.tick(PHYSICS_STEP)
        axis = rig.controller.axes[JAW]
        here = plant.position(JAW)
        free = plant.part_at is None or sign * here > sign * plant.part_at
        if axis.moving and free and not plant.home_limit(JAW):
            worst = max(worst, abs(axis.position_error(rig.controller.encoder(JAW))))
        plant.step(PHYSICS_STEP)
        if rig.controller.output(1) == 1:
            break
    return worst


@pytest.fixture
def gain() -> float:
    return FixturePlantSettings().servo_gain_per_s


def test_a_free_jaw_lags_well_below_the_clamp_threshold(gain: float) -> None:
    rig = _rig(LaggingPlant(gain))
    worst = _close(rig, 4.0)
    speed = FIXTURE.axis(JAW).max_speed_counts
    # The lag is there (speed / gain once at speed) but stays clear of CLAMPTE.
    assert worst == pytest.approx(speed / gain, rel=0.05)
    assert worst * 1.3 < FixtureSettings().clamp_error_counts
    # Closing on nothing ends on the home stops, never "clamped".
    assert rig.controller.output(1) == 0
    assert rig.controller.thread_running(0)


def test_a_lagging_jaw_pair_clamps_on_the_part(gain: float) -> None:
    jaw = FIXTURE.axis(JAW)
    part_at = jaw.away_sign * 20.0 * jaw.counts_per_unit
    rig = _rig(LaggingPlant(gain, part_at=part_at))
    _close(rig, 4.0)
    assert rig.controller.output(1) == 1
    assert rig.plant.position(JAW) == part_at
    assert rig.number("@ABS[_TEA]") > FixtureSettings().clamp_error_counts
