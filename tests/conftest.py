"""Test session set-up: headless MuJoCo (EGL); fixtures `hydra_conf` (composing), `unlistable`, `smoke_outputs`.

MUJOCO_GL is set here so that it holds even when a test module imports mujoco before bioswim.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")

from pathlib import Path

import pytest
from hydra import initialize_config_dir
from hydra.core.global_hydra import GlobalHydra


@pytest.fixture
def hydra_conf():
    """Hydra initialized on bioswim's conf folder for the test (for `compose`); yields Hydra's config loader."""
    from bioswim.config import CONF_DIR

    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        yield GlobalHydra.instance().config_loader()
    GlobalHydra.instance().clear()


@pytest.fixture
def unlistable(monkeypatch):
    """A function that makes a folder refuse to be listed (Path.iterdir: permission denied), as for a non-root user."""
    listing = Path.iterdir

    def refuse(folder: Path) -> None:
        def refused(path: Path):
            if path == folder:
                raise PermissionError(13, "Permission denied", str(path))
            return listing(path)

        monkeypatch.setattr(Path, "iterdir", refused)

    return refuse


@pytest.fixture(scope="session")
def smoke_outputs(tmp_path_factory) -> Path:
    """One outputs folder for the session's smoke studies (`<study>-smoke/`): each study runs once, then is skipped."""
    return tmp_path_factory.mktemp("outputs")
