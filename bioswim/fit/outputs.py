"""What a fit writes: fit.json, a conf/robot entry with the fitted values, and its figure (Fig. 2; Fig. 11)."""

from __future__ import annotations

import json
import math
import re
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from bioswim.config import CONF_DIR
from bioswim.files import read_text
from bioswim.fit.fin import ROBOT_KEYS, FitResult
from bioswim.records import json_safe, write_atomic

BASE_ROBOT = CONF_DIR / "robot" / "fish_ode.yaml"
BEAVER_ROBOT = CONF_DIR / "robot" / "beaver.yaml"


def fit_json(result: FitResult) -> str:
    """fit.json: {"params": {NAME: {value, stderr, min, max}}, "residual_rms", "n_samples"}, SI units."""
    payload = {"params": result.params, "residual_rms": result.residual_rms, "n_samples": result.n_samples}
    if result.observed:
        payload["observed"] = result.observed
    return json.dumps(json_safe(payload), indent=1) + "\n"


def fitted_line(key: str, name: str, fitted: dict, source: str, note: str) -> str:
    """One entry line with its fitted value: the old line's description (when the key is the fitted name)."""
    stderr = fitted["stderr"]
    spread = f" ± {stderr:.3g}" if stderr is not None and math.isfinite(stderr) else ""
    if name != key:
        return f"{key}: {fitted['value']!r}  # {name}{spread}, fitted by `bioswim fit` on {source}"
    description = note.split(";")[0].strip()
    return f"{key}: {fitted['value']:.4g}  # {description}; fitted{spread} by `bioswim fit` on {source}"


def robot_yaml(result: FitResult, source: str, base: Path = BASE_ROBOT, keys: dict[str, str] = ROBOT_KEYS) -> str:
    """The base robot entry with the fitted values in place, each line saying where its value came from.

    `keys` maps each fitted name to its key in the entry.
    """
    header = "# Written by `bioswim fit`"
    lines = [f"{header} from {base.name}: lines that say `fitted` hold fitted values, SI units."]
    for line in read_text(base).splitlines():
        if line.startswith(header):
            continue  # a fitted entry refitted: one header
        match = re.match(r"^(\w+):[^#]*(?:#(.*))?$", line)
        name = next((n for n, k in keys.items() if match and k == match.group(1) and n in result.params), None)
        if name is None:
            lines.append(line)
            continue
        lines.append(fitted_line(keys[name], name, result.params[name], source, match.group(2) or ""))
    return "\n".join(lines) + "\n"


def write_fit(
    out: Path, result: FitResult, source: str, draw, base: Path = BASE_ROBOT, keys: dict[str, str] = ROBOT_KEYS
) -> None:
    """Write fit.json, robot.yaml and figure.png into out, each whole or not at all."""
    text_json, text_yaml = fit_json(result), robot_yaml(result, source, base, keys)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out) as tmp:
        figure = Path(tmp) / "figure.png"
        draw(figure)
        write_atomic(out / "fit.json", text_json)
        write_atomic(out / "robot.yaml", text_yaml)
        figure.replace(out / "figure.png")


def draw_fin(path: Path, traces, result: FitResult) -> None:
    """Measured and simulated fin angle of every trace, a panel each (Fig. 2b)."""
    columns = 6
    rows = math.ceil(len(traces) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(2.6 * columns, 1.9 * rows), squeeze=False, sharey=True)
    for ax, trace, simulated in zip(axes.flat, traces, result.simulated, strict=False):
        ax.plot(trace.t, np.degrees(trace.fin), ".", markersize=1.5, color="0.5", label="measured")
        ax.plot(trace.t, np.degrees(simulated), lw=1, color="C3", label="model")
        ax.set_title(trace.run, fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in axes.flat[len(traces) :]:
        ax.set_visible(False)
    axes[0][0].legend(fontsize=7)
    fig.supxlabel("t (s)", fontsize=9)
    fig.supylabel("fin angle α (deg)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def draw_line(
    path: Path, x: np.ndarray, y: np.ndarray, model: np.ndarray, xlabel: str, ylabel: str, title: str
) -> None:
    """Measured points and the fitted curve (Fig. 2a for thrust)."""
    order = np.argsort(x)
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot(x, y, "o", markersize=4, label="measured")
    ax.plot(x[order], model[order], "-", color="C3", label="fit")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def draw_pitch_ranges(path: Path, result: FitResult) -> None:
    """The fitted beaver's open-loop pitch per test step, beside the range the paper saw (shaded), per gait."""
    fig, axes = plt.subplots(1, len(result.observed), figsize=(9, 3.4), sharey=True, squeeze=False)
    for ax, (gait, seen), pitch in zip(axes[0], result.observed.items(), result.simulated, strict=True):
        low, high = seen["paper_range_deg"]
        ax.axhspan(low, high, color="C0", alpha=0.15, label=f"paper without RL [{low:g}°, {high:g}°]")
        ax.plot(np.arange(1, len(pitch) + 1), pitch, lw=1.2, color="C3", label="fitted model, plain gait")
        ax.set_title(gait, fontsize=9)
        ax.set_xlabel("test step")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("pitch (deg)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
