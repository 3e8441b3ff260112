"""Intervals over runs against what statistics says, and verdicts that follow them (property tests)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats

from bioswim.analysis.statistics import (
    FAILS,
    HOLDS,
    INCONCLUSIVE,
    combine,
    decide,
    difference_interval,
    mean_interval,
    ratio_interval,
)

runs = st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=1, max_size=12)


def test_two_to_four_runs_get_students_t_interval():
    values = [0.91, 0.97, 0.94]
    low, high = stats.t.interval(0.95, 2, loc=np.mean(values), scale=stats.sem(values))
    interval = mean_interval(values)
    assert (interval.method, interval.low, interval.high) == ("t", pytest.approx(low), pytest.approx(high))


def test_welch_interval_of_a_difference():
    a, b = np.array([5.0, 5.2, 4.9]), np.array([4.0, 4.4, 4.1, 3.9])
    result = stats.ttest_ind(a, b, equal_var=False).confidence_interval(0.95)
    interval = difference_interval(a, b)
    assert (interval.low, interval.high) == (pytest.approx(result.low), pytest.approx(result.high))


@given(runs)
@settings(max_examples=200, deadline=None)
def test_an_interval_holds_its_estimate(values):
    interval = mean_interval(values)
    assert interval.low <= interval.estimate + 1e-9 and interval.estimate <= interval.high + 1e-9
    assert interval.n == len(values)


@given(runs, st.floats(-1e3, 1e3, allow_nan=False))
@settings(max_examples=200, deadline=None)
def test_a_verdict_and_its_opposite_never_both_hold(values, threshold):
    interval = mean_interval(values)
    at_least, below = decide(interval, ">=", threshold, exact=True), decide(interval, "<", threshold, exact=True)
    assert not (at_least == HOLDS and below == HOLDS)
    assert (at_least == INCONCLUSIVE) == (below == INCONCLUSIVE)


@given(runs, st.lists(st.floats(-1e3, 0.0, allow_nan=False), min_size=1, max_size=6))
def test_a_ratio_to_a_reference_that_is_not_positive_is_none(top, reference):
    assert ratio_interval(top, reference) is None


def test_combine_fails_on_any_failure_and_holds_only_when_all_hold():
    assert combine([HOLDS, INCONCLUSIVE, FAILS]) == FAILS
    assert combine([HOLDS, INCONCLUSIVE]) == INCONCLUSIVE
    assert combine([HOLDS, HOLDS]) == HOLDS
    assert combine([]) == INCONCLUSIVE


def test_report_tables_give_the_claims_interval():
    import pandas as pd

    from bioswim.analysis.tables import group_means

    values = [1.0, 2.0, 4.0]
    summary = pd.DataFrame({"status": ["ok"] * 3, "gait": ["a"] * 3, "speed": values})
    expected = mean_interval(np.array(values))  # a t-interval over 3 runs, as a claim on them has
    cell = group_means(summary, ["speed"], ["gait"]).loc[0, "speed"]
    assert cell == f"{expected.estimate:.4g} [{expected.low:.4g}, {expected.high:.4g}]"
    one = group_means(summary.iloc[:1], ["speed"], ["gait"]).loc[0, "speed"]
    assert one == "1"  # one run: no interval


def test_a_pivot_table_averages_the_selected_finished_runs_per_cell():
    import pandas as pd

    from bioswim.analysis.tables import pivot_means

    summary = pd.DataFrame(
        {
            "status": ["ok", "ok", "ok", "failed", "ok"],
            "stiffness": [0.0028, 0.0028, 0.0028, 0.0028, 0.02],
            "f": [1.0, 1.0, 2.0, 2.0, 1.0],
            "wave": ["square", "square", "sine", "square", "square"],
            "stroke": [0.9, 1.0, 0.5, 7.0, 0.1],
        }
    )
    table = pivot_means(summary, "stroke", "f", "wave", where={"stiffness": 0.0028})
    assert list(table.columns) == ["f", "sine", "square"]
    assert table.loc[table["f"] == 1.0, "square"].item() == pytest.approx(0.95)  # two seeds, 0.02's row left out
    assert table.loc[table["f"] == 2.0, "sine"].item() == 0.5
    assert np.isnan(table.loc[table["f"] == 2.0, "square"].item())  # its only run failed: no value
    with pytest.raises(KeyError):
        pivot_means(summary, "speed", "f", "wave")
