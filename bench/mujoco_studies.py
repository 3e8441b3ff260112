"""Wall time of the MuJoCo studies at paper scale, each a whole `bioswim run` process (issues 5 and 20).

Targets: `ubot_pgpe` (2 tails × 3 repeats) ≤ 10 minutes; `fish_mujoco_sweep` ≤ 1 minute; `fish_mujoco_fit`
(5 stiffnesses, each recorded, fitted and swept) ≤ 5 minutes. `python bench/mujoco_studies.py NAME ...` times
only the named studies.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

BIOSWIM = Path(sys.executable).with_name("bioswim")
STUDIES = {"fish_mujoco_sweep": 60.0, "fish_mujoco_fit": 300.0, "ubot_pgpe": 600.0}


def main() -> None:
    """Run each study into a fresh folder and print its wall time against its target."""
    chosen = sys.argv[1:] or list(STUDIES)
    unknown = sorted(set(chosen) - set(STUDIES))
    if unknown:
        sys.exit(f"bench/mujoco_studies.py: unknown study {unknown[0]}; allowed: {', '.join(STUDIES)}")
    with tempfile.TemporaryDirectory() as folder:
        for study in chosen:
            target_s = STUDIES[study]
            start = time.perf_counter()
            command = [str(BIOSWIM), "run", f"study={study}", f"hydra.sweep.dir={Path(folder) / study}"]
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
            wall = time.perf_counter() - start
            print(f"{study} at paper scale: {wall:.1f} s  (target ≤ {target_s:.0f} s)")


if __name__ == "__main__":
    main()
