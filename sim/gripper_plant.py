"""The flexible gripper's physics behind its emulated DMC-21x3 (a `sim.plant.MotorPlant`).

Axes A, B, C close the fingers and axis D turns the pair A and B, each homed (0, fully open)
at the limit switch `drivers.galil.io_map.GRIPPER` names and counting away from it with the
axis' sign: finger A's forward switch is home and it closes toward negative counts. Tactile
input n (1-3 for A-C) reads 0 only while that finger's pad presses on something with at
least the threshold normal force. A part is held
(fixed to the palm by a constraint) once at least `hold_min_fingers` powered pads press on
it, and stays held while that many of those fingers stay powered and closed; it drops as
soon as fewer than that stay powered (motors off), or once they have been opened from where
they closed for the debounce time. The pads square the part they close on to their closing
lines before it is fixed (`_square_in_pads`), as flat pads squeezing a cylinder do.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import pybullet as p
import structlog

from drivers.galil.io_map import FINGERS, GRIPPER, TURNING_FINGERS
from drivers.rapid.irb140 import quat_from_matrix
from sim import assembly_geometry as ag
from sim.attachments import Attachment, Attachments, contact_forces
from sim.faults import TactileFault
from sim.models.urdf import MM
from sim.servo import ServoAxis, ServoTuning
from sim.servo_plant import ServoPlant
from sim.settings import GripperPlantSettings
from sim.world import World

log = structlog.get_logger(__name__)


class GripperPlant(ServoPlant):
    wiring = GRIPPER

    def __init__(
        self,
        world: World,
        attachments: Attachments,
        settings: GripperPlantSettings,
        start_mm: tuple[float, float, float] = (0.0, 0.0, 0.0),
        start_rotation_deg: float = 0.0,
    ) -> None:
        super().__init__()
        self._world = world
        self._attachments = attachments
        self._settings = settings
        j = world.robot_joints
        g = world.gripper_geometry
        finger = ServoTuning.of(settings, settings.servo_stiffness_n_per_mm, g.finger_force)
        rotation = ServoTuning.of(
            settings, settings.rotation_torque_nm, settings.rotation_torque_nm
        )
        # The finger switches sit 1 mm past the nominal course (the mechanical stop 0.5 mm
        # further): a 4.5 mm pin needs pads 2.25 mm from the axis, just past full course.
        self._servos = {
            axis: ServoAxis(
                GRIPPER.axis(axis),
                (j[f"slide_{axis}"],),
                False,
                finger,
                forward_switch_overtravel=g.overtravel - 0.5,
            )
            for axis in FINGERS
        }
        self._servos["D"] = ServoAxis(
            GRIPPER.axis("D"),
            tuple(j[f"rotate_{finger}"] for finger in TURNING_FINGERS),
            True,
            rotation,
            forward_switch_overtravel=g.rotation_overtravel,
        )
        for axis, start in zip(FINGERS, start_mm, strict=True):
            self._servos[axis].start_at(world.client, world.robot, start)
        self._servos["D"].start_at(world.client, world.robot, start_rotation_deg)
        self._pads = {axis: world.robot_links[f"pad_{axis}"] for axis in FINGERS}
        self._pad_forces: dict[str, dict[int, float]] = {axis: {} for axis in FINGERS}
        self._held: Attachment | None = None
        self._overlapping: set[tuple[int, int]] = set()
        """(part, finger link) pairs with contacts off since a drop, until they separate."""
        self._grip_at: dict[str, float] = {}
        self._lost_for = 0.0
        self.tactile_fault = TactileFault()
        """Injected dead pads (sim.faults): the inputs read no contact, the hold is unchanged."""

    # --- MotorPlant ---------------------------------------------------------------------

    def digital_input(self, n: int) -> int:
        for axis in FINGERS:
            if GRIPPER.inputs[f"tactile_{axis.lower()}"] == n:
                return 0 if self.pad_pressed(axis) and not self.tactile_fault.dead else 1
        return 1

    # --- state for the sim and the ground truth -------------------------------------------

    def finger_mm(self, axis: str) -> float:
        return self._servo(axis).position_units

    def pad_force(self, axis: str) -> float:
        return sum(self._pad_forces[axis].values())

    def pad_pressed(self, axis: str) -> bool:
        """The pad's input: pressed by a contact, or holding the part the gripper holds.

        Once held, the part is fixed to the palm and the pad forces are internal to that
        constraint (they fall to nothing while the fingers still press): a finger of the
        holding set reads contact for as long as it keeps the part (`_still_closed`).
        """
        if self.pad_force(axis) >= self._settings.tactile_threshold_n:
            return True
        return self._held is not None and self._holding(axis)

    @property
    def light_on(self) -> bool:
        return self._outputs.get(GRIPPER.outputs["light"], 0) == 1

    @property
    def held_part(self) -> str | None:
        return self._held.part if self._held is not None else None

    # --- the physics step ---------------------------------------------------------------

    def step(self, dt: float) -> None:
        """Drive the joints toward the controller's set-points (before stepSimulation)."""
        w = self._world
        self._drive(w.client, w.robot)

    def sense(self, dt: float) -> None:
        """Read encoders and pads, then grasp or drop (after stepSimulation)."""
        w = self._world
        self._read_encoders(w.client, w.robot)
        forces = contact_forces(w, w.robot, self._pads.values())
        self._pad_forces = {axis: forces[link] for axis, link in self._pads.items()}
        self._update_hold(dt)
        if self._overlapping:
            self._restore_contacts()
        if self.tactile_fault.dead:
            self.tactile_fault.update(any(self._servos[a].servo_on for a in FINGERS))

    def forget(self, body: int) -> None:
        """A body taken out of the cell: no finger contacts of it left to restore."""
        self._overlapping = {pair for pair in self._overlapping if pair[0] != body}

    def slip(self) -> str:
        """The held part slips out of the fingers now (an injected fault); returns its name.

        Dropped as a release drops it: the grip constraint goes and the fingers' contacts
        with the part stay off until they have separated, so it falls clear of the pads.
        """
        held = self._held
        if held is None:
            raise ValueError("gripper: no part held to slip")
        part = self._world.parts.get(held.part)
        self._attachments.detach(held)
        if part is not None:
            self._overlapping.update(self._finger_links(part.body, self._grip_at))
        self._held = None
        log.info("sim.gripper_slip", part=held.part)
        return held.part

    def _touching(self, body: int, threshold: float) -> int:
        """Fingers pressing on a body: pad force over the threshold, motor on (a limp finger
        still touching a part it let go of holds nothing)."""
        return sum(
            1
            for axis, forces in self._pad_forces.items()
            if forces.get(body, 0.0) >= threshold and self._servos[axis].servo_on
        )

    def _update_hold(self, dt: float) -> None:
        s = self._settings
        if self._held is not None:
            part = self._world.parts.get(self._held.part)
            if part is not None and self._still_closed() >= s.hold_min_fingers:
                self._lost_for = 0.0
                return
            self._lost_for += dt
            # Fingers switched off squeeze nothing from that step on (the supervisor moves
            # away right after a release); only a finger pushed back open, as by a knock,
            # gets the debounce time to close on the part again.
            powered = sum(1 for axis in self._grip_at if self._servos[axis].servo_on)
            if (
                part is None
                or powered < s.hold_min_fingers
                or self._lost_for >= s.release_debounce_s
            ):
                log.info(
                    "sim.gripper_drop",
                    part=self._held.part,
                    closed_at_mm={a: round(v, 2) for a, v in self._grip_at.items()},
                    now_mm={a: round(self._servos[a].position_units, 2) for a in self._grip_at},
                    powered={a: self._servos[a].servo_on for a in self._grip_at},
                )
                if part is not None:
                    self._attachments.detach(self._held)
                    self._overlapping.update(self._finger_links(part.body, self._grip_at))
                self._held = None
            return
        if not any(self._pad_forces.values()):
            return  # no pad touches anything (most steps): nothing to grasp
        for part in self._world.parts.values():
            if self._touching(part.body, s.tactile_threshold_n) >= s.hold_min_fingers:
                self._lost_for = 0.0
                self._grip_at = {
                    axis: self._servos[axis].position_units
                    for axis, forces in self._pad_forces.items()
                    if forces.get(part.body, 0.0) >= s.tactile_threshold_n
                }
                self._square_in_pads(part.name, part.body, self._grip_at)
                self._held = self._attachments.attach(
                    "gripper",
                    part.name,
                    self._world.robot,
                    self._world.robot_links["palm"],
                    s.hold_max_force_n,
                )
                self._collide_with_fingers(part.body, self._grip_at, False)
                self._overlapping = {pair for pair in self._overlapping if pair[0] != part.body}
                log.info("sim.gripper_grasp", part=part.name, fingers=sorted(self._grip_at))
                return

    def _square_in_pads(self, name: str, body: int, axes: Iterable[str]) -> None:
        """Turn a part the pads just closed on so its axis (every part's z) lies square to
        their closing lines, about its axis point level with where they touch it.

        Flat pads squeezing a cylinder's side (the pin, a gear's rim, the shaft's body) press
        it flat against each of them, as on the real hand; fixing the part where the pads
        first touched it froze the lean the first pad had pushed it into (a pin in its
        holder's bore: over a degree, carried all the way to the cross-hole). Two facing pads
        square it across their line only; three spread round it stand it along the tool
        axis. A part another holder fixes (clamped, seated), or one further off square than
        `square_max_tilt_deg`, is held as it lies.
        """
        w, s = self._world, self._settings
        if self._attachments.of_part(name):
            return
        c = w.client
        pads = [self._pads[axis] for axis in axes]
        # A pad link's x points radially outward, away from the part it closes on.
        closing = np.array([w.link_matrix(w.robot, link)[:3, 0] for link in pads])
        # Two unit vectors d deg from one line have singular values ~ sqrt(2) cos, sin(d/2).
        _, singular, rows = np.linalg.svd(closing)
        distinct = math.sqrt(2.0) * math.sin(math.radians(s.same_line_deg) / 2)
        span = rows[: int(np.sum(singular > distinct))]
        part = w.part_matrix(name)
        axis = part[:3, 2]
        square = axis - span.T @ (span @ axis)
        length = float(np.linalg.norm(square))
        if length < 1e-9:
            return  # the axis points along a closing line: nothing to square it to
        square /= length
        tilt = math.degrees(math.acos(min(1.0, float(axis @ square))))
        if tilt > s.square_max_tilt_deg:
            return
        touches = [
            np.asarray(contact[6]) / MM
            for link in pads
            for contact in p.getContactPoints(
                bodyA=w.robot, bodyB=body, linkIndexA=link, physicsClientId=c
            )
        ]
        origin = part[:3, 3]
        pivot = origin + axis * float((np.mean(touches, axis=0) - origin) @ axis)
        turn = ag.rotation_onto(axis, square)
        moved = pivot + turn @ (origin - pivot)
        w.set_body_pose(
            body,
            (float(moved[0]), float(moved[1]), float(moved[2])),
            quat_from_matrix(turn @ part[:3, :3]),
        )
        log.info("sim.gripper_squared", part=name, tilt_deg=round(tilt, 3))

    def _finger_links(self, body: int, axes: Iterable[str]) -> set[tuple[int, int]]:
        names = [f"{kind}_{axis}" for axis in axes for kind in ("finger", "pad")]
        links = (self._world.robot_links.get(name) for name in names)
        return {(body, link) for link in links if link is not None}

    def _collide_with_fingers(self, body: int, axes: Iterable[str], enable: bool) -> None:
        """Switch contacts between a part and the holding fingers off while the grip
        constraint holds it: those contacts are internal to the grip, and the solver
        resolving them against the constraint shoves the part about in the hand
        (millimetres for a pin when the arm accelerates). They come back on after the drop
        once finger and part no longer overlap (`_restore_contacts`)."""
        w = self._world
        for _, link in self._finger_links(body, axes):
            p.setCollisionFilterPair(w.robot, body, link, -1, int(enable), physicsClientId=w.client)

    def _restore_contacts(self) -> None:
        """Contacts of a dropped part with the fingers that held it, back on once apart: the
        pads pressed into it while contacts were off, and switching them on while they
        still overlap would blast the part off the shaft it was just released onto."""
        w = self._world
        for body, link in list(self._overlapping):
            near = p.getClosestPoints(w.robot, body, 0.0, linkIndexA=link, physicsClientId=w.client)
            if not near:
                p.setCollisionFilterPair(w.robot, body, link, -1, 1, physicsClientId=w.client)
                self._overlapping.discard((body, link))

    def _still_closed(self) -> int:
        """Fingers still holding: motor on and not opened from where they closed on the part.

        Once held, the part is fixed to the palm and the pad forces are internal to that
        constraint; what lets it go is a finger going limp or opening, as on the real gripper.
        A finger that touches after the grasp began joins the holding set.
        """
        s = self._settings
        body = self._world.parts[self._held.part].body if self._held else -1
        for axis, forces in self._pad_forces.items():
            if axis not in self._grip_at and forces.get(body, 0.0) >= s.tactile_threshold_n:
                self._grip_at[axis] = self._servos[axis].position_units
                self._collide_with_fingers(body, (axis,), False)
        return sum(1 for axis in self._grip_at if self._holding(axis))

    def _holding(self, axis: str) -> bool:
        """Finger `axis` is in the holding set, powered and not opened from where it closed."""
        closed_at = self._grip_at.get(axis)
        servo = self._servos[axis]
        return (
            closed_at is not None
            and servo.servo_on
            and servo.position_units >= closed_at - self._settings.release_open_mm
        )
