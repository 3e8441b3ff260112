"""The beaver's pitch-hold task (issue 6): env steps/s at a 0.25 s control step, and physics' share of training.

Targets: `pitch_hold` ≥ 150 env steps/s with the pool's disturbance and IMU on (issue 19; a prototype with
Python-side web forces managed 73); the share of a D3QN training's time spent in MuJoCo's physics, from a
profile (cProfile, one process). The studies' wall times at paper scale are measured by running them
(`/usr/bin/time bioswim run study=beaver_pitch`), targets ≤ 20 min each.
"""

from __future__ import annotations

import cProfile
import pstats
import tempfile
import time
from pathlib import Path

from bioswim.entries import make_algo, make_task

STEPS = 2000  # env steps of the profiled training


def env_rate(gait: str, steps: int = 1000) -> float:
    """Env steps per second of pitch_hold, cycling through the 10 action loops."""
    task = make_task(f"pitch_hold_{gait}", "beaver", episode_steps=steps)
    assert task.disturbance.std_nm > 0 and task.imu.noise_rad > 0, "the bench measures the disturbed task"
    task.reset(seed=0)
    start = time.perf_counter()
    for k in range(steps):
        task.step(k % 10)
    return steps / (time.perf_counter() - start)


def physics_share() -> tuple[float, float]:
    """Wall time of a short D3QN training on pitch_hold, and the fraction of it inside mujoco.mj_step."""
    task = make_task("pitch_hold_alternate", "beaver")
    learner = make_algo(
        "d3qn",
        total_steps=STEPS,
        eval_every_steps=STEPS,
        policy_kwargs={"net_arch": [128]},
        hyperparameters={"learning_rate": 1e-4, "batch_size": 32, "learning_starts": 100},
    )
    profile = cProfile.Profile()
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        profile.runcall(learner.execute, task, 0, Path(folder))
        wall = time.perf_counter() - start
    stats = pstats.Stats(profile)
    physics = sum(row[3] for key, row in stats.stats.items() if key[2] == "mj_step" or "mj_step" in key[2])
    total = max(row[3] for row in stats.stats.values())
    return wall, physics / total


def main() -> None:
    """Print the rates and the share."""
    for gait in ("sync", "alternate"):
        rate = env_rate(gait)
        print(f"pitch_hold ({gait}), 0.25 s control step, disturbed: {rate:.0f} env steps/s  (target ≥ 150)")
    wall, share = physics_share()
    print(f"D3QN training, {STEPS} env steps (+ evaluation): {wall:.1f} s; time in mujoco.mj_step: {share:.0%}")


if __name__ == "__main__":
    main()
