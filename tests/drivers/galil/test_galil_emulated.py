"""The device classes and the real controller programs in the DMC emulator (`sim.galil`).

The emulator interprets gripper.dmc / fixture.dmc against a kinematic plant; the host side
is exactly what the cell uses, reached by host and port.
"""

from __future__ import annotations

from collections.abc import AsyncIterator, Sequence

import pytest
from dmc_peer import FAST

from drivers.devices.galil_fixture import GalilFixture
from drivers.devices.galil_gripper import GalilGripper, GraspFailed
from drivers.devices.interfaces import FingerConfig
from drivers.devices.settings import FixtureSettings, GripperSettings
from drivers.galil.io_map import FIXTURE, GRIPPER
from sim.galil.kinematic_plant import Contact, KinematicPlant
from sim.galil.program import Program
from sim.galil.standalone import EmulatedGalil

PART_MM = 120.0
"""Where the part stops each finger, mm from home."""


def _counts(axis: str, units: float) -> float:
    """mm (degrees) from home in the encoder frame of the cell's wiring."""
    spec = GRIPPER.axis(axis)
    return spec.away_sign * units * spec.counts_per_unit


"""Counts at which each finger meets the part (a 54 mm part: 147 - 27 = 120 mm)."""


async def _emulator(plant: KinematicPlant) -> AsyncIterator[EmulatedGalil]:
    emulated = EmulatedGalil(plant)
    await emulated.start()
    yield emulated
    await emulated.close()


@pytest.fixture
async def gripper_with_part() -> AsyncIterator[GalilGripper]:
    contacts = [
        Contact(a, _counts(a, PART_MM), GRIPPER.axis(a).away_sign, n)
        for a, n in (("A", 1), ("B", 2), ("C", 3))
    ]
    start = {a: _counts(a, mm) for a, mm in (("A", 30.0), ("B", 50.0), ("C", 8.0), ("D", 20.0))}
    plant = KinematicPlant.for_controller(GRIPPER, start=start, contacts=contacts)
    async for emulated in _emulator(plant):
        device = GalilGripper(
            GripperSettings(port=emulated.port, client=FAST, timeout_margin_s=2.0)
        )
        await device.connect()
        yield device
        await device.close()


async def test_gripper_cycle_in_the_emulator(gripper_with_part: GalilGripper) -> None:
    gripper = gripper_with_part
    await gripper.initialise()
    state = await gripper.state()
    assert all(abs(p) < 1.0 for p in state.finger_positions_mm)
    assert not state.motors_on and state.tactile == (False, False, False)

    await gripper.preshape(FingerConfig.CIRCULAR, 65.0)
    state = await gripper.state()
    assert state.finger_positions_mm == pytest.approx((114.5, 114.5, 114.5), abs=0.05)
    assert state.config is FingerConfig.CIRCULAR

    report = await gripper.grasp(3)
    assert report.contacts == (True, True, True)
    assert report.finger_positions_mm == pytest.approx((120.0, 120.0, 120.0), abs=0.5)

    await gripper.release()
    assert not (await gripper.state()).motors_on


async def test_grasp_on_air_in_the_emulator() -> None:
    plant = KinematicPlant.for_controller(GRIPPER)
    async for emulated in _emulator(plant):
        settings = GripperSettings(
            port=emulated.port,
            client=FAST,
            timeout_margin_s=0.5,
            timeout_factor=1.0,
        )
        gripper = GalilGripper(settings)
        await gripper.connect()
        try:
            await gripper.initialise()
            await gripper.preshape(FingerConfig.SMALL, 100.0)
            with pytest.raises(GraspFailed) as caught:
                await gripper.grasp(2)
            # The turning pair, as the thesis's #START2 closes it.
            assert caught.value.without_contact == ("A", "B")
        finally:
            await gripper.close()


@pytest.fixture
async def fixture_on_part() -> AsyncIterator[tuple[GalilFixture, EmulatedGalil]]:
    # A 40 mm part between the jaws: each pair meets it 20 mm from home (closed).
    # The part stops the jaws 20 mm open (A homes closed at its forward switch).
    contacts = [Contact("A", -200_000, 1)]
    plant = KinematicPlant.for_controller(FIXTURE, contacts=contacts)
    async for emulated in _emulator(plant):
        fixture = GalilFixture(
            FixtureSettings(port=emulated.port, client=FAST, timeout_margin_s=2.0)
        )
        await fixture.connect()
        yield fixture, emulated
        await fixture.close()


async def test_fixture_cycle_in_the_emulator(
    fixture_on_part: tuple[GalilFixture, EmulatedGalil],
) -> None:
    fixture, _ = fixture_on_part
    await fixture.initialise()
    state = await fixture.state()
    assert state.jaw_positions_mm == pytest.approx((45.0, 8.0, 8.0), abs=0.01)
    assert not state.clamped
    await fixture.fix()
    state = await fixture.state()
    assert state.clamped
    assert state.jaw_positions_mm == pytest.approx((20.0, 8.0, 8.0), abs=0.01)
    await fixture.rotate(90.0)
    assert (await fixture.state()).rotation_deg == pytest.approx(90.0, abs=0.01)
    await fixture.release()
    state = await fixture.state()
    assert not state.clamped
    assert state.jaw_positions_mm == pytest.approx((45.0, 8.0, 8.0), abs=0.01)


def count_downloads(emulated: EmulatedGalil) -> list[int]:
    """Every program the controller stores from now on, as its line count."""
    stored: list[int] = []
    controller = emulated.controller
    download = controller.download

    def counted(lines: Sequence[str]) -> bytes:
        stored.append(len(lines))
        return download(lines)

    controller.download = counted  # type: ignore[method-assign]
    return stored


def power_cycle(emulated: EmulatedGalil) -> None:
    """What a power cycle leaves: the motors off (a clamp let go), the outputs low and no
    program in memory."""
    controller = emulated.controller
    for line in ("MO", *(f"CB {n}" for n in range(1, controller.output_count + 1))):
        assert controller.execute(line).endswith(b":"), line
    controller.program = Program.empty()


async def test_initialise_downloads_the_program_only_when_the_controller_lacks_it() -> None:
    plant = KinematicPlant.for_controller(GRIPPER)
    async for emulated in _emulator(plant):
        gripper = GalilGripper(GripperSettings(port=emulated.port, client=FAST))
        await gripper.connect()
        try:
            stored = count_downloads(emulated)
            await gripper.initialise()
            assert len(stored) == 1
            await gripper.initialise()  # the controller kept it: read back, not sent again
            assert len(stored) == 1
            power_cycle(emulated)
            await gripper.initialise()
            assert len(stored) == 2
            assert (await gripper.state()).finger_positions_mm == pytest.approx((0, 0, 0))
        finally:
            await gripper.close()


@pytest.mark.parametrize("lost_power", [False, True])
async def test_a_fixture_holding_the_assembly_is_readied_as_it_is(
    fixture_on_part: tuple[GalilFixture, EmulatedGalil], lost_power: bool
) -> None:
    fixture, emulated = fixture_on_part
    await fixture.initialise()
    await fixture.fix()
    stored = count_downloads(emulated)
    if lost_power:
        power_cycle(emulated)
        assert not (await fixture.state()).clamped
    await fixture.resume_holding()
    assert len(stored) == (1 if lost_power else 0)
    state = await fixture.state()
    assert state.clamped
    assert state.jaw_positions_mm == pytest.approx((20.0, 8.0, 8.0), abs=0.01)
    await fixture.rotate(90.0)  # the program's labels are there
    assert (await fixture.state()).rotation_deg == pytest.approx(90.0, abs=0.01)
