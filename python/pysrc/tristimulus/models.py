"""models, under colour-science's names (re-exported by ``tristimulus``)."""

from ._tristimulus import (  # noqa: F401
    XYZ_to_Lab,)

__all__ = ["XYZ_to_Lab"]
