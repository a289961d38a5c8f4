"""The harness's rows: what one row compares, and how it cannot pass
without comparing.

A row is one function (or family) checked against one reference. Each case
calls the ``tristimulus`` package (``call``, a function of no arguments) and
compares its answer with the reference's, value for value:

- References must be finite. Where the reference leaves NaN on purpose
  (colour-science's union-domain arithmetic through its NaNs, say), the case
  passes ``mask`` (True where a value is compared) and the row counts what
  it compared; an unmasked NaN in a reference fails the case, as does a case
  or a row that compares no value at all.
- An expected error names what it must say: ``error=`` is a substring of the
  ``ValueError`` message (case-insensitive); any other exception, or a
  message without it, fails.
- Which package functions a row reached is measured, not declared: each
  ``call`` runs under ``sys.setprofile`` and every C function of the
  package it enters is recorded on the row (see ``coverage_map.py`` for the
  map from package functions to library items).
- ``kind`` says what the reference is: ``"colour-science"``;
  ``"independent"`` (closed forms, scipy quadrature, exact arithmetic,
  published tables, Python's colorsys); or ``"self-consistency"`` (the
  library itself, or the identity: round trips, inverses). The table prints
  the kinds apart.
- A tolerance at or above ``LOOSE`` must say what bounds it (``bound=``).
"""

from __future__ import annotations

import sys

import numpy as np

#: Reference values at least this fraction of their case's largest enter the
#: elementwise relative error (see harness.py's module docs).
SIGNIFICANT = 1e-3
#: Tolerances from here up are loose for f64 work and must state their bound.
LOOSE = 1e-6

KINDS = ("colour-science", "independent", "self-consistency")
PACKAGE = "tristimulus"
EXTENSION = "tristimulus._tristimulus"


def flat(value) -> np.ndarray:
    """A reference or an answer as one flat float array (dicts by sorted key)."""
    if isinstance(value, dict):
        parts = [flat(value[k]) for k in sorted(value)]
        return np.concatenate(parts) if parts else np.array([])
    if isinstance(value, (list, tuple)) and value and any(
            isinstance(v, (dict, list, tuple, np.ndarray)) for v in value) and not _rectangular(value):
        parts = [flat(v) for v in value]
        return np.concatenate(parts) if parts else np.array([])
    return np.ravel(np.asarray(value, dtype=float))


def _rectangular(value) -> bool:
    try:
        np.asarray(value, dtype=float)
        return True
    except (ValueError, TypeError):
        return False


def _called_name(arg) -> str | None:
    """The package-qualified name of a C function about to be called, or None
    when it is not the package's."""
    module = getattr(arg, "__module__", None)
    owner = getattr(arg, "__self__", None)
    if module is None and owner is not None:
        # A classmethod is bound to its class: the class's module.
        module = owner.__module__ if isinstance(owner, type) else type(owner).__module__
    if not module or not (module == PACKAGE or module.startswith(PACKAGE + ".")):
        return None
    qualname = getattr(arg, "__qualname__", None) or getattr(arg, "__name__", "?")
    if owner is not None and not isinstance(owner, type(sys)) and "." not in qualname:
        qualname = f"{type(owner).__name__}.{qualname}"
    # Relative to the extension: "XYZ_to_Lab", "Spectrum.align",
    # "chromaticity.gamut_area".
    sub = module[len(EXTENSION):].lstrip(".") if module.startswith(EXTENSION) else ""
    return f"{sub}.{qualname}" if sub else qualname


class Row:
    """One function's cases against one reference."""

    def __init__(self, name, reference, tolerance, note="", *, kind="colour-science", bound=None,
                 scaled_only=False):
        if kind not in KINDS:
            raise ValueError(f"row {name!r}: kind must be one of {KINDS}")
        self.name = name
        self.reference = reference
        self.tolerance = tolerance
        self.note = note
        self.kind = kind
        self.bound = bound
        #: Verdict on max err/scale only (values near zero have no meaningful
        #: relative error, e.g. Gauss–Legendre nodes).
        self.scaled_only = scaled_only
        self.cases = 0
        self.compared = 0  # values compared
        self.errors_checked = 0  # expected errors whose message was checked
        self.max_abs = 0.0
        self.max_rel = 0.0
        self.max_scaled = 0.0
        self.failures = []
        self.calls = set()  # package functions reached, measured

    # -- running -----------------------------------------------------------
    def run(self, call):
        """``call()`` with every package C function it enters recorded."""
        calls = self.calls

        def profile(frame, event, arg):
            if event == "c_call":
                name = _called_name(arg)
                if name is not None:
                    calls.add(name)

        previous = sys.getprofile()
        sys.setprofile(profile)
        try:
            return call()
        finally:
            sys.setprofile(previous)

    def case(self, call, expected, extract=None, *, mask=None, error=None, label=None):
        """Call the package and compare ``extract(answer)`` (default: the
        answer) with ``expected``; ``expected`` None means the call must raise
        ``ValueError`` containing ``error``."""
        self.cases += 1
        label = label or f"case {self.cases}"
        if expected is None:
            if not error:
                self.failures.append(f"{label}: an expected error must name what it says (error=)")
                return
            try:
                self.run(call)
            except ValueError as e:
                if error.lower() not in str(e).lower():
                    self.failures.append(f"{label}: error {str(e)!r} does not say {error!r}")
                else:
                    self.errors_checked += 1
                return
            except Exception as e:  # noqa: BLE001 - any other kind is a failure
                self.failures.append(f"{label}: {type(e).__name__} {e}, expected ValueError")
                return
            self.failures.append(f"{label}: expected an error saying {error!r}, got a value")
            return
        try:
            answer = self.run(call)
        except Exception as e:  # noqa: BLE001
            self.failures.append(f"{label}: {type(e).__name__}: {e}")
            return
        got = extract(answer) if extract else answer
        self.compare(got, expected, label, mask=mask)

    def compare(self, got, want, label=None, mask=None):
        """Compare values computed elsewhere (the CLI's output) the same way."""
        label = label or f"case {self.cases}"
        got = flat(got)
        want = flat(want)
        if got.shape != want.shape:
            self.failures.append(f"{label}: {got.size} values, expected {want.size}")
            return
        keep = np.ones(want.shape, bool) if mask is None else np.ravel(np.asarray(mask, bool))
        if keep.shape != want.shape:
            self.failures.append(f"{label}: mask of {keep.size} for {want.size} values")
            return
        bad_reference = ~np.isfinite(want) & keep
        if np.any(bad_reference):
            self.failures.append(f"{label}: reference has {int(bad_reference.sum())} non-finite "
                                 "values not masked out")
            return
        got, want = got[keep], want[keep]
        if want.size == 0:
            self.failures.append(f"{label}: compared no values")
            return
        if not np.all(np.isfinite(got)):
            self.failures.append(f"{label}: {int(np.sum(~np.isfinite(got)))} non-finite values")
            return
        self.compared += want.size
        diff = np.abs(got - want)
        scale = float(np.max(np.abs(want)))
        self.max_abs = max(self.max_abs, float(np.max(diff)))
        if scale > 0:
            self.max_scaled = max(self.max_scaled, float(np.max(diff)) / scale)
            significant = np.abs(want) >= SIGNIFICANT * scale
            if np.any(significant):
                rel = diff[significant] / np.abs(want[significant])
                self.max_rel = max(self.max_rel, float(np.max(rel)))
        elif np.max(diff) > 0:
            self.max_scaled = np.inf

    def fail(self, message):
        self.failures.append(message)

    # -- verdict -----------------------------------------------------------
    def measure(self):
        return self.max_scaled if self.scaled_only else max(self.max_rel, self.max_scaled)

    def verdict(self):
        """(passed, reasons) for this row."""
        reasons = list(self.failures)
        if self.compared == 0 and self.errors_checked == 0:
            reasons.append("compared no values")
        if self.tolerance >= LOOSE and not self.bound:
            reasons.append(f"tolerance {self.tolerance:g} is loose and states no bound")
        if self.measure() > self.tolerance:
            reasons.append(f"error {self.measure():.3g} above tolerance {self.tolerance:g}")
        return not reasons, reasons
