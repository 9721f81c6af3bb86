"""The async face of the store: repository calls on one dedicated thread, off the event loop.

One thread serialises every write, which is what SQLite wants and keeps the per-job event
counter free of races without database locks; PostgreSQL is reached the same way.
"""

from __future__ import annotations

import asyncio
import functools
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import ParamSpec, TypeVar

from cell.store.repository import Repository, make_engine
from cell.store.views import DEFAULT_MAX_BYTES, DEFAULT_MAX_VIEWS, JobViews

P = ParamSpec("P")
T = TypeVar("T")


class Store:
    def __init__(
        self,
        repo: Repository,
        executor: ThreadPoolExecutor,
        max_views: int = DEFAULT_MAX_VIEWS,
        max_view_bytes: int = DEFAULT_MAX_BYTES,
    ) -> None:
        self.repo = repo
        self._executor = executor
        self.views = JobViews(self, max_views, max_view_bytes)

    @classmethod
    async def open(
        cls, url: str, max_views: int = DEFAULT_MAX_VIEWS, max_view_bytes: int = DEFAULT_MAX_BYTES
    ) -> Store:
        executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix="flexcell-store")
        loop = asyncio.get_running_loop()
        repo = await loop.run_in_executor(executor, lambda: Repository(make_engine(url)))
        return cls(repo, executor, max_views, max_view_bytes)

    async def run(self, fn: Callable[P, T], *args: P.args, **kwargs: P.kwargs) -> T:
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(self._executor, functools.partial(fn, *args, **kwargs))

    async def close(self) -> None:
        await self.run(self.repo.dispose)
        self._executor.shutdown(wait=True)
