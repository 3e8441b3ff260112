"""Turn `bioswim run study=NAME [overrides]` into a validated sweep for Hydra, before anything is written."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from hydra.core.override_parser.types import ChoiceSweep, Override, RangeSweep
from hydra.errors import ConfigCompositionException, HydraException, MissingConfigException, OverrideParseException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from bioswim.config import COMPONENTS, CONF_DIR, resolved_config, validate_resolved
from bioswim.errors import ConfigError
from bioswim.files import read_text, read_yaml
from bioswim.lock import LOCK
from bioswim.records import PLAN, STUDY_COPY, read_plan, write_atomic
from bioswim.sweep.compose import JobComposer, parse_all, parse_override
from bioswim.sweep.hydra_private import BasicSweeper, get_overrides_dirname
from bioswim.sweep.study_spec import StudySpec, find_study, hydra_value, load_study
from bioswim.sweep.study_targets import check_targets
from bioswim.sweep.sweep_size import check_sweep_values

GROUPS = ("robot", "task", "algo", "evaluate", "profile")
LAUNCHERS = "hydra/launcher"  # the config group of Hydra's launchers (conf/hydra/launcher/, and Hydra's basic)
NAME_MAX = 255  # bytes in one file or folder name (Linux's ext4, XFS, tmpfs; macOS's APFS)


@dataclass
class SweepPlan:
    """Everything Hydra needs for a study's sweep, and what the report needs to find its runs."""

    study: StudySpec
    study_file: Path
    profile: str
    sweep_dir: Path
    overrides: list[str]  # task overrides in Hydra's grammar, sweeps included
    hydra_overrides: list[str]  # hydra.* overrides
    swept_keys: list[str] = field(default_factory=list)  # the keys that name the runs, in the study's order
    run_names: list[str] = field(default_factory=list)  # runs/<name> of every job, in launch order
    jobs: list[list[str]] = field(default_factory=list)  # every job's overrides, in launch order
    configs: list[dict] = field(default_factory=list)  # every job's resolved config, once validated

    def hydra_argv(self) -> list[str]:
        """The command line to hand to Hydra (multirun)."""
        return ["--multirun", *self.overrides, *self.hydra_overrides]

    def validate(self, config_dirs: list[Path]) -> None:
        """Compose, validate and keep (resolved) every job's config; a problem is a ConfigError naming its key."""
        self.configs = validate_jobs(self.jobs, self.hydra_overrides, config_dirs)

    def write(self, command: list[str]) -> None:
        """Record the plan in the study folder: the study file as run, the command and the runs expected."""
        try:
            self.sweep_dir.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise ConfigError(f"hydra.sweep.dir={self.sweep_dir}: cannot create the folder: {exc.strerror}") from None
        write_atomic(self.sweep_dir / STUDY_COPY, read_text(self.study_file))
        plan = {
            "study": self.study.name,
            "profile": self.profile,
            "command": command,
            "keys": self.swept_keys,
            "runs": self.run_names,
        }
        write_atomic(self.sweep_dir / PLAN, json.dumps(plan, indent=1) + "\n")


def parse_overrides(args: list[str]) -> list[Override]:
    """Parse command-line overrides with Hydra's grammar; bad syntax is a ConfigError naming the argument."""
    parsed = []
    for arg in args:
        try:
            parsed.append(parse_override(arg))
        except OverrideParseException as exc:
            reason = str(exc).splitlines()[0]
            raise ConfigError(
                f"cannot parse override {arg!r}: {reason}; quote a value with spaces or other characters: key='value'"
            ) from None
    return parsed


def plan_sweep(args: list[str], config_dirs: list[Path], validate: bool = True, allow_large: bool = False) -> SweepPlan:
    """The sweep that `bioswim run` will launch: study selections, fixed overrides, sweep, then the user's.

    Every job is validated unless `validate` is False (then `plan.validate` must run before the launch); more
    than `sweep_size.MAX_RUNS` runs are refused unless `allow_large`.
    """
    user = parse_overrides(args)
    check_group_choices(user)
    by_key = {o.key_or_group: o for o in user}
    if "study" not in by_key:
        raise ConfigError("study is required: bioswim run study=NAME [overrides]  (see `bioswim list`)")
    if by_key["study"].is_sweep_override():
        raise ConfigError("study: give one study per command")
    study_file = find_study(str(by_key["study"].value()), config_dirs)
    profile = str(by_key["profile"].value()) if "profile" in by_key else "full"
    if "profile" in by_key and by_key["profile"].is_sweep_override():
        raise ConfigError("profile: give one profile per command")
    spec = load_study(study_file)
    check_targets(spec, study_file)
    study = spec.resolved(profile)

    lines = {"study": f"study={spec.name}", **profile_overrides(profile, config_dirs)}
    lines.update({key: f"{key}={value}" for key, value in study.fixed_overrides().items()})
    lines.update({key: f"{key}={value}" for key, value in study.sweep_overrides().items()})
    hydra_lines: dict[str, str] = {}
    for override in user:
        key = override.key_or_group
        if override.is_hydra_override():
            hydra_lines[key] = override.input_line
        elif key in COMPONENTS and str(override.value()).endswith((".yaml", ".yml")):
            lines.update(entry_file_overrides(key, Path(str(override.value()))))
        elif key not in ("study", "profile"):
            lines[key] = override.input_line
    overrides = list(lines.values())
    parsed = parse_overrides(overrides)
    swept = set(study.sweep_overrides()) | {o.key_or_group for o in parsed if o.is_sweep_override()}
    check_sweep_values(parsed, allow_large)
    # Hydra composes a multirun's primary config with the groups' defaults, not the swept entries: a value
    # for a swept group's key that the default entry lacks (task.episode_steps with task=a,b) is force-added
    # there (++), as each job has it
    swept_groups = swept & set(COMPONENTS)
    if swept_groups:
        primary = _primary_config(parsed, list(hydra_lines.values()), config_dirs)

        def lacks(key: str) -> bool:
            return OmegaConf.select(primary, key, throw_on_resolution_failure=False) is None

        overrides = [
            f"++{line}" if o.key_or_group.split(".")[0] in swept_groups and "." in o.key_or_group and not o.package
            and not line.startswith(("+", "~")) and lacks(o.key_or_group) else line
            for o, line in zip(parsed, overrides, strict=True)
        ]  # fmt: skip
        parsed = parse_overrides(overrides)
    fixed_keys = [o.key_or_group for o in parsed if o.key_or_group not in swept]

    _check_run_folders(hydra_lines)
    sweep_dir = _sweep_dir(hydra_lines, spec.name, profile)
    recorded = _check_study_folder(sweep_dir, spec.name)
    hydra_lines["hydra.sweep.dir"] = f"hydra.sweep.dir={hydra_value(str(sweep_dir))}"
    hydra_lines["hydra.job.config.override_dirname.exclude_keys"] = (
        f"hydra.job.config.override_dirname.exclude_keys=[{','.join(map(hydra_value, fixed_keys))}]"
    )
    plan = SweepPlan(study, study_file, profile, sweep_dir, overrides, list(hydra_lines.values()))
    plan.swept_keys = [o.key_or_group for o in parsed if o.key_or_group in swept]
    plan.jobs = BasicSweeper.split_arguments(parsed, None)[0]
    plan.run_names = [
        get_overrides_dirname(parse_all(job), exclude_keys=fixed_keys, item_sep=",", kv_sep="=") for job in plan.jobs
    ]
    if recorded is not None:
        _check_runs_kept(sweep_dir, recorded, plan.run_names)
    long_name = next((name for name in plan.run_names if len(name.encode()) > NAME_MAX), None)
    if long_name is not None:
        raise ConfigError(
            f"run folder name of {len(long_name.encode())} bytes (the file system allows {NAME_MAX}): "
            f"{long_name[:60]}...; sweep fewer keys at once, or shorter values"
        )
    if validate:
        plan.validate(config_dirs)
    return plan


def check_group_choices(user: list[Override]) -> None:
    """Every override names a key, and a config group (robot, task, algo, ...) is chosen by name, never deleted."""
    for override in user:
        group = override.key_or_group
        if not group:  # `=x`, `+=x`: Hydra would assert, not explain
            raise ConfigError(f"{override.input_line}: an override names a key: KEY=VALUE (algo.frequency_hz=1.5)")
        if group not in GROUPS or override.package:
            continue
        if override.is_delete():
            raise ConfigError(f"~{group}: a study needs its {group}; choose another with {group}=NAME")
        value = override.value()
        chosen = value.list if isinstance(value, ChoiceSweep) else [value]
        if isinstance(value, RangeSweep) or not all(isinstance(choice, str) for choice in chosen):
            raise ConfigError(f"{override.input_line}: choose a {group} by its name (conf/{group}/)")


def profile_overrides(profile: str, config_dirs: list[Path]) -> dict[str, str]:
    """The profile's conf entry (conf/profile/NAME.yaml); a profile only a study defines takes full's, renamed."""
    if any((folder / "profile" / f"{profile}.yaml").is_file() for folder in [CONF_DIR, *config_dirs]):
        return {"profile": f"profile={profile}"}
    return {"profile": "profile=full", "profile.name": f"profile.name={hydra_value(profile)}"}


def entry_file_overrides(group: str, path: Path) -> dict[str, str]:
    """`robot=PATH.yaml`: the conf entry with the file's `_target_`, then each of the file's values over it."""
    if not path.is_file():
        raise ConfigError(f"{group}={path}: no such file")
    entry = read_yaml(path, label=f"{group}=")
    if not isinstance(entry, dict) or "_target_" not in entry:
        raise ConfigError(f"{group}={path}: expected a {group} entry with a _target_")
    for key, value in entry.items():
        if not isinstance(value, str | int | float | bool):
            raise ConfigError(f"{group}={path}: {key} must be a number or a word, not {value!r}")
    for candidate in sorted((CONF_DIR / group).glob("*.yaml")):
        if (read_yaml(candidate) or {}).get("_target_") == entry["_target_"]:
            lines = {group: f"{group}={candidate.stem}"}
            lines.update({f"{group}.{k}": f"{group}.{k}={hydra_value(v)}" for k, v in entry.items() if k != "_target_"})
            return lines
    raise ConfigError(f"{group}={path}: no conf/{group} entry has _target_ {entry['_target_']}")


PLACED_BY_BIOSWIM = ("hydra.sweep.subdir", "hydra.job.config.override_dirname")


def _check_run_folders(hydra_lines: dict[str, str]) -> None:
    """Refuse Hydra keys that would move a run's folder, or its .hydra record, off `runs/<its overrides>`.

    Resume, the summary and `status` find each run there, and nothing may be written outside the study folder.
    """
    for key, line in hydra_lines.items():
        if key.startswith(PLACED_BY_BIOSWIM):
            raise ConfigError(
                f"{key}: bioswim places each run in runs/<its overrides> of the study folder (resume, the summary and "
                "status find it there); choose the folder with hydra.sweep.dir"
            )
        if key == "hydra.output_subdir":
            value = parse_override(line).value()
            parts = Path(str(value)).parts if value is not None else ()
            if Path(str(value)).is_absolute() or ".." in parts or "${" in line:
                raise ConfigError(f"{line}: give a plain folder name inside the run's folder (no .., no absolute path)")


def folder_name(study: str, profile: str) -> str:
    """A study's folder name in outputs/: the study's, with the profile after it unless full."""
    return study if profile == "full" else f"{study}-{profile}"


def _sweep_dir(hydra_lines: dict[str, str], study: str, profile: str) -> Path:
    """The study folder: the user's hydra.sweep.dir, or outputs/<study> (outputs/<study>-<profile>)."""
    line = hydra_lines.get("hydra.sweep.dir")
    if line is None:
        return Path("outputs") / folder_name(study, profile)
    value = parse_override(line).value()
    if not isinstance(value, str) or "${" in line:
        raise ConfigError(f"{line}: give the folder as a plain path (no sweep, no interpolation)")
    if not value.strip():
        raise ConfigError("hydra.sweep.dir is empty: give the study's folder (it would be the working directory)")
    path = Path(value)
    long_part = next((part for part in path.parts if len(part.encode()) > NAME_MAX), None)
    if long_part is not None:
        raise ConfigError(
            f"hydra.sweep.dir: a folder name of {len(long_part.encode())} bytes (the file system allows {NAME_MAX})"
        )
    for existing in (path, *path.parents):
        if existing.exists():
            if not existing.is_dir():
                raise ConfigError(
                    f"hydra.sweep.dir={path}: {existing} is a file; give a folder (new, or a study folder to resume)"
                )
            break
    return path


BEFORE_PLAN = (LOCK, STUDY_COPY)  # what a sweep stopped before its sweep.json leaves in its folder


def _check_study_folder(path: Path, study: str) -> dict | None:
    """Refuse a folder that holds another study's records, or files that are not a study's: nothing is replaced.

    Returns the plan the folder records (its sweep.json), or None for a new or empty folder.
    """
    if not path.is_dir():
        return None
    if (path / PLAN).is_file():
        recorded = read_plan(path)
        if recorded["study"] != study:
            raise ConfigError(
                f"hydra.sweep.dir={path} is the study folder of {recorded['study']}: give {study} a folder of its own"
            )
        return recorded
    try:
        others = sorted(entry.name for entry in path.iterdir() if entry.name not in BEFORE_PLAN)
    except OSError as error:
        raise ConfigError(
            f"hydra.sweep.dir={path}: cannot be read ({error.strerror}): give a folder you can write"
        ) from None
    if others:
        raise ConfigError(
            f"hydra.sweep.dir={path} holds files but is not a study folder (no {PLAN}; it holds {others[0]!r}"
            f"{f' and {len(others) - 1} more' if len(others) > 1 else ''}): give a new or empty folder"
        )
    return None


def _check_runs_kept(path: Path, recorded: dict, run_names: list[str]) -> None:
    """Refuse a sweep that leaves out runs the folder's plan holds: its report would silently drop them."""
    planned = set(run_names)
    dropped = [name for name in recorded["runs"] if name not in planned]
    if dropped:
        raise ConfigError(
            f"hydra.sweep.dir={path} holds {len(dropped)} run(s) of its earlier command that this one leaves out "
            f"({dropped[0]}{', ...' if len(dropped) > 1 else ''}), and its report would drop them: rerun that "
            f"command ({' '.join(recorded['command'])}), widen this one to include them, or give it its own folder"
        )


def _searchpath(config_dirs: list[Path]) -> list[str]:
    """The hydra.searchpath override that adds the user's config folders (none when there are none)."""
    return [f"hydra.searchpath=[{','.join(f'file://{d.resolve()}' for d in config_dirs)}]"] if config_dirs else []


def _primary_config(parsed: list[Override], hydra_overrides: list[str], config_dirs: list[Path]) -> DictConfig:
    """The config Hydra composes before a multirun's jobs: config groups not swept chosen, swept ones at default."""
    choices = [o.input_line for o in parsed if o.key_or_group in GROUPS and not o.is_sweep_override()]
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            return compose("config", overrides=_searchpath(config_dirs) + hydra_overrides + choices)
    except MissingConfigException as exc:
        raise ConfigError(_missing_config_message(exc, config_dirs)) from None
    except (ConfigCompositionException, OmegaConfBaseException, HydraException) as exc:
        raise ConfigError(str(exc).splitlines()[0]) from None
    finally:
        GlobalHydra.instance().clear()


def validate_jobs(jobs: list[list[str]], hydra_overrides: list[str], config_dirs: list[Path]) -> list[dict]:
    """Compose and validate every job's config: each resolved; the first problem is a ConfigError naming its key."""
    base = _searchpath(config_dirs) + hydra_overrides
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        loader = GlobalHydra.instance().config_loader()
        composer = JobComposer(
            compose_groups=lambda groups: compose("config", overrides=base + groups),
            group_exists=loader.repository.group_exists,
        )
        configs = []
        for job in jobs:
            try:
                cfg = composer.compose(job)
            except MissingConfigException as exc:
                raise ConfigError(_missing_config_message(exc, config_dirs)) from None
            except (ConfigCompositionException, OmegaConfBaseException, HydraException) as exc:
                raise ConfigError(_composition_message(exc, job, composer)) from None
            container = resolved_config(cfg)
            validate_resolved(container)
            configs.append(container)
    return configs


def _missing_config_message(exc: MissingConfigException, config_dirs: list[Path]) -> str:
    """'unknown robot 'x'; allowed: ...' from Hydra's message about a missing config."""
    text = str(exc)
    for group in (*GROUPS, LAUNCHERS):
        if f"'{group}/" in text:
            options = {p.stem for d in [CONF_DIR, *config_dirs] for p in (d / group).glob("*.yaml")}
            options |= {"basic"} if group == LAUNCHERS else set()  # Hydra's own launcher
            name = text.split(f"'{group}/", 1)[1].split("'", 1)[0]
            return f"unknown {group} {name!r}; allowed: {', '.join(sorted(options))}"
    return text.splitlines()[0]


def _composition_message(exc: Exception, job: list[str], composer: JobComposer) -> str:
    """One line for an override Hydra could not apply: an unknown key names the keys allowed there."""
    text = str(exc)
    for line in job:
        key = line.split("=", 1)[0]
        if f"'{key}'" in text and ("not in struct" in text or "Could not override" in text):
            parent, _, _ = key.rpartition(".")
            allowed = _keys_at(composer, job, parent)
            group = key.split(".", 1)[0]
            chosen = next((j for j in job if j.split("=", 1)[0] == group), None)  # e.g. robot=beaver
            entry = f" for {chosen}" if chosen and "." in key else ""
            return f"unknown key {key}{entry}; allowed keys{f' under {parent}' if parent else ''}: {allowed}"
    return text.splitlines()[0]


def _keys_at(composer: JobComposer, job: list[str], parent: str) -> str:
    """The keys of the node at parent in the job's config composed without value overrides."""
    groups = [line for line in job if composer.is_group_override(parse_override(line))]
    try:
        node = OmegaConf.select(composer.compose(groups), parent) if parent else composer.compose(groups)
    except (ConfigCompositionException, OmegaConfBaseException, HydraException):  # the groups themselves fail
        return "none (its config groups do not compose)"
    if node is None or not OmegaConf.is_dict(node):
        return "none"
    return ", ".join(str(k) for k in node if k != "_target_")
