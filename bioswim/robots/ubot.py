"""The µBot of seed 003 in MuJoCo: a magnetic, modular, undulatory robot swimming in the horizontal plane.

A head, `segment_count − 2` body segments and a caudal fin ending in a passive compliant flap, joined by
`segment_count − 1` hinges, each driven by a coil (its control the voltage), built by `bioswim.robots.ubot_model`.
The root is planar (slide x, slide y, yaw at the head's centre). Water: MuJoCo's inertia-box model on each body's
equivalent drag box, with sideways added mass in the inertia. `docs/models/ubot.md` gives each physics choice
with its reason; `tests/test_ubot.py` checks them. Joint and flap angles are positive for a rotation of the
rearward body about +z.
"""

from __future__ import annotations

import math
import os
from typing import Annotated, Any, Literal

import mujoco
import numpy as np
from mujoco import rollout as mj_rollout
from pydantic import Field

from bioswim.errors import ConfigError
from bioswim.quantities import Coefficient, CoefficientOrZero, Length, Mass, Speed, Voltage
from bioswim.robots.divergence import Diverged
from bioswim.robots.mujoco_copy import BindsViews
from bioswim.robots.ubot_model import Chain, build_spec

TailShape = Literal["rectangular", "inclined"]


def state_slice(model: mujoco.MjModel, spec: int, component: mujoco.mjtState) -> slice:
    """Where one component (e.g. mjSTATE_QPOS) lies in a state vector of the given mjtState specification."""
    offset = 0
    bit = 1
    while bit < int(component):
        if spec & bit:
            offset += mujoco.mj_stateSize(model, bit)
        bit <<= 1
    return slice(offset, offset + mujoco.mj_stateSize(model, int(component)))


class UBot(BindsViews):
    """The µBot: a planar chain of segments driven by coil voltages, in water (seed 003)."""

    NOT_COPIED = ("_rollout_data", "_pools")  # a copy starts its own thread pools

    def __init__(
        self,
        *,
        segment_count: Annotated[int, Field(ge=3, le=20)],
        head_length_m: Length,
        body_length_m: Length,
        fin_length_m: Length,
        fin_flap_length_m: Length,
        height_m: Length,
        width_m: Length,
        mass_kg: Mass,
        fin_mass_kg: Mass,
        tail_shape: TailShape,
        fin_incline_deg: Annotated[float, Field(ge=0, lt=90)],
        joint_limit_deg: Annotated[float, Field(gt=0, le=90)],
        voltage_limit_v: Voltage,
        coil_gain_n_m_per_v: Coefficient,
        skin_stiffness_n_m_per_rad: CoefficientOrZero,
        skin_damping_n_m_s_per_rad: CoefficientOrZero,
        fin_stiffness_n_m_per_rad: Coefficient,
        fin_damping_n_m_s_per_rad: CoefficientOrZero,
        drag_width_m: Length,
        added_mass: bool,
        timestep_s: Annotated[float, Field(gt=0, le=0.01)],
        speed_bound_m_s: Speed,
    ) -> None:
        self.check_config(
            {
                "fin_length_m": fin_length_m,
                "fin_flap_length_m": fin_flap_length_m,
                "fin_mass_kg": fin_mass_kg,
                "mass_kg": mass_kg,
                "tail_shape": tail_shape,
                "fin_incline_deg": fin_incline_deg,
                "height_m": height_m,
            }
        )
        incline = math.radians(fin_incline_deg) if tail_shape == "inclined" else 0.0
        self.segment_count = segment_count
        self.tail_shape = tail_shape
        self.timestep_s = timestep_s
        self.voltage_limit_v = voltage_limit_v
        self.speed_bound_m_s = speed_bound_m_s
        self.actuator_count = segment_count - 1
        chain = Chain(
            lengths=[head_length_m] + [body_length_m] * (segment_count - 2),
            fin_length=fin_length_m,
            flap_length=fin_flap_length_m,
            height=height_m,
            width=width_m,
            module_mass=(mass_kg - fin_mass_kg) / (segment_count - 1),
            fin_mass=fin_mass_kg,
            fin_drop=math.tan(incline),
            joint_limit=math.radians(joint_limit_deg),
            gain=coil_gain_n_m_per_v,
            skin=(skin_stiffness_n_m_per_rad, skin_damping_n_m_s_per_rad),
            fin_joint=(fin_stiffness_n_m_per_rad, fin_damping_n_m_s_per_rad),
            drag_width=drag_width_m,
            added_mass=added_mass,
            timestep=timestep_s,
            voltage_limit=voltage_limit_v,
        )
        self.model = build_spec(chain).compile()
        self.data = mujoco.MjData(self.model)
        self._state_spec = int(mujoco.mjtState.mjSTATE_FULLPHYSICS)
        self._qpos = state_slice(self.model, self._state_spec, mujoco.mjtState.mjSTATE_QPOS)
        self._qvel = state_slice(self.model, self._state_spec, mujoco.mjtState.mjSTATE_QVEL)
        self.bind_views()
        self.reset()
        self.initial_state = np.empty(mujoco.mj_stateSize(self.model, self._state_spec))
        mujoco.mj_getState(self.model, self.data, self.initial_state, self._state_spec)

    @classmethod
    def check_config(cls, robot: dict[str, Any], _robot: dict[str, Any] | None = None) -> None:
        """Reject a flap as long as the fin, a fin as heavy as the robot, an incline that leaves no fin."""
        if robot["fin_flap_length_m"] >= robot["fin_length_m"]:
            raise ConfigError(
                f"robot.fin_flap_length_m={robot['fin_flap_length_m']:g} must be shorter than "
                f"robot.fin_length_m={robot['fin_length_m']:g}"
            )
        if robot["fin_mass_kg"] >= robot["mass_kg"]:
            raise ConfigError(
                f"robot.fin_mass_kg={robot['fin_mass_kg']:g} must be below robot.mass_kg={robot['mass_kg']:g}"
            )
        if robot["tail_shape"] == "inclined":
            rise = robot["fin_length_m"] * math.tan(math.radians(robot["fin_incline_deg"]))
            if rise >= robot["height_m"]:
                raise ConfigError(
                    f"robot.fin_incline_deg={robot['fin_incline_deg']:g} leaves no fin at the trailing edge "
                    f"(the bottom edge rises {rise:g} m over the fin, the fin is {robot['height_m']:g} m deep)"
                )

    # --- simulation -------------------------------------------------------------------------------------------

    def bind_views(self) -> None:
        """Fresh per-thread MjData and rollout pools (made on first use)."""
        self._rollout_data: list[mujoco.MjData] = []
        self._pools: dict[int, mj_rollout.Rollout] = {}

    def reset(self, rng: np.random.Generator | None = None) -> None:
        """Put the robot at rest at the origin, straight, heading +x (the model has no randomness)."""
        del rng
        mujoco.mj_resetData(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)

    def step(self, voltages_v: np.ndarray | list[float], nstep: int = 1) -> None:
        """Hold the coil voltages (V, clipped to ±voltage_limit_v) for nstep physics steps."""
        voltages = np.asarray(voltages_v, dtype=float)
        if voltages.shape != (self.actuator_count,):
            raise ValueError(f"voltages must have shape ({self.actuator_count},), got {voltages.shape}")
        np.clip(voltages, -self.voltage_limit_v, self.voltage_limit_v, out=self.data.ctrl)
        mujoco.mj_step(self.model, self.data, nstep)
        speed = self.data.qvel[0]
        if not abs(speed) <= self.speed_bound_m_s or not np.all(np.isfinite(self.data.qpos)):
            raise Diverged(f"forward speed {speed!r} m/s left the bound ±{self.speed_bound_m_s} m/s")

    # --- readouts ---------------------------------------------------------------------------------------------

    def head_position(self) -> np.ndarray:
        """Position (x, y) of the head's centre, where the paper's marker sits (m)."""
        return self.data.qpos[0:2].copy()

    def forward_speed(self) -> float:
        """Head speed along the initial heading, +x being where the head pointed at rest (m/s)."""
        return float(self.data.qvel[0])

    def heading(self) -> float:
        """Yaw of the head from its initial heading, counter-clockwise seen from above (rad)."""
        return float(self.data.qpos[2])

    def joint_angles(self) -> np.ndarray:
        """Angles of the actuated joints, head to tail (rad)."""
        return self.data.qpos[3 : 3 + self.actuator_count].copy()

    def flap_angle(self) -> float:
        """Angle of the passive flap at the caudal fin's trailing edge (rad)."""
        return float(self.data.qpos[3 + self.actuator_count])

    def voltages(self) -> np.ndarray:
        """The coil voltages being applied, after clipping (V)."""
        return self.data.ctrl.copy()

    def time_s(self) -> float:
        """Simulated time since reset (s)."""
        return float(self.data.time)

    # --- batched open-loop path -------------------------------------------------------------------------------

    def rollout(self, voltages_v: np.ndarray, nstep: int = 1, threads: int | None = None) -> dict[str, np.ndarray]:
        """Swim B robots from the reset state under voltages (B, T, actuators), each row held nstep physics steps.

        Runs `mujoco.rollout` on `threads` threads (default: the usable CPUs, at most B), each with its own
        persistent MjData; the results do not depend on the thread count. Returns arrays sampled at the end of
        each row: head_position (B, T, 2), forward_speed (B, T), heading (B, T), joint_angles (B, T, actuators)
        and flap_angle (B, T). Non-finite states are left in place for the caller to judge.
        """
        voltages = np.asarray(voltages_v, dtype=float)
        if voltages.ndim != 3 or voltages.shape[2] != self.actuator_count:
            raise ValueError(f"voltages must have shape (B, T, {self.actuator_count}), got {voltages.shape}")
        batch = voltages.shape[0]
        if threads is None:
            threads = max(1, min(len(os.sched_getaffinity(0)), batch))
        if threads < 1:
            raise ValueError(f"threads must be at least 1, got {threads}")
        if nstep < 1:
            raise ValueError(f"nstep must be at least 1, got {nstep}")
        control = np.repeat(np.clip(voltages, -self.voltage_limit_v, self.voltage_limit_v), nstep, axis=1)
        while len(self._rollout_data) < threads:
            self._rollout_data.append(mujoco.MjData(self.model))
        pool_size = threads if threads > 1 else 0
        if pool_size not in self._pools:
            self._pools[pool_size] = mj_rollout.Rollout(nthread=pool_size)
        state, _ = self._pools[pool_size].rollout(
            self.model,
            self._rollout_data[:threads],
            np.tile(self.initial_state, (batch, 1)),
            control,
            initial_warmstart=np.zeros((batch, self.model.nv)),
        )
        end = state[:, nstep - 1 :: nstep]  # at the end of each row
        qpos = end[..., self._qpos]
        qvel = end[..., self._qvel]
        n = self.actuator_count
        return {
            "head_position": qpos[..., 0:2],
            "forward_speed": qvel[..., 0],
            "heading": qpos[..., 2],
            "joint_angles": qpos[..., 3 : 3 + n],
            "flap_angle": qpos[..., 3 + n],
        }

    def close(self) -> None:
        """Shut down the rollout thread pools."""
        for pool in self._pools.values():
            pool.close()
        self._pools.clear()
