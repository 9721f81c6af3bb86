"""Websocket fan-out: one encoding per event, and a slow client never holds up the others.

A client whose queue overflows is closed with 1013 and reconnects with its last seq; it
then gets the rest from the store, without a gap or a duplicate.
"""

from __future__ import annotations

import asyncio
import json
import secrets
from collections.abc import AsyncIterator
from pathlib import Path

import pytest
import websockets
from cellkit import TOKENS, Cell, plain_world, settings_for
from fakes import FakeFinder, fake_devices

from cell.grasp.parts import load_parts
from cell.serve import Listening, serve_http
from cell.service import build_service
from cell.store.bus import EventBus
from cell.store.store import Store
from cell.supervisor.adapters import PlannerGrasper, mip_sequencer

QUEUE = 8
BLOB_CHARS = 64_000
MAX_PUBLISHES = 2000


@pytest.fixture
async def store(tmp_path: Path) -> AsyncIterator[Store]:
    s = await Store.open(f"sqlite:///{tmp_path / 'db' / 'flexcell.db'}")
    yield s
    await s.close()


@pytest.fixture
async def small_queue_cell(tmp_path: Path) -> AsyncIterator[Cell]:
    settings = settings_for(tmp_path)
    settings = settings.model_copy(
        update={"api": settings.api.model_copy(update={"websocket_queue": QUEUE})}
    )
    world = plain_world()
    service = await build_service(
        settings,
        fake_devices(world),
        FakeFinder(world),
        PlannerGrasper(load_parts(), settings.grasp),
        mip_sequencer(settings.solver),
    )
    yield Cell(world, service, settings)
    await service.close()


@pytest.fixture
async def server(small_queue_cell: Cell) -> AsyncIterator[Listening]:
    async with serve_http(small_queue_cell.service.app, "127.0.0.1", 0) as listening:
        yield listening


async def test_every_subscriber_gets_the_same_event_encoded_once(store: Store) -> None:
    bus = EventBus(store)
    job = await store.run(store.repo.create_job, "p", {}, "x", "Idle")
    with bus.subscribe() as a, bus.subscribe() as b:
        published, _ = await bus.publish(job.id, "note", {"text": "hi"})
        got_a, got_b = a.queue.get_nowait(), b.queue.get_nowait()
    assert got_a is got_b is published
    assert published.wire is got_b.wire  # cached: encoded once however many clients
    assert json.loads(published.wire) == published.message()
    assert json.loads(published.wire)["data"] == {
        "text": "hi",
        "job_id": job.id,
        "job_seq": 1,
    }


async def test_an_overflowing_subscriber_does_not_hold_up_the_others(store: Store) -> None:
    bus = EventBus(store, queue_size=2)
    slow, fast = bus.subscribe(), bus.subscribe()
    seen = []
    for i in range(5):
        await bus.publish(None, "device", {"i": i})
        seen.append(fast.queue.get_nowait().data["i"])
    assert seen == [0, 1, 2, 3, 4] and not fast.overflowed.is_set()
    assert slow.overflowed.is_set()
    # It keeps what it had; nothing after the overflow is queued (it will catch up).
    assert [slow.queue.get_nowait().data["i"] for _ in range(2)] == [0, 1]
    assert slow.queue.empty()


async def _connect(url: str, max_queue: int = 16) -> websockets.ClientConnection:
    ws = await websockets.connect(url, compression=None, max_size=None, max_queue=max_queue)
    snapshot = json.loads(await asyncio.wait_for(ws.recv(), 10))
    assert snapshot["type"] == "snapshot"
    return ws


async def test_slow_client_is_cut_off_with_1013_and_catches_up_others_unaffected(
    small_queue_cell: Cell, server: Listening
) -> None:
    bus = small_queue_cell.bus
    url = f"ws://127.0.0.1:{server.port}/api/v1/ws?token={TOKENS['viewer']}"
    fast = await _connect(url)
    # max_queue=1: the client stops reading its socket after one frame it has not consumed.
    slow = await _connect(url, max_queue=1)
    subscribers = bus.subscriber_count
    fast_seqs: list[int] = []  # of our blobs; the cell publishes device events as well
    last: list[int] = []
    fast_done = asyncio.Event()

    async def read_fast() -> None:
        async for raw in fast:
            message = json.loads(raw)
            if message["type"] == "blob":
                fast_seqs.append(message["seq"])
            if last and message["seq"] >= last[0]:
                fast_done.set()

    reader = asyncio.create_task(read_fast())
    published: list[int] = []
    blob = secrets.token_urlsafe(BLOB_CHARS)  # incompressible-ish, fills buffers quickly
    for i in range(MAX_PUBLISHES):
        event, _ = await bus.publish(None, "blob", {"i": i, "blob": blob})
        published.append(event.seq)
        if bus.subscriber_count < subscribers:
            break
    assert bus.subscriber_count == subscribers - 1, "the slow client was never cut off"
    # More events after the cut: the fast client gets them, the slow one must catch up.
    for i in range(3):
        event, _ = await bus.publish(None, "blob", {"i": i, "blob": "tail"})
        published.append(event.seq)

    last.append(published[-1])
    if fast_seqs and fast_seqs[-1] >= last[0]:
        fast_done.set()
    await asyncio.wait_for(fast_done.wait(), 30)
    assert fast_seqs == published

    slow_seqs: list[int] = []
    last_seq = 0
    with pytest.raises(websockets.ConnectionClosed) as closed:
        while True:
            message = json.loads(await asyncio.wait_for(slow.recv(), 30))
            last_seq = message["seq"]
            if message["type"] == "blob":
                slow_seqs.append(last_seq)
    assert closed.value.rcvd is not None and closed.value.rcvd.code == 1013
    assert slow_seqs == published[: len(slow_seqs)] and len(slow_seqs) < len(published)
    async with websockets.connect(
        f"{url}&last_seq={last_seq}", compression=None, max_size=None
    ) as again:
        assert json.loads(await asyncio.wait_for(again.recv(), 10))["type"] == "snapshot"
        while last_seq < published[-1]:
            message = json.loads(await asyncio.wait_for(again.recv(), 10))
            last_seq = message["seq"]
            if message["type"] == "blob":
                slow_seqs.append(last_seq)
    assert slow_seqs == published
    reader.cancel()
    await fast.close()
