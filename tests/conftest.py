"""Test session set-up: headless MuJoCo (EGL); fixtures `hydra_conf` (composing), `unlistable`, `smoke_outputs`.

SB3's default logs (a model built with no log folder) go to a folder of pytest's (`sb3_default_logs`).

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


@pytest.fixture(scope="session", autouse=True)
def sb3_default_logs(tmp_path_factory):
    """SB3 models that tests build with no log folder log here, not to a new /tmp/SB3-<time> folder each."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("SB3_LOGDIR", str(tmp_path_factory.mktemp("sb3_logs")))
        yield
