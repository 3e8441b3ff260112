"""Learn a policy with a Stable-Baselines3 algorithm (or one in SB3's style) within a budget of env steps."""

from __future__ import annotations

import copy
import inspect
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import ConfigDict, PydanticSchemaGenerationError, TypeAdapter, ValidationError
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from bioswim.config import import_target
from bioswim.errors import ConfigError
from bioswim.evaluate.episodes import run_episode
from bioswim.learn.callbacks import CheckpointEvery, PeriodicEvaluation, TrainingRecord
from bioswim.learn.checkpoint import Checkpoint
from bioswim.learn.threaded_vec_env import ThreadedVecEnv
from bioswim.learn.vec_env import BatchedVecEnv
from bioswim.quantities import EnvSteps, EnvStepsOrZero, Workers

NORMALIZER = "vecnormalize.pkl"  # SB3's VecNormalize statistics of a run trained with normalization
# arguments of an SB3 algorithm that the learner sets itself, not from `hyperparameters`
SET_BY_BIOSWIM = {"policy", "env", "seed", "device", "policy_kwargs", "tensorboard_log", "verbose", "_init_setup_model"}


class SB3Learner:
    """An SB3 algorithm (or one written in SB3's style) trained on the task, then its best policy evaluated."""

    def __init__(
        self,
        *,
        algorithm: str,
        policy: str,
        total_steps: EnvSteps,
        eval_every_steps: EnvSteps,
        n_envs: Workers,
        env_threads: Workers,
        hyperparameters: dict[str, Any] | None,
        policy_kwargs: dict[str, Any] | None,
        torch_threads: Workers,
        progress_bar: bool,
        normalize_observations: bool,
        normalize_rewards: bool,
        device: str,
        checkpoint_every_steps: EnvStepsOrZero | None,
    ) -> None:
        self.algorithm = algorithm
        self.policy = policy
        self.total_steps = total_steps
        self.eval_every_steps = eval_every_steps
        self.n_envs = n_envs
        self.env_threads = env_threads
        self.hyperparameters = dict(hyperparameters or {})
        if isinstance(self.hyperparameters.get("train_freq"), list):  # YAML's [1, episode]: SB3 wants a tuple
            self.hyperparameters["train_freq"] = tuple(self.hyperparameters["train_freq"])
        self.policy_kwargs = dict(policy_kwargs or {})
        self.torch_threads = torch_threads
        self.progress_bar = progress_bar
        self.normalize_observations = normalize_observations
        self.normalize_rewards = normalize_rewards
        self.device = device
        self.checkpoint_every_steps = total_steps // 20 if checkpoint_every_steps is None else checkpoint_every_steps
        self._loaded: dict[Path, tuple] = {}  # run folder → its best model and normalizer, read once

    @classmethod
    def check_config(cls, algo: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a policy, device, policy keyword or hyperparameter that the SB3 algorithm does not take."""
        del robot
        algorithm = import_target(algo["algorithm"])
        if not (inspect.isclass(algorithm) and hasattr(algorithm, "learn")):
            raise ConfigError(f"algo.algorithm={algo['algorithm']!r}: not an SB3-style algorithm class")
        check_policy(algorithm, algo["policy"], algo["policy_kwargs"] or {})
        check_device(algo["device"])
        allowed = constructor_parameters(algorithm) - SET_BY_BIOSWIM
        for name, value in (algo["hyperparameters"] or {}).items():
            if name not in allowed:
                raise ConfigError(f"unknown key algo.hyperparameters.{name}; allowed: {', '.join(sorted(allowed))}")
            check_hyperparameter(
                algorithm, name, tuple(value) if name == "train_freq" and isinstance(value, list) else value
            )

    def build(self, task, seed: int, tensorboard_dir: Path | None = None):
        """The SB3 model on n_envs copies of the task, logging to TensorBoard in `tensorboard_dir` or nowhere.

        The copies run as one batched env when the task has a batched path and n_envs > 1 (for one env the
        task's scalar step is faster; a MuJoCo task's path steps its robots in `env_threads` threads), else as
        SB3's DummyVecEnv of Monitored copies, stepped in `env_threads` threads (`ThreadedVecEnv`: a MuJoCo
        task's physics runs outside the GIL).
        """
        import torch
        from stable_baselines3.common.monitor import Monitor

        torch.set_num_threads(self.torch_threads)
        has_path = hasattr(task, "vectorized") and self.n_envs > 1
        batched = task.vectorized(self.n_envs, self.env_threads) if has_path else None
        if batched is not None:
            env = BatchedVecEnv(batched)
        else:
            copies = [lambda: Monitor(copy.deepcopy(task)) for _ in range(self.n_envs)]
            env = ThreadedVecEnv(copies, self.env_threads) if self.env_threads > 1 else DummyVecEnv(copies)
        if self.normalize_observations or self.normalize_rewards:
            gamma = self.hyperparameters.get("gamma", 0.99)
            env = VecNormalize(
                env, norm_obs=self.normalize_observations, norm_reward=self.normalize_rewards, gamma=gamma
            )
        algorithm = import_target(self.algorithm)
        if hasattr(algorithm, "wrap_env"):  # an algorithm that needs its own env wrappers (DrQ-v2: frame stack)
            env = algorithm.wrap_env(env)
        model = algorithm(
            policy_class(algorithm, self.policy),
            env,
            seed=seed,
            device=self.device,
            tensorboard_log=str(tensorboard_dir) if tensorboard_dir else None,
            policy_kwargs=self.policy_kwargs or None,
            verbose=0,
            **self.hyperparameters,
        )
        if tensorboard_dir is None:  # SB3's own logger would make an empty folder /tmp/SB3-<time> at each learn
            model.set_logger(Logger(folder=None, output_formats=[]))
        return model

    def execute(self, task, seed: int, run_dir: Path) -> tuple[dict[str, float], dict[str, dict[str, np.ndarray]]]:
        """Learn and keep the best evaluated model: the best evaluation's metrics, and the run's tables.

        Tables: `metrics` (the evaluation curve), `episode` (the best evaluation episode), `training` (every
        training step's reward and the task's training readouts), `training_episodes`, and `loss` (each gradient
        step's loss, for an algorithm that keeps a `loss_history`).
        """
        model = self.build(task, seed, run_dir / "tensorboard")
        evaluation_task = copy.deepcopy(task)
        normalizer = model.get_vec_normalize_env()

        def evaluate(current_model):
            return run_episode(evaluation_task, policy_of(current_model, normalizer))

        def save_normalizer() -> None:  # beside best_model.zip: the statistics that model was evaluated with
            if normalizer is not None:
                normalizer.save(str(run_dir / NORMALIZER))

        evaluation = PeriodicEvaluation(
            evaluate,
            self.eval_every_steps,
            best_model_path=run_dir / "best_model.zip",
            on_new_best=save_normalizer,
            curve_metrics=getattr(task, "CURVE_METRICS", ()),
        )
        record = TrainingRecord(getattr(task, "TRAINING_READOUTS", ()))
        callbacks = [evaluation, record, *self._checkpointing(model, run_dir, evaluation, record)]
        model.learn(
            total_timesteps=self.total_steps - model.num_timesteps,
            callback=callbacks,
            progress_bar=self.progress_bar,
            reset_num_timesteps=model.num_timesteps == 0,
        )
        model.save(run_dir / "model.zip")
        Checkpoint(run_dir).remove()  # the run's results are in its folder now
        metrics, episode = evaluation.best
        metrics = {**metrics, "final_eval_return": evaluation.curve["eval_return"][-1]}
        tables = {
            "metrics": as_columns(evaluation.curve),
            "episode": episode,
            "training": as_columns(record.steps),
            "training_episodes": as_columns(record.episodes),
        }
        if getattr(model, "loss_history", None):
            tables["loss"] = {"gradient_step": np.arange(1, len(model.loss_history) + 1), "loss": model.loss_history}
        return metrics, tables

    def _checkpointing(self, model, run_dir: Path, evaluation, record) -> list[CheckpointEvery]:
        """Resume the model and the records from the run folder's checkpoint if there is one; the saving callback."""
        checkpoint = Checkpoint(run_dir)
        if checkpoint.exists():
            records = checkpoint.restore(model)
            evaluation.load_state(records["evaluation"])
            record.load_state(records["record"])
        if not self.checkpoint_every_steps:
            return []

        def save() -> None:
            records = {"evaluation": evaluation.state(), "record": record.state()}
            checkpoint.save(model, records, run_files=("best_model.zip", NORMALIZER))

        return [CheckpointEvery(self.checkpoint_every_steps, save, first_at=model.num_timesteps)]

    def load_policy(self, task, run_dir: Path):
        """The run's best saved model (with its observation normalization) as a deterministic policy of the task.

        The model and its normalizer are read from the run folder at the first call and kept: each later call
        gives a fresh policy of the same model (a frame stack starts empty), for one episode.
        """
        key = Path(run_dir).resolve()
        if key not in self._loaded:
            normalizer = None
            if (Path(run_dir) / NORMALIZER).is_file():
                env = DummyVecEnv([lambda: copy.deepcopy(task)])
                normalizer = VecNormalize.load(str(Path(run_dir) / NORMALIZER), env)
            self._loaded[key] = (load_model(run_dir, self.algorithm, device=self.device), normalizer)
        return policy_of(*self._loaded[key])


def constructor_parameters(cls: type) -> set[str]:
    """The keyword arguments a class takes, through the `**kwargs` its subclasses pass on to their bases."""
    names: set[str] = set()
    for klass in cls.__mro__:
        if "__init__" not in vars(klass):
            continue
        parameters = inspect.signature(klass.__init__).parameters.values()
        names |= {p.name for p in parameters if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)} - {"self"}
        if not any(p.kind == p.VAR_KEYWORD for p in parameters):
            break
    return names


SET_BY_SB3 = {"observation_space", "action_space", "lr_schedule"}  # policy arguments the algorithm gives itself


def policy_class(algorithm: type, policy: str) -> type:
    """The policy class a name gives: one of the algorithm's `policy_aliases`, or a dotted path to a policy class."""
    from stable_baselines3.common.policies import BasePolicy

    aliases = getattr(algorithm, "policy_aliases", {})
    if policy in aliases:
        return aliases[policy]
    shown = policy if len(policy) <= 60 else f"{policy[:60]}..."
    allowed = f"allowed for {algorithm.__name__}: {', '.join(sorted(aliases))}, or a policy class's dotted path"
    if "." not in policy:
        raise ConfigError(f"algo.policy={shown!r}: {allowed}")
    try:
        found = import_target(policy)
    except ConfigError:
        raise ConfigError(f"algo.policy={shown!r} cannot be imported; {allowed}") from None
    if not (inspect.isclass(found) and issubclass(found, BasePolicy)):
        raise ConfigError(f"algo.policy={shown!r}: not an SB3 policy class; {allowed}")
    return found


def check_policy(algorithm: type, policy: str, policy_kwargs: dict[str, Any]) -> None:
    """The policy is one the algorithm names or a policy class, and each policy keyword is one that class takes."""
    allowed = constructor_parameters(policy_class(algorithm, policy)) - SET_BY_SB3
    unknown = sorted(set(policy_kwargs) - allowed)
    if unknown:
        raise ConfigError(
            f"unknown key algo.policy_kwargs.{unknown[0]} of {algorithm.__name__}'s {policy}; "
            f"allowed: {', '.join(sorted(allowed))}"
        )


def check_device(device: str) -> None:
    """The device is SB3's `auto` or one torch names (cpu, cuda, cuda:1, mps)."""
    import torch

    if device == "auto":
        return
    try:
        torch.device(device)
    except (RuntimeError, ValueError):
        shown = device if len(device) <= 40 else f"{device[:40]}..."
        raise ConfigError(f"algo.device={shown!r}: expected auto, cpu, cuda, cuda:N or mps") from None


def parameter_type(cls: type, name: str) -> Any:
    """The annotated type of a keyword of cls's constructor (through the bases its **kwargs reach); Any if none.

    An annotation left as text (a postponed one) is not resolved: nothing is checked against it.
    """
    for klass in cls.__mro__:
        if "__init__" in vars(klass) and name in (parameters := inspect.signature(klass.__init__).parameters):
            annotation = parameters[name].annotation
            return Any if annotation is inspect.Parameter.empty or isinstance(annotation, str) else annotation
    return Any


def check_hyperparameter(cls: type, name: str, value: Any) -> None:
    """Reject a hyperparameter whose value is not of the type the algorithm's constructor declares (strictly)."""
    expected = parameter_type(cls, name)
    if expected is Any:
        return
    try:
        TypeAdapter(expected, config=ConfigDict(arbitrary_types_allowed=True)).validate_python(value, strict=True)
    except ValidationError:
        shown = getattr(expected, "__name__", None) or str(expected).replace("typing.", "").replace(
            "collections.abc.", ""
        )
        raise ConfigError(
            f"algo.hyperparameters.{name}={value!r}: expected {shown} ({cls.__name__}'s {name})"
        ) from None
    except PydanticSchemaGenerationError:
        return


def as_columns(columns: dict[str, list[float]]) -> dict[str, np.ndarray]:
    """Lists of values as float arrays, for a table."""
    return {name: np.asarray(values, dtype=float) for name, values in columns.items()}


def policy_of(model, normalizer=None):
    """A deterministic act(observation) of an SB3 model on the task's own observations, for one episode.

    Observations are normalized as in the model's training; an algorithm that acts on stacked frames
    (DrQ-v2) stacks them itself, from a fresh stack, so call this once per episode.
    """
    if hasattr(model, "frame_stack_policy"):
        return model.frame_stack_policy()
    if normalizer is None or not normalizer.norm_obs:
        return lambda observation: model.predict(observation, deterministic=True)[0]
    return lambda observation: model.predict(normalizer.normalize_obs(observation), deterministic=True)[0]


def load_model(run_dir: Path, algorithm: str | None = None, best: bool = True, device: str = "cpu"):
    """The model a learned run saved (its best evaluated one by default), ready to `predict`.

    The algorithm class is the run's own (`algo.algorithm` of its config.yaml) unless given.
    """
    run_dir = Path(run_dir)
    if algorithm is None:
        config = run_dir / "config.yaml"
        if not config.is_file():
            raise ConfigError(f"{run_dir}: no config.yaml to tell the algorithm; give algorithm=")
        algorithm = yaml.safe_load(config.read_text())["algo"]["algorithm"]
    path = run_dir / ("best_model.zip" if best else "model.zip")
    if not path.is_file():
        raise ConfigError(f"{run_dir}: no {path.name}; the run did not finish learning")
    return import_target(algorithm).load(path, device=device)
