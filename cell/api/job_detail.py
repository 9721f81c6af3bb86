"""A job's detail JSON, rebuilt from what changed since the last build.

Events are append-only and a step is written once more when it finishes, never after, so
their JSON is encoded once and kept per job: a rebuild reads only the job row, its prompts,
the steps from the first unfinished one on and the events after the last one kept. A full
build of an assembly's detail (about 90 steps and 200 events) costs some 7 ms of ORM
loading, JSON decoding and re-encoding on these machines; the incremental one a fraction of
that. Each rebuild happens once per write (`cell.store.views`) while a job runs, and every
reader arriving during it waits for it, so its cost is the tail of a poller's latency.

Builds run on the store thread only (`cell.store.views.JobViews` runs them there), so the
parts need no lock. Parts are kept for the `max_jobs` jobs built most recently: a finished
job's detail stays cached as bytes and is not rebuilt, so only running jobs need them.
"""

from __future__ import annotations

from collections import OrderedDict, deque
from collections.abc import Callable
from dataclasses import dataclass, field

from cell.api.models import EventOut, JobDetail, JobSummary, PromptOut, StepOut
from cell.store.repository import Repository

EVENTS_IN_DETAIL = 200
"""The most recent events a job's detail carries (older ones: GET /jobs/{id}/events)."""
DEFAULT_MAX_JOBS = 16
"""ApiSettings.detail_parts_jobs' default."""


@dataclass
class _Parts:
    events: deque[bytes] = field(default_factory=lambda: deque(maxlen=EVENTS_IN_DETAIL))
    last_job_seq: int = 0
    """job_seq of the newest event in `events`."""
    finished_steps: list[bytes] = field(default_factory=list)
    """The leading run of finished steps, in id order."""
    finished_through: int = 0
    """Id of the last step in `finished_steps`: every step up to it is finished."""


class JobDetailBuilder:
    def __init__(self, max_jobs: int = DEFAULT_MAX_JOBS) -> None:
        if max_jobs < 1:
            raise ValueError(f"max_jobs must be at least 1, got {max_jobs}")
        self._max = max_jobs
        self._parts: OrderedDict[str, _Parts] = OrderedDict()

    @property
    def jobs_kept(self) -> list[str]:
        """The jobs whose parts are kept, least recently built first."""
        return list(self._parts)

    def builder(self, job_id: str) -> Callable[[Repository], bytes]:
        """What `JobViews.get` runs on the store thread to make `job_id`'s detail."""
        return lambda repo: self.build(repo, job_id)

    def build(self, repo: Repository, job_id: str) -> bytes:
        parts = self._parts.get(job_id) or _Parts()
        changes = repo.job_changes(
            job_id, parts.finished_through, parts.last_job_seq, EVENTS_IN_DETAIL
        )  # raises NotFound before any part is kept
        self._parts[job_id] = parts
        self._parts.move_to_end(job_id)
        while len(self._parts) > self._max:
            self._parts.popitem(last=False)

        for event in changes.events:
            parts.events.append(EventOut.of(event).model_dump_json().encode())
            parts.last_job_seq = event.job_seq or parts.last_job_seq
        open_steps: list[bytes] = []
        for step in changes.steps:
            encoded = StepOut.of(step).model_dump_json().encode()
            if step.finished_at is not None and not open_steps:
                parts.finished_steps.append(encoded)
                parts.finished_through = step.id
            else:
                open_steps.append(encoded)

        job = changes.job
        head = JobDetail(
            **JobSummary.of(job).model_dump(),
            options=job.options,
            sequence=job.sequence,
            routes=job.routes,
            progress=job.checkpoint,
            steps=[],
            prompts=[PromptOut.of(p) for p in changes.prompts],
            events=[],
            event_count=changes.event_count,
        ).model_dump_json(exclude={"steps", "events"})
        steps = b",".join([*parts.finished_steps, *open_steps])
        events = b",".join(parts.events)
        return b"".join((head.encode()[:-1], b',"steps":[', steps, b'],"events":[', events, b"]}"))
