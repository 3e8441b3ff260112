"""A task's control steps: a whole number of its robot's integration steps, and their times in an episode."""

from __future__ import annotations

import numpy as np

from bioswim.errors import ConfigError


def substeps(control_dt_s: float, timestep_s: float) -> int:
    """Integration steps per control step; the control step must be a whole number of them."""
    ratio = control_dt_s / timestep_s
    nstep = round(ratio)
    if nstep < 1 or abs(ratio - nstep) > 1e-6:
        raise ConfigError(
            f"task.control_dt_s={control_dt_s:g} must be a whole multiple of robot.timestep_s={timestep_s:g}"
        )
    return nstep


def control_times(control_dt_s: float, steps: int) -> np.ndarray:
    """Times (s) at the end of each control step of an episode, when its state is read."""
    return control_dt_s * np.arange(1, steps + 1)


def command_times(control_dt_s: float, steps: int) -> np.ndarray:
    """Times (s) at the start of each control step, from which its command is held."""
    return control_dt_s * np.arange(steps)
