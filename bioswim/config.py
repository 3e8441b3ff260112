"""Typed validation of a run's composed config, before anything is built or written.

Each component config (robot, task, algo, evaluate) names its class with `_target_`; the class's keyword
signature, with pydantic `Field` constraints in its annotations, is the schema of names, types and ranges. Every
key is required: values live once, in conf/ (bioswim/entries.py builds from there). `build_component` then
calls the class with the validated values, as Hydra's `instantiate(..., _convert_="all")` would, without the
config merges that cost it about 10 ms a run.
"""

from __future__ import annotations

import functools
import importlib
import inspect
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException
from pydantic import BaseModel, ConfigDict, ValidationError, create_model

from bioswim.errors import ConfigError
from bioswim.quantities import SEED_LIMIT

COMPONENTS = ("robot", "task", "algo", "evaluate")
OPTIONAL = {"evaluate"}  # a component a run may go without (conf/evaluate/none.yaml: no reference)
# constructor arguments that bioswim passes itself rather than reading from the config
INJECTED = {"robot"}

PACKAGE_ROOT = Path(__file__).resolve().parent.parent
CONF_DIR = PACKAGE_ROOT / "conf"
STUDIES_DIR = PACKAGE_ROOT / "studies"


def check_config_dirs(config_dirs: list[Path], given_by: str = "--config-dir") -> list[Path]:
    """The config folders, each an existing folder (a ConfigError naming the flag or key that gave it, if not)."""
    for folder in config_dirs:
        if not Path(folder).is_dir():
            what = "a file, not a folder" if Path(folder).exists() else "no such folder"
            raise ConfigError(f"{given_by}={folder}: {what} (give a folder with conf groups or studies/)")
    return list(config_dirs)


def import_target(path: str) -> Any:
    """The object named by a dotted `_target_` path."""
    module_name, _, attribute = path.rpartition(".")
    try:
        return getattr(importlib.import_module(module_name), attribute)
    except (ImportError, AttributeError, ValueError) as exc:
        raise ConfigError(f"_target_={path!r} cannot be imported: {exc}") from None


@functools.cache
def schema_of(target: str) -> type[BaseModel]:
    """A pydantic model of the keyword arguments of the class (or function) named by target."""
    obj = import_target(target)
    try:
        signature = inspect.signature(obj, eval_str=True)
    except (TypeError, ValueError):
        raise ConfigError(f"_target_={target!r} is not a class or function that takes a config") from None
    fields: dict[str, Any] = {}
    for name, parameter in signature.parameters.items():
        if name in INJECTED or parameter.kind in (parameter.VAR_POSITIONAL, parameter.VAR_KEYWORD):
            continue
        annotation = Any if parameter.annotation is inspect.Parameter.empty else parameter.annotation
        default = ... if parameter.default is inspect.Parameter.empty else parameter.default
        fields[name] = (annotation, default)
    config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, arbitrary_types_allowed=True)
    return create_model(f"{obj.__name__}Config", __config__=config, **fields)


def allowed_keys(target: str) -> list[str]:
    """The config keys a component accepts."""
    return list(schema_of(target).model_fields)


def validate_component(section: str, node: Any) -> dict[str, Any]:
    """Validate one component node against its class's schema; return its validated parameters."""
    if not isinstance(node, dict) or "_target_" not in node:
        raise ConfigError(f"{section}: must be a mapping with a _target_ naming its class")
    params = {k: v for k, v in node.items() if k != "_target_"}
    target = node["_target_"]
    nested = {k: v for k, v in params.items() if isinstance(v, dict) and "_target_" in v}
    try:
        model = schema_of(target).model_validate(params)
    except ValidationError as exc:
        raise ConfigError(describe_validation_error(section, target, exc)) from None
    # a component given as a value (the beaver task's gait) is validated against its own class, then built
    # by build_component before the component that takes it
    values = model.model_dump()
    for key, child in nested.items():
        values[key] = {"_target_": child["_target_"], **validate_component(f"{section}.{key}", child)}
    return values


def build_component(target: str, params: dict[str, Any], **injected: Any) -> Any:
    """The object of a validated component: nested components built first, then its class called."""
    kwargs = {
        key: build_component(value["_target_"], {k: v for k, v in value.items() if k != "_target_"})
        if isinstance(value, dict) and "_target_" in value
        else value
        for key, value in params.items()
    }
    return import_target(target)(**kwargs, **injected)


def describe_validation_error(section: str, target: str, exc: ValidationError) -> str:
    """One line naming the first offending key, its value and what is allowed."""
    error = exc.errors()[0]
    key = ".".join(str(part) for part in (section, *error["loc"]))
    if error["type"] == "extra_forbidden":
        return f"unknown key {key}; allowed keys: {', '.join(allowed_keys(target))}"
    if error["type"] == "missing":
        name = target.rpartition(".")[2]
        return f"{key} is missing: an entry gives every key of {name} (conf/ holds each value once)"
    message = error["msg"]
    if error["type"] in ("float_parsing", "int_parsing", "float_type", "int_type"):
        message = "expected a number"
    elif error["type"] == "finite_number":
        message = "expected a finite number"
    return f"{key}={error['input']!r}: {message}"


def resolved_config(cfg: DictConfig) -> dict[str, Any]:
    """A composed run config as plain containers, every `${...}` resolved (what a run's config hash is of)."""
    try:
        container = OmegaConf.to_container(cfg, resolve=True)
    except OmegaConfBaseException as exc:
        key = getattr(exc, "full_key", None) or "config"
        raise ConfigError(f"{key}: {str(exc).splitlines()[0]}") from None
    assert isinstance(container, dict)
    return container


def validate_run_config(cfg: DictConfig) -> dict[str, dict[str, Any]]:
    """Validate a composed run config: each component, the seed, and the checks across components."""
    return validate_resolved(resolved_config(cfg))


def validate_resolved(container: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """`validate_run_config` on a config already resolved (`resolved_config`), which it leaves as it is."""
    seed = container.get("seed")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < SEED_LIMIT:
        raise ConfigError(f"seed={seed!r}: expected an integer from 0 to 2**32 - 1 (numpy's seeds)")
    params = {}
    for section in COMPONENTS:
        node = container.get(section)
        params[section] = None if section in OPTIONAL and not node else validate_component(section, node)
    for section in (s for s in COMPONENTS if params[s] is not None):
        check = getattr(import_target(container[section]["_target_"]), "check_config", None)
        if check is not None:
            try:
                check(params[section], params["robot"])
            except KeyError as exc:  # the check needs a robot parameter this robot has not: they do not fit
                raise ConfigError(
                    f"{section} {container[section]['_target_']} does not fit robot {container['robot']['_target_']}"
                    f" (it has no {exc.args[0]}); choose a robot this {section} is for"
                ) from None
    return params


def flat_items(config: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested config as {dotted.key: value}."""
    items: dict[str, Any] = {}
    for key, value in config.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            items.update(flat_items(value, f"{name}."))
        else:
            items[name] = value
    return items
