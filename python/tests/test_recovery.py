"""tristimulus.recovery against colour-science's Jakob & Hanika (2019) implementation."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
import colour
from colour import MSDS_CMFS, SDS_ILLUMINANTS, SpectralShape
from colour.recovery import sd_Jakob2019

from tristimulus import Spectrum, recovery

#: colour-science's rectangle-rule sd_to_XYZ ("Integration") and ours are the
#: same sums in another order: a few ulps.
SAME_SUM = 1e-12
#: Our fit stops at ΔE*ab 1e-9: the XYZ it reproduces is within about 1e-11
#: of the target (Y of the white 1).
FIT_ROUND_TRIP = 1e-10

SHAPE = SpectralShape(360, 780, 5)
CMFS = MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(SHAPE)
D65 = SDS_ILLUMINANTS["D65"].copy().align(SHAPE)
SRGB = colour.RGB_COLOURSPACES["sRGB"]


def colour_xyz(c):
    return colour.sd_to_XYZ(sd_Jakob2019(c, SHAPE), CMFS, D65, method="Integration") / 100


@pytest.fixture(scope="module")
def fitter():
    return recovery.Fitter()


def test_white_is_the_integrated_illuminant(fitter):
    ones = colour.SpectralDistribution(np.ones(len(SHAPE.wavelengths)), SHAPE.wavelengths)
    want = colour.sd_to_XYZ(ones, CMFS, D65, method="Integration") / 100
    np.testing.assert_allclose(fitter.white(), want, rtol=SAME_SUM)
    assert fitter.shape == (360.0, 780.0, 5.0)
    np.testing.assert_array_equal(recovery.Fitter.cie1931_d65().white(), fitter.white())


def test_fit_round_trips_through_colour(fitter):
    rgbs = np.array([[0.8, 0.2, 0.1], [0.1, 0.6, 0.2], [0.05, 0.1, 0.7], [0.3, 0.3, 0.31]])
    xyz = colour.RGB_to_XYZ(rgbs, SRGB, apply_cctf_decoding=False)
    c, de = fitter.fit(xyz)
    assert c.shape == (4, 3) and de.shape == (4,) and np.all(de <= recovery.DELTA_E_TOLERANCE)
    back = np.array([colour_xyz(ci) for ci in c])
    np.testing.assert_allclose(back, xyz, rtol=0, atol=FIT_ROUND_TRIP)
    np.testing.assert_allclose(fitter.xyz_of(c), back, rtol=SAME_SUM)
    c1, de1 = fitter.fit(xyz[0].tolist())
    assert c1.shape == (3,) and isinstance(de1, float)
    assert np.array_equal(fitter.fit(xyz.reshape(2, 2, 3))[0], c.reshape(2, 2, 3))


def test_black_white_greys_and_the_cube(fitter):
    greys = [0.0, 0.02, 0.18, 0.5, 1.0]
    c, de = fitter.fit_rgb([[g, g, g] for g in greys])
    assert np.all(de == 0)
    for g, ci in zip(greys, c):
        p = recovery.SigmoidPolynomial(*ci)
        assert np.all(p.eval([360.0, 555.0, 780.0]) == pytest.approx(g, abs=1e-15))
    # The cube's corners and a grid of it round-trip to M·RGB (M from the
    # space's primaries and the fitter's white), each within the fit's
    # tolerance (measured: ΔE*ab ≤ 6.8e-10, |ΔXYZ| ≤ 1.2e-11).
    steps = (0.0, 0.02, 0.25, 0.6, 1.0)
    grid = np.array([[r, g, b] for r in steps for g in steps for b in steps])
    c, de = fitter.fit_rgb(grid)
    assert np.all(de <= recovery.DELTA_E_TOLERANCE)
    m = colour.normalised_primary_matrix(SRGB.primaries, colour.XYZ_to_xy(fitter.white()))
    np.testing.assert_allclose(fitter.xyz_of(c), grid @ m.T, rtol=0, atol=FIT_ROUND_TRIP)


def test_out_of_gamut_is_an_error_not_a_clamp(fitter):
    with pytest.raises(ValueError, match=r"Fitter.fit_rgb: .*each component must be 0 to 1 \(at index \[1\]\)"):
        fitter.fit_rgb([[0.5, 0.5, 0.5], [1.2, 0.0, 0.0]])
    # Rec. 2020's green primary is outside the object-colour solid under D65.
    with pytest.raises(ValueError, match="outside the object-colour solid"):
        fitter.fit_rgb([0.0, 1.0, 0.0], "ITU-R BT.2020")
    with pytest.raises(ValueError, match="outside the object-colour solid"):
        fitter.fit([1.2, 1.2, 1.2])
    with pytest.raises(ValueError, match="negative component"):
        fitter.fit([-0.1, 0.2, 0.2])
    with pytest.raises(ValueError, match="not finite"):
        fitter.fit([np.nan, 0.2, 0.2])
    with pytest.raises(ValueError, match="unknown RGB space"):
        fitter.fit_rgb([0.2, 0.2, 0.2], "sRGB-ish")
    with pytest.raises(ValueError, match="last axis has 3 values"):
        fitter.fit([0.2, 0.2])


def test_colourspace_objects_and_other_spaces(fitter):
    a = fitter.fit_rgb([0.2, 0.5, 0.3], SRGB)
    b = fitter.fit_rgb([0.2, 0.5, 0.3], "sRGB")
    assert np.array_equal(a[0], b[0])
    c, de = fitter.fit_rgb([0.2, 0.5, 0.3], "Display P3")
    assert de <= recovery.DELTA_E_TOLERANCE


def test_sigmoid_polynomial_against_colour():
    wl = np.arange(360, 781, 5.0)
    for c in [[-9e-05, 8.5e-02, -20.0], [1.3723791e-04, -1.3514399e-01, 3.0838973e01], [0.0, 0.0, 0.3]]:
        p = recovery.SigmoidPolynomial(*c)
        np.testing.assert_allclose(p.eval(wl), sd_Jakob2019(c, SHAPE).values, rtol=SAME_SUM)
        s = p.to_spectrum(SHAPE)
        assert isinstance(s, Spectrum)
        np.testing.assert_array_equal(s.values, p.eval(wl))
        assert p.max_value(360, 780) >= p.eval(wl).max()
        assert pickle.loads(pickle.dumps(p)).coefficients == p.coefficients
    assert recovery.SigmoidPolynomial.constant(0.0).eval(500.0) == 0.0
    assert recovery.SigmoidPolynomial.constant(1.0).eval(500.0) == 1.0
    with pytest.raises(ValueError, match="constant reflectance"):
        recovery.SigmoidPolynomial.constant(1.5)
    with pytest.raises(ValueError, match="NaN"):
        recovery.SigmoidPolynomial(np.nan, 0.0, 0.0)
    with pytest.raises(ValueError, match="interval"):
        recovery.SigmoidPolynomial(0, 0, 0).to_spectrum((360, 780, -5))


def test_custom_fitters_and_pickling():
    shape = SpectralShape(380, 730, 10)
    f = recovery.Fitter("CIE 1931 2 Degree Standard Observer", SDS_ILLUMINANTS["D50"], shape)
    cmfs = MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(shape)
    ill = SDS_ILLUMINANTS["D50"].copy().align(shape)
    ones = colour.SpectralDistribution(np.ones(len(shape.wavelengths)), shape.wavelengths)
    want = colour.sd_to_XYZ(ones, cmfs, ill, method="Integration") / 100
    np.testing.assert_allclose(f.white(), want, rtol=SAME_SUM)
    back = pickle.loads(pickle.dumps(f))
    assert np.array_equal(back.white(), f.white())
    assert np.array_equal(pickle.loads(pickle.dumps(recovery.Fitter())).white(), recovery.Fitter().white())
    with pytest.raises(ValueError, match="need at least 3"):
        recovery.Fitter(shape=(500, 510, 10))
