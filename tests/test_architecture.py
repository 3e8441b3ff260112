"""The house rules of docs/ARCHITECTURE.md: each room imports only the rooms below it; small modules and functions.

Every import counts, the ones inside functions too. `make lint` runs this file.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# bottom to top: a room may import the rooms of the layers below its own, never its own layer's others or above
LAYERS = [
    {"wording", "work_threads"},  # counts in plain English, for messages and reports; threads sharing out a range
    {"errors", "quantities"},  # quantities: the typed physical quantities of config keys, with their ranges
    {"files"},  # every file read as UTF-8 YAML, JSON or CSV: a bad file is one line
    {"provenance", "config", "lock", "interrupts"},
    {"entries", "papers"},  # builds from conf/ what a _target_ names (imported by name); the papers' names
    {"records", "deviations"},
    {"robots"},  # physics only
    {"tasks"},
    {"control"},  # pure controllers
    {"learn"},  # pure learners in SB3's style
    {"fit"},
    {"evaluate"},  # below algos (DESIGN.md lists it above): every algorithm runs its episodes through it
    {"algos"},
    {"analysis"},
    {"sweep"},
    {"run"},
    {"render", "report", "status"},
    {"study", "reproduction"},
    {"study_runner", "export"},  # export: a study folder's tables as LaTeX or CSV
    {"cli"},
]
LAYER_OF = {room: level for level, rooms in enumerate(LAYERS) for room in rooms}
MAX_MODULE_LINES = 400
MAX_FUNCTION_LINES = 80
MAX_MODULE_DOCSTRING_LINES = 15  # the rest of a module's story goes to docs/ (docs/models/, docs/algorithms.md)


def modules() -> list[Path]:
    """Every module of the package and of its Hydra plugins."""
    return sorted((ROOT / "bioswim").rglob("*.py")) + sorted((ROOT / "hydra_plugins").rglob("*.py"))


def room_of(dotted: str) -> str:
    """A module's room: its first part below `bioswim` (`bioswim.tasks.swim_speed` → tasks)."""
    parts = dotted.split(".")
    return parts[1] if len(parts) > 1 else "bioswim"


def imported(path: Path) -> list[str]:
    """The modules a file imports (absolute imports: the project uses no relative ones)."""
    names = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}: a relative import"
            names.append(node.module or "")
        elif isinstance(node, ast.Import):
            names.extend(alias.name for alias in node.names)
    return names


def violations(own: str, names: list[str]) -> list[str]:
    """'room → room (module)' for each import by a module of room `own` that the layers forbid."""
    found = []
    for name in names:
        if name.startswith("hydra_plugins"):
            found.append(f"{own} → hydra_plugins: Hydra finds its plugins, bioswim names them only in config")
        if not name.startswith("bioswim."):
            continue
        target = room_of(name)
        if target != own and LAYER_OF[target] >= LAYER_OF[own]:
            found.append(f"{own} → {target} ({name})")
    return found


def room_of_path(path: Path) -> str:
    """The room of a module file of the package (`bioswim/__init__.py` is the package root's)."""
    parts = path.relative_to(ROOT).with_suffix("").parts
    return room_of(".".join(parts[:-1] if parts[-1] == "__init__" else parts))


def test_every_room_has_a_layer():
    rooms = {room_of_path(p) for p in (ROOT / "bioswim").rglob("*.py")}
    assert rooms - {"bioswim"} <= set(LAYER_OF), "a new room: give it a layer here and in docs/ARCHITECTURE.md"


@pytest.mark.parametrize("path", sorted((ROOT / "bioswim").rglob("*.py")), ids=lambda p: str(p.relative_to(ROOT)))
def test_imports_go_downward(path):
    own = room_of_path(path)
    if own == "bioswim":  # the package root registers the Gymnasium envs, and only that
        assert [n for n in imported(path) if n.startswith("bioswim")] == ["bioswim.tasks.registry"]
        return
    assert violations(own, imported(path)) == []


def test_the_launchers_never_import_the_cli():
    for path in (ROOT / "hydra_plugins").rglob("*.py"):
        assert not [n for n in imported(path) if n.startswith("bioswim.cli")], path


def test_the_check_names_an_upward_import_and_passes_a_downward_one():
    assert violations("robots", ["bioswim.tasks.swim_speed"]) == ["robots → tasks (bioswim.tasks.swim_speed)"]
    assert violations("evaluate", ["bioswim.algos.open_loop"]) == ["evaluate → algos (bioswim.algos.open_loop)"]
    assert violations("tasks", ["bioswim.tasks.gait_metrics", "bioswim.robots.fish_ode", "numpy"]) == []
    assert violations("learn", ["bioswim.algos.sb3"]) != []  # learners are pure: nothing of the run layer
    assert violations("tasks", ["bioswim.control.paddling"]) != []  # a task is given its gait, never builds one
    assert violations("control", ["hydra_plugins.bioswim_plugins.launcher"]) != []


@pytest.mark.parametrize("path", modules(), ids=lambda p: str(p.relative_to(ROOT)))
def test_modules_and_functions_are_small(path):
    text = path.read_text()
    assert len(text.splitlines()) <= MAX_MODULE_LINES
    long = [
        f"{node.name}: {node.end_lineno - node.lineno + 1} lines"
        for node in ast.walk(ast.parse(text))
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)
        and node.end_lineno - node.lineno + 1 > MAX_FUNCTION_LINES
    ]
    assert long == []


@pytest.mark.parametrize("path", modules(), ids=lambda p: str(p.relative_to(ROOT)))
def test_module_docstrings_are_short(path):
    docstring = ast.get_docstring(ast.parse(path.read_text()), clean=False) or ""
    assert len(docstring.splitlines()) <= MAX_MODULE_DOCSTRING_LINES
