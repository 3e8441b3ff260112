"""The arguments of `bioswim fit`, apart from the fitting code, so the CLI starts without importing lmfit."""

from __future__ import annotations

from pathlib import Path


def add_fit_parser(commands) -> None:
    """The `fit` subcommand and its five actions."""
    fit = commands.add_parser("fit", help="fit the fish model to recorded traces, or the beaver to the paper (lmfit)")
    actions = fit.add_subparsers(dest="action", required=True)
    for name, what in (("fin", "fin-angle traces"), ("thrust", "mean thrust"), ("drag", "drag against speed")):
        action = actions.add_parser(name, help=f"fit to {what}")
        action.add_argument("table", type=Path, help="the CSV table (see the README for its columns)")
        action.add_argument("--out", type=Path, required=True, help="folder for fit.json, robot.yaml, figure.png")
        action.add_argument(
            "--robot", type=Path, help="robot entry the fitted values go into (default: conf/robot/fish_ode.yaml)"
        )
        if name == "fin":
            action.add_argument("--substeps", type=int, default=4, help="integration steps per sampling interval")
    beaver = actions.add_parser("beaver", help="identify the beaver's pitch dynamics from the paper's open-loop ranges")
    beaver.add_argument("--out", type=Path, required=True, help="folder for fit.json, robot.yaml, figure.png")
    beaver.add_argument(
        "--starts", type=int, default=4, help="least-squares starts (the priors first, then random points)"
    )
    beaver.add_argument("--max-evals", type=int, help="model evaluations per start (default: until converged)")
    synth = actions.add_parser("synthesize", help="write traces, thrust and drag tables from known parameters")
    synth.add_argument("--out", type=Path, required=True, help="folder for traces.csv, thrust.csv, drag.csv")
    synth.add_argument("--params", default="", help="NAME=VALUE,... of lambda Omega Delta omega0 xi Ct Cd (SI)")
    synth.add_argument("--noise-deg", type=float, default=0.5, help="std of the fin-angle noise (deg)")
    synth.add_argument("--seed", type=int, default=0, help="seed of the noise (0 to 2**32 - 1)")
    for action in (*(actions.choices[name] for name in ("fin", "thrust", "drag", "beaver")), synth):
        action.add_argument("--force", action="store_true", help="replace the files an earlier fit wrote in --out")
