"""Fixtures for the supervisor tests (helpers in cellkit.py)."""

from __future__ import annotations

from collections.abc import AsyncIterator
from pathlib import Path

import pytest
from cellkit import Cell, open_cell, plain_world

from cell.serve import Listening, serve_http


@pytest.fixture
async def cell(tmp_path: Path) -> AsyncIterator[Cell]:
    c = await open_cell(tmp_path, plain_world())
    yield c
    await c.service.close()


@pytest.fixture
async def server(cell: Cell) -> AsyncIterator[Listening]:
    async with serve_http(cell.service.app, "127.0.0.1", 0) as listening:
        yield listening
