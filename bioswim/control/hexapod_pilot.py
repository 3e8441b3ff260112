"""Thin pilots for the underwater hexapod (seed 002): LOS + yaw PID + surge PID, and a depth PID on a profile.

The path pilot samples the robot every `control_period_s` (chosen: 0.05 s, a 20 Hz loop of a small robot's
controller), holds the thrust between samples and returns the time series of a mission; the depth pilot is a
policy of the depth task (`bioswim.tasks.depth_hold`), which holds its force a control step. Thrust limits come
from the robot. The gains are chosen from the default robot's inertia and damping (not fitted to the paper's numbers):

- yaw: moment = PID on ψ_e = wrap(ψ_LOS − ψ) with the measured yaw rate as the derivative; kp 0.1 N·m/rad and
  kd 0.08 N·m·s/rad give a closed loop near 1.4 rad/s, damping ratio ≈ 0.7 with N_r, for I_z − N_ṙ = 0.05 kg·m².
- surge: force = PID on u_d − u, kp 3 N·s/m (a 1.2 s time constant for m − X_u̇ = 3.6 kg), ki 1.5 N/m for the drag.
- depth: heave force = PID on z_d − z, kp 4 N/m, kd 4 N·s/m (damping), ki 0.5 N/(m·s) for the buoyancy offset.
"""

from __future__ import annotations

import math

import numpy as np

from bioswim.control.guidance import PAPER_POINTS, LineOfSight, sigmoid_curve, sigmoid_path
from bioswim.control.pid import PID, wrap_angle
from bioswim.robots.hexapod_water import HexapodWater

DEPTH_GAINS = (4.0, 0.5, 4.0)  # depth PID kp, ki, kd (N/m, N/(m·s), N·s/m); chosen, as the module's docstring says


def _nstep(robot: HexapodWater, control_period_s: float) -> int:
    """Robot steps per control sample."""
    return max(round(control_period_s / robot.timestep_s), 1)


class PathPilot:
    """Planar path following: LOS heading, yaw PID to a yaw moment, surge PID to a surge force, depth held."""

    def __init__(
        self,
        waypoints: np.ndarray | None = None,
        acceptance_radius_m: float = 0.13,
        speed_m_s: float = 0.08,
        yaw_gains: tuple[float, float, float] = (0.1, 0.01, 0.08),
        surge_gains: tuple[float, float, float] = (3.0, 1.5, 0.0),
        depth_gains: tuple[float, float, float] = DEPTH_GAINS,
        hold_depth_m: float = 0.3,
        control_period_s: float = 0.05,
        along_track_fallback: bool = True,
    ) -> None:
        self.waypoints = sigmoid_path() if waypoints is None else np.asarray(waypoints, dtype=float)
        self.guidance = LineOfSight(self.waypoints, acceptance_radius_m, along_track_fallback)
        self.speed_m_s = speed_m_s
        self.yaw_gains, self.surge_gains, self.depth_gains = yaw_gains, surge_gains, depth_gains
        self.hold_depth_m = hold_depth_m
        self.control_period_s = control_period_s

    def start_pose(self) -> tuple[float, float, float, float]:
        """The first waypoint, at the hold depth, heading along the first segment."""
        first = self.waypoints[0]
        d = self.waypoints[1] - first if len(self.waypoints) > 1 else np.array([1.0, 0.0])
        return float(first[0]), float(first[1]), self.hold_depth_m, math.atan2(d[1], d[0])

    def run(
        self,
        robot: HexapodWater,
        duration_s: float,
        pose: tuple[float, float, float, float] | None = None,
        seed: int = 0,
    ) -> dict[str, np.ndarray]:
        """Reset the robot at pose (default `start_pose`) and fly the path until it is finished or time is up.

        The yaw PID's derivative is the robot's yaw-rate sensor, whose noise the seed draws.
        """
        robot.reset(np.random.default_rng(seed), pose=self.start_pose() if pose is None else pose)
        self.guidance.reset()
        dt = self.control_period_s
        nstep = _nstep(robot, dt)
        limit = robot.thrust_limit
        yaw = PID(*self.yaw_gains, output_limit=float(limit[3]), dt=dt, error_wrap=True)
        surge = PID(*self.surge_gains, output_limit=float(limit[0]), dt=dt)
        depth = PID(*self.depth_gains, output_limit=float(limit[2]), dt=dt)
        rows = []
        while robot.time_s() < duration_s - 1e-9:
            eta, nu = robot.pose(), robot.body_velocity()
            psi_los = self.guidance.heading(eta[:2])
            if self.guidance.finished:
                break
            tau = np.array(
                [
                    surge.update(self.speed_m_s, nu[0]),
                    0.0,
                    depth.update(self.hold_depth_m, eta[2], measurement_rate=nu[2]),
                    yaw.update(psi_los, eta[3], measurement_rate=robot.measured_yaw_rate()),
                ]
            )
            rows.append([robot.time_s(), *eta, *nu, psi_los, self.guidance.active_index, *tau])
            robot.step(tau, nstep)
        eta, nu = robot.pose(), robot.body_velocity()
        rows.append([robot.time_s(), *eta, *nu, math.nan, self.guidance.active_index, *robot.applied_thrust()])
        names = ("t", "x", "y", "z", "psi", "u", "v", "w", "r", "psi_los", "active", "tau_x", "tau_y", "tau_z", "tau_n")
        out = dict(zip(names, np.array(rows).T, strict=True))
        out["finished"] = np.array(self.guidance.finished)
        return out


def point_errors(
    series: dict[str, np.ndarray], points: dict[str, tuple[float, float]] = PAPER_POINTS
) -> dict[str, dict[str, float]]:
    """Tracking and heading errors of a PathPilot run at named points of the sigmoid path.

    Tracking error: the closest approach of the trajectory to the point (m). Heading errors at that sample:
    the controller's |ψ_e| = |wrap(ψ_LOS − ψ)| (the paper's ψ_e) and |wrap(ψ_path − ψ)| against the curve's
    tangent at the point (rad).
    """
    x, y, psi, psi_los = series["x"], series["y"], series["psi"], series["psi_los"]
    out = {}
    for name, (px, py) in points.items():
        distance = np.hypot(x - px, y - py)
        i = int(np.argmin(distance))
        slope = (sigmoid_curve(px + 1e-6) - sigmoid_curve(px - 1e-6)) / 2e-6
        tangent = math.atan2(float(slope), 1.0)
        los = psi_los[i] if math.isfinite(psi_los[i]) else psi_los[max(i - 1, 0)]
        out[name] = {
            "tracking_error_m": float(distance[i]),
            "heading_error_los_rad": abs(float(wrap_angle(los - psi[i]))),
            "heading_error_path_rad": abs(float(wrap_angle(tangent - psi[i]))),
            "time_s": float(series["t"][i]),
        }
    return out


def path_deviation(series: dict[str, np.ndarray], x_start_m: float = 0.0, x_end_m: float = 2.5) -> np.ndarray:
    """Distance of each sample of a PathPilot run to the sigmoid curve (m), on a 1 mm grid of the curve."""
    grid = np.arange(x_start_m, x_end_m + 1e-3, 1e-3)
    curve = np.column_stack([grid, sigmoid_curve(grid)])
    samples = np.column_stack([series["x"], series["y"]])
    return np.array([np.min(np.hypot(*(curve - p).T)) for p in samples])


class DepthPilot:
    """Depth PID on the heave force: the depth task's observation [z_d − z, w, z, z_d] in, its action out."""

    def __init__(self, heave_limit_n: float, control_period_s: float, depth_gains: tuple[float, float, float]) -> None:
        self.heave_limit_n = heave_limit_n
        self.pid = PID(*depth_gains, output_limit=heave_limit_n, dt=control_period_s)

    def act(self, observation: np.ndarray) -> np.ndarray:
        """The heave force over its limit, in [−1, 1], that the PID asks for (derivative: the measured w)."""
        _, w, z, z_d = (float(x) for x in observation)
        return np.array([self.pid.update(z_d, z, measurement_rate=w) / self.heave_limit_n], dtype=np.float32)
