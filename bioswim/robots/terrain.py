"""Height-field terrains for the land robots (seed 002): smooth random bumps, written into MuJoCo's `hfield`.

**MuJoCo's height field.** `hfield_data` holds `nrow × ncol` values in [0, 1], row-major, *row 0 at the
bottom*: vertex (r, c) lies at x = −size[0] + 2·size[0]·c/(ncol − 1), y = −size[1] + 2·size[1]·r/(nrow − 1) in
the geom's frame, at height z = size[2]·value; a solid base of depth size[3] lies under z = 0. So an array
indexed `heights[row, col]` with rows along +y and columns along +x is written as is, and its elevation in metres
is set through `hfield_size[id][2]`. A renderer that already uploaded the field needs `mjr_uploadHField` again.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from scipy import ndimage

MIN_ELEVATION_M = 1e-6  # MuJoCo's elevation scale must stay positive; a flat field gets this (its data all 0)
EQUALIZE_PASSES = 10  # contrast equalization passes; chosen: more narrow the spread a little, steepen the flanks


def rugged_heights(
    rows: int, cols: int, relief_m: float, seed: int, bump_size_m: float, cell_m: float, window: tuple[int, int]
) -> np.ndarray:
    """Smooth random bumps (rows along +y, cols along +x) whose relief within any `window` is `relief_m` (m).

    White noise from `seed` low-pass filtered by a Gaussian of standard deviation `bump_size_m` (periodic, by FFT),
    then its contrast equalized: divided, `EQUALIZE_PASSES` times, by the local relief (`window_relief`) averaged
    over a window, so that a hilly stretch and a gentle one become alike; then scaled so that the median
    relief within a window (rows × cols vertices, the robot's footprint) is `relief_m`; lowest point 0. All zeros
    (flat) when the relief is 0. Deterministic per seed.
    """
    if rows < 2 or cols < 2:
        raise ValueError(f"a height field needs at least 2 × 2 vertices, got {rows} × {cols}")
    if relief_m < 0 or bump_size_m <= 0 or cell_m <= 0:
        raise ValueError(f"relief {relief_m} m must be ≥ 0, bump size {bump_size_m} m and cell {cell_m} m > 0")
    if min(window) < 2:
        raise ValueError(f"a relief window needs at least 2 × 2 vertices, got {window}")
    if relief_m == 0:
        return np.zeros((rows, cols))
    noise = np.random.default_rng(seed).standard_normal((rows, cols))
    fy = np.fft.fftfreq(rows, d=cell_m)[:, None]  # cycles per metre
    fx = np.fft.rfftfreq(cols, d=cell_m)[None, :]
    gain = np.exp(-2.0 * math.pi**2 * bump_size_m**2 * (fx**2 + fy**2))  # a Gaussian kernel's transfer function
    smooth = np.fft.irfft2(np.fft.rfft2(noise) * gain, s=(rows, cols))
    smooth /= smooth.std()
    for _ in range(EQUALIZE_PASSES):
        smooth /= ndimage.uniform_filter(window_relief(smooth, window), size=window, mode="wrap")
    smooth *= relief_m / float(np.median(window_relief(smooth, window)))
    return smooth - smooth.min()


def window_relief(heights_m: np.ndarray, window: tuple[int, int]) -> np.ndarray:
    """Peak-to-peak height within the window (rows × cols vertices) centred on each vertex; periodic edges (m)."""
    size = tuple(int(n) for n in window)
    return ndimage.maximum_filter(heights_m, size=size, mode="wrap") - ndimage.minimum_filter(
        heights_m, size=size, mode="wrap"
    )


def fill_hfield(model: mujoco.MjModel, hfield_id: int, heights_m: np.ndarray) -> None:
    """Write heights (nrow × ncol, row 0 at −y, ≥ 0, m) into the hfield: normalized data and elevation size.

    Also widens the bounding boxes of the geoms that use this hfield to the new elevation, so that the broad phase
    still finds contacts on a field taller than the one compiled.
    """
    nrow, ncol = int(model.hfield_nrow[hfield_id]), int(model.hfield_ncol[hfield_id])
    heights = np.asarray(heights_m, dtype=float)
    if heights.shape != (nrow, ncol):
        raise ValueError(f"heights have shape {heights.shape}, the hfield is {nrow} × {ncol}")
    if not np.all(np.isfinite(heights)) or heights.min() < 0:
        raise ValueError("heights must be finite and ≥ 0 (m above the hfield geom's origin)")
    elevation = max(float(heights.max()), MIN_ELEVATION_M)
    start = int(model.hfield_adr[hfield_id])
    model.hfield_data[start : start + nrow * ncol] = (heights / elevation).ravel()
    size = model.hfield_size[hfield_id]
    size[2] = elevation
    base = float(size[3])
    for geom in np.flatnonzero((model.geom_type == mujoco.mjtGeom.mjGEOM_HFIELD) & (model.geom_dataid == hfield_id)):
        model.geom_aabb[geom, 2] = (elevation - base) / 2
        model.geom_aabb[geom, 5] = (elevation + base) / 2
        model.geom_rbound[geom] = math.sqrt(size[0] ** 2 + size[1] ** 2 + max(elevation, base) ** 2)


def height_at(model: mujoco.MjModel, hfield_id: int, heights_m: np.ndarray, x: float, y: float) -> float:
    """Bilinear height of the array at (x, y) in the hfield geom's frame (m); MuJoCo's triangles agree at vertices."""
    nrow, ncol = heights_m.shape
    rx, ry = model.hfield_size[hfield_id][:2]
    c = np.clip((x + rx) / (2 * rx) * (ncol - 1), 0, ncol - 1)
    r = np.clip((y + ry) / (2 * ry) * (nrow - 1), 0, nrow - 1)
    c0, r0 = min(int(c), ncol - 2), min(int(r), nrow - 2)
    fc, fr = c - c0, r - r0
    patch = heights_m[r0 : r0 + 2, c0 : c0 + 2]
    return float(
        patch[0, 0] * (1 - fr) * (1 - fc)
        + patch[0, 1] * (1 - fr) * fc
        + patch[1, 0] * fr * (1 - fc)
        + patch[1, 1] * fr * fc
    )
