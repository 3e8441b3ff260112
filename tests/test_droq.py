"""DroQ's critics on hand-made batches: the stacked critics against separate ones, SB3's SAC update for update."""

import copy

import numpy as np
import pytest
import torch
from stable_baselines3 import SAC
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.torch_layers import create_mlp
from torch import nn

import bioswim  # noqa: F401
from bioswim.entries import entry, make_algo, make_task, resolved
from bioswim.evaluate.episodes import run_episode
from bioswim.learn import critic_ensemble
from bioswim.learn.critic_ensemble import CriticEnsemble, keep_mask
from bioswim.learn.droq import DroQ
from bioswim.tasks.swim_speed import SwimSpeed


def fish_task(**kwargs) -> SwimSpeed:
    return make_task(
        "swim_speed", "fish_ode", **{"amplitude_deg": 30.0, "episode_s": 8.0, "transient_s": 4.0, **kwargs}
    )


def droq(env=None, **kwargs) -> DroQ:
    policy_kwargs = {"dropout_rate": 0.05, "net_arch": [32, 32]}
    return DroQ("MlpPolicy", env or fish_task(), seed=0, device="cpu", policy_kwargs=policy_kwargs, **kwargs)


def batch(model: DroQ, n: int = 64) -> tuple[torch.Tensor, torch.Tensor]:
    generator = torch.Generator().manual_seed(0)
    return torch.randn(n, 4, generator=generator), torch.rand(n, 1, generator=generator) * 2 - 1


def separate_critics(sizes, n=2, dropout_rate=0.05, layer_norm=True) -> list[nn.Sequential]:
    """Separate critics in SB3's `create_mlp` layout, as DroQ's critics were before they were stacked."""
    post_linear = [lambda features: nn.Dropout(dropout_rate)] if dropout_rate > 0 else []
    post_linear += [nn.LayerNorm] if layer_norm else []
    torch.manual_seed(1)
    return [
        nn.Sequential(*create_mlp(sizes[0], 1, list(sizes[1:]), nn.ReLU, post_linear_modules=post_linear))
        for _ in range(n)
    ]


def state_of(networks: list[nn.Sequential]) -> dict[str, torch.Tensor]:
    return {f"qf{i}.{name}": value for i, net in enumerate(networks) for name, value in net.state_dict().items()}


@pytest.mark.parametrize("layer_norm", [True, False])
@pytest.mark.parametrize("sizes", [(5, 32, 32), (5, 16), (7, 8, 12, 4)])
def test_the_stacked_critics_compute_what_separate_ones_do_values_and_gradients(sizes, layer_norm):
    networks = separate_critics(sizes, layer_norm=layer_norm)
    ensemble = CriticEnsemble(2, sizes, dropout_rate=0.05, layer_norm=layer_norm)
    ensemble.load_state_dict(ensemble.stacked_state(state_of(networks)))
    for module in [ensemble, *networks]:
        module.eval()  # dropout off: the two must then agree exactly
    inputs = torch.randn(64, sizes[0], generator=torch.Generator().manual_seed(0), requires_grad=True)
    stacked = ensemble(inputs)
    separate = torch.stack([net(inputs) for net in networks])
    torch.testing.assert_close(stacked, separate)
    (gradient_stacked,) = torch.autograd.grad(stacked.square().sum(), inputs)
    (gradient_separate,) = torch.autograd.grad(separate.square().sum(), inputs)
    torch.testing.assert_close(gradient_stacked, gradient_separate)


def test_each_critic_is_initialized_as_torch_initializes_a_linear_layer():
    ensemble = CriticEnsemble(2, (5, 256, 256), dropout_rate=0.0, layer_norm=True)
    for weight, fan_in in [(ensemble.input_weight, 5), (ensemble.hidden_weights[0], 256)]:
        bound = 1 / np.sqrt(fan_in)
        assert weight.abs().max() <= bound
        assert abs(weight.std().item() - bound / np.sqrt(3)) < 0.05 * bound  # uniform in ±bound
    assert not torch.equal(ensemble.hidden_weights[0][0], ensemble.hidden_weights[0][1])  # two draws, not copies


def test_dropout_masks_drop_the_rate_independently_in_each_critic():
    drop_levels = round(0.05 * 2**16)
    keep = keep_mask(torch.Size((2, 512, 256)), drop_levels)
    assert set(keep.unique().tolist()) == {0.0, 1.0}
    dropped = 1 - keep.mean().item()
    n = keep.numel()
    assert abs(dropped - drop_levels / 2**16) < 5 * np.sqrt(0.05 * 0.95 / n)
    both = ((1 - keep[0]) * (1 - keep[1])).mean().item()
    assert abs(both - 0.05**2) < 5 * np.sqrt(0.05**2 / keep[0].numel())  # independent between the critics
    assert not torch.equal(keep, keep_mask(torch.Size((2, 512, 256)), drop_levels))
    assert keep_mask(torch.Size((3,)), drop_levels, torch.zeros(1, dtype=torch.float64)).dtype == torch.float64
    assert CriticEnsemble(2, (5, 8), dropout_rate=0.05, layer_norm=True).dropout_rate == drop_levels / 2**16


@pytest.mark.parametrize("layer_norm", [True, False])
def test_with_dropout_the_stacked_critics_compute_what_separate_ones_do_under_the_same_masks(monkeypatch, layer_norm):
    """Inverted dropout (zero the dropped, scale the kept by 1 / (1 - rate)), then layer norm, in each critic."""
    sizes, rate = (5, 32, 16), 0.25
    networks = separate_critics(sizes, layer_norm=layer_norm)
    ensemble = CriticEnsemble(2, sizes, dropout_rate=rate, layer_norm=layer_norm)
    ensemble.load_state_dict(ensemble.stacked_state(state_of(networks)))
    generator = torch.Generator().manual_seed(3)
    masks = [(torch.rand(2, 64, width, generator=generator) >= rate).float() for width in sizes[1:]]
    drawn = iter(masks)
    monkeypatch.setattr(critic_ensemble, "keep_mask", lambda shape, levels, like: next(drawn))
    inputs = torch.randn(64, sizes[0], generator=generator)
    stacked = ensemble.train()(inputs)
    separate = []
    for index, net in enumerate(networks):
        hidden, layer = inputs, 0
        for module in net:
            if isinstance(module, nn.Dropout):  # the same mask, as torch's dropout applies one
                hidden = hidden * masks[layer][index] / (1 - rate)
                layer += 1
            else:
                hidden = module(hidden)
        separate.append(hidden)
    torch.testing.assert_close(stacked, torch.stack(separate))


def test_dropout_is_active_in_training_and_off_in_evaluation():
    model = droq()
    obs, actions = batch(model)
    model.policy.set_training_mode(True)
    first, second = model.critic(obs, actions)[0], model.critic(obs, actions)[0]
    assert not torch.allclose(first, second)
    model.policy.set_training_mode(False)
    torch.testing.assert_close(model.critic(obs, actions)[0], model.critic(obs, actions)[0])


def test_a_model_saved_with_separate_critics_loads_into_the_stacked_ones():
    model = droq()
    networks = separate_critics((5, 32, 32))
    model.critic.load_state_dict(state_of(networks))
    model.policy.set_training_mode(False)
    for net in networks:
        net.eval()
    obs, actions = batch(model)
    expected = tuple(net(torch.cat([obs, actions], dim=1)) for net in networks)
    torch.testing.assert_close(model.critic(obs, actions), expected)


def test_an_update_is_sb3_sac_s_update_loss_for_loss():
    """Without dropout and layer norm, DroQ's update is SAC's, though it draws its minibatches in one go.

    From the same weights and minibatches: the same losses, and the same weights after three updates.
    """
    kwargs = {"seed": 0, "device": "cpu", "learning_starts": 0, "batch_size": 32, "gradient_steps": 3}
    sac = SAC("MlpPolicy", fish_task(), policy_kwargs={"net_arch": [32, 32]}, **kwargs)
    plain = {"net_arch": [32, 32], "dropout_rate": 0.0, "layer_norm": False}
    ours = DroQ("MlpPolicy", fish_task(), policy_kwargs=plain, **kwargs)  # its Adam fused, SAC's not
    sac.learn(total_timesteps=50)  # fills the buffer (and updates SAC's weights)
    ours.replay_buffer = copy.deepcopy(sac.replay_buffer)
    ours.actor.load_state_dict(sac.actor.state_dict())
    ours.log_ent_coef.data.copy_(sac.log_ent_coef.data)
    for source, target in [(sac.critic, ours.critic), (sac.critic_target, ours.critic_target)]:
        target.load_state_dict(source.state_dict())  # SB3's separate critics, stacked on loading
    for model in (sac, ours):
        for optimizer in (model.actor.optimizer, model.critic.optimizer, model.ent_coef_optimizer):
            optimizer.state.clear()
    values = {}
    for name, model in [("sac", sac), ("ours", ours)]:
        model.set_logger(Logger(folder=None, output_formats=[]))
        np.random.seed(7)
        torch.manual_seed(7)
        model.train(gradient_steps=3, batch_size=32)
        values[name] = {key: model.logger.name_to_value[f"train/{key}"] for key in ("actor_loss", "critic_loss")}
    assert values["ours"] == pytest.approx(values["sac"], rel=1e-5)
    probe = batch(ours)
    torch.testing.assert_close(ours.critic(*probe), sac.critic(*probe), rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(ours.critic_target(*probe), sac.critic_target(*probe), rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(ours.actor(probe[0], deterministic=True), sac.actor(probe[0], deterministic=True))


def parameters_of(module: nn.Module) -> list[torch.Tensor]:
    return [p.detach().clone() for p in module.parameters()]


def changed(before: list[torch.Tensor], module: nn.Module) -> bool:
    return not all(torch.equal(a, b) for a, b in zip(before, parameters_of(module), strict=True))


def adam_steps(optimizer: torch.optim.Optimizer) -> int:
    return int(optimizer.state[optimizer.param_groups[0]["params"][0]]["step"].item())


def test_a_policy_delay_updates_the_actor_and_its_coefficient_once_every_delay_critic_updates():
    """REDQ's and DroQ's schedule: many critic updates, then one of the actor and α, after the delay's last."""
    model = droq(learning_starts=0, batch_size=8, policy_delay=5)
    model.learn(total_timesteps=20)  # fills the buffer
    model.set_logger(Logger(folder=None, output_formats=[]))
    model._n_updates = 0
    actor, critic, coefficient = parameters_of(model.actor), parameters_of(model.critic), model.log_ent_coef.item()
    model.train(gradient_steps=4, batch_size=8)
    assert changed(critic, model.critic)
    assert not changed(actor, model.actor) and model.log_ent_coef.item() == coefficient
    assert np.isnan(model.logger.name_to_value["train/actor_loss"])
    model.train(gradient_steps=1, batch_size=8)  # the fifth update
    assert changed(actor, model.actor) and model.log_ent_coef.item() != coefficient
    assert np.isfinite(model.logger.name_to_value["train/actor_loss"])
    before = adam_steps(model.actor.optimizer), adam_steps(model.critic.optimizer)
    model.train(gradient_steps=20, batch_size=8)
    assert adam_steps(model.actor.optimizer) - before[0] == 4
    assert adam_steps(model.critic.optimizer) - before[1] == 20


@pytest.mark.parametrize("key", ["policy_delay", "updates_per_env_step"])
@pytest.mark.parametrize("value", [0, -3, 2.5])
def test_a_delay_or_ratio_below_one_or_not_an_integer_is_refused_naming_the_key(key, value):
    from bioswim.algos.sb3 import SB3Learner
    from bioswim.errors import ConfigError

    algo = {**resolved("algo", "droq", {"profile": entry("profile", "smoke")}), "hyperparameters": {key: value}}
    with pytest.raises(ConfigError, match=rf"algo\.hyperparameters\.{key}={value}"):
        SB3Learner.check_config(algo, {})


def test_target_critics_use_dropout_while_training_as_droq_does():
    model = droq(learning_starts=0)
    model.learn(total_timesteps=70)  # fills the buffer; SAC's train() puts the policy in training mode
    assert model.critic_target.training
    obs, actions = batch(model)
    with torch.no_grad():
        assert not torch.allclose(model.critic_target(obs, actions)[0], model.critic_target(obs, actions)[0])
    model.policy.set_training_mode(False)
    assert not model.critic_target.training


def test_save_and_load_keep_the_critic_and_the_actions(tmp_path):
    model = droq(learning_starts=10)
    model.learn(total_timesteps=50)
    model.save(tmp_path / "droq.zip")
    loaded = DroQ.load(tmp_path / "droq.zip", device="cpu")
    assert loaded.policy.dropout_rate == 0.05
    obs = np.zeros(4, dtype=np.float32)
    for value in np.linspace(-1, 1, 5):
        obs[1] = value
        expected = model.predict(obs, deterministic=True)[0]
        np.testing.assert_array_equal(expected, loaded.predict(obs, deterministic=True)[0])


def test_episode_training_keeps_the_update_to_data_ratio():
    model = droq(
        train_freq=(1, "episode"), gradient_steps=-1, updates_per_env_step=3, learning_starts=0, batch_size=8,
        use_sde=True, env=fish_task(episode_s=0.4, transient_s=0.2),
    )  # fmt: skip
    model.learn(total_timesteps=40)  # two episodes of 20 steps, an update after each
    assert model._n_updates == 3 * 40


@pytest.mark.slow  # about 3 minutes: DroQ makes 20 updates per env step
def test_droq_learns_to_swim_faster_than_a_random_policy(tmp_path):
    task = fish_task()
    rng = np.random.default_rng(0)
    random_return = np.mean(
        [run_episode(task, lambda o: rng.uniform(-1, 1, (1,)))[0]["episode_return"] for _ in range(5)]
    )
    learner = make_algo("droq", total_steps=1500, eval_every_steps=250)
    metrics, _ = learner.execute(task, seed=0, run_dir=tmp_path)
    assert metrics["episode_return"] > random_return + 1.0
