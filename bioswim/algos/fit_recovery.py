"""Synthesize recordings from known parameters, fit them back, and measure how close the fit comes."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, PositiveFloat

from bioswim.fit.fin import fin_overlay, fit_fin, fitted_metrics
from bioswim.fit.synthesize import PAPER_VALUES, synthesize_drag, synthesize_fin, synthesize_thrust
from bioswim.fit.tables import traces_of
from bioswim.fit.thrust_drag import fit_drag, fit_thrust
from bioswim.quantities import DURATION_MAX_S, AngleSpanOrZero


class FitRecovery:
    """An `algo` for the fish_fit study: synthesize → fit fin, thrust and drag → relative error per parameter.

    It needs no task: the truth is its own `values` (null: the paper's, as conf/robot/fish_ode.yaml holds them);
    the run's seed draws the noise.
    """

    def __init__(
        self,
        *,
        values: dict[Literal["lambda", "Omega", "Delta", "omega0", "xi", "Ct", "Cd"], PositiveFloat] | None,
        noise_deg: AngleSpanOrZero,
        duration_s: Annotated[float, Field(ge=4, le=DURATION_MAX_S)],
        substeps: Annotated[int, Field(ge=1, le=100)],
    ) -> None:
        self.values = {**PAPER_VALUES, **(values or {})}
        self.noise_deg = noise_deg
        self.duration_s = duration_s
        self.substeps = substeps

    def execute(self, task, seed: int, run_dir: Path) -> tuple[dict[str, float], dict[str, dict[str, np.ndarray]]]:
        """Metrics `<name>_fitted`, `<name>_stderr` and `<name>_error` (relative) of each parameter."""
        del task, run_dir
        rng = np.random.default_rng(seed)
        fin_table = synthesize_fin(self.values, rng, noise_deg=self.noise_deg, duration_s=self.duration_s)
        traces = traces_of(fin_table, sort=True)
        fin = fit_fin(traces, substeps=self.substeps)
        thrust = fit_thrust(synthesize_thrust(fin_table, self.values["Ct"], rng))
        drag = fit_drag(synthesize_drag(self.values["Cd"], rng))
        params = {**fin.params, **thrust.params, **drag.params}
        metrics = {"fin_residual_rms_deg": float(np.degrees(fin.residual_rms)), **fitted_metrics(params)}
        for name, fitted in params.items():
            metrics[f"{name}_error"] = abs(fitted["value"] / self.values[name] - 1.0)
        return metrics, {"metrics": fin_overlay(traces[0], fin.simulated[0])}
