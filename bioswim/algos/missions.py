"""The hexapod's underwater missions as algos (seed 002): LOS + PID along the sigmoid path, PID on a depth profile.

Thin wrappers of `bioswim.control.hexapod_pilot` whose keyword arguments are config (lists for the gains).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any

import numpy as np
from pydantic import Field

from bioswim.control.guidance import PAPER_POINTS, sigmoid_curve, sigmoid_path
from bioswim.control.hexapod_pilot import DEPTH_GAINS, DepthPilot, PathPilot, point_errors
from bioswim.evaluate.episodes import run_episode
from bioswim.quantities import Duration, Length, SignedCoefficient, Speed

Gains = Annotated[list[SignedCoefficient], Field(min_length=3, max_length=3)]
# the paper's errors at A, B, C (seed 002): tracking (m) and heading (deg)
PAPER_ERRORS = {"A": (0.030, 4.2), "B": (0.110, 3.4), "C": (0.060, 3.7)}


class PathMission:
    """Fly the sigmoid path with LOS guidance and PID yaw and surge (depth held): errors at A, B and C."""

    def __init__(
        self,
        *,
        waypoint_spacing_m: Length,
        acceptance_radius_m: Length,
        speed_m_s: Speed,
        yaw_gains: Gains | None,
        surge_gains: Gains | None,
        depth_gains: Gains | None,
        hold_depth_m: Length,
        control_period_s: Duration,
        along_track_fallback: bool,
    ) -> None:
        self.waypoints = sigmoid_path(spacing_m=waypoint_spacing_m)
        options: dict[str, Any] = {"yaw_gains": yaw_gains, "surge_gains": surge_gains, "depth_gains": depth_gains}
        self.pilot = PathPilot(
            self.waypoints,
            acceptance_radius_m,
            speed_m_s,
            hold_depth_m=hold_depth_m,
            control_period_s=control_period_s,
            along_track_fallback=along_track_fallback,
            **{name: tuple(gains) for name, gains in options.items() if gains is not None},
        )

    def execute(self, task, seed: int, run_dir: Path) -> tuple[dict[str, Any], dict[str, dict[str, np.ndarray]]]:
        """Fly the path: the trajectory, the path, and one row per point with its errors and the paper's."""
        del run_dir  # nothing to save beyond the tables
        series = self.pilot.run(task.robot, task.duration_s, seed=seed)
        finished = bool(np.asarray(series.pop("finished")).reshape(-1)[-1])  # a flag, not a time series
        errors = point_errors(series)
        points = {
            "point": np.array(list(errors)),
            "x_m": np.array([PAPER_POINTS[p][0] for p in errors]),
            "y_m": np.array([PAPER_POINTS[p][1] for p in errors]),
            "tracking_error_m": np.array([e["tracking_error_m"] for e in errors.values()]),
            "heading_error_deg": np.array([math.degrees(e["heading_error_los_rad"]) for e in errors.values()]),
            "paper_tracking_error_m": np.array([PAPER_ERRORS[p][0] for p in errors]),
            "paper_heading_error_deg": np.array([PAPER_ERRORS[p][1] for p in errors]),
        }
        curve_x = np.linspace(self.waypoints[0, 0], self.waypoints[-1, 0], 200)
        path = {"x_m": curve_x, "y_m": sigmoid_curve(curve_x)}
        metrics = {"finished": finished, "mission_s": float(series["t"][-1])}
        return metrics, {"metrics": series, "points": points, "path": path}


class DepthMission:
    """Follow the depth task's profile (dive, hold, surface) with PID on the heave force: the profile's figures."""

    def __init__(self, *, depth_gains: Gains | None) -> None:
        self.depth_gains = tuple(depth_gains) if depth_gains is not None else DEPTH_GAINS

    def execute(self, task, seed: int, run_dir: Path) -> tuple[dict[str, Any], dict[str, dict[str, np.ndarray]]]:
        """Fly the profile through the task: hold error, descent speed, overshoots, and the depth series."""
        del run_dir  # nothing to save beyond the tables
        pilot = DepthPilot(task.heave_limit_n, task.control_dt_s, self.depth_gains)
        metrics, series = run_episode(task, pilot.act, seed=seed)
        return metrics, {"metrics": series}
