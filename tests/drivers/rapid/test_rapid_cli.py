"""`flexcell rapid` against the emulated controller (served from its own thread)."""

from __future__ import annotations

import asyncio
import json
import threading
from collections.abc import Iterator

import pytest
from typer.testing import CliRunner

from cell.cli import app
from drivers.rapid import irb140
from drivers.rapid.protocol import ServerProgram, cartesian_message
from drivers.rapid.speeddata import SpeedData
from sim.arm_plant import KinematicArm
from sim.rapid_server import RapidServer, RapidServerSettings

runner = CliRunner()


class ServerThread:
    def __init__(
        self, program: ServerProgram = "flexcell", arm: KinematicArm | None = None
    ) -> None:
        self.arm = arm or KinematicArm()
        self.server = RapidServer(self.arm, RapidServerSettings(port=0, program=program))
        self.loop = asyncio.new_event_loop()
        self.ready = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        asyncio.set_event_loop(self.loop)
        self.loop.run_until_complete(self.server.start())
        self.ready.set()
        self.loop.run_forever()
        self.loop.run_until_complete(self.server.close())
        self.loop.close()

    def __enter__(self) -> ServerThread:
        self.thread.start()
        assert self.ready.wait(5.0)
        return self

    def __exit__(self, *exc: object) -> None:
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(5.0)


@pytest.fixture
def emulator() -> Iterator[ServerThread]:
    with ServerThread() as server:
        yield server


def test_prints_the_pose(emulator: ServerThread) -> None:
    result = runner.invoke(app, ["rapid", "--port", str(emulator.server.port), "[0,0,0,0,0,0]1"])
    assert result.exit_code == 0, result.output
    assert "515, 0, 712 mm" in result.output
    assert emulator.arm.joints() == (0, 0, 0, 0, 0, 0)


def test_json_output(emulator: ServerThread) -> None:
    result = runner.invoke(
        app, ["rapid", "--port", str(emulator.server.port), "--json", "[0,0,0,0,0,0]0"]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["position_mm"] == [450, 0, 647]
    assert data["config"] == [0, 0, 0, 0]


def test_out_of_range_is_refused_without_sending(emulator: ServerThread) -> None:
    result = runner.invoke(app, ["rapid", "--port", str(emulator.server.port), "[0,0,60,0,0,0]1"])
    assert result.exit_code == 1
    assert "axis 3" in result.output
    assert emulator.server.commands_served == 0


def test_unvalidated_message_reaches_the_controller(emulator: ServerThread) -> None:
    port = str(emulator.server.port)
    result = runner.invoke(app, ["rapid", "--port", port, "--no-validate", "[0,0,60,0,0,0]1"])
    assert result.exit_code == 0, result.output
    assert "450, 0, 647 mm" in result.output
    assert [e.kind for e in emulator.server.events] == ["target_error"]


def test_unknown_type_is_sent_and_answered(emulator: ServerThread) -> None:
    result = runner.invoke(app, ["rapid", "--port", str(emulator.server.port), "[0,0,0,0,0,0]5"])
    assert result.exit_code == 0, result.output
    assert [e.number for e in emulator.server.events] == [4800]


TILTED = (-55.0, -36.0, -4.0, -84.0, -60.0, -41.0)


@pytest.fixture
def stock_emulator() -> Iterator[ServerThread]:
    with ServerThread("stock") as server:
        yield server


def test_stock_formats_a_long_target_within_80_characters(stock_emulator: ServerThread) -> None:
    pose = irb140.forward(TILTED)
    message = cartesian_message(pose.position_mm, pose.quaternion, pose.config).decode()
    assert len(message) == 82
    port = str(stock_emulator.server.port)
    result = runner.invoke(app, ["rapid", "--port", port, "--stock", "--json", message])
    assert result.exit_code == 0, result.output
    sent = stock_emulator.server.motions[-1].command
    assert len(sent) <= 80
    reached = irb140.forward(stock_emulator.arm.joints())
    assert reached.position_mm == pytest.approx(pose.position_mm, abs=0.01)
    assert irb140.quat_angle_deg(reached.quaternion, pose.quaternion) <= 0.001


def test_stock_refuses_an_unvalidated_message_over_80_characters(
    stock_emulator: ServerThread,
) -> None:
    port = str(stock_emulator.server.port)
    result = runner.invoke(app, ["rapid", "--port", port, "--stock", "--no-validate", "x" * 81])
    assert result.exit_code == 1
    assert "reads at most 80" in result.output
    assert stock_emulator.server.commands_served == 0


class ShortOfTheTarget(KinematicArm):
    """Ends every joint move 0.01 deg short on axis 1: 0.09 mm off at POS1's reach."""

    async def move_abs_joints(self, joints: irb140.Joints, speed: SpeedData) -> None:
        await super().move_abs_joints((joints[0] - 0.01, *joints[1:]), speed)  # type: ignore[arg-type]


def test_stock_exits_3_on_a_reply_that_is_not_the_target() -> None:
    with ServerThread("stock", ShortOfTheTarget()) as emulator:
        port = str(emulator.server.port)
        result = runner.invoke(app, ["rapid", "--port", port, "--stock", "[10,0,0,0,90,0]1"])
        assert result.exit_code == 3, result.output
        assert "target not reached" in result.output
        # Without --stock the CLI prints what the controller answers, unchecked.
        result = runner.invoke(app, ["rapid", "--port", port, "[20,0,0,0,90,0]1"])
        assert result.exit_code == 0, result.output
