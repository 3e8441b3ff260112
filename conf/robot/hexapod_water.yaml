# The amphibious hexapod of seed 002 under water: the 4-DOF model M ν' + C(ν) ν + D(ν) ν = τ, η' = J(ψ) ν.
# The paper gives the model's structure, not its identified values: every number below is chosen for the land
# robot's 3.1 kg in a body of about 0.30 × 0.25 × 0.10 m with paddling legs (quadratic damping ½ ρ C_d A, C_d ≈ 1).
_target_: bioswim.robots.hexapod_water.HexapodWater
mass_kg: 3.1  # m, chosen: the land robot's mass (conf/robot/hexapod.yaml, REFERENCE.md's prototype): one robot
inertia_z_kg_m2: 0.04  # I_z, chosen: a 3.1 kg box of 0.30 × 0.25 m, m (a² + b²) / 12 ≈ 0.039
added_mass_surge_kg: 0.5  # −X_u̇, chosen: a fifth of the mass for motion along the long axis
added_mass_sway_kg: 1.5  # −Y_v̇, chosen: larger for the flatter side
added_mass_heave_kg: 2.0  # −Z_ẇ, chosen: largest for the broad top, near the mass of water displaced
added_inertia_yaw_kg_m2: 0.01  # −N_ṙ, chosen: a third of I_z
linear_damping_surge_n_s_m: 1.0  # X_u, chosen: small linear (skin-friction) term
linear_damping_sway_n_s_m: 1.5  # Y_v, chosen
linear_damping_heave_n_s_m: 2.0  # Z_w, chosen
linear_damping_yaw_n_m_s: 0.02  # N_r, chosen
quadratic_damping_surge_n_s2_m2: 12.5  # X_|u|u, chosen: ½ ρ C_d A, C_d 1, frontal area 0.25 × 0.10 m²
quadratic_damping_sway_n_s2_m2: 15.0  # Y_|v|v, chosen: ½ ρ C_d A, C_d 1, side area 0.30 × 0.10 m²
quadratic_damping_heave_n_s2_m2: 37.5  # Z_|w|w, chosen: ½ ρ C_d A, C_d 1, top area 0.30 × 0.25 m²
quadratic_damping_yaw_n_m_s2: 0.01  # N_|r|r, chosen: of the order of ρ C_d A (L/2)³ for the side area
thrust_limit_surge_n: 0.3  # largest surge force of the paddling legs, chosen: gives a top speed ≈ 0.12 m/s
thrust_limit_sway_n: 0.15  # largest sway force, chosen (the paper's controllers do not use sway)
thrust_limit_heave_n: 0.4  # largest heave force; fitted: to the paper's ≈ 0.06 m/s descent (a top descent speed ≈ 0.07 m/s)
thrust_limit_yaw_n_m: 0.04  # largest yaw moment, chosen: about 0.3 N of differential thrust on a 0.12 m arm
net_buoyancy_n: 0.05  # buoyancy minus weight at zero thrust, chosen: slightly positive (≈ 5 g), it floats up
current_speed_m_s: 0.0  # the water current's speed over ground; chosen: still water (hexapod_water_pool.yaml has a pool's)
current_heading_deg: 0.0  # the current's direction from world +x, counter-clockwise; chosen (null: drawn per mission from its seed)
thrust_ripple_fraction: 0.0  # the paddling strokes' thrust pulse, a fraction of the mean; chosen: none (a mean-force model)
paddle_frequency_hz: 1.5  # the legs' stroke rate, the pulse's frequency; chosen: a paddling leg's ≈ 1-2 strokes/s
yaw_rate_noise_rad_s: 0.0  # the yaw-rate sensor's noise (std per reading); chosen: an ideal sensor
timestep_s: 0.01  # fixed RK4 step, chosen (the slowest time constant is ~1 s, the fastest ~0.3 s)
speed_bound_m_s: 10.0  # a body speed beyond this means the simulation diverged; chosen
