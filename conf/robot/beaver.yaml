# Written by `bioswim fit` from beaver.yaml: lines that say `fitted` hold fitted values, SI units.
# The beaver-like robot of seed 000 in MuJoCo: a cabin with a hemispherical head, two 3-servo hind legs with
# passive webs, a 1-servo tail, in still water (bioswim/robots/beaver.py explains each modelling choice).
# SI units; degrees only in `*_deg` keys. Joint angles: each servo's zero is the leg hanging straight down.
_target_: bioswim.robots.beaver.Beaver
mass_kg: 3.25  # total mass (paper, Table 1)
cabin_radius_m: 0.06  # the cabin cylinder's radius; chosen (its length follows from buoyancy_ratio)
thigh_length_m: 0.1  # l1; the paper gives the hind limb's 200 mm (Table 1), the even split is chosen
calf_length_m: 0.1  # l2; chosen, so that l1 + l2 = the paper's 200 mm hind limb
thigh_radius_m: 0.016  # the thigh as a rod housing the knee servo; chosen
calf_radius_m: 0.013  # the calf as a rod housing the ankle servo; chosen
foot_radius_m: 0.005  # the foot's toe spine as a thin rod, as long as the web; chosen
web_length_m: 0.075  # length of the web (paper, Table 1)
web_width_m: 0.03  # the web's width; fitted ± 0.00994 by `bioswim fit` on the paper's open-loop pitch ranges
web_thickness_m: 0.003  # the web's thickness; chosen (a rubber membrane)
tail_length_m: 0.24  # tail length (paper, Table 1)
tail_width_m: 0.2  # the flat tail's width; fitted ± 0.114 by `bioswim fit` on the paper's open-loop pitch ranges
tail_thickness_m: 0.006  # the tail's thickness; chosen
hip_from_rear_m: 0.04  # the hips' distance ahead of the cabin's rear face; chosen
hip_below_axis_m: 0.03  # the hips' depth below the cabin's axis; chosen
hip_half_track_m: 0.085  # the hips' distance from the midline, just outside the cabin; chosen
limb_density_kg_m3: 1200.0  # mean density of thigh, calf and foot (printed shells around servos); chosen
web_density_kg_m3: 1100.0  # the web's density (rubber); chosen
tail_density_kg_m3: 1100.0  # the tail's density (an elastic, fairly hard material, paper §2.1); chosen
buoyancy_ratio: 1.0  # buoyancy / weight: near-neutral, as a trimmed underwater robot; chosen
cob_above_com_m: 0.006286  # the centre of buoyancy above the cycle-averaged centre of mass; fitted ± 0.00113 by `bioswim fit` on the paper's open-loop pitch ranges
cabin_pitch_drag_coef: 3.413  # the cabin ellipsoid's angular drag coefficient; fitted ± 8.93 by `bioswim fit` on the paper's open-loop pitch ranges
cabin_pitch_inertia_ratio: 1.205  # the cabin's added pitch inertia as a multiple of its ellipsoid's; fitted ± 2.47 by `bioswim fit` on the paper's open-loop pitch ranges
web_fold_deg: 55.76  # how far the web folds back on the recovery (the hinge's open stop is at 0); fitted ± 35.8 by `bioswim fit` on the paper's open-loop pitch ranges
web_stiffness_nm_per_rad: 0.002  # the web's weak spring back to open; chosen
web_damping_nms_per_rad: 0.0001  # the web hinge's own damping; chosen (the water damps it far more)
servo_kp_nm_per_rad: 30.0  # the servos' position gain; chosen (saturates at 0.1 rad of error)
servo_force_limit_nm: 3.0  # stall torque of the paper's "high-torque" servos (≈ 30 kg·cm); chosen
servo_speed_rad_s: 10.0  # the servos' no-load speed (≈ 0.1 s / 60°), sets their back-EMF damping; chosen
servo_armature_kg_m2: 0.001  # the gear train's reflected rotor inertia per servo joint; chosen
hip_min_deg: -90.0  # hip range: thigh forward horizontal (left leg's convention); chosen
hip_max_deg: 90.0  # hip range: thigh backward horizontal; chosen
knee_min_deg: 0.0  # knee range: straight leg; chosen
knee_max_deg: 150.0  # knee range: flexed, shin folded back; chosen
ankle_min_deg: -90.0  # ankle range, toes turned forward; chosen
ankle_max_deg: 90.0  # ankle range, toes turned back; chosen
tail_min_deg: -45.0  # tail servo range, tip down; chosen
tail_max_deg: 45.0  # tail servo range, tip up; chosen
water_density_kg_m3: 1000.0  # ρ of fresh water, for MuJoCo's fluid model and the buoyancy (physics)
water_viscosity_pa_s: 0.001  # μ of water at 20 °C (physics)
timestep_s: 0.005  # physics step, implicitfast; chosen (divides a 0.25 s control step; as 0.5 ms within 1%)
speed_bound_m_s: 10.0  # a cabin speed beyond this means the simulation diverged; chosen
