"""The beaver's pool (seed 000): the stirred flow's pitch moment as an Ornstein-Uhlenbeck process, and the IMU."""

import math

import numpy as np
import pytest

from bioswim.entries import entry, make_task
from bioswim.evaluate.episodes import best_loop, try_loops
from bioswim.tasks.pitch_disturbance import FlowDisturbance, Imu


def test_the_flow_moment_has_its_std_and_correlation_time():
    """An OU process sampled every step: stationary std σ, lag-k autocorrelation exp(−k·dt/τ)."""
    flow, rng = FlowDisturbance(std_nm=0.02, tau_s=3.0, step_s=0.25), np.random.default_rng(0)
    moments = np.array([flow.reset(rng)] + [flow.advance(rng) for _ in range(200_000)])
    assert moments.std() == pytest.approx(0.02, rel=0.03)
    assert abs(moments.mean()) < 0.002
    for lag in (1, 4, 12):
        correlation = np.corrcoef(moments[:-lag], moments[lag:])[0, 1]
        assert correlation == pytest.approx(math.exp(-lag * 0.25 / 3.0), abs=0.02)


def test_a_calm_flow_is_zero():
    flow, rng = FlowDisturbance(std_nm=0.0, tau_s=3.0, step_s=0.25), np.random.default_rng(0)
    assert flow.reset(rng) == 0.0 and flow.advance(rng) == 0.0


def test_the_imu_samples_on_its_own_clock_with_noise():
    imu, rng = Imu(noise_rad=math.radians(0.2), rate_hz=20.0), np.random.default_rng(1)
    imu.reset(rng)
    assert 0.0 <= imu.clock_s < 0.05
    ages = [imu.age_s(t) for t in np.linspace(0.0, 2.0, 401)]
    assert min(ages) >= 0.0 and max(ages) < 0.05  # the newest sample is never older than one period
    assert imu.age_s(imu.clock_s + 0.1) == pytest.approx(0.0, abs=1e-12)  # a sample falls every 1/rate
    readings = np.array([imu.read(0.1, rng) for _ in range(20_000)])
    assert readings.mean() == pytest.approx(0.1, abs=1e-4)
    assert readings.std() == pytest.approx(math.radians(0.2), rel=0.03)


@pytest.mark.parametrize("gait", ["sync", "alternate"])
def test_the_task_sizes_the_flow_from_its_own_paddling_moment(gait):
    env = make_task(f"pitch_hold_{gait}", "beaver", episode_steps=8)
    assert 0.01 < env.paddling_moment_nm < 1.0  # N·m: a paddling robot of 3.25 kg with a 0.2 m leg
    ratio = entry("task", "pitch_hold_sync").disturbance_ratio
    assert env.disturbance.std_nm == pytest.approx(env.paddling_moment_nm * ratio)


def test_episodes_start_off_the_still_water_pitch_at_random_within_the_bound():
    env = make_task("pitch_hold_alternate", "beaver", episode_steps=4, initial_pitch_deg=10.0)
    still = env.robot.rest_pitch_rad(env.robot.rest_pose_rad)
    starts = []
    for seed in range(30):
        env.reset(seed=seed)
        starts.append(env.robot.pitch() - still)
    assert max(abs(s) for s in starts) <= math.radians(10.0)
    assert np.std(starts) > math.radians(3.0)  # spread across the band, not pinned
    env.reset(seed=3)
    first = env.robot.pitch()
    env.reset(seed=3)
    assert env.robot.pitch() == first  # the episode's seed decides it


def test_the_disturbed_task_is_reproducible_from_its_seed():
    def pitches(seed):
        env = make_task("pitch_hold_sync", "beaver", episode_steps=10)
        env.reset(seed=seed)
        return [env.step(4)[4]["measured_pitch_deg"] for _ in range(10)]

    assert pitches(5) == pitches(5)
    assert pitches(5) != pitches(6)


@pytest.mark.parametrize(("gait", "ceiling"), [("sync", 0.8), ("alternate", 0.5)])
def test_no_constant_loop_holds_the_band_in_the_stirred_pool(gait, ceiling):
    """The best of the 10 loops over 5 episodes stays in the band < 80% (±6°) or < 50% (±1°) of their steps."""
    env = make_task(f"pitch_hold_{gait}", "beaver")
    _, best, _ = best_loop(try_loops(env, range(10), range(5)))
    assert best["in_band_fraction"] < ceiling
    calm = make_task(f"pitch_hold_{gait}", "beaver", disturbance_ratio=0.0, initial_pitch_deg=0.0, imu_noise_deg=0.0)
    _, best, _ = best_loop(try_loops(calm, range(10)))
    assert best["in_band_fraction"] > 0.0  # in calm water some loop trims it into the band for a while
