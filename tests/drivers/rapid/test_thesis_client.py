"""The thesis's own C client (Listing D.1), built with the system's C compiler, runs its
joint moves against the emulated IRC5 in both server programs."""

from __future__ import annotations

import asyncio
import shutil
import subprocess
from pathlib import Path

import pytest

from drivers.rapid import irb140
from drivers.rapid.protocol import ServerProgram, reply_strings
from drivers.rapid.speeddata import V500, V1000
from sim.arm_plant import KinematicArm
from sim.rapid_server import RapidServer, RapidServerSettings

SOURCE = Path(__file__).with_name("thesis_client.c")
CC = shutil.which("cc")
# The listing's targets, in the order its main() sends them, and their movement types.
MOVES = (
    ((0.0, 0.0, 0.0, 0.0, 0.0, 0.0), "MoveAbsJ"),
    ((-27.1, 25.8, -11.9, -52.8, 48.6, -22.4), "MoveL"),
    ((50.9, 39.0, -10.7, -34.5, 18.5, -14.9), "MoveL"),
    ((8.7, 48.0, -30.7, 27.1, 48.5, -8.0), "MoveAbsJ"),
)

pytestmark = pytest.mark.skipif(CC is None, reason="no C compiler (cc) on this machine")


@pytest.fixture(scope="module")
def client_binary(tmp_path_factory: pytest.TempPathFactory) -> Path:
    assert CC is not None
    binary = tmp_path_factory.mktemp("thesis") / "thesis_client"
    subprocess.run([CC, "-Wall", "-o", str(binary), str(SOURCE)], check=True)
    return binary


@pytest.mark.parametrize(("program", "joint_speed"), [("stock", V1000), ("flexcell", V500)])
async def test_the_thesis_client_runs_its_moves(
    client_binary: Path, program: ServerProgram, joint_speed: object
) -> None:
    arm = KinematicArm((0.0, 0.0, 0.0, 0.0, 90.0, 0.0))
    async with RapidServer(arm, RapidServerSettings(port=0, program=program)) as server:
        process = await asyncio.create_subprocess_exec(
            str(client_binary), str(server.port), stdout=asyncio.subprocess.PIPE
        )
        stdout, _ = await asyncio.wait_for(process.communicate(), 30.0)
    assert process.returncode == 0
    lines = stdout.decode("ascii").splitlines()
    assert len(lines) == len(MOVES)
    for line, (joints, _) in zip(lines, MOVES, strict=True):
        # One read(): at least the first reply string, the TCP position after the move.
        pose = irb140.forward(joints)
        position = reply_strings(pose.position_mm, pose.quaternion, pose.config)[0]
        assert line.startswith(position.decode("ascii"))
    assert arm.joints() == MOVES[-1][0]
    speeds = {"MoveAbsJ": joint_speed, "MoveL": V500}
    assert [(m.instruction, m.speed) for m in server.motions] == [
        (kind, speeds[kind]) for _, kind in MOVES
    ]
    # The client reads once and closes: the rest of a reply may find it gone, nothing else.
    assert {e.kind for e in server.events} <= {"reply_cut"}
    assert server.program_running
