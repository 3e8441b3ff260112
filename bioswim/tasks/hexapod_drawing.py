"""A side view of the underwater hexapod drawn with numpy: the body as a box at its depth, below the surface.

The 4-DOF model has no meshes to render, so `render()` of its tasks draws this: water, the surface line at the
top, and the body (0.30 × 0.10 m, the model's chosen size) at its x and depth z, over a window of the pool.
"""

from __future__ import annotations

import numpy as np

WATER = np.array([200, 225, 245], dtype=np.uint8)
SURFACE = np.array([40, 90, 160], dtype=np.uint8)
BODY = np.array([30, 30, 30], dtype=np.uint8)


class HexapodSideView:
    """Draws the body at (x, z) (m, z down) into an RGB image of height × width pixels."""

    def __init__(
        self,
        height: int,
        width: int,
        view_start_m: float = -0.5,
        view_length_m: float = 3.0,
        view_depth_m: float = 1.0,
        body_length_m: float = 0.30,
        body_height_m: float = 0.10,
    ) -> None:
        self.height, self.width = height, width
        self.view_start_m = view_start_m
        self.columns_per_m = width / view_length_m
        self.rows_per_m = height / view_depth_m
        self.half_length, self.half_height = 0.5 * body_length_m, 0.5 * body_height_m
        self._background = np.broadcast_to(WATER, (height, width, 3)).copy()
        self._background[: max(1, height // 50)] = SURFACE

    def draw(self, x_m: float, z_m: float) -> np.ndarray:
        """The image (height, width, 3), uint8, of the body centred at x and depth z."""
        image = self._background.copy()
        if not (np.isfinite(x_m) and np.isfinite(z_m)):
            return image
        left, right = self._column(x_m - self.half_length), self._column(x_m + self.half_length)
        top, bottom = self._row(z_m - self.half_height), self._row(z_m + self.half_height)
        image[top : max(bottom, top + 1), left : max(right, left + 1)] = BODY
        return image

    def _column(self, x_m: float) -> int:
        return int(np.clip(round((x_m - self.view_start_m) * self.columns_per_m), 0, self.width - 1))

    def _row(self, z_m: float) -> int:
        return int(np.clip(round(z_m * self.rows_per_m), 0, self.height - 1))
