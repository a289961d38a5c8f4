"""tristimulus.brdf: BRDF models, Fresnel terms, microfacet terms and samplers, and
their hemisphere integrals, under the library's Rust names (colour-science has
none of these)."""

from ._tristimulus.brdf import (  # noqa: F401
    ALPHA_MAX,
    ALPHA_MIN,
    DEFAULT_BUDGET,
    MIN_TOLERANCE,
    AshikhminShirley,
    BlinnPhong,
    Fresnel,
    Lambert,
    LocalModel,
    Microfacet,
    Mixture,
    OrenNayar,
    Phong,
    erf_inv,
    fresnel_conductor,
    fresnel_dielectric,
    fresnel_schlick,
    hemisphere_integral,
)

__all__ = [
    "ALPHA_MAX", "ALPHA_MIN", "DEFAULT_BUDGET", "MIN_TOLERANCE", "AshikhminShirley", "BlinnPhong",
    "Fresnel", "Lambert", "LocalModel", "Microfacet", "Mixture", "OrenNayar", "Phong", "erf_inv",
    "fresnel_conductor", "fresnel_dielectric", "fresnel_schlick", "hemisphere_integral",
]
