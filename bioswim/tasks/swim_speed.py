"""Swim as fast as possible against the flow (seed 001): `bioswim/FishSpeed-v0`."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from pydantic import Field

from bioswim.errors import ConfigError
from bioswim.robots.divergence import Diverged
from bioswim.robots.fish_ode import BatchIntegrator, FishODE
from bioswim.tasks.control_steps import command_times, control_times, substeps
from bioswim.tasks.fish_drawing import FishDrawing
from bioswim.tasks.gait_metrics import bang_bang_fraction, dominant_frequency, mean_speed

Positive = Annotated[float, Field(gt=0)]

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
        amplitude_deg: Annotated[float, Field(gt=0)] = 60.0,
        control_dt_s: Positive = 0.02,
        episode_s: Positive = 40.0,
        transient_s: Annotated[float, Field(ge=0)] = 20.0,
        reward_window_s: Positive = 1.0,
        record_interval_s: Positive = 0.1,
        action: Literal["continuous", "discrete"] = "continuous",
        observation: Literal["state", "state_command", "pixels"] = "state",
        pixels: Annotated[int, Field(ge=16, le=512)] = 84,
    ) -> None:
        self.robot = robot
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

    def evaluate_open_loop(self, normalized_commands: np.ndarray) -> tuple[dict[str, float], dict[str, np.ndarray]]:
        """Run one episode under a fixed command sequence in [−1, 1]: metrics and a decimated time series."""
        commands = np.clip(np.asarray(normalized_commands, dtype=float), -1.0, 1.0)
        robot = self.robot
        robot.reset()
        readouts = [getattr(robot, name) for name in robot.READOUTS]
        states = np.empty((len(commands), len(readouts)))
        for i, command in enumerate((commands * self.amplitude_rad).tolist()):
            robot.step(command, self.nstep)
            states[i] = [read() for read in readouts]
        return self.episode_metrics(commands, states), self.episode_series(commands, states)

    def evaluate_open_loop_batch(
        self, normalized_commands: np.ndarray
    ) -> tuple[list[dict[str, float]], list[dict[str, np.ndarray]]]:
        """Run B episodes at once under command sequences (T, B) in [−1, 1]: metrics and series of each.

        The robot simulates the batch on its own batched path (numpy for the ODE fish, `mujoco.rollout` on
        several threads for the MuJoCo fish); a column gives what `evaluate_open_loop` gives for it.
        """
        commands = np.clip(np.asarray(normalized_commands, dtype=float), -1.0, 1.0)
        out = self.robot.simulate_batch(commands * self.amplitude_rad, self.nstep)
        names = self.robot.READOUTS
        states = np.stack([out[name] for name in names], axis=-1)  # (T, B, readouts)
        bound = self.robot.speed_bound_m_s
        metrics, series = [], []
        for b in range(commands.shape[1]):
            if not np.all(np.abs(out["forward_speed"][:, b]) <= bound):
                raise Diverged(f"episode {b} of the batch: a forward speed left the bound ±{bound} m/s")
            metrics.append(self.episode_metrics(commands[:, b], states[:, b]))
            series.append(self.episode_series(commands[:, b], states[:, b]))
        return metrics, series

    def episode_record(self) -> SwimRecord:
        """A record of the episode just reset, filled step by step (`bioswim.evaluate.episodes.run_episode`)."""
        return SwimRecord(self)

    def episode_metrics(self, commands: np.ndarray, states: np.ndarray) -> dict[str, float]:
        """Mean speed, bang-bang fraction, thrust and fin amplitude after the transient; the command's frequency.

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

    def vectorized(self, num_envs: int) -> SwimSpeedVector | None:
        """This task for num_envs fish at once on the batched numpy path; None for a robot without one."""
        return SwimSpeedVector(self, num_envs) if isinstance(self.robot, FishODE) else None


class SwimRecord:
    """One episode of the fish: each step's command φc / Φ and the robot's readouts, then its metrics."""

    def __init__(self, task: SwimSpeed) -> None:
        self.task = task
        self.readouts = [getattr(task.robot, name) for name in task.robot.READOUTS]
        self.commands: list[float] = []
        self.states: list[list[float]] = []

    def add(self, action, reward: float, info: dict) -> None:
        """Record one control step: the command the action asked for, and the readouts after it."""
        del reward, info
        self.commands.append(self.task.normalized_command(action))
        self.states.append([read() for read in self.readouts])

    def result(self) -> tuple[dict[str, float], dict[str, np.ndarray]]:
        """The episode's metrics and its series at every control step."""
        commands = np.asarray(self.commands, dtype=float)
        states = np.asarray(self.states, dtype=float).reshape(len(commands), len(self.readouts))
        return self.task.episode_metrics(commands, states), self.task.episode_series(commands, states, every=1)


class SwimSpeedVector(VectorEnv):
    """Many ODE fish in the speed task on the batched numpy path; all episodes start and end together."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, task: SwimSpeed, num_envs: int) -> None:
        self.task = task
        self.num_envs = num_envs
        self.single_observation_space = task.observation_space
        self.single_action_space = task.action_space
        self.observation_space = batch_space(task.observation_space, num_envs)
        self.action_space = batch_space(task.action_space, num_envs)
        self._limit = task.robot.command_limit_rad
        self._speed_bound = task.robot.speed_bound_m_s
        self._reset_state()

    def _reset_state(self) -> None:
        self._fish = BatchIntegrator(self.task.robot.coefficients, self.num_envs)
        self._reward = SpeedOverWindow(self.task.reward_window_steps, self.task.control_dt_s, self.num_envs)
        self._commands = np.zeros(self.num_envs)  # φc / Φ held over the last step
        self._ended = False

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start every episode with the fish at rest."""
        super().reset(seed=seed)
        self._reset_state()
        return self._observations(), {}

    def step(self, actions):
        """Hold φc = a Φ for one control step in every env; the step after the episode's end resets them."""
        if self._ended:
            observations, info = self.reset()
            zeros = np.zeros(self.num_envs, dtype=bool)
            return observations, np.zeros(self.num_envs), zeros, zeros.copy(), info
        task = self.task
        if task.discrete:
            commands = DISCRETE_COMMANDS[np.asarray(actions, dtype=int).reshape(self.num_envs)]
        else:
            commands = np.clip(np.asarray(actions, dtype=float).reshape(self.num_envs), -1.0, 1.0)
        self._commands = commands
        commands = np.clip(commands * task.amplitude_rad, -self._limit, self._limit)
        with np.errstate(over="ignore", invalid="ignore"):
            for _ in range(task.nstep):
                self._fish.step(commands)
        if not np.all(np.abs(self._fish.speed) <= self._speed_bound):
            raise Diverged(f"a forward speed left the bound ±{self._speed_bound} m/s or is not finite")
        rewards = self._reward.reward(self._fish.position.copy())
        self._ended = self._reward.count >= task.episode_steps
        terminated = np.zeros(self.num_envs, dtype=bool)
        truncated = np.full(self.num_envs, self._ended)
        return self._observations(), rewards, terminated, truncated, {}

    def _observations(self) -> np.ndarray:
        fish = self._fish
        drawing = self.task.drawing
        if drawing is not None:
            return np.stack([drawing.draw(x, a) for x, a in zip(fish.position, fish.fin, strict=True)])
        state = [fish.position, fish.speed, fish.fin, fish.fin_rate] + [self._commands] * self.task.observes_command
        return np.stack(state, axis=1).astype(np.float32)


def make_fish_speed(robot: dict[str, Any] | None = None, **task: Any) -> SwimSpeed:
    """Gymnasium entry point: the ODE fish with the given robot parameters, in the speed task."""
    return SwimSpeed(FishODE(**(robot or {})), **task)


def make_fish_speed_vector(num_envs: int = 1, robot: dict[str, Any] | None = None, **task: Any) -> SwimSpeedVector:
    """Gymnasium vector entry point: num_envs fish on the batched numpy path."""
    return SwimSpeedVector(make_fish_speed(robot, **task), num_envs)
