"""Views derived from a job's stored data (e.g. its API JSON), built once per revision.

A view is rebuilt only when the job's revision (`Repository.revision`) moved past the one
it was built at, so readers polling an unchanged job cost a dict lookup, not a rebuild.
The build runs on the store thread and reads the revision there first: every write runs on
that thread too, so nothing committed after the build started can hide behind its revision.
Concurrent requests for the same missing view share one build.
"""

from __future__ import annotations

import asyncio
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Generic, TypeVar

from cell.store.repository import Repository

if TYPE_CHECKING:
    from cell.store.store import Store

T = TypeVar("T")

DEFAULT_MAX_VIEWS = 256


@dataclass(frozen=True)
class View(Generic[T]):
    value: T
    revision: int
    etag: str
    """A strong HTTP entity tag: this process's epoch and the revision, quoted."""


class JobViews:
    def __init__(self, store: Store, max_views: int = DEFAULT_MAX_VIEWS) -> None:
        if max_views < 1:
            raise ValueError(f"max_views must be at least 1, got {max_views}")
        self._store = store
        self._max = max_views
        self._views: OrderedDict[Hashable, View[object]] = OrderedDict()
        self._building: dict[Hashable, tuple[int, asyncio.Task[View[object]]]] = {}

    def current(self, key: Hashable, job_id: str) -> View[object] | None:
        """The view under `key` if it is still up to date with `job_id`'s revision."""
        view = self._views.get(key)
        if view is None or view.revision != self._store.repo.revision(job_id):
            return None
        self._views.move_to_end(key)
        return view

    async def get(self, key: Hashable, job_id: str, build: Callable[[Repository], T]) -> View[T]:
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
        return view  # type: ignore[return-value]

    async def _build(
        self, key: Hashable, job_id: str, build: Callable[[Repository], T]
    ) -> View[object]:
        repo = self._store.repo

        def run() -> View[object]:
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
            self._views[key] = view
            self._views.move_to_end(key)
            while len(self._views) > self._max:
                self._views.popitem(last=False)
        return view
