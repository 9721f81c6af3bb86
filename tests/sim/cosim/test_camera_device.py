"""The camera process's device: frames over HTTP rendered from a mirror of an engine's world."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import cv2
import httpx
import numpy as np
import numpy.typing as npt
import pytest

from drivers.rapid.speeddata import V500
from sim.camera import SimCamera, camera_intrinsics
from sim.cosim.camera_device import CameraDevice
from sim.cosim.scene import SceneState, capture
from sim.engine import SimEngine
from sim.operator import Operator
from sim.settings import PortSettings, SimSettings

POS1 = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)


class _World:
    """The world link, in process: every fetch captures the engine's world as it is now."""

    def __init__(self, engine: SimEngine) -> None:
        self.engine = engine
        self.fetches = 0
        self.broken = False

    async def fetch_scene(self) -> SceneState:
        self.fetches += 1
        if self.broken:
            raise ConnectionError("world link down")
        return capture(self.engine.world, self.engine.now)


@pytest.fixture
async def link(plain_engine: SimEngine) -> _World:
    move = asyncio.ensure_future(plain_engine.arm.move_abs_joints(POS1, V500))
    while not move.done():
        await plain_engine.run_for(0.1)
    await move
    return _World(plain_engine)


@pytest.fixture
async def camera(link: _World) -> AsyncIterator[CameraDevice]:
    e = link.engine
    settings = SimSettings(ports=PortSettings(camera=0))
    async with CameraDevice(link.fetch_scene, settings, e.layout, e.world.dims) as device:
        yield device


def _direct(engine: SimEngine) -> npt.NDArray[np.uint8]:
    w = engine.world
    return SimCamera(w.client, camera_intrinsics(640, 480)).render(w.camera_matrix()).bgr


def _png(response: httpx.Response) -> npt.NDArray[np.uint8]:
    assert response.status_code == 200, response.text
    assert response.headers["content-type"] == "image/png"
    image = cv2.imdecode(np.frombuffer(response.content, np.uint8), cv2.IMREAD_COLOR)
    assert image is not None
    return np.asarray(image, dtype=np.uint8)


def _http(camera: CameraDevice) -> httpx.AsyncClient:
    return httpx.AsyncClient(base_url=f"http://127.0.0.1:{camera.port}", timeout=30.0)


async def test_frames_are_the_worlds_frames(link: _World, camera: CameraDevice) -> None:
    e = link.engine
    async with _http(camera) as http:
        response = await http.get("/frame")
        at_pos1 = _png(response)
        assert np.array_equal(at_pos1, _direct(e))
        assert float(response.headers["x-sim-time"]) == pytest.approx(e.now, abs=1e-6)

        Operator(e).remove("shaft")
        await e.run_for(0.2)
        response = await http.get("/frame")
        without_shaft = _png(response)
        assert np.array_equal(without_shaft, _direct(e))
        assert not np.array_equal(without_shaft, at_pos1)
        assert float(response.headers["x-sim-time"]) == pytest.approx(e.now, abs=1e-6)

        frames = await asyncio.gather(*(http.get("/frame") for _ in range(3)))
        assert all(np.array_equal(_png(f), without_shaft) for f in frames)
    assert link.fetches == 5


async def test_intrinsics_are_the_configured_size(link: _World) -> None:
    e = link.engine
    settings = SimSettings(ports=PortSettings(camera=0))
    device = CameraDevice(link.fetch_scene, settings, e.layout, e.world.dims, (320, 240))
    async with device, _http(device) as http:
        intrinsics = (await http.get("/intrinsics")).json()
        assert (intrinsics["width"], intrinsics["height"]) == (320, 240)
        assert intrinsics["fx"] == camera_intrinsics(320, 240).fx
        assert _png(await http.get("/frame")).shape == (240, 320, 3)


async def test_frame_faults_and_a_broken_world_link(link: _World, camera: CameraDevice) -> None:
    async with _http(camera) as http:
        camera.faults.arm("black")
        camera.faults.arm("missing")
        assert not _png(await http.get("/frame")).any()
        missing = await http.get("/frame")
        assert missing.status_code == 503
        link.broken = True
        broken = await http.get("/frame")
        assert broken.status_code == 500 and "world link down" in broken.text
        link.broken = False
        assert np.array_equal(_png(await http.get("/frame")), _direct(link.engine))
    assert camera.faults.fired == ["black", "missing"]
