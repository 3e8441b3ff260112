"""The slender-body drag estimate against closed forms, and its MuJoCo coefficients against MuJoCo's own force."""

import math

import mujoco
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from bioswim.robots.slender_body_drag import (
    axial_drag_parts,
    ellipsoid_surface_area,
    hoerner_form_factor,
    laminar_skin_friction,
    mujoco_axial_coefficients,
)

WATER_NU = 1.0e-6  # m²/s


def test_blasius_friction_at_a_known_reynolds_number():
    assert laminar_skin_friction(1.0e4) == pytest.approx(0.01328)
    assert laminar_skin_friction(math.inf) == 0.0  # an inviscid fluid has no skin friction
    with pytest.raises(ValueError, match="Reynolds"):
        laminar_skin_friction(0.0)


def prolate_spheroid_area(a: float, b: float) -> float:
    """The exact area of a prolate spheroid of semi-axes a > b = c."""
    e = math.sqrt(1.0 - (b / a) ** 2)
    return 2.0 * math.pi * b**2 * (1.0 + a / (b * e) * math.asin(e))


@pytest.mark.parametrize("a, b", [(1.0, 1.0), (2.0, 1.0), (8.0, 1.0), (0.08, 0.02)])
def test_thomsen_area_is_within_its_stated_error_of_the_exact_one(a, b):
    exact = 4.0 * math.pi * a**2 if a == b else prolate_spheroid_area(a, b)
    assert ellipsoid_surface_area((a, b, b)) == pytest.approx(exact, rel=0.011)


def test_a_thin_plate_has_twice_its_face_as_wetted_area():
    assert ellipsoid_surface_area((1.0, 1e-6, 2.0)) == pytest.approx(2.0 * math.pi * 1.0 * 2.0, rel=0.011)


def test_form_factor_vanishes_for_a_thin_body_and_grows_with_thickness():
    assert hoerner_form_factor(0.0) == 1.0
    ratios = np.linspace(0.0, 0.5, 11)
    assert np.all(np.diff([hoerner_form_factor(r) for r in ratios]) > 0)


def test_friction_falls_as_the_root_of_speed_and_form_is_its_factor():
    semi_axes = (0.08, 0.01, 0.04)
    slow, slow_form = axial_drag_parts(semi_axes, 0.06, WATER_NU)
    fast, _ = axial_drag_parts(semi_axes, 0.24, WATER_NU)
    assert fast == pytest.approx(slow / 2.0)  # C_f ∝ Re^-1/2, so drag / ρv² halves at four times the speed
    assert slow_form / slow == pytest.approx(hoerner_form_factor(2.0 * math.sqrt(0.01 * 0.04) / 0.16) - 1.0)
    assert axial_drag_parts(semi_axes, 0.06, 0.0) == (0.0, 0.0)


def single_ellipsoid(semi_axes, coefficients) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """One ellipsoid on a slide joint along its first axis, in still inviscid water of MuJoCo's ellipsoid model."""
    spec = mujoco.MjSpec()
    spec.option.density = 1000.0
    body = spec.worldbody.add_body()
    body.add_joint(type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_ELLIPSOID, size=list(semi_axes))
    geom.fluid_ellipsoid = 1.0
    geom.fluid_coefs = [*coefficients, 1.5, 1.0, 1.0]
    model = spec.compile()
    return model, mujoco.MjData(model)


@given(
    r1=st.floats(0.02, 0.5), r2_fraction=st.floats(0.02, 0.9), r3_fraction=st.floats(0.02, 2.0),
    speed=st.floats(0.01, 1.0),
)  # fmt: skip
def test_mujoco_gives_the_estimated_drag_with_these_coefficients(r1, r2_fraction, r3_fraction, speed):
    semi_axes = (r1, r1 * r2_fraction, r1 * r3_fraction)  # r₂ < r₁: slender along its first axis
    model, data = single_ellipsoid(semi_axes, mujoco_axial_coefficients(semi_axes, speed, WATER_NU))
    data.qvel[0] = speed
    mujoco.mj_forward(model, data)
    expected = 1000.0 * sum(axial_drag_parts(semi_axes, speed, WATER_NU)) * speed**2
    assert -data.qfrc_fluid[0] == pytest.approx(expected, rel=1e-6)


def test_an_ellipsoid_broadside_to_its_motion_is_refused():
    with pytest.raises(ValueError, match="not slender"):
        mujoco_axial_coefficients((0.01, 0.04, 0.04), 0.1, WATER_NU)
