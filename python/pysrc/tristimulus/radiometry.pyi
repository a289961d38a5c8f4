"""Stubs of tristimulus.radiometry."""
