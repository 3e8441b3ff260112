# A learned fish gait against square waves of amplitude Φ on the very same task (episode, window, Φ), seed 001:
# adds speed_ratio_to_best_square and frequency_ratio_to_best_square, and writes the sweep as reference.csv.
_target_: bioswim.evaluate.references.SquareWaves
frequencies_hz: [0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0, 3.2, 3.4, 3.6, 3.8, 4.0, 4.2, 4.4, 4.6, 4.8, 5.0]  # the square waves swept: fish_speed's 26 frequencies (paper, Fig. 5: 0.1–5 Hz)
