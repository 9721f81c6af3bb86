"""The fingers are preshaped up at the transfer height, clear of everything in the cell.

Emulated cell, step_up seeds 9 and 10: the shaft lay beside the fixture's housing; turned
from configuration 2 to 1 at the pregrasp (fingertips 67 mm over the table, the housing
150 mm tall), finger C, 147 mm out at home, jammed against the housing at 47.6 deg while B
reached 0 deg. C's pad then read the housing as a contact, A and B alone held the shaft,
2.9 mm off the axis the supervisor assumed and turned 0.4 deg, and its tip missed the
clamped gear's bore by 3.3 mm.
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from pathlib import Path

import pytest
from cellkit import Cell, open_cell, plain_world
from fakes import FakeGripper, World
from test_supervisor_runs import run_to_complete

from drivers.devices.interfaces import ContactReport, FingerConfig


class RecordingGripper(FakeGripper):
    """Notes the flange height of the preshape before each grasp."""

    def __init__(self, world: World) -> None:
        super().__init__(world)
        self.last_preshape_z: float | None = None
        self.grasp_preshape_z: list[float] = []

    async def preshape(self, config: FingerConfig, opening_mm: float) -> None:
        self.last_preshape_z = self.world.flange[2]
        await super().preshape(config, opening_mm)

    async def grasp(self, fingers: int) -> ContactReport:
        assert self.last_preshape_z is not None
        self.grasp_preshape_z.append(self.last_preshape_z)
        return await super().grasp(fingers)


@pytest.fixture
async def recorded(tmp_path: Path) -> AsyncIterator[tuple[Cell, RecordingGripper]]:
    world = plain_world()
    gripper = RecordingGripper(world)
    cell = await open_cell(tmp_path, world, gripper)
    yield cell, gripper
    await cell.service.close()


async def test_every_grasp_is_preshaped_at_the_transfer_height(
    recorded: tuple[Cell, RecordingGripper],
) -> None:
    cell, gripper = recorded
    await run_to_complete(cell)
    # Every part of the plain job: shaft, two gears, pin, the assembly out of the fixture.
    assert len(gripper.grasp_preshape_z) == 5
    assert min(gripper.grasp_preshape_z) >= cell.world.layout.safe_height_mm - 1e-3
