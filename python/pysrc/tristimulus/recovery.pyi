"""Stubs of tristimulus.recovery."""
