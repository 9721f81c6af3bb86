"""The whole shaft-gear-pin assembly through the thesis's own RAPID server (stock mode).

An integrator may keep the cell's original server (Listing D.2) on the IRC5. The client then
formats every message within its 80 characters and reads the reply as that server sends it;
the emulated IRC5 runs the listing's parsing, speeds and ConfL\\On. This runs what
`flexcell demo --config FILE` runs with `devices.arm.rapid.server = "stock"` in FILE.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from rich.console import Console

from cell.demo import run_demo_in_sim_time
from cell.settings import load_settings
from sim import rapid_stock

pytestmark = [pytest.mark.slow, pytest.mark.timeout(900)]


def test_the_demo_assembles_through_the_stock_server(monkeypatch: pytest.MonkeyPatch) -> None:
    interpreted: list[str] = []
    interpret = rapid_stock.StockProgram.interpret

    def counting(self: rapid_stock.StockProgram, message: str) -> object:
        interpreted.append(message)
        return interpret(self, message)

    monkeypatch.setattr(rapid_stock.StockProgram, "interpret", counting)
    settings = load_settings(
        data_dir=Path(tempfile.mkdtemp(prefix="flexcell-e2e-stock-")),
        sim={"seed": 3, "scenario": "plain"},
        devices={"arm": {"rapid": {"server": "stock"}}},
    )
    result = run_demo_in_sim_time(settings, Console(quiet=True))
    replay = 'replay with `flexcell demo --seed 3 --config FILE` (server = "stock")'
    assert result.state == "Complete", (replay, result.reason, result.prompts)
    assert result.assembly_ok, (replay, result.truth)
    motions = [m for m in interpreted if not m.endswith("]0")]
    assert len(motions) > 20, interpreted
