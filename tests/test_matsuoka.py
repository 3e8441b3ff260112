"""Matsuoka CPG (seed 003, eq. 1) against Matsuoka's theory and the µBot facts in REFERENCE.md."""

import itertools

import numpy as np
import pytest

from bioswim.control.matsuoka import MatsuokaCPG, cpg_parameters, learned_vector
from bioswim.tasks.gait_metrics import dominant_frequency

CPG = MatsuokaCPG()
TAU_UBOT_S = 0.058  # τ of the paper's learned ≈ 3.9 Hz gait (f ≈ 0.225/τ)
DT_S = 0.002  # the physics step


def free(tau_s, stimuli, dt_s=DT_S, steps=6000, cpg=CPG):
    """Outputs of uncoupled oscillators (ω = 0), one batch member per τ or per stimulus."""
    tau_s, stimuli = np.broadcast_arrays(np.asarray(tau_s, dtype=float), np.asarray(stimuli, dtype=float))
    batch = tau_s.size
    return cpg.simulate(
        tau_s.ravel(),
        np.zeros((batch, cpg.modules - 1)),
        np.repeat(stimuli.reshape(batch, 1), cpg.modules, axis=1),
        dt_s,
        steps,
    )


def downward_crossings_s(signal, dt_s):
    """Times (s) at which a signal crosses zero downward, linearly interpolated between samples."""
    above = signal > 0
    index = np.nonzero(above[:-1] & ~above[1:])[0]
    return (index + signal[index] / (signal[index] - signal[index + 1])) * dt_s


def crossing_frequency_hz(signal, dt_s):
    """Frequency (Hz) from the first and last downward zero crossings: precise well below one FFT bin."""
    crossings = downward_crossings_s(signal, dt_s)
    return (len(crossings) - 1) / (crossings[-1] - crossings[0])


def settled(outputs, fraction=0.5):
    """The last fraction of each output series, after the start-up transient."""
    return outputs[:, int(outputs.shape[1] * (1 - fraction)) :]


def test_free_frequency_scales_as_one_over_tau():
    taus = np.array([0.03, 0.058, 0.1, 0.2])
    outputs = settled(free(taus, 1.0, dt_s=0.001, steps=20_000))
    products = np.array([dominant_frequency(x[:, 0], 0.001) for x in outputs]) * taus
    assert np.ptp(products) / products.mean() < 0.01


def test_frequency_against_matsuoka_approximation():
    # Matsuoka (2011): ω_n ≈ √(((τ1 + τ2)β − τ1μ)/(τ1μ))/τ2, i.e. √((2β − μ)/μ)/τ = √2/τ rad/s for β = 4.5, μ = 3;
    # the approximation sits ≈ 3% below the limit cycle, REFERENCE's fit found 0.225/τ
    theory_hz = CPG.natural_frequency_hz(TAU_UBOT_S)
    assert theory_hz * TAU_UBOT_S == pytest.approx(np.sqrt(2) / (2 * np.pi), rel=1e-12)
    assert theory_hz * TAU_UBOT_S == pytest.approx(0.225, abs=0.001)
    simulated_hz = crossing_frequency_hz(settled(free([TAU_UBOT_S], 1.0))[0, :, 0], DT_S)
    assert simulated_hz == pytest.approx(theory_hz, rel=0.04)
    assert simulated_hz > theory_hz


def test_amplitude_grows_with_stimulus_at_a_third_of_it():
    stimuli = np.array([0.25, 0.5, 1.0, 2.0])
    peaks = settled(free(TAU_UBOT_S, stimuli)).max(axis=(1, 2))
    assert np.all(np.diff(peaks) > 0)
    np.testing.assert_allclose(peaks / stimuli, 0.32, rtol=0.03)


def test_amplitude_does_not_depend_on_tau():
    peaks = settled(free([0.03, 0.1], 1.0, dt_s=0.001, steps=12_000)).max(axis=(1, 2))
    assert peaks[0] == pytest.approx(peaks[1], rel=0.01)


def test_oscillator_runs_iff_its_stimulus_is_positive():
    stimuli = np.array([-0.5, 0.0, 0.05])
    outputs = settled(free(TAU_UBOT_S, stimuli))
    np.testing.assert_array_equal(outputs[:2], 0.0)
    assert outputs[2].max() == pytest.approx(0.32 * 0.05, rel=0.03)
    assert outputs[2].min() == pytest.approx(-outputs[2].max(), rel=1e-3)


def test_no_oscillation_outside_matsuoka_condition():
    # oscillation needs 1 + τ1/τ2 < μ < 1 + β (Matsuoka 1985, 2011): with μ = 1.5 the neurons settle to rest
    weak_inhibition = MatsuokaCPG(inhibition=1.5)
    outputs = settled(free(TAU_UBOT_S, 1.0, cpg=weak_inhibition), fraction=0.2)
    assert np.abs(outputs).max() < 1e-6


@pytest.mark.parametrize("scaled_weight", [100.0, 400.0])
def test_positive_weights_give_a_head_to_tail_lag(scaled_weight):
    tau = np.array([TAU_UBOT_S])
    weights = np.full((1, 3), scaled_weight * TAU_UBOT_S / 100)  # 100 ω/τ = scaled_weight
    outputs = CPG.simulate(tau, weights, np.ones((1, 4)), DT_S, 10_000)[0, 5_000:]
    period_s = 1 / crossing_frequency_hz(outputs[:, 0], DT_S)
    crossings = [downward_crossings_s(outputs[:, i], DT_S)[-5:] for i in range(4)]
    for ahead, behind in itertools.pairwise(crossings):
        lag_s = np.mod(behind - ahead + period_s / 2, period_s) - period_s / 2
        lag_pi = 2 * lag_s.mean() / period_s
        assert 0.05 < lag_pi < 0.3  # REFERENCE: 0.10-0.19π per joint for 100 ω/τ from 20 to 400
        assert np.ptp(lag_s) < 0.01 * period_s  # phase-locked


def test_frequency_and_amplitude_do_not_depend_on_the_step():
    tau = 10 * DT_S  # dt/τ = 0.1 and 0.05, coarser than the µBot's 0.035
    coarse = settled(free([tau], 1.0, dt_s=DT_S, steps=4_000))[0, :, 0]
    fine = settled(free([tau], 1.0, dt_s=DT_S / 2, steps=8_000))[0, :, 0]
    assert crossing_frequency_hz(coarse, DT_S) == pytest.approx(crossing_frequency_hz(fine, DT_S / 2), rel=0.001)
    assert coarse.max() == pytest.approx(fine.max(), rel=0.01)


def test_batch_members_are_simulated_independently():
    rng = np.random.default_rng(0)
    tau = rng.uniform(0.04, 0.1, 5)
    weights = rng.uniform(-0.1, 0.3, (5, 3))
    stimuli = rng.uniform(-0.2, 2.0, (5, 4))
    together = CPG.simulate(tau, weights, stimuli, DT_S, 500)
    for b in range(5):
        alone = CPG.simulate(tau[b : b + 1], weights[b : b + 1], stimuli[b : b + 1], DT_S, 500)
        np.testing.assert_allclose(together[b], alone[0], atol=1e-12)


def test_voltages_are_the_gain_times_the_output_clipped_at_the_limit():
    outputs = free(TAU_UBOT_S, [0.5, 3.0])
    voltages = CPG.voltages(outputs)
    np.testing.assert_allclose(voltages[0], CPG.voltage_gain_v * outputs[0])
    assert voltages[1].max() == CPG.voltage_limit_v
    assert voltages[1].min() == -CPG.voltage_limit_v
    assert np.abs(MatsuokaCPG(voltage_limit_v=5.0).voltages(outputs)).max() == 5.0


def test_default_gain_puts_a_unit_stimulus_at_the_voltage_bound():
    peak_v = CPG.voltage_gain_v * settled(free(TAU_UBOT_S, 1.0)).max()
    assert peak_v == pytest.approx(CPG.voltage_limit_v, rel=0.03)


def test_learned_vector_round_trip():
    v = np.array([5.8, 100.0, 200.0, 300.0, 17.0, 15.0, 16.0, 18.0])
    tau, weights, stimuli = cpg_parameters(v)
    assert tau == pytest.approx(0.058)
    np.testing.assert_allclose(weights, [0.058, 0.116, 0.174])
    np.testing.assert_allclose(stimuli, 0.058 * v[4:])
    np.testing.assert_allclose(learned_vector(tau, weights, stimuli), v)
    batch = np.random.default_rng(1).uniform(1.0, 10.0, (15, 8))
    np.testing.assert_allclose(learned_vector(*cpg_parameters(batch)), batch)
    assert [a.shape for a in cpg_parameters(batch)] == [(15,), (15, 3), (15, 4)]


@pytest.mark.parametrize(
    ("tau_s", "dt_s", "message"),
    [([0.0], DT_S, "positive"), ([-0.05], DT_S, "positive"), ([0.005], DT_S, "dt_s/"), ([0.05], 0.0, "dt_s > 0")],
)
def test_bad_steps_and_time_constants_are_refused(tau_s, dt_s, message):
    with pytest.raises(ValueError, match=message):
        CPG.simulate(np.array(tau_s), np.zeros((1, 3)), np.ones((1, 4)), dt_s, 10)


def test_bad_shapes_are_refused():
    with pytest.raises(ValueError, match="expected"):
        CPG.simulate(np.array([0.05]), np.zeros((1, 4)), np.ones((1, 4)), DT_S, 10)
    with pytest.raises(ValueError, match="2n components"):
        cpg_parameters(np.ones(7))


def test_start_does_not_overshoot_the_limit_cycle():
    outputs = free(TAU_UBOT_S, 1.0)[0, :, 0]
    steady_peak = settled(outputs[None, :, None])[0].max()
    assert np.abs(outputs).max() <= steady_peak * 1.001
    first_cycle = outputs[: int(1 / (0.225 / TAU_UBOT_S) / DT_S)]
    assert np.abs(first_cycle).max() > 0.85 * steady_peak  # and reaches it within the first cycle
