"""The sweep engine: a study file read and checked, its jobs planned and composed; Hydra's internals in one file."""
