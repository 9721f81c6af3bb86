"""The scripted operator's placements: each action draws afresh, and a run repeats."""

from __future__ import annotations

from simcell_helpers import make_engine

from sim.engine import SimEngine
from sim.operator import Operator
from sim.scenario import builtin_scenario


def spots(engine: SimEngine, moves: int) -> list[tuple[float, float]]:
    operator = Operator(engine)
    out = []
    for _ in range(moves):
        operator.move("big_gear", "POS3")
        x, y, _ = engine.world.part_pose("big_gear")[0]
        out.append((round(x, 6), round(y, 6)))
    return out


def test_moves_without_a_physics_step_between_them_land_apart(plain_engine: SimEngine) -> None:
    # The supervisor may be planning (no step) while a test moves a part again and again.
    steps = plain_engine.steps
    landed = spots(plain_engine, 6)
    assert plain_engine.steps == steps
    assert len(set(landed)) == len(landed), landed


def test_the_same_actions_in_the_same_cell_land_at_the_same_spots() -> None:
    runs = []
    for _ in range(2):
        engine = make_engine(builtin_scenario("plain"), seed=3)
        try:
            runs.append(spots(engine, 3))
        finally:
            engine.close()
    assert runs[0] == runs[1]
