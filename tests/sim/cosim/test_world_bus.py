"""The world's end of the bus: the handshake, bad frames, and the camera's scenes."""

from __future__ import annotations

import asyncio

import pytest
from cosim_kit import COSIM, address

from sim.cosim import scene
from sim.cosim.connection import WorldLink, WorldRefused
from sim.cosim.protocol import (
    PROTOCOL_VERSION,
    Error,
    FrameReader,
    Hello,
    Message,
    Refused,
    SceneReply,
    SceneRequest,
    Welcome,
    encode,
)
from sim.cosim.world_server import WorldServer

LIMIT = COSIM.max_frame_bytes


async def exchange(world: WorldServer, *sends: bytes) -> list[Message]:
    """Send raw bytes, each after the world's answer to the one before; everything the
    world answers until it closes the link."""
    reader, writer = await asyncio.open_connection("127.0.0.1", world.port)
    frames = FrameReader(LIMIT)
    received: list[Message] = []
    async with asyncio.timeout(30):
        for data in sends:
            writer.write(data)
            await writer.drain()
            if data is not sends[-1]:
                while not (got := frames.messages(await reader.read(65536))):
                    pass
                received += got
        while chunk := await reader.read(65536):
            received += frames.messages(chunk)
    writer.close()
    return received


def hello(role: str = "gripper", version: int = PROTOCOL_VERSION) -> bytes:
    return encode(Hello(version=version, role=role, inputs=8), LIMIT)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("data", "words"),
    [
        (b"\x00\x00\x00\x05{oops", "bad frame"),
        (b"\xff\xff\xff\xff", "exceeds the limit"),
        (encode(SceneRequest(id=1), LIMIT), "a device opens with 'hello', not 'scene'"),
    ],
)
async def test_a_bad_opening_is_answered_with_an_error_and_the_link_closed(
    stepped_world: WorldServer, data: bytes, words: str
) -> None:
    (answer,) = await exchange(stepped_world, data)
    assert isinstance(answer, Error)
    assert words in answer.message


async def test_another_protocol_version_is_refused(stepped_world: WorldServer) -> None:
    (answer,) = await exchange(stepped_world, hello(version=PROTOCOL_VERSION + 1))
    assert isinstance(answer, Refused)
    assert f"version {PROTOCOL_VERSION + 1} is not supported" in answer.reason


async def test_a_bad_frame_after_the_welcome_drops_that_device_only(
    stepped_world: WorldServer,
) -> None:
    world = stepped_world
    answers = await exchange(world, hello(), b"\x00\x00\x00\x02[]")
    assert isinstance(answers[0], Welcome) and answers[0].axes == ["A", "B", "C", "D"]
    assert isinstance(answers[1], Error) and "bad frame" in answers[1].message
    assert not world.controllers["gripper"].connected
    await world.step(3)  # the world carries on; a new gripper may join
    link = await WorldLink.connect(address(world), "gripper", COSIM, inputs=8)
    assert link.welcome.step == world.engine.steps
    with pytest.raises(WorldRefused, match="a gripper device is already connected"):
        await WorldLink.connect(address(world), "gripper", COSIM, inputs=8)


async def test_the_camera_gets_the_world_scene(running_world: WorldServer) -> None:
    link = await WorldLink.connect(address(running_world), "camera", COSIM)
    link.listen(lambda message: None)
    reply = await link.request(SceneRequest(id=link.next_id()), SceneReply)
    state = scene.decode(reply.scene)
    assert {part.name for part in state.parts} == set(running_world.engine.world.parts)
    assert 0 < state.t <= running_world.engine.now
