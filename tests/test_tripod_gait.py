"""The scripted tripod gait (bioswim's baseline for seed 002): its targets, its kinematics, and its walks."""

import copy
import math

import mujoco
import numpy as np
import pandas as pd
import pytest

from bioswim.algos.scripted_walk import TripodWalk
from bioswim.analysis.claims_sweeps import falls_along
from bioswim.analysis.statistics import HOLDS
from bioswim.control.tripod_gait import FIRST_TRIPOD, TripodGait
from bioswim.entries import make_robot, make_task
from bioswim.evaluate.references import Terrains
from bioswim.robots.hexapod import Hexapod

GAIT = {"frequency_hz": 1.0, "coxa_swing_deg": 20.0, "femur_lift_deg": 30.0, "tracking_gain_per_s": 10.0}


@pytest.fixture(scope="module")
def robot() -> Hexapod:
    """One flat-ground robot for the module; tests deep-copy it."""
    return make_robot("hexapod")


def test_rates_are_the_targets_derivative(robot):
    gait, standing = TripodGait(**GAIT), robot.standing_pose_rad
    for t in np.linspace(0.0, 1.0, 23):
        (before, _), (after, _) = gait.targets(t - 1e-6, standing), gait.targets(t + 1e-6, standing)
        np.testing.assert_allclose(gait.targets(t, standing)[1], (after - before) / 2e-6, atol=1e-4)


def test_the_tripods_alternate_half_a_cycle_apart(robot):
    gait, standing = TripodGait(**GAIT), robot.standing_pose_rad
    legs = list(robot.LEGS)
    first = [3 * legs.index(leg) for leg in FIRST_TRIPOD]
    second = [3 * i for i, leg in enumerate(legs) if leg not in FIRST_TRIPOD]
    for t in (0.1, 0.37, 0.8):
        now, half_later = gait.targets(t, standing)[0], gait.targets(t + 0.5, standing)[0]
        lifted_now = now[[j + 1 for j in first]] > standing[1] + 1e-9
        lifted_later = half_later[[j + 1 for j in second]] > standing[1] + 1e-9
        np.testing.assert_array_equal(lifted_now, lifted_later)
        assert not (lifted_now.any() and (now[[j + 1 for j in second]] > standing[1] + 1e-9).any())  # one tripod up


def test_a_lifted_foot_swings_forward_and_a_grounded_one_pushes_back(robot):
    """In the body's frame the coxas carry a lifted foot towards +x and a grounded one towards −x (body to +x).

    The femur's lift moves a front or rear foot along its leg too; the coxa's swing alone is the stroke.
    """
    bot, gait = copy.deepcopy(robot), TripodGait(**GAIT)
    m, d = bot.model, bot.data
    feet = [m.geom(f"{leg}_foot").id for leg in bot.LEGS]

    def foot_x(t: float) -> np.ndarray:
        d.qpos[:7] = [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0]
        d.qpos[7:] = bot.standing_pose_rad
        d.qpos[7::3] = gait.targets(t, bot.standing_pose_rad)[0][0::3]  # the coxas only
        mujoco.mj_kinematics(m, d)
        return d.geom_xpos[feet, 0].copy()

    for t in (0.05, 0.2, 0.45, 0.6, 0.9):
        lifted = gait.targets(t, bot.standing_pose_rad)[0][1::3] > bot.standing_pose_rad[1] + 1e-9
        moved = foot_x(t + 1e-3) - foot_x(t)
        assert np.all(moved[lifted] > 0) and np.all(moved[~lifted] < 0)


def test_the_gait_walks_and_walks_less_as_the_relief_grows(robot):
    """On flat ground it walks; at every step of roughness it walks less, over 5 terrain seeds (issue 21)."""
    task = make_task("terrain_walk", copy.deepcopy(robot))
    walk = TripodWalk(**GAIT)
    terrains = Terrains(roughness_h=[0.0, 0.5, 1.0, 1.5], episodes=5, first_seed=1000)
    _, tables = terrains(task, {}, lambda: walk.load_policy(task, None))
    rows = tables["cross_eval"]
    flat = rows["distance_m"][rows["eval_roughness_h"] == 0.0]
    speed = flat.mean() / (task.episode_steps * task.control_dt_s)
    stride = 2 * math.radians(GAIT["coxa_swing_deg"]) * 0.2  # a 40° stroke at ≈ 0.2 m from the hip
    assert 0.3 * stride * GAIT["frequency_hz"] < speed < 2 * stride * GAIT["frequency_hz"]  # about a stride a cycle
    frame = pd.DataFrame(rows).assign(run="seed=0", seed=0, status="ok")
    assert falls_along(frame, "distance_m", "eval_roughness_h").verdict == HOLDS
