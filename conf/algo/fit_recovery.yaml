# Synthesize fin, thrust and drag recordings from known parameters and fit them back (seed 001, Fig. 2).
_target_: bioswim.algos.fit_recovery.FitRecovery
values: null  # the true parameters (lambda, Omega, Delta, omega0, xi, Ct, Cd; SI); null: the paper's
noise_deg: 0.5  # std of the noise added to the synthesized fin angle (deg)
duration_s: 20.0  # length of each synthesized fin trace (50 Hz; 3 amplitudes × 6 frequencies)
substeps: 4  # integration steps per sampling interval in the fit (the synthesis uses 40)
