"""The `bioswim` command: parse, call the StudyRunner (or the status, report, render and fit commands), print."""

from __future__ import annotations

import argparse
import math
import os
import signal
import sys
import textwrap
from collections.abc import Sequence
from importlib.metadata import version
from pathlib import Path
from typing import NoReturn

from bioswim.cli.fit_parser import add_fit_parser
from bioswim.errors import ConfigError, DiskFull, StudyInterrupted, Terminated, full_disk_text, is_full_disk
from bioswim.interrupts import orderly_signals

USAGE = """\
bioswim list [PATTERN]                     the studies (those matching PATTERN), with their paper and figure
bioswim run study=NAME [KEY=VALUE ...]     run a study's sweep (Hydra overrides, sweeps and launchers work)
bioswim run ... --dry-run | --cfg job      the sweep's runs and what would happen; the first job's config
bioswim reproduce [STUDY ...] [profile=P] [STUDY.profile=P] [hydra.launcher.n_jobs=N] [--dry-run]
                                           run every study (or those named), write outputs/REPRODUCTION.md
bioswim status PATH                        runs finished, failed, running, left; time left (a study folder, or each)
bioswim report PATH                        rebuild summary, claims, figures and report from a study folder
bioswim export PATH --tables latex|csv     write the study's tables (claims, values, its own) to PATH/tables/
bioswim render RUN [--out FILE.gif|.mp4]   animate an evaluation episode of a run (runs/<...> folder)
bioswim fit fin|thrust|drag TABLE --out DIR  fit the fish model to recorded tables (fit synthesize: test data)
bioswim fit beaver --out DIR               identify the beaver's pitch dynamics from the paper's open-loop ranges"""


FPS_RANGE = (0.01, 1000.0)  # frames per second a GIF can hold (its frame delay: 1/100 s to 655 s)
INFO = ["all", "config", "defaults", "defaults-tree", "plugins", "searchpath"]  # Hydra's --info choices
SHELL_COMPLETION = (
    "--shell-completion: not offered: Hydra completes an app run as `python app.py`, not a subcommand; "
    "`bioswim run --help` names the config groups and `bioswim list` the studies"
)


class OneLineParser(argparse.ArgumentParser):
    """argparse's parser whose errors are bioswim's: one line on stderr, exit code 2 (a ConfigError)."""

    def error(self, message: str) -> NoReturn:
        """Raise the parse error as a ConfigError naming the command it belongs to."""
        command = "" if self.prog == "bioswim" else f"{self.prog}: "
        raise ConfigError(f"{command}{message} (see {self.prog} --help)")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code (0 ok, 1 a run failed, 2 bad input)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = main_parser()
    try:
        if argv[:1] == ["run"]:
            args = run_parser().parse_intermixed_args(argv[1:])
            config_dirs = [args.config_dir] if args.config_dir else []
            if args.shell_completion is not None:
                raise ConfigError(SHELL_COMPLETION)
            if args.cfg or args.info:
                return show_command(args.overrides, config_dirs, hydra_flags(args))
            if args.dry_run:
                return dry_run_command(args.overrides, config_dirs)
            with orderly_signals():
                return run_command(args.overrides, config_dirs, argv, args)
        args = parser.parse_args(argv)
        if args.command == "list":
            return list_command(args.config_dir, args.pattern)
        if args.command == "status":
            from bioswim.status import folder_status

            print("\n".join(folder_status(args.path)))
            return 0
        if args.command == "export":
            return export_command(args.path, args.tables, args.force)
        if args.command == "render":
            return render_command(args.run, args.out, args.fps)
        if args.command == "fit":
            from bioswim.cli.fit import fit_command

            return fit_command(args)
        if args.command == "reproduce":
            with orderly_signals():
                return reproduce_command(args.studies, args.outputs, args.config_dir, args)
        return report_command(args.path)
    except ConfigError as exc:
        print(f"bioswim: error: {one_line(str(exc))}", file=sys.stderr)
        return 2
    except StudyInterrupted as stop:
        print(f"bioswim: {stop}", file=sys.stderr)
        return stop.exit_code
    except DiskFull as stop:
        print(f"bioswim: error: {one_line(str(stop))}", file=sys.stderr)
        return stop.exit_code
    except BrokenPipeError:  # the reader of stdout went away (`bioswim run --dry-run | head`): stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # Python's own advice: no second error at exit
        return 128 + signal.SIGPIPE
    except OSError as error:  # a full disk outside a sweep (report, fit, render): one line too
        if not is_full_disk(error):
            raise
        print(f"bioswim: error: {one_line(full_disk_text(error))}; free some space and run it again", file=sys.stderr)
        return 1
    except KeyboardInterrupt as stop:  # a command without a sweep (list, report, fit, render): no traceback
        print("bioswim: interrupted", file=sys.stderr)
        return 143 if isinstance(stop, Terminated) else 130


def main_parser() -> argparse.ArgumentParser:
    """The arguments of every command but `run` (run_parser has those): list, reproduce, status, report, ..."""
    parser = OneLineParser(prog="bioswim", description=USAGE, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--version", action="version", version=f"bioswim {version('bioswim')}")
    commands = parser.add_subparsers(dest="command", required=True)
    listing = commands.add_parser("list", help="list the studies")
    listing.add_argument("--config-dir", "-cd", type=Path, action="append", default=[], help="a folder of yours")
    listing.add_argument("pattern", nargs="?", default="", help="only studies whose line holds this (any case)")
    commands.add_parser("run", help="run a study (bioswim run --help)", add_help=False)
    reproduce = commands.add_parser("reproduce", help="run every study (or those named) and write REPRODUCTION.md")
    reproduce.add_argument(
        "studies", nargs="*", help="study names (default: all), profile=P, STUDY.profile=P, hydra.launcher.KEY=V"
    )
    reproduce.add_argument("--outputs", type=Path, default=Path("outputs"), help="where the study folders go")
    reproduce.add_argument("--config-dir", "-cd", type=Path, action="append", default=[], help="a folder of yours")
    reproduce.add_argument("--rerun-stale", action="store_true", help="run again the finished runs of another commit")
    reproduce.add_argument("--force", action="store_true", help="replace finished runs whose config changed")
    reproduce.add_argument("--dry-run", action="store_true", help="each study's runs finished and to run; run nothing")
    status = commands.add_parser(
        "status",
        help="where a study folder (or each of a folder of them) stands: runs done, left; time left",
    )
    status.add_argument("path", type=Path, help="a study folder (outputs/fish_droq) or a folder of them (outputs)")
    report = commands.add_parser("report", help="rebuild a study folder's report from its records")
    report.add_argument("path", type=Path, help="the study folder, e.g. outputs/fish_speed")
    export = commands.add_parser("export", help="write a study folder's tables as LaTeX or CSV into PATH/tables/")
    export.add_argument("path", type=Path, help="the study folder, e.g. outputs/hexapod_terrain")
    export.add_argument("--tables", required=True, metavar="latex|csv", help="the tables' format")
    export.add_argument("--force", action="store_true", help="replace tables edited since export wrote them")
    add_fit_parser(commands)
    render = commands.add_parser("render", help="animate an evaluation episode of a run")
    render.add_argument("run", type=Path, help="a run folder, e.g. outputs/fish_ppo/runs/algo=ppo,seed=0,...")
    render.add_argument("--out", type=Path, help="a .gif or .mp4 file; default: RUN/episode.gif")
    render.add_argument("--fps", type=float, default=25.0, help="frames per second (the episode is subsampled)")
    return parser


def one_line(text: str) -> str:
    """The text with each unprintable character (a line break, a tab, a control code) escaped: one line."""
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in text)


def run_parser() -> argparse.ArgumentParser:
    """The arguments of `bioswim run`: Hydra overrides, in any order with its flags (Hydra's among them)."""
    run = OneLineParser(
        prog="bioswim run",
        description="Run a study's sweep: bioswim run study=NAME [GROUP=OPTION] [KEY=VALUE ...] "
        "(`bioswim list` names the studies)",
        epilog=config_groups_text(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
        allow_abbrev=False,
    )
    run.add_argument("--config-dir", "-cd", type=Path, help="a folder with your own conf groups and studies/")
    run.add_argument("--cfg", "-c", choices=["job", "hydra", "all"], help="print the first job's config (Hydra's)")
    run.add_argument("--resolve", action="store_true", help="with --cfg: resolve the interpolations")
    run.add_argument(
        "--info", "-i", nargs="?", const="all", choices=INFO, help="print Hydra's information on the first job"
    )
    run.add_argument("--shell-completion", "-sc", nargs="?", const="", help=argparse.SUPPRESS)
    run.add_argument("--dry-run", action="store_true", help="print the sweep's runs and folders; run nothing")
    run.add_argument("--multirun", "-m", action="store_true", help="accepted from Hydra habit: run always sweeps")
    run.add_argument("--rerun-stale", action="store_true", help="run again the finished runs of another commit")
    run.add_argument("--force", action="store_true", help="replace finished runs whose config the overrides change")
    run.add_argument("--allow-large", action="store_true", help="plan a sweep of more than 100,000 runs")
    run.add_argument("overrides", nargs="*", help="Hydra overrides: study=NAME, key=value, key=a,b,c")
    return run


def config_groups_text() -> str:
    """The config groups and their options (conf/), as `run --help` lists them after its flags."""
    from bioswim.config import CONF_DIR
    from bioswim.sweep.plan import GROUPS, LAUNCHERS

    lines = ["config groups (GROUP=OPTION; GROUP=PATH.yaml, or --config-dir, adds one of yours):"]
    for group in (*GROUPS, LAUNCHERS):
        options = ", ".join(sorted(path.stem for path in (CONF_DIR / group).glob("*.yaml")))
        lines += textwrap.wrap(options, width=100, initial_indent=f"  {group:<16}", subsequent_indent=" " * 18)
    return "\n".join(lines)


def hydra_flags(args: argparse.Namespace) -> list[str]:
    """Hydra's own flags of a `bioswim run` command line, as Hydra takes them."""
    flags = ["--cfg", args.cfg] if args.cfg else []
    flags += ["--resolve"] if args.resolve and args.cfg else []
    return flags + (["--info", args.info] if args.info else [])


def show_command(overrides: list[str], config_dirs: list[Path], flags: list[str]) -> int:
    """Print, as Hydra does, the config (--cfg) or information (--info) of the sweep's first job; run nothing."""
    from bioswim.study_runner import StudyRunner

    StudyRunner(config_dirs).show(overrides, flags)
    return 0


def dry_run_command(overrides: list[str], config_dirs: list[Path]) -> int:
    """Print what `bioswim run` would do: the study, its profile and folder, each run and whether it would run."""
    from bioswim.study_runner import StudyRunner

    for line in StudyRunner(config_dirs).dry_run(overrides):
        print(line)
    return 0


def list_command(config_dirs: list[Path], pattern: str = "") -> int:
    """Print each study (those whose line holds `pattern`): name, paper, figure, description, profiles, runtime."""
    from bioswim.config import check_config_dirs
    from bioswim.papers import short_name
    from bioswim.sweep.study_spec import list_studies, load_study

    specs = [load_study(path) for path in list_studies(check_config_dirs(config_dirs)).values()]
    width = max((len(s.name) for s in specs), default=0)
    paper_width = max((len(short_name(s.paper)) for s in specs), default=0)
    shown = 0
    for spec in specs:
        profiles = ", ".join(["full", *spec.profiles])
        runtime = f"; full profile on the reference machine: {spec.runtime}" if spec.runtime else ""
        line = f"{spec.name:<{width}}  {short_name(spec.paper):<{paper_width}}  {spec.figure:<10}  {spec.description}"
        if pattern.lower() in line.lower():
            print(f"{line}  [profiles: {profiles}{runtime}]")
            shown += 1
    if not shown:
        raise ConfigError(f"no study matches {pattern!r}; `bioswim list` shows them all")
    return 0


def run_command(overrides: list[str], config_dirs: list[Path], argv: list[str], flags: argparse.Namespace) -> int:
    """Plan and validate the sweep, run it through Hydra, aggregate the study folder, print the claims."""
    from bioswim.study_runner import StudyRunner

    runner = StudyRunner(config_dirs, flags.rerun_stale, flags.force, flags.allow_large)
    outcome, study_dir = runner.run(overrides, ["bioswim", *argv])
    print_outcome(study_dir, outcome)
    return 0 if outcome.all_ok() else 1


def reproduce_command(words: list[str], outputs: Path, config_dirs: list[Path], flags: argparse.Namespace) -> int:
    """Run the named studies (default: every one) at their profiles, skipping finished runs; write REPRODUCTION.md.

    With `--dry-run`, each study's line of what would run, and nothing written.
    """
    from bioswim.records import write_atomic
    from bioswim.reproduction import REPRODUCTION, read_request, render_reproduction
    from bioswim.study_runner import StudyRunner

    asked = read_request(words)
    runner = StudyRunner(config_dirs, flags.rerun_stale, flags.force)
    if flags.dry_run:
        print("\n".join(runner.reproduce_dry_run(asked, outputs)))
        return 0
    results, all_ok = runner.reproduce(asked, outputs, print_outcome)
    write_atomic(outputs / REPRODUCTION, render_reproduction(results, asked.profile, outputs, not asked.names))
    print(f"\nreproduction: {outputs / REPRODUCTION}")
    return 0 if all_ok else 1


def report_command(path: Path) -> int:
    """Rebuild a study folder's summary, claims, figures and report; print the claims.

    A study that is running keeps its own files: its partial report goes to PATH/partial/.
    """
    from bioswim.lock import lock_holder
    from bioswim.study import aggregate, study_outcome

    if path.is_dir() and not os.access(path, os.W_OK):  # a read-only folder (or file system): read, write nothing
        print(f"bioswim: {path} is read-only: its claims are shown here, nothing is written", file=sys.stderr)
        outcome = study_outcome(path)
        print_outcome(path, outcome, report=False)
        return 0 if outcome.all_ok() else 1
    holder = lock_holder(path) if path.is_dir() else None
    out = None if holder is None else path / "partial"
    if out is not None:
        print(f"bioswim: {path} is running (pid {holder}): its partial report goes to {out}/", file=sys.stderr)
    outcome = aggregate(path, out)
    print_outcome(path, outcome, report_dir=out)
    return 0 if outcome.all_ok() else 1


def export_command(path: Path, table_format: str, force: bool) -> int:
    """Write a study folder's tables; a running study's go to PATH/partial/, a read-only folder gets none."""
    from bioswim.export import export_tables
    from bioswim.lock import lock_holder

    if path.is_dir() and not os.access(path, os.W_OK):
        raise ConfigError(f"{path} is read-only: its tables cannot be written there; copy the folder and export that")
    holder = lock_holder(path) if path.is_dir() else None
    out = path if holder is None else path / "partial"
    if holder is not None:
        print(f"bioswim: {path} is running (pid {holder}): its partial tables go to {out}/", file=sys.stderr)
    for written in export_tables(path, table_format, out, force):
        print(written)
    return 0


def render_command(run_dir: Path, out: Path | None, fps: float) -> int:
    """Write the animation of a run's evaluation episode."""
    from bioswim.render import render_run

    out = out or run_dir / "episode.gif"
    if out.suffix.lower() not in (".gif", ".mp4"):
        raise ConfigError(f"--out {out}: give a .gif or .mp4 file")
    if not (math.isfinite(fps) and FPS_RANGE[0] <= fps <= FPS_RANGE[1]):
        raise ConfigError(f"--fps {fps:g}: must be from {FPS_RANGE[0]:g} to {FPS_RANGE[1]:g}")
    blocking = next((folder for folder in out.parents if folder.exists()), None)
    if out.is_dir() or (blocking is not None and not blocking.is_dir()):
        raise ConfigError(f"--out {out}: {out if out.is_dir() else blocking} is not a folder to write the file into")
    frames, written, control_dt_s = render_run(run_dir, out, fps=fps)
    capped = f" (one frame per {control_dt_s:g}-s control step at most: --fps {fps:g} cannot be met)"
    print(f"{out}: {frames} frames at {written:.3g} fps{capped if written < 0.99 * fps else ''}")
    return 0


SHOWN_FAILURES = 10  # failed runs the console names one by one; the report lists them all


def failure_lines(study_dir: Path, outcome) -> list[str]:
    """One line per run that did not finish: its status, its error's first line and where its error.log is."""
    runs = outcome.runs()
    failed = runs[runs["status"] != "ok"]
    lines = []
    for _, row in failed.head(SHOWN_FAILURES).iterrows():
        error = str(row.get("error", "") or "").strip().splitlines()
        log = study_dir / "runs" / row["run"] / "error.log"
        where = f"  ({log})" if log.is_file() else ""
        lines.append(f"  {row['status']}: {row['run']}: {error[0] if error else 'no error recorded'}{where}")
    if len(failed) > SHOWN_FAILURES:
        lines.append(f"  ... and {len(failed) - SHOWN_FAILURES} more (report.md lists every run that did not finish)")
    return lines


def print_outcome(study_dir: Path, outcome, report: bool = True, report_dir: Path | None = None) -> None:
    """The profile, the runs that did not finish, the claims (the paper's, then bioswim's own), the report's path.

    `report_dir` is where the report went when not into the study folder (a running study's partial/).
    """
    print(f"\n{outcome.spec.name} [profile {outcome.profile}: {outcome.spec.profile_description(outcome.profile)}]")
    print(f"{outcome.counts_text()} in {study_dir}")
    for line in failure_lines(study_dir, outcome):
        print(line)
    width = max((len(c["id"]) for c in outcome.claims), default=5)
    for claim in sorted(outcome.claims, key=lambda c: c["kind"] != "paper"):
        own = "  (bioswim's own check)" if claim["kind"] == "bioswim" else ""
        print(f"  {claim['verdict'].upper():<12}  {claim['id']:<{width}}  {claim['text']}{own}")
    if report:
        print(f"report: {(report_dir or study_dir) / 'report.md'}")
