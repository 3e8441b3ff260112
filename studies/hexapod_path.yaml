# Seed 002, in water: the hexapod follows a sigmoid path in the horizontal plane with LOS guidance (circle of
# acceptance R = 0.13 m) and PID on yaw and surge, depth held. The paper: tracking errors 0.030 / 0.110 /
# 0.060 m and heading errors 4.2° / 3.4° / 3.7° at A (1.00, 0.13), B (1.50, 0.89), C (1.80, 1.22). The robot
# swims in a pool's disturbances (hexapod_water_pool.yaml: a slow current, the strokes' thrust pulse, a noisy
# yaw-rate sensor), the current's direction drawn per seed: the seeds differ by it and by the sensor's noise.
paper: 002_c1c7387fa6a9a991.txt
figure: Fig. 9, Table 2
description: LOS guidance and PID along the sigmoid path, errors at A, B and C beside the paper's
runtime: about 5 s for the whole process (each mission about 0.1 s)
robot: hexapod_water_pool
task: underwater_mission
algo: los_pid_path
summary_rows: points
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]  # the current's direction and the sensor's noise per seed; the IQM over 10
profiles:
  smoke:
    description: the same mission (it takes well under a second)
claims:
  - id: tracking_error_below_r
    text: The tracking error at A, B and C is within the acceptance radius R = 0.13 m
    paper: confirming the bionic robot’s ability to follow the path with a tracking error generally within the acceptance radius
    paper_value: 0.030, 0.110 and 0.060 m at A, B, C; R = 0.13 m
    figure: Table 2
    check: {_target_: bioswim.analysis.claims.every_run, metrics: [tracking_error_m], op: "<=", threshold: 0.13}
  - id: path_finished
    kind: bioswim
    text: The robot reaches the path's last waypoint
    figure: Fig. 9
    check: {_target_: bioswim.analysis.claims.all_true, metric: finished}
values:
  - id: tracking_error
    text: The tracking error (m) at each of the paper's points
    paper: "| A | (1.00, 0.13) m | 0.030 m | 4.2° |"
    paper_value: A 0.030, B 0.110, C 0.060 m (the pool prototype)
    figure: Table 2
    measure: {_target_: bioswim.analysis.values.mean_of, metric: tracking_error_m, by: [point]}
  - id: heading_error
    text: The heading error ψ_LOS − ψ (deg) at each of the paper's points
    paper: "| A | (1.00, 0.13) m | 0.030 m | 4.2° |"
    paper_value: A 4.2°, B 3.4°, C 3.7° (the pool prototype)
    figure: Table 2
    measure: {_target_: bioswim.analysis.values.mean_of, metric: heading_error_deg, by: [point]}
figures:
  - file: path.png
    title: "Hexapod in water: desired and actual path through A, B, C (Fig. 9)"
    caption: Desired and actual path in the horizontal plane, points A, B, C marked (Fig. 9)
    plot: {_target_: bioswim.analysis.plots.path_tracking}
tables:
  - _target_: bioswim.analysis.tables.summary_columns
    title: Errors at the paper's points, measured and the paper's
    columns: [seed, point, x_m, y_m, tracking_error_m, paper_tracking_error_m, heading_error_deg, paper_heading_error_deg]
