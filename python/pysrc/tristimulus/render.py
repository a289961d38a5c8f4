"""tristimulus.render: render a Mitsuba 3 XML scene with the library's spectral
path tracer to a numpy array of RGB, XYZ or spectral bins."""

from ._tristimulus.render import MAX_SPP, render  # noqa: F401

__all__ = ["MAX_SPP", "render"]
