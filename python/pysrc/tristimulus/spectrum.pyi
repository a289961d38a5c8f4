"""Stubs of tristimulus.spectrum."""
