"""tristimulus.radiometry: what colour-science lacks, under the library's Rust names."""

from ._tristimulus.radiometry import *  # noqa: F401,F403
