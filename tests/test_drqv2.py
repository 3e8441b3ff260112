"""DrQ-v2 on hand-made images and batches: shift, n-step targets, noise, gradients, save/load, frame stacking."""

import numpy as np
import pytest
import torch
from hydra import compose
from omegaconf import OmegaConf
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

import bioswim  # noqa: F401
from bioswim.algos.sb3 import SB3Learner
from bioswim.entries import make_task
from bioswim.evaluate.episodes import run_episode
from bioswim.learn.drqv2 import DrQv2, make_drqv2_env, noisy_action, random_shift
from bioswim.learn.frame_stack import FrameStackPolicy
from bioswim.tasks.swim_speed import SwimSpeed

TINY = {"feature_dim": 8, "hidden_dim": 16, "channels": 4, "strides": [2, 1, 1, 1]}


@pytest.fixture(autouse=True)
def one_thread():
    torch.set_num_threads(1)
    torch.manual_seed(0)


def pixel_task(pixels: int = 16, **kwargs) -> SwimSpeed:
    task = {"observation": "pixels", "pixels": pixels, "episode_s": 2.0, "transient_s": 1.0, **kwargs}
    return make_task("swim_speed", "fish_ode", **task)


def pixel_env(pixels: int = 16, **kwargs):
    return make_drqv2_env(DummyVecEnv([lambda: Monitor(pixel_task(pixels, **kwargs))]))


def drqv2(pixels: int = 16, policy_kwargs=None, **kwargs) -> DrQv2:
    settings = {"buffer_size": 1000, "seed": 0, "device": "cpu", **kwargs}
    return DrQv2("CnnPolicy", pixel_env(pixels), policy_kwargs=policy_kwargs or TINY, **settings)


def fill(model: DrQv2, n: int = 64) -> None:
    """Random transitions in the model's replay buffer."""
    rng = np.random.default_rng(0)
    shape = (1, *model.observation_space.shape)
    for _ in range(n):
        obs, next_obs = rng.integers(0, 256, (2, *shape), dtype=np.uint8)
        action = rng.uniform(-1, 1, (1, 1)).astype(np.float32)
        model.replay_buffer.add(obs, next_obs, action, rng.normal(size=1), np.zeros(1), [{}])


def test_random_shift_moves_a_bright_pixel_by_at_most_four_pixels():
    images = torch.full((2000, 3, 20, 20), 50.0)
    images[:, :, 10, 7] = 255.0
    shifted = random_shift(images, 4)
    assert shifted.shape == images.shape
    assert set(torch.unique(shifted).tolist()) == {50.0, 255.0}  # edges replicated: no zero padding comes in
    bright = (shifted == 255.0).all(dim=1)
    assert torch.equal(bright.sum(dim=(1, 2)), torch.ones(2000, dtype=torch.long))  # exactly one bright pixel
    _, rows, cols = torch.nonzero(bright, as_tuple=True)
    moves = set(zip((rows - 10).tolist(), (cols - 7).tolist(), strict=True))
    assert moves == {(dr, dc) for dr in range(-4, 5) for dc in range(-4, 5)}  # every shift up to ±4 px occurs


def test_random_shift_replicates_the_padding_at_the_edges():
    images = torch.zeros((2000, 1, 12, 12))
    images[:, :, 0, 0] = 1.0
    bright = random_shift(images, 4)[:, 0] > 0
    sizes = set()
    for mask in bright:
        rows, cols = int(mask[:, 0].sum()), int(mask[0, :].sum())
        expected = torch.zeros_like(mask)
        expected[:rows, :cols] = True  # the corner pixel, replicated into the top-left block the shift uncovers
        assert torch.equal(mask, expected)
        sizes.add((rows, cols))
    assert (5, 5) in sizes and (1, 1) in sizes and (0, 0) in sizes  # widest replication: the 4 px of padding


def padded_crops(images: torch.Tensor, pad: int) -> torch.Tensor:
    """The random shift as DrQ-v2's paper states it: pad by edge replication, crop at a random corner per image."""
    _, _, height, width = images.shape
    padded = torch.nn.functional.pad(images.float(), (pad, pad, pad, pad), mode="replicate")
    corners = torch.randint(0, 2 * pad + 1, (len(images), 2)).tolist()
    return torch.stack([padded[i, :, top : top + height, left : left + width] for i, (top, left) in enumerate(corners)])


@pytest.mark.parametrize("dtype", [torch.uint8, torch.float32])
@pytest.mark.parametrize(
    ("shape", "pad"), [((32, 9, 21, 17), 4), ((5, 3, 1, 1), 3), ((4, 2, 3, 5), 7), ((3, 1, 6, 6), 0)]
)
def test_random_shift_takes_the_crops_of_the_padded_images_from_the_same_draws(dtype, shape, pad):
    images = torch.randint(0, 256, shape).to(dtype)
    before = images.clone()
    torch.manual_seed(3)
    expected = padded_crops(images, pad)  # pads wider than the image too: replication repeats the edge
    torch.manual_seed(3)
    shifted = random_shift(images, pad)
    assert shifted.dtype == dtype and shifted.is_contiguous(memory_format=torch.channels_last)
    assert torch.equal(shifted.float(), expected) and torch.equal(images, before)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_random_shift_on_a_gpu_takes_the_same_crops():
    images = torch.randint(0, 256, (8, 9, 12, 10), dtype=torch.uint8)
    torch.manual_seed(4)
    expected = random_shift(images, 4)
    torch.manual_seed(4)
    assert torch.equal(random_shift(images.cuda(), 4).cpu(), expected)


def test_the_update_on_uint8_crops_equals_the_one_on_padded_float_crops():
    """The shift gathered from the uint8 images and the encoder's in-place scaling change no number of the update."""
    model = drqv2()
    fill(model)
    data = model.replay_buffer.sample(16)
    torch.manual_seed(5)
    loss, features = model.critic_loss(data)
    torch.manual_seed(5)
    crops = padded_crops(data.observations, model.shift_pad)
    reference = model.encoder.cnn(crops.contiguous(memory_format=torch.channels_last) / 255.0 - 0.5)
    with torch.no_grad():
        next_crops = padded_crops(data.next_observations, model.shift_pad)
        next_features = model.encoder.cnn(next_crops.contiguous(memory_format=torch.channels_last) / 255.0 - 0.5)
        discounts = model.gamma if data.discounts is None else data.discounts
        target = model.td_target(next_features, data.rewards, data.dones, discounts)
    assert torch.equal(features, reference)
    first, second = model.critic(reference, data.actions)
    expected = torch.nn.functional.mse_loss(first, target) + torch.nn.functional.mse_loss(second, target)
    assert torch.equal(loss, expected)
    assert data.observations.dtype == torch.uint8  # the shift and the encoder read the buffer's own images
    pixels = torch.randint(0, 256, (2, *model.observation_space.shape)).float()
    unchanged = pixels.clone()
    model.encoder(pixels)
    assert torch.equal(pixels, unchanged)  # the in-place scaling works on the encoder's own copy


def test_n_step_targets_by_hand_with_an_episode_end_and_a_time_limit_inside():
    gamma = 0.9
    model = drqv2(gamma=gamma, buffer_size=100)
    assert model.replay_buffer.n_steps == 3
    shape = (1, *model.observation_space.shape)
    for t in range(10):  # rewards 1..10; terminated at t = 3; time limit at t = 5
        obs, next_obs = np.full(shape, t, dtype=np.uint8), np.full(shape, 100 + t, dtype=np.uint8)
        done = np.array([t in (3, 5)])
        info = {"TimeLimit.truncated": t == 5}
        model.replay_buffer.add(obs, next_obs, np.zeros((1, 1), np.float32), np.array([t + 1.0]), done, [info])
    data = model.replay_buffer._get_samples(np.array([0, 2, 4, 6]))
    returns = [1 + gamma * 2 + gamma**2 * 3, 3 + gamma * 4, 5 + gamma * 6, 7 + gamma * 8 + gamma**2 * 9]
    np.testing.assert_allclose(data.rewards.numpy()[:, 0], returns, rtol=1e-6)
    np.testing.assert_allclose(data.discounts.numpy()[:, 0], [gamma**3, gamma**2, gamma**2, gamma**3], rtol=1e-6)
    np.testing.assert_array_equal(data.dones.numpy()[:, 0], [0, 1, 0, 0])  # a time limit is not an end
    np.testing.assert_array_equal(data.next_observations.numpy()[:, 0, 0, 0], [102, 103, 105, 108])
    for q_net, value in zip(model.critic_target.q_networks, (2.0, 3.0), strict=True):  # Q1' = 2, Q2' = 3
        torch.nn.init.zeros_(q_net[-1].weight)
        torch.nn.init.constant_(q_net[-1].bias, value)
    with torch.no_grad():
        next_features = model.encoder(data.next_observations)
        target = model.td_target(next_features, data.rewards, data.dones, data.discounts)
    expected = [returns[0] + gamma**3 * 2, returns[1], returns[2] + gamma**2 * 2, returns[3] + gamma**3 * 2]
    np.testing.assert_allclose(target.numpy()[:, 0], expected, rtol=1e-6)


def test_noise_schedule_and_clip():
    model = drqv2(noise_schedule_steps=1000)
    stds = [model.noise_std(step) for step in (0, 500, 1000, 5000)]
    np.testing.assert_allclose(stds, [1.0, 0.55, 0.1, 0.1])
    zeros = torch.zeros(20_000, 1)
    clipped = noisy_action(zeros, 1.0, clip=0.3)
    assert clipped.abs().max() == pytest.approx(0.3)
    assert (clipped.abs() > 0.299).float().mean() > 0.7  # |N(0, 1)| > 0.3 three times in four
    free = noisy_action(zeros, 1.0)
    assert free.abs().max() == 1.0 and (free.abs() > 0.3).float().mean() > 0.7  # no clip: only the action bound
    assert noisy_action(zeros, 0.1).std() == pytest.approx(0.1, rel=0.05)
    obs = np.repeat(model.env.reset(), 4000, axis=0)
    model.num_timesteps = 1000  # end of the schedule: predict's noise has std 0.1
    mean = model.predict(obs[:1], deterministic=True)[0]
    noisy = model.predict(obs, deterministic=False)[0]
    assert np.std(noisy - mean) == pytest.approx(0.1, rel=0.05)
    assert np.mean(noisy - mean) == pytest.approx(0.0, abs=0.01)


def test_encoder_gets_gradients_from_the_critic_loss_but_not_from_the_actor_loss():
    model = drqv2()
    fill(model)
    data = model.replay_buffer.sample(16)
    critic_loss, features = model.critic_loss(data)
    critic_loss.backward()
    assert all(p.grad is not None and p.grad.abs().sum() > 0 for p in model.encoder.parameters())
    assert all(p.grad is not None for p in model.critic.parameters())
    assert all(p.grad is None for p in model.actor.parameters())
    model.policy.zero_grad(set_to_none=True)
    model.actor_loss(features).backward()
    assert all(p.grad is None for p in model.encoder.parameters())
    assert all(p.grad is None for p in model.critic.parameters())
    assert all(p.grad is not None and p.grad.abs().sum() > 0 for p in model.actor.parameters())
    assert all(p.requires_grad for p in model.critic.parameters())


def test_save_and_load_keep_the_deterministic_actions(tmp_path):
    model = drqv2(learning_starts=20, batch_size=8, noise_schedule_steps=500)
    model.learn(total_timesteps=60)
    assert model._n_updates == 20
    model.save(tmp_path / "drqv2.zip")
    loaded = DrQv2.load(tmp_path / "drqv2.zip", device="cpu")
    assert loaded.policy.strides == (2, 1, 1, 1) and loaded.noise_schedule_steps == 500
    assert loaded.num_timesteps == 60
    obs = np.random.default_rng(1).integers(0, 256, (5, *model.observation_space.shape), dtype=np.uint8)
    np.testing.assert_array_equal(model.predict(obs, deterministic=True)[0], loaded.predict(obs, deterministic=True)[0])
    single = obs[0].transpose(1, 2, 0)  # one channels-last observation, as a gym env gives it
    np.testing.assert_array_equal(
        loaded.predict(single, deterministic=True)[0], model.predict(obs[:1], deterministic=True)[0][0]
    )


def test_frame_stack_policy_stacks_single_frames_as_vec_frame_stack_does():
    model = drqv2()
    env = pixel_env(episode_s=0.5)  # 25-step episodes: the vec env resets after step 25
    task = pixel_task(episode_s=0.5)
    act = model.frame_stack_policy()
    obs, frame = env.reset(), task.reset()[0]
    for step in range(40):
        expected = model.predict(obs, deterministic=True)[0]
        np.testing.assert_array_equal(act(frame), expected[0])
        np.testing.assert_array_equal(act._stack, obs[0].transpose(1, 2, 0))  # the same 3 frames, zeros at start
        obs, _, dones, _ = env.step(expected)
        frame, _, _, truncated, _ = task.step(expected[0])
        assert dones[0] == truncated == (step == 24)
        if truncated:
            frame = task.reset()[0]
            act.reset()


def test_smoke_learn_on_the_fish_pixel_env_and_evaluate_on_single_frames():
    env = pixel_env(32)
    model = DrQv2(
        "CnnPolicy",
        env,
        learning_starts=100,
        batch_size=16,
        buffer_size=1000,
        seed=0,
        device="cpu",
        policy_kwargs={**TINY, "strides": [2, 2, 1, 1]},
    )
    assert env.observation_space.shape == (9, 32, 32)
    model.learn(total_timesteps=300)
    assert model._n_updates == 100  # one update every 2 env steps after the first 100
    metrics, _ = run_episode(pixel_task(32), FrameStackPolicy(model))
    assert np.isfinite(metrics["episode_return"])


def test_non_image_observations_are_refused():
    with pytest.raises(ValueError, match="DrQv2 learns from images"):
        DrQv2("CnnPolicy", make_task("swim_speed", "fish_ode", episode_s=2.0, transient_s=1.0), device="cpu")


@pytest.mark.parametrize(("name", "features"), [("drqv2", 32 * 35 * 35), ("drqv2_cpu", 32 * 16 * 16)])
def test_configs_are_accepted_and_build_their_network(hydra_conf, name, features):
    algo = OmegaConf.to_container(compose("config", overrides=[f"algo={name}"]).algo, resolve=True)
    SB3Learner.check_config(algo, {})
    settings = {**algo["hyperparameters"], "buffer_size": 10}
    model = drqv2(84, algo["policy_kwargs"], **settings)
    assert model.encoder.features_dim == features
    assert (model.batch_size, model.train_freq.frequency, model.learning_starts) == (
        algo["hyperparameters"]["batch_size"],
        2,
        2000,
    )
