"""outputs/REPRODUCTION.md: a scoreboard of papers × verdicts, then every study's claims and departures."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bioswim.papers import title
from bioswim.provenance import now
from bioswim.report import claims_table, deviations_section, tally
from bioswim.sweep.study_spec import SMOKE, SMOKE_CAVEAT, StudySpec

REPRODUCTION = "REPRODUCTION.md"
# the four papers (../shared/seeds/): file → title (the hexapod paper's text has none: its subject stands in)


def figure_for(spec: StudySpec, paper_figure: str) -> str | None:
    """The study's figure file that reproduces a paper figure (its caption names it), else its first figure."""
    for figure in spec.figures:
        if paper_figure and paper_figure.split("-")[0] in figure.caption:
            return figure.file
    return spec.figures[0].file if spec.figures else None


def tally_of(results: list[dict[str, Any]], kind: str) -> str:
    """'3 hold, 2 fail, 1 inconclusive' for the claims of a kind over some studies' results."""
    return tally([c for r in results for c in r["claims"]], kind)


def title_of(profile: str) -> str:
    """The document's title: a smoke profile says that it is no reproduction."""
    if profile == SMOKE:
        return f"# Smoke run of the four papers' studies ({SMOKE_CAVEAT})"
    return "# Reproduction of the four papers" + ("" if profile == "full" else f" (profile `{profile}`)")


def render_reproduction(results: list[dict[str, Any]], profile: str, outputs: Path) -> str:
    """The markdown: a scoreboard of papers × verdicts, then per paper each study's claims, departures, figures."""
    papers = sorted({r["spec"].paper for r in results})
    lines = [
        title_of(profile),
        "",
        f"Profile `{profile}`, written {now()}. Each verdict is computed from its study's own records over its",
        "runs (95% intervals: a bootstrap from 5 runs, a t-interval below); a claim that fails is a result (see",
        "the study's report.md for what was measured and why). bioswim's own checks are counted apart.",
        "",
        "| paper | title | studies | the paper's claims | bioswim's checks |",
        "|---|---|---|---|---|",
    ]
    for paper in papers:
        rows = [r for r in results if r["spec"].paper == paper]
        names = ", ".join(f"`{r['spec'].name}`" for r in rows)
        scores = f"{tally_of(rows, 'paper')} | {tally_of(rows, 'bioswim')}"
        lines.append(f"| `{paper}` | {title(paper)} | {names} | {scores} |")
    for paper in papers:
        lines += ["", f"## `{paper}`: {title(paper)}"]
        rows = [r for r in results if r["spec"].paper == paper]
        for result in rows:
            lines += study_section(result, outputs)
        deviations = {(d.config, d.key): d for r in rows for d in r["deviations"]}
        lines += ["", f"### Where the models of `{paper}` depart from the paper", ""]
        lines += deviations_section(list(deviations.values()))[2:]
    return "\n".join(lines) + "\n"


def study_section(result: dict[str, Any], outputs: Path) -> list[str]:
    """One study's claims (the paper's, then bioswim's) with a figure link each."""
    spec, folder = result["spec"], Path(result["folder"])
    relative = folder.relative_to(outputs) if folder.is_relative_to(outputs) else folder
    lines = ["", f"### `{spec.name}`: {spec.description} ({spec.figure})", ""]
    lines += [f"{result['counts']}, in `{relative}` ([report]({relative}/report.md))."]
    links = {}
    for claim in result["claims"]:
        figure = figure_for(spec, claim["figure"])
        links[claim["id"]] = f"![{claim['figure']}]({relative}/figures/{figure})" if figure else ""
    for kind in ("paper", "bioswim"):
        claims = [c for c in result["claims"] if c["kind"] == kind]
        if claims:
            lines += ["", f"{'The paper' if kind == 'paper' else 'bioswim'}: {tally_of([result], kind)}", ""]
            lines += claims_table(claims, links)
    return lines
