"""The whole assembly run from the console against the emulated cell, as `flexcell serve --sim`.

The service is assembled exactly as `flexcell serve --sim` does (cell.serve: embedded SimCell
on ephemeral ports, FlexCell's vision, grasp planner and MIP sequencer, uvicorn on a bound
127.0.0.1 socket), with known test tokens. The scenario has no big gear: the job holds with
"workpiece not found in the workspace" until the test, as the operator, puts one on the table
and answers the prompt in the page.
"""

from __future__ import annotations

import asyncio
import contextlib
import os
import shutil
import threading
from collections.abc import AsyncIterator, Callable
from pathlib import Path
from typing import Any

import pytest
from console_harness import (
    DOCS_IMG,
    FIRST_LOAD_LIMIT,
    NAMES,
    TOKENS,
    TRANSFERRED,
    live_settings,
    record,
    watch_errors,
)
from playwright.async_api import expect

from cell.serve import build_cell_service, embedded_sim, serve_http

TEST_TIMEOUT_S = 900
JOB_MS = (TEST_TIMEOUT_S - 60) * 1000
"""The guard on anything that waits for the job to get somewhere. The emulated cell runs on
its own clock, so how much wall time a stretch of the job takes depends on the machine's
load; a fixed wall-clock wait sized for an idle machine failed with the other core busy.
The test's own timeout is the one bound, as in the other emulated-cell tests."""
START_S = 180.0


def button(page: Any, name: str) -> Any:
    return page.locator("#controls").get_by_role("button", name=name, exact=True)


async def frames(page: Any) -> int:
    return int(await page.locator("#frame").get_attribute("data-frames") or "0")


@contextlib.asynccontextmanager
async def emulated_service(tmp: Path, scenario: str) -> AsyncIterator[tuple[Any, str]]:
    """What `flexcell serve --sim` runs, with the test's tokens: (SimCell, base URL)."""
    base = live_settings(tmp, sim={"scenario": scenario, "seed": 3})
    async with embedded_sim(base) as (sim, settings):
        service, vision = await build_cell_service(settings, None, sim)
        try:
            async with serve_http(service.app, "127.0.0.1", 0) as listening:
                yield sim, f"{listening.url}/"
        finally:
            await service.close()
            await vision.close()


class ServiceThread:
    """The emulated service in its own thread and event loop.

    The sim steps physics as fast as the host allows and yields only between batches; in
    the test's loop that would starve Playwright's client, so the cell runs beside it, as a
    separate `flexcell serve --sim` process would, and the test reaches the SimCell (the
    operator's hands) through `call`.
    """

    def __init__(self, tmp: Path, scenario: str) -> None:
        self._tmp = tmp
        self._scenario = scenario
        self._ready = threading.Event()
        self._thread = threading.Thread(target=self._run, name="emulated-service", daemon=True)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._error: BaseException | None = None
        self.sim: Any = None
        self.url = ""

    def _run(self) -> None:
        try:
            asyncio.run(self._main())
        except BaseException as exc:
            self._error = exc
            self._ready.set()

    async def _main(self) -> None:
        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        async with emulated_service(self._tmp, self._scenario) as (sim, url):
            self.sim, self.url = sim, url
            self._ready.set()
            await self._stop.wait()

    async def __aenter__(self) -> ServiceThread:
        self._thread.start()
        ready = await asyncio.to_thread(self._ready.wait, START_S)
        if self._error is not None or not ready:
            raise RuntimeError(f"emulated service did not start: {self._error!r}")
        return self

    async def __aexit__(self, *exc: object) -> None:
        if self._loop is not None and self._stop is not None:
            self._loop.call_soon_threadsafe(self._stop.set)
        await asyncio.to_thread(self._thread.join, START_S)

    async def call(self, fn: Callable[..., Any], *args: Any) -> Any:
        """Run `fn(*args)` in the service's loop (SimCell is not thread-safe)."""
        assert self._loop is not None

        async def run() -> Any:
            return fn(*args)

        return await asyncio.wrap_future(asyncio.run_coroutine_threadsafe(run(), self._loop))


async def first_visit_bytes(browser: Any, url: str) -> int:
    """A fresh visit once a frame with overlay exists: the heaviest first load."""
    context = await browser.new_context()
    try:
        page = await context.new_page()
        await page.goto(url)
        await page.get_by_label("Access token").fill(TOKENS["viewer"])
        await page.get_by_role("button", name="Sign in").click()
        await expect(page.locator("#frame")).to_have_attribute("data-frames", "1", timeout=JOB_MS)
        # The page polls the cell every second, so it is never network-idle: wait for the image.
        await page.wait_for_function("document.getElementById('frame').complete")
        return int(await page.evaluate(TRANSFERRED))
    finally:
        await context.close()


@pytest.mark.slow
@pytest.mark.timeout(TEST_TIMEOUT_S)
async def test_operator_assembles_shaft_gear_pin_from_the_console(
    tmp_path: Path, browser: Any, artifacts: Path
) -> None:
    async with ServiceThread(tmp_path, "missing_part") as cell:
        url = cell.url
        page = await browser.new_page(viewport={"width": 1400, "height": 1800})
        page.set_default_timeout(JOB_MS)
        errors = watch_errors(page)
        wait = {"timeout": JOB_MS}
        await page.goto(url)
        await page.get_by_label("Access token").fill(TOKENS["operator"])
        await page.get_by_role("button", name="Sign in").click()
        await expect(page.get_by_test_id("role")).to_have_text("operator", **wait)
        await expect(page.locator("#cell-mode")).to_contain_text("emulated cell", **wait)
        await page.get_by_label("Plan", exact=True).select_option("shaft_gear_pin")
        await button(page, "Start job").click()

        state = page.get_by_test_id("job-state")
        prompt = page.locator("#prompt-list .prompt")
        await expect(prompt.locator(".instruction")).to_have_text("submit the workpieces", **wait)
        await prompt.get_by_role("button", name="done").click()

        # Hold at once (during the survey of POS1-POS3): it takes effect at the next checkpoint.
        await expect(button(page, "Hold")).to_be_enabled(**wait)
        await button(page, "Hold").click()
        await expect(state).to_have_text("Held", **wait)
        await page.screenshot(path=artifacts / "sim_01_held.png", full_page=True)
        await button(page, "Unhold").click()
        await expect(state).to_have_text("Execute", **wait)

        # Steps advance and the camera frame follows the job.
        step = page.get_by_test_id("current-step")
        await expect(step).not_to_have_text(await step.text_content() or "", **wait)
        seen = str(await frames(page))
        await expect(page.locator("#frame")).not_to_have_attribute("data-frames", seen, **wait)

        missing = "workpiece not found in the workspace: big_gear"
        await expect(prompt.locator(".instruction")).to_have_text(missing, **wait)
        await expect(page.locator("#frame-caption")).to_contain_text("with vision overlay", **wait)
        await page.screenshot(path=artifacts / "sim_02_part_missing.png", full_page=True)
        # The docs' picture (a prompt, the camera with its overlay, the graph, slow steps) is
        # refreshed only on request, so that a test run leaves the working tree as it was.
        if os.environ.get("FLEXCELL_UPDATE_DOC_IMAGES") == "1":
            DOCS_IMG.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(artifacts / "sim_02_part_missing.png", DOCS_IMG / "console.png")
        heaviest = await first_visit_bytes(browser, url)
        record(artifacts, "first_load_emulated", {"with_frame_and_overlay_bytes": heaviest})
        assert heaviest < FIRST_LOAD_LIMIT
        await cell.call(cell.sim.operator.place, "big_gear", "POS3")
        await prompt.get_by_role("button", name="retry").click()

        # A pin that missed the hole is corrected by hand, as its prompt asks, and answered
        # from the console (README: how often the emulated pin needs it).
        pin_missed = prompt.locator(".instruction", has_text="insert_pin: placement check failed")
        complete = page.get_by_test_id("job-state").filter(has_text="Complete")
        await expect(complete.or_(pin_missed)).to_be_visible(**wait)
        if await pin_missed.count():
            await cell.call(cell.sim.operator.insert_pin, "pin")
            await prompt.get_by_role("button", name="done").click()
        await expect(state).to_have_text("Complete", **wait)
        await expect(page.locator("#job-sequence li[data-status=done]")).to_have_count(5, **wait)
        retry = f"retry by {NAMES['operator']}"
        await expect(page.locator("#prompt-history li").first).to_contain_text(retry, **wait)
        await page.screenshot(path=artifacts / "sim_03_complete.png", full_page=True)

        assert errors == []
