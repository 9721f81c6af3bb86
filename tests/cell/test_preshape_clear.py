"""The fingers are preshaped up at the transfer height, and a preshape that did not reach
its configuration stops the grasp.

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
from cellkit import Cell, open_cell, plain_world, prompt_opened, state_is, wait_event
from fakes import FakeGripper, World
from test_supervisor_runs import run_to_complete, start_job, submit

from drivers.devices.interfaces import ContactReport, FingerConfig


class RecordingGripper(FakeGripper):
    """Notes the flange height of the preshape before each grasp; with `stall_at`, the
    rotation to that configuration stops short (its encoder then matches no
    configuration), as a finger blocked while turning leaves it."""

    def __init__(self, world: World, stall_at: FingerConfig | None = None) -> None:
        super().__init__(world)
        self.stall_at = stall_at
        self.last_preshape_z: float | None = None
        self.grasp_preshape_z: list[float] = []
        self.grasps = 0

    async def preshape(self, config: FingerConfig, opening_mm: float) -> None:
        self.last_preshape_z = self.world.flange[2]
        self.config = None if config is self.stall_at else config

    async def grasp(self, fingers: int) -> ContactReport:
        self.grasps += 1
        assert self.last_preshape_z is not None
        self.grasp_preshape_z.append(self.last_preshape_z)
        return await super().grasp(fingers)


async def cell_with(
    tmp_path: Path, stall_at: FingerConfig | None = None
) -> tuple[Cell, RecordingGripper]:
    world = plain_world()
    gripper = RecordingGripper(world, stall_at)
    return await open_cell(tmp_path, world, gripper), gripper


@pytest.fixture
async def recorded(tmp_path: Path) -> AsyncIterator[tuple[Cell, RecordingGripper]]:
    cell, gripper = await cell_with(tmp_path)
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


async def test_a_preshape_short_of_its_configuration_holds_before_the_grasp(
    tmp_path: Path,
) -> None:
    cell, gripper = await cell_with(tmp_path, FingerConfig.LONG)
    try:
        with cell.bus.subscribe() as sub:
            job_id = await start_job(cell)
            await submit(cell, job_id, sub)
            prompt = await wait_event(sub, prompt_opened(job_id), within_s=60)
            assert prompt.data["kind"] == "preshape_failed"
            assert "configuration 1" in prompt.data["text"]
            await wait_event(sub, state_is(job_id, "Held"))
        # The shaft (configuration 1) is the plain job's first part: nothing was grasped.
        assert gripper.grasps == 0
        steps = [s.name for s in cell.service.services.store.repo.list_steps(job_id)]
        assert "approach" not in steps and steps[-1] == "preshape"
    finally:
        await cell.service.close()
