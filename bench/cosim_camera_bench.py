"""The co-simulated camera's costs, side by side with the in-process SimCell camera, one run.

    .venv/bin/python bench/cosim_camera_bench.py [--frames 20] [--json]

World side: capture (per snapshot, plain scenario), its JSON size, encode + json.dumps.
Camera side: json.loads + decode, apply to the mirror (the first apply loads the parts'
URDFs; later ones only set poses and joints). Frames: GET /frame over 127.0.0.1 from
SimCell's camera server and from a CameraDevice whose world link is an in-process capture
of the same SimCell's world (so the figure is the device's own cost, without the world
bus's round trip), alternating, and SimCell.render_frame (render only, no PNG, no HTTP).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import logging
import statistics
import time
from collections.abc import Callable

import httpx
import structlog

from drivers.rapid.speeddata import FLEXCELL_SPEED
from sim.cell import SimCell
from sim.cosim.camera_device import CameraDevice
from sim.cosim.scene import SceneMirror, SceneState, capture, decode, encode
from sim.scenario import builtin_scenario
from sim.settings import PortSettings, SimSettings

POS1 = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)


def _per_call_us(fn: Callable[[], object], count: int) -> float:
    start = time.perf_counter()
    for _ in range(count):
        fn()
    return (time.perf_counter() - start) / count * 1e6


async def _grab_ms(http: httpx.AsyncClient) -> float:
    start = time.perf_counter()
    response = await http.get("/frame")
    response.raise_for_status()
    return (time.perf_counter() - start) * 1000.0


async def _run(frames: int) -> dict[str, float]:
    settings = SimSettings(speed="max", ports=PortSettings(rapid=0, gripper=0, fixture=0, camera=0))
    async with SimCell(settings, builtin_scenario("plain"), seed=3) as cell:
        await cell.engine.arm.move_abs_joints(POS1, FLEXCELL_SPEED)
        world = cell.engine.world
        state = capture(world, cell.engine.now)
        text = json.dumps(encode(state))
        figures: dict[str, float] = {
            "parts": len(state.parts),
            "capture_us": _per_call_us(lambda: capture(world, cell.engine.now), 5000),
            "encoded_bytes": len(text.encode()),
            "encode_dumps_us": _per_call_us(lambda: json.dumps(encode(state)), 5000),
            "loads_decode_us": _per_call_us(lambda: decode(json.loads(text)), 2000),
        }
        with SceneMirror(settings, cell.engine.layout, world.dims) as mirror:
            start = time.perf_counter()
            mirror.apply(state)
            figures["first_apply_ms"] = (time.perf_counter() - start) * 1000.0
            figures["apply_ms"] = _per_call_us(lambda: mirror.apply(state), 2000) / 1000.0

        async def fetch_scene() -> SceneState:
            return capture(world, cell.engine.now)

        device = CameraDevice(fetch_scene, settings, cell.engine.layout, world.dims)
        async with (
            device,
            httpx.AsyncClient(base_url=f"http://127.0.0.1:{cell.ports['camera']}") as simcell,
            httpx.AsyncClient(base_url=f"http://127.0.0.1:{device.port}") as cosim,
        ):
            await _grab_ms(simcell)
            await _grab_ms(cosim)
            via_simcell, via_device, render_only = [], [], []
            for _ in range(frames):
                via_simcell.append(await _grab_ms(simcell))
                via_device.append(await _grab_ms(cosim))
                start = time.perf_counter()
                await cell.render_frame()
                render_only.append((time.perf_counter() - start) * 1000.0)
        figures["simcell_get_frame_ms"] = statistics.median(via_simcell)
        figures["device_get_frame_ms"] = statistics.median(via_device)
        figures["simcell_render_frame_ms"] = statistics.median(render_only)
        figures["device_over_simcell_get_frame"] = (
            figures["device_get_frame_ms"] / figures["simcell_get_frame_ms"]
        )
        return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=20, help="640x480 frames per way")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args()
    structlog.configure(wrapper_class=structlog.make_filtering_bound_logger(logging.WARNING))
    figures = asyncio.run(_run(args.frames))
    if args.json:
        print(json.dumps({k: round(v, 3) for k, v in figures.items()}, indent=2))
        return
    rows = [
        ("parts in the scene", f"{figures['parts']:.0f}"),
        ("capture (world side)", f"{figures['capture_us']:.1f} us"),
        ("encoded scene, JSON", f"{figures['encoded_bytes']:.0f} B"),
        ("encode + json.dumps", f"{figures['encode_dumps_us']:.1f} us"),
        ("json.loads + decode", f"{figures['loads_decode_us']:.1f} us"),
        ("first apply (loads the parts)", f"{figures['first_apply_ms']:.2f} ms"),
        ("apply", f"{figures['apply_ms']:.3f} ms"),
        ("SimCell.render_frame 640x480 (median)", f"{figures['simcell_render_frame_ms']:.1f} ms"),
        ("GET /frame, SimCell (median)", f"{figures['simcell_get_frame_ms']:.1f} ms"),
        ("GET /frame, CameraDevice (median)", f"{figures['device_get_frame_ms']:.1f} ms"),
        ("  device / SimCell", f"{figures['device_over_simcell_get_frame']:.2f}x"),
    ]
    for name, figure in rows:
        print(f"{name:40s} {figure:>14s}")


if __name__ == "__main__":
    main()
