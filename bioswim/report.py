"""report.md of a study folder: the profile, the claims beside the paper's values, the departures, the figures."""

from __future__ import annotations

import math
from typing import Any

import pandas as pd

from bioswim.config import import_target
from bioswim.papers import title as paper_title
from bioswim.wording import counted

FIGURES = "figures"  # figures/ of a study folder (the report links them)
VERDICT_WORDS = {"holds": "hold", "fails": "fail", "inconclusive": "inconclusive"}
KIND_TITLES = {"paper": "The paper's claims", "bioswim": "bioswim's own checks (the paper does not make them)"}


def render_report(plan: dict[str, Any], outcome, record: dict[str, Any] | None = None) -> str:
    """report.md: profile, what was run, claims, values, departures from the paper, tables, figures, provenance."""
    spec = outcome.spec
    lines = [f"# {spec.name}: {spec.description}", "", profile_banner(spec, plan["profile"]), ""]
    named = f"*{paper_title(spec.paper)}* (`{spec.paper}`)" if paper_title(spec.paper) else f"`{spec.paper}`"
    lines += [f"Paper: {named}, {spec.figure}. {outcome.counts_text()}.", ""]
    lines += [f"Command: `{' '.join(plan['command'])}`"]
    if spec.deterministic:
        lines += ["", f"Deterministic: {spec.deterministic} (one run decides a claim)."]
    for kind, title in KIND_TITLES.items():
        claims = [c for c in outcome.claims if c["kind"] == kind]
        if claims:
            lines += ["", f"## {title}: {tally(claims, kind)}", "", *claims_table(claims)]
    if outcome.values:
        lines += ["", "## Values the paper reports (no claim)", "", *values_table(outcome.values)]
    lines += ["", *deviations_section(outcome.deviations)]
    lines += commits_section(outcome.commits)
    for title, table in study_tables(spec, outcome.summary):
        lines += ["", f"## {title}", "", markdown_table(table) if isinstance(table, pd.DataFrame) else table]
    for figure in spec.figures:
        lines += ["", f"## {figure.title}", "", f"![{figure.title}]({FIGURES}/{figure.file})", "", figure.caption]
    failed = outcome.summary[outcome.summary["status"] != "ok"]
    if not failed.empty:
        lines += ["", "## Runs that did not finish", "", markdown_table(failed)]
    if record:
        lines += ["", "## Provenance", "", "| | |", "|---|---|"]
        lines += [
            f"| {key} | {' '.join(value) if isinstance(value, list) else value} |" for key, value in record.items()
        ]
    return "\n".join(lines) + "\n"


def study_tables(spec, summary: pd.DataFrame) -> list[tuple[str, pd.DataFrame | str]]:
    """Each table the study file names, by its title: the table, or why it could not be computed."""
    tables: list[tuple[str, pd.DataFrame | str]] = []
    for number, table_spec in enumerate(spec.tables, start=1):
        try:
            table = import_target(table_spec.target)(summary, **table_spec.kwargs())
        except KeyError as missing:  # a column no finished run wrote (every run failed, say)
            title = table_spec.kwargs().get("title") or f"Table {number}"
            tables.append((title, f"Not computed: no finished run has {missing}."))
            continue
        title = table.attrs.get("title", f"Table {number}")
        if table.index.name is not None:  # a table keyed by its rows (cross_table): the key is shown as a column
            table = table.reset_index()
        tables.append((title, table))
    return tables


def tally(claims: list[dict[str, Any]], kind: str) -> str:
    """'3 hold, 2 fail, 1 inconclusive' for the claims of a kind (paper or bioswim); '—' when there are none."""
    verdicts = [c["verdict"] for c in claims if c["kind"] == kind]
    if not verdicts:
        return "—"
    return ", ".join(f"{verdicts.count(v)} {word}" for v, word in VERDICT_WORDS.items())


def profile_banner(spec, profile: str) -> str:
    """The report's first line: which profile ran, and what it is."""
    return f"**Profile `{profile}`**: {spec.profile_description(profile)}."


def claims_table(claims: list[dict[str, Any]], figure_links: dict[str, str] | None = None) -> list[str]:
    """One row per claim: the paper's words and value, the threshold, what was measured (interval, n), verdict."""
    links = figure_links or {}
    head = "| claim | the paper | paper value | threshold | measured (95% interval, runs) | verdict |"
    rule = "|---|---|---|---|---|---|"
    if links:
        head, rule = head + " figure |", rule + "---|"
    rows = [head, rule]
    for claim in claims:
        paper = f"“{claim['paper']}” ({claim['figure']})" if claim["paper"] else claim["figure"]
        cells = claim_cells(claim)
        measured = f"{cells['measured']}; {cells['runs']} runs"
        row = f"| {claim['id']}: {cell(claim['text'])} | {cell(paper)} | {cell(cells['paper value'])} | "
        row += f"{cell(cells['threshold'])} | {cell(measured)} | **{claim['verdict']}** |"
        rows.append(row + (f" {links.get(claim['id'], '')} |" if links else ""))
    return rows


def claim_cells(claim: dict[str, Any]) -> dict[str, str]:
    """How a claim reads in every table (report.md, REPRODUCTION.md, export): paper value, threshold, measured, runs."""
    return {
        "paper value": format_measured(claim["paper_value"]),
        "threshold": claim["threshold"] + tolerance_text(claim),
        "measured": (f"{claim['statistic']}: " if claim.get("statistic") else "") + format_measured(claim["measured"]),
        "runs": f"{claim['n_runs_used']} of {claim['n_runs_planned']}",
    }


def tolerance_text(claim: dict[str, Any]) -> str:
    """The declared tolerance and why, and why a check stays looser than the paper, where the study says so."""
    text = ""
    if claim.get("tolerance"):
        text += f" (tolerance {format_measured(claim['tolerance']['value'])}: {claim['tolerance']['reason']})"
    if claim.get("looser"):
        text += f" (looser than the paper: {claim['looser']})"
    return text


def values_table(values: list[dict[str, Any]]) -> list[str]:
    """One row per reported value: the paper's words and value beside the measured one."""
    rows = ["| value | the paper | paper value | measured |", "|---|---|---|---|"]
    for value in values:
        paper = f"“{value['paper']}” ({value['figure']})"
        rows.append(
            f"| {value['id']}: {cell(value['text'])} | {cell(paper)} | {cell(format_measured(value['paper_value']))} | "
            f"{cell(format_measured(value['measured']))} |"
        )
    return rows


def deviations_section(deviations) -> list[str]:
    """'Where this model departs from the paper': every tagged value of the configs the study resolved."""
    lines = ["## Where this model departs from the paper", ""]
    if not deviations:
        return [*lines, "No config value of this study is tagged as changed, fitted or chosen."]
    lines += ["| config | key | value | tag | reason |", "|---|---|---|---|---|"]
    lines += [f"| `{d.config}` | `{d.key}` | {cell(d.value)} | {d.tag} | {cell(d.reason)} |" for d in deviations]
    return lines


def commits_section(commits: dict[str, list[str]]) -> list[str]:
    """A warning when the folder's finished runs come from more than one code version, naming them."""
    if len(commits) <= 1:
        return []
    lines = ["", "## Runs from more than one code version", ""]
    lines += ["This folder's finished runs were made by different commits (`bioswim run ... --rerun-stale` reruns", ""]
    lines += ["the runs of any but the current one):", ""]
    for commit, runs in commits.items():
        named = ", ".join(runs[:3]) + (", ..." if len(runs) > 3 else "")
        lines.append(f"- `{commit}`: {counted(len(runs), 'run')} ({named})")
    return lines


def cell(text: Any) -> str:
    """Text fit for one Markdown table cell."""
    return str(text).replace("|", "\\|").replace("\n", " ")


def format_measured(measured: Any) -> str:
    """A claim's measured value on one line: 'group: estimate [low, high] (n=3, t), verdict; ...'."""
    if isinstance(measured, dict) and "estimate" in measured:
        low, high = measured["interval"]
        if measured["method"] == "one run":
            interval = f" (one run{'' if measured['n'] else ', none'})"
        else:
            interval = f" [{low:.4g}, {high:.4g}] (n={measured['n']}, {measured['method']})"
        verdict = f", {measured['verdict']}" if "verdict" in measured else ""
        statistic = "" if measured.get("statistic", "mean") == "mean" else f"{measured['statistic']} "  # IQM, ...
        return f"{statistic}{measured['estimate']:.4g}{interval}{verdict}"
    if isinstance(measured, dict):
        return "; ".join(f"{k}: {format_measured(v)}" for k, v in measured.items())
    if isinstance(measured, list):
        return "[" + ", ".join(format_measured(v) for v in measured) + "]"
    if isinstance(measured, float):
        return f"{measured:.4g}" if math.isfinite(measured) else str(measured)
    return "—" if measured is None else str(measured)


def markdown_table(frame: pd.DataFrame) -> str:
    """A DataFrame as a Markdown table, numbers to 4 significant digits."""
    cells = [[f"{v:.4g}" if isinstance(v, float) else str(v) for v in row] for row in frame.itertuples(index=False)]
    header = "| " + " | ".join(map(str, frame.columns)) + " |"
    rule = "|" + "---|" * len(frame.columns)
    return "\n".join([header, rule, *("| " + " | ".join(row) + " |" for row in cells)])
