"""The step's shortcuts change no outcome: a sleeping table still stops parts, and a part the
assembly rules found out of reach is judged again as soon as it moves."""

from __future__ import annotations

import pytest

from sim.engine import SimEngine
from sim.truth import GroundTruth


async def test_a_part_dropped_after_the_cell_went_to_sleep_lands_on_the_table(
    empty_engine: SimEngine,
) -> None:
    e = empty_engine
    w = e.world
    await e.run_for(3.0)
    z0 = e.layout.table_z_mm
    w.add_part("big_gear", "big_gear", (300.0, -300.0, z0 + 40.0), (1.0, 0.0, 0.0, 0.0))
    await e.run_for(1.5)
    # Lying flat on its plain face (the gear's frame), not fallen through the table.
    assert w.part_pose("big_gear")[0][2] == pytest.approx(z0, abs=0.5)


@pytest.mark.parametrize("away_mm", [40.0, 250.0])
async def test_a_gear_out_of_reach_is_judged_again_once_it_moves(
    empty_engine: SimEngine, away_mm: float
) -> None:
    e = empty_engine
    w = e.world
    w.add_part("shaft", "shaft", (100.0, -300.0, 0.5), (1.0, 0.0, 0.0, 0.0))
    w.add_part("small_gear", "small_gear", (100.0 + away_mm, -300.0, 12.0), (0.0, 1.0, 0.0, 0.0))
    # Long enough for both to come to rest and fall asleep: the rules stop judging the pair.
    await e.run_for(3.0)
    truth = GroundTruth(e)
    assert not truth.mounted_on_shaft("small_gear")
    s = w.part_matrix("shaft")
    # Plain face up, 30 mm above the shaft's tip and coaxial: it slides down and seats.
    w.set_body_pose(w.parts["small_gear"].body, (s[0, 3], s[1, 3], 165.0), (0.0, 1.0, 0.0, 0.0))
    await e.run_for(2.0)
    assert truth.mounted_on_shaft("small_gear")
