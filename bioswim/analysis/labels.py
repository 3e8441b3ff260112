"""How figures name a swept key and its value: the paper's symbol with its unit (Φ = 20°, f = 1.4 Hz, z_d (m))."""

from __future__ import annotations

from typing import Any

# key (a summary column) → (symbol, unit): a value reads `symbol = value unit`, an axis `symbol (unit)`
SYMBOLS: dict[str, tuple[str, str]] = {
    "amplitude_deg": ("Φ", "°"),
    "frequency_hz": ("f", "Hz"),
    "tail_stiffness_nm_per_rad": ("k", "N·m/rad"),
    "train_roughness_h": ("trained on", "H"),
    "eval_roughness_h": ("walked on", "H"),
    "t": ("t", "s"),
    "t_s": ("t", "s"),
    "z": ("z", "m"),
    "z_d": ("z_d", "m"),
    "distance_m": ("distance", "m"),
    "env_steps": ("env steps", ""),
    "eval_return": ("evaluation return", ""),
    "tau_star": ("τ*", "s"),  # the µBot's learned CPG vector (seed 003, Table 1): time constant, weights, inputs
    **{f"omega{i + 1}{i}_star": (f"ω{i + 1}{i}*", "") for i in range(1, 9)},
    **{f"u{i}_star": (f"u{i}*", "") for i in range(1, 10)},
}


def value_label(key: str, value: Any) -> str:
    """`Φ = 20°`, `f = 1.4 Hz`, `tail = inclined`: a key's value as a legend or a title shows it."""
    symbol, unit = SYMBOLS.get(key, (key.replace("_", " "), ""))
    shown = f"{value:g}" if isinstance(value, float | int) and not isinstance(value, bool) else str(value)
    if unit in ("°", "H"):
        return f"{symbol} = {shown}{unit}" if unit == "°" else f"{symbol} {shown}{unit}"
    return f"{symbol} = {shown} {unit}".rstrip()


def values_label(keys: list[str], values: Any) -> str:
    """The labels of a group's values, joined: `Φ = 20°, sine`."""
    values = values if isinstance(values, tuple) else (values,)
    return ", ".join(value_label(key, value) for key, value in zip(keys, values, strict=True))


def axis_label(key: str) -> str:
    """`f (Hz)`, `z_d (m)`: a key as an axis or a legend title names it."""
    symbol, unit = SYMBOLS.get(key, (key.replace("_", " "), ""))
    return f"{symbol} ({unit})" if unit else symbol
