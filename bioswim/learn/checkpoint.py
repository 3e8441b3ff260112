"""A learned run's resumable state, kept in its run folder's `checkpoint/` while it learns.

A checkpoint holds the model (weights, optimizers, counters), the replay buffer, the observation and reward
normalization, the callbacks' records and the random generators (Python, numpy, torch, the action space).
The replay buffer goes to disk in chunks, each holding only what was added since the last checkpoint; the
manifest, written last and atomically, names the files of the newest complete checkpoint, so a run killed
while writing one resumes from the one before. A copy of the run's config.yaml says which config it is of.
"""

from __future__ import annotations

import json
import os
import pickle
import random
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np

FOLDER = "checkpoint"  # under the run folder
MANIFEST = "manifest.json"
CONFIG = "config.yaml"  # the run's config the checkpoint is of (a copy)
RUNNING_STATS = ("obs_rms", "ret_rms")  # VecNormalize's running means and variances (obs_rms only with norm_obs)


def write_bytes_atomic(path: Path, data: bytes) -> None:
    """Write a file whole or not at all (a temporary file renamed over it)."""
    temporary = path.with_name(f".{path.name}.tmp")
    temporary.write_bytes(data)
    os.replace(temporary, path)


def buffer_arrays(buffer) -> dict[str, np.ndarray]:
    """The replay buffer's per-transition arrays (first axis: the buffer's capacity), by attribute name."""
    arrays = {}
    for name, value in vars(buffer).items():
        if isinstance(value, np.ndarray) and value.shape[:1] == (buffer.buffer_size,):
            arrays[name] = value
        elif isinstance(value, dict):
            arrays.update({f"{name}/{key}": array for key, array in value.items() if isinstance(array, np.ndarray)})
    return arrays


def set_rows(buffer, name: str, start: int, rows: np.ndarray) -> None:
    """Write rows into one of the buffer's arrays (a `dict/key` name for a dict observation's array)."""
    attribute, _, key = name.partition("/")
    array = getattr(buffer, attribute)[key] if key else getattr(buffer, attribute)
    array[start : start + len(rows)] = rows


class Checkpoint:
    """The checkpoint of one run folder: `save` it as the run learns, `restore` it into a freshly built model."""

    def __init__(self, run_dir: Path) -> None:
        self.run_dir = Path(run_dir)
        self.folder = self.run_dir / FOLDER
        self.manifest: dict[str, Any] = manifest_of(self.run_dir)
        self._started = time.perf_counter() - self.manifest.get("wall_s", 0.0)  # the seconds of earlier attempts
        self._rows_saved = self.manifest.get("buffer_rows", 0)
        self._full_saved = self.manifest.get("buffer_full", False)

    def exists(self) -> bool:
        """Whether a complete checkpoint is there."""
        return bool(self.manifest)

    def save(self, model, records: dict[str, Any], run_files: tuple[str, ...] = ()) -> None:
        """Write a checkpoint of the model, the callbacks' `records` and copies of the run folder's `run_files`."""
        self.folder.mkdir(exist_ok=True)
        number = self.manifest.get("number", 0) + 1
        copies = [name for name in run_files if (self.run_dir / name).is_file()]
        for name in copies:
            shutil.copyfile(self.run_dir / name, self.folder / f"{number}-{name}")
        chunks = self._save_buffer(model, number)
        model.save(self.folder / f"model-{number}.zip")
        state = {"records": records, "counters": counters_of(model), "random": random_state(model)}
        state["torch_variables"] = {name: getattr(model, name).detach().clone() for name in torch_variables(model)}
        normalizer = model.get_vec_normalize_env()
        if normalizer is not None:  # the statistics it keeps: obs_rms only where it normalizes observations
            state["normalizer"] = {name: value for name, value in vars(normalizer).items() if name in RUNNING_STATS}
        write_bytes_atomic(self.folder / f"state-{number}.pkl", pickle.dumps(state))
        config = self.run_dir / CONFIG  # the runner's; a learner used on its own may have none
        if config.is_file():
            shutil.copyfile(config, self.folder / f"{CONFIG}.{number}")
        previous = self.manifest
        self.manifest = {
            "number": number,
            "env_steps": int(model.num_timesteps),
            "buffer_chunks": chunks,
            "buffer_rows": self._rows_saved,
            "buffer_full": self._full_saved,
            "run_files": copies,
            "wall_s": time.perf_counter() - self._started,
        }
        write_bytes_atomic(self.folder / MANIFEST, json.dumps(self.manifest, indent=1).encode())
        if config.is_file():
            os.replace(self.folder / f"{CONFIG}.{number}", self.folder / CONFIG)
        self._remove_unnamed(previous)

    def _save_buffer(self, model, number: int) -> list[str]:
        buffer = getattr(model, "replay_buffer", None)
        if buffer is None:
            return []
        chunks = list(self.manifest.get("buffer_chunks", []))
        wrapped = buffer.full and (not self._full_saved or buffer.pos < self._rows_saved)
        start = 0 if wrapped else self._rows_saved
        end = buffer.buffer_size if wrapped else buffer.pos
        if wrapped:
            chunks = []
        rows = {name: array[start:end] for name, array in buffer_arrays(buffer).items()}
        name = f"buffer-{number}.npz"
        with open(self.folder / f".{name}.tmp", "wb") as file:
            np.savez(file, start=np.array(start), **{key.replace("/", "__"): value for key, value in rows.items()})
        os.replace(self.folder / f".{name}.tmp", self.folder / name)
        self._rows_saved, self._full_saved = buffer.pos, buffer.full
        return [*chunks, name]

    def _remove_unnamed(self, previous: dict[str, Any]) -> None:
        """Delete the files of the checkpoint before, except the buffer chunks the new manifest still names."""
        if not previous:
            return
        kept = set(self.manifest["buffer_chunks"])
        number = previous["number"]
        copies = [f"{number}-{name}" for name in previous.get("run_files", [])]
        for name in [f"model-{number}.zip", f"state-{number}.pkl", *copies, *previous.get("buffer_chunks", [])]:
            if name not in kept:
                (self.folder / name).unlink(missing_ok=True)

    def restore(self, model) -> dict[str, Any]:
        """Load the checkpoint into a model built as the run builds it; the callbacks' records it kept."""
        number = self.manifest["number"]
        model.set_parameters(str(self.folder / f"model-{number}.zip"), exact_match=True, device=model.device)
        state = pickle.loads((self.folder / f"state-{number}.pkl").read_bytes())
        for name, value in state["counters"].items():
            setattr(model, name, value)
        for name, value in state["torch_variables"].items():
            getattr(model, name).data.copy_(value)
        normalizer = model.get_vec_normalize_env()
        for name, value in state.get("normalizer", {}).items() if normalizer is not None else ():
            setattr(normalizer, name, value)
        buffer = getattr(model, "replay_buffer", None)
        if buffer is not None:
            for chunk in self.manifest["buffer_chunks"]:
                with np.load(self.folder / chunk) as data:
                    start = int(data["start"])
                    for name in buffer_arrays(buffer):
                        set_rows(buffer, name, start, data[name.replace("/", "__")])
            buffer.pos, buffer.full = self.manifest["buffer_rows"], self.manifest["buffer_full"]
        for name in self.manifest["run_files"]:
            shutil.copyfile(self.folder / f"{number}-{name}", self.run_dir / name)
        set_random_state(model, state["random"])
        model._last_obs = None  # SB3 resets the envs when learning goes on: the episode under way is not kept
        return state["records"]

    def remove(self) -> None:
        """Delete the checkpoint (the run finished: its results are in the run folder)."""
        shutil.rmtree(self.folder, ignore_errors=True)


def matches(run_dir: Path, config_text: str) -> bool:
    """Whether the run folder holds a complete checkpoint of a run of exactly this config."""
    folder = Path(run_dir) / FOLDER
    copy = folder / CONFIG
    return (folder / MANIFEST).is_file() and copy.is_file() and copy.read_text() == config_text


def manifest_of(run_dir: Path) -> dict[str, Any]:
    """The manifest of the run folder's complete checkpoint, or {} where it has none."""
    path = Path(run_dir) / FOLDER / MANIFEST
    return json.loads(path.read_text()) if path.is_file() else {}


def wall_seconds(run_dir: Path) -> float:
    """The seconds the learner of a run folder's checkpoint had spent by then, its earlier attempts included."""
    return float(manifest_of(run_dir).get("wall_s", 0.0))


def env_steps(run_dir: Path) -> int:
    """The env steps of the run folder's checkpoint."""
    return int(manifest_of(run_dir)["env_steps"])


def counters_of(model) -> dict[str, Any]:
    """The model's counters that its saved file does not restore into a model built anew.

    DQN's `_n_calls` times its target updates; D3QN's `loss_history` is the run's loss curve (Fig. 8).
    """
    names = ("num_timesteps", "_n_updates", "_n_calls", "_episode_num", "ep_info_buffer", "ep_success_buffer")
    names += ("loss_history",)
    counters = {name: getattr(model, name) for name in names if hasattr(model, name)}
    if hasattr(model, "exploration_rate"):
        counters["exploration_rate"] = model.exploration_rate
    return counters


def torch_variables(model) -> list[str]:
    """The model's torch tensors that are not in a state dict (SAC's log of the entropy coefficient)."""
    return [name for name in model._get_torch_save_params()[1] if "." not in name and hasattr(model, name)]


def random_state(model) -> dict[str, Any]:
    """The states of the random generators a run draws from while it learns."""
    import torch  # here: the run layer reads checkpoints' configs without importing torch

    return {
        "python": random.getstate(),
        "numpy": np.random.get_state(),
        "torch": torch.get_rng_state(),
        "action_space": model.action_space.np_random.bit_generator.state,
    }


def set_random_state(model, state: dict[str, Any]) -> None:
    """Put the random generators back where a checkpoint found them."""
    import torch

    random.setstate(state["python"])
    np.random.set_state(state["numpy"])
    torch.set_rng_state(state["torch"])
    model.action_space.np_random.bit_generator.state = state["action_space"]
