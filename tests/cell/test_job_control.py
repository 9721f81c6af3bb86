"""JobControl: a state-complete applies only to the state its caller finished."""

from __future__ import annotations

from collections.abc import AsyncIterator
from pathlib import Path

import pytest

from cell.jobs.states import Command, State
from cell.store.bus import EventBus
from cell.store.store import Store
from cell.supervisor.control import JobControl


@pytest.fixture
async def store(tmp_path: Path) -> AsyncIterator[Store]:
    s = await Store.open(f"sqlite:///{tmp_path / 'flexcell.db'}")
    yield s
    await s.close()


async def test_abort_during_a_hold_is_not_completed_as_the_hold(store: Store) -> None:
    job = await store.run(store.repo.create_job, "p", {}, "x", State.HOLDING.value)
    control = JobControl(job, EventBus(store))
    await control.command(Command.ABORT, "operator")
    # The runner finishing its hold, after the operator's abort: nothing happens.
    assert await control.complete(State.HOLDING) is None
    assert control.state is State.ABORTING
    # Only the supervisor, once the devices are stopped, ends the abort.
    done = await control.complete(State.ABORTING, reason="aborted")
    assert done is not None and control.state is State.ABORTED
    states = [e.data["state"] for e in await store.run(store.repo.events_after, 0, job.id)]
    assert states == ["Aborting", "Aborted"]
