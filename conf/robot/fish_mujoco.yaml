# The robotic fish of seed 001 in MuJoCo (paper, Fig. 7-8): dm_control's fish on a slide joint, against a flow.
# Geometry is in bioswim/robots/fish_mujoco.xml (dm_control's fish sizes); why each choice: that module's docstring.
_target_: bioswim.robots.fish_mujoco.FishMujoco
servo_stall_torque_nm: 0.35  # τs, the servo's torque limit (chosen: a micro hobby servo's stall torque, 3-4 kg·cm)
servo_speed_rad_s: 5.8  # Ω, the servo's top speed when saturated, set by its back-EMF damping τs/Ω (paper's fit)
servo_smoothing_rad: 0.29  # Δ, the error at which the servo's torque saturates, kp = τs/Δ (paper's fit of eq. 2)
servo_armature_kg_m2: 1.0e-4  # the gear train's reflected rotor inertia on tail joint 1 (chosen: rotor × ratio²)
tail_stiffness_nm_per_rad: 2.8e-3  # the fin hinge's spring (chosen: the fin in water then resonates at the paper's ω0)
tail_damping_nms_per_rad: 1.0e-5  # the fin hinge's own damping (chosen: small; the water damps the fin)
flow_speed_m_s: 0.06  # U, the opposing water-tunnel flow, MuJoCo's wind along −x (paper, section III: 60 mm/s)
water_density_kg_m3: 1000.0  # ρ of MuJoCo's fluid model (physics: water; dm_control's fish used 5000 for its drag model)
water_viscosity_pa_s: 1.0e-3  # μ of MuJoCo's fluid model (physics: water at 20 °C)
drag_model: slender_body  # physics: skin friction (Blasius) and form drag (Hoerner) as MuJoCo's coefficients; or mujoco_default
drag_reference_speed_m_s: 0.06  # the speed through the water of the drag's Reynolds number; chosen: the tunnel's flow, where holding station is decided
command_limit_deg: 60.0  # the servo's range, φc ∈ [−60°, 60°] (paper, section IV.A)
timestep_s: 0.002  # physics step, implicitfast (chosen: at 0.5 ms the speed through the water moves by < 1%)
speed_bound_m_s: 10.0  # a speed beyond this means the simulation diverged (chosen)
threads: 2  # threads of mujoco.rollout in simulate_batch; chosen: the reference machine's 2 cores
