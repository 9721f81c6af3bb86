"""The cell's own controller programs (drivers/galil/programs), run unmodified."""

from __future__ import annotations

from pathlib import Path

import pytest
from dmc_rig import Rig

from drivers.galil.io_map import FIXTURE, GRIPPER
from drivers.galil.program import load_program
from sim.galil.controller import DmcController
from sim.galil.kinematic_plant import Contact, KinematicPlant

PROGRAMS = Path(__file__).resolve().parents[3] / "drivers" / "galil" / "programs"
FINGER_TRAVEL = GRIPPER.axis("A").travel_counts
FINGER_SPEED = GRIPPER.axis("A").max_speed_counts
JAW_TRAVEL = FIXTURE.axis("A").travel_counts
JAW_SPEED = FIXTURE.axis("A").max_speed_counts
JAW_RAMP = 10_240_000
"""AC and DC of the jaws in fixture.dmc, counts/s^2."""


def _rig(wiring_name: str, start: dict[str, float], contacts: list[Contact]) -> Rig:
    wiring = GRIPPER if wiring_name == "gripper" else FIXTURE
    plant = KinematicPlant.for_controller(wiring, start=start, contacts=contacts)
    rig = Rig(plant, DmcController(plant, name=wiring_name))
    rig.controller.on_message = rig.capture
    program = load_program(PROGRAMS / f"{wiring_name}.dmc")
    assert rig.controller.download(list(program.lines)) == b":"
    return rig


def _run(rig: Rig, label: str, output: int, timeout_s: float) -> float:
    rig.ok(f"XQ #{label}")
    took = rig.run_until(lambda: rig.controller.output(output) == 1, timeout_s)
    rig.run_until(lambda: not rig.controller.thread_running(0), 0.1)
    assert rig.controller.error_code == 0, rig.ok("TC1")
    return took


def _gripper(contacts: list[Contact] | None = None) -> Rig:
    # Encoder frame of the cell's wiring (io_map): A counts down from its forward switch.
    start = {"A": -30000.0, "B": 40000.0, "C": 0.0, "D": 2000.0}
    rig = _rig("gripper", start, contacts or [])
    rig.ok("SB 5")
    took = _run(rig, "INIT", 1, 15.0)
    # B is furthest from home: 40000 counts at 8000 counts/s.
    assert took == pytest.approx(40000 / FINGER_SPEED, abs=0.2)
    return rig


def test_gripper_init_homes_zeroes_and_sets_output_1() -> None:
    rig = _gripper()
    assert rig.texts() == ["Initialisation Done"]
    assert rig.ok("TP") == " 0, 0, 0, 0"
    assert rig.controller.output(5) == 0
    # Each on the switch the thesis homes it to, where the plant's travel starts: braked
    # past it (v^2 / 2 DC: 40 counts for a finger, 400 for D), C already there.
    assert rig.plant.forward_limit("A") and not rig.plant.reverse_limit("A")
    assert all(rig.plant.reverse_limit(a) for a in "BCD")
    braked = [rig.plant.position(a) for a in "ABCD"]
    assert braked == pytest.approx([40.0, -40.0, 0.0, -400.0], abs=1.0)
    assert rig.ok("MG _MOA, _MOB, _MOC, _MOD") == " 1.0000 1.0000 1.0000 1.0000"


def test_gripper_start3_stops_each_finger_at_contact() -> None:
    contacts = [
        Contact("A", -30000.0, -1, input=1),
        Contact("B", 31000.0, 1, input=2),
        Contact("C", 29500.0, 1, input=3),
    ]
    rig = _gripper(contacts)
    took = _run(rig, "START3", 5, 12.0)
    # The last pad to touch (B), then the preload's SQZ counts at the same speed.
    assert took == pytest.approx((31000 + rig.number("SQZ")) / FINGER_SPEED, abs=0.2)
    assert rig.texts()[-1] == "GRASP DONE"
    for contact in contacts:
        assert rig.plant.position(contact.axis) == contact.position
        assert rig.number(f"@IN[{contact.input}]") == 0.0
    # Motors stay on to hold the part.
    assert rig.ok("MG _MOA, _MOB, _MOC") == " 0.0000 0.0000 0.0000"


def test_gripper_closing_on_air_never_reports_a_grasp() -> None:
    rig = _gripper()
    rig.ok("XQ #START3")
    rig.run(FINGER_TRAVEL / FINGER_SPEED + 3.0)
    assert rig.controller.output(5) == 0
    assert rig.controller.thread_running(0)
    # Every finger closed to the end of its course: A down to its reverse switch.
    assert rig.plant.reverse_limit("A") and rig.plant.forward_limit("B")
    assert rig.plant.forward_limit("C")
    assert rig.ok("MG _BGA, _BGB, _BGC") == " 0.0000 0.0000 0.0000"
    # The host gives up and releases.
    _run(rig, "MOEN", 6, 1.0)
    assert rig.texts()[-1] == "MOTORS OFF"


def test_gripper_start2_closes_the_turning_pair() -> None:
    contacts = [Contact("A", -20000.0, -1, input=1), Contact("B", 20500.0, 1, input=2)]
    rig = _gripper(contacts)
    _run(rig, "START2", 5, 10.0)
    assert rig.plant.position("A") == -20000.0
    assert rig.plant.position("B") == 20500.0
    assert rig.number("_TPC") == 0.0


@pytest.mark.parametrize(
    ("label", "target", "text"),
    [
        ("PRGRDIS", (-10000, 13000), "DISK PREGRASP READY"),
        ("PRGRDI2", (-16000, 13000), "DISK PREGRASP READY"),
        ("PRGRDI3", (-10000, 10000), "SHAFT PREGRASP READY"),
    ],
)
def test_gripper_fixed_pregrasps(label: str, target: tuple[int, int], text: str) -> None:
    rig = _gripper()
    took = _run(rig, label, 4, 12.0)
    assert took == pytest.approx(max(map(abs, target)) / FINGER_SPEED, abs=0.1)
    # A negative value takes the place of the leading space.
    assert rig.ok("TP AB") == f"{target[0]}, {target[1]}"
    assert rig.texts()[-1] == text


def test_gripper_full_course_takes_ten_seconds() -> None:
    # From home, the real #PREGRSP profile over the whole 145 mm course at 14.5 mm/s.
    rig = _rig("gripper", {"A": 0.0, "B": 0.0, "C": 0.0, "D": 0.0}, [])
    _run(rig, "INIT", 1, 1.0)
    rig.ok(f"POSA={-FINGER_TRAVEL};POSB={FINGER_TRAVEL};POSC={FINGER_TRAVEL};ROT=0")
    took = _run(rig, "PREGRSP", 4, 15.0)
    assert took == pytest.approx(FINGER_TRAVEL / FINGER_SPEED, rel=0.02)
    assert took == pytest.approx(10.0, rel=0.02)
    assert [rig.plant.position(a) for a in "ABC"] == [-FINGER_TRAVEL, FINGER_TRAVEL, FINGER_TRAVEL]


def test_gripper_general_pregrasp_from_host_variables() -> None:
    rig = _gripper()
    rig.ok("POSA=-3000;POSB=4000;POSC=5000;ROT=4500")
    _run(rig, "PREGRSP", 4, 10.0)
    assert rig.ok("TP") == "-3000, 4000, 5000, 4500"
    assert rig.texts()[-1] == "PREGRASP READY"


def test_gripper_pregrasp_leaves_a_finger_resting_on_its_home_switch() -> None:
    # Finger C stays home in the two-finger configuration; a target a count short of its
    # switch (beyond A's forward switch, below C's reverse one) must not begin a move the
    # controller refuses (error 22) and stop the label.
    rig = _rig("gripper", {"A": 0.0, "B": 0.0, "C": 0.0, "D": 0.0}, [])
    _run(rig, "INIT", 1, 1.0)
    assert rig.plant.forward_limit("A") and rig.plant.reverse_limit("C")
    rig.ok(f"POSA=1;POSB=4000;POSC=-1;ROT={GRIPPER.axis('D').travel_counts}")
    _run(rig, "PREGRSP", 4, 10.0)
    assert rig.ok("TP") == " 0, 4000, 0, 16000"


def _fixture() -> Rig:
    # Power-up: jaws 3 mm open (A counts down as they open), finger pairs 1 mm out.
    start = {"A": -30000.0, "B": 0.0, "C": 10000.0, "D": 10000.0}
    rig = _rig("fixture", start, [])
    rig.ok("OPEN=-400000;FING=80000;CLAMPTE=7000;ANGLE=9000")
    _run(rig, "INIT", 3, 10.0)
    assert rig.texts() == ["PREFIXING DONE!"]
    assert rig.ok("TP") == "-400000, 0, 80000, 80000"
    return rig


def test_fixture_full_jaw_travel_takes_two_and_a_half_seconds() -> None:
    # Jaws closed at home: #INIT's pre-open move to OPEN is then the whole 50 mm run.
    rig = _rig("fixture", {"A": 0.0, "B": 0.0, "C": 0.0, "D": 0.0}, [])
    rig.ok(f"OPEN={-JAW_TRAVEL};FING={JAW_TRAVEL};CLAMPTE=7000")
    took = _run(rig, "INIT", 3, 10.0)
    assert took == pytest.approx(2.5, rel=0.02)
    assert [rig.plant.position(a) for a in "ACD"] == [-JAW_TRAVEL, JAW_TRAVEL, JAW_TRAVEL]
    # Each at the switch at the far end of its run: A's reverse, C's and D's forward.
    assert rig.plant.reverse_limit("A") and rig.plant.forward_limit("C")


def test_fixture_init_homes_a_forward_and_c_d_reverse() -> None:
    rig = _fixture()
    # Zero is where each axis stopped after braking past its home switch: A past its
    # forward switch (home = jaws closed), C and D past their reverse switches.
    # Within the counts one 1 ms tick covers at speed: the switch is seen a tick late.
    braking = JAW_SPEED**2 / (2 * JAW_RAMP)
    tick = JAW_SPEED * 0.001
    assert rig.plant.position("A") == pytest.approx(-400000.0 + braking, abs=tick)
    assert rig.plant.position("C") == pytest.approx(80000.0 - braking, abs=tick)
    assert rig.plant.position("D") == pytest.approx(80000.0 - braking, abs=tick)
    assert rig.plant.position("B") == 0.0


def test_fixture_fixing_clamps_with_a_alone_by_position_error() -> None:
    # A 70 mm part: each jaw meets it 30 mm from its closed home (A closes toward +).
    rig = _fixture()
    rig.plant.contacts.append(Contact("A", -300000.0, 1))
    took = _run(rig, "FIXING", 1, 5.0)
    # Travel to the part (zero is where #INIT's homing braked past the switch; the ramp
    # costs half its duration), the error building up to CLAMPTE, then braking.
    distance = 400000 - JAW_SPEED**2 / (2 * JAW_RAMP) - 300000
    expected = distance / JAW_SPEED + JAW_SPEED / (2 * JAW_RAMP)
    expected += 7000 / JAW_SPEED + JAW_SPEED / JAW_RAMP
    assert took == pytest.approx(expected, abs=0.01)
    assert rig.texts()[-1] == "FIXING DONE!"
    assert rig.plant.position("A") == -300000.0
    assert [rig.number(f"_TP{a}") for a in "CD"] == [80000.0, 80000.0], "A clamps alone"
    # The servo keeps pushing: the clamping force is the position error.
    assert rig.number("@ABS[_TEA]") > 7000
    _run(rig, "RELEASE", 2, 5.0)
    assert rig.texts()[-1] == "ASSEMBLY RELEASED!"
    assert rig.controller.output(1) == 0
    assert rig.ok("TP") == "-400000, 0, 80000, 80000"


def test_fixture_fixing_without_a_part_never_reports_fixed() -> None:
    rig = _fixture()
    rig.ok("XQ #FIXING")
    rig.run(JAW_TRAVEL / JAW_SPEED + 1.0)
    assert rig.controller.output(1) == 0
    assert rig.plant.forward_limit("A")
    assert rig.controller.thread_running(0)


def test_fixture_jaws_against_their_home_stops_are_not_clamped() -> None:
    # Closing on nothing, the jaws brake past their home switch into the hard stop, and
    # the error left over can exceed CLAMPTE: jaws on their home switch hold no part.
    rig = _fixture()
    # CLAMPTE above the 200 counts a free jaw lags here (one 1 ms tick at speed), below
    # the 1953 counts of braking from speed.
    rig.plant.overtravel.update(A=0.0)
    rig.ok("CLAMPTE=1000")
    rig.ok("XQ #FIXING")
    rig.run(JAW_TRAVEL / JAW_SPEED + 1.0)
    assert rig.number("@ABS[_TEA]") > 1000
    assert rig.controller.output(1) == 0
    assert rig.controller.thread_running(0)


def test_fixture_rotate_turns_b() -> None:
    rig = _fixture()
    took = _run(rig, "ROTATE", 4, 5.0)
    assert took == pytest.approx(9000 / 36000 + 36000 / 360000, abs=0.02)
    assert rig.number("_TPB") == 9000.0
    assert rig.ok("TP ACD") == "-400000, 80000, 80000"
    rig.ok("XQ #EN")
    rig.run(0.01)
    assert rig.ok("MG _MOA, _MOB, _MOC, _MOD") == " 1.0000 1.0000 1.0000 1.0000"
