"""RAPID speeddata: the speed a move instruction gives the controller.

Only the two fields the IRB 140 uses without external axes: the TCP speed (mm/s) and the
tool's reorientation speed (deg/s). The server programs choose them per instruction: the
thesis's stock server (Listing D.2) runs MoveAbsJ at v1000 and MoveL at v500;
FlexCellServer.mod runs every motion at its `fcSpeed` ([500,500,5000,1000], v500).
"""

from __future__ import annotations

from dataclasses import dataclass

from drivers.rapid.protocol import ServerProgram


@dataclass(frozen=True)
class SpeedData:
    """The speeddata of a move instruction (TCP mm/s, reorientation deg/s)."""

    name: str
    tcp_mm_s: float
    orientation_deg_s: float


V500 = SpeedData("v500", 500.0, 500.0)
V1000 = SpeedData("v1000", 1000.0, 500.0)

FLEXCELL_SPEED = V500
"""FlexCellServer.mod's `fcSpeed`, the speed of all its motions (a test reads the .mod)."""
STOCK_JOINT_SPEED = V1000
"""Listing D.2's MoveAbsJ (type 1)."""
STOCK_LINEAR_SPEED = V500
"""Listing D.2's MoveL (types 2 and 3)."""


def instruction_speed(server: ServerProgram, linear: bool) -> SpeedData:
    """The speed data a server program runs a MoveL (`linear`) or a MoveAbsJ at."""
    if server == "stock":
        return STOCK_LINEAR_SPEED if linear else STOCK_JOINT_SPEED
    return FLEXCELL_SPEED
