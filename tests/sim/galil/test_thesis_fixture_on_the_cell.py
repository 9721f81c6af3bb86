"""The thesis's fixture program (Listing E.3) on the PyBullet fixture behind the emulated DMC.

The listing is stripped as FlexCell's download strips it (comments off, as GalilTools'
download does), with the one line a real DMC-21x3 refuses fixed (see
test_thesis_programs.py, which also runs it over TCP on a kinematic plant of the same
wiring). Here it drives the cell's own emulated fixture: the jaws home closed
at A's forward switch, C and D at their reverse switches, and the jaws close on a real
shaft's base until the position error stops them.
"""

from __future__ import annotations

from simcell_helpers import make_engine
from thesis_listing import FIXTURE_FIXES, listing

from drivers.galil import program as dmc_program
from sim.engine import SimEngine
from sim.galil.controller import DmcController
from sim.scenario import DeviceStart, Scenario

POWER_UP = Scenario(name="empty", devices=DeviceStart(jaws_mm=20.0, fixture_fingers_mm=(5.0, 5.0)))
"""Every fixture axis off its switches: the listing's #INIT jogs each toward its home
switch and cannot begin on it (error 22)."""


def tp(controller: DmcController, axis: str) -> float:
    """`_TP`: the position the program sees (counts from where `DP` zeroed it)."""
    return float(controller.execute(f"MG _TP{axis}").decode("ascii").rstrip(":\r\n"))


async def run_label(engine: SimEngine, controller: DmcController, label: str, sim_s: float) -> None:
    controller.execute(f"XQ #{label}")
    end = engine.now + sim_s
    while controller.thread_running(0) and engine.now < end:
        await engine.run_for(0.05)
    assert not controller.thread_running(0), f"#{label} still running after {sim_s} s"
    assert controller.error_code == 0


async def test_the_thesis_program_homes_clamps_and_releases_the_emulated_fixture() -> None:
    engine = make_engine(POWER_UP)
    try:
        controller = DmcController(engine.fixture, name="fixture")
        engine.tickers.append(controller)
        messages: list[str] = []
        controller.on_message = lambda _, data: messages.append(
            bytes(b & 0x7F for b in data).decode("ascii").strip()
        )
        text = listing("fixture_E3.dmc", FIXTURE_FIXES)
        program = dmc_program.parse_program(text, "fixture_E3.dmc")
        assert controller.download(list(program.lines)) == b":"
        fixture = engine.fixture

        # #INIT: A jogged closed onto its forward switch, C and D onto their reverse ones,
        # zeroed there; then the jaws the full 500000 counts (50 mm) open, C and D on 8 mm.
        await run_label(engine, controller, "INIT", 40.0)
        assert messages == ["INITIALISATION DONE", "PREFIXING DONE!"]
        assert controller.output(3) == 1
        assert [tp(controller, a) for a in "ACD"] == [-500_000.0, 80_000.0, 80_000.0]
        # Zero is where the 70000 counts/s jog braked past A's switch (0.96 mm at the
        # power-up DC), within the 2 mm before the hard stop: the jaws end 49 mm open.
        assert 48.9 < fixture.jaw_mm() < 49.2
        assert not fixture.forward_limit("A") and not fixture.reverse_limit("A")

        # #FIXING on the shaft's 40 mm base: A alone closes until the error reaches 1000.
        w = engine.world
        fx, fy, fz = engine.layout.fixture.position_mm
        plate = fz - w.fixture_geometry.jaw_height
        w.add_part("shaft", "shaft", (fx, fy, plate + 0.1), (1.0, 0.0, 0.0, 0.0))
        await engine.run_for(0.3)
        messages.clear()
        controller.execute("XQ #FIXING")
        clamped_on_done: list[str | None] = []
        while controller.thread_running(0) and engine.now < 60.0:
            await engine.run_for(1 / 240)
            if controller.output(1) == 1 and not clamped_on_done:
                clamped_on_done.append(fixture.clamped_part)
        assert messages == ["FIXING DONE!"]
        assert clamped_on_done == ["shaft"], "clamped when the program reported it"
        meets = w.dims.shaft.base_diameter / 2 - w.fixture_geometry.closed_half_gap
        assert abs(fixture.jaw_mm() - meets) < 0.3
        # The listing's #EN turns the motors off: the limp jaws let the part go.
        assert controller.axes["A"].servo_on is False
        await engine.run_for(0.1)
        assert fixture.clamped_part is None

        # #RELEASE opens A 500000 counts from where it clamped: past its 50 mm run, so its
        # reverse switch stops it; C and D move on to 16 mm.
        messages.clear()
        await run_label(engine, controller, "RELEASE", 40.0)
        assert messages == ["ASSEMBLY RELEASED!"]
        assert fixture.reverse_limit("A")
        assert [tp(controller, a) for a in "CD"] == [160_000.0, 160_000.0]
        assert [controller.output(n) for n in (1, 2, 3)] == [1, 1, 1]
    finally:
        engine.close()
