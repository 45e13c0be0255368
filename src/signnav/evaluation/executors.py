"""Where benchmark jobs run: in this process, in a process pool, or on a Ray cluster.

Every executor runs the same pure job function (:func:`run_job`), so the records are the
same whichever one runs them; only ``ms_per_step`` (a wall-clock measure) differs. Each
worker process loads a map once (:func:`signnav.evaluation.suite.load_spec` caches it)
and builds a fresh reasoner for every job that needs one.
"""

from __future__ import annotations

import contextlib
import math
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Iterator, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

from signnav.errors import ConfigError, SignnavError, WorkerError
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.runner import run_episode
from signnav.evaluation.suite import Job, load_spec
from signnav.policies.base import needs_reasoner

__all__ = [
    "EXECUTORS",
    "Executor",
    "ExecutorName",
    "JobConfig",
    "ProcessExecutor",
    "RayExecutor",
    "SerialExecutor",
    "default_workers",
    "largest_first",
    "make_executor",
    "run_job",
    "run_jobs",
]

ExecutorName = Literal["process", "ray"]
EXECUTORS: tuple[ExecutorName, ...] = ("process", "ray")


@dataclass(frozen=True, slots=True, kw_only=True)
class JobConfig:
    """What every job of a benchmark shares: the reasoning backend, the sensor model and
    record options."""

    llm: str = "rules"
    llm_config: Mapping[str, Any] = field(default_factory=dict)
    keep_path: bool = True
    sensor: str = "window"
    perception: str = "truth"


def run_job(job: Job, config: JobConfig) -> EpisodeRecord:
    """Run one job; a pure function of its arguments (up to ``ms_per_step``).

    A policy or backend failing with anything but a :class:`SignnavError` (a bug) is
    re-raised as a ``RuntimeError`` naming the job, the original as its cause.
    """
    grid_map, episodes = load_spec(job.env)
    reasoner = None
    if needs_reasoner(job.method):
        from signnav.reasoning import make_reasoner

        reasoner = make_reasoner(config.llm, **dict(config.llm_config))
    try:
        return run_episode(grid_map, episodes[job.episode], method=job.method,
                           reasoner=reasoner, env_name=job.env.name, index=job.episode,
                           keep_path=config.keep_path, sensor=config.sensor,
                           perception=config.perception)
    except SignnavError:
        raise
    except Exception as exc:
        raise RuntimeError(f"{job.method} on {job.env.name} episode {job.episode} failed: "
                           f"{type(exc).__name__}: {exc}") from exc


def run_jobs(jobs: Sequence[Job], config: JobConfig) -> list[EpisodeRecord]:
    """Run jobs one after another (a chunk, for executors that ship several at once)."""
    return [run_job(job, config) for job in jobs]


def largest_first(jobs: Sequence[Job]) -> list[Job]:
    """Jobs on the largest maps first (stable), so no long episode starts last.

    Episode cost grows with the map, and a pool finishes soonest when its longest jobs
    start first; the order of the records never matters (they are keyed, not ranked).
    """
    def area(job: Job) -> int:
        rows, cols = load_spec(job.env)[0].shape
        return rows * cols

    return sorted(jobs, key=lambda j: -area(j))


def default_workers() -> int:
    """The CPUs this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not on Linux
        return os.cpu_count() or 1


class Executor(Protocol):
    """Runs jobs and yields each record as soon as it is finished, in any order."""

    def run(self, jobs: Sequence[Job], config: JobConfig) -> Iterator[EpisodeRecord]: ...


class SerialExecutor:
    """Runs the jobs in this process, in order (``--workers 1``)."""

    def run(self, jobs: Sequence[Job], config: JobConfig) -> Iterator[EpisodeRecord]:
        for job in jobs:
            yield run_job(job, config)


def _init_worker(parent: int) -> None:
    # Ctrl-C is the parent's to handle: it stops handing out jobs and lets the workers
    # finish the episode they are on instead of dying with a traceback each.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # A parent killed with SIGKILL cannot shut the pool down; without this, its workers
    # would wait for jobs forever.
    threading.Thread(target=_exit_with_parent, args=(parent,), daemon=True).start()


def _exit_with_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(0.5)
    os._exit(1)


class ProcessExecutor:
    """A local process pool; one job per task, so a finished episode comes back at once.

    On Linux the workers are forked, so they start with whatever maps the parent has
    already loaded (planning the jobs loads each one) and need no import time.
    """

    def __init__(self, workers: int, *, start_method: str | None = None) -> None:
        if workers < 1:
            raise ConfigError(f"--workers must be at least 1, got {workers}")
        self.workers = workers
        if start_method is None:
            methods = multiprocessing.get_all_start_methods()
            start_method = "fork" if "fork" in methods else methods[0]
        self.start_method = start_method

    def run(self, jobs: Sequence[Job], config: JobConfig) -> Iterator[EpisodeRecord]:
        """Yield records as they finish.

        The first Ctrl-C cancels the jobs not started, lets the workers finish the
        episodes they are on and yields those records too (so they are kept), then
        raises ``KeyboardInterrupt``. A second Ctrl-C kills the workers at once. A worker
        that dies (SIGKILL, the OOM killer) is a :class:`WorkerError`.
        """
        if not jobs:
            return
        context = multiprocessing.get_context(self.start_method)
        pool = ProcessPoolExecutor(max_workers=min(self.workers, len(jobs)), mp_context=context,
                                   initializer=_init_worker, initargs=(os.getpid(),))
        clean = False
        try:
            # Submit everything before the caller starts any thread (a progress bar):
            # forking a process that runs threads is unsafe.
            pending: set[Future[EpisodeRecord]] = {pool.submit(run_job, job, config)
                                                   for job in largest_first(jobs)}
            try:
                while pending:
                    done, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for future in done:
                        yield _result(future)
            except KeyboardInterrupt:
                for future in pending:
                    future.cancel()  # the queued ones; those running cannot be
                running = {f for f in pending if not f.cancelled()}
                while running:  # a second Ctrl-C lands in the finally below
                    done, running = wait(running, return_when=FIRST_COMPLETED)
                    for future in done:
                        if not future.cancelled() and future.exception() is None:
                            yield future.result()
                clean = True
                raise
            clean = True
        finally:
            if clean:
                pool.shutdown(wait=True, cancel_futures=True)
            else:
                _kill(pool)


def _result(future: Future[EpisodeRecord]) -> EpisodeRecord:
    try:
        return future.result()
    except BrokenProcessPool:
        raise WorkerError("a worker process died before finishing its episode (killed, or "
                          "out of memory?); the episodes finished before are kept: rerun "
                          "the same command to go on (with fewer --workers if memory is "
                          "short)") from None


def _kill(pool: ProcessPoolExecutor) -> None:
    """Stop a pool now: kill its workers, then shut it down without waiting."""
    processes = dict(getattr(pool, "_processes", None) or {})
    for process in processes.values():
        with contextlib.suppress(Exception):
            process.kill()
    pool.shutdown(wait=False, cancel_futures=True)
    # The pool's own manager thread reaps the killed workers too; a join that loses that
    # race returns before the exit is recorded, so wait (bounded) until it is.
    deadline = time.monotonic() + 5.0
    for process in processes.values():
        with contextlib.suppress(Exception):
            while process.exitcode is None and time.monotonic() < deadline:
                process.join(timeout=0.05)


class RayExecutor:
    """Runs chunks of jobs as Ray tasks, on the cluster at ``address`` or a local one.

    Ray is the optional extra ``signnav[ray]``. The cluster's workers must be able to
    import signnav (install it there, or start the cluster from this environment).
    """

    def __init__(self, workers: int | None = None, *, address: str | None = None,
                 chunk_size: int | None = None) -> None:
        if workers is not None and workers < 1:
            raise ConfigError(f"--workers must be at least 1, got {workers}")
        self.workers = workers
        self.address = address
        self.chunk_size = chunk_size

    def run(self, jobs: Sequence[Job], config: JobConfig) -> Iterator[EpisodeRecord]:
        if not jobs:
            return
        try:
            import ray
        except ImportError:
            raise ConfigError("--executor ray needs Ray: pip install 'signnav[ray]'") from None
        if not ray.is_initialized():
            if self.address is not None:
                ray.init(address=self.address, log_to_driver=False)
            else:
                ray.init(num_cpus=self.workers or default_workers(), log_to_driver=False,
                         include_dashboard=False)
        slots = self.workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
        # Ray's per-task cost is far above a pool's, so ship a few jobs a task: about four
        # tasks a CPU keeps every CPU busy to the end without many round trips.
        size = self.chunk_size or max(1, min(16, math.ceil(len(jobs) / (4 * slots))))
        remote = ray.remote(num_cpus=1)(run_jobs)
        ordered = largest_first(jobs)
        refs = [remote.remote(ordered[i : i + size], config)
                for i in range(0, len(ordered), size)]
        try:
            while refs:
                done, refs = ray.wait(refs, num_returns=1)
                records: list[EpisodeRecord] = ray.get(done[0])
                yield from records
        finally:
            for ref in refs:
                ray.cancel(ref)



def make_executor(name: str, *, workers: int | None = None,
                  ray_address: str | None = None) -> Executor:
    """The executor called ``name`` (``process`` or ``ray``).

    ``process`` with one worker runs in this process (no pool to start).
    """
    if name == "process":
        n = workers if workers is not None else default_workers()
        if n < 1:
            raise ConfigError(f"--workers must be at least 1, got {n}")
        return SerialExecutor() if n == 1 else ProcessExecutor(n)
    if name == "ray":
        return RayExecutor(workers, address=ray_address)
    raise ConfigError(f"unknown executor {name!r}; choose one of: {', '.join(EXECUTORS)}")
