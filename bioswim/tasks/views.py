"""Pictures of a robot's current state: a MuJoCo robot from a tracking camera, the ODE fish from above, and so on.

A MuJoCo robot is drawn by `mujoco.Renderer` (headless with MUJOCO_GL=egl), shadows and reflections off; the
ODE fish as the simulator's top view (seed 001, Fig. 4); the underwater hexapod's 4-DOF model from the side.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from bioswim.tasks.fish_drawing import FishDrawing
from bioswim.tasks.hexapod_drawing import HexapodSideView


def robot_view(robot, height: int, width: int) -> tuple[Callable[[], np.ndarray], Callable[[], None]]:
    """A function that draws the robot's current state as an RGB image (height, width, 3), and one that frees it."""
    if hasattr(robot, "model"):
        return mujoco_view(robot, height, width)
    if hasattr(robot, "depth"):
        side = HexapodSideView(height, width)
        return (lambda: side.draw(float(robot.position()[0]), robot.depth())), (lambda: None)
    drawing = FishDrawing(height, width)
    return (lambda: drawing.draw(robot.position(), robot.fin_angle())), (lambda: None)


ROBOT_VIEW_SPAN = 4.0  # chosen: the camera stands 4 robot radii off, so the robot fills a good part of the frame


def camera_distance(model, data) -> float:
    """How far the tracking camera stands: 0.9 of the model's extent, at most ROBOT_VIEW_SPAN robot radii.

    The robot's radius is the farthest reach of its geoms (those not on the world body) from its root body;
    a 20 m terrain would otherwise put the camera 18 m away from a 0.4 m hexapod. It reads the positions the
    last step or reset computed, and changes nothing in the simulation.
    """
    geoms = np.flatnonzero(model.geom_bodyid != 0)
    reach = np.linalg.norm(data.geom_xpos[geoms] - data.xpos[1], axis=1) + model.geom_rbound[geoms]
    return float(min(0.9 * model.stat.extent, ROBOT_VIEW_SPAN * reach.max()))


def mujoco_view(robot, height: int, width: int) -> tuple[Callable[[], np.ndarray], Callable[[], None]]:
    """Draw the robot's MuJoCo state from a camera tracking its root body; and free the renderer."""
    import mujoco

    model, data = robot.model, robot.data
    renderer = mujoco.Renderer(model, height, width)
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    camera.trackbodyid = 1
    camera.distance = camera_distance(model, data)
    camera.elevation = -50.0
    camera.azimuth = 120.0
    options = mujoco.MjvOption()
    scene_flags = renderer.scene.flags
    scene_flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
    scene_flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False

    def draw() -> np.ndarray:
        renderer.update_scene(data, camera=camera, scene_option=options)
        return renderer.render().copy()

    return draw, renderer.close
