"""tristimulus.radiometry: what colour-science lacks, under the library's
Rust names: solid angles, closed-form irradiances, monochromatic and
spectral photometric values, hemisphere directions and integrals. Plain
floats and float64 arrays in SI units (each docstring names them)."""

from ._tristimulus.radiometry import (  # noqa: F401
    cone,
    cosine_weighted,
    direction,
    disk_irradiance,
    gauss_legendre_product,
    halton,
    importance_sampled,
    lambertian_exitance,
    monochromatic,
    point_source_illuminance,
    point_source_irradiance,
    polygon,
    rectangle,
    sample_cosine,
    sample_uniform_sphere,
    spectral_luminous,
    spectral_luminous_efficacy,
    spectral_total,
    sphere_irradiance,
    stratified,
    triangle,
)

__all__ = [
    "cone", "cosine_weighted", "direction", "disk_irradiance", "gauss_legendre_product", "halton",
    "importance_sampled", "lambertian_exitance", "monochromatic", "point_source_illuminance",
    "point_source_irradiance", "polygon", "rectangle", "sample_cosine", "sample_uniform_sphere",
    "spectral_luminous", "spectral_luminous_efficacy", "spectral_total", "sphere_irradiance",
    "stratified", "triangle",
]
