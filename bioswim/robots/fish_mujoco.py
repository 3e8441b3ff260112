"""The robotic fish of seed 001 in MuJoCo (paper, Fig. 7-8): dm_control's fish on one axis, against a flow.

The model is `fish_mujoco.xml` beside this module: one slide joint along the body axis (the paper's fish swims
in 1D), a servo-driven tail link and a compliant caudal-fin link on a spring, MuJoCo's ellipsoid fluid model
with a slender-body estimate of each geom's drag and the tunnel's flow as `wind`, and the servo modelled as a
hobby servo (position loop saturated at its stall torque, back-EMF damping) at the paper's fitted speed and
gain. Sizes are dm_control's fish. `docs/models/fish_mujoco.md` gives each physics choice with its reason;
`tests/test_fish_mujoco.py` checks them.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import mujoco
import numpy as np
from mujoco import rollout
from pydantic import Field

from bioswim.quantities import (
    RADIAN_SPAN_MAX,
    AngularSpeed,
    Coefficient,
    CoefficientOrZero,
    Density,
    InertiaOrZero,
    Speed,
    SpeedOrZero,
    Torque,
    ViscosityOrZero,
)
from bioswim.robots.divergence import Diverged
from bioswim.robots.mujoco_copy import BindsViews
from bioswim.robots.slender_body_drag import mujoco_axial_coefficients

XML_PATH = Path(__file__).with_name("fish_mujoco.xml")
STATE_SPEC = int(mujoco.mjtState.mjSTATE_FULLPHYSICS)
ROOT, SERVO, FIN = 0, 1, 2  # dof (and qpos) indices: slide, tail joint 1, tail joint 2
BATCH_STATE_BYTES = 256 * 2**20  # memory for the states of one rollout call; longer batches run in chunks


def state_offsets(model: mujoco.MjModel, spec: int = STATE_SPEC) -> dict[int, int]:
    """Where each component of a MuJoCo state vector of the given spec starts (components in bit order)."""
    offsets, offset, bit = {}, 0, 1
    while bit <= spec:
        if spec & bit:
            offsets[bit] = offset
            offset += mujoco.mj_stateSize(model, bit)
        bit <<= 1
    return offsets


def set_slender_body_drag(spec: mujoco.MjSpec, speed: float, kinematic_viscosity: float) -> None:
    """Give every fish geom the slender-body estimate of its drag along the body axis (MuJoCo's ellipsoid terms).

    Each geom's skin friction becomes its slender coefficient; the torso, which only ever moves along its axis,
    also takes its form drag as its blunt coefficient, while the fin links keep MuJoCo's default blunt term, the
    broadside force of a plate flapping across the flow, which is their thrust.
    """
    for geom in spec.geoms:
        if not geom.fluid_ellipsoid:
            continue
        blunt, slender = mujoco_axial_coefficients(tuple(geom.size), speed, kinematic_viscosity)
        coefficients = np.array(geom.fluid_coefs)
        coefficients[1] = slender
        if geom.name == "torso":
            coefficients[0] = blunt
        geom.fluid_coefs = coefficients


def move_virtual_mass_into_inertia(model: mujoco.MjModel) -> None:
    """Add each fish geom's added mass (MuJoCo's ellipsoid virtual mass) to its body; drop it from the fluid model."""
    rho = model.opt.density
    torso = model.jnt_bodyid[ROOT]
    for geom in np.flatnonzero(model.geom_fluid[:, 0] > 0):
        body = model.geom_bodyid[geom]
        aligned = np.allclose(model.geom_quat[geom], (1, 0, 0, 0)) and np.allclose(model.body_iquat[body], (1, 0, 0, 0))
        if model.body_geomnum[body] != 1 or not aligned or not np.allclose(model.geom_pos[geom], model.body_ipos[body]):
            raise ValueError("each fish body must hold one geom at its centre of mass, aligned with the body")
        virtual_mass, virtual_inertia = model.geom_fluid[geom, 6:9], model.geom_fluid[geom, 9:12]
        # the torso only slides along x; a tail link's points move along its normal (y) as it turns about z
        model.body_mass[body] += rho * virtual_mass[0 if body == torso else 1]
        model.body_inertia[body] += rho * virtual_inertia
    mujoco.mj_setConst(model, mujoco.MjData(model))  # subtree masses and the like; it recomputes geom_fluid
    model.geom_fluid[:, 6:12] = 0.0


class FishMujoco(BindsViews):
    """dm_control's fish on a slide joint: a servo-driven tail link, a spring-hinged fin, MuJoCo's water and flow."""

    NOT_COPIED = ("_ctrl", "_qpos", "_qvel", "_qfrc_fluid")

    READOUTS = ("position", "forward_speed", "fin_angle", "fin_rate", "servo_angle", "water_force_n")

    def __init__(
        self,
        *,
        servo_stall_torque_nm: Torque,
        servo_speed_rad_s: AngularSpeed,
        servo_smoothing_rad: Annotated[float, Field(ge=0.01, le=RADIAN_SPAN_MAX)],
        servo_armature_kg_m2: InertiaOrZero,
        tail_stiffness_nm_per_rad: Coefficient,
        tail_damping_nms_per_rad: CoefficientOrZero,
        flow_speed_m_s: SpeedOrZero,
        water_density_kg_m3: Density,
        water_viscosity_pa_s: ViscosityOrZero,
        drag_model: Literal["slender_body", "mujoco_default"],
        drag_reference_speed_m_s: Speed,
        command_limit_deg: Annotated[float, Field(gt=0, le=90)],
        timestep_s: Annotated[float, Field(gt=0, le=0.01)],
        speed_bound_m_s: Speed,
        threads: Annotated[int, Field(ge=1, le=64)],
    ) -> None:
        self.command_limit_rad = math.radians(command_limit_deg)
        self.timestep_s = timestep_s
        self.speed_bound_m_s = speed_bound_m_s
        spec = mujoco.MjSpec.from_file(str(XML_PATH))
        spec.option.timestep = timestep_s
        spec.option.density = water_density_kg_m3
        spec.option.viscosity = water_viscosity_pa_s
        spec.option.wind = [-flow_speed_m_s, 0.0, 0.0]
        if drag_model == "slender_body":
            set_slender_body_drag(spec, drag_reference_speed_m_s, water_viscosity_pa_s / water_density_kg_m3)
        servo_joint, fin_joint = spec.joint("tail1"), spec.joint("tail2")
        servo_joint.damping[0] = servo_stall_torque_nm / servo_speed_rad_s  # back-EMF: top speed Ω when saturated
        servo_joint.armature = servo_armature_kg_m2
        fin_joint.stiffness[0] = tail_stiffness_nm_per_rad
        fin_joint.damping[0] = tail_damping_nms_per_rad
        servo = spec.actuator("servo")
        gain = servo_stall_torque_nm / servo_smoothing_rad  # the torque saturates at an error of Δ
        servo.gainprm[0], servo.biasprm[1], servo.biasprm[2] = gain, -gain, 0.0
        servo.forcerange = [-servo_stall_torque_nm, servo_stall_torque_nm]
        servo.ctrlrange = [-self.command_limit_rad, self.command_limit_rad]
        self.model = spec.compile()
        # the fish's own mass: neutrally buoyant, the water it displaces (before the added mass joins the bodies)
        self.mass_kg = float(self.model.body_subtreemass[self.model.jnt_bodyid[ROOT]])
        move_virtual_mass_into_inertia(self.model)
        self.data = mujoco.MjData(self.model)
        self._rollout_data = [mujoco.MjData(self.model) for _ in range(threads)]
        self._scratch = mujoco.MjData(self.model)
        offsets = state_offsets(self.model)
        self._qpos_at = offsets[int(mujoco.mjtState.mjSTATE_QPOS)]
        self._qvel_at = offsets[int(mujoco.mjtState.mjSTATE_QVEL)]
        self._state_size = mujoco.mj_stateSize(self.model, STATE_SPEC)
        # persistent views into MjData: the step path reads and writes them without building new arrays
        self.bind_views()
        self.reset()

    def bind_views(self) -> None:
        """Views into this robot's MjData for the lean step path."""
        self._ctrl, self._qpos, self._qvel = self.data.ctrl, self.data.qpos, self.data.qvel
        self._qfrc_fluid = self.data.qfrc_fluid

    def reset(self, rng: np.random.Generator | None = None) -> None:
        """Put the fish at rest at x = 0 with the tail straight (the model has no randomness)."""
        del rng
        mujoco.mj_resetData(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)

    def step(self, command_rad: float, nstep: int = 1) -> None:
        """Hold the servo command φc (clipped to the servo's range by MuJoCo) for nstep physics steps."""
        self._ctrl[0] = command_rad
        mujoco.mj_step(self.model, self.data, nstep)
        speed = self._qvel[ROOT]
        if not abs(speed) <= self.speed_bound_m_s:  # also catches NaN
            raise Diverged(f"forward speed {float(speed)!r} m/s left the bound ±{self.speed_bound_m_s} m/s")

    def position(self) -> float:
        """Body position x along the tunnel, upstream positive (m)."""
        return float(self._qpos[ROOT])

    def forward_speed(self) -> float:
        """Body speed x' over the ground, upstream positive (m/s)."""
        return float(self._qvel[ROOT])

    def fin_angle(self) -> float:
        """The caudal fin's angle to the body axis: tail joint 1 + tail joint 2 (rad)."""
        return float(self._qpos[SERVO] + self._qpos[FIN])

    def fin_rate(self) -> float:
        """Angular velocity of the caudal fin relative to the body (rad/s)."""
        return float(self._qvel[SERVO] + self._qvel[FIN])

    def servo_angle(self) -> float:
        """Servo angle φ, tail joint 1 (rad)."""
        return float(self._qpos[SERVO])

    def water_force_n(self) -> float:
        """The water's net force on the fish along the body axis over the last physics step, upstream positive (N)."""
        return float(self._qfrc_fluid[ROOT])

    def rollout(self, controls_rad: np.ndarray, nstep: int = 1) -> dict[str, np.ndarray]:
        """Simulate B fish from rest under servo commands (B, T, 1), each held nstep physics steps.

        Runs `mujoco.rollout` on `threads` threads. Returns arrays of shape (B, T) sampled at the end of each
        command, one per name in READOUTS. Non-finite states are left in place for the caller to judge (see
        `bioswim.robots.divergence`).
        """
        controls = np.asarray(controls_rad, dtype=float)
        if controls.ndim != 3 or controls.shape[2] != 1:
            raise ValueError(f"controls must have shape (B, T, 1), got {controls.shape}")
        commands = controls[:, :, 0].T  # (T, B)
        if nstep < 1:
            raise ValueError(f"nstep must be at least 1, got {nstep}")
        steps, batch = commands.shape
        out = {name: np.empty((steps, batch)) for name in self.READOUTS}
        chunk = max(1, BATCH_STATE_BYTES // (8 * self._state_size * steps * nstep))
        for start in range(0, batch, chunk):
            columns = slice(start, min(start + chunk, batch))
            self._rollout_chunk(commands[:, columns], nstep, {name: array[:, columns] for name, array in out.items()})
        return {name: values.T for name, values in out.items()}

    def _rollout_chunk(self, commands: np.ndarray, nstep: int, out: dict[str, np.ndarray]) -> None:
        """Roll out the columns of commands (T, b) and write the readouts into out's (T, b) views."""
        batch = commands.shape[1]
        initial = np.empty(self._state_size)
        mujoco.mj_resetData(self.model, self._scratch)
        mujoco.mj_getState(self.model, self._scratch, initial, STATE_SPEC)
        control = np.repeat(commands.T, nstep, axis=1)[:, :, None]  # (b, T nstep, nu): one row per physics step
        data = self._rollout_data if len(self._rollout_data) > 1 else self._rollout_data[0]
        with np.errstate(invalid="ignore", over="ignore"):
            states, _ = rollout.rollout(self.model, data, initial[None, :], control)
        qpos, qvel = self._qpos_at, self._qvel_at
        end = states[:, nstep - 1 :: nstep].transpose(1, 0, 2)  # (T, b, nstate) at the end of each command
        out["position"][:] = end[:, :, qpos + ROOT]
        out["forward_speed"][:] = end[:, :, qvel + ROOT]
        out["servo_angle"][:] = end[:, :, qpos + SERVO]
        out["fin_angle"][:] = end[:, :, qpos + SERVO] + end[:, :, qpos + FIN]
        out["fin_rate"][:] = end[:, :, qvel + SERVO] + end[:, :, qvel + FIN]
        # the water force of each command's last physics step, evaluated at that step's start, as in `step`
        if nstep > 1:
            before = states[:, nstep - 2 :: nstep]
        else:  # the first command's only step starts from the initial state
            before = np.concatenate([np.broadcast_to(initial, (batch, 1, initial.size)), states[:, :-1]], axis=1)
        out["water_force_n"][:] = self._water_force(before.transpose(1, 0, 2))

    def _water_force(self, states: np.ndarray) -> np.ndarray:
        """The fluid force on the slide joint at each state of an array (..., nstate)."""
        model, scratch = self.model, self._scratch
        flat = states.reshape(-1, states.shape[-1])
        qpos = flat[:, self._qpos_at : self._qpos_at + model.nq]
        qvel = flat[:, self._qvel_at : self._qvel_at + model.nv]
        forces = np.empty(len(flat))
        scratch_qpos, scratch_qvel, fluid = scratch.qpos, scratch.qvel, scratch.qfrc_fluid
        for i in range(len(flat)):
            scratch_qpos[:] = qpos[i]
            scratch_qvel[:] = qvel[i]
            mujoco.mj_fwdPosition(model, scratch)
            mujoco.mj_fwdVelocity(model, scratch)
            forces[i] = fluid[ROOT]
        return forces.reshape(states.shape[:-1])
