"""The Matsuoka CPG's batched simulation: a PGPE generation's episodes (15 CPGs × 5,000 steps) in one call.

Seed 003's PGPE evaluates 15 parameter vectors a generation; `MatsuokaCPG.simulate` integrates them as one
numpy batch. Printed: the best of three calls, and the rate in CPG-steps/s.
"""

from __future__ import annotations

import time

import numpy as np

from bioswim.control.matsuoka import MatsuokaCPG, cpg_parameters

DT_S, STEPS, BATCH = 0.002, 5_000, 15  # the physics step; a 10-s episode; PGPE's population


def main() -> None:
    """Print the batch's wall time."""
    rng = np.random.default_rng(2)
    vectors = np.column_stack(
        [rng.uniform(4, 8, BATCH), rng.uniform(20, 400, (BATCH, 3)), rng.uniform(5, 25, (BATCH, 4))]
    )
    tau, weights, stimuli = cpg_parameters(vectors)
    cpg, best_s = MatsuokaCPG(), np.inf
    for _ in range(3):
        start = time.perf_counter()
        cpg.simulate(tau, weights, stimuli, DT_S, STEPS)
        best_s = min(best_s, time.perf_counter() - start)
    rate = BATCH * STEPS / best_s
    print(f"{BATCH} CPGs × {STEPS} steps in one batch: {1e3 * best_s:.1f} ms ({rate:,.0f} CPG-steps/s)")


if __name__ == "__main__":
    main()
