"""Gymnasium ids of bioswim's environments."""

from __future__ import annotations

import gymnasium as gym

ENVS = {
    "bioswim/FishSpeed-v0": {
        "entry_point": "bioswim.tasks.swim_speed:make_fish_speed",
        "vector_entry_point": "bioswim.tasks.swim_speed_vector:make_fish_speed_vector",
    },
    "bioswim/FishSpeedDiscrete-v0": {
        "entry_point": "bioswim.tasks.swim_speed:make_fish_speed",
        "vector_entry_point": "bioswim.tasks.swim_speed_vector:make_fish_speed_vector",
        "kwargs": {"action": "discrete"},
    },
    "bioswim/FishSpeedPixels-v0": {
        "entry_point": "bioswim.tasks.swim_speed:make_fish_speed",
        "vector_entry_point": "bioswim.tasks.swim_speed_vector:make_fish_speed_vector",
        "kwargs": {"observation": "pixels"},
    },
}


def register_envs() -> None:
    """Register every bioswim environment with Gymnasium (once)."""
    for env_id, entry_points in ENVS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, **entry_points)
