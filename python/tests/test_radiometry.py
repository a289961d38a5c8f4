"""tristimulus.radiometry against closed forms and colour-science's
photometry; broadcasting, errors, the vectorised integrands, pickling."""

import pickle
import warnings

import numpy as np
import pytest

from tristimulus import radiometry

colour = pytest.importorskip("colour")
warnings.filterwarnings("ignore")

#: The same closed form in f64, operations in another order.
ROUNDING = 1e-14


def test_solid_angles():
    assert radiometry.cone(np.pi / 2) == pytest.approx(2 * np.pi, rel=ROUNDING)
    t = np.array([0.5, 1.0, np.pi])
    np.testing.assert_allclose(radiometry.cone(t), 2 * np.pi * (1 - np.cos(t)), rtol=ROUNDING)
    # Tiny angles keep their digits: 2π(1 − cos θ) = πθ²(1 − θ²/12 + …).
    assert radiometry.cone(1e-9) == pytest.approx(np.pi * 1e-18, rel=ROUNDING)
    assert radiometry.triangle([1, 0, 0], [0, 1, 0], [0, 0, 1]) == pytest.approx(np.pi / 2,
                                                                                 rel=ROUNDING)
    square = [[-0.5, -0.5, 1], [0.5, -0.5, 1], [0.5, 0.5, 1], [-0.5, 0.5, 1]]
    # 4 arcsin(wh / √((w² + 4d²)(h² + 4d²))) = 4 arcsin(1/5) for a unit square at 1.
    assert radiometry.polygon(square) == pytest.approx(4 * np.arcsin(1 / 5), rel=ROUNDING)
    got = radiometry.rectangle([1.0, 2.0], 1.0, [[1.0], [2.0]])
    assert got.shape == (2, 2)
    assert got[0, 0] == pytest.approx(4 * np.arcsin(1 / 5), rel=ROUNDING)


def test_irradiances():
    assert radiometry.disk_irradiance(1.0, 1.0, 1.0) == pytest.approx(np.pi / 2, rel=ROUNDING)
    assert radiometry.sphere_irradiance(2.0, 1.0, 2.0) == pytest.approx(np.pi / 2, rel=ROUNDING)
    assert radiometry.lambertian_exitance(3.0) == pytest.approx(3 * np.pi, rel=ROUNDING)
    assert radiometry.point_source_irradiance(4.0, 2.0) == 1.0
    np.testing.assert_allclose(radiometry.point_source_illuminance([4.0, 4.0], 2.0, [0.0, np.pi]),
                               [1.0, 0.0])


def test_photometry_matches_colour():
    lef = colour.SDS_LEFS["CIE 1924 Photopic Standard Observer"]
    assert radiometry.monochromatic(2.0, 555.0) == 2 * 683.0
    np.testing.assert_allclose(radiometry.monochromatic(1.0, [500.0, 600.0]),
                               683.0 * lef[np.array([500.0, 600.0])], rtol=ROUNDING)
    sd = colour.SDS_ILLUMINANTS["D65"]
    assert radiometry.spectral_luminous(sd) == pytest.approx(colour.luminous_flux(sd),
                                                             rel=ROUNDING)
    assert radiometry.spectral_luminous_efficacy(sd) == pytest.approx(
        colour.luminous_efficacy(sd), rel=ROUNDING)
    assert radiometry.spectral_total(([550.0, 555.0, 560.0], [1.0, 1.0, 1.0])) == 10.0


def test_directions_and_integrals():
    d = radiometry.direction(np.array([0.0, np.pi / 2]), 0.0)
    np.testing.assert_allclose(d, [[0, 0, 1], [1, 0, 6.123233995736766e-17]], atol=1e-16)
    u = np.random.default_rng(3).uniform(size=(100, 2))
    for sampler in (radiometry.sample_cosine, radiometry.sample_uniform_sphere):
        np.testing.assert_allclose(np.linalg.norm(sampler(u), axis=-1), 1.0, rtol=ROUNDING)
    value, error, n = radiometry.gauss_legendre_product(lambda w: w[:, 2], 16, 8)
    assert value == pytest.approx(np.pi, rel=1e-13) and n == 16 * 8 + 8 * 4
    # Cosine weighting of cos θ has zero variance.
    assert radiometry.cosine_weighted(lambda w: w[:, 2], 100)[0] == pytest.approx(np.pi,
                                                                                 rel=1e-12)

    def cosine(u):
        d = radiometry.sample_cosine(u)
        return d, d[:, 2] / np.pi

    assert radiometry.importance_sampled(lambda w: w[:, 2], cosine, 100)[0] == pytest.approx(
        np.pi, rel=1e-12)
    # Monte Carlo: within five of its own standard errors.
    for integrate in (radiometry.stratified, radiometry.halton):
        v, e, _ = integrate(lambda w: w[:, 2] ** 2, 64)
        assert abs(v - 2 * np.pi / 3) <= 5 * e + 1e-12


def test_errors():
    with pytest.raises(ValueError, match=r"\[0, π\]"):
        radiometry.cone(4.0)
    with pytest.raises(ValueError, match=r"at index \[1\]"):
        radiometry.rectangle([1.0, -1.0], 1.0, 1.0)
    with pytest.raises(ValueError, match="0 < r ≤ d"):
        radiometry.sphere_irradiance(1.0, 2.0, 1.0)
    with pytest.raises(ValueError, match="returned"):
        radiometry.halton(lambda w: [1.0], 10)
    with pytest.raises(ValueError, match="raised"):
        radiometry.stratified(lambda w: 1 / 0, 4)
    with pytest.raises(ValueError, match="photopic"):
        radiometry.spectral_luminous(([500, 600], [1, 1]), "mesopic")
    with pytest.raises(ValueError, match="last axis has 3"):
        radiometry.triangle([1, 0], [0, 1, 0], [0, 0, 1])


def test_pickling():
    for name in radiometry.__all__:
        f = getattr(radiometry, name)
        assert pickle.loads(pickle.dumps(f)) is f
