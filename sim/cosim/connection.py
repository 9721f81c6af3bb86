"""One world-bus link over TCP, the same at both ends; and a device's way into the world.

`BusConnection` is an asyncio protocol: frames are split and decoded as bytes arrive and
handed to the link's handler in the same callback, so a lockstep tick is answered without
a task switch. Until a handler is set, messages wait in an inbox (`receive`): the
handshake reads the first one from there. A bad frame is answered with `error` and closes
the link; `lost` then says why.

`WorldLink.connect` is the device end: it retries until the world accepts (the world
process may start after its devices), says hello, and checks the welcome. Requests with
an `id` (a move, a scene, a ping) get their reply through `request`.
"""

from __future__ import annotations

import asyncio
import contextlib
import itertools
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeVar

import structlog

from sim.cosim.protocol import (
    PROTOCOL_VERSION,
    Error,
    FrameReader,
    Hello,
    Message,
    ProtocolError,
    Refused,
    Reply,
    Role,
    Welcome,
    check_version,
    encode,
)
from sim.settings import CosimSettings

log = structlog.get_logger(__name__)

Handler = Callable[[Message], None]
R = TypeVar("R", bound=Reply)


class LinkLost(ConnectionError):
    """The world-bus link closed (the reason says how)."""


class WorldUnreachable(ConnectionError):
    """No world answered at the address within the connect timeout."""


class WorldRefused(ConnectionError):
    """The world turned this device away (another one has its role, a version mismatch)."""


class BusConnection(asyncio.Protocol):
    def __init__(self, max_frame_bytes: int, name: str) -> None:
        self.name = name
        self._max = max_frame_bytes
        self._reader = FrameReader(max_frame_bytes)
        self._transport: asyncio.Transport | None = None
        self._handler: Handler | None = None
        self._inbox: deque[Message] = deque()
        self._arrived = asyncio.Event()
        self.lost: asyncio.Future[str] = asyncio.get_running_loop().create_future()
        """Resolves with the reason once the link is closed, from either end."""
        self._reason: str | None = None

    # --- asyncio.Protocol ---------------------------------------------------------------

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        assert isinstance(transport, asyncio.Transport)
        self._transport = transport

    def data_received(self, data: bytes) -> None:
        reader = self._reader
        reader.feed(data)
        while self._transport is not None and not self._transport.is_closing():
            try:
                message = reader.take()
                if message is None:
                    return
                if self._handler is None:
                    self._inbox.append(message)
                    self._arrived.set()
                else:
                    self._handler(message)
            except ProtocolError as exc:
                self.fail(str(exc))
                return

    def connection_lost(self, exc: Exception | None) -> None:
        if self._reason is None:
            cut = self._reader.pending_bytes
            self._reason = (
                f"connection lost: {exc}"
                if exc is not None
                else f"the peer closed the link{f' mid-frame ({cut} bytes)' if cut else ''}"
            )
        self._transport = None
        self._arrived.set()
        if not self.lost.done():
            self.lost.set_result(self._reason)

    # --- use ----------------------------------------------------------------------------

    @property
    def open(self) -> bool:
        return self._transport is not None and not self._transport.is_closing()

    def send(self, message: Message) -> None:
        """Queue one frame (a no-op once the link is closing: `lost` tells the owner)."""
        if self._transport is not None and not self._transport.is_closing():
            self._transport.write(encode(message, self._max))

    def set_handler(self, handler: Handler) -> None:
        """Route messages to `handler` from now on, those waiting in the inbox first."""
        self._handler = handler
        while self._inbox and self.open:
            try:
                handler(self._inbox.popleft())
            except ProtocolError as exc:
                self.fail(str(exc))
                return

    async def receive(self, timeout_s: float) -> Message:
        """The next message (before a handler is set): the handshake."""
        async with asyncio.timeout(timeout_s):
            while not self._inbox:
                if self.lost.done():
                    raise LinkLost(f"{self.name}: {self.lost.result()}")
                self._arrived.clear()
                await self._arrived.wait()
        return self._inbox.popleft()

    def fail(self, reason: str) -> None:
        """Tell the peer what went wrong, then close the link."""
        log.error("cosim.link_failed", link=self.name, reason=reason)
        self.close(reason, tell_peer=True)

    def close(self, reason: str = "closed by this end", tell_peer: bool = False) -> None:
        """Close the link (`tell_peer`: say why first, with an `error` frame)."""
        if tell_peer:
            self.send(Error(message=reason))
        if self._reason is None:
            self._reason = reason
        if self._transport is not None:
            self._transport.close()


@dataclass(frozen=True)
class Address:
    host: str
    port: int

    @classmethod
    def parse(cls, text: str) -> Address:
        host, sep, port = text.strip().rpartition(":")
        if not sep or not host or not port.isdigit() or not 0 < int(port) <= 65535:
            raise ValueError(f"world address {text!r} is not HOST:PORT (e.g. 127.0.0.1:2390)")
        return cls(host, int(port))

    def __str__(self) -> str:
        return f"{self.host}:{self.port}"


class WorldLink:
    """A device's link to the world: pushes go to `on_push`, replies to `request`."""

    def __init__(self, connection: BusConnection, welcome: Welcome, settings: CosimSettings):
        self.connection = connection
        self.welcome = welcome
        self._settings = settings
        self._ids = itertools.count(1)
        self._waiting: dict[int, asyncio.Future[Reply]] = {}
        self._on_push: Handler | None = None
        connection.lost.add_done_callback(self._fail_waiting)

    @classmethod
    async def connect(
        cls, address: Address, role: Role, settings: CosimSettings, inputs: int = 0
    ) -> WorldLink:
        """Reach the world (retrying until `connect_timeout_s`) and join it as `role`."""
        loop = asyncio.get_running_loop()
        deadline = time.monotonic() + settings.connect_timeout_s
        name = f"{role}->world"
        while True:
            try:
                _, connection = await loop.create_connection(
                    lambda: BusConnection(settings.max_frame_bytes, name),
                    address.host,
                    address.port,
                )
                break
            except OSError as exc:
                if time.monotonic() + settings.connect_retry_s > deadline:
                    raise WorldUnreachable(
                        f"no world at {address} after {settings.connect_timeout_s:g} s: {exc}"
                    ) from None
                await asyncio.sleep(settings.connect_retry_s)
        try:
            connection.send(Hello(version=PROTOCOL_VERSION, role=role, inputs=inputs))
            try:
                answer = await connection.receive(settings.handshake_timeout_s)
            except TimeoutError:
                raise WorldUnreachable(
                    f"the world at {address} did not welcome the {role} within "
                    f"{settings.handshake_timeout_s:g} s"
                ) from None
            if isinstance(answer, Refused):
                raise WorldRefused(f"the world at {address} refused the {role}: {answer.reason}")
            if isinstance(answer, Error):
                raise WorldRefused(f"the world at {address} said: {answer.message}")
            if not isinstance(answer, Welcome):
                raise ProtocolError(f"expected a welcome from the world, got {answer.op!r}")
            check_version(answer.version)
            if answer.role != role:
                raise ProtocolError(f"the world welcomed a {answer.role}, not a {role}")
        except BaseException:
            connection.close()
            raise
        log.info("cosim.joined_world", role=role, world=str(address), step=answer.step)
        return cls(connection, answer, settings)

    def listen(self, on_push: Handler) -> None:
        """Start handling the world's messages (pushes to `on_push`)."""
        self._on_push = on_push
        self.connection.set_handler(self._dispatch)

    def send(self, message: Message) -> None:
        self.connection.send(message)

    def next_id(self) -> int:
        return next(self._ids)

    async def request(
        self,
        message: Message,
        reply: type[R] | tuple[type[R], ...],
        bounded: bool = True,
    ) -> R:
        """Send a message carrying `id` and await the world's reply to it, at most
        `request_timeout_s` (a motion takes as long as it takes: `bounded` False)."""
        request_id = getattr(message, "id", None)
        if not isinstance(request_id, int):
            raise TypeError(f"{message.op!r} carries no request id")
        if not self.connection.open:
            raise LinkLost(f"{self.connection.name}: {self._lost_reason()}")
        future: asyncio.Future[Reply] = asyncio.get_running_loop().create_future()
        self._waiting[request_id] = future
        try:
            self.send(message)
            async with asyncio.timeout(self._settings.request_timeout_s if bounded else None):
                answer = await future
        except TimeoutError:
            raise LinkLost(
                f"the world did not answer {message.op!r} within "
                f"{self._settings.request_timeout_s:g} s"
            ) from None
        finally:
            self._waiting.pop(request_id, None)
        if not isinstance(answer, reply):
            raise ProtocolError(f"the world answered {message.op!r} with {answer.op!r}")
        return answer

    async def wait_lost(self) -> str:
        return await asyncio.shield(self.connection.lost)

    def close(self) -> None:
        self.connection.close()

    def _dispatch(self, message: Message) -> None:
        if isinstance(message, Error):
            self.connection.close(f"the world reported: {message.message}")
            return
        request_id = getattr(message, "id", None)
        if isinstance(request_id, int):
            future = self._waiting.get(request_id)
            if future is None:
                raise ProtocolError(f"a {message.op!r} answers request {request_id}, not sent")
            if not future.done():
                future.set_result(message)  # type: ignore[arg-type]
            return
        if self._on_push is None:
            raise ProtocolError(f"unexpected {message.op!r} from the world")
        self._on_push(message)

    def _lost_reason(self) -> str:
        lost = self.connection.lost
        return lost.result() if lost.done() else "closing"

    def _fail_waiting(self, lost: asyncio.Future[str]) -> None:
        for future in self._waiting.values():
            if not future.done():
                future.set_exception(LinkLost(f"{self.connection.name}: {lost.result()}"))


async def close_quietly(connection: BusConnection, timeout_s: float = 1.0) -> None:
    connection.close()
    with contextlib.suppress(TimeoutError):
        async with asyncio.timeout(timeout_s):
            await asyncio.shield(connection.lost)
