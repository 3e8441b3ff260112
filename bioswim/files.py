"""Every file bioswim reads, read as UTF-8 YAML, JSON or CSV in one place: a bad file is one line, not a traceback.

A file that is not UTF-8, not readable (a folder, no permission), or malformed raises `ConfigError` naming the
file and what is wrong with it, which the CLI prints as `bioswim: error: ...` with exit code 2.
"""

from __future__ import annotations

import io
import json
from pathlib import Path
from typing import Any

import yaml

from bioswim.errors import ConfigError


def read_text(path: Path | str, label: str = "") -> str:
    """The file's text, decoded as UTF-8; an error names the file after `label` (the option or key that gave it)."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{label}{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    except OSError as exc:
        raise ConfigError(f"{label}{path}: cannot be read: {exc.strerror or exc}") from None


def read_yaml(path: Path | str, label: str = "") -> Any:
    """The file's YAML document (PyYAML's safe loader); errors name the file after `label`."""
    text = read_text(path, label)
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{label}{path}: malformed YAML{where}: {problem}") from None


def read_omegaconf(path: Path | str):
    """The file as an OmegaConf config (its YAML read as Hydra reads it: `1e-3` is a number, `${...}` kept)."""
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    text = read_text(path)
    try:
        return OmegaConf.create(text) if text.strip() else OmegaConf.create({})
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: malformed YAML: {str(exc).splitlines()[0]}") from None
    except OmegaConfBaseException as exc:  # a list or a scalar at the top, a bad interpolation
        raise ConfigError(f"{path}: not a config: {str(exc).splitlines()[0]}") from None


def read_json(path: Path | str) -> Any:
    """The file's JSON document."""
    text = read_text(path)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ConfigError(f"{path}: malformed JSON at line {exc.lineno}: {exc.msg}") from None


def read_csv(path: Path | str, empty: str = "the file is empty", **options: Any):
    """The file as a pandas DataFrame (UTF-8); a file with nothing in it is refused with `empty`."""
    import pandas as pd

    text = read_text(path)
    if not text.strip():
        raise ConfigError(f"{path}: {empty}")
    try:
        return pd.read_csv(io.StringIO(text), **options)
    except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise ConfigError(f"{path}: malformed CSV: {str(exc).splitlines()[0]}") from None
