"""Read and check the CSV tables that `bioswim fit` takes; every problem is one line naming file, column or row."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from bioswim.errors import ConfigError
from bioswim.files import read_csv

FIN_COLUMNS = ("run", "t", "phi_c_deg", "alpha_deg")
THRUST_COLUMNS = ("frequency_hz", "alpha_max_deg", "thrust_n")
DRAG_COLUMNS = ("speed_m_s", "drag_n")
MIN_SAMPLES = 50  # samples a fin trace needs


@dataclass
class FinTrace:
    """One recorded fin-angle trace: times (s), servo command and fin angle (rad)."""

    run: str
    t: np.ndarray
    command: np.ndarray
    fin: np.ndarray


LARGEST_READING = 1e6  # SI units: no recorded time, angle, speed or force of these robots comes near; chosen


def read_table(path: Path, columns: tuple[str, ...]) -> pd.DataFrame:
    """The table with the required numeric columns; a ConfigError names a missing column or a bad cell."""
    if not Path(path).is_file():
        raise ConfigError(f"{path}: no such file")
    table = read_csv(path, empty=f"the file is empty; expected columns {', '.join(columns)}")
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ConfigError(f"{path}: missing column {missing[0]}; expected columns {', '.join(columns)}")
    if table.empty:
        raise ConfigError(f"{path}: the table has no rows")
    for column in columns:
        if column == "run":
            continue
        values = pd.to_numeric(table[column], errors="coerce")
        numbers = values.to_numpy(dtype=float, na_value=np.nan)
        bad = values.isna() | ~np.isfinite(numbers) | (np.abs(np.nan_to_num(numbers)) > LARGEST_READING)
        if bad.any():
            row = int(np.flatnonzero(bad.to_numpy())[0])
            raw = table[column].iloc[row]
            what = "not a finite number" if isinstance(raw, str) else f"NaN, infinite or beyond ±{LARGEST_READING:g}"
            shown = repr(raw) if isinstance(raw, str) else f"{float(raw):g}"
            raise ConfigError(f"{path}: column {column}, row {row + 2}: {shown} is {what}")
        table[column] = values.astype(float)
    return table


def traces_of(table: pd.DataFrame, sort: bool = False) -> list[FinTrace]:
    """The fin traces of a checked table with columns run, t (s), phi_c_deg, alpha_deg: one per run.

    In the table's order of runs, or sorted by run id with sort=True.
    """
    return [
        FinTrace(str(run), rows["t"].to_numpy(), np.radians(rows["phi_c_deg"]), np.radians(rows["alpha_deg"]))
        for run, rows in table.groupby("run", sort=sort)
    ]


def read_fin_traces(path: Path) -> list[FinTrace]:
    """The fin traces of a CSV with columns run, t (s), phi_c_deg, alpha_deg; one trace per run id."""
    table = read_table(path, FIN_COLUMNS)
    traces = []
    for run, rows in table.groupby("run", sort=True):
        t = rows["t"].to_numpy()
        if len(t) < MIN_SAMPLES:
            raise ConfigError(f"{path}: run {run} has {len(t)} samples; a trace needs at least {MIN_SAMPLES}")
        steps = np.diff(t)
        if np.any(steps <= 0):
            row = int(rows.index[int(np.flatnonzero(steps <= 0)[0]) + 1]) + 2
            raise ConfigError(f"{path}: run {run}, row {row}: time t does not increase")
        fin, command = np.radians(rows["alpha_deg"].to_numpy()), np.radians(rows["phi_c_deg"].to_numpy())
        if np.ptp(command) == 0 or np.ptp(fin) == 0:
            raise ConfigError(f"{path}: run {run} has no motion (constant command or fin angle); nothing to fit")
        traces.append(FinTrace(str(run), t - t[0], command, fin))
    if not traces:
        raise ConfigError(f"{path}: no row names its run (column run is empty); each trace needs a run id")
    return traces
