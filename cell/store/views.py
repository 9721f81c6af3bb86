"""Views derived from a job's stored data (e.g. its API JSON), built once per revision.

A view is rebuilt only when the job's revision (`Repository.revision`) moved past the one
it was built at, so readers polling an unchanged job cost a dict lookup, not a rebuild.
The build runs on the store thread and reads the revision there first: every write runs on
that thread too, so nothing committed after the build started can hide behind its revision.
Concurrent requests for the same missing view share one build.

A view is the response's bytes only, never the models it was made from: a finished job's
detail as pydantic models holds some 8 times its JSON (about 570 KiB against 73 KiB for
an assembly's 189 events and 77 steps), and a long-lived service keeps views of the jobs
of the whole shift. The cache is bounded by a count and by the bytes it holds, least
recently used out first (`ApiSettings.cached_views`, `ApiSettings.cached_view_mb`).
"""

from __future__ import annotations

import asyncio
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from cell.store.repository import Repository

if TYPE_CHECKING:
    from cell.store.store import Store

DEFAULT_MAX_VIEWS = 256
"""ApiSettings.cached_views' default."""
DEFAULT_MAX_BYTES = 16 * 2**20
"""ApiSettings.cached_view_mb's default, in bytes."""


@dataclass(frozen=True)
class View:
    body: bytes
    revision: int
    etag: str
    """A strong HTTP entity tag: this process's epoch and the revision, quoted."""


class JobViews:
    def __init__(
        self, store: Store, max_views: int = DEFAULT_MAX_VIEWS, max_bytes: int = DEFAULT_MAX_BYTES
    ) -> None:
        if max_views < 1:
            raise ValueError(f"max_views must be at least 1, got {max_views}")
        if max_bytes < 1:
            raise ValueError(f"max_bytes must be at least 1, got {max_bytes}")
        self._store = store
        self._max = max_views
        self._max_bytes = max_bytes
        self._bytes = 0
        self._views: OrderedDict[Hashable, View] = OrderedDict()
        self._building: dict[Hashable, tuple[int, asyncio.Task[View]]] = {}

    @property
    def size(self) -> tuple[int, int]:
        """The views held and their bytes."""
        return len(self._views), self._bytes

    def current(self, key: Hashable, job_id: str) -> View | None:
        """The view under `key` if it is still up to date with `job_id`'s revision."""
        view = self._views.get(key)
        if view is None or view.revision != self._store.repo.revision(job_id):
            return None
        self._views.move_to_end(key)
        return view

    async def get(self, key: Hashable, job_id: str, build: Callable[[Repository], bytes]) -> View:
        """The view under `key`, rebuilt with `build` (on the store thread) if `job_id` changed.

        `key` names what `build` makes (include every argument it depends on); `job_id`
        is the job whose revision it follows (`ALL_JOBS` for views over every job).
        """
        view = self.current(key, job_id)
        if view is None:
            revision = self._store.repo.revision(job_id)
            building = self._building.get(key)
            if building is None or building[0] != revision:
                task = asyncio.ensure_future(self._build(key, job_id, build))
                building = (revision, task)
                self._building[key] = building
            # Shielded: a caller that goes away must not cancel the build others await.
            view = await asyncio.shield(building[1])
        return view

    async def _build(
        self, key: Hashable, job_id: str, build: Callable[[Repository], bytes]
    ) -> View:
        repo = self._store.repo

        def run() -> View:
            revision = repo.revision(job_id)
            return View(build(repo), revision, f'"{repo.epoch}-{revision}"')

        try:
            view = await self._store.run(run)
        finally:
            building = self._building.get(key)
            if building is not None and building[1] is asyncio.current_task():
                del self._building[key]
        held = self._views.get(key)
        if held is None or held.revision <= view.revision:
            self._keep(key, view, held)
        return view

    def _keep(self, key: Hashable, view: View, replaced: View | None) -> None:
        if replaced is not None:
            self._bytes -= len(replaced.body)
        self._views[key] = view
        self._views.move_to_end(key)
        self._bytes += len(view.body)
        # The newest view stays even alone over the byte bound: it is being served.
        while len(self._views) > 1 and (
            len(self._views) > self._max or self._bytes > self._max_bytes
        ):
            _, evicted = self._views.popitem(last=False)
            self._bytes -= len(evicted.body)
