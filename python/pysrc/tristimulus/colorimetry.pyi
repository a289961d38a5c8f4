from typing import Any, Literal, overload

from ._tristimulus import SpectralShape as SpectralShape
from ._tristimulus import ShapeLike, Spectrum
from ._types import ArrayLike, MultiSpectrumLike, NDArrayFloat, SpectrumLike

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

_Method = Literal["ASTM E308", "Integration", "Gauss-Legendre", "astm2015"] | str

def sd_to_XYZ(sd: SpectrumLike | MultiSpectrumLike | ArrayLike, cmfs: MultiSpectrumLike | None = None,
              illuminant: SpectrumLike | None = None, k: float | None = None,
              method: _Method = "ASTM E308", **kwargs: Any) -> NDArrayFloat: ...
def msds_to_XYZ(msds: MultiSpectrumLike | ArrayLike, cmfs: MultiSpectrumLike | None = None,
                illuminant: SpectrumLike | None = None, k: float | None = None,
                method: _Method = "ASTM E308", **kwargs: Any) -> NDArrayFloat: ...
def wavelength_to_XYZ(wavelength: ArrayLike, cmfs: MultiSpectrumLike | None = None) -> NDArrayFloat: ...
@overload
def planck_law(wavelength: float, temperature: float, c1: float = ..., c2: float = ...,
               n: float = ...) -> float: ...
@overload
def planck_law(wavelength: ArrayLike, temperature: ArrayLike, c1: float = ..., c2: float = ...,
               n: float = ...) -> NDArrayFloat | float: ...
def sd_blackbody(temperature: float, shape: ShapeLike | None = None, c1: float = ...,
                 c2: float = ..., n: float = ...) -> Spectrum: ...
def sd_CIE_illuminant_D_series(xy: ArrayLike, M1_M2_rounding: bool = True,
                               shape: ShapeLike | None = None) -> Spectrum: ...
def luminous_flux(sd: SpectrumLike, lef: SpectrumLike | None = None, K_m: float = 683.0) -> float: ...
def luminous_efficiency(sd: SpectrumLike, lef: SpectrumLike | None = None) -> float: ...
def luminous_efficacy(sd: SpectrumLike, lef: SpectrumLike | None = None) -> float: ...
def RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs(wavelength: ArrayLike) -> NDArrayFloat: ...
