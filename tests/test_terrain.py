"""Height-field terrains (seed 002): seeded smooth bumps whose roughness scales, written into MuJoCo's hfield."""

import mujoco
import numpy as np
import pytest

from bioswim.robots import terrain
from bioswim.robots.terrain import fill_hfield, height_at, rugged_heights, window_relief

ROWS, COLS, CELL = 41, 61, 0.05
WINDOW = (9, 10)  # a relief window of 0.4 × 0.45 m, about the hexapod's footprint

WORLD = """
<mujoco>
  <asset><hfield name="t" nrow="{rows}" ncol="{cols}" size="{rx} {ry} {elevation} 0.1"/></asset>
  <worldbody>
    <geom name="ground" type="hfield" hfield="t"/>
    <body name="ball" pos="0 0 2"><freejoint/><geom name="ball" type="sphere" size="0.02"/></body>
  </worldbody>
</mujoco>
"""


def world(elevation: float = 1.0) -> mujoco.MjModel:
    """A ROWS × COLS hfield of CELL spacing with a free ball; compiled with the given elevation."""
    xml = WORLD.format(rows=ROWS, cols=COLS, rx=(COLS - 1) * CELL / 2, ry=(ROWS - 1) * CELL / 2, elevation=elevation)
    return mujoco.MjModel.from_xml_string(xml)


def heights(relief: float = 0.1, seed: int = 3) -> np.ndarray:
    """The test's terrain (m)."""
    return rugged_heights(ROWS, COLS, relief, seed, bump_size_m=0.1, cell_m=CELL, window=WINDOW)


def test_terrain_is_seeded():
    np.testing.assert_array_equal(heights(seed=3), heights(seed=3))
    assert np.abs(heights(seed=3) - heights(seed=4)).max() > 0.01


def test_relief_scales_the_terrain_and_zero_is_flat():
    for relief in (0.05, 0.1, 0.15):
        h = heights(relief)
        assert h.min() == pytest.approx(0.0, abs=1e-12)
        assert np.median(window_relief(h, WINDOW)) == pytest.approx(relief, rel=1e-9)
    np.testing.assert_allclose(heights(0.15), 3 * heights(0.05), atol=1e-12)
    np.testing.assert_array_equal(heights(0.0), np.zeros((ROWS, COLS)))


def test_window_relief_is_the_local_peak_to_peak():
    h = np.zeros((ROWS, COLS))
    h[20, 30] = 0.2  # one spike: every window that holds it has relief 0.2, the others 0
    relief = window_relief(h, (5, 7))
    assert relief[20, 30] == relief[18, 27] == relief[22, 33] == 0.2
    assert relief[17, 30] == relief[20, 26] == 0.0


def test_equalization_evens_the_relief_across_the_field(monkeypatch):
    """Every window meets about the same relief: equalized, the window reliefs spread half as wide as bare bumps'."""

    def spread() -> float:
        ratio = np.concatenate([window_relief(heights(0.1, seed), WINDOW).ravel() for seed in range(6)]) / 0.1
        low, high = np.percentile(ratio, [5, 95])
        return high - low

    equalized = spread()
    monkeypatch.setattr(terrain, "EQUALIZE_PASSES", 0)
    assert equalized < 0.5 * spread()


def test_bumps_are_smooth():
    h = heights(0.1)
    step = max(np.abs(np.diff(h, axis=0)).max(), np.abs(np.diff(h, axis=1)).max())
    assert step < 0.5 * np.median(window_relief(h, WINDOW))  # no spikes


def ground_height(model: mujoco.MjModel, data: mujoco.MjData, x: float, y: float) -> float:
    """The ground's height at (x, y) found by a ray cast down from above onto the hfield geom (m)."""
    geomid = np.array([-1], dtype=np.int32)
    mask = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)  # the ground is in group 0, the ball too: exclude its body
    distance = mujoco.mj_ray(model, data, np.array([x, y, 5.0]), np.array([0.0, 0.0, -1.0]), mask, 1, 1, geomid)
    assert geomid[0] == model.geom("ground").id
    return 5.0 - distance


def test_mujoco_ground_matches_the_array_rows_bottom_to_top():
    model = world()
    data = mujoco.MjData(model)
    h = heights(0.1)
    fill_hfield(model, 0, h)
    mujoco.mj_forward(model, data)
    assert model.hfield_size[0][2] == pytest.approx(h.max())
    rx, ry = model.hfield_size[0][:2]
    rng = np.random.default_rng(0)
    for r, c in [
        (0, 0),
        (0, COLS - 1),
        (ROWS - 1, 0),
        (5, 17),
        *zip(rng.integers(1, ROWS - 1, 8), rng.integers(1, COLS - 1, 8), strict=True),
    ]:
        x, y = -rx + 2 * rx * c / (COLS - 1), -ry + 2 * ry * r / (ROWS - 1)
        assert ground_height(model, data, x, y) == pytest.approx(h[r, c], abs=1e-6)
        assert height_at(model, 0, h, x, y) == pytest.approx(h[r, c], abs=1e-12)
    # between vertices MuJoCo's triangles and the bilinear estimate agree to within the cell's variation
    for x, y in rng.uniform([-rx, -ry], [rx, ry], (10, 2)):
        assert ground_height(model, data, x, y) == pytest.approx(height_at(model, 0, h, x, y), abs=0.01)


def test_flat_fill_is_the_zero_plane():
    model = world()
    data = mujoco.MjData(model)
    fill_hfield(model, 0, np.zeros((ROWS, COLS)))
    mujoco.mj_forward(model, data)
    assert ground_height(model, data, 0.3, -0.2) == pytest.approx(0.0, abs=1e-5)


def test_a_field_taller_than_compiled_still_collides():
    model = world(elevation=0.01)
    data = mujoco.MjData(model)
    h = heights(0.5)
    fill_hfield(model, 0, h)
    r, c = np.unravel_index(np.argmax(h), h.shape)
    rx, ry = model.hfield_size[0][:2]
    data.qpos[:3] = [-rx + 2 * rx * c / (COLS - 1), -ry + 2 * ry * r / (ROWS - 1), h.max() + 0.015]  # ball sunk 5 mm
    mujoco.mj_forward(model, data)
    assert data.ncon > 0


def test_bad_heights_are_refused():
    model = world()
    with pytest.raises(ValueError, match="shape"):
        fill_hfield(model, 0, np.zeros((3, 3)))
    with pytest.raises(ValueError, match="≥ 0"):
        fill_hfield(model, 0, -np.ones((ROWS, COLS)))
