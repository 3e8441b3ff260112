"""rliable's aggregates on hand-made scores: IQM, the stratified bootstrap, profiles, probability of improvement."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from bioswim.analysis.aggregates import (
    aggregate_interval,
    improvement_interval,
    improvement_probability,
    performance_profile,
    profile_band,
)


def test_iqm_from_ten_runs_and_the_mean_below():
    scores = np.arange(10.0)  # IQM: the middle six after cutting 25% from each end → 2..7
    interval = aggregate_interval([scores[:5], scores[5:]])
    assert (interval.statistic, interval.estimate, interval.n) == ("IQM", 4.5, 10)
    assert interval.low <= 4.5 <= interval.high
    assert aggregate_interval([np.array([1.0, 2.0]), np.array([3.0, 6.0])]).statistic == "mean"


def test_the_bootstrap_is_stratified_by_task():
    """Two tasks, constant within each: resampling within a task cannot move the aggregate."""
    interval = aggregate_interval([np.zeros(5), np.ones(5)])
    assert (interval.low, interval.estimate, interval.high) == (0.5, 0.5, 0.5)
    assert interval.method == "stratified bootstrap"


def test_a_task_with_one_run_is_held_fixed():
    interval = aggregate_interval([np.array([2.0]), np.array([0.0, 1.0, 2.0])])
    assert interval.estimate == pytest.approx(1.25)
    assert 2.0 / 4 <= interval.low <= interval.high <= 8.0 / 4  # the single run's 2 is in every resample
    single = aggregate_interval([np.array([1.0]), np.array([3.0])])
    assert (single.low, single.high, single.method) == (2.0, 2.0, "one run per task")


def test_an_empty_task_is_refused():
    with pytest.raises(ValueError, match="at least one run"):
        aggregate_interval([np.array([1.0]), np.array([])])


def test_performance_profile_averages_the_fraction_above_tau_over_tasks():
    scores = [np.array([0.1, 0.5, 0.9, 1.2]), np.array([0.0, 0.0])]
    profile = performance_profile(scores, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(profile, [(1.0 + 0.0) / 2, (0.5 + 0.0) / 2, (0.25 + 0.0) / 2])
    low, high = profile_band(scores, [0.0, 0.5, 1.0])
    assert np.all(low <= profile) and np.all(profile <= high)
    assert low[0] == high[0] == 0.5  # every resample of task 1 is above 0 and none of task 2


def test_probability_of_improvement_is_the_mann_whitney_fraction():
    assert improvement_probability(np.array([2.0, 3.0]), np.array([0.0, 1.0])) == 1.0
    assert improvement_probability(np.array([1.0, 1.0]), np.array([1.0])) == 0.5  # ties count half
    assert improvement_probability(np.array([1.0, 3.0]), np.array([2.0])) == 0.5
    both = improvement_interval(
        [np.array([2.0, 3.0]), np.array([0.0, 0.0])], [np.array([0.0, 1.0]), np.array([1.0, 1.0])]
    )
    assert both.estimate == 0.5  # wins everything on one task, loses everything on the other
    with pytest.raises(ValueError, match="same tasks"):
        improvement_interval([np.array([1.0])], [np.array([1.0]), np.array([2.0])])


@given(x=st.lists(st.floats(-1, 1), min_size=1, max_size=6), y=st.lists(st.floats(-1, 1), min_size=1, max_size=6))
def test_improvement_of_x_over_y_and_of_y_over_x_sum_to_one(x, y):
    x, y = np.array(x), np.array(y)
    assert improvement_probability(x, y) + improvement_probability(y, x) == pytest.approx(1.0)
