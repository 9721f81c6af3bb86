"""The thesis's gripper program (Listing E.2) closing the emulated cell's own gripper on a part.

tests/sim/galil/test_thesis_programs.py runs every label of the listing on the cell's wiring
with kinematic contacts, and its #INIT and #PRGRDIS on this PyBullet gripper. Here #START2,
the thesis's two-finger grasp, closes the turning pair on the pin in its holder: A toward
negative counts, B toward positive ones, each stopped by its own pad.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
from simcell_helpers import GRIP_Z, gripper_counts, make_engine, tool_down
from test_grasp import _arm_to, _step_until
from test_pin_in_hand import FINGERTIP_DOWN_MM

from drivers.galil.io_map import FINGER_ROTATION_DEG
from drivers.galil.program import parse_program
from sim.galil.controller import DmcController
from sim.scenario import builtin_scenario

LISTING = Path(__file__).resolve().parent / "galil" / "thesis" / "gripper_E2.dmc"


def thesis_listing() -> str:
    """The listing with test_thesis_programs' edits: its numeric labels renamed (a label
    starts with a letter) and its `_ALx=0` lines dropped (an operand cannot be assigned)."""
    text = LISTING.read_text(encoding="ascii")
    text = re.sub(r"#3\b", "#G2", text)
    text = re.sub(r"#4\b", "#G3", text)
    return re.sub(r"(?m)^_AL[A-D]=0\n", "", text)


async def test_start2_closes_a_and_b_on_the_pin_until_both_pads_touch() -> None:
    e = make_engine(builtin_scenario("plain"))
    try:
        controller = DmcController(e.gripper, name="gripper")
        e.tickers.append(controller)
        # FlexCell's download: comments stripped, as GalilTools' download does.
        program = parse_program(thesis_listing(), "gripper_E2.dmc")
        assert controller.download(list(program.lines)) == b":"
        controller.execute("XQ #INIT")
        assert await _step_until(e, lambda: not controller.thread_running(0), 20.0)
        assert controller.output(1) == 1

        # The host turns the pair to face each other (configuration 3) and opens A and B
        # round the pin, each pad 7 mm from it.
        w = e.world
        open_mm = w.gripper_geometry.open_radius - (w.dims.pin.diameter / 2 + 7.0)
        preshape = (gripper_counts("A", open_mm), gripper_counts("B", open_mm))
        rotation = gripper_counts("D", FINGER_ROTATION_DEG[3])
        controller.execute("SH ABD;SP 8000,8000,,8000")
        controller.execute(f"PA {preshape[0]:.0f},{preshape[1]:.0f},,{rotation:.0f};BG ABD")
        pin = w.part_matrix("pin")
        top = pin[:3, 3] + pin[:3, 2] * w.dims.pin.length / 2 * np.sign(pin[2, 2])
        grip = top - np.array(
            [0.0, 0.0, FINGERTIP_DOWN_MM - w.gripper_geometry.fingertip_beyond_centre]
        )
        await _arm_to(e, grip + np.array([0.0, 0.0, GRIP_Z + 60.0]), tool_down(0.0))
        await e.run_for(11.0)  # the preshape at 14.5 mm/s
        await _arm_to(e, grip + np.array([0.0, 0.0, GRIP_Z]), tool_down(0.0))

        said: list[bytes] = []
        controller.on_message = lambda _, data: said.append(bytes(b & 0x7F for b in data))
        controller.execute("XQ #START2")
        assert await _step_until(e, lambda: not controller.thread_running(0), 10.0)
        texts = b"".join(said).decode("ascii")
        assert controller.error_code == 0, texts
        assert "A-STOPPED" in texts and "B-STOPPED" in texts and "GRASP DONE" in texts
        assert controller.output(5) == 1
        assert e.gripper.held_part == "pin"
        # A closed on toward negative counts, B toward positive ones; C was switched off.
        a, b = (float(v) for v in controller.execute("TP AB").decode().rstrip("\r\n:").split(","))
        assert a < preshape[0] and b > preshape[1]
        assert controller.execute("MG _MOC").strip(b"\r\n:") == b" 1.0000"
    finally:
        e.close()
