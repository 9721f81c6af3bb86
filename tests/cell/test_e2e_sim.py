"""The three CI scenarios end to end: emulated cell, real drivers, vision, grasp, MIP, API.

`cell.demo.run_demo` is what `flexcell demo` runs: SimCell and the service in this process,
the job created and followed through the REST and websocket API, prompts answered by the
scenario's scripted operator, and the sim's ground truth checked at the end.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from rich.console import Console

from cell.demo import DemoResult, run_demo
from cell.settings import load_settings

pytestmark = [pytest.mark.slow, pytest.mark.timeout(900)]

DIRECT = ["fix_shaft", "mount_small_gear", "mount_big_gear", "insert_pin", "remove_assembly"]


async def demo(tmp_path: Path, scenario: str, seed: int) -> DemoResult:
    settings = load_settings(data_dir=tmp_path, sim={"seed": seed, "scenario": scenario})
    return await run_demo(settings, Console(quiet=True))


def completed(result: DemoResult) -> None:
    """Complete, and the sim's ground truth confirms the assembly."""
    assert result.state == "Complete", (result.state, result.reason, result.prompts)
    assert result.assembly_ok, result.truth


def steps_done(result: DemoResult, operation: str) -> set[str]:
    return {
        s["name"] for s in result.steps if s["operation"] == operation and s["status"] == "done"
    }


async def test_plain_scenario_assembles(tmp_path: Path) -> None:
    result = await demo(tmp_path, "plain", 3)
    assert result.sequence == DIRECT
    assert result.prompts[0] == "submit the workpieces"
    assert "turn the gear upside down and place it again" not in result.prompts
    completed(result)
    assert result.prompts == ["submit the workpieces"]


async def test_step_up_gear_takes_the_alternative_without_a_prompt(tmp_path: Path) -> None:
    result = await demo(tmp_path, "step_up", 5)
    assert result.sequence[:3] == ["fix_small_gear", "insert_shaft", "refix_subassembly"]
    assert result.prompts[0] == "submit the workpieces"
    assert "turn the gear upside down and place it again" not in result.prompts
    assert {"grasp", "fixture_fix", "verify"} <= steps_done(result, "fix_small_gear")
    # The shaft goes in base up through the clamped gear and the hollow turntable.
    assert {"grasp", "place", "release", "verify"} <= steps_done(result, "insert_shaft")
    # Turned over by a regrasp on the table: laid down lying, taken again, fixed base down.
    regrasp = {"lay_down", "lay_down_release", "regrasp_above", "fixture_fix", "verify"}
    assert regrasp <= steps_done(result, "refix_subassembly")
    completed(result)
    assert result.prompts == ["submit the workpieces"]


async def test_missing_part_holds_then_completes(tmp_path: Path) -> None:
    result = await demo(tmp_path, "missing_part", 7)
    assert result.sequence == DIRECT
    assert result.prompts[0] == "submit the workpieces"
    assert "workpiece not found in the workspace: big_gear" in result.prompts, result.prompts
    # The scripted operator placed the gear and resumed: the job picked it up.
    assert {"grasp", "place", "release"} <= steps_done(result, "mount_big_gear")
    completed(result)
