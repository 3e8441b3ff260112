"""The pixel observation (the simulator's top view) and the animation of a run."""

import numpy as np
import pytest

from bioswim.cli import main
from bioswim.tasks.fish_drawing import BACKGROUND, BODY, MARKER, TAIL, FishDrawing


def colour_mask(image: np.ndarray, colour: np.ndarray) -> np.ndarray:
    return np.all(image == colour, axis=-1)


def centre_column(mask: np.ndarray) -> float:
    return float(np.nonzero(mask)[1].mean())


def test_drawing_has_body_markers_and_tail_on_water():
    image = FishDrawing(84, 84).draw(1.0, 0.3)
    assert image.shape == (84, 84, 3) and image.dtype == np.uint8
    for colour in (BODY, MARKER, TAIL, BACKGROUND):
        assert colour_mask(image, colour).any()


def test_the_body_moves_with_x():
    drawing = FishDrawing(84, 84, view_start_m=-0.5, view_length_m=4.0)
    here, there = drawing.draw(0.5, 0.0), drawing.draw(2.5, 0.0)
    shift = centre_column(colour_mask(there, BODY)) - centre_column(colour_mask(here, BODY))
    assert shift == pytest.approx(2.0 * 84 / 4.0, abs=1.0)


def test_the_tail_turns_with_alpha_and_the_body_does_not():
    drawing = FishDrawing(160, 480)
    straight, up, down = (drawing.draw(1.0, a) for a in (0.0, 0.5, -0.5))
    np.testing.assert_array_equal(colour_mask(straight, BODY), colour_mask(up, BODY))
    rows = [np.nonzero(colour_mask(image, TAIL))[0].mean() for image in (straight, up, down)]
    assert rows[1] > rows[0] + 3 and rows[2] < rows[0] - 3  # image rows grow downward; α > 0 bends the tail down


def test_a_fish_outside_the_view_leaves_only_water():
    image = FishDrawing(84, 84).draw(50.0, 0.2)
    assert colour_mask(image, BACKGROUND).all()


def test_render_writes_one_frame_per_subsampled_step(tmp_path):
    folder = tmp_path / "study"
    assert main(["run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={folder}"]) == 0
    run = next((folder / "runs").iterdir())
    out = tmp_path / "episode.gif"
    assert main(["render", str(run), "--out", str(out), "--fps", "10"]) == 0
    import imageio.v3 as iio

    frames = iio.imread(out)
    assert frames.shape == (10.0 * 50 // 5, 160, 480, 3)  # 10 s episode at 50 Hz, every 5th step
    assert sorted(p.name for p in tmp_path.iterdir()) == ["episode.gif", "study"]  # written whole: no partial file


def test_render_of_a_folder_that_is_not_a_run_is_bad_input(tmp_path, capsys):
    assert main(["render", str(tmp_path)]) == 2
    assert capsys.readouterr().err.startswith("bioswim: error:")


def test_the_registered_pixel_env_keeps_the_fish_in_view_for_its_whole_episode():
    """With the task's 40-s default episode the fish left the 4-m view at step 662: then every frame was water."""
    import gymnasium as gym

    env = gym.make("bioswim/FishSpeedPixels-v0")
    task = env.unwrapped
    assert task.episode_steps == 400  # the paper's simulator: 400 steps of 20 ms
    observation, _ = env.reset(seed=0)
    for step in range(task.episode_steps):  # the fastest gait: a full-amplitude square wave at 1.4 Hz
        action = np.array([1.0 if (step * task.control_dt_s * 1.4) % 1.0 < 0.5 else -1.0], dtype=np.float32)
        observation, *_ = env.step(action)
        assert colour_mask(observation[..., -3:], BODY).any(), f"the fish left the view at step {step}"
    env.close()
