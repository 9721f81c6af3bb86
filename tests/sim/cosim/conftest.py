"""World servers for the co-simulation tests: stepped by hand or running flat out."""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest
from cosim_kit import world_settings

from sim.cosim.world_server import WorldServer
from sim.scenario import builtin_scenario


@pytest.fixture
async def stepped_world() -> AsyncIterator[WorldServer]:
    """The plain scenario, seed 3; the test steps it (`await world.step()`)."""
    world = WorldServer(world_settings(), builtin_scenario("plain"), seed=3, run_physics=False)
    await world.start()
    yield world
    await world.close()


@pytest.fixture
async def running_world() -> AsyncIterator[WorldServer]:
    """The plain scenario, seed 3, its physics loop running at speed 'max'."""
    world = WorldServer(world_settings(), builtin_scenario("plain"), seed=3)
    await world.start()
    yield world
    await world.close()
