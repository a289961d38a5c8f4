"""uv_to_CCT, CCT_to_uv, xy_to_CCT, CCT_to_xy against colour-science;
methods and aliases, shapes, domains, pickling."""

import pickle
import warnings

import numpy as np
import pytest

import tristimulus

colour = pytest.importorskip("colour")
warnings.filterwarnings("ignore")

CMFS_OHNO = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().trim(
    colour.SpectralShape(360, 780, 1))
#: Ohno's parabola amplifies the distances' rounding about 1e7 times: the
#: harness measures 1.9e-9 of T.
OHNO_PARABOLA = 1e-8
#: colour's Nelder–Mead inverses stop at xatol = 1e-4 K (2e-8 of 6,500 K).
NELDER_MEAD = 1e-7
#: The same closed form in f64.
SAME_ALGORITHM = 1e-12

TD = np.array([[2856.0, 0.0], [4000.0, 0.01], [6504.0, -0.003], [10000.0, 0.02],
               [20000.0, -0.03]])


def test_uv_to_CCT_ohno_matches_colour():
    uv = colour.temperature.CCT_to_uv_Ohno2013(TD, CMFS_OHNO)
    want = colour.uv_to_CCT(uv)
    np.testing.assert_allclose(tristimulus.uv_to_CCT(uv), want, rtol=OHNO_PARABOLA)
    np.testing.assert_allclose(tristimulus.uv_to_CCT(uv, cmfs=CMFS_OHNO), want,
                               rtol=OHNO_PARABOLA)
    one = tristimulus.uv_to_CCT([0.1978, 0.3122])
    assert one.shape == (2,)
    np.testing.assert_allclose(one, colour.uv_to_CCT(np.array([0.1978, 0.3122])),
                               rtol=OHNO_PARABOLA)
    grid = tristimulus.uv_to_CCT(np.tile(uv, (2, 1)).reshape(2, 5, 2))
    assert grid.shape == (2, 5, 2)


@pytest.mark.parametrize("method", ["Robertson 1968", "robertson1968"])
def test_robertson(method):
    uv = colour.temperature.CCT_to_uv_Robertson1968(TD)
    np.testing.assert_allclose(tristimulus.uv_to_CCT(uv, method),
                               colour.uv_to_CCT(uv, "Robertson 1968"), rtol=SAME_ALGORITHM)
    np.testing.assert_allclose(tristimulus.CCT_to_uv(TD, method), uv, rtol=SAME_ALGORITHM)


def test_krystek_and_planck_return_cct_alone_as_colour():
    t = np.array([2000.0, 6504.0, 12000.0])
    uv = colour.temperature.CCT_to_uv_Krystek1985(t)
    np.testing.assert_allclose(tristimulus.CCT_to_uv(t, "Krystek 1985"), uv, rtol=SAME_ALGORITHM)
    got = tristimulus.uv_to_CCT(uv, "Krystek 1985")
    assert got.shape == (3,)
    np.testing.assert_allclose(got, t, rtol=NELDER_MEAD)
    assert isinstance(tristimulus.uv_to_CCT(uv[1], "Planck 1900"), float)
    planck = colour.temperature.CCT_to_uv_Planck1900(t, CMFS_OHNO)
    np.testing.assert_allclose(tristimulus.CCT_to_uv(t, "Planck 1900"), planck,
                               rtol=SAME_ALGORITHM)
    np.testing.assert_allclose(tristimulus.uv_to_CCT(planck, "Planck 1900"), t, rtol=NELDER_MEAD)


@pytest.mark.parametrize("method", ["CIE Illuminant D Series", "daylight", "Kang 2002",
                                    "McCamy 1992", "Hernandez 1999"])
def test_xy_to_CCT_matches_colour(method):
    xy = colour.temperature.CCT_to_xy_CIE_D(np.array([4500.0, 6504.0, 9000.0]))
    np.testing.assert_allclose(tristimulus.xy_to_CCT(xy, method), colour.xy_to_CCT(xy, method),
                               rtol=NELDER_MEAD)
    assert isinstance(tristimulus.xy_to_CCT([0.3127, 0.329], method), float)


def test_CCT_to_xy_and_float32_and_lists():
    t = np.array([4500.0, 6504.0, 9000.0])
    np.testing.assert_allclose(tristimulus.CCT_to_xy(t), colour.CCT_to_xy(t), rtol=SAME_ALGORITHM)
    np.testing.assert_allclose(tristimulus.CCT_to_xy(t, "Kang 2002"),
                               colour.CCT_to_xy(t, "Kang 2002"), rtol=SAME_ALGORITHM)
    np.testing.assert_array_equal(tristimulus.CCT_to_xy(t.astype(np.float32)),
                                  tristimulus.CCT_to_xy(t.astype(np.float32).astype(float)))
    np.testing.assert_array_equal(tristimulus.CCT_to_xy(t.tolist()), tristimulus.CCT_to_xy(t))


def test_domains_and_names_are_errors():
    with pytest.raises(ValueError, match="Ohno"):
        tristimulus.uv_to_CCT(colour.xy_to_UCS_uv([0.45, 0.1]))
    with pytest.raises(ValueError, match=r"at index \[1\]"):
        tristimulus.xy_to_CCT([[0.3127, 0.329], [0.45, 0.1]], "McCamy 1992")
    with pytest.raises(ValueError, match="Kang"):
        tristimulus.CCT_to_xy(1000.0, "Kang 2002")
    with pytest.raises(ValueError, match="no inverse"):
        tristimulus.CCT_to_xy(5000.0, "Hernandez 1999")
    with pytest.raises(ValueError, match="unknown method"):
        tristimulus.xy_to_CCT([0.3, 0.3], "Ohno 2013")
    with pytest.raises(ValueError, match="unexpected keyword"):
        tristimulus.uv_to_CCT([0.2, 0.3], tolerance=1)
    with pytest.raises(ValueError, match="not supported"):
        tristimulus.uv_to_CCT([0.2, 0.3], start=500)
    with pytest.raises(ValueError, match="last axis has 2"):
        tristimulus.CCT_to_uv([6500.0, 0.0, 1.0])
    with pytest.raises(ValueError, match="not finite"):
        tristimulus.uv_to_CCT([np.nan, 0.3], "Robertson 1968")


def test_pickling():
    for f in (tristimulus.uv_to_CCT, tristimulus.CCT_to_uv, tristimulus.xy_to_CCT,
              tristimulus.CCT_to_xy):
        assert pickle.loads(pickle.dumps(f)) is f
