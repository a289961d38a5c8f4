"""Correlated colour temperature, under colour-science's names (re-exported
by ``tristimulus``): ``uv_to_CCT``, ``CCT_to_uv``, ``xy_to_CCT``,
``CCT_to_xy``."""

from ._tristimulus import CCT_to_uv, CCT_to_xy, uv_to_CCT, xy_to_CCT  # noqa: F401

__all__ = ["CCT_to_uv", "CCT_to_xy", "uv_to_CCT", "xy_to_CCT"]
