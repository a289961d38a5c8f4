"""tristimulus.render: what colour-science lacks, under the library's Rust names."""

from ._tristimulus.render import *  # noqa: F401,F403
