# Seed 003, Fig. 5-7: PGPE learns the Matsuoka CPG of the µBot, for two caudal fins, three repeats each (the
# paper's) from different initial CPGs; profile=seeds10 runs ten for tighter intervals. The paper: about 15
# episodes to converge, µBot-1 ≈ 25 mm/s and µBot-2 ≈ 21 mm/s at ≈ 3.9 Hz, a backward travelling wave, τ*
# converging most consistently. Every run starts from uncoupled modules (algo.initial_vector's ω* = 0, spread
# to random signs), so the wave is learned. The model's drag and flap are fitted to µBot-1's speed and both
# fins' bending (bioswim/fit/ubot.py): µBot-2's speed is the model's prediction.
paper: 003_5119046a8cc17f2c.txt
figure: Fig. 5-7
description: PGPE learns a Matsuoka CPG gait for the µBot with a rectangular and an inclined caudal fin
runtime: a few minutes for the 6 runs (up to 40 episodes each, about 0.5 s an episode)
robot: ubot_rect
task: ubot_swim
algo: pgpe
sweep:
  robot: [ubot_rect, ubot_inclined]
seeds: [0, 1, 2]  # the paper's three learning experiments per µBot
profiles:
  seeds10:
    description: ten repeats per tail, for intervals the paper's three cannot give
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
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
    text: Learning converges in about 15 episodes on average, per tail
    paper: On average, a complete learning experiment required approximately 15 episodes to converge.
    paper_value: ≈ 15 episodes (on average)
    figure: Fig. 5
    tolerance: {value: 0.25, reason: "'approximately' with no spread given: ±25% is bioswim's reading of it, the same for every approximate number of this paper"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: episodes, op: within, threshold: [11.25, 18.75], by: [tail]}
  - id: speed_inclined
    text: The inclined tail (µBot-2) learns to swim at about 21 mm/s (µBot-1's 25 mm/s is a fitted value, below)
    paper: however with similar rewards at approximately 21mm/s
    paper_value: ≈ 21 mm/s
    figure: Fig. 5b
    tolerance: {value: 0.25, reason: "'approximately' with no spread given: ±25% is bioswim's reading of it, the same for every approximate number of this paper"}
    check: {_target_: bioswim.analysis.claims.near_over_seeds, metric: final_speed_mm_s, target: 21.0, tolerance: 5.25, where: {tail: inclined}}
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
  - id: frequency
    text: The learned gaits oscillate at about 3.9 Hz, per tail
    paper: (approximately 3.9Hz)
    paper_value: ≈ 3.9 Hz
    figure: Fig. 7
    tolerance: {value: 0.25, reason: "'approximately' with no spread given: ±25% is bioswim's reading of it, the same for every approximate number of this paper"}
    check: {_target_: bioswim.analysis.claims.near_over_seeds, metric: frequency_hz, target: 3.9, tolerance: 0.975, by: [tail]}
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
  - id: started_without_wave
    kind: bioswim
    text: Every run starts from a CPG that does not swim a backward travelling wave, so the wave above is learned
    figure: Fig. 7
    check: {_target_: bioswim.analysis.claims.all_true, metric: started_without_wave, by: [tail]}
  - id: beats_first_episode
    kind: bioswim
    text: The learned gait swims faster than the best of the first episode's 15 CPGs, in every run
    figure: Fig. 5
    check: {_target_: bioswim.analysis.claims.all_true, metric: beats_first_episode, by: [tail]}
values:
  - id: final_speed
    text: The learned speed (mm/s, the reward, the mean speed over the last 3 s of a 10-s swim), per tail (the drag was fitted to µBot-1's 25 mm/s at the paper's gait, so this is no claim for it)
    paper: however with similar rewards at approximately 21mm/s
    paper_value: ≈ 25 mm/s (rectangular), ≈ 21 mm/s (inclined)
    figure: Fig. 5
    measure: {_target_: bioswim.analysis.values.mean_of, metric: final_speed_mm_s, by: [tail]}
  - id: joint_amplitude
    text: The first and last actuated joints' bending amplitude (deg), per tail (the coil gain was fitted to it, so this is no claim)
    paper: The bending amplitudes of all actuated uBot joints in learned gaits were within 5°
    paper_value: within 5°
    figure: Fig. 7
    measure: {_target_: bioswim.analysis.values.range_of, low: joint_amplitude_deg_1, high: joint_amplitude_deg_4, by: [tail]}
  - id: trailing_edge_bending
    text: The flap's bending amplitude at the learned gait (deg), per tail (the flap's stiffness was fitted to it, so this is no claim)
    paper: the passive bending angle of the tail trailing-edge (red dot, second to the last dot) can have more than 25°
    paper_value: more than 25° (rectangular), approximately 10° (inclined)
    figure: Fig. 7
    measure: {_target_: bioswim.analysis.values.mean_of, metric: flap_amplitude_deg, by: [tail]}
figures:
  - file: rewards.png
    title: "µBot, PGPE: reward against episode (Fig. 5)"
    caption: Reward (mean speed over the last 3 s, mm/s) against episode, mean ± 3σ of its 15 swims, per run, with the paper's final rewards dashed (Fig. 5)
    plot: {_target_: bioswim.analysis.plots.episode_rewards, by: [tail], paper_mm_s: {rectangular: 25.0, inclined: 21.0}}
  - file: parameters.png
    title: "µBot, PGPE: learned gait parameters against episode (Fig. 6)"
    caption: Each learned parameter's mean ± 3σ against episode, per run (Fig. 6)
    plot:
      _target_: bioswim.analysis.plots.parameter_traces
      parameters: [tau_star, omega21_star, omega32_star, omega43_star, u1_star, u2_star, u3_star, u4_star]
      by: [tail]
  - file: gait.png
    title: "µBot, PGPE: the final gait over one cycle (Fig. 7)"
    caption: The final gait over its last 3 s folded onto one cycle, voltages, joint and flap angles, per run (Fig. 7)
    plot: {_target_: bioswim.analysis.plots.folded_gait, by: [tail]}
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: Learned gait per tail, mean [95% interval] over repeats
    metrics: [episodes, final_speed_mm_s, steady_speed_mm_s, frequency_hz, joint_amplitude_deg_1, joint_amplitude_deg_4, flap_amplitude_deg, tau_star]
    by: [tail]
