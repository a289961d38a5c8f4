"""tristimulus: colorimetry and radiometry numerics in Rust, under colour-science's names.

``import tristimulus as colour_fast`` is a drop-in for the colour-science
functions it has (``sd_to_XYZ``, ``XYZ_to_Lab``, ``delta_E``,
``uv_to_CCT``…): the same positional arguments, keyword names, defaults and
scales, on numpy arrays of any shape ``(..., 3)``. What colour-science lacks
lives in submodules under the library's names: ``tristimulus.chromaticity``,
``tristimulus.radiometry``, ``tristimulus.brdf``, ``tristimulus.recovery``,
``tristimulus.render``.
"""

from ._tristimulus import MultiSpectrum, Spectrum, __version__
from .colorimetry import *  # noqa: F401,F403
from .dominant import *  # noqa: F401,F403
from .models import *  # noqa: F401,F403
from .temperature import *  # noqa: F401,F403
from . import (  # noqa: F401
    brdf, chromaticity, colorimetry, dominant, models, radiometry, recovery, render, spectrum,
    temperature,
)
from .colorimetry import __all__ as _colorimetry_all
from .dominant import __all__ as _dominant_all
from .models import __all__ as _models_all
from .temperature import __all__ as _temperature_all

__all__ = ["MultiSpectrum", "Spectrum", "__version__", *_colorimetry_all, *_dominant_all, *_models_all,
           *_temperature_all]
