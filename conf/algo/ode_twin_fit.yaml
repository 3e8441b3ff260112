# Fit the ODE fish (eq. 2-5) to bench recordings of the MuJoCo fish, as seed 001 fitted it to its robot (Fig. 2),
# then sweep square waves on both fish and compare where each is fastest. The twin takes one integration step a
# control step, as the paper's simulator did. No learning.
_target_: bioswim.algos.twin_fit.OdeTwinFit
amplitudes_deg: [20.0, 40.0, 50.0]  # servo commands φc of the recordings (paper, Fig. 2b)
fit_frequencies_hz: [0.2, 0.4, 0.6, 0.8, 1.0, 1.2]  # square-wave frequencies of the recordings (paper: 0.2-1.2 Hz)
record_s: 20.0  # length of each recording, body held; chosen: as `bioswim fit synthesize` writes them
tow_speeds_m_s: [0.0, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16, 0.18, 0.2, 0.22, 0.24, 0.26, 0.28, 0.3]  # speeds through the water of the drag table; chosen: the range the fish swims at
substeps: 4  # integration steps per sampling interval in the fin fit (chosen: as `bioswim fit fin`)
sweep_low_hz: 0.5  # lowest frequency of the square-wave sweep on both fish; chosen
sweep_high_hz: 6.0  # highest; chosen: the MuJoCo sweep's top frequency
sweep_step_hz: 0.05  # the sweep's spacing; chosen: half the 0.1 Hz the best frequencies are compared at
