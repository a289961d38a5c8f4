"""tristimulus.recovery: Jakob & Hanika's (2019) sigmoid-polynomial spectral
recovery under the library's Rust names (``Fitter``, ``SigmoidPolynomial``)."""

from ._tristimulus.recovery import DELTA_E_TOLERANCE, Fitter, SigmoidPolynomial  # noqa: F401

__all__ = ["DELTA_E_TOLERANCE", "Fitter", "SigmoidPolynomial"]
