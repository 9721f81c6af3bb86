"""The flexible fixture's physics behind its emulated DMC-21x3 (a `sim.plant.MotorPlant`).

Axes A and C each drive one pair of jaws (counts from home = closed, the reverse limit
switch, counting up as they open), axis D the turntable that carries them. A jaw blocked
by a part stops while the controller's set-point runs on, so the position error grows:
what `#FIXING` watches.
A part is clamped (fixed to the turntable, so axis D turns it) while both jaws of a pair
press on it, and released once no pair does for the debounce time. The jaws are
self-centring and square what stands on the plate between them (data sheet: +/-0.05 mm,
2500 N): the clamp centres the part's axis on each pair that bears and stands it upright,
instead of freezing the lean it had when the jaws first touched it.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import structlog

from drivers.galil.io_map import FIXTURE
from drivers.rapid.irb140 import quat_from_matrix
from sim.attachments import Attachment, Attachments, contact_forces
from sim.models.fixture import JAWS
from sim.scenario import footprint_radius
from sim.servo import ServoAxis, ServoTuning
from sim.servo_plant import ServoPlant
from sim.settings import FixturePlantSettings
from sim.world import World

log = structlog.get_logger(__name__)

SQUARED_KINDS = frozenset({"shaft", "small_gear", "big_gear"})
"""Parts the jaws stand upright on the plate (a pin is never clamped standing)."""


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
        for link in self._jaw_links.values():
            p.changeDynamics(
                world.fixture,
                link,
                contactStiffness=settings.jaw_contact_stiffness_n_per_m,
                contactDamping=settings.jaw_contact_damping_n_s_per_m,
                physicsClientId=world.client,
            )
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

    def _bearing_pairs(self, body: int) -> list[str]:
        threshold = self._settings.clamp_threshold_n
        return [
            axis
            for axis, names in self._pairs.items()
            if all(self._jaw_forces[n].get(body, 0.0) >= threshold for n in names)
        ]

    def _pair_bears(self, body: int) -> bool:
        return bool(self._bearing_pairs(body))

    def _square(self, name: str) -> None:
        """Stand a part that rests on the plate upright and centre it on the bearing pairs."""
        w, s = self._world, self._settings
        kind = w.parts[name].kind
        if kind not in SQUARED_KINDS or self._attachments.of_part(name):
            return  # not a part the jaws square, or the fingers still hold it
        radius = footprint_radius(kind, "standing", w.dims)
        plate = w.link_matrix(w.fixture, w.fixture_links["turntable"])
        to_plate = plate[:3, :3].T
        part = w.part_matrix(name)
        axis = to_plate @ part[:3, 2]
        tilt = math.degrees(math.acos(min(1.0, abs(float(axis[2])))))
        origin = to_plate @ (part[:3, 3] - plate[:3, 3])
        top = w.fixture_geometry.turntable_thickness
        lowest = float(origin[2]) - radius * math.sin(math.radians(tilt))
        if tilt > s.square_max_tilt_deg or lowest - top > s.square_max_lift_mm:
            return
        up = 1.0 if axis[2] > 0 else -1.0
        x = to_plate @ part[:3, 0]
        yaw = math.atan2(float(x[1]), float(x[0]))
        c, sn = math.cos(yaw), math.sin(yaw)
        local = np.array([[c, -sn * up, 0.0], [sn, c * up, 0.0], [0.0, 0.0, up]])
        bearing = self._bearing_pairs(w.parts[name].body)
        centred = np.array(
            [
                0.0 if "A" in bearing else float(origin[0]),
                0.0 if "C" in bearing else float(origin[1]),
                top if up > 0 else float(origin[2]),
            ]
        )
        position = plate[:3, :3] @ centred + plate[:3, 3]
        w.set_body_pose(
            w.parts[name].body,
            (float(position[0]), float(position[1]), float(position[2])),
            quat_from_matrix(plate[:3, :3] @ local),
        )
        log.info("sim.fixture_squared", part=name, tilt_deg=round(tilt, 2))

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
                self._square(part.name)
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
