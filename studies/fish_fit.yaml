# Seed 001, Fig. 2: system identification. Fin traces at φc ∈ {20°, 40°, 50°} × f ∈ [0.2, 1.2] Hz, a thrust
# table and a drag table are synthesized from known parameters with noise, then fitted back as `bioswim fit`
# does (λ quasi-static, then Ω, Δ, ω0, ξ, λ by lmfit; Ct by ridge regression; Cd by a quadratic fit).
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 2
description: Fit the fish model to synthesized recordings and recover its parameters
runtime: about 10 s a seed, 5 seeds
robot: fish_ode
task: swim_speed
algo: fit_recovery
sweep:
  algo.noise_deg: [0.5]
seeds: [0, 1, 2, 3, 4]  # 5 seeds: a bootstrap interval over them
profiles:
  smoke:
    description: one seed, 6 s traces
    seeds: [0]
    overrides:
      algo.duration_s: 6.0
claims:
  - id: fin_parameters
    kind: bioswim
    text: Fitted back from traces synthesized with the paper's values (noise 0.5°), λ, Ω, Δ, ω0 and ξ are within 5% of them in every run
    figure: Fig. 2
    check:
      _target_: bioswim.analysis.claims.every_run
      metrics: [lambda_error, Omega_error, Delta_error, omega0_error, xi_error]
      op: "<="
      threshold: 0.05
  - id: thrust_and_drag
    kind: bioswim
    text: Fitted back from synthesized thrust and drag tables, Ct and Cd are within 5% of the values they were made with, in every run
    figure: Fig. 2
    check: {_target_: bioswim.analysis.claims.every_run, metrics: [Ct_error, Cd_error], op: "<=", threshold: 0.05}
tables:
  - _target_: bioswim.analysis.tables.parameter_table
    title: Fitted parameters (mean over seeds) with stderr, against the values synthesized
    names: [lambda, Omega, Delta, omega0, xi, Ct, Cd]
figures:
  - file: fin_fit.png
    title: "Fish fin: measured and fitted fin angle (Fig. 2b)"
    caption: Synthesized (measured) and fitted fin angle of the first trace of each seed (Fig. 2b)
    plot:
      _target_: bioswim.analysis.plots.series_overlay
      x: t_s
      columns: [fin_measured_deg, fin_fitted_deg]
      xlabel: t (s)
      ylabel: fin angle α (deg)
