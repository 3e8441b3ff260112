"""`bioswim export PATH --tables latex|csv`: a study folder's tables as files ready for a paper, in PATH/tables/.

The claims (the paper's value, the threshold, what was measured with its interval and runs, the verdict), the
values the paper only reports, and each table the study file names, as report.md shows them, computed from the
records. LaTeX is written by pandas' Styler (booktabs rules, text escaped, numbers to 4 significant digits),
CSV by pandas at full precision. Only PATH/tables/ is written; a running study's go to PATH/partial/tables/. A
table edited there since export wrote it is not replaced without --force.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pandas as pd

from bioswim.errors import ConfigError
from bioswim.records import bytes_digest, file_digest, write_atomic
from bioswim.report import claim_cells, format_measured, study_tables
from bioswim.study import StudyOutcome, study_outcome

FORMATS = {"latex": ".tex", "csv": ".csv"}  # --tables choices and their files' suffixes
UNICODE_LATEX = {  # the symbols bioswim's tables use, for pdfLaTeX (which has no glyph table for them)
    "≤": r"$\leq$", "≥": r"$\geq$", "±": r"$\pm$", "×": r"$\times$", "−": r"$-$", "≈": r"$\approx$",
    "°": r"$^\circ$", "—": "---", "–": "--", "µ": r"$\mu$", "μ": r"$\mu$", "Φ": r"$\Phi$", "φ": r"$\phi$",
    "π": r"$\pi$", "τ": r"$\tau$", "ω": r"$\omega$", "α": r"$\alpha$", "σ": r"$\sigma$", "ψ": r"$\psi$",
    "∈": r"$\in$", "≠": r"$\neq$", "∞": r"$\infty$", "→": r"$\to$", "·": r"$\cdot$", "²": r"$^2$", "³": r"$^3$",
    "½": r"$\frac{1}{2}$", "√": r"$\surd$", "∼": r"$\sim$", "Δ": r"$\Delta$", "Ω": r"$\Omega$", "β": r"$\beta$",
    "γ": r"$\gamma$", "δ": r"$\delta$", "ε": r"$\varepsilon$", "η": r"$\eta$", "θ": r"$\theta$",
    "κ": r"$\kappa$", "λ": r"$\lambda$", "ν": r"$\nu$", "ρ": r"$\rho$", "ζ": r"$\zeta$", "ξ": r"$\xi$",
    "“": "``", "”": "''", "‘": "`", "’": "'", "…": r"\ldots{}", "′": "'", "″": "''",
}  # fmt: skip
CLAIM_COLUMNS = (
    "claim", "kind", "figure", "text", "the paper", "paper value", "threshold", "measured (95% interval)", "runs",
    "verdict",
)  # fmt: skip
TABLES = "tables"  # the folder the tables go to, inside the study folder
EXPORTED = ".exported.json"  # in TABLES: the digest of each file export wrote, so an edited one is not replaced


def claims_frame(claims: list[dict]) -> pd.DataFrame:
    """One row per claim: id, kind, figure, what it says, the paper's words and value, threshold, measured, verdict."""
    rows = []
    for claim in claims:
        cells = claim_cells(claim)
        shown = (cells["paper value"], cells["threshold"], cells["measured"], cells["runs"])
        quoted = claim["paper"] or "— (bioswim's own check)"
        rows.append((claim["id"], claim["kind"], claim["figure"], claim["text"], quoted, *shown, claim["verdict"]))
    return pd.DataFrame(rows, columns=list(CLAIM_COLUMNS))


def values_frame(values: list[dict]) -> pd.DataFrame:
    """One row per value the paper only reports: the paper's beside the measured one."""
    rows = [
        {
            "value": value["id"],
            "figure": value["figure"],
            "paper value": format_measured(value["paper_value"]),
            "measured": format_measured(value["measured"]),
        }
        for value in values
    ]
    return pd.DataFrame(rows)


def export_frames(outcome: StudyOutcome) -> dict[str, tuple[str, pd.DataFrame]]:
    """The study's tables by file name: (title, table), the claims first, then the values, then the study's own."""
    spec = outcome.spec
    name = spec.name if outcome.profile == "full" else f"{spec.name} (profile {outcome.profile})"  # not paper scale
    tables = {"claims": (f"{name}: claims ({spec.figure})", claims_frame(outcome.claims))}
    if outcome.values:
        tables["values"] = (f"{name}: values the paper reports", values_frame(outcome.values))
    for number, (title, table) in enumerate(study_tables(spec, outcome.summary), start=1):
        if isinstance(table, pd.DataFrame):  # a table no finished run could fill is left out (report.md says why)
            tables[f"table_{number}_{slug(title)}"] = (f"{name}: {title}", table)
    return tables


def slug(title: str) -> str:
    """A file-name part from a title: lower case words joined by underscores, at most 40 characters."""
    return re.sub(r"[^a-z0-9]+", "_", title.lower()).strip("_")[:40].rstrip("_") or "table"


def latex(title: str, table: pd.DataFrame) -> str:
    """A table as a LaTeX table environment with booktabs rules, its title as the caption, text and symbols escaped."""
    numbers = [c for c in table.columns if table[c].dtype.kind == "f"]
    styler = table.style.hide(axis="index").format(escape="latex").format_index(escape="latex", axis=1)
    styler = styler.format("{:.4g}", subset=numbers, na_rep="")
    text = styler.to_latex(caption=title.replace("_", r"\_"), hrules=True, position_float="centering")
    return "".join(UNICODE_LATEX.get(character, character) for character in text) + "\n"


def export_tables(study_dir: Path, table_format: str, out_dir: Path, force: bool = False) -> list[Path]:
    """Write the study's tables in table_format (latex or csv) into out_dir/tables/; return the files written.

    A file there that export did not write, or that changed since it did (a table edited for a paper), is kept
    and the export refused unless `force`; export's own files are rewritten from the records.
    """
    if table_format not in FORMATS:
        raise ConfigError(f"--tables {table_format}: allowed: {', '.join(FORMATS)}")
    folder = out_dir / TABLES
    if folder.exists() and not folder.is_dir():
        raise ConfigError(f"{folder} is a file, not a folder for the tables: kept; move it and export again")
    outcome = study_outcome(study_dir)
    texts = {  # a CSV has no caption: its profile goes in a column, as in summary.csv
        folder / f"{name}{FORMATS[table_format]}": (
            latex(title, table)
            if table_format == "latex"
            else table.assign(profile=outcome.profile).to_csv(index=False, lineterminator="\n")
        )
        for name, (title, table) in export_frames(outcome).items()
    }
    blocked = next((path for path in texts if path.is_dir()), None)
    if blocked is not None:
        raise ConfigError(f"{blocked} is a folder where a table goes: kept; move it and export again")
    written_before = exported_digests(folder)
    if not force:
        check_not_edited([path for path in texts if path.exists()], written_before)
    folder.mkdir(parents=True, exist_ok=True)
    for path, text in texts.items():
        data = text.encode()
        write_atomic(path, data)
        written_before[path.name] = bytes_digest(data)
    write_atomic(folder / EXPORTED, json.dumps(written_before, indent=1, sort_keys=True) + "\n")
    return list(texts)


def exported_digests(folder: Path) -> dict[str, str]:
    """The digests of the files export wrote into folder, by name (none where it wrote none or lost its list)."""
    try:
        digests = json.loads((folder / EXPORTED).read_text())
    except (OSError, ValueError):
        return {}
    return {str(k): str(v) for k, v in digests.items()} if isinstance(digests, dict) else {}


def check_not_edited(existing: list[Path], written_before: dict[str, str]) -> None:
    """Refuse to replace a file that export did not write, or that changed since it did."""
    for path in existing:
        try:
            same = path.is_file() and written_before.get(path.name) == file_digest(path)
        except OSError:  # unreadable: not known to be export's own
            same = False
        if not same:
            raise ConfigError(f"{path} was not written by export or has changed since: kept; --force replaces it")
