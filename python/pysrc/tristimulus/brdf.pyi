"""Stubs of tristimulus.brdf."""
