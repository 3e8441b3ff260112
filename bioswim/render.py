"""Watch a run: an animation of one evaluation episode, drawn as the simulator's top view (seed 001, Fig. 4)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from omegaconf import OmegaConf

from bioswim.errors import ConfigError
from bioswim.records import CONFIG
from bioswim.run import build_components
from bioswim.tasks.fish_drawing import FishDrawing


def episode_of(run_dir: Path) -> tuple[dict[str, np.ndarray], float]:
    """The states of one evaluation episode of a run (its saved policy, or its open-loop command) and dt."""
    if not (run_dir / CONFIG).is_file():
        raise ConfigError(f"{run_dir}: not a run folder (no {CONFIG}); give a folder under <study>/runs/")
    cfg = OmegaConf.load(run_dir / CONFIG)
    _, task, algo = build_components(cfg)
    if not hasattr(algo, "load_policy"):
        raise ConfigError(f"{run_dir}: algo {cfg.algo._target_} has no policy to replay")
    _, series = task.evaluate_policy(algo.load_policy(task, run_dir))
    return series, task.control_dt_s


def render_run(run_dir: Path, out: Path, height: int = 160, width: int = 480, fps: float = 25.0) -> int:
    """Write a GIF of the run's evaluation episode; return the number of frames."""
    series, dt = episode_of(run_dir)
    every = max(1, round(1.0 / (fps * dt)))
    drawing = FishDrawing(height, width)
    positions, fins = series["position"][::every], series["fin_angle"][::every]
    frames = np.stack([drawing.draw(x, a) for x, a in zip(positions, fins, strict=True)])
    import imageio.v3 as iio

    out.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(out, frames, duration=1000.0 * every * dt, loop=0)
    return len(frames)
