"""The thesis's RAPID server (Listing D.2) as the IRC5 executes it, one command at a time.

`StockProgram.interpret` runs the body of the server's WHILE loop on one received string,
line by line as RAPID would, and returns the instruction the controller executes next:

- the string is at most 80 characters (`SocketReceive \\Str`; the server cuts the rest);
- `move_type`, the joint target `jointpos1` and the robtarget `Pos1` are global variables:
  a `StrToVal` that fails leaves its variable as it was, so a cut or malformed command
  runs with the previous values (the previous target, or the previous movement type);
- type 1: MoveAbsJ jointpos1 at v1000; type 2: SingArea\\Wrist, MoveL to CalcRobT of
  jointpos1 at v500; type 3: ConfL\\On, MoveL Pos1 at v500; any other value: ErrLog 4800;
- `StrPart` beyond the string is a run-time error, which the server's error handler does
  not recover: the program stops (`ProgramError`).

The initial values are RAPID's: numbers 0, so the first unreadable command is error 4800.
ConfL is on from the program start (RAPID's default); the listing only repeats it.
The listing's ErrLog text calls type 1 "MoveJ"; its code runs MoveAbsJ, and the code is what
the controller executes. Not modelled: SingArea (type 2 sets \\Wrist and it stays set; a
type 3 before any type 2 runs without it), since the emulated arm has no singularity errors.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from drivers.rapid import irb140
from drivers.rapid.compact import STOCK_MESSAGE_MAX
from drivers.rapid.irb140 import Joints, Quat, Vec3
from drivers.rapid.speeddata import STOCK_JOINT_SPEED, STOCK_LINEAR_SPEED, SpeedData

UNDEFINED_MOVEMENT_TYPE = 4800
"""The listing's ErrLog number for a movement type other than 1-3."""

_NUMBER = r"\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*"
_NUM = re.compile(_NUMBER)


class ProgramError(Exception):
    """A run-time error the server's ERROR handler does not recover: the program stops."""


@dataclass(frozen=True)
class JointMove:
    """MoveAbsJ jointpos1 (type 1)."""

    joints: tuple[float, ...]
    speed: SpeedData = STOCK_JOINT_SPEED


@dataclass(frozen=True)
class LinearMove:
    """MoveL Pos1 (types 2 and 3), with ConfL\\On."""

    position_mm: Vec3
    quaternion: tuple[float, float, float, float]
    robconf: tuple[float, float, float, float]
    speed: SpeedData = STOCK_LINEAR_SPEED


@dataclass(frozen=True)
class Undefined:
    """ErrLog 4800: nothing moves, the pose is still sent."""

    move_type: float


Instruction = JointMove | LinearMove | Undefined


def str_part(text: str, start: int, length: int) -> str:
    """RAPID's StrPart: characters start..start+length-1 (1-based), an error outside."""
    if start < 1 or length < 0 or start + length - 1 > len(text):
        raise ProgramError(f"StrPart({text!r}, {start}, {length}) is outside the string")
    return text[start - 1 : start - 1 + length]


def str_match(text: str, start: int, pattern: str) -> int:
    """RAPID's StrMatch: the position of the pattern from start on, StrLen + 1 if absent."""
    if start < 1 or start > len(text) + 1:
        raise ProgramError(f"StrMatch({text!r}, {start}, {pattern!r}) starts outside the string")
    found = text.find(pattern, start - 1)
    return len(text) + 1 if found < 0 else found + 1


def str_to_num(text: str) -> float | None:
    """StrToVal into a num: the value, or None where StrToVal returns FALSE."""
    return float(text) if _NUM.fullmatch(text) else None


def str_to_array(text: str, count: int) -> tuple[float, ...] | None:
    """StrToVal into a record of `count` nums, written `[a,b,...]`; None if it fails."""
    if len(text) < 2 or text[0] != "[" or text[-1] != "]":
        return None
    parts = text[1:-1].split(",")
    if len(parts) != count or not all(_NUM.fullmatch(p) for p in parts):
        return None
    return tuple(float(p) for p in parts)


@dataclass
class StockProgram:
    """Listing D.2's global variables, carried from one command to the next."""

    move_type: float = 0.0
    robax: tuple[float, ...] = (0.0,) * 6
    trans: tuple[float, ...] = (0.0,) * 3
    rot: tuple[float, ...] = (0.0,) * 4
    robconf: tuple[float, ...] = (0.0,) * 4

    def interpret(self, received: str) -> Instruction:
        """One pass of the server's loop, from SocketReceive to the move instruction."""
        text = received[:STOCK_MESSAGE_MAX]
        length = len(text)
        move_type = str_to_num(str_part(text, length, 1))
        if move_type is not None:
            self.move_type = move_type
        if self.move_type == 1:
            self._read_robax(str_part(text, 1, length - 1))
            return JointMove(self.robax)
        if self.move_type == 2:
            self._read_robax(str_part(text, 1, length - 1))
            pose = irb140.forward(self.robax)
            self.trans, self.rot = pose.position_mm, pose.quaternion
            self.robconf = tuple(float(c) for c in pose.config)
            return self._move_l()
        if self.move_type == 3:
            found1 = str_match(text, 1, "]")
            found2 = str_match(text, found1 + 1, "]")
            self.trans = str_to_array(str_part(text, 1, found1), 3) or self.trans
            self.rot = str_to_array(str_part(text, found1 + 1, found2 - found1), 4) or self.rot
            rest = str_part(text, found2 + 1, length - found2 - 1)
            self.robconf = str_to_array(rest, 4) or self.robconf
            return self._move_l()
        return Undefined(self.move_type)

    def _read_robax(self, text: str) -> None:
        self.robax = str_to_array(text, 6) or self.robax

    def _move_l(self) -> LinearMove:
        t, r, c = self.trans, self.rot, self.robconf
        return LinearMove((t[0], t[1], t[2]), (r[0], r[1], r[2], r[3]), (c[0], c[1], c[2], c[3]))


def configuration_of(robconf: tuple[float, float, float, float]) -> irb140.Config | None:
    """The confdata as integers, or None if a component is not one (no joint solution has it)."""
    if any(c != int(c) for c in robconf):
        return None
    return (int(robconf[0]), int(robconf[1]), int(robconf[2]), int(robconf[3]))


def conf_l_end(start: Joints, move: LinearMove) -> Joints:
    """Where a MoveL with ConfL\\On ends, or ProgramError as the controller stops it.

    The path reaches the solution nearest the start; with ConfL\\On the controller stops
    the program before moving when that solution's configuration is not the programmed one.
    """
    wanted = configuration_of(move.robconf)
    quaternion: Quat = move.quaternion
    try:
        end = irb140.inverse(move.position_mm, quaternion, seed=start)
    except (irb140.UnreachableError, ValueError) as exc:
        raise ProgramError(f"MoveL: position outside reach: {exc}") from exc
    reached = irb140.configuration(end)
    if reached != wanted:
        raise ProgramError(
            f"MoveL with ConfL\\On: the path from {start} reaches configuration {reached}, "
            f"the target has {move.robconf}: configuration error, program stopped"
        )
    return end
