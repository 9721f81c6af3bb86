"""Live cell telemetry: the supervisor's cached device state as `cell` and `frame` messages.

A sampler reads the device manager's cache (never the devices: the work cycle owns them) at
a bounded rate and hands a message to every subscriber only when what it describes changed.
These are state, not history: each message replaces the previous one of its type, so they are
not persisted and carry no seq. The job event stream's gap-free catch-up by seq is untouched,
and a client that reconnects or falls behind simply gets the latest state (a subscriber's
queue keeps the newest messages and drops the oldest).

The `frame` message says a new camera frame (or vision overlay) exists; the page fetches the
image from GET /api/v1/cell/frame.png. An overlay is drawn on the frame the vision was given,
which is not always the last frame grabbed, so `OverlayClock` wraps the part finder and notes
the timestamp of the frame behind each overlay it returns.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
from collections import deque
from collections.abc import Callable, Sequence
from typing import Any

import structlog

from cell.settings import TelemetrySettings
from cell.supervisor.devices import DeviceManager
from cell.supervisor.ports import CrossHole, Detection, PartFinder, PlacementCheck, View
from drivers.devices.interfaces import Frame
from plans.model import Operation, Part

log = structlog.get_logger(__name__)

Message = dict[str, Any]


class OverlayClock:
    """Which frame each recent overlay was drawn on (by the overlay's identity)."""

    def __init__(self, remembered: int) -> None:
        self._seen: deque[tuple[bytes, float]] = deque(maxlen=remembered)

    def note(self, overlay_png: bytes | None, frame_timestamp_s: float) -> None:
        if overlay_png is not None:
            self._seen.append((overlay_png, frame_timestamp_s))

    def timestamp_of(self, overlay_png: bytes | None) -> float | None:
        if overlay_png is None:
            return None
        for png, stamp in reversed(self._seen):
            if png is overlay_png:
                return stamp
        return None

    def watch(self, finder: PartFinder) -> PartFinder:
        return _TimedFinder(finder, self)


class _TimedFinder:
    """The part finder, unchanged, noting the frame timestamp of every overlay it returns."""

    def __init__(self, inner: PartFinder, clock: OverlayClock) -> None:
        self._inner = inner
        self._clock = clock

    async def find(self, view: View, parts: Sequence[Part]) -> list[Detection]:
        found = await self._inner.find(view, parts)
        for detection in found:
            self._clock.note(detection.overlay_png, view.frame.timestamp_s)
        return found

    async def cross_hole(
        self, view: View, axis_xy: tuple[float, float], hole_z: float
    ) -> CrossHole | None:
        return await self._inner.cross_hole(view, axis_xy, hole_z)

    async def check_placement(
        self, view: View, operation: Operation, expected_mm: tuple[float, float, float]
    ) -> PlacementCheck:
        check = await self._inner.check_placement(view, operation, expected_mm)
        self._clock.note(check.overlay_png, view.frame.timestamp_s)
        return check


class TelemetrySubscription:
    def __init__(self, hub: CellTelemetry, size: int) -> None:
        self._hub = hub
        self._messages: deque[Message] = deque(maxlen=size)
        self._ready = asyncio.Event()

    def offer(self, message: Message) -> None:
        self._messages.append(message)
        self._ready.set()

    async def next(self) -> Message:
        while not self._messages:
            self._ready.clear()
            await self._ready.wait()
        return self._messages.popleft()

    def close(self) -> None:
        self._hub.unsubscribe(self)

    def __enter__(self) -> TelemetrySubscription:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class CellTelemetry:
    def __init__(
        self,
        devices: DeviceManager,
        settings: TelemetrySettings,
        sim_time: Callable[[], float] | None = None,
    ) -> None:
        self.devices = devices
        self.settings = settings
        self.overlays = OverlayClock(settings.overlays_remembered)
        self._sim_time = sim_time
        self._subscribers: set[TelemetrySubscription] = set()
        self._cell_state: dict[str, Any] | None = None
        self._frame_seen: Frame | None = None
        self._overlay_seen: bytes | None = None
        self._frame_id = 0
        self._latest: dict[str, Message] = {}
        self._task: asyncio.Task[None] | None = None

    @property
    def frame_id(self) -> int:
        """Counts the frames and overlays seen; 0 before the first."""
        return self._frame_id

    def overlay_timestamp_s(self) -> float | None:
        return self.overlays.timestamp_of(self.devices.last_overlay_png)

    def subscribe(self) -> TelemetrySubscription:
        """A subscription that first holds the latest message of each type."""
        self.publish(self.sample())
        subscription = TelemetrySubscription(self, self.settings.subscriber_queue)
        for message in self._latest.values():
            subscription.offer(message)
        self._subscribers.add(subscription)
        return subscription

    def unsubscribe(self, subscription: TelemetrySubscription) -> None:
        self._subscribers.discard(subscription)

    @property
    def subscriber_count(self) -> int:
        return len(self._subscribers)

    def sample(self) -> list[Message]:
        """Read the cache once; the messages for what changed since the last sample."""
        now = time.time()
        changed: list[Message] = []
        snapshot = self.devices.snapshot()
        if snapshot != self._cell_state:
            self._cell_state = snapshot
            data = dict(snapshot)
            data["sim_time_s"] = None if self._sim_time is None else round(self._sim_time(), 3)
            changed.append(self._message("cell", now, data))
        frame = self.devices.last_frame
        overlay = self.devices.last_overlay_png
        # By identity: the cycle stores a new object for every frame and every overlay.
        new = frame is not self._frame_seen or overlay is not self._overlay_seen
        if frame is not None and new:
            self._frame_seen, self._overlay_seen = frame, overlay
            self._frame_id += 1
            changed.append(
                self._message(
                    "frame",
                    now,
                    {
                        "id": self._frame_id,
                        "timestamp_s": frame.timestamp_s,
                        "width": frame.intrinsics.width,
                        "height": frame.intrinsics.height,
                        "overlay": overlay is not None,
                        "overlay_timestamp_s": self.overlays.timestamp_of(overlay),
                    },
                )
            )
        return changed

    def _message(self, kind: str, now: float, data: dict[str, Any]) -> Message:
        message: Message = {"type": kind, "seq": None, "ts": now, "data": data}
        self._latest[kind] = message
        return message

    def publish(self, messages: list[Message]) -> None:
        for message in messages:
            for subscriber in tuple(self._subscribers):
                subscriber.offer(message)

    async def _run(self) -> None:
        interval = 1.0 / self.settings.rate_hz
        while True:
            # Sampled with no subscriber too, so the latest state is ready for the next one.
            self.publish(self.sample())
            await asyncio.sleep(interval)

    def start(self) -> None:
        if self._task is None:
            self._task = asyncio.create_task(self._run(), name="cell-telemetry")
            log.info("telemetry_started", rate_hz=self.settings.rate_hz)

    async def stop(self) -> None:
        task, self._task = self._task, None
        if task is not None:
            task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await task
