"""Dominant and complementary wavelength and purity, under colour-science's
names (re-exported by ``tristimulus``). CIE 015:2018 §9.1–9.2."""

from ._tristimulus import (  # noqa: F401
    colorimetric_purity,
    complementary_wavelength,
    dominant_wavelength,
    excitation_purity,
)

__all__ = ["colorimetric_purity", "complementary_wavelength", "dominant_wavelength",
           "excitation_purity"]
