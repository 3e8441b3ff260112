"""Walk forward over height-field terrain (seed 002, on land): 18 joint velocities in, forward progress out.

Observation: the body's position and orientation (quaternion), the 18 joint angles and the 6 foot contacts.
Action: the 18 joint angular velocities over their limit, in [−1, 1]. Reward (the paper's):

    r = (x_t − x_{t−1}) + 0.001 (γ1 C1 + γ2 C2 + γ3 C3),   one γ_i = 1 (the case that holds), the others 0

with C2 the tripod case (exactly 3 legs lifted, rewarded), C3 more than 3 legs lifted (penalized) and C1 any other
case; the three values are config. The episode ends when the body flips or reaches the field's edge (within a
footprint of it, where a foot would step off the ground), or after `episode_steps`.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioswim.quantities import Duration, EpisodeSteps, SignedCoefficient
from bioswim.tasks.control_steps import substeps


def walk_reward(x_m, last_x_m, contacts, cases: np.ndarray, gait_weight: float):
    """The paper's reward and the legs lifted, from x now and a step before and the feet's contacts (the last axis).

    For one env (floats, 6 contacts) or many (arrays over envs, (envs, 6) contacts): the same operations either way.
    """
    lifted = 6 - np.count_nonzero(contacts, axis=-1)
    case = np.where(lifted == 3, 1, np.where(lifted > 3, 2, 0))  # C2 the tripod, C3 more than 3 lifted, C1 the rest
    return (x_m - last_x_m) + gait_weight * cases[case], lifted


class TerrainWalk(gym.Env):
    """The hexapod walks along +x over its terrain; the reward is progress plus the paper's leg-count bonus."""

    metadata = {"render_modes": []}
    CURVE_METRICS = ("distance_m",)  # what a learner's evaluation curve records besides the return

    def __init__(
        self,
        robot,
        *,
        control_dt_s: Duration,
        episode_steps: EpisodeSteps,
        other_legs_bonus: SignedCoefficient,
        tripod_bonus: SignedCoefficient,
        many_lifted_penalty: SignedCoefficient,
        gait_weight: SignedCoefficient,
    ) -> None:
        self.robot = robot
        self.control_dt_s = control_dt_s
        self.nstep = substeps(control_dt_s, robot.timestep_s)
        self.episode_steps = episode_steps
        self.cases = np.array([other_legs_bonus, tripod_bonus, many_lifted_penalty])  # C1, C2, C3
        self.gait_weight = gait_weight
        joints = robot.joint_count
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(joints,), dtype=np.float32)
        # bounds: position within 1 km, a unit quaternion, angles within ±π, contacts 0 or 1
        high = np.array([1e3] * 3 + [1.0] * 4 + [np.pi] * joints + [1.0] * 6, dtype=np.float32)
        low = np.array([-1e3] * 3 + [-1.0] * 4 + [-np.pi] * joints + [0.0] * 6, dtype=np.float32)
        self.observation_space = gym.spaces.Box(low, high, dtype=np.float32)
        self._count, self._last_x = 0, 0.0
        self._command = np.zeros(joints)

    @classmethod
    def check_config(cls, task: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a control step the robot cannot keep."""
        substeps(task["control_dt_s"], robot["timestep_s"])

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Spawn the robot standing above the start of its terrain."""
        super().reset(seed=seed)
        self.robot.reset(self.np_random)
        self._count, self._last_x = 0, float(self.robot.body_position()[0])
        return self._observation(), {}

    def step(self, action):
        """Hold the joint velocities for one control step; reward: progress along x plus the leg-count term."""
        robot = self.robot
        np.multiply(action, robot.max_joint_speed_rad_s, out=self._command)  # robot.step clips it: action ±1 at most
        robot.step(self._command, self.nstep)
        observation = self._observation()
        x = float(observation[0])
        reward, lifted = walk_reward(x, self._last_x, observation[-6:], self.cases, self.gait_weight)
        self._last_x = x
        self._count += 1
        info = {"legs_lifted": int(lifted), "x_m": x}
        ended = robot.is_flipped() or robot.is_off_field()  # flipped, or at the field's end: it would fall off
        return observation, float(reward), ended, self._count >= self.episode_steps, info

    def joint_angles_in(self, observation: np.ndarray) -> np.ndarray:
        """The 18 joint angles (rad, `JOINTS` order) within an observation of this task."""
        return observation[7 : 7 + self.robot.joint_count]

    def _observation(self) -> np.ndarray:
        robot, out = self.robot, np.empty(self.observation_space.shape, dtype=np.float32)
        configuration = robot.configuration()
        out[: configuration.size] = configuration
        out[configuration.size :] = robot.foot_contacts()
        return out

    def vectorized(self, num_envs: int, threads: int):
        """This task for num_envs robots at once, stepped in `threads` threads (a Gymnasium VectorEnv)."""
        from bioswim.tasks.terrain_walk_vector import TerrainWalkVector

        return TerrainWalkVector(self, num_envs, threads)

    def episode_record(self):
        """A record of the episode just reset, filled step by step (`bioswim.evaluate.episodes.run_episode`)."""
        from bioswim.tasks.episode_records import WalkRecord

        return WalkRecord(self)
