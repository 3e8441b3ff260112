"""Verdict tests of every claim check on hand-made summaries: it holds, fails, is inconclusive, and its edge case."""

import numpy as np
import pandas as pd
import pytest

from bioswim.analysis import claims, claims_sweeps
from bioswim.analysis.statistics import FAILS, HOLDS, INCONCLUSIVE


def runs(rows: list[dict]) -> pd.DataFrame:
    """A summary: one row per dict, each its own run unless it names one, all finished unless it says."""
    frame = pd.DataFrame(rows)
    if "run" not in frame:
        frame["run"] = [f"r{i}" for i in range(len(frame))]
    if "seed" not in frame:
        frame["seed"] = frame["run"].str.extract(r"(\d+)$")[0].astype(int)
    frame["status"] = frame.get("status", "ok")
    return frame.fillna({"status": "ok"})


def ratio_rows(values: list[float]) -> pd.DataFrame:
    """Runs of one metric `x`."""
    return runs([{"x": v} for v in values])


@pytest.mark.parametrize(
    ("values", "verdict"),
    [
        ([0.97, 0.98, 0.99], HOLDS),
        ([0.80, 0.82, 0.81], FAILS),
        ([0.90, 0.99, 0.96], INCONCLUSIVE),  # the t-interval straddles 0.95
        ([0.99], INCONCLUSIVE),  # one run of a study that is not deterministic
    ],
)
def test_mean_over_seeds(values, verdict):
    result = claims.mean_over_seeds(ratio_rows(values), "x", ">=", 0.95)
    assert result.verdict == verdict
    assert result.n_runs_used == len(values) and result.threshold == "≥ 0.95"


def test_mean_over_seeds_lets_one_run_decide_a_deterministic_study():
    assert claims.mean_over_seeds(ratio_rows([0.99]), "x", ">=", 0.95, deterministic=True).verdict == HOLDS
    assert claims.mean_over_seeds(ratio_rows([0.90]), "x", ">=", 0.95, deterministic=True).verdict == FAILS


def test_mean_over_seeds_uses_a_bootstrap_from_5_runs_and_the_iqm_from_10():
    five = claims.mean_over_seeds(ratio_rows([0.96, 0.97, 0.98, 0.99, 1.0]), "x", ">=", 0.95)
    assert five.measured["all runs"]["method"] == "bootstrap" and five.verdict == HOLDS
    ten = claims.mean_over_seeds(ratio_rows([0.96] * 11 + [0.0]), "x", ">=", 0.95)  # one outlying seed of 12
    assert ten.measured["all runs"]["statistic"] == "IQM" and ten.verdict == HOLDS


@pytest.mark.parametrize(
    ("values", "verdict"),
    [
        ([1.02, 0.98, 1.01], HOLDS),
        ([1.6, 1.5, 1.55], FAILS),
        ([0.5, 1.5, 0.5, 1.5, 0.5, 1.5], FAILS),  # the edge: a mean of 1.0 from seeds far on either side
        ([0.9, 1.2, 0.95], INCONCLUSIVE),
    ],
)
def test_near_over_seeds_judges_each_seed_not_the_mean_of_ratios(values, verdict):
    assert claims.near_over_seeds(ratio_rows(values), "x", 1.0, 0.15).verdict == verdict


@pytest.mark.parametrize(
    ("values", "statuses", "verdict"),
    [
        ([0.01, 0.02], ["ok", "ok"], HOLDS),
        ([0.01, 0.2], ["ok", "ok"], FAILS),
        ([0.01, None], ["ok", "failed"], INCONCLUSIVE),  # every finished run passes, but one did not finish
        ([0.13, 0.13], ["ok", "ok"], HOLDS),  # the edge: at the threshold is within it
    ],
)
def test_every_run(values, statuses, verdict):
    frame = runs([{"e": v, "status": s} for v, s in zip(values, statuses, strict=True)])
    assert claims.every_run(frame, ["e"], "<=", 0.13).verdict == verdict


@pytest.mark.parametrize(
    ("value", "deterministic", "verdict"),
    [(0.01, False, INCONCLUSIVE), (0.01, True, HOLDS), (0.5, False, FAILS)],  # one run passing decided (held before)
)
def test_one_run_decides_every_run_and_all_true_only_in_a_deterministic_study(value, deterministic, verdict):
    frame = runs([{"e": value, "flag": value < 0.13}])
    assert claims.every_run(frame, ["e"], "<=", 0.13, deterministic=deterministic).verdict == verdict
    assert claims.all_true(frame, "flag", deterministic=deterministic).verdict == verdict


def test_a_finished_run_without_a_value_leaves_the_mean_inconclusive():
    """The two runs without a value were dropped, and the three left held the claim."""
    result = claims.mean_over_seeds(ratio_rows([0.97, 0.98, 0.99, np.nan, np.nan]), "x", ">=", 0.95)
    assert result.verdict == INCONCLUSIVE
    assert result.measured["all runs"]["note"] == "2 of 5 finished runs have no x (NaN)"
    assert claims.near_over_seeds(ratio_rows([1.0, np.nan]), "x", 1.0, 0.2).verdict == INCONCLUSIVE


def test_every_run_counts_only_finished_runs_as_passing():
    frame = runs([{"e": v, "status": s} for v, s in ((0.01, "ok"), (None, "failed"), (None, "failed"))])
    assert claims.every_run(frame, ["e"], "<=", 0.13).measured["e"]["runs passing"] == "1 of 3"  # was "3 of 3"


def test_every_run_counts_every_point_of_a_run():
    frame = runs([{"run": "r0", "e": 0.01}, {"run": "r0", "e": 0.5}])  # the mean (0.255) would hide nothing here
    assert claims.every_run(frame, ["e"], "<=", 0.13).verdict == FAILS


@pytest.mark.parametrize(
    ("flags", "statuses", "verdict"),
    [
        ([True, True], ["ok", "ok"], HOLDS),
        ([True, False], ["ok", "ok"], FAILS),
        ([True, None], ["ok", "failed"], INCONCLUSIVE),
        (["True", "True"], ["ok", "ok"], HOLDS),  # the edge: flags read back from CSV as text
    ],
)
def test_all_true(flags, statuses, verdict):
    frame = runs([{"ok_flag": f, "status": s} for f, s in zip(flags, statuses, strict=True)])
    assert claims.all_true(frame, "ok_flag").verdict == verdict


def controller_rows(learned: list[float], baseline: list[float]) -> pd.DataFrame:
    """Each run's learned controller and its own baseline, one row each."""
    rows = []
    for i, (a, b) in enumerate(zip(learned, baseline, strict=True)):
        rows += [{"run": f"r{i}", "controller": "learned", "m": a}, {"run": f"r{i}", "controller": "base", "m": b}]
    return runs(rows)


@pytest.mark.parametrize(
    ("learned", "baseline", "verdict"),
    [
        ([4.0, 4.2, 3.9], [10.0, 10.5, 9.8], HOLDS),
        ([8.0, 8.2, 7.9], [10.0, 10.5, 9.8], FAILS),
        ([3.0, 6.0, 4.5], [10.0, 10.0, 10.0], INCONCLUSIVE),
        ([4.0, 4.0, 4.0], [10.0, -1.0, 10.0], FAILS),  # the edge: a reference that is not positive
    ],
)
def test_ratio_between(learned, baseline, verdict):
    frame = controller_rows(learned, baseline)
    result = claims.ratio_between(frame, "m", {"controller": "learned"}, {"controller": "base"}, "<=", 0.5)
    assert result.verdict == verdict


@pytest.mark.parametrize(
    ("larger", "smaller", "or_equal", "verdict"),
    [
        ([0.9, 0.95, 0.92], [0.5, 0.55, 0.52], False, HOLDS),
        ([0.5, 0.55, 0.52], [0.9, 0.95, 0.92], False, FAILS),
        ([0.9, 0.5, 0.7], [0.6, 0.8, 0.65], False, INCONCLUSIVE),
        ([0.8, 0.8, 0.8], [0.8, 0.8, 0.8], False, FAILS),  # the edge: a tie is not "more than"
        ([0.8, 0.8, 0.8], [0.8, 0.8, 0.8], True, HOLDS),  # ... but is "at least as much"
    ],
)
def test_greater_than(larger, smaller, or_equal, verdict):
    frame = controller_rows(larger, smaller)
    result = claims.greater_than(frame, "m", {"controller": "learned"}, {"controller": "base"}, or_equal=or_equal)
    assert result.verdict == verdict


def test_greater_than_compares_different_runs_as_a_difference_of_means():
    rows = [{"gait": "a", "m": v, "run": f"a{i}"} for i, v in enumerate([0.9, 0.91, 0.92])]
    rows += [{"gait": "b", "m": v, "run": f"b{i}"} for i, v in enumerate([0.5, 0.52, 0.51])]
    result = claims.greater_than(runs(rows), "m", {"gait": "a"}, {"gait": "b"})
    assert result.verdict == HOLDS and result.measured["all runs"]["statistic"] == "difference of means"


def spread_rows(tau: list[float], other: list[float]) -> pd.DataFrame:
    """Repeats of one group: a parameter `tau` and another, `w`."""
    return runs([{"tail": "t", "tau": a, "w": b} for a, b in zip(tau, other, strict=True)])


@pytest.mark.parametrize(
    ("tau", "other", "verdict"),
    [
        ([5.0, 5.1, 4.9, 5.05, 4.95], [50.0, 90.0, 20.0, 70.0, 35.0], HOLDS),
        ([5.0, 9.0, 2.0, 7.0, 3.5], [50.0, 50.5, 49.5, 50.2, 49.8], FAILS),
        ([5.0, 5.5, 4.5, 5.2, 4.8], [50.0, 55.0, 45.0, 52.0, 48.0], INCONCLUSIVE),  # equal spreads
        ([5.0, 5.1, 4.9], [50.0, 90.0, 20.0], INCONCLUSIVE),  # the edge: 3 repeats give no interval of a spread
    ],
)
def test_smallest_relative_spread(tau, other, verdict):
    result = claims.smallest_relative_spread(spread_rows(tau, other), ["tau", "w"], "tau", ["tail"])
    assert result.verdict == verdict


def sweep_rows(speeds: dict[str, list[float]], over: list[float], seeds: int = 1) -> pd.DataFrame:
    """A waveform × frequency sweep: speeds[waveform][k] at over[k], the same in each seed."""
    rows = [
        {"waveform": w, "f": f, "v": v, "seed": s, "run": f"{w},{f},{s}"}
        for s in range(seeds)
        for w, values in speeds.items()
        for f, v in zip(over, values, strict=True)
    ]
    return runs(rows)


@pytest.mark.parametrize(
    ("square", "verdict"),
    [
        ([2.0, 5.0, 3.0], HOLDS),
        ([0.5, 5.0, 3.0], FAILS),
        ([1.0, 5.0, 3.0], FAILS),  # the edge: a tie at one frequency is not "highest"
    ],
)
def test_wins_at_fraction(square, verdict):
    frame = sweep_rows({"square": square, "sine": [1.0, 4.0, 2.0]}, [0.5, 1.0, 2.0])
    result = claims_sweeps.wins_at_fraction(frame, "v", {"waveform": "square"}, "f", [], 1.0, deterministic=True)
    assert result.verdict == verdict


@pytest.mark.parametrize(
    ("stroke", "verdict"),
    [
        ([1.0, 1.0, 0.5], HOLDS),  # square loses only at 2 Hz, where its servo swings half its stroke: not counted
        ([1.0, 1.0, 0.9], FAILS),  # the edge: a stroke at the floor counts
        ([1.0, 1.0, 1.0], FAILS),
    ],
)
def test_wins_at_fraction_counts_only_values_where_the_contender_reaches_its_floors(stroke, verdict):
    frame = sweep_rows({"square": [2.0, 5.0, 1.0], "sine": [1.0, 4.0, 2.0]}, [0.5, 1.0, 2.0])
    frame["stroke"] = [*stroke, 1.0, 1.0, 0.1]  # square's rows, then sine's (sine's own stroke is not a floor)
    result = claims_sweeps.wins_at_fraction(
        frame, "v", {"waveform": "square"}, "f", [], 1.0, contender_at_least={"stroke": 0.9}, deterministic=True
    )
    assert result.verdict == verdict
    assert "counting only values where its stroke ≥ 0.9" in result.expected


def test_wins_at_fraction_is_inconclusive_from_one_seed_of_a_random_study():
    frame = sweep_rows({"square": [2.0, 5.0, 3.0], "sine": [1.0, 4.0, 2.0]}, [0.5, 1.0, 2.0])
    assert claims_sweeps.wins_at_fraction(frame, "v", {"waveform": "square"}, "f", [], 1.0).verdict == INCONCLUSIVE


@pytest.mark.parametrize(
    ("speeds", "seeds", "verdict"),
    [
        ([1.0, 3.0, 2.0], 3, HOLDS),
        ([1.0, 2.0, 3.0], 3, FAILS),  # the best at the sweep's edge: censored, no interior optimum shown
        ([1.0, 3.0, 2.0], 1, INCONCLUSIVE),  # one seed of a study that is not deterministic
        ([1.0, 3.0, 3.0], 3, FAILS),  # a plateau reaching the edge: the peak may lie beyond it (held before)
        ([3.0, 3.0, 1.0], 3, FAILS),  # its mirror image
        ([1.0, 3.0, np.nan], 3, FAILS),  # the top value unmeasured: the best is at the edge of what was (held before)
    ],
)
def test_interior_optimum(speeds, seeds, verdict):
    frame = sweep_rows({"square": speeds}, [0.5, 1.0, 2.0], seeds=seeds)
    assert claims_sweeps.interior_optimum(frame, "v", "f", ["waveform"]).verdict == verdict


def stiffness_rows(curves: dict[float, list[float]]) -> pd.DataFrame:
    """Speed against frequency (1..5 Hz) for each fin stiffness, one seed."""
    rows = [
        {"k": k, "f": float(f), "v": v, "run": f"k={k}", "seed": 0}
        for k, speeds in curves.items()
        for f, v in zip(range(1, 6), speeds, strict=True)
    ]
    return runs(rows)


@pytest.mark.parametrize(
    ("curves", "verdict"),
    [
        ({1.0: [1, 3, 2, 1, 0], 2.0: [1, 2, 3, 2, 1], 3.0: [0, 1, 2, 3, 1]}, HOLDS),
        ({1.0: [1, 2, 3, 2, 1], 2.0: [1, 3, 2, 1, 0]}, FAILS),
        ({1.0: [1, 3, 2, 1, 0], 2.0: [1, 2, 3, 2, 1], 3.0: [0, 1, 2, 3, 4]}, INCONCLUSIVE),  # 5 Hz: the edge
        ({1.0: [1, 3, 2, 1, 0], 2.0: [1, 3, 2, 1, 0]}, FAILS),  # the edge: an optimum that stays is no rise
        ({1.0: [1, 3, 2, 1, 0], 2.0: [1, 2, 3, 2, 3]}, INCONCLUSIVE),  # 2.0's peak ties its edge: censored
        ({1.0: [1, 3, 2, 1, 0], 2.0: [np.nan] * 5, 3.0: [0, 1, 2, 3, 1]}, HOLDS),  # 2.0 unmeasured: 1.0 → 3.0
    ],
)
def test_optimum_moves_with(curves, verdict):
    frame = stiffness_rows(curves)
    assert claims_sweeps.optimum_moves_with(frame, "v", "f", "k", deterministic=True).verdict == verdict


def terrain_rows(table: dict[float, dict[float, list[float]]]) -> pd.DataFrame:
    """Cross-evaluation rows: table[trained][evaluated] = one distance per training seed."""
    rows = []
    for trained, walks in table.items():
        for evaluated, distances in walks.items():
            for seed, d in enumerate(distances):
                rows.append({"tr": trained, "ev": evaluated, "d": d, "seed": seed, "run": f"{trained},{seed}"})
    return runs(rows)


def diagonal_table(own: float, rival: float, spread: float = 0.05) -> dict:
    """Two policies on two terrains: each walks `own` on its own terrain, `rival` on the other's."""
    noise = [-spread, 0.0, spread]
    return {
        0.0: {0.0: [own + e for e in noise], 1.0: [rival + e for e in noise]},
        1.0: {0.0: [rival + e for e in noise], 1.0: [own + e for e in noise]},
    }


@pytest.mark.parametrize(
    ("own", "rival", "spread", "verdict"),
    [(6.5, 5.5, 0.05, HOLDS), (5.5, 6.5, 0.05, FAILS), (6.0, 5.9, 0.5, INCONCLUSIVE), (6.0, 6.0, 0.0, FAILS)],
)
def test_best_on_own_condition(own, rival, spread, verdict):
    frame = terrain_rows(diagonal_table(own, rival, spread))
    assert claims_sweeps.best_on_own_condition(frame, "d", "tr", "ev").verdict == verdict


def test_the_margin_that_decides_the_diagonal_is_the_one_reported():
    """Found by the 20 m table: the row's closest rival (by its mean) was shown while a noisier one decided."""
    table = {  # on terrain 0: own 12.5; rival 1 at 7.0 but steady; rival 2 at 6.2 but spread over 2-10 m
        0.0: {0.0: [12.0, 12.5, 13.0]},
        1.0: {0.0: [6.9, 7.0, 7.1]},
        2.0: {0.0: [2.0, 6.5, 10.1]},
    }
    result = claims_sweeps.best_on_own_condition(terrain_rows(table), "d", "tr", "ev")
    row = result.measured["ev=0"]
    assert row["verdict"] == result.verdict == INCONCLUSIVE  # rival 2's margin straddles 0
    (key,) = [k for k in row if k.startswith("weakest margin")]
    assert key == "weakest margin (rival tr=2)" and row[key]["interval"][0] < 0 < row[key]["interval"][1]


def test_a_failing_margin_is_the_one_reported_when_a_noisier_one_reaches_lower():
    """A row that fails says which rival beat it, not a wider margin that only straddles 0."""
    table = {  # on terrain 0: own 8.0; rival 1 steadily beats it (10.0); rival 2 spread over 1-14 m
        0.0: {0.0: [7.9, 8.0, 8.1]},
        1.0: {0.0: [9.9, 10.0, 10.1]},
        2.0: {0.0: [1.0, 7.0, 14.0]},
    }
    result = claims_sweeps.best_on_own_condition(terrain_rows(table), "d", "tr", "ev")
    row = result.measured["ev=0"]
    assert row["verdict"] == result.verdict == FAILS
    (key,) = [k for k in row if k.startswith("weakest margin")]
    assert key == "weakest margin (rival tr=1)" and row[key]["interval"][1] < 0


@pytest.mark.parametrize(
    ("flat", "rugged", "verdict"),
    [
        ([6.7, 6.8, 6.75], [6.2, 6.3, 6.25], HOLDS),
        ([6.7, 6.8, 6.75], [3.0, 3.1, 3.2], FAILS),
        ([6.7, 6.8, 6.75], [5.0, 7.0, 5.8], INCONCLUSIVE),
        ([-0.5, -0.6, -0.4], [-3.0, -2.9, -2.8], FAILS),  # the edge: two negative distances make no ratio
    ],
)
def test_downward_compatible(flat, rugged, verdict):
    frame = terrain_rows({0.0: {0.0: flat}, 1.5: {0.0: rugged}})
    assert claims_sweeps.downward_compatible(frame, "d", "tr", "ev", 0.85).verdict == verdict


def walk_rows(distances: dict[float, list[float]]) -> pd.DataFrame:
    """One run's episodes: distances[roughness] = one distance per terrain seed."""
    rows = [{"ev": h, "d": d, "run": "seed=0"} for h, walks in distances.items() for d in walks]
    return runs(rows)


@pytest.mark.parametrize(
    ("distances", "verdict"),
    [
        ({0.0: [3.8, 3.7, 3.9], 0.5: [3.0, 3.1, 2.9], 1.0: [1.5, 1.7, 1.6]}, HOLDS),
        ({0.0: [3.8, 3.7, 3.9], 0.5: [4.5, 4.4, 4.6], 1.0: [1.5, 1.7, 1.6]}, FAILS),  # rises at one step
        ({0.0: [3.8, 2.0, 5.0], 0.5: [3.6, 4.8, 2.2], 1.0: [1.5, 1.7, 1.6]}, INCONCLUSIVE),
        ({0.0: [3.0, 3.0, 3.0], 0.5: [3.0, 3.0, 3.0]}, FAILS),  # the edge: a tie does not fall
        ({0.0: [3.0, 3.1, 2.9]}, INCONCLUSIVE),  # one level: no step to judge
    ],
)
def test_falls_along(distances, verdict):
    assert claims_sweeps.falls_along(walk_rows(distances), "d", "ev").verdict == verdict


def test_values_are_measured_beside_the_paper_without_a_verdict():
    from bioswim.analysis import values

    frame = sweep_rows({"square": [1.0, 3.0, 2.0], "sine": [1.0, 2.0, 3.0]}, [0.5, 1.0, 2.0])
    assert values.best_of(frame, "v", "f", ["waveform"]) == {"waveform=sine": ["2 (edge)"], "waveform=square": ["1"]}
    speeds = runs([{"tail": "a", "s": s} for s in (20.0, 22.0, 24.0)])
    assert values.mean_of(speeds, "s", ["tail"])["tail=a"]["estimate"] == pytest.approx(22.0)
    pitch = runs([{"lo": -3.0, "hi": 16.0}, {"lo": -1.0, "hi": 14.0}])
    assert values.range_of(pitch, "lo", "hi")["all runs"]["hi"]["estimate"] == pytest.approx(15.0)


def test_every_run_per_group_names_the_group_that_fails():
    frame = runs([{"gait": "a", "s": 10.0}, {"gait": "a", "s": 20.0}, {"gait": "b", "s": 94.0}])
    result = claims.every_run(frame, ["s"], "<=", 30, by=["gait"])
    assert result.verdict == FAILS
    assert result.measured["s (gait=a)"]["verdict"] == HOLDS and result.measured["s (gait=b)"]["verdict"] == FAILS


def test_a_group_with_no_finished_run_leaves_the_claim_inconclusive():
    frame = runs([{"phi": 20, "x": v} for v in (0.97, 0.98, 0.99)] + [{"phi": 30, "x": None, "status": "missing"}])
    result = claims.mean_over_seeds(frame, "x", ">=", 0.95, by=["phi"])
    assert result.measured["phi=20"]["verdict"] == HOLDS and result.verdict == INCONCLUSIVE


def test_a_claim_no_run_can_decide_still_shows_its_threshold():
    """A claim whose metric no finished run wrote showed an empty threshold beside 'no finished run has ...'."""
    from bioswim.study import check_claims
    from bioswim.sweep.study_spec import list_studies, load_study

    spec = load_study(list_studies()["fish_drqv2"])
    summary = pd.DataFrame({"run": ["a"], "status": ["failed"], "seed": [0]})
    speed = next(c for c in check_claims(spec, summary) if c["id"] == "speed_ratio")
    assert speed["verdict"] == INCONCLUSIVE and speed["threshold"] == "≥ 0.9"


def test_a_spread_target_not_listed_among_the_parameters_is_compared_with_them_all():
    """The target left out of `parameters` was a ValueError traceback at aggregation, after the runs."""
    rows = spread_rows([5.0, 5.1, 4.9, 5.05, 4.95], [50.0, 90.0, 20.0, 70.0, 35.0])
    listed = claims.smallest_relative_spread(rows, ["tau", "w"], "tau", ["tail"])
    unlisted = claims.smallest_relative_spread(rows, ["w"], "tau", ["tail"])
    assert unlisted.verdict == listed.verdict == HOLDS
    assert unlisted.measured["tail=t"]["smallest"] == "tau"
