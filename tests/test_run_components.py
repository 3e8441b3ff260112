"""What run.py asks of an algorithm: the Algo interface, and a policy when the study's reference replays one."""

import json
from pathlib import Path

import numpy as np
import pytest

from bioswim.algos.base import Algo, PolicyAlgo
from bioswim.cli import main
from bioswim.entries import make_algo, make_task
from bioswim.errors import ConfigError
from bioswim.run import policy_of_run


def test_every_algorithm_is_an_algo_and_only_those_that_leave_a_policy_are_policy_algos():
    sweep, wave = make_algo("waveform_sweep", waveforms=["square"], frequencies_hz=[1.0]), make_algo("waveform")
    assert isinstance(sweep, Algo) and isinstance(wave, Algo)
    assert isinstance(wave, PolicyAlgo) and not isinstance(sweep, PolicyAlgo)
    assert not isinstance(object(), Algo)


def test_a_reference_that_replays_a_policy_gets_the_runs_or_a_clear_error():
    task = make_task("swim_speed", "fish_ode", episode_s=2.0, transient_s=1.0)
    act = policy_of_run(make_algo("waveform", frequency_hz=2.0), task, Path("."))
    assert np.asarray(act(None)).shape == (1,)
    with pytest.raises(ConfigError, match="WaveformSweep leaves no policy"):
        policy_of_run(make_algo("waveform_sweep", waveforms=["square"], frequencies_hz=[1.0]), task, Path("."))


def test_an_overflow_in_the_physics_is_a_diverged_run(tmp_path, monkeypatch):
    """Also found by issue 23's review: a stiffness of 1e300 rad/s overflowed into a `failed` run.

    That value is refused at plan time now (bioswim.quantities); an overflow inside the bounds is still `diverged`.
    """
    import bioswim.robots.fish_ode as fish_ode

    def overflowing(*args, **kwargs):
        raise OverflowError("(34, 'Numerical result out of range')")

    monkeypatch.setattr(fish_ode.FishODE, "step", overflowing)
    args = ["run", "study=fish_speed", "profile=smoke"]
    one_run = ["algo.waveform=square", "algo.frequency_hz=1.4", "task.amplitude_deg=40"]
    main([*args, *one_run, f"hydra.sweep.dir={tmp_path}"])
    statuses = {json.loads(p.read_text())["status"] for p in tmp_path.glob("runs/*/result.json")}
    assert statuses == {"diverged"}
