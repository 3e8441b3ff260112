# Seed 003, Fig. 5-7: PGPE learns the Matsuoka CPG of the µBot, for two caudal fins, five repeats each from
# different initial CPGs. The paper: about 15 episodes to converge, µBot-1 ≈ 25 mm/s and µBot-2 ≈ 21 mm/s at
# ≈ 3.9 Hz, a backward travelling wave, τ* converging most consistently, the ω* terms the least.
paper: 003_5119046a8cc17f2c.txt
figure: Fig. 5-7
description: PGPE learns a Matsuoka CPG gait for the µBot with a rectangular and an inclined caudal fin
runtime: about 2 minutes for the 10 runs (8-40 episodes each, 0.3 s an episode)
robot: ubot_rect
task: ubot_swim
algo: pgpe
sweep:
  robot: [ubot_rect, ubot_inclined]
seeds: [0, 1, 2, 3, 4]  # 5 seeds: a bootstrap interval over them
profiles:
  smoke:
    description: one tail, one seed, 3 episodes of 5 swims of 2 s
    sweep:
      robot: [ubot_rect]
    seeds: [0]
    overrides:
      task.episode_s: 2.0
      task.measure_s: 1.0
      algo.samples: 5
      algo.max_episodes: 3
      algo.steady_swim_s: 0.0
claims:
  - id: converges
    text: Every run stops by PGPE's rule (normalized reward variance < 0.03) within the episode cap
    paper: The learning was stopped when the normalized variance of the returned reward r(v) was less than 0.03
    paper_value: normalized reward variance < 0.03 in every learning experiment
    figure: Fig. 5
    check: {_target_: bioswim.analysis.claims.all_true, metric: converged, by: [tail]}
  - id: about_15_episodes
    text: Learning converges in about 15 episodes (mean over runs ≤ 30, per tail)
    paper: On average, a complete learning experiment required approximately 15 episodes to converge.
    paper_value: ≈ 15 episodes (on average)
    figure: Fig. 5
    tolerance: {value: 15, reason: "'approximately 15' is an average with no spread given: twice it is the loosest reading that still says about 15"}
    looser: only the upper side is checked; converging sooner than the paper does not contradict it
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: episodes, op: "<=", threshold: 30, by: [tail]}
  - id: travelling_wave
    text: The learned gait is a backward travelling wave (joints peak in order, head to tail), in every run
    paper: there was a backward traveling wave, propagating from head to tail
    paper_value: every learned gait
    figure: Fig. 7
    check: {_target_: bioswim.analysis.claims.all_true, metric: travelling_wave, by: [tail]}
  - id: tau_most_consistent
    text: τ* has the smallest relative spread across the repeats of all the learned parameters, per tail
    paper: term showed the fastest convergence, the lowest variances within individual experiment and arrived at the closest value for all learning experiments
    paper_value: τ* the closest across the three experiments of each µBot (no number)
    figure: Fig. 6
    check:
      _target_: bioswim.analysis.claims.smallest_relative_spread
      parameters: [tau_star, omega21_star, omega32_star, omega43_star, u1_star, u2_star, u3_star, u4_star]
      target: tau_star
      by: [tail]
  - id: rectangular_faster
    text: The rectangular tail (µBot-1) swims faster than the inclined one (µBot-2)
    paper: All the three experiments yielded similar final rewards at approximately 25mm/s
    paper_value: ≈ 25 mm/s (rectangular) against ≈ 21 mm/s (inclined)
    figure: Fig. 5
    check:
      _target_: bioswim.analysis.claims.greater_than
      metric: final_speed_mm_s
      larger: {tail: rectangular}
      smaller: {tail: inclined}
  - id: speed_gain
    kind: bioswim
    text: The learned gait swims at ≥ 1.5× the first episode's mean speed, in every run
    figure: Fig. 5
    check: {_target_: bioswim.analysis.claims.every_run, metrics: [speed_gain], op: ">=", threshold: 1.5}
values:
  - id: final_speed
    text: The learned speed (mm/s, the reward, the mean speed over the last 3 s of a 10-s swim), per tail
    paper: however with similar rewards at approximately 21mm/s
    paper_value: ≈ 25 mm/s (rectangular), ≈ 21 mm/s (inclined)
    figure: Fig. 5
    measure: {_target_: bioswim.analysis.values.mean_of, metric: final_speed_mm_s, by: [tail]}
  - id: gait_frequency
    text: The learned gait's frequency (Hz), per tail
    paper: (approximately 3.9Hz)
    paper_value: ≈ 3.9 Hz
    figure: Fig. 7
    measure: {_target_: bioswim.analysis.values.mean_of, metric: frequency_hz, by: [tail]}
  - id: joint_amplitude
    text: The first and last actuated joints' bending amplitude (deg), per tail (the coil gain was fitted to it, so this is no claim)
    paper: The bending amplitudes of all actuated uBot joints in learned gaits were within 5°
    paper_value: within 5°
    figure: Fig. 7
    measure: {_target_: bioswim.analysis.values.range_of, low: joint_amplitude_deg_1, high: joint_amplitude_deg_4, by: [tail]}
figures:
  - file: rewards.png
    caption: Reward (mean speed over the last 3 s, mm/s) against episode, mean ± 3σ of its 15 swims, per run (Fig. 5)
    plot: {_target_: bioswim.analysis.plots.episode_rewards, by: [tail]}
  - file: parameters.png
    caption: Each learned parameter's mean ± 3σ against episode, per run (Fig. 6)
    plot:
      _target_: bioswim.analysis.plots.parameter_traces
      parameters: [tau_star, omega21_star, omega32_star, omega43_star, u1_star, u2_star, u3_star, u4_star]
      by: [tail]
  - file: gait.png
    caption: The final gait over its last 3 s folded onto one cycle, voltages and joint angles, per run (Fig. 7)
    plot: {_target_: bioswim.analysis.plots.folded_gait, by: [tail]}
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: Learned gait per tail, mean [95% bootstrap interval] over repeats
    metrics: [episodes, final_speed_mm_s, steady_speed_mm_s, frequency_hz, joint_amplitude_deg_1, joint_amplitude_deg_4, tau_star]
    by: [tail]
