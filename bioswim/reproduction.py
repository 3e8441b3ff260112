"""What `bioswim reproduce` is asked (studies, profiles, a launcher), and outputs/REPRODUCTION.md: the scoreboard."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bioswim.errors import ConfigError
from bioswim.papers import title
from bioswim.provenance import now
from bioswim.report import cell, claims_table, tally
from bioswim.sweep.study_spec import SMOKE, SMOKE_CAVEAT, StudySpec

REPRODUCTION = "REPRODUCTION.md"
LAUNCHER_PREFIXES = ("hydra/launcher=", "hydra.launcher.")  # overrides that choose and size every study's launcher
ALLOWED = (
    "study names, profile=NAME, STUDY.profile=NAME (that study's profile), "
    "hydra/launcher=NAME and hydra.launcher.KEY=VALUE (every study's launcher)"
)


@dataclass
class ReproductionRequest:
    """What `bioswim reproduce` was asked to run: which studies, at which profiles, through which launcher."""

    names: list[str] = field(default_factory=list)  # the studies named (none: every study)
    profile: str = "full"  # the profile of every study not named in study_profiles
    study_profiles: dict[str, str] = field(default_factory=dict)  # study → its own profile
    launcher: list[str] = field(default_factory=list)  # Hydra's launcher overrides, given to every study

    def profile_of(self, study: str) -> str:
        """The profile a study runs at."""
        return self.study_profiles.get(study, self.profile)


def read_request(words: list[str]) -> ReproductionRequest:
    """The words after `bioswim reproduce` sorted into studies, profiles and launcher overrides."""
    read = ReproductionRequest()
    for word in words:
        key, equals, value = word.partition("=")
        if word.startswith(LAUNCHER_PREFIXES):
            read.launcher.append(word)
        elif not equals:
            read.names.append(word)
        elif key != "profile" and not key.endswith(".profile"):
            raise ConfigError(f"reproduce takes {ALLOWED}; got {word}")
        elif not value:
            raise ConfigError(f"{key}=: give a profile name (full, smoke, or one a study declares)")
        elif key == "profile":
            read.profile = value
        elif key == ".profile":
            raise ConfigError(f"{word}: name the study, STUDY.profile={value}")
        else:
            read.study_profiles[key.removesuffix(".profile")] = value
    outside = sorted(set(read.study_profiles) - set(read.names)) if read.names else []
    if outside:
        raise ConfigError(f"{outside[0]}.profile=...: {outside[0]} is not among the studies named; name it too")
    return read


def figure_numbers(text: str) -> list[str]:
    """The paper's figure numbers a text names, panels dropped: 'Fig. 5, 6b' and '(Fig. 10b, 11)' → 5, 6; 10, 11."""
    groups = re.findall(r"Figs?\.\s*(\d+[a-z]?(?:\s*(?:,|and|-|–)\s*\d+[a-z]?)*)", text)
    return [number for group in groups for number in re.findall(r"\d+", group)]


def figure_for(spec: StudySpec, paper_figure: str) -> str | None:
    """The study's figure file that reproduces a paper figure (its caption names it), else its first figure."""
    for number in figure_numbers(paper_figure):
        for figure in spec.figures:
            if number in figure_numbers(figure.caption):
                return figure.file
    for figure in spec.figures:  # a table, or a figure named otherwise: its words in the caption
        if paper_figure and paper_figure.split("-")[0] in figure.caption:
            return figure.file
    return spec.figures[0].file if spec.figures else None


def tally_of(results: list[dict[str, Any]], kind: str) -> str:
    """'3 hold, 2 fail, 1 inconclusive' for the claims of a kind over some studies' results."""
    return tally([c for r in results for c in r["claims"]], kind)


def title_of(profile: str, studies: list[str] | None = None) -> str:
    """The document's title; it names the studies when only some were asked for; smoke says it is no reproduction.

    `studies` are their labels as the document writes them: "`fish_drqv2` (profile `cpu`)".
    """
    named = "" if studies is None else ", ".join(studies)
    if profile == SMOKE:
        scope = named or "the four papers' studies"
        return f"# Smoke run of {scope} ({SMOKE_CAVEAT})"
    scope = f"some of the four papers' studies: {named}" if named else "the four papers"
    return f"# Reproduction of {scope}" + ("" if profile == "full" else f" (profile `{profile}`)")


def render_reproduction(results: list[dict[str, Any]], profile: str, outputs: Path, every_study: bool = True) -> str:
    """The markdown: a scoreboard of papers × verdicts, then per paper each study's claims, departures, figures."""
    papers = sorted({r["spec"].paper for r in results})
    heading = SMOKE if results and all(r["profile"] == SMOKE for r in results) else profile
    labels = [f"`{r['spec'].name}`" + own_profile(r, heading) for r in results]
    lines = [
        title_of(heading, None if every_study else labels),
        "",
        f"Profile `{profile}`, written {now()}. Each verdict is computed from its study's own records over its",
        "runs (the mean, the IQM from 10 runs; 95% intervals: a bootstrap from 5 runs, a t-interval below); a",
        "claim that fails is a result (see the study's report.md for what was measured and why). bioswim's own",
        "checks are counted apart.",
        "",
        "| paper | title | studies | the paper's claims | bioswim's checks |",
        "|---|---|---|---|---|",
    ]
    for paper in papers:
        rows = [r for r in results if r["spec"].paper == paper]
        names = ", ".join(f"`{r['spec'].name}`" + own_profile(r, profile) for r in rows)
        scores = f"{tally_of(rows, 'paper')} | {tally_of(rows, 'bioswim')}"
        lines.append(f"| `{paper}` | {title(paper)} | {names} | {scores} |")
    for paper in papers:
        lines += ["", f"## `{paper}`: {title(paper)}"]
        rows = [r for r in results if r["spec"].paper == paper]
        for result in rows:
            lines += study_section(result, outputs, profile)
        lines += ["", f"### Where the models of `{paper}` depart from the paper", ""]
        lines += paper_deviations(rows)
    return "\n".join(lines) + "\n"


def paper_deviations(rows: list[dict[str, Any]]) -> list[str]:
    """The tagged values a paper's studies ran: a row per value, with the studies that ran it (values differ)."""
    studies: dict[tuple[str, str, str, str], tuple[Any, list[str]]] = {}
    for result in rows:
        for d in result["deviations"]:
            studies.setdefault((d.config, d.key, d.value, d.tag), (d, []))[1].append(result["spec"].name)
    if not studies:
        return ["No config value of these studies is tagged as changed, fitted or chosen."]
    lines = ["| config | key | value | tag | studies | reason |", "|---|---|---|---|---|---|"]
    for d, names in studies.values():
        ran = ", ".join(names)
        lines.append(f"| `{d.config}` | `{d.key}` | {cell(d.value)} | {d.tag} | {ran} | {cell(d.reason)} |")
    return lines


def own_profile(result: dict[str, Any], profile: str) -> str:
    """' (profile cpu)' for a study run at another profile than the document's, else nothing."""
    return "" if result["profile"] == profile else f" (profile `{result['profile']}`)"


def short_commit(commit: str) -> str:
    """A commit as git abbreviates it (7 hex digits), '+dirty' kept; 'unknown' or 'not recorded' as they are."""
    sha, plus, dirty = commit.partition("+")
    is_hex = len(sha) == 40 and all(digit in "0123456789abcdef" for digit in sha)
    return sha[:7] + plus + dirty if is_hex else commit


def made_by(commits: dict[str, list[str]]) -> str:
    """', made at `c3980e0`' (or at several commits, with each one's runs) for a study's finished runs."""
    if len(commits) <= 1:
        return "".join(f", made at `{short_commit(commit)}`" for commit in commits)
    return ", made at " + ", ".join(f"`{short_commit(commit)}` ({len(runs)})" for commit, runs in commits.items())


def study_section(result: dict[str, Any], outputs: Path, profile: str) -> list[str]:
    """One study's claims (the paper's, then bioswim's) with a figure link each; its profile if not the document's."""
    spec, folder = result["spec"], Path(result["folder"])
    relative = folder.relative_to(outputs) if folder.is_relative_to(outputs) else folder
    lines = ["", f"### `{spec.name}`{own_profile(result, profile)}: {spec.description} ({spec.figure})", ""]
    made = made_by(result["commits"])
    lines += [f"{result['counts']}{made}, in `{relative}` ([report]({relative}/report.md))."]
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
