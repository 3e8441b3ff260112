"""Identify the beaver's pitch dynamics from what the paper saw its plain gaits do (seed 000, §3.2, Fig. 11).

"The pitch attitude change of the robot without reinforcement learning can reach to [−3°, 16°] and [−1°, 16°]
in the synchronous and alternate swimming mode", over 100 test steps; and synchronous swimming is the
"high-speed movement" mode (§2.1). The parameters the paper does not give and that shape those ranges (the
centre of buoyancy's height over the centre of mass, the web's width and fold, the cabin's pitch drag and added
inertia, the tail's width) are fitted within physical bounds to the four range ends and to "synchronous is
faster" by bounded least squares (lmfit), from several starts. Six parameters from five observations are not
unique: a weak pull toward each parameter's prior (the value chosen before the fit) makes them so. Each plain
gait (no action loop) swims the paper's test: 100 control steps from rest at the start pose's still-water
pitch, in calm water with an exact sensor (`IDENTIFICATION`). The web's drag coefficient is the
inertia-box model's (1, on its face), so its width carries area and coefficient together.
"""

from __future__ import annotations

from dataclasses import dataclass

import lmfit
import numpy as np

from bioswim.entries import make_robot, make_task
from bioswim.fit.fin import FitError, FitResult

TASKS = {"synchronous": "pitch_hold_sync", "alternate": "pitch_hold_alternate"}
PAPER_RANGES_DEG = {"synchronous": (-3.0, 16.0), "alternate": (-1.0, 16.0)}  # paper §3.2, without RL
SPEED_SCALE = 0.1  # a 10% shortfall of "synchronous is faster" weighs as much as 1° off a range end
# the paper's test of the plain gaits: from rest, calm water, an exact sensor, 100 steps
IDENTIFICATION = {
    "settle_s": 0.0,
    "initial_pitch_deg": 0.0,
    "disturbance_ratio": 0.0,
    "imu_noise_deg": 0.0,
    "episode_steps": 100,
}
PRIOR_WEIGHT = 1.0  # deg of range misfit that moving a parameter across its bounds from its prior costs
# conf/robot/beaver.yaml key → (lower bound, upper bound, prior), SI units; each bound physical
FIT_PARAMETERS = {
    "cob_above_com_m": (0.002, 0.03, 0.01),  # a cabin ballasted from nearly neutral to 3 cm low; prior 1 cm
    "web_width_m": (0.03, 0.1, 0.06),  # a web 0.4 to 1.3 × its 75 mm length; prior a near-square plate
    "web_fold_deg": (45.0, 110.0, 60.0),  # folds enough to shed 2/3 of its drag ("the water facing area decreases")
    "cabin_pitch_drag_coef": (0.1, 10.0, 1.5),  # prior MuJoCo's 1.5 for an ellipsoid; a cylinder with legs more
    "cabin_pitch_inertia_ratio": (0.5, 3.0, 1.0),  # an ellipsoid's added inertia (the prior) halved to tripled
    "tail_width_m": (0.02, 0.2, 0.07),  # rod-thin to a beaver's broad paddle; prior 0.07 m
}


@dataclass(frozen=True)
class OpenLoop:
    """A plain gait's test swim: its pitch per step (deg) and its mean forward speed (m/s)."""

    pitch_deg: np.ndarray
    speed_m_s: float

    @property
    def range_deg(self) -> tuple[float, float]:
        """Lowest and highest pitch of the test (deg)."""
        return float(self.pitch_deg.min()), float(self.pitch_deg.max())


def plain_swim(task) -> OpenLoop:
    """The plain gait (no action loop) over the task's episode, recorded and measured as the task does."""
    task.reset(seed=0)
    record = task.episode_record()
    for _ in range(task.episode_steps):
        _, reward, _, _, info = task.step(None)
        record.add(None, reward, info)
    metrics, series = record.result()
    return OpenLoop(series["pitch_deg"], metrics["mean_forward_speed"])


def open_loop(**robot_values: float) -> dict[str, OpenLoop]:
    """Each plain gait's test swim (the paper's protocol) on conf/robot/beaver.yaml with these values."""
    return {
        gait: plain_swim(make_task(task, make_robot("beaver", **robot_values), robot_entry="beaver", **IDENTIFICATION))
        for gait, task in TASKS.items()
    }


def observation_residuals(swims: dict[str, OpenLoop]) -> np.ndarray:
    """Range ends off the paper's (deg), and how far the alternate gait outswims the synchronous one (scaled)."""
    ends = [swims[g].range_deg[i] - PAPER_RANGES_DEG[g][i] for g in PAPER_RANGES_DEG for i in (0, 1)]
    synchronous, alternate = swims["synchronous"].speed_m_s, swims["alternate"].speed_m_s
    shortfall = max(0.0, alternate - synchronous) / (SPEED_SCALE * max(synchronous, 1e-6))
    return np.array([*ends, shortfall])


def prior_residuals(values: dict[str, float]) -> np.ndarray:
    """Each parameter's pull toward its prior: PRIOR_WEIGHT per bound-to-bound distance."""
    return np.array(
        [PRIOR_WEIGHT * (values[key] - prior) / (high - low) for key, (low, high, prior) in FIT_PARAMETERS.items()]
    )


def starting_points(starts: int, seed: int = 0) -> list[dict[str, float]]:
    """The priors first, then `starts − 1` points drawn uniformly within the bounds."""
    points = [{key: prior for key, (_, _, prior) in FIT_PARAMETERS.items()}]
    rng = np.random.default_rng(seed)
    for _ in range(starts - 1):
        points.append({key: float(rng.uniform(low, high)) for key, (low, high, _) in FIT_PARAMETERS.items()})
    return points


def fit_from(start: dict[str, float], max_evals: int | None) -> lmfit.minimizer.MinimizerResult:
    """One bounded least-squares fit from a starting point."""
    params = lmfit.Parameters()
    for key, (low, high, _) in FIT_PARAMETERS.items():
        params.add(key, value=float(np.clip(start[key], low, high)), min=low, max=high)

    def residual(p: lmfit.Parameters) -> np.ndarray:
        values = p.valuesdict()
        return np.concatenate([observation_residuals(open_loop(**values)), prior_residuals(values)])

    return lmfit.minimize(residual, params, method="least_squares", diff_step=0.02, max_nfev=max_evals)


def fit_beaver(starts: int = 4, max_evals: int | None = None) -> FitResult:
    """Fit FIT_PARAMETERS to the paper's open-loop ranges from `starts` points; the best fit."""
    if starts < 1:
        raise ValueError(f"starts={starts}: must be at least 1")
    results = [fit_from(start, max_evals) for start in starting_points(starts)]
    best = min(results, key=lambda r: float(np.sum(r.residual**2)))
    if not np.all(np.isfinite(best.residual)):
        raise FitError(f"the beaver fit did not converge: {best.message}")
    fitted = {k: {"value": p.value, "stderr": p.stderr, "min": p.min, "max": p.max} for k, p in best.params.items()}
    swims = open_loop(**best.params.valuesdict())
    observed = {
        gait: {"range_deg": list(swim.range_deg), "paper_range_deg": list(PAPER_RANGES_DEG[gait]),
               "mean_forward_speed_m_s": swim.speed_m_s}
        for gait, swim in swims.items()
    }  # fmt: skip
    misfit = observation_residuals(swims)
    rms = float(np.sqrt(np.mean(misfit**2)))
    return FitResult(fitted, rms, len(misfit), [swim.pitch_deg for swim in swims.values()], observed)
