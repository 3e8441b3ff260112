"""Swim as fast as possible against the flow (seed 001): `bioswim/FishSpeed-v0`."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import gymnasium as gym
import numpy as np
from pydantic import Field

from bioswim.errors import ConfigError
from bioswim.quantities import AngleSpan, Duration, DurationOrZero
from bioswim.robots.fish_ode import FishODE
from bioswim.tasks.control_steps import command_times, control_times, substeps
from bioswim.tasks.fish_drawing import FishDrawing
from bioswim.tasks.gait_metrics import bang_bang_fraction, dominant_frequency, mean_speed

DISCRETE_COMMANDS = np.array([-1.0, 0.0, 1.0])  # action i of the discrete task commands φc = DISCRETE_COMMANDS[i] Φ


class SpeedOverWindow:
    """The task's reward: forward speed over the last `steps` control steps (fewer at an episode's start).

    Works for one fish (positions as floats) or many (arrays of shape (B,)).
    """

    def __init__(self, steps: int, dt_s: float, batch: int | None = None) -> None:
        self.steps, self.dt_s = steps, dt_s
        self.positions = np.zeros(steps if batch is None else (steps, batch))
        self.count = 0

    def reset(self) -> None:
        """Start an episode at x = 0."""
        self.positions[:] = 0.0
        self.count = 0

    def reward(self, position):
        """Record the position after a step; the speed over the window that ends there."""
        slot = self.count % self.steps
        oldest = self.positions[slot].copy()  # a row of a 2-D array is a view
        self.positions[slot] = position
        self.count += 1
        return (position - oldest) / (min(self.count, self.steps) * self.dt_s)


class SwimSpeed(gym.Env):
    """Observation [x, x', α, α'], action giving φc ∈ [−Φ, Φ], reward the speed over the last second.

    With `action="continuous"` the action is a ∈ [−1, 1] and φc = a Φ; with `action="discrete"` it is one of
    three choices, φc ∈ {−Φ, 0, Φ} (seed 001, Fig. 11). `observation="state_command"` adds the command held
    over the last step, φc / Φ (0 at an episode's start), as the paper's robot observed φc beside its markers.
    """

    metadata = {"render_modes": []}
    CURVE_METRICS = ("mean_speed",)  # what a learner's evaluation curve records besides the return

    def __init__(
        self,
        robot: FishODE,
        *,
        amplitude_deg: AngleSpan,
        control_dt_s: Duration,
        episode_s: Duration,
        transient_s: DurationOrZero,
        reward_window_s: Duration,
        record_interval_s: Duration,
        action: Literal["continuous", "discrete"],
        observation: Literal["state", "state_command", "pixels"],
        pixels: Annotated[int, Field(ge=16, le=512)],
    ) -> None:
        self.robot = robot
        self.settings = {
            "amplitude_deg": amplitude_deg,
            "control_dt_s": control_dt_s,
            "episode_s": episode_s,
            "transient_s": transient_s,
            "reward_window_s": reward_window_s,
            "record_interval_s": record_interval_s,
            "action": action,
            "observation": observation,
            "pixels": pixels,
        }  # what `on_robot` builds the same task from
        self.discrete = action == "discrete"
        self.drawing = FishDrawing(pixels, pixels) if observation == "pixels" else None
        self.observes_command = observation == "state_command"
        self.amplitude_rad = math.radians(amplitude_deg)
        self.control_dt_s = control_dt_s
        self.nstep = substeps(control_dt_s, robot.timestep_s)
        self.episode_steps = round(episode_s / control_dt_s)
        self.transient_s = transient_s
        self.reward_window_steps = max(1, round(reward_window_s / control_dt_s))
        self.record_every = max(1, round(record_interval_s / control_dt_s))
        if self.discrete:
            self.action_space = gym.spaces.Discrete(len(DISCRETE_COMMANDS))
        else:
            self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        if self.drawing is not None:
            self.observation_space = gym.spaces.Box(0, 255, shape=(pixels, pixels, 3), dtype=np.uint8)
        else:
            # bounds the state cannot leave without diverging: x, x' within the speed bound, α within ±π
            speed = robot.speed_bound_m_s
            high = np.array([speed * episode_s, speed, np.pi, 1e3] + [1.0] * self.observes_command, dtype=np.float32)
            self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)
        self._reward = SpeedOverWindow(self.reward_window_steps, control_dt_s)
        self._command = 0.0  # φc / Φ held over the last step

    @classmethod
    def check_config(cls, task: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject an amplitude outside the servo's range, a control step the robot cannot keep, an empty window."""
        limit, amplitude = robot["command_limit_deg"], task["amplitude_deg"]
        if amplitude > limit:
            raise ConfigError(
                f"task.amplitude_deg={amplitude:g} is outside the servo's range: allowed (0, {limit:g}] deg "
                "(robot.command_limit_deg)"
            )
        substeps(task["control_dt_s"], robot["timestep_s"])
        episode, transient = task["episode_s"], task["transient_s"]
        if transient >= episode:
            raise ConfigError(f"task.transient_s={transient:g} must be shorter than task.episode_s={episode:g}")

    def on_robot(self, robot) -> SwimSpeed:
        """The same task on another fish (an ODE fish fitted to this one, say)."""
        return SwimSpeed(robot, **self.settings)

    def control_times(self) -> np.ndarray:
        """Times (s) at the end of each control step of an episode (when its state is read)."""
        return control_times(self.control_dt_s, self.episode_steps)

    def command_times(self) -> np.ndarray:
        """Times (s) at the start of each control step, from which its command is held."""
        return command_times(self.control_dt_s, self.episode_steps)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode with the fish at rest."""
        super().reset(seed=seed)
        self.robot.reset(self.np_random)
        self._reward.reset()
        self._command = 0.0
        return self._observation(), {}

    def normalized_command(self, action) -> float:
        """The command φc / Φ ∈ [−1, 1] that an action asks for."""
        if self.discrete:
            return float(DISCRETE_COMMANDS[int(action)])
        return min(max(float(np.asarray(action).reshape(-1)[0]), -1.0), 1.0)

    def step(self, action):
        """Hold the action's command for one control step; reward is the mean speed over the last reward window."""
        self._command = self.normalized_command(action)
        command = self._command * self.amplitude_rad
        self.robot.step(command, self.nstep)
        reward = float(self._reward.reward(self.robot.position()))
        truncated = self._reward.count >= self.episode_steps
        return self._observation(), reward, False, truncated, {"command_rad": command}

    def _observation(self) -> np.ndarray:
        r = self.robot
        if self.drawing is not None:
            return self.drawing.draw(r.position(), r.fin_angle())
        state = (r.position(), r.forward_speed(), r.fin_angle(), r.fin_rate())
        return np.array(state + (self._command,) * self.observes_command, dtype=np.float32)

    def episode_record(self):
        """A record of the episode just reset, filled step by step (`bioswim.evaluate.episodes.run_episode`)."""
        from bioswim.tasks.episode_records import SwimRecord

        return SwimRecord(self)

    def episode_metrics(self, commands: np.ndarray, states: np.ndarray) -> dict[str, float]:
        """Mean speed, bang-bang fraction, thrust, fin amplitude and servo stroke after the transient; the frequency.

        The servo stroke is the servo's swing (max − min) as a fraction of the command's 2Φ: below 1 the servo
        no longer completes the commanded stroke.

        The thrust is the ODE fish's modelled thrust (`mean_thrust_n`) or, for a robot that can only report the
        water's net force on its body (thrust less drag, the MuJoCo fish), the mean of that (`mean_water_force_n`).
        """
        times = self.control_times()[: len(commands)]
        state = dict(zip(self.robot.READOUTS, states.T, strict=True))
        after = times >= self.transient_s  # states read after the transient
        commanded_after = self.command_times()[: len(commands)] >= self.transient_s - 1e-9
        metrics = {
            "mean_speed": mean_speed(state["position"], times, self.transient_s),
            "bang_bang_fraction": bang_bang_fraction(commands[commanded_after]),
            "fin_amplitude_deg": float(np.degrees(np.max(np.abs(state["fin_angle"][after])))),
            "servo_stroke_fraction": float(np.ptp(state["servo_angle"][after]) / (2.0 * self.amplitude_rad)),
            "dominant_frequency_hz": dominant_frequency(commands, self.control_dt_s),
        }
        if "thrust_per_mass" in state:
            metrics["mean_thrust_n"] = float(np.mean(state["thrust_per_mass"][after]) * self.robot.mass_kg)
        if "water_force_n" in state:
            metrics["mean_water_force_n"] = float(np.mean(state["water_force_n"][after]))
        return metrics

    def episode_series(
        self, commands: np.ndarray, states: np.ndarray, every: int | None = None
    ) -> dict[str, np.ndarray]:
        """The episode's command and states, every `every` control steps (default: the record interval)."""
        every = every or self.record_every
        keep = slice(every - 1, None, every)
        columns = {
            "t_s": self.control_times()[: len(commands)][keep],
            "command_deg": np.degrees(commands[keep] * self.amplitude_rad),
        }
        columns.update({name: states[keep, k] for k, name in enumerate(self.robot.READOUTS)})
        return columns

    def vectorized(self, num_envs: int, threads: int = 1):
        """This task for num_envs fish at once on the batched numpy path (a Gymnasium VectorEnv); None without one.

        The path is one numpy step for all the fish, in the calling thread: `threads` is not used.
        """
        del threads
        from bioswim.tasks.swim_speed_vector import SwimSpeedVector

        return SwimSpeedVector(self, num_envs) if isinstance(self.robot, FishODE) else None
