"""Trapezoidal profiles, jogging and limit switches, timed on the sim clock."""

from __future__ import annotations

import pytest
from dmc_rig import TRAVEL, Rig, make_rig

from drivers.galil.io_map import FIXTURE, GRIPPER
from sim.galil import errors
from sim.galil.controller import DmcController
from sim.galil.kinematic_plant import KinematicPlant


def _move_time(rig: Rig, axis: str) -> float:
    rig.ok(f"BG {axis}")
    return rig.run_until(lambda: not rig.controller.axes[axis].moving, 60.0)


@pytest.mark.parametrize("dt", [0.001, 1 / 240])
def test_finger_full_course_takes_ten_seconds(dt: float) -> None:
    finger = GRIPPER.axis("B")
    plant = KinematicPlant.for_controller(GRIPPER)
    rig = Rig(plant, DmcController(plant, name="gripper"))
    # The gripper program's profile: 8000 counts/s, AC 80000, DC 800000.
    rig.ok(f"SP ,{finger.max_speed_counts};AC ,80000;DC ,800000;PA ,{finger.travel_counts}")
    rig.ok("BG B")
    took = rig.run_until(lambda: not rig.controller.axes["B"].moving, 60.0, dt=dt)
    assert took == pytest.approx(10.0, rel=0.02)
    assert rig.plant.position("B") == finger.travel_counts


def test_fixture_jaw_full_travel_takes_two_and_a_half_seconds() -> None:
    jaw = FIXTURE.axis("A")
    plant = KinematicPlant.for_controller(FIXTURE)
    controller = DmcController(plant, name="fixture")
    rig = Rig(plant, controller)
    # Full travel in 2.5 s needs ramps much shorter than the 2.5 s at speed. The jaws home
    # closed at the forward switch and open toward negative counts.
    target = jaw.away_sign * jaw.travel_counts
    rig.ok(f"SP {jaw.max_speed_counts};AC 10240000;DC 10240000;PA {target}")
    assert _move_time(rig, "A") == pytest.approx(2.5, rel=0.02)
    assert rig.plant.position("A") == target == -500_000


def test_profile_accelerates_cruises_and_decelerates(rig: Rig) -> None:
    rig.ok("SP 10000;AC 100000;DC 50000;PR 5000;BG A")
    speeds: list[float] = []
    while rig.controller.axes["A"].moving:
        rig.step()
        speeds.append(rig.controller.axes["A"].velocity)
    assert max(speeds) == pytest.approx(10000.0)
    assert all(0 <= v <= 10000.0 for v in speeds)
    # 0.1 s to reach speed at AC, 0.2 s to stop at DC.
    assert speeds[49] == pytest.approx(5000.0, rel=0.03)
    assert speeds.index(max(speeds)) == pytest.approx(100, abs=2)
    total = 5000 / 10000 + (0.1 + 0.2) / 2
    assert len(speeds) * 0.001 == pytest.approx(total, abs=0.003)
    assert rig.number("_TPA") == 5000.0
    assert rig.number("_SCA") == 1.0


def test_short_move_never_reaches_speed(rig: Rig) -> None:
    rig.ok("SP 100000;AC 256000;DC 256000;PR 100;BG A")
    peak = 0.0
    while rig.controller.axes["A"].moving:
        rig.step()
        peak = max(peak, abs(rig.controller.axes["A"].velocity))
    # Triangular profile: peak = sqrt(AC * distance).
    assert peak == pytest.approx((256000 * 100) ** 0.5, rel=0.05)
    assert rig.number("_TPA") == 100.0


def test_negative_move(rig: Rig) -> None:
    rig.ok("SP 5000;PR -2000;BG A")
    assert rig.run_until(lambda: not rig.controller.axes["A"].moving, 2.0) == pytest.approx(
        2000 / 5000 + 5000 / 256000, abs=0.003
    )
    assert rig.number("_TPA") == -2000.0


def test_speed_change_during_a_move_takes_effect(rig: Rig) -> None:
    rig.ok("SP 1000;PR 5000;BG A")
    rig.run(0.5)
    rig.ok("SP 4000")
    rig.run(0.5)
    assert rig.controller.axes["A"].velocity == pytest.approx(4000.0)


def test_jog_runs_at_jg_speed_and_jg_changes_it_live(rig: Rig) -> None:
    rig.ok("JG ,-700;BG B")
    rig.run(1.0)
    assert rig.number("_TPB") == pytest.approx(-700.0 * (1.0 - 700 / 256000 / 2), abs=2.0)
    rig.ok("JG ,300")
    rig.run(0.5)
    assert rig.controller.axes["B"].velocity == pytest.approx(300.0)


def test_jg_refused_during_a_position_move(rig: Rig) -> None:
    rig.ok("PR 5000;BG A")
    assert rig.error("JG 100") == 13


def test_forward_limit_stops_a_jog_by_itself() -> None:
    rig = make_rig(start={"A": TRAVEL - 1000, "B": 0.0, "C": 0.0, "D": 0.0})
    rig.ok("DC 100000;JG 1000;BG A")
    took = rig.run_until(lambda: rig.number("_BGA") == 0.0, 5.0)
    assert took == pytest.approx(1.0, abs=0.02)
    assert rig.number("_LFA") == 0.0
    assert rig.number("_SCA") == 2.0
    # Braking from 1000 counts/s at DC: 5 counts past the switch.
    assert rig.plant.position("A") == pytest.approx(TRAVEL + 5.0, abs=1.5)
    assert rig.error("BG A") == errors.BEGIN_LIMIT_SWITCH
    assert rig.error("PR 10;BG A") == errors.BEGIN_LIMIT_SWITCH
    rig.ok("PR -500;BG A")
    rig.run_until(lambda: rig.number("_BGA") == 0.0, 5.0)
    assert rig.number("_LFA") == 1.0


def test_reverse_limit_stops_homing_and_dp_zeroes() -> None:
    rig = make_rig(start={"A": 3000.0, "B": 0.0, "C": 0.0, "D": 0.0})
    rig.ok("JG -1450;BG A")
    command = rig.controller.submit("AM A;DP 0")
    rig.run_until(lambda: command.done, 5.0)
    assert rig.number("_SCA") == 3.0
    assert rig.number("_LRA") == 0.0
    assert rig.number("_TPA") == 0.0
    assert rig.error("JG -10;BG A") == errors.BEGIN_LIMIT_SWITCH


def test_a_position_move_into_a_limit_stops_there() -> None:
    rig = make_rig(start={"A": TRAVEL - 100, "B": 0.0, "C": 0.0, "D": 0.0})
    rig.ok("PR 5000;BG A")
    rig.run_until(lambda: rig.number("_BGA") == 0.0, 5.0)
    assert rig.number("_SCA") == 2.0
    assert rig.plant.position("A") < TRAVEL + 150


def test_mo_during_motion_stops_the_profile(rig: Rig) -> None:
    rig.ok("JG 1000;BG A")
    rig.run(0.1)
    rig.ok("MO A")
    assert rig.number("_BGA") == 0.0
    assert rig.number("_SCA") == 30.0
    assert rig.number("_TEA") == 0.0


def test_unfitted_axis_shows_position_error_when_commanded() -> None:
    # A controller with B not fitted (the cell's two controllers use all four axes).
    plant = KinematicPlant(dict.fromkeys("ACD", 10_000.0))
    rig = Rig(plant, DmcController(plant, name="three-axis"))
    rig.ok("PR ,1000;BG B")
    rig.run(0.5)
    assert rig.number("_TPB") == 0.0
    assert rig.number("_TEB") == 1000.0


def test_tick_needs_positive_dt(rig: Rig) -> None:
    with pytest.raises(ValueError, match="positive finite dt"):
        rig.controller.tick(0.0)
    with pytest.raises(ValueError, match="positive finite dt"):
        rig.controller.tick(float("nan"))


def test_plant_axes_must_be_dmc_axes() -> None:
    with pytest.raises(ValueError, match="not DMC-21x3 axes"):
        DmcController(KinematicPlant({"X": 10.0}))
