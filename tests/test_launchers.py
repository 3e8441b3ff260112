"""A study gives the same summary.csv whichever launcher ran it: joblib, submitit (Slurm's path), Ray."""

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bioswim.cli import main
from hydra_plugins.bioswim_plugins.joblib_launcher import chosen_settings, workers_started
from hydra_plugins.bioswim_plugins.launcher import CHUNK_TARGET_S, ChunkSizer

# fish_speed at smoke scale, cut to 4 runs (2 frequencies × 2 waveforms)
SWEEP = ["study=fish_speed", "profile=smoke", "algo.frequency_hz=0.4,1.4", "algo.waveform=square,sine"]


@pytest.fixture(scope="module")
def sequential(tmp_path_factory) -> bytes:
    """The summary of the 4-run sweep through the default launcher (sequential, in this process)."""
    folder = tmp_path_factory.mktemp("sequential")
    assert main(["run", *SWEEP, f"hydra.sweep.dir={folder}"]) == 0
    return (folder / "summary.csv").read_bytes()


def test_forked_workers_give_the_sequential_summary(sequential, tmp_path):
    assert main(["run", *SWEEP, "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={tmp_path}"]) == 0
    assert (tmp_path / "summary.csv").read_bytes() == sequential


def test_chunks_grow_from_one_run_to_half_a_second_and_shrink_to_one_at_the_end():
    sizer = ChunkSizer(workers=2)
    assert sizer.next_size(300) == 1  # nothing timed yet
    sizer.record(1, 0.01)  # a 10-ms run
    assert sizer.next_size(300) == 2  # at most twice the largest chunk finished
    for size in (2, 4, 8, 16, 32):
        sizer.record(size, 0.01 * size)
    assert sizer.next_size(1000) == round(CHUNK_TARGET_S / 0.01)  # 50 runs: about half a second
    assert sizer.next_size(60) == 8  # at most an eighth of what is left with two workers
    assert sizer.next_size(3) == 1  # the last runs one by one


def test_one_long_run_timed_makes_every_chunk_a_single_run():
    sizer = ChunkSizer(workers=2)
    for size in (1, 2, 4):
        sizer.record(size, 0.002 * size)  # finished runs, skipped in milliseconds
    assert sizer.next_size(32) == 4  # grows, but slowly: the runs left may be long
    sizer.record(4, 1300.0)  # a chunk with a 20-minute run in it
    assert sizer.next_size(30) == 1


def test_joblib_gives_the_sequential_summary(sequential, tmp_path):
    assert main(["run", *SWEEP, "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={tmp_path}"]) == 0
    assert (tmp_path / "summary.csv").read_bytes() == sequential


def test_submitit_local_executor_gives_the_sequential_summary(sequential, tmp_path):
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    assert main(["run", *SWEEP, "hydra/launcher=submitit_local", f"hydra.sweep.dir={tmp_path}"]) == 0
    assert (tmp_path / "summary.csv").read_bytes() == sequential
    assert len(list((tmp_path / ".submitit").glob("*/*_result.pkl"))) == 4  # each run went through submitit


def pid_after_a_while() -> int:
    """This process's id, after a pause (so that a pool's tasks spread over its workers)."""
    time.sleep(0.05)
    return os.getpid()


def test_joblib_workers_started_during_validation_are_the_launchs():
    from joblib import Parallel, delayed

    with workers_started(["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"]) as started:
        pass
    assert len(started) >= 1 and os.getpid() not in started
    later = set(Parallel(n_jobs=2, backend="loky")(delayed(pid_after_a_while)() for _ in range(8)))
    assert later & started  # the launch's Parallel reuses the running workers instead of starting new ones


def test_only_the_joblib_launcher_starts_workers_early():
    assert chosen_settings(["hydra.sweep.dir=x"]) is None
    assert chosen_settings(["hydra/launcher=joblib", "hydra.launcher.n_jobs=3"]).n_jobs == 3
    with workers_started(["hydra/launcher=submitit_local"]) as started:
        pass
    assert started == set()


class Submitted(Exception):
    """Raised in place of calling sbatch."""


def test_slurm_config_reaches_sbatch(tmp_path, monkeypatch):
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    from submitit.slurm.slurm import SlurmExecutor

    scripts = []

    def submit(executor, command):
        scripts.append(executor._make_submission_file_text(command, "uid"))
        raise Submitted

    monkeypatch.setattr(SlurmExecutor, "affinity", classmethod(lambda cls: 2))  # as if srun were on PATH
    monkeypatch.setattr(SlurmExecutor, "_submit_command", submit)
    monkeypatch.setenv("HYDRA_FULL_ERROR", "1")
    slurm = ["hydra/launcher=slurm", "hydra.launcher.partition=cpu", "hydra.launcher.timeout_min=30"]
    with pytest.raises(Submitted):
        main(["run", *SWEEP, *slurm, "hydra.launcher.array_parallelism=2", f"hydra.sweep.dir={tmp_path}"])
    (script,) = scripts
    for line in ["--partition=cpu", "--time=30", "--cpus-per-task=1", "--array=0-3%2", "--job-name=bioswim_fish"]:
        assert f"#SBATCH {line}" in script
    assert f"{tmp_path}/.submitit/" in script


@pytest.fixture
def ray_cluster():
    """A local Ray cluster of 2 CPUs, started by this test process; its address for another driver."""
    ray = pytest.importorskip("ray")
    context = ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        yield context.address_info["address"]
    finally:
        ray.shutdown()


def test_ray_cluster_gives_the_sequential_summary(sequential, tmp_path, ray_cluster):
    # `bioswim run` is a driver of its own that joins the cluster at its address, as on a real cluster
    ray = ["hydra/launcher=ray", f"hydra.launcher.address={ray_cluster}"]
    command = [sys.executable, "-m", "bioswim.cli", "run", *SWEEP, *ray, f"hydra.sweep.dir={tmp_path}"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "Connecting to existing Ray cluster" in done.stderr
    assert (tmp_path / "summary.csv").read_bytes() == sequential


def test_ray_launcher_starts_a_local_cluster_when_no_address_is_given(sequential, tmp_path):
    pytest.importorskip("ray")
    ray = ["hydra/launcher=ray", "hydra.launcher.init.num_cpus=2"]
    assert main(["run", *SWEEP, *ray, f"hydra.sweep.dir={tmp_path}"]) == 0
    assert (tmp_path / "summary.csv").read_bytes() == sequential
    import ray as ray_module

    assert not ray_module.is_initialized()  # the cluster it started is stopped again


def test_every_key_of_the_cluster_launchers_has_a_comment():
    folder = Path(__file__).parents[1] / "conf" / "hydra" / "launcher"
    for path in [folder / "slurm.yaml", folder / "submitit_local.yaml", folder / "ray.yaml"]:
        for line in path.read_text().splitlines():
            if line.strip() and not line.lstrip().startswith(("#", "- ")):
                assert " # " in line, f"{path.name}: {line!r} has no comment"
