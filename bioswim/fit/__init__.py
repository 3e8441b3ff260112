"""System identification: fit the fish model's parameters to recorded traces (seed 001, Fig. 2), with lmfit."""
