"""The hexapod (issues 7 and 21): the env against raw mj_step, and PPO's env steps/s against SB3's defaults.

Targets: env step ≥ 85% of the raw `mujoco.mj_step(model, data, nstep=frame_skip)` rate (issue 7), timed in
alternating chunks so that both see the same load; PPO with `algo=ppo_hexapod` ≥ 4× the env steps/s of SB3's
PPO with its defaults (`algo=ppo`: one env, minibatch 64, 10 epochs) on the same flat-ground walk (issue 21),
both trained in this one process, six runs each, A B B A three times. Before that, the levers one at a
time, each line's gain over the one before being its share: 16 envs on the walk's batched path (one policy call
and one numpy observation and reward for all), minibatches of 512, the robots stepped in 2 threads (the calling
one and a worker, each taking the next robot not yet taken), Adam fused into one kernel, and reward
normalization. Last, the physics ceiling: raw `mj_step` alone, in as many threads as ppo_hexapod's env
threads, at the actions PPO's first policy draws (N(0, 1) clipped to ±1), against the defaults' rate (one
robot's states from the start: lighter than the states PPO's 16 robots visit), and where ppo_hexapod's time
goes: collecting rollouts, stepping the robots within that (`HexapodFleet.step`), and training.
`python bench/hexapod.py ppo` measures only PPO.
"""

from __future__ import annotations

import sys
import threading
import time

import mujoco
import numpy as np
from timing import in_abba_order, round_ratios

from bioswim.entries import make_algo, make_robot, make_task

CHUNKS, CALLS = 20, 100
ABBA_ROUNDS = 3  # A B B A three times: one PPO run's rate drifts with the host's state, more for SB3's defaults
PPO_STEPS = {"defaults": 16_384, "levers": 49_152}  # env steps each PPO is trained for (15-20 s each here)
LEVERS = {  # each adds one lever to the line above, from SB3's defaults (algo=ppo) to algo=ppo_hexapod
    "SB3's defaults (algo=ppo)": ("ppo", {}),
    "+ 16 envs (the batched walk)": ("ppo", {"n_envs": 16, "hyperparameters": {"n_steps": 256}}),
    "+ minibatch 512": ("ppo", {"n_envs": 16, "hyperparameters": {"n_steps": 256, "batch_size": 512}}),
    "+ 2 threads stepping the robots": (
        "ppo_hexapod",
        {"normalize_rewards": False, "policy_kwargs": {"optimizer_kwargs": {"fused": False}}},
    ),
    "+ fused Adam": ("ppo_hexapod", {"normalize_rewards": False}),
    "+ reward normalization (algo=ppo_hexapod)": ("ppo_hexapod", {}),
}


def rates(roughness_h: float) -> tuple[float, float]:
    """Raw mj_step(nstep) calls/s and TerrainWalk.step calls/s on a terrain of the given roughness."""
    robot = make_robot("hexapod", terrain_roughness_h=roughness_h)
    task = make_task("terrain_walk", robot, episode_steps=10**6)
    task.reset(seed=0)
    model, data, nstep = robot.model, robot.data, task.nstep
    actions = np.random.default_rng(0).uniform(-0.3, 0.3, size=(CALLS, robot.joint_count)).astype(np.float32)
    raw = env = 0.0
    for _ in range(CHUNKS):
        start = time.perf_counter()
        for action in actions:
            data.ctrl[:] = action * robot.max_joint_speed_rad_s
            mujoco.mj_step(model, data, nstep=nstep)
        raw += time.perf_counter() - start
        task.reset(seed=0)
        start = time.perf_counter()
        for action in actions:
            task.step(action)
        env += time.perf_counter() - start
        task.reset(seed=0)
    return CHUNKS * CALLS / raw, CHUNKS * CALLS / env


def ppo_model(algo_name: str, overrides: dict | None = None):
    """`SB3Learner.build`'s PPO on the flat-ground walk, seed 0, at the algo's full profile."""
    task = make_task("terrain_walk", make_robot("hexapod"))
    return make_algo(algo_name, profile="full", progress_bar=False, **(overrides or {})).build(task, seed=0)


def ppo_rate(algo_name: str, overrides: dict, steps: int) -> float:
    """Env steps/s of `SB3Learner.build`'s PPO learning `steps` env steps on the flat-ground walk."""
    model = ppo_model(algo_name, overrides)
    start = time.perf_counter()
    model.learn(steps)
    rate = model.num_timesteps / (time.perf_counter() - start)
    model.get_env().close()
    return rate


def ppo_time_split(steps: int = PPO_STEPS["levers"]) -> tuple[dict[str, float], int]:
    """algo=ppo_hexapod's seconds collecting rollouts, stepping its robots within that, and training; its env steps."""
    model = ppo_model("ppo_hexapod")
    fleet = model.get_env().venv.vector_env.fleet  # VecNormalize → BatchedVecEnv → TerrainWalkVector
    seconds = {"collect_rollouts": 0.0, "step": 0.0, "train": 0.0}
    owners = {"collect_rollouts": model, "step": fleet, "train": model}

    def timed(name: str):
        method = getattr(owners[name], name)

        def call(*args, **kwargs):
            start = time.perf_counter()
            result = method(*args, **kwargs)
            seconds[name] += time.perf_counter() - start
            return result

        return call

    for name in seconds:
        setattr(owners[name], name, timed(name))
    model.learn(steps)
    model.get_env().close()
    return seconds, model.num_timesteps


def physics_ceiling(threads: int, steps: int = CHUNKS * CALLS) -> float:
    """Raw mj_step(nstep) calls/s from the flat walk's start, `threads` robots at once, at PPO's first actions."""
    tasks = [make_task("terrain_walk", make_robot("hexapod"), episode_steps=10**6) for _ in range(threads)]
    robot = tasks[0].robot
    draws = np.random.default_rng(0).standard_normal((steps, robot.joint_count))
    actions = np.clip(draws, -1.0, 1.0) * robot.max_joint_speed_rad_s

    def walk(task) -> None:
        task.reset(seed=0)
        model, data = task.robot.model, task.robot.data
        for action in actions:
            data.ctrl[:] = action
            mujoco.mj_step(model, data, nstep=task.nstep)

    workers = [threading.Thread(target=walk, args=(task,)) for task in tasks]
    start = time.perf_counter()
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join()
    return threads * steps / (time.perf_counter() - start)


def ppo_levers() -> None:
    """Each lever's env steps/s and its gain over the line above: its share of the whole."""
    rates_per_lever = []
    for label, (algo_name, overrides) in LEVERS.items():
        steps = PPO_STEPS["levers" if rates_per_lever else "defaults"]
        rates_per_lever.append(ppo_rate(algo_name, overrides, steps))
        gain = rates_per_lever[-1] / rates_per_lever[-2] if len(rates_per_lever) > 1 else 1.0
        print(f"PPO {label}: {rates_per_lever[-1]:.0f} env steps/s (×{gain:.2f} over the line above)", flush=True)


def ppo_ratio() -> float:
    """algo=ppo_hexapod's env steps/s against SB3's defaults', A B B A in ABBA_ROUNDS rounds; the defaults' mean."""
    defaults, ours = in_abba_order(
        lambda: ppo_rate("ppo", {}, PPO_STEPS["defaults"]),
        lambda: ppo_rate("ppo_hexapod", {}, PPO_STEPS["levers"]),
        rounds=ABBA_ROUNDS,
    )
    print(f"PPO SB3's defaults {np.mean(defaults):.0f}, algo=ppo_hexapod {np.mean(ours):.0f} env steps/s "
          f"({len(ours)} runs each, A B B A × {ABBA_ROUNDS}; runs {min(defaults):.0f}–{max(defaults):.0f} and "
          f"{min(ours):.0f}–{max(ours):.0f}): ×{sum(ours) / sum(defaults):.2f} ({round_ratios(defaults, ours)})  "
          "(target ≥ 4; ≥ 4,000 env steps/s)")  # fmt: skip
    return float(np.mean(defaults))


def main() -> None:
    """Print the env's rates on flat and the roughest ground, then PPO's levers (or only PPO with `ppo`)."""
    if sys.argv[1:] != ["ppo"]:
        for roughness in (0.0, 1.5):
            raw, env = rates(roughness)
            print(f"terrain {roughness:g}H: raw mj_step(nstep=4) {raw:.0f}/s, TerrainWalk.step {env:.0f}/s: "
                  f"{env / raw:.2f}  (target ≥ 0.85)")  # fmt: skip
    ppo_levers()
    defaults = ppo_ratio()
    threads = make_algo("ppo_hexapod", profile="full").env_threads
    ceiling = physics_ceiling(threads)
    print(f"physics ceiling: raw mj_step in {threads} threads at PPO's first actions {ceiling:.0f} env steps/s, "
          f"×{ceiling / defaults:.2f} SB3's defaults")  # fmt: skip
    seconds, steps = ppo_time_split()
    collect, robots, train = seconds["collect_rollouts"], seconds["step"], seconds["train"]
    print(f"algo=ppo_hexapod's time: collecting rollouts {collect:.1f} s ({collect / (collect + train):.0%}), of it "
          f"stepping the robots {robots:.1f} s ({steps / robots:.0f} env steps/s; at the ceiling's rate "
          f"{steps / ceiling:.1f} s), training {train:.1f} s")  # fmt: skip


if __name__ == "__main__":
    main()
