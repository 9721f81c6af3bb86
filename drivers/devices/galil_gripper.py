"""The flexible gripper (`Gripper`) over its DMC-21x3 and `programs/gripper.dmc`.

The host never moves an axis itself: it sets the program's variables, starts a label with
`XQ` and waits for the output bit that label sets when it is done (messages wake the wait
early). Timeouts follow from the travel left at the finger speed, plus a margin.
"""

from __future__ import annotations

import structlog

from drivers.devices.galil_device import GalilDevice
from drivers.devices.interfaces import ContactReport, FingerConfig, GripperState
from drivers.devices.settings import GripperSettings
from drivers.galil import record as qr
from drivers.galil.errors import GalilError, GalilWaitTimeout
from drivers.galil.io_map import (
    FINGER_ROTATION_DEG,
    FINGERS,
    FIXED_FINGER,
    GRASP_FINGERS,
    GRIPPER,
)

log = structlog.get_logger(__name__)

ROTATION_AXIS = "D"
TACTILE = {
    "A": GRIPPER.inputs["tactile_a"],
    "B": GRIPPER.inputs["tactile_b"],
    "C": GRIPPER.inputs["tactile_c"],
}
GRASP_LABELS = {2: "#START2", 3: "#START3"}


class GraspFailed(GalilError):
    """The fingers closed without every pad reporting contact (closing on air)."""

    def __init__(self, controller: str, fingers: int, without_contact: tuple[str, ...]) -> None:
        names = ", ".join(without_contact)
        super().__init__(controller, f"{fingers}-finger grasp failed: no contact on {names}")
        self.fingers = fingers
        self.without_contact = without_contact


class GalilGripper(GalilDevice):
    """`Gripper` over TCP: the real controller and the emulated one alike."""

    def __init__(self, settings: GripperSettings | None = None) -> None:
        self.settings = settings or GripperSettings()
        super().__init__(self.settings)

    async def initialise(self) -> None:
        """Halt whatever runs, make sure the program is there, home every axis (`#INIT`)."""
        await self.ensure_program()
        finger = GRIPPER.axis(FIXED_FINGER)
        rotation = GRIPPER.axis(ROTATION_AXIS)
        travel_s = max(finger.travel / finger.max_speed, rotation.travel / rotation.max_speed)
        await self._run_program(
            "#INIT", GRIPPER.outputs["init_done"], self._timeout(travel_s), "Initialisation Done"
        )

    async def preshape(self, config: FingerConfig, opening_mm: float) -> None:
        """Open the fingers to `opening_mm` between pads, rotated for `config` (`#PREGRSP`)."""
        config = FingerConfig(config)
        target_mm = self.finger_target_mm(opening_mm)
        rotation_deg = FINGER_ROTATION_DEG[int(config)]
        # A two-finger grasp leaves the other finger fully open (home).
        used = GRASP_FINGERS[finger_count(config)]
        targets = {a: target_mm if a in used else 0.0 for a in FINGERS}
        record = await self._client.record()
        finger_s = max(
            abs(targets[a] - _mm(record.axis(a).motor_position, a)) / GRIPPER.axis(a).max_speed
            for a in FINGERS
        )
        rot = GRIPPER.axis(ROTATION_AXIS)
        rot_s = abs(rotation_deg - _mm(record.axis(ROTATION_AXIS).motor_position, ROTATION_AXIS))
        rot_s /= rot.max_speed
        await self._client.set_variables(
            {
                "POSA": _counts(targets["A"], "A"),
                "POSB": _counts(targets["B"], "B"),
                "POSC": _counts(targets["C"], "C"),
                "ROT": _counts(rotation_deg, ROTATION_AXIS),
            }
        )
        log.info(
            "gripper_preshape",
            config=config.name,
            opening_mm=opening_mm,
            finger_mm=target_mm,
            rotation_deg=rotation_deg,
        )
        await self._run_program(
            "#PREGRSP",
            GRIPPER.outputs["pregrasp_ready"],
            self._timeout(max(finger_s, rot_s)),
            "PREGRASP READY",
        )

    async def grasp(self, fingers: int) -> ContactReport:
        """Close 2 (A, B) or 3 fingers until each pad touches (`#START2` / `#START3`)."""
        if fingers not in GRASP_LABELS:
            raise ValueError(f"grasp takes 2 or 3 fingers, not {fingers}")
        used = GRASP_FINGERS[fingers]
        record = await self._client.record()
        remaining_s = max(
            (GRIPPER.axis(a).travel - _mm(record.axis(a).motor_position, a))
            / GRIPPER.axis(a).max_speed
            for a in used
        )
        label = GRASP_LABELS[fingers]
        try:
            await self._run_program(
                label,
                GRIPPER.outputs["grasp_done"],
                self._timeout(max(remaining_s, 0.0)),
                "GRASP DONE",
            )
        except GalilWaitTimeout:
            after = await self._client.record()
            missing = tuple(a for a in used if after.input(TACTILE[a]) != 0)
            if not missing:
                # Every pad touches, yet the program never reported: not a missed grasp.
                raise
            log.warning("gripper_grasp_failed", fingers=fingers, without_contact=missing)
            raise GraspFailed(self._client.label, fingers, missing) from None
        after = await self._client.record()
        report = ContactReport(
            fingers=fingers,
            contacts=tuple(after.input(TACTILE[a]) == 0 for a in used),
            finger_positions_mm=tuple(_mm(after.axis(a).motor_position, a) for a in used),
        )
        log.info(
            "gripper_grasped",
            fingers=fingers,
            contacts=report.contacts,
            positions_mm=report.finger_positions_mm,
        )
        return report

    async def release(self) -> None:
        """Motors off: the fingers let go (`#MOEN`)."""
        await self._run_program(
            "#MOEN", GRIPPER.outputs["motors_off"], self._timeout(0.0), "MOTORS OFF"
        )

    async def stop(self) -> None:
        """Stop motion, then abort motion and programs (`ST`, `AB`)."""
        await self._client.command("ST")
        await self._client.command("AB")

    async def state(self) -> GripperState:
        record = await self._client.record()
        rotation_deg = _mm(record.axis(ROTATION_AXIS).motor_position, ROTATION_AXIS)
        config = nearest_config(rotation_deg, self.settings.rotation_tolerance_deg)
        return GripperState(
            finger_positions_mm=tuple(_mm(record.axis(a).motor_position, a) for a in FINGERS),
            config=config,
            tactile=tuple(record.input(TACTILE[a]) == 0 for a in FINGERS),
            motors_on=not all(record.axis(a).motor_off for a in (*FINGERS, ROTATION_AXIS)),
        )

    def finger_target_mm(self, opening_mm: float) -> float:
        """Finger position from home that leaves `opening_mm` between opposite pads."""
        course = GRIPPER.axis(FIXED_FINGER).travel
        widest = 2.0 * self.settings.pad_home_radius_mm
        narrowest = 2.0 * (self.settings.pad_home_radius_mm - course)
        if not narrowest <= opening_mm <= widest:
            raise ValueError(
                f"opening {opening_mm:g} mm outside the gripper's {narrowest:g}-{widest:g} mm"
            )
        return self.settings.pad_home_radius_mm - opening_mm / 2.0

    def _timeout(self, travel_s: float) -> float:
        return travel_s * self.settings.timeout_factor + self.settings.timeout_margin_s

    def describe(self, record: qr.DataRecord) -> str:
        fingers = ", ".join(f"{a} {_mm(record.axis(a).motor_position, a):.1f} mm" for a in FINGERS)
        rotation = _mm(record.axis(ROTATION_AXIS).motor_position, ROTATION_AXIS)
        touching = [a for a in FINGERS if record.input(TACTILE[a]) == 0]
        contact = ", ".join(touching) if touching else "none"
        return f"fingers {fingers}, rotation {rotation:.1f} deg, tactile contact on {contact}"


def finger_count(config: FingerConfig) -> int:
    return 2 if config is FingerConfig.SMALL else 3


def nearest_config(rotation_deg: float, tolerance_deg: float) -> FingerConfig | None:
    for value, degrees in FINGER_ROTATION_DEG.items():
        if abs(degrees - rotation_deg) <= tolerance_deg:
            return FingerConfig(value)
    return None


def _mm(counts: float, axis: str) -> float:
    """Counts to mm (fingers) or degrees (rotation) from home, positive away from it."""
    spec = GRIPPER.axis(axis)
    return spec.away_sign * counts / spec.counts_per_unit


def _counts(mm: float, axis: str) -> int:
    """mm (or degrees) from home to counts: an axis homed at its forward switch counts down."""
    spec = GRIPPER.axis(axis)
    return round(spec.away_sign * mm * spec.counts_per_unit)
