"""``--executor ray`` on a real two-node cluster: a head and a worker node, each started
as its own process with ``ray start`` (as on a SLURM allocation), on one machine.

The head has no CPUs, so every job runs on the worker node, in processes that have never
loaded a map: the maps can only come through the object store. The cluster has its own
temporary folder and free ports, so it cannot clash with another Ray on the machine.
"""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from signnav.evaluation.bench import RESULTS_FILE, read_results, run_bench
from signnav.evaluation.executors import JobConfig, RayExecutor, largest_first
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.suite import EnvSpec, file_env, make_jobs
from tests.helpers import comparable, write_building

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(importlib.util.find_spec("ray") is None,
                       reason="ray is not installed (pip install -e '.[ray]')"),
]

WORKER_CPUS = 2
SLOW_LLM = "simulated:accuracy=1:latency_ms=400"
# A node is taken for dead after about a second without heartbeats (Ray's default is
# about 15 s), so a killed worker node's tasks are retried soon.
FAST_HEALTH_CHECKS = {"health_check_initial_delay_ms": 0, "health_check_period_ms": 500,
                      "health_check_timeout_ms": 500, "health_check_failure_threshold": 2}


class Cluster:
    """A head node and worker nodes, each a ``ray start --block`` in a session of its own."""

    def __init__(self, temp_dir: str) -> None:
        from signnav.evaluation.ray_cluster import ensure_auth_token

        ensure_auth_token()
        self.temp_dir = temp_dir
        self.nodes: list[subprocess.Popen[bytes]] = []
        self.head = self._start("head", "--head", "--num-cpus", "0", "--include-dashboard",
                                "false", "--system-config", json.dumps(FAST_HEALTH_CHECKS))
        address_file = Path(temp_dir) / "ray_current_cluster"
        deadline = time.monotonic() + 180
        while not address_file.exists():
            assert self.head.poll() is None and time.monotonic() < deadline, self.log("head")
            time.sleep(0.05)
        self.address = address_file.read_text().strip()
        self.worker = self.add_worker()

    def _start(self, name: str, *args: str) -> subprocess.Popen[bytes]:
        from signnav.evaluation.ray_cluster import free_port_args, ray_start_command

        with open(Path(self.temp_dir) / f"{name}.log", "wb") as log:
            node = subprocess.Popen(
                ray_start_command(*args, "--block", "--temp-dir", self.temp_dir,
                                  "--object-store-memory", str(200 * 2**20),
                                  "--disable-usage-stats", *free_port_args(head="--head" in args)),
                start_new_session=True, stdout=log, stderr=subprocess.STDOUT,
                env={k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"})
        self.nodes.append(node)
        return node

    def add_worker(self) -> subprocess.Popen[bytes]:
        return self._start(f"worker-{len(self.nodes)}", "--address", self.address,
                           "--num-cpus", str(WORKER_CPUS))

    def kill(self, node: subprocess.Popen[bytes]) -> None:
        """SIGKILL a node: its ``ray start``, raylet, agents and workers at once."""
        from signnav.evaluation.ray_cluster import session_processes

        for pid in session_processes(node.pid):
            os.kill(pid, signal.SIGKILL)
        node.wait()

    def log(self, name: str) -> str:
        path = Path(self.temp_dir) / f"{name}.log"
        return path.read_text(errors="replace")[-2000:] if path.exists() else ""


def wait_for_cpus(ray: Any, cpus: int, timeout: float = 180.0) -> None:
    deadline = time.monotonic() + timeout
    while ray.cluster_resources().get("CPU", 0) < cpus:
        assert time.monotonic() < deadline, f"the cluster never had {cpus} CPUs"
        time.sleep(0.1)


@pytest.fixture(scope="module")
def cluster() -> Iterator[Cluster]:
    import ray

    temp_dir = tempfile.mkdtemp(prefix="sn-rc-", dir="/tmp")  # short: Ray's socket paths
    nodes = Cluster(temp_dir)
    try:
        # This test process is a driver too: it plans, watches and (in-process) runs.
        ray.init(address=nodes.address, log_to_driver=False)
        wait_for_cpus(ray, WORKER_CPUS)
        yield nodes
    finally:
        ray.shutdown()
        for node in reversed(nodes.nodes):
            nodes.kill(node)
        shutil.rmtree(temp_dir, ignore_errors=True)


def test_jobs_run_on_the_worker_node_with_maps_put_once(
        cluster: Cluster, buildings: list[EnvSpec], monkeypatch: pytest.MonkeyPatch,
        tmp_path: Path) -> None:
    import ray

    config = JobConfig()
    jobs = make_jobs(buildings, ["frontier", "oracle"], None)
    serial = run_bench(tmp_path / "serial", envs=buildings, methods=["frontier", "oracle"])
    reference = comparable(read_results(tmp_path / "serial" / RESULTS_FILE).records)
    assert serial.ran == len(jobs) == 22
    largest_first(jobs)  # the driver loads each map once, as it plans
    # The map files go away: a worker that read one (rather than take the map from the
    # object store) would fail.
    shutil.rmtree(Path(str(buildings[0].map_path)).parent)
    puts: list[type] = []
    real_put = ray.put
    monkeypatch.setattr(ray, "put", lambda value, **kw: (puts.append(type(value)),
                                                         real_put(value, **kw))[1])
    records: list[EpisodeRecord] = list(RayExecutor(WORKER_CPUS).run(jobs, config))
    assert comparable(records) == reference
    # one put per map (its map and episodes, as a tuple) and one of the shared config
    assert puts.count(tuple) == len(buildings) and puts.count(JobConfig) == 1
    assert len(puts) == len(buildings) + 1


def _bench_cli(argv: list[str], env: dict[str, str] | None = None) -> subprocess.Popen[str]:
    code = "import sys; from signnav.cli import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.Popen([sys.executable, "-c", code, *argv], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, env=env)


def _cpus_in_use_while(proc: subprocess.Popen[str]) -> tuple[int, str]:
    """The most CPUs of the cluster in use at once while ``proc`` runs, and its stderr.

    What Ray counts as in use are its workers' leases, and a finished task's lease is
    returned a moment after the next task has been granted one: a count is taken only
    once it has held for half a second (each job here runs for seconds: its questions
    take 400 ms each)."""
    import ray

    most, last, since = 0, -1, time.monotonic()
    total = ray.cluster_resources().get("CPU", 0)
    while proc.poll() is None:
        now = int(total - ray.available_resources().get("CPU", 0))
        if now != last:
            last, since = now, time.monotonic()
        elif time.monotonic() - since >= 0.5:
            most = max(most, now)
        time.sleep(0.02)
    _, err = proc.communicate()
    return most, err


def test_workers_bounds_the_jobs_in_flight_when_joining(cluster: Cluster,
                                                        tmp_path: Path) -> None:
    """``--ray-address ADDR --workers 1`` (and ``RAY_ADDRESS``) join without setting
    ``num_cpus`` (which Ray refuses), one job in flight; without ``--workers``, as many
    as the cluster has CPUs."""
    mid = write_building(tmp_path, "mid", width=15, episodes=6)
    base = ["bench", "--env", str(mid), "--methods", "ours", "--llm", SLOW_LLM, "--quiet",
            "--executor", "ray"]
    one = _bench_cli([*base, "--ray-address", cluster.address, "--workers", "1",
                      "--out", str(tmp_path / "one")])
    most, err = _cpus_in_use_while(one)
    assert one.returncode == 0, err
    assert most == 1
    env = {**os.environ, "RAY_ADDRESS": cluster.address}
    every = _bench_cli([*base, "--out", str(tmp_path / "every")], env=env)
    most, err = _cpus_in_use_while(every)
    assert every.returncode == 0, err
    assert most == WORKER_CPUS
    assert comparable(read_results(tmp_path / "one" / RESULTS_FILE).records) == comparable(
        read_results(tmp_path / "every" / RESULTS_FILE).records)
    assert len(read_results(tmp_path / "one" / RESULTS_FILE).records) == 6


def test_a_killed_worker_node_loses_no_record_and_the_run_goes_on(
        cluster: Cluster, tmp_path: Path) -> None:
    """The worker node is killed (SIGKILL to all its processes) after two records; a new
    node joins; Ray runs the lost tasks again there, and the same run completes."""
    import ray

    spec = file_env(write_building(tmp_path, "mid", width=15, episodes=12))
    config = JobConfig(llm="simulated", llm_config={"accuracy": 1, "latency_ms": 400})
    out = tmp_path / "out"
    results = out / RESULTS_FILE
    at_kill: list[bytes] = []

    def on_record(record: EpisodeRecord) -> None:
        if len(at_kill) == 0 and results.read_bytes().count(b"\n") >= 2:
            at_kill.append(results.read_bytes())
            cluster.kill(cluster.worker)
            cluster.worker = cluster.add_worker()

    outcome = run_bench(out, envs=[spec], methods=["ours"], config=config,
                        executor=RayExecutor(WORKER_CPUS), on_record=on_record)
    assert at_kill, "the run ended before the kill"
    assert outcome.ran == 12
    after = results.read_bytes()
    assert after.startswith(at_kill[0])  # what had finished is kept as it was
    assert after.count(b"\n") == 12  # and nothing is written twice
    clean = tmp_path / "clean"
    run_bench(clean, envs=[spec], methods=["ours"], config=JobConfig(
        llm="simulated", llm_config={"accuracy": 1}))
    assert comparable(read_results(results).records) == comparable(
        read_results(clean / RESULTS_FILE).records)
    wait_for_cpus(ray, WORKER_CPUS)
