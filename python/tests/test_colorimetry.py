"""tristimulus's colorimetry (sd_to_XYZ, msds_to_XYZ, Planck, D series,
photometry) against colour-science 0.4.7, with its names, defaults and scales."""

import pickle
import warnings

import numpy as np
import pytest

import tristimulus as T

colour = pytest.importorskip("colour")
warnings.filterwarnings("ignore")
pytestmark = pytest.mark.filterwarnings("ignore")
colour.utilities.set_caching_enable(False)

from colour.colorimetry import SDS_LEFS_PHOTOPIC, SDS_LEFS_SCOTOPIC, planck_law  # noqa: E402

#: The same sums in another order (BLAS dot products in colour-science):
#: a few ulps, observed ≤ 3e-15 relative.
SAME_INTEGRAL = 1e-12
CMFS = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
CMFS10 = colour.MSDS_CMFS["CIE 1964 10 Degree Standard Observer"]
D65 = colour.SDS_ILLUMINANTS["D65"]
PATCH = colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]["dark skin"]


def close(a, b, tol=SAME_INTEGRAL):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape
    np.testing.assert_allclose(a, b, rtol=tol, atol=tol * np.max(np.abs(b)))


@pytest.mark.parametrize("method", ["ASTM E308", "Integration"])
def test_sd_to_XYZ_matches_colour_with_its_defaults(method):
    close(T.sd_to_XYZ(PATCH, method=method), colour.sd_to_XYZ(PATCH, method=method))
    close(T.sd_to_XYZ(PATCH, CMFS10, D65, method=method),
          colour.sd_to_XYZ(PATCH, CMFS10, D65, method=method))
    # Names reach the same tables as colour's objects.
    close(T.sd_to_XYZ(PATCH, "CIE 1964 10 Degree Standard Observer", "D65", method=method),
          colour.sd_to_XYZ(PATCH, CMFS10, D65, method=method))
    close(T.sd_to_XYZ(PATCH, "cie1964-10", "D65", method=method),
          colour.sd_to_XYZ(PATCH, CMFS10, D65, method=method))


def test_sd_to_XYZ_default_method_is_astm_e308_and_perfect_diffuser_is_100():
    white = colour.SpectralDistribution(np.ones(81), PATCH.wavelengths)
    assert T.sd_to_XYZ(white, CMFS, D65)[1] == pytest.approx(100.0, rel=1e-14)
    close(T.sd_to_XYZ(PATCH, CMFS, D65), colour.sd_to_XYZ(PATCH, CMFS, D65, method="ASTM E308"))


def test_sd_to_XYZ_absolute_with_k():
    bb = colour.sd_blackbody(5000, colour.SpectralShape(360, 830, 1))
    e = colour.SDS_ILLUMINANTS["E"].copy().align(CMFS.shape)
    close(T.sd_to_XYZ(bb, CMFS, k=683, method="Integration"),
          colour.sd_to_XYZ(bb, CMFS, e, k=683, method="Integration"))


def test_sd_to_XYZ_inputs_as_pair_and_spectrum():
    pair = (PATCH.wavelengths, PATCH.values)
    ours = T.Spectrum(PATCH.values, PATCH.wavelengths)
    ref = colour.sd_to_XYZ(PATCH, CMFS, D65, method="Integration")
    close(T.sd_to_XYZ(pair, CMFS, D65, method="Integration"), ref)
    close(T.sd_to_XYZ(ours, CMFS, D65, method="Integration"), ref)


def test_sd_to_XYZ_gauss_legendre_converges_and_is_named_ours():
    a = T.sd_to_XYZ(PATCH, CMFS, D65, method="Gauss-Legendre", n=4096)
    b = T.sd_to_XYZ(PATCH, CMFS, D65, method="Gauss-Legendre", n=2048)
    # Doubling the nodes changes little: the rule has converged (observed ~1e-7).
    close(a, b, 1e-5)
    assert "ours" in T.sd_to_XYZ.__doc__


@pytest.mark.parametrize("call, says", [
    (lambda: T.sd_to_XYZ(PATCH, method="Simpson"), "unknown method"),
    (lambda: T.sd_to_XYZ(PATCH, method="Integration", n=3), 'takes no keyword "n"'),
    (lambda: T.sd_to_XYZ(PATCH, method="Gauss-Legendre", n=5000), "1 to 4096"),
    (lambda: T.sd_to_XYZ((PATCH.wavelengths, -PATCH.values)), "negative"),
    (lambda: T.sd_to_XYZ(PATCH, "nonesuch"), "nonesuch"),
    (lambda: T.sd_to_XYZ(PATCH, k=float("nan")), "not finite"),
])
def test_sd_to_XYZ_errors_name_the_culprit(call, says):
    with pytest.raises(ValueError, match=says):
        call()


def test_msds_to_XYZ_ndarray_form_shapes_and_dtypes():
    rng = np.random.default_rng(3)
    x = rng.uniform(0, 1, (12, 471))
    ref = colour.msds_to_XYZ(x, CMFS, D65, method="Integration", shape=CMFS.shape)
    close(T.msds_to_XYZ(x, CMFS, D65, method="Integration", shape=CMFS.shape), ref)
    close(T.msds_to_XYZ(x.reshape(3, 4, 471), CMFS, D65, method="Integration",
                        shape=(360, 830, 1)), ref.reshape(3, 4, 3))
    close(T.msds_to_XYZ(x[0].tolist(), CMFS, D65, method="Integration", shape=CMFS.shape), ref[0])
    f32 = x.astype(np.float32)
    close(T.msds_to_XYZ(f32, CMFS, D65, method="Integration", shape=CMFS.shape),
          colour.msds_to_XYZ(f32.astype(float), CMFS, D65, method="Integration",
                             shape=CMFS.shape))
    assert T.msds_to_XYZ(x, CMFS, method="Integration", shape=CMFS.shape).dtype == np.float64


def test_msds_to_XYZ_multispectral_distributions_both_methods():
    checker = colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]
    msds = colour.MultiSpectralDistributions(np.stack([s.values for s in checker.values()], 1),
                                             PATCH.wavelengths)
    for method in ["ASTM E308", "Integration"]:
        close(T.msds_to_XYZ(msds, CMFS, D65, method=method),
              colour.msds_to_XYZ(msds, CMFS, D65, method=method))


@pytest.mark.parametrize("call, says", [
    (lambda: T.msds_to_XYZ(np.ones((2, 471)), method="Integration"), "spectral shape must be"),
    (lambda: T.msds_to_XYZ(np.ones((2, 400)), method="Integration", shape=(360, 830, 1)),
     "400 values per spectrum"),
    (lambda: T.msds_to_XYZ(np.ones((2, 471)), shape=(360, 830, 1)), "ASTM E308 does not take"),
    (lambda: T.msds_to_XYZ(np.where(np.arange(942).reshape(2, 471) == 600, np.nan, 1.0),
                           method="Integration", shape=(360, 830, 1)), "row 1"),
    (lambda: T.msds_to_XYZ(-np.ones((2, 471)), method="Integration", shape=(360, 830, 1)),
     "negative"),
])
def test_msds_to_XYZ_errors(call, says):
    with pytest.raises(ValueError, match=says):
        call()


def test_planck_law_broadcasts_as_colour():
    lam = np.linspace(300e-9, 900e-9, 7)
    close(T.planck_law(lam, 5000), planck_law(lam, 5000))
    close(T.planck_law(lam, [3000, 6000]), planck_law(lam, [3000, 6000]))
    assert isinstance(T.planck_law(5e-7, 5000), float)
    with pytest.raises(ValueError, match="wavelength"):
        T.planck_law(-1e-9, 5000)


def test_sd_blackbody_and_d_series():
    ours = T.sd_blackbody(6500)
    ref = colour.sd_blackbody(6500)
    close(ours.wavelengths, ref.wavelengths, 0)
    close(ours.values, ref.values)
    xy = np.array([0.3127, 0.3290])
    close(T.sd_CIE_illuminant_D_series(xy).values, colour.sd_CIE_illuminant_D_series(xy).values)
    with pytest.raises(ValueError, match="xy"):
        T.sd_CIE_illuminant_D_series([[0.3, 0.3], [0.31, 0.32]])


def test_photometry_photopic_default_and_scotopic_lef():
    scot = SDS_LEFS_SCOTOPIC["CIE 1951 Scotopic Standard Observer"]
    assert T.luminous_flux(D65) == pytest.approx(colour.luminous_flux(D65), rel=1e-13)
    assert T.luminous_flux(D65, scot, 1700) == pytest.approx(colour.luminous_flux(D65, scot, 1700),
                                                             rel=1e-13)
    assert T.luminous_efficiency(D65, scot) == pytest.approx(colour.luminous_efficiency(D65, scot),
                                                             rel=1e-13)
    assert T.luminous_efficacy(D65) == pytest.approx(colour.luminous_efficacy(D65), rel=1e-13)
    with pytest.raises(ValueError, match="only the CIE 1924"):
        T.luminous_flux(D65, SDS_LEFS_PHOTOPIC["CIE 1964 Photopic 10 Degree Standard Observer"])


def test_wavelength_to_XYZ_shapes():
    assert T.wavelength_to_XYZ(555.0).shape == (3,)
    assert T.wavelength_to_XYZ(np.full((2, 5), 555.0)).shape == (2, 5, 3)
    close(T.wavelength_to_XYZ([400.5, 555.5]), colour.wavelength_to_XYZ([400.5, 555.5]))
    with pytest.raises(ValueError, match="outside"):
        T.wavelength_to_XYZ(800.0)  # the default observer stops at 780 nm, as colour's


def test_functions_pickle_and_run_in_threads():
    from concurrent.futures import ThreadPoolExecutor

    for f in [T.sd_to_XYZ, T.msds_to_XYZ, T.planck_law, T.luminous_flux, T.spectrum.dataset]:
        assert pickle.loads(pickle.dumps(f)) is f
    x = np.random.default_rng(5).uniform(0, 1, (64, 471))
    one = T.msds_to_XYZ(x, "cie1931-2", "D65", method="Integration", shape=(360, 830, 1))
    with ThreadPoolExecutor(4) as pool:
        many = list(pool.map(lambda _: T.msds_to_XYZ(x, "cie1931-2", "D65", method="Integration",
                                                     shape=(360, 830, 1)), range(8)))
    for m in many:
        assert np.array_equal(m, one)
