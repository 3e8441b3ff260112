"""The beaver-like robot of seed 000 in MuJoCo: a cabin, two paddling hind legs with passive webs, and a tail.

Built onto the world of `beaver.xml` by `bioswim.robots.beaver_model` (one builder per part). World x is the
swimming direction, z is up, y points to the robot's left. 7 position servos in `JOINTS` order; a positive
command turns the left leg's links backward and the right leg's mirror-mounted ones the other way (`MIRROR`).
The paper gives the mass (3.25 kg), the hind limb (200 mm), the web (75 mm) and the tail (240 mm); every other
value is chosen (conf/robot/beaver.yaml says which). `docs/models/beaver.md` gives the joint convention and
each physics choice with its reason; `tests/test_beaver.py` checks them.
"""

from __future__ import annotations

import math
from typing import Annotated

import mujoco
import numpy as np
from pydantic import Field

from bioswim.quantities import (
    Angle,
    AngularSpeed,
    Coefficient,
    CoefficientOrZero,
    Density,
    InertiaOrZero,
    Length,
    LengthOrZero,
    Mass,
    SignedLength,
    Speed,
    Torque,
    ViscosityOrZero,
)
from bioswim.robots.beaver_model import (
    FLOAT_MASS_KG,
    JOINTS,
    SIDES,
    Buoyancy,
    add_added_mass,
    add_cabin,
    add_limbs,
    add_servos,
    new_spec,
    part_volumes,
    size_cabin,
)
from bioswim.robots.divergence import Diverged
from bioswim.robots.mujoco_copy import BindsViews

# command = MIRROR × (left-leg-equivalent angle): the right leg's servos are mirror-mounted
MIRROR = np.array([1.0, 1.0, 1.0, -1.0, -1.0, -1.0, 1.0])


class Beaver(BindsViews):
    """The beaver-like robot: cabin, two 3-servo hind legs with passive webs, a 1-servo tail, in water (seed 000)."""

    NOT_COPIED = ("_ctrl", "_qpos", "_qvel")

    JOINTS = JOINTS

    def __init__(
        self,
        *,
        mass_kg: Mass,
        cabin_radius_m: Length,
        thigh_length_m: Length,
        calf_length_m: Length,
        thigh_radius_m: Length,
        calf_radius_m: Length,
        foot_radius_m: Length,
        web_length_m: Length,
        web_width_m: Length,
        web_thickness_m: Length,
        tail_length_m: Length,
        tail_width_m: Length,
        tail_thickness_m: Length,
        hip_from_rear_m: LengthOrZero,
        hip_below_axis_m: SignedLength,
        hip_half_track_m: Length,
        limb_density_kg_m3: Density,
        web_density_kg_m3: Density,
        tail_density_kg_m3: Density,
        buoyancy_ratio: Annotated[float, Field(gt=0.5, lt=1.5)],
        cob_above_com_m: SignedLength,
        cabin_pitch_drag_coef: CoefficientOrZero,
        cabin_pitch_inertia_ratio: Annotated[float, Field(gt=0, le=5)],
        web_fold_deg: Annotated[float, Field(gt=0, le=120)],
        web_stiffness_nm_per_rad: CoefficientOrZero,
        web_damping_nms_per_rad: CoefficientOrZero,
        servo_kp_nm_per_rad: Coefficient,
        servo_force_limit_nm: Torque,
        servo_speed_rad_s: AngularSpeed,
        servo_armature_kg_m2: InertiaOrZero,
        hip_min_deg: Angle,
        hip_max_deg: Angle,
        knee_min_deg: Angle,
        knee_max_deg: Angle,
        ankle_min_deg: Angle,
        ankle_max_deg: Angle,
        tail_min_deg: Angle,
        tail_max_deg: Angle,
        water_density_kg_m3: Density,
        water_viscosity_pa_s: ViscosityOrZero,
        timestep_s: Annotated[float, Field(gt=0, le=0.01)],
        speed_bound_m_s: Speed,
    ) -> None:
        dims = {name: value for name, value in locals().items() if name != "self"}  # the parameters, for the builders
        limits_deg = {
            "hip": (hip_min_deg, hip_max_deg),
            "knee": (knee_min_deg, knee_max_deg),
            "ankle": (ankle_min_deg, ankle_max_deg),
            "tail": (tail_min_deg, tail_max_deg),
        }
        for name, (low, high) in limits_deg.items():
            if not low < high:
                raise ValueError(f"robot.{name}_min_deg={low:g} must be below robot.{name}_max_deg={high:g}")
        self.mass_kg = mass_kg
        self.thigh_length_m, self.calf_length_m = thigh_length_m, calf_length_m
        self.timestep_s = timestep_s
        self.speed_bound_m_s = speed_bound_m_s
        self.cob_above_com_m = cob_above_com_m
        rho = water_density_kg_m3
        leg_parts, tail = part_volumes(dims)
        cabin = size_cabin(mass_kg, cabin_radius_m, buoyancy_ratio, rho, leg_parts, tail)
        self.cabin_mass_kg, self.cabin_length_m = cabin.mass_kg, cabin.length_m

        spec = new_spec(timestep_s, rho, water_viscosity_pa_s)
        cabin_body = add_cabin(spec, cabin, rho, cabin_pitch_drag_coef)
        record = Buoyancy()
        add_limbs(cabin_body, {**dims, "cabin_length_m": cabin.length_m}, leg_parts, tail, record)
        self.joint_limits_rad = add_servos(spec, record, limits_deg, servo_kp_nm_per_rad, servo_force_limit_nm,
                                           servo_speed_rad_s, servo_armature_kg_m2)  # fmt: skip
        self.added_mass_kg = add_added_mass(spec, record, rho, cabin_pitch_inertia_ratio)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self._scratch = mujoco.MjData(self.model)
        self._bind_indices()
        self.rest_pose_rad = np.zeros(len(JOINTS))  # legs hanging straight down until a gait is set
        self.trim(self.rest_pose_rad[None])
        self.reset()

    def _bind_indices(self) -> None:
        """Indices and persistent views for the lean step path, and each body's solid mass (for the trim)."""
        m = self.model
        self._cabin = m.body("cabin").id
        self._servo_qpos = np.array([m.jnt_qposadr[m.joint(name).id] for name in JOINTS])
        self._web_qpos = np.array([m.jnt_qposadr[m.joint(f"web_{side}").id] for side, _ in SIDES])
        self.bind_views()
        self._low = np.ascontiguousarray(self.joint_limits_rad[:, 0])
        self._high = np.ascontiguousarray(self.joint_limits_rad[:, 1])
        self._solid_mass = {b: m.body_mass[b] - self.added_mass_kg.get(m.body(b).name, 0.0) for b in range(1, m.nbody)}
        self._solid_mass[self._cabin] = self.cabin_mass_kg - FLOAT_MASS_KG

    # --- trim --------------------------------------------------------------------------------------------------

    def centres(self, pose_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Centres of mass and of buoyancy (x, z) in the cabin's frame for a pose of the 7 servo joints (m)."""
        m, d = self.model, self._scratch
        d.qpos[:] = 0.0
        d.qpos[self._servo_qpos] = pose_rad
        mujoco.mj_kinematics(m, d)
        weight = np.zeros(3)
        lift = np.zeros(3)
        total_weight = total_lift = 0.0
        for body in range(1, m.nbody):
            mass = self._solid_mass[body]
            name = m.body(body).name
            displaced = m.body_gravcomp[body] * m.body_mass[body] - self.added_mass_kg.get(name, 0.0)
            weight += mass * d.xipos[body]
            lift += displaced * d.xipos[body]
            total_weight += mass
            total_lift += displaced
        return (weight / total_weight)[[0, 2]], (lift / total_lift)[[0, 2]]

    def trim(self, poses_rad: np.ndarray) -> None:
        """Place the cabin's ballast: the CoB `cob_above_com_m` above the CoM, both averaged over the poses (n, 7)."""
        poses = np.atleast_2d(np.asarray(poses_rad, dtype=float))
        m = self.model
        m.body_ipos[self._cabin] = 0.0
        com, cob = np.mean([self.centres(pose) for pose in poses], axis=0)
        cabin_mass = self._solid_mass[self._cabin]
        target = cob - np.array([0.0, self.cob_above_com_m])
        shift = (target - com) * self.mass_kg / cabin_mass  # moving the cabin's mass moves the CoM by mass share
        m.body_ipos[self._cabin, [0, 2]] = shift
        mujoco.mj_setConst(m, self._scratch)  # constants that depend on the mass distribution
        m.geom_fluid[:, 6:12] = 0.0  # mj_setConst recomputes the fluid model's virtual mass: it is in the inertia
        self.trim_poses_rad = poses

    # --- simulation ----------------------------------------------------------------------------------------------

    def bind_views(self) -> None:
        """Views into this robot's MjData for the lean step path."""
        self._ctrl, self._qpos, self._qvel = self.data.ctrl, self.data.qpos, self.data.qvel

    def set_gait(self, cycle_targets_rad: np.ndarray) -> None:
        """Trim for a gait (its joint targets over one cycle, (n, 7)); rest at its first pose, so it starts smoothly."""
        cycle = np.atleast_2d(np.asarray(cycle_targets_rad, dtype=float))
        self.trim(cycle)
        self.rest_pose_rad = cycle[0].copy()
        self.reset()

    def rest_pitch_rad(self, pose_rad: np.ndarray) -> float:
        """The still-water equilibrium pitch of the robot holding a pose: its CoB straight above its CoM (rad)."""
        com, cob = self.centres(pose_rad)
        ahead, above = cob - com
        return math.atan2(ahead, above)

    def reset(
        self, rng: np.random.Generator | None = None, pose_rad: np.ndarray | None = None, pitch_rad: float | None = None
    ) -> None:
        """At rest at the origin, the servos holding `pose_rad` (default `rest_pose_rad`); no randomness.

        The cabin is pitched at `pitch_rad`, by default the pose's still-water equilibrium (as a robot left floating).
        """
        del rng
        pose = self.rest_pose_rad if pose_rad is None else np.asarray(pose_rad, dtype=float)
        mujoco.mj_resetData(self.model, self.data)
        np.clip(pose, self._low, self._high, out=self._ctrl)
        self._qpos[self._servo_qpos] = self._ctrl
        self._qpos[2] = self.rest_pitch_rad(self._ctrl) if pitch_rad is None else pitch_rad
        mujoco.mj_forward(self.model, self.data)

    def apply_pitch_moment(self, moment_nm: float) -> None:
        """An external pitch moment on the cabin, nose up positive, held until changed or reset (N·m)."""
        self.data.qfrc_applied[2] = moment_nm

    def step(self, joint_targets_rad: np.ndarray, nstep: int = 1) -> None:
        """Hold the 7 servo targets (rad, command convention, clipped to the joint limits) for nstep physics steps."""
        np.clip(joint_targets_rad, self._low, self._high, out=self._ctrl)
        mujoco.mj_step(self.model, self.data, nstep)
        self._check()

    def step_trajectory(self, targets_rad: np.ndarray, substeps: int = 1) -> None:
        """Apply each row of targets (n, 7) for `substeps` physics steps, in order."""
        model, data, ctrl, low, high = self.model, self.data, self._ctrl, self._low, self._high
        for row in targets_rad:
            np.clip(row, low, high, out=ctrl)
            mujoco.mj_step(model, data, substeps)
        self._check()

    def _check(self) -> None:
        """Raise Diverged on a non-finite state or a speed beyond the bound."""
        qvel = self._qvel
        if not (abs(qvel[0]) <= self.speed_bound_m_s and abs(qvel[1]) <= self.speed_bound_m_s):  # catches NaN
            raise Diverged(f"cabin velocity ({qvel[0]!r}, {qvel[1]!r}) m/s left the bound ±{self.speed_bound_m_s} m/s")
        if not math.isfinite(self._qpos[2]):
            raise Diverged(f"pitch {self._qpos[2]!r} is not finite")

    # --- readouts ------------------------------------------------------------------------------------------------

    def pitch(self) -> float:
        """Pitch of the cabin, nose up positive (rad)."""
        return float(self._qpos[2])

    def pitch_rate(self) -> float:
        """Pitch rate of the cabin, nose up positive (rad/s)."""
        return float(self._qvel[2])

    def pitch_fluid_moment(self) -> float:
        """The water's pitch moment on the whole robot about the cabin's centre, nose up positive (N·m)."""
        return float(self.data.qfrc_fluid[2])

    def joint_angles(self) -> np.ndarray:
        """The 7 servo angles in `JOINTS` order, command convention (rad)."""
        return self._qpos[self._servo_qpos]

    def web_angles(self) -> np.ndarray:
        """Fold of the left and right webs: 0 open, positive folded back (rad)."""
        return self._qpos[self._web_qpos]

    def forward_speed(self) -> float:
        """Speed of the cabin's centre along world x, the swimming direction (m/s)."""
        return float(self._qvel[0])

    def position(self) -> np.ndarray:
        """Position (x, z) of the cabin's centre from where it was at reset (m)."""
        return self._qpos[0:2].copy()

    def time_s(self) -> float:
        """Simulated time since reset (s)."""
        return float(self.data.time)
