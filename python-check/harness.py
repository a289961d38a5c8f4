#!/usr/bin/env python3
"""Check tristimulus against colour-science and print the table of errors.

Usage (from anywhere):

    python3 python-check/harness.py

The first run creates ``python-check/.venv`` and installs the pinned
``requirements.txt`` into it, then re-runs itself there. It builds the
``tristim`` binary once (``cargo build --release``; set ``TRISTIM`` to use
another binary), sends every case to one ``tristim eval`` process as JSON
lines, computes the same quantities with colour-science, and prints one row
per function:

    function | reference | cases | max abs error | max rel error | tolerance | verdict

Two relative measures are printed, and a row passes when both are at most
its tolerance:

- "max rel err": ``|a - b| / |b|`` over the reference values that are
  significant in their case, ``|b| >= 1e-3 * scale``, where ``scale`` is the
  largest ``|b|`` of that case;
- "max err/scale": ``|a - b| / scale`` over all values, so that values near
  zero are checked too, against the magnitude the computation worked with.

The split exists because the reference's rounding noise near zero is not an
error of ours: colour-science's Sprague interpolator evaluates the sample
points themselves through the polynomial (at the first sample with a
neighbour taken from the far end of the array), returning -1.7e-21 where the
data hold 0, while tristimulus returns the sample. An elementwise relative
error there reads 1.0 and says nothing about either implementation. A row
passes when its errors are at most its tolerance. The exit status is non-zero if any row fails.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from bootstrap import ensure_environment  # noqa: E402

ensure_environment(__file__)

import warnings  # noqa: E402

warnings.filterwarnings("ignore")

import numpy as np  # noqa: E402
import colour  # noqa: E402
import tristimulus  # noqa: E402
from colour import SpectralDistribution, SpectralShape  # noqa: E402
from colour.algebra import (  # noqa: E402
    CubicSplineInterpolator,
    LinearInterpolator,
    SpragueInterpolator,
)
from colour.characterisation import SDS_COLOURCHECKERS  # noqa: E402
from colour.colorimetry import (  # noqa: E402
    MSDS_CMFS,
    SDS_ILLUMINANTS,
    SDS_LEFS_PHOTOPIC,
    SDS_LEFS_SCOTOPIC,
    planck_law,
    sd_blackbody,
    sd_CIE_illuminant_D_series,
)
from colour.colorimetry.datasets.illuminants import (  # noqa: E402
    SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES,
)
from colour.temperature import CCT_to_xy_CIE_D  # noqa: E402
import scipy.optimize  # noqa: E402

colour.utilities.set_caching_enable(False)

# Tolerances, relative. Each names why it is what it is.
#: The same binary64 numbers: the data tables are colour-science's, parsed
#: from shortest round-trip decimal strings.
EXACT = 0.0
#: The same algorithm in f64 with operations in a different order (numpy's
#: BLAS dot products, pow against repeated multiplication): a few ulps,
#: amplified at most by the condition of the sum.
SAME_ALGORITHM = 1e-12
#: The not-a-knot cubic spline solved as a tridiagonal system in second
#: derivatives (tristimulus) rather than as a B-spline collocation system
#: (scipy). With knots at least 1 nm apart, as in measured data, both solve a
#: well-conditioned system and agree to a few ulps of the values; with knots
#: much closer scipy loses digits (see the exact-spline row), so the
#: comparison with colour-science is made on such data only.
SAME_SPLINE_OTHER_SOLVER = 1e-12
#: Against the exact spline (rational arithmetic): the second derivatives
#: grow as 1/gap² near a gap, and rounding in the tridiagonal solve is
#: amplified by about span/gap, here at most 100 nm / 1e-3 nm = 1e5, so
#: 1e5 × 1e-16 ≈ 1e-11 relative to the values' scale.
SPLINE_NEAR_COINCIDENT_KNOTS = 1e-11

#: Spectrum → XYZ by the same method: the issue's acceptance bound. The
#: difference is sums of a few hundred products in another order (BLAS dot
#: products in colour-science) and the normalising constant applied at
#: another step, so the observed errors are a few 1e-15.
SAME_INTEGRAL = 1e-10

#: The Wright & Guild RGB CMFs (Broadbent's 2009 recomputation from the
#: original data) turned into XYZ against the CIE 1931 XYZ table: the CIE
#: smoothed and adjusted its tables by hand in 1931 (Fairman, Brill &
#: Hemmendinger 1997, doi:10.1002/(SICI)1520-6378(199702)22:1<11::AID-COL4>3.0.CO;2-7),
#: so the two agree only to a few tenths of a percent of the peak values;
#: compared relative to scale only (near-zero values differ by more, relatively).
CIE_1931_TABLE_VS_WRIGHT_GUILD = 5e-3

#: Gauss–Legendre nodes found by Newton's method on the Legendre recurrence
#: against numpy's eigenvalue method with one Newton polish: both land within
#: ~1e-14 of the true nodes on [−1, 1]; compared relative to scale (1), since
#: a node near 0 has no meaningful relative error.
NODES_ON_UNIT_INTERVAL = 1e-13

INTERPOLATORS = {
    "linear": LinearInterpolator,
    "sprague": SpragueInterpolator,
    "cubic": CubicSplineInterpolator,
}
RNG = np.random.default_rng(20261214)


def tristim_binary() -> str:
    if os.environ.get("TRISTIM"):
        return os.environ["TRISTIM"]
    subprocess.run(
        ["cargo", "build", "--release", "--quiet", "--bin", "tristim"], cwd=ROOT, check=True
    )
    return os.path.join(ROOT, "target", "release", "tristim")


from rows import SIGNIFICANT, Row, flat  # noqa: E402,F401


def sd_expected(sd: SpectralDistribution):
    return {"values": sd.values, "wavelengths": sd.wavelengths}


# --------------------------------------------------------------------------
# Rows


def dataset_rows():
    """Every data table against the colour-science object it was made from."""
    tables = [
        ("cie1931-2", MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]),
        ("cie1964-10", MSDS_CMFS["CIE 1964 10 Degree Standard Observer"]),
        ("cie2015-2", MSDS_CMFS["CIE 2015 2 Degree Standard Observer"]),
        ("cie2015-10", MSDS_CMFS["CIE 2015 10 Degree Standard Observer"]),
        ("wright-guild1931-2", MSDS_CMFS["Wright & Guild 1931 2 Degree RGB CMFs"]),
        ("stiles-burch1955-2", MSDS_CMFS["Stiles & Burch 1955 2 Degree RGB CMFs"]),
        ("stiles-burch1959-10", MSDS_CMFS["Stiles & Burch 1959 10 Degree RGB CMFs"]),
        ("cie1924-photopic", SDS_LEFS_PHOTOPIC["CIE 1924 Photopic Standard Observer"]),
        ("cie1951-scotopic", SDS_LEFS_SCOTOPIC["CIE 1951 Scotopic Standard Observer"]),
    ]
    for key in ["A", "C", "D50", "D55", "D65", "D75", "E"]:
        tables.append((key, SDS_ILLUMINANTS[key]))
    for key in ["S0", "S1", "S2"]:
        tables.append((key, SDS_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES[key]))
    for key in [f"FL{i}" for i in range(1, 13)] + [f"FL3.{i}" for i in range(1, 16)] + [
        f"LED-B{i}" for i in range(1, 6)
    ]:
        tables.append((key, SDS_ILLUMINANTS[key]))
    checker = SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    for key, sd in checker.items():
        tables.append((f"colorchecker-ohta/{key}", sd))

    row = Row("datasets (every table, value for value)", "colour-science datasets", EXACT,
              ["datasets::find", "datasets::all", "Spectrum::named", "MultiSpectrum::named"])
    for name, obj in tables:
        values = obj.values
        columns = values.T.tolist() if values.ndim == 2 else [values.tolist()]
        want = {"wavelengths": obj.wavelengths.tolist(), "columns": columns,
                "multi": {"wavelengths": obj.wavelengths.tolist(), "columns": columns}}
        if len(columns) == 1:
            want["single"] = {"wavelengths": obj.wavelengths.tolist(), "values": columns[0]}
        row.case(
            {"fn": "dataset", "name": name},
            want,
            lambda a: {k: v for k, v in a.items()
                       if k in ("wavelengths", "columns", "multi") or (k == "single" and v)},
        )
    # colour-science's own keys reach the same tables.
    row.case({"fn": "dataset", "name": "CIE 1931 2 Degree Standard Observer"},
             {"columns": MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].values.T.tolist()},
             lambda a: {"columns": a["columns"]})
    row.note = f"{len(tables)} datasets"
    return [row]


def smooth_values(wavelengths):
    """A smooth positive random spectrum: a few Gaussians on a floor."""
    w = np.asarray(wavelengths, dtype=float)
    v = np.full(w.shape, 0.05)
    for _ in range(3):
        mu = RNG.uniform(w[0], w[-1])
        sigma = RNG.uniform(15, 80)
        v += RNG.uniform(0.1, 1.0) * np.exp(-0.5 * ((w - mu) / sigma) ** 2)
    return v


def irregular_wavelengths(n, start=380.0, end=780.0, least_gap=1.0):
    """n wavelengths at random, no two closer than ``least_gap`` nm, as in
    measured data (with knots much closer, scipy's spline loses digits and
    colour-science stops being a reference; see ``exact_spline``)."""
    gaps = RNG.uniform(0.0, 1.0, n - 1)
    gaps = least_gap + gaps / gaps.sum() * (end - start - least_gap * (n - 1))
    w = start + np.concatenate([[0.0], np.cumsum(gaps)])
    w[-1] = end
    return np.round(w, 3)


def regular_inputs():
    """(label, wavelengths, values) of regularly sampled inputs."""
    out = []
    cmfs = MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    five = cmfs.copy().trim(SpectralShape(360, 830, 1))
    for j in range(3):
        w = five.wavelengths[::5]
        out.append((f"cie1931 {cmfs.labels[j]} at 5 nm", w, five.values[::5, j]))
    for key in ["A", "D65", "FL2", "FL11", "LED-B3"]:
        sd = SDS_ILLUMINANTS[key]
        out.append((key, sd.wavelengths, sd.values))
    checker = SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    for key in ["dark skin", "blue sky", "yellow", "white 9.5 (.05 D)"]:
        sd = checker[key]
        out.append((key, sd.wavelengths, sd.values))
    for interval in [10.0, 20.0]:
        w = np.arange(380.0, 780.0 + interval / 2, interval)
        out.append((f"random at {interval} nm", w, smooth_values(w)))
    return out


def irregular_inputs():
    out = []
    for n in [8, 25, 60]:
        w = irregular_wavelengths(n)
        out.append((f"random irregular n={len(w)}", w, smooth_values(w)))
    # A measured-like file: 2 nm then 5 nm steps.
    w = np.concatenate([np.arange(400, 500, 2.0), np.arange(500, 701, 5.0)])
    out.append(("2 nm then 5 nm", w, smooth_values(w)))
    return out


def sd_of(w, v):
    return SpectralDistribution(np.asarray(v, dtype=float), np.asarray(w, dtype=float))


def exact_spline(xs, ys, targets):
    """The not-a-knot cubic spline through (xs, ys) at ``targets``, computed in
    exact rational arithmetic and rounded once at the end."""
    from fractions import Fraction as F

    x = [F(v) for v in xs]
    y = [F(v) for v in ys]
    n = len(x)
    h = [x[i + 1] - x[i] for i in range(n - 1)]
    # Unknowns M[0..n-1]; rows: not-a-knot at x1, interior equations, not-a-knot at x[n-2].
    rows = [[F(0)] * (n + 1) for _ in range(n)]
    rows[0][0], rows[0][1], rows[0][2] = h[1], -(h[0] + h[1]), h[0]
    for i in range(1, n - 1):
        rows[i][i - 1], rows[i][i], rows[i][i + 1] = h[i - 1], 2 * (h[i - 1] + h[i]), h[i]
        rows[i][n] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1])
    rows[n - 1][n - 3], rows[n - 1][n - 2], rows[n - 1][n - 1] = h[n - 2], -(h[n - 3] + h[n - 2]), h[n - 3]
    for c in range(n):  # Gauss-Jordan; exact, so any non-zero pivot will do
        p = next(r for r in range(c, n) if rows[r][c] != 0)
        rows[c], rows[p] = rows[p], rows[c]
        for r in range(n):
            if r != c and rows[r][c] != 0:
                f = rows[r][c] / rows[c][c]
                rows[r] = [a - f * b for a, b in zip(rows[r], rows[c])]
    m = [rows[i][n] / rows[i][i] for i in range(n)]
    out = []
    for t in targets:
        t = F(t)
        j = max(0, min(n - 2, max(i for i in range(n) if x[i] <= t)))
        a, b, hj = x[j + 1] - t, t - x[j], h[j]
        v = (m[j] * a ** 3 + m[j + 1] * b ** 3) / (6 * hj) + (y[j] / hj - m[j] * hj / 6) * a \
            + (y[j + 1] / hj - m[j + 1] * hj / 6) * b
        out.append(float(v))
    return out


def interpolation_rows():
    rows = []
    targets = [
        lambda w: SpectralShape(w[0], w[-1], 1),
        lambda w: SpectralShape(w[0] + 2.5, w[-1] - 7.5, 0.5),
        lambda w: SpectralShape(300, 900, 1),  # clipped to the data by interpolate
    ]
    for name, cls in INTERPOLATORS.items():
        for regularity, inputs in [("regular", regular_inputs()), ("irregular", irregular_inputs())]:
            if name == "sprague" and regularity == "irregular":
                continue
            tol = SAME_SPLINE_OTHER_SOLVER if name == "cubic" else SAME_ALGORITHM
            row = Row(f"Spectrum::interpolate {name}, {regularity}",
                      f"SpectralDistribution.interpolate({cls.__name__})", tol,
                      ["Spectrum::interpolate"])
            for _, w, v in inputs:
                for target in targets:
                    shape = target(w)
                    sd = sd_of(w, v).interpolate(shape, interpolator=cls)
                    row.case({"fn": "interpolate", "wavelengths": list(map(float, w)),
                              "values": list(map(float, v)),
                              "shape": [shape.start, shape.end, shape.interval],
                              "interpolator": name},
                             sd_expected(sd), spectrum_answer)
            rows.append(row)
    # The default (CIE 167) choice: Sprague if regular, cubic spline if not.
    row = Row("Spectrum::interpolate default (CIE 167 choice)",
              "SpectralDistribution.interpolate()", SAME_ALGORITHM, ["Spectrum::interpolate"])
    for _, w, v in regular_inputs() + irregular_inputs():
        shape = SpectralShape(w[0], w[-1], 1)
        sd = sd_of(w, v).interpolate(shape)
        row.case({"fn": "interpolate", "wavelengths": list(map(float, w)),
                  "values": list(map(float, v)), "shape": [shape.start, shape.end, 1.0]},
                 sd_expected(sd), spectrum_answer)
    rows.append(row)
    # Knots that nearly coincide: against the exact spline, not colour-science.
    row = Row("Spectrum::interpolate cubic, knots down to 1e-3 nm apart",
              "exact not-a-knot spline (rational arithmetic)", SPLINE_NEAR_COINCIDENT_KNOTS,
              ["Spectrum::interpolate"],
              note="scipy (colour-science) is off the exact spline by up to "
                   "{scipy:.2g} of scale on these inputs, tristimulus by {ours:.2g}")
    scipy_worst = 0.0
    for case in range(8):
        n = 4 + case
        w = np.sort(RNG.uniform(400, 500, n))
        # Squeeze one or two pairs of neighbours to within 1e-3 .. 1 nm.
        for k in RNG.choice(n - 1, size=1 + case % 2, replace=False):
            w[k + 1] = w[k] + 10 ** RNG.uniform(-3, 0)
        w = np.unique(w)
        v = smooth_values(w)
        grid = np.linspace(w[0], w[-1], 41)
        exact = exact_spline(w, v, grid)
        scale = max(abs(e) for e in exact)
        theirs = CubicSplineInterpolator(w, v)(grid)
        scipy_worst = max(scipy_worst, float(np.max(np.abs(theirs - exact))) / scale)
        row.case({"fn": "sample", "wavelengths": w.tolist(), "values": v.tolist(),
                  "at": grid.tolist(), "interpolator": "cubic"}, exact)
    row.scipy_worst = scipy_worst
    rows.append(row)
    # No interpolator given: colour-science keeps a linear one and otherwise
    # applies the CIE 167 choice, whatever Sprague/spline the spectrum carries.
    row = Row("Spectrum::interpolate with the spectrum's own interpolator",
              "SpectralDistribution(interpolator=X).interpolate()", SAME_ALGORITHM,
              ["Spectrum::interpolate", "Spectrum::with_interpolator"])
    for own, cls in INTERPOLATORS.items():
        for _, w, v in regular_inputs()[:6] + irregular_inputs():
            shape = SpectralShape(w[0], w[-1], 1)
            sd = SpectralDistribution(np.asarray(v, float), np.asarray(w, float), interpolator=cls)
            row.case({"fn": "interpolate", "wavelengths": list(map(float, w)),
                      "values": list(map(float, v)), "own_interpolator": own,
                      "shape": [shape.start, shape.end, 1.0]},
                     sd_expected(sd.interpolate(shape)), spectrum_answer)
    rows.append(row)
    # Direct evaluation anywhere, inside and outside the data (sd[x]).
    row = Row("Spectrum::sample (inside and beyond the data)",
              "SpectralDistribution[x] with the same interpolator", SAME_ALGORITHM,
              ["Spectrum::sample", "Spectrum::value_at", "Spectrum::evaluator", "Evaluator::value",
               "Evaluator::values"])
    for name, cls in INTERPOLATORS.items():
        for _, w, v in regular_inputs()[:6] + (irregular_inputs() if name != "sprague" else []):
            at = np.sort(RNG.uniform(w[0] - 30, w[-1] + 30, 50))
            sd = SpectralDistribution(np.asarray(v, float), np.asarray(w, float), interpolator=cls)
            row.case({"fn": "sample", "wavelengths": list(map(float, w)),
                      "values": list(map(float, v)), "at": at.tolist(), "interpolator": name},
                     sd[at].tolist())
            # One wavelength at a time through value_at.
            row.case({"fn": "sample", "wavelengths": list(map(float, w)),
                      "values": list(map(float, v)), "at": at[::10].tolist(),
                      "interpolator": name, "pointwise": True}, sd[at[::10]].tolist())
            # Through the reusable evaluator, unsorted.
            shuffled = RNG.permutation(at)
            row.case({"fn": "sample", "wavelengths": list(map(float, w)),
                      "values": list(map(float, v)), "at": shuffled.tolist(),
                      "interpolator": name, "evaluator": True}, sd[shuffled].tolist())
    rows.append(row)
    # Failing gracefully: too few samples, Sprague on irregular data.
    row = Row("interpolation where it breaks down (errors expected)",
              "colour-science raises too", EXACT, ["Spectrum::interpolate"])
    row.case({"fn": "interpolate", "wavelengths": [400, 410, 420, 430, 440],
              "values": [1, 2, 3, 4, 5], "shape": [400, 440, 1], "interpolator": "sprague"}, None)
    row.case({"fn": "interpolate", "wavelengths": [400, 410, 420],
              "values": [1, 2, 3], "shape": [400, 420, 1], "interpolator": "cubic"}, None)
    w = irregular_wavelengths(10)
    row.case({"fn": "interpolate", "wavelengths": w.tolist(), "values": smooth_values(w).tolist(),
              "shape": [400, 700, 1], "interpolator": "sprague"}, None)
    row.case({"fn": "interpolate", "wavelengths": [400, 410, 420, 430, 440, 450],
              "values": [1, 2, 3, 4, 5, 6], "shape": [500, 600, 1]}, None)
    rows.append(row)
    return rows


def reshape_rows():
    rows = []
    inputs = regular_inputs() + irregular_inputs()
    shapes = [SpectralShape(360, 830, 1), SpectralShape(350.5, 800, 5), SpectralShape(300, 780, 10)]
    for method in ["constant", "linear"]:
        row = Row(f"Spectrum::extrapolate {method}",
                  f"SpectralDistribution.extrapolate(method={method.title()!r})", SAME_ALGORITHM,
                  ["Spectrum::extrapolate"])
        for _, w, v in inputs:
            for shape in shapes:
                sd = sd_of(w, v).extrapolate(shape, extrapolator_kwargs={
                    "method": method.title(), "left": None, "right": None})
                row.case({"fn": "extrapolate", "wavelengths": list(map(float, w)),
                          "values": list(map(float, v)),
                          "shape": [shape.start, shape.end, shape.interval],
                          "extrapolator": method}, sd_expected(sd), spectrum_answer)
        rows.append(row)
    row = Row("Spectrum::align (interpolate, then extrapolate)", "SpectralDistribution.align",
              SAME_ALGORITHM, ["Spectrum::align"])
    for _, w, v in inputs:
        for shape in shapes:
            sd = sd_of(w, v).align(shape)
            row.case({"fn": "align", "wavelengths": list(map(float, w)),
                      "values": list(map(float, v)),
                      "shape": [shape.start, shape.end, shape.interval]},
                     sd_expected(sd), spectrum_answer)
    # Illuminants keep their linear interpolator when aligned to the CMFs' shape.
    for key in ["A", "D65", "FL11", "LED-B1"]:
        sd = SDS_ILLUMINANTS[key]
        want = sd.copy().align(SpectralShape(360, 830, 1))
        row.case({"fn": "align", "wavelengths": sd.wavelengths.tolist(),
                  "values": sd.values.tolist(), "own_interpolator": "linear",
                  "shape": [360, 830, 1]}, sd_expected(want), spectrum_answer)
    rows.append(row)
    row = Row("Spectrum::trim", "SpectralDistribution.trim", EXACT, ["Spectrum::trim"])
    for _, w, v in inputs:
        for shape in [SpectralShape(400, 700, 1), SpectralShape(300, 900, 1),
                      SpectralShape(401.3, 650.2, 1)]:
            sd = sd_of(w, v).trim(shape)
            row.case({"fn": "trim", "wavelengths": list(map(float, w)),
                      "values": list(map(float, v)),
                      "shape": [shape.start, shape.end, shape.interval]},
                     sd_expected(sd), spectrum_answer)
    rows.append(row)
    row = Row("Spectrum::normalise", "SpectralDistribution.normalise", SAME_ALGORITHM,
              ["Spectrum::normalise"])
    for _, w, v in inputs:
        for factor in [1.0, 100.0]:
            sd = sd_of(w, v).normalise(factor)
            row.case({"fn": "normalise", "wavelengths": list(map(float, w)),
                      "values": list(map(float, v)), "factor": factor},
                     sd_expected(sd), spectrum_answer)
    rows.append(row)
    row = Row("Spectrum arithmetic (+ − × ÷ on the overlap, × scalar)",
              "SpectralDistribution operators, compared on the overlap", SAME_ALGORITHM,
              ["Spectrum::try_add", "Spectrum::try_sub", "Spectrum::try_mul", "Spectrum::try_div",
               "Spectrum::zip_with", "Spectrum::scaled", "Spectrum::map"],
              note="colour-science extrapolates the second operand and marks the wavelengths the "
                   "two do not share NaN; tristimulus keeps the overlap, compared there")
    checker = SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    operators = {"add": lambda a, b: a + b, "sub": lambda a, b: a - b,
                 "mul": lambda a, b: a * b, "div": lambda a, b: a / b}
    seconds = [SDS_ILLUMINANTS[k] for k in ["D65", "A", "FL11"]]
    w2 = np.arange(400.0, 701.0, 2.0)  # a second operand on another, finer grid
    seconds.append(SpectralDistribution(smooth_values(w2), w2, interpolator=LinearInterpolator))
    for second in seconds:
        for patch in ["dark skin", "blue sky", "white 9.5 (.05 D)"]:
            r = checker[patch]
            w = r.wavelengths
            keep = (w >= second.wavelengths[0]) & (w <= second.wavelengths[-1])
            for op, f in operators.items():
                result = f(r.copy(), second.copy())
                row.case({"fn": "arithmetic", "op": op, "wavelengths": w.tolist(),
                          "values": r.values.tolist(), "own_interpolator": "sprague",
                          "other_wavelengths": second.wavelengths.tolist(),
                          "other_values": second.values.tolist(),
                          "other_interpolator": "linear"},
                         {"wavelengths": w[keep].tolist(), "values": result[w[keep]].tolist()},
                         spectrum_answer)
    for factor in [0.5, 100.0, -3.0]:
        r = checker["foliage"]
        row.case({"fn": "arithmetic", "op": "scale", "factor": factor,
                  "wavelengths": r.wavelengths.tolist(), "values": r.values.tolist()},
                 sd_expected(r.copy() * factor), spectrum_answer)
    rows.append(row)

    row = Row("Spectrum peak, regularity, shape, CIE 167 choice",
              "numpy argmax, colour.utilities.is_uniform, SpectralDistribution.shape", EXACT,
              ["Spectrum::peak", "Spectrum::is_regular", "Spectrum::shape", "Spectrum::interval",
               "Spectrum::bounding_shape",
               "interpolation::is_uniform", "Interpolator::resolve"])
    for _, w, v in inputs:
        sd = sd_of(w, v)
        k = int(np.argmax(sd.values))
        uniform = colour.utilities.is_uniform(sd.wavelengths)
        row.case({"fn": "describe", "wavelengths": list(map(float, w)),
                  "values": list(map(float, v))},
                 [sd.wavelengths[k], sd.values[k], float(uniform), sd.shape.interval,
                  float(uniform and len(w) >= 6), sd.shape.start, sd.shape.end, sd.shape.interval],
                 lambda a: [a["peak"][0], a["peak"][1], float(a["regular"]), a["interval"],
                            float(a["cie167_resolves_to"] == "sprague"), *a["bounding_shape"]])
    rows.append(row)
    row = Row("dense::DenselySampled (1 nm table, linear lookup)",
              "numpy.interp over colour-science's sd[grid], constant beyond", SAME_ALGORITHM,
              ["DenselySampled::new", "DenselySampled::evaluate"])
    for _, w, v in inputs:
        sd = sd_of(w, v)
        grid = SpectralShape(360, 830, 1).wavelengths
        table = sd[grid]
        at = np.concatenate([RNG.uniform(340, 850, 60), grid[::37]])
        row.case({"fn": "dense", "wavelengths": list(map(float, w)), "values": list(map(float, v)),
                  "shape": [360.0, 830.0, 1.0], "at": at.tolist(),
                  "interpolator": "sprague" if colour.utilities.is_uniform(w) else "cubic"},
                 np.interp(at, grid, table).tolist())
    rows.append(row)
    row = Row("SpectralShape::wavelengths", "SpectralShape.wavelengths (numpy.linspace)", EXACT,
              ["SpectralShape::wavelengths", "SpectralShape::new", "SpectralShape::len"])
    for s in [(360, 830, 1), (360, 830, 5), (360, 830, 20), (380, 780, 0.1), (400.5, 700.25, 3.3)]:
        row.case({"fn": "shape_wavelengths", "shape": list(map(float, s))},
                 SpectralShape(*s).wavelengths.tolist())
    rows.append(row)
    return rows


def planck_rows():
    rows = []
    row = Row("blackbody::planck_law", "colour.colorimetry.planck_law", SAME_ALGORITHM,
              ["blackbody::planck_law"])
    wavelengths_m = np.concatenate([np.linspace(200e-9, 2500e-9, 120), [1e-6, 5e-6, 1e-4]])
    for t in [300.0, 1000.0, 1500.0, 2856.0, 5000.0, 6500.0, 10000.0, 25000.0, 1e5, 1e6]:
        row.case({"fn": "planck_law", "wavelength_m": wavelengths_m.tolist(), "temperature": t},
                 planck_law(wavelengths_m, t).tolist())
    # Other constants and a medium (n = 1.00028, air).
    row.case({"fn": "planck_law", "wavelength_m": wavelengths_m.tolist(), "temperature": 3000.0,
              "c1": 3.741771852e-16, "c2": 1.438776877e-2, "n": 1.00028},
             planck_law(wavelengths_m, 3000.0, 3.741771852e-16, 1.438776877e-2, 1.00028).tolist())
    rows.append(row)
    row = Row("blackbody::blackbody (sd_blackbody)", "colour.sd_blackbody", SAME_ALGORITHM,
              ["blackbody::blackbody", "Spectrum::blackbody"])
    for t, shape in [(6500.0, SpectralShape(360, 830, 1)), (2856.0, SpectralShape(300, 780, 5)),
                     (1000.0, SpectralShape(380, 780, 10)), (20000.0, SpectralShape(360, 830, 0.5))]:
        row.case({"fn": "blackbody", "temperature": t,
                  "shape": [shape.start, shape.end, shape.interval]},
                 sd_expected(sd_blackbody(t, shape)), spectrum_answer)
    shape = SpectralShape(360, 830, 1)
    row.case({"fn": "blackbody", "temperature": 3000.0, "shape": [360.0, 830.0, 1.0],
              "c1": 3.741771852e-16, "c2": 1.438776877e-2, "n": 1.00028},
             sd_expected(sd_blackbody(3000.0, shape, 3.741771852e-16, 1.438776877e-2, 1.00028)),
             spectrum_answer)
    rows.append(row)
    row = Row("blackbody::spectral_radiance (per nm)", "planck_law(λ·1e-9, T)·1e-9", SAME_ALGORITHM,
              ["blackbody::spectral_radiance"])
    nm = np.linspace(300, 1000, 71)
    for t in [1000.0, 2856.0, 6500.0]:
        row.case({"fn": "spectral_radiance", "wavelength_nm": nm.tolist(), "temperature": t},
                 (planck_law(nm * 1e-9, t) * 1e-9).tolist())
    rows.append(row)
    row = Row("blackbody::wien_peak_nm", "c2/(x·n·T), x the root of (x−5)eˣ+5 (scipy brentq)",
              SAME_ALGORITHM, ["blackbody::wien_peak_nm"])
    x = scipy.optimize.brentq(lambda x: (x - 5) * np.exp(x) + 5, 4, 6, xtol=1e-15, rtol=1e-15)
    for t in [300.0, 2856.0, 5778.0, 6500.0, 1e5]:
        for c2, n in [(1.4388e-2, 1.0), (1.438776877e-2, 1.00028)]:
            row.case({"fn": "wien_peak_nm", "temperature": t, "c2": c2, "n": n},
                     [c2 / (x * n * t) * 1e9], lambda a: [a])
    rows.append(row)
    row = Row("dense::Blackbody (absolute and peak-normalised)",
              "planck_law(λ·1e-9, T)·1e-9, divided by its value at Wien's peak", SAME_ALGORITHM,
              ["Blackbody::new", "Blackbody::normalised", "Blackbody::evaluate",
               "Blackbody::max_value"])
    nm = np.linspace(300, 1000, 36)
    for t in [1000.0, 2856.0, 6500.0, 25000.0]:
        peak_nm = 1.4388e-2 / (x * t) * 1e9
        peak = float(planck_law(peak_nm * 1e-9, t) * 1e-9)
        absolute = (planck_law(nm * 1e-9, t) * 1e-9).tolist()
        row.case({"fn": "blackbody_function", "temperature": t, "at": nm.tolist()},
                 {"values": absolute, "max": [peak]}, lambda a: {"values": a["values"], "max": [a["max"]]})
        row.case({"fn": "blackbody_function", "temperature": t, "at": nm.tolist(), "normalised": True},
                 {"values": (np.array(absolute) / peak).tolist(), "max": [1.0]},
                 lambda a: {"values": a["values"], "max": [a["max"]]})
    rows.append(row)
    row = Row("planck_law where it breaks down (errors expected)", "colour-science raises for λ ≤ 0",
              EXACT, ["blackbody::planck_law"])
    for lam, t in [(0.0, 6500.0), (-5e-7, 6500.0), (5e-7, 0.0), (5e-7, -10.0)]:
        row.case({"fn": "planck_law", "wavelength_m": [lam], "temperature": t}, None)
    rows.append(row)
    return rows


def daylight_rows():
    rows = []
    row = Row("daylight::daylight_xy_from_cct", "colour.temperature.CCT_to_xy_CIE_D",
              SAME_ALGORITHM, ["daylight::daylight_xy_from_cct", "daylight::daylight_locus_y"])
    for cct in np.concatenate([np.linspace(4000, 25000, 43), [6500 * 1.4388 / 1.4380, 7000.0]]):
        row.case({"fn": "daylight_xy_from_cct", "cct": float(cct)},
                 CCT_to_xy_CIE_D(cct).tolist())
    rows.append(row)
    row = Row("daylight::d_series_from_xy", "colour.sd_CIE_illuminant_D_series", SAME_ALGORITHM,
              ["daylight::d_series_from_xy", "Spectrum::cie_daylight"])
    for cct in np.linspace(4000, 25000, 22):
        xy = CCT_to_xy_CIE_D(cct)
        for rounding in [True, False]:
            row.case({"fn": "d_series_from_xy", "xy": xy.tolist(), "round": rounding},
                     sd_expected(sd_CIE_illuminant_D_series(xy, M1_M2_rounding=rounding)),
                     spectrum_answer)
    for xy in [(0.3127, 0.3290), (0.34567, 0.35850), (0.3, 0.3)]:
        row.case({"fn": "d_series_from_xy", "xy": list(xy)},
                 sd_expected(sd_CIE_illuminant_D_series(np.array(xy))), spectrum_answer)
    rows.append(row)
    row = Row("daylight::d_series_from_xy on a shape (basis aligned first)",
              "colour.sd_CIE_illuminant_D_series(xy, shape=...)", SAME_ALGORITHM,
              ["daylight::d_series_from_xy"])
    for xy in [(0.3127, 0.3290), (0.34567, 0.35850), (0.28, 0.29)]:
        for shape in [SpectralShape(360, 830, 1), SpectralShape(380, 780, 5),
                      SpectralShape(400, 700, 10), SpectralShape(250, 900, 2)]:
            ref = sd_CIE_illuminant_D_series(np.array(xy), shape=shape)
            row.case({"fn": "d_series_from_xy", "xy": list(xy),
                      "shape": [shape.start, shape.end, shape.interval]},
                     sd_expected(ref), spectrum_answer)
    rows.append(row)
    row = Row("daylight::d_series_from_nominal_cct (×1.4388/1.4380)",
              "sd_CIE_illuminant_D_series(CCT_to_xy_CIE_D(T·1.4388/1.4380))", SAME_ALGORITHM,
              ["daylight::d_series_from_cct", "daylight::d_series_from_nominal_cct"])
    for nominal in [5000.0, 5500.0, 6500.0, 7500.0, 9300.0]:
        xy = CCT_to_xy_CIE_D(nominal * 1.4388 / 1.4380)
        row.case({"fn": "d_series_from_cct", "cct": nominal, "nominal": True},
                 sd_expected(sd_CIE_illuminant_D_series(xy)), spectrum_answer)
        row.case({"fn": "d_series_from_cct", "cct": nominal * 1.4388 / 1.4380},
                 sd_expected(sd_CIE_illuminant_D_series(xy)), spectrum_answer)
    rows.append(row)
    row = Row("daylight outside 4000–25000 K (errors expected)",
              "CIE 015 defines daylight only there (colour-science warns)", EXACT,
              ["daylight::daylight_xy_from_cct"])
    for cct in [3999.0, 25001.0, 0.0, -6500.0]:
        row.case({"fn": "daylight_xy_from_cct", "cct": cct}, None)
    rows.append(row)
    return rows


def multi_rows():
    """MultiSpectrum reshaping against MultiSpectralDistributions."""
    row = Row("MultiSpectrum reshaping (CMFs, ColorChecker)",
              "MultiSpectralDistributions.interpolate/extrapolate/align/trim/normalise",
              SAME_ALGORITHM,
              ["MultiSpectrum::new", "MultiSpectrum::interpolate", "MultiSpectrum::extrapolate",
               "MultiSpectrum::align", "MultiSpectrum::trim", "MultiSpectrum::normalise",
               "MultiSpectrum::from_spectra", "MultiSpectrum::to_spectra"])
    cmfs = MSDS_CMFS["CIE 1964 10 Degree Standard Observer"]
    coarse = colour.MultiSpectralDistributions(cmfs.values[::5], cmfs.wavelengths[::5])
    checker = SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    patches = colour.MultiSpectralDistributions(
        np.stack([sd.values for sd in checker.values()], axis=1),
        next(iter(checker.values())).wavelengths)
    irregular = irregular_wavelengths(30)
    wild = colour.MultiSpectralDistributions(
        np.stack([smooth_values(irregular) for _ in range(4)], axis=1), irregular)
    shapes = [SpectralShape(360, 830, 1), SpectralShape(400, 700, 2), SpectralShape(300, 900, 5)]
    for m in [coarse, patches, wild]:
        base = {"fn": "multi", "wavelengths": m.wavelengths.tolist(),
                "columns": m.values.T.tolist()}
        for shape in shapes:
            s3 = [shape.start, shape.end, shape.interval]
            for op in ["interpolate", "extrapolate", "align", "trim"]:
                ref = getattr(m.copy(), op)(shape)
                row.case({**base, "op": op, "shape": s3},
                         {"wavelengths": ref.wavelengths.tolist(), "columns": ref.values.T.tolist()},
                         lambda a: {"wavelengths": a["wavelengths"], "columns": a["columns"]})
        ref = m.copy().normalise(100)
        row.case({**base, "op": "normalise", "factor": 100.0},
                 {"columns": ref.values.T.tolist()}, lambda a: {"columns": a["columns"]})
    return [row]


def csv_rows():
    """CSV parsing against Python's correctly rounded float()."""
    row = Row("io::parse_csv (numbers as written)", "Python float() on the same text", EXACT,
              ["io::parse_csv"])
    for case in range(6):
        n = 40
        # Whole steps plus a fraction under 0.4: distinct after any rounding.
        w = np.round(300 + np.cumsum(RNG.integers(1, 6, n)) + RNG.uniform(0, 0.4, n), case % 4)
        values = RNG.lognormal(0, 6, (n, 3)) * RNG.choice([-1, 1], (n, 3))
        lines = ["# a comment", "nm, a, b, c"] if case % 2 else []
        for i in range(n):
            cells = [repr(float(w[i]))] + [
                (f"{v:.17g}" if case < 3 else f"{v:.6e}") for v in values[i]]
            lines.append(" , ".join(cells) if case == 5 else ",".join(cells))
            if i == 10:
                lines.append("")
        text = ("\r\n" if case == 4 else "\n").join(lines) + "\n"
        parsed = [[float(c) for c in line.split(",")] for line in lines
                  if line and not line.startswith("#") and not line.startswith("nm")]
        parsed = np.array(parsed)
        row.case({"fn": "parse_csv", "text": text},
                 {"wavelengths": parsed[:, 0].tolist(), "columns": parsed[:, 1:].T.tolist()},
                 lambda a: {"wavelengths": a["wavelengths"], "columns": a["columns"]})
    rows = [row]
    row = Row("io::read_csv (files with a header)", "colour.io.read_sds_from_csv_file", EXACT,
              ["io::read_csv", "Spectrum::from_csv"])
    tmp = tempfile.mkdtemp(prefix="tristim-harness-")
    checker = SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    for i, keys in enumerate([["dark skin"], ["blue sky", "foliage", "cyan"]]):
        path = os.path.join(tmp, f"measured-{i}.csv")
        w = checker[keys[0]].wavelengths
        with open(path, "w") as f:
            f.write(",".join(["wavelength"] + [k.replace(" ", "_") for k in keys]) + "\n")
            for j, wl in enumerate(w):
                f.write(",".join([repr(float(wl))] + [repr(float(checker[k].values[j]))
                                                       for k in keys]) + "\n")
        ref = colour.io.read_sds_from_csv_file(path)
        labels = list(ref.keys())
        want = {"wavelengths": ref[labels[0]].wavelengths.tolist(),
                "columns": [ref[k].values.tolist() for k in labels]}
        row.case({"fn": "read_csv", "path": path}, want,
                 lambda a: {"wavelengths": a["wavelengths"], "columns": a["columns"]})
        if len(keys) == 1:
            row.case({"fn": "read_csv", "path": path, "single": True},
                     {"wavelengths": want["wavelengths"], "values": want["columns"][0]},
                     spectrum_answer)
    rows.append(row)
    return rows


def cli_rows(binary):
    """The CLI's own output, parsed back, against colour-science."""
    rows = []
    failed_commands = []

    def run(*args):
        proc = subprocess.run([binary, *args], capture_output=True, text=True)
        if proc.returncode != 0:
            # An empty answer: the row's comparison then fails on its shape
            # and the error is kept for the report.
            failed_commands.append(f"tristim {' '.join(args)}: {proc.stderr.strip()}")
            return ""
        return proc.stdout

    def pairs(text):
        return np.array([[float(c) for c in line.split(",")] for line in text.splitlines()])


    def csv_lines(text):
        return np.array([[float(c) for c in line.split(",")] for line in text.splitlines()])

    def csv_table(text):
        lines = text.splitlines()[1:]  # header
        return np.array([[float(c) for c in line.split(",")] for line in lines])

    def compare(row, got, want):
        row.cli_cases = getattr(row, "cli_cases", 0) + 1
        if got.size == 0 and failed_commands:
            row.failures.append(failed_commands.pop())
            return
        if not np.all(np.isfinite(got)):
            row.failures.append("non-finite values in the output")
            return
        if got.shape != want.shape:
            row.failures.append(f"shape {got.shape}, expected {want.shape}")
            return
        diff = np.abs(got - want)
        scale = np.max(np.abs(want))
        significant = np.abs(want) >= SIGNIFICANT * scale
        row.max_abs = max(row.max_abs, float(diff.max()))
        row.max_scaled = max(row.max_scaled, float(diff.max() / scale))
        row.max_rel = max(row.max_rel, float(np.max(diff[significant] / np.abs(want[significant]))))

    row = Row("tristim spectrum blackbody (CLI output)", "colour.sd_blackbody", SAME_ALGORITHM,
              ["blackbody::blackbody", "io::format_f64"])
    for t, (a, b, c) in [(6500, (360, 830, 1)), (2856, (300, 780, 5)), (1500, (380, 2500, 10))]:
        got = pairs(run("spectrum", "blackbody", "--temperature", str(t), "--range", f"{a},{b},{c}"))
        sd = sd_blackbody(t, SpectralShape(a, b, c))
        compare(row, got, np.stack([sd.wavelengths, sd.values], axis=1))
    rows.append(row)

    row = Row("tristim spectrum resample (CLI output)",
              "SpectralDistribution / MultiSpectralDistributions .align", SAME_ALGORITHM,
              ["io::write_csv", "MultiSpectrum::align"])
    cases = [
        (["--interval", "1", "D65"], SDS_ILLUMINANTS["D65"], None, SpectralShape(300, 780, 1)),
        (["--interval", "1", "--range", "360,830", "A"], SDS_ILLUMINANTS["A"], None,
         SpectralShape(360, 830, 1)),
        (["--interval", "1", "--method", "sprague", "FL11"], SDS_ILLUMINANTS["FL11"],
         SpragueInterpolator, SpectralShape(380, 780, 1)),
        (["--interval", "2", "--method", "cubic", "colorchecker-ohta/dark skin"],
         SDS_COLOURCHECKERS["ColorChecker N Ohta"]["dark skin"], CubicSplineInterpolator,
         SpectralShape(380, 780, 2)),
        (["--interval", "5", "cie1931-2"], MSDS_CMFS["CIE 1931 2 Degree Standard Observer"],
         None, SpectralShape(360, 830, 5)),
    ]
    for args, obj, interpolator, shape in cases:
        got = csv_table(run("spectrum", "resample", *args))
        ref = obj.copy().align(shape, interpolator=interpolator)
        values = ref.values if ref.values.ndim == 2 else ref.values[:, None]
        compare(row, got, np.concatenate([ref.wavelengths[:, None], values], axis=1))
    rows.append(row)
    row = Row("tristim spectrum xyz (CLI: --scale 100, xyY, Lab, --emissive)",
              "colour.sd_to_XYZ; XYZ_to_xyY; XYZ_to_Lab(white's xy)", SAME_INTEGRAL,
              ["colorimetry::sd_to_xyz", "lab::xyz_to_lab"])
    checker = SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    tmp = tempfile.mkdtemp(prefix="tristim-xyz-")
    path = os.path.join(tmp, "checker.csv")
    keys = list(checker.keys())
    with open(path, "w") as f:
        f.write("nm," + ",".join(k.replace(",", " ") for k in keys) + "\n")
        for i, wl in enumerate(checker[keys[0]].wavelengths):
            f.write(",".join([repr(float(wl))] + [repr(float(checker[k].values[i])) for k in keys]) + "\n")
    cmfs_by = {"cie1931-2": MSDS_CMFS["CIE 1931 2 Degree Standard Observer"],
               "cie1964-10": MSDS_CMFS["CIE 1964 10 Degree Standard Observer"]}
    for obs, il_name, method, cs_method in [("cie1931-2", "D65", "astm-e308", "ASTM E308"),
                                            ("cie1964-10", "A", "integration", "Integration"),
                                            ("cie1931-2", "FL11", "integration", "Integration")]:
        cmfs, il = cmfs_by[obs], SDS_ILLUMINANTS[il_name]
        ref = np.array([colour.sd_to_XYZ(checker[k], cmfs, il, method=cs_method) for k in keys])
        # Lab's white: the perfect diffuser on the samples' own wavelengths,
        # by the same method.
        wl = checker[keys[0]].wavelengths
        white = colour.sd_to_XYZ(SpectralDistribution(np.ones(len(wl)), wl), cmfs, il,
                                 method=cs_method) / 100
        base = ["spectrum", "xyz", "--observer", obs, "--illuminant", il_name, "--method", method]
        compare(row, csv_lines(run(*base, "--scale", "100", path)), ref)
        compare(row, csv_lines(run(*base, "--output", "xyy", path)),
                np.array([colour.XYZ_to_xyY(x / 100) for x in ref]))
        compare(row, csv_lines(run(*base, "--output", "lab", path)),
                np.array([colour.XYZ_to_Lab(x / 100, colour.XYZ_to_xy(white)) for x in ref]))
    bb = os.path.join(tmp, "blackbody.csv")
    sd = sd_blackbody(5000, SpectralShape(360, 830, 1))
    with open(bb, "w") as f:
        for wl, v in zip(sd.wavelengths, sd.values):
            f.write(f"{wl!r},{v!r}\n")
    ref = colour.sd_to_XYZ(sd, cmfs_by["cie1931-2"], SDS_ILLUMINANTS["E"].copy().align(SpectralShape(360, 830, 1)),
                           k=683, method="Integration")
    compare(row, csv_lines(run("spectrum", "xyz", "--emissive", "--method", "integration", bb)),
            np.array([ref]))
    rows.append(row)

    row = Row("tristim spectrum photometry (CLI)", "colour.luminous_flux / efficiency / efficacy",
              SAME_ALGORITHM, ["photometry::luminous_flux"])
    from colour.colorimetry import SDS_LEFS_PHOTOPIC as PHOT, SDS_LEFS_SCOTOPIC as SCOT
    for name in ["A", "FL11"]:
        sd = SDS_ILLUMINANTS[name]
        for vision, lef, km in [("photopic", PHOT["CIE 1924 Photopic Standard Observer"], 683),
                                ("scotopic", SCOT["CIE 1951 Scotopic Standard Observer"], 1700)]:
            got = [line.split(",")[1:] for line in run("spectrum", "photometry", "--vision", vision,
                                                      name).splitlines()[1:]]
            compare(row, np.array(got, dtype=float),
                    np.array([[colour.luminous_flux(sd, lef, km), colour.luminous_efficiency(sd, lef),
                               colour.luminous_efficacy(sd, lef)]]))
    rows.append(row)
    return rows


def colorimetry_rows():
    """Spectrum → XYZ, batches, photometry, the spectral locus, xyY (issue 3)."""
    rows = []
    observers = {"cie1931-2": MSDS_CMFS["CIE 1931 2 Degree Standard Observer"],
                 "cie1964-10": MSDS_CMFS["CIE 1964 10 Degree Standard Observer"]}
    illuminants = {k: SDS_ILLUMINANTS[k] for k in ["A", "D65", "FL2", "LED-B3"]}
    checker = SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    patches = [checker[k] for k in ["dark skin", "blue sky", "foliage", "yellow", "magenta",
                                    "white 9.5 (.05 D)"]]

    def resampled(sd, shape):
        return sd.copy().align(shape)

    samples = []  # (label, sd)
    for p in patches[:3]:
        samples.append(("5 nm 380-780", p))
        samples.append(("1 nm 360-830", resampled(p, SpectralShape(360, 830, 1))))
        samples.append(("10 nm 380-780", resampled(p, SpectralShape(380, 780, 10))))
        samples.append(("20 nm 380-780", resampled(p, SpectralShape(380, 780, 20))))
        samples.append(("10 nm 340-800 (partly outside 360-780)",
                        resampled(p, SpectralShape(340, 800, 10))))
        samples.append(("5 nm 300-900 (beyond 360-830)", resampled(p, SpectralShape(300, 900, 5))))
    w = irregular_wavelengths(40, 385.0, 775.0)
    samples.append(("irregular", SpectralDistribution(smooth_values(w), w)))

    def request(sd, observer, illuminant, method):
        return {"fn": "sd_to_xyz", "wavelengths": sd.wavelengths.tolist(),
                "values": sd.values.tolist(), "observer": observer,
                "illuminant": illuminant_request(illuminant), "method": method}

    for method, cs_method in [("integration", "Integration"), ("astm-e308", "ASTM E308")]:
        row = Row(f"colorimetry::sd_to_xyz {method}",
                  f"colour.sd_to_XYZ(method={cs_method!r}) / 100", SAME_INTEGRAL,
                  ["colorimetry::sd_to_xyz", "integration::sd_to_xyz_integration",
                   "astm_e308::sd_to_xyz_astm_e308", "Observer::named", "Weights::new",
                   "Weights::apply"])
        for obs_name, cmfs in observers.items():
            for il_name, illuminant in illuminants.items():
                for label, sd in samples:
                    if method == "astm-e308" and label == "irregular":
                        continue
                    ref = colour.sd_to_XYZ(sd, cmfs, illuminant, method=cs_method) / 100
                    row.case(request(sd, obs_name, illuminant, method), ref.tolist())
        rows.append(row)
    row = Row("colorimetry::sd_to_xyz absolute (k = 683, emissive)",
              "colour.sd_to_XYZ(illuminant=E, k=683)", SAME_INTEGRAL,
              ["colorimetry::sd_to_xyz"])
    for t in [2856.0, 6500.0]:
        for shape in [SpectralShape(360, 830, 1), SpectralShape(380, 780, 5),
                      SpectralShape(380, 780, 10)]:
            sd = sd_blackbody(t, shape)
            for method, cs_method in [("integration", "Integration"), ("astm-e308", "ASTM E308")]:
                cmfs = observers["cie1931-2"]
                ref = colour.sd_to_XYZ(sd, cmfs, SDS_ILLUMINANTS["E"].copy().align(cmfs.shape),
                                       k=683, method=cs_method)
                req = {"fn": "sd_to_xyz", "wavelengths": sd.wavelengths.tolist(),
                       "values": sd.values.tolist(), "observer": "cie1931-2", "k": 683.0,
                       "method": method}
                row.case(req, ref.tolist())
    rows.append(row)
    # Offset grids: tristimulus samples the spectrum at the observer's
    # wavelengths; colour-science fails (360 nm observers) or stretches the
    # grid (2015 observers). The reference is that sampling done with
    # colour-science's own interpolators, then the integral in numpy; the
    # note measures how far colour-science's own sd_to_XYZ lands.
    row = Row("sd_to_xyz on grids offset from the observer's (integration)",
              "colour-science's interpolators at the observer's wavelengths, summed in numpy",
              SAME_INTEGRAL, ["colorimetry::sd_to_xyz"])
    cs_gap = 0.0
    for obs_name, key in [("cie1931-2", "CIE 1931 2 Degree Standard Observer"),
                          ("cie2015-2", "CIE 2015 2 Degree Standard Observer")]:
        cmfs = MSDS_CMFS[key]
        for start in [382.5, 360.5]:
            w = np.arange(start, 780.0, 5.0 if start == 382.5 else 1.0)
            for p in patches[:3]:
                sd = SpectralDistribution(p.copy().align(SpectralShape(360, 830, 1))[w], w)
                il = SDS_ILLUMINANTS["D65"]
                grid = cmfs.wavelengths
                r, srel = sd[grid], il[grid]
                xyz = (r * srel) @ cmfs.values / (srel @ cmfs.values[:, 1])
                row.case({"fn": "sd_to_xyz", "wavelengths": w.tolist(), "values": sd.values.tolist(),
                          "observer": obs_name, "method": "integration",
                          "illuminant": illuminant_request(il)},
                         xyz.tolist())
                try:
                    theirs = colour.sd_to_XYZ(sd, cmfs, il, method="Integration") / 100
                    cs_gap = max(cs_gap, float(np.max(np.abs(theirs - xyz) / np.abs(xyz))))
                except Exception:
                    pass
    row.note = (f"colour-science's own sd_to_XYZ, where it runs at all, is off this by up to "
                f"{cs_gap:.2g} relative")
    rows.append(row)
    row = Row("integration::msds_to_xyz (batch, weights once)",
              "colour.msds_to_XYZ(method='Integration') / 100", SAME_INTEGRAL,
              ["integration::msds_to_xyz_integration", "integration::rows_to_xyz"])
    for obs_name, cmfs in observers.items():
        for il_name in ["D65", "FL2"]:
            il = illuminants[il_name]
            batch = np.stack([p.copy().align(cmfs.shape).values for p in patches] +
                             [RNG.uniform(0, 1, len(cmfs.wavelengths)) for _ in range(20)])
            ref = colour.msds_to_XYZ(batch, cmfs, il, method="Integration", shape=cmfs.shape) / 100
            row.case({"fn": "msds_to_xyz", "wavelengths": cmfs.wavelengths.tolist(),
                      "columns": batch.tolist(), "observer": obs_name,
                      "illuminant": illuminant_request(il)},
                     ref.tolist())
            msds = colour.MultiSpectralDistributions(
                np.stack([p.values for p in patches], axis=1), patches[0].wavelengths)
            ref = colour.msds_to_XYZ(msds, cmfs, il, method="Integration") / 100
            row.case({"fn": "msds_to_xyz", "wavelengths": msds.wavelengths.tolist(),
                      "columns": msds.values.T.tolist(), "observer": obs_name,
                      "illuminant": illuminant_request(il)},
                     ref.tolist())
    rows.append(row)
    row = Row("photometry (flux, efficiency, efficacy; photopic, scotopic)",
              "colour.luminous_flux / luminous_efficiency / luminous_efficacy", SAME_ALGORITHM,
              ["photometry::luminous_flux", "photometry::luminous_efficiency",
               "photometry::luminous_efficacy"])
    from colour.colorimetry import SDS_LEFS_SCOTOPIC as SCOT, SDS_LEFS_PHOTOPIC as PHOT
    for sd in [SDS_ILLUMINANTS[k] for k in ["A", "D65", "FL11", "LED-B1"]] + [
            sd_blackbody(3000, SpectralShape(360, 830, 1)), sd_blackbody(6500, SpectralShape(300, 900, 5))]:
        for vision, lef, km in [("photopic", PHOT["CIE 1924 Photopic Standard Observer"], 683),
                                ("scotopic", SCOT["CIE 1951 Scotopic Standard Observer"], 1700)]:
            want = {"flux": [colour.luminous_flux(sd, lef, km)],
                    "efficiency": [colour.luminous_efficiency(sd, lef)],
                    "efficacy": [colour.luminous_efficacy(sd, lef)]}
            row.case({"fn": "photometry", "wavelengths": sd.wavelengths.tolist(),
                      "values": sd.values.tolist(), "vision": vision,
                      "own_interpolator": "linear" if sd.interpolator is LinearInterpolator else "cie167"},
                     want, lambda a: {k: [v] for k, v in a.items()})
    rows.append(row)
    # Photometry where colour-science's alignment of V(λ) stretches the grid:
    # the reference is V evaluated at the spectrum's own wavelengths with
    # colour-science's interpolator (zero beyond its table), then trapezoids.
    row = Row("photometry on grids colour-science stretches",
              "V at the spectrum's wavelengths (colour's Sprague, 0 beyond), numpy.trapezoid",
              SAME_ALGORITHM, ["photometry::luminous_flux", "photometry::luminous_efficiency"])
    cs_gap = 0.0
    lef = PHOT["CIE 1924 Photopic Standard Observer"]
    for w in [np.arange(300.0, 901.0, 20.0), np.arange(360.5, 831.0, 1.0)]:
        sd = sd_blackbody(4000, SpectralShape(300, 900, 0.5))
        sd = SpectralDistribution(sd[w], w)
        v = np.where((w >= lef.wavelengths[0]) & (w <= lef.wavelengths[-1]),
                     lef[np.clip(w, lef.wavelengths[0], lef.wavelengths[-1])], 0.0)
        flux = 683 * np.trapezoid(v * sd.values, w)
        eff = np.trapezoid(v * sd.values, w) / np.trapezoid(sd.values, w)
        row.case({"fn": "photometry", "wavelengths": w.tolist(), "values": sd.values.tolist(),
                  "vision": "photopic"}, {"flux": [flux], "efficiency": [eff]},
                 lambda a: {"flux": [a["flux"]], "efficiency": [a["efficiency"]]})
        try:
            cs_gap = max(cs_gap, abs(colour.luminous_flux(sd, lef) / flux - 1))
        except Exception:
            pass
    row.note = f"colour-science's own luminous_flux is off this by up to {cs_gap:.2g} relative"
    rows.append(row)
    row = Row("Observer::spectral_locus and wavelength_to_xyz",
              "MSDS_CMFS values; colour.wavelength_to_XYZ", SAME_ALGORITHM,
              ["Observer::spectral_locus", "Observer::wavelength_to_xyz"])
    for obs_name, cmfs in observers.items():
        row.case({"fn": "spectral_locus", "observer": obs_name},
                 np.concatenate([cmfs.wavelengths[:, None], cmfs.values], axis=1).tolist())
        at = RNG.uniform(360, 830, 40)
        row.case({"fn": "spectral_locus", "observer": obs_name, "at": at.tolist()},
                 colour.wavelength_to_XYZ(at, cmfs).tolist())
    rows.append(row)
    from colour.colorimetry import RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs as rgb_to_xyz_cmfs
    row = Row("cie_rgb::rgb_cmfs_to_xyz_cmfs (Wright & Guild → XYZ)",
              "colour.colorimetry.RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs", SAME_ALGORITHM,
              ["cie_rgb::rgb_cmfs_to_xyz_cmfs", "cie_rgb::xyz_from_cie_rgb_1931"])
    at = np.concatenate([np.arange(380, 781, 5.0), RNG.uniform(380, 780, 40)])
    row.case({"fn": "cie_rgb", "op": "xyz_cmfs", "at": at.tolist()}, rgb_to_xyz_cmfs(at).tolist())
    rows.append(row)
    row = Row("cie_rgb::rgb_cmfs_to_xyz_cmfs against the CIE 1931 XYZ table",
              "MSDS_CMFS['CIE 1931 2 Degree Standard Observer'] (scale-relative)",
              CIE_1931_TABLE_VS_WRIGHT_GUILD, ["cie_rgb::rgb_cmfs_to_xyz_cmfs"],
              note="verdict on max err/scale only: the CIE adjusted its 1931 table by hand, "
                   "so small values differ by more, relatively")
    row.scaled_only = True
    grid = np.arange(380, 781, 5.0)
    row.case({"fn": "cie_rgb", "op": "xyz_cmfs", "at": grid.tolist()},
             observers["cie1931-2"][grid].tolist())
    rows.append(row)
    row = Row("cie_rgb::xyz_from_rgb_primaries (700, 546.1, 435.8 nm; E)",
              "numpy: primaries' xy from colour's CIE 1931 table, normalised primary matrix",
              SAME_ALGORITHM, ["cie_rgb::xyz_from_rgb_primaries", "cie_rgb::cie_rgb_primaries",
                               "cie_rgb::cie_rgb_from_xyz_1931"])
    for obs_name, cmfs in observers.items():
        P = np.array([cmfs[w] for w in [700, 546.1, 435.8]])
        xy = P[:, :2] / P.sum(1)[:, None]
        Pm = np.array([[x / y, 1, (1 - x - y) / y] for x, y in xy]).T
        row.case({"fn": "cie_rgb", "op": "derived_matrix", "observer": obs_name},
                 (Pm * np.linalg.solve(Pm, np.ones(3))).tolist())
    row.case({"fn": "cie_rgb", "op": "inverse_1931"}, np.eye(3).tolist())
    rows.append(row)
    row = Row("cie_rgb::sd_to_cie_rgb (RGB CMFs)",
              "colour.sd_to_XYZ(cmfs=MSDS_CMFS_RGB[...], method='Integration') / 100",
              SAME_INTEGRAL, ["cie_rgb::sd_to_cie_rgb"])
    for name, key in [("wright-guild1931-2", "Wright & Guild 1931 2 Degree RGB CMFs"),
                      ("stiles-burch1955-2", "Stiles & Burch 1955 2 Degree RGB CMFs"),
                      ("stiles-burch1959-10", "Stiles & Burch 1959 10 Degree RGB CMFs")]:
        rgb_cmfs = MSDS_CMFS[key]
        for il_name in ["D65", "A"]:
            il = SDS_ILLUMINANTS[il_name]
            for p in patches[:4]:
                ref = colour.sd_to_XYZ(p, rgb_cmfs, il, method="Integration") / 100
                row.case({"fn": "cie_rgb", "op": "sd_to_rgb", "cmfs": name,
                          "wavelengths": p.wavelengths.tolist(), "values": p.values.tolist(),
                          "illuminant": illuminant_request(il)},
                         ref.tolist())
    rows.append(row)
    row = Row("ciede2000::delta_e_2000 (random pairs, k = 1 and 2,1,1)",
              "colour.difference.delta_E_CIE2000", SAME_ALGORITHM,
              ["ciede2000::delta_e_2000", "ciede2000::delta_e_2000_weighted"])
    lab1 = np.column_stack([RNG.uniform(0, 100, 500), RNG.uniform(-100, 100, 500),
                            RNG.uniform(-100, 100, 500)])
    lab2 = lab1 + RNG.normal(0, 5, (500, 3))
    # Edge cases: greys, grey against chromatic, zero chroma with -0.0, hues
    # 180° apart, identical. Exactly opposite hues (Sharma et al. 2005's pair
    # 14 situation) are left to the Sharma row: there colour-science's branch
    # depends on how arctan2 rounds the two hues (on [75, -20, 20] against
    # [70, 20, -20] it computes h'2 - h'1 = 180.00000000000003 and takes the
    # shifted mean hue, 45.66, where the paper's rule for exactly 180° gives
    # 35.33). The pairs below are opposite along axes, where arctan2 is exact.
    edges1 = np.array([[50, 0, 0], [50, 0, 0], [60, -0.0, 0.0], [50, 10, 0], [50, 0, 10],
                       [40, 3, 4], [75, -20, 20.5]])
    edges2 = np.array([[60, 0, 0], [50, 5, 5], [60, 0.0, -0.0], [50, -10, 0], [50, 0, -10],
                       [40, 3, 4], [70, 20, -20]])
    lab1 = np.concatenate([lab1, edges1])
    lab2 = np.concatenate([lab2, edges2])
    pairs = np.concatenate([lab1, lab2], axis=1)
    for k in [(1.0, 1.0, 1.0), (2.0, 1.0, 1.0)]:
        row.case({"fn": "delta_e_2000", "pairs": pairs.tolist(), "k": list(k)},
                 colour.difference.delta_E_CIE2000(lab1, lab2, textiles=k[0] == 2.0).tolist())
    rows.append(row)
    row = Row("lab::xyz_to_lab", "colour.XYZ_to_Lab", SAME_ALGORITHM, ["lab::xyz_to_lab"])
    white = colour.xy_to_XYZ([0.3127, 0.3290])
    for xyz in [RNG.uniform(0, 1, 3) for _ in range(20)] + [np.full(3, 0.001), np.zeros(3)]:
        row.case({"fn": "xyz_to_lab", "xyz": xyz.tolist(), "white": white.tolist()},
                 colour.XYZ_to_Lab(xyz, [0.3127, 0.3290]).tolist())
    rows.append(row)
    row = Row("wyman2013::cmfs_1931 (multi-lobe fit)",
              "the paper's Eq. 2 re-evaluated in numpy (checks the code; the chart's "
              "ΔE checks the constants)", SAME_ALGORITHM,
              ["wyman2013::cmfs_1931", "wyman2013::observer"])

    def g(l, mu, t1, t2):
        t = (l - mu) * np.where(l < mu, t1, t2)
        return np.exp(-0.5 * t * t)
    lam = np.linspace(360, 830, 300)
    fit = np.stack([1.056 * g(lam, 599.8, 0.0264, 0.0323) + 0.362 * g(lam, 442.0, 0.0624, 0.0374)
                    - 0.065 * g(lam, 501.1, 0.0490, 0.0382),
                    0.821 * g(lam, 568.8, 0.0213, 0.0247) + 0.286 * g(lam, 530.9, 0.0613, 0.0322),
                    1.217 * g(lam, 437.0, 0.0845, 0.0278) + 0.681 * g(lam, 459.0, 0.0385, 0.0725)],
                   axis=1)
    row.case({"fn": "wyman2013", "at": lam.tolist()}, fit.tolist())
    rows.append(row)
    row = Row("quadrature::gauss_legendre", "numpy.polynomial.legendre.leggauss",
              NODES_ON_UNIT_INTERVAL, ["quadrature::gauss_legendre"],
              note="verdict on max err/scale: nodes near 0 have no meaningful relative error")
    row.scaled_only = True
    for n in [1, 2, 3, 8, 16, 32, 64, 128]:
        x, w = np.polynomial.legendre.leggauss(n)
        row.case({"fn": "gauss_legendre", "n": n}, {"nodes": x.tolist(), "weights": w.tolist()})
    rows.append(row)
    row = Row("Xyz::to_xyy and XyY::to_xyz", "colour.XYZ_to_xyY / xyY_to_XYZ", SAME_ALGORITHM,
              ["Xyz::to_xyy", "Xyz::to_xyy_or", "Xyz::try_xy", "Xyz::xy_or", "XyY::to_xyz"])
    for xyz in [RNG.uniform(0, 1, 3) for _ in range(20)] + [np.zeros(3), np.array([0.5, 0.0, 0.2])]:
        xyy = colour.XYZ_to_xyY(xyz)
        row.case({"fn": "xyy", "xyz": xyz.tolist()},
                 {"xyY": xyy.tolist(), "back": colour.xyY_to_XYZ(xyy).tolist()})
    rows.append(row)
    return rows


def regeneration_row():
    """The committed data/*.csv are exactly what the generator writes today."""
    row = Row("data/ (CSV and README) regenerates identically", "python-check/generate_data.py",
              EXACT, [])
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, os.path.join(HERE, "generate_data.py"), tmp], check=True)
        data = os.path.join(ROOT, "data")
        committed = sorted(f for f in os.listdir(data) if f.endswith(".csv") or f == "README.md")
        fresh = sorted(os.listdir(tmp))
        if committed != fresh:
            row.failures.append(f"file lists differ: {sorted(set(committed) ^ set(fresh))}")
        for f in fresh:
            a = open(os.path.join(tmp, f), "rb").read()
            b = open(os.path.join(data, f), "rb").read() if f in committed else b""
            if a != b:
                row.failures.append(f"data/{f} differs from a fresh generation")
        row.note = f"{len(fresh)} files"
        row.static_cases = len(fresh)
    return row


def main() -> int:
    """All rows, or those of the families named by ``--family A,B`` (spectra,
    models, chromaticity, brdf, cli, data)."""
    from models_rows import model_cli_rows, model_rows  # colour models (issue 4)
    from chromaticity_rows import chromaticity_rows  # chromaticity, temperature (issue 5)
    from brdf_rows import brdf_rows, recovery_rows  # BRDFs, Fresnel, photometry (6); recovery (7)

    families = {
        "spectra": lambda: dataset_rows() + interpolation_rows() + reshape_rows() + planck_rows()
        + daylight_rows() + multi_rows() + csv_rows() + colorimetry_rows(),
        "models": lambda: model_rows(Row),
        "chromaticity": lambda: chromaticity_rows(Row),
        "brdf": lambda: brdf_rows(Row) + recovery_rows(Row),
        "cli": lambda: cli_rows(tristim_binary()) + model_cli_rows(Row, tristim_binary(), SIGNIFICANT),
        "data": lambda: [regeneration_row()],
    }
    argv = sys.argv[1:]
    chosen = list(families)
    if "--family" in argv:
        chosen = argv[argv.index("--family") + 1].split(",")
        unknown = [f for f in chosen if f not in families]
        if unknown:
            sys.exit(f"harness: unknown family {unknown[0]!r}; expected one of {', '.join(families)}")
    rows = []
    for family in chosen:
        rows += families[family]()

    import report

    return report.finish(rows, argv, all_families=chosen == list(families))


if __name__ == "__main__":
    sys.exit(main())
