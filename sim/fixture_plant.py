"""The flexible fixture's physics behind its emulated DMC-21x3 (a `sim.plant.MotorPlant`).

Axes A and C each drive one pair of jaws (counts from home = closed, the reverse limit
switch, counting up as they open), axis D the turntable that carries them. A jaw blocked
by a part stops while the controller's set-point runs on, so the position error grows:
what `#FIXING` watches.
A part is clamped (fixed to the turntable, so axis D turns it) while both jaws of a pair
press on it, and released once no pair does for the debounce time.
"""

from __future__ import annotations

import structlog

from drivers.galil.io_map import FIXTURE
from sim.attachments import Attachment, Attachments, contact_forces
from sim.models.fixture import JAWS
from sim.servo import ServoAxis, ServoTuning
from sim.servo_plant import ServoPlant
from sim.settings import FixturePlantSettings
from sim.world import World

log = structlog.get_logger(__name__)


class FixturePlant(ServoPlant):
    wiring = FIXTURE

    def __init__(
        self,
        world: World,
        attachments: Attachments,
        settings: FixturePlantSettings,
        start_mm: tuple[float, float] = (0.0, 0.0),
        start_rotation_deg: float = 0.0,
    ) -> None:
        super().__init__()
        self._world = world
        self._attachments = attachments
        self._settings = settings
        j = world.fixture_joints
        jaw = ServoTuning.of(settings, settings.servo_stiffness_n_per_mm, settings.jaw_force_n)
        turn = ServoTuning.of(settings, settings.rotation_torque_nm, settings.rotation_torque_nm)
        self._pairs: dict[str, tuple[str, ...]] = {}
        for axis, name, _ in JAWS:
            self._pairs.setdefault(axis, ())
            self._pairs[axis] += (name,)
        self._servos = {
            axis: ServoAxis(FIXTURE.axis(axis), tuple(j[f"slide_{n}"] for n in names), False, jaw)
            for axis, names in self._pairs.items()
        }
        self._servos["D"] = ServoAxis(
            FIXTURE.axis("D"),
            (j["rotate_D"],),
            True,
            turn,
            forward_switch_overtravel=world.fixture_geometry.rotation_overtravel,
        )
        for axis, start in zip(("A", "C"), start_mm, strict=True):
            self._servos[axis].start_at(world.client, world.fixture, start)
        self._servos["D"].start_at(world.client, world.fixture, start_rotation_deg)
        self._jaw_links = {name: world.fixture_links[f"jaw_{name}"] for _, name, _ in JAWS}
        self._jaw_forces: dict[str, dict[int, float]] = {name: {} for name in self._jaw_links}
        self._clamped: Attachment | None = None
        self._lost_for = 0.0

    # --- MotorPlant ---------------------------------------------------------------------

    def digital_input(self, n: int) -> int:
        return 1

    # --- state ----------------------------------------------------------------------------

    def jaw_mm(self, axis: str) -> float:
        return self._servo(axis).position_units

    def rotation_deg(self) -> float:
        return self._servos["D"].position_units

    @property
    def clamped_part(self) -> str | None:
        return self._clamped.part if self._clamped is not None else None

    # --- the physics step ---------------------------------------------------------------

    def step(self, dt: float) -> None:
        w = self._world
        self._drive(w.client, w.fixture)

    def sense(self, dt: float) -> None:
        w = self._world
        self._read_encoders(w.client, w.fixture)
        forces = contact_forces(w, w.fixture, self._jaw_links.values())
        self._jaw_forces = {name: forces[link] for name, link in self._jaw_links.items()}
        self._update_clamp(dt)

    def _pair_bears(self, body: int) -> bool:
        threshold = self._settings.clamp_threshold_n
        return any(
            all(self._jaw_forces[n].get(body, 0.0) >= threshold for n in names)
            for names in self._pairs.values()
        )

    def _update_clamp(self, dt: float) -> None:
        s = self._settings
        if self._clamped is not None:
            part = self._world.parts.get(self._clamped.part)
            if part is not None and self._pair_bears(part.body):
                self._lost_for = 0.0
                return
            self._lost_for += dt
            if part is None or self._lost_for >= s.release_debounce_s:
                log.info("sim.fixture_release", part=self._clamped.part)
                if part is not None:
                    self._attachments.detach(self._clamped)
                self._clamped = None
            return
        if not any(self._jaw_forces.values()):
            return  # no jaw touches anything (most steps): nothing to clamp
        for part in self._world.parts.values():
            if self._pair_bears(part.body):
                self._lost_for = 0.0
                self._clamped = self._attachments.attach(
                    "fixture",
                    part.name,
                    self._world.fixture,
                    self._world.fixture_links["turntable"],
                    s.clamp_max_force_n,
                )
                log.info(
                    "sim.fixture_clamp",
                    part=part.name,
                    position_mm=tuple(round(v, 2) for v in self._world.part_pose(part.name)[0]),
                )
                return
