"""The emulator on TCP, driven through the host's own client (drivers.galil.client)."""

from __future__ import annotations

import asyncio
import logging
from collections.abc import AsyncIterator
from pathlib import Path

import pytest

from drivers.galil import program as dmc_program
from drivers.galil.client import GalilClient
from drivers.galil.errors import GalilCommandError
from drivers.galil.io_map import GRIPPER
from drivers.galil.protocol import HIGH_BIT, MAX_COMMAND_LINE, decode_tc1
from sim.galil.kinematic_plant import Contact, KinematicPlant
from sim.galil.settings import GalilEmulatorSettings
from sim.galil.standalone import EmulatedGalil

PROGRAMS = Path(__file__).resolve().parents[3] / "drivers" / "galil" / "programs"
TIMEOUT = 10.0


@pytest.fixture
async def emulator() -> AsyncIterator[EmulatedGalil]:
    plant = KinematicPlant.for_controller(
        GRIPPER,
        # Part-way open in the cell's wiring: finger A counts down from its forward switch.
        start={"A": -3000.0, "B": 3000.0, "C": 3000.0, "D": 1000.0},
        contacts=[],
    )
    async with EmulatedGalil(plant, name="gripper") as emulated:
        yield emulated


@pytest.fixture
async def client(emulator: EmulatedGalil) -> AsyncIterator[GalilClient]:
    async with GalilClient("127.0.0.1", emulator.port, name="gripper") as connected:
        yield connected


class Raw:
    """A bare handle: bytes in, bytes out."""

    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.reader = reader
        self.writer = writer

    async def send(self, data: bytes, replies: int = 1) -> bytes:
        self.writer.write(data)
        await self.writer.drain()
        return await self.read(replies)

    async def read(self, replies: int) -> bytes:
        received = bytearray()
        async with asyncio.timeout(TIMEOUT):
            while sum(1 for b in received if b in b":?") < replies:
                chunk = await self.reader.read(4096)
                if not chunk:
                    raise EOFError(bytes(received))
                received += bytes(b for b in chunk if not b & HIGH_BIT)
        return bytes(received)

    async def close(self) -> None:
        self.writer.close()
        await self.writer.wait_closed()


async def _raw(port: int) -> Raw:
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    return Raw(reader, writer)


async def test_commands_and_replies(client: GalilClient) -> None:
    assert await client.command("TP") == " 0, 0, 0, 0"
    assert await client.commands("SP 1000,2000;SP ?,?;MG 1+2*3") == ["", " 1000, 2000", " 9.0000"]
    assert await client.number("_SPB") == 2000.0


async def test_errors_come_back_with_their_tc1_text(client: GalilClient) -> None:
    with pytest.raises(GalilCommandError) as refused:
        await client.command("BG E")
    assert refused.value.code == 90
    assert refused.value.text == "Only A B C D valid operand"
    assert await client.command("TP A") == " 0"


async def test_download_upload_and_run_the_gripper_program(
    emulator: EmulatedGalil, client: GalilClient
) -> None:
    program = dmc_program.load_program(PROGRAMS / "gripper.dmc")
    await dmc_program.download(client, program)
    assert (await dmc_program.upload(client)).split("\n") == list(program.lines)
    mark = client.message_mark
    await dmc_program.execute(client, "#INIT")
    await client.wait_message("Initialisation Done", TIMEOUT, since=mark)
    await client.wait_output(1, timeout_s=TIMEOUT)
    assert await client.command("TP") == " 0, 0, 0, 0"
    assert emulator.controller.time >= 3000 / GRIPPER.axis("B").max_speed_counts


async def test_a_grasp_through_the_wire(emulator: EmulatedGalil, client: GalilClient) -> None:
    await dmc_program.download(client, dmc_program.load_program(PROGRAMS / "gripper.dmc"))
    await dmc_program.execute(client, "#INIT")
    await client.wait_output(1, timeout_s=TIMEOUT)
    emulator.plant.contacts.extend(
        Contact(axis, sign * 2000.0, sign, input=n)
        for n, axis in enumerate("ABC", start=1)
        for sign in [GRIPPER.axis(axis).away_sign]
    )
    mark = client.message_mark
    await dmc_program.execute(client, "#START3")
    await client.wait_message("GRASP DONE", TIMEOUT, since=mark)
    record = await client.record()
    assert record.output(5) == 1
    assert [record.input(n) for n in (1, 2, 3)] == [0, 0, 0]
    assert not record.axis("A").motor_off


async def test_a_refused_download_keeps_the_program(client: GalilClient) -> None:
    await dmc_program.download(client, dmc_program.load_program(PROGRAMS / "gripper.dmc"))
    with pytest.raises(GalilCommandError) as refused:
        await client.download(b"#A\r#A\rEN")
    assert refused.value.code == 61
    assert "#INIT" in await dmc_program.upload(client)


async def test_dl_refused_while_running(client: GalilClient) -> None:
    await client.download(b"#LOOP\rWT 5\rJP #LOOP")
    await client.command("XQ #LOOP")
    with pytest.raises(GalilCommandError) as refused:
        await client.download(b"#B\rEN")
    assert refused.value.code == 17
    await client.command("HX")


async def test_each_connection_has_its_handle_and_the_ninth_is_refused(
    emulator: EmulatedGalil,
) -> None:
    handles = [await _raw(emulator.port) for _ in range(8)]
    names = [await h.send(b"WH\r") for h in handles]
    assert sorted(names) == sorted(f"IH{letter}\r\n:".encode() for letter in "ABCDEFGH")
    extra = await _raw(emulator.port)
    async with asyncio.timeout(TIMEOUT):
        assert await extra.reader.read() == b""
    await handles[3].close()
    replacement = await _raw(emulator.port)
    assert await replacement.send(b"WH\r") == b"IHD\r\n:"
    for handle in [*handles[:3], *handles[4:], replacement]:
        await handle.close()


async def test_program_output_reaches_the_cf_handle(emulator: EmulatedGalil) -> None:
    commands, listener = await _raw(emulator.port), await _raw(emulator.port)
    assert await listener.send(b"WH\r") == b"IHB\r\n:"
    await commands.send(b"DL\r", 1)
    assert await commands.send(b'#HI\rMG "hello"\rEN\r\\') == b":"
    await commands.send(b"CF B;XQ #HI\r", 2)
    async with asyncio.timeout(TIMEOUT):
        data = await listener.reader.readuntil(bytes([ord("\n") | HIGH_BIT]))
    assert data == bytes(b | HIGH_BIT for b in b"hello\r\n")
    await commands.close()
    await listener.close()


async def test_am_on_one_handle_does_not_block_another(emulator: EmulatedGalil) -> None:
    first, second = await _raw(emulator.port), await _raw(emulator.port)
    await first.send(b"SP 1000;PR 2000;BG A\r", 3)
    first.writer.write(b"AM A;MG _TPA\r")
    await first.writer.drain()
    assert await second.send(b"MG _BGA\r") == b" 1.0000\r\n:"
    assert await first.read(2) == b": 2000.0000\r\n:"
    assert emulator.controller.time >= 2.0
    await first.close()
    await second.close()


async def test_line_endings(emulator: EmulatedGalil) -> None:
    raw = await _raw(emulator.port)
    assert await raw.send(b"MG 1\n") == b" 1.0000\r\n:"
    assert await raw.send(b"MG 2\r\nMG 3\r", 2) == b" 2.0000\r\n: 3.0000\r\n:"
    assert await raw.send(b"\r") == b":"
    await raw.close()


async def test_garbage_is_answered_and_the_handle_survives(emulator: EmulatedGalil) -> None:
    raw = await _raw(emulator.port)
    assert await raw.send(b"\x00\xff\xfe junk\r") == b"?"
    assert await raw.send(b"A" * (MAX_COMMAND_LINE * 3) + b"\r") == b"?"
    code, _ = decode_tc1((await raw.send(b"TC1\r")).decode()[:-1])
    assert code == 5
    assert await raw.send(b"MG 7\r") == b" 7.0000\r\n:"
    await raw.close()


async def test_an_oversized_download_is_refused_whole(emulator: EmulatedGalil) -> None:
    raw = await _raw(emulator.port)
    await raw.send(b"DL\r")
    body = b"\r".join(b"x=1" for _ in range(1200)) + b"\r" + b"y" * 5000 + b"\r\\"
    assert await raw.send(body) == b"?"
    assert (await raw.send(b"TC1\r")).startswith(b"60 ")
    assert emulator.controller.program.lines == ()
    await raw.close()


async def test_clean_shutdown_closes_the_handles(caplog: pytest.LogCaptureFixture) -> None:
    plant = KinematicPlant.for_controller(GRIPPER)
    emulated = EmulatedGalil(plant, name="gripper")
    await emulated.start()
    raw = await _raw(emulated.port)
    await raw.send(b"TP\r")
    raw.writer.write(b"WT 100000\r")
    await raw.writer.drain()
    await emulated.close()
    async with asyncio.timeout(TIMEOUT):
        assert await raw.reader.read() == b""
    await raw.close()
    assert emulated.controller.pending_commands == 0
    assert not [r for r in caplog.records if r.levelno >= logging.ERROR]


async def test_closing_during_a_pending_line_frees_the_handle(emulator: EmulatedGalil) -> None:
    raw = await _raw(emulator.port)
    await raw.send(b"JG 100;BG A\r", 2)
    raw.writer.write(b"AM A\r")
    await raw.writer.drain()
    await raw.close()
    async with asyncio.timeout(TIMEOUT):
        await emulator.server.wait_handle_free(0)
    again = await _raw(emulator.port)
    assert await again.send(b"WH\r") == b"IHA\r\n:"
    assert emulator.controller.pending_commands == 0
    await again.close()


async def test_lines_sent_ahead_of_a_pending_reply_are_answered_in_order(
    emulator: EmulatedGalil,
) -> None:
    raw = await _raw(emulator.port)
    reply = await raw.send(b"WT 200\rMG 1\rMG 2\r", 3)
    assert reply == b": 1.0000\r\n: 2.0000\r\n:"
    await raw.close()


async def test_output_to_a_handle_that_never_reads_is_bounded() -> None:
    settings = GalilEmulatorSettings(unsolicited_backlog_bytes=4096)
    plant = KinematicPlant.for_controller(GRIPPER)
    async with EmulatedGalil(plant, name="gripper", settings=settings) as emulated:
        silent = await _raw(emulated.port)
        commands = await _raw(emulated.port)
        await commands.send(b"DL\r")
        flood = b'#F\rMG "' + b"x" * 70 + b'"\rJP #F\r\\'
        assert await commands.send(flood) == b":"
        await commands.send(b"CF A;XQ #F\r", 2)
        async with asyncio.timeout(TIMEOUT):
            while emulated.server.messages_dropped == 0:
                await commands.send(b"WT 100\r")
        for _ in range(20):
            await commands.send(b"WT 100\r")
            assert emulated.server.backlog(0) <= 4096 + 80
        await commands.send(b"HX\r")
        for handle in (silent, commands):
            await handle.close()


async def test_download_with_lf_lines_and_a_backslash_right_after_the_text(
    emulator: EmulatedGalil,
) -> None:
    raw = await _raw(emulator.port)
    await raw.send(b"DL\r")
    assert await raw.send(b"#A\nx=5\r\nEN\\") == b":"
    assert await raw.send(b"UL\r") == b"#A\r\nx=5\r\nEN\r\n\x1a:"
    await raw.close()


async def test_an_overlong_download_line_across_reads_is_refused(emulator: EmulatedGalil) -> None:
    raw = await _raw(emulator.port)
    await raw.send(b"DL\r")
    raw.writer.write(b"#A\r")
    for _ in range(20):
        raw.writer.write(b"y" * 1000)
        await raw.writer.drain()
    assert await raw.send(b"\rEN\r\\") == b"?"
    assert (await raw.send(b"TC1\r")).startswith(b"60 ")
    assert await raw.send(b"MG 5\r") == b" 5.0000\r\n:"
    await raw.close()
