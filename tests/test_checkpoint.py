"""Checkpoints of learned runs: what a resumed run keeps, the replay buffer in chunks, a kill and a rerun."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

import bioswim  # noqa: F401
from bioswim.entries import make_algo, make_task
from bioswim.learn.checkpoint import FOLDER, Checkpoint, buffer_arrays

SETTINGS = {"learning_starts": 20, "gradient_steps": 2, "batch_size": 16}


def fish_task():
    return make_task("swim_speed", "fish_ode", amplitude_deg=30.0, episode_s=0.4, transient_s=0.2)  # 20 steps


def droq(**overrides):
    settings = {"total_steps": 100, "eval_every_steps": 50, "checkpoint_every_steps": 40, **overrides}
    return make_algo("droq", hyperparameters=SETTINGS, **settings)


class Stop(Exception):
    """Stands for the kill of a run right after its first checkpoint."""


def run_folder(tmp_path: Path, name: str) -> Path:
    folder = tmp_path / name
    folder.mkdir()
    (folder / "config.yaml").write_text("a run's config\n")
    return folder


def stop_after_first_checkpoint(monkeypatch) -> None:
    save = Checkpoint.save

    def save_then_stop(self, *args, **kwargs):
        save(self, *args, **kwargs)
        raise Stop

    monkeypatch.setattr(Checkpoint, "save", save_then_stop)


def test_a_run_stopped_after_a_checkpoint_resumes_from_it_and_finishes_its_budget(tmp_path, monkeypatch):
    whole = run_folder(tmp_path, "whole")
    _, uninterrupted = droq().execute(fish_task(), seed=0, run_dir=whole)
    assert not (whole / FOLDER).exists()  # a finished run keeps no checkpoint

    resumed = run_folder(tmp_path, "resumed")
    with monkeypatch.context() as patch:
        stop_after_first_checkpoint(patch)
        with pytest.raises(Stop):
            droq().execute(fish_task(), seed=0, run_dir=resumed)
    checkpoint = Checkpoint(resumed)
    assert checkpoint.manifest["env_steps"] == 40  # the first episode end at or after 40 env steps
    for path in resumed.iterdir():  # what the runner's start_afresh leaves: the checkpoint and the config
        if path.name not in (FOLDER, "config.yaml") and path.is_file():
            path.unlink()
    metrics, tables = droq().execute(fish_task(), seed=0, run_dir=resumed)

    assert np.isfinite(metrics["episode_return"])
    np.testing.assert_array_equal(tables["metrics"]["env_steps"], uninterrupted["metrics"]["env_steps"])
    training, whole_training = tables["training"], uninterrupted["training"]
    np.testing.assert_array_equal(training["env_step"], np.arange(1, 101))  # no step lost, none twice
    np.testing.assert_array_equal(training["reward"][:40], whole_training["reward"][:40])
    assert len(tables["training_episodes"]["episode"]) == 5
    assert not (resumed / FOLDER).exists()
    for name in ("model.zip", "best_model.zip", "vecnormalize.pkl"):
        assert (resumed / name).is_file()


def test_a_restored_model_has_the_saved_weights_optimizers_buffer_normalizer_and_generators(tmp_path):
    folder = run_folder(tmp_path, "run")
    learner = droq()
    model = learner.build(fish_task(), seed=0)
    model.learn(60)
    checkpoint = Checkpoint(folder)
    checkpoint.save(model, {"evaluation": None})
    expected_draw = (np.random.rand(), torch.rand(1).item())
    fresh = learner.build(fish_task(), seed=1)
    assert Checkpoint(folder).restore(fresh) == {"evaluation": None}
    assert (np.random.rand(), torch.rand(1).item()) == expected_draw
    assert (fresh.num_timesteps, fresh._n_updates) == (model.num_timesteps, model._n_updates)
    for key, value in model.policy.state_dict().items():
        torch.testing.assert_close(fresh.policy.state_dict()[key], value)
    torch.testing.assert_close(fresh.log_ent_coef, model.log_ent_coef)
    saved_state = model.critic.optimizer.state_dict()["state"][0]["exp_avg"]
    torch.testing.assert_close(fresh.critic.optimizer.state_dict()["state"][0]["exp_avg"], saved_state)
    assert (fresh.replay_buffer.pos, fresh.replay_buffer.full) == (model.replay_buffer.pos, model.replay_buffer.full)
    for name, array in buffer_arrays(model.replay_buffer).items():
        np.testing.assert_array_equal(buffer_arrays(fresh.replay_buffer)[name], array)
    normalizer, restored = model.get_vec_normalize_env(), fresh.get_vec_normalize_env()
    np.testing.assert_array_equal(restored.obs_rms.mean, normalizer.obs_rms.mean)
    assert restored.ret_rms.count == normalizer.ret_rms.count


def test_a_restored_d3qn_keeps_its_loss_curve_and_its_target_update_clock(tmp_path):
    """A resumed beaver run once began its Fig. 8 loss curve again at step 1, its target updates out of phase."""
    folder = run_folder(tmp_path, "run")
    task = make_task("swim_speed", "fish_ode", amplitude_deg=30.0, episode_s=0.4, transient_s=0.2, action="discrete")
    learner = make_algo("d3qn", hyperparameters={"learning_starts": 20, "batch_size": 16})
    model = learner.build(task, seed=0)
    model.learn(150)
    Checkpoint(folder).save(model, {})
    fresh = learner.build(task, seed=1)
    Checkpoint(folder).restore(fresh)
    assert len(model.loss_history) == model._n_updates == 130
    assert fresh.loss_history == model.loss_history
    assert fresh._n_calls == model._n_calls == 150  # SB3's DQN updates its target when _n_calls % 80 == 0


@pytest.mark.parametrize(("buffer_size", "chunks"), [(1000, 2), (50, 1)])
def test_the_buffer_goes_to_disk_in_chunks_of_what_was_added_until_it_wraps(tmp_path, buffer_size, chunks):
    folder = run_folder(tmp_path, "run")
    learner = make_algo("droq", hyperparameters={**SETTINGS, "buffer_size": buffer_size})
    model = learner.build(fish_task(), seed=0)
    checkpoint = Checkpoint(folder)
    for steps in (40, 40):
        model.learn(steps, reset_num_timesteps=False)
        checkpoint.save(model, {})
    manifest = Checkpoint(folder).manifest
    assert len(manifest["buffer_chunks"]) == chunks  # a wrapped buffer is saved whole, once
    assert sorted(p.name for p in (folder / FOLDER).glob("model-*.zip")) == ["model-2.zip"]
    fresh = learner.build(fish_task(), seed=1)
    Checkpoint(folder).restore(fresh)
    for name, array in buffer_arrays(model.replay_buffer).items():
        np.testing.assert_array_equal(buffer_arrays(fresh.replay_buffer)[name], array)


def test_a_killed_study_run_resumes_from_its_checkpoint(tmp_path):
    """SIGKILL part-way through a smoke run of fish_droq, then the same command: the run resumes and finishes."""
    study = tmp_path / "study"
    command = [
        sys.executable,
        "-m",
        "bioswim.cli",
        "run",
        "study=fish_droq",
        "profile=smoke",
        f"hydra.sweep.dir={study}",
        "algo.checkpoint_every_steps=20",
    ]  # fmt: skip: the robot protocol's run saves at its first episode end, 128 env steps of 300
    environment = {**os.environ, "MUJOCO_GL": "egl"}
    process = subprocess.Popen(command, env=environment, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 240
    manifests = []
    while process.poll() is None and time.monotonic() < deadline and not manifests:
        manifests = list(study.glob(f"runs/*/{FOLDER}/manifest.json"))
        time.sleep(0.2)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    assert manifests, "no checkpoint before the kill"
    seconds_before = json.loads(manifests[0].read_text())["wall_s"]
    rerun = subprocess.run(command, env=environment, capture_output=True, text=True, timeout=600)
    assert rerun.returncode == 0, rerun.stderr
    assert "resumes from its checkpoint" in rerun.stderr
    run = manifests[0].parent.parent
    result = json.loads((run / "result.json").read_text())
    assert result["status"] == "ok" and result["resumed_at_env_steps"] == 128
    assert result["wall_s"] > seconds_before > 0  # the run's seconds, the killed attempt's up to its checkpoint too
    assert not (run / FOLDER).exists()


def test_drqv2_with_its_n_step_buffer_restores_weights_buffer_and_counters(tmp_path):
    from tests.test_drqv2 import drqv2

    folder = run_folder(tmp_path, "run")
    model = drqv2(learning_starts=20, batch_size=8)
    model.learn(60)
    Checkpoint(folder).save(model, {})
    fresh = drqv2(learning_starts=20, batch_size=8, seed=1)
    Checkpoint(folder).restore(fresh)
    assert (fresh.num_timesteps, fresh._n_updates) == (60, model._n_updates)
    for key, value in model.policy.state_dict().items():
        torch.testing.assert_close(fresh.policy.state_dict()[key], value)
    for name, array in buffer_arrays(model.replay_buffer).items():
        np.testing.assert_array_equal(buffer_arrays(fresh.replay_buffer)[name], array)
    fresh.learn(20, reset_num_timesteps=False)  # and it goes on learning
    assert fresh.num_timesteps == 80


@pytest.mark.parametrize(("observations", "rewards"), [(False, True), (True, False)])
def test_a_normalizer_of_rewards_or_observations_alone_is_saved_and_restored(tmp_path, observations, rewards):
    folder = run_folder(tmp_path, "run")
    learner = droq(normalize_observations=observations, normalize_rewards=rewards)
    model = learner.build(fish_task(), seed=0)
    model.learn(60)
    Checkpoint(folder).save(model, {})  # VecNormalize keeps no obs_rms when it does not normalize observations
    fresh = learner.build(fish_task(), seed=1)
    Checkpoint(folder).restore(fresh)
    kept = "obs_rms" if observations else "ret_rms"
    saved, restored = getattr(model.get_vec_normalize_env(), kept), getattr(fresh.get_vec_normalize_env(), kept)
    np.testing.assert_array_equal(restored.mean, saved.mean)
    assert restored.count == saved.count
