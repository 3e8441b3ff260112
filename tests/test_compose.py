"""bioswim's fast per-job composition gives what Hydra's full composition gives."""

import pytest
from hydra import compose
from omegaconf import OmegaConf

from bioswim.sweep.compose import JobComposer

JOBS = [
    ["study=fish_speed", "algo.frequency_hz=2.5", "seed=3"],
    ["study=fish_speed", "robot=fish_ode", "algo.waveform=sine", "task.amplitude_deg=20", "profile=smoke"],
    ["robot.mass_kg=2.0", "+extra.note=hello", "algo.phase_deg=90"],
    ["~task.record_interval_s", "algo=waveform", "algo.frequency_hz=0.1"],
]
NAMING = ["hydra.job.config.override_dirname.exclude_keys=[study,profile,robot]"]


@pytest.mark.parametrize("job", JOBS)
def test_job_config_equals_hydra_composition(hydra_conf, job):
    composer = JobComposer(
        compose_groups=lambda groups: compose("config", overrides=NAMING + groups, return_hydra_config=True),
        group_exists=hydra_conf.repository.group_exists,
    )
    expected = compose("config", overrides=NAMING + job, return_hydra_config=True)
    fast = composer.compose(job)
    assert OmegaConf.to_container(fast) == {k: v for k, v in OmegaConf.to_container(expected).items() if k != "hydra"}
    node = composer.hydra_config(job, job_index=7).hydra
    assert node.job.override_dirname == expected.hydra.job.override_dirname
    assert list(node.overrides.task) == list(expected.hydra.overrides.task)
    assert node.job.num == 7


def test_composition_is_cached_per_set_of_group_choices(hydra_conf):
    calls = []

    def counting(groups):
        calls.append(tuple(groups))
        return compose("config", overrides=groups)

    composer = JobComposer(counting, hydra_conf.repository.group_exists)
    for frequency in (0.5, 1.0, 2.0):
        composer.compose(["robot=fish_ode", f"algo.frequency_hz={frequency}"])
    composer.compose(["algo.frequency_hz=3"])
    assert calls == [("robot=fish_ode",), ()]


def test_jobs_do_not_share_their_configs(hydra_conf):
    composer = JobComposer(lambda g: compose("config", overrides=g), hydra_conf.repository.group_exists)
    first = composer.compose(["algo.frequency_hz=0.5"])
    second = composer.compose(["algo.frequency_hz=4.0"])
    assert (first.algo.frequency_hz, second.algo.frequency_hz) == (0.5, 4.0)
    assert OmegaConf.is_struct(first) and OmegaConf.is_struct(second)  # an unknown key still fails as in Hydra
