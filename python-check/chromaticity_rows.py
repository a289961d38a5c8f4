"""Rows for chromaticity geometry and colour temperature (issue 5).

harness.py hands this module its ``Row`` class (nothing here imports
harness.py, which runs as ``__main__``):

    rows += chromaticity_rows(Row)      # before run_rows

Dominant wavelength: colour-science returns the locus *sample* nearest the
intersection (snapped); tristimulus returns that (``snapped``) and the exact
wavelength interpolated along the locus segment the ray meets. The snapped
value and the intersection points are compared with colour-science; the
exact wavelength with an independent numpy intersection of the same ray
with the same polyline.
"""

from __future__ import annotations

import numpy as np
import colour
import scipy.optimize
from colour import CCS_ILLUMINANTS, MSDS_CMFS, RGB_COLOURSPACES
from colour.temperature.ohno2013 import CCT_to_uv_Planck1900

EXACT = 0.0
#: The same algorithm in f64, operations in another order.
SAME_ALGORITHM = 1e-12
#: A ray–segment intersection computed by another formula: the parameter's
#: relative rounding is a few ulps over the conditioning of the 2 × 2 solve,
#: which grows as the ray grazes a segment (the locus folds near 700 nm).
INTERSECTION = 1e-10
#: colour-science's inverses of Kang 2002, CIE D and Krystek 1985 stop
#: Nelder–Mead at xatol = 1e-4 (its default) and fatol = 1e-10: the CCT is
#: settled to about 1e-4 K, 2e-8 of 6,500 K; 1e-7 relative leaves a margin.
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

RNG = np.random.default_rng(20261216)
OBS2 = "CIE 1931 2 Degree Standard Observer"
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
    for inverse in (False, True):
        name = "complementary" if inverse else "dominant"
        fn = colour.complementary_wavelength if inverse else colour.dominant_wavelength
        snapped = Row(f"SpectralLocus::{name} snapped (colour-science's answer)",
                      f"colour.{name}_wavelength(xy, D65, CIE 1931 2°)", EXACT,
                      [f"SpectralLocus::{name}", "SpectralLocus::new", "SpectralLocus::against",
                       f"AgainstWhite::{name}"])
        points = Row(f"SpectralLocus::{name} intersection points",
                     f"colour.{name}_wavelength's xy_wl and xy_cwl", INTERSECTION,
                     [f"SpectralLocus::{name}"])
        exact = Row(f"SpectralLocus::{name} exact wavelength (along the locus segment)",
                    "numpy: the same ray intersected with the same polyline", INTERSECTION,
                    [f"SpectralLocus::{name}"])
        kept = []
        wl_c, xy_wl, xy_cwl = fn(np.array(pts), D65, CMFS)
        missed = 0
        for p, w, a, b in zip(pts, wl_c, xy_wl, xy_cwl):
            if not np.all(np.isfinite(a)):
                missed += 1
                continue
            kept.append((p, w, a, b))
        req = {"fn": "dominant", "xy": [k[0] for k in kept], "white": D65.tolist(),
               "inverse": inverse}
        snapped.case(req, [k[1] for k in kept], lambda a: [r["snapped"] for r in a])
        # Where the segment crosses the locus more than once (past 700 nm
        # the CIE 1931 locus folds back over itself, within 1e-7),
        # colour-science takes the smallest x and the smallest y of the
        # crossings separately; tristimulus the first crossing along the ray.
        single = [k for k in kept if hits(k[0], D65, xy_s, inverse) == 1
                  and (k[1] > 0 or hits(k[0], D65, xy_s, not inverse) == 1)]
        sreq = {"fn": "dominant", "xy": [k[0] for k in single], "white": D65.tolist(),
                "inverse": inverse}
        points.case(sreq, {"p": [k[2].tolist() for k in single],
                           "c": [k[3].tolist() for k in single]},
                    lambda a: {"p": [r["point"] for r in a], "c": [r["locus_point"] for r in a]})
        points.note = (f"{len(single)} of {len(kept)} points: where the ray crosses the folded "
                       "red end of the locus more than once, colour-science mixes the crossings' "
                       "coordinates (min x, min y); those are left to the exact-wavelength row")
        exact.case(req, [exact_wavelength(k[0], D65, xy_s, wl, inverse) for k in kept],
                   lambda a: [r["wavelength"] for r in a])
        snapped.note = (f"{len(kept)} points: inside, outside the locus, near the white, on "
                        "the locus, purples (negative wavelengths); colour-science finds no "
                        f"crossing (360 nm, NaN) for {missed} points lying on the locus, which "
                        "tristimulus answers (the point itself)")
        rows += [snapped, points, exact]
    purity = Row("SpectralLocus::excitation_purity and colorimetric_purity",
                 "colour.excitation_purity, colour.colorimetric_purity", SAME_ALGORITHM,
                 ["SpectralLocus::excitation_purity", "SpectralLocus::colorimetric_purity",
                  "AgainstWhite::excitation_purity", "AgainstWhite::colorimetric_purity"])
    _, xy_wl, _ = colour.dominant_wavelength(np.array(pts), D65, CMFS)
    good = [p for p, a in zip(pts, xy_wl) if p[1] > 1e-3 and np.all(np.isfinite(a))
            and hits(p, D65, xy_s) == 1]
    pe = colour.excitation_purity(np.array(good), D65, CMFS)
    pc = colour.colorimetric_purity(np.array(good), D65, CMFS)
    purity.case({"fn": "dominant", "xy": good, "white": D65.tolist()},
                {"e": pe.tolist(), "c": pc.tolist()},
                lambda a: {"e": [r["excitation_purity"] for r in a],
                           "c": [r["colorimetric_purity"] for r in a]})
    rows.append(purity)
    errors = Row("SpectralLocus::dominant at the white point and with the white outside",
                 "errors, not values (colour-science returns 360 nm and NaN points at the "
                 "white; NaN input, which JSON cannot carry, is a Rust unit test)", EXACT,
                 ["SpectralLocus::dominant"])
    for xy, white in [(D65.tolist(), D65.tolist()), ([0.3, 0.3], [0.9, 0.9])]:
        errors.case({"fn": "dominant", "xy": [xy], "white": white},
                    [1.0], lambda a: [1.0 if "error" in a[0] else 0.0])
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


def geometry_rows(Row):
    rows = []
    xy_s = locus_xy()
    contains = Row("SpectralLocus::contains (point in the visible gamut)",
                   "crossing number in Python on the same polygon (colour's "
                   "is_within_visible_spectrum asks about the XYZ object-colour solid, "
                   "another question)", EXACT, ["SpectralLocus::contains", "Polygon::contains"])
    pts = RNG.uniform([0.0, 0.0], [0.74, 0.84], (400, 2))
    pts = [p for p in pts if distance_to_polygon(p, xy_s) > 1e-9]
    want = [1.0 if point_in_polygon(p, xy_s) else 0.0 for p in pts]
    contains.case({"fn": "locus_contains", "xy": [list(p) for p in pts]}, want,
                  lambda a: [1.0 if c == "inside" else 0.0 for c in a])
    # Vertices and edge midpoints are on the boundary.
    edge = [xy_s[i].tolist() for i in range(0, len(xy_s), 37)] + [
        ((xy_s[0] + xy_s[-1]) / 2).tolist()]
    contains.case({"fn": "locus_contains", "xy": edge}, [1.0] * len(edge),
                  lambda a: [1.0 if c == "boundary" else 0.0 for c in a])
    contains.note = f"{len(pts)} random points (none within 1e-9 of the edge), {len(edge)} on it"
    rows.append(contains)

    spaces = ["sRGB", "Display P3", "ITU-R BT.2020", "Adobe RGB (1998)", "ProPhoto RGB",
              "ACEScg", "DCI-P3", "NTSC (1953)"]
    area = Row("Polygon::area of RGB gamuts in xy and u'v' and of the locus",
               "the shoelace formula in numpy", SAME_ALGORITHM, ["Polygon::area",
                                                              "Polygon::signed_area"])

    def shoelace(v):
        v = np.asarray(v)
        x, y = v[:, 0], v[:, 1]
        return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))

    for s in spaces:
        p = RGB_COLOURSPACES[s].primaries
        uv = colour.xy_to_Luv_uv(p)
        for verts in (p, uv):
            area.case({"fn": "polygon", "op": "area", "vertices": verts.tolist()}, shoelace(verts),
                      lambda a: a["area"])
    area.case({"fn": "polygon", "op": "area", "vertices": xy_s.tolist()}, shoelace(xy_s),
              lambda a: a["area"])
    rows.append(area)

    coverage = Row("Polygon::coverage_by (e.g. Display P3 by Rec.2020)",
                   "Monte Carlo in numpy, 10^6 points, fixed seed", MONTE_CARLO_COVERAGE,
                   ["Polygon::coverage_by", "Polygon::clip_to_convex",
                    "Polygon::intersection_area", "Polygon::is_convex"])
    coverage.scaled_only = True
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
        coverage.case({"fn": "polygon", "op": "coverage", "vertices": a.tolist(),
                       "other": b.tolist()}, [frac], lambda r: [r["coverage"]])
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
        coverage.case({"fn": "polygon", "op": "coverage", "vertices": a.tolist(),
                       "other": xy_s.tolist()}, [float(np.mean(inside))],
                      lambda r: [r["coverage"]])
    coverage.note = ("5 gamut pairs (10^6 points) and 2 gamuts by the visible locus "
                     "(4×10^5 points)")
    rows.append(coverage)

    clip = Row("chromaticity::clip_to_gamut (onto the sRGB triangle towards D65)",
               "numpy: the ray from the white meets the nearest edge", INTERSECTION,
               ["chromaticity::clip_to_gamut"])
    tri = RGB_COLOURSPACES["sRGB"].primaries
    outside = [p for p in RNG.uniform([0.05, 0.02], [0.72, 0.8], (200, 2))
               if not point_in_polygon(p, tri) and distance_to_polygon(p, tri) > 1e-9]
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
    clip.case({"fn": "polygon", "op": "clip", "vertices": tri.tolist(), "white": D65.tolist(),
               "xy": [list(p) for p in outside]}, want)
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
    ohno = Row("ohno2013::cct_duv (colour-science's table and solution)",
               "colour.temperature.uv_to_CCT_Ohno2013 (CIE 1931 2°, 360–780 nm)",
               OHNO_PARABOLA, ["ohno2013::cct_duv", "ohno2013::table",
                               "ohno2013::table_temperatures"])
    ohno.case({"fn": "cct", "method": "ohno2013", "points": uv.tolist()},
              colour.temperature.uv_to_CCT_Ohno2013(uv, CMFS_OHNO).tolist())
    ohno.note = "1,000–100,000 K, |Duv| ≤ 0.05, both solutions (triangular below 0.002)"
    rows.append(ohno)

    true = Row("ohno2013::cct_duv_refined (the true CCT, the nearest locus point)",
               "scipy brentq on (c(T) − p)·c′(T), c = colour's CCT_to_uv_Planck1900",
               TRUE_CCT, ["ohno2013::cct_duv_refined", "PlanckianLocus::nearest"])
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
    true.case({"fn": "cct", "method": "ohno2013-refined", "points": sample.tolist()}, want,
              lambda a: [r[0] for r in a])
    rows.append(true)

    ohno_inv = Row("ohno2013::uv_from_cct_duv (offset along the locus normal)",
                   "colour's CCT_to_uv_Planck1900 and its normal by a central difference",
                   OHNO_NORMAL, ["ohno2013::uv_from_cct_duv", "PlanckianLocus::uv_from"])
    td = np.column_stack([np.exp(RNG.uniform(np.log(1000), np.log(100000), 40)),
                          RNG.uniform(-0.05, 0.05, 40)])
    want = []
    chord_gap = 0.0
    for t, duv in td:
        h = t * 1e-6
        c = CCT_to_uv_Planck1900(np.array([t - h, t, t + h]), CMFS_OHNO)
        d = (c[2] - c[0]) / np.hypot(*(c[2] - c[0]))
        want.append([c[1][0] + duv * d[1], c[1][1] - duv * d[0]])
    ohno_inv.case({"fn": "cct_inverse", "method": "ohno2013", "values": td.tolist()}, want)
    theirs = colour.temperature.CCT_to_uv_Ohno2013(td, CMFS_OHNO)
    chord_gap = float(np.max(np.abs(theirs - np.array(want))))
    ohno_inv.note = (f"colour-science's CCT_to_uv_Ohno2013 takes the normal from the chord to "
                     f"CCT + 0.01 K and lands up to {chord_gap:.2g} in uv from the exact normal's point")
    rows.append(ohno_inv)

    planck = Row("PlanckianLocus::exact (uv of a blackbody)",
                 "colour.temperature.ohno2013.CCT_to_uv_Planck1900", SAME_ALGORITHM,
                 ["PlanckianLocus::exact", "PlanckianLocus::exact_with_derivative",
                  "PlanckianLocus::cie1931_ohno"])
    ts = [1000.0, 1500.0, 2856.0, 6504.0, 20000.0, 100000.0]
    planck.case({"fn": "planck_uv", "cct": ts},
                CCT_to_uv_Planck1900(np.array(ts), CMFS_OHNO).tolist(),
                lambda a: [r["uv"] for r in a])
    rows.append(planck)

    rob = Row("robertson1968::cct_duv", "colour.temperature.uv_to_CCT_Robertson1968",
              SAME_ALGORITHM, ["robertson1968::cct_duv"])
    inside = in_cct_domain("robertson1968", t_made)
    rob.case({"fn": "cct", "method": "robertson1968", "points": uv[inside].tolist()},
             colour.temperature.uv_to_CCT_Robertson1968(uv[inside]).tolist())
    rows.append(rob)
    rob_inv = Row("robertson1968::uv_from_cct_duv", "colour.temperature.CCT_to_uv_Robertson1968",
                  SAME_ALGORITHM, ["robertson1968::uv_from_cct_duv"])
    td_r = td.copy()
    td_r[:, 0] = np.clip(td_r[:, 0], 1700, 99000)
    rob_inv.case({"fn": "cct_inverse", "method": "robertson1968", "values": td_r.tolist()},
                 colour.temperature.CCT_to_uv_Robertson1968(td_r).tolist())
    rows.append(rob_inv)

    for method, fn, name in [("mccamy1992", colour.temperature.xy_to_CCT_McCamy1992, "McCamy1992"),
                             ("hernandez1999", colour.temperature.xy_to_CCT_Hernandez1999,
                              "Hernandez1999")]:
        row = Row(f"{method}::cct", f"colour.temperature.xy_to_CCT_{name}", SAME_ALGORITHM,
                  [f"{method}::cct"])
        inside = in_cct_domain(method, t_made)
        row.case({"fn": "cct", "method": method, "points": xy[inside].tolist()},
                 fn(xy[inside]).tolist())
        rows.append(row)
    # Beyond each method's stated domain colour-science answers (clamped or
    # extrapolated); tristimulus must refuse, one point per case.
    row = Row("CCT methods beyond their stated domains (errors expected)",
              "Robertson 1968 (1,666.7–100,000 K), McCamy 1992 (2,000–12,500 K), "
              "Hernández-Andrés 1999 (3,000–800,000 K); colour-science answers there",
              EXACT, ["robertson1968::cct_duv", "mccamy1992::cct", "hernandez1999::cct"])
    for method in CCT_DOMAINS:
        points = uv if method == "robertson1968" else xy
        outside = points[outside_cct_domain(method, t_made)][:5]
        row.case({"fn": "cct", "method": method, "points": outside.tolist()},
                 [1.0] * len(outside), lambda a: [1.0 if "error" in x else 0.0 for x in a])
    rows.append(row)

    # The closed-form forward formulas, and their inverses against Nelder–Mead.
    t_kang = np.exp(RNG.uniform(np.log(1700), np.log(24000), 30))
    kang = Row("kang2002::xy", "colour.temperature.CCT_to_xy_Kang2002", SAME_ALGORITHM,
               ["kang2002::xy"])
    kang.case({"fn": "cct_inverse", "method": "kang2002",
               "values": [[t, 0.0] for t in t_kang]},
              colour.temperature.CCT_to_xy_Kang2002(t_kang).tolist())
    rows.append(kang)
    t_d = np.exp(RNG.uniform(np.log(4100), np.log(24000), 30))
    cie_d = Row("cie_d::xy", "colour.temperature.CCT_to_xy_CIE_D", SAME_ALGORITHM, ["cie_d::xy"])
    cie_d.case({"fn": "cct_inverse", "method": "cie-d", "values": [[t, 0.0] for t in t_d]},
               colour.temperature.CCT_to_xy_CIE_D(t_d).tolist())
    rows.append(cie_d)
    t_k = np.exp(RNG.uniform(np.log(1000), np.log(12000), 30))
    kry = Row("krystek1985::uv", "colour.temperature.CCT_to_uv_Krystek1985", SAME_ALGORITHM,
              ["krystek1985::uv"])
    kry.case({"fn": "cct_inverse", "method": "krystek1985", "values": [[t, 0.0] for t in t_k]},
             colour.temperature.CCT_to_uv_Krystek1985(t_k).tolist())
    rows.append(kry)
    for method, pts, fn, label in [
        ("kang2002", colour.temperature.CCT_to_xy_Kang2002(t_kang[:10])
         + RNG.normal(0, 1e-3, (10, 2)), colour.temperature.xy_to_CCT_Kang2002, "Kang2002"),
        ("cie-d", colour.temperature.CCT_to_xy_CIE_D(t_d[:10]) + RNG.normal(0, 1e-3, (10, 2)),
         colour.temperature.xy_to_CCT_CIE_D, "CIE_D"),
        ("krystek1985", colour.temperature.CCT_to_uv_Krystek1985(t_k[:10])
         + RNG.normal(0, 1e-3, (10, 2)), colour.temperature.uv_to_CCT_Krystek1985, "Krystek1985"),
    ]:
        row = Row(f"{method} inverse (CCT of a chromaticity)",
                  f"colour.temperature.{'uv' if method == 'krystek1985' else 'xy'}_to_CCT_{label} "
                  "(Nelder–Mead)", NELDER_MEAD_XATOL, [f"{method.replace('-', '_')}::cct"])
        row.case({"fn": "cct", "method": method, "points": pts.tolist()}, fn(pts).tolist())
        row.note = "points 1e-3 off the curve; colour-science's answer is Nelder–Mead's"
        rows.append(row)
    return rows


#: scipy's dblquad (epsabs 1e-13, epsrel 1e-12 asked) on a smooth integrand
#: over a finite domain: it meets the request to about 1e-12 relative.
QUADRATURE = 1e-11


def radiometry_rows(Row):
    """Solid angles and closed-form irradiances against scipy quadrature
    (no colour-science counterpart: independent references)."""
    import scipy.integrate
    rows = []
    row = Row("solid_angle::cone, triangle, polygon, rectangle",
              "scipy dblquad of sin θ dθ dφ and of d·dA/r³ (independent)", QUADRATURE,
              ["solid_angle::cone", "solid_angle::triangle", "solid_angle::polygon",
               "solid_angle::rectangle"])
    opts = dict(epsabs=1e-13, epsrel=1e-12)
    for theta in [1e-3, 0.3, 1.0, np.pi / 2, 2.5, np.pi]:
        want, _ = scipy.integrate.dblquad(lambda t, p: np.sin(t), 0, 2 * np.pi, 0, theta, **opts)
        row.case({"fn": "solid_angle", "kind": "cone", "args": [theta]}, [want], lambda a: [a])
    for w, h, d in [(1.0, 1.0, 1.0), (2.0, 0.5, 0.3), (0.1, 0.2, 5.0), (4.0, 4.0, 0.2)]:
        # Ω = ∫∫ d / (x² + y² + d²)^{3/2} dx dy over the rectangle.
        want, _ = scipy.integrate.dblquad(lambda y, x: d / (x * x + y * y + d * d) ** 1.5,
                                          -w / 2, w / 2, -h / 2, h / 2, **opts)
        row.case({"fn": "solid_angle", "kind": "rectangle", "args": [w, h, d]}, [want],
                 lambda a: [a])
        corners = [[-w / 2, -h / 2, d], [w / 2, -h / 2, d], [w / 2, h / 2, d], [-w / 2, h / 2, d]]
        row.case({"fn": "solid_angle", "kind": "polygon", "args": sum(corners, [])}, [want],
                 lambda a: [a])
    # The triangle (1,0,1), (0,1,1), (0,0,1) on the plane z = 1.
    want, _ = scipy.integrate.dblquad(lambda y, x: 1 / (x * x + y * y + 1) ** 1.5,
                                      0, 1, 0, lambda x: 1 - x, **opts)
    row.case({"fn": "solid_angle", "kind": "triangle", "args": [1, 0, 1, 0, 1, 1, 0, 0, 1]},
             [want], lambda a: [a])
    row.note = "cones 1e-3 rad to π, rectangles and their polygons, a triangle"
    rows.append(row)

    row = Row("solid_angle::disk_irradiance and sphere_irradiance",
              "scipy dblquad of L cos θ dω over the source (independent)", QUADRATURE,
              ["solid_angle::disk_irradiance", "solid_angle::sphere_irradiance",
               "solid_angle::lambertian_exitance"])
    for l, r, d in [(1.0, 1.0, 1.0), (10.0, 0.2, 3.0), (2.0, 5.0, 0.5)]:
        top = np.arctan2(r, d)
        want, _ = scipy.integrate.dblquad(lambda t, p: l * np.cos(t) * np.sin(t), 0, 2 * np.pi,
                                          0, top, **opts)
        row.case({"fn": "solid_angle", "kind": "disk", "args": [l, r, d]}, [want], lambda a: [a])
    for l, r, d in [(1.0, 1.0, 2.0), (3.0, 0.5, 0.6)]:
        top = np.arcsin(r / d)
        want, _ = scipy.integrate.dblquad(lambda t, p: l * np.cos(t) * np.sin(t), 0, 2 * np.pi,
                                          0, top, **opts)
        row.case({"fn": "solid_angle", "kind": "sphere", "args": [l, r, d]}, [want], lambda a: [a])
    want, _ = scipy.integrate.dblquad(lambda t, p: 2.0 * np.cos(t) * np.sin(t), 0, 2 * np.pi,
                                      0, np.pi / 2, **opts)
    row.case({"fn": "solid_angle", "kind": "lambertian", "args": [2.0]}, [want], lambda a: [a])
    rows.append(row)
    return rows


def chromaticity_rows(Row):
    return (dominant_rows(Row) + geometry_rows(Row) + temperature_rows(Row)
            + radiometry_rows(Row))
