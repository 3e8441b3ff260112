"""Gymnasium ids of bioswim's environments: every task on its paper's robot, built from conf/ as the runs build it.

`gym.make("bioswim/FishSpeed-v0", amplitude_deg=30.0, robot={"integrator": "backward_euler"})` takes the
task's keys (conf/task/) as keyword arguments (a nested key as a dict: `gait={"frequency_hz": 1.2}`), the
robot's (conf/robot/) as `robot={...}`, another robot entry as `robot_entry="hexapod_rugged_1h"`, and
`render_mode="rgb_array"` (`width`, `height` in pixels): `render()` then draws the robot's current state.
`render_mode="human"` is Gymnasium's HumanRendering of those frames.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioswim.entries import build, entry_values
from bioswim.tasks.views import robot_view

RENDER_MODES = ["rgb_array"]
VECTORS = {  # (task, robot entry) → its vector entry point: gym.make_vec(id, vectorization_mode="vector_entry_point")
    ("swim_speed", "fish_ode"): "bioswim.tasks.swim_speed_vector:make_fish_speed_vector",  # the batched numpy path
    ("terrain_walk", "hexapod"): "bioswim.tasks.terrain_walk_vector:make_hexapod_terrain_vector",  # robots in threads
}
ENVS: dict[str, dict[str, Any]] = {  # id → the task and robot entries (conf/), and keys of its own
    "bioswim/FishSpeed-v0": {"task": "swim_speed", "robot_entry": "fish_ode"},
    "bioswim/FishSpeedDiscrete-v0": {"task": "swim_speed", "robot_entry": "fish_ode", "action": "discrete"},
    "bioswim/FishSpeedPixels-v0": {  # the simulator's RL episode (400 × 20 ms): its 4-m view holds the fish
        "task": "swim_speed",
        "robot_entry": "fish_ode",
        "observation": "pixels",
        "episode_s": 8.0,
        "transient_s": 4.0,
    },
    "bioswim/FishSpeedMuJoCo-v0": {"task": "swim_speed", "robot_entry": "fish_mujoco"},
    "bioswim/UBotSwim-v0": {"task": "ubot_swim", "robot_entry": "ubot_rect"},
    "bioswim/BeaverPitch-v0": {"task": "pitch_hold_sync", "robot_entry": "beaver"},
    "bioswim/BeaverPitchAlternate-v0": {"task": "pitch_hold_alternate", "robot_entry": "beaver"},
    "bioswim/HexapodTerrain-v0": {"task": "terrain_walk", "robot_entry": "hexapod"},
    "bioswim/HexapodDepth-v0": {"task": "depth_hold", "robot_entry": "hexapod_water"},
}


class RenderedTask(gym.Wrapper):
    """A task whose `render()` draws its robot's current state (an RGB array of height × width pixels)."""

    def __init__(self, task, width: int, height: int) -> None:
        super().__init__(task)
        self.metadata = {**task.metadata, "render_modes": RENDER_MODES, "render_fps": 1.0 / task.control_dt_s}
        self._width, self._height = width, height
        self._draw = self._free = None

    @property
    def render_mode(self) -> str:
        """Always `rgb_array`."""
        return "rgb_array"

    def render(self) -> np.ndarray:
        """The robot's current state, drawn."""
        if self._draw is None:
            self._draw, self._free = robot_view(self.env.unwrapped.robot, self._height, self._width)
        return self._draw()

    def close(self) -> None:
        """Free the renderer, then the task."""
        if self._free is not None:
            self._free()
            self._draw = self._free = None
        super().close()


def make_env(
    task: str,
    robot_entry: str,
    robot: dict[str, Any] | None = None,
    render_mode: str | None = None,
    width: int = 640,
    height: int = 480,
    **task_keys: Any,
):
    """Gymnasium entry point: the task of conf/task/<task>.yaml on the robot of conf/robot/<robot_entry>.yaml."""
    if render_mode not in (None, *RENDER_MODES):
        raise ValueError(f"render_mode={render_mode!r}: allowed: {', '.join(RENDER_MODES)} (or None)")
    robot_values = entry_values("robot", robot_entry, **(robot or {}))
    task_values = entry_values("task", task, {"robot": robot_values}, **task_keys)
    built = build(task_values, robot=build(robot_values))
    return built if render_mode is None else RenderedTask(built, width, height)


make_env.metadata = {"render_modes": RENDER_MODES}  # gym.make reads the modes from its entry point


def register_envs() -> None:
    """Register every bioswim environment with Gymnasium (once)."""
    for env_id, kwargs in ENVS.items():
        if env_id not in gym.registry:
            vector = VECTORS.get((kwargs["task"], kwargs["robot_entry"]))
            gym.register(id=env_id, entry_point=make_env, vector_entry_point=vector, kwargs=kwargs)
