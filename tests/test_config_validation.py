"""Properties of the typed config validation (bioswim.config); the study files' are in test_study_spec_validation.py."""

from __future__ import annotations

import inspect
from typing import Any

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from omegaconf import DictConfig, OmegaConf

from bioswim.config import (
    CONF_DIR,
    INJECTED,
    allowed_keys,
    build_component,
    import_target,
    schema_of,
    validate_component,
    validate_run_config,
)
from bioswim.errors import ConfigError
from bioswim.quantities import (
    ANGLE_SPAN_MAX_DEG,
    ANGULAR_SPEED_MAX_RAD_S,
    DURATION_MAX_S,
    MASS_MAX_KG,
    RADIAN_SPAN_MAX,
    SPEED_MAX_M_S,
)

SETTINGS = settings(max_examples=50, deadline=None)

CONF_FILES = {"robot": "robot/fish_ode.yaml", "task": "task/swim_speed.yaml", "algo": "algo/waveform.yaml"}
CONF = {section: OmegaConf.to_container(OmegaConf.load(CONF_DIR / path)) for section, path in CONF_FILES.items()}
TARGETS = {section: node["_target_"] for section, node in CONF.items()}
WAVEFORMS = ("square", "sine", "triangle")


# text on one line: no control characters or line/paragraph separators (a key never spans lines)
one_line_text = st.text(alphabet=st.characters(blacklist_categories=("Cc", "Cs", "Zl", "Zp")), min_size=1)


def positive(upper: float = 1e6) -> st.SearchStrategy[float]:
    """Finite floats in (0, upper]."""
    return st.floats(min_value=0, max_value=upper, exclude_min=True, allow_nan=False)


def at_least(lower: float, upper: float = 1e6) -> st.SearchStrategy[float]:
    """Finite floats in [lower, upper]."""
    return st.floats(min_value=lower, max_value=upper, allow_nan=False)


# a valid value for every key of every component, by the ranges their classes declare (checked below)
VALID: dict[str, dict[str, st.SearchStrategy[Any]]] = {
    "robot": {
        "fin_gain": positive(),
        "servo_speed_rad_s": positive(ANGULAR_SPEED_MAX_RAD_S),
        "servo_smoothing_rad": at_least(0.01, RADIAN_SPAN_MAX),
        "fin_natural_frequency_rad_s": positive(ANGULAR_SPEED_MAX_RAD_S),
        "fin_damping": positive(),
        "thrust_coefficient": at_least(0),
        "drag_coefficient": positive(),
        "mass_kg": positive(MASS_MAX_KG),
        "flow_speed_m_s": at_least(0, SPEED_MAX_M_S),
        "command_limit_deg": positive(90),
        "timestep_s": positive(0.1),
        "integrator": st.sampled_from(["exact", "backward_euler", "semi_implicit_euler"]),
        "speed_bound_m_s": positive(SPEED_MAX_M_S),
    },
    "task": {
        "amplitude_deg": positive(ANGLE_SPAN_MAX_DEG),
        "control_dt_s": positive(DURATION_MAX_S),
        "episode_s": positive(3600),  # at most an hour
        "transient_s": at_least(0, DURATION_MAX_S),
        "reward_window_s": positive(DURATION_MAX_S),
        "record_interval_s": positive(DURATION_MAX_S),
        "action": st.sampled_from(["continuous", "discrete"]),
        "observation": st.sampled_from(["state", "pixels"]),
        "pixels": st.integers(16, 512),
    },
    "algo": {
        "waveform": st.sampled_from(WAVEFORMS),
        "frequency_hz": positive(100),
        "phase_deg": st.floats(min_value=-360, max_value=360),
    },
}
FLOAT_KEYS = [
    (section, key)
    for section, target in TARGETS.items()
    for key, field in schema_of(target).model_fields.items()
    if field.annotation is float
]


def base_config() -> DictConfig:
    """A run's config as composed from conf/ with the default groups and seed 0."""
    return OmegaConf.create({"study": None, "seed": 0, **CONF})


def node(section: str, **params: Any) -> dict[str, Any]:
    """A component node: its conf entry's values (the _target_ and every key) with the given parameters."""
    return {**CONF[section], **params}


def rejected(section: str, **params: Any) -> str:
    """The message of the ConfigError that validate_component raises for these parameters."""
    with pytest.raises(ConfigError) as info:
        validate_component(section, node(section, **params))
    message = str(info.value)
    assert "\n" not in message
    return message


def parses_as_number(text: str) -> bool:
    """True when Python reads the text as a float."""
    try:
        float(text)
    except ValueError:
        return False
    return True


# schema_of


@pytest.mark.parametrize("section", list(TARGETS))
def test_schema_is_the_class_signature_with_every_key_required(section: str) -> None:
    target = TARGETS[section]
    signature = inspect.signature(import_target(target))
    expected = [name for name in signature.parameters if name not in INJECTED]
    fields = schema_of(target).model_fields
    assert all(field.is_required() for field in fields.values())  # conf/ is the one home of every value
    assert allowed_keys(target) == expected
    assert schema_of(target) is schema_of(target)


@pytest.mark.parametrize("section", list(TARGETS))
def test_conf_files_name_every_key_and_validate(section: str) -> None:
    params = {k: v for k, v in CONF[section].items() if k != "_target_"}
    assert sorted(params) == sorted(allowed_keys(TARGETS[section]))
    assert sorted(VALID[section]) == sorted(allowed_keys(TARGETS[section]))
    assert validate_component(section, CONF[section]) == params


@pytest.mark.parametrize("section", list(TARGETS))
def test_a_missing_key_is_named_in_one_line(section: str) -> None:
    key = allowed_keys(TARGETS[section])[-1]
    partial = {k: v for k, v in CONF[section].items() if k != key}
    with pytest.raises(ConfigError) as info:
        validate_component(section, partial)
    assert str(info.value).startswith(f"{section}.{key} is missing:")
    assert "\n" not in str(info.value)


# validate_component


@SETTINGS
@given(st.data())
def test_valid_params_round_trip(data: st.DataObject) -> None:
    section = data.draw(st.sampled_from(list(TARGETS)))
    keys = data.draw(st.lists(st.sampled_from(list(VALID[section])), unique=True))
    given_params = {key: data.draw(VALID[section][key], label=key) for key in keys}
    params = validate_component(section, node(section, **given_params))
    assert params == {k: v for k, v in node(section, **given_params).items() if k != "_target_"}


@SETTINGS
@given(positive(100) | st.integers(min_value=1, max_value=100))
def test_any_frequency_in_range_is_accepted(frequency: float) -> None:
    assert validate_component("algo", node("algo", frequency_hz=frequency))["frequency_hz"] == frequency


@SETTINGS
@given(st.floats(max_value=0, allow_nan=False, allow_infinity=False) | st.integers(max_value=0))
def test_any_frequency_at_most_zero_is_rejected(frequency: float) -> None:
    message = rejected("algo", frequency_hz=frequency)
    assert message.startswith("algo.frequency_hz=")
    assert "greater than 0" in message


@SETTINGS
@given(st.floats(min_value=100, exclude_min=True, allow_infinity=False) | st.integers(min_value=101))
def test_any_frequency_above_100_is_rejected(frequency: float) -> None:
    message = rejected("algo", frequency_hz=frequency)
    assert message.startswith("algo.frequency_hz=")
    assert "less than or equal to 100" in message


@pytest.mark.parametrize("value", [float("inf"), float("-inf"), float("nan")])
def test_a_non_finite_number_is_rejected(value: float) -> None:
    assert "expected a finite number" in rejected("algo", frequency_hz=value)


@SETTINGS
@given(st.sampled_from(FLOAT_KEYS), st.text().filter(lambda text: not parses_as_number(text)))
def test_text_that_is_no_number_is_rejected_for_a_float_key(section_key: tuple[str, str], text: str) -> None:
    section, key = section_key
    message = rejected(section, **{key: text})
    assert message.startswith(f"{section}.{key}=")
    assert "expected a number" in message


@SETTINGS
@given(st.sampled_from(list(TARGETS)), one_line_text, st.integers())
def test_any_key_outside_the_schema_is_rejected(section: str, key: str, value: int) -> None:
    assume(key not in allowed_keys(TARGETS[section]) and key != "_target_")
    message = rejected(section, **{key: value})
    assert message.startswith(f"unknown key {section}.{key}; allowed keys: ")
    assert message.endswith(", ".join(allowed_keys(TARGETS[section])))


@pytest.mark.parametrize("shape", WAVEFORMS)
def test_each_waveform_is_accepted(shape: str) -> None:
    assert validate_component("algo", node("algo", waveform=shape))["waveform"] == shape


@SETTINGS
@given(st.text() | st.integers() | st.floats() | st.booleans() | st.none())
def test_anything_else_is_rejected_as_a_waveform(shape: Any) -> None:
    assume(shape not in WAVEFORMS)
    message = rejected("algo", waveform=shape)
    assert message.startswith("algo.waveform=")
    assert all(repr(name) in message for name in WAVEFORMS)


@pytest.mark.parametrize("bad", [None, 1, "algo", ["_target_"], {"frequency_hz": 1.0}])
def test_a_node_without_target_is_rejected(bad: Any) -> None:
    with pytest.raises(ConfigError, match=r"^algo: must be a mapping with a _target_"):
        validate_component("algo", bad)


# validate_run_config


def test_the_default_config_validates() -> None:
    params = validate_run_config(base_config())
    expected = {section: {k: v for k, v in n.items() if k != "_target_"} for section, n in CONF.items()}
    assert params == {**expected, "evaluate": None}  # conf/evaluate/none.yaml: no reference


@SETTINGS
@given(positive(100))
def test_run_config_accepts_any_frequency_in_range(frequency: float) -> None:
    cfg = base_config()
    cfg.algo.frequency_hz = frequency
    assert validate_run_config(cfg)["algo"]["frequency_hz"] == frequency


@SETTINGS
@given(st.floats(max_value=0, allow_nan=False, allow_infinity=False) | st.integers(max_value=0))
def test_run_config_rejects_any_frequency_at_most_zero(frequency: float) -> None:
    cfg = base_config()
    cfg.algo.frequency_hz = frequency
    with pytest.raises(ConfigError, match=r"^algo\.frequency_hz=.*greater than 0"):
        validate_run_config(cfg)


@SETTINGS
@given(at_least(0.01, 90), st.floats(min_value=0.001, max_value=1))
def test_any_amplitude_within_the_servo_range_is_accepted(limit: float, fraction: float) -> None:
    cfg = base_config()
    cfg.robot.command_limit_deg = limit
    cfg.task.amplitude_deg = min(limit * fraction, limit)
    params = validate_run_config(cfg)
    assert params["task"]["amplitude_deg"] == cfg.task.amplitude_deg
    assert params["robot"]["command_limit_deg"] == limit


@SETTINGS
@given(positive(90), st.data())
def test_any_amplitude_beyond_the_servo_range_is_rejected(limit: float, data: st.DataObject) -> None:
    amplitude = data.draw(
        st.floats(min_value=limit, max_value=ANGLE_SPAN_MAX_DEG, exclude_min=True, allow_nan=False), label="amplitude"
    )
    cfg = base_config()
    cfg.robot.command_limit_deg = limit
    cfg.task.amplitude_deg = amplitude
    with pytest.raises(ConfigError) as info:
        validate_run_config(cfg)
    message = str(info.value)
    assert message.startswith("task.amplitude_deg=")
    assert f"allowed (0, {limit:g}]" in message
    assert "robot.command_limit_deg" in message


@SETTINGS
@given(st.integers(min_value=0, max_value=2**32 - 1))
def test_any_seed_numpy_takes_is_accepted(seed: int) -> None:
    cfg = base_config()
    cfg.seed = seed
    assert validate_run_config(cfg) == validate_run_config(base_config())  # accepted; the components unchanged


@SETTINGS
@given(st.integers(max_value=-1) | st.integers(min_value=2**32) | st.floats() | st.text() | st.booleans() | st.none())
def test_any_other_seed_is_rejected(seed: Any) -> None:
    assume(not isinstance(seed, str) or "${" not in seed)  # an interpolation is not a plain value
    cfg = base_config()
    cfg.seed = seed
    with pytest.raises(ConfigError, match=r"^seed=.*: expected an integer from 0 to 2\*\*32 - 1 \(numpy's seeds\)$"):
        validate_run_config(cfg)


def test_build_component_builds_a_nested_component_first_and_injects_the_rest(hydra_conf) -> None:
    from hydra import compose

    params = validate_run_config(compose("config", overrides=["robot=beaver", "task=pitch_hold_sync", "algo=d3qn"]))
    assert params["task"]["gait"]["_target_"] == "bioswim.control.paddling.PaddlingGait"
    robot = build_component("bioswim.robots.beaver.Beaver", params["robot"])
    task = build_component("bioswim.tasks.pitch_hold.PitchHold", params["task"], robot=robot)
    assert type(task.gait).__name__ == "PaddlingGait" and task.gait.gait == params["task"]["gait"]["gait"]
    assert task.robot is robot
