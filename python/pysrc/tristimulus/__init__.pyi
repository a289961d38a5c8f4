from . import brdf as brdf
from . import chromaticity as chromaticity
from . import colorimetry as colorimetry
from . import dominant as dominant
from . import models as models
from . import radiometry as radiometry
from . import recovery as recovery
from . import render as render
from . import spectrum as spectrum
from . import temperature as temperature
from ._tristimulus import MultiSpectrum as MultiSpectrum
from ._tristimulus import Spectrum as Spectrum
from .colorimetry import *
from .dominant import *
from .models import *
from .temperature import *

__version__: str
