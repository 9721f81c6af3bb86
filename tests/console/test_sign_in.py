"""Sign-in, roles and what each role sees, in Chromium against a live service."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from console_harness import NAMES, TOKENS, sign_in, start_live, watch_errors, world_with
from playwright.async_api import expect


async def test_a_bad_token_is_refused_and_a_good_one_shows_its_role(
    tmp_path: Path, browser: Any
) -> None:
    live = await start_live(tmp_path, world_with())
    try:
        page = await browser.new_page()
        errors = watch_errors(page)
        await page.goto(live.url)
        await page.get_by_label("Access token").fill("not-a-valid-token-at-all")
        await page.get_by_role("button", name="Sign in").click()
        await expect(page.locator("#signin-error")).to_have_text("This token is not valid.")
        await expect(page.locator("#main")).to_be_hidden()

        await page.get_by_label("Access token").fill(TOKENS["operator"])
        await page.keyboard.press("Enter")
        await expect(page.get_by_test_id("role")).to_have_text("operator")
        await expect(page.locator("#who-name")).to_have_text(NAMES["operator"])
        await expect(page.locator("#link")).to_have_attribute("data-state", "live")
        await expect(page.locator("#controls")).to_be_visible()
        await expect(page.get_by_role("button", name="Start job")).to_be_enabled()
        for name in ("Hold", "Unhold", "Stop", "Abort…", "Clear", "Reset"):
            await expect(page.get_by_role("button", name=name, exact=True)).to_be_disabled()
        await expect(page.locator("#device-rows tr")).to_have_count(4)

        # The token lives in sessionStorage: a reload keeps the tab signed in.
        await page.reload()
        await expect(page.get_by_test_id("role")).to_have_text("operator")
        await page.get_by_role("button", name="Sign out").click()
        await expect(page.get_by_label("Access token")).to_be_visible()
        assert await page.evaluate("sessionStorage.getItem('flexcell.token')") is None
        assert errors == []
    finally:
        await live.close()


async def test_a_viewer_sees_the_cell_but_no_controls(tmp_path: Path, browser: Any) -> None:
    live = await start_live(tmp_path, world_with())
    try:
        page = await browser.new_page()
        errors = watch_errors(page)
        await sign_in(page, live, "viewer")
        await expect(page.locator("#controls")).to_be_hidden()
        await expect(page.get_by_role("button", name="Start job")).to_have_count(0)
        job = await live.services.supervisor.create_job(
            "shaft_gear_pin", {}, NAMES["operator"], "operator", start=True
        )
        # The first prompt ("submit the workpieces") shows, without answer buttons.
        prompt = page.locator("#prompt-list .prompt")
        await expect(prompt.locator(".instruction")).to_have_text("submit the workpieces")
        await expect(page.get_by_test_id("job-state")).to_have_text("Held")
        await expect(prompt.get_by_role("button")).to_have_count(0)
        await expect(page.locator("#job-id")).to_have_text(job.id)
        assert errors == []
    finally:
        await live.close()


async def test_the_banner_url_signs_in_and_the_token_leaves_the_address_bar(
    tmp_path: Path, browser: Any
) -> None:
    live = await start_live(tmp_path, world_with())
    try:
        page = await browser.new_page()
        errors = watch_errors(page)
        await page.goto(f"{live.url}#token={TOKENS['operator']}")
        await expect(page.get_by_test_id("role")).to_have_text("operator")
        await expect(page.locator("#link")).to_have_attribute("data-state", "live")
        # replaceState: the token is neither in the address bar nor in the tab's history.
        assert await page.evaluate("location.href") == live.url
        assert errors == []
    finally:
        await live.close()
