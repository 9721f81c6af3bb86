"""Device faults armed in the emulators (sim.faults), one test per kind, through the servers
and the host's own drivers where there is a server, and the plant where the fault is
physical. Each fault fires as many times as armed and is then gone."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import numpy as np
import pybullet as p
import pytest
from test_grasp import _arm_to, _down, _step_until, grasp_shaft

from drivers.devices.camera import CameraError, HttpCamera
from drivers.devices.interfaces import Frame, Intrinsics
from drivers.devices.settings import HttpCameraSettings
from drivers.galil.client import GalilClient
from drivers.galil.errors import GalilCommandError
from drivers.galil.io_map import GRIPPER
from drivers.galil.protocol import ERROR_TEXTS
from sim.camera_server import CameraServer
from sim.cell_process import SimCellProcess
from sim.engine import SimEngine
from sim.faults import MISSING_FRAME_TEXT, FrameFaults, TactileFault
from sim.galil.faults import CommandFaults
from sim.galil.kinematic_plant import KinematicPlant
from sim.galil.standalone import EmulatedGalil
from sim.operator import Operator
from sim.truth import GroundTruth

pytestmark = pytest.mark.timeout(120)

INTRINSICS = Intrinsics(width=32, height=24, fx=30.0, fy=30.0, cx=16.0, cy=12.0)


# -- the DMC: `?` and TC1 ---------------------------------------------------------------------


@pytest.fixture
async def galil() -> AsyncIterator[tuple[EmulatedGalil, GalilClient]]:
    plant = KinematicPlant.for_controller(GRIPPER, start={}, contacts=[])
    async with EmulatedGalil(plant, name="gripper") as emulated:
        client = GalilClient("127.0.0.1", emulated.port, name="gripper")
        async with client:
            yield emulated, client


async def test_an_armed_refusal_answers_question_mark_and_tc1_once(
    galil: tuple[EmulatedGalil, GalilClient],
) -> None:
    emulated, client = galil
    emulated.controller.faults.refuse("sh a", 20)
    await client.command("SH B")  # another command is not refused
    with pytest.raises(GalilCommandError) as refused:
        await client.command("SH A")
    assert (refused.value.code, refused.value.text) == (20, ERROR_TEXTS[20])
    assert refused.value.command == "SH A"
    await client.command("SH A")  # fired once: the next one runs
    assert emulated.controller.faults.fired == ["SH A"]
    assert emulated.controller.faults.armed == 0


async def test_a_refusal_armed_twice_fires_twice_and_stops_the_line(
    galil: tuple[EmulatedGalil, GalilClient],
) -> None:
    emulated, client = galil
    emulated.controller.faults.refuse("XQ #PREGRSP", 10, count=2)
    for _ in range(2):
        with pytest.raises(GalilCommandError) as refused:
            await client.commands("CB 4;XQ #PREGRSP;SB 4")
        assert refused.value.code == 10
    # The commands after the refused one in the line did not run: output 4 stays clear.
    assert await client.number("@OUT[4]") == 0
    assert emulated.controller.faults.armed == 0


def test_a_refusal_names_what_is_wrong_with_it() -> None:
    faults = CommandFaults("gripper")
    with pytest.raises(ValueError, match="no TC1 code 14"):
        faults.refuse("XQ", 14)
    with pytest.raises(ValueError, match="needs a command prefix"):
        faults.refuse("  ", 10)
    with pytest.raises(ValueError, match="count must be a positive integer"):
        faults.refuse("XQ", 10, count=0)
    assert faults.refusal("XQ #INIT") is None


# -- the camera: black and missing frames ------------------------------------------------------


@pytest.fixture
async def camera() -> AsyncIterator[tuple[CameraServer, HttpCamera]]:
    image = np.full((INTRINSICS.height, INTRINSICS.width, 3), 120, dtype=np.uint8)

    async def render() -> Frame:
        return Frame(image=image, timestamp_s=1.5, intrinsics=INTRINSICS)

    server = CameraServer(render, lambda: INTRINSICS)
    await server.start()
    camera = HttpCamera(HttpCameraSettings(port=server.port))
    await camera.connect()
    yield server, camera
    await camera.close()
    await server.stop()


async def test_black_frames_then_real_ones(camera: tuple[CameraServer, HttpCamera]) -> None:
    server, driver = camera
    server.faults.arm("black", 2)
    frames = [await driver.grab() for _ in range(3)]
    assert [int(f.image.max()) for f in frames] == [0, 0, 120]
    # A black frame is a whole frame: its size and sim time are a real grab's.
    assert frames[0].image.shape == frames[2].image.shape
    assert frames[0].timestamp_s == 1.5
    assert server.faults.fired == ["black", "black"]


async def test_a_missing_frame_is_a_503_then_frames_again(
    camera: tuple[CameraServer, HttpCamera],
) -> None:
    server, driver = camera
    server.faults.arm("missing")
    with pytest.raises(CameraError, match=r"GET .*/frame.*503") as missing:
        await driver.grab()
    # The server answered (no transport failure): the supervisor grabs again, not reconnects.
    assert not isinstance(missing.value.__cause__, OSError)
    assert int((await driver.grab()).image.max()) == 120
    assert server.faults.armed == 0


async def test_a_missing_frame_says_why(camera: tuple[CameraServer, HttpCamera]) -> None:
    server, _ = camera
    server.faults.arm("missing")
    reader, writer = await asyncio.open_connection("127.0.0.1", server.port)
    writer.write(b"GET /frame HTTP/1.1\r\nHost: x\r\n\r\n")
    reply = await reader.read()
    writer.close()
    assert reply.startswith(b"HTTP/1.1 503 Service Unavailable\r\n")
    assert reply.endswith(MISSING_FRAME_TEXT.encode())


def test_frame_faults_name_what_is_wrong_with_them() -> None:
    faults = FrameFaults()
    with pytest.raises(ValueError, match="unknown frame fault 'blurred'"):
        faults.arm("blurred")
    with pytest.raises(ValueError, match="count must be a positive integer"):
        faults.arm("black", -1)
    assert faults.next_grab() is None


# -- the gripper: dead pads, a slipping part ---------------------------------------------------


def _tactile(e: SimEngine) -> list[int]:
    return [e.gripper.digital_input(n) for n in (1, 2, 3)]


async def test_dead_pads_read_no_contact_for_one_grasp(plain_engine: SimEngine) -> None:
    e = plain_engine
    e.gripper.tactile_fault.arm(grasps=1)
    await grasp_shaft(e)
    # The fingers hold the shaft as ever; only the inputs say nothing touches.
    assert await _step_until(e, lambda: e.gripper.held_part == "shaft", 12.0)
    await e.run_for(0.5)
    assert e.gripper.pad_pressed("A")
    assert _tactile(e) == [1, 1, 1]
    # Motors off (the release) ends the grasp, and the fault with it.
    for axis in "ABC":
        e.gripper.command(axis, e.gripper.position(axis), False)
    await e.run_for(0.1)
    assert e.gripper.tactile_fault.fired == 1 and not e.gripper.tactile_fault.dead
    # The dropped shaft rolls a little (on its base's rim, about 5 s here): grasped again
    # once it lies still.
    assert await _step_until(e, lambda: _at_rest(e, "shaft"), 8.0)
    await grasp_shaft(e)
    assert await _step_until(e, lambda: _tactile(e) == [0, 0, 0], 12.0)


def _at_rest(e: SimEngine, part: str) -> bool:
    velocity, spin = p.getBaseVelocity(e.world.parts[part].body, physicsClientId=e.world.client)
    return bool(np.linalg.norm(velocity) < 1e-3 and np.linalg.norm(spin) < 1e-2)


def test_a_tactile_fault_counts_grasps_from_power_on_to_off() -> None:
    fault = TactileFault()
    with pytest.raises(ValueError, match="count must be a positive integer"):
        fault.arm(0)
    fault.arm(2)
    for powered in (False, True, True, False, False, True):
        fault.update(powered)
    # Off at arming does not count; the first grasp ended at the first power-off.
    assert (fault.fired, fault.dead) == (1, True)
    fault.update(False)
    assert (fault.fired, fault.dead) == (2, False)


async def test_the_held_part_slips_and_falls_clear_of_the_pads(plain_engine: SimEngine) -> None:
    e, truth = plain_engine, GroundTruth(plain_engine)
    with pytest.raises(ValueError, match="no part held"):
        e.gripper.slip()
    await grasp_shaft(e)
    assert await _step_until(e, lambda: e.gripper.held_part == "shaft", 12.0)
    s = truth.part_matrix("shaft")
    lifted = GroundTruth(e).flange_matrix()[:3, 3] + np.array([0.0, 0.0, 100.0])
    await _arm_to(e, lifted, _down(s[:3, 2]))
    high = truth.part("shaft").position_mm[2]
    assert e.gripper.slip() == "shaft"
    await e.run_for(1.5)
    assert e.gripper.held_part is None
    assert truth.part("shaft").position_mm[2] < high - 50.0
    # The fingers still close where they were: the pads touch nothing now.
    assert _tactile(e) == [1, 1, 1]
    assert truth.attachments().get("shaft", []) == []


async def test_the_pipe_names_an_unknown_controller() -> None:
    # Checked in the parent, before the (not started) child is asked.
    with pytest.raises(ValueError, match=r"no Galil controller 'arm': one of \('gripper'"):
        await SimCellProcess().refuse_galil("arm", "XQ #INIT", 10)


async def test_a_slipped_part_put_back_is_grasped_again(plain_engine: SimEngine) -> None:
    e, truth = plain_engine, GroundTruth(plain_engine)
    await grasp_shaft(e)
    assert await _step_until(e, lambda: e.gripper.held_part == "shaft", 12.0)
    s = truth.part_matrix("shaft")
    lift = asyncio.ensure_future(
        _arm_to(e, truth.flange_matrix()[:3, 3] + np.array([0.0, 0.0, 100.0]), _down(s[:3, 2]))
    )
    await _step_until(e, lambda: e.arm.moving, 1.0)
    e.gripper.slip()  # at the start of the lift, as the emulated cell's fault does
    await lift
    Operator(e).move("shaft", "POS1")
    await e.run_for(1.0)
    for axis in "ABC":
        e.gripper.command(axis, e.gripper.position(axis), False)
    await e.run_for(0.5)
    await grasp_shaft(e)
    assert await _step_until(e, lambda: e.gripper.held_part == "shaft", 12.0)
    await e.run_for(0.5)
    assert _tactile(e) == [0, 0, 0]
