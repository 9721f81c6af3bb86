"""The emulated camera's HTTP server (127.0.0.1, any port; port 0 picks a free one).

    GET /intrinsics -> 200 application/json
        {"width", "height", "fx", "fy", "cx", "cy", "distortion": [k1, k2, p1, p2, k3]}
    GET /frame      -> 200 image/png (BGR frame as PNG), header X-Sim-Time: <sim seconds>

Anything else: 404 (unknown path) or 405 (not GET). One request per connection. Rendering
happens where the PyBullet client lives: the server only awaits the `render` coroutine the
sim cell provides (it hops to the sim loop's thread) and encodes the PNG in a worker thread.
Faults armed in `faults` (sim.faults.FrameFaults) make the next grabs a black frame, or a
503 with no frame (the acquisition timed out).
"""

from __future__ import annotations

import asyncio
import json
from collections.abc import Awaitable, Callable

import cv2
import numpy as np
import numpy.typing as npt
import structlog

from drivers.devices.interfaces import Frame, Intrinsics
from sim.faults import MISSING_FRAME_TEXT, FrameFaults

log = structlog.get_logger(__name__)

RenderFn = Callable[[], Awaitable[Frame]]
MAX_REQUEST_BYTES = 8192
READ_TIMEOUT_S = 5.0
_REASONS = {
    200: "OK",
    400: "Bad Request",
    404: "Not Found",
    405: "Method Not Allowed",
    500: "Internal Server Error",
    503: "Service Unavailable",
}


def intrinsics_json(intrinsics: Intrinsics) -> bytes:
    return json.dumps(
        {
            "width": intrinsics.width,
            "height": intrinsics.height,
            "fx": intrinsics.fx,
            "fy": intrinsics.fy,
            "cx": intrinsics.cx,
            "cy": intrinsics.cy,
            "distortion": list(intrinsics.distortion),
        }
    ).encode()


def encode_png(image: npt.NDArray[np.uint8]) -> bytes:
    ok, buf = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, 1])
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return bytes(buf.tobytes())


class CameraServer:
    def __init__(
        self,
        render: RenderFn,
        intrinsics: Callable[[], Intrinsics],
        host: str = "127.0.0.1",
        port: int = 0,
    ) -> None:
        self._render = render
        self._intrinsics = intrinsics
        self._host = host
        self._port = port
        self._server: asyncio.Server | None = None
        self.faults = FrameFaults()

    @property
    def port(self) -> int:
        if self._server is None or not self._server.sockets:
            raise RuntimeError("camera server is not running")
        return int(self._server.sockets[0].getsockname()[1])

    async def start(self) -> None:
        self._server = await asyncio.start_server(self._handle, self._host, self._port)
        log.info("camera_server.listening", host=self._host, port=self.port)

    async def stop(self) -> None:
        if self._server is not None:
            self._server.close()
            await self._server.wait_closed()
            self._server = None

    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        try:
            status, ctype, body, extra = await self._respond(reader)
        except Exception as exc:  # a failed render must not kill the server
            log.exception("camera_server.error", error=str(exc))
            status, ctype, body, extra = 500, "text/plain", str(exc).encode(), {}
        head = [
            f"HTTP/1.1 {status} {_REASONS[status]}",
            f"Content-Type: {ctype}",
            f"Content-Length: {len(body)}",
            "Connection: close",
        ]
        head += [f"{k}: {v}" for k, v in extra.items()]
        try:
            writer.write(("\r\n".join(head) + "\r\n\r\n").encode() + body)
            await writer.drain()
        except ConnectionError:
            pass
        finally:
            writer.close()

    async def _respond(
        self, reader: asyncio.StreamReader
    ) -> tuple[int, str, bytes, dict[str, str]]:
        try:
            raw = await asyncio.wait_for(reader.readuntil(b"\r\n\r\n"), READ_TIMEOUT_S)
        except (asyncio.IncompleteReadError, asyncio.LimitOverrunError, TimeoutError):
            return 400, "text/plain", b"malformed request", {}
        if len(raw) > MAX_REQUEST_BYTES:
            return 400, "text/plain", b"request too large", {}
        parts = raw.split(b"\r\n", 1)[0].decode("latin-1").split()
        if len(parts) != 3:
            return 400, "text/plain", b"malformed request line", {}
        method, target = parts[0], parts[1].split("?", 1)[0]
        if target not in ("/intrinsics", "/frame"):
            return 404, "text/plain", f"no such resource {target}".encode(), {}
        if method != "GET":
            return 405, "text/plain", b"only GET", {}
        if target == "/intrinsics":
            return 200, "application/json", intrinsics_json(self._intrinsics()), {}
        fault = self.faults.next_grab()
        if fault == "missing":
            return 503, "text/plain", MISSING_FRAME_TEXT.encode(), {}
        frame = await self._render()
        image = np.zeros_like(frame.image) if fault == "black" else frame.image
        png = await asyncio.to_thread(encode_png, image)
        return 200, "image/png", png, {"X-Sim-Time": f"{frame.timestamp_s:.6f}"}
