"""The benchmark harness behind ``signnav bench``: run, record, resume, summarise.

An output folder holds:

* ``results.jsonl``: one :class:`EpisodeRecord` a line, appended (one ``write`` call, so
  a line is never cut by another) as each episode finishes. A rerun skips the episodes
  already there, so an interrupted run loses nothing that finished.
* ``bench.json``: what the folder is a benchmark of (environments, methods, reasoner,
  episode settings: sensor model, perception, window, step limit), merged over reruns,
  so that summaries keep one order whatever finished first; a report replays with it.
* ``summary.json``, ``table.md``, ``table.tex``: rebuilt from the results after every
  run, or by :func:`report` (``signnav bench-report``) from one or several folders.

A folder has one writer at a time (:func:`~signnav.evaluation.outfolder.lock_folder`);
``bench.json`` and the reports are replaced whole.
"""

from __future__ import annotations

import inspect
import json
import os
from collections.abc import Callable, Generator, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr, ValidationError

from signnav.errors import ConfigError, OutputError, SignnavError
from signnav.evaluation.executors import Executor, JobConfig, SerialExecutor
from signnav.evaluation.metrics import EpisodeRecord, describe_record_error
from signnav.evaluation.outfolder import lock_folder, write_atomic
from signnav.evaluation.runner import EpisodeSettings
from signnav.evaluation.suite import (
    EnvSpec,
    JobKey,
    episode_fingerprints,
    make_jobs,
    shard_jobs,
)
from signnav.evaluation.tables import Summary, summarise, table_latex, table_markdown
from signnav.perception import make_perception
from signnav.policies.base import method_spec, needs_reasoner
from signnav.registry import Spec
from signnav.secrets import public_options, public_spec
from signnav.world.files import MAX_RESULTS_BYTES, loads_json, read_bytes, read_text
from signnav.world.observation import parse_sensor

__all__ = [
    "MANIFEST_FILE",
    "RESULTS_FILE",
    "SUMMARY_FILE",
    "TABLE_MD_FILE",
    "TABLE_TEX_FILE",
    "BenchOutcome",
    "Manifest",
    "ManifestModel",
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
FINGERPRINT_KEY = "fingerprint"  # in a results line, beside the record's fields

Fingerprints = Mapping[tuple[str, int], str]  # (env, episode) -> fingerprint


def fingerprints(*env_lists: Iterable[EnvSpec], strict: bool = True
                 ) -> dict[tuple[str, int], str]:
    """The fingerprint of every episode of the environments given, as they are now.

    With ``strict=False`` an environment that cannot be loaded any more (a moved map
    file, read by ``bench-report``) is left out, so its records are not checked.
    """
    out: dict[tuple[str, int], str] = {}
    for envs in env_lists:
        for env in envs:
            try:
                fps = episode_fingerprints(env)
            except SignnavError:
                if strict:
                    raise
                continue
            out.update(((env.name, i), fp) for i, fp in enumerate(fps))
    return out


# -- results.jsonl ----------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class ResultsRead:
    """The records of a results file, first of each (env, method, episode) kept."""

    records: list[EpisodeRecord]
    dropped: list[str] = field(default_factory=list)  # what was skipped, for people
    stale: int = 0  # records of an episode whose map or episode has changed since

    @property
    def keys(self) -> set[JobKey]:
        return {(r.env, r.method, r.episode) for r in self.records}


def read_results(path: Path, *, repair: bool = False,
                 fingerprints: Fingerprints | None = None) -> ResultsRead:
    """Read ``results.jsonl``.

    Each line is checked against :class:`~signnav.evaluation.metrics.RecordModel`. A
    *last* line that is not whole JSON (a write cut short by a kill) is skipped and
    reported, and with ``repair`` cut from the file so the next append starts on a line
    of its own. Any other line that is not a record (not JSON, or a field that does not
    fit: a string ``steps``, an SPL of 57) raises :class:`ConfigError` naming the file,
    the line and the field.

    With ``fingerprints`` ((env, episode) -> fingerprint of the map and the episode as
    they are now), a record made from another version of its map or episode is stale:
    skipped (and counted), so that its episode is run again. An environment missing
    from ``fingerprints`` is not checked; there, of two records of one job made from
    different versions, the later (newer) one wins.
    """
    if not os.path.lexists(path):
        return ResultsRead([])
    data = read_bytes(path, "the results file", ConfigError, max_bytes=MAX_RESULTS_BYTES)
    known_envs = {env for env, _ in fingerprints} if fingerprints else set()
    stale: dict[str, int] = {}
    lines = data.split(b"\n")
    # After the last "\n" comes either nothing or a line whose write was cut short.
    records: list[EpisodeRecord] = []
    dropped: list[str] = []
    seen: dict[JobKey, tuple[int, str | None]] = {}  # -> where it is kept, its fingerprint
    offset = 0
    for n, raw in enumerate(lines, start=1):
        last = n == len(lines) or (n == len(lines) - 1 and lines[-1] == b"")
        start, offset = offset, offset + len(raw) + 1
        if not raw.strip():
            continue
        try:
            line = loads_json(raw, "the line", _BadLine)
            if not isinstance(line, dict):
                raise ValueError("not a JSON object")
            fingerprint = line.pop(FINGERPRINT_KEY, None)
            if fingerprint is not None and not isinstance(fingerprint, str):
                raise ValueError(f"{FINGERPRINT_KEY} must be a string, got {fingerprint!r}")
            record = EpisodeRecord.from_dict(line)
        except (_BadLine, ValueError, TypeError, KeyError, RecursionError) as exc:
            # Only a last line that is not whole JSON is a write cut short; a whole line
            # that is no record (a forged field) is refused, never cut.
            if not (last and isinstance(exc, _BadLine)):
                raise ConfigError(f"{path}:{n}: not an episode record ({_problem(exc)}); "
                                  "remove the line or use another --out") from None
            dropped.append(f"{path}:{n}: skipped a truncated last line ({len(raw)} bytes)")
            if repair:
                with path.open("r+b") as fh:
                    fh.truncate(start)
            continue
        key = (record.env, record.method, record.episode)
        if fingerprints and record.env in known_envs and fingerprint is not None \
                and fingerprints.get((record.env, record.episode)) != fingerprint:
            stale[record.env] = stale.get(record.env, 0) + 1
            continue
        if key in seen:
            at, earlier = seen[key]
            if fingerprint is not None and earlier is not None and fingerprint != earlier:
                # Made from another version of the episode than the one before it: the
                # newer record wins (the earlier one is stale, whether or not the map can
                # still be read to tell).
                records[at] = record
                seen[key] = (at, fingerprint)
                stale[record.env] = stale.get(record.env, 0) + 1
            else:
                dropped.append(f"{path}:{n}: skipped a second record of {key}")
            continue
        seen[key] = (len(records), fingerprint)
        records.append(record)
    if repair and data and not data.endswith(b"\n") and not dropped:
        with path.open("ab") as fh:  # a whole record lacking its newline
            fh.write(b"\n")
    for env, count in stale.items():
        dropped.append(f"{path}: {count} record(s) of {env!r} were made from another "
                       "version of its map or episodes; they are ignored (and run again)")
    return ResultsRead(records, dropped, stale=sum(stale.values()))


class _BadLine(SignnavError):
    pass


def _problem(exc: Exception) -> str:
    """What is wrong with a results line, in words."""
    if isinstance(exc, KeyError):
        return f"missing key {exc.args[0]!r}" if exc.args else "a key is missing"
    if isinstance(exc, json.JSONDecodeError):
        return f"not JSON: {exc.msg}"
    text = str(exc)
    return text if len(text) <= 120 else text[:117] + "..."


def append_record(fd: int, record: EpisodeRecord, fingerprint: str | None = None) -> None:
    """Append one record as one line with a single ``write`` on an ``O_APPEND`` file.

    One write per line means lines from concurrent shards never interleave, and the
    line is in the operating system's hands (it survives a kill -9) when this returns.
    ``fingerprint`` (of the map and episode the record was made from) goes into the line.
    """
    d = record.to_dict()
    if fingerprint is not None:
        d[FINGERPRINT_KEY] = fingerprint
    line = (json.dumps(d, ensure_ascii=False, allow_nan=False) + "\n")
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
    # A manifest written before a setting existed has its default (a window sensor).
    settings: EpisodeSettings = field(default_factory=EpisodeSettings)

    def merge(self, other: Manifest, *, where: str, other_where: str = "this run uses"
              ) -> Manifest:
        """Both manifests' environments and methods (ours first); the reasoner must agree.

        A mismatch says ``"{where} holds results with --llm A; {other_where} --llm B"``.
        """
        if (self.llm, self.llm_config) != (other.llm, other.llm_config):
            raise ConfigError(
                f"{where} holds results with {_llm_words(self)}; {other_where} "
                f"{_llm_words(other)}; use another --out")
        if self.settings != other.settings:
            raise ConfigError(f"{where} holds results with "
                              f"{self.settings.flags(other.settings)}; {other_where} "
                              f"{other.settings.flags(self.settings)}; use another --out")
        names = {e.name: e for e in self.envs}
        for env in other.envs:
            if env.name in names and names[env.name] != env:
                raise ConfigError(f"{where}: environment {env.name!r} is already benchmarked "
                                  "from another source; use another --out")
        envs = self.envs + [e for e in other.envs if e.name not in names]
        methods = self.methods + [m for m in other.methods if m not in self.methods]
        return Manifest(envs=envs, methods=methods, llm=self.llm, llm_config=self.llm_config,
                        settings=self.settings)

    def with_llm(self, other: Manifest) -> Manifest:
        """This manifest's environments and methods with ``other``'s reasoner and
        episode settings."""
        return Manifest(envs=self.envs, methods=self.methods, llm=other.llm,
                        llm_config=other.llm_config, settings=other.settings)

    def to_dict(self) -> dict[str, Any]:
        return {"format": MANIFEST_FORMAT, "llm": self.llm, "llm_config": self.llm_config,
                **self.settings.to_dict(), "methods": self.methods,
                "envs": [e.to_dict() for e in self.envs]}

    @classmethod
    def read(cls, folder: Path) -> Manifest | None:
        """The folder's ``bench.json`` (``None`` when it has none), checked against
        :class:`ManifestModel`; one that does not fit is a :class:`ConfigError` naming
        the field."""
        path = folder / MANIFEST_FILE
        if not os.path.lexists(path):
            return None
        d = loads_json(read_text(path, "bench manifest", ConfigError),
                       f"{path}: the bench manifest", ConfigError)
        try:
            model = ManifestModel.model_validate(d)
            settings = EpisodeSettings(view=model.view, horizon=model.horizon,
                                       sensor=model.sensor, perception=model.perception,
                                       text_noise=model.text_noise)
        except ValidationError as exc:
            raise ConfigError(f"{path}: not a signnav bench manifest "
                              f"({describe_record_error(exc)}); fix it or use another "
                              "--out") from None
        except ConfigError as exc:  # a setting that is no setting (an unknown sensor)
            raise ConfigError(f"{path}: not a signnav bench manifest ({exc}); fix it or "
                              "use another --out") from None
        return cls(envs=[EnvSpec(name=e.name, group=e.group, title=e.title or e.name,
                                 map_path=e.map_path, episodes_path=e.episodes_path)
                         for e in model.envs],
                   methods=list(model.methods), llm=public_spec(model.llm),
                   llm_config=public_options(dict(model.llm_config)), settings=settings)

    def write(self, folder: Path) -> None:
        write_atomic(folder / MANIFEST_FILE, json.dumps(self.to_dict(), indent=2) + "\n")


class _EnvModel(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True)
    name: Annotated[StrictStr, Field(min_length=1)]
    group: StrictStr = "other"
    title: StrictStr | None = None
    map_path: StrictStr | None = None
    episodes_path: StrictStr | None = None


class ManifestModel(BaseModel):
    """What ``bench.json`` may hold (:meth:`Manifest.to_dict` writes it)."""

    model_config = ConfigDict(extra="ignore", frozen=True)
    format: Literal["signnav-bench/1"]
    llm: Annotated[StrictStr, Field(min_length=1)]
    llm_config: dict[str, Any] = {}
    # A setting a manifest was written before has its default (EpisodeSettings).
    sensor: StrictStr = "window"
    perception: StrictStr = "truth"
    text_noise: StrictStr = "none"
    view: Annotated[StrictInt, Field(ge=1)] | None = None
    horizon: Annotated[StrictInt, Field(ge=1)] | None = None
    methods: list[Annotated[StrictStr, Field(min_length=1)]]
    envs: list[_EnvModel]


def _llm_words(manifest: Manifest) -> str:
    options = " ".join(f"--llm-option {k}={v}" for k, v in sorted(manifest.llm_config.items()))
    return f"--llm {manifest.llm}" + (f" {options}" if options else "")


def _make_folder(folder: Path) -> None:
    if folder.exists() and not folder.is_dir():
        raise OutputError(f"--out {folder} is a file, not a folder; give a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"--out {folder}: cannot create the folder "
                          f"({exc.strerror or exc})") from None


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
    methods: Sequence[str | Spec],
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
    # Each method parsed once (an unknown method or option fails before any work) and
    # named by its canonical spec: ours:alpha=0.50 and ours:alpha=0.5 are one method.
    specs = list({s.text: s for s in (method_spec(m) for m in methods)}.values())
    names = [s.text for s in specs]
    if any(needs_reasoner(s) for s in specs):  # so does a bad backend or option
        from signnav.reasoning import make_reasoner

        make_reasoner(config.llm, **dict(config.llm_config))
    folder = Path(out)
    settings = config.settings  # checked when made: a bad spec fails before any work
    if settings.perception != "truth":  # needs a camera; loads the engine
        make_perception(settings.perception, sensor=parse_sensor(settings.sensor))
    _make_folder(folder)
    with lock_folder(folder, "signnav bench"):  # one writer a folder, the second refused
        return _run_locked(folder, envs=envs, methods=names, episodes=episodes,
                           shard=shard, config=config, executor=executor,
                           on_start=on_start, on_record=on_record)


def _run_locked(
    folder: Path,
    *,
    envs: Sequence[EnvSpec],
    methods: Sequence[str],
    episodes: int | None,
    shard: tuple[int, int],
    config: JobConfig,
    executor: Executor,
    on_start: Callable[[int, int], None] | None,
    on_record: Callable[[EpisodeRecord], None] | None,
) -> BenchOutcome:
    """:func:`run_bench` once the folder's writer lock is held."""
    wanted = Manifest(envs=list(envs), methods=list(methods), llm=public_spec(config.llm),
                      llm_config=public_options(config.llm_config), settings=config.settings)
    jobs = shard_jobs(make_jobs(list(envs), list(methods), episodes), *shard)
    existing = Manifest.read(folder)
    results = folder / RESULTS_FILE
    current = fingerprints(envs)
    before = read_results(results, repair=True,
                          fingerprints={**fingerprints(existing.envs if existing else [],
                                                       strict=False), **current})
    if existing is not None and not before.records:
        existing = existing.with_llm(wanted)  # nothing recorded yet ties the reasoner
    manifest = existing.merge(wanted, where=str(folder)) if existing else wanted
    manifest.write(folder)
    done = before.keys
    todo = [j for j in jobs if j.key not in done]
    if on_start is not None:
        on_start(len(jobs), len(jobs) - len(todo))
    try:
        fd = os.open(results, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    except OSError as exc:
        raise OutputError(f"{results}: cannot open ({exc.strerror or exc})") from None
    asked = {j.key for j in todo}
    kept: set[JobKey] = set()

    def keep(record: EpisodeRecord) -> None:
        key = (record.env, record.method, record.episode)
        if key in kept:  # handed over again after an interrupt: it is on disk
            return
        if key not in asked:  # pragma: no cover - an executor bug
            raise RuntimeError(f"executor returned a record of {key}, not of a job given")
        try:
            append_record(fd, record, current.get((record.env, record.episode)))
        except OSError as exc:
            raise OutputError(
                f"{results}: cannot write ({exc.strerror or exc}); the {len(kept)} "
                "episode(s) finished before are kept: make room and rerun the same "
                "command") from None
        kept.add(key)
        if on_record is not None:
            on_record(record)

    try:
        _deliver(executor.run(todo, config), keep)
    finally:
        os.close(fd)
    ran = len(kept)
    after = read_results(results, fingerprints=fingerprints(manifest.envs, strict=False))
    summary = summarise(after.records, manifest.envs, manifest.methods)
    write_reports(folder, summary)
    return BenchOutcome(jobs=len(jobs), skipped=len(jobs) - len(todo), ran=ran,
                        summary=summary, dropped=before.dropped + after.dropped)


def _deliver(records: Iterator[EpisodeRecord], keep: Callable[[EpisodeRecord], None]
             ) -> None:
    """Hand every record the executor yields to ``keep`` (which must be idempotent),
    wherever a Ctrl-C lands.

    An interrupt that lands here (while a record is kept, say) rather than in the
    executor's wait is thrown into the executor once the record in hand is kept, so it
    is handled as if it had landed there: a first Ctrl-C still lets the running episodes
    finish. The executor then hands over the record it was yielding again.
    """
    interrupt: KeyboardInterrupt | None = None
    try:
        while True:
            record: EpisodeRecord | None = None
            try:
                while True:  # the loop's back edge, where signals land, is in the try
                    record = None
                    record = next(records) if interrupt is None else _throw(records, interrupt)
                    interrupt = None
                    keep(record)
            except StopIteration:
                return
            except KeyboardInterrupt as exc:
                if not _suspended(records):
                    raise  # the executor's own (or it cannot take one): it has stopped
                if record is not None:
                    keep(record)  # the interrupt may have come before it was written
                interrupt = exc
    finally:
        close = getattr(records, "close", None)
        if close is not None:
            close()  # stop the executor now (cancel queued jobs), also on Ctrl-C


def _suspended(records: Iterator[EpisodeRecord]) -> bool:
    """A generator paused at a ``yield`` (one an interrupt can be thrown into)."""
    return (isinstance(records, Generator)
            and inspect.getgeneratorstate(records) == inspect.GEN_SUSPENDED)


def _throw(records: Iterator[EpisodeRecord], interrupt: KeyboardInterrupt) -> EpisodeRecord:
    assert isinstance(records, Generator)
    record: EpisodeRecord = records.throw(interrupt)
    return record


def write_reports(folder: Path, summary: Summary) -> None:
    """``summary.json``, ``table.md`` and ``table.tex`` of ``summary`` in ``folder``."""
    write_atomic(folder / SUMMARY_FILE, json.dumps(summary.to_dict(), indent=2) + "\n")
    write_atomic(folder / TABLE_MD_FILE, table_markdown(summary))
    write_atomic(folder / TABLE_TEX_FILE, table_latex(summary))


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
        if not os.path.lexists(results):
            raise ConfigError(f"{d}: no {RESULTS_FILE} here (is it a signnav bench --out?)")
        m = Manifest.read(d)
        if m is not None:
            manifest = manifest.merge(m, where=f"the folder(s) before {d}",
                                      other_where=f"{d} holds") if manifest else m
        read = read_results(results, fingerprints=fingerprints(m.envs if m else [],
                                                               strict=False))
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
    _make_folder(target)
    with lock_folder(target, "signnav bench-report"):
        if manifest is not None and target not in dirs:
            manifest.write(target)
        write_reports(target, summary)
    return summary, notes
