"""GalilGripper and GalilFixture against a peer standing in for the controller programs."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import pytest
from dmc_peer import FAST, FakeDmc, Hook

from drivers.devices.galil_fixture import GalilFixture
from drivers.devices.galil_gripper import GalilGripper, GraspFailed
from drivers.devices.interfaces import FingerConfig, Fixture, Gripper
from drivers.devices.settings import FixtureSettings, GripperSettings
from drivers.galil.errors import GalilWaitTimeout
from drivers.galil.io_map import GRIPPER

HOME_RADIUS_MM = 147.0


def _counts(axis: str, mm: float) -> int:
    """The programs' encoder counts for a finger `mm` from home (A counts down)."""
    spec = GRIPPER.axis(axis)
    return round(spec.away_sign * mm * spec.counts_per_unit)


def _gripper_hooks(dmc: FakeDmc, part_mm: float | None) -> None:
    async def init(d: FakeDmc) -> None:
        d.outputs.update(dict.fromkeys(range(1, 9), 0))
        d.positions.update(A=0, B=0, C=0, D=0)
        await d.message("Initialisation Done")
        d.outputs[1] = 1
        d.motor_off.update(dict.fromkeys("ABCD", True))

    async def pregrasp(d: FakeDmc) -> None:
        d.outputs[4] = 0
        for axis, name in zip("ABCD", ("POSA", "POSB", "POSC", "ROT"), strict=True):
            d.positions[axis] = round(d.variables[name])
            d.motor_off[axis] = False
        await d.message("PREGRASP READY")
        d.outputs[4] = 1

    def grasp(fingers: str, inputs: tuple[int, ...]) -> Hook:
        async def run(d: FakeDmc) -> None:
            d.outputs[5] = 0
            size = part_mm
            if size is None:
                for axis in fingers:
                    # Closed on air, waiting for contact forever.
                    d.positions[axis] = _counts(axis, GRIPPER.axis(axis).travel)
                await asyncio.Event().wait()
                return
            for axis, n in zip(fingers, inputs, strict=True):
                d.positions[axis] = _counts(axis, HOME_RADIUS_MM - size / 2)
                d.inputs[n] = 0
            await d.message("GRASP DONE")
            d.outputs[5] = 1

        return run

    async def moen(d: FakeDmc) -> None:
        d.outputs[6] = 0
        d.motor_off.update(dict.fromkeys("ABCD", True))
        d.inputs.clear()
        await d.message("MOTORS OFF")
        d.outputs[6] = 1

    dmc.hooks.update(
        {
            "#INIT": init,
            "#PREGRSP": pregrasp,
            "#START2": grasp("AB", (1, 2)),
            "#START3": grasp("ABC", (1, 2, 3)),
            "#MOEN": moen,
        }
    )


@pytest.fixture
async def gripper(peer: FakeDmc) -> AsyncIterator[GalilGripper]:
    _gripper_hooks(peer, part_mm=45.0)
    device = GalilGripper(GripperSettings(port=peer.port, client=FAST, timeout_margin_s=1.0))
    await device.connect()
    yield device
    await device.close()


async def test_gripper_is_a_gripper(gripper: GalilGripper) -> None:
    assert isinstance(gripper, Gripper)
    assert gripper.connected and gripper.name == "gripper"


async def test_initialise_halts_downloads_and_runs_init(
    gripper: GalilGripper, peer: FakeDmc
) -> None:
    await gripper.initialise()
    assert "#PREGRSP" in peer.program and "'" not in peer.program
    sent = peer.received
    assert sent.index("HX") < sent.index("DL") < sent.index("XQ #INIT")
    assert peer.outputs[1] == 1


# 551.7 counts/mm (A counting down from its forward switch), 177.8 counts/deg: 65 mm between
# the pads is 114.5 mm from home, 80 mm is 107 mm, 24.5 mm is 134.75 mm; 60 deg, 90 deg.
# Two fingers (configuration 3) close the turning pair A and B; C stays home.
@pytest.mark.parametrize(
    ("config", "opening", "expected"),
    [
        (FingerConfig.CIRCULAR, 65.0, {"POSA": -63172, "POSB": 63172, "POSC": 63172, "ROT": 10667}),
        (FingerConfig.LONG, 80.0, {"POSA": -59034, "POSB": 59034, "POSC": 59034, "ROT": 0}),
        (FingerConfig.SMALL, 24.5, {"POSA": -74345, "POSB": 74345, "POSC": 0, "ROT": 16000}),
    ],
)
async def test_preshape_sets_host_variables_from_opening(
    gripper: GalilGripper,
    peer: FakeDmc,
    config: FingerConfig,
    opening: float,
    expected: dict[str, int],
) -> None:
    await gripper.preshape(config, opening)
    assert {k: round(peer.variables[k]) for k in expected} == expected
    assert "XQ #PREGRSP" in peer.received
    state = await gripper.state()
    assert state.config is config
    assert state.motors_on


async def test_preshape_outside_the_course_sends_nothing(
    gripper: GalilGripper, peer: FakeDmc
) -> None:
    before = len(peer.received)
    for opening in (300.0, 2.0, -1.0):
        with pytest.raises(ValueError, match="outside the gripper's 4-294 mm"):
            await gripper.preshape(FingerConfig.CIRCULAR, opening)
    assert len(peer.received) == before


async def test_grasp_reports_contacts_and_positions(gripper: GalilGripper, peer: FakeDmc) -> None:
    await gripper.preshape(FingerConfig.CIRCULAR, 65.0)
    report = await gripper.grasp(3)
    assert report.fingers == 3 and report.contacts == (True, True, True) and report.holding
    # To the nearest count (1/551.7 mm).
    assert report.finger_positions_mm == pytest.approx((124.5, 124.5, 124.5), abs=0.002)
    assert peer.outputs[5] == 1
    state = await gripper.state()
    assert state.tactile == (True, True, True)


async def test_two_finger_grasp_uses_a_and_b(gripper: GalilGripper, peer: FakeDmc) -> None:
    await gripper.preshape(FingerConfig.SMALL, 65.0)
    report = await gripper.grasp(2)
    assert report.contacts == (True, True) and len(report.finger_positions_mm) == 2
    assert report.finger_positions_mm == pytest.approx((124.5, 124.5), abs=0.01)
    assert "XQ #START2" in peer.received
    assert peer.inputs.get(3, 1) == 1


async def test_grasp_on_air_stops_and_names_fingers(peer: FakeDmc) -> None:
    _gripper_hooks(peer, part_mm=None)
    settings = GripperSettings(port=peer.port, client=FAST, timeout_margin_s=0.2)
    device = GalilGripper(settings)
    await device.connect()
    try:
        peer.positions.update({a: _counts(a, 144.0) for a in "ABC"})
        with pytest.raises(GraspFailed) as caught:
            await device.grasp(3)
        assert caught.value.without_contact == ("A", "B", "C")
        assert "no contact on A, B, C" in str(caught.value)
        assert peer.received.index("XQ #START3") < peer.received.index("HX")
        assert "ST" in peer.received[peer.received.index("HX") :]
        assert not peer.running
    finally:
        await device.close()


async def test_grasp_rejects_finger_counts(gripper: GalilGripper) -> None:
    with pytest.raises(ValueError, match="2 or 3 fingers"):
        await gripper.grasp(1)


async def test_release_and_stop(gripper: GalilGripper, peer: FakeDmc) -> None:
    await gripper.preshape(FingerConfig.CIRCULAR, 65.0)
    await gripper.grasp(3)
    await gripper.release()
    assert peer.outputs[6] == 1
    assert not (await gripper.state()).motors_on
    await gripper.stop()
    assert peer.received[-2:] == ["ST", "AB"]


async def test_pregrasp_timeout_halts_the_program(peer: FakeDmc) -> None:
    async def stuck(d: FakeDmc) -> None:
        await asyncio.Event().wait()

    peer.hooks["#PREGRSP"] = stuck
    device = GalilGripper(GripperSettings(port=peer.port, client=FAST, timeout_margin_s=0.1))
    await device.connect()
    try:
        # At the preshape already (114.5 mm, 60 deg): no travel, margin only.
        peer.positions.update({a: _counts(a, 114.5) for a in "ABC"}, D=10667)
        with pytest.raises(GalilWaitTimeout, match="output 4 to read 1 while running #PREGRSP"):
            await device.preshape(FingerConfig.CIRCULAR, 65.0)
        assert "HX" in peer.received and not peer.running
    finally:
        await device.close()


# -- fixture ----------------------------------------------------------------------------


def _fixture_hooks(dmc: FakeDmc) -> None:
    async def init(d: FakeDmc) -> None:
        for n in (1, 2, 3, 4):
            d.outputs[n] = 0
        fingers = round(d.variables["FING"])
        d.positions.update(A=round(d.variables["OPEN"]), B=0, C=fingers, D=fingers)
        await d.message("PREFIXING DONE!")
        d.outputs[3] = 1

    async def fixing(d: FakeDmc) -> None:
        d.outputs[1] = d.outputs[2] = 0
        # The jaws stop 20 mm open (A counts down as they open), pushing on closed.
        d.positions.update(A=-200000)
        d.errors.update(A=round(d.variables["CLAMPTE"]) + 50)
        await d.message("FIXING DONE!")
        d.outputs[1] = 1

    async def release(d: FakeDmc) -> None:
        d.outputs[1] = d.outputs[2] = 0
        d.positions.update(A=round(d.variables["OPEN"]))
        d.errors.update(A=0)
        await d.message("ASSEMBLY RELEASED!")
        d.outputs[2] = 1

    async def rotate(d: FakeDmc) -> None:
        d.outputs[4] = 0
        d.positions["B"] = round(d.variables["ANGLE"])
        await d.message("ROTATE DONE")
        d.outputs[4] = 1

    dmc.hooks.update({"#INIT": init, "#FIXING": fixing, "#RELEASE": release, "#ROTATE": rotate})


@pytest.fixture
async def fixture_peer() -> AsyncIterator[FakeDmc]:
    dmc = FakeDmc(axes="ABCD")
    _fixture_hooks(dmc)
    await dmc.start()
    yield dmc
    await dmc.stop()


@pytest.fixture
async def fixture(fixture_peer: FakeDmc) -> AsyncIterator[GalilFixture]:
    settings = FixtureSettings(port=fixture_peer.port, client=FAST, timeout_margin_s=1.0)
    device = GalilFixture(settings)
    await device.connect()
    yield device
    await device.close()


async def test_fixture_cycle(fixture: GalilFixture, fixture_peer: FakeDmc) -> None:
    assert isinstance(fixture, Fixture)
    await fixture.initialise()
    assert "#FIXING" in fixture_peer.program
    # The jaws open toward negative counts (A homes at its forward switch), 10000 counts/mm.
    assert fixture_peer.variables == {"OPEN": -450000.0, "FING": 80000.0, "CLAMPTE": 7000.0}
    state = await fixture.state()
    assert state.jaw_positions_mm == (45.0, 8.0, 8.0) and not state.clamped
    await fixture.fix()
    state = await fixture.state()
    assert state.jaw_positions_mm == (20.0, 8.0, 8.0) and state.clamped
    await fixture.rotate(90.0)
    assert fixture_peer.variables["ANGLE"] == 9000.0
    assert (await fixture.state()).rotation_deg == 90.0
    await fixture.release()
    state = await fixture.state()
    assert not state.clamped and state.jaw_positions_mm == (45.0, 8.0, 8.0)
    await fixture.stop()
    assert fixture_peer.received[-2:] == ["ST", "AB"]


@pytest.mark.parametrize("degrees", [-0.1, 210.5, 400.0])
async def test_rotation_outside_range_sends_nothing(
    fixture: GalilFixture, fixture_peer: FakeDmc, degrees: float
) -> None:
    before = len(fixture_peer.received)
    with pytest.raises(ValueError, match=r"outside 0\.\.210 deg"):
        await fixture.rotate(degrees)
    assert len(fixture_peer.received) == before


def test_fixture_settings_are_checked() -> None:
    with pytest.raises(ValueError, match="beyond the jaw run"):
        GalilFixture(FixtureSettings(preopen_mm=60.0))


async def test_stuck_program_with_every_pad_touching_is_not_a_missed_grasp(
    peer: FakeDmc,
) -> None:
    async def stuck(d: FakeDmc) -> None:
        d.inputs.update({1: 0, 2: 0})
        await asyncio.Event().wait()

    peer.hooks["#START2"] = stuck
    device = GalilGripper(GripperSettings(port=peer.port, client=FAST, timeout_margin_s=0.1))
    await device.connect()
    try:
        peer.positions.update({a: _counts(a, GRIPPER.axis(a).travel) for a in "AB"})
        with pytest.raises(GalilWaitTimeout, match="#START2"):
            await device.grasp(2)
    finally:
        await device.close()
