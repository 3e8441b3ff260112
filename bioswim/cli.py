"""The `bioswim` command: list studies, run one (through Hydra), rebuild a study folder's report."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from bioswim.errors import ConfigError
from bioswim.fit.parser import add_fit_parser

USAGE = """\
bioswim list                               the studies, with their paper and figure
bioswim run study=NAME [KEY=VALUE ...]     run a study's sweep (Hydra overrides, sweeps and launchers work)
bioswim reproduce [STUDY ...] [profile=P]  run every study (or those named), write outputs/REPRODUCTION.md
bioswim report PATH                        rebuild summary, claims, figures and report from a study folder
bioswim render RUN [--out FILE.gif|.mp4]   animate an evaluation episode of a run (runs/<...> folder)
bioswim fit fin|thrust|drag TABLE --out DIR  fit the fish model to recorded tables (fit synthesize: test data)"""


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code (0 ok, 1 a run failed, 2 bad input)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(prog="bioswim", description=USAGE, formatter_class=argparse.RawTextHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    listing = commands.add_parser("list", help="list the studies")
    listing.add_argument("--config-dir", "-cd", type=Path, action="append", default=[], help="a folder of yours")
    commands.add_parser("run", help="run a study (bioswim run --help)", add_help=False)
    reproduce = commands.add_parser("reproduce", help="run every study (or those named) and write REPRODUCTION.md")
    reproduce.add_argument("studies", nargs="*", help="study names (default: all) and optionally profile=NAME")
    reproduce.add_argument("--outputs", type=Path, default=Path("outputs"), help="where the study folders go")
    reproduce.add_argument("--config-dir", "-cd", type=Path, action="append", default=[], help="a folder of yours")
    reproduce.add_argument("--rerun-stale", action="store_true", help="run again the finished runs of another commit")
    report = commands.add_parser("report", help="rebuild a study folder's report from its records")
    report.add_argument("path", type=Path, help="the study folder, e.g. outputs/fish_speed")
    add_fit_parser(commands)
    render = commands.add_parser("render", help="animate an evaluation episode of a run")
    render.add_argument("run", type=Path, help="a run folder, e.g. outputs/fish_ppo/runs/algo=ppo,seed=0,...")
    render.add_argument("--out", type=Path, help="a .gif or .mp4 file; default: RUN/episode.gif")
    render.add_argument("--fps", type=float, default=25.0, help="frames per second (the episode is subsampled)")
    try:
        if argv[:1] == ["run"]:
            args = run_parser().parse_intermixed_args(argv[1:])
            return run_command(args.overrides, [args.config_dir] if args.config_dir else [], argv, args.rerun_stale)
        args = parser.parse_args(argv)
        if args.command == "list":
            return list_command(args.config_dir)
        if args.command == "render":
            return render_command(args.run, args.out, args.fps)
        if args.command == "fit":
            from bioswim.fit.commands import fit_command

            return fit_command(args)
        if args.command == "reproduce":
            return reproduce_command(args.studies, args.outputs, args.config_dir, args.rerun_stale)
        return report_command(args.path)
    except ConfigError as exc:
        print(f"bioswim: error: {exc}", file=sys.stderr)
        return 2


def run_parser() -> argparse.ArgumentParser:
    """The arguments of `bioswim run`: Hydra overrides, in any order with the two flags."""
    run = argparse.ArgumentParser(prog="bioswim run", description="Run a study's sweep: bioswim run study=NAME ...")
    run.add_argument("--config-dir", "-cd", type=Path, help="a folder with your own conf groups and studies/")
    run.add_argument("--multirun", "-m", action="store_true", help="accepted from Hydra habit: run always sweeps")
    run.add_argument("--rerun-stale", action="store_true", help="run again the finished runs of another commit")
    run.add_argument("overrides", nargs="*", help="Hydra overrides: study=NAME, key=value, key=a,b,c")
    return run


def list_command(config_dirs: list[Path]) -> int:
    """Print every study: name, paper file, figure, description and its profiles."""
    from bioswim.study_spec import list_studies, load_study

    specs = [load_study(path) for path in list_studies(config_dirs).values()]
    width = max((len(s.name) for s in specs), default=0)
    for spec in specs:
        profiles = ", ".join(["full", *spec.profiles])
        print(f"{spec.name:<{width}}  {spec.paper}  {spec.figure:<10}  {spec.description}  [profiles: {profiles}]")
    return 0


def run_command(overrides: list[str], config_dirs: list[Path], argv: list[str], rerun_stale: bool = False) -> int:
    """Plan and validate the sweep, run it through Hydra, aggregate the study folder, print the claims."""
    outcome, study_dir = run_study(overrides, config_dirs, ["bioswim", *argv], rerun_stale)
    print_outcome(study_dir, outcome)
    return 0 if outcome.all_ok() else 1


def run_study(overrides: list[str], config_dirs: list[Path], command: list[str], rerun_stale: bool = False):
    """Plan, lock the study folder, run the sweep through Hydra, record provenance, aggregate: the outcome.

    Finished runs of another commit are kept and named on stderr, or run again with `rerun_stale`.
    """
    from bioswim.lock import study_lock
    from bioswim.provenance import PROVENANCE, now, provenance
    from bioswim.records import settle_stale_runs, write_atomic
    from bioswim.study import aggregate

    config_dirs = config_dirs + searchpath_dirs(overrides)
    plan = validated_plan(overrides, config_dirs)
    with study_lock(plan.sweep_dir):
        settle_stale_runs(plan.sweep_dir, plan.run_names, rerun_stale)
        plan.write(command)
        started = now()
        record = plan.sweep_dir / PROVENANCE
        write_atomic(record, json.dumps(provenance(command, started), indent=1) + "\n")
        launch_hydra(plan.hydra_argv(), config_dirs[:1])
        write_atomic(record, json.dumps(provenance(command, started, now()), indent=1) + "\n")
        return aggregate(plan.sweep_dir), plan.sweep_dir


def validated_plan(overrides: list[str], config_dirs: list[Path]):
    """The study's sweep, every job validated; the joblib launcher's workers start meanwhile, when it is chosen."""
    from bioswim.plan import plan_sweep
    from hydra_plugins.bioswim_plugins.joblib_launcher import workers_started

    plan = plan_sweep(overrides, config_dirs, validate=False)
    with workers_started(plan.hydra_overrides):
        plan.validate(config_dirs)
    return plan


def reproduce_command(words: list[str], outputs: Path, config_dirs: list[Path], rerun_stale: bool = False) -> int:
    """Run the named studies (default: every one) at a profile, skipping finished runs; write REPRODUCTION.md."""
    from bioswim.records import write_atomic
    from bioswim.reproduction import REPRODUCTION, render_reproduction
    from bioswim.study_spec import list_studies, load_study

    profiles = [w.split("=", 1)[1] for w in words if w.startswith("profile=")]
    names = [w for w in words if not w.startswith("profile=")]
    bad = next((name for name in names if "=" in name), None)
    if bad is not None:
        raise ConfigError(f"reproduce takes study names and profile=NAME; got {bad}")
    profile = profiles[-1] if profiles else "full"
    known = list_studies(config_dirs)
    unknown = [name for name in names if name not in known]
    if unknown:
        raise ConfigError(f"unknown study {unknown[0]!r}; allowed: {', '.join(known)}")
    specs = [load_study(known[name]) for name in (names or known)]
    missing = [s.name for s in specs if profile != "full" and profile not in s.profiles]
    if missing:
        raise ConfigError(f"profile={profile}: study {missing[0]} has no such profile; name the studies that do")
    results, all_ok = [], True
    for spec in specs:
        folder = outputs / (spec.name if profile == "full" else f"{spec.name}-{profile}")
        overrides = [f"study={spec.name}", f"profile={profile}", f"hydra.sweep.dir={folder}"]
        command = ["bioswim", "run", *overrides]
        outcome, study_dir = run_study(overrides, config_dirs, command, rerun_stale)
        print_outcome(study_dir, outcome)
        all_ok = all_ok and outcome.all_ok()
        results.append(
            {
                "spec": spec,
                "folder": study_dir,
                "claims": outcome.claims,
                "counts": outcome.counts_text(),
                "deviations": outcome.deviations,
            }
        )
    write_atomic(outputs / REPRODUCTION, render_reproduction(results, profile, outputs))
    print(f"\nreproduction: {outputs / REPRODUCTION}")
    return 0 if all_ok else 1


def report_command(path: Path) -> int:
    """Rebuild a study folder's summary, claims, figures and report; print the claims."""
    from bioswim.study import aggregate

    outcome = aggregate(path)
    print_outcome(path, outcome)
    return 0 if outcome.all_ok() else 1


def render_command(run_dir: Path, out: Path | None, fps: float) -> int:
    """Write the animation of a run's evaluation episode."""
    from bioswim.render import render_run

    out = out or run_dir / "episode.gif"
    if out.suffix.lower() not in (".gif", ".mp4"):
        raise ConfigError(f"--out {out}: give a .gif or .mp4 file")
    if fps <= 0:
        raise ConfigError(f"--fps {fps:g}: must be positive")
    frames = render_run(run_dir, out, fps=fps)
    print(f"{out}: {frames} frames")
    return 0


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

    from bioswim.config import CONF_DIR
    from bioswim.run import execute_run

    entry = hydra.main(config_path=str(CONF_DIR), config_name="config", version_base="1.3")(execute_run)
    extra = ["--config-dir", str(config_dirs[0])] if config_dirs else []
    saved = sys.argv
    sys.argv = ["bioswim", *extra, *hydra_argv]
    try:
        entry()
    finally:
        sys.argv = saved


def print_outcome(study_dir: Path, outcome) -> None:
    """The profile, the claims (the paper's, then bioswim's own) with their verdicts, and where the report is."""
    print(f"\n{outcome.spec.name} [profile {outcome.profile}: {outcome.spec.profile_description(outcome.profile)}]")
    print(f"{outcome.counts_text()} in {study_dir}")
    width = max((len(c["id"]) for c in outcome.claims), default=5)
    for claim in sorted(outcome.claims, key=lambda c: c["kind"] != "paper"):
        own = "  (bioswim's own check)" if claim["kind"] == "bioswim" else ""
        print(f"  {claim['verdict'].upper():<12}  {claim['id']:<{width}}  {claim['text']}{own}")
    print(f"report: {study_dir / 'report.md'}")


if __name__ == "__main__":
    sys.exit(main())
