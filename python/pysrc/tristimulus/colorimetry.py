"""colorimetry, under colour-science's names (re-exported by ``tristimulus``):
spectrum → XYZ, Planck's law, the CIE D series, photometry."""

from ._tristimulus import (  # noqa: F401
    RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs,
    SpectralShape,
    luminous_efficacy,
    luminous_efficiency,
    luminous_flux,
    msds_to_XYZ,
    planck_law,
    sd_blackbody,
    sd_CIE_illuminant_D_series,
    sd_to_XYZ,
    wavelength_to_XYZ,
)

__all__ = [
    "RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs",
    "SpectralShape",
    "luminous_efficacy",
    "luminous_efficiency",
    "luminous_flux",
    "msds_to_XYZ",
    "planck_law",
    "sd_blackbody",
    "sd_CIE_illuminant_D_series",
    "sd_to_XYZ",
    "wavelength_to_XYZ",
]
