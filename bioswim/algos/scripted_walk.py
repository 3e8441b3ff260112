"""The hexapod's scripted tripod walk as an algorithm (seed 002): a baseline a study walks beside its learned gaits.

Nothing is learned: `execute` walks one episode on the run's terrain, and `load_policy` gives the gait as a
policy of the terrain task (its joint angles from the observation, its clock from the step count), so that an
evaluation (`conf/evaluate/terrains.yaml`) walks it on every terrain as it walks a learned policy.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np

from bioswim.algos.base import Metrics, Tables
from bioswim.control.tripod_gait import TripodGait
from bioswim.evaluate.episodes import run_episode


class TripodWalk(TripodGait):
    """The alternating tripod gait of `bioswim.control.tripod_gait` as an algorithm: its walks on the task."""

    def execute(self, task, seed: int, run_dir: Path) -> tuple[Metrics, Tables]:
        """One walk on the run's terrain: its metrics and its series (metrics.csv)."""
        del run_dir  # a scripted gait saves nothing of its own
        metrics, series = run_episode(task, self.load_policy(task, None), seed=seed)
        return metrics, {"metrics": series}

    def load_policy(self, task, run_dir: Path | None):
        """The gait as a policy for one episode: normalized joint speeds from the joint angles and the step count."""
        del run_dir
        robot, steps = task.robot, itertools.count(1)
        standing, limit = robot.standing_pose_rad, robot.max_joint_speed_rad_s

        def act(observation: np.ndarray) -> np.ndarray:
            time_s = next(steps) * task.control_dt_s  # aim at the targets where this step's hold ends
            speeds = self.command(time_s, task.joint_angles_in(observation), standing)
            return np.clip(speeds / limit, -1.0, 1.0).astype(np.float32)

        return act
