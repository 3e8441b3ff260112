"""The amphibious hexapod of seed 002 on land in MuJoCo: a body, six 3-joint legs, velocity servos, foot sensors.

The robot is built with MjSpec onto the world in `hexapod.xml` (gravity, a height-field floor). World x is the
walking direction (the body's front points to +x at reset), z is up, y points to the robot's left.

**Structure.** A box body with six legs, three a side, in `LEGS` order (left front, middle, rear; right front,
middle, rear). Each leg: a coxa on a yaw hinge at the body's edge, a femur on a pitch hinge at the coxa's end, a
tibia on a pitch hinge at the femur's end, ending in a sphere foot; 18 joints in `JOINTS` order (per leg: coxa,
femur, tibia), as the paper's 18 joints. The paper gives none of the dimensions or masses: all are chosen (3.1 kg
in all, as the throw-away prototype of docs REFERENCE); conf/robot/hexapod.yaml says which.

**Joint convention** (of every velocity command and angle readout). Each leg's frame has x pointing outward from
its hip (at `mount` angle from +x: ±45° front, ±90° middle, ±135° rear), z up. All joints zero: coxa, femur and
tibia in a straight horizontal line outward. Coxa: positive turns the leg counter-clockwise seen from above (the
same sense on every leg, so a forward swing is positive on the right legs, negative on the left). Femur: positive
lifts the femur (and foot). Tibia: positive folds the tibia down (and in). The standing pose: coxa 0, femur up by
φ, tibia folded 90° + φ so it hangs vertically, with φ from `standing_height_m`.

**H, the standing height** (`standing_height_m`): the height of the body's centre (the free joint's origin, the
body box's centre) above flat ground in the standing pose, feet on the ground: H = tibia + foot radius − femur·sin φ.
Terrains' roughness is given in units of H (`terrain_roughness_h`: 0 flat, 0.5, 1, 1.5 as the paper's 0.5H,
1H, 1.5H rugged terrains) and means the terrain's peak-to-peak height over the arena.

**Reset** fills the hfield with the configured terrain (`set_terrain` changes it for the next reset; the same
seed gives the same terrain every reset) and spawns the robot level, at rest, facing +x, at x = −arena/2 +
`start_margin_m`, y = 0, legs in the standing pose and servos commanded still, its body centre at the highest
terrain point under its footprint (the feet's rectangle, plus a cell) + H + `spawn_clearance_m`. It is not
settled: it drops the clearance and lands on the first steps (≈ 0.3 s to rest on flat ground).

Physics choices, and why (each is checked by `tests/test_hexapod.py`):

* **Free root joint**: the body may walk, turn, tilt and flip over (`is_flipped`).
* **Velocity servos** because the paper's action is the 18 joint angular velocities: a `velocity` actuator
  (torque kv·(command − joint speed), saturated at the servo's stall torque by `forcerange`), commands clipped to
  ±`max_joint_speed_deg_s`. A zero command is a stiff damper, not a position hold: under the standing load
  (≈ 5 N per foot) the femurs sag at ≈ load torque / kv ≈ 1°/s (REFERENCE: velocity actuators learned faster than
  position targets but sag at zero action). Joint limits bound the motion; the gear train's reflected rotor
  inertia (≈ 1e-7 kg·m² rotor × 300² gear ratio) is each joint's armature. It also keeps the torque-limited loop
  stable at 5 ms: MuJoCo's implicit step drops the kv damping while the force is clamped, and with 0.002 kg·m² a
  leg driven in the air chattered between ± the stall torque, running at 3.7× its command.
* **Contacts**: only between the robot and the ground (not leg with leg, the geoms' contype/conaffinity), pyramidal
  friction 1.0, MuJoCo's default soft contact. Feet are spheres, so the contact with the hfield is smooth.
* **Foot contact**: a `touch` sensor on a site sphere a little larger than each foot, which sums the normal forces of
  the contacts inside it (≈ 5 N per standing foot); `foot_contacts` binarizes it at `contact_threshold_n`, as the
  paper's boolean c_foot.
* **Floor**: one hfield covering the arena (`arena_length_m` × `arena_width_m`, vertices every `cell_m`) above a
  solid base; its edges are the arena's end (no floor beyond).
* **implicitfast** at 5 ms (REFERENCE's prototype): the servo damping kv is treated implicitly; the lean step path
  is one `mj_step(model, data, nstep)` after clipping the command into `data.ctrl` in place.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import mujoco
import numpy as np
from pydantic import Field

from bioswim.robots.divergence import Diverged
from bioswim.robots.mujoco_copy import BindsViews
from bioswim.robots.terrain import fill_hfield, rugged_heights

TEMPLATE = Path(__file__).with_name("hexapod.xml")
# (name, hip x as a fraction of the body's half length, side: +1 left / −1 right, mount angle from +x, degrees)
LEGS = (
    ("lf", 1.0, 1.0, 45.0),
    ("lm", 0.0, 1.0, 90.0),
    ("lr", -1.0, 1.0, 135.0),
    ("rf", 1.0, -1.0, -45.0),
    ("rm", 0.0, -1.0, -90.0),
    ("rr", -1.0, -1.0, -135.0),
)
PARTS = ("coxa", "femur", "tibia")
JOINTS = tuple(f"{leg}_{part}" for leg, *_ in LEGS for part in PARTS)

Positive = Annotated[float, Field(gt=0)]
NonNegative = Annotated[float, Field(ge=0)]
Degrees = Annotated[float, Field(ge=-180, le=180)]


class Hexapod(BindsViews):
    """The amphibious hexapod on land: box body, six coxa-femur-tibia legs on velocity servos, an hfield (seed 002)."""

    NOT_COPIED = ("_ctrl", "_qpos", "_qvel", "_touch", "_body_xmat")

    JOINTS = JOINTS
    LEGS = tuple(leg for leg, *_ in LEGS)

    def __init__(
        self,
        mass_kg: Positive = 3.1,
        body_length_m: Positive = 0.3,
        body_width_m: Positive = 0.16,
        body_height_m: Positive = 0.05,
        coxa_length_m: Positive = 0.05,
        femur_length_m: Positive = 0.1,
        tibia_length_m: Positive = 0.12,
        leg_radius_m: Positive = 0.012,
        foot_radius_m: Positive = 0.015,
        coxa_mass_kg: Positive = 0.06,
        femur_mass_kg: Positive = 0.08,
        tibia_mass_kg: Positive = 0.05,
        standing_height_m: Positive = 0.1,
        servo_kv_nms_per_rad: Positive = 20.0,
        servo_force_limit_nm: Positive = 2.0,
        max_joint_speed_deg_s: Positive = 300.0,
        servo_armature_kg_m2: NonNegative = 0.01,
        coxa_min_deg: Degrees = -45.0,
        coxa_max_deg: Degrees = 45.0,
        femur_min_deg: Degrees = -60.0,
        femur_max_deg: Degrees = 90.0,
        tibia_min_deg: Degrees = 0.0,
        tibia_max_deg: Degrees = 160.0,
        friction: Positive = 1.0,
        contact_threshold_n: Positive = 1.0,
        flip_tilt_deg: Annotated[float, Field(gt=0, le=180)] = 90.0,
        arena_length_m: Positive = 10.0,
        arena_width_m: Positive = 4.0,
        cell_m: Positive = 0.05,
        hfield_base_m: Positive = 0.1,
        terrain_roughness_h: NonNegative = 0.0,
        terrain_seed: Annotated[int, Field(ge=0)] = 0,
        bump_size_m: Positive = 0.1,
        start_margin_m: Positive = 0.5,
        spawn_clearance_m: NonNegative = 0.01,
        timestep_s: Annotated[float, Field(gt=0, le=0.01)] = 0.005,
        speed_bound_m_s: Positive = 20.0,
    ) -> None:
        limits = {
            "coxa": (coxa_min_deg, coxa_max_deg),
            "femur": (femur_min_deg, femur_max_deg),
            "tibia": (tibia_min_deg, tibia_max_deg),
        }
        for name, (low, high) in limits.items():
            if not low < high:
                raise ValueError(f"robot.{name}_min_deg={low:g} must be below robot.{name}_max_deg={high:g}")
        legs_mass = 6 * (coxa_mass_kg + femur_mass_kg + tibia_mass_kg)
        self.body_mass_kg = mass_kg - legs_mass
        if self.body_mass_kg <= 0.2 * mass_kg:
            raise ValueError(f"the legs ({legs_mass:.3g} kg) leave the body {self.body_mass_kg:.3g} kg of {mass_kg} kg")
        sin_phi = (tibia_length_m + foot_radius_m - standing_height_m) / femur_length_m
        if not -1 < sin_phi < 1:
            raise ValueError(
                f"standing_height_m={standing_height_m} is out of the legs' reach (tibia + foot ± femur: "
                f"{tibia_length_m + foot_radius_m - femur_length_m:.3g}.."
                f"{tibia_length_m + foot_radius_m + femur_length_m:.3g} m)"
            )
        femur_stand = math.asin(sin_phi)
        tibia_stand = math.pi / 2 + femur_stand
        if standing_height_m <= body_height_m / 2 + spawn_clearance_m:
            raise ValueError(f"standing_height_m={standing_height_m} leaves the body on the ground")
        for name, angle in (("femur", femur_stand), ("tibia", tibia_stand)):
            low, high = np.radians(limits[name])
            if not low <= angle <= high:
                raise ValueError(f"the standing pose's {name} angle {math.degrees(angle):.1f}° is outside its limits")
        self.mass_kg = mass_kg
        self.standing_height_m = standing_height_m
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

        spec = mujoco.MjSpec.from_file(str(TEMPLATE))
        spec.option.timestep = timestep_s
        self._rows = round(arena_width_m / cell_m) + 1
        self._cols = round(arena_length_m / cell_m) + 1
        hfield = spec.hfield("terrain")
        hfield.nrow, hfield.ncol = self._rows, self._cols
        hfield.size = [arena_length_m / 2, arena_width_m / 2, 1.0, hfield_base_m]
        hfield.userdata = [0.0] * (self._rows * self._cols)

        body = spec.worldbody.add_body(name="body", pos=[0.0, 0.0, standing_height_m])
        body.add_freejoint(name="root")
        body.add_geom(
            name="body",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[body_length_m / 2, body_width_m / 2, body_height_m / 2],
            mass=self.body_mass_kg,
            material="body",
        )
        body.add_site(name="imu", pos=[0, 0, 0], size=[0.01, 0, 0])
        ranges = {name: np.radians(value) for name, value in limits.items()}
        self.joint_limits_rad = np.empty((len(JOINTS), 2))
        self.standing_pose_rad = np.tile([0.0, femur_stand, tibia_stand], len(LEGS))
        for leg, x_frac, side, mount_deg in LEGS:
            mount = math.radians(mount_deg)
            hip = body.add_body(
                name=f"{leg}_coxa",
                pos=[x_frac * body_length_m / 2, side * body_width_m / 2, 0.0],
                quat=[math.cos(mount / 2), 0.0, 0.0, math.sin(mount / 2)],
            )
            femur = hip.add_body(name=f"{leg}_femur", pos=[coxa_length_m, 0, 0])
            tibia = femur.add_body(name=f"{leg}_tibia", pos=[femur_length_m, 0, 0])
            links = [
                (hip, "coxa", [0, 0, 1], coxa_length_m, coxa_mass_kg),
                (femur, "femur", [0, -1, 0], femur_length_m, femur_mass_kg),
                (tibia, "tibia", [0, 1, 0], tibia_length_m, tibia_mass_kg),
            ]
            for link, part, axis, length, mass in links:
                joint = link.add_joint(name=f"{leg}_{part}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=axis)
                joint.range = list(ranges[part])
                joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
                joint.armature = servo_armature_kg_m2
                link.add_geom(
                    name=f"{leg}_{part}",
                    type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                    fromto=[0, 0, 0, length, 0, 0],
                    size=[leg_radius_m, 0, 0],
                    mass=mass,
                    material="leg",
                    friction=[friction, 0.005, 0.0001],
                )
            tibia.add_geom(
                name=f"{leg}_foot",
                type=mujoco.mjtGeom.mjGEOM_SPHERE,
                pos=[tibia_length_m, 0, 0],
                size=[foot_radius_m, 0, 0],
                mass=0.0,
                material="foot",
                friction=[friction, 0.005, 0.0001],
            )
            tibia.add_site(name=f"{leg}_foot", pos=[tibia_length_m, 0, 0], size=[1.3 * foot_radius_m, 0, 0])
            spec.add_sensor(
                name=f"{leg}_touch",
                type=mujoco.mjtSensor.mjSENS_TOUCH,
                objtype=mujoco.mjtObj.mjOBJ_SITE,
                objname=f"{leg}_foot",
            )
        for i, name in enumerate(JOINTS):
            self.joint_limits_rad[i] = ranges[name.split("_")[1]]
            servo = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
            servo.set_to_velocity(kv=servo_kv_nms_per_rad)
            servo.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
            servo.ctrlrange = [-self.max_joint_speed_rad_s, self.max_joint_speed_rad_s]
            servo.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            servo.forcerange = [-servo_force_limit_nm, servo_force_limit_nm]
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)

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

        # the footprint: the feet's rectangle in the standing pose, plus a foot and a cell, about the body's centre
        self.data.qpos[7:] = self.standing_pose_rad
        mujoco.mj_kinematics(m, self.data)
        feet = np.array([self.data.geom_xpos[m.geom(f"{leg}_foot").id][:2] for leg, *_ in LEGS])
        self.footprint_half_m = np.abs(feet).max(axis=0) + foot_radius_m + cell_m
        self.set_terrain(terrain_roughness_h, terrain_seed)
        self.reset()

    # --- terrain -------------------------------------------------------------------------------------------------

    def set_terrain(self, roughness_h: float, seed: int) -> None:
        """Use a terrain of peak-to-peak `roughness_h` × H from `seed` from the next reset on."""
        if roughness_h < 0:
            raise ValueError(f"terrain roughness {roughness_h} H must be ≥ 0")
        self.terrain_roughness_h, self.terrain_seed = float(roughness_h), int(seed)
        self.heights_m = rugged_heights(
            self._rows, self._cols, roughness_h * self.standing_height_m, seed, self.bump_size_m, self.cell_m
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

    def forward_distance(self) -> float:
        """Distance the body's centre moved along world x since reset (m)."""
        return float(self._qpos[0]) - self._start_x

    def time_s(self) -> float:
        """Simulated time since reset (s)."""
        return float(self.data.time)
