"""Every name bioswim takes from Hydra's private modules (`hydra._internal`), so that a Hydra upgrade touches one file.

Each is used as Hydra itself uses it (hydra-core 1.3): the sweeper's job expansion, the override-dirname a
job's folder is named by, and the config loader whose value overrides the composer applies to a copy.
(bioswim's sweeper plugin subclasses BasicSweeper itself, as Hydra's plugin scan loads it: see its module.)
"""

from __future__ import annotations

from hydra._internal.config_loader_impl import ConfigLoaderImpl, get_overrides_dirname
from hydra._internal.core_plugins.basic_sweeper import BasicSweeper

__all__ = ["BasicSweeper", "ConfigLoaderImpl", "get_overrides_dirname"]
