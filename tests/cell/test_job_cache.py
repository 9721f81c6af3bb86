"""Job detail and job list served from views built once per revision, with ETag / 304.

The views must never be stale: every kind of write a running job makes (event, state,
step, prompt, checkpoint) has to show in the next GET.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator, Awaitable, Callable
from pathlib import Path
from typing import Any

import httpx
import pytest
from cellkit import TOKENS, Cell

from cell.api.job_detail import JobDetailBuilder
from cell.serve import Listening
from cell.store.repository import ALL_JOBS, Repository
from cell.store.store import Store
from cell.store.views import JobViews

VIEWER = {"Authorization": f"Bearer {TOKENS['viewer']}"}


@pytest.fixture
async def store(tmp_path: Path) -> AsyncIterator[Store]:
    s = await Store.open(f"sqlite:///{tmp_path / 'db' / 'flexcell.db'}")
    yield s
    await s.close()


@pytest.fixture
async def client(server: Listening) -> AsyncIterator[httpx.AsyncClient]:
    async with httpx.AsyncClient(base_url=server.url, headers=VIEWER, timeout=10) as c:
        yield c


def _store(cell: Cell) -> Store:
    store: Store = cell.service.services.store
    return store


async def test_every_write_to_a_job_bumps_its_revision_and_the_list(store: Store) -> None:
    repo = store.repo
    job = await store.run(repo.create_job, "p", {}, "x", "Idle")
    other = await store.run(repo.create_job, "p", {}, "x", "Idle")
    seen = [repo.revision(job.id)]
    listed = [repo.revision(ALL_JOBS)]

    async def check(write: Callable[[], Awaitable[Any]]) -> Any:
        result = await write()
        assert repo.revision(job.id) > seen[-1]
        assert repo.revision(ALL_JOBS) > listed[-1]
        seen.append(repo.revision(job.id))
        listed.append(repo.revision(ALL_JOBS))
        return result

    await check(lambda: store.run(repo.update_job, job.id, state="Starting"))
    await check(lambda: store.run(repo.append_event, job.id, "note", {}))
    step = await check(lambda: store.run(repo.start_step, job.id, 0, "s", None, {}))
    await check(lambda: store.run(repo.finish_step, step.id, "done", {}))
    prompt = await check(lambda: store.run(repo.create_prompt, job.id, "k", "t", ["ok"], None))
    await check(lambda: store.run(repo.answer_prompt, prompt.id, "ok", "bob"))
    await check(lambda: store.run(repo.create_prompt, job.id, "k", "t", [], None))
    await check(lambda: store.run(repo.close_open_prompts, job.id, "restart", "supervisor"))
    await check(lambda: store.run(repo.record_action, job.id, "bob", "operator", "hold", {}, True))
    # A refused write commits nothing, so it must not bump anything either.
    with pytest.raises(ValueError):
        await store.run(repo.append_event, job.id, "state", {}, {"nonsense": 1})
    assert repo.revision(job.id) == seen[-1] and repo.revision(ALL_JOBS) == listed[-1]
    assert repo.revision(other.id) == 1
    assert repo.revision("no-such-job") == 0


async def test_a_view_is_built_once_per_revision_even_when_asked_at_once(store: Store) -> None:
    job = await store.run(store.repo.create_job, "p", {}, "x", "Idle")
    views = JobViews(store)
    builds: list[int] = []

    def build(repo: Repository) -> bytes:
        builds.append(repo.revision(job.id))
        return repo.get_job(job.id).state.encode()

    first = await asyncio.gather(*(views.get("state", job.id, build) for _ in range(10)))
    assert len(builds) == 1 and {v.body for v in first} == {b"Idle"}
    assert len({v.etag for v in first}) == 1
    again = await views.get("state", job.id, build)
    assert len(builds) == 1 and again.etag == first[0].etag
    await store.run(store.repo.update_job, job.id, state="Starting")
    changed = await views.get("state", job.id, build)
    assert len(builds) == 2 and changed.body == b"Starting" and changed.etag != first[0].etag


async def test_a_write_committed_during_a_build_is_not_hidden(store: Store) -> None:
    job = await store.run(store.repo.create_job, "p", {}, "x", "Idle")
    views = JobViews(store)

    def build_racing_a_write(repo: Repository) -> bytes:
        state = repo.get_job(job.id).state
        if state == "Idle":
            repo.update_job(job.id, state="Starting")  # lands after the build read the job
        return state.encode()

    assert (await views.get("state", job.id, build_racing_a_write)).body == b"Idle"
    assert (await views.get("state", job.id, build_racing_a_write)).body == b"Starting"


async def test_views_are_bounded_and_refuse_a_zero_bound(store: Store) -> None:
    with pytest.raises(ValueError, match="max_views"):
        JobViews(store, max_views=0)
    jobs = [await store.run(store.repo.create_job, "p", {}, "x", "Idle") for _ in range(3)]
    views = JobViews(store, max_views=2)
    for job in jobs:
        await views.get(job.id, job.id, lambda repo, j=job.id: repo.get_job(j).id.encode())
    assert views.current(jobs[0].id, jobs[0].id) is None  # evicted, least recently used
    assert views.current(jobs[2].id, jobs[2].id) is not None


async def _finished_job(store: Store, events: int, steps: int) -> str:
    """A job at rest with `events` events and `steps` steps, as an assembly leaves one."""
    repo = store.repo
    job = await store.run(repo.create_job, "shaft_gear_pin", {"seed": 1}, "x", "Idle")
    for i in range(steps):
        step = await store.run(repo.start_step, job.id, i, "grasp", "fix_shaft", {"attempt": i})
        await store.run(repo.finish_step, step.id, "done", {"pose": [1.5, 2.5, 3.5], "ok": True})
    for i in range(events):
        await store.run(repo.append_event, job.id, "detection", {"i": i, "confidence": 0.93})
    await store.run(repo.update_job, job.id, state="Complete")
    return job.id


async def test_job_details_stay_within_the_byte_bound_over_many_jobs(tmp_path: Path) -> None:
    """A shift of finished jobs, each detail read once: the views held stay within their
    byte bound (the soak's per-run growth), and an evicted detail is rebuilt, unchanged."""
    bound = 100_000
    store = await Store.open(
        f"sqlite:///{tmp_path / 'flexcell.db'}", max_views=256, max_view_bytes=bound
    )
    try:
        jobs = [await _finished_job(store, events=60, steps=20) for _ in range(12)]
        details = JobDetailBuilder()
        bodies: dict[str, bytes] = {}
        for job_id in jobs:
            view = await store.views.get(("detail", job_id), job_id, details.builder(job_id))
            bodies[job_id] = view.body
            count, held = store.views.size
            assert held <= bound, (count, held)
        each = len(bodies[jobs[0]])
        assert each > 10_000, "the job details are too small to test the bound"
        count, held = store.views.size
        # Full to within one detail: only what the bound needs is evicted.
        assert count < len(jobs) and held + 2 * each > bound, (count, held, each)
        assert store.views.current(("detail", jobs[-1]), jobs[-1]) is not None
        assert store.views.current(("detail", jobs[0]), jobs[0]) is None  # least recent out
        again = await store.views.get(("detail", jobs[0]), jobs[0], details.builder(jobs[0]))
        assert again.body == bodies[jobs[0]]
        assert store.views.size[1] <= bound
    finally:
        await store.close()


async def test_a_view_over_the_byte_bound_is_still_served(store: Store) -> None:
    with pytest.raises(ValueError, match="max_bytes"):
        JobViews(store, max_bytes=0)
    job = await store.run(store.repo.create_job, "p", {}, "x", "Idle")
    views = JobViews(store, max_bytes=10)
    big = b"x" * 100
    assert (await views.get("big", job.id, lambda repo: big)).body == big
    assert views.size == (1, 100)
    assert (await views.get("other", job.id, lambda repo: b"y" * 5)).body == b"y" * 5
    assert views.size == (1, 5) and views.current("big", job.id) is None


async def test_job_detail_etag_304_and_every_change_shows(
    cell: Cell, client: httpx.AsyncClient
) -> None:
    store = _store(cell)
    repo = store.repo
    job = await store.run(repo.create_job, "shaft_gear_pin", {}, "operator-user", "Idle")
    url = f"/api/v1/jobs/{job.id}"
    first = await client.get(url)
    assert first.status_code == 200 and first.headers["cache-control"] == "no-cache"
    etag = first.headers["etag"]
    same = await client.get(url, headers={"If-None-Match": etag})
    assert same.status_code == 304 and same.content == b"" and same.headers["etag"] == etag
    listed = await client.get(url, headers={"If-None-Match": f'"other", W/{etag}'})
    assert listed.status_code == 304

    async def changed(write: Awaitable[Any]) -> dict[str, Any]:
        nonlocal etag
        await write
        response = await client.get(url, headers={"If-None-Match": etag})
        assert response.status_code == 200, "a write to the job left the detail unchanged"
        assert response.headers["etag"] != etag
        etag = response.headers["etag"]
        body: dict[str, Any] = response.json()
        return body

    bus = cell.bus
    body = await changed(bus.publish(job.id, "state", {"state": "Starting"}, {"state": "Starting"}))
    assert body["state"] == "Starting" and body["event_count"] == 1
    assert body["events"][-1]["data"]["state"] == "Starting"
    step = await store.run(repo.start_step, job.id, 0, "initialise", "op", {"a": 1})
    body = await changed(bus.publish(job.id, "step", {"step": "initialise"}))
    assert [s["status"] for s in body["steps"]] == ["running"] and body["event_count"] == 2
    body = await changed(store.run(repo.finish_step, step.id, "done", {"b": 2}))
    assert body["steps"][0]["status"] == "done" and body["steps"][0]["outputs"] == {"b": 2}
    prompt = await store.run(repo.create_prompt, job.id, "submit", "load it", ["done"], None)
    body = await changed(store.run(repo.answer_prompt, prompt.id, "done", "bob"))
    assert [(p["open"], p["answered_by"]) for p in body["prompts"]] == [(False, "bob")]
    body = await changed(store.run(repo.update_job, job.id, checkpoint={"done": ["fix_shaft"]}))
    assert body["progress"] == {"done": ["fix_shaft"]}
    body = await changed(bus.publish(job.id, "state", {"state": "Held"}, {"state": "Held"}))
    assert body["state"] == "Held" and body["allowed"] == ["unhold", "stop", "abort"]
    # The bytes served match a fresh build from the store.
    assert body == (await client.get(url)).json()
    assert body["event_count"] == await store.run(repo.count_events, job.id)


async def test_unknown_job_is_404_whatever_the_etag(client: httpx.AsyncClient) -> None:
    for tag in (None, "*", '"anything-0"'):
        headers = {} if tag is None else {"If-None-Match": tag}
        response = await client.get("/api/v1/jobs/nope", headers=headers)
        assert response.status_code == 404 and response.json()["error"] == "not_found"


async def test_job_list_etag_and_changes(cell: Cell, client: httpx.AsyncClient) -> None:
    store = _store(cell)
    first = await client.get("/api/v1/jobs")
    assert first.status_code == 200 and first.json() == []
    etag = first.headers["etag"]
    assert (await client.get("/api/v1/jobs", headers={"If-None-Match": etag})).status_code == 304
    job = await store.run(store.repo.create_job, "shaft_gear_pin", {}, "x", "Idle")
    created = await client.get("/api/v1/jobs", headers={"If-None-Match": etag})
    assert created.status_code == 200 and [j["id"] for j in created.json()] == [job.id]
    await cell.bus.publish(job.id, "state", {"state": "Starting"}, {"state": "Starting"})
    moved = await client.get("/api/v1/jobs", headers={"If-None-Match": created.headers["etag"]})
    assert moved.status_code == 200 and moved.json()[0]["state"] == "Starting"
    # Each page is its own view.
    other = await store.run(store.repo.create_job, "shaft_gear_pin", {}, "x", "Idle")
    page = await client.get("/api/v1/jobs", params={"limit": 1, "offset": 1})
    assert [j["id"] for j in page.json()] == [job.id]
    top = await client.get("/api/v1/jobs", params={"limit": 1})
    assert [j["id"] for j in top.json()] == [other.id]
