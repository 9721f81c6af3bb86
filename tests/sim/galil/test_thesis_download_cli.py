"""The thesis's own programs, downloaded as an integrator would: `flexcell galil download`
to the emulated cell's two DMC-21x3s, then `XQ #INIT` from the same command.

Only the edits of `thesis_listing` (the numeric labels, and the lines a real DMC-21x3
refuses) are made. The cell runs in a thread of its own, as `flexcell sim` does; the test
awaits the output bit each `#INIT` sets and reads the emulated devices at that physics step.
"""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TypeVar

import pytest
from thesis_listing import FIXTURE_FIXES, GRIPPER_FIXES, RENAMES, listing
from typer.testing import CliRunner

from cell.cli import app
from drivers.galil.io_map import GRIPPER
from sim.cell import SimCell
from sim.galil.controller import DmcController
from sim.scenario import builtin_scenario
from sim.settings import PortSettings, SimSettings

pytestmark = [pytest.mark.slow(seconds=20), pytest.mark.timeout(300)]

T = TypeVar("T")


class CellThread:
    """The emulated cell on its own event loop, ports chosen by the system."""

    def __init__(self) -> None:
        ports = PortSettings(rapid=0, gripper=0, fixture=0, camera=0)
        self.cell = SimCell(SimSettings(speed="max", ports=ports), builtin_scenario("plain"), 3)
        self.loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self.loop.run_forever, daemon=True)

    def __enter__(self) -> CellThread:
        self._thread.start()
        self._run(self.cell.start(), 30.0)
        return self

    def __exit__(self, *_: object) -> None:
        self._run(self.cell.close(), 30.0)
        self.loop.call_soon_threadsafe(self.loop.stop)
        self._thread.join(5.0)

    def _run(self, coroutine: Any, timeout_s: float) -> Any:
        return asyncio.run_coroutine_threadsafe(coroutine, self.loop).result(timeout_s)

    def when(self, condition: Callable[[], bool], read: Callable[[], T], timeout_s: float) -> T:
        """`read()` at the first physics step after which `condition()` holds."""

        async def reading() -> T:
            await self.cell.engine.clock.until(condition)
            return read()

        result: T = self._run(reading(), timeout_s)
        return result


@pytest.fixture(scope="module")
def cell() -> Iterator[CellThread]:
    with CellThread() as running:
        yield running


def galil(port: int, *commands: str) -> str:
    result = CliRunner().invoke(app, ["galil", "--port", str(port), *commands])
    assert result.exit_code == 0, (commands, result.stdout, result.stderr)
    return result.stdout


def output_set(controller: DmcController, n: int) -> Callable[[], bool]:
    return lambda: controller.output(n) == 1


def reported(controller: DmcController, axes: str) -> list[float]:
    """`TP` as the controller answers it (its encoders, zeroed where `DP` defined them)."""
    plant = controller.plant
    return [controller.axes[a].reported(plant.position(a)) for a in axes]


def test_the_gripper_listing_initialises_the_emulated_gripper(
    cell: CellThread, tmp_path: Path
) -> None:
    source = tmp_path / "gripper_E2.dmc"
    source.write_text(listing("gripper_E2.dmc", RENAMES + GRIPPER_FIXES))
    port, controller = cell.cell.ports["gripper"], cell.cell.gripper_controller
    plant = cell.cell.engine.gripper
    assert "labels #INIT" in galil(port, "download", str(source))
    # At power-up the fingers stand where they were left; the DMC counts from there.
    before = cell.when(lambda: True, lambda: [plant.finger_mm(a) for a in "ABC"], 30.0)
    assert max(before) > 5.0, before
    galil(port, "XQ #INIT")
    finger_mm, counts = cell.when(
        output_set(controller, 1),
        lambda: ([plant.finger_mm(a) for a in "ABC"], reported(controller, "ABCD")),
        timeout_s=60.0,
    )
    # Every finger fully open, stopped at its home switch and zeroed there (settling by
    # less than 0.1 mm between the listing's DP and its SB 1).
    assert finger_mm == pytest.approx([0.0, 0.0, 0.0], abs=0.2), (before, finger_mm)
    assert counts == pytest.approx([0.0] * 4, abs=0.1 * GRIPPER.axis("A").counts_per_unit)


def test_the_fixture_listing_initialises_the_emulated_fixture(
    cell: CellThread, tmp_path: Path
) -> None:
    source = tmp_path / "fixture_E3.dmc"
    source.write_text(listing("fixture_E3.dmc", FIXTURE_FIXES))
    port, controller = cell.cell.ports["fixture"], cell.cell.fixture_controller
    plant = cell.cell.engine.fixture
    assert "labels #INIT" in galil(port, "download", str(source))
    galil(port, "XQ #INIT")
    # Homed (A at its forward switch, jaws closed; C and D at their reverse ones), zeroed,
    # then the jaws 500000 counts (50 mm) open and C and D 80000 on, as the listing says.
    (a, c, d), jaws_mm = cell.when(
        output_set(controller, 3),
        lambda: (reported(controller, "ACD"), plant.jaw_mm()),
        timeout_s=120.0,
    )
    assert (a, c, d) == pytest.approx((-500_000, 80_000, 80_000), abs=12_000)
    assert jaws_mm == pytest.approx(50.0, abs=1.2)
