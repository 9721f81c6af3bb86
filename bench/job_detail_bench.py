"""Job detail rebuild: incremental (what the service does) next to a build from scratch.

    .venv/bin/python bench/job_detail_bench.py [--steps 90] [--events 200] [--rounds 200]

A job the size of an assembly (steps with inputs and outputs, events with payloads) in a
temporary SQLite database. Each round makes one write a running job makes (an event, or a
step finishing and the next starting) and then rebuilds the detail twice: with the
service's builder, which reads only what changed, and with a fresh builder, which reads
and encodes everything. Both run on this thread, alternately, so the ratio is measured
side by side. The two bodies are checked equal as JSON every round.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

from cell.api.job_detail import JobDetailBuilder
from cell.store.repository import Repository, make_engine


def populate(repo: Repository, steps: int, events: int) -> tuple[str, int]:
    job = repo.create_job("shaft_gear_pin", {"seed": 3}, "bench", "Execute")
    for i in range(steps):
        step = repo.start_step(job.id, i, f"step{i}", "fix_shaft", {"pose": [1.0, 2.0, 3.0]})
        repo.finish_step(step.id, "done", {"pose": [1.0, 2.0, 3.0], "score": 0.9, "ok": True})
    for i in range(events):
        repo.append_event(job.id, "detection", {"part": "shaft", "n": i, "pose": [1.5, 2.5]})
    open_step = repo.start_step(job.id, steps, f"step{steps}", "fix_shaft", {"i": steps})
    return job.id, open_step.id


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=90)
    parser.add_argument("--events", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=200)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="flexcell-detail-bench-") as tmp:
        repo = Repository(make_engine(f"sqlite:///{Path(tmp) / 'flexcell.db'}"))
        job_id, open_step = populate(repo, args.steps, args.events)
        service = JobDetailBuilder()
        service.build(repo, job_id)
        incremental: list[float] = []
        full: list[float] = []
        for n in range(args.rounds):
            if n % 4 == 3:
                repo.finish_step(open_step, "done", {"n": n})
                open_step = repo.start_step(job_id, args.steps + n, f"s{n}", None, {}).id
            else:
                repo.append_event(job_id, "step", {"step": f"s{n}", "status": "running"})
            t0 = time.perf_counter()
            kept = service.build(repo, job_id)
            t1 = time.perf_counter()
            scratch = JobDetailBuilder().build(repo, job_id)
            t2 = time.perf_counter()
            incremental.append((t1 - t0) * 1000.0)
            full.append((t2 - t1) * 1000.0)
            if json.loads(kept) != json.loads(scratch):
                raise SystemExit(f"round {n}: the incremental detail differs from a full build")
        repo.dispose()
    inc, ful = statistics.median(incremental), statistics.median(full)
    print(f"job: {args.steps} steps, {args.events}+ events, {len(kept)} bytes of detail")
    print(f"rebuild after one write, median of {args.rounds}:")
    print(f"  incremental (service)  {inc:6.2f} ms")
    print(f"  from scratch           {ful:6.2f} ms")
    print(f"  ratio                  {ful / inc:6.1f}x")


if __name__ == "__main__":
    main()
