"""A streamlined ellipsoid's drag in water, estimated as a slender body's, turned into MuJoCo's fluid coefficients.

A streamlined body moving along its long axis feels mostly skin friction: a laminar boundary layer's shear over
its wetted area, ½ ρ C_f S v² with Blasius's C_f = 1.328 / √Re, plus a pressure (form) drag that grows with its
thickness, Hoerner's form factor. MuJoCo's ellipsoid fluid model writes the drag of an ellipsoid moving along
its first axis as ρ [C_blunt A_proj + C_slender (A_max − A_proj)] v², with A_proj = π r₂ r₃ the area it
presents to the flow and A_max = π times its largest product of two semi-axes. So the estimate gives the
coefficients directly: friction on the slender term, form drag on the blunt one.
"""

from __future__ import annotations

import math

BLASIUS_FRICTION = 1.328  # physics: C_f √Re of a laminar flat-plate boundary layer (Blasius)
THOMSEN_EXPONENT = 1.6075  # physics: Knud Thomsen's ellipsoid-area formula, within 1.1% of the exact area


def laminar_skin_friction(reynolds: float) -> float:
    """Blasius's mean skin-friction coefficient C_f of a laminar flat plate at its length's Reynolds number."""
    if not reynolds > 0:
        raise ValueError(f"the Reynolds number must be positive, got {reynolds!r}")
    return BLASIUS_FRICTION / math.sqrt(reynolds)


def ellipsoid_surface_area(semi_axes: tuple[float, float, float]) -> float:
    """An ellipsoid's surface area (m²) from its semi-axes (m), by Knud Thomsen's approximation."""
    a, b, c = (r**THOMSEN_EXPONENT for r in semi_axes)
    return 4.0 * math.pi * ((a * b + a * c + b * c) / 3.0) ** (1.0 / THOMSEN_EXPONENT)


def hoerner_form_factor(diameter_over_length: float) -> float:
    """Total over friction drag of a streamlined body of the given thickness ratio (Hoerner, bodies of revolution)."""
    return 1.0 + 1.5 * diameter_over_length**1.5 + 7.0 * diameter_over_length**3


def axial_drag_parts(
    semi_axes: tuple[float, float, float], speed: float, kinematic_viscosity: float
) -> tuple[float, float]:
    """The slender-body estimate of an ellipsoid's drag along its first axis over ρ v² (m²): (friction, form drag).

    Friction is ½ C_f S with the Reynolds number on the length 2 r₁ at the given speed through the water; form
    drag is friction times Hoerner's factor less one, the thickness being the diameter of the circle of the
    frontal area, 2 √(r₂ r₃).
    """
    length = 2.0 * semi_axes[0]
    reynolds = speed * length / kinematic_viscosity if kinematic_viscosity > 0 else math.inf  # inviscid: no friction
    friction = 0.5 * laminar_skin_friction(reynolds) * ellipsoid_surface_area(semi_axes)
    thickness = 2.0 * math.sqrt(semi_axes[1] * semi_axes[2])
    return friction, friction * (hoerner_form_factor(thickness / length) - 1.0)


def mujoco_axial_coefficients(
    semi_axes: tuple[float, float, float], speed: float, kinematic_viscosity: float
) -> tuple[float, float]:
    """MuJoCo's (C_blunt, C_slender) that give an ellipsoid moving along its first axis the slender-body drag."""
    r1, r2, r3 = semi_axes
    frontal = math.pi * r2 * r3
    largest = math.pi * max(r1 * r2, r2 * r3, r1 * r3)
    if not largest > frontal:
        raise ValueError(f"an ellipsoid of semi-axes {semi_axes} is not slender along its first axis")
    friction, form = axial_drag_parts(semi_axes, speed, kinematic_viscosity)
    return form / frontal, friction / (largest - frontal)
