"""The incremental job detail equals a detail built from scratch after every kind of write.

The reference below is the plain build (every row read and encoded again); the builder
under test keeps finished steps and past events as JSON and reads only what is new.
"""

from __future__ import annotations

import json
import random
from pathlib import Path
from typing import Any

import pytest

from cell.api.job_detail import EVENTS_IN_DETAIL, JobDetailBuilder
from cell.api.models import EventOut, JobDetail, JobSummary, PromptOut, StepOut
from cell.store.repository import NotFound, Repository, make_engine


@pytest.fixture
def repo(tmp_path: Path) -> Repository:
    r = Repository(make_engine(f"sqlite:///{tmp_path / 'flexcell.db'}"))
    yield r
    r.dispose()


def reference(repo: Repository, job_id: str) -> dict[str, Any]:
    job = repo.get_job(job_id)
    first = max(0, job.last_job_seq - EVENTS_IN_DETAIL)
    detail = JobDetail(
        **JobSummary.of(job).model_dump(),
        options=job.options,
        sequence=job.sequence,
        routes=job.routes,
        progress=job.checkpoint,
        steps=[StepOut.of(s) for s in repo.list_steps(job_id)],
        prompts=[PromptOut.of(p) for p in repo.list_prompts(job_id)],
        events=[EventOut.of(e) for e in repo.events_after_job_seq(job_id, first, EVENTS_IN_DETAIL)],
        event_count=repo.count_events(job_id),
    )
    return json.loads(detail.model_dump_json())


def built(builder: JobDetailBuilder, repo: Repository, job_id: str) -> dict[str, Any]:
    body = builder.builder(job_id)(repo)
    JobDetail.model_validate_json(body)  # the schema the API documents
    return json.loads(body)


def test_every_write_shows_in_the_next_build(repo: Repository) -> None:
    """A job's life in random order of writes; after each one the incremental detail is the
    reference, past the 200-event window and with a step left open by a restart."""
    rng = random.Random(7)
    builder = JobDetailBuilder()
    job = repo.create_job("shaft_gear_pin", {"seed": 3}, "op", "Idle")
    open_step = None
    index = 0
    writes = 0
    while writes < 700:
        kind = rng.choice(("event", "event", "event", "step", "job", "prompt"))
        if kind == "event":
            repo.append_event(job.id, "detection", {"n": writes, "score": rng.random()})
        elif kind == "step":
            if open_step is None:
                open_step = repo.start_step(job.id, index, f"s{index}", None, {"i": index})
                index += 1
            else:
                repo.finish_step(open_step.id, rng.choice(("done", "failed")), {"ok": True})
                open_step = None
        elif kind == "job":
            repo.update_job(job.id, state=rng.choice(("Execute", "Held")), checkpoint={"w": writes})
        else:
            prompt = repo.create_prompt(job.id, "confirm", f"p{writes}", ["ok"], None)
            if rng.random() < 0.5:
                repo.answer_prompt(prompt.id, "ok", "op")
        writes += 1
        if index == 5 and open_step is not None:
            open_step = None  # left running, as a crash leaves it; later steps come after it
        assert built(builder, repo, job.id) == reference(repo, job.id), writes
    detail = reference(repo, job.id)
    assert detail["event_count"] > EVENTS_IN_DETAIL
    assert len(detail["events"]) == EVENTS_IN_DETAIL
    assert any(s["finished_at"] is None for s in detail["steps"][:-1])


def test_a_burst_past_the_window_keeps_only_the_newest_events(repo: Repository) -> None:
    builder = JobDetailBuilder()
    job = repo.create_job("p", {}, "op", "Idle")
    for n in range(10):
        repo.append_event(job.id, "tick", {"n": n})
    built(builder, repo, job.id)
    for n in range(10, 10 + 3 * EVENTS_IN_DETAIL):
        repo.append_event(job.id, "tick", {"n": n})
    events = built(builder, repo, job.id)["events"]
    assert [e["data"]["n"] for e in events] == list(
        range(10 + 2 * EVENTS_IN_DETAIL, 10 + 3 * EVENTS_IN_DETAIL)
    )


def test_parts_are_kept_for_a_bounded_number_of_jobs(repo: Repository) -> None:
    with pytest.raises(ValueError, match="max_jobs"):
        JobDetailBuilder(max_jobs=0)
    builder = JobDetailBuilder(max_jobs=2)
    jobs = [repo.create_job("p", {}, "op", "Idle") for _ in range(3)]
    for job in jobs:
        repo.append_event(job.id, "tick", {"job": job.id})
        built(builder, repo, job.id)
    assert builder.jobs_kept == [jobs[1].id, jobs[2].id]
    repo.append_event(jobs[0].id, "tick", {"again": True})
    assert built(builder, repo, jobs[0].id) == reference(repo, jobs[0].id)


def test_an_unknown_job_is_not_found_and_keeps_nothing(repo: Repository) -> None:
    builder = JobDetailBuilder()
    with pytest.raises(NotFound):
        builder.builder("nope")(repo)
    assert builder.jobs_kept == []


def test_a_finished_step_cannot_be_finished_again(repo: Repository) -> None:
    job = repo.create_job("p", {}, "op", "Idle")
    step = repo.start_step(job.id, 0, "grasp", None, {})
    repo.finish_step(step.id, "done", {"ok": True})
    revision = repo.revision(job.id)
    with pytest.raises(ValueError, match="already finished"):
        repo.finish_step(step.id, "failed", {})
    assert repo.list_steps(job.id)[0].status == "done"
    assert repo.revision(job.id) == revision
