"""bioswim: reproduce, in simulation, four studies of bio-inspired swimming robots that learn their gaits.

Importing bioswim registers its Gymnasium environments (ids `bioswim/...`).
"""

from bioswim.tasks.registry import register_envs

__version__ = "0.1.0"

register_envs()
