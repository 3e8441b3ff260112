"""`bioswim fit fin|thrust|drag|beaver|synthesize`: from recorded tables or the paper to fit.json, robot.yaml, a figure.

Its parser is in bioswim/cli/fit_parser.py, so that the CLI imports this (and lmfit) only for `bioswim fit`.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from bioswim.errors import ConfigError
from bioswim.files import read_yaml
from bioswim.fit.fin import FIN_PARAMETERS, ROBOT_KEYS, FitError, fit_fin
from bioswim.fit.outputs import BASE_ROBOT, BEAVER_ROBOT, draw_fin, draw_line, draw_pitch_ranges, write_fit
from bioswim.fit.synthesize import PAPER_VALUES, synthesize_drag, synthesize_fin, synthesize_thrust
from bioswim.fit.tables import DRAG_COLUMNS, THRUST_COLUMNS, read_fin_traces, read_table
from bioswim.fit.thrust_drag import fit_drag, fit_thrust, thrust_regressor
from bioswim.records import write_atomic

# the robot keys each fit writes its values into
FITTED_KEYS = {
    "fin": [keyword for keyword, *_ in FIN_PARAMETERS.values()],
    "thrust": [ROBOT_KEYS["Ct"]],
    "drag": [ROBOT_KEYS["Cd"]],
}


FIT_FILES = ("fit.json", "robot.yaml", "figure.png")  # what a fit writes into --out
SYNTHESIZED_FILES = ("traces.csv", "thrust.csv", "drag.csv")  # what `fit synthesize` writes into --out
SEED_LIMIT = 2**32  # numpy's seeds: 0 to 2**32 - 1


def check_out_folder(out: Path, written: tuple[str, ...], force: bool) -> None:
    """Refuse an --out that exists and is not a folder, or that holds files this action writes, unless forced."""
    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out {out}: a file, not a folder; give a folder to write {', '.join(written)} into")
    there = [name for name in written if (out / name).exists()]
    if there and not force:
        raise ConfigError(f"--out {out} already holds {', '.join(there)}: give another folder, or add --force")


def check_base_robot(robot: Path, keys: list[str]) -> None:
    """Refuse a --robot file that is missing, unreadable, not a mapping, or lacks a key the fit writes."""
    if not robot.is_file():
        raise ConfigError(f"--robot {robot}: no such file")
    entry = read_yaml(robot, label="--robot ")
    if not isinstance(entry, dict):
        raise ConfigError(f"--robot {robot}: expected a robot entry (a mapping of keys), got {type(entry).__name__}")
    missing = [key for key in keys if key not in entry]
    if missing:
        raise ConfigError(
            f"--robot {robot}: no {', '.join(missing)} to hold the fitted value; give a fish_ode robot entry"
        )


def fit_command(args: argparse.Namespace) -> int:
    """Run one `bioswim fit` action; 1 when the fit does not converge (nothing written), else 0."""
    check_out_folder(args.out, SYNTHESIZED_FILES if args.action == "synthesize" else FIT_FILES, args.force)
    if args.action == "synthesize":
        return synthesize_command(args)
    if args.action == "beaver":
        return beaver_command(args)
    args.robot = args.robot or BASE_ROBOT
    check_base_robot(args.robot, FITTED_KEYS[args.action])
    try:
        if args.action == "fin":
            if args.substeps < 1:
                raise ConfigError(f"--substeps {args.substeps}: must be at least 1")
            traces = read_fin_traces(args.table)
            result = fit_fin(traces, substeps=args.substeps)
            draw = lambda path: draw_fin(path, traces, result)  # noqa: E731
        elif args.action == "thrust":
            table = read_table(args.table, THRUST_COLUMNS)
            result = fit_thrust(table)
            x = thrust_regressor(table)
            draw = lambda path: draw_line(  # noqa: E731
                path,
                x,
                table["thrust_n"].to_numpy(),
                result.simulated[0],
                "⟨α'²⟩ = ω² α*max² / 2 (rad²/s²)",
                "mean thrust (N)",
                f"Ct = {result.params['Ct']['value']:.4g} N·s²/rad²",
            )
        else:
            table = read_table(args.table, DRAG_COLUMNS)
            result = fit_drag(table)
            draw = lambda path: draw_line(  # noqa: E731
                path,
                table["speed_m_s"].to_numpy(),
                table["drag_n"].to_numpy(),
                result.simulated[0],
                "speed (m/s)",
                "drag (N)",
                f"Cd = {result.params['Cd']['value']:.4g} kg/m",
            )
    except FitError as exc:
        print(f"bioswim: fit failed: {exc}", file=sys.stderr, flush=True)
        return 1
    write_fit(args.out, result, args.table.name, draw, base=args.robot)
    for name, p in result.params.items():
        spread = f" ± {p['stderr']:.3g}" if p["stderr"] is not None and math.isfinite(p["stderr"]) else ""
        print(f"{name} = {p['value']:.6g}{spread}")
    print(
        f"residual rms {result.residual_rms:.4g} over {result.n_samples} samples; wrote {args.out}/fit.json, robot.yaml"
    )
    return 0


def beaver_command(args: argparse.Namespace) -> int:
    """Identify the beaver from the paper's open-loop pitch ranges; fit.json, robot.yaml (conf/robot/beaver.yaml's)."""
    from bioswim.fit.beaver import FIT_PARAMETERS, fit_beaver

    if args.starts < 1:
        raise ConfigError(f"--starts {args.starts}: must be at least 1")
    if args.max_evals is not None and args.max_evals < 1:
        raise ConfigError(f"--max-evals {args.max_evals}: must be at least 1")
    try:
        result = fit_beaver(args.starts, args.max_evals)
    except FitError as exc:
        print(f"bioswim: fit failed: {exc}", file=sys.stderr, flush=True)
        return 1
    keys = {key: key for key in FIT_PARAMETERS}
    source = "the paper's open-loop pitch ranges"
    write_fit(args.out, result, source, lambda path: draw_pitch_ranges(path, result), base=BEAVER_ROBOT, keys=keys)
    for name, p in result.params.items():
        spread = f" ± {p['stderr']:.3g}" if p["stderr"] is not None and math.isfinite(p["stderr"]) else ""
        print(f"{name} = {p['value']:.4g}{spread}{' (at its bound)' if at_a_bound(p) else ''}")
    for gait, seen in result.observed.items():
        (low, high), (paper_low, paper_high) = seen["range_deg"], seen["paper_range_deg"]
        speed = seen["mean_forward_speed_m_s"]
        print(f"{gait}: pitch [{low:.1f}°, {high:.1f}°] (paper [{paper_low:g}°, {paper_high:g}°]), {speed:.3f} m/s")
    print(f"residual rms {result.residual_rms:.3g}; wrote {args.out}/fit.json, robot.yaml, figure.png")
    return 0


def at_a_bound(fitted: dict) -> bool:
    """A fitted value within 0.1% of its bounds' span from one of them: the data pushed it there."""
    low, high = fitted["min"], fitted["max"]
    return min(fitted["value"] - low, high - fitted["value"]) < 1e-3 * (high - low)


def parse_params(text: str) -> dict[str, float]:
    """--params 'lambda=0.5,Omega=6': the paper's values with these replaced."""
    values = dict(PAPER_VALUES)
    for item in filter(None, (part.strip() for part in text.split(","))):
        name, _, value = item.partition("=")
        if name not in values:
            raise ConfigError(f"--params {name}: unknown parameter; allowed: {', '.join(values)}")
        try:
            values[name] = float(value)
        except ValueError:
            raise ConfigError(f"--params {name}={value!r}: expected a number") from None
        if not math.isfinite(values[name]) or values[name] <= 0:
            raise ConfigError(f"--params {name}={value}: must be a positive number")
    return values


def synthesize_command(args: argparse.Namespace) -> int:
    """Write traces.csv, thrust.csv and drag.csv from the given parameters."""
    values = parse_params(args.params)
    if not 0 <= args.seed < SEED_LIMIT:
        raise ConfigError(f"--seed {args.seed}: expected an integer from 0 to 2**32 - 1 (numpy's seeds)")
    if not (math.isfinite(args.noise_deg) and args.noise_deg >= 0):
        raise ConfigError(f"--noise-deg {args.noise_deg:g}: must be a finite number ≥ 0")
    rng = np.random.default_rng(args.seed)
    fin = synthesize_fin(values, rng, noise_deg=args.noise_deg)
    thrust = synthesize_thrust(fin, values["Ct"], rng)
    drag = synthesize_drag(values["Cd"], rng)
    args.out.mkdir(parents=True, exist_ok=True)
    for name, table in (("traces", fin), ("thrust", thrust), ("drag", drag)):
        write_atomic(args.out / f"{name}.csv", table.to_csv(index=False))
    print(f"wrote {args.out}/traces.csv ({fin['run'].nunique()} runs), thrust.csv, drag.csv")
    return 0
