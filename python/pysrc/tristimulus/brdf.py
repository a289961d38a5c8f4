"""tristimulus.brdf: what colour-science lacks, under the library's Rust names."""

from ._tristimulus.brdf import *  # noqa: F401,F403
