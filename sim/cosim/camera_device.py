"""The camera process's device: the emulated camera's HTTP server over a mirror of the world.

    async with CameraDevice(fetch_scene, settings, layout, dims) as camera:
        camera.port        # GET /frame, GET /intrinsics (sim.camera_server)
        camera.faults      # sim.faults.FrameFaults: black or missing frames

Each grab asks the world for its scene (`fetch_scene`, the world link), applies it to a
SceneMirror and renders it with SimCamera at the mirrored robot's camera pose; the frame's
timestamp is the scene's sim time. Every PyBullet call (building the mirror, applying a
scene, rendering, closing) runs on ONE dedicated thread, the one that owns the mirror's
client: the event loop stays free to serve other requests and to talk to the world while a
frame renders, and concurrent grabs are serialised there, each scene applied and rendered
as a pair.
"""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Callable
from concurrent.futures import ThreadPoolExecutor
from types import TracebackType
from typing import TypeVar

import structlog

from drivers.devices.interfaces import Frame, Intrinsics
from plans.layout import CellLayout
from sim.camera import SimCamera, camera_intrinsics
from sim.camera_server import CameraServer
from sim.cosim.scene import SceneMirror, SceneState
from sim.faults import FrameFaults
from sim.part_dims import PartDims
from sim.settings import SimSettings

log = structlog.get_logger(__name__)

FetchScene = Callable[[], Awaitable[SceneState]]
T = TypeVar("T")


class CameraDevice:
    def __init__(
        self,
        fetch_scene: FetchScene,
        settings: SimSettings,
        layout: CellLayout,
        dims: PartDims,
        camera_size: tuple[int, int] = (640, 480),
    ) -> None:
        """Serves on settings.host, port settings.ports.camera (0: any free port)."""
        self._fetch_scene = fetch_scene
        self._settings = settings
        self._layout = layout
        self._dims = dims
        self.intrinsics = camera_intrinsics(*camera_size)
        self.server = CameraServer(
            self._render, self._intrinsics, host=settings.host, port=settings.ports.camera
        )
        self._executor: ThreadPoolExecutor | None = None
        self._mirror: SceneMirror | None = None
        self._camera: SimCamera | None = None

    @property
    def port(self) -> int:
        return self.server.port

    @property
    def faults(self) -> FrameFaults:
        return self.server.faults

    def _intrinsics(self) -> Intrinsics:
        return self.intrinsics

    async def _on_render_thread(self, fn: Callable[[], T]) -> T:
        if self._executor is None:
            raise RuntimeError("camera device is not started")
        return await asyncio.get_running_loop().run_in_executor(self._executor, fn)

    def _build(self) -> None:
        self._mirror = SceneMirror(self._settings, self._layout, self._dims)
        self._camera = SimCamera(self._mirror.client, self.intrinsics)

    def _apply_and_render(self, state: SceneState) -> Frame:
        if self._mirror is None or self._camera is None:
            raise RuntimeError("camera device is not started")
        self._mirror.apply(state)
        image = self._camera.render(self._mirror.camera_matrix()).bgr
        return Frame(image=image, timestamp_s=state.t, intrinsics=self.intrinsics)

    async def _render(self) -> Frame:
        state = await self._fetch_scene()
        return await self._on_render_thread(lambda: self._apply_and_render(state))

    async def start(self) -> None:
        self._executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix="camera-render")
        try:
            await self._on_render_thread(self._build)
            await self.server.start()
        except BaseException:
            await self.close()
            raise
        log.info(
            "cosim.camera_started",
            port=self.port,
            size=f"{self.intrinsics.width}x{self.intrinsics.height}",
        )

    def _close_mirror(self) -> None:
        if self._mirror is not None:
            self._mirror.close()
        self._mirror = None
        self._camera = None

    async def close(self) -> None:
        await self.server.stop()
        if self._executor is not None:
            await self._on_render_thread(self._close_mirror)
            self._executor.shutdown(wait=True)
            self._executor = None
        log.info("cosim.camera_closed")

    async def __aenter__(self) -> CameraDevice:
        await self.start()
        return self

    async def __aexit__(
        self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None
    ) -> None:
        await self.close()
