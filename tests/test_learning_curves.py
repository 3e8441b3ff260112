"""Learners compared on hand-made learning curves: the time-to-score claim, the aggregate and improvement tables."""

import numpy as np
import pandas as pd
import pytest

from bioswim.analysis.learning_curves import aggregate_table, improvement_table, reaches_sooner

STEPS = [500, 1000, 1500, 2000]


def curves(algo: str, protocol: str, scores_of_seed, walls, seeds=3) -> list[dict]:
    """Summary rows (one per evaluation point) of `seeds` runs: score_of_seed(seed) gives each run's scores."""
    rows = []
    for seed in range(seeds):
        for steps, score, wall in zip(STEPS, scores_of_seed(seed), walls, strict=True):
            rows.append({"algo": algo, "protocol": protocol, "seed": seed, "env_steps": steps, "wall_s": wall,
                         "eval_mean_speed": score, "best_square_speed": 2.0, "status": "ok",
                         "run": f"algo={algo},protocol={protocol},seed={seed}"})  # fmt: skip
    return rows


def reference(protocol: str = "robot") -> list[dict]:
    """DroQ: every seed ends at a speed of 1.0 (ratio 0.5) after 1,000 s."""
    return curves("droq", protocol, lambda seed: [0.2, 0.4, 0.8, 1.0 + 0.01 * (seed - 1)], [250, 500, 750, 1000])


def judged(*row_sets, fraction: float = 0.2, by=("protocol",)):
    summary = pd.DataFrame([row for rows in row_sets for row in rows])
    return reaches_sooner(summary, "eval_mean_speed", "best_square_speed", {"algo": "crossq"}, {"algo": "droq"},
                          fraction, list(by))  # fmt: skip


def test_a_contender_at_the_reference_score_within_a_tenth_of_its_time_holds():
    fast = curves("crossq", "robot", lambda seed: [0.5, 1.1 + 0.01 * seed, 1.2, 1.2], [50, 100, 150, 200])
    result = judged(reference(), fast)
    entry = result.measured["protocol=robot"]
    assert entry["estimate"] == pytest.approx(0.1)  # reached at 1,000 env steps, 100 s of DroQ's 1,000
    assert result.verdict == "holds" and entry["interval"][1] <= 0.2


def test_a_contender_that_needs_half_the_time_fails():
    slow = curves("crossq", "robot", lambda seed: [0.2, 0.5, 1.1, 1.2], [250, 500, 750, 1000])
    result = judged(reference(), slow)
    assert result.measured["protocol=robot"]["estimate"] == pytest.approx(0.75)
    assert result.verdict == "fails"


def test_a_contender_that_never_gets_there_takes_forever_and_fails():
    never = curves("crossq", "robot", lambda seed: [0.1, 0.2, 0.3, 0.4], [10, 20, 30, 40])
    result = judged(reference(), never)
    assert result.measured["protocol=robot"]["estimate"] == np.inf and result.verdict == "fails"


@pytest.mark.parametrize("final", [0.0, -0.06])
def test_a_reference_that_ends_without_swimming_forward_leaves_nothing_to_reach(final):
    """DroQ ending at or below zero speed: a CrossQ that is at once as good does not hold the claim."""
    still = curves("droq", "robot", lambda seed: [-0.06, -0.06, -0.06, final], [250, 500, 750, 1000])
    at_once = curves("crossq", "robot", lambda seed: [0.0] * 4, [50, 100, 150, 200])
    result = judged(still, at_once)
    assert result.verdict == "inconclusive"
    assert "≤ 0" in result.measured["protocol=robot"]["why"]


def test_seeds_that_disagree_make_it_inconclusive():
    """One seed of three gets there at once, two never: resamples of the seeds land on both sides of 0.2."""
    split = curves(
        "crossq", "robot", lambda seed: [3.0, 3.0, 3.0, 3.0] if seed == 0 else [0.0] * 4, [50, 100, 150, 200]
    )
    assert judged(reference(), split).verdict == "inconclusive"


def test_each_group_is_judged_and_a_group_without_one_learner_is_inconclusive():
    fast = curves("crossq", "robot", lambda seed: [1.2] * 4, [50, 100, 150, 200])
    result = judged(reference("robot"), fast, reference("simulator"))
    assert result.measured["protocol=robot"]["verdict"] == "holds"
    assert result.measured["protocol=simulator"]["verdict"] == "inconclusive"
    assert result.verdict == "inconclusive"


def test_aggregate_table_pools_both_tasks_and_improvement_compares_final_scores():
    rows = reference("robot") + reference("simulator")
    rows += curves("crossq", "robot", lambda seed: [0.4] * 4, [5, 10, 15, 20])
    rows += curves("crossq", "simulator", lambda seed: [0.4] * 4, [5, 10, 15, 20])
    summary = pd.DataFrame(rows)
    table = aggregate_table(summary, "eval_mean_speed", "best_square_speed", "algo", "protocol").set_index("algo")
    assert table.loc["crossq", "final score"] == "0.2 [0.2, 0.2]"
    assert table.loc["droq", "runs"] == 6 and table.loc["droq", "mean wall-clock (s)"] == 1000.0
    better = improvement_table(summary, "eval_mean_speed", "best_square_speed", "algo", "protocol").set_index("algo")
    assert better.loc["droq", "crossq"] == "1.00 [1.00, 1.00]" and better.loc["crossq", "droq"] == "0.00 [0.00, 0.00]"
    assert better.loc["droq", "droq"] == "—"


def test_a_missing_column_is_a_key_error_the_report_calls_inconclusive():
    summary = pd.DataFrame(reference()).drop(columns="wall_s")
    with pytest.raises(KeyError):
        reaches_sooner(summary, "eval_mean_speed", "best_square_speed", {"algo": "crossq"}, {"algo": "droq"}, 0.2)


def test_reference_runs_that_end_at_different_points_leave_it_inconclusive():
    rows = reference()
    rows = [row for row in rows if not (row["seed"] == 0 and row["env_steps"] == 2000)]  # seed 0 stopped at 1,500
    fast = curves("crossq", "robot", lambda seed: [1.2] * 4, [50, 100, 150, 200])
    result = judged(rows, fast)
    assert result.verdict == "inconclusive"
    assert "last evaluation point" in result.measured["protocol=robot"]["why"]


def test_learners_on_different_tasks_are_not_compared():
    rows = reference("robot") + curves("crossq", "simulator", lambda seed: [0.4] * 4, [5, 10, 15, 20])
    better = improvement_table(pd.DataFrame(rows), "eval_mean_speed", "best_square_speed", "algo", "protocol")
    assert set(better.set_index("algo").loc["droq"]) == {"—"}
