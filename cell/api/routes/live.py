"""Websocket /api/v1/cell/live: the cell's telemetry, latest state first, then each change.

Messages are `{type, seq: null, ts, data}` with type `cell` (devices and their links, arm
pose, gripper, fixture, sim time) or `frame` (a new camera frame or vision overlay: id,
timestamps, size; the image is GET /api/v1/cell/frame.png). They are state, not events:
unsequenced, never persisted, each replacing the last of its type, so a client that
reconnects just gets the current state again. Job events stay on /api/v1/ws.

Admission is /api/v1/ws's (`admit`): Origin, token and the bad-token rate limit.
"""

from __future__ import annotations

import asyncio
import contextlib
import json

from fastapi import APIRouter, WebSocket, WebSocketDisconnect

from cell.api.routes.ws import admit
from cell.supervisor.telemetry import CellTelemetry, TelemetrySubscription

router = APIRouter(tags=["websocket"])

MAX_MESSAGE_BYTES = 256
PONG = json.dumps({"type": "pong", "seq": None, "data": {}})


async def _forward(
    websocket: WebSocket, subscription: TelemetrySubscription, lock: asyncio.Lock
) -> None:
    while True:
        message = await subscription.next()
        async with lock:
            await websocket.send_text(json.dumps(message, separators=(",", ":")))


@router.websocket("/cell/live")
async def cell_live(websocket: WebSocket, token: str | None = None) -> None:
    telemetry: CellTelemetry = websocket.app.state.telemetry
    if await admit(websocket, token) is None:
        return
    with telemetry.subscribe() as subscription:
        lock = asyncio.Lock()
        forward = asyncio.create_task(_forward(websocket, subscription, lock))
        try:
            # The client only sends keepalive pings (answered, so a silent link shows).
            while True:
                receive = asyncio.create_task(websocket.receive_text())
                done, _ = await asyncio.wait(
                    {receive, forward}, return_when=asyncio.FIRST_COMPLETED
                )
                if receive not in done:
                    receive.cancel()
                    return
                if len(receive.result()) > MAX_MESSAGE_BYTES:
                    await websocket.close(code=1009, reason="only pings are expected")
                    return
                async with lock:
                    await websocket.send_text(PONG)
        except (WebSocketDisconnect, RuntimeError):
            return
        finally:
            forward.cancel()
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await forward
