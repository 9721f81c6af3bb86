"""docker-compose.yml cannot rot: its services' commands run here as local processes.

Each service without a profile is started with `flexcell <command>` and the service's
environment (`${VAR:-default}` / `${VAR:?message}` interpolated as compose does, service
names resolved to 127.0.0.1). Two changes keep the test self-contained on a shared machine:
ports are ephemeral (`--ports 0` for the cell, whose printed ports then replace the
supervisor's device ports; API port 0) and the data directory is temporary. A job then runs
through the supervisor service's REST API to Complete.
"""

from __future__ import annotations

import asyncio
import json
import os
import re
import sys
from collections.abc import AsyncIterator
from pathlib import Path

import httpx
import pytest
import websockets
import yaml

pytestmark = [pytest.mark.slow, pytest.mark.timeout(900)]

ROOT = Path(__file__).resolve().parents[2]
FLEXCELL = Path(sys.executable).with_name("flexcell")
TOKEN = "compose-test-token-0123456789"
DEVICE_KEYS = {"rapid": "ARM", "gripper": "GRIPPER", "fixture": "FIXTURE", "camera": "CAMERA"}
_VAR = re.compile(r"\$\{(\w+)(?::([-?])([^}]*))?\}")


def interpolate(value: str, env: dict[str, str]) -> str:
    def one(match: re.Match[str]) -> str:
        name, kind, arg = match.group(1), match.group(2), match.group(3) or ""
        if env.get(name):
            return env[name]
        if kind == "?":
            raise AssertionError(f"compose needs {name}: {arg}")
        return arg

    return _VAR.sub(one, value)


def service_env(
    service: dict[str, object], names: list[str], env: dict[str, str]
) -> dict[str, str]:
    raw = service.get("environment") or {}
    assert isinstance(raw, dict)
    out = {}
    for key, value in raw.items():
        text = interpolate(str(value), env)
        for name in names:
            text = re.sub(rf"(?<![\w.-]){re.escape(name)}(?![\w.-])", "127.0.0.1", text)
        out[str(key)] = text
    return out


async def read_until(stream: asyncio.StreamReader, pattern: re.Pattern[str], lines: list[str]):
    while True:
        line = (await stream.readline()).decode()
        if not line:
            raise AssertionError(
                "process ended before printing what was expected:\n" + "".join(lines)
            )
        lines.append(line)
        if pattern.search(line):
            return pattern.search(line)


@pytest.fixture
async def processes() -> AsyncIterator[list[asyncio.subprocess.Process]]:
    started: list[asyncio.subprocess.Process] = []
    yield started
    for proc in reversed(started):
        if proc.returncode is None:
            proc.terminate()
            try:
                await asyncio.wait_for(proc.wait(), 20)
            except TimeoutError:
                proc.kill()
                await proc.wait()


async def test_compose_services_run_a_job(tmp_path: Path, processes: list) -> None:  # type: ignore[type-arg]
    compose = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
    services = compose["services"]
    names = list(services)
    base_env = {k: v for k, v in os.environ.items() if not k.startswith("FLEXCELL_")}
    base_env["FLEXCELL_OPERATOR_TOKEN"] = TOKEN

    cell = services["cell"]
    command = list(cell["command"])
    command[command.index("--ports") + 1] = "0"
    env = {**base_env, **service_env(cell, names, base_env)}
    proc = await asyncio.create_subprocess_exec(
        str(FLEXCELL), *command, env=env, stdout=asyncio.subprocess.PIPE, cwd=tmp_path
    )
    processes.append(proc)
    assert proc.stdout is not None
    ports: dict[str, int] = {}
    lines: list[str] = []
    port_line = re.compile(r"^(rapid|gripper|fixture|camera)\s+127\.0\.0\.1:(\d+)")
    while len(ports) < 4:
        match = await asyncio.wait_for(read_until(proc.stdout, port_line, lines), 60)
        assert match is not None
        ports[match.group(1)] = int(match.group(2))

    supervisor = services["supervisor"]
    assert supervisor["network_mode"] == "service:cell"
    env = {**base_env, **service_env(supervisor, names, base_env)}
    for device, key in DEVICE_KEYS.items():
        assert env[f"FLEXCELL_DEVICES__{key}__HOST"] == "127.0.0.1"
        env[f"FLEXCELL_DEVICES__{key}__PORT"] = str(ports[device])
    env["FLEXCELL_API__PORT"] = "0"
    env["FLEXCELL_DATA_DIR"] = str(tmp_path / "data")
    proc = await asyncio.create_subprocess_exec(
        str(FLEXCELL),
        *supervisor["command"],
        env=env,
        stdout=asyncio.subprocess.PIPE,
        cwd=tmp_path,
    )
    processes.append(proc)
    assert proc.stdout is not None
    served = re.compile(r"FlexCell serving (http://127\.0\.0\.1:\d+)/api/v1")
    match = await asyncio.wait_for(read_until(proc.stdout, served, []), 60)
    assert match is not None

    url = match.group(1)
    headers = {"Authorization": f"Bearer {TOKEN}"}
    async with httpx.AsyncClient(base_url=url, headers=headers, timeout=30) as client:
        job = (await client.post("/api/v1/jobs", json={"plan": "shaft_gear_pin"})).json()
        ws_url = url.replace("http://", "ws://") + f"/api/v1/ws?token={TOKEN}"
        state = await asyncio.wait_for(follow(client, ws_url, job["id"]), 240)
        detail = (await client.get(f"/api/v1/jobs/{job['id']}")).json()
    assert state == "Complete", detail["reason"]


async def follow(client: httpx.AsyncClient, ws_url: str, job_id: str) -> str:
    """Answer the submit prompt; return the job's final state."""
    async with websockets.connect(ws_url, max_size=None) as ws:
        async for raw in ws:
            message = json.loads(raw)
            data = message["data"]
            if data.get("job_id") != job_id:
                continue
            if message["type"] == "prompt" and data["open"]:
                assert data["kind"] == "submit", data
                await client.post(
                    f"/api/v1/jobs/{job_id}/prompts/{data['prompt_id']}/answer",
                    json={"answer": "done"},
                )
            if message["type"] == "state" and data["state"] in ("Complete", "Aborted", "Stopped"):
                return str(data["state"])
    raise AssertionError("the websocket closed before the job ended")
