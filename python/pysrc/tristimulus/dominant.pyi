from typing import Optional, Union

from ._types import ArrayLike, MultiSpectrumLike, NDArrayFloat

__all__ = ["colorimetric_purity", "complementary_wavelength", "dominant_wavelength",
           "excitation_purity"]

def dominant_wavelength(
    xy: ArrayLike,
    xy_n: ArrayLike,
    cmfs: Optional[MultiSpectrumLike] = ...,
    inverse: bool = ...,
) -> tuple[Union[NDArrayFloat, float], NDArrayFloat, NDArrayFloat]: ...
def complementary_wavelength(
    xy: ArrayLike,
    xy_n: ArrayLike,
    cmfs: Optional[MultiSpectrumLike] = ...,
) -> tuple[Union[NDArrayFloat, float], NDArrayFloat, NDArrayFloat]: ...
def excitation_purity(
    xy: ArrayLike, xy_n: ArrayLike, cmfs: Optional[MultiSpectrumLike] = ...
) -> Union[NDArrayFloat, float]: ...
def colorimetric_purity(
    xy: ArrayLike, xy_n: ArrayLike, cmfs: Optional[MultiSpectrumLike] = ...
) -> Union[NDArrayFloat, float]: ...
