"""tristimulus.recovery: what colour-science lacks, under the library's Rust names."""

from ._tristimulus.recovery import *  # noqa: F401,F403
