# The robotic fish of seed 001 as an ODE (paper eq. 2-5). Fitted values are the paper's (Fig. 2).
_target_: bioswim.robots.fish_ode.FishODE
fin_gain: 0.46  # λ, fin angle per servo angle, from quasi-static square-wave runs (paper, step 1)
servo_speed_rad_s: 5.8  # Ω, the servo's top speed in eq. 2 (paper's fit, Fig. 2b)
servo_smoothing_rad: 0.29  # Δ, the error at which the servo leaves its speed limit, eq. 2 (paper's fit)
fin_natural_frequency_rad_s: 12.5  # ω0 of the fin oscillator, eq. 4 (paper's fit; the authors' code used 11.8)
fin_damping: 1.2  # ξ in eq. 4, the fin's damping term is ξ ω0 α' (paper's fit; the authors' code used 1.13)
thrust_coefficient: 0.0129  # Ct in eq. 5, N·s²/rad² (paper's ridge regression, Fig. 2a)
drag_coefficient: 0.254  # Cd in eq. 5; chosen: the paper gives no value, this is its authors' public simulation code's
mass_kg: 1.0  # m in eq. 5; chosen: the paper gives no value, its authors' simulation code used 1 (dimensionless units)
flow_speed_m_s: 0.06  # U, the opposing water-tunnel flow (paper, section III: 60 mm/s); changed from the paper: drag acts on the speed through the water, x' + U (eq. 5 has no flow term)
command_limit_deg: 60.0  # the servo's range, φc ∈ [−60°, 60°] (paper, section IV.A)
timestep_s: 0.02  # integration step (paper: its simulator's 20 ms)
integrator: exact  # changed from the paper (backward Euler): servo and fin integrated exactly, the body by Heun's method; backward_euler is the paper's scheme, semi_implicit_euler the anchors' (bioswim/robots/fish_ode_schemes.py)
speed_bound_m_s: 100.0  # a speed beyond this means the simulation diverged; chosen
