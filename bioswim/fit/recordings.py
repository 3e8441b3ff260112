"""The paper's bench recordings (Fig. 2) taken on the MuJoCo fish, in the tables that `bioswim fit` reads.

Fin traces and mean thrust come from square-wave runs with the body held still in the flow, as on a force
sensor: the fin's motion and its mean force, apart from the body's. Drag comes from towing the body, fin at
rest, through the water at a range of speeds. So the fit of eq. 2-5 sees what the paper measured on its robot.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pandas as pd

from bioswim.control.waveform import unit_wave
from bioswim.robots.fish_mujoco import ROOT, FishMujoco

RATE_HZ = 50.0  # samples a second of a fin trace; chosen: the paper's camera-like rate, as `fit synthesize` writes


def held_body_run(
    fish: FishMujoco, amplitude_deg: float, frequency_hz: float, duration_s: float
) -> tuple[pd.DataFrame, float]:
    """One square-wave run with the body held still: its fin trace (run, t, phi_c_deg, alpha_deg), its mean force.

    The mean force is the water's force on the body over the run's second half (upstream positive).
    """
    per_sample = round(1.0 / (RATE_HZ * fish.timestep_s))
    t = np.arange(round(duration_s * RATE_HZ)) / RATE_HZ
    commands = math.radians(amplitude_deg) * unit_wave("square", frequency_hz * t)
    fins, forces = np.empty(len(t)), []
    model, data = fish.model, fish.data
    fish.reset()
    for i, command in enumerate(commands):
        data.ctrl[0] = command
        fins[i] = fish.fin_angle()  # the fin at the sample's start, when its command is set
        for _ in range(per_sample):
            mujoco.mj_step(model, data)
            data.qpos[ROOT] = data.qvel[ROOT] = 0.0  # held, as on a force sensor
            if t[i] >= duration_s / 2:
                forces.append(fish.water_force_n())
    run = f"phi{amplitude_deg:g}_f{frequency_hz:g}"
    trace = pd.DataFrame({"run": run, "t": t, "phi_c_deg": np.degrees(commands), "alpha_deg": np.degrees(fins)})
    return trace, float(np.mean(forces))


def held_body_recordings(
    fish: FishMujoco, amplitudes_deg, frequencies_hz, duration_s: float
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Fin traces and the thrust table (frequency_hz, alpha_max_deg, thrust_n) of every amplitude × frequency.

    Thrust is a run's mean force less the force on the held body with its fin at rest (the flow's drag);
    α*max is the fin's largest angle over the run's second half.
    """
    at_rest = held_body_run(fish, 0.0, 1.0, duration_s)[1]
    traces, rows = [], []
    for amplitude in amplitudes_deg:
        for frequency in frequencies_hz:
            trace, force = held_body_run(fish, amplitude, frequency, duration_s)
            late = trace["t"] >= duration_s / 2
            alpha_max = float(np.max(np.abs(trace.loc[late, "alpha_deg"])))
            traces.append(trace)
            rows.append({"frequency_hz": frequency, "alpha_max_deg": alpha_max, "thrust_n": force - at_rest})
    return pd.concat(traces, ignore_index=True), pd.DataFrame(rows)


def towed_drag(fish: FishMujoco, speeds_m_s) -> pd.DataFrame:
    """The drag table (speed_m_s, drag_n): the water's force on the body towed at each speed through the water."""
    flow = -float(fish.model.opt.wind[0])
    rows = []
    for speed in speeds_m_s:
        fish.reset()
        fish.data.qvel[ROOT] = speed - flow  # over the ground, against the flow
        mujoco.mj_forward(fish.model, fish.data)
        rows.append({"speed_m_s": float(speed), "drag_n": -fish.water_force_n()})
    return pd.DataFrame(rows)


def surge_mass_kg(fish: FishMujoco) -> float:
    """The inertia the MuJoCo fish has along its swimming axis: its bodies' masses with the water's added mass."""
    return float(np.sum(fish.model.body_mass))
