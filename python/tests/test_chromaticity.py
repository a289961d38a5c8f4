"""Dominant wavelength, purity and tristimulus.chromaticity against
colour-science and closed forms; shapes, dtypes, errors, pickling."""

import pickle
import warnings

import numpy as np
import pytest

import tristimulus
from tristimulus import chromaticity

colour = pytest.importorskip("colour")
warnings.filterwarnings("ignore", module="colour")

D65 = np.array([0.3127, 0.3290])
CMFS = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
#: The same intersection by another formula (colour's segment
#: intersection): a few ulps over the 2 × 2 solve's conditioning; the
#: harness measures 2.9e-14 relative.
INTERSECTION = 1e-12
#: colour's sample wavelength against our exact one: within half a sample
#: (1 nm) wherever the ray does not meet the folded red end past 700 nm.
HALF_SAMPLE_NM = 0.5 + 1e-9

# Colours of one crossing each way, away from the fold and the white.
XY = np.array([[0.54369557, 0.32107944], [0.37605506, 0.24452225], [0.2, 0.5],
               [0.25, 0.2], [0.4, 0.45], [0.3, 0.6]])


def test_dominant_wavelength_matches_colour():
    wl, p, c = tristimulus.dominant_wavelength(XY, D65, CMFS)
    cwl, cp, cc = colour.dominant_wavelength(XY, D65, CMFS)
    np.testing.assert_allclose(p, cp, rtol=INTERSECTION)
    np.testing.assert_allclose(c, cc, rtol=INTERSECTION)
    assert np.all(np.abs(wl - cwl) <= HALF_SAMPLE_NM)
    assert np.all(np.sign(wl) == np.sign(cwl))


def test_snapped_is_colours_answer():
    locus = chromaticity.SpectralLocus(CMFS)
    wl, p, c, snapped = locus.dominant(XY, D65)
    np.testing.assert_array_equal(snapped, colour.dominant_wavelength(XY, D65, CMFS)[0])
    np.testing.assert_array_equal(wl, tristimulus.dominant_wavelength(XY, D65, CMFS)[0])


def test_complementary_and_purity():
    for ours, theirs in [(tristimulus.excitation_purity, colour.excitation_purity),
                         (tristimulus.colorimetric_purity, colour.colorimetric_purity)]:
        np.testing.assert_allclose(ours(XY, D65, CMFS), theirs(XY, D65, CMFS), rtol=1e-12)
    _, p, c = tristimulus.complementary_wavelength(XY, D65, CMFS)
    _, cp, cc = colour.complementary_wavelength(XY, D65, CMFS)
    np.testing.assert_allclose(p, cp, rtol=INTERSECTION)
    np.testing.assert_allclose(c, cc, rtol=INTERSECTION)


def test_default_observer_is_colours_360_to_780():
    _, p, _ = tristimulus.dominant_wavelength(XY, D65)
    _, cp, _ = colour.dominant_wavelength(XY, D65)
    np.testing.assert_allclose(p, cp, rtol=INTERSECTION)


def test_shapes_dtypes_and_broadcasting():
    wl, p, c = tristimulus.dominant_wavelength([0.4, 0.3], [0.3127, 0.329])
    assert isinstance(wl, float) and p.shape == (2,) and c.shape == (2,)
    grid = np.tile(XY[:4], (3, 1)).reshape(3, 4, 2)
    wl, p, _ = tristimulus.dominant_wavelength(grid, D65)
    assert wl.shape == (3, 4) and p.shape == (3, 4, 2)
    np.testing.assert_array_equal(wl[1], tristimulus.dominant_wavelength(XY[:4], D65)[0])
    w32, _, _ = tristimulus.dominant_wavelength(XY.astype(np.float32), D65.astype(np.float32))
    w64, _, _ = tristimulus.dominant_wavelength(XY.astype(np.float32).astype(float),
                                                D65.astype(np.float32).astype(float))
    np.testing.assert_array_equal(w32, w64)
    # A white per colour equals one call per white.
    whites = np.array([D65, [0.3457, 0.3585], D65, [0.3457, 0.3585], D65, D65])
    many = tristimulus.excitation_purity(XY, whites)
    one = [tristimulus.excitation_purity(x, w) for x, w in zip(XY, whites)]
    np.testing.assert_array_equal(many, one)
    assert tristimulus.excitation_purity(XY[0].tolist(), D65.tolist()) == one[0]


def test_errors_name_what_and_where():
    with pytest.raises(ValueError, match="white point itself"):
        tristimulus.dominant_wavelength(D65, D65)
    with pytest.raises(ValueError, match=r"at index \[1\]"):
        tristimulus.dominant_wavelength([[0.4, 0.3], [np.nan, 0.3]], D65)
    with pytest.raises(ValueError, match="not strictly inside"):
        tristimulus.excitation_purity([0.3, 0.3], [0.9, 0.9])
    with pytest.raises(ValueError, match="last axis has 2"):
        tristimulus.dominant_wavelength([0.3, 0.3, 0.3], D65)
    with pytest.raises(ValueError, match="y is 0"):
        tristimulus.colorimetric_purity([0.2, 0.0], D65)
    with pytest.raises(ValueError, match="unknown dataset"):
        tristimulus.dominant_wavelength(XY, D65, "no such observer")


def test_locus_points_polygon_and_containment():
    for name in ("CIE 1931 2 Degree Standard Observer", "CIE 1964 10 Degree Standard Observer"):
        cmfs = colour.MSDS_CMFS[name]
        locus = chromaticity.SpectralLocus(cmfs)
        np.testing.assert_array_equal(locus.points(), colour.XYZ_to_xy(cmfs.values))
        np.testing.assert_array_equal(locus.wavelengths(), cmfs.wavelengths)
        np.testing.assert_array_equal(locus.polygon().vertices(), locus.points())
        assert len(locus) == len(cmfs.wavelengths)
    locus = chromaticity.SpectralLocus()
    codes = locus.contains([[0.3, 0.3], [0.9, 0.9], list(locus.points()[100])])
    assert codes.tolist() == [chromaticity.INSIDE, chromaticity.OUTSIDE, chromaticity.BOUNDARY]
    assert locus.contains([0.3, 0.3]) == chromaticity.INSIDE
    np.testing.assert_array_equal(locus.check_white(D65), D65)
    with pytest.raises(ValueError, match="not strictly inside"):
        locus.check_white(locus.points()[200])
    ends = locus.line_of_purples()
    assert ends.shape == (2, 2)


def test_polygon_area_coverage_clip():
    srgb = colour.RGB_COLOURSPACES["sRGB"].primaries
    p3 = colour.RGB_COLOURSPACES["Display P3"].primaries
    x, y = srgb[:, 0], srgb[:, 1]
    shoelace = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    poly = chromaticity.Polygon(srgb)
    assert poly.area() == pytest.approx(shoelace, rel=1e-14)
    assert chromaticity.Polygon(srgb[::-1]).signed_area() == pytest.approx(-shoelace, rel=1e-14)
    assert poly.is_convex() and len(poly) == 3
    # sRGB lies inside Display P3: fully covered.
    assert poly.coverage_by(p3) == pytest.approx(1.0, rel=1e-12)
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert chromaticity.Polygon(square).intersection_area(square + [0.5, 0.25]) == 0.375
    assert chromaticity.Polygon(square).clip_to_convex(square + 5) is None
    clipped = chromaticity.clip_to_gamut([[0.7, 0.3], [0.3, 0.3]], D65, poly)
    assert poly.contains(clipped).tolist() == [chromaticity.BOUNDARY, chromaticity.INSIDE]
    with pytest.raises(ValueError, match="3 or more vertices"):
        chromaticity.Polygon([[0, 0], [1, 1]])
    with pytest.raises(ValueError, match="not inside the gamut"):
        chromaticity.clip_to_gamut([0.3, 0.3], [0.9, 0.9], poly)


def test_pickling():
    locus = chromaticity.SpectralLocus()
    back = pickle.loads(pickle.dumps(locus))
    np.testing.assert_array_equal(back.points(), locus.points())
    poly = pickle.loads(pickle.dumps(chromaticity.Polygon([[0, 0], [1, 0], [0, 1]])))
    assert poly.area() == 0.5
    for f in (tristimulus.dominant_wavelength, tristimulus.complementary_wavelength,
              tristimulus.excitation_purity, tristimulus.colorimetric_purity,
              chromaticity.clip_to_gamut):
        assert pickle.loads(pickle.dumps(f)) is f
