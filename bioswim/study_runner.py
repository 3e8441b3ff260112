"""The manager the CLI is a thin layer over: plan a study's sweep, lock its folder, launch it, aggregate it.

`StudyRunner.run` is `bioswim run`, `StudyRunner.reproduce` is `bioswim reproduce`. A launcher whose workers
take long to start offers a `warm_up(hydra_overrides)` context (bioswim's joblib launcher starts its workers
there), and the runner holds it open while the plan validates every job.
"""

from __future__ import annotations

import contextlib
import inspect
import json
import os
import sys
import typing
from collections.abc import Callable
from pathlib import Path

from bioswim.config import CONF_DIR, check_config_dirs, import_target
from bioswim.errors import ConfigError, DiskFull, StudyInterrupted, Terminated, is_full_disk
from bioswim.files import read_omegaconf
from bioswim.interrupts import stop_if_requested
from bioswim.lock import study_lock
from bioswim.provenance import PROVENANCE, now, provenance
from bioswim.records import (
    RESULT,
    finished_config_hash,
    linked_run_folder,
    runs_replaced,
    settle_stale_runs,
    write_atomic,
)
from bioswim.reproduction import ReproductionRequest
from bioswim.study import StudyOutcome, aggregate
from bioswim.sweep.plan import SweepPlan, folder_name, plan_sweep
from bioswim.sweep.study_spec import StudySpec, list_studies, load_study
from bioswim.wording import counted


class StudyRunner:
    """Runs studies from Hydra overrides (`study=NAME key=value ...`) into their study folders."""

    def __init__(
        self, config_dirs: list[Path], rerun_stale: bool = False, force: bool = False, allow_large: bool = False
    ) -> None:
        self.config_dirs = check_config_dirs(config_dirs)
        self.rerun_stale = rerun_stale  # run again the finished runs of another commit (else: keep, and say so)
        self.force = force  # replace finished runs whose config the overrides change (else: refuse, exit 2)
        self.allow_large = allow_large  # plan more than sweep_size.MAX_RUNS runs (else: refuse, exit 2)

    def config_dirs_of(self, overrides: list[str]) -> list[Path]:
        """The runner's config folders, then those a `hydra.searchpath` override names."""
        return self.config_dirs + check_config_dirs(searchpath_dirs(overrides), "hydra.searchpath")

    def plan(self, overrides: list[str]) -> SweepPlan:
        """The study's sweep with every job validated; the chosen launcher warms up meanwhile."""
        config_dirs = self.config_dirs_of(overrides)
        plan = plan_sweep(overrides, config_dirs, validate=False, allow_large=self.allow_large)
        check_launcher_overrides(plan.hydra_overrides)
        with launcher_warm_up(plan.hydra_overrides):
            plan.validate(config_dirs)
        return plan

    def show(self, overrides: list[str], flags: list[str]) -> None:
        """Print Hydra's --cfg or --info output for the sweep's first job (on stdout); nothing is written."""
        plan = self.plan(overrides)
        print(f"# {plan.study.name}: job 1 of {len(plan.jobs)}, {plan.run_names[0]}", file=sys.stderr)
        launch_hydra([*plan.jobs[0], *plan.hydra_overrides, *flags], self.config_dirs_of(overrides)[:1])

    def dry_run(self, overrides: list[str]) -> list[str]:
        """What a run of these overrides would do, line by line: nothing is written."""
        plan = self.plan(overrides)
        count = len(plan.run_names)
        lines = [f"{plan.study.name}, profile {plan.profile}: {counted(count, 'run')} into {plan.sweep_dir}"]
        lines += [f"  runs/{name}: {STATE_TEXT[state]}" for name, state in run_states(plan).items()]
        if plan.study.runtime and plan.profile == "full":
            lines.append(f"the full profile takes {plan.study.runtime} on the README's reference machine")
        return lines

    def run(self, overrides: list[str], command: list[str], plan: SweepPlan | None = None) -> tuple[StudyOutcome, Path]:
        """Plan (unless given the plan), lock the study folder, run the sweep, record provenance, aggregate."""
        plan = self.plan(overrides) if plan is None else plan
        with study_lock(plan.sweep_dir):
            self.refuse_to_replace(plan)
            settle_stale_runs(plan.sweep_dir, plan.run_names, self.rerun_stale)
            plan.write(command)
            started = now()
            record = plan.sweep_dir / PROVENANCE
            write_atomic(record, json.dumps(provenance(command, started), indent=1) + "\n")
            try:
                self.launch(plan, overrides)
                write_atomic(record, json.dumps(provenance(command, started, now()), indent=1) + "\n")
                return aggregate(plan.sweep_dir), plan.sweep_dir
            except OSError as error:  # a full disk stops the sweep: each run after it would fail the same way
                if not is_full_disk(error):
                    raise
                raise stopped_by_full_disk(plan, error) from None

    def launch(self, plan: SweepPlan, overrides: list[str]) -> None:
        """Run the sweep through Hydra; a Ctrl-C or SIGTERM aggregates what finished and raises StudyInterrupted."""
        try:
            launch_hydra(plan.hydra_argv(), self.config_dirs_of(overrides)[:1])
            stop_if_requested()  # a signal noted while forked workers ran to the end of their chunks
        except KeyboardInterrupt as stop:  # the run under way leaves no record; what finished is aggregated
            outcome = aggregate(plan.sweep_dir)
            finished = int((outcome.runs()["status"] != "missing").sum())
            raise StudyInterrupted(finished, len(plan.run_names), isinstance(stop, Terminated)) from None

    def refuse_to_replace(self, plan: SweepPlan) -> None:
        """A ConfigError (nothing written) if the sweep would rerun finished runs with another config, unforced.

        Or if a run folder (or `runs/`) is a symbolic link: emptying it for a rerun would delete its target's files.
        """
        linked = linked_run_folder(plan.sweep_dir, plan.run_names)
        if linked is not None:
            raise ConfigError(
                f"{linked} is a symbolic link: bioswim never deletes through one; replace it by a folder or remove it"
            )
        replaced = runs_replaced(plan.sweep_dir, plan.run_names, plan.configs)
        if not replaced or self.force:
            return
        keys = sorted({key for changed in replaced.values() for key in changed})
        shown = ", ".join(keys[:5]) + (f" and {len(keys) - 5} more" if len(keys) > 5 else "")
        raise ConfigError(
            f"{len(replaced)} finished runs in {plan.sweep_dir} have another {shown}: give these runs their own "
            "hydra.sweep.dir=..., or add --force to replace them"
        )

    def reproduce_plan(self, overrides: list[str], outputs: Path) -> SweepPlan:
        """A study's plan under reproduce; a study folder refused is named by the --outputs it came from."""
        sweep_dir = next(o for o in overrides if o.startswith("hydra.sweep.dir="))
        try:
            return self.plan(overrides)
        except ConfigError as error:
            if sweep_dir not in str(error):
                raise
            named = f"--outputs {outputs} (its folder {sweep_dir.removeprefix('hydra.sweep.dir=')})"
            raise ConfigError(str(error).replace(sweep_dir, named)) from None

    def reproduce_plans(
        self, asked: ReproductionRequest, outputs: Path
    ) -> list[tuple[StudySpec, list[str], SweepPlan]]:
        """Every study asked for (default: every one), checked and planned before any runs: spec, overrides, plan."""
        known = list_studies(self.config_dirs)
        unknown = [name for name in [*asked.names, *asked.study_profiles] if name not in known]
        if unknown:
            raise ConfigError(f"unknown study {unknown[0]!r}; allowed: {', '.join(known)}")
        specs = [load_study(known[name]) for name in (asked.names or known)]
        for spec in specs:
            key = f"{spec.name}.profile" if spec.name in asked.study_profiles else "profile"
            spec.require_profile(asked.profile_of(spec.name), key)
        if outputs.exists() and not outputs.is_dir():
            raise ConfigError(f"--outputs {outputs}: a file, not a folder for the study folders")
        every_overrides = [self.reproduce_overrides(spec.name, asked, outputs) for spec in specs]
        plans = [self.reproduce_plan(overrides, outputs) for overrides in every_overrides]
        return list(zip(specs, every_overrides, plans, strict=True))

    def reproduce(
        self, asked: ReproductionRequest, outputs: Path, on_outcome: Callable[[Path, StudyOutcome], None]
    ) -> tuple[list[dict], bool]:
        """Run the studies asked for, each at its profile into outputs/: their results, and whether all ran ok."""
        results, all_ok = [], True
        for spec, overrides, plan in self.reproduce_plans(asked, outputs):
            outcome, study_dir = self.run(overrides, ["bioswim", "run", *overrides], plan)
            on_outcome(study_dir, outcome)
            all_ok = all_ok and outcome.all_ok()
            results.append(
                {
                    "spec": spec,
                    "profile": plan.profile,
                    "folder": study_dir,
                    "claims": outcome.claims,
                    "counts": outcome.counts_text(),
                    "deviations": outcome.deviations,
                    "commits": outcome.commits,
                }
            )
        return results, all_ok

    def reproduce_dry_run(self, asked: ReproductionRequest, outputs: Path) -> list[str]:
        """What reproduce would do, a line per study: its profile and folder, its runs finished and to run."""
        lines = []
        for spec, _, plan in self.reproduce_plans(asked, outputs):
            states = list(run_states(plan).values())
            replaced = states.count(REPLACED)
            refused = f", {replaced} finished with another config (refused, unless --force)" if replaced else ""
            runtime = f"; the full profile takes {spec.runtime}" if spec.runtime and plan.profile == "full" else ""
            lines.append(
                f"{spec.name}, profile {plan.profile}: {counted(len(plan.run_names), 'run')} into {plan.sweep_dir}: "
                f"{states.count(DONE)} finished (skipped), {states.count(RUNS)} to run{refused}{runtime}"
            )
        return lines

    @staticmethod
    def reproduce_overrides(study: str, asked: ReproductionRequest, outputs: Path) -> list[str]:
        """One study's overrides under reproduce: the study, its profile, its folder in outputs/, the launcher."""
        profile = asked.profile_of(study)
        folder = outputs / folder_name(study, profile)
        return [f"study={study}", f"profile={profile}", f"hydra.sweep.dir={folder}", *asked.launcher]


RUNS, DONE, REPLACED = "runs", "finished", "replaced"  # what a planned run would do: run, be skipped, be refused
STATE_TEXT = {  # how a dry run says each
    RUNS: "runs",
    DONE: "finished: skipped",
    REPLACED: "finished with another config: refused, unless --force",
}


def run_states(plan: SweepPlan) -> dict[str, str]:
    """What each planned run would do: RUNS, DONE (finished with this config) or REPLACED (with another)."""
    replaced = runs_replaced(plan.sweep_dir, plan.run_names, plan.configs)
    runs = plan.sweep_dir / "runs"
    return {
        name: REPLACED if name in replaced else DONE if finished_config_hash(runs / name) else RUNS
        for name in plan.run_names
    }


def stopped_by_full_disk(plan: SweepPlan, error: OSError) -> DiskFull:
    """The stop of a sweep that filled the disk, once what finished is aggregated where space allows."""
    finished = sum((plan.sweep_dir / "runs" / name / RESULT).is_file() for name in plan.run_names)
    try:
        aggregate(plan.sweep_dir)
    except OSError as again:
        if not is_full_disk(again):
            raise
        return DiskFull(error, finished, len(plan.run_names), summary_written=False)
    return DiskFull(error, finished, len(plan.run_names), summary_written=True)


def chosen_launcher(hydra_overrides: list[str]) -> tuple[str, str | None]:
    """The launcher's entry name and its class (None: another config folder's or plugin's, or slurm's)."""
    chosen = [line.split("=", 1)[1] for line in hydra_overrides if line.startswith("hydra/launcher=")]
    name = chosen[-1] if chosen else "local"
    entry = CONF_DIR / "hydra" / "launcher" / f"{name}.yaml"
    return name, read_omegaconf(entry).get("_target_") if entry.is_file() else None


def launcher_warm_up(hydra_overrides: list[str]) -> contextlib.AbstractContextManager:
    """The chosen launcher's `warm_up(hydra_overrides)` context, where its class offers one; else a no-op."""
    _, target = chosen_launcher(hydra_overrides)
    warm_up = getattr(import_target(target), "warm_up", None) if target else None
    return warm_up(hydra_overrides) if warm_up is not None else contextlib.nullcontext()


def check_launcher_overrides(hydra_overrides: list[str]) -> None:
    """Each `hydra.launcher.KEY=VALUE` of a bioswim launcher is a key its class takes, of its type: else exit 2."""
    from pydantic import ConfigDict, TypeAdapter, ValidationError

    from bioswim.sweep.compose import parse_override

    name, target = chosen_launcher(hydra_overrides)
    if not target or not str(target).startswith("hydra_plugins.bioswim_plugins."):
        return  # another plugin's launcher checks its own config (a typed Hydra schema)
    constructor = import_target(target).__init__
    allowed = sorted(set(inspect.signature(constructor).parameters) - {"self"})
    try:
        types = typing.get_type_hints(constructor, include_extras=True)
    except (NameError, TypeError):  # an annotation that does not resolve: check the keys only
        types = {}
    for line in (line for line in hydra_overrides if line.startswith("hydra.launcher.")):
        key = line.split("=", 1)[0].removeprefix("hydra.launcher.").split(".")[0]
        if key not in allowed:
            raise ConfigError(f"unknown key hydra.launcher.{key} of launcher {name}; allowed: {', '.join(allowed)}")
        annotation = types.get(key)
        if annotation is None or "." in line.split("=", 1)[0].removeprefix("hydra.launcher."):
            continue  # unannotated, or a key inside a nested value
        value = parse_override(line).value()
        try:
            TypeAdapter(annotation, config=ConfigDict(arbitrary_types_allowed=True)).validate_python(value, strict=True)
        except ValidationError as error:
            raise ConfigError(
                f"hydra.launcher.{key}={value!r}: {allowed_text(annotation, error)} (launcher {name})"
            ) from None


def allowed_text(annotation: typing.Any, error: Exception) -> str:
    """What a launcher's key allows, from its annotation and pydantic's error: 'expected int', or its bound."""
    problem = error.errors()[0]  # type: ignore[attr-defined]
    if problem["type"] in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        return problem["msg"][0].lower() + problem["msg"][1:]
    if problem["type"] == "value_error":
        return problem["msg"].removeprefix("Value error, ")
    base = typing.get_args(annotation)[0] if typing.get_origin(annotation) is typing.Annotated else annotation
    return f"expected {getattr(base, '__name__', str(base))}"


def searchpath_dirs(overrides: list[str]) -> list[Path]:
    """Folders named in a `hydra.searchpath=[file://...]` override, where user studies may live too."""
    for line in overrides:
        if line.startswith("hydra.searchpath="):
            items = line.split("=", 1)[1].strip("[]").split(",")
            return [Path(item.strip().removeprefix("file://")) for item in items if item.strip().startswith("file://")]
    return []


def launch_hydra(hydra_argv: list[str], config_dirs: list[Path]) -> None:
    """Run Hydra's multirun over execute_run with this command line."""
    import hydra

    from bioswim.run import execute_run

    entry = hydra.main(config_path=str(CONF_DIR), config_name="config", version_base="1.3")(execute_run)
    extra = ["--config-dir", str(config_dirs[0])] if config_dirs else []
    saved, full_error = sys.argv, os.environ.get("HYDRA_FULL_ERROR")
    sys.argv = ["bioswim", *extra, *hydra_argv]
    os.environ["HYDRA_FULL_ERROR"] = "1"  # what escapes the runs (a full disk) reaches the runner, not Hydra's printout
    try:
        entry()
    finally:
        sys.argv = saved
        if full_error is None:
            os.environ.pop("HYDRA_FULL_ERROR", None)
        else:
            os.environ["HYDRA_FULL_ERROR"] = full_error
