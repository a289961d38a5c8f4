"""Stubs of tristimulus.chromaticity."""
