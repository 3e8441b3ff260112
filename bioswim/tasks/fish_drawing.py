"""A top view of the fish simulator drawn with numpy (seed 001, Fig. 4): the pixel observation.

A black body rectangle with two red markers, moving with x along the tunnel; a thin brown tail hinged at
the body's rear, at the fin angle α. The paper drew 400 × 800 pixels and rescaled to 84 × 84; this draws at
the requested size directly.
"""

from __future__ import annotations

import math

import numpy as np

BACKGROUND = np.array([235, 242, 250], dtype=np.uint8)  # water
BODY = np.array([20, 20, 20], dtype=np.uint8)
MARKER = np.array([220, 30, 30], dtype=np.uint8)
TAIL = np.array([140, 90, 40], dtype=np.uint8)


class FishDrawing:
    """Draws the fish at position x (m) with fin angle α (rad) into an RGB image of height × width pixels."""

    def __init__(
        self,
        height: int = 84,
        width: int = 84,
        view_start_m: float = -0.5,
        view_length_m: float = 4.0,
        body_length_m: float = 0.30,
        body_width_m: float = 0.08,
        tail_length_m: float = 0.25,
        tail_width_m: float = 0.03,
    ) -> None:
        self.height, self.width = height, width
        self.view_start_m = view_start_m
        self.pixels_per_m = width / view_length_m
        scale = self.pixels_per_m
        self.body_half_length = 0.5 * body_length_m * scale
        self.body_half_width = max(0.5 * body_width_m * scale, 1.0)
        self.tail_length = tail_length_m * scale
        self.tail_half_width = max(0.5 * tail_width_m * scale, 0.75)
        self.marker_radius = max(0.25 * body_width_m * scale, 0.75)
        self.center_row = (height - 1) / 2.0
        reach = math.ceil(self.body_half_length + self.tail_length + 2)
        self._rows, self._cols = np.mgrid[-reach : reach + 1, -reach : reach + 1].astype(np.float32)
        self._reach = reach
        self._background = np.broadcast_to(BACKGROUND, (height, width, 3)).copy()

    def draw(self, position_m: float, fin_rad: float) -> np.ndarray:
        """The image (height, width, 3), uint8, of the fish at x and α."""
        image = self._background.copy()
        center_col = (position_m - self.view_start_m) * self.pixels_per_m
        if not math.isfinite(center_col):
            return image
        # the patch of pixels around the fish, as offsets (dr, dc) from its body's centre
        col0 = round(center_col) - self._reach
        row0 = round(self.center_row) - self._reach
        dc = self._cols + (col0 + self._reach - center_col)
        dr = self._rows + (row0 + self._reach - self.center_row)
        body = (np.abs(dc) <= self.body_half_length) & (np.abs(dr) <= self.body_half_width)
        markers = np.zeros_like(body)
        for offset in (0.5, -0.2):  # head marker and rear marker, as fractions of the half length
            markers |= (dc - offset * self.body_half_length) ** 2 + dr**2 <= self.marker_radius**2
        # tail: the points within its half width of the segment from the body's rear, at angle α behind it
        base = -self.body_half_length
        ux, uy = -math.cos(fin_rad), math.sin(fin_rad)
        along = np.clip((dc - base) * ux + dr * uy, 0.0, self.tail_length)
        across = (dc - base - along * ux) ** 2 + (dr - along * uy) ** 2
        tail = across <= self.tail_half_width**2
        patch = np.empty((*body.shape, 3), dtype=np.uint8)
        patch[:] = BACKGROUND
        patch[tail] = TAIL
        patch[body] = BODY
        patch[markers & body] = MARKER
        self._paste(image, patch, row0, col0)
        return image

    def _paste(self, image: np.ndarray, patch: np.ndarray, row0: int, col0: int) -> None:
        """Copy the part of the patch that falls inside the image."""
        r0, c0 = max(row0, 0), max(col0, 0)
        r1, c1 = min(row0 + patch.shape[0], self.height), min(col0 + patch.shape[1], self.width)
        if r0 < r1 and c0 < c1:
            image[r0:r1, c0:c1] = patch[r0 - row0 : r1 - row0, c0 - col0 : c1 - col0]
