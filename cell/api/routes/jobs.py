"""Jobs: create, list, get (state, current step, sequence, steps, prompts, events).

A job's detail and the job list are served from views built once per revision of the
stored data (`cell.store.views`): the JSON bytes are made once and every reader until the
next write gets the same bytes. They carry an ETag; a poller sending it back in
If-None-Match gets 304 Not Modified while nothing changed.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Header, Query, Response, status
from pydantic import TypeAdapter

from cell.api.auth import Operator, Viewer
from cell.api.models import EventOut, JobCreate, JobDetail, JobSummary
from cell.api.routes.deps import Svc
from cell.api.services import Services
from cell.store.repository import ALL_JOBS, Repository
from cell.store.views import View

router = APIRouter(prefix="/jobs", tags=["jobs"])

_SUMMARIES = TypeAdapter(list[JobSummary])
_NOT_MODIFIED: dict[int | str, dict[str, Any]] = {
    304: {"description": "Not modified: the If-None-Match ETag is current."}
}

# SQLite integers are 64-bit signed: anything larger is a bad request, not a server error.
MAX_INDEX = 2**62


async def detail_view(svc: Services, job_id: str) -> View:
    return await svc.store.views.get(("detail", job_id), job_id, svc.details.builder(job_id))


async def detail_response(
    svc: Services, job_id: str, status_code: int = status.HTTP_200_OK
) -> Response:
    """The job's detail as of now: its cached JSON, sent as it is (no model to re-encode)."""
    body = (await detail_view(svc, job_id)).body
    return Response(body, status_code=status_code, media_type="application/json")


def _matches(if_none_match: str | None, etag: str) -> bool:
    if if_none_match is None:
        return False
    tags = {t.strip().removeprefix("W/") for t in if_none_match.split(",")}
    return "*" in tags or etag in tags


def _respond(body: bytes, etag: str, if_none_match: str | None) -> Response:
    # no-cache: caches may keep it but must revalidate (cheap: 304) before every use.
    headers = {"ETag": etag, "Cache-Control": "no-cache"}
    if _matches(if_none_match, etag):
        return Response(status_code=status.HTTP_304_NOT_MODIFIED, headers=headers)
    return Response(body, media_type="application/json", headers=headers)


@router.post("", response_model=JobDetail, status_code=status.HTTP_201_CREATED)
async def create_job(body: JobCreate, svc: Svc, who: Operator) -> Response:
    job = await svc.supervisor.create_job(body.plan, body.options, who.name, who.role, body.start)
    return await detail_response(svc, job.id, status.HTTP_201_CREATED)


@router.get("", response_model=list[JobSummary], responses=_NOT_MODIFIED)
async def list_jobs(
    svc: Svc,
    _: Viewer,
    limit: int = Query(50, ge=1, le=500),
    offset: int = Query(0, ge=0, le=MAX_INDEX),
    if_none_match: Annotated[str | None, Header()] = None,
) -> Response:
    def build(repo: Repository) -> bytes:
        return _SUMMARIES.dump_json([JobSummary.of(j) for j in repo.list_jobs(limit, offset)])

    view = await svc.store.views.get(("list", limit, offset), ALL_JOBS, build)
    return _respond(view.body, view.etag, if_none_match)


@router.get("/{job_id}", response_model=JobDetail, responses=_NOT_MODIFIED)
async def get_job(
    job_id: str,
    svc: Svc,
    _: Viewer,
    if_none_match: Annotated[str | None, Header()] = None,
) -> Response:
    view = await detail_view(svc, job_id)
    return _respond(view.body, view.etag, if_none_match)


@router.get("/{job_id}/events", response_model=list[EventOut])
async def job_events(
    job_id: str,
    svc: Svc,
    _: Viewer,
    after_seq: int = Query(0, ge=0, le=MAX_INDEX, description="Global seq to start after."),
    limit: int = Query(500, ge=1, le=1000),
) -> list[EventOut]:
    await svc.store.run(svc.store.repo.get_job, job_id)
    events = await svc.store.run(svc.store.repo.events_after, after_seq, job_id, limit)
    return [EventOut.of(e) for e in events]
