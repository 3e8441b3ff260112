"""Every numeric config key has a range (a lower and an upper bound), and a value beyond it is exit 2, one line."""

import types
import typing

import annotated_types
import pytest
from omegaconf import OmegaConf

from bioswim.cli import main
from bioswim.config import CONF_DIR, schema_of, validate_component
from bioswim.entries import entry, resolved
from bioswim.errors import ConfigError

GROUPS = ("robot", "task", "algo", "evaluate")
LOWER = (annotated_types.Ge, annotated_types.Gt)
UPPER = (annotated_types.Le, annotated_types.Lt)


def conf_targets() -> list[str]:
    """Every class a conf entry names, nested components (a task's gait) included."""
    found = set()

    def collect(node):
        if isinstance(node, dict):
            if isinstance(node.get("_target_"), str) and node["_target_"].startswith("bioswim."):
                found.add(node["_target_"])
            for value in node.values():
                collect(value)

    for group in GROUPS:
        for path in sorted((CONF_DIR / group).glob("*.yaml")):
            collect(OmegaConf.to_container(OmegaConf.load(path)))
    return sorted(found)


def numbers_in(annotation, metadata=()) -> list[tuple[type, list]]:
    """Each number type inside an annotation (through lists, unions, Annotated) with the constraints on it."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        base, *extra = typing.get_args(annotation)
        constraints = [m for item in extra for m in getattr(item, "metadata", [item])]
        return numbers_in(base, [*metadata, *constraints])
    if origin in (list, tuple, typing.Union, types.UnionType):
        return [found for arg in typing.get_args(annotation) for found in numbers_in(arg)]
    if annotation in (int, float):
        return [(annotation, list(metadata))]
    return []


def unbounded_keys(target: str) -> list[str]:
    """The target's numeric keys without a lower or an upper bound."""
    missing = []
    for name, field in schema_of(target).model_fields.items():
        annotation = typing.Annotated[field.annotation, *field.metadata] if field.metadata else field.annotation
        for _, constraints in numbers_in(annotation):
            if not (any(isinstance(c, LOWER) for c in constraints) and any(isinstance(c, UPPER) for c in constraints)):
                missing.append(name)
    return sorted(set(missing))


@pytest.mark.parametrize("target", conf_targets())
def test_every_numeric_key_has_a_range(target):
    assert unbounded_keys(target) == []


ENTRIES = [(group, path.stem) for group in GROUPS for path in sorted((CONF_DIR / group).glob("*.yaml"))]
CONTEXT = {"robot": entry("robot", "beaver"), "profile": entry("profile", "smoke")}  # for ${robot.*}, ${profile.*}


def beyond(kind: type, constraints: list) -> int | float | None:
    """A value just past the upper bound among the constraints (None without one)."""
    for constraint in constraints:
        if isinstance(constraint, annotated_types.Lt):
            return constraint.lt
        if isinstance(constraint, annotated_types.Le):
            bound = constraint.le
            return bound + 1 if kind is int else (bound * 1.01 if bound > 0 else bound + 1.0)
    return None


@pytest.mark.parametrize(("group", "name"), ENTRIES, ids=[f"{g}/{n}" for g, n in ENTRIES])
def test_a_value_past_a_keys_upper_bound_is_refused_naming_the_key(group, name):
    node = resolved(group, name, CONTEXT)
    if node.get("algorithm") == "???" or "_target_" not in node:
        pytest.skip("an abstract base entry, or none (evaluate/none)")
    validate_component(group, node)  # the entry itself lies inside every range
    for key, field in schema_of(node["_target_"]).model_fields.items():
        for kind, constraints in numbers_in(field.annotation, field.metadata):
            value = beyond(kind, constraints)
            if value is None or isinstance(node.get(key), list | dict):
                continue  # a list's items are held by the bounds test above
            with pytest.raises(ConfigError, match=f"^{group}.{key}=.*less than"):
                validate_component(group, {**node, key: value})


@pytest.mark.parametrize(
    ("override", "named"),
    [
        ("robot.mass_kg=1e300", "robot.mass_kg=1e+300: Input should be less than or equal to 1000"),
        ("robot.fin_natural_frequency_rad_s=1e300", "robot.fin_natural_frequency_rad_s=1e+300: Input should be less"),
        ("task.control_dt_s=7200", "task.control_dt_s=7200: Input should be less than or equal to 3600"),
    ],
)
def test_a_slip_of_the_exponent_is_exit_2_at_plan_time_and_writes_nothing(tmp_path, capsys, override, named):
    """Issue 23: physical values without upper bounds became failed or meaningless runs."""
    folder = tmp_path / "study"
    assert main(["run", "study=fish_speed", "profile=smoke", override, f"hydra.sweep.dir={folder}"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("bioswim: error: ") and named in err and "\n" not in err
    assert not folder.exists()
