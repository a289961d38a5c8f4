"""Rows for chromaticity geometry, colour temperature and radiometry
(issue 5; through the package since issue 16).

harness.py hands this module its ``Row`` class (nothing here imports
harness.py, which runs as ``__main__``):

    rows += chromaticity_rows(Row)      # before run_rows

Every case calls the ``tristimulus`` package as a user would: the
colour-science names at the top level (``tristimulus.dominant_wavelength``,
``tristimulus.uv_to_CCT``…), the rest in ``tristimulus.chromaticity`` and
``tristimulus.radiometry``, on the same numpy arrays and colour objects
(colour's ``MSDS_CMFS`` passed as they are).

Dominant wavelength: colour-science returns the locus *sample* nearest the
intersection (snapped); tristimulus's ``dominant_wavelength`` returns the
exact wavelength interpolated along the locus segment the ray meets, and
``chromaticity.SpectralLocus.dominant`` both. The snapped value and the
intersection points are compared with colour-science; the exact wavelength
with an independent numpy intersection of the same ray with the same
polyline.
"""

from __future__ import annotations

import numpy as np
import colour
import scipy.optimize
import tristimulus
from colour import CCS_ILLUMINANTS, MSDS_CMFS, RGB_COLOURSPACES, SDS_LEFS
from colour.temperature.ohno2013 import CCT_to_uv_Planck1900

chromaticity = tristimulus.chromaticity
radiometry = tristimulus.radiometry

EXACT = 0.0
#: The same algorithm in f64, operations in another order.
SAME_ALGORITHM = 1e-12
#: The same formula, the same operations: equal but for the last ulp
#: (x = X / (X + Y + Z) against colour's XYZ_to_xy).
ULP = 1e-15
#: A ray–segment intersection computed by another formula: the parameter's
#: relative rounding is a few ulps over the conditioning of the 2 × 2 solve,
#: which grows as the ray grazes a segment (the locus folds near 700 nm).
#: Measured at most 2.9e-14 relative over the ~9,000 values of these rows
#: (rays near the fold included); 1e-12 leaves a margin of 30.
INTERSECTION = 1e-12
#: colour-science's inverses of Kang 2002, CIE D, Krystek 1985 and Planck
#: 1900 stop Nelder–Mead at xatol = 1e-4 (its default) and fatol = 1e-10:
#: the CCT is settled to about 1e-4 K, 2e-8 of 6,500 K; 1e-7 relative
#: leaves a margin.
NELDER_MEAD_XATOL = 1e-7
#: The offset along the locus normal: tristimulus's analytic derivative
#: against a central difference (h = 1e-6 T) in numpy. Measured 4.1e-9
#: relative (1e-9 in uv at |Duv| = 0.05, a 2e-8 rad tilt of the normal);
#: rounding of the difference explains about 1e-10 rad and truncation less,
#: so the source of the rest is not pinned down; 1e-8 bounds what is seen.
OHNO_NORMAL = 1e-8
#: Ohno's parabolic solution fits a parabola through three distances whose
#: second difference is about d · (ΔT/T)² ≈ 0.05 × 1e-6: rounding of the
#: distances (1e-17) is amplified by 1e7 or so; measured 1.9e-9 of T.
OHNO_PARABOLA = 1e-8
#: The true CCT: scipy's brentq on the derivative of the squared distance
#: to colour-science's exact locus (root to 1e-12 relative), against
#: tristimulus's Newton on its 0.25-mired Hermite table, which is within
#: 1e-12 of the exact locus in uv: 1e-12 / 3e-4 uv per mired ≈ 3e-9 mired,
#: 3e-8 relative at 100,000 K (10 mired) and less below.
TRUE_CCT = 1e-7
#: Monte Carlo coverage of one triangle by another: 10^6 uniform samples
#: with a fixed seed; the binomial standard error is at most 5e-4, so a
#: bound of 2.5e-3 is five standard errors (and more than three of the
#: 4×10^5-sample estimates of coverage by the locus, error ≤ 7.9e-4).
MONTE_CARLO_COVERAGE = 2.5e-3
#: scipy's dblquad (epsabs 1e-13, epsrel 1e-12 asked) on a smooth integrand
#: over a finite domain: the reference is good to the 1e-12 relative asked
#: (measured agreement 1.2e-15).
QUADRATURE = 1e-12
#: A product Gauss–Legendre rule of 16 × 8 nodes on cosⁿθ (n ≤ 4), a
#: polynomial in cos θ that the rule integrates to rounding: the sum of 128
#: terms of order 1 rounds to a few 1e-16; 1e-13 leaves a margin.
GAUSS_LEGENDRE = 1e-13
#: The Monte Carlo integrators (stratified, Halton, cosine-weighted,
#: importance-sampled with a uniform-sphere sampler) on ∫ cosⁿθ dω with
#: fixed seeds: the largest standard error the estimates report at these
#: sample counts is 3.4e-3 of the value (uniform-sphere draws of cos⁴θ);
#: 1e-2 is about three of it (the note prints the figure each run).
MONTE_CARLO_INTEGRAL = 1e-2

RNG = np.random.default_rng(20261216)
OBS2 = "CIE 1931 2 Degree Standard Observer"
OBS10 = "CIE 1964 10 Degree Standard Observer"
D65 = np.array(CCS_ILLUMINANTS[OBS2]["D65"], dtype=float)
CMFS = MSDS_CMFS[OBS2]
CMFS_OHNO = CMFS.copy().trim(colour.SpectralShape(360, 780, 1))


def locus_xy(cmfs=CMFS):
    return colour.XYZ_to_xy(cmfs.values)


def test_points(n=300):
    """Random chromaticities inside the locus and beyond it, purples, points
    near the white, and points on the locus."""
    xy_s = locus_xy()
    pts = []
    # Random points in the locus's bounding box (some outside the locus).
    pts += RNG.uniform([0.0, 0.0], [0.74, 0.84], (n, 2)).tolist()
    # Near the white.
    pts += (D65 + RNG.normal(0, 1e-4, (20, 2))).tolist()
    # On and just inside the locus, across its length.
    for i in range(0, len(xy_s), 13):
        pts.append(xy_s[i].tolist())
        pts.append((D65 + 0.9 * (xy_s[i] - D65)).tolist())
    # Purples.
    a, b = xy_s[0], xy_s[-1]
    for t in np.linspace(0.05, 0.95, 15):
        p = a + t * (b - a)
        pts.append((D65 + 0.7 * (p - D65)).tolist())
    return [p for p in pts if np.hypot(*(np.array(p) - D65)) > 1e-6]


def exact_wavelength(xy, white, xy_s, wl, inverse=False):
    """numpy: the first segment of the closed locus hit by the ray from the
    white through xy (away from it, for the inverse), and the wavelength
    interpolated along it; negative via the other way for the purple line."""
    n = len(xy_s)
    a = xy_s
    b = np.roll(xy_s, -1, axis=0)
    e = b - a

    def hit(d):
        den = d[0] * e[:, 1] - d[1] * e[:, 0]
        w = a - white
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / den
            u = (w[:, 0] * d[1] - w[:, 1] * d[0]) / den
        ok = (den != 0) & (t > 0) & (u >= 0) & (u <= 1)
        # Crossings within 1e-12 of the nearest are one (a ray through a
        # vertex, or the fold past 700 nm): the first segment, except that
        # the line of purples (the last) wins, as tristimulus documents.
        tt = np.where(ok, t, np.inf)
        near = np.nonzero(tt <= tt.min() * (1 + 1e-12))[0]
        k = near[-1] if near[-1] == len(tt) - 1 else near[0]
        return k, u[k]

    d = np.asarray(xy) - white
    if inverse:
        d = -d
    k, u = hit(d)
    if k < n - 1:
        return wl[k] + u * (wl[k + 1] - wl[k])
    k, u = hit(-d)
    return -(wl[k] + u * (wl[k + 1] - wl[k]))


def hits(xy, white, xy_s, inverse=False):
    """How many segments of the closed locus colour-science's segment (from
    the white to one unit past the colour) crosses."""
    d = np.asarray(xy) - white
    if inverse:
        d = -d
    end = white + d + d / np.hypot(*d)
    a, b = xy_s, np.roll(xy_s, -1, axis=0)
    e = b - a
    f = end - white
    den = f[0] * e[:, 1] - f[1] * e[:, 0]
    w = a - white
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / den
        u = (w[:, 0] * f[1] - w[:, 1] * f[0]) / den
    return int(np.sum((den != 0) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)))


def dominant_rows(Row):
    rows = []
    pts = test_points()
    xy_s = locus_xy()
    wl = CMFS.wavelengths
    locus = chromaticity.SpectralLocus(CMFS)
    for inverse in (False, True):
        name = "complementary" if inverse else "dominant"
        fn = colour.complementary_wavelength if inverse else colour.dominant_wavelength
        ours = tristimulus.complementary_wavelength if inverse else tristimulus.dominant_wavelength
        method = locus.complementary if inverse else locus.dominant
        snapped = Row(f"SpectralLocus.{name} snapped (colour-science's answer)",
                      f"colour.{name}_wavelength(xy, D65, CIE 1931 2°)", EXACT)
        points = Row(f"{name}_wavelength intersection points",
                     f"colour.{name}_wavelength's xy_wl and xy_cwl", INTERSECTION)
        exact = Row(f"{name}_wavelength exact wavelength (along the locus segment)",
                    "numpy: the same ray intersected with the same polyline", INTERSECTION,
                    kind="independent")
        kept = []
        wl_c, xy_wl, xy_cwl = fn(np.array(pts), D65, CMFS)
        missed = 0
        for p, w, a, b in zip(pts, wl_c, xy_wl, xy_cwl):
            if not np.all(np.isfinite(a)):
                missed += 1
                continue
            kept.append((p, w, a, b))
        xy_kept = np.array([k[0] for k in kept])
        snapped.case(lambda x=xy_kept, m=method: m(x, D65), [k[1] for k in kept],
                     lambda a: a[3])
        # Where the segment crosses the locus more than once (past 700 nm
        # the CIE 1931 locus folds back over itself, within 1e-7),
        # colour-science takes the smallest x and the smallest y of the
        # crossings separately; tristimulus the first crossing along the ray.
        single = [k for k in kept if hits(k[0], D65, xy_s, inverse) == 1
                  and (k[1] > 0 or hits(k[0], D65, xy_s, not inverse) == 1)]
        xy_single = np.array([k[0] for k in single])
        if inverse:
            call = (lambda x=xy_single: tristimulus.complementary_wavelength(x, D65, CMFS))
        else:
            call = (lambda x=xy_single: tristimulus.dominant_wavelength(x, D65, CMFS))
        points.case(call, {"p": [k[2].tolist() for k in single],
                           "c": [k[3].tolist() for k in single]},
                    lambda a: {"p": a[1], "c": a[2]})
        # The same through dominant_wavelength(..., inverse=True) and the
        # locus object's method.
        points.case(lambda x=xy_single, inv=inverse: tristimulus.dominant_wavelength(
            x, D65, CMFS, inverse=inv), {"p": [k[2].tolist() for k in single],
                                         "c": [k[3].tolist() for k in single]},
                    lambda a: {"p": a[1], "c": a[2]})
        points.note = (f"{len(single)} of {len(kept)} points: where the ray crosses the folded "
                       "red end of the locus more than once, colour-science mixes the crossings' "
                       "coordinates (min x, min y); those are left to the exact-wavelength row")
        want = [exact_wavelength(k[0], D65, xy_s, wl, inverse) for k in kept]
        exact.case(lambda x=xy_kept, f=ours: f(x, D65, CMFS), want, lambda a: a[0])
        exact.case(lambda x=xy_kept, m=method: m(x, D65), want, lambda a: a[0])
        snapped.note = (f"{len(kept)} points: inside, outside the locus, near the white, on "
                        "the locus, purples (negative wavelengths); colour-science finds no "
                        f"crossing (360 nm, NaN) for {missed} points lying on the locus, which "
                        "tristimulus answers (the point itself)")
        rows += [snapped, points, exact]

    purity = Row("excitation_purity and colorimetric_purity",
                 "colour.excitation_purity, colour.colorimetric_purity", SAME_ALGORITHM)
    _, xy_wl, _ = colour.dominant_wavelength(np.array(pts), D65, CMFS)
    good = np.array([p for p, a in zip(pts, xy_wl) if p[1] > 1e-3 and np.all(np.isfinite(a))
                     and hits(p, D65, xy_s) == 1])
    pe = colour.excitation_purity(good, D65, CMFS)
    pc = colour.colorimetric_purity(good, D65, CMFS)
    purity.case(lambda: tristimulus.excitation_purity(good, D65, CMFS), pe)
    purity.case(lambda: tristimulus.colorimetric_purity(good, D65, CMFS), pc)
    purity.case(lambda: locus.excitation_purity(good, D65), pe)
    purity.case(lambda: locus.colorimetric_purity(good, D65), pc)
    purity.note = f"{len(good)} points with one crossing and y > 1e-3"
    rows.append(purity)

    # colour-science's default observer is CIE 1931 2° on its default shape,
    # 360–780 nm (handle_spectral_arguments), and so is tristimulus's.
    default = Row("dominant_wavelength and purity with the default observer (360–780 nm)",
                  "colour.dominant_wavelength(xy, D65), colour.excitation_purity(xy, D65)",
                  INTERSECTION)
    xy_780 = locus_xy(CMFS_OHNO)
    dflt = np.array([p for p in good if hits(p, D65, xy_780) == 1
                     and hits(p, D65, xy_780, True) == 1])
    _, p_c, c_c = colour.dominant_wavelength(dflt, D65)
    default.case(lambda: tristimulus.dominant_wavelength(dflt, D65), {"p": p_c, "c": c_c},
                 lambda a: {"p": a[1], "c": a[2]})
    _, p_c, c_c = colour.complementary_wavelength(dflt, D65)
    default.case(lambda: tristimulus.complementary_wavelength(dflt, D65), {"p": p_c, "c": c_c},
                 lambda a: {"p": a[1], "c": a[2]})
    default.case(lambda: tristimulus.excitation_purity(dflt, D65),
                 colour.excitation_purity(dflt, D65))
    default.case(lambda: tristimulus.colorimetric_purity(dflt, D65),
                 colour.colorimetric_purity(dflt, D65))
    default.note = f"{len(dflt)} points with one crossing of the 360–780 nm locus each way"
    rows.append(default)

    # One white per colour (broadcast): D65, D50 and A in turn, against
    # colour-science called once per white.
    whites = np.array([CCS_ILLUMINANTS[OBS2][k] for k in ("D65", "D50", "A")], dtype=float)
    many = Row("dominant_wavelength with a white per colour (broadcast (n, 2) against (n, 2))",
               "colour.dominant_wavelength per white", INTERSECTION)
    sel = [p for p in pts if all(hits(p, w, xy_s) == 1 and hits(p, w, xy_s, True) == 1
                                 and np.hypot(*(np.array(p) - w)) > 1e-6 for w in whites)]
    sel = np.array(sel[:90])
    white_of = whites[np.arange(len(sel)) % 3]
    want_p, want_c = [], []
    for p, w in zip(sel, white_of):
        _, a, b = colour.dominant_wavelength(p, w, CMFS)
        want_p.append(a)
        want_c.append(b)
    many.case(lambda: tristimulus.dominant_wavelength(sel, white_of, CMFS),
              {"p": want_p, "c": want_c}, lambda a: {"p": a[1], "c": a[2]})
    many.case(lambda: tristimulus.excitation_purity(sel, white_of, CMFS),
              [colour.excitation_purity(p, w, CMFS) for p, w in zip(sel, white_of)])
    # (h, w, 2) colours against one white: the shape is kept.
    grid = sel[:60].reshape(6, 10, 2)
    _, gp, gc = colour.dominant_wavelength(grid, D65, CMFS)
    many.case(lambda: tristimulus.dominant_wavelength(grid, D65, CMFS), {"p": gp, "c": gc},
              lambda a: {"p": a[1], "c": a[2]} if a[1].shape == (6, 10, 2) else {})
    many.note = f"{len(sel)} points, whites D65, D50, A in turn; a (6, 10, 2) grid"
    rows.append(many)

    errors = Row("dominant_wavelength at the white point, with the white outside, and NaN",
                 "errors, not values (colour-science returns 360 nm and NaN points at the "
                 "white)", EXACT, kind="independent")
    errors.case(lambda: tristimulus.dominant_wavelength(D65, D65), None,
                error="is the white point itself")
    errors.case(lambda: tristimulus.dominant_wavelength([0.3, 0.3], [0.9, 0.9]), None,
                error="not strictly inside the spectral locus")
    errors.case(lambda: tristimulus.dominant_wavelength([np.nan, 0.3], D65), None,
                error="not finite")
    errors.case(lambda: tristimulus.complementary_wavelength([[0.3, 0.3], list(D65)], D65),
                None, error="at index [1]")
    errors.case(lambda: tristimulus.colorimetric_purity([0.2, 0.0], D65), None,
                error="y is 0")
    errors.case(lambda: tristimulus.excitation_purity([0.3, 0.3, 0.3], D65), None,
                error="last axis has 2 values")
    errors.case(lambda: locus.dominant([0.3, 0.3], [0.9, 0.9]), None,
                error="not strictly inside the spectral locus")
    rows.append(errors)
    return rows


def point_in_polygon(p, poly):
    """Crossing number, numpy-free and independent of tristimulus."""
    x, y = p
    inside = False
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            if x < x1 + (y - y1) / (y2 - y1) * (x2 - x1):
                inside = not inside
    return inside


def distance_to_polygon(p, poly):
    best = np.inf
    n = len(poly)
    for i in range(n):
        a, b = np.array(poly[i]), np.array(poly[(i + 1) % n])
        t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
        best = min(best, np.hypot(*(p - (a + t * (b - a)))))
    return best


def crossing_number_many(pts, poly):
    """Vectorised crossing number of many points in one polygon."""
    x, y = pts[:, 0], pts[:, 1]
    inside = np.zeros(len(pts), dtype=bool)
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        straddle = (y1 > y) != (y2 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = x1 + (y - y1) / (y2 - y1) * (x2 - x1)
        inside ^= straddle & (x < xc)
    return inside


def shoelace(v):
    v = np.asarray(v)
    x, y = v[:, 0], v[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def geometry_rows(Row):
    rows = []
    xy_s = locus_xy()
    locus = chromaticity.SpectralLocus(CMFS)

    # The locus itself: the CMFs' xy as colour computes them.
    points = Row("SpectralLocus points, wavelengths and line of purples",
                 "colour.XYZ_to_xy(MSDS_CMFS[observer].values) and its wavelengths", ULP)
    for name in (OBS2, OBS10, "CIE 2015 2 Degree Standard Observer",
                 "CIE 2015 10 Degree Standard Observer"):
        cmfs = MSDS_CMFS[name]
        want = colour.XYZ_to_xy(cmfs.values)
        points.case(lambda c=cmfs: chromaticity.SpectralLocus(c).points(), want)
        points.case(lambda c=cmfs: chromaticity.SpectralLocus(c).wavelengths(), cmfs.wavelengths)
        points.case(lambda c=cmfs: chromaticity.SpectralLocus(c).line_of_purples(),
                    [want[0], want[-1]])
    # By name, as colour names it (the built-in table, the same numbers).
    points.case(lambda: chromaticity.SpectralLocus(OBS2).points(), xy_s)
    points.note = ("CIE 1931 2°, 1964 10°, 2015 2° and 10° from colour's MSDS_CMFS objects, "
                   "and CIE 1931 2° by name")
    rows.append(points)

    poly = Row("SpectralLocus polygon (the locus closed by the line of purples)",
               "the shoelace formula in numpy on colour's XYZ_to_xy of the CMFs; vertices "
               "against the same xy", SAME_ALGORITHM, kind="independent")
    for name in (OBS2, OBS10):
        cmfs = MSDS_CMFS[name]
        want = colour.XYZ_to_xy(cmfs.values)
        poly.case(lambda c=cmfs: chromaticity.SpectralLocus(c).polygon().vertices(), want)
        poly.case(lambda c=cmfs: chromaticity.SpectralLocus(c).polygon().area(), shoelace(want))
    # The midpoints of the line of purples and the ends are on the boundary.
    ends = np.array([xy_s[0], xy_s[-1], (xy_s[0] + xy_s[-1]) / 2, 0.3 * xy_s[0] + 0.7 * xy_s[-1]])
    poly.case(lambda: locus.polygon().contains(ends), [chromaticity.BOUNDARY] * len(ends))
    rows.append(poly)

    white = Row("SpectralLocus.check_white (a white must be strictly inside the locus)",
                "the white itself for real whites; errors on the locus, outside and for NaN",
                EXACT, kind="independent")
    for k in ("D65", "D50", "A", "E", "FL2"):
        w = np.array(CCS_ILLUMINANTS[OBS2][k], dtype=float)
        white.case(lambda w=w: locus.check_white(w), w)
    white.case(lambda: locus.check_white(xy_s[200]), None, error="not strictly inside")
    white.case(lambda: locus.check_white([0.9, 0.9], "working white"), None,
               error="working white")
    white.case(lambda: locus.check_white([np.nan, 0.3]), None, error="not finite")
    white.case(lambda: locus.check_white([[0.3, 0.3], [0.31, 0.32]]), None,
               error="one xy pair")
    rows.append(white)

    contains = Row("SpectralLocus.contains (point in the visible gamut)",
                   "crossing number in Python on the same polygon (colour's "
                   "is_within_visible_spectrum asks about the XYZ object-colour solid, "
                   "another question)", EXACT, kind="independent")
    pts = RNG.uniform([0.0, 0.0], [0.74, 0.84], (400, 2))
    pts = np.array([p for p in pts if distance_to_polygon(p, xy_s) > 1e-9])
    want = [1.0 if point_in_polygon(p, xy_s) else 0.0 for p in pts]
    contains.case(lambda: locus.contains(pts), want,
                  lambda a: (np.asarray(a) == chromaticity.INSIDE).astype(float))
    contains.case(lambda: locus.contains(pts), [1.0 - w for w in want],
                  lambda a: (np.asarray(a) == chromaticity.OUTSIDE).astype(float))
    # Vertices and edge midpoints are on the boundary.
    edge = np.array([xy_s[i].tolist() for i in range(0, len(xy_s), 37)] + [
        ((xy_s[0] + xy_s[-1]) / 2).tolist()])
    contains.case(lambda: locus.contains(edge), [1.0] * len(edge),
                  lambda a: (np.asarray(a) == chromaticity.BOUNDARY).astype(float))
    # One point: a Python int; NaN is outside.
    contains.case(lambda: locus.contains([0.3127, 0.329]), [chromaticity.INSIDE],
                  lambda a: [a] if isinstance(a, int) else [])
    contains.case(lambda: locus.contains([np.nan, 0.3]), [chromaticity.OUTSIDE])
    contains.note = (f"{len(pts)} random points (none within 1e-9 of the edge), {len(edge)} "
                     "on it, one point, NaN")
    rows.append(contains)

    spaces = ["sRGB", "Display P3", "ITU-R BT.2020", "Adobe RGB (1998)", "ProPhoto RGB",
              "ACEScg", "DCI-P3", "NTSC (1953)"]
    area = Row("Polygon.area of RGB gamuts in xy and u'v' and of the locus",
               "the shoelace formula in numpy", SAME_ALGORITHM, kind="independent")
    for s in spaces:
        p = RGB_COLOURSPACES[s].primaries
        uv = colour.xy_to_Luv_uv(p)
        for verts in (p, uv):
            area.case(lambda v=verts: chromaticity.Polygon(v).area(), shoelace(verts))
    area.case(lambda: chromaticity.Polygon(xy_s).area(), shoelace(xy_s))
    rows.append(area)

    props = Row("Polygon.signed_area, is_convex, contains, clip_to_convex, intersection_area",
                "closed forms: orientation signs, convexity by construction, exact overlaps "
                "of squares, a gamut inside another", SAME_ALGORITHM, kind="independent")
    srgb = RGB_COLOURSPACES["sRGB"].primaries
    bt2020 = RGB_COLOURSPACES["ITU-R BT.2020"].primaries
    # sRGB's primaries R, G, B run counter-clockwise: positive; reversed, negative.
    props.case(lambda: chromaticity.Polygon(srgb).signed_area(), shoelace(srgb))
    props.case(lambda: chromaticity.Polygon(srgb[::-1]).signed_area(), -shoelace(srgb))
    props.case(lambda: [chromaticity.Polygon(srgb).is_convex(),
                        chromaticity.Polygon(bt2020).is_convex()], [1.0, 1.0])
    star = np.array([[np.cos(a), np.sin(a)] for a in np.arange(5) * 4 * np.pi / 5])
    props.case(lambda: [chromaticity.Polygon(star).is_convex()], [0.0])
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    moved = square + [0.5, 0.25]
    props.case(lambda: chromaticity.Polygon(square).intersection_area(moved), 0.5 * 0.75)
    props.case(lambda: chromaticity.Polygon(square).clip_to_convex(moved).area(), 0.5 * 0.75)
    props.case(lambda: chromaticity.Polygon(square).clip_to_convex(square + 5.0), [1.0],
               lambda a: [1.0 if a is None else 0.0])
    props.case(lambda: chromaticity.Polygon(srgb).intersection_area(bt2020), shoelace(srgb))
    props.case(lambda: chromaticity.Polygon(srgb).coverage_by(chromaticity.Polygon(bt2020)), 1.0)
    centroid = srgb.mean(axis=0)
    props.case(lambda: chromaticity.Polygon(srgb).contains(np.vstack([srgb, [centroid],
                                                                       [[0.9, 0.9]]])),
               [chromaticity.BOUNDARY] * 3 + [chromaticity.INSIDE, chromaticity.OUTSIDE])
    props.case(lambda: chromaticity.Polygon(srgb).clip_to_convex(star), None,
               error="must be convex")
    props.case(lambda: chromaticity.Polygon(star).coverage_by(star), None,
               error="neither polygon is convex")
    props.case(lambda: chromaticity.Polygon([[0.1, 0.1], [0.2, 0.2]]), None,
               error="3 or more vertices")
    props.case(lambda: chromaticity.Polygon([[0.1, 0.1], [0.2, np.nan], [0.3, 0.1]]), None,
               error="all finite")
    rows.append(props)

    coverage = Row("Polygon.coverage_by (e.g. Display P3 by Rec.2020)",
                   "Monte Carlo in numpy, 10^6 points, fixed seed", MONTE_CARLO_COVERAGE,
                   kind="independent", scaled_only=True,
                   bound="five binomial standard errors of 10^6 samples (≤ 5e-4 each)")
    mc = np.random.default_rng(7)
    for a_name, b_name in [("Display P3", "ITU-R BT.2020"), ("ITU-R BT.2020", "Display P3"),
                           ("sRGB", "Display P3"), ("Adobe RGB (1998)", "Display P3"),
                           ("ProPhoto RGB", "ITU-R BT.2020")]:
        a = RGB_COLOURSPACES[a_name].primaries
        b = RGB_COLOURSPACES[b_name].primaries
        # Uniform points in triangle a; the fraction inside b.
        r1, r2 = mc.uniform(size=(2, 1_000_000))
        s = np.sqrt(r1)
        pts = ((1 - s)[:, None] * a[0] + (s * (1 - r2))[:, None] * a[1]
               + (s * r2)[:, None] * a[2])

        def inside_triangle(p, t):
            def side(q0, q1):
                return (q1[0] - q0[0]) * (p[:, 1] - q0[1]) - (q1[1] - q0[1]) * (p[:, 0] - q0[0])
            d = [side(t[0], t[1]), side(t[1], t[2]), side(t[2], t[0])]
            return ((d[0] >= 0) & (d[1] >= 0) & (d[2] >= 0)) | ((d[0] <= 0) & (d[1] <= 0) & (d[2] <= 0))

        frac = float(np.mean(inside_triangle(pts, b)))
        coverage.case(lambda a=a, b=b: chromaticity.Polygon(a).coverage_by(b), [frac])
    # Gamuts reaching outside the visible locus (ACES2065-1, ProPhoto RGB)
    # covered by the (not quite convex) locus polygon, points classified by
    # the crossing number.
    for name in ["ACES2065-1", "ProPhoto RGB"]:
        a = RGB_COLOURSPACES[name].primaries
        r1, r2 = mc.uniform(size=(2, 400_000))
        s = np.sqrt(r1)
        pts = ((1 - s)[:, None] * a[0] + (s * (1 - r2))[:, None] * a[1]
               + (s * r2)[:, None] * a[2])
        inside = crossing_number_many(pts, xy_s)
        coverage.case(lambda a=a: chromaticity.Polygon(a).coverage_by(locus.polygon()),
                      [float(np.mean(inside))])
    coverage.note = ("5 gamut pairs (10^6 points) and 2 gamuts by the visible locus "
                     "(4×10^5 points)")
    rows.append(coverage)

    clip = Row("chromaticity.clip_to_gamut (onto the sRGB triangle towards D65)",
               "numpy: the ray from the white meets the nearest edge", INTERSECTION,
               kind="independent")
    tri = RGB_COLOURSPACES["sRGB"].primaries
    outside = np.array([p for p in RNG.uniform([0.05, 0.02], [0.72, 0.8], (200, 2))
                        if not point_in_polygon(p, tri) and distance_to_polygon(p, tri) > 1e-9])
    want = []
    for p in outside:
        d = p - D65
        best = None
        for i in range(3):
            a, b = tri[i], tri[(i + 1) % 3]
            e = b - a
            den = d[0] * e[1] - d[1] * e[0]
            if den == 0:
                continue
            w = a - D65
            t = (w[0] * e[1] - w[1] * e[0]) / den
            u = (w[0] * d[1] - w[1] * d[0]) / den
            if t > 0 and 0 <= u <= 1 and (best is None or t < best):
                best = t
        want.append((D65 + best * d).tolist())
    clip.case(lambda: chromaticity.clip_to_gamut(outside, D65, tri), want)
    clip.case(lambda: chromaticity.clip_to_gamut(outside, D65, chromaticity.Polygon(tri)), want)
    inner = np.array([[0.3, 0.3], [0.32, 0.35]])
    clip.case(lambda: chromaticity.clip_to_gamut(inner, D65, tri), inner)
    clip.case(lambda: chromaticity.clip_to_gamut([0.3, 0.3], [0.9, 0.9], tri), None,
              error="not inside the gamut")
    clip.case(lambda: chromaticity.clip_to_gamut([[0.3, 0.3], [np.nan, 0.3]], D65, tri), None,
              error="at index [1]")
    clip.note = f"{len(outside)} points outside sRGB, 2 inside (unchanged)"
    rows.append(clip)
    return rows


def uv_points(n=80):
    """(CCT, Duv) over 1,000–100,000 K and |Duv| ≤ 0.05, as uv on the locus
    colour-science's Ohno 2013 uses, and the CCTs they were made at."""
    t = np.exp(RNG.uniform(np.log(1000), np.log(100000), n))
    duv = RNG.uniform(-0.05, 0.05, n)
    duv[:10] = 0.0
    duv[10:20] = RNG.uniform(-0.002, 0.002, 10)
    return colour.temperature.CCT_to_uv_Ohno2013(np.column_stack([t, duv]), CMFS_OHNO), t


#: The stated CCT domains (K) of the methods that tristimulus refuses to
#: answer beyond (colour-science answers regardless): a point is compared
#: only when the CCT it was made at is 0.1 % inside, where the method's own
#: error cannot carry its answer across the edge; the points outside are
#: cases where an error is expected.
CCT_DOMAINS = {"robertson1968": (1e6 / 600, 1e6 / 10), "mccamy1992": (2000.0, 12500.0),
               "hernandez1999": (3000.0, 800000.0)}


def in_cct_domain(method, t):
    lo, hi = CCT_DOMAINS[method]
    return (t > lo * 1.001) & (t < hi / 1.001)


def outside_cct_domain(method, t):
    lo, hi = CCT_DOMAINS[method]
    return (t < lo / 1.001) | (t > hi * 1.001)


def temperature_rows(Row):
    rows = []
    uv, t_made = uv_points()
    xy = colour.UCS_uv_to_xy(uv)
    ohno = Row("uv_to_CCT Ohno 2013 (colour-science's table and solution)",
               "colour.temperature.uv_to_CCT_Ohno2013 (CIE 1931 2°, 360–780 nm)",
               OHNO_PARABOLA, bound="the parabola's conditioning: distance rounding (1e-17) "
               "times about 1e7; measured 1.9e-9 of T")
    want = colour.temperature.uv_to_CCT_Ohno2013(uv, CMFS_OHNO)
    ohno.case(lambda: tristimulus.uv_to_CCT(uv), want)
    ohno.case(lambda: tristimulus.uv_to_CCT(uv, "Ohno 2013", cmfs=CMFS_OHNO), want)
    ohno.case(lambda: tristimulus.uv_to_CCT(uv, method="ohno2013", start=1000, end=100000,
                                            spacing=1.001), want)
    ohno.case(lambda: tristimulus.uv_to_CCT(uv.reshape(8, 10, 2)), want.reshape(8, 10, 2),
              lambda a: a if a.shape == (8, 10, 2) else [])
    ohno.case(lambda: tristimulus.uv_to_CCT(uv.astype(np.float32)),
              colour.temperature.uv_to_CCT_Ohno2013(uv.astype(np.float32), CMFS_OHNO))
    ohno.note = ("1,000–100,000 K, |Duv| ≤ 0.05, both solutions (triangular below 0.002); "
                 "default locus, colour's CMFs passed, colour's aliases and table keywords, "
                 "an (8, 10, 2) array, float32 input")
    rows.append(ohno)

    true = Row("uv_to_CCT Planck 1900 (the true CCT, the nearest locus point)",
               "scipy brentq on (c(T) − p)·c′(T), c = colour's CCT_to_uv_Planck1900",
               TRUE_CCT)
    sample = uv[::4]
    want = []
    for p in sample:
        # The nearest point: the root of g(T) = (c(T) − p)·c′(T), with c′ by a
        # central difference (its error only tilts c′ by O(h²)).
        def g(t, p=p):
            h = t * 1e-5
            c0 = CCT_to_uv_Planck1900(np.array([t - h, t, t + h]), CMFS_OHNO)
            return float(np.dot(c0[1] - p, (c0[2] - c0[0]) / (2 * h)))
        guess = colour.temperature.uv_to_CCT_Ohno2013(p, CMFS_OHNO)[0]
        want.append(scipy.optimize.brentq(g, guess * 0.995, guess * 1.005, xtol=1e-12 * guess,
                                          rtol=1e-15))
    true.case(lambda: tristimulus.uv_to_CCT(sample, "Planck 1900"), want)
    rows.append(true)

    planck_nm = Row("uv_to_CCT Planck 1900 against colour-science's Nelder–Mead",
                    "colour.uv_to_CCT(uv, 'Planck 1900')", NELDER_MEAD_XATOL)
    few = sample[:6]
    planck_nm.case(lambda: tristimulus.uv_to_CCT(few, "Planck 1900"),
                   colour.uv_to_CCT(few, "Planck 1900", cmfs=CMFS_OHNO))
    rows.append(planck_nm)

    ohno_inv = Row("CCT_to_uv Ohno 2013 (offset along the locus normal)",
                   "colour's CCT_to_uv_Planck1900 and its normal by a central difference",
                   OHNO_NORMAL, bound="the central difference's tilt of the normal: measured "
                   "4.1e-9 relative")
    td = np.column_stack([np.exp(RNG.uniform(np.log(1000), np.log(100000), 40)),
                          RNG.uniform(-0.05, 0.05, 40)])
    want = []
    for t, duv in td:
        h = t * 1e-6
        c = CCT_to_uv_Planck1900(np.array([t - h, t, t + h]), CMFS_OHNO)
        d = (c[2] - c[0]) / np.hypot(*(c[2] - c[0]))
        want.append([c[1][0] + duv * d[1], c[1][1] - duv * d[0]])
    ohno_inv.case(lambda: tristimulus.CCT_to_uv(td), want)
    ohno_inv.case(lambda: tristimulus.CCT_to_uv(td, "Ohno 2013", cmfs=CMFS_OHNO), want)
    theirs = colour.temperature.CCT_to_uv_Ohno2013(td, CMFS_OHNO)
    chord_gap = float(np.max(np.abs(theirs - np.array(want))))
    ohno_inv.note = (f"colour-science's CCT_to_uv_Ohno2013 takes the normal from the chord to "
                     f"CCT + 0.01 K and lands up to {chord_gap:.2g} in uv from the exact normal's point")
    rows.append(ohno_inv)

    planck = Row("CCT_to_uv Planck 1900 (uv of a blackbody)",
                 "colour.temperature.ohno2013.CCT_to_uv_Planck1900", SAME_ALGORITHM)
    ts = np.array([1000.0, 1500.0, 2856.0, 6504.0, 20000.0, 100000.0])
    planck.case(lambda: tristimulus.CCT_to_uv(ts, "Planck 1900"),
                CCT_to_uv_Planck1900(ts, CMFS_OHNO))
    cmfs10 = MSDS_CMFS[OBS10]
    planck.case(lambda: tristimulus.CCT_to_uv(ts, "Planck 1900", cmfs=cmfs10),
                CCT_to_uv_Planck1900(ts, cmfs10))
    planck.case(lambda: tristimulus.CCT_to_uv(6504.0, "Planck 1900"),
                CCT_to_uv_Planck1900(6504.0, CMFS_OHNO))
    planck.note = "CIE 1931 2° over 360–780 nm (the default) and CIE 1964 10° over 360–830 nm"
    rows.append(planck)

    rob = Row("uv_to_CCT Robertson 1968", "colour.temperature.uv_to_CCT_Robertson1968",
              SAME_ALGORITHM)
    inside = in_cct_domain("robertson1968", t_made)
    rob.case(lambda: tristimulus.uv_to_CCT(uv[inside], "Robertson 1968"),
             colour.temperature.uv_to_CCT_Robertson1968(uv[inside]))
    rows.append(rob)
    rob_inv = Row("CCT_to_uv Robertson 1968", "colour.temperature.CCT_to_uv_Robertson1968",
                  SAME_ALGORITHM)
    td_r = td.copy()
    td_r[:, 0] = np.clip(td_r[:, 0], 1700, 99000)
    rob_inv.case(lambda: tristimulus.CCT_to_uv(td_r, "robertson1968"),
                 colour.temperature.CCT_to_uv_Robertson1968(td_r))
    rows.append(rob_inv)

    for method, fn, name in [("McCamy 1992", colour.temperature.xy_to_CCT_McCamy1992,
                              "McCamy1992"),
                             ("Hernandez 1999", colour.temperature.xy_to_CCT_Hernandez1999,
                              "Hernandez1999")]:
        row = Row(f"xy_to_CCT {method}", f"colour.temperature.xy_to_CCT_{name}", SAME_ALGORITHM)
        inside = in_cct_domain(name.lower(), t_made)
        row.case(lambda m=method, p=xy[inside]: tristimulus.xy_to_CCT(p, m), fn(xy[inside]))
        rows.append(row)
    # Beyond each method's stated domain colour-science answers (clamped or
    # extrapolated); tristimulus must refuse, one point per case, with a
    # message naming the method.
    row = Row("CCT methods beyond their stated domains (errors expected)",
              "Robertson 1968 (1,666.7–100,000 K), McCamy 1992 (2,000–12,500 K), "
              "Hernández-Andrés 1999 (3,000–800,000 K); colour-science answers there",
              EXACT, kind="independent")
    calls = {"robertson1968": (lambda p: tristimulus.uv_to_CCT(p, "Robertson 1968"),
                               "outside the domain of Robertson (1968)"),
             "mccamy1992": (lambda p: tristimulus.xy_to_CCT(p, "McCamy 1992"),
                            "outside the domain of McCamy (1992)"),
             "hernandez1999": (lambda p: tristimulus.xy_to_CCT(p, "Hernandez 1999"),
                               "outside the domain of Hernández-Andrés")}
    for method in CCT_DOMAINS:
        points = uv if method == "robertson1968" else xy
        outside = points[outside_cct_domain(method, t_made)][:5]
        call, message = calls[method]
        for p in outside:
            row.case(lambda p=p, call=call: call(p), None, error=message)
    # Ohno 2013 far from the locus (colour: −2,803 K), CCT_to_uv and
    # CCT_to_xy outside their ranges, the inverse the library lacks, and
    # unknown names.
    row.case(lambda: tristimulus.uv_to_CCT(colour.xy_to_UCS_uv([0.45, 0.1])), None,
             error="outside the domain of Ohno (2013)")
    row.case(lambda: tristimulus.CCT_to_uv([500.0, 0.0]), None,
             error="outside the domain of Ohno (2013)")
    row.case(lambda: tristimulus.CCT_to_uv([6500.0, 0.06], "Robertson 1968"), None,
             error="outside the domain of Robertson (1968)")
    row.case(lambda: tristimulus.CCT_to_uv(20000.0, "Krystek 1985"), None,
             error="Krystek (1985)")
    row.case(lambda: tristimulus.CCT_to_uv(-5.0, "Planck 1900"), None,
             error="positive, finite temperature")
    row.case(lambda: tristimulus.CCT_to_xy(1000.0, "Kang 2002"), None,
             error="Kang et al. (2002)")
    row.case(lambda: tristimulus.CCT_to_xy([5000.0, 30000.0]), None, error="at index [1]")
    row.case(lambda: tristimulus.CCT_to_xy(5000.0, "McCamy 1992"), None,
             error="no inverse in the library")
    row.case(lambda: tristimulus.uv_to_CCT([0.2, 0.3], "Ohno 2014"), None,
             error="unknown method")
    row.case(lambda: tristimulus.uv_to_CCT([0.2, 0.3], spacing=1.01), None,
             error="other tables are not supported")
    row.case(lambda: tristimulus.uv_to_CCT([0.2, 0.3], colour="x"), None,
             error="unexpected keyword argument")
    row.case(lambda: tristimulus.xy_to_CCT([np.nan, 0.3]), None, error="not finite")
    row.note = ("5 points beyond each stated domain, plus Ohno 2013 far from the locus, the "
                "inverse methods' ranges, McCamy's missing inverse, unknown names")
    rows.append(row)

    # The closed-form forward formulas, and their inverses against Nelder–Mead.
    t_kang = np.exp(RNG.uniform(np.log(1700), np.log(24000), 30))
    kang = Row("CCT_to_xy Kang 2002", "colour.temperature.CCT_to_xy_Kang2002", SAME_ALGORITHM)
    kang.case(lambda: tristimulus.CCT_to_xy(t_kang, "Kang 2002"),
              colour.temperature.CCT_to_xy_Kang2002(t_kang))
    rows.append(kang)
    t_d = np.exp(RNG.uniform(np.log(4100), np.log(24000), 30))
    cie_d = Row("CCT_to_xy CIE Illuminant D Series", "colour.temperature.CCT_to_xy_CIE_D",
                SAME_ALGORITHM)
    cie_d.case(lambda: tristimulus.CCT_to_xy(t_d), colour.temperature.CCT_to_xy_CIE_D(t_d))
    cie_d.case(lambda: tristimulus.CCT_to_xy(t_d, "daylight"),
               colour.CCT_to_xy(t_d, "daylight"))
    rows.append(cie_d)
    t_k = np.exp(RNG.uniform(np.log(1000), np.log(12000), 30))
    kry = Row("CCT_to_uv Krystek 1985", "colour.temperature.CCT_to_uv_Krystek1985",
              SAME_ALGORITHM)
    kry.case(lambda: tristimulus.CCT_to_uv(t_k, "Krystek 1985"),
             colour.temperature.CCT_to_uv_Krystek1985(t_k))
    rows.append(kry)
    for method, pts, fn, label in [
        ("Kang 2002", colour.temperature.CCT_to_xy_Kang2002(t_kang[:10])
         + RNG.normal(0, 1e-3, (10, 2)), colour.temperature.xy_to_CCT_Kang2002, "Kang2002"),
        ("CIE Illuminant D Series", colour.temperature.CCT_to_xy_CIE_D(t_d[:10])
         + RNG.normal(0, 1e-3, (10, 2)), colour.temperature.xy_to_CCT_CIE_D, "CIE_D"),
        ("Krystek 1985", colour.temperature.CCT_to_uv_Krystek1985(t_k[:10])
         + RNG.normal(0, 1e-3, (10, 2)), colour.temperature.uv_to_CCT_Krystek1985, "Krystek1985"),
    ]:
        krystek = method == "Krystek 1985"
        row = Row(f"{'uv' if krystek else 'xy'}_to_CCT {method} (the inverse, CCT of a "
                  "chromaticity)",
                  f"colour.temperature.{'uv' if krystek else 'xy'}_to_CCT_{label} "
                  "(Nelder–Mead)", NELDER_MEAD_XATOL)
        if krystek:
            row.case(lambda p=pts: tristimulus.uv_to_CCT(p, "Krystek 1985"), fn(pts))
        else:
            row.case(lambda p=pts, m=method: tristimulus.xy_to_CCT(p, m), fn(pts))
        row.note = "points 1e-3 off the curve; colour-science's answer is Nelder–Mead's"
        rows.append(row)
    return rows


def radiometry_rows(Row):
    """Solid angles and closed-form irradiances against scipy quadrature
    (no colour-science counterpart: independent references), photometric
    values against colour-science, hemisphere integrals against closed
    forms."""
    import scipy.integrate
    rows = []
    row = Row("radiometry.cone, triangle, polygon, rectangle (solid angles)",
              "scipy dblquad of sin θ dθ dφ and of d·dA/r³ (independent)", QUADRATURE,
              kind="independent")
    opts = dict(epsabs=1e-13, epsrel=1e-12)
    thetas = [1e-3, 0.3, 1.0, np.pi / 2, 2.5, np.pi]
    cones = []
    for theta in thetas:
        want, _ = scipy.integrate.dblquad(lambda t, p: np.sin(t), 0, 2 * np.pi, 0, theta, **opts)
        cones.append(want)
        row.case(lambda theta=theta: radiometry.cone(theta), [want])
    row.case(lambda: radiometry.cone(np.array(thetas)), cones)
    rects = []
    for w, h, d in [(1.0, 1.0, 1.0), (2.0, 0.5, 0.3), (0.1, 0.2, 5.0), (4.0, 4.0, 0.2)]:
        # Ω = ∫∫ d / (x² + y² + d²)^{3/2} dx dy over the rectangle.
        want, _ = scipy.integrate.dblquad(lambda y, x: d / (x * x + y * y + d * d) ** 1.5,
                                          -w / 2, w / 2, -h / 2, h / 2, **opts)
        rects.append(((w, h, d), want))
        row.case(lambda w=w, h=h, d=d: radiometry.rectangle(w, h, d), [want])
        corners = [[-w / 2, -h / 2, d], [w / 2, -h / 2, d], [w / 2, h / 2, d], [-w / 2, h / 2, d]]
        row.case(lambda c=corners: radiometry.polygon(c), [want])
    # Broadcast: the four rectangles' sides and distances as arrays.
    sides = np.array([r[0] for r in rects])
    row.case(lambda: radiometry.rectangle(sides[:, 0], sides[:, 1], sides[:, 2]),
             [r[1] for r in rects])
    # The triangle (1,0,1), (0,1,1), (0,0,1) on the plane z = 1.
    want, _ = scipy.integrate.dblquad(lambda y, x: 1 / (x * x + y * y + 1) ** 1.5,
                                      0, 1, 0, lambda x: 1 - x, **opts)
    row.case(lambda: radiometry.triangle([1, 0, 1], [0, 1, 1], [0, 0, 1]), [want])
    # Many triangles at once, one shared vertex broadcast.
    row.case(lambda: radiometry.triangle([[1, 0, 1], [2, 0, 2]], [[0, 1, 1], [0, 2, 2]],
                                         [0, 0, 1]), [want, want])
    row.note = "cones 1e-3 rad to π (one by one and as an array), rectangles and their " \
               "polygons, a triangle (and broadcast)"
    rows.append(row)

    row = Row("radiometry.disk_irradiance, sphere_irradiance, lambertian_exitance",
              "scipy dblquad of L cos θ dω over the source (independent)", QUADRATURE,
              kind="independent")
    for l, r, d in [(1.0, 1.0, 1.0), (10.0, 0.2, 3.0), (2.0, 5.0, 0.5)]:
        top = np.arctan2(r, d)
        want, _ = scipy.integrate.dblquad(lambda t, p: l * np.cos(t) * np.sin(t), 0, 2 * np.pi,
                                          0, top, **opts)
        row.case(lambda l=l, r=r, d=d: radiometry.disk_irradiance(l, r, d), [want])
    for l, r, d in [(1.0, 1.0, 2.0), (3.0, 0.5, 0.6)]:
        top = np.arcsin(r / d)
        want, _ = scipy.integrate.dblquad(lambda t, p: l * np.cos(t) * np.sin(t), 0, 2 * np.pi,
                                          0, top, **opts)
        row.case(lambda l=l, r=r, d=d: radiometry.sphere_irradiance(l, r, d), [want])
    want, _ = scipy.integrate.dblquad(lambda t, p: 2.0 * np.cos(t) * np.sin(t), 0, 2 * np.pi,
                                      0, np.pi / 2, **opts)
    row.case(lambda: radiometry.lambertian_exitance(2.0), [want])
    rows.append(row)

    point = Row("radiometry.point_source_irradiance and point_source_illuminance",
                "the inverse-square and cosine laws, I cos θ / d², in numpy", SAME_ALGORITHM,
                kind="independent")
    i_s = np.array([1.0, 4.0, 100.0, 0.5])
    d_s = np.array([1.0, 2.0, 10.0, 0.25])
    th = np.array([0.0, 0.5, 1.2, np.pi / 2 + 0.3])
    want = i_s * np.maximum(np.cos(th), 0.0) / d_s ** 2
    point.case(lambda: radiometry.point_source_irradiance(i_s, d_s, th), want)
    point.case(lambda: radiometry.point_source_illuminance(i_s, d_s, th), want)
    point.case(lambda: radiometry.point_source_irradiance(i_s, d_s), i_s / d_s ** 2)
    point.note = "the last angle is past π/2 (source behind the surface: 0)"
    rows.append(point)

    errors = Row("radiometry functions refuse what has no meaning (errors expected)",
                 "the library's stated domains", EXACT, kind="independent")
    for call, message in [
        (lambda: radiometry.cone(-0.1), "must be in [0, π]"),
        (lambda: radiometry.cone([0.1, 4.0]), "at index [1]"),
        (lambda: radiometry.rectangle(0.0, 1.0, 1.0), "must be positive and finite"),
        (lambda: radiometry.triangle([0, 0, 0], [0, 1, 1], [1, 0, 1]), "away from the viewpoint"),
        (lambda: radiometry.polygon([[0, 0, 1], [1, 0, 1]]), "at least 3 vertices"),
        (lambda: radiometry.sphere_irradiance(1.0, 2.0, 1.0), "0 < r ≤ d"),
        (lambda: radiometry.disk_irradiance(-1.0, 1.0, 1.0), "non-negative"),
        (lambda: radiometry.point_source_irradiance(1.0, 1.0, 4.0), "must be in [0, π]"),
        (lambda: radiometry.lambertian_exitance(1e308), "not finite"),
        (lambda: radiometry.monochromatic(1.0, 900.0), "V(λ) is tabulated"),
        (lambda: radiometry.monochromatic(-1.0, 555.0), "non-negative"),
        (lambda: radiometry.monochromatic(1.0, 555.0, "mesopic"), "photopic"),
        (lambda: radiometry.spectral_luminous_efficacy(([500, 600], [0.0, 0.0])), "integral is 0"),
        (lambda: radiometry.sample_cosine([0.5, 1.5]), "in [0, 1]"),
        (lambda: radiometry.stratified(lambda w: w[:, 2], 1), "between 2 and 2^30"),
        (lambda: radiometry.halton(lambda w: w[:, 2], 10**9), "integrand evaluations"),
        (lambda: radiometry.cosine_weighted(lambda w: w[:1, 2], 100), "returned 1 values"),
        (lambda: radiometry.gauss_legendre_product(lambda w: w[:, 2], 1, 8), "between 2 and 4096"),
    ]:
        errors.case(call, None, error=message)
    rows.append(errors)

    photo = Row("radiometry.monochromatic, spectral_luminous, spectral_luminous_efficacy",
                "colour's SDS_LEFS × K_m, colour.luminous_flux, colour.luminous_efficacy",
                SAME_ALGORITHM)
    lef = SDS_LEFS["CIE 1924 Photopic Standard Observer"]
    scot = SDS_LEFS["CIE 1951 Scotopic Standard Observer"]
    wl = np.array([380.0, 450.5, 507.0, 555.0, 600.0, 700.0, 780.0])
    power = np.array([1.0, 2.0, 0.5, 1.0, 3.0, 10.0, 1.0])
    photo.case(lambda: radiometry.monochromatic(power, wl), 683.0 * power * lef[wl])
    photo.case(lambda: radiometry.monochromatic(power, wl, "scotopic"),
               1700.0 * power * scot[wl])
    sds = [colour.SDS_ILLUMINANTS["D65"], colour.SDS_ILLUMINANTS["A"],
           colour.sd_blackbody(3000, colour.SpectralShape(380, 780, 5))]
    for sd in sds:
        photo.case(lambda sd=sd: radiometry.spectral_luminous(sd), colour.luminous_flux(sd))
        photo.case(lambda sd=sd: radiometry.spectral_luminous(sd, "scotopic"),
                   colour.luminous_flux(sd, scot, 1700.0))
        photo.case(lambda sd=sd: radiometry.spectral_luminous_efficacy(sd),
                   colour.luminous_efficacy(sd))
    photo.note = "7 wavelengths (photopic and scotopic); D65, A and a 3000 K blackbody"
    rows.append(photo)

    total = Row("radiometry.spectral_total (∫ Q_λ dλ)", "numpy's trapezoid over the same "
                "samples", SAME_ALGORITHM, kind="independent")
    for sd in sds:
        total.case(lambda sd=sd: radiometry.spectral_total(sd),
                   np.trapezoid(sd.values, sd.wavelengths) if hasattr(np, "trapezoid")
                   else np.trapz(sd.values, sd.wavelengths))
    total.case(lambda: radiometry.spectral_total(([550.0, 555.0, 560.0], [1.0, 1.0, 1.0])), 10.0)
    rows.append(total)

    dirs = Row("radiometry.direction, sample_cosine, sample_uniform_sphere",
               "the closed forms in numpy: (sin θ cos φ, sin θ sin φ, cos θ); Malley's disk "
               "lift; z = 1 − 2u₀ on the sphere", SAME_ALGORITHM, kind="independent")
    theta = RNG.uniform(0, np.pi / 2, 50)
    phi = RNG.uniform(0, 2 * np.pi, 50)
    dirs.case(lambda: radiometry.direction(theta, phi),
              np.column_stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi),
                               np.cos(theta)]))
    u = RNG.uniform(0, 1, (50, 2))
    r = np.sqrt(u[:, 0])
    dirs.case(lambda: radiometry.sample_cosine(u),
              np.column_stack([r * np.cos(2 * np.pi * u[:, 1]), r * np.sin(2 * np.pi * u[:, 1]),
                               np.sqrt(1 - u[:, 0])]))
    z = 1 - 2 * u[:, 0]
    s = np.sqrt(1 - z * z)
    dirs.case(lambda: radiometry.sample_uniform_sphere(u),
              np.column_stack([s * np.cos(2 * np.pi * u[:, 1]), s * np.sin(2 * np.pi * u[:, 1]),
                               z]))
    rows.append(dirs)

    # ∫ cosⁿθ dω over the hemisphere = 2π / (n + 1).
    gl = Row("radiometry.gauss_legendre_product (∫ cosⁿθ dω)", "2π / (n + 1), closed form",
             GAUSS_LEGENDRE, kind="independent")
    mcr = Row("radiometry.stratified, halton, cosine_weighted, importance_sampled (∫ cosⁿθ dω)",
              "2π / (n + 1), closed form", MONTE_CARLO_INTEGRAL, kind="independent",
              bound="about three of the largest standard error the estimates report (printed in the note)")

    def uniform_sampler(u):
        d = radiometry.sample_uniform_sphere(u)
        return d, np.full(len(d), 1 / (4 * np.pi))

    def cosine_sampler(u):
        d = radiometry.sample_cosine(u)
        return d, d[:, 2] / np.pi

    worst_se = 0.0
    for n in (0, 1, 2, 4):
        exact = 2 * np.pi / (n + 1)
        f = (lambda w, n=n: w[:, 2] ** n)
        if n != 2:
            gl.case(lambda f=f: radiometry.gauss_legendre_product(f, 16, 8), [exact],
                    lambda e: [e[0]])
        calls = [lambda f=f: radiometry.stratified(f, 64, 7),
                 lambda f=f: radiometry.halton(f, 4096, 7),
                 lambda f=f: radiometry.importance_sampled(f, uniform_sampler, 400_000, 7)]
        if n != 0:
            # cos⁰ by cosine weighting has infinite variance (π / cos θ):
            # its standard error means nothing, so it is not asked.
            calls.append(lambda f=f: radiometry.cosine_weighted(f, 200_000, 7))
        for call in calls:
            worst_se = max(worst_se, call()[1] / exact)
            mcr.case(call, [exact], lambda e: [e[0]])
    # Cosine-weighted sampling of cos θ has zero variance: π to rounding,
    # and so has importance sampling with the cosine pdf.
    f1 = (lambda w: w[:, 2])
    gl.case(lambda: radiometry.cosine_weighted(f1, 100, 1), [np.pi], lambda e: [e[0]])
    gl.case(lambda: radiometry.importance_sampled(f1, cosine_sampler, 100, 1), [np.pi],
            lambda e: [e[0]])
    gl.note = ("cos⁰, cos¹, cos⁴ on 16 × 8 nodes; cos θ by cosine-weighted and cosine-pdf "
               "importance sampling (zero variance)")
    mcr.note = (f"cos⁰, cos¹, cos², cos⁴; 64² strata, 4096 Halton points × 8 shifts, "
                f"200,000 cosine-weighted (not cos⁰) and 400,000 uniform-sphere draws; the "
                f"largest reported "
                f"standard error is {worst_se:.2g} of the value")
    rows += [gl, mcr]
    return rows


def chromaticity_rows(Row):
    return (dominant_rows(Row) + geometry_rows(Row) + temperature_rows(Row)
            + radiometry_rows(Row))
