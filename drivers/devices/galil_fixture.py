"""The flexible fixture (`Fixture`) over its DMC-21x3 and `programs/fixture.dmc`.

As for the gripper, the host sets the program's variables, starts a label and waits for
the output bit it sets; timeouts follow from the travel at the axis speed, plus a margin.
"""

from __future__ import annotations

import structlog

from drivers.devices.galil_device import GalilDevice
from drivers.devices.interfaces import FixtureState
from drivers.devices.settings import FixtureSettings
from drivers.galil import record as qr
from drivers.galil.io_map import (
    FIXTURE,
    FIXTURE_FINGER_AXES,
    FIXTURE_JAW_AXIS,
    FIXTURE_ROTATION_AXIS,
)

log = structlog.get_logger(__name__)

LINEAR = (FIXTURE_JAW_AXIS, *FIXTURE_FINGER_AXES)
"""The jaws and the two finger pairs, as `FixtureState.jaw_positions_mm` reports them."""


class GalilFixture(GalilDevice):
    """`Fixture` over TCP: the real controller and the emulated one alike."""

    def __init__(self, settings: FixtureSettings | None = None) -> None:
        self.settings = settings or FixtureSettings()
        super().__init__(self.settings)

    async def initialise(self) -> None:
        """Halt, make sure the program is there, home and pre-open the jaws, set the finger
        pairs, rotation to 0 (`#INIT`)."""
        await self.ensure_program()
        await self._client.set_variables(self._variables())
        jaw = FIXTURE.axis(FIXTURE_JAW_AXIS)
        rot = FIXTURE.axis(FIXTURE_ROTATION_AXIS)
        # Homing runs the whole jaw course at worst, then the pre-open move.
        travel_s = (jaw.travel + self.settings.preopen_mm) / jaw.max_speed
        travel_s += rot.travel / rot.max_speed
        await self._run("#INIT", FIXTURE.outputs["prefixing_done"], travel_s, "PREFIXING DONE!")

    async def resume_holding(self) -> None:
        """With an assembly in the jaws (a resumed job): make sure the program is there,
        then close the jaws on the part again (`#FIXING`).

        Homing is not possible here (it drives the jaws closed, into the part), and the
        clamp is not assumed: a controller that was powered off has let go of the part.
        """
        await self.ensure_program()
        await self.fix()

    async def fix(self) -> None:
        """Close the jaws until they are clamped on the part (`#FIXING`)."""
        await self._client.set_variables(self._variables())
        jaw = FIXTURE.axis(FIXTURE_JAW_AXIS)
        travel_s = self.settings.preopen_mm / jaw.max_speed
        await self._run("#FIXING", FIXTURE.outputs["fixing_done"], travel_s, "FIXING DONE!")

    async def release(self) -> None:
        """Open the jaws to the pre-open position (`#RELEASE`)."""
        await self._client.set_variables(self._variables())
        jaw = FIXTURE.axis(FIXTURE_JAW_AXIS)
        travel_s = jaw.travel / jaw.max_speed
        await self._run("#RELEASE", FIXTURE.outputs["released"], travel_s, "ASSEMBLY RELEASED!")

    async def rotate(self, degrees: float) -> None:
        """Turn the rotary axis to `degrees` from home (`#ROTATE`)."""
        limit = self.settings.max_rotation_deg
        if not 0.0 <= degrees <= limit:
            raise ValueError(f"rotation {degrees:g} deg outside 0..{limit:g} deg")
        rot = FIXTURE.axis(FIXTURE_ROTATION_AXIS)
        now = await self._client.number(f"_TP{FIXTURE_ROTATION_AXIS}") / rot.counts_per_unit
        await self._client.set_variables({"ANGLE": round(degrees * rot.counts_per_unit)})
        travel_s = abs(degrees - now) / rot.max_speed
        log.info("fixture_rotate", degrees=degrees, from_deg=now)
        await self._run("#ROTATE", FIXTURE.outputs["rotate_done"], travel_s, "ROTATE DONE")

    async def stop(self) -> None:
        """Stop motion, then abort motion and programs (`ST`, `AB`)."""
        await self._client.command("ST")
        await self._client.command("AB")

    async def state(self) -> FixtureState:
        record = await self._client.record()
        rot = FIXTURE.axis(FIXTURE_ROTATION_AXIS)
        a, c, d = (_mm(record, letter) for letter in LINEAR)
        return FixtureState(
            jaw_positions_mm=(a, c, d),
            rotation_deg=record.axis(FIXTURE_ROTATION_AXIS).motor_position / rot.counts_per_unit,
            clamped=record.output(FIXTURE.outputs["fixing_done"]) == 1,
        )

    def _variables(self) -> dict[str, float]:
        jaw = FIXTURE.axis(FIXTURE_JAW_AXIS)
        fingers = FIXTURE.axis(FIXTURE_FINGER_AXES[0])
        return {
            "OPEN": jaw.away_sign * round(self.settings.preopen_mm * jaw.counts_per_unit),
            "FING": fingers.away_sign * round(self.settings.fingers_mm * fingers.counts_per_unit),
            "CLAMPTE": self.settings.clamp_error_counts,
        }

    async def _run(self, label: str, output: int, travel_s: float, message: str) -> None:
        timeout_s = travel_s * self.settings.timeout_factor + self.settings.timeout_margin_s
        await self._run_program(label, output, timeout_s, message)

    def describe(self, record: qr.DataRecord) -> str:
        rot = FIXTURE.axis(FIXTURE_ROTATION_AXIS)
        jaws = ", ".join(f"{letter} {_mm(record, letter):.1f} mm" for letter in LINEAR)
        rotation = record.axis(FIXTURE_ROTATION_AXIS).motor_position / rot.counts_per_unit
        clamped = record.output(FIXTURE.outputs["fixing_done"]) == 1
        clamp = "clamped" if clamped else "not clamped"
        return f"jaws {jaws}, rotation {rotation:.1f} deg, {clamp}"


def _mm(record: qr.DataRecord, letter: str) -> float:
    """A linear axis' position in mm away from its home switch."""
    spec = FIXTURE.axis(letter)
    return spec.away_sign * record.axis(letter).motor_position / spec.counts_per_unit
