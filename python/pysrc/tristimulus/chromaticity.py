"""tristimulus.chromaticity: what colour-science lacks, under the library's Rust names."""

from ._tristimulus.chromaticity import *  # noqa: F401,F403
