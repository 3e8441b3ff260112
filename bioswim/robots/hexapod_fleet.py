"""Many copies of one hexapod on its terrain, stepped together: the land walk's batched path (issue 21).

Each copy is a deep copy of the robot (its own MjModel and MjData), so a copy steps exactly as the robot would
alone; `step` runs each copy's `Hexapod.step` (its clipping and divergence check) in threads
(`bioswim.work_threads`: each thread takes the next copy not yet taken), and the readouts are arrays over the
copies, in copy order, each row the copy's own readout.
"""

from __future__ import annotations

import copy

import numpy as np

from bioswim.robots.hexapod import Hexapod
from bioswim.work_threads import WorkThreads


class HexapodFleet:
    """`count` copies of a Hexapod, stepped in `threads` threads and read out as arrays over the copies."""

    def __init__(self, robot: Hexapod, count: int, threads: int) -> None:
        self.robots = [copy.deepcopy(robot) for _ in range(count)]
        self.count = count
        self._threads = WorkThreads(min(threads, count), "bioswim-fleet")

    def reset(self, index: int) -> None:
        """Reset copy `index` as `Hexapod.reset` does: standing, level, at rest above the start."""
        self.robots[index].reset()

    def step(self, joint_velocities_rad_s: np.ndarray, nstep: int = 1) -> None:
        """`Hexapod.step` of every copy on its row of joint speeds (rad/s), raising `Diverged` if one diverges."""
        self._threads.each(lambda index: self.robots[index].step(joint_velocities_rad_s[index], nstep), self.count)

    def configurations(self, indices) -> np.ndarray:
        """Body position (m), orientation quaternion, 18 joint angles (rad) of the copies at `indices`, a row each."""
        return np.array([self.robots[i].configuration() for i in indices])

    def foot_contacts(self, indices) -> np.ndarray:
        """The feet on the ground of the copies at `indices`, in `LEGS` order: 6 booleans a row."""
        return np.array([self.robots[i].foot_contacts() for i in indices])

    def is_flipped(self) -> np.ndarray:
        """Whether each copy's up axis tilts more than `flip_tilt_deg` from world up: (count,) booleans."""
        return np.array([robot.is_flipped() for robot in self.robots])

    def is_off_field(self) -> np.ndarray:
        """Whether each copy's body centre is within a footprint of the field's edge: (count,) booleans."""
        return np.array([robot.is_off_field() for robot in self.robots])

    def close(self) -> None:
        """Stop the threads."""
        self._threads.close()
