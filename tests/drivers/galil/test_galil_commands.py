"""What each DMC command answers and whether it may be repeated (`protocol.classify`).

The table is checked on its own, then against the DMC emulator through the client, which
rejects any reply that does not fit: a bare `:` where data is due, or data before the `:`
of a command that answers nothing.
"""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest
from dmc_peer import FAST

from drivers.galil.client import GalilClient
from drivers.galil.io_map import GRIPPER
from drivers.galil.protocol import Answer, CommandKind, classify
from sim.galil.kinematic_plant import KinematicPlant
from sim.galil.standalone import EmulatedGalil

SILENT = [
    "BG A",
    "BGABC",
    "PR 10",
    "PR 1000,,-50",
    "PA 3100",
    "JG 500",
    "SP 1000,1000,1000",
    "AC 1024000",
    "DC 1024000",
    "SH",
    "SH A",
    "MO",
    "MO A",
    "XQ #INIT",
    "XQ #ROTATE,1",
    "HX",
    "HX0",
    "SB 1",
    "CB 4",
    "OB 2,1",
    "DP 0",
    "DP 3000,3000,3000",
    "ST",
    "ST A",
    "AB",
    "AB 1",
    "CF B",
    "CW 1",
    "WT 10",
    "AM",
    "MC",
    "DL",
]
ASSIGNMENTS = ["X=5", "POSA=1000", "TEST=5", "MGAIN=3", "TPOS=4", "WHO=1", "ARR[2]=7", "PRA=10"]
QUERIES = [
    "TP",
    "TPA",
    "TP A,B",
    "TE",
    "TEABC",
    "RP",
    "TV",
    "TS",
    "SC",
    "TC1",
    "TC",
    "WH",
    "MG 5",
    "MG _TPA",
    "MG @IN[1]",
    "MG @OUT[4]",
    'MG "POS", POSA',
    "MG {F4.0} POSA",
    "X=?",
    "TEST=?",
    "UL ?",
    "\x12\x16",  # ^R^V, the firmware revision
]
INTERROGATIONS = ["PR ?", "SP ?,?", "PA ,?", "CW ?", "CF ?"]
UNKNOWN = ["ZZ", "KS 2", "TPOS", "TP 5", "WH B", "TC 2", "PR 10,?", 'MG {P1} "TO SERIAL"', "#A", ""]


@pytest.mark.parametrize("command", SILENT + ASSIGNMENTS)
def test_commands_that_set_or_start_answer_nothing_and_are_never_repeated(command: str) -> None:
    assert classify(command) == CommandKind(Answer.NOTHING, read_only=False)


@pytest.mark.parametrize("command", QUERIES + INTERROGATIONS)
def test_queries_answer_data_and_may_be_repeated(command: str) -> None:
    assert classify(command) == CommandKind(Answer.DATA, read_only=True)


@pytest.mark.parametrize("command", UNKNOWN)
def test_anything_else_is_neither_checked_nor_repeated(command: str) -> None:
    assert classify(command) == CommandKind(Answer.ANY, read_only=False)


@pytest.mark.parametrize("command", ['MG ""', 'MG "  "', "MG", "MG {N}", "QR", "UL"])
def test_reads_whose_text_may_be_empty_are_repeatable_but_not_checked(command: str) -> None:
    assert classify(command) == CommandKind(Answer.ANY, read_only=True)


def test_interrogating_a_command_that_acts_reads_but_is_not_repeated() -> None:
    assert classify("DL ?") == CommandKind(Answer.DATA, read_only=False)
    assert classify("XQ ?") == CommandKind(Answer.DATA, read_only=False)


@pytest.fixture
async def emulated_client() -> AsyncIterator[GalilClient]:
    plant = KinematicPlant.for_controller(GRIPPER, start={"A": -3000, "B": 3000, "C": 3000})
    async with EmulatedGalil(plant, name="gripper") as emulated:
        client = GalilClient("127.0.0.1", emulated.port, name="gripper", settings=FAST)
        async with client:
            yield client


async def test_the_emulator_answers_as_the_table_says(emulated_client: GalilClient) -> None:
    client = emulated_client
    # In an order the emulator accepts: servo on before motion, moves done before `DP`.
    sequence = [
        "DP 3000,3000,3000",
        "SH",
        "SP 1000,1000,1000",
        "AC 1024000",
        "DC 1024000",
        "PR 10",
        "BG A",
        "AM",
        "PA 3100",
        "BG A",
        "MC",
        "JG 500",
        "BG A",
        "ST A",
        "AM",
        "MO A",
        "SH A",
        "SB 1",
        "CB 4",
        "OB 2,1",
        "CW 1",
        "WT 10",
        "HX",
        "AB 1",
        "AB",
        "X=5",
        "POSA=1000",
        "PRA=10",
    ]
    for command in sequence:
        assert classify(command).answer is Answer.NOTHING, command
        assert await client.command(command) == "", command
    await client.download(b"#A\rEN")
    for command in ["TP", "TPA", "TE", "RP", "TC1", "WH", "MG 5", "MG _TPA", "MG @OUT[2]"]:
        assert classify(command).answer is Answer.DATA, command
        assert (await client.command(command)).strip(), command
    for command in ["X=?", "PR ?", "SP ?,?", "CW ?"]:
        assert classify(command).answer is Answer.DATA, command
        assert (await client.command(command)).strip(), command
    assert float(await client.command("X=?")) == 5.0
    assert float(await client.command("PR ?")) == 10.0
