"""Types shared by the stubs."""

from typing import Any, Protocol, Sequence, Union

import numpy as np
import numpy.typing as npt

#: An array argument: a numpy array (float64, float32 or any numeric dtype),
#: a (nested) list or tuple of numbers, or a number.
ArrayLike = npt.ArrayLike
#: What the functions return: float64 arrays.
NDArrayFloat = npt.NDArray[np.float64]

class SpectralDistributionLike(Protocol):
    """colour's SpectralDistribution, or anything with wavelengths and values."""

    @property
    def wavelengths(self) -> Any: ...
    @property
    def values(self) -> Any: ...

#: A spectrum argument: Spectrum, colour's SpectralDistribution, a
#: (wavelengths, values) pair or a dataset name.
SpectrumLike = Union["Spectrum", SpectralDistributionLike, tuple[ArrayLike, ArrayLike], str]
#: Several spectra: MultiSpectrum, colour's MultiSpectralDistributions, a
#: (wavelengths, values) pair with values (n_wavelengths, n), or a dataset name.
MultiSpectrumLike = Union["MultiSpectrum", SpectralDistributionLike, tuple[ArrayLike, ArrayLike], str]

from ._tristimulus import MultiSpectrum, Spectrum  # noqa: E402
