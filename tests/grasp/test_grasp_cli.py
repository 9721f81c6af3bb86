"""`flexcell grasp plan`: the plan as text and JSON, clear failures."""

from __future__ import annotations

import json
from collections.abc import Iterator

import pytest
import structlog
from typer.testing import CliRunner

from cell.cli import app

runner = CliRunner()
GEAR = ["grasp", "plan", "small_gear", "--x", "450", "--y", "0", "--top", "15"]
GEAR += ["--orientation", "step_up", "--width", "45"]


@pytest.fixture(autouse=True)
def _restore_logging() -> Iterator[None]:
    # The command configures logging onto the runner's stderr, which closes afterwards.
    # Unconfigured before, unconfigured after: another CLI in the same process (a later
    # test) sets its own logging only when nobody has.
    was_configured = structlog.is_configured()
    saved = structlog.get_config()
    yield
    if was_configured:
        structlog.configure(**saved)
    else:
        structlog.reset_defaults()


def test_plan_as_json_is_the_executable_plan() -> None:
    result = runner.invoke(app, [*GEAR, "--json"])
    assert result.exit_code == 0, result.output
    plan = json.loads(result.stdout)
    assert (plan["config"], plan["fingers"]) == (2, 3)
    assert plan["opening_mm"] == 55.0
    grasp = plan["poses"]["grasp"]["position_mm"]
    assert plan["poses"]["pregrasp"]["position_mm"][2] > grasp[2]
    assert plan["candidates"][0]["status"] == "best"


def test_plan_as_text_names_the_configuration() -> None:
    result = runner.invoke(app, GEAR)
    assert result.exit_code == 0, result.output
    assert "finger config  2 (circular)" in result.stdout


def test_unknown_part_and_unreachable_part_fail_with_the_reason() -> None:
    unknown = runner.invoke(app, ["grasp", "plan", "sprocket", *GEAR[3:]])
    assert unknown.exit_code == 2
    assert "no part 'sprocket'" in unknown.stderr
    far = runner.invoke(app, [*GEAR[:4], "1500", *GEAR[5:]])
    assert far.exit_code == 1
    assert "unreachable" in far.stderr
