"""Where benchmark jobs run: in this process, in a process pool, or on a Ray cluster.

Every executor runs the same pure job function (:func:`run_loaded_job`), so the records
are the same whichever one runs them; only ``ms_per_step`` (a wall-clock measure)
differs. A pool worker loads a map once (:func:`signnav.evaluation.suite.load_spec`
caches it); a Ray worker takes it from the object store, where the driver put it once.
Every job that needs one builds a fresh reasoner.

Each executor yields a record as soon as its job is done, one job at a time, so that an
interrupt or a killed driver loses no finished record (see :meth:`ProcessExecutor.run`).
"""

from __future__ import annotations

import contextlib
import importlib.util
import itertools
import logging
import multiprocessing
import os
import signal
import socket
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any, Protocol

from signnav.errors import ConfigError, SignnavError, WorkerError
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.runner import EpisodeSettings, run_episode
from signnav.evaluation.suite import EnvSpec, Job, load_spec
from signnav.policies.base import method_spec, needs_reasoner
from signnav.registry import Registry
from signnav.world.episodes import EpisodeSet
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap

__all__ = [
    "EXECUTORS",
    "Executor",
    "JobConfig",
    "ProcessExecutor",
    "RayExecutor",
    "SerialExecutor",
    "check_ray_address",
    "default_workers",
    "largest_first",
    "make_executor",
    "resolve_ray_address",
    "run_job",
    "run_loaded_job",
]

#: Where a benchmark's jobs run, by name: a factory from (workers, ray address) to an
#: :class:`Executor`.
EXECUTORS: Registry[Callable[[int | None, str | None], Executor]] = Registry("executor")


@dataclass(frozen=True, slots=True, kw_only=True)
class JobConfig:
    """What every job of a benchmark shares: the reasoning backend, the episode settings
    (window, step limit, sensor model) and record options. ``keep_path`` keeps each
    episode's path and the answers its questions got (what a report replays from)."""

    llm: str = "rules"
    llm_config: Mapping[str, Any] = field(default_factory=dict)
    keep_path: bool = True
    settings: EpisodeSettings = field(default_factory=EpisodeSettings)


def run_job(job: Job, config: JobConfig) -> EpisodeRecord:
    """Run one job; a pure function of its arguments (up to ``ms_per_step``).

    A policy or backend failing with anything but a :class:`SignnavError` (a bug) is
    re-raised as a ``RuntimeError`` naming the job, the original as its cause.
    """
    return run_loaded_job(job, load_spec(job.env), config)


def run_loaded_job(job: Job, spec: tuple[GridMap | MultiLevelMap, EpisodeSet], config: JobConfig
                   ) -> EpisodeRecord:
    """:func:`run_job` on the map and episodes of ``job.env``, already loaded."""
    grid_map, episodes = spec
    method = method_spec(job.method)  # parsed once here, in the process that runs it
    reasoner = None
    if needs_reasoner(method):
        from signnav.reasoning import make_reasoner

        reasoner = make_reasoner(config.llm, **dict(config.llm_config))
    try:
        return run_episode(grid_map, episodes[job.episode], method=method,
                           reasoner=reasoner, env_name=job.env.name, index=job.episode,
                           keep_path=config.keep_path, keep_answers=config.keep_path,
                           **config.settings.kwargs())
    except SignnavError:
        raise
    except Exception as exc:
        raise RuntimeError(f"{job.method} on {job.env.name} episode {job.episode} failed: "
                           f"{type(exc).__name__}: {exc}") from exc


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
    # Ctrl-C (a SIGINT to the terminal's whole process group) is the parent's to
    # handle: it stops handing out jobs and lets the workers finish the episode they
    # are on instead of dying with a traceback each.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # So is a SIGTERM sent to the whole group (SLURM signals every process of a job).
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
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
            # forking a process that runs threads is unsafe. A future stays in ``live``
            # until its record has been taken (the ``yield`` returned), so an interrupt
            # thrown in at that ``yield`` hands the record over again, never loses it.
            live: set[Future[EpisodeRecord]] = {pool.submit(run_job, job, config)
                                                for job in largest_first(jobs)}
            try:
                while live:
                    done, _ = wait(live, return_when=FIRST_COMPLETED)
                    for future in done:
                        yield _result(future)
                        live.discard(future)
            except KeyboardInterrupt:
                for future in live:
                    future.cancel()  # the queued ones; those running cannot be
                live = {f for f in live if not f.cancelled()}
                while live:  # a second Ctrl-C lands in the finally below
                    done, _ = wait(live, return_when=FIRST_COMPLETED)
                    for future in done:
                        if future.exception() is None:
                            yield future.result()
                        live.discard(future)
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
    # Then let the manager thread finish closing its wake-up pipe: Python 3.11's exit
    # hook wakes every pool's thread, and one still closing its pipe then fails with
    # "Bad file descriptor" (a traceback at exit after a second Ctrl-C on a loaded box).
    manager = getattr(pool, "_executor_manager_thread", None)
    if manager is not None:
        with contextlib.suppress(Exception):
            manager.join(timeout=max(0.1, deadline - time.monotonic()))


class RayExecutor:
    """Runs jobs as Ray tasks, on the cluster at ``address`` or on a private local one.

    Ray is the optional extra ``signnav[ray]``. The cluster's workers must be able to
    import signnav (install it there, or start the cluster from this environment). Each
    map goes into the object store once (``ray.put``) and every job on it takes a
    reference, so workers never read map files and nothing is pickled per job.

    ``address`` (else ``RAY_ADDRESS``) joins a running cluster; ``workers`` then bounds
    the jobs in flight (default: the cluster's CPUs when the run starts). Without an
    address (or with ``"local"``) a private one-node cluster of ``workers`` CPUs
    (default: this machine's) is started under a watchdog that stops it with this
    process, however it ends (:class:`~signnav.evaluation.ray_cluster.LocalRayCluster`).
    If Ray is already initialised in this process, it is used as it is.
    """

    def __init__(self, workers: int | None = None, *, address: str | None = None) -> None:
        if workers is not None and workers < 1:
            raise ConfigError(f"--workers must be at least 1, got {workers}")
        self.workers = workers
        self.address = address

    def run(self, jobs: Sequence[Job], config: JobConfig) -> Iterator[EpisodeRecord]:
        """Yield records as they finish: one job a task, at most ``workers`` (else the
        cluster's CPUs) in flight.

        Interrupts behave as the process pool's: the first Ctrl-C hands out nothing more,
        waits for the jobs in flight and yields their records, then raises
        ``KeyboardInterrupt``; a second one cancels them at once. A task whose worker or
        node dies is retried by Ray (three times); past that it is a
        :class:`WorkerError`. A job's own error is raised as it is.
        """
        if not jobs:
            return
        ray = _import_ray()
        with self._cluster(ray) as slots:
            yield from _ray_stream(ray, largest_first(jobs), config, slots)

    @contextlib.contextmanager
    def _cluster(self, ray: Any) -> Iterator[int]:
        """Join (or start) the cluster for one run; yields how many jobs may be in flight."""
        if ray.is_initialized():  # the caller's Ray, used and left as it is
            yield self.workers or _cluster_cpus(ray)
            return
        address, source = resolve_ray_address(self.address)
        local = None
        if address is None:
            from signnav.evaluation.ray_cluster import LocalRayCluster

            local = LocalRayCluster.start(self.workers or default_workers())
            address, source = local.address, "the local Ray cluster"
        try:
            _join(ray, address, source)
            try:
                yield self.workers or _cluster_cpus(ray)
            finally:
                ray.shutdown()
        finally:
            if local is not None:
                local.stop()


def _import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise ConfigError("--executor ray needs Ray: pip install 'signnav[ray]'") from None
    return ray


def _cluster_cpus(ray: Any) -> int:
    return max(1, int(ray.cluster_resources().get("CPU", 1)))


JOIN_PROBE_S = 10.0  # how long a cluster's address may take to answer a TCP connect


def resolve_ray_address(address: str | None = None) -> tuple[str | None, str]:
    """The cluster to join, and where it was given: ``address`` (``--ray-address``),
    else ``RAY_ADDRESS``; ``(None, ...)`` means a private local cluster (also for
    ``"local"``)."""
    if address is None and os.environ.get("RAY_ADDRESS"):
        address, source = os.environ["RAY_ADDRESS"], "RAY_ADDRESS"
    else:
        source = "--ray-address"
    return (None if address in (None, "local") else address), source


def check_ray_address(address: str, source: str = "--ray-address") -> None:
    """Refuse, in one line and within :data:`JOIN_PROBE_S`, an address that is not
    ``HOST:PORT`` (or ``auto``, or ``ray://HOST:PORT``) or that nothing answers at
    (``ray.init`` alone retries one for minutes)."""
    if address == "auto":
        return
    where = address if source.startswith("the ") else f"{source} {address}"
    host, sep, port = address.removeprefix("ray://").rpartition(":")
    host = host.removeprefix("[").removesuffix("]")
    if not sep or not host or not port.isdigit() or "/" in host or not 0 < int(port) < 65536:
        raise ConfigError(f"{where}: not a Ray cluster address; give HOST:PORT (the head "
                          "node's, e.g. 10.0.0.5:6379), or leave it out for a local cluster")
    try:
        socket.create_connection((host, int(port)), timeout=JOIN_PROBE_S).close()
    except OSError as exc:
        raise ConfigError(f"{where}: no Ray cluster answers there ({exc.strerror or exc}); "
                          "is `ray start --head` running there?") from None


def _join(ray: Any, address: str, source: str) -> None:
    """``ray.init(address)`` as a driver, each failure one line naming where it came from.

    Ray's SIGTERM handler is taken back out: this process decides what a SIGTERM does.
    """
    check_ray_address(address, source)
    where = address if source.startswith("the ") else f"{source} {address}"
    main = threading.current_thread() is threading.main_thread()
    sigterm = signal.getsignal(signal.SIGTERM) if main else None
    try:
        ray.init(address=address, log_to_driver=False, logging_level=logging.WARNING)
    except Exception as exc:
        first = (str(exc).strip().splitlines() or [""])[0]
        raise ConfigError(f"{where}: cannot join the Ray cluster ({type(exc).__name__}: "
                          f"{first})") from None
    finally:
        if main:
            signal.signal(signal.SIGTERM, sigterm)


def _ray_stream(ray: Any, jobs: Sequence[Job], config: JobConfig, slots: int
                ) -> Iterator[EpisodeRecord]:
    """Yield each record as its task ends, keeping at most ``slots`` tasks in flight.

    A task stays in ``running`` until its record has been taken (the ``yield`` returned),
    so an interrupt thrown in at that ``yield`` hands the record over again rather than
    losing it; the consumer writes each job once.
    """
    remote = ray.remote(num_cpus=1)(run_loaded_job)
    config_ref = ray.put(config)
    maps: dict[EnvSpec, Any] = {}  # env -> object ref of its (map, episodes), put once
    queue = iter(jobs)
    running: dict[Any, Job] = {}

    def hand_out() -> None:
        for job in itertools.islice(queue, max(0, slots - len(running))):
            if job.env not in maps:
                maps[job.env] = ray.put(load_spec(job.env))
            running[remote.remote(job, maps[job.env], config_ref)] = job

    try:
        try:
            hand_out()
            while running:
                ref = _first_done(ray, running)
                record = _ray_record(ray, ref)
                yield record
                del running[ref]
                hand_out()
        except KeyboardInterrupt:
            while running:  # nothing more is handed out; a second Ctrl-C lands below
                ref = _first_done(ray, running)
                try:
                    record = _ray_record(ray, ref)
                except Exception:  # a failed job has no record to keep
                    del running[ref]
                    continue
                yield record
                del running[ref]
            raise
    finally:
        for ref in running:
            with contextlib.suppress(Exception):
                ray.cancel(ref, force=True)


_WAIT_S = 0.1  # how long one ray.wait blocks before Python may handle a signal


def _first_done(ray: Any, running: Mapping[Any, Job]) -> Any:
    """The first task of ``running`` to end.

    ``ray.wait`` looks at signals only about once a second, and two Ctrl-Cs that come
    before it looks are one: waiting in short slices lets Python see each at once.
    """
    while True:
        done, _ = ray.wait(list(running), num_returns=1, timeout=_WAIT_S)
        if done:
            return done[0]


def _ray_record(ray: Any, ref: Any) -> EpisodeRecord:
    from ray.exceptions import RayError, RayTaskError

    try:
        record: EpisodeRecord = ray.get(ref)
    except RayTaskError as exc:  # the job's own error, as the process pool raises it
        cause = exc.cause
        if isinstance(cause, Exception):
            raise cause from None
        raise
    except RayError as exc:
        raise WorkerError(f"a Ray worker or node died before finishing its episode "
                          f"({type(exc).__name__}), also on Ray's retries; the episodes "
                          "finished before are kept: rerun the same command to go on") \
            from None
    return record


def make_executor(name: str, *, workers: int | None = None,
                  ray_address: str | None = None) -> Executor:
    """The executor called ``name`` (``process`` or ``ray``; :data:`EXECUTORS`).

    ``process`` with one worker runs in this process (no pool to start).
    """
    return EXECUTORS.get(name)(workers, ray_address)


def _process(workers: int | None, ray_address: str | None) -> Executor:
    n = workers if workers is not None else default_workers()
    if n < 1:
        raise ConfigError(f"--workers must be at least 1, got {n}")
    return SerialExecutor() if n == 1 else ProcessExecutor(n)


def _ray(workers: int | None, ray_address: str | None) -> Executor:
    if importlib.util.find_spec("ray") is None:  # said now, not once a run has begun
        _import_ray()
    return RayExecutor(workers, address=ray_address)


EXECUTORS.add("process", _process,
              summary="a pool of worker processes on this machine (--workers, default: "
                      "the CPU count; one worker runs in this process)")
EXECUTORS.add("ray", _ray,
              summary="a Ray cluster (--ray-address, default: start one); the ray extra")
