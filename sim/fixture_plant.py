"""The flexible fixture's physics behind its emulated DMC-21x3 (a `sim.plant.MotorPlant`).

Wired as drivers/galil/io_map.py says: axis A drives all four jaws, self-centring (home =
closed, A's forward switch; its counts go down as they open), axis B the turntable that
carries them, C and D the two finger pairs' carriages (they touch nothing). A jaw blocked
by a part stops while the controller's set-point runs on, so the position error grows:
what `#FIXING` watches.
A part is clamped (fixed to the turntable, so axis B turns it) once both jaws of a pair
press on it, and released once no pair does for the debounce time. The jaws are
self-centring and square what stands on the plate between them (data sheet: +/-0.05 mm,
2500 N): the clamp centres the part's axis on each pair that bears and stands it upright,
instead of freezing the lean it had when the jaws first touched it.

Once clamped, the constraint alone holds the part (the data sheet's +/-0.05 mm): the
plate and the jaws of each bearing pair stop colliding with it. Left in contact, the
jaws' springs and the contacts' static friction held the part against its constraint
wherever a load had last shoved it (in the demo the clamped shaft sat 0.6 mm high and
up to 3 deg off its squared pose). The pair's jaws instead stop where they met it: a jaw's
velocity demand is held back so that it never closes past that surface, while the
controller's set-point runs on, so the position error grows as `#FIXING` expects. The
pair bears while its motor pushes it closed there; when the set-point opens past the
surface (`#RELEASE`) or the motors go off, it no longer does and the part is released.
Contacts that still fight the constraint (a seated gear's) are kept from shifting the part:
see `_hold`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pybullet as p
import structlog

from drivers.galil.io_map import (
    FIXTURE,
    FIXTURE_FINGER_AXES,
    FIXTURE_JAW_AXIS,
    FIXTURE_ROTATION_AXIS,
)
from drivers.rapid.irb140 import quat_from_matrix
from sim.attachments import (
    Attachment,
    Attachments,
    contact_forces,
    held_offset,
    put_back,
    refix,
    saturated,
)
from sim.models.fixture import JAWS
from sim.models.urdf import MM
from sim.scenario import footprint_radius
from sim.servo import ServoAxis, ServoTuning
from sim.servo_plant import ServoPlant
from sim.settings import FixturePlantSettings
from sim.world import World

log = structlog.get_logger(__name__)

SQUARED_KINDS = frozenset({"shaft", "small_gear", "big_gear"})
"""Parts the jaws stand upright on the plate (a pin is never clamped standing)."""


@dataclass
class _Clamp:
    attachment: Attachment
    stops: dict[str, float] = field(default_factory=dict)
    """Jaw pair -> the joint position (m) where it met the part: both jaws stop there
    (self-centring: the part is centred between them)."""
    jaws_at: dict[str, float] = field(default_factory=dict)
    """Jaw name -> its joint position (m) after the last physics step, for stopped pairs."""


class FixturePlant(ServoPlant):
    wiring = FIXTURE

    def __init__(
        self,
        world: World,
        attachments: Attachments,
        settings: FixturePlantSettings,
        start_jaws_mm: float = 0.0,
        start_rotation_deg: float = 0.0,
        start_fingers_mm: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        super().__init__()
        self._world = world
        self._attachments = attachments
        self._settings = settings
        j = world.fixture_joints
        jaw = ServoTuning.of(settings, settings.servo_stiffness_n_per_mm, settings.jaw_force_n)
        turn = ServoTuning.of(settings, settings.rotation_torque_nm, settings.rotation_torque_nm)
        self._pairs: dict[str, tuple[str, ...]] = {}
        for pair, name, _ in JAWS:
            self._pairs[pair] = (*self._pairs.get(pair, ()), name)
        self._jaws = ServoAxis(
            FIXTURE.axis(FIXTURE_JAW_AXIS),
            tuple(j[f"slide_{name}"] for _, name, _ in JAWS),
            False,
            jaw,
        )
        rotation = FIXTURE.axis(FIXTURE_ROTATION_AXIS)
        self._servos = {
            FIXTURE_JAW_AXIS: self._jaws,
            rotation.letter: ServoAxis(
                rotation,
                (j[f"rotate_{rotation.letter}"],),
                True,
                turn,
                forward_switch_overtravel=world.fixture_geometry.rotation_overtravel,
            ),
        }
        for letter in FIXTURE_FINGER_AXES:
            self._servos[letter] = ServoAxis(
                FIXTURE.axis(letter), (j[f"slide_{letter}"],), False, jaw
            )
        self._jaws.start_at(world.client, world.fixture, start_jaws_mm)
        self._servos[rotation.letter].start_at(world.client, world.fixture, start_rotation_deg)
        for letter, start in zip(FIXTURE_FINGER_AXES, start_fingers_mm, strict=True):
            self._servos[letter].start_at(world.client, world.fixture, start)
        self._jaw_links = {name: world.fixture_links[f"jaw_{name}"] for _, name, _ in JAWS}
        self._jaw_joints = {name: j[f"slide_{name}"] for _, name, _ in JAWS}
        self._plate_link = world.fixture_links["turntable"]
        self._joint_index = {joint: i for i, joint in enumerate(self._joints())}
        for link in self._jaw_links.values():
            p.changeDynamics(
                world.fixture,
                link,
                contactStiffness=settings.jaw_contact_stiffness_n_per_m,
                contactDamping=settings.jaw_contact_damping_n_s_per_m,
                physicsClientId=world.client,
            )
        self._jaw_forces: dict[str, dict[int, float]] = {name: {} for name in self._jaw_links}
        self._clamped: _Clamp | None = None
        self._lost_for = 0.0

    # --- MotorPlant ---------------------------------------------------------------------

    def digital_input(self, n: int) -> int:
        return 1

    # --- state ----------------------------------------------------------------------------

    def jaw_mm(self) -> float:
        """The jaws' opening from closed (home), mm: each jaw's face is this far out."""
        return self._jaws.position_units

    def rotation_deg(self) -> float:
        return self._servo(FIXTURE_ROTATION_AXIS).position_units

    @property
    def clamped_part(self) -> str | None:
        return self._clamped.attachment.part if self._clamped is not None else None

    # --- the physics step ---------------------------------------------------------------

    def step(self, dt: float) -> None:
        w = self._world
        self._drive(w.client, w.fixture)

    def _demands(self) -> tuple[list[float], list[float]]:
        """A jaw of a pair stopped on the clamped part closes no further than its stop (and
        returns to it if the squared part's surface lies behind it), holding there as the
        part would hold it."""
        velocities, forces = super()._demands()
        clamp = self._clamped
        if clamp is None or not clamp.stops:
            return velocities, forces
        index = self._joint_index
        servo = self._jaws
        cap = servo.to_joint(servo.spec.max_speed)
        for pair, stop in clamp.stops.items():
            for name in self._pairs[pair]:
                i = index[self._jaw_joints[name]]
                back = servo.tuning.gain_per_s * (stop - clamp.jaws_at[name])
                back = max(-cap, min(cap, back))
                if back > velocities[i]:
                    velocities[i] = back
                    forces[i] = servo.tuning.max_force
        return velocities, forces

    def sense(self, dt: float) -> None:
        w = self._world
        self._read_encoders(w.client, w.fixture)
        forces = contact_forces(w, w.fixture, self._jaw_links.values())
        self._jaw_forces = {name: forces[link] for name, link in self._jaw_links.items()}
        if self._clamped is not None and self._clamped.stops:
            names = [n for pair in self._clamped.stops for n in self._pairs[pair]]
            states = p.getJointStates(
                w.fixture, [self._jaw_joints[n] for n in names], physicsClientId=w.client
            )
            self._clamped.jaws_at = {n: st[0] for n, st in zip(names, states, strict=True)}
        self._update_clamp(dt)
        if self._clamped is not None:
            self._hold(self._clamped.attachment)

    def _hold(self, attachment: Attachment) -> None:
        """The jaws hold the part where they clamped it, to the data sheet's accuracy.

        The constraint alone gives way to contacts that fight it at position level: a gear
        fixed on its seat while its contact with the base still corrects a penetration
        pushed the clamped shaft 0.07 mm down and kept it there. Unless a load overloads
        the clamp (the constraint at its force limit), the part is put back.
        """
        w, s = self._world, self._settings
        if attachment.part not in w.parts or saturated(w, attachment):
            return
        mm, deg = held_offset(w, attachment)
        if mm > s.clamp_hold_tolerance_mm or deg > s.clamp_hold_tolerance_deg:
            put_back(w, attachment)

    def _bearing_pairs(self, body: int) -> list[str]:
        """Pairs both of whose jaws press on `body` (contact forces: jaws not yet stopped)."""
        threshold = self._settings.clamp_threshold_n
        return [
            pair
            for pair, names in self._pairs.items()
            if all(self._jaw_forces[n].get(body, 0.0) >= threshold for n in names)
        ]

    def _holding_pairs(self, clamp: _Clamp) -> list[str]:
        """Stopped pairs at their stop whose motor pushes them closed with at least the clamp
        threshold: what their contact force on the part would be."""
        s = self._settings
        reach = s.clamp_stop_tolerance_mm * MM
        held = []
        velocity, force = self._jaws.drive()
        for pair, stop in clamp.stops.items():
            jaws = self._pairs[pair]
            at = sum(clamp.jaws_at[n] for n in jaws) / len(jaws)
            if at <= stop + reach and velocity < 0.0 and force >= s.clamp_threshold_n:
                held.append(pair)
        return held

    def _stop_pairs(self, clamp: _Clamp, body: int, pairs: list[str]) -> None:
        """The pairs' jaws stop colliding with the clamped part and stop where they met it."""
        w = self._world
        c = w.client
        for pair in pairs:
            if pair in clamp.stops:
                continue
            jaws = self._pairs[pair]
            states = p.getJointStates(
                w.fixture, [self._jaw_joints[n] for n in jaws], physicsClientId=c
            )
            clamp.stops[pair] = sum(st[0] for st in states) / len(states)
            clamp.jaws_at.update({n: st[0] for n, st in zip(jaws, states, strict=True)})
            for name in jaws:
                p.setCollisionFilterPair(
                    w.fixture, body, self._jaw_links[name], -1, 0, physicsClientId=c
                )

    def _unclamp(self, clamp: _Clamp) -> None:
        """Detach the part; the plate and the stopped jaws touch it again."""
        w = self._world
        part = w.parts.get(clamp.attachment.part)
        stopped = [self._jaw_links[n] for pair in clamp.stops for n in self._pairs[pair]]
        clamp.stops.clear()
        if part is None:
            return  # removed from the world: its constraint and filters went with it
        for link in (*stopped, self._plate_link):
            p.setCollisionFilterPair(w.fixture, part.body, link, -1, 1, physicsClientId=w.client)
        self._attachments.detach(clamp.attachment)

    def _square(self, name: str, bearing: list[str]) -> bool:
        """Stand a part that rests on the plate upright and centre it on the bearing pairs.

        Only a part nothing but the fixture holds, with nothing seated on it yet.
        """
        w, s = self._world, self._settings
        kind = w.parts[name].kind
        held = any(a.holder != "fixture" for a in self._attachments.of_part(name))
        if kind not in SQUARED_KINDS or held or self._attachments.held_by(name):
            return False  # not a part the jaws square, or the fingers still hold it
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
            return False
        up = 1.0 if axis[2] > 0 else -1.0
        x = to_plate @ part[:3, 0]
        yaw = math.atan2(float(x[1]), float(x[0]))
        c, sn = math.cos(yaw), math.sin(yaw)
        local = np.array([[c, -sn * up, 0.0], [sn, c * up, 0.0], [0.0, 0.0, up]])
        centred = np.array(
            [
                0.0 if "x" in bearing else float(origin[0]),
                0.0 if "y" in bearing else float(origin[1]),
                top if up > 0 else float(origin[2]),
            ]
        )
        position = plate[:3, :3] @ centred + plate[:3, 3]
        w.set_body_pose(
            w.parts[name].body,
            (float(position[0]), float(position[1]), float(position[2])),
            quat_from_matrix(plate[:3, :3] @ local),
        )
        log.info("sim.fixture_squared", part=name, tilt_deg=round(tilt, 2), pairs=bearing)
        return True

    def _update_clamp(self, dt: float) -> None:
        s = self._settings
        clamp = self._clamped
        if clamp is not None:
            part = self._world.parts.get(clamp.attachment.part)
            if part is not None:
                self._stop_late_pairs(clamp, part.name, part.body)
                if self._holding_pairs(clamp):
                    self._lost_for = 0.0
                    return
            self._lost_for += dt
            if part is None or self._lost_for >= s.release_debounce_s:
                log.info("sim.fixture_release", part=clamp.attachment.part)
                self._unclamp(clamp)
                self._clamped = None
            return
        if not any(self._jaw_forces.values()):
            return  # no jaw touches anything (most steps): nothing to clamp
        for part in self._world.parts.values():
            bearing = self._bearing_pairs(part.body)
            if bearing:
                self._lost_for = 0.0
                self._square(part.name, bearing)
                w = self._world
                clamp = _Clamp(
                    self._attachments.attach(
                        "fixture", part.name, w.fixture, self._plate_link, s.clamp_max_force_n
                    )
                )
                # The constraint is the whole hold: the plate's contact (its margin lifted a
                # squared base 0.04 mm off its pose) and the jaws' would fight it.
                p.setCollisionFilterPair(
                    w.fixture, part.body, self._plate_link, -1, 0, physicsClientId=w.client
                )
                self._stop_pairs(clamp, part.body, bearing)
                self._clamped = clamp
                log.info(
                    "sim.fixture_clamp",
                    part=part.name,
                    pairs=bearing,
                    position_mm=tuple(round(v, 2) for v in w.part_pose(part.name)[0]),
                )
                return

    def _stop_late_pairs(self, clamp: _Clamp, name: str, body: int) -> None:
        """A pair that closes on the part after it was clamped stops on it as well, and
        centres it along its axis too while nothing else holds it or sits on it."""
        late = [a for a in self._bearing_pairs(body) if a not in clamp.stops]
        if not late:
            return
        if self._square(name, [*clamp.stops, *late]):
            refix(self._world, clamp.attachment)
        self._stop_pairs(clamp, body, late)
