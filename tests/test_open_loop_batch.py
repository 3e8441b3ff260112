"""Open-loop sweeps simulated as one batch, and studies whose summary rows come from each run's batch."""

import numpy as np
import pandas as pd
import pytest

from bioswim.cli import main
from bioswim.entries import make_algo, make_robot, make_task
from bioswim.evaluate.open_loop import swim_batch, swim_episode
from bioswim.records import write_series
from bioswim.tasks.gait_metrics import fundamental, is_backward_travelling_wave, phase_lags
from bioswim.tasks.swim_speed import SwimSpeed

STUDY = """\
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 5
description: a batched sweep on the ODE fish
robot: fish_ode
task: swim_speed
algo: waveform_sweep
summary_rows: sweep
overrides:
  task.episode_s: 6.0
  task.transient_s: 3.0
  algo.frequencies_hz: [0.4, 1.4, 3.0]
sweep:
  task.amplitude_deg: [20, 40]
claims:
  - id: square_fastest
    kind: bioswim
    text: square fastest at every frequency
    figure: Fig. 5
    check:
      _target_: bioswim.analysis.claims_sweeps.wins_at_fraction
      metric: mean_speed
      contender: {waveform: square}
      over: frequency_hz
      by: [amplitude_deg]
      min_fraction: 1.0
figures:
  - file: best_frequency.png
    title: best frequency against amplitude
    caption: the frequency of the fastest mean speed, per waveform
    plot:
      _target_: bioswim.analysis.plots.optimum_vs
      metric: mean_speed
      over: frequency_hz
      along: amplitude_deg
      hue: waveform
"""


def task() -> SwimSpeed:
    return make_task("swim_speed", "fish_ode", amplitude_deg=40.0, episode_s=6.0, transient_s=3.0)


def test_a_batch_gives_what_each_episode_gives_alone():
    fish = task()
    waves = [
        make_algo("waveform", waveform=s, frequency_hz=f)
        for s, f in (("square", 1.4), ("sine", 0.6), ("triangle", 3.0))
    ]
    commands = np.stack([w.normalized_commands(fish.command_times()) for w in waves], axis=1)
    batch_metrics, batch_series = swim_batch(fish, commands)
    for b, wave in enumerate(waves):
        alone_metrics, alone_series = swim_episode(fish, wave.normalized_commands(fish.command_times()))
        assert batch_metrics[b] == pytest.approx(alone_metrics, rel=1e-9, abs=1e-12)
        for name, column in alone_series.items():
            np.testing.assert_allclose(batch_series[b][name], column, rtol=1e-9, atol=1e-12)


def test_the_same_task_on_another_fish_swims_as_that_fish_built_with_it():
    fine_fish = make_robot("fish_ode", timestep_s=0.01)
    moved = task().on_robot(fine_fish)
    built = make_task("swim_speed", fine_fish, "fish_ode", amplitude_deg=40.0, episode_s=6.0, transient_s=3.0)
    assert moved.robot is fine_fish and moved.nstep == 2  # the 20-ms control step kept, on the new fish's 10 ms
    assert moved.settings == built.settings
    commands = make_algo("waveform", waveform="square", frequency_hz=1.4).normalized_commands(built.command_times())
    assert swim_episode(moved, commands)[0] == swim_episode(built, commands)[0]


def test_waveform_sweep_tables_every_shape_at_every_frequency():
    waves = make_algo("waveform_sweep", waveforms=["square", "sine"], frequencies_hz=[0.5, 1.5])
    metrics, tables = waves.execute(task(), seed=0, run_dir=None)
    sweep = tables["sweep"]
    assert list(sweep["waveform"]) == ["square", "square", "sine", "sine"]
    assert list(sweep["frequency_hz"]) == [0.5, 1.5, 0.5, 1.5]
    assert np.all(sweep["mean_speed"][:2] > sweep["mean_speed"][2:])  # square beats sine (seed 001, Fig. 5)
    series = tables["metrics"]
    assert len(series["t_s"]) == 4 * len(task().command_times()) // task().record_every
    assert metrics == {}


def test_text_columns_round_trip_through_a_series_file(tmp_path):
    write_series(tmp_path / "t.csv", {"waveform": np.array(["square", "sine"]), "f": np.array([0.1, 1 / 3])})
    frame = pd.read_csv(tmp_path / "t.csv")
    assert list(frame["waveform"]) == ["square", "sine"]
    assert frame["f"].tolist() == [0.1, 1 / 3]


def test_a_study_with_summary_rows_has_one_row_per_point(tmp_path):
    (tmp_path / "conf" / "studies").mkdir(parents=True)
    (tmp_path / "conf" / "studies" / "ode_batch.yaml").write_text(STUDY)
    folder = tmp_path / "out"
    assert main(["run", "-cd", str(tmp_path / "conf"), "study=ode_batch", f"hydra.sweep.dir={folder}"]) == 0
    summary = pd.read_csv(folder / "summary.csv")
    assert len(summary) == 2 * 3 * 3  # amplitudes × waveforms × frequencies
    assert list(summary.columns[:4]) == ["amplitude_deg", "seed", "waveform", "frequency_hz"]
    assert summary["run"].nunique() == 2
    assert (folder / "figures" / "best_frequency.png").stat().st_size > 0
    assert "2 runs (2 ok)" in (folder / "report.md").read_text()


def test_fundamental_recovers_amplitude_and_peak_phase():
    dt, f = 0.05, 3.9
    t = dt * np.arange(60)
    amplitude, phase = fundamental(0.3 + 2.0 * np.cos(2 * np.pi * (f * t - 0.2)), dt, f)
    assert amplitude == pytest.approx(2.0, rel=1e-9)
    assert phase == pytest.approx(0.2, abs=1e-9)


def test_phase_lags_wrap_and_decide_a_travelling_wave():
    np.testing.assert_allclose(phase_lags(np.array([0.9, 0.05, 0.2])), [0.15, 0.15])
    assert is_backward_travelling_wave(np.array([0.1, 0.2, 0.3, 0.45]))
    assert not is_backward_travelling_wave(np.array([0.4, 0.3, 0.2, 0.1]))  # tail to head
    assert not is_backward_travelling_wave(np.array([0.1, 0.1, 0.1, 0.1]))  # standing
