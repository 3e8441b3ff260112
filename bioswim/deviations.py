"""The deviations register: config values that depart from the paper or that the paper does not give.

A value of a robot, task or algo entry carries its tag in its YAML comment, after a semicolon or first:

    integrator: exact  # changed from the paper (backward Euler): servo and fin integrated exactly
    cabin_radius_m: 0.06  # the cabin cylinder's radius; chosen: its length follows from buoyancy_ratio
    lambda_gain: 0.46  # λ of eq. 3 (paper, Fig. 2; fitted: lmfit on the fin traces)

The tags are `changed from the paper` (the paper gives another value), `fitted` (fitted to the paper's
observations) and `chosen` (the paper gives none); the comment, with the words after the tag, is the reason.
A study (or its command line) may set a tagged key otherwise: the register then shows what the study's runs
used, tagged `set for this study`, with the config's value and reason beside it (`as_run`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from bioswim.config import CONF_DIR, flat_items
from bioswim.files import read_text, read_yaml

TAGS = ("changed from the paper", "fitted", "chosen")  # in the order the report lists them
SET_FOR_STUDY = "set for this study"  # a tagged key the study's runs set to other values (listed last)
# what every robot and task value's comment names as its source: these tags, the paper, or physics
SOURCE_PATTERN = re.compile(r"\b(paper|chosen|fitted|physics)\b")
TAG_PATTERN = re.compile(r"(?:^|[;(]\s*)(changed from the paper|fitted|chosen)\b")
LINE_PATTERN = re.compile(r"^(?P<indent> *)(?P<key>[A-Za-z_][A-Za-z0-9_]*):(?P<value>[^#]*?)\s*(?:#\s*(?P<note>.*))?$")
GROUPS = ("robot", "task", "algo")


@dataclass(frozen=True)
class Deviation:
    """One tagged config value: where it is, its value, its tag and the comment that gives the reason."""

    config: str  # e.g. robot/beaver.yaml
    key: str  # dotted within the entry, e.g. gait.frequency_hz
    value: str
    tag: str
    reason: str


def entry_values(path: Path) -> list[tuple[str, str, str]]:
    """(dotted key, value as written, comment) for every scalar value of a config entry file."""
    found, parents = [], []  # parents: (indent, key) of the mappings the current line is inside
    for line in read_text(path).splitlines():
        match = LINE_PATTERN.match(line)
        if not match:
            continue
        indent = len(match["indent"])
        parents = [(i, k) for i, k in parents if i < indent]
        value = match["value"].strip()
        if not value:  # a mapping opens
            parents.append((indent, match["key"]))
            continue
        if match["key"] != "_target_" and parents[:1] != [(0, "defaults")]:
            found.append((".".join([*(k for _, k in parents), match["key"]]), value, (match["note"] or "").strip()))
    return found


def tag_of(note: str) -> tuple[str, str] | None:
    """(tag, reason: the whole comment) of a value's comment, or None when it carries no tag."""
    match = TAG_PATTERN.search(note)
    if match is None:
        return None
    return match[1], note


def entry_files(group: str, name: str, conf_dir: Path = CONF_DIR) -> list[Path]:
    """An entry's file and the files of the entries it builds on (its `defaults:` list), base first."""
    path = conf_dir / group / f"{name}.yaml"
    if not path.is_file():
        return []
    data = read_yaml(path) or {}
    bases = [d for d in data.get("defaults", []) if isinstance(d, str) and d != "_self_"]
    return [*(f for base in bases for f in entry_files(group, base, conf_dir)), path]


def chain_deviations(group: str, name: str, conf_dir: Path = CONF_DIR) -> list[Deviation]:
    """The tagged values of an entry and its bases: a key a later file of the chain writes is that file's."""
    found: dict[str, Deviation | None] = {}
    for path in entry_files(group, name, conf_dir):
        for key, value, note in entry_values(path):
            tagged = tag_of(note)
            found[key] = Deviation(f"{group}/{path.name}", key, value, *tagged) if tagged else None
    return [deviation for deviation in found.values() if deviation is not None]


def study_deviations(spec, conf_dir: Path = CONF_DIR) -> list[Deviation]:
    """Every tagged value of the robot, task and algo entries a study uses (its own and those it sweeps)."""
    seen, deviations = set(), []
    for group in GROUPS:
        names = [getattr(spec, group), *(str(v) for v in spec.sweep.get(group, []))]
        for deviation in (d for name in names for d in chain_deviations(group, name, conf_dir)):
            if (deviation.config, deviation.key) not in seen:
                deviations.append(deviation)
                seen.add((deviation.config, deviation.key))
    return sorted(deviations, key=lambda d: (TAGS.index(d.tag), d.config, d.key))


def written_equals(written: str, value: Any) -> bool:
    """Whether a value as written in YAML is the value a run's config holds (numbers compared as numbers)."""
    if yaml.safe_load(written) == value:
        return True
    try:
        return float(written) == float(value)
    except (TypeError, ValueError):
        return False


def as_run(deviations: list[Deviation], run_configs: list[dict]) -> list[Deviation]:
    """The register as the runs used it: a value they all left as written stays; one they set otherwise is shown."""
    used: dict[str, list] = {}
    for config in run_configs:
        for key, value in flat_items(config).items():
            if value not in used.setdefault(key, []):
                used[key].append(value)
    kept, changed = [], []
    for deviation in deviations:
        values = used.get(f"{deviation.config.split('/')[0]}.{deviation.key}")
        if not values or (len(values) == 1 and written_equals(deviation.value, values[0])):
            kept.append(deviation)
            continue
        shown = ", ".join(str(value) for value in values)
        reason = f"the config's {deviation.value} ({deviation.tag}): {deviation.reason}"
        changed.append(Deviation(deviation.config, deviation.key, shown, SET_FOR_STUDY, reason))
    return kept + changed
