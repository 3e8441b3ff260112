# The amphibious hexapod of seed 002 on land in MuJoCo: a box body, six coxa-femur-tibia legs on velocity servos,
# foot touch sensors, on a height-field arena (bioswim/robots/hexapod.py explains each modelling choice).
# SI units; degrees only in `*_deg` keys. Flat terrain; hexapod_rugged_*.yaml are the paper's rugged terrains.
_target_: bioswim.robots.hexapod.Hexapod
mass_kg: 3.1  # total mass; chosen (the throw-away prototype's, REFERENCE; the paper gives none)
body_length_m: 0.3  # the body box's length along x; chosen
body_width_m: 0.16  # the body box's width; chosen
body_height_m: 0.05  # the body box's thickness; chosen
coxa_length_m: 0.05  # hip yaw axis to femur pitch axis; chosen
femur_length_m: 0.1  # femur pitch axis to tibia pitch axis; chosen
tibia_length_m: 0.12  # tibia pitch axis to the foot's centre; chosen
leg_radius_m: 0.012  # the leg links' capsule radius; chosen
foot_radius_m: 0.015  # the sphere foot's radius; chosen
coxa_mass_kg: 0.06  # each coxa link with its femur servo; chosen
femur_mass_kg: 0.08  # each femur link with its tibia servo; chosen
tibia_mass_kg: 0.05  # each tibia link with its foot; chosen (the body gets the rest of mass_kg)
standing_height_m: 0.1  # H: the body centre's height above flat ground standing (sets the femur's lift); chosen
servo_kv_nms_per_rad: 20.0  # velocity servos' gain (torque per rad/s of speed error); chosen (≈ 1°/s sag standing)
servo_force_limit_nm: 2.0  # servo stall torque (≈ 20 kg·cm hobby servo); chosen; with the no-load speed, the back-EMF (physics)
max_joint_speed_deg_s: 300.0  # the commanded joint speed's bound, the action's range, the motors' no-load speed (≈ 0.2 s / 60°); chosen
servo_armature_kg_m2: 0.01  # the gear train's reflected rotor inertia per joint (≈ 1e-7 kg·m² × 300²); chosen (0.002 chattered at the torque limit)
coxa_min_deg: -45.0  # coxa yaw range (clockwise seen from above); chosen
coxa_max_deg: 45.0  # coxa yaw range (counter-clockwise); chosen
femur_min_deg: -60.0  # femur range, lowered; chosen
femur_max_deg: 90.0  # femur range, raised vertical; chosen
tibia_min_deg: 0.0  # tibia range, in line with the femur; chosen
tibia_max_deg: 160.0  # tibia range, folded down and in; chosen
friction: 1.0  # sliding friction coefficient of the legs and feet on the ground; chosen
contact_threshold_n: 1.0  # a foot is in contact above this touch force (≈ 5 N standing, REFERENCE); chosen
flip_tilt_deg: 90.0  # flipped when the body's up axis tilts beyond this from world up; chosen
arena_length_m: 20.0  # the hfield's extent along x; chosen: beyond the farthest 1000-step walk of the learned gaits
arena_width_m: 4.0  # the hfield's extent along y; chosen
cell_m: 0.05  # the hfield's vertex spacing; chosen
hfield_base_m: 0.1  # depth of the solid under the hfield's zero; chosen
terrain_roughness_h: 0.0  # relief under the robot (peak-to-peak within its feet's rectangle) in units of H: 0 is the paper's flat terrain
terrain_seed: 0  # seed of the terrain's random bumps; chosen
bump_size_m: 0.1  # the bumps' Gaussian smoothing length (bumps ≈ 3× as wide: leg-scale features); chosen
start_margin_m: 0.5  # the spawn point's distance from the arena's −x edge; chosen
spawn_clearance_m: 0.01  # the feet's height above the highest terrain under them at spawn; chosen
timestep_s: 0.005  # physics step, implicitfast (REFERENCE's prototype); chosen
speed_bound_m_s: 20.0  # a body speed beyond this means the simulation diverged; chosen
