"""temperature, under colour-science's names (re-exported by ``tristimulus``)."""

__all__ = []
