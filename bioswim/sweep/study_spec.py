"""A study file (`studies/NAME.yaml`): one paper experiment, its sweep, its profiles and its claims."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from bioswim.analysis.statistics import OPERATORS
from bioswim.config import STUDIES_DIR
from bioswim.errors import ConfigError
from bioswim.files import read_yaml
from bioswim.sweep.sweep_size import repeated

Scalar = str | int | float | bool
SMOKE = "smoke"
SMOKE_CAVEAT = "checks that the pipeline runs; verdicts are not a reproduction"
CONFIG_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_]*([./][A-Za-z_][A-Za-z0-9_]*)*")  # algo.total_steps, hydra/launcher


def config_key(key: str) -> str:
    """A key a study sweeps or sets: dotted names (algo.total_steps) or a config group (robot)."""
    if not CONFIG_KEY.fullmatch(key):
        raise ValueError(f"{key!r} is not a config key: give dotted names (algo.total_steps) or a group (robot)")
    return key


ConfigKey = Annotated[str, AfterValidator(config_key)]
HYDRA_WORDS = {"true", "false", "null", "inf", "nan", "+inf", "-inf"}  # words Hydra reads as other types


class Strict(BaseModel):
    """A config model that rejects unknown keys."""

    model_config = ConfigDict(extra="forbid")


class Callable_(Strict):
    """A function named by `_target_` with its keyword arguments."""

    model_config = ConfigDict(extra="allow", populate_by_name=True)
    target: str = Field(alias="_target_")

    def kwargs(self) -> dict[str, Any]:
        """The keyword arguments given beside `_target_`."""
        return dict(self.model_extra or {})


class Tolerance(Strict):
    """How far from the paper's number a check allows, and why."""

    value: Scalar | list[Scalar]
    reason: str


class Claim(Strict):
    """A claim and the check that decides it from the study's summary.

    A paper claim quotes the paper (with its number, where it gives one); bioswim's own is a check the paper
    does not make.
    """

    id: str
    kind: Literal["paper", "bioswim"] = "paper"
    text: str
    paper: str = ""  # the paper's statement, quoted; required for a paper claim
    paper_value: Any = None  # the paper's number(s), where it gives any
    figure: str
    tolerance: Tolerance | None = None
    looser: str | None = None  # why the check stays looser than the paper's statement, where it does
    check: Callable_

    @model_validator(mode="after")
    def _paper_claims_are_quoted(self) -> Claim:
        if self.kind == "paper" and not self.paper.strip():
            raise ValueError(f"claim {self.id}: a paper claim quotes the paper (paper: ...); else kind: bioswim")
        arguments = self.check.kwargs()
        if "op" in arguments and arguments["op"] not in OPERATORS:
            raise ValueError(f"claim {self.id}: check.op {arguments['op']!r}; allowed: {', '.join(OPERATORS)}")
        if "op" in arguments and "threshold" in arguments:
            check_threshold(self.id, arguments["op"], arguments["threshold"])
        return self


def check_threshold(claim_id: str, op: str, threshold: Any) -> None:
    """A check's threshold is one number, or a [low, high] pair for op `within`."""
    numbers = threshold if isinstance(threshold, list) else [threshold]
    if not all(isinstance(x, int | float) and not isinstance(x, bool) for x in numbers):
        raise ValueError(f"claim {claim_id}: check.threshold {threshold!r}: give numbers")
    if op == "within" and not (len(numbers) == 2 and numbers[0] <= numbers[1] and isinstance(threshold, list)):
        raise ValueError(f"claim {claim_id}: check.threshold {threshold!r}: op within takes [low, high], low ≤ high")
    if op != "within" and isinstance(threshold, list):
        raise ValueError(f"claim {claim_id}: check.threshold {threshold!r}: op {op} takes one number")


class Value(Strict):
    """A value the paper only reports (no claim): measured beside the paper's value, with no verdict."""

    id: str
    text: str
    figure: str
    paper: str
    paper_value: Any = None
    measure: Callable_


def figure_file(name: str) -> str:
    """A figure's file: a plain PNG file name, drawn into the study folder's figures/ (an SVG beside it)."""
    if Path(name).name != name or name.startswith(".") or Path(name).suffix != ".png":
        raise ValueError(f"{name!r}: give a plain file name ending in .png (drawn into the study's figures/)")
    return name


class Figure(Strict):
    """A figure of the study: the file it is drawn to, its title, its caption and the plot function that draws it."""

    file: Annotated[str, AfterValidator(figure_file)]
    title: str  # drawn above the figure: what it shows, and the paper's figure it reproduces
    caption: str  # the report's line under it: how it is drawn
    plot: Callable_


def check_sweep(sweep: dict[str, list[Scalar]]) -> dict[str, list[Scalar]]:
    """A sweep names each key with at least one value, and leaves the seeds to `seeds`."""
    for key, values in sweep.items():
        if not values:
            raise ValueError(f"sweep of {key} has no values; give at least one")
        twice = repeated(values)
        if twice is not None:
            raise ValueError(f"sweep of {key} gives {twice!r} twice; give each value once")
    if "seed" in sweep:
        raise ValueError("seeds are given as `seeds: [...]`, not in the sweep")
    return sweep


class Profile(Strict):
    """What a profile changes: sweep keys it replaces, fixed overrides it adds, the seeds it runs."""

    sweep: dict[ConfigKey, list[Scalar]] = {}
    overrides: dict[ConfigKey, Scalar | list[Scalar]] = {}
    seeds: list[int] | None = None
    description: str = ""

    @field_validator("sweep")
    @classmethod
    def _sweep_is_valid(cls, sweep: dict[str, list[Scalar]]) -> dict[str, list[Scalar]]:
        return check_sweep(sweep)


class StudySpec(Strict):
    """One paper experiment: which robot, task, algo and evaluation, what it sweeps, what it claims."""

    name: str
    paper: str
    figure: str
    description: str
    robot: str
    task: str
    algo: str
    evaluate: str = "none"  # what a finished run is measured against (conf/evaluate/)
    runtime: str | None = None  # how long the full profile takes on the README's reference machine
    overrides: dict[ConfigKey, Scalar | list[Scalar]] = {}
    sweep: dict[ConfigKey, list[Scalar]] = {}
    seeds: list[int] = [0]
    # a run that sweeps a batch of its own (open-loop rollouts) writes one row per point to this table, and
    # the summary gets those rows (with the run's swept keys) instead of one row per run
    summary_rows: str | None = None
    # the summary's column for a swept key, where its default (the key's last component) is not the best name
    columns: dict[str, str] = {}
    # why one seed decides this study's claims (every seed gives the same result), where that is so
    deterministic: str | None = None
    profiles: dict[str, Profile] = {}
    claims: list[Claim] = []
    values: list[Value] = []
    figures: list[Figure] = []
    tables: list[Callable_] = []

    @field_validator("sweep")
    @classmethod
    def _sweep_is_valid(cls, sweep: dict[str, list[Scalar]]) -> dict[str, list[Scalar]]:
        return check_sweep(sweep)

    @field_validator("seeds")
    @classmethod
    def _seeds_given(cls, seeds: list[int]) -> list[int]:
        if not seeds or min(seeds) < 0:
            raise ValueError("seeds must list at least one non-negative integer")
        return seeds

    @field_validator("deterministic")
    @classmethod
    def _deterministic_says_why(cls, reason: str | None) -> str | None:
        if reason is not None and len(reason.split()) < 3:
            raise ValueError(f"{reason!r}: say why one seed decides, in a sentence (or leave deterministic out)")
        return reason

    @field_validator("figures")
    @classmethod
    def _figure_files_differ(cls, figures: list[Figure]) -> list[Figure]:
        twice = repeated([figure.file for figure in figures])
        if twice is not None:
            raise ValueError(f"two figures draw to {twice!r}; give each its own file")
        return figures

    def profile_description(self, profile: str) -> str:
        """What a profile is, in one line: `full` is paper scale; `smoke` says that its verdicts are no reproduction."""
        if profile == "full":
            return "paper scale"
        described = self.profiles[profile].description if profile in self.profiles else ""
        if profile == SMOKE:
            return f"{described}; {SMOKE_CAVEAT}" if described else SMOKE_CAVEAT
        return described

    def require_profile(self, profile: str, key: str = "profile") -> None:
        """Refuse (exit 2) a profile this study does not have, naming the key that asked for it and those it has."""
        if profile != "full" and profile not in self.profiles:
            allowed = ", ".join(["full", *self.profiles])
            raise ConfigError(f"{key}={profile}: study {self.name} has no such profile; allowed: {allowed}")

    def resolved(self, profile: str) -> StudySpec:
        """This study as the given profile runs it (the `full` profile is the study itself)."""
        if profile == "full":
            return self
        self.require_profile(profile)
        change = self.profiles[profile]
        return self.model_copy(
            update={
                "sweep": {**self.sweep, **change.sweep},
                "overrides": {**self.overrides, **change.overrides},
                "seeds": change.seeds if change.seeds is not None else self.seeds,
            }
        )

    def sweep_overrides(self) -> dict[str, str]:
        """The swept keys as Hydra sweep values (`key: "a,b,c"`), seed included."""
        sweep = {key: ",".join(hydra_value(v) for v in values) for key, values in self.sweep.items()}
        sweep["seed"] = ",".join(str(s) for s in self.seeds)
        return sweep

    def fixed_overrides(self) -> dict[str, str]:
        """The study's config-group choices and fixed values as Hydra override values."""
        fixed = {"robot": self.robot, "task": self.task, "algo": self.algo, "evaluate": self.evaluate}
        fixed.update({key: hydra_value(value) for key, value in self.overrides.items()})
        return fixed


def hydra_value(value: Scalar | list[Scalar]) -> str:
    """A value written in Hydra's override grammar (a list as a Hydra list, not a sweep)."""
    if isinstance(value, list):
        return "[" + ",".join(hydra_value(v) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_\-/.]*", value) and value.lower() not in HYDRA_WORDS:
        return value
    # in Hydra's quoted strings a backslash escapes only a quote or another backslash before a quote
    escaped = re.sub(r"(\\+)(?='|$)", lambda m: m.group(1) * 2, value).replace("'", "\\'")
    return f"'{escaped}'"


def study_dirs(extra_dirs: list[Path]) -> list[Path]:
    """Where studies are looked up: each user config dir's `studies/` (first), then bioswim's own."""
    return [d / "studies" for d in extra_dirs] + [STUDIES_DIR]


def find_study(name: str, extra_dirs: list[Path] = ()) -> Path:
    """The file of a study given by name, or by path to a YAML file."""
    as_path = Path(name)
    if as_path.suffix in (".yaml", ".yml") and as_path.is_file():
        return as_path
    known = ", ".join(sorted(list_studies(list(extra_dirs)))) or "none"
    if len(as_path.parts) != 1 or name.startswith("."):  # a name, not a way out of studies/
        raise ConfigError(f"study={name}: give a study's name (allowed: {known}) or the path of a .yaml study file")
    for folder in study_dirs(list(extra_dirs)):
        candidate = folder / f"{name}.yaml"
        if candidate.is_file():
            return candidate
    raise ConfigError(f"unknown study {name!r}; allowed: {known}")


def list_studies(extra_dirs: list[Path] = ()) -> dict[str, Path]:
    """Every study found, by name (a user's study shadows bioswim's of the same name)."""
    found: dict[str, Path] = {}
    for folder in reversed(study_dirs(list(extra_dirs))):
        for path in sorted(folder.glob("*.yaml")):
            found[path.stem] = path
    return dict(sorted(found.items()))


def load_study(path: Path, name: str | None = None) -> StudySpec:
    """Read and validate a study file; its name is the file's stem unless given."""
    data = read_yaml(path, label="study file ")
    if not isinstance(data, dict):
        raise ConfigError(f"study file {path}: expected a mapping of study keys, got {type(data).__name__}")
    data.setdefault("name", name or path.stem)
    try:
        return StudySpec.model_validate(data)
    except ValidationError as exc:
        error = exc.errors()[0]
        key = ".".join(str(part) for part in error["loc"])
        if error["type"] == "extra_forbidden":
            allowed = ", ".join(StudySpec.model_fields)
            raise ConfigError(f"study file {path}: unknown key {key}; allowed keys: {allowed}") from None
        raise ConfigError(f"study file {path}: {key}: {error['msg']}") from None
