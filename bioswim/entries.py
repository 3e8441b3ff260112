"""Robots, tasks, algos and references built from their conf entries: conf/ is the one home of every number.

An entry is `conf/<group>/<name>.yaml` with the entries of its `defaults:` list (of the same group) merged
under it. A task's `${robot.*}` resolves against its robot's entry, an algo's `${profile.*}` against a
profile's. The constructors take required arguments, so the tests, the Gymnasium entry points, the benchmarks
and the fits build from the same files as the studies, validated the same way.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from bioswim.config import CONF_DIR, build_component, validate_component
from bioswim.errors import ConfigError
from bioswim.files import read_omegaconf


def entry(group: str, name: str, conf_dir: Path = CONF_DIR) -> DictConfig:
    """The entry conf/<group>/<name>.yaml composed with its `defaults:` list, its interpolations unresolved."""
    path = conf_dir / group / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in (conf_dir / group).glob("*.yaml"))
        raise ConfigError(f"{group}={name!r}: no such entry; choose one of {', '.join(known)}")
    own = read_omegaconf(path)
    assert isinstance(own, DictConfig)
    defaults = list(own.pop("defaults", None) or ["_self_"])
    parts = [own if base == "_self_" else entry(group, str(base), conf_dir) for base in defaults]
    if "_self_" not in defaults:
        parts.append(own)
    merged = OmegaConf.merge(*parts)
    assert isinstance(merged, DictConfig)
    return merged


def merged_overrides(values: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    """The values with overrides applied: a mapping given for a mapping merges into it, anything else replaces."""
    out = dict(values)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged_overrides(out[key], value)
        else:
            out[key] = value
    return out


def resolved(group: str, name: str, context: dict[str, Any] | None = None) -> dict[str, Any]:
    """An entry as a run composes it, its `${...}` resolved against the configs in context."""
    root = OmegaConf.create({**(context or {}), group: entry(group, name)})
    node = OmegaConf.to_container(root, resolve=True)[group]
    assert isinstance(node, dict)
    return node


def robot_context(robot_entry: str | None) -> dict[str, Any]:
    """The context a task's `${robot.*}` resolve against: the robot's entry (none without one)."""
    return {"robot": entry("robot", robot_entry)} if robot_entry else {}


def entry_values(group: str, name: str, context: dict[str, Any] | None = None, **overrides: Any) -> dict[str, Any]:
    """An entry's validated values with overrides; context holds the configs its `${...}` resolve against."""
    node = resolved(group, name, context)
    return {"_target_": node["_target_"], **validate_component(group, merged_overrides(node, overrides))}


def build(values: dict[str, Any], **injected: Any) -> Any:
    """The object of validated values (as entry_values gives them), with the objects bioswim injects."""
    return build_component(values["_target_"], {k: v for k, v in values.items() if k != "_target_"}, **injected)


def make_robot(name: str, **overrides: Any) -> Any:
    """The robot of conf/robot/<name>.yaml, with overrides."""
    return build(entry_values("robot", name, **overrides))


def make_task(name: str, robot: Any, robot_entry: str | None = None, **overrides: Any) -> Any:
    """The task of conf/task/<name>.yaml on a robot (an entry's name, or a robot object and its entry's name)."""
    robot_entry = robot if isinstance(robot, str) else robot_entry
    robot_object = make_robot(robot) if isinstance(robot, str) else robot
    return build(entry_values("task", name, robot_context(robot_entry), **overrides), robot=robot_object)


def make_algo(name: str, profile: str = "smoke", **overrides: Any) -> Any:
    """The algorithm of conf/algo/<name>.yaml under a profile (conf/profile/; smoke: no progress bars)."""
    return build(entry_values("algo", name, {"profile": entry("profile", profile)}, **overrides))


def make_reference(name: str, **overrides: Any) -> Any:
    """The reference of conf/evaluate/<name>.yaml, with overrides."""
    return build(entry_values("evaluate", name, **overrides))


def make_part(group: str, name: str, key: str, robot_entry: str | None = None, **overrides: Any) -> Any:
    """The component an entry gives as its `key` (the beaver task's gait), with overrides of its own keys."""
    return build(entry_values(group, name, robot_context(robot_entry), **{key: overrides})[key])
