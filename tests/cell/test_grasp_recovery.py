"""A grasp that leaves a pad without contact: close again, or retry a different grasp.

Plain seeds 13 and 14 of the emulated cell: closing on the lying shaft, finger C touched it
first and alone (1.2-2.0 N for one step), so the closing program stopped C; finger B, on
the same closing line, went on and pushed the shaft off C before A arrived. A and B then
held it and C waited 0.3-0.5 mm short of it until the grasp timed out. Letting go and
repeating the same grasp from a fresh detection failed the same way.
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from pathlib import Path

import pytest
from cellkit import Cell, open_cell, plain_world
from fakes import FakeGripper, World
from test_supervisor_runs import run_to_complete

from drivers.devices.galil_gripper import GraspFailed
from drivers.devices.interfaces import ContactReport, GripperState


class SlidOffPad(FakeGripper):
    """The shaft's first closing ends with A and B touching and C without contact at
    `c_stopped_mm` (short of the 145 mm course: stopped on a touch that did not last; at
    the course end: it closed past the part). Later closings touch on every pad."""

    def __init__(self, world: World, c_stopped_mm: float) -> None:
        super().__init__(world)
        self.c_stopped_mm = c_stopped_mm
        self.closings = 0
        self.partial: GripperState | None = None

    async def grasp(self, fingers: int) -> ContactReport:
        self.closings += 1
        if self.closings == 1:
            positions = (138.9, 138.9, self.c_stopped_mm)
            self.partial = GripperState(positions, self.config, (True, True, False), True)
            raise GraspFailed("gripper", fingers, ("C",))
        self.partial = None
        return await super().grasp(fingers)

    async def state(self) -> GripperState:
        return self.partial if self.partial is not None else await super().state()

    async def release(self) -> None:
        self.partial = None
        await super().release()


async def cell_with(tmp_path: Path, c_stopped_mm: float) -> tuple[Cell, SlidOffPad]:
    world = plain_world()
    gripper = SlidOffPad(world, c_stopped_mm)
    return await open_cell(tmp_path, world, gripper), gripper


@pytest.fixture
async def slid_off(tmp_path: Path) -> AsyncIterator[tuple[Cell, SlidOffPad]]:
    cell, gripper = await cell_with(tmp_path, 138.5)
    yield cell, gripper
    await cell.service.close()


async def test_a_pad_left_short_of_the_part_closes_again_without_letting_go(
    slid_off: tuple[Cell, SlidOffPad],
) -> None:
    cell, gripper = slid_off
    job_id = await run_to_complete(cell)
    steps = [
        s for s in cell.service.services.store.repo.list_steps(job_id) if s.operation == "fix_shaft"
    ]
    names = [s.name for s in steps]
    assert "grasp_retreat" not in names
    assert names.count("grasp") == 1 and names.count("grasp_plan") == 1
    grasp = next(s for s in steps if s.name == "grasp")
    assert grasp.outputs["holding"] is True
    assert grasp.outputs["closings"] == 2
    assert grasp.outputs["contacts"] == [True, True, True]
    assert gripper.closings == 6  # two on the shaft, one on each other part


async def test_a_pad_at_the_end_of_its_course_is_not_closed_again(tmp_path: Path) -> None:
    # C closed past the part (nothing there for it): closing again would change nothing;
    # the supervisor lets go and grasps from a fresh detection, another way round.
    cell, gripper = await cell_with(tmp_path, 145.0)
    try:
        job_id = await run_to_complete(cell)
        steps = [
            s
            for s in cell.service.services.store.repo.list_steps(job_id)
            if s.operation == "fix_shaft"
        ]
        names = [s.name for s in steps]
        assert names.count("grasp_retreat") == 1 and gripper.closings == 6
        first, second = (s for s in steps if s.name == "grasp")
        assert first.outputs == {
            "holding": False,
            "detail": first.outputs["detail"],
            "closings": 1,
        }
        assert second.outputs["holding"] is True and second.outputs["closings"] == 1
        plans = [s for s in steps if s.name == "grasp_plan"]
        assert "after_failed" not in plans[0].outputs
        assert plans[1].outputs["after_failed"] == 1
        assert plans[1].outputs["repeats_a_failed_grasp"] is False
        # The shaft lies where it did: the second grasp is the first turned half a turn
        # (the single finger on the other side), not the same one again.
        turn = (plans[1].outputs["yaw_deg"] - plans[0].outputs["yaw_deg"]) % 360.0
        assert turn == pytest.approx(180.0, abs=1.0)
        assert plans[1].outputs["grasp"]["position_mm"] == pytest.approx(
            plans[0].outputs["grasp"]["position_mm"], abs=0.5
        )
    finally:
        await cell.service.close()
