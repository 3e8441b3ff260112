"""Building the beaver's MuJoCo model with MjSpec: cabin and float, two legs with webs, the tail, servos, added mass.

Each builder adds one part onto the world of `beaver.xml`; `docs/models/beaver.md` says why each part is
modelled as it is. `bioswim.robots.beaver.Beaver` calls them in order and keeps only the physics.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

TEMPLATE = Path(__file__).with_name("beaver.xml")
JOINTS = ("hip_left", "knee_left", "ankle_left", "hip_right", "knee_right", "ankle_right", "tail")
GRAVITY_M_S2 = 9.81
FLOAT_MASS_KG = 1e-4  # the float body's own mass (part of the cabin's); its gravcomp carries the cabin's buoyancy
FLUID_COEFS = [0.5, 0.01, 1.5, 1.0, 0.0]  # blunt, slender (skin friction), angular drag, Kutta, Magnus lift
SIDES = (("left", 1.0), ("right", -1.0))  # each side's sign of y; the right leg's servos turn about −y


@dataclass
class Buoyancy:
    """What the builders record for the added-mass and buoyancy pass: per moving body, its water and plate."""

    displaced_m3: dict[str, float] = field(default_factory=dict)  # the water each moving body displaces
    plate_sides: dict[str, list[float]] = field(default_factory=dict)  # the plates' (webs', tail's) drag boxes
    servo_joints: dict[str, str] = field(default_factory=dict)  # servo joint name → its kind (hip, knee, ...)


@dataclass(frozen=True)
class Cabin:
    """The cabin's size from the robot's mass and buoyancy: what the legs and tail leave it."""

    mass_kg: float
    volume_m3: float
    length_m: float  # rear face to the head's tip
    radius_m: float
    cob_x_m: float  # its centre of volume, from its centre (the body origin)


def box_inertia(mass: float, x: float, y: float, z: float) -> list[float]:
    """Principal inertia of a uniform box of sides x, y, z (kg·m²)."""
    return [mass * (y**2 + z**2) / 12, mass * (x**2 + z**2) / 12, mass * (x**2 + y**2) / 12]


def rod_inertia(mass: float, length: float, radius: float) -> list[float]:
    """Principal inertia of a solid cylinder along z (kg·m²)."""
    transverse = mass * (3 * radius**2 + length**2) / 12
    return [transverse, transverse, mass * radius**2 / 2]


def part_volumes(dims: dict) -> tuple[dict[str, tuple[float, float]], tuple[float, float]]:
    """(volume, density) of each moving part of a leg (thigh, calf, foot, web) and of the tail, from the dims."""
    limb = dims["limb_density_kg_m3"]
    leg_parts = {
        "thigh": (math.pi * dims["thigh_radius_m"] ** 2 * dims["thigh_length_m"], limb),
        "calf": (math.pi * dims["calf_radius_m"] ** 2 * dims["calf_length_m"], limb),
        "foot": (math.pi * dims["foot_radius_m"] ** 2 * dims["web_length_m"], limb),
        "web": (dims["web_thickness_m"] * dims["web_width_m"] * dims["web_length_m"], dims["web_density_kg_m3"]),
    }
    tail = (dims["tail_length_m"] * dims["tail_width_m"] * dims["tail_thickness_m"], dims["tail_density_kg_m3"])
    return leg_parts, tail


def size_cabin(
    mass_kg: float, radius_m: float, buoyancy_ratio: float, water_kg_m3: float, leg_parts: dict, tail: tuple
) -> Cabin:
    """The cabin (cylinder + hemispherical head) that displaces `buoyancy_ratio` × the robot's mass with legs and tail.

    `leg_parts` maps each leg part to its (volume, density); `tail` is the tail's (volume, density).
    """
    leg_volume = sum(volume for volume, _ in leg_parts.values())
    leg_mass = sum(volume * density for volume, density in leg_parts.values())
    cabin_mass = mass_kg - 2 * leg_mass - tail[0] * tail[1]
    cabin_volume = buoyancy_ratio * mass_kg / water_kg_m3 - 2 * leg_volume - tail[0]
    hemisphere = 2 / 3 * math.pi * radius_m**3
    cylinder_length = (cabin_volume - hemisphere) / (math.pi * radius_m**2)
    if cabin_mass <= 0.1 * mass_kg or cylinder_length <= 0.5 * radius_m:
        raise ValueError(
            f"the legs and tail leave the cabin {cabin_mass:.3g} kg and a {cylinder_length:.3g} m "
            f"cylinder: make them lighter or the robot heavier"
        )
    half = (cylinder_length + radius_m) / 2
    cob_x = (
        math.pi * radius_m**2 * cylinder_length * (-half + cylinder_length / 2)
        + hemisphere * (half - radius_m + 3 * radius_m / 8)
    ) / cabin_volume
    return Cabin(cabin_mass, cabin_volume, cylinder_length + radius_m, radius_m, cob_x)


def new_spec(timestep_s: float, water_kg_m3: float, viscosity_pa_s: float) -> mujoco.MjSpec:
    """The world of beaver.xml with the water's density and viscosity, gravity and the physics step."""
    spec = mujoco.MjSpec.from_file(str(TEMPLATE))
    spec.option.timestep = timestep_s
    spec.option.density = water_kg_m3
    spec.option.viscosity = viscosity_pa_s
    spec.option.gravity = [0.0, 0.0, -GRAVITY_M_S2]
    return spec


def with_fluid(geom: mujoco.MjsGeom, angular_drag: float = FLUID_COEFS[2]) -> mujoco.MjsGeom:
    """Let MuJoCo's ellipsoid fluid model act on this geom (its angular drag coefficient given)."""
    geom.fluid_ellipsoid = 1.0
    geom.fluid_coefs = [*FLUID_COEFS[:2], angular_drag, *FLUID_COEFS[3:]]
    return geom


def set_inertial(body: mujoco.MjsBody, mass: float, pos: list[float], inertia: list[float]) -> None:
    """An explicit inertial (the geoms carry none)."""
    body.explicitinertial = True
    body.mass, body.ipos, body.inertia = mass, pos, inertia


def add_cabin(spec: mujoco.MjSpec, cabin: Cabin, water_kg_m3: float, pitch_drag_coef: float) -> mujoco.MjsBody:
    """The cabin on its planar root (slides x, z; pitch), one ellipsoid for the water, the float at its CoB.

    `pitch_drag_coef` is the ellipsoid's angular drag coefficient (MuJoCo's default: 1.5).
    """
    half, radius = cabin.length_m / 2, cabin.radius_m
    body = spec.worldbody.add_body(name="cabin", pos=[0.0, 0.0, 0.0])
    body.add_joint(name="root_x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    body.add_joint(name="root_z", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
    body.add_joint(name="root_pitch", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, -1, 0])
    shell = [-half, 0, 0, half - radius, 0, 0]
    body.add_geom(
        name="cabin_shell", type=mujoco.mjtGeom.mjGEOM_CYLINDER, fromto=shell, size=[radius, 0, 0], material="cabin"
    )
    body.add_geom(
        name="head", type=mujoco.mjtGeom.mjGEOM_SPHERE, pos=[half - radius, 0, 0], size=[radius, 0, 0], material="head"
    )
    hull_size = [half, radius, radius]
    hull = body.add_geom(name="hull", type=mujoco.mjtGeom.mjGEOM_ELLIPSOID, size=hull_size, group=3, rgba=[0, 0, 0, 0])
    with_fluid(hull, pitch_drag_coef)
    body.add_site(name="imu", pos=[0, 0, 0])
    axial = cabin.mass_kg * radius**2 / 2
    transverse = cabin.mass_kg * (3 * radius**2 + cabin.length_m**2) / 12
    set_inertial(
        body, cabin.mass_kg - FLOAT_MASS_KG, [0.0, 0.0, 0.0], [axial, transverse, transverse]
    )  # placed by trim
    buoy = body.add_body(name="float", pos=[cabin.cob_x_m, 0.0, 0.0])
    set_inertial(buoy, FLOAT_MASS_KG, [0.0, 0.0, 0.0], [1e-9, 1e-9, 1e-9])
    buoy.gravcomp = water_kg_m3 * cabin.volume_m3 / FLOAT_MASS_KG
    # a geom the ellipsoid model sees with zero coefficients: without one, MuJoCo would apply its inertia-box
    # drag model to the float body
    inert = buoy.add_geom(name="float", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[1e-3, 0, 0], group=3)
    inert.fluid_ellipsoid = 1.0
    inert.fluid_coefs = [0.0] * 5
    return body


def add_leg(cabin: mujoco.MjsBody, side: str, sign: float, hip_pos: list[float], links: list[tuple], record: Buoyancy):
    """One hind leg at the hip: thigh → calf → foot on hinges about ±y, each a capsule in the water; its foot.

    `links` lists (part, joint, length, radius, volume, density) from the thigh down; the water each displaces
    and its servo joint go into `record`. Returns the foot body (the web hangs from it).
    """
    parent, pos = cabin, hip_pos
    for part, joint, length, radius, volume, density in links:
        body = parent.add_body(name=f"{part}_{side}", pos=pos)
        name = f"{joint}_{side}"
        body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, sign, 0])
        record.servo_joints[name] = joint
        capsule = [0, 0, 0, 0, 0, -length]
        geom = body.add_geom(name=f"{part}_{side}", type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=capsule)
        geom.size, geom.material = [radius, 0, 0], "leg"
        with_fluid(geom)
        mass = volume * density
        set_inertial(body, mass, [0, 0, -length / 2], rod_inertia(mass, length, radius))
        record.displaced_m3[body.name] = volume
        body.add_site(name=name, pos=[0, 0, 0])
        parent, pos = body, [0, 0, -length]
    parent.add_site(name=f"toe_{side}", pos=[0, 0, -links[-1][2]])
    return parent


def add_plate(
    parent: mujoco.MjsBody, name: str, pos: list[float], sides: list[float], centre: list[float],
    volume_density: tuple[float, float], material: str, record: Buoyancy,
) -> mujoco.MjsBody:  # fmt: skip
    """A thin plate (a web or the tail) on its own body: a box the inertia-box drag model will act on."""
    body = parent.add_body(name=name, pos=pos)
    geom = body.add_geom(
        name=name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=centre, size=[x / 2 for x in sides], material=material
    )
    with_fluid(geom)  # for the probe compile's virtual mass only; the plate's drag is the inertia-box model's
    volume, density = volume_density
    set_inertial(body, volume * density, centre, box_inertia(volume * density, *sides))
    record.displaced_m3[name] = volume
    record.plate_sides[name] = sides
    return body


def add_limbs(cabin: mujoco.MjsBody, dims: dict, leg_parts: dict, tail: tuple, record: Buoyancy) -> None:
    """Both hind legs, each foot with its web (a flap folding back to `web_fold_deg`), and the tail at the rear.

    `dims` holds the robot's lengths and angles by their config names; `leg_parts` and `tail` the (volume,
    density) of each part.
    """
    half = dims["cabin_length_m"] / 2
    for side, sign in SIDES:
        links = [
            ("thigh", "hip", dims["thigh_length_m"], dims["thigh_radius_m"], *leg_parts["thigh"]),
            ("calf", "knee", dims["calf_length_m"], dims["calf_radius_m"], *leg_parts["calf"]),
            ("foot", "ankle", dims["web_length_m"], dims["foot_radius_m"], *leg_parts["foot"]),
        ]
        hip = [-half + dims["hip_from_rear_m"], sign * dims["hip_half_track_m"], -dims["hip_below_axis_m"]]
        foot = add_leg(cabin, side, sign, hip, links, record)
        sides = [dims["web_thickness_m"], dims["web_width_m"], dims["web_length_m"]]
        centre = [0, 0, -dims["web_length_m"] / 2]
        web = add_plate(foot, f"web_{side}", [0, 0, 0], sides, centre, leg_parts["web"], "web", record)
        fold = web.add_joint(name=f"web_{side}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0])
        fold.range = [0.0, math.radians(dims["web_fold_deg"])]
        fold.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        fold.stiffness = [dims["web_stiffness_nm_per_rad"], 0.0, 0.0]
        fold.damping = [dims["web_damping_nms_per_rad"], 0.0, 0.0]
    sides = [dims["tail_length_m"], dims["tail_width_m"], dims["tail_thickness_m"]]
    tail_body = add_plate(cabin, "tail", [-half, 0, 0], sides, [-dims["tail_length_m"] / 2, 0, 0], tail, "tail", record)
    tail_body.add_joint(name="tail", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0])
    record.servo_joints["tail"] = "tail"


def add_servos(spec: mujoco.MjSpec, record: Buoyancy, limits_deg: dict, kp: float, force: float, speed: float,
               armature: float) -> np.ndarray:  # fmt: skip
    """A position servo on each of the 7 joints (stall torque, back-EMF damping, rotor armature): their limits (rad).

    The right leg's servos are mirror-mounted: their range is the mirror image of the left one's.
    """
    limits = np.empty((len(JOINTS), 2))
    for i, name in enumerate(JOINTS):
        low, high = np.radians(limits_deg[record.servo_joints[name]])
        if name.endswith("_right"):
            low, high = -high, -low
        limits[i] = low, high
        joint = spec.joint(name)
        joint.range = [low, high]
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        joint.damping = [force / speed, 0.0, 0.0]  # back-EMF
        joint.armature = armature
        servo = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        servo.set_to_position(kp=kp)
        servo.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        servo.forcerange = [-force, force]
        servo.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        servo.ctrlrange = [low, high]
    return limits


def add_added_mass(spec: mujoco.MjSpec, record: Buoyancy, water_kg_m3: float, pitch_inertia_ratio: float) -> dict:
    """Added mass from a probe compile's virtual masses: the cabin's into its root's armature, the rest into bodies.

    The cabin's added pitch inertia is `pitch_inertia_ratio` × its ellipsoid's (the hull is a cylinder with a
    head, not an ellipsoid; its legs and tail move the water about it too). A plate keeps the inertia of its drag
    box (the inertia-box model reads it); every moving body's weight in water is cancelled by its gravcomp.
    Returns the added mass of each (kg).
    """
    probe = spec.compile()
    virtual_mass = {probe.geom(g).name: probe.geom_fluid[g, 6:12] * water_kg_m3 for g in range(probe.ngeom)}
    hull_mass, hull_inertia = virtual_mass["hull"][:3], virtual_mass["hull"][3:]
    spec.joint("root_x").armature = float(hull_mass[0])
    spec.joint("root_z").armature = float(hull_mass[2])
    spec.joint("root_pitch").armature = pitch_inertia_ratio * float(hull_inertia[1])
    added_mass = {"cabin_surge": float(hull_mass[0]), "cabin_heave": float(hull_mass[2])}
    for body_name, volume in record.displaced_m3.items():
        body = spec.body(body_name)
        added = virtual_mass[body.first_geom().name]
        extra_mass = float(added[:3].max())  # cross-flow (a plate's normal)
        solid = body.mass
        body.mass = solid + extra_mass
        if body_name in record.plate_sides:
            # the inertia-box fluid model reads the drag box from mass and inertia: keep the plate's box
            body.inertia = box_inertia(solid + extra_mass, *record.plate_sides[body_name])
            body.first_geom().fluid_ellipsoid = 0.0
        else:
            body.inertia = [value + float(added[4]) for value in body.inertia]  # added inertia about y
        body.gravcomp = (water_kg_m3 * volume + extra_mass) / (solid + extra_mass)
        added_mass[body_name] = extra_mass
    return added_mass
