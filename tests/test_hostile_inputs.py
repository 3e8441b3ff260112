"""A hostile-input harness (issue 23, item 3): overrides, study files and fit tables drawn from their grammars.

Every case runs `bioswim` in this process and must end as the README promises: exit code 0, 1 or 2, no
exception escaping (no traceback), exactly one `bioswim: error:` line on exit 2, and nothing written. The
overrides and study files go through `bioswim run ... --dry-run`, which plans and validates exactly as a run
does and writes nothing. `make test` draws 240 cases; `make test-slow` draws 2,000 more.
"""

from __future__ import annotations

import contextlib
import copy
import io
import tempfile
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st

from bioswim.cli import main
from bioswim.config import STUDIES_DIR

NO_SHRINK = [Phase.explicit, Phase.reuse, Phase.generate]  # a failing case is shown as drawn: shrinking a CLI is slow
FAST = settings(max_examples=80, deadline=None, phases=NO_SHRINK, suppress_health_check=[HealthCheck.too_slow])
SLOW = settings(max_examples=700, deadline=None, phases=NO_SHRINK, suppress_health_check=[HealthCheck.too_slow])
STUDIES = ["fish_speed", "hexapod_depth", "hexapod_path"]  # cheap to plan: a dry run takes ≈ 0.15 s
KEYS = [
    "seed", "profile", "robot", "task", "algo", "evaluate", "robot.mass_kg", "robot.drag_coefficient",
    "robot.integrator", "robot.fin_natural_frequency_rad_s", "task.episode_s", "task.amplitude_deg",
    "algo.frequency_hz", "algo.waveform", "algo.phase_deg", "algo.yaw_gains", "algo.speed_m_s",
    "hydra.launcher.n_jobs", "hydra.sweep.subdir", "hydra.job.chdir", "robot.nope", "nope", "",
]  # fmt: skip
numbers = st.sampled_from(["0", "-1", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf", "0x10", "1_000", "2.5"])
words = st.sampled_from(["null", "true", "abc", "''", '""', "square", "exact", "[]", "{}", "[1,2]", "{a: 1}"])
grammar = st.sampled_from(
    ["range(0,3)", "range(5,1)", "range(1,5,0)", "range(0,1,-1)", "choice(1,2)", "shuffle(1,2)", "interval(0,1)",
     "glob(*)", "${robot.mass_kg}", "${nope}", "1,2", "1,1", "a,b", "'x,y'", "\\", "=", "${", "[", "]]"]
)  # fmt: skip
junk = st.text(alphabet=st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00"), max_size=12)
values = numbers | words | grammar | st.integers(-(2**70), 2**70).map(str) | st.floats().map(repr) | junk
prefixes = st.sampled_from(["", "", "", "+", "++", "~"])
overrides = st.builds(lambda p, k, v: f"{p}{k}={v}", prefixes, st.sampled_from(KEYS), values)


def bioswim(*argv: str) -> tuple[int, str]:
    """Run the CLI in this process: its exit code and stderr; an exception escaping it fails the case."""
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        try:
            code = main(list(argv))
        except SystemExit as exit_:  # argparse's own exit
            code = exit_.code if isinstance(exit_.code, int) else 1
    return code, err.getvalue()


def assert_as_promised(code: int, stderr: str, folder: Path) -> None:
    """The contract: exit 0, 1 or 2; no traceback; one error line on exit 2; nothing written under folder."""
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert code in (0, 1, 2), stderr[-2000:]
    assert "Traceback" not in stderr
    if code == 2:
        assert len([line for line in lines if line.startswith("bioswim: error:")]) == 1, stderr[-2000:]
        assert len(lines) == 1 or lines[0].startswith("usage:"), stderr[-2000:]  # argparse: usage, then the error
    assert not folder.exists() or not any(folder.iterdir()), sorted(p.name for p in folder.rglob("*"))


def dry_run(overrides_drawn: list[str], study: str) -> None:
    """`bioswim run study=... profile=smoke OVERRIDES --dry-run` into a scratch folder, held to the contract."""
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch) / "study"
        code, stderr = bioswim(
            "run", f"study={study}", "profile=smoke", *overrides_drawn, f"hydra.sweep.dir={folder}", "--dry-run"
        )
        assert_as_promised(code, stderr, folder)


@FAST
@given(st.lists(overrides, min_size=1, max_size=4), st.sampled_from(STUDIES))
def test_drawn_overrides_end_as_promised(drawn: list[str], study: str) -> None:
    dry_run(drawn, study)


@pytest.mark.slow
@SLOW
@given(st.lists(overrides, min_size=1, max_size=6), st.sampled_from(STUDIES))
def test_many_drawn_overrides_end_as_promised(drawn: list[str], study: str) -> None:
    dry_run(drawn, study)


BASE_STUDY = yaml.safe_load((STUDIES_DIR / "fish_speed.yaml").read_text())
yaml_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner, max_size=3),
    max_leaves=6,
)
study_paths = st.sampled_from(
    [["robot"], ["seeds"], ["sweep"], ["sweep", "algo.waveform"], ["claims"], ["claims", 0, "check"],
     ["claims", 0, "check", "_target_"], ["claims", 0, "check", "min_fraction"], ["figures", 0, "plot"],
     ["tables"], ["profiles", "smoke"], ["overrides"], ["deterministic"], ["paper"], ["nope"], ["values"]]
)  # fmt: skip


def mutated_study(edits: list[tuple[list, Any, bool]]) -> dict:
    """fish_speed's study file with each edit made: the value at a path replaced, or the key deleted."""
    study = copy.deepcopy(BASE_STUDY)
    for path, value, delete in edits:
        node = study
        for part in path[:-1]:
            if (isinstance(node, dict) and part in node) or (
                isinstance(node, list) and isinstance(part, int) and part < len(node)
            ):
                node = node[part]
            else:
                break
        else:
            last = path[-1]
            if isinstance(node, dict):
                if delete:
                    node.pop(last, None)
                else:
                    node[last] = value
            elif isinstance(node, list) and isinstance(last, int) and last < len(node):
                node[last] = value
    return study


def run_study_file(edits: list[tuple[list, Any, bool]]) -> None:
    """A mutated study file through a dry run, held to the contract."""
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / "mutant.yaml"
        path.write_text(yaml.safe_dump(mutated_study(edits), allow_unicode=True))
        folder = Path(scratch) / "study"
        code, stderr = bioswim("run", f"study={path}", "profile=smoke", f"hydra.sweep.dir={folder}", "--dry-run")
        assert_as_promised(code, stderr, folder)


edits = st.lists(st.tuples(study_paths, yaml_values, st.booleans()), min_size=1, max_size=3)


@FAST
@given(edits)
@example([(["overrides"], {"": "\x85"}, False)])  # found: an empty key's Hydra error, re-raised while explained
def test_drawn_study_files_end_as_promised(drawn: list[tuple[list, Any, bool]]) -> None:
    run_study_file(drawn)


@pytest.mark.slow
@SLOW
@given(edits)
def test_many_drawn_study_files_end_as_promised(drawn: list[tuple[list, Any, bool]]) -> None:
    run_study_file(drawn)


cells = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**9), 10**9).map(str),
    st.sampled_from(["", "nan", "abc", "1e308", "-0", '"1,5"', "1;2"]),
)
columns = st.lists(st.sampled_from(["speed_m_s", "drag_n", "run", "extra", ""]), min_size=0, max_size=4)


def fit_table(header: list[str], rows: list[list[str]]) -> None:
    """`bioswim fit drag TABLE --out OUT` on a drawn table, held to the contract."""
    with tempfile.TemporaryDirectory() as scratch:
        table = Path(scratch) / "drag.csv"
        table.write_text("\n".join(",".join(row) for row in [header, *rows]) + "\n")
        out = Path(scratch) / "out"
        code, stderr = bioswim("fit", "drag", str(table), "--out", str(out))
        assert code in (0, 1, 2) and "Traceback" not in stderr, stderr[-2000:]
        if code == 2:
            assert len([line for line in stderr.splitlines() if line.strip()]) == 1, stderr[-2000:]
        if code != 0:
            assert not out.exists()


@FAST
@given(columns, st.lists(st.lists(cells, min_size=0, max_size=4), max_size=12))
def test_drawn_fit_tables_end_as_promised(header: list[str], rows: list[list[str]]) -> None:
    fit_table(header, rows)


@pytest.mark.slow
@SLOW
@given(columns, st.lists(st.lists(cells, min_size=0, max_size=5), max_size=40))
def test_many_drawn_fit_tables_end_as_promised(header: list[str], rows: list[list[str]]) -> None:
    fit_table(header, rows)
