"""Device faults armed inside the emulators: each fires a set number of times, then is gone.

The fault proxy (tests/faults/proxy.py) breaks the links; these break the devices behind
them, the way the real ones fail while their links are fine:

- `sim.galil.faults.CommandFaults` (one per emulated DMC-21x3): the next host command
  starting with a given text is answered `?`, and `TC1` then reports the code armed, with
  the DMC's own text.
- `FrameFaults` (the camera server): the next grabs answer a black frame (the lens cap on,
  the light off) or no frame at all (503: the acquisition timed out).
- `TactileFault` (the gripper plant): the pads read no contact, whatever presses on them
  (a tactile cable off), for a number of grasps: from the fingers being powered until they
  are switched off again (the release after the grasp that found nothing).

The held part slipping out of the fingers is `GripperPlant.slip`; a part moved or taken
away by someone is `sim.operator.Operator`. A test arms all of them through
`sim.cell_process.SimCellProcess.inject`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import structlog

log = structlog.get_logger(__name__)

FrameFault = Literal["black", "missing"]
FRAME_FAULTS: tuple[FrameFault, ...] = ("black", "missing")
MISSING_FRAME_TEXT = "no frame: acquisition timed out"
"""The 503 body of a missing frame."""


def positive_count(count: int, what: str) -> None:
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        raise ValueError(f"{what}: count must be a positive integer, got {count!r}")


@dataclass
class FrameFaults:
    """Bad grabs the camera server answers next, in the order armed (see the module)."""

    _queue: list[FrameFault] = field(default_factory=list)
    fired: list[FrameFault] = field(default_factory=list)

    def arm(self, kind: str, count: int = 1) -> None:
        if kind not in FRAME_FAULTS:
            raise ValueError(f"camera: unknown frame fault {kind!r} (one of {FRAME_FAULTS})")
        positive_count(count, f"camera: {kind} frames")
        self._queue.extend([kind] * count)

    def next_grab(self) -> FrameFault | None:
        """What the grab being served must be instead of a frame, if anything."""
        if not self._queue:
            return None
        kind = self._queue.pop(0)
        self.fired.append(kind)
        log.info("sim.fault_frame", kind=kind, left=len(self._queue))
        return kind

    @property
    def armed(self) -> int:
        return len(self._queue)


@dataclass
class TactileFault:
    """The gripper's pads dead for `grasps` grasps (see the module)."""

    grasps: int = 0
    _powered: bool = False
    fired: int = 0
    """Grasps the pads have been dead through so far."""

    def arm(self, grasps: int = 1) -> None:
        positive_count(grasps, "gripper: tactile-off grasps")
        self.grasps += grasps

    @property
    def dead(self) -> bool:
        return self.grasps > 0

    def update(self, fingers_powered: bool) -> None:
        """Called every physics step: a grasp lasts until the powered fingers go limp."""
        if not self.grasps:
            return
        if fingers_powered:
            self._powered = True
        elif self._powered:
            self._powered = False
            self.grasps -= 1
            self.fired += 1
            log.info("sim.fault_tactile_grasp_done", left=self.grasps)
