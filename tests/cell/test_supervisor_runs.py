"""The supervisor runs jobs through the PackML machine, against fake devices (test-only)."""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from pathlib import Path

import pytest
from cellkit import (
    Cell,
    open_cell,
    plain_world,
    prompt_opened,
    settings_for,
    state_is,
    wait_event,
    wait_events,
)
from fakes import World

from cell.grasp.model import Orientation
from cell.jobs.states import CommandRefused
from cell.store.bus import EventBus
from cell.store.records import EventRecord
from cell.store.repository import PromptClosed
from cell.store.store import Store

OP = ("operator-user", "operator")


async def start_job(cell: Cell) -> str:
    job = await cell.supervisor.create_job("shaft_gear_pin", {}, *OP, start=True)
    return job.id


async def submit(cell: Cell, job_id: str, sub) -> None:  # type: ignore[no-untyped-def]
    prompt = await wait_event(sub, prompt_opened(job_id))
    assert prompt.data["text"] == "submit the workpieces"
    await wait_event(sub, state_is(job_id, "Held"))
    await cell.supervisor.answer_prompt(job_id, prompt.data["prompt_id"], "done", *OP)


async def run_to_complete(cell: Cell) -> str:
    with cell.bus.subscribe() as sub:
        job_id = await start_job(cell)
        await submit(cell, job_id, sub)
        await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
    return job_id


async def test_plain_job_runs_the_direct_sequence(cell: Cell) -> None:
    with cell.bus.subscribe() as sub:
        job_id = await start_job(cell)
        await submit(cell, job_id, sub)
        await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
    repo = cell.service.services.store.repo
    job = repo.get_job(job_id)
    assert [s["id"] for s in job.sequence] == [
        "fix_shaft",
        "mount_small_gear",
        "mount_big_gear",
        "insert_pin",
        "remove_assembly",
    ]
    assert job.routes == {"first_parts": "direct"}
    steps = repo.list_steps(job_id)
    names = [s.name for s in steps]
    for expected in ("initialise", "capture_background", "search", "grasp_plan", "pregrasp"):
        assert expected in names
    for expected in ("preshape", "approach", "grasp", "lift", "midpoint", "place", "release"):
        assert expected in names
    assert "fixture_fix" in names and "pin_hole" in names and "verify" in names
    assert all(s.status == "done" for s in steps), [(s.name, s.status) for s in steps]
    assert all(s.finished_at is not None and s.finished_at >= s.started_at for s in steps)
    assert cell.world.output == ["assembly"]
    events = repo.events_after(0, job_id, 10_000)
    assert [e.job_seq for e in events] == list(range(1, len(events) + 1))
    states = [e.data["state"] for e in events if e.type == "state"]
    assert states == [
        "Starting",
        "Execute",
        "Holding",
        "Held",
        "Unholding",
        "Execute",
        "Completing",
        "Complete",
    ]
    actions = repo.list_actions(job_id)
    assert [(a.action, a.actor) for a in actions][:3] == [
        ("create", "operator-user"),
        ("start", "operator-user"),
        ("answer", "operator-user"),
    ]


async def test_small_gear_step_up_switches_to_the_alternative(tmp_path: Path) -> None:
    world = plain_world()
    world.place_part("small_gear", "POS2", Orientation.STEP_UP)
    cell = await open_cell(tmp_path, world)
    try:
        with cell.bus.subscribe() as sub:
            job_id = await start_job(cell)
            await submit(cell, job_id, sub)
            plan = await wait_event(sub, lambda e: e.job_id == job_id and e.type == "plan")
            assert plan.data["routes"] == {"first_parts": "small_gear_first"}
            assert [s["id"] for s in plan.data["sequence"]][:3] == [
                "fix_small_gear",
                "insert_shaft",
                "refix_subassembly",
            ]
            await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
        repo = cell.service.services.store.repo
        assert [p.kind for p in repo.list_prompts(job_id)] == ["submit"]
        # The re-fix turns the subassembly over by a regrasp on the table: by its base out
        # of the fixture, laid down lying at the output place, looked at (the fake camera
        # sees nothing there: the regrasp goes where it was laid), taken again by the body
        # (the fake gripper closes on it only where it was laid), fixed base down: carried
        # over the fixture as high as the arm reaches, then straight down to the approach.
        refix = [s.name for s in repo.list_steps(job_id) if s.operation == "refix_subassembly"]
        assert refix == [
            *("pregrasp", "preshape", "approach", "grasp", "fixture_release", "lift"),
            *("lay_down_carry", "lay_down_approach", "lay_down", "lay_down_release"),
            *("lay_down_retract", "lay_down_clear", "locate_laid", "regrasp_above"),
            *("pregrasp", "preshape", "approach", "grasp", "lift", "midpoint", "descend"),
            *("place", "release", "fixture_fix", "open", "retract", "clear", "verify"),
        ]
        assert world.laid is None
        assert world.output == ["assembly"]
    finally:
        await cell.service.close()


async def test_missing_part_holds_until_the_operator_places_it(tmp_path: Path) -> None:
    world = plain_world()
    world.table.pop("big_gear")
    cell = await open_cell(tmp_path, world)
    try:
        with cell.bus.subscribe() as sub:
            job_id = await start_job(cell)
            await submit(cell, job_id, sub)
            prompt = await wait_event(sub, prompt_opened(job_id), within_s=60)
            assert prompt.data["text"] == "workpiece not found in the workspace: big_gear"
            held = await wait_event(sub, state_is(job_id, "Held"))
            assert held.data["reason"].startswith("workpiece not found in the workspace")
            world.place_part("big_gear", "POS3", Orientation.FLAT)
            await cell.supervisor.answer_prompt(job_id, prompt.data["prompt_id"], "retry", *OP)
            await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
        events = cell.service.services.store.repo.events_after(0, job_id, 10_000)
        misses = [e.data["pose"] for e in events if e.type == "not_found"]
        assert misses[:2] == ["POS1", "POS2"]
    finally:
        await cell.service.close()


async def test_grasp_without_contact_retries_with_a_fresh_detection(cell: Cell) -> None:
    cell.world.grasp_failures = 1
    with cell.bus.subscribe() as sub:
        job_id = await start_job(cell)
        await submit(cell, job_id, sub)
        await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
    repo = cell.service.services.store.repo
    names = [s.name for s in repo.list_steps(job_id) if s.operation == "fix_shaft"]
    first_grasp = names.index("grasp")
    assert names[first_grasp + 1] == "grasp_retreat"
    assert "search" in names[first_grasp + 1 :]
    assert [p.kind for p in repo.list_prompts(job_id)] == ["submit"]


async def test_grasp_failing_twice_holds(cell: Cell) -> None:
    cell.world.grasp_failures = 2
    with cell.bus.subscribe() as sub:
        job_id = await start_job(cell)
        await submit(cell, job_id, sub)
        prompt = await wait_event(sub, prompt_opened(job_id), within_s=60)
        assert prompt.data["kind"] == "grasp_failed"
        assert "without tactile contact" in prompt.data["text"]
        await wait_event(sub, state_is(job_id, "Held"))
        await cell.supervisor.command(job_id, "resume", *OP)
        await wait_event(sub, state_is(job_id, "Complete"), within_s=60)


async def test_operator_hold_takes_effect_at_a_checkpoint(cell: Cell) -> None:
    with cell.bus.subscribe() as sub:
        job_id = await start_job(cell)
        await submit(cell, job_id, sub)
        await wait_event(sub, lambda e: e.type == "step" and e.data["step"] == "grasp_plan")
        await cell.supervisor.command(job_id, "pause", *OP)
        held = await wait_event(sub, state_is(job_id, "Held"))
        assert held.data["actor"] == "supervisor"
        job = cell.service.services.store.repo.get_job(job_id)
        steps = cell.service.services.store.repo.list_steps(job_id)
        assert steps[-1].status == "done"
        # The hold came while the grasp was being planned; the job stopped before the grasp.
        assert steps[-1].name in ("grasp_plan", "pregrasp", "preshape", "approach", "search")
        assert job.state == "Held"
        with pytest.raises(CommandRefused) as info:
            await cell.supervisor.command(job_id, "hold", *OP)
        assert [c.value for c in info.value.allowed] == ["unhold", "stop", "abort"]
        await cell.supervisor.command(job_id, "resume", *OP)
        await wait_event(sub, state_is(job_id, "Complete"), within_s=60)


async def test_abort_stops_devices_then_clear_and_reset(cell: Cell) -> None:
    with cell.bus.subscribe() as sub:
        job_id = await start_job(cell)
        await submit(cell, job_id, sub)
        await wait_event(sub, lambda e: e.type == "step" and e.data["step"] == "approach")
        await cell.supervisor.command(job_id, "abort", *OP)
        await wait_event(sub, state_is(job_id, "Aborted"))
        assert {"arm", "gripper", "fixture"} <= set(cell.world.stops)
        moves = cell.world.moves
        await cell.supervisor.command(job_id, "clear", *OP)
        await wait_event(sub, state_is(job_id, "Stopped"))
        await cell.supervisor.command(job_id, "reset", *OP)
        await wait_event(sub, state_is(job_id, "Idle"))
    assert cell.world.moves == moves
    assert cell.supervisor.active_job_id is None


async def test_lost_arm_suspends_and_resumes_by_itself(cell: Cell) -> None:
    cell.world.drop_arm_after = 12
    with cell.bus.subscribe() as sub:
        job_id = await start_job(cell)
        await submit(cell, job_id, sub)
        suspended = await wait_event(sub, state_is(job_id, "Suspended"), within_s=60)
        assert "arm: connection lost" in suspended.data["reason"]
        back = await wait_event(sub, state_is(job_id, "Unsuspending"))
        assert back.data["actor"] == "supervisor"
        await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
    steps = cell.service.services.store.repo.list_steps(job_id)
    assert [s.status for s in steps].count("interrupted") == 1


async def crash_at(tmp_path: Path, world: World, step: str, operation: str) -> str:
    """Run a job until `step` of `operation` starts, then crash: the task dies with the
    process, nothing gets to record a state change. Returns the job's id."""
    first = await open_cell(tmp_path, world)
    with first.bus.subscribe() as sub:
        job_id = await start_job(first)
        await submit(first, job_id, sub)
        await wait_event(
            sub,
            lambda e: (
                e.type == "step" and e.data["step"] == step and e.data["operation"] == operation
            ),
        )
    first.supervisor._active[job_id].task.cancel()
    await first.service.services.store.close()
    return job_id


async def test_restart_brings_the_job_back_held_and_resume_completes(tmp_path: Path) -> None:
    world = plain_world()
    job_id = await crash_at(tmp_path, world, "verify", "mount_small_gear")

    second = await open_cell(tmp_path, world)
    try:
        job = second.service.services.store.repo.get_job(job_id)
        assert job.state == "Held"
        assert job.reason.startswith("supervisor restarted during step ")
        with second.bus.subscribe() as sub:
            await second.supervisor.command(job_id, "unhold", *OP)
            await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
        assert job.reason == "supervisor restarted during step verify"
        steps = second.service.services.store.repo.list_steps(job_id)
        names = [s.name for s in steps]
        assert names.count("initialise") == 2
        # The shaft and the small gear stayed in the jaws: not homed, readied as they are.
        resumed = [s for s in steps if s.name == "initialise"][-1].outputs
        assert "fixture" not in resumed["initialised"] and resumed["fixture_clamped_again"]
        assert world.fixture_resumes == 1
        assert names.count("capture_background") == 3
        # Carried on from the checkpoint: the small gear was already in place, so it was
        # verified again, not picked again.
        small = [s.name for s in steps if s.operation == "mount_small_gear"]
        assert small.count("grasp") == 1 and small.count("verify") == 2
        assert world.output == ["assembly"]
    finally:
        await second.service.close()


async def test_a_restart_among_the_parts_goes_straight_up_before_homing(tmp_path: Path) -> None:
    world = plain_world()
    world.block_grasps = asyncio.Event()  # the crash comes with the fingers around the shaft
    job_id = await crash_at(tmp_path, world, "grasp", "fix_shaft")
    world.block_grasps = None
    low = world.flange
    safe_z = world.layout.safe_height_mm
    assert low[2] < safe_z  # the fingers are down around the shaft

    second = await open_cell(tmp_path, world)
    try:
        before = len(world.trail)
        with second.bus.subscribe() as sub:
            await second.supervisor.command(job_id, "unhold", *OP)
            await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
        kind, reached = world.trail[before]
        assert kind == "linear"
        assert reached == pytest.approx((low[0], low[1], safe_z))
        assert world.trail[before + 1][0] == "joints"  # then home, from above the parts
        steps = second.service.services.store.repo.list_steps(job_id)
        initialise = [s for s in steps if s.name == "initialise"][-1]
        assert initialise.outputs["retreated_from_z_mm"] == pytest.approx(low[2], abs=0.1)
    finally:
        await second.service.close()


async def test_a_restart_with_a_part_in_the_fingers_holds_before_anything_moves(
    tmp_path: Path,
) -> None:
    world = plain_world()
    job_id = await crash_at(tmp_path, world, "midpoint", "fix_shaft")
    assert world.held == "shaft"

    second = await open_cell(tmp_path, world)
    try:
        moves = world.moves
        with second.bus.subscribe() as sub:
            await second.supervisor.command(job_id, "unhold", *OP)
            prompt = await wait_event(sub, prompt_opened(job_id))
            assert prompt.data["kind"] == "gripper_holding"
            assert prompt.data["text"] == (
                "the gripper still holds a part (tactile contact on A, B, C): take it out of "
                "the fingers, then resume"
            )
            await wait_event(sub, state_is(job_id, "Held"))
            assert world.moves == moves  # held before the arm or the fingers moved
            # The operator takes the shaft out and lays it back in its subregion.
            world.held = None
            world.place_part("shaft", "POS1", Orientation.LYING)
            await second.supervisor.answer_prompt(job_id, prompt.data["prompt_id"], "done", *OP)
            await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
        assert world.output == ["assembly"]
    finally:
        await second.service.close()


async def pin_place_z(tmp_path: Path, hole_z_error_mm: float) -> tuple[float, float]:
    """Run a plain job with the cross-hole that far off its planned height: the pin_hole
    step's measured offset and the height the pin was pushed in at."""
    world = plain_world()
    world.hole_z_error_mm = hole_z_error_mm
    cell = await open_cell(tmp_path, world)
    try:
        with cell.bus.subscribe() as sub:
            job_id = await start_job(cell)
            await submit(cell, job_id, sub)
            await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
        steps = cell.service.services.store.repo.list_steps(job_id)
        pin = [s for s in steps if s.operation == "insert_pin"]
        (seen,) = [s.outputs for s in pin if s.name == "pin_hole"]
        (place,) = [s.inputs for s in pin if s.name == "place"]
        return float(seen["hole_z_offset_mm"]), float(place["target"]["position_mm"][2])
    finally:
        await cell.service.close()


async def test_the_pin_goes_in_at_the_cross_hole_height_vision_measured(tmp_path: Path) -> None:
    planned_offset, planned_z = await pin_place_z(tmp_path / "planned", 0.0)
    high_offset, high_z = await pin_place_z(tmp_path / "high", 0.6)
    assert planned_offset == 0.0 and high_offset == pytest.approx(0.6)
    assert high_z - planned_z == pytest.approx(0.6, abs=1e-6)


async def test_a_cross_hole_far_off_its_planned_height_holds_before_the_pin_moves(
    tmp_path: Path,
) -> None:
    world = plain_world()
    world.hole_z_error_mm = 3.0
    cell = await open_cell(tmp_path, world)
    try:
        with cell.bus.subscribe() as sub:
            job_id = await start_job(cell)
            await submit(cell, job_id, sub)
            prompt = await wait_event(sub, prompt_opened(job_id), within_s=60)
            assert prompt.data["kind"] == "pin_hole"
            assert "the cross-hole is +3.0 mm from its planned height" in prompt.data["text"]
            await wait_event(sub, state_is(job_id, "Held"))
        steps = cell.service.services.store.repo.list_steps(job_id)
        pin = [s.name for s in steps if s.operation == "insert_pin"]
        assert "grasp" not in pin and "place" not in pin
        assert world.pin_in_holder
    finally:
        await cell.service.close()


async def test_a_failed_placement_check_holds_and_is_checked_again_after_the_correction(
    tmp_path: Path,
) -> None:
    world = plain_world()
    world.misplaced.add("insert_pin")
    cell = await open_cell(tmp_path, world)
    try:
        with cell.bus.subscribe() as sub:
            job_id = await start_job(cell)
            await submit(cell, job_id, sub)
            for corrected in (False, True):
                prompt = await wait_event(sub, prompt_opened(job_id), within_s=60)
                assert (prompt.data["kind"], prompt.data["part"]) == ("placement", "pin")
                assert prompt.data["text"].startswith("insert_pin: placement check failed")
                await wait_event(sub, state_is(job_id, "Held"))
                if corrected:
                    world.misplaced.clear()
                await cell.supervisor.answer_prompt(job_id, prompt.data["prompt_id"], "done", *OP)
            await wait_event(sub, state_is(job_id, "Complete"), within_s=60)
        steps = cell.service.services.store.repo.list_steps(job_id)
        checks = [
            s.outputs["ok"] for s in steps if s.operation == "insert_pin" and s.name == "verify"
        ]
        assert checks == [False, False, True]
    finally:
        await cell.service.close()


async def test_a_part_picked_up_is_no_longer_kept_clear_of(cell: Cell) -> None:
    job_id = await run_to_complete(cell)
    steps = cell.service.services.store.repo.list_steps(job_id)
    clear_of = {s.operation: s.inputs["keep_clear_of"] for s in steps if s.name == "grasp_plan"}
    assert "small_gear" in clear_of["fix_shaft"]
    assert "shaft" not in clear_of["mount_small_gear"]
    assert clear_of["mount_big_gear"] == []


async def held_on_submit(cell: Cell, sub) -> tuple[str, str]:  # type: ignore[no-untyped-def]
    """A started job held on its submit prompt: the job's and the prompt's ids."""
    job_id = await start_job(cell)
    prompt = await wait_event(sub, prompt_opened(job_id))
    await wait_event(sub, state_is(job_id, "Held"))
    return job_id, prompt.data["prompt_id"]


def prompt_closed(prompt_id: str) -> Callable[[EventRecord], bool]:
    return lambda e: e.type == "prompt" and e.data["prompt_id"] == prompt_id and not e.data["open"]


@pytest.mark.parametrize(("command", "settled"), [("abort", "Aborted"), ("stop", "Stopped")])
async def test_abort_and_stop_close_the_open_prompt(cell: Cell, command: str, settled: str) -> None:
    with cell.bus.subscribe() as sub:
        job_id, prompt_id = await held_on_submit(cell, sub)
        await cell.supervisor.command(job_id, command, *OP)
        # A stop's end and the closure race: the runner ends the stop at its checkpoint.
        closed, _ = await wait_events(sub, prompt_closed(prompt_id), state_is(job_id, settled))
    # Who closed it is not asserted: a stopping runner closes what is left open as well.
    assert closed.data["closed_by"] == command
    repo = cell.service.services.store.repo
    assert closed.seq in [e.seq for e in repo.events_after(0, job_id) if e.type == "prompt"]
    assert not any(p.open for p in repo.list_prompts(job_id))
    with pytest.raises(PromptClosed, match=f"the job's {command} closed it"):
        await cell.supervisor.answer_prompt(job_id, prompt_id, "done", *OP)
    refused = repo.list_actions(job_id)[-1]
    assert (refused.action, refused.accepted) == ("answer", False)
    assert repo.get_job(job_id).state == settled, "the late answer moved nothing"


async def test_reset_closes_a_prompt_left_open(cell: Cell) -> None:
    """A prompt the runner opened just as a stop came in is closed at the latest by reset."""
    repo = cell.service.services.store.repo
    with cell.bus.subscribe() as sub:
        job_id, _ = await held_on_submit(cell, sub)
        await cell.supervisor.command(job_id, "stop", *OP)
        await wait_event(sub, state_is(job_id, "Stopped"))
        late = repo.create_prompt(job_id, "submit", "submit the workpieces", ["done"], None)
        await cell.supervisor.command(job_id, "reset", *OP)
        closed, _ = await wait_events(sub, prompt_closed(late.id), state_is(job_id, "Idle"))
    assert closed.data["closed_by"] == "reset"
    with pytest.raises(PromptClosed, match="the job's reset closed it"):
        await cell.supervisor.answer_prompt(job_id, late.id, "done", *OP)


async def test_a_step_cut_by_a_kill_is_closed_as_interrupted_when_the_job_is_recovered(
    tmp_path: Path,
) -> None:
    """The store as a killed service left it (nothing ran the step's end), then a start."""
    store = await Store.open(settings_for(tmp_path).resolved_database_url())
    repo, bus = store.repo, EventBus(store)
    job = await store.run(repo.create_job, "shaft_gear_pin", {}, "operator-user", "Execute")
    step = await store.run(repo.start_step, job.id, 0, "approach", "fix_shaft", {})
    running = {"step": "approach", "status": "running", "index": 0}
    await bus.publish(job.id, "step", running, {"current_step": "approach"})
    prompt = await store.run(repo.create_prompt, job.id, "submit", "submit", ["done"], None)
    last, _ = await bus.publish(job.id, "detection", {"part": "shaft"})
    await store.close()

    cell = await open_cell(tmp_path, plain_world())
    try:
        repo = cell.service.services.store.repo
        [interrupted] = repo.list_steps(job.id)
        assert (interrupted.id, interrupted.status) == (step.id, "interrupted")
        assert interrupted.finished_at == last.ts
        assert interrupted.error == "the service stopped during this step"
        recovered = repo.get_job(job.id)
        assert recovered.state == "Held"
        assert recovered.reason == "supervisor restarted during step approach"
        events = repo.events_after(last.seq, job.id)
        assert [(e.type, e.data.get("status") or e.data.get("state")) for e in events] == [
            ("step", "interrupted"),
            ("prompt", None),
            ("state", "Held"),
        ]
        assert events[0].data["index"] == 0 and events[0].data["duration_s"] >= 0
        assert events[1].data["prompt_id"] == prompt.id
        assert events[1].data["closed_by"] == "restart"
    finally:
        await cell.service.close()
