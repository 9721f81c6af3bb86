"""Fixtures of the fault tests: an echo upstream, proxies, and the emulated controllers."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import pytest
from echo_upstream import Echo
from proxy import LOOPBACK, FaultProxy, ProxyFactory

from drivers.galil.io_map import GRIPPER
from sim.arm_plant import KinematicArm
from sim.galil.kinematic_plant import KinematicPlant
from sim.galil.standalone import EmulatedGalil
from sim.rapid_server import RapidServer, RapidServerSettings


@pytest.fixture
async def echo() -> AsyncIterator[Echo]:
    upstream = Echo()
    upstream.server = await asyncio.start_server(upstream.serve, LOOPBACK, 0)
    upstream.port = int(upstream.server.sockets[0].getsockname()[1])
    yield upstream
    upstream.server.close()
    await upstream.server.wait_closed()


@pytest.fixture
async def make_proxy() -> AsyncIterator[ProxyFactory]:
    proxies: list[FaultProxy] = []

    async def start(upstream_port: int) -> FaultProxy:
        proxy = FaultProxy(upstream_port)
        await proxy.start()
        proxies.append(proxy)
        return proxy

    yield start
    for proxy in proxies:
        await proxy.close()


@pytest.fixture
async def echo_proxy(echo: Echo, make_proxy: ProxyFactory) -> FaultProxy:
    return await make_proxy(echo.port)


POS1 = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)


@pytest.fixture
def arm_plant() -> KinematicArm:
    return KinematicArm(POS1)


@pytest.fixture
async def rapid_server(arm_plant: KinematicArm) -> AsyncIterator[RapidServer]:
    settings = RapidServerSettings(port=0, receive_timeout_s=0.5)
    async with RapidServer(arm_plant, settings) as server:
        yield server


@pytest.fixture
async def rapid_proxy(rapid_server: RapidServer, make_proxy: ProxyFactory) -> FaultProxy:
    return await make_proxy(rapid_server.port)


@pytest.fixture
async def emulated_gripper() -> AsyncIterator[EmulatedGalil]:
    """The gripper's DMC-21x3 emulated on a kinematic plant, its fingers part-way open."""
    plant = KinematicPlant.for_controller(GRIPPER, start={"A": -3000, "B": 3000, "C": 3000})
    emulated = EmulatedGalil(plant, name="gripper")
    await emulated.start()
    yield emulated
    await emulated.close()


@pytest.fixture
async def galil_proxy(emulated_gripper: EmulatedGalil, make_proxy: ProxyFactory) -> FaultProxy:
    return await make_proxy(emulated_gripper.port)
