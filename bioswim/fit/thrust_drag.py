"""Ct from mean thrust (ridge regression on ω² α*max², Fig. 2a) and Cd from drag against speed (quadratic)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from bioswim.errors import ConfigError
from bioswim.fit.fin import FitResult


def thrust_regressor(table: pd.DataFrame) -> np.ndarray:
    """⟨α'²⟩ of a sinusoidal fin motion of the table's frequency and amplitude: ω² α*max² / 2 (rad²/s²)."""
    omega = 2 * np.pi * table["frequency_hz"].to_numpy()
    return 0.5 * omega**2 * np.radians(table["alpha_max_deg"].to_numpy()) ** 2


def fit_thrust(table: pd.DataFrame, relative_ridge: float = 1e-3) -> FitResult:
    """Ct in mean thrust = Ct ⟨α'²⟩ by ridge regression through the origin (penalty relative_ridge × Σx²)."""
    x, y = thrust_regressor(table), table["thrust_n"].to_numpy()
    if len(x) < 3 or not np.any(x):
        raise ConfigError("thrust table: give at least 3 rows with fin motion (frequency and amplitude > 0)")
    gram = float(np.dot(x, x))
    ct = float(np.dot(x, y) / (gram * (1.0 + relative_ridge)))
    residual = y - ct * x
    stderr = float(np.sqrt(np.dot(residual, residual) / (len(x) - 1) / gram))
    params = {"Ct": {"value": ct, "stderr": stderr, "min": 0.0, "max": None}}
    return FitResult(params, float(np.sqrt(np.mean(residual**2))), len(x), [ct * x])


def fit_drag(table: pd.DataFrame) -> FitResult:
    """Cd, the quadratic coefficient of a second-order polynomial fit of drag against speed."""
    speed, drag = table["speed_m_s"].to_numpy(), table["drag_n"].to_numpy()
    if len(np.unique(speed)) < 4:
        raise ConfigError("drag table: give at least 4 distinct speeds for a second-order fit with its stderr")
    coefficients, covariance = np.polyfit(speed, drag, 2, cov=True)
    model = np.polyval(coefficients, speed)
    params = {
        "Cd": {"value": float(coefficients[0]), "stderr": float(np.sqrt(covariance[0, 0])), "min": None, "max": None}
    }
    return FitResult(params, float(np.sqrt(np.mean((drag - model) ** 2))), len(speed), [model])
