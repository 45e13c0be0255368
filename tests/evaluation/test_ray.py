"""``--executor ray`` on a local 2-CPU Ray (``ray.init()`` in this process, which the
executor then uses): the same records as the process pool; and a private local cluster
that fails to start. (Signals: test_bench_cli.py; a two-node cluster: test_ray_cluster.py.)"""

from __future__ import annotations

import importlib.util
import os
from collections.abc import Iterator
from pathlib import Path

import pytest

from signnav.evaluation.bench import RESULTS_FILE, read_results, run_bench
from signnav.evaluation.executors import RayExecutor
from signnav.evaluation.suite import EnvSpec
from tests.helpers import comparable

from .test_bench import METHODS

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(importlib.util.find_spec("ray") is None,
                       reason="ray is not installed (pip install -e '.[ray]')"),
]


@pytest.fixture(scope="module")
def local_ray() -> Iterator[None]:
    import ray

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        yield
    finally:
        ray.shutdown()


def test_ray_gives_the_same_records(local_ray: None, buildings: list[EnvSpec],
                                    tmp_path: Path) -> None:
    run_bench(tmp_path / "serial", envs=buildings, methods=METHODS)
    outcome = run_bench(tmp_path / "ray", envs=buildings, methods=METHODS,
                        executor=RayExecutor(2))
    serial = read_results(tmp_path / "serial" / RESULTS_FILE).records
    assert outcome.ran == len(serial)
    assert comparable(read_results(tmp_path / "ray" / RESULTS_FILE).records) == comparable(serial)
    # a sharded Ray run into the same folder skips what is done and adds nothing twice
    again = run_bench(tmp_path / "ray", envs=buildings, methods=METHODS, shard=(1, 2),
                      executor=RayExecutor(2))
    assert again.ran == 0


def test_ray_cli(local_ray: None, buildings: list[EnvSpec], tmp_path: Path) -> None:
    from signnav.cli import main

    argv = ["bench", *[a for b in buildings for a in ("--env", str(b.map_path))],
            "--methods", "frontier,oracle", "--executor", "ray", "--quiet"]
    # Ray is already up in this process: the command uses it rather than starting one
    assert main([*argv, "--out", str(tmp_path / "ray")]) == 0
    assert main([*argv[:-3], "--workers", "1", "--quiet", "--out", str(tmp_path / "one")]) == 0
    assert comparable(read_results(tmp_path / "ray" / RESULTS_FILE).records) == comparable(
        read_results(tmp_path / "one" / RESULTS_FILE).records)


def test_ray_address_joins_a_running_cluster(local_ray: None, buildings: list[EnvSpec],
                                             tmp_path: Path) -> None:
    """A second driver (a fresh ``signnav bench`` process) joins the cluster by address."""
    import subprocess
    import sys

    import ray

    address = ray.get_runtime_context().gcs_address
    code = "import sys; from signnav.cli import main; sys.exit(main(sys.argv[1:]))"
    argv = ["bench", *[a for b in buildings for a in ("--env", str(b.map_path))],
            "--methods", "frontier,oracle", "--executor", "ray", "--ray-address", address,
            "--quiet", "--out", str(tmp_path / "joined")]
    done = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True,
                          timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    run_bench(tmp_path / "serial", envs=buildings, methods=["frontier", "oracle"])
    assert comparable(read_results(tmp_path / "joined" / RESULTS_FILE).records) == comparable(
        read_results(tmp_path / "serial" / RESULTS_FILE).records)


def test_a_local_cluster_that_cannot_start_is_one_line_and_leaves_nothing(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """``ray start`` fails after it has started some of its processes; the watchdog
    takes those down too, and says why in one line."""
    from signnav.errors import ConfigError
    from signnav.evaluation import ray_cluster
    from signnav.evaluation.ray_cluster import LocalRayCluster

    # Only this start's folder counts: other Ray runs on a shared machine make their own.
    made: list[str] = []
    make = ray_cluster._short_temp_dir

    def recorded() -> str:
        made.append(make())
        return made[-1]

    monkeypatch.setattr(ray_cluster, "_short_temp_dir", recorded)
    with pytest.raises(ConfigError) as info:
        LocalRayCluster.start(-1)  # no executor asks for this; ray start refuses it late
    message = str(info.value)
    assert "\n" not in message and "cannot start a local Ray cluster" in message
    assert "nonnegative" in message  # Ray's own reason
    assert made, "the start made no folder of its own"
    assert not [p for p in os.listdir("/proc") if p.isdigit() and _runs_in(int(p), made[0])]
    assert not os.path.exists(made[0])


def _runs_in(pid: int, folder: str) -> bool:
    """A live process whose command line names ``folder``."""
    try:
        args = Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
    except OSError:
        return False
    return os.path.basename(folder) in args.replace("\0", "/").split("/")
