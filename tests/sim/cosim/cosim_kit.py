"""What the co-simulation tests share: test timeouts, settings, the world's bus address."""

from __future__ import annotations

from sim.cosim.connection import Address
from sim.cosim.world_server import WorldServer
from sim.settings import CosimSettings, PortSettings, SimSettings

COSIM = CosimSettings(connect_timeout_s=5.0, handshake_timeout_s=5.0, tick_timeout_s=20.0)


def world_settings() -> SimSettings:
    return SimSettings(speed="max", ports=PortSettings(bus=0), cosim=COSIM)


def address(world: WorldServer) -> Address:
    return Address("127.0.0.1", world.port)
