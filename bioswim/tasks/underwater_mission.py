"""An underwater mission of the hexapod (seed 002, in water): the robot and how long the mission may last.

The missions (path following, depth control) are flown by controllers (`bioswim.algos.missions`), which read
the robot and the time limit from this task; there is no reward: the controllers are not learned.
"""

from __future__ import annotations

from typing import Any

from bioswim.quantities import Duration


class UnderwaterMission:
    """The robot in the water and the mission's time limit."""

    def __init__(self, robot, *, duration_s: Duration) -> None:
        self.robot = robot
        self.duration_s = duration_s

    @classmethod
    def check_config(cls, task: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a robot that is not a vehicle in the water (it has no thrust limits)."""
        del task
        if "thrust_limit_surge_n" not in robot:
            raise KeyError("thrust_limit_surge_n")  # the config check reports the robot that does not fit
