"""bioswim's Hydra plugins: a sweeper that trusts bioswim's own validation and a fast in-process launcher."""
