"""Stubs of tristimulus.render."""
