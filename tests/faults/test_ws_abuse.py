"""Websocket abuse: malformed, unknown, oversized and flooding messages get an error reply or
a close code, and the service and the other clients carry on."""

from __future__ import annotations

import json
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

import httpx
import pytest
import websockets
from apikit import TOKENS, Cell, Listening, auth, open_api_cell, receive, serving

MAX_BYTES = 1024
BURST = 10


@pytest.fixture
async def cell(tmp_path: Path) -> AsyncIterator[Cell]:
    c = await open_api_cell(
        tmp_path,
        websocket_max_message_bytes=MAX_BYTES,
        websocket_messages_per_s=5.0,
        websocket_message_burst=BURST,
    )
    yield c
    await c.service.close()


@pytest.fixture
async def server(cell: Cell) -> AsyncIterator[Listening]:
    async with serving(cell) as listening:
        yield listening


def _url(server: Listening, role: str = "operator") -> str:
    return f"ws://127.0.0.1:{server.port}/api/v1/ws?token={TOKENS[role]}"


async def _reply(ws: Any) -> dict[str, Any]:
    message = await receive(ws)
    while message["type"] != "reply":  # device and job events may come first
        message = await receive(ws)
    return message["data"]


async def _closed_with(ws: Any) -> tuple[int, str]:
    with pytest.raises(websockets.ConnectionClosed) as closed:
        while True:
            await receive(ws)
    frame = closed.value.rcvd
    assert frame is not None, "the server sent a close frame"
    return frame.code, frame.reason


async def _service_carries_on(server: Listening, bystander: Any) -> None:
    """REST answers, and a client connected all along receives the events of a new job."""
    async with httpx.AsyncClient(base_url=server.url, timeout=10) as client:
        assert (await client.get("/api/v1/health")).status_code == 200
        created = await client.post(
            "/api/v1/jobs", json={"plan": "shaft_gear_pin"}, headers=auth("operator")
        )
        assert created.status_code == 201
        job_id = created.json()["id"]
    message = await receive(bystander)
    while message["data"].get("job_id") != job_id:
        message = await receive(bystander)
    assert message["seq"] is not None


@pytest.mark.parametrize(
    ("frame", "code", "reason"),
    [
        ("{not json", 1007, "not JSON"),
        ("[1, 2, 3]", 1007, "a message is a JSON object"),
        ('"just a string"', 1007, "a message is a JSON object"),
        (b"\x00\x01binary", 1003, "send text frames"),
        ("x" * (MAX_BYTES + 1), 1009, f"message over {MAX_BYTES} bytes"),
        (json.dumps({"type": "ping", "pad": "é" * 600}), 1009, "message over"),
    ],
    ids=["malformed", "array", "string", "binary", "oversized", "oversized-utf8"],
)
async def test_bad_frames_close_with_a_fitting_code(
    server: Listening, frame: str | bytes, code: int, reason: str
) -> None:
    async with websockets.connect(_url(server, "viewer")) as bystander:
        assert (await receive(bystander))["type"] == "snapshot"
        async with websockets.connect(_url(server)) as ws:
            await receive(ws)
            await ws.send(frame)
            got_code, got_reason = await _closed_with(ws)
        assert got_code == code and got_reason.startswith(reason)
        await _service_carries_on(server, bystander)


async def test_unknown_and_incomplete_messages_get_an_error_reply(server: Listening) -> None:
    async with websockets.connect(_url(server)) as ws:
        await receive(ws)
        await ws.send(json.dumps({"type": "explode", "ref": 1}))
        unknown = await _reply(ws)
        assert unknown["ok"] is False and unknown["error"] == "bad_message"
        assert unknown["detail"] == "unknown type 'explode'; known: ping, command, answer"
        await ws.send(json.dumps({"ref": 2}))
        untyped = await _reply(ws)
        assert untyped["ref"] == 2 and "unknown type None" in untyped["detail"]
        await ws.send(json.dumps({"type": "command", "ref": 3, "job_id": "j"}))
        missing = await _reply(ws)
        assert missing == {
            "ref": 3,
            "ok": False,
            "error": "bad_message",
            "detail": "a command message needs 'command' as a string",
        }
        await ws.send(json.dumps({"type": "answer", "ref": 4, "job_id": 7}))
        wrong_type = await _reply(ws)
        assert wrong_type["detail"] == "a answer message needs 'job_id' as a string"
        await ws.send(json.dumps({"type": "command", "ref": 5, "job_id": "nope", "command": "x"}))
        assert (await _reply(ws))["error"] in ("bad_request", "not_found")
        # Still open and answering.
        await ws.send(json.dumps({"type": "ping", "ref": 6}))
        assert await _reply(ws) == {"ref": 6, "ok": True, "pong": True}


async def test_a_flood_is_cut_with_1008_and_others_carry_on(server: Listening) -> None:
    async with websockets.connect(_url(server, "viewer")) as bystander:
        assert (await receive(bystander))["type"] == "snapshot"
        async with websockets.connect(_url(server)) as flooder:
            await receive(flooder)
            for i in range(500):
                await flooder.send(json.dumps({"type": "ping", "ref": i}))
            replies = 0
            with pytest.raises(websockets.ConnectionClosed) as closed:
                while True:
                    if (await receive(flooder))["type"] == "reply":
                        replies += 1
            frame = closed.value.rcvd
            assert frame is not None and frame.code == 1008
            assert frame.reason == "more than 5 messages per second"
            assert BURST <= replies < 100, "the burst is answered, the flood is not"
        await _service_carries_on(server, bystander)
