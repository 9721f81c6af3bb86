"""The thesis's listings (tests/sim/galil/thesis/) and the edits the tests make to them.

Only the numeric labels are renamed and the lines a real DMC-21x3 refuses fixed, each with
its reason; the tests show the listings as printed failing where a DMC-21x3 fails them.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

HERE = Path(__file__).resolve().parent
LISTINGS = HERE / "thesis"
SHARED_LISTINGS = HERE.parents[2].parent / "shared" / "thesis"

Edit = tuple[str, str, str]
"""(pattern, replacement, why): one change to a listing, as a regular expression."""

RENAMES: list[Edit] = [
    # "#3" and "#4" are not labels: a label is # and a letter, then up to 6 letters or
    # digits; FlexCell's download refuses them, as does the controller (error 61).
    (r"#3\b", "#G2", "a label starts with a letter"),
    (r"#4\b", "#G3", "a label starts with a letter"),
]
GRIPPER_FIXES: list[Edit] = [
    # Galil's user manual (DMC-13X8, ch. 7 "Operands", the DMC language the DMC-21x3 speaks):
    # "Operands can be used in an expression and assigned to a programmable variable, but
    # they cannot be assigned a value. For example: _GNX=2 is invalid."
    (r"(?m)^_AL[A-D]=0\n", "", "an operand cannot be assigned a value"),
]
FIXTURE_FIXES: list[Edit] = [
    # `JP#FIXING` runs `BGA` again while A jogs: TC1 "21 Begin not valid while running"
    # (Galil's TC error list) stops the thread. The fix waits on a label of its own.
    (
        r"(?m)^JP#FIXING,_TEA<1000$",
        "#FIXWT;JP#FIXWT,_TEA<1000",
        "BG of a moving axis is error 21",
    ),
]


def listing(name: str, edits: Sequence[Edit] = ()) -> str:
    text = (LISTINGS / name).read_text(encoding="ascii")
    for pattern, replacement, why in edits:
        text, count = re.subn(pattern, replacement, text)
        assert count, f"{name}: nothing to change for {why!r}"
    return text
