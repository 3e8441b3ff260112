"""What a fit writes: fit.json, a conf/robot entry with the fitted values, and its figure (Fig. 2)."""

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
from bioswim.fit.fin import ROBOT_KEYS, FitResult
from bioswim.records import json_safe, write_atomic

BASE_ROBOT = CONF_DIR / "robot" / "fish_ode.yaml"


def fit_json(result: FitResult) -> str:
    """fit.json: {"params": {NAME: {value, stderr, min, max}}, "residual_rms", "n_samples"}, SI units."""
    payload = {"params": result.params, "residual_rms": result.residual_rms, "n_samples": result.n_samples}
    return json.dumps(json_safe(payload), indent=1) + "\n"


def robot_yaml(result: FitResult, source: str, base: Path = BASE_ROBOT) -> str:
    """The base robot entry with the fitted values in place, each line saying where its value came from."""
    lines = [f"# Written by `bioswim fit` from {base.name}: lines that say `fitted` hold fitted values, SI units."]
    for line in base.read_text().splitlines():
        match = re.match(r"^(\w+):", line)
        name = next((n for n, k in ROBOT_KEYS.items() if match and k == match.group(1) and n in result.params), None)
        if name is None:
            lines.append(line)
            continue
        fitted = result.params[name]
        stderr = fitted["stderr"]
        spread = f" ± {stderr:.3g}" if stderr is not None and math.isfinite(stderr) else ""
        lines.append(f"{ROBOT_KEYS[name]}: {fitted['value']!r}  # {name}{spread}, fitted by `bioswim fit` on {source}")
    return "\n".join(lines) + "\n"


def write_fit(out: Path, result: FitResult, source: str, draw, base: Path = BASE_ROBOT) -> None:
    """Write fit.json, robot.yaml and figure.png into out, each whole or not at all."""
    out.mkdir(parents=True, exist_ok=True)
    text_json, text_yaml = fit_json(result), robot_yaml(result, source, base)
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
