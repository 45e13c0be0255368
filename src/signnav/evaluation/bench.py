"""The benchmark harness behind ``signnav bench``: run, record, resume, summarise.

An output folder holds:

* ``results.jsonl``: one :class:`EpisodeRecord` a line, appended (one ``write`` call, so
  shards may share the file) as each episode finishes. A rerun skips the episodes
  already there, so an interrupted run loses nothing that finished.
* ``bench.json``: what the folder is a benchmark of (environments, methods, reasoner,
  sensor model), merged over reruns, so that summaries keep one order whatever finished first.
* ``summary.json``, ``table.md``, ``table.tex``: rebuilt from the results after every
  run, or by :func:`report` (``signnav bench-report``) from one or several folders.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from signnav.errors import ConfigError
from signnav.evaluation.executors import Executor, JobConfig, SerialExecutor
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.suite import EnvSpec, Job, JobKey, make_jobs, shard_jobs
from signnav.evaluation.tables import Summary, summarise, table_latex, table_markdown
from signnav.policies.base import split_method
from signnav.world.observation import parse_sensor

__all__ = [
    "MANIFEST_FILE",
    "RESULTS_FILE",
    "SUMMARY_FILE",
    "TABLE_MD_FILE",
    "TABLE_TEX_FILE",
    "BenchOutcome",
    "Manifest",
    "ResultsRead",
    "append_record",
    "read_results",
    "report",
    "run_bench",
    "write_reports",
]

RESULTS_FILE = "results.jsonl"
MANIFEST_FILE = "bench.json"
SUMMARY_FILE = "summary.json"
TABLE_MD_FILE = "table.md"
TABLE_TEX_FILE = "table.tex"
MANIFEST_FORMAT = "signnav-bench/1"


# -- results.jsonl ----------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class ResultsRead:
    """The records of a results file, first of each (env, method, episode) kept."""

    records: list[EpisodeRecord]
    dropped: list[str] = field(default_factory=list)  # what was skipped, for people

    @property
    def keys(self) -> set[JobKey]:
        return {(r.env, r.method, r.episode) for r in self.records}


def read_results(path: Path, *, repair: bool = False) -> ResultsRead:
    """Read ``results.jsonl``.

    A malformed *last* line (a write cut short by a kill) is skipped and reported, and
    with ``repair`` cut from the file so the next append starts on a line of its own.
    A malformed line anywhere else is corruption and raises :class:`ConfigError`.
    """
    if not path.exists():
        return ResultsRead([])
    data = path.read_bytes()
    lines = data.split(b"\n")
    # After the last "\n" comes either nothing or a line whose write was cut short.
    records: list[EpisodeRecord] = []
    dropped: list[str] = []
    seen: set[JobKey] = set()
    offset = 0
    for n, raw in enumerate(lines, start=1):
        last = n == len(lines) or (n == len(lines) - 1 and lines[-1] == b"")
        start, offset = offset, offset + len(raw) + 1
        if not raw.strip():
            continue
        try:
            record = EpisodeRecord.from_dict(json.loads(raw))
        except (ValueError, TypeError, KeyError) as exc:
            if not last:
                raise ConfigError(f"{path}:{n}: not an episode record ({exc}); remove the "
                                  "line or use another --out") from None
            dropped.append(f"{path}:{n}: skipped a truncated last line ({len(raw)} bytes)")
            if repair:
                with path.open("r+b") as fh:
                    fh.truncate(start)
            continue
        key = (record.env, record.method, record.episode)
        if key in seen:
            dropped.append(f"{path}:{n}: skipped a second record of {key}")
            continue
        seen.add(key)
        records.append(record)
    if repair and data and not data.endswith(b"\n") and not dropped:
        with path.open("ab") as fh:  # a whole record lacking its newline
            fh.write(b"\n")
    return ResultsRead(records, dropped)


def append_record(fd: int, record: EpisodeRecord) -> None:
    """Append one record as one line with a single ``write`` on an ``O_APPEND`` file.

    One write per line means lines from concurrent shards never interleave, and the
    line is in the operating system's hands (it survives a kill -9) when this returns.
    """
    line = (json.dumps(record.to_dict(), ensure_ascii=False, allow_nan=False) + "\n")
    data = line.encode("utf-8")
    while data:
        written = os.write(fd, data)
        data = data[written:]


# -- bench.json -------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class Manifest:
    """What an output folder benchmarks; reruns may add environments and methods."""

    envs: list[EnvSpec]
    methods: list[str]
    llm: str
    llm_config: dict[str, Any] = field(default_factory=dict)
    sensor: str = "window"  # a manifest written before sensors existed is a window one

    def merge(self, other: Manifest, *, where: str) -> Manifest:
        """Both manifests' environments and methods (ours first); the reasoner and the
        sensor must agree."""
        if (self.llm, self.llm_config) != (other.llm, other.llm_config):
            raise ConfigError(
                f"{where} holds results with --llm {self.llm} {self.llm_config or ''}, not "
                f"--llm {other.llm} {other.llm_config or ''}; use another --out".replace("  ", " "))
        if self.sensor != other.sensor:
            raise ConfigError(f"{where} holds results with --sensor {self.sensor}, not "
                              f"--sensor {other.sensor}; use another --out")
        names = {e.name: e for e in self.envs}
        for env in other.envs:
            if env.name in names and names[env.name] != env:
                raise ConfigError(f"{where}: environment {env.name!r} is already benchmarked "
                                  "from another source; use another --out")
        envs = self.envs + [e for e in other.envs if e.name not in names]
        methods = self.methods + [m for m in other.methods if m not in self.methods]
        return Manifest(envs=envs, methods=methods, llm=self.llm, llm_config=self.llm_config,
                        sensor=self.sensor)

    def to_dict(self) -> dict[str, Any]:
        return {"format": MANIFEST_FORMAT, "llm": self.llm, "llm_config": self.llm_config,
                "sensor": self.sensor, "methods": self.methods,
                "envs": [e.to_dict() for e in self.envs]}

    @classmethod
    def read(cls, folder: Path) -> Manifest | None:
        path = folder / MANIFEST_FILE
        if not path.exists():
            return None
        try:
            d = json.loads(path.read_text(encoding="utf-8"))
            if d.get("format") != MANIFEST_FORMAT:
                raise ValueError(f"format is not {MANIFEST_FORMAT}")
            return cls(envs=[EnvSpec.from_dict(e) for e in d["envs"]],
                       methods=[str(m) for m in d["methods"]], llm=str(d["llm"]),
                       llm_config=dict(d.get("llm_config") or {}),
                       sensor=str(d.get("sensor", "window")))
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            raise ConfigError(f"{path}: not a signnav bench manifest ({exc})") from None

    def write(self, folder: Path) -> None:
        _write_atomic(folder / MANIFEST_FILE, json.dumps(self.to_dict(), indent=2) + "\n")


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


# -- running ----------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class BenchOutcome:
    jobs: int  # jobs of this invocation (after sharding)
    skipped: int  # of them, already in results.jsonl
    ran: int  # of them, run now
    summary: Summary
    dropped: list[str]  # notes on lines skipped while reading results


def run_bench(
    out: str | Path,
    *,
    envs: Sequence[EnvSpec],
    methods: Sequence[str],
    episodes: int | None = None,
    shard: tuple[int, int] = (1, 1),
    config: JobConfig | None = None,
    executor: Executor | None = None,
    on_start: Callable[[int, int], None] | None = None,
    on_record: Callable[[EpisodeRecord], None] | None = None,
) -> BenchOutcome:
    """Run every (env, method, episode) of the plan not yet in ``out``, then summarise.

    ``on_start(jobs, skipped)`` is called once the plan is known, before anything runs;
    ``on_record`` after each new record is on disk. The summary covers every record in
    the folder (a shard's summary includes what the other shards have written there).
    """
    config = config or JobConfig()
    executor = executor or SerialExecutor()
    if not envs:
        raise ConfigError("nothing to benchmark: give --suite or --env")
    if not methods:
        raise ConfigError("nothing to benchmark: give --methods")
    for m in methods:
        split_method(m)  # an unknown method or option fails before any work
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    sensor = str(parse_sensor(config.sensor))  # a bad spec fails before any work
    wanted = Manifest(envs=list(envs), methods=list(methods), llm=config.llm,
                      llm_config=dict(config.llm_config), sensor=sensor)
    existing = Manifest.read(folder)
    manifest = existing.merge(wanted, where=str(folder)) if existing else wanted
    jobs = shard_jobs(make_jobs(list(envs), list(methods), episodes), *shard)
    results = folder / RESULTS_FILE
    before = read_results(results, repair=True)
    manifest.write(folder)
    done = before.keys
    todo = [j for j in jobs if j.key not in done]
    if on_start is not None:
        on_start(len(jobs), len(jobs) - len(todo))
    ran = 0
    fd = os.open(results, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        for record in _checked(executor.run(todo, config), todo):
            append_record(fd, record)
            ran += 1
            if on_record is not None:
                on_record(record)
    finally:
        os.close(fd)
    after = read_results(results)
    summary = summarise(after.records, manifest.envs, manifest.methods)
    write_reports(folder, summary)
    return BenchOutcome(jobs=len(jobs), skipped=len(jobs) - len(todo), ran=ran,
                        summary=summary, dropped=before.dropped + after.dropped)


def _checked(records: Iterator[EpisodeRecord], jobs: list[Job]) -> Iterator[EpisodeRecord]:
    """Records as they come, checked to be records of the jobs handed out."""
    wanted = {j.key for j in jobs}
    try:
        for record in records:
            key = (record.env, record.method, record.episode)
            if key not in wanted:  # pragma: no cover - an executor bug
                raise RuntimeError(f"executor returned a record of {key}, not of a job given")
            wanted.discard(key)
            yield record
    finally:
        close = getattr(records, "close", None)
        if close is not None:
            close()  # stop the executor now (cancel queued jobs), also on Ctrl-C


def write_reports(folder: Path, summary: Summary) -> None:
    """``summary.json``, ``table.md`` and ``table.tex`` of ``summary`` in ``folder``."""
    _write_atomic(folder / SUMMARY_FILE, json.dumps(summary.to_dict(), indent=2) + "\n")
    _write_atomic(folder / TABLE_MD_FILE, table_markdown(summary))
    _write_atomic(folder / TABLE_TEX_FILE, table_latex(summary))


def report(folders: Iterable[str | Path], out: str | Path | None = None,
           ) -> tuple[Summary, list[str]]:
    """Merge the results of several output folders (shards) and write the reports.

    Records of the same (env, method, episode) in several folders are kept once (the
    first folder's). The reports go to ``out``, else the first folder.
    """
    dirs = [Path(f) for f in folders]
    if not dirs:
        raise ConfigError("give at least one benchmark folder")
    manifest: Manifest | None = None
    records: list[EpisodeRecord] = []
    seen: set[JobKey] = set()
    notes: list[str] = []
    for d in dirs:
        results = d / RESULTS_FILE
        if not results.exists():
            raise ConfigError(f"{d}: no {RESULTS_FILE} here (is it a signnav bench --out?)")
        m = Manifest.read(d)
        if m is not None:
            manifest = manifest.merge(m, where=f"{d} (vs the folders before it)") \
                if manifest else m
        read = read_results(results)
        notes += read.dropped
        for r in read.records:
            key = (r.env, r.method, r.episode)
            if key not in seen:
                seen.add(key)
                records.append(r)
    envs = manifest.envs if manifest else []
    methods = manifest.methods if manifest else []
    summary = summarise(records, envs, methods)
    target = Path(out) if out is not None else dirs[0]
    target.mkdir(parents=True, exist_ok=True)
    if manifest is not None and target not in dirs:
        manifest.write(target)
    write_reports(target, summary)
    return summary, notes
