"""The thesis's own Galil programs (Listings E.2 and E.3) on the emulated DMC-21x3.

Both listings are downloaded through FlexCell's own download (`drivers.galil.program`:
comments stripped, as GalilTools' download does, then `DL` over TCP to the emulator's
server), with only the numeric labels renamed and the lines a real DMC-21x3 refuses fixed,
each below with its reason. Every label then runs on a kinematic plant:

- gripper: the cell's own wiring (`KinematicPlant.for_controller(GRIPPER)`, from
  `drivers.galil.io_map`), which follows the listing: finger A homes at its forward limit
  and closes toward negative counts; B, C and D home at their reverse limits (#INIT's
  `IF (_LFA=1);BG A;ENDIF`, `IF (_LRB=1)...`); B and C close toward positive counts, D is
  jogged negative by #START3; the tactile pads of A, B and C are inputs 1, 2 and 3. Its
  #INIT and #PRGRDIS also run on the emulated cell's PyBullet gripper (below), its #START2
  in tests/sim/test_thesis_gripper.py;
- fixture: the cell's own wiring (`drivers.galil.io_map.FIXTURE`, which the emulated
  fixture and FlexCell's fixture.dmc follow): jaw A homes at its forward limit, C and D at
  their reverse limits (#INIT's `JG spd,,-spd,-spd`); A clamps toward its forward limit
  (#FIXING's `JGA=70000`); 50 mm runs at 10000 counts/mm. Hard stops 5 mm past the
  switches (`KinematicPlant.for_controller`): room to brake from the 70000 counts/s jog at
  the power-up DC of 256000 counts/s^2 (9570 counts).

Where the listings say nothing, the rigs assume (and say so here): where a part stops a
finger or a jaw (the contacts below), and that the fixture's jaw A has no tactile input
(#FIXING watches only its position error).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import pytest
from dmc_rig import Rig
from thesis_listing import (
    FIXTURE_FIXES,
    GRIPPER_FIXES,
    LISTINGS,
    RENAMES,
    SHARED_LISTINGS,
    listing,
)

from drivers.galil import program as dmc_program
from drivers.galil.client import GalilClient
from drivers.galil.io_map import FIXTURE, GRIPPER
from plans.layout import load_layout
from sim.engine import SimEngine
from sim.galil import errors
from sim.galil.controller import DmcController
from sim.galil.kinematic_plant import Contact, KinematicPlant
from sim.galil.motion import StopCode
from sim.galil.server import GalilServer
from sim.part_dims import load_part_dims
from sim.scenario import Scenario
from sim.settings import SimSettings

STEP = 0.002

GRIPPER_START = {"A": -40_000.0, "B": 30_000.0, "C": 30_000.0, "D": 6_000.0}
"""Power-up: every gripper axis between its switches (A counts down from home)."""
FIXTURE_START = {"A": -200_000.0, "B": 0.0, "C": 50_000.0, "D": 50_000.0}
"""Power-up: jaws 20 mm open, finger pairs 5 mm out, every axis off its switches."""
JOG_BRAKING = 70_000.0**2 / (2 * 256_000.0)
"""Counts #INIT's homing jog runs past a switch, braking at the power-up DC."""


def make_rig(plant: KinematicPlant) -> Rig:
    controller = DmcController(plant, name="thesis")
    rig = Rig(plant, controller)
    controller.on_message = rig.capture
    return rig


def gripper_rig() -> Rig:
    return make_rig(KinematicPlant.for_controller(GRIPPER, start=GRIPPER_START))


def fixture_rig() -> Rig:
    return make_rig(KinematicPlant.for_controller(FIXTURE, start=FIXTURE_START))


async def gripper_with_program() -> Rig:
    rig = gripper_rig()
    await download(rig, listing("gripper_E2.dmc", RENAMES + GRIPPER_FIXES), "gripper_E2.dmc")
    return rig


async def download(rig: Rig, text: str, name: str) -> None:
    await download_to(rig.controller, text, name)
    # The server took the program output while it ran; the rig reads it from here on.
    rig.controller.on_message = rig.capture


async def download_to(controller: DmcController, text: str, name: str) -> None:
    """FlexCell's download: strip and check the source, then `DL` it over TCP."""
    program = dmc_program.parse_program(text, name)
    server = GalilServer(controller)
    await server.start()
    try:
        async with GalilClient("127.0.0.1", server.port, name=name) as client:
            await dmc_program.download(client, program)
    finally:
        await server.close()
    assert controller.program.lines == program.lines


def run(rig: Rig, label: str, timeout_s: float = 60.0) -> list[str]:
    """`XQ #label` and step the sim clock until the thread ends; its messages."""
    rig.messages.clear()
    rig.ok(f"XQ #{label}")
    rig.run_until(lambda: not rig.controller.thread_running(0), timeout_s, dt=STEP)
    assert rig.ok("TC1") == "0", (label, rig.texts())
    return rig.texts()


def run_to_message(rig: Rig, label: str, message: str) -> None:
    rig.messages.clear()
    rig.ok(f"XQ #{label}")
    rig.run_until(lambda: message in rig.texts(), 60.0, dt=STEP)


def set_outputs(rig: Rig, count: int) -> None:
    """Outputs 1..count on, so that a label's clearing them shows."""
    for n in range(1, count + 1):
        rig.ok(f"SB {n}")


def outputs(rig: Rig, count: int) -> list[int]:
    return [rig.controller.output(n) for n in range(1, count + 1)]


def positions(rig: Rig, axes: str) -> list[float]:
    return [rig.number(f"_TP{a}") for a in axes]


def at(value: float, expected: float, tolerance: float = 1.0) -> bool:
    return abs(value - expected) <= tolerance


def test_the_copies_are_the_listings_verbatim() -> None:
    if not SHARED_LISTINGS.is_dir():
        pytest.skip(f"{SHARED_LISTINGS} is not here (a clean clone): nothing to compare")
    for name in ("gripper_E2.dmc", "fixture_E3.dmc"):
        assert (LISTINGS / name).read_bytes() == (SHARED_LISTINGS / name).read_bytes()


# --- what a real DMC-21x3 does with the listings as printed --------------------------------


async def test_numeric_labels_are_refused_by_the_download_and_the_controller() -> None:
    with pytest.raises(dmc_program.ProgramError, match="bad label '#3'"):
        dmc_program.parse_program(listing("gripper_E2.dmc"), "gripper_E2.dmc")
    rig = gripper_rig()
    assert rig.controller.download(["#G2", "#3", "EN"]) == b"?"
    assert rig.ok("TC1") == f"{errors.DUPLICATE_LABEL} Duplicate or bad label"


async def test_gripper_init_as_printed_stops_at_the_operand_assignment() -> None:
    rig = gripper_rig()
    await download(rig, listing("gripper_E2.dmc", RENAMES), "gripper_E2.dmc")
    rig.ok("XQ #INIT")
    rig.run(0.1, dt=STEP)
    assert not rig.controller.thread_running(0)
    assert rig.number("_ALA") == 1.0, "AL, the line before, armed the latches"
    assert rig.texts() == ["error 1 Unrecognized command at line 2 (_ALA=0)"]


async def test_fixture_fixing_as_printed_stops_at_its_second_bg() -> None:
    rig = fixture_rig()
    await download(rig, listing("fixture_E3.dmc"), "fixture_E3.dmc")
    run(rig, "INIT")
    rig.ok("XQ #FIXING")
    rig.run(0.1, dt=STEP)
    assert not rig.controller.thread_running(0)
    assert rig.texts()[-1] == "error 21 Begin not valid while running at line 24 (BGA)"


async def test_gripper_start3_right_after_init_drives_d_into_its_home_switch() -> None:
    # #INIT homes D at its reverse limit; #START3 jogs D negative: BG toward a tripped
    # switch is refused, and BG ABCD starts none of the four.
    rig = await gripper_with_program()
    run(rig, "INIT")
    rig.ok("XQ #START3")
    rig.run(0.1, dt=STEP)
    assert rig.texts()[-1].startswith("error 22 Begin not possible due to Limit Switch")
    assert rig.number("_BGA") == 0.0


# --- the gripper (Listing E.2) --------------------------------------------------------------


@pytest.fixture
async def gripper() -> Rig:
    return await gripper_with_program()


async def test_gripper_init_homes_every_finger_and_sets_output_1(gripper: Rig) -> None:
    set_outputs(gripper, 9)
    run_to_message(gripper, "INIT", "Initialisation Done")
    # Homed: A on its forward switch, B, C and D on their reverse switches, zeroed there;
    # in the cell's wiring every one is home, fully open (braked a little past the switch:
    # 8000^2 / 2 DC of 256000 is 125 counts, and the last servo sample).
    assert gripper.ok("MG _LFA, _LRB, _LRC, _LRD") == " 0.0000 0.0000 0.0000 0.0000"
    assert positions(gripper, "ABCD") == [0.0, 0.0, 0.0, 0.0]
    home = [gripper.plant.position(a) for a in "ABCD"]
    assert home == pytest.approx([125.0, -125.0, -125.0, -125.0], abs=5.0)
    gripper.run_until(lambda: not gripper.controller.thread_running(0), 5.0, dt=STEP)
    assert gripper.texts() == ["Initialisation Done", "Motors OFF", "END"]
    # The #CB loop cleared outputs 1-9; then SB 1 (output 1 is the host's "initialised").
    assert outputs(gripper, 9) == [1, 0, 0, 0, 0, 0, 0, 0, 0]
    assert gripper.ok("MG _MOA, _MOB, _MOC, _MOD") == " 1.0000 1.0000 1.0000 1.0000"
    assert gripper.number("_ALA") == 1.0, "the latches AL armed never fired: no pad closed"


@pytest.mark.parametrize(
    ("label", "message", "target"),
    [
        ("PRGRDIS", "DISK PREGRASP READY", (-10_000.0, 13_000.0)),
        ("PRGRDI2", "DISK PREGRASP READY", (-16_000.0, 13_000.0)),
        ("PRGRDI3", "SHAFT PREGRASP READY", (-10_000.0, 10_000.0)),
    ],
)
async def test_gripper_pregrasps_move_a_and_b_and_set_output_4(
    gripper: Rig, label: str, message: str, target: tuple[float, float]
) -> None:
    run(gripper, "INIT")
    assert run(gripper, label) == [message, "END"]
    assert positions(gripper, "AB") == list(target)
    assert positions(gripper, "CD") == [0.0, 0.0]
    assert gripper.ok("MG _LFA, _LRB") == " 1.0000 1.0000", "both fingers left their switches"
    assert outputs(gripper, 9) == [1, 0, 0, 1, 0, 0, 0, 0, 0]


def grasp(rig: Rig, fingers: dict[str, tuple[float, int, int]]) -> None:
    """Put a part in the hand: finger -> (counts from where it is, direction, pad input)."""
    for letter, (offset, direction, pad) in fingers.items():
        here = rig.plant.position(letter)
        rig.plant.contacts.append(Contact(letter, here + offset, direction, input=pad))


async def test_gripper_start2_closes_a_and_b_on_the_part_and_sets_output_5(gripper: Rig) -> None:
    run(gripper, "INIT")
    grasp(gripper, {"A": (-6_000.0, -1, 1), "B": (7_000.0, 1, 2)})
    texts = run(gripper, "START2")
    assert texts[-2:] == ["GRASP DONE", "END"]
    assert {"A-STOPPED", "B-STOPPED"} <= set(texts)
    a, b = positions(gripper, "AB")
    assert at(a, -6_000.0) and at(b, 7_000.0)
    # SB 6 after the first JP#EN is never reached: #START2 reports on output 5 only.
    assert outputs(gripper, 6) == [1, 0, 0, 0, 1, 0]
    # The fingers hold the part (servo on); C was turned off (MOC).
    assert gripper.ok("MG _MOA, _MOB, _MOC") == " 0.0000 0.0000 1.0000"
    assert gripper.ok("MG @IN[1], @IN[2]") == " 0.0000 0.0000"


async def test_gripper_start3_closes_three_fingers_and_sets_output_5() -> None:
    # #START3 needs D off its reverse switch (see above): the fingers are where power-up
    # left them, every one between its switches.
    rig = await gripper_with_program()
    grasp(rig, {"A": (-4_000.0, -1, 1), "B": (5_000.0, 1, 2), "C": (3_000.0, 1, 3)})
    texts = run(rig, "START3")
    assert texts[-2:] == ["GRASP DONE", "END"]
    assert {"A-STOPPED", "B-STOPPED", "C-STOPPED"} <= set(texts)
    a, b, c = positions(rig, "ABC")
    assert at(a, -4_000.0) and at(b, 5_000.0) and at(c, 3_000.0)
    assert outputs(rig, 6) == [0, 0, 0, 0, 1, 0]
    # D jogged negative until the loop's MOD turned it off, a few counts from its start.
    assert rig.ok("MG _MOA, _MOD") == " 0.0000 1.0000"
    assert -100.0 < rig.number("_TPD") <= 0.0


async def test_gripper_moen_and_en(gripper: Rig) -> None:
    run(gripper, "INIT")
    grasp(gripper, {"A": (-6_000.0, -1, 1), "B": (7_000.0, 1, 2)})
    run(gripper, "START2")
    assert run(gripper, "MOEN") == ["Motors OFF", "END"]
    assert gripper.ok("MG _MOA, _MOB, _MOC, _MOD") == " 1.0000 1.0000 1.0000 1.0000"
    assert run(gripper, "EN") == ["END"]


# --- the gripper listing on the emulated cell's own gripper (PyBullet) -----------------------


@pytest.fixture
def cell() -> Iterator[SimEngine]:
    engine = SimEngine(SimSettings(), load_layout(), load_part_dims(), Scenario(name="empty"), 1)
    yield engine
    engine.close()


async def step_until(engine: SimEngine, condition: Callable[[], bool], timeout_s: float) -> None:
    end = engine.now + timeout_s
    while not condition():
        assert engine.now < end, f"condition not met within {timeout_s} s of sim time"
        await engine.run_for(0.02)


async def test_gripper_listing_homes_and_pregrasps_the_cells_own_fingers(cell: SimEngine) -> None:
    # The fingers' joints read mm closed from fully open; their encoders follow the wiring.
    gripper = cell.gripper
    controller = DmcController(gripper, name="gripper")
    cell.tickers.append(controller)
    # The emulated cell powers up with the fingers part-closed; close each 10 mm more (A
    # counting down) and turn D 10 deg, so that every axis has its way home to go.
    power_up = [gripper.finger_mm(a) for a in "ABC"]
    specs = [GRIPPER.axis(a) for a in "ABCD"]
    counts = [spec.away_sign * round(10 * spec.counts_per_unit) for spec in specs]
    controller.execute("SH ABCD;SP 8000,8000,8000,8000;PR {},{},{},{};BG ABCD".format(*counts))
    await step_until(cell, lambda: not any(controller.axes[a].moving for a in "ABCD"), 5.0)
    await cell.run_for(0.5)
    closed = [gripper.finger_mm(a) for a in "ABC"]
    assert closed == pytest.approx([mm + 10.0 for mm in power_up], abs=0.1)
    await download_to(controller, listing("gripper_E2.dmc", RENAMES + GRIPPER_FIXES), "E2")

    said = Rig(KinematicPlant({}), controller)
    controller.on_message = said.capture
    controller.execute("XQ #INIT")
    await step_until(cell, lambda: "Initialisation Done" in said.texts(), 20.0)
    # Every finger fully open, stopped by the switch the listing homes it to (the first
    # PR moved the stop codes off "move done"): A forward, B, C and D reverse. The fingers
    # rest on their stops at home, a few hundredths of a mm either side of the switch point.
    assert [gripper.finger_mm(a) for a in "ABC"] == pytest.approx([0.0] * 3, abs=0.2)
    stops = [controller.axes[a].stop_code for a in "ABCD"]
    assert stops == [StopCode.FORWARD_LIMIT] + [StopCode.REVERSE_LIMIT] * 3
    home = [float(v) for v in controller.execute("TP").decode().rstrip("\r\n:").split(",")]
    assert home == pytest.approx([0.0] * 4, abs=0.2 * GRIPPER.axis("A").counts_per_unit)
    await step_until(cell, lambda: not controller.thread_running(0), 5.0)
    assert controller.error_code == 0
    assert controller.output(1) == 1

    controller.execute("XQ #PRGRDIS")
    await step_until(cell, lambda: not controller.thread_running(0), 10.0)
    assert controller.error_code == 0
    assert controller.output(4) == 1
    # PA -10000,13000: A 18.1 mm and B 23.6 mm closed, C still open (to within where each
    # finger rested when #INIT zeroed it).
    per_mm = GRIPPER.axis("A").counts_per_unit
    closed = [gripper.finger_mm(a) for a in "ABC"]
    assert closed == pytest.approx([10000 / per_mm, 13000 / per_mm, 0.0], abs=0.25)


# --- the fixture (Listing E.3) --------------------------------------------------------------


@pytest.fixture
async def fixture() -> Rig:
    rig = fixture_rig()
    await download(rig, listing("fixture_E3.dmc", FIXTURE_FIXES), "fixture_E3.dmc")
    return rig


async def test_fixture_init_homes_then_pre_opens_and_sets_output_3(fixture: Rig) -> None:
    set_outputs(fixture, 5)
    run_to_message(fixture, "INIT", "INITIALISATION DONE")
    # Homed: A on its forward switch (jaws closed), C and D on their reverse switches, each
    # a braking distance past it, zeroed there.
    assert fixture.ok("MG _LFA, _LRC, _LRD") == " 0.0000 0.0000 0.0000"
    assert positions(fixture, "ACD") == [0.0, 0.0, 0.0]
    assert at(fixture.plant.position("A"), JOG_BRAKING, 150.0)
    assert at(fixture.plant.position("C"), -JOG_BRAKING, 150.0)
    fixture.run_until(lambda: not fixture.controller.thread_running(0), 60.0, dt=STEP)
    assert fixture.texts() == ["INITIALISATION DONE", "PREFIXING DONE!"]
    assert positions(fixture, "ACD") == [-500_000.0, 80_000.0, 80_000.0]
    # The jaws 50 mm open, just short of their reverse switch by the homing's braking.
    assert fixture.ok("MG _LFA, _LRA, _LRC, _LFC") == " 1.0000 1.0000 1.0000 1.0000"
    assert at(fixture.plant.position("A"), -500_000.0 + JOG_BRAKING, 150.0)
    # #CB cleared outputs 1-5, then SB 3; #EN turned the motors off.
    assert outputs(fixture, 5) == [0, 0, 1, 0, 0]
    assert fixture.ok("MG _MOA, _MOC, _MOD") == " 1.0000 1.0000 1.0000"
    assert fixture.number("_TPB") == 0.0, "the listing never moves B, the rotation"


async def test_fixture_fixing_clamps_with_a_and_sets_output_1(fixture: Rig) -> None:
    run(fixture, "INIT")
    # The part stops the jaws 30 mm short of home (A closes toward its forward limit).
    part = fixture.plant.position("A") + 200_000.0
    fixture.plant.contacts.append(Contact("A", part, 1))
    assert run(fixture, "FIXING") == ["FIXING DONE!"]
    assert at(fixture.number("_TPA"), -300_000.0)
    assert positions(fixture, "CD") == [80_000.0, 80_000.0]
    assert outputs(fixture, 3) == [1, 0, 1]


async def test_fixture_fixing_on_nothing_closes_to_the_switch_and_waits(fixture: Rig) -> None:
    # No part: A jogs closed until its forward switch stops it, braking within the room
    # past the switch; the position error stays small, so the loop waits on `_TEA`.
    run(fixture, "INIT")
    fixture.messages.clear()
    fixture.ok("XQ #FIXING")
    fixture.run(500_000.0 / 70_000.0 + 2.0, dt=STEP)
    assert fixture.controller.thread_running(0)
    assert fixture.texts() == []
    assert fixture.ok("MG _LFA") == " 0.0000"
    assert at(fixture.number("_TPA"), 0.0, 150.0), "stopped where #INIT's homing did"
    assert fixture.number("@ABS[_TEA]") < 1000
    assert outputs(fixture, 3) == [0, 0, 1]


async def test_fixture_release_opens_every_jaw_and_sets_output_2(fixture: Rig) -> None:
    run(fixture, "INIT")
    fixture.plant.contacts.append(Contact("A", fixture.plant.position("A") + 200_000.0, 1))
    run(fixture, "FIXING")
    fixture.plant.contacts.clear()  # the arm takes the assembly
    assert run(fixture, "RELEASE") == ["ASSEMBLY RELEASED!"]
    # A opens 500000 counts from where it clamped: past its 50 mm run, so its reverse
    # switch stops it there (braking at the power-up DC from the power-up SP of 25000).
    assert fixture.ok("MG _LRA") == " 0.0000"
    braking = 25_000.0**2 / (2 * 256_000.0)
    assert at(fixture.plant.position("A"), -500_000.0 - braking, 150.0)
    assert positions(fixture, "CD") == [160_000.0, 160_000.0]
    assert fixture.ok("MG _LFC, _LFD") == " 1.0000 1.0000", "still inside their run"
    assert outputs(fixture, 3) == [1, 1, 1]
    assert fixture.ok("MG _MOA, _MOC, _MOD") == " 1.0000 1.0000 1.0000"


async def test_fixture_en_turns_the_motors_off(fixture: Rig) -> None:
    fixture.ok("SH ACD")
    assert run(fixture, "EN") == []
    assert fixture.ok("MG _MOA, _MOC, _MOD") == " 1.0000 1.0000 1.0000"
