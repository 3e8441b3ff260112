"""Watch a run: an animation of one evaluation episode of its saved policy (or its open-loop gait).

The pictures are the robot's views (bioswim/tasks/views.py): a MuJoCo robot from a camera that follows its
root body, the ODE fish as the simulator's top view (seed 001, Fig. 4).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from bioswim.algos.base import PolicyAlgo
from bioswim.errors import ConfigError
from bioswim.evaluate.episodes import run_episode
from bioswim.files import read_omegaconf
from bioswim.records import CONFIG
from bioswim.run import build_components
from bioswim.tasks.views import robot_view


class FrameGrabber:
    """Called after every control step of an episode; keeps a frame every `every` steps."""

    def __init__(self, robot, every: int, height: int, width: int) -> None:
        self.robot, self.every = robot, every
        self.frames: list[np.ndarray] = []
        self._count = 0
        self._draw, self.close = robot_view(robot, height, width)

    def __call__(self) -> None:
        """Keep this step's frame when it falls on the frame period."""
        if self._count % self.every == 0:
            self.frames.append(self._draw())
        self._count += 1


def render_run(
    run_dir: Path, out: Path, height: int = 160, width: int = 480, fps: float = 25.0
) -> tuple[int, float, float]:
    """Write a GIF (or MP4, by the file's suffix) of the run's evaluation episode.

    Frames are grabbed at control steps, so `fps` is met as nearly as whole steps allow: returns the frame
    count, the frame rate written and the task's control step (s).
    """
    if not (run_dir / CONFIG).is_file():
        raise ConfigError(f"{run_dir}: not a run folder (no {CONFIG}); give a folder under <study>/runs/")
    cfg = read_omegaconf(run_dir / CONFIG)
    _, task, algo, _ = build_components(cfg)
    if not isinstance(algo, PolicyAlgo):
        raise ConfigError(f"{run_dir}: algo {cfg.algo._target_} has no policy to replay")
    every = max(1, round(1.0 / (fps * task.control_dt_s)))
    grabber = FrameGrabber(task.robot, every, height, width)
    try:
        run_episode(task, algo.load_policy(task, run_dir), on_step=grabber)
    finally:
        grabber.close()
    import imageio.v3 as iio

    out.parent.mkdir(parents=True, exist_ok=True)
    frame_s = every * task.control_dt_s
    partial = out.with_name(f".{out.stem}.partial{out.suffix}")  # written whole, then renamed: never half a file
    try:
        if out.suffix.lower() == ".mp4":
            iio.imwrite(partial, np.stack(grabber.frames), fps=1.0 / frame_s)
        else:
            iio.imwrite(partial, np.stack(grabber.frames), duration=1000.0 * frame_s, loop=0)
        partial.replace(out)
    finally:
        partial.unlink(missing_ok=True)
    return len(grabber.frames), 1.0 / frame_s, task.control_dt_s
