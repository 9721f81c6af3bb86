"""What the demo's scripted operator does for each prompt, against the emulated cell."""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest

from cell.demo import ScriptedOperator
from sim.cell_process import SimCellProcess
from sim.operator import OperatorError
from sim.scenario import builtin_scenario
from sim.settings import PortSettings, SimSettings


@pytest.fixture
async def sim() -> AsyncIterator[SimCellProcess]:
    settings = SimSettings(speed="max", ports=PortSettings(rapid=0, gripper=0, fixture=0, camera=0))
    async with SimCellProcess(settings, builtin_scenario("missing_part"), seed=2) as cell:
        yield cell


async def test_the_scripted_operator_answers_what_it_can_do_by_hand(
    sim: SimCellProcess,
) -> None:
    operator = ScriptedOperator(sim)
    assert await operator.act({"kind": "submit"}) == "done"
    assert await operator.act({"kind": "part_missing", "part": "big_gear"}) == "retry"
    with pytest.raises(OperatorError, match="already in the cell"):
        await sim.operate("place", "big_gear", "POS1")
    # A pin that missed, with no shaft in the fixture: the hands cannot do it (no answer,
    # the demo then aborts), and the sim says why.
    assert await operator.act({"kind": "placement", "part": "pin"}) is None
    with pytest.raises(OperatorError, match="no shaft in the fixture"):
        await sim.operate("insert_pin", "pin")
    assert await operator.act({"kind": "placement", "part": "small_gear"}) is None
    assert await operator.act({"kind": "grasp_failed", "part": "shaft"}) is None
