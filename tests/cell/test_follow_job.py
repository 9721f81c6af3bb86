"""The demo's job follower answers a prompt that opened before it connected."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from typing import Any

import httpx
import pytest
from cellkit import TOKENS, Cell, prompt_opened, state_is, wait_event
from rich.console import Console
from rich.progress import Progress

from cell.demo import before_first_event, follow_job
from cell.serve import Listening


class SubmitOnly:
    """Answers the workpieces prompt; any other prompt makes the follower abort."""

    def __init__(self) -> None:
        self.seen: list[str] = []

    async def act(self, prompt: dict[str, Any]) -> str | None:
        self.seen.append(str(prompt["kind"]))
        return "done" if prompt["kind"] == "submit" else None


@pytest.fixture
async def client(server: Listening) -> AsyncIterator[httpx.AsyncClient]:
    headers = {"Authorization": f"Bearer {TOKENS['operator']}"}
    async with httpx.AsyncClient(base_url=server.url, headers=headers, timeout=10) as c:
        yield c


async def test_a_prompt_opened_before_the_follower_connected_is_answered(
    cell: Cell, server: Listening, client: httpx.AsyncClient
) -> None:
    with cell.bus.subscribe() as sub:
        created = await client.post("/api/v1/jobs", json={"plan": "shaft_gear_pin"})
        job_id = created.json()["id"]
        await wait_event(sub, prompt_opened(job_id))
        await wait_event(sub, state_is(job_id, "Held"))
    # The job now waits, Held, on "submit the workpieces"; only now does the follower connect.
    ws_url = f"ws://127.0.0.1:{server.port}/api/v1/ws?token={TOKENS['operator']}"
    operator = SubmitOnly()
    prompts: list[str] = []
    with Progress(console=Console(quiet=True)) as progress:
        follow = follow_job(client, ws_url, job_id, operator, progress, prompts)
        state = await asyncio.wait_for(follow, 60)
    assert state == "Complete"
    assert operator.seen == ["submit"]
    assert len(prompts) == 1


async def test_the_replay_starts_at_that_jobs_first_event(client: httpx.AsyncClient) -> None:
    jobs = [
        (await client.post("/api/v1/jobs", json={"plan": "shaft_gear_pin", "start": False})).json()
        for _ in range(2)
    ]
    first_seqs = [
        (await client.get(f"/api/v1/jobs/{job['id']}/events")).json()[0]["seq"] for job in jobs
    ]
    assert first_seqs[1] > first_seqs[0]
    for job, seq in zip(jobs, first_seqs, strict=True):
        assert await before_first_event(client, job["id"]) == seq - 1
