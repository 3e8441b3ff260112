"""The amphibious hexapod of seed 002 on land in MuJoCo: a body, six 3-joint legs, velocity servos, foot sensors.

Built onto the world of `hexapod.xml` (gravity, a height-field floor) by `bioswim.robots.hexapod_model`. World
x is the walking direction, z is up, y points to the robot's left. Six coxa-femur-tibia legs in `LEGS` order,
18 joints in `JOINTS` order; the action is the 18 joints' angular velocities (velocity servos). H, the standing
height, is the unit of the terrains' roughness (0, 0.5H, 1H, 1.5H). The paper gives no dimension or mass: all
are chosen (conf/robot/hexapod.yaml). `docs/models/hexapod.md` gives the joint convention, the reset and each
physics choice with its reason; `tests/test_hexapod.py` checks them.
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
    Force,
    InertiaOrZero,
    Length,
    LengthOrZero,
    Mass,
    Seed,
    Speed,
    Torque,
)
from bioswim.robots.divergence import Diverged
from bioswim.robots.hexapod_model import (
    JOINTS,
    LEGS,
    add_body,
    add_leg,
    add_servos,
    joint_ranges_deg,
    new_spec,
    standing_angles,
)
from bioswim.robots.mujoco_copy import BindsViews
from bioswim.robots.terrain import fill_hfield, rugged_heights


class Hexapod(BindsViews):
    """The amphibious hexapod on land: box body, six coxa-femur-tibia legs on velocity servos, an hfield (seed 002)."""

    NOT_COPIED = ("_ctrl", "_qpos", "_qvel", "_touch", "_body_xmat", "_configuration")

    JOINTS = JOINTS
    LEGS = tuple(leg for leg, *_ in LEGS)

    def __init__(
        self,
        *,
        mass_kg: Mass,
        body_length_m: Length,
        body_width_m: Length,
        body_height_m: Length,
        coxa_length_m: Length,
        femur_length_m: Length,
        tibia_length_m: Length,
        leg_radius_m: Length,
        foot_radius_m: Length,
        coxa_mass_kg: Mass,
        femur_mass_kg: Mass,
        tibia_mass_kg: Mass,
        standing_height_m: Length,
        servo_kv_nms_per_rad: Coefficient,
        servo_force_limit_nm: Torque,
        max_joint_speed_deg_s: AngularSpeed,
        servo_armature_kg_m2: InertiaOrZero,
        coxa_min_deg: Angle,
        coxa_max_deg: Angle,
        femur_min_deg: Angle,
        femur_max_deg: Angle,
        tibia_min_deg: Angle,
        tibia_max_deg: Angle,
        friction: Coefficient,
        contact_threshold_n: Force,
        flip_tilt_deg: Annotated[float, Field(gt=0, le=180)],
        arena_length_m: Length,
        arena_width_m: Length,
        cell_m: Length,
        hfield_base_m: Length,
        terrain_roughness_h: CoefficientOrZero,
        terrain_seed: Seed,
        bump_size_m: Length,
        start_margin_m: Length,
        spawn_clearance_m: LengthOrZero,
        timestep_s: Annotated[float, Field(gt=0, le=0.01)],
        speed_bound_m_s: Speed,
    ) -> None:
        dims = {name: value for name, value in locals().items() if name != "self"}  # the parameters, for the builders
        limits_deg = joint_ranges_deg(dims)
        legs_mass = 6 * (coxa_mass_kg + femur_mass_kg + tibia_mass_kg)
        self.body_mass_kg = mass_kg - legs_mass
        if self.body_mass_kg <= 0.2 * mass_kg:
            raise ValueError(f"the legs ({legs_mass:.3g} kg) leave the body {self.body_mass_kg:.3g} kg of {mass_kg} kg")
        femur_stand, tibia_stand = standing_angles(dims, limits_deg)
        self.mass_kg = mass_kg
        self.timestep_s = timestep_s
        self.speed_bound_m_s = speed_bound_m_s
        self.contact_threshold_n = contact_threshold_n
        self.max_joint_speed_rad_s = math.radians(max_joint_speed_deg_s)
        self.joint_count = len(JOINTS)
        self._cos_flip = math.cos(math.radians(flip_tilt_deg))
        self.arena_length_m, self.arena_width_m, self.cell_m = arena_length_m, arena_width_m, cell_m
        self.bump_size_m = bump_size_m
        self.spawn_clearance_m = spawn_clearance_m
        self.start_xy_m = np.array([-arena_length_m / 2 + start_margin_m, 0.0])
        self.standing_pose_rad = np.tile([0.0, femur_stand, tibia_stand], len(LEGS))

        spec, self._rows, self._cols = new_spec(dims)
        body = add_body(spec, dims, self.body_mass_kg)
        ranges = {name: np.radians(value) for name, value in limits_deg.items()}
        for leg in LEGS:
            add_leg(spec, body, leg, dims, ranges)
        self.joint_limits_rad = add_servos(spec, dims, ranges, self.max_joint_speed_rad_s)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self._bind_indices()
        self.feet_half_m, self.standing_height_m = self._standing_readouts(foot_radius_m)
        self.footprint_half_m = self.feet_half_m + cell_m
        edge = np.array([arena_length_m / 2, arena_width_m / 2]) - self.footprint_half_m
        self._centre_edge_m = tuple(edge.tolist())  # how far the body's centre may go from the middle (x, y)
        self.relief_window = tuple(int(n) for n in np.round(2 * self.feet_half_m[::-1] / cell_m) + 1)
        self.set_terrain(terrain_roughness_h, terrain_seed)
        self.reset()

    def _bind_indices(self) -> None:
        """Indices and persistent views for the lean step path (the joints' qpos, the touch sensors' data)."""
        m = self.model
        self._hfield = m.hfield("terrain").id
        self._body = m.body("body").id
        self._joint_qpos = np.array([m.jnt_qposadr[m.joint(name).id] for name in JOINTS])
        self._touch_adr = np.array([m.sensor_adr[m.sensor(f"{leg}_touch").id] for leg, *_ in LEGS])
        if not np.array_equal(self._joint_qpos, np.arange(7, 7 + len(JOINTS))):
            raise AssertionError("the leg joints' qpos are expected right after the free joint's")
        if not np.array_equal(self._touch_adr, np.arange(len(LEGS))):
            raise AssertionError("the touch sensors are expected first in sensordata")
        self.bind_views()

    def _standing_readouts(self, foot_radius_m: float) -> tuple[np.ndarray, float]:
        """Read off the standing pose: half the feet's rectangle, and H above the lowest foot (m).

        The rectangle (x, y) is about the body's centre, a foot's radius included; H is the body centre's height
        above the feet's lowest point, the unit of the terrains' relief.
        """
        m = self.model
        self.data.qpos[:7] = [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0]
        self.data.qpos[7:] = self.standing_pose_rad
        mujoco.mj_kinematics(m, self.data)
        feet = np.array([self.data.geom_xpos[m.geom(f"{leg}_foot").id] for leg, *_ in LEGS])
        lowest = float(feet[:, 2].min()) - foot_radius_m
        return np.abs(feet[:, :2]).max(axis=0) + foot_radius_m, 1.0 - lowest

    # --- terrain -------------------------------------------------------------------------------------------------

    def set_terrain(self, roughness_h: float, seed: int) -> None:
        """From the next reset, a terrain from `seed` whose relief under the footprint is `roughness_h` × H."""
        if roughness_h < 0:
            raise ValueError(f"terrain roughness {roughness_h} H must be ≥ 0")
        self.terrain_roughness_h, self.terrain_seed = float(roughness_h), int(seed)
        relief_m = roughness_h * self.standing_height_m
        self.heights_m = rugged_heights(
            self._rows, self._cols, relief_m, seed, self.bump_size_m, self.cell_m, self.relief_window
        )

    def vertex_xy(self) -> tuple[np.ndarray, np.ndarray]:
        """World x of the hfield's columns and y of its rows (m): `heights_m[r, c]` lies at (x[c], y[r])."""
        return (
            np.linspace(-self.arena_length_m / 2, self.arena_length_m / 2, self._cols),
            np.linspace(-self.arena_width_m / 2, self.arena_width_m / 2, self._rows),
        )

    def spawn_height_m(self) -> float:
        """The body centre's height at spawn: highest terrain under the footprint + H + clearance (m)."""
        x, y = self.vertex_xy()
        (sx, sy), (hx, hy) = self.start_xy_m, self.footprint_half_m
        cols = (x >= sx - hx) & (x <= sx + hx)
        rows = (y >= sy - hy) & (y <= sy + hy)
        ground = float(self.heights_m[np.ix_(rows, cols)].max())
        return ground + self.standing_height_m + self.spawn_clearance_m

    # --- simulation ----------------------------------------------------------------------------------------------

    def bind_views(self) -> None:
        """Views into this robot's MjData for the lean step path."""
        d = self.data
        self._ctrl, self._qpos, self._qvel = d.ctrl, d.qpos, d.qvel
        self._touch = d.sensordata[: len(LEGS)]
        self._body_xmat = d.xmat[self._body]
        self._configuration = d.qpos.view()  # qpos, read-only: what configuration() hands out
        self._configuration.flags.writeable = False

    def reset(self, rng: np.random.Generator | None = None) -> None:
        """Fill the hfield with the terrain, spawn the robot standing, level, at rest above the start; no randomness."""
        del rng
        fill_hfield(self.model, self._hfield, self.heights_m)
        mujoco.mj_resetData(self.model, self.data)
        qpos = self._qpos
        qpos[0:2] = self.start_xy_m
        qpos[2] = self.spawn_height_m()
        qpos[3:7] = [1.0, 0.0, 0.0, 0.0]
        qpos[7:] = self.standing_pose_rad
        self._start_x = float(qpos[0])
        mujoco.mj_forward(self.model, self.data)

    def step(self, joint_velocities_rad_s: np.ndarray, nstep: int = 1) -> None:
        """Command the 18 joint speeds (rad/s, `JOINTS` order, clipped to the servos' speed) for nstep physics steps."""
        ctrl, limit = self._ctrl, self.max_joint_speed_rad_s
        np.minimum(np.maximum(joint_velocities_rad_s, -limit, out=ctrl), limit, out=ctrl)  # in place, no allocation
        mujoco.mj_step(self.model, self.data, nstep)
        qvel, bound = self._qvel, self.speed_bound_m_s
        if not (abs(qvel[0]) <= bound and abs(qvel[1]) <= bound and abs(qvel[2]) <= bound):  # catches NaN
            raise Diverged(f"body velocity {qvel[:3]!r} m/s left the bound ±{bound} m/s")

    # --- readouts ------------------------------------------------------------------------------------------------

    def configuration(self) -> np.ndarray:
        """Body position (m), orientation quaternion and the 18 joint angles (rad): a read-only view of qpos."""
        return self._configuration

    def body_position(self) -> np.ndarray:
        """World position (x, y, z) of the body's centre (m)."""
        return self._qpos[0:3].copy()

    def body_quaternion(self) -> np.ndarray:
        """The body's orientation as a unit quaternion (w, x, y, z), world from body."""
        return self._qpos[3:7].copy()

    def body_rpy(self) -> np.ndarray:
        """The body's roll, pitch, yaw (rad; intrinsic z-y-x: yaw, then pitch, then roll)."""
        w, x, y, z = self._qpos[3:7]
        roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
        pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
        yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        return np.array([roll, pitch, yaw])

    def joint_angles(self) -> np.ndarray:
        """The 18 joint angles in `JOINTS` order (rad, the module's joint convention)."""
        return self._qpos[7:].copy()

    def foot_forces(self) -> np.ndarray:
        """Each foot's touch sensor in `LEGS` order: the normal contact force on it (N)."""
        return self._touch.copy()

    def foot_contacts(self) -> np.ndarray:
        """Each foot on the ground (touch force above `contact_threshold_n`), in `LEGS` order."""
        return self._touch > self.contact_threshold_n

    def is_flipped(self) -> bool:
        """Whether the body's up axis tilts more than `flip_tilt_deg` from world up."""
        return bool(self._body_xmat[8] < self._cos_flip)

    def is_off_field(self) -> bool:
        """Whether the body's centre is within a footprint of the field's edge, where the ground ends."""
        x, y = self._qpos[0:2].tolist()
        x_edge, y_edge = self._centre_edge_m
        return abs(x) > x_edge or abs(y) > y_edge

    def forward_distance(self) -> float:
        """Distance the body's centre moved along world x since reset (m)."""
        return float(self._qpos[0]) - self._start_x

    def time_s(self) -> float:
        """Simulated time since reset (s)."""
        return float(self.data.time)
