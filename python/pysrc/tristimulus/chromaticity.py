"""tristimulus.chromaticity: what colour-science lacks, under the library's
Rust names: gamut polygons (area, containment, coverage, clipping), the
spectral locus, clipping a chromaticity to a gamut."""

from ._tristimulus.chromaticity import (  # noqa: F401
    BOUNDARY,
    INSIDE,
    OUTSIDE,
    Polygon,
    SpectralLocus,
    clip_to_gamut,
)

__all__ = ["BOUNDARY", "INSIDE", "OUTSIDE", "Polygon", "SpectralLocus", "clip_to_gamut"]
