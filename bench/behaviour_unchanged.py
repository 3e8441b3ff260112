"""Is a refactor behaviour-preserving? Every study's summary.csv and claims.json, before and after, byte for byte.

    python bench/behaviour_unchanged.py capture [--profile smoke] DIR [STUDY ...]   # run the studies into DIR
    python bench/behaviour_unchanged.py compare BEFORE AFTER                         # exit 1 on any difference

`capture` runs each study (every study in studies/ unless named) with `bioswim run` into DIR/<study>, as a user
would; `compare` names each study whose files differ and prints the first differing lines.
"""

from __future__ import annotations

import argparse
import difflib
import subprocess
import sys
from pathlib import Path

BIOSWIM = Path(sys.executable).with_name("bioswim")
STUDIES = Path(__file__).resolve().parents[1] / "studies"
COMPARED = ("summary.csv", "claims.json")


def capture(folder: Path, profile: str, studies: list[str]) -> None:
    """Run each study under `profile` into folder/<study>."""
    for study in studies or sorted(path.stem for path in STUDIES.glob("*.yaml")):
        target = folder / study
        command = [str(BIOSWIM), "run", f"study={study}", f"profile={profile}", f"hydra.sweep.dir={target}"]
        done = subprocess.run(command, capture_output=True, text=True)
        print(f"{study}: exit {done.returncode}")
        if done.returncode not in (0, 1):
            sys.exit(f"{study} did not run:\n{done.stderr[-2000:]}")


def differences(before: Path, after: Path) -> list[str]:
    """One block per differing file: its name and the first lines of a unified diff."""
    found = []
    for study in sorted(path.name for path in before.iterdir() if path.is_dir()):
        for name in COMPARED:
            old, new = before / study / name, after / study / name
            if not new.exists():
                found.append(f"{study}/{name}: missing after")
            elif old.read_bytes() != new.read_bytes():
                diff = difflib.unified_diff(old.read_text().splitlines(), new.read_text().splitlines(), lineterm="")
                found.append(f"{study}/{name} differs:\n" + "\n".join(list(diff)[:12]))
    return found


def main() -> None:
    """Parse the command line and capture or compare."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("capture")
    run.add_argument("folder", type=Path)
    run.add_argument("studies", nargs="*")
    run.add_argument("--profile", default="smoke")
    check = commands.add_parser("compare")
    check.add_argument("before", type=Path)
    check.add_argument("after", type=Path)
    args = parser.parse_args()
    if args.command == "capture":
        capture(args.folder, args.profile, args.studies)
        return
    missing = [str(folder) for folder in (args.before, args.after) if not folder.is_dir()]
    if missing:
        sys.exit(f"no such folder: {', '.join(missing)} (run `capture` into it first)")
    found = differences(args.before, args.after)
    print("\n".join(found) or f"identical: {', '.join(COMPARED)} of every study")
    sys.exit(1 if found else 0)


if __name__ == "__main__":
    main()
