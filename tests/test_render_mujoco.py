"""`bioswim render` draws the MuJoCo robots headless (mujoco.Renderer), one frame per frame period."""

import imageio.v3 as iio
import numpy as np

from bioswim.cli import main

FISH_STUDY = """\
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 7
description: one square wave on the MuJoCo fish
robot: fish_mujoco
task: swim_speed
algo: waveform
overrides:
  task.episode_s: 2.0
  task.transient_s: 1.0
  algo.frequency_hz: 1.6
"""


def test_render_of_the_mujoco_fish(tmp_path):
    (tmp_path / "conf" / "studies").mkdir(parents=True)
    (tmp_path / "conf" / "studies" / "fish_wave.yaml").write_text(FISH_STUDY)
    folder = tmp_path / "out"
    assert main(["run", "-cd", str(tmp_path / "conf"), "study=fish_wave", f"hydra.sweep.dir={folder}"]) == 0
    run = next((folder / "runs").iterdir())
    out = tmp_path / "fish.gif"
    assert main(["render", str(run), "--out", str(out), "--fps", "10"]) == 0
    frames = iio.imread(out)
    assert frames.shape == (2.0 * 50 // 5, 160, 480, 3)  # 2 s at 50 Hz control, every 5th step
    assert frames.std() > 5  # a scene, not a blank frame
    assert np.abs(frames[0].astype(int) - frames[-1].astype(int)).mean() > 0.5  # the fin moved


def test_render_of_the_ubot_learned_gait(tmp_path):
    folder = tmp_path / "ubot"
    assert main(["run", "study=ubot_pgpe", "profile=smoke", f"hydra.sweep.dir={folder}"]) == 0
    run = next((folder / "runs").iterdir())
    out = tmp_path / "ubot.mp4"
    assert main(["render", str(run), "--out", str(out), "--fps", "20"]) == 0
    frames = iio.imread(out)
    assert len(frames) == 2.0 * 20  # 2 s at 20 Hz control, every step
    assert frames.std() > 5


def test_render_says_when_the_control_step_caps_the_frame_rate(tmp_path, capsys):
    folder = tmp_path / "beaver"
    assert main(["run", "study=beaver_pitch", "profile=smoke", "seed=0", "task=pitch_hold_alternate",
                 f"hydra.sweep.dir={folder}"]) == 0  # fmt: skip
    run = next((folder / "runs").iterdir())
    capsys.readouterr()
    assert main(["render", str(run), "--out", str(tmp_path / "beaver.gif"), "--fps", "25"]) == 0
    said = capsys.readouterr().out
    assert "frames at 4 fps" in said and "0.25-s control step" in said and "--fps 25 cannot be met" in said


def test_the_camera_frames_the_robot_not_the_terrain_it_stands_on():
    from bioswim.entries import make_robot
    from bioswim.tasks.views import camera_distance

    hexapod = make_robot("hexapod")  # on a 20 m field: the model's extent is the field's
    distance = camera_distance(hexapod.model, hexapod.data)
    assert hexapod.model.stat.extent > 10.0 and 0.5 < distance < 2.5  # a few of its ≈ 0.4 m radii away
    ubot = make_robot("ubot_rect")  # a model that is all robot: 0.9 of its extent, as before
    assert camera_distance(ubot.model, ubot.data) == 0.9 * ubot.model.stat.extent
