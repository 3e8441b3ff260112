"""Issue 8's figures: fish_speed through joblib on 2 cores against sequential, and `bioswim reproduce` smoke.

Each is a whole `bioswim` process into a fresh folder.

Target: joblib ≥ 1.7× faster than sequential (reached by the launch, not by the whole process: its serial
start-up, validation and report are about a third of a 6-s sweep); also measured: the local launcher's
forked workers (n_jobs=2).
Both the whole process (planning, which validates every run, and the report are serial) and the launch alone
(the runs themselves) are timed.
(What bioswim adds per run is bench/fish_speed_study.py's figure.)
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

BIOSWIM = Path(sys.executable).with_name("bioswim")


def wall(*args: str) -> float:
    """Seconds a bioswim command takes, output discarded."""
    start = time.perf_counter()
    subprocess.run([str(BIOSWIM), *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def launch_time(folder: Path, *overrides: str) -> float:
    """Seconds of the sweep's launch alone, in this process, planned and validated before as `bioswim run` does.

    As there, joblib's workers start while the jobs are validated.
    """
    from bioswim.study_runner import StudyRunner, launch_hydra

    plan = StudyRunner([]).plan(["study=fish_speed", *overrides, f"hydra.sweep.dir={folder}"])
    plan.write(["bench"])
    start = time.perf_counter()
    launch_hydra(plan.hydra_argv(), [])
    return time.perf_counter() - start


def main() -> None:
    """Print the joblib/sequential ratio and the reproduce time."""
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        sequential = wall("run", "study=fish_speed", f"hydra.sweep.dir={root / 'sequential'}")
        reference = (root / "sequential" / "summary.csv").read_bytes()
        for name, launcher in (("joblib", "hydra/launcher=joblib"), ("forked", "hydra.launcher.n_jobs=2")):
            parallel = wall("run", "study=fish_speed", launcher, f"hydra.sweep.dir={root / name}")
            same = (root / name / "summary.csv").read_bytes() == reference
            print(f"fish_speed (312 runs), whole process: sequential {sequential:.1f} s, {launcher} on 2 cores "
                  f"{parallel:.1f} s: {sequential / parallel:.2f}× (target ≥ 1.7×); same summary: {same}")  # fmt: skip
        sequential = launch_time(root / "launch-sequential")
        for name, launcher in (("joblib", "hydra/launcher=joblib"), ("forked", "hydra.launcher.n_jobs=2")):
            parallel = launch_time(root / f"launch-{name}", launcher)
            print(f"fish_speed (312 runs), the launch alone: sequential {sequential:.2f} s, {launcher} "
                  f"{parallel:.2f} s: {sequential / parallel:.2f}×")  # fmt: skip
        reproduce = wall("reproduce", "profile=smoke", "--outputs", str(root / "reproduction"))
        print(f"bioswim reproduce profile=smoke (every study): {reproduce:.1f} s")


if __name__ == "__main__":
    main()
