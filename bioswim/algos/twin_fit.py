"""The paper's method turned on bioswim's own models: fit the ODE fish to the MuJoCo fish, then sweep both.

Seed 001 fits its simple model (eq. 2-5) to bench recordings of its robot (Fig. 2) and finds the robot's best
frequency with it. OdeTwinFit does the same with the MuJoCo fish as the robot: fin traces and mean thrust with
the body held, drag towed (`bioswim.fit.recordings`), the fits of `bioswim fit`, and an ODE fish with the
MuJoCo fish's surge inertia and flow. Both then swim the same square waves over a fine frequency grid, and the
run reports where each is fastest.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import pandas as pd
from pydantic import Field

from bioswim.algos.base import Metrics, Tables
from bioswim.control.waveform import unit_wave
from bioswim.entries import make_robot
from bioswim.errors import ConfigError
from bioswim.evaluate.open_loop import swim_batch
from bioswim.fit.fin import ROBOT_KEYS, fin_overlay, fit_fin, fitted_metrics
from bioswim.fit.recordings import held_body_recordings, surge_mass_kg, towed_drag
from bioswim.fit.tables import traces_of
from bioswim.fit.thrust_drag import fit_drag, fit_thrust
from bioswim.quantities import DURATION_MAX_S, AngleSpan, SpeedOrZero, WaveFrequency


class OdeTwinFit:
    """Record the task's MuJoCo fish on the bench, fit an ODE fish to it, sweep both: their best frequencies."""

    def __init__(
        self,
        *,
        amplitudes_deg: Annotated[list[AngleSpan], Field(min_length=1)],
        fit_frequencies_hz: Annotated[list[WaveFrequency], Field(min_length=3)],
        record_s: Annotated[float, Field(ge=4, le=DURATION_MAX_S)],
        tow_speeds_m_s: Annotated[list[SpeedOrZero], Field(min_length=4)],
        substeps: Annotated[int, Field(ge=1, le=100)],
        sweep_low_hz: WaveFrequency,
        sweep_high_hz: WaveFrequency,
        sweep_step_hz: Annotated[float, Field(gt=0, le=1)],
    ) -> None:
        self.amplitudes_deg = amplitudes_deg
        self.fit_frequencies_hz = fit_frequencies_hz
        self.record_s = record_s
        self.tow_speeds_m_s = tow_speeds_m_s
        self.substeps = substeps
        grid = np.arange(sweep_low_hz, sweep_high_hz + sweep_step_hz / 2, sweep_step_hz)
        self.sweep_frequencies_hz = np.round(grid, 6)

    @classmethod
    def check_config(cls, algo: dict[str, Any], robot: dict[str, Any]) -> None:
        """Refuse a robot that has no bench to record (only the MuJoCo fish has) and an empty frequency grid."""
        if "drag_model" not in robot:
            raise ConfigError("algo=ode_twin_fit records a MuJoCo fish on the bench: allowed robots: fish_mujoco")
        if algo["sweep_high_hz"] <= algo["sweep_low_hz"]:
            raise ConfigError(
                f"algo.sweep_high_hz={algo['sweep_high_hz']:g} must be above algo.sweep_low_hz={algo['sweep_low_hz']:g}"
            )

    def fit_twin(self, fish, timestep_s: float) -> tuple[Any, Metrics, dict[str, np.ndarray]]:
        """The ODE fish fitted to the MuJoCo fish's recordings, the fitted values as metrics, the first fin trace.

        The twin integrates at timestep_s (the task's control step: one step a command, as the paper's simulator).
        """
        fin_table, thrust_table = held_body_recordings(
            fish, self.amplitudes_deg, self.fit_frequencies_hz, self.record_s
        )
        traces = traces_of(fin_table)
        fin = fit_fin(traces, substeps=self.substeps)
        thrust, drag = fit_thrust(thrust_table), fit_drag(towed_drag(fish, self.tow_speeds_m_s))
        params = {**fin.params, **thrust.params, **drag.params}
        twin = make_robot(
            "fish_ode",
            **{ROBOT_KEYS[name]: fitted["value"] for name, fitted in params.items()},
            mass_kg=surge_mass_kg(fish),
            flow_speed_m_s=-float(fish.model.opt.wind[0]),
            command_limit_deg=math.degrees(fish.command_limit_rad),
            timestep_s=timestep_s,
            integrator="exact",
        )
        metrics = {**fitted_metrics(params), "mass_kg": twin.mass_kg}
        metrics["fin_residual_rms_deg"] = math.degrees(fin.residual_rms)
        return twin, metrics, fin_overlay(traces[0], fin.simulated[0])

    def execute(self, task, seed: int, run_dir: Path) -> tuple[Metrics, Tables]:
        """Fit the twin, sweep both fish: the best frequencies, their gap, the fitted values and the sweep table."""
        del seed, run_dir  # the bench, the fits and the waves are deterministic
        twin, metrics, overlay = self.fit_twin(task.robot, task.control_dt_s)
        frequencies = self.sweep_frequencies_hz
        commands = np.stack([unit_wave("square", f * task.command_times()) for f in frequencies], axis=1)
        points, best = [], {}
        for model, on in (("mujoco", task), ("ode_twin", task.on_robot(twin))):
            episodes = pd.DataFrame(swim_batch(on, commands)[0])
            episodes.insert(0, "frequency_hz", frequencies)
            episodes.insert(0, "model", model)
            points.append(episodes)
            top = int(episodes["mean_speed"].to_numpy().argmax())
            best[model] = (float(frequencies[top]), float(episodes["mean_speed"].iloc[top]))
        metrics["mujoco_best_frequency_hz"], metrics["mujoco_best_speed"] = best["mujoco"]
        metrics["twin_best_frequency_hz"], metrics["twin_best_speed"] = best["ode_twin"]
        metrics["best_frequency_gap_hz"] = abs(best["ode_twin"][0] - best["mujoco"][0])
        at_mujoco_best = frequencies == best["mujoco"][0]
        for model, episodes in zip(("mujoco", "twin"), points, strict=True):  # how far each servo swings there
            metrics[f"{model}_servo_stroke_at_mujoco_best"] = float(
                episodes["servo_stroke_fraction"][at_mujoco_best].iloc[0]
            )
        sweep = pd.concat(points, join="inner", ignore_index=True)
        tables = {"sweep": {name: column.to_numpy() for name, column in sweep.items()}}
        tables["metrics"] = overlay
        return metrics, tables
