"""A study folder: gather the run records, aggregate them, check the claims, draw figures, write the report.

Everything here is computed from the records on disk (`runs/*/result.json` and the study file copied into
the folder), so `bioswim report PATH` rebuilds exactly what the end of a sweep wrote.
"""

from __future__ import annotations

import inspect
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from bioswim.analysis.claims import ClaimResult, runs_in, select_rows, threshold_text
from bioswim.analysis.figure_files import figure_mark, figure_title, placeholder_figure
from bioswim.analysis.statistics import HOLDS, INCONCLUSIVE
from bioswim.config import import_target
from bioswim.deviations import Deviation, as_run, study_deviations
from bioswim.errors import ConfigError
from bioswim.files import read_yaml
from bioswim.provenance import PROVENANCE
from bioswim.records import CONFIG, PLAN, STUDY_COPY, json_safe, loaded_result, name_parts, read_plan, write_atomic
from bioswim.report import FIGURES, render_report
from bioswim.sweep.study_spec import StudySpec, load_study
from bioswim.wording import counted

SUMMARY = "summary.csv"
CLAIMS = "claims.json"
VALUES = "values.json"
REPORT = "report.md"


@dataclass
class StudyRecords:
    """A study folder's records as plots read them: the summary, and each run's tables by name."""

    folder: Path
    summary: pd.DataFrame

    def table(self, run: str, name: str = "metrics") -> pd.DataFrame:
        """A run's NAME.csv (metrics.csv by default)."""
        return pd.read_csv(self.folder / "runs" / run / f"{name}.csv")


@dataclass
class StudyOutcome:
    """What a study folder holds after aggregation."""

    spec: StudySpec
    summary: pd.DataFrame
    claims: list[dict[str, Any]]
    values: list[dict[str, Any]] = field(default_factory=list)
    profile: str = "full"
    deviations: list[Deviation] = field(default_factory=list)
    commits: dict[str, list[str]] = field(default_factory=dict)

    def runs(self) -> pd.DataFrame:
        """One row per run (the summary may hold several per run: the points of a batch it swept itself)."""
        return self.summary.drop_duplicates("run") if "run" in self.summary else self.summary

    def counts(self) -> dict[str, int]:
        """Runs by status."""
        return {str(k): int(v) for k, v in self.runs()["status"].value_counts().sort_index().items()}

    def counts_text(self) -> str:
        """'9 runs (1 failed, 8 ok)', or '1 run (1 ok)'."""
        by_status = ", ".join(f"{n} {status}" for status, n in self.counts().items())
        return f"{counted(len(self.runs()), 'run')} ({by_status})"

    def all_ok(self) -> bool:
        """True when every planned run finished `ok`."""
        return bool((self.summary["status"] == "ok").all()) and not self.summary.empty


def column_names(keys: list[str]) -> dict[str, str]:
    """Summary column for each swept key: its last component (algo.frequency_hz → frequency_hz) when unique."""
    leaves = [k.rsplit(".", 1)[-1] for k in keys]
    return {k: (leaf if leaves.count(leaf) == 1 else k) for k, leaf in zip(keys, leaves, strict=True)}


def read_results(study_dir: Path, plan: dict[str, Any]) -> dict[str, dict[str, Any] | None]:
    """Each planned run's result.json, read once for the summary and the commits.

    None where a run has none; a record that cannot be trusted is a `corrupt` result naming why, and the rest
    are aggregated.
    """
    results = {}
    for name in plan["runs"]:
        result, problem = loaded_result(study_dir / "runs" / name)
        if problem is not None:  # the console and report.md list it beside the failed runs
            result = {"params": params_of_name(name), "status": "corrupt", "metrics": {}, "error": problem}
        results[name] = result
    return results


def params_of_name(name: str) -> dict[str, Any]:
    """A run's swept values read back from its folder name (`key=value,...`)."""
    return {k: yaml.safe_load(v) for k, v in (part.split("=", 1) for part in name_parts(name))}


def collect(
    study_dir: Path,
    results: dict[str, dict[str, Any] | None],
    keys: list[str],
    rows_table: str | None = None,
    columns: dict[str, str] | None = None,
) -> pd.DataFrame:
    """One row per planned run: swept keys, seed, status, final metrics (tidy; sorted by the swept keys).

    With `rows_table`, a run that ended `ok` gives one row per row of its table of that name (the points of a
    batch it swept itself), each with the run's swept keys and metrics beside the table's columns.
    """
    rows = []
    for name, result in results.items():
        if result is None:
            result = {"params": params_of_name(name), "status": "missing", "metrics": {}, "error": "no result.json"}
        rows.append({**result, "run": name})
    found = {k for row in rows for k in row.get("params", {})}
    keys = [k for k in keys if k in found] + sorted(found - set(keys))
    names = {**column_names(keys), **(columns or {})}
    records = []
    for row in rows:
        head = {names[k]: row.get("params", {}).get(k) for k in keys if k != "seed"}
        head["seed"] = row.get("seed", row.get("params", {}).get("seed"))
        metrics = row.get("metrics") or {}
        tail = {"error": row.get("error", ""), "run": row["run"]}
        points = read_points(study_dir / "runs" / row["run"], rows_table) if row["status"] == "ok" else None
        if not points:
            records.append({**head, "status": row["status"], **metrics, **tail})
            continue
        for point in points:  # a point's own values stand where the run's metrics have the same name
            rest = {k: v for k, v in metrics.items() if k not in point}
            records.append({**head, **point, "status": row["status"], **rest, **tail})
    summary = pd.DataFrame.from_records(records)
    sort_keys = [c for c in [*(names[k] for k in keys if k != "seed"), "seed"] if c in summary]
    return summary.sort_values(sort_keys, kind="stable").reset_index(drop=True) if sort_keys else summary


def read_points(run_dir: Path, table: str | None) -> list[dict[str, Any]] | None:
    """The rows of a run's table as records, or None when there is no such table."""
    if table is None or not (run_dir / f"{table}.csv").is_file():
        return None
    return pd.read_csv(run_dir / f"{table}.csv").to_dict("records")


def accepted(function, kwargs: dict[str, Any], deterministic: bool) -> dict[str, Any]:
    """A check's arguments, with `deterministic` added where the study is and the check takes it."""
    if deterministic and "deterministic" in inspect.signature(function).parameters:
        return {"deterministic": True, **kwargs}
    return kwargs


def planned_runs(summary: pd.DataFrame, where: dict[str, Any] | None) -> int:
    """How many planned runs a claim's row selection covers (finished or not)."""
    try:
        rows = select_rows(summary, where)
    except KeyError:
        rows = summary
    return runs_in(rows)


def check_claims(spec: StudySpec, summary: pd.DataFrame) -> list[dict[str, Any]]:
    """Decide each claim of the study from the summary: its verdict, statistic and interval beside the paper's."""
    claims = []
    for claim in spec.claims:
        function = import_target(claim.check.target)
        kwargs = claim.check.kwargs()
        try:
            result: ClaimResult = function(summary, **accepted(function, kwargs, spec.deterministic is not None))
        except KeyError as exc:  # a column no finished run wrote: nothing to decide the claim on
            name = claim.check.target.rsplit(".", 1)[-1]
            threshold = threshold_text(kwargs["op"], kwargs["threshold"]) if {"op", "threshold"} <= set(kwargs) else ""
            result = ClaimResult(name, f"no finished run has {exc}", INCONCLUSIVE, threshold)
        measured = json_safe(result.measured)
        claims.append(
            {
                "id": claim.id,
                "kind": claim.kind,
                "text": claim.text,
                "figure": claim.figure,
                "paper": claim.paper,
                "paper_value": json_safe(claim.paper_value),
                "threshold": result.threshold,
                "tolerance": claim.tolerance.model_dump() if claim.tolerance else None,
                "looser": claim.looser,
                "statistic": result.statistic,
                "interval": intervals_of(measured),
                "measured": measured,
                "n_runs_planned": planned_runs(summary, kwargs.get("where")),
                "n_runs_used": int(result.n_runs_used),
                "verdict": result.verdict,
                "ok": result.verdict == HOLDS,
                "expected": result.expected,
            }
        )
    return claims


def intervals_of(measured: Any) -> dict[str, list[float]] | None:
    """The 95% interval of each group that has one."""
    if not isinstance(measured, dict):
        return None
    found = {k: v["interval"] for k, v in measured.items() if isinstance(v, dict) and "interval" in v}
    return found or None


def measure_values(spec: StudySpec, summary: pd.DataFrame) -> list[dict[str, Any]]:
    """The values the paper only reports, measured beside the paper's."""
    values = []
    for value in spec.values:
        try:
            measured = import_target(value.measure.target)(summary, **value.measure.kwargs())
        except KeyError as exc:
            measured = f"no finished run has {exc}"
        entry = value.model_dump(exclude={"measure"})
        values.append({**json_safe(entry), "measured": json_safe(measured)})
    return values


def run_commits(results: dict[str, dict[str, Any] | None]) -> dict[str, list[str]]:
    """The finished runs of each code version (commit) that ran them; 'not recorded' for older records."""
    commits: dict[str, list[str]] = {}
    for name, result in results.items():
        if result is not None:
            commits.setdefault(result.get("git_commit") or "not recorded", []).append(name)
    return commits


def deviations_as_run(study_dir: Path, spec: StudySpec, plan: dict[str, Any], results: dict) -> list[Deviation]:
    """The register of the tagged config values of the study's profile that ran, as its finished runs used them."""
    configs = [read_yaml(study_dir / "runs" / name / CONFIG) for name, result in results.items() if result]
    return as_run(study_deviations(spec.resolved(plan["profile"])), configs)


def study_outcome(study_dir: Path) -> StudyOutcome:
    """What a study folder's records say: its summary, claims, values and deviations; nothing is written."""
    plan, spec, results, summary = study_records(study_dir)
    return StudyOutcome(
        spec, summary, check_claims(spec, summary), measure_values(spec, summary), plan["profile"],
        deviations_as_run(study_dir, spec, plan, results), run_commits(results),
    )  # fmt: skip


def study_records(study_dir: Path) -> tuple[dict[str, Any], StudySpec, dict[str, Any], pd.DataFrame]:
    """A study folder's plan, its study file (the copy in the folder), its runs' records and their summary."""
    if not (study_dir / PLAN).is_file() or not (study_dir / STUDY_COPY).is_file():
        raise ConfigError(f"{study_dir}: not a study folder (no {PLAN} and {STUDY_COPY}); run a study into it first")
    plan = read_plan(study_dir)
    spec = load_study(study_dir / STUDY_COPY, name=plan["study"])
    results = read_results(study_dir, plan)
    return plan, spec, results, collect(study_dir, results, plan.get("keys", []), spec.summary_rows, spec.columns)


def aggregate(study_dir: Path, out_dir: Path | None = None) -> StudyOutcome:
    """Write summary.csv, claims.json, figures/ and report.md from the records of a study folder (into out_dir)."""
    plan, spec, results, summary = study_records(study_dir)
    out_dir = study_dir if out_dir is None else out_dir
    out_dir.mkdir(exist_ok=True)
    profile = plan["profile"]  # written into each table, so that a file read apart says the budget behind it
    write_atomic(out_dir / SUMMARY, summary.assign(profile=profile).to_csv(index=False, float_format=repr_float))
    claims = check_claims(spec, summary)
    write_atomic(out_dir / CLAIMS, json_records([{"profile": profile, **claim} for claim in claims]))
    values = measure_values(spec, summary)
    write_atomic(out_dir / VALUES, json_records([{"profile": profile, **value} for value in values]))
    records = StudyRecords(study_dir, summary)
    with figure_mark(None if profile == "full" else f"profile: {profile}"):
        for figure in spec.figures:
            path = out_dir / FIGURES / figure.file
            with figure_title(figure.title):
                try:
                    import_target(figure.plot.target)(records, path, **figure.plot.kwargs())
                except KeyError as exc:  # a column no finished run wrote: say so in the figure's place
                    placeholder_figure(path, f"not drawn: no finished run has {exc}")
    deviations = deviations_as_run(study_dir, spec, plan, results)
    outcome = StudyOutcome(spec, summary, claims, values, profile, deviations, run_commits(results))
    write_atomic(out_dir / REPORT, render_report(plan, outcome, read_provenance(study_dir)))
    return outcome


def json_records(records: list[dict[str, Any]]) -> str:
    """Records as the study folder's JSON files hold them: indented, Unicode kept, a final newline."""
    return json.dumps(records, indent=1, ensure_ascii=False) + "\n"


def repr_float(value: float) -> str:
    """Floats in CSV at full precision, so that equal runs give byte-identical summaries."""
    return repr(float(value))


def read_provenance(study_dir: Path) -> dict[str, Any] | None:
    """The study folder's provenance.json (versions, commit, machine, times), or None."""
    try:
        record = json.loads((study_dir / PROVENANCE).read_text())
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None
