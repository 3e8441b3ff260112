"""Building the hexapod's MuJoCo model with MjSpec: the standing pose, the arena's hfield, body, six legs, servos.

Each builder adds one part onto the world of `hexapod.xml`; `docs/models/hexapod.md` says why each part is
modelled as it is. `bioswim.robots.hexapod.Hexapod` calls them in order and keeps only the physics.
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np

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


def joint_ranges_deg(dims: dict) -> dict[str, tuple[float, float]]:
    """Each joint kind's (min, max) from the dims, checked to be in order."""
    limits = {part: (dims[f"{part}_min_deg"], dims[f"{part}_max_deg"]) for part in PARTS}
    for name, (low, high) in limits.items():
        if not low < high:
            raise ValueError(f"robot.{name}_min_deg={low:g} must be below robot.{name}_max_deg={high:g}")
    return limits


def standing_angles(dims: dict, limits_deg: dict[str, tuple[float, float]]) -> tuple[float, float]:
    """Femur and tibia angles of the standing pose: the body's centre H above flat ground, the tibia vertical."""
    tibia, foot, femur = dims["tibia_length_m"], dims["foot_radius_m"], dims["femur_length_m"]
    height = dims["standing_height_m"]
    sin_phi = (tibia + foot - height) / femur
    if not -1 < sin_phi < 1:
        raise ValueError(
            f"standing_height_m={height} is out of the legs' reach (tibia + foot ± femur: "
            f"{tibia + foot - femur:.3g}..{tibia + foot + femur:.3g} m)"
        )
    femur_stand = math.asin(sin_phi)
    tibia_stand = math.pi / 2 + femur_stand
    if height <= dims["body_height_m"] / 2 + dims["spawn_clearance_m"]:
        raise ValueError(f"standing_height_m={height} leaves the body on the ground")
    for name, angle in (("femur", femur_stand), ("tibia", tibia_stand)):
        low, high = np.radians(limits_deg[name])
        if not low <= angle <= high:
            raise ValueError(f"the standing pose's {name} angle {math.degrees(angle):.1f}° is outside its limits")
    return femur_stand, tibia_stand


def new_spec(dims: dict) -> tuple[mujoco.MjSpec, int, int]:
    """The world of hexapod.xml at the physics step, its hfield sized to the arena: the spec, rows and columns."""
    spec = mujoco.MjSpec.from_file(str(TEMPLATE))
    spec.option.timestep = dims["timestep_s"]
    rows = round(dims["arena_width_m"] / dims["cell_m"]) + 1
    cols = round(dims["arena_length_m"] / dims["cell_m"]) + 1
    hfield = spec.hfield("terrain")
    hfield.nrow, hfield.ncol = rows, cols
    hfield.size = [dims["arena_length_m"] / 2, dims["arena_width_m"] / 2, 1.0, dims["hfield_base_m"]]
    hfield.userdata = [0.0] * (rows * cols)
    return spec, rows, cols


def add_body(spec: mujoco.MjSpec, dims: dict, body_mass_kg: float) -> mujoco.MjsBody:
    """The box body on a free joint, its IMU site at its centre."""
    body = spec.worldbody.add_body(name="body", pos=[0.0, 0.0, dims["standing_height_m"]])
    body.add_freejoint(name="root")
    body.add_geom(
        name="body",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[dims["body_length_m"] / 2, dims["body_width_m"] / 2, dims["body_height_m"] / 2],
        mass=body_mass_kg,
        material="body",
    )
    body.add_site(name="imu", pos=[0, 0, 0], size=[0.01, 0, 0])
    return body


def add_leg(spec: mujoco.MjSpec, body: mujoco.MjsBody, leg: tuple, dims: dict, ranges_rad: dict) -> None:
    """One leg at its mount: coxa (yaw), femur and tibia (pitch) capsules, a sphere foot and its touch sensor."""
    name, x_frac, side, mount_deg = leg
    mount = math.radians(mount_deg)
    hip = body.add_body(
        name=f"{name}_coxa",
        pos=[x_frac * dims["body_length_m"] / 2, side * dims["body_width_m"] / 2, 0.0],
        quat=[math.cos(mount / 2), 0.0, 0.0, math.sin(mount / 2)],
    )
    femur = hip.add_body(name=f"{name}_femur", pos=[dims["coxa_length_m"], 0, 0])
    tibia = femur.add_body(name=f"{name}_tibia", pos=[dims["femur_length_m"], 0, 0])
    friction = [dims["friction"], 0.005, 0.0001]
    for link, part, axis in ((hip, "coxa", [0, 0, 1]), (femur, "femur", [0, -1, 0]), (tibia, "tibia", [0, 1, 0])):
        joint = link.add_joint(name=f"{name}_{part}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=axis)
        joint.range = list(ranges_rad[part])
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        joint.armature = dims["servo_armature_kg_m2"]
        link.add_geom(
            name=f"{name}_{part}",
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            fromto=[0, 0, 0, dims[f"{part}_length_m"], 0, 0],
            size=[dims["leg_radius_m"], 0, 0],
            mass=dims[f"{part}_mass_kg"],
            material="leg",
            friction=friction,
        )
    tip, foot = [dims["tibia_length_m"], 0, 0], dims["foot_radius_m"]
    tibia.add_geom(
        name=f"{name}_foot", type=mujoco.mjtGeom.mjGEOM_SPHERE, pos=tip, size=[foot, 0, 0], mass=0.0, material="foot",
        friction=friction,
    )  # fmt: skip
    tibia.add_site(name=f"{name}_foot", pos=tip, size=[1.3 * foot, 0, 0])
    spec.add_sensor(
        name=f"{name}_touch", type=mujoco.mjtSensor.mjSENS_TOUCH, objtype=mujoco.mjtObj.mjOBJ_SITE,
        objname=f"{name}_foot",
    )  # fmt: skip


def add_servos(spec: mujoco.MjSpec, dims: dict, ranges_rad: dict, max_speed_rad_s: float) -> np.ndarray:
    """A DC-motor velocity servo on each of the 18 joints (kv, stall torque, no-load speed): the joints' limits (rad).

    The motor's back-EMF is a joint damping of stall torque / no-load speed, and the servo feeds its command
    forward through it, so the joint torque is clip(kv·(ω* − ω) + d·ω*, ±stall) − d·ω: a free joint runs at its
    command, and at speed ω the servo drives with at most stall · (1 − ω / no-load speed).
    """
    limits = np.empty((len(JOINTS), 2))
    force, kv = dims["servo_force_limit_nm"], dims["servo_kv_nms_per_rad"]
    back_emf = force / max_speed_rad_s
    for i, name in enumerate(JOINTS):
        limits[i] = ranges_rad[name.split("_")[1]]
        spec.joint(name).damping = [back_emf, 0.0, 0.0]
        servo = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        servo.set_to_velocity(kv=kv)
        servo.gainprm[0] = kv + back_emf  # the command fed forward through the back-EMF
        servo.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        servo.ctrlrange = [-max_speed_rad_s, max_speed_rad_s]
        servo.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        servo.forcerange = [-force, force]
    return limits
