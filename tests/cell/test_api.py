"""The REST and websocket API over a service with fake devices (test-only devices)."""

from __future__ import annotations

import asyncio
import json
from collections.abc import AsyncIterator
from typing import Any

import httpx
import pytest
import websockets
from cellkit import TOKENS, Cell, prompt_opened, state_is, wait_event

from cell.serve import Listening

OPERATOR = ("operator-user", "operator")


def auth(role: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {TOKENS[role]}"}


@pytest.fixture
async def client(server: Listening) -> AsyncIterator[httpx.AsyncClient]:
    async with httpx.AsyncClient(base_url=server.url, timeout=10) as c:
        yield c


async def test_no_token_is_401_with_a_clear_body(client: httpx.AsyncClient) -> None:
    response = await client.get("/api/v1/jobs")
    assert response.status_code == 401
    assert response.json()["error"] == "unauthorized"
    assert response.headers["www-authenticate"] == "Bearer"
    bad = await client.get("/api/v1/jobs", headers={"Authorization": "Bearer nope-nope-nope"})
    assert bad.status_code == 401
    assert bad.json() == {"error": "unauthorized", "detail": "the token is not valid"}


async def test_an_unknown_query_parameter_is_refused_by_name(client: httpx.AsyncClient) -> None:
    assert (await client.get("/api/v1/jobs?limit=5", headers=auth("viewer"))).status_code == 200
    response = await client.get("/api/v1/jobs?limt=5&offset=0", headers=auth("viewer"))
    assert response.status_code == 422
    assert response.json()["problems"] == ["query.limt: unknown query parameter"]
    events = await client.get("/api/v1/jobs/x/events?after=3", headers=auth("viewer"))
    assert events.json()["problems"] == ["query.after: unknown query parameter"]


async def test_viewer_reads_but_may_not_command(client: httpx.AsyncClient) -> None:
    assert (await client.get("/api/v1/jobs", headers=auth("viewer"))).status_code == 200
    response = await client.post(
        "/api/v1/jobs", json={"plan": "shaft_gear_pin"}, headers=auth("viewer")
    )
    assert response.status_code == 403
    body = response.json()
    assert body["error"] == "forbidden"
    assert (body["role"], body["required"]) == ("viewer", "operator")


async def test_health_needs_no_token_and_metrics_do(client: httpx.AsyncClient) -> None:
    health = await client.get("/api/v1/health")
    assert health.status_code == 200 and health.json()["status"] == "ok"
    assert (await client.get("/api/v1/metrics")).status_code == 401
    metrics = await client.get("/api/v1/metrics", headers=auth("viewer"))
    assert metrics.status_code == 200
    assert "flexcell_step_duration_seconds" in metrics.text


async def test_plans_list_get_and_solve_with_observations(client: httpx.AsyncClient) -> None:
    plans = {
        p["name"]: p for p in (await client.get("/api/v1/plans", headers=auth("viewer"))).json()
    }
    assert plans["shaft_gear_pin"]["makeable"] and plans["shaft_gear_pin"]["problems"] == []
    # The gearbox's parts are not the shaft-gear-pin cell's: listed, but not makeable, with why.
    assert not plans["gearbox"]["makeable"]
    assert any("this cell knows no part" in p for p in plans["gearbox"]["problems"])
    plan = (await client.get("/api/v1/plans/shaft_gear_pin", headers=auth("viewer"))).json()
    assert {p["name"] for p in plan["parts"]} == {"shaft", "small_gear", "big_gear", "pin"}
    missing = await client.get("/api/v1/plans/nope", headers=auth("viewer"))
    assert missing.status_code == 404 and "shaft_gear_pin" in missing.json()["detail"]
    solve = await client.post(
        "/api/v1/plans/shaft_gear_pin/solve",
        json={"observations": {"small_gear": "step_up"}},
        headers=auth("operator"),
    )
    body = solve.json()
    assert body["feasible"] and body["routes"] == {"first_parts": "small_gear_first"}
    blocked = await client.post(
        "/api/v1/plans/shaft_gear_pin/solve",
        json={"done": ["fix_shaft"], "observations": {"small_gear": "step_up"}},
        headers=auth("operator"),
    )
    assert blocked.json()["status"] == "infeasible"


async def test_job_lifecycle_and_refused_commands(cell: Cell, client: httpx.AsyncClient) -> None:
    op = auth("operator")
    with cell.bus.subscribe() as sub:
        created = await client.post(
            "/api/v1/jobs", json={"plan": "shaft_gear_pin", "options": {"seed": 1}}, headers=op
        )
        assert created.status_code == 201
        job = created.json()
        job_id = job["id"]
        prompt = await wait_event(sub, prompt_opened(job_id))
        await wait_event(sub, state_is(job_id, "Held"))
        refused = await client.post(
            f"/api/v1/jobs/{job_id}/commands", json={"command": "start"}, headers=op
        )
        assert refused.status_code == 409
        assert refused.json()["state"] == "Held"
        assert refused.json()["allowed"] == ["unhold", "stop", "abort"]
        unknown = await client.post(
            f"/api/v1/jobs/{job_id}/commands", json={"command": "jump"}, headers=op
        )
        assert unknown.status_code == 400 and "pause" in unknown.json()["detail"]
        wrong = await client.post(
            f"/api/v1/jobs/{job_id}/prompts/{prompt.data['prompt_id']}/answer",
            json={"answer": "maybe"},
            headers=op,
        )
        assert wrong.status_code == 400
        answer = await client.post(
            f"/api/v1/jobs/{job_id}/prompts/{prompt.data['prompt_id']}/answer",
            json={"answer": "done"},
            headers=op,
        )
        assert answer.status_code == 200 and answer.json()["answered_by"] == "operator-user"
        await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
    detail = (await client.get(f"/api/v1/jobs/{job_id}", headers=auth("viewer"))).json()
    assert detail["state"] == "Complete"
    assert detail["allowed"] == ["stop", "abort", "reset"]
    assert detail["sequence"][0]["id"] == "fix_shaft"
    assert all(s["duration_s"] is not None for s in detail["steps"])
    assert detail["prompts"][0]["text"] == "submit the workpieces"
    assert detail["event_count"] >= len(detail["events"]) > 0
    cell_state = (await client.get("/api/v1/cell", headers=auth("viewer"))).json()
    assert {d["name"] for d in cell_state["devices"]} == {"arm", "gripper", "fixture", "camera"}
    assert cell_state["arm"]["position_mm"]
    frame = await client.get("/api/v1/cell/frame.png", headers=auth("viewer"))
    assert frame.status_code == 200 and frame.content[:4] == b"\x89PNG"


async def test_an_aborted_jobs_prompt_is_closed_and_refuses_answers(
    cell: Cell, client: httpx.AsyncClient
) -> None:
    op = auth("operator")
    with cell.bus.subscribe() as sub:
        created = await client.post("/api/v1/jobs", json={"plan": "shaft_gear_pin"}, headers=op)
        job_id = created.json()["id"]
        prompt = await wait_event(sub, prompt_opened(job_id))
        await wait_event(sub, state_is(job_id, "Held"))
        aborted = await client.post(
            f"/api/v1/jobs/{job_id}/commands", json={"command": "abort"}, headers=op
        )
    assert aborted.status_code == 200 and aborted.json()["state"] == "Aborted"
    prompt_id = prompt.data["prompt_id"]
    [shown] = [p for p in aborted.json()["prompts"] if p["id"] == prompt_id]
    assert (shown["open"], shown["closed_by"], shown["answered_by"]) == (
        False,
        "abort",
        "operator-user",
    )
    late = await client.post(
        f"/api/v1/jobs/{job_id}/prompts/{prompt_id}/answer", json={"answer": "done"}, headers=op
    )
    assert late.status_code == 409
    assert late.json() == {
        "error": "prompt_closed",
        "detail": f"prompt {prompt_id} is no longer open: the job's abort closed it"
        " (operator-user)",
        "prompt_id": prompt_id,
    }


async def test_a_plan_the_cell_cannot_make_is_refused_and_nothing_is_stored(
    cell: Cell, client: httpx.AsyncClient
) -> None:
    op, viewer = auth("operator"), auth("viewer")
    jobs_before = (await client.get("/api/v1/jobs", headers=viewer)).json()
    refused = await client.post("/api/v1/jobs", json={"plan": "gearbox", "start": True}, headers=op)
    assert refused.status_code == 422
    body = refused.json()
    assert (body["error"], body["plan"]) == ("plan_not_makeable", "gearbox")
    assert body["detail"].startswith("this cell cannot make plan 'gearbox': ")
    known = "(it knows: big_gear, pin, shaft, small_gear)"
    assert f"parts[3].name: this cell knows no part 'bearing' {known}" in body["problems"]
    assert (await client.get("/api/v1/jobs", headers=viewer)).json() == jobs_before
    # A job stored before (or whose plan file changed since) cannot start either.
    repo = cell.service.services.store.repo
    job = repo.create_job("gearbox", {}, "operator-user", "Idle")
    start = await client.post(
        f"/api/v1/jobs/{job.id}/commands", json={"command": "start"}, headers=op
    )
    assert start.status_code == 422 and start.json()["error"] == "plan_not_makeable"
    assert repo.get_job(job.id).state == "Idle"
    assert [(a.action, a.accepted) for a in repo.list_actions(job.id)] == [("start", False)]
    assert cell.supervisor.active_job_id is None


async def _receive(ws: Any) -> dict[str, Any]:
    message: dict[str, Any] = json.loads(await asyncio.wait_for(ws.recv(), 10))
    return message


async def test_websocket_snapshot_events_commands_and_catch_up(
    cell: Cell, server: Listening
) -> None:
    base = f"ws://127.0.0.1:{server.port}/api/v1/ws?token={TOKENS['operator']}"
    async with websockets.connect(base) as ws:
        snapshot = await _receive(ws)
        assert snapshot["type"] == "snapshot" and snapshot["data"]["job"] is None
        job = await cell.supervisor.create_job("shaft_gear_pin", {}, *OPERATOR, True)
        seen: list[dict[str, Any]] = []
        prompt = None
        while not seen or seen[-1]["type"] != "state" or seen[-1]["data"]["state"] != "Held":
            message = await _receive(ws)
            seen.append(message)
            if message["type"] == "prompt" and message["data"]["open"]:
                prompt = message["data"]
        assert prompt is not None and prompt["text"] == "submit the workpieces"
        command = {"type": "command", "job_id": job.id, "command": "start", "ref": 1}
        await ws.send(json.dumps(command))
        reply = await _receive(ws)
        assert reply["type"] == "reply" and reply["data"]["ok"] is False
        assert reply["data"]["allowed"] == ["unhold", "stop", "abort"]
        last_seq = seen[-1]["seq"]
        assert [m["seq"] for m in seen] == list(range(seen[0]["seq"], last_seq + 1))
    # Reconnect after the operator answered: everything after last_seq arrives, in order.
    await cell.supervisor.answer_prompt(job.id, prompt["prompt_id"], "done", *OPERATOR)
    async with websockets.connect(f"{base}&last_seq={last_seq}") as ws:
        snapshot = await _receive(ws)
        assert snapshot["type"] == "snapshot" and snapshot["data"]["job"]["id"] == job.id
        seqs = []
        while True:
            message = await _receive(ws)
            seqs.append(message["seq"])
            if message["type"] == "state" and message["data"]["state"] == "Complete":
                break
    assert seqs[0] == last_seq + 1
    assert seqs == list(range(seqs[0], seqs[0] + len(seqs)))
    stored = cell.service.services.store.repo.events_after(last_seq, None, 100_000)
    assert [e.seq for e in stored][: len(seqs)] == seqs


async def test_websocket_refuses_without_token_and_viewer_commands(server: Listening) -> None:
    url = f"ws://127.0.0.1:{server.port}/api/v1/ws"
    async with websockets.connect(url) as ws:
        with pytest.raises(websockets.ConnectionClosed) as info:
            await _receive(ws)
    assert info.value.rcvd is not None and info.value.rcvd.code == 4401
    async with websockets.connect(f"{url}?token={TOKENS['viewer']}") as ws:
        await _receive(ws)
        await ws.send(json.dumps({"type": "command", "job_id": "x", "command": "hold", "ref": "a"}))
        reply = await _receive(ws)
        while reply["type"] != "reply":  # device events may come first
            reply = await _receive(ws)
        assert reply["type"] == "reply"
        assert reply["data"] == {
            "ref": "a",
            "ok": False,
            "error": "forbidden",
            "detail": "commands need the operator role; you are viewer",
        }


async def test_reset_the_emulated_cell_is_for_admins_and_emulated_cells_only(
    cell: Cell, client: httpx.AsyncClient
) -> None:
    url = "/api/v1/admin/emulated-cell/reset"
    assert (await client.post(url, headers=auth("operator"))).status_code == 403
    real = await client.post(url, headers=auth("admin"))
    assert real.status_code == 409
    assert real.json() == {"error": "not_emulated", "detail": "this service drives a real cell"}

    asked: list[bool] = []

    async def present(always_new: bool) -> list[str]:
        asked.append(always_new)
        if len(asked) > 1:
            raise ValueError("the devices still hold shaft (fixture); free them first")
        return ["shaft", "pin"]

    cell.service.services.workpieces = present
    done = await client.post(url, headers=auth("admin"))
    assert done.status_code == 200 and done.json() == {"parts": ["shaft", "pin"]}
    held = await client.post(url, headers=auth("admin"))
    assert held.status_code == 409 and held.json()["error"] == "devices_hold_parts"
    assert asked == [True, True]
