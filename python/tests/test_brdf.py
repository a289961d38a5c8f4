"""tristimulus.brdf: models, Fresnel, microfacet terms, integrators (colour-science has none;
references are closed forms and numpy written from the papers)."""

from __future__ import annotations

import math
import pickle
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from tristimulus import brdf

#: The same formula in f64 written another way: a few ulps.
SAME_FORMULA = 1e-12
#: The adaptive integrator's default absolute tolerance (its error estimate
#: is at most this when it returns).
ADAPTIVE_DEFAULT = 1e-6

RNG = np.random.default_rng(16)


def directions(n, min_z=0.05):
    z = RNG.uniform(min_z, 1.0, n)
    phi = RNG.uniform(0, 2 * np.pi, n)
    s = np.sqrt(1 - z * z)
    return np.stack([s * np.cos(phi), s * np.sin(phi), z], -1)


def models():
    return [
        brdf.Lambert(0.7),
        brdf.OrenNayar(0.8, 0.5),
        brdf.Phong(0.9, 8.0),
        brdf.Phong.original(0.5, 3.0),
        brdf.BlinnPhong(1.0, 12.0),
        brdf.Microfacet("ggx", 0.4, fresnel=brdf.Fresnel.schlick(0.04)),
        brdf.Microfacet("beckmann", 0.5, 0.2, smith="separable", fresnel=brdf.Fresnel.conductor(0.2, 3.4)),
        brdf.AshikhminShirley(0.1, 0.7, 5.0, 20.0),
        brdf.Mixture(brdf.Lambert(0.5), brdf.Microfacet.isotropic("ggx", 0.2), 0.3),
    ]


def test_lambert_and_phong_closed_forms():
    wo, wi = directions(50), directions(50)
    assert np.all(brdf.Lambert(0.7).eval(wo, wi) == 0.7 / np.pi)
    n = 8.0
    r = wo * np.array([-1, -1, 1])
    ca = np.sum(r * wi, -1)
    want = np.where(ca > 0, 0.9 * (n + 2) / (2 * np.pi) * np.clip(ca, 0, None) ** n, 0.0)
    np.testing.assert_allclose(brdf.Phong(0.9, n).eval(wo, wi), want, rtol=SAME_FORMULA, atol=0)


def test_ggx_d_closed_form_and_isotropic():
    a = 0.3
    m = brdf.Microfacet.isotropic("ggx", a)
    h = directions(40)
    t2 = (1 - h[:, 2] ** 2) / h[:, 2] ** 2
    want = 1 / (np.pi * a * a * h[:, 2] ** 4 * (1 + t2 / (a * a)) ** 2)
    np.testing.assert_allclose(m.d(h), want, rtol=SAME_FORMULA)
    same = brdf.Microfacet("ggx", a, a)
    wo, wi = directions(20), directions(20)
    assert np.array_equal(m.eval(wo, wi), same.eval(wo, wi))
    assert m.alpha() == (a, a)
    # Λ, G₁, G: GGX Λ = (−1 + √(1 + α² tan²θ))/2.
    lam = (-1 + np.sqrt(1 + a * a * (1 - wo[:, 2] ** 2) / wo[:, 2] ** 2)) / 2
    np.testing.assert_allclose(m.lambda_(wo), lam, rtol=1e-11, atol=1e-15)
    np.testing.assert_allclose(m.g1(wo), 1 / (1 + lam), rtol=SAME_FORMULA)
    lam_i = m.lambda_(wi)
    np.testing.assert_allclose(m.g(wo, wi), 1 / (1 + lam + lam_i), rtol=SAME_FORMULA)


def test_alpha_is_raised_to_its_minimum_and_bounded():
    assert brdf.Microfacet("ggx", 0.0).alpha() == (brdf.ALPHA_MIN, brdf.ALPHA_MIN)
    with pytest.raises(ValueError, match="α_x"):
        brdf.Microfacet("ggx", 101.0)
    with pytest.raises(ValueError, match="expected beckmann or ggx"):
        brdf.Microfacet("phong", 0.3)
    with pytest.raises(ValueError, match="expected height-correlated or separable"):
        brdf.Microfacet("ggx", 0.3, smith="joint")
    with pytest.raises(ValueError, match="fresnel: expected"):
        brdf.Microfacet("ggx", 0.3, fresnel="schlick")


def test_fresnel_closed_forms():
    c = np.array([1.0, 0.7, 0.3, 0.0])
    np.testing.assert_allclose(brdf.fresnel_schlick(c, 0.04), 0.04 + 0.96 * (1 - c) ** 5, rtol=SAME_FORMULA)
    assert brdf.fresnel_dielectric(1.0, 1.5) == pytest.approx(0.04, abs=1e-15)
    n, k = 0.18, 3.42
    r0 = ((n - 1) ** 2 + k * k) / ((n + 1) ** 2 + k * k)
    assert brdf.fresnel_conductor(1.0, n, k) == pytest.approx(r0, rel=SAME_FORMULA)
    # Broadcast: cosines (4,) against indices (3, 1).
    eta = np.array([[1.3], [1.5], [2.4]])
    out = brdf.fresnel_dielectric(c, eta)
    assert out.shape == (3, 4)
    assert np.array_equal(out[1], brdf.Fresnel.dielectric(1.5).eval(c))
    # Total internal reflection from inside water.
    assert brdf.fresnel_dielectric(0.3, 1 / 1.33) == 1.0
    assert brdf.Fresnel().eval(0.2) == 1.0 and brdf.Fresnel.none().kind == "none"
    assert brdf.Fresnel("conductor", eta=0.2, k=3.4) == brdf.Fresnel.conductor(0.2, 3.4)


def test_fresnel_errors_name_the_parameter_and_index():
    with pytest.raises(ValueError, match=r"fresnel_schlick: .*Schlick F0.*\(at index \[2\]\)"):
        brdf.fresnel_schlick(0.5, [0.1, 0.2, 1.5])
    with pytest.raises(ValueError, match="conductor extinction"):
        brdf.Fresnel.conductor(0.2, -1.0)
    with pytest.raises(ValueError, match="needs eta"):
        brdf.Fresnel("dielectric")
    with pytest.raises(ValueError, match="f0 does not apply"):
        brdf.Fresnel("dielectric", eta=1.5, f0=0.1)
    with pytest.raises(ValueError, match="unknown Fresnel kind"):
        brdf.Fresnel("metal")


@pytest.mark.parametrize("model", models(), ids=lambda m: type(m).__name__)
def test_shapes_broadcasting_and_input_types(model):
    wo = directions(1)[0]
    wi = directions(12).reshape(3, 4, 3)
    out = model.eval(wo, wi)
    assert out.shape == (3, 4) and out.dtype == np.float64
    assert isinstance(model.eval(wo, wi[0, 0]), float)
    assert np.array_equal(model.eval(wo.tolist(), wi.tolist()), out)
    assert np.array_equal(model.eval(np.broadcast_to(wo, wi.shape), wi), out)
    f32 = model.eval(wo.astype(np.float32), wi.astype(np.float32))
    assert f32.shape == (3, 4) and f32.dtype == np.float64
    with pytest.raises(ValueError, match="last axis has 3 values"):
        model.eval(wo[:2], wi)
    with pytest.raises(ValueError, match="do not broadcast"):
        model.eval(directions(2), directions(3))
    # Below the horizon or not unit: 0 (the library's convention), NaN too.
    assert model.eval([0, 0, 1], [0, 0.6, -0.8]) == 0.0
    assert model.eval([0, 0, 1], [0, 0, 2]) == 0.0
    assert model.eval([0, 0, 1], [np.nan, 0, 1]) == 0.0


@pytest.mark.parametrize("model", models(), ids=lambda m: type(m).__name__)
def test_sample_agrees_with_eval_and_pdf(model):
    wo = directions(1)[0]
    u = RNG.uniform(0, 1, (200, 2))
    wi, value, pdf = model.sample(wo, u)
    assert wi.shape == (200, 3) and value.shape == (200,) and pdf.shape == (200,)
    ok = pdf > 0
    assert ok.sum() > 50
    assert np.all(np.isnan(wi[~ok])) and np.all(value[~ok] == 0)
    np.testing.assert_allclose(np.linalg.norm(wi[ok], axis=-1), 1, atol=1e-12)
    assert np.array_equal(value[ok], model.eval(wo, wi[ok]))
    assert np.array_equal(pdf[ok], model.pdf(wo, wi[ok]))
    one = model.sample(wo, [0.3, 0.4])
    assert one[0].shape == (3,) and isinstance(one[1], float) and isinstance(one[2], float)


def test_albedo_closed_forms_and_integrators():
    lam = brdf.Lambert(0.3)
    v, e = lam.albedo([0.0, 0.7, 1.5])
    assert v.shape == (3,) and e.shape == (3,)
    assert np.all(np.abs(v - 0.3) <= e + 1e-15) and np.all(e <= ADAPTIVE_DEFAULT)
    # GGX α = 1, F = 1, height-correlated, normal incidence: 1 − ln 2.
    ggx = brdf.Microfacet.isotropic("ggx", 1.0)
    v, e = ggx.albedo(0.0, tolerance=1e-10)
    assert abs(v - (1 - math.log(2))) <= e + 1e-15 and e <= 1e-10
    v2, _ = ggx.albedo(wo=[0.0, 0.0, 1.0], tolerance=1e-10)
    assert v2 == v
    # Every integrator lands within a few of its own error estimates
    # (Monte Carlo: one standard error; 5 of them fail with probability 6e-7,
    # and the seed is fixed).
    for kwargs in [dict(integrator="gauss-legendre", n_theta=64, n_phi=64),
                   dict(integrator="stratified", k=64), dict(integrator="halton", n=4096),
                   dict(integrator="cosine", n=20000), dict(integrator="brdf-sampling", n=20000)]:
        v, e = ggx.albedo(0.0, **kwargs)
        assert abs(v - (1 - math.log(2))) <= 5 * e + 1e-12, kwargs


def test_albedo_errors():
    lam = brdf.Lambert(0.3)
    with pytest.raises(ValueError, match="needs n_theta and n_phi"):
        lam.albedo(0.2, integrator="gauss-legendre")
    with pytest.raises(ValueError, match="tolerance does not apply"):
        lam.albedo(0.2, integrator="cosine", n=100, tolerance=1e-3)
    with pytest.raises(ValueError, match="unknown integrator"):
        lam.albedo(0.2, integrator="simpson")
    with pytest.raises(ValueError, match=r"outgoing direction.*\(at index \[1\]\)"):
        lam.albedo([0.2, 2.0])
    with pytest.raises(ValueError, match="adaptive tolerance"):
        lam.albedo(0.2, tolerance=1e-14)
    with pytest.raises(ValueError, match="not both"):
        lam.albedo(0.2, wo=[0, 0, 1])
    with pytest.raises(ValueError, match="Gauss–Legendre nodes"):
        lam.albedo(0.2, integrator="gauss-legendre", n_theta=1, n_phi=8)


def test_microfacet_normal_samplers_and_their_pdfs():
    m = brdf.Microfacet("beckmann", 0.3, 0.6)
    u = RNG.uniform(0, 1, (1000, 2))
    h = m.sample_normal(u)
    assert h.shape == (1000, 3)
    np.testing.assert_allclose(np.linalg.norm(h, axis=-1), 1, atol=1e-12)
    assert np.all(m.normal_pdf(h) > 0)
    wo = directions(1)[0]
    hv = m.sample_visible_normal(wo, u)
    assert np.all(hv @ wo > -1e-12)
    np.testing.assert_allclose(m.visible_normal_pdf(wo, hv),
                               m.g1(wo) * np.clip(hv @ wo, 0, None) * m.d(hv) / wo[2], rtol=SAME_FORMULA)


def test_erf_inv_inverts_erf():
    x = np.linspace(-0.999, 0.999, 41)
    y = brdf.erf_inv(x)
    np.testing.assert_allclose([math.erf(v) for v in y], x, rtol=0, atol=4e-16)
    assert brdf.erf_inv(1.0) == math.inf and math.isnan(brdf.erf_inv(1.5))


def test_hemisphere_integral():
    # ∫ cos θ dω = π; ∫ cos³θ dω = π/2.
    v, e = brdf.hemisphere_integral(lambda x, y, z: z, n_theta=16, n_phi=8)
    assert abs(v - math.pi) < 1e-13
    v, e = brdf.hemisphere_integral(lambda x, y, z: z ** 3, "stratified", k=32)
    assert abs(v - math.pi / 2) <= 5 * e
    with pytest.raises(ZeroDivisionError):
        brdf.hemisphere_integral(lambda x, y, z: 1 / 0, n_theta=4, n_phi=4)
    with pytest.raises(ValueError, match="must be finite"):
        brdf.hemisphere_integral(lambda x, y, z: math.inf, n_theta=4, n_phi=4)
    with pytest.raises(ValueError, match="needs a BRDF"):
        brdf.hemisphere_integral(lambda x, y, z: z, "adaptive")


def test_local_model():
    m = brdf.LocalModel(ambient=0.1, diffuse=0.5, specular=0.3, shininess=10.0, highlight="halfway")
    # One light straight above a point on a surface facing it, eye above too:
    # N·L = 1, N·H = 1, no attenuation.
    i = m.shade([0, 0, 0], [0, 0, 2], [0, 0, 5], [[0, 0, 3, 2.0]])
    assert i == pytest.approx(0.1 + 2.0 * (0.5 + 0.3), rel=SAME_FORMULA)
    pts = np.zeros((4, 3))
    assert m.shade(pts, [0, 0, 1], [0, 0, 5], [0, 0, 3, 2.0]).shape == (4,)
    assert m.attenuation_at([1.0, 2.0]).tolist() == [1.0, 1.0]
    with pytest.raises(ValueError, match="k_d"):
        brdf.LocalModel(diffuse=-1.0)
    with pytest.raises(ValueError, match=r"surface normal.*\(at index \[1\]\)"):
        m.shade([0, 0, 0], [[0, 0, 1], [0, 0, 0]], [0, 0, 5], [[0, 0, 3, 1.0]])


def test_constructors_validate():
    for make, what in [(lambda: brdf.Lambert(1.5), "reflectance"),
                       (lambda: brdf.OrenNayar(0.5, -1.0), "σ"),
                       (lambda: brdf.Phong(0.5, -1.0), "Phong exponent"),
                       (lambda: brdf.BlinnPhong(2.0, 1.0), "Blinn–Phong k_s"),
                       (lambda: brdf.AshikhminShirley(0.1, 0.2, 5.0, math.nan), "n_v"),
                       (lambda: brdf.Mixture(brdf.Lambert(0.5), brdf.Lambert(0.5), 1.0), "mixture probability")]:
        with pytest.raises(ValueError, match=what):
            make()
    with pytest.raises(ValueError, match="expected a BRDF"):
        brdf.Mixture(brdf.Lambert(0.5), "lambert", 0.5)


def test_pickling():
    wo, wi = directions(5), directions(5)
    for m in models():
        back = pickle.loads(pickle.dumps(m))
        assert type(back) is type(m)
        assert np.array_equal(back.eval(wo, wi), m.eval(wo, wi))
    f = brdf.Fresnel.dielectric(1.5)
    assert pickle.loads(pickle.dumps(f)) == f
    lm = brdf.LocalModel(0.1, 0.5, 0.3, 10.0, (1.0, 0.1, 0.01), "halfway")
    assert pickle.loads(pickle.dumps(lm)).shade([0, 0, 0], [0, 0, 1], [0, 1, 5], [0, 0, 3, 2.0]) == \
        lm.shade([0, 0, 0], [0, 0, 1], [0, 1, 5], [0, 0, 3, 2.0])
    for fn in [brdf.fresnel_schlick, brdf.erf_inv, brdf.hemisphere_integral, brdf.Microfacet.isotropic,
               brdf.Phong.original]:
        assert pickle.loads(pickle.dumps(fn)) is not None


def test_threads_get_the_serial_answer():
    m = brdf.Microfacet("beckmann", 0.35, fresnel=brdf.Fresnel.dielectric(1.5))
    thetas = [0.1, 0.5, 0.9, 1.2]
    serial = [m.albedo(t, tolerance=1e-8)[0] for t in thetas]
    with ThreadPoolExecutor(4) as pool:
        threaded = list(pool.map(lambda t: m.albedo(t, tolerance=1e-8)[0], thetas))
    assert threaded == serial
    assert m.albedo(thetas, tolerance=1e-8)[0].tolist() == serial
