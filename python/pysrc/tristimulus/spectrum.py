"""tristimulus.spectrum: spectral tools colour-science lacks (datasets, CSV, quadrature, wavelength densities), under the library's Rust names."""

from ._tristimulus.spectrum import *  # noqa: F401,F403
