"""Rows for BRDFs, Fresnel terms, the hemisphere integrators and spectral
photometry (issue 6), and Jakob–Hanika spectral recovery (issue 7), through
the package (``tristimulus.brdf``, ``tristimulus.recovery``,
``tristimulus.radiometry.spectral_luminous``).

harness.py hands this module its ``Row`` class (nothing here imports
harness.py, which runs as ``__main__``):

    rows += brdf_rows(Row) + recovery_rows(Row)

colour-science has no BRDFs: every BRDF and Fresnel row here is checked
against an independent numpy implementation written from the papers in
another form (angles and tangents where the Rust code uses vector
components; Born & Wolf's sine/tangent Fresnel laws and pbrt-v3's real
conductor formula where the Rust code uses complex Snell's law), and the
albedos against scipy's adaptive ``dblquad`` of that implementation. The
spectral photometry on the radiometric types is checked against
colour-science's ``luminous_flux``.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.integrate
import scipy.special
import colour
from colour import SDS_ILLUMINANTS
from colour.colorimetry import SDS_LEFS_PHOTOPIC, SDS_LEFS_SCOTOPIC, sd_blackbody, SpectralShape

import tristimulus
from tristimulus import brdf as tb
from tristimulus import recovery as tr

#: The same formula in f64, written another way (tangents against vector
#: components, sines against cosines): a few ulps, amplified at most by the
#: conditioning of a tangent near grazing (the directions below stay at
#: least 1° above the surface).
SAME_FORMULA = 1e-12
#: Our product Gauss–Legendre albedo (512 × 512 nodes) against scipy
#: dblquad at epsabs = epsrel = 1e-11 on smooth lobes: both converge to
#: about 1e-11 (measured differences ≤ 4.7e-12, the phong-original lobe's
#: cos³ edge the largest).
ALBEDO_QUADRATURE = 1e-9
#: Where the integrand has a kink (Oren–Nayar's max(0, cos Δφ) and the
#: θi = θo crease of min/max(θi, θo); Ashikhmin–Shirley's max(cos θi,
#: cos θo)) a product rule converges only as n⁻²: at 512 × 512 nodes our
#: half-rule error estimate is 7.5e-7 to 2.2e-6 and the measured difference
#: from scipy's adaptive rule (which splits at the kinks itself) 5e-8 to
#: 1.2e-6; 5e-6 bounds it. The row also checks each value lies within the
#: error estimate the library reports.
KINKED_QUADRATURE = 5e-6
KINKED = ("oren-nayar", "ashikhmin-shirley")
#: The rounding of a 512 × 512 sum, allowed beyond a reported error estimate.
ROUNDING = 1e-12
SAME_ALGORITHM = 1e-12
RNG = np.random.default_rng(20261216)


def _dir(theta, phi):
    return np.array([math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi),
                     math.cos(theta)])


# ---------------------------------------------------------------- Fresnel --

def fresnel_dielectric(cos_i, eta):
    """Born & Wolf §1.5.2 in angle form: r_s = −sin(θi − θt)/sin(θi + θt),
    r_p = tan(θi − θt)/tan(θi + θt); the normal-incidence limit
    ((η − 1)/(η + 1))²."""
    ti = math.acos(min(max(cos_i, 0.0), 1.0))
    s = math.sin(ti) / eta
    if s >= 1.0:
        return 1.0
    if ti == 0.0:
        return ((eta - 1) / (eta + 1)) ** 2
    tt = math.asin(s)
    rs = -math.sin(ti - tt) / math.sin(ti + tt)
    rp = math.tan(ti - tt) / math.tan(ti + tt) if ti + tt != math.pi / 2 else 0.0
    return (rs * rs + rp * rp) / 2


def fresnel_conductor(cos_i, eta, k):
    """pbrt-v3's FrConductor (real arithmetic, after Lafortune's notes)."""
    c = min(max(cos_i, 0.0), 1.0)
    c2 = c * c
    s2 = 1 - c2
    e2, k2 = eta * eta, k * k
    t0 = e2 - k2 - s2
    a2b2 = math.sqrt(t0 * t0 + 4 * e2 * k2)
    t1 = a2b2 + c2
    a = math.sqrt(max(0.5 * (a2b2 + t0), 0.0))
    t2 = 2 * c * a
    rs = (t1 - t2) / (t1 + t2)
    t3 = c2 * a2b2 + s2 * s2
    t4 = t2 * s2
    rp = rs * (t3 - t4) / (t3 + t4)
    return (rp + rs) / 2


def fresnel(spec, c):
    kind = spec["kind"]
    if kind == "none":
        return 1.0
    if kind == "schlick":
        return spec["f0"] + (1 - spec["f0"]) * (1 - c) ** 5
    if kind == "dielectric":
        return fresnel_dielectric(c, spec["eta"])
    return fresnel_conductor(c, spec["eta"], spec["k"])


# ------------------------------------------------------------------ BRDFs --

def _tan2(w):
    return (1 - w[2] ** 2) / w[2] ** 2


def _phi(w):
    return math.atan2(w[1], w[0])


def ggx_d(h, ax, ay):
    t2 = _tan2(h)
    p = _phi(h)
    e = 1 + t2 * (math.cos(p) ** 2 / ax ** 2 + math.sin(p) ** 2 / ay ** 2)
    return 1 / (math.pi * ax * ay * h[2] ** 4 * e * e)


def beckmann_d(h, ax, ay):
    t2 = _tan2(h)
    p = _phi(h)
    return math.exp(-t2 * (math.cos(p) ** 2 / ax ** 2 + math.sin(p) ** 2 / ay ** 2)) / (
        math.pi * ax * ay * h[2] ** 4)


def smith_lambda(w, ax, ay, dist):
    p = _phi(w)
    alpha = math.sqrt(math.cos(p) ** 2 * ax ** 2 + math.sin(p) ** 2 * ay ** 2)
    tan_t = math.sqrt(_tan2(w))
    if tan_t == 0:
        return 0.0
    if dist == "ggx":
        return (-1 + math.sqrt(1 + (alpha * tan_t) ** 2)) / 2
    a = 1 / (alpha * tan_t)
    return (scipy.special.erf(a) - 1) / 2 + math.exp(-a * a) / (2 * a * math.sqrt(math.pi))


def brdf(m, wo, wi):
    """f_r of the model described by the request dict ``m``."""
    if wo[2] <= 0 or wi[2] <= 0:
        return 0.0
    name = m["model"]
    r = m.get("reflectance", 1.0)
    h = (wo + wi) / np.linalg.norm(wo + wi)
    if name == "lambert":
        return r / math.pi
    if name == "oren-nayar":
        s2 = m["sigma"] ** 2
        A, B = 1 - 0.5 * s2 / (s2 + 0.33), 0.45 * s2 / (s2 + 0.09)
        ti, to = math.acos(wi[2]), math.acos(wo[2])
        alpha, beta = max(ti, to), min(ti, to)
        dphi = _phi(wi) - _phi(wo)
        return r / math.pi * (A + B * max(0.0, math.cos(dphi)) * math.sin(alpha) * math.tan(beta))
    if name in ("phong", "phong-original"):
        refl = np.array([-wo[0], -wo[1], wo[2]])
        ca = float(np.dot(refl, wi))
        if ca <= 0:
            return 0.0
        n = m["exponent"]
        if name == "phong":
            return r * (n + 2) / (2 * math.pi) * ca ** n
        return r * ca ** n / wi[2]
    if name == "blinn-phong":
        n = m["exponent"]
        norm = (n + 2) * (n + 4) / (8 * math.pi * (2 ** (-n / 2) + n))
        return r * norm * h[2] ** n
    if name in ("ggx", "beckmann"):
        ax = m["alpha"]
        ay = m.get("alpha_y", ax)
        d = ggx_d(h, ax, ay) if name == "ggx" else beckmann_d(h, ax, ay)
        lo, li = smith_lambda(wo, ax, ay, name), smith_lambda(wi, ax, ay, name)
        g = 1 / (1 + lo + li) if m.get("smith", "height-correlated") == "height-correlated" \
            else 1 / ((1 + lo) * (1 + li))
        f = fresnel(m.get("fresnel", {"kind": "none"}), float(np.dot(wo, h)))
        return d * g * f / (4 * wo[2] * wi[2])
    if name == "ashikhmin-shirley":
        rs, rd, nu, nv = m["rs"], m["rd"], m["nu"], m["nv"]
        kh = float(np.dot(wi, h))
        ph = _phi(h)
        e = nu * math.cos(ph) ** 2 + nv * math.sin(ph) ** 2
        f = rs + (1 - rs) * (1 - kh) ** 5
        spec = math.sqrt((nu + 1) * (nv + 1)) / (8 * math.pi) * h[2] ** e / (
            kh * max(wi[2], wo[2])) * f
        diff = 28 * rd / (23 * math.pi) * (1 - rs) * (1 - (1 - wi[2] / 2) ** 5) * (
            1 - (1 - wo[2] / 2) ** 5)
        return spec + diff
    raise ValueError(name)


MODELS = [
    {"model": "lambert", "reflectance": 0.7},
    {"model": "oren-nayar", "reflectance": 0.8, "sigma": 0.5},
    {"model": "phong", "reflectance": 0.9, "exponent": 8.0},
    {"model": "phong-original", "reflectance": 0.5, "exponent": 3.0},
    {"model": "blinn-phong", "reflectance": 1.0, "exponent": 12.0},
    {"model": "ggx", "alpha": 0.4, "fresnel": {"kind": "schlick", "f0": 0.04}},
    {"model": "ggx", "alpha": 0.25, "alpha_y": 0.6, "smith": "separable",
     "fresnel": {"kind": "conductor", "eta": 0.2, "k": 3.4}},
    {"model": "beckmann", "alpha": 0.35, "fresnel": {"kind": "dielectric", "eta": 1.5}},
    {"model": "beckmann", "alpha": 0.5, "alpha_y": 0.2, "smith": "separable"},
    {"model": "ashikhmin-shirley", "rs": 0.1, "rd": 0.7, "nu": 5.0, "nv": 20.0},
]


def _label(m):
    return " ".join(f"{k}={v}" for k, v in m.items() if k != "fresnel") + (
        f" F={m['fresnel']['kind']}" if "fresnel" in m else "")


def albedo_reference(m, theta):
    wo = _dir(theta, 0.0)

    def f(t, p):
        wi = _dir(t, p)
        return brdf(m, wo, wi) * wi[2] * math.sin(t)

    value, _ = scipy.integrate.dblquad(f, 0, 2 * math.pi, 0, math.pi / 2,
                                       epsabs=1e-11, epsrel=1e-11)
    return value


def make(m):
    """The package's model for the request dict ``m`` (isotropic microfacet
    models through ``Microfacet.isotropic``, which the row then records)."""
    name = m["model"]
    r = m.get("reflectance", 1.0)
    if name == "lambert":
        return tb.Lambert(r)
    if name == "oren-nayar":
        return tb.OrenNayar(r, m["sigma"])
    if name == "phong":
        return tb.Phong(r, m["exponent"])
    if name == "phong-original":
        return tb.Phong.original(r, m["exponent"])
    if name == "blinn-phong":
        return tb.BlinnPhong(r, m["exponent"])
    if name in ("ggx", "beckmann"):
        f = dict(m.get("fresnel", {"kind": "none"}))
        fresnel = tb.Fresnel(f.pop("kind"), **f)
        smith = m.get("smith", "height-correlated")
        if "alpha_y" in m:
            return tb.Microfacet(name, m["alpha"], m["alpha_y"], smith, fresnel)
        return tb.Microfacet.isotropic(name, m["alpha"], smith, fresnel)
    if name == "ashikhmin-shirley":
        return tb.AshikhminShirley(m["rs"], m["rd"], m["nu"], m["nv"])
    raise ValueError(name)


_ALBEDO = {}


def albedo_ref(m, theta):
    """``albedo_reference``, computed once per model and angle."""
    key = (_label(m), theta)
    if key not in _ALBEDO:
        _ALBEDO[key] = albedo_reference(m, theta)
    return _ALBEDO[key]


#: The adaptive integrator run at its default absolute tolerance 1e-6; its
#: values must lie within their own error estimates of scipy's, so the
#: difference is at most 1e-6 absolute, which on the smallest albedo scale
#: of a case here (GGX with Schlick F₀ = 0.04, 0.062) is 1.6e-5 of scale.
ADAPTIVE_TOLERANCE = 1e-6
ADAPTIVE_ALBEDO = 2e-5
#: Monte Carlo estimates are checked against scipy at five of their own
#: standard errors (a normal error exceeds that with probability 6e-7; the
#: seeds are fixed, so the rows are deterministic). The rows' tolerances are
#: the largest 5σ of their cases relative to the case's scale: stratified and
#: Halton 1.5e-3 (measured errors ≤ 4e-4), cosine-weighted and BRDF
#: sampling at 2^18 samples 2.5e-2 (measured ≤ 8e-3).
STANDARD_ERRORS = 5.0
MONTE_CARLO_STRATIFIED = 2e-3
MONTE_CARLO_IMPORTANCE = 3e-2
#: The visible-normal estimate of E[cos θh] over 65,536 draws: its 5σ is
#: at most 1.5e-3 of the value here (measured errors ≤ 5e-4).
VISIBLE_MEAN = 2e-3
#: A histogram of N draws: each bin's fraction has a binomial standard error
#: √(p(1 − p)/N); with N = 200,000 and p = 1/40 that is 3.5e-4, so five of
#: them (the stated confidence: exceeded by one bin of 40 with probability
#: 2.3e-5) is 7e-2 of p.
HISTOGRAM_DRAWS = 200_000
HISTOGRAM = 7.1e-2
#: scipy's dblquad at epsabs = epsrel = 1e-12 against our Gauss–Legendre
#: product rule on smooth integrands: both converge to ~1e-14.
QUADRATURE = 1e-12
#: erf(erf⁻¹(x)) = x to a few ulps in both (Halley-refined here, scipy's
#: Cephes ndtri-based erfinv there); relative to values near 0 too.
ERF_INV = 1e-13


def within_standard_errors(row, label, want):
    """An extract that fails the row where a Monte Carlo ``(values, errors)``
    answer is more than STANDARD_ERRORS of its own errors (plus rounding)
    from ``want``, and returns the values."""
    def extract(answer):
        values, errors = answer
        for a, e, w in zip(np.atleast_1d(values), np.atleast_1d(errors), want):
            if abs(a - w) > STANDARD_ERRORS * e + ROUNDING * abs(w):
                row.fail(f"{label}: |{a} − {w}| exceeds {STANDARD_ERRORS} × {e:.2e}")
        return np.atleast_1d(values)
    return extract


def brdf_rows(Row):
    rows = []
    top = math.cos(math.radians(89.0))
    # f_r at random direction pairs, at least 1° above the surface.
    row = Row("brdf eval: 10 models (Lambert … Ashikhmin–Shirley)",
              "numpy from the papers in angle/tangent form", SAME_FORMULA,
              "60 direction pairs per model, θ ≤ 89°", kind="independent")
    for m in MODELS:
        wo, wi, want = [], [], []
        for _ in range(60):
            ws = []
            for _ in range(2):
                z = RNG.uniform(top, 1.0)
                ws.append(_dir(math.acos(z), RNG.uniform(0, 2 * math.pi)))
            wo.append(ws[0])
            wi.append(ws[1])
            want.append(brdf(m, ws[0], ws[1]))
        row.case(lambda m=m, wo=np.array(wo), wi=np.array(wi): make(m).eval(wo, wi), want,
                 label=_label(m))
    rows.append(row)

    thetas = [0.0, math.radians(30), math.radians(60), math.radians(80)]

    def within_estimate(row, label, want, slack):
        def extract(answer):
            # Our own error estimate must bound the difference from scipy,
            # up to ``slack``.
            values, errors = answer
            for a, e, w in zip(values, errors, want):
                if abs(a - w) > e + slack:
                    row.fail(f"{label}: |{a} − {w}| exceeds the reported error {e:.2e}")
            return values
        return extract

    for kinked, tolerance, reason, bound in [
            (False, ALBEDO_QUADRATURE, "smooth lobes", None),
            (True, KINKED_QUADRATURE, "Oren–Nayar and Ashikhmin–Shirley: max() kinks",
             "a product rule converges as n⁻² across a kink: 512 × 512 nodes leave 5e-8 to "
             "1.2e-6 (measured), and each value lies within its own half-rule error estimate")]:
        row = Row(f"brdf albedo, Gauss–Legendre 512 × 512 ({reason})",
                  "scipy dblquad of the numpy BRDFs, epsrel 1e-11", tolerance,
                  kind="independent", bound=bound, scaled_only=True)
        table = []
        for m in MODELS:
            if (m["model"] in KINKED) != kinked:
                continue
            want = [albedo_ref(m, t) for t in thetas]
            table.append((_label(m), want))
            row.case(lambda m=m: make(m).albedo(thetas, integrator="gauss-legendre", n_theta=512,
                                                n_phi=512),
                     want, within_estimate(row, _label(m), want, ROUNDING), label=_label(m))
        row.note = "θo = 0°, 30°, 60°, 80°; each within its own error estimate; " + "; ".join(
            f"{label}: " + ", ".join(f"{v:.6f}" for v in w) for label, w in table)
        rows.append(row)

    row = Row("brdf albedo, adaptive Gauss–Kronrod on the sampler's square (tolerance 1e-6)",
              "scipy dblquad of the numpy BRDFs, epsrel 1e-11", ADAPTIVE_ALBEDO,
              "θo = 0°, 30°, 60°, 80°, 9 models, each within its own error estimate; Phong's "
              "original lobe (cut by the horizon) does not reach 1e-6 within the default budget "
              "and must say so", kind="independent", scaled_only=True,
              bound="the requested absolute tolerance 1e-6 over the smallest case scale (0.062)")
    for m in MODELS:
        if m["model"] == "phong-original":
            row.case(lambda m=m: make(m).albedo(thetas, tolerance=ADAPTIVE_TOLERANCE), None,
                     error="raise the tolerance or the budget", label=_label(m))
            continue
        want = [albedo_ref(m, t) for t in thetas]
        row.case(lambda m=m: make(m).albedo(thetas, tolerance=ADAPTIVE_TOLERANCE), want,
                 within_estimate(row, _label(m), want, 1e-11), label=_label(m))
    rows.append(row)

    mc_thetas = [0.0, math.radians(60)]
    for title, tolerance, integrators, bound in [
            ("stratified, Halton", MONTE_CARLO_STRATIFIED,
             [dict(integrator="stratified", k=181), dict(integrator="halton", n=8192)],
             "5 standard errors of the noisiest case (Beckmann anisotropic, stratified: 1.5e-3 "
             "of scale)"),
            ("cosine-weighted, BRDF sampling", MONTE_CARLO_IMPORTANCE,
             [dict(integrator="cosine", n=1 << 18), dict(integrator="brdf-sampling", n=1 << 18)],
             "5 standard errors of the noisiest case (GGX under cosine sampling: 2.2e-2 of "
             "scale)")]:
        row = Row(f"brdf albedo by Monte Carlo: {title}",
                  "scipy dblquad of the numpy BRDFs, epsrel 1e-11", tolerance,
                  "θo = 0°, 60°; GGX, Beckmann anisotropic, Blinn–Phong, Oren–Nayar; seed 1; each "
                  "within 5 of its own standard errors", kind="independent", scaled_only=True,
                  bound=bound)
        for m in [MODELS[5], MODELS[8], MODELS[4], MODELS[1]]:
            want = [albedo_ref(m, t) for t in mc_thetas]
            for kwargs in integrators:
                label = f"{_label(m)} {kwargs['integrator']}"
                row.case(lambda m=m, kwargs=kwargs: make(m).albedo(mc_thetas, seed=1, **kwargs),
                         want, within_standard_errors(row, label, want), label=label)
        rows.append(row)

    row = Row("brdf albedo closed forms", "1 − ln 2 (GGX α = 1, F = 1, height-correlated, "
              "θo = 0); R (Lambert)", SAME_ALGORITHM, kind="independent")
    ggx1 = {"model": "ggx", "alpha": 1.0}
    row.case(lambda: make(ggx1).albedo([0.0], integrator="gauss-legendre", n_theta=64, n_phi=8),
             [1 - math.log(2)], lambda a: a[0])
    lam = {"model": "lambert", "reflectance": 0.3}
    row.case(lambda: make(lam).albedo([0.0, 0.7, 1.5], integrator="gauss-legendre", n_theta=16,
                                      n_phi=8), [0.3] * 3, lambda a: a[0])
    row.case(lambda: make(lam).albedo([0.0, 0.7, 1.5]), [0.3] * 3, lambda a: a[0])
    rows.append(row)

    row = Row("Microfacet D, Λ, G₁, G (Beckmann, GGX; isotropic and anisotropic)",
              "numpy in tangent form, scipy.special.erf", SAME_FORMULA,
              "40 directions per case, θ ≤ 89°; the isotropic cases built by Microfacet.isotropic",
              kind="independent")
    for dist in ["beckmann", "ggx"]:
        for ax, ay, smith in [(0.3, 0.3, "height-correlated"), (0.6, 0.15, "separable"),
                              (1.5, 1.5, "height-correlated")]:
            a, b, want = [], [], {"d": [], "lambda": [], "g1": [], "g": []}
            for _ in range(40):
                ws = [_dir(math.acos(RNG.uniform(top, 1.0)), RNG.uniform(0, 2 * math.pi))
                      for _ in range(2)]
                a.append(ws[0])
                b.append(ws[1])
                d = (ggx_d if dist == "ggx" else beckmann_d)(ws[0], ax, ay)
                la = smith_lambda(ws[0], ax, ay, dist)
                lb = smith_lambda(ws[1], ax, ay, dist)
                g = 1 / (1 + la + lb) if smith == "height-correlated" else 1 / ((1 + la) * (1 + lb))
                for k, v in (("d", d), ("lambda", la), ("g1", 1 / (1 + la)), ("g", g)):
                    want[k].append(v)
            spec = {"model": dist, "alpha": ax, "smith": smith}
            if ay != ax:
                spec["alpha_y"] = ay

            def terms(spec=spec, a=np.array(a), b=np.array(b)):
                mf = make(spec)
                return {"d": mf.d(a), "lambda": mf.lambda_(a), "g1": mf.g1(a), "g": mf.g(a, b)}
            row.case(terms, want, label=f"{dist} {ax} {ay} {smith}")
    rows.append(row)

    row = Row("Microfacet::isotropic is Microfacet::new with α_x = α_y",
              "tristimulus.brdf.Microfacet(d, α, α) (the library itself)", 0.0,
              "eval, D and Λ at 50 directions, GGX and Beckmann, α = 0.05, 0.4, 2",
              kind="self-consistency")
    ws = np.array([_dir(math.acos(RNG.uniform(top, 1.0)), RNG.uniform(0, 2 * math.pi))
                   for _ in range(100)])
    for dist in ["ggx", "beckmann"]:
        for alpha in [0.05, 0.4, 2.0]:
            full = tb.Microfacet(dist, alpha, alpha, fresnel=tb.Fresnel.dielectric(1.5))
            want = [full.eval(ws[:50], ws[50:]), full.d(ws[:50]), full.lambda_(ws[50:])]

            def iso(dist=dist, alpha=alpha):
                m = tb.Microfacet.isotropic(dist, alpha, fresnel=tb.Fresnel.dielectric(1.5))
                return [m.eval(ws[:50], ws[50:]), m.d(ws[:50]), m.lambda_(ws[50:])]
            row.case(iso, want, label=f"{dist} α={alpha}")
    rows.append(row)

    row = Row("Brdf::sample and Brdf::pdf agree with eval (every model and a mixture)",
              "tristimulus.brdf eval and pdf at the drawn directions (the library itself)", 0.0,
              "500 draws per model from a direction 40° off the normal; the drawn value and pdf "
              "must equal eval and pdf there exactly; is_reciprocal and sampler_breaks must say "
              "which models are reciprocal (all but Phong's original) and which samplers switch "
              "branch (Ashikhmin–Shirley, the mixture)", kind="self-consistency")
    wo = _dir(math.radians(40), 0.3)
    u = RNG.uniform(0, 1, (500, 2))
    for m in MODELS + [None]:
        def drawn(m=m):
            b = tb.Mixture(tb.Lambert(0.5), tb.Microfacet.isotropic("ggx", 0.2), 0.3) if m is None \
                else make(m)
            wi, value, pdf = b.sample(wo, u)
            ok = pdf > 0
            if ok.sum() < 100:
                row.fail(f"{m}: only {ok.sum()} of 500 draws kept")
            if b.is_reciprocal() != (m is None or m["model"] != "phong-original"):
                row.fail(f"{m}: is_reciprocal() is {b.is_reciprocal()}")
            return [value[ok], pdf[ok]]

        def evaluated(m=m):
            b = tb.Mixture(tb.Lambert(0.5), tb.Microfacet.isotropic("ggx", 0.2), 0.3) if m is None \
                else make(m)
            wi, _, pdf = b.sample(wo, u)
            ok = pdf > 0
            if (m is None or m["model"] == "ashikhmin-shirley") != bool(b.sampler_breaks()):
                row.fail(f"{m}: sampler_breaks() {b.sampler_breaks()}")
            return [b.eval(wo, wi[ok]), b.pdf(wo, wi[ok])]
        label = "mixture" if m is None else _label(m)
        row.case(drawn, evaluated(), label=label)
        row.case(evaluated, drawn(), label=label)
    rows.append(row)

    rows.append(normal_sampler_row(Row))
    rows.append(visible_normal_row(Row))

    row = Row("LocalModel::shade (ambient + f_att (diffuse + specular), several lights)",
              "numpy from Foley et al. §16.1 eq. 16.14–16.16", SAME_FORMULA,
              "12 random scenes of 4 lights, Phong and Blinn highlights, n ∈ {0, 1, 10, 80}",
              kind="independent")
    for highlight in ["reflection", "halfway"]:
        for _ in range(6):
            coeffs = [RNG.uniform(0, 0.2), RNG.uniform(0, 1), RNG.uniform(0, 1),
                      float(RNG.choice([0.0, 1.0, 10.0, 80.0])), RNG.uniform(0, 1),
                      RNG.uniform(0, 0.5), RNG.uniform(0, 0.3)]
            point = RNG.normal(size=3)
            normal = RNG.normal(size=3)
            eye = point + 3 * normal / np.linalg.norm(normal) + RNG.normal(size=3)
            lights = np.array([np.concatenate([point + RNG.normal(size=3) * 2, [RNG.uniform(0.5, 5)]])
                               for _ in range(4)])
            ka, kd, ks, n, c1, c2, c3 = coeffs
            N = normal / np.linalg.norm(normal)
            V = (eye - point) / np.linalg.norm(eye - point)
            total = ka
            for l in lights:
                d = np.linalg.norm(l[:3] - point)
                L = (l[:3] - point) / d
                nl = float(N @ L)
                if nl <= 0:
                    continue
                if highlight == "reflection":
                    cos = float((2 * nl * N - L) @ V)
                else:
                    H = (L + V) / np.linalg.norm(L + V)
                    cos = float(N @ H)
                spec = ks * cos ** n if cos > 0 else 0.0
                f_att = min(1 / (c1 + c2 * d + c3 * d * d), 1.0)
                total += f_att * l[3] * (kd * nl + spec)
            row.case(lambda coeffs=coeffs, highlight=highlight, point=point, normal=normal, eye=eye,
                     lights=lights: tb.LocalModel(*coeffs[:4], tuple(coeffs[4:]), highlight).shade(
                         point, normal, eye, lights), [total])
    rows.append(row)

    row = Row("Fresnel: Schlick, dielectric, conductor",
              "Born & Wolf angle form; pbrt-v3 FrConductor", SAME_FORMULA,
              "gold-like, aluminium-like and κ = 0 conductors; glass, water from inside (TIR), "
              "diamond; each through Fresnel.eval and the broadcasting fresnel_* function",
              kind="independent")
    cosines = np.concatenate([[1.0, 0.999999, 0.5, 0.1, 0.01], RNG.uniform(0.02, 1.0, 30)])
    for spec in [{"kind": "schlick", "f0": 0.04}, {"kind": "dielectric", "eta": 1.5},
                 {"kind": "dielectric", "eta": 1 / 1.33}, {"kind": "dielectric", "eta": 2.4},
                 {"kind": "conductor", "eta": 0.2, "k": 3.4},
                 {"kind": "conductor", "eta": 1.5, "k": 0.0},
                 {"kind": "conductor", "eta": 2.9, "k": 3.1}]:
        want = [fresnel(spec, c) for c in cosines]
        kind = spec["kind"]
        if kind == "schlick":
            row.case(lambda s=spec: tb.Fresnel.schlick(s["f0"]).eval(cosines), want)
            row.case(lambda s=spec: tb.fresnel_schlick(cosines, s["f0"]), want)
        elif kind == "dielectric":
            row.case(lambda s=spec: tb.Fresnel.dielectric(s["eta"]).eval(cosines), want)
            row.case(lambda s=spec: tb.fresnel_dielectric(cosines, s["eta"]), want)
        else:
            row.case(lambda s=spec: tb.Fresnel.conductor(s["eta"], s["k"]).eval(cosines), want)
            row.case(lambda s=spec: tb.fresnel_conductor(cosines, s["eta"], s["k"]), want)
    row.case(lambda: tb.fresnel_schlick(0.5, [0.1, 1.5]), None, error="Schlick F0")
    rows.append(row)

    rows += hemisphere_rows(Row)

    row = Row("microfacet::erf_inv", "scipy.special.erfinv", ERF_INV,
              "201 points on (−1, 1) and the tails 1 − 10⁻ᵏ, k = 1 … 15", kind="independent",
              scaled_only=True)
    x = np.concatenate([np.linspace(-0.999, 0.999, 201), 1 - 10.0 ** -np.arange(1, 16)])
    row.case(lambda: tb.erf_inv(x), scipy.special.erfinv(x))
    rows.append(row)

    row = Row("Spectral<Q>::luminous / total / luminous_efficacy (flux, irradiance, "
              "intensity, radiance)",
              "colour.luminous_flux(sd, lef, K_m); numpy.trapezoid", SAME_ALGORITHM,
              "efficacy here is K_m × efficiency with the vision's own K_m (1700 lm/W "
              "scotopic); colour.luminous_efficacy always uses 683")
    for sd in [SDS_ILLUMINANTS["A"], SDS_ILLUMINANTS["D65"],
               sd_blackbody(5000, SpectralShape(360, 830, 1))]:
        for vision, lef, km in [
                ("photopic", SDS_LEFS_PHOTOPIC["CIE 1924 Photopic Standard Observer"], 683),
                ("scotopic", SDS_LEFS_SCOTOPIC["CIE 1951 Scotopic Standard Observer"], 1700)]:
            lum = colour.luminous_flux(sd, lef, km)
            total = float(np.trapezoid(sd.values, sd.wavelengths))
            for quantity in ["flux", "irradiance", "intensity", "radiance"]:
                row.case(lambda sd=sd, quantity=quantity, vision=vision: [
                    tristimulus.radiometry.spectral_luminous(sd, vision, quantity),
                    tristimulus.radiometry.spectral_total(sd, quantity),
                    tristimulus.radiometry.spectral_luminous_efficacy(sd, vision, quantity)],
                    [lum, total, lum / total])
    rows.append(row)
    rows.append(render_row(Row))
    return rows


def normal_sampler_row(Row):
    """Microfacet::sample_normal against D(h) cos θh in closed form."""
    row = Row("Microfacet::sample_normal: histogram against D(h) cos θh",
              "closed-form CDFs of the stretched slope (GGX t/(1 + t), Beckmann 1 − e⁻ᵗ) and "
              "uniform stretched azimuth", HISTOGRAM,
              f"{HISTOGRAM_DRAWS} draws (numpy seed 20261216) in 10 × 4 equal-probability bins "
              "of (stretched tan²θ, stretched φ); every bin also within 5 binomial standard "
              "errors", kind="independent",
              bound="5 binomial standard errors of a bin of p = 1/40 over 200,000 draws")
    rng = np.random.default_rng(20261216)
    u = rng.uniform(0, 1, (HISTOGRAM_DRAWS, 2))
    for dist in ["ggx", "beckmann"]:
        for ax, ay in [(0.1, 0.1), (0.5, 0.5), (1.2, 1.2), (0.3, 0.8)]:
            def histogram(dist=dist, ax=ax, ay=ay):
                h = (tb.Microfacet.isotropic(dist, ax) if ax == ay else
                     tb.Microfacet(dist, ax, ay)).sample_normal(u)
                sx, sy = h[:, 0] / (ax * h[:, 2]), h[:, 1] / (ay * h[:, 2])
                t = sx * sx + sy * sy
                cdf = t / (1 + t) if dist == "ggx" else -np.expm1(-t)
                phi = np.mod(np.arctan2(sy, sx), 2 * np.pi) / (2 * np.pi)
                counts, _, _ = np.histogram2d(cdf, phi, bins=[10, 4], range=[[0, 1], [0, 1]])
                p = counts.ravel() / len(u)
                sigma = math.sqrt((1 / 40) * (1 - 1 / 40) / len(u))
                worst = np.max(np.abs(p - 1 / 40)) / sigma
                if worst > 5:
                    row.fail(f"{dist} ({ax}, {ay}): a bin is {worst:.1f} standard errors off")
                return p
            row.case(histogram, [1 / 40] * 40, label=f"{dist} ({ax}, {ay})")
    return row


def visible_normal_row(Row):
    """Microfacet::sample_visible_normal and visible_normal_pdf."""
    row = Row("Microfacet::sample_visible_normal: the mean cos θh of the visible normals",
              "G₁(ωo)/cos θo · scipy dblquad of (ωo · h)⁺ D(h) cos θh (numpy D and Λ)",
              VISIBLE_MEAN,
              "E[cos θh] over 65,536 draws (numpy seed 7), each within 5 of its standard errors; "
              "visible_normal_pdf checked against G₁(ωo) (ωo·h)⁺ D / cos θo in numpy at the "
              "same draws (within 1e-12)", kind="independent",
              bound="5 standard errors of the estimate (at most 1.5e-3 of the value)")
    rng = np.random.default_rng(7)
    u = rng.uniform(0, 1, (65536, 2))
    for dist in ["ggx", "beckmann"]:
        for ax, ay, theta_o in [(0.5, 0.5, 1.0), (0.2, 0.6, 1.3), (1.0, 1.0, 0.3)]:
            wo = _dir(theta_o, 0.4)
            d_np = ggx_d if dist == "ggx" else beckmann_d
            g1 = 1 / (1 + smith_lambda(wo, ax, ay, dist))

            def moment(t, p, wo=wo, ax=ax, ay=ay, d_np=d_np):
                h = _dir(t, p)
                return max(h @ wo, 0.0) * d_np(h, ax, ay) * h[2] * math.sin(t)

            def upper(p, wo=wo):
                # ωo · h > 0 below θ = atan2(cos θo, −c) where c = sin θo cos(φ − φo) < 0.
                c = wo[0] * math.cos(p) + wo[1] * math.sin(p)
                return min(math.pi / 2, math.atan2(wo[2], -c)) if c < 0 else math.pi / 2
            integral, _ = scipy.integrate.dblquad(moment, 0, 2 * math.pi, 0, upper,
                                                  epsabs=1e-12, epsrel=1e-12)
            want = g1 / wo[2] * integral

            def estimate(dist=dist, ax=ax, ay=ay, wo=wo, g1=g1, d_np=d_np):
                m = tb.Microfacet(dist, ax, ay)
                h = m.sample_visible_normal(wo, u)
                pdf = m.visible_normal_pdf(wo, h)
                # D in slope form, vectorised, checked against ggx_d / beckmann_d.
                t = (h[:, 0] / ax) ** 2 + (h[:, 1] / ay) ** 2
                z2 = h[:, 2] ** 2
                d = (1 / (math.pi * ax * ay * (t + z2) ** 2) if dist == "ggx" else
                     np.exp(-t / z2) / (math.pi * ax * ay * z2 * z2))
                probe = np.array([d_np(x, ax, ay) for x in h[:50]])
                if np.max(np.abs(d[:50] - probe) / probe) > 1e-12:
                    row.fail(f"{dist}: the vectorised D differs from ggx_d/beckmann_d")
                ours = g1 * np.clip(h @ wo, 0, None) * d / wo[2]
                worst = np.max(np.abs(pdf - ours) / ours)
                if worst > 1e-12:
                    row.fail(f"{dist} ({ax}, {ay}): visible_normal_pdf differs from numpy by {worst:.2e}")
                mean = h[:, 2].mean()
                se = h[:, 2].std(ddof=1) / math.sqrt(len(h))
                return [mean], [se]
            label = f"{dist} ({ax}, {ay}) θo={theta_o}"
            row.case(estimate, [want], within_standard_errors(row, label, [want]), label=label)
    return row


def hemisphere_rows(Row):
    """The hemisphere integrators on Python integrands against scipy."""
    axis = _dir(0.6, 1.1)
    integrands = [
        ("cos θ", lambda x, y, z: z),
        ("cos³θ", lambda x, y, z: z ** 3),
        ("lobe", lambda x, y, z: math.exp(-8 * (1 - (x * axis[0] + y * axis[1] + z * axis[2])))),
        ("(1 + sin θ cos φ)²", lambda x, y, z: (1 + x) ** 2),
    ]
    wants = [scipy.integrate.dblquad(lambda t, p, f=f: f(*_dir(t, p)) * math.sin(t),
                                     0, 2 * math.pi, 0, math.pi / 2, epsabs=1e-12,
                                     epsrel=1e-12)[0] for _, f in integrands]
    note = ("integrands cos θ, cos³θ, a lobe e^(−8(1 − ω·a)) about a tilted axis a and "
            "(1 + sin θ cos φ)²")
    rows = []
    row = Row("hemisphere integrators: Gauss–Legendre product rule",
              "scipy dblquad in (θ, φ), epsabs = epsrel = 1e-12", QUADRATURE,
              note + "; 48 × 96 nodes", kind="independent")
    for (label, f), want in zip(integrands, wants):
        row.case(lambda f=f: tb.hemisphere_integral(f, "gauss-legendre", n_theta=48, n_phi=96)[0],
                 [want], label=label)
    rows.append(row)
    for title, tolerance, integrators, bound in [
            ("stratified, Halton", MONTE_CARLO_STRATIFIED,
             [dict(integrator="stratified", k=128), dict(integrator="halton", n=4096)],
             "5 standard errors of the noisiest case (the lobe, Halton: 1.3e-3)"),
            ("cosine-weighted", MONTE_CARLO_IMPORTANCE, [dict(integrator="cosine", n=1 << 18)],
             "5 standard errors of the noisiest case ((1 + sin θ cos φ)²: 2.5e-2)")]:
        row = Row(f"hemisphere integrators: {title}",
                  "scipy dblquad in (θ, φ), epsabs = epsrel = 1e-12", tolerance,
                  note + "; seed 3, each within 5 of its own standard errors",
                  kind="independent", bound=bound)
        for (label, f), want in zip(integrands, wants):
            for kwargs in integrators:
                name = f"{label} {kwargs['integrator']}"
                row.case(lambda f=f, kwargs=kwargs: tb.hemisphere_integral(f, seed=3, **kwargs),
                         [want], within_standard_errors(row, name, [want]), label=name)
        rows.append(row)
    return rows


def render_row(Row):
    """The package's render against ``tristim render``'s EXR of the same scene."""
    import os
    import subprocess
    import sys
    import tempfile

    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    sys.path.insert(0, os.path.join(root, "python", "tests"))
    from _exr import read_exr

    binary = os.environ.get("TRISTIM") or os.path.join(root, "target", "release", "tristim")
    if not os.environ.get("TRISTIM"):
        subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "tristim"], cwd=root,
                       check=True)
    row = Row("render::path World::render_reported through the package and through the CLI",
              "tristim render's EXR of the same scene and seed (32-bit float channels)", 0.0,
              "point light and Cornell box at 12 × 10 pixels, 4 spp, seed 7: RGB, XYZ and 6 "
              "spectral bins; the package's float64 rounded to float32 equals the EXR bit for bit",
              kind="self-consistency")
    scenes = os.path.join(here, "scenes")
    for scene, extra in [(os.path.join(scenes, "features", "point-light.xml"), {"res": 12}),
                         (os.path.join(scenes, "cornell-box.xml"), {"resx": 12, "resy": 10})]:
        with tempfile.TemporaryDirectory() as tmp:
            out, spectral = os.path.join(tmp, "out.exr"), os.path.join(tmp, "s.exr")
            cmd = [binary, "render", scene, "-o", out, "--spp", "4", "--seed", "7", "--xyz", "-q",
                   "--spectral-exr", spectral, "--spectral-bins", "400:700:6"]
            for k, v in extra.items():
                cmd += ["-D", f"{k}={v}"]
            subprocess.run(cmd, check=True, capture_output=True)
            ch = read_exr(out)
            ch.update(read_exr(spectral))
        f32 = lambda a: np.asarray(a).astype(np.float32).astype(np.float64)  # noqa: E731
        row.case(lambda scene=scene, extra=extra: f32(tristimulus.render.render(
            scene, 4, 7, defines=extra)), np.stack([ch["R"], ch["G"], ch["B"]], -1))
        row.case(lambda scene=scene, extra=extra: f32(tristimulus.render.render(
            scene, 4, 7, defines=extra, output="xyz")), np.stack([ch["X"], ch["Y"], ch["Z"]], -1))
        names = [k for k in sorted(ch) if k.startswith("S0.")]
        row.case(lambda scene=scene, extra=extra: f32(tristimulus.render.render(
            scene, 4, 7, defines=extra, output="spectral", spectral_bins=(400, 700, 6))[0]),
            np.stack([ch[k] for k in names], -1))
    return row


#: Our fit stops at ΔE*ab 1e-9; colour-science integrates its spectrum by
#: the same rectangle rule, so the XYZ it finds differs from the target by
#: the fit's residual (measured ≤ 1.2e-11 absolute, Y of the white 1) and
#: rounding.
FIT_ROUND_TRIP = 1e-10


def recovery_rows(Row):
    """Jakob & Hanika (2019) sigmoid polynomials against colour.recovery."""
    from colour.recovery import sd_Jakob2019, find_coefficients_Jakob2019
    from colour import MSDS_CMFS, SpectralShape as Shape

    rows = []
    shape = Shape(360, 780, 5)
    cmfs = MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(shape)
    d65 = SDS_ILLUMINANTS["D65"].copy().align(shape)
    srgb = colour.RGB_COLOURSPACES["sRGB"]
    rgbs = [[0.8, 0.2, 0.1], [0.1, 0.6, 0.2], [0.05, 0.1, 0.7], [0.9, 0.9, 0.1],
            [0.885809, 0.698859, 0.666422], [0.105421, 0.37798, 0.076425],
            [0.570068, 0.0430135, 0.0443706], [0.02, 0.01, 0.005], [0.3, 0.3, 0.31]]
    xyzs = colour.RGB_to_XYZ(np.array(rgbs), srgb, apply_cctf_decoding=False)
    row = Row("recovery::jakob2019 Fitter::fit: round trip through colour-science",
              "colour.sd_to_XYZ(sd_Jakob2019(our coefficients)) = target XYZ", FIT_ROUND_TRIP,
              scaled_only=True)
    # colour-science's own fits of the first three, for the note.
    theirs = [find_coefficients_Jakob2019(np.array(x))[1] for x in xyzs[:3]]

    def to_xyz(coefficients):
        return [colour.sd_to_XYZ(sd_Jakob2019(c, shape), cmfs, d65, method="Integration") / 100
                for c in coefficients]

    row.case(lambda: tr.Fitter().fit(xyzs), xyzs, lambda a: to_xyz(a[0]))
    row.note = ("9 sRGB colours (the Cornell box's three among them); colour-science's own "
                "find_coefficients_Jakob2019 stops at ΔE*ab " +
                ", ".join(f"{e:.2e}" for e in theirs) + " on the first three (its default "
                "max_error 0.023); ours at ≤ 1e-9")
    rows.append(row)

    row = Row("recovery::jakob2019 SigmoidPolynomial::eval", "colour.recovery.sd_Jakob2019",
              SAME_ALGORITHM, "colour-science's doctest coefficients among them", scaled_only=True)
    wl = np.arange(360, 781, 5.0)
    for c in [[-9e-05, 8.5e-02, -20.0], [1.3723791e-04, -1.3514399e-01, 3.0838973e+01],
              [2e-4, -0.2, 45.0], [0.0, 0.0, 0.3]]:
        row.case(lambda c=c: tr.SigmoidPolynomial(*c).eval(wl), sd_Jakob2019(c, shape).values)
    rows.append(row)

    row = Row("Fitter::white (R ≡ 1 under the fitter's illuminant)",
              "colour.sd_to_XYZ(ones, cmfs, illuminant, 'Integration') / 100", SAME_ALGORITHM,
              "CIE 1931 2° with D65 on 360–780/5 (the default) and D50 on 380–730/10")
    for ill, sh in [("D65", shape), ("D50", Shape(380, 730, 10))]:
        ones = colour.SpectralDistribution(np.ones(len(sh.wavelengths)), sh.wavelengths)
        want = colour.sd_to_XYZ(ones, MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(sh),
                                SDS_ILLUMINANTS[ill].copy().align(sh), method="Integration") / 100
        if ill == "D65":
            row.case(lambda: tr.Fitter.cie1931_d65().white(), want)
        else:
            row.case(lambda sh=sh, ill=ill: tr.Fitter("CIE 1931 2 Degree Standard Observer",
                                                       SDS_ILLUMINANTS[ill], sh).white(), want)
    rows.append(row)

    row = Row("Fitter::fit_rgb + SigmoidPolynomial::to_spectrum: black, white, greys",
              "the constant reflectance r (exact)", SAME_ALGORITHM,
              "RGB (r, r, r), r = 0, 0.02, 0.18, 0.5, 0.9, 1 in sRGB and Rec. 2020: the spectrum "
              "on 360–780/5 is r at every wavelength and ΔE*ab 0", kind="independent")
    for space in ["sRGB", "ITU-R BT.2020"]:
        for r in [0.0, 0.02, 0.18, 0.5, 0.9, 1.0]:
            def grey(r=r, space=space):
                c, de = tr.Fitter().fit_rgb([r, r, r], space)
                return {"values": tr.SigmoidPolynomial(*c).to_spectrum((360, 780, 5)).values,
                        "delta_e": [de]}
            row.case(grey, {"values": [r] * 85, "delta_e": [0.0]}, label=f"{space} {r}")
    rows.append(row)

    fitter_white = tr.Fitter().white()
    white_xy = colour.XYZ_to_xy(fitter_white)
    row = Row("Fitter::fit_rgb + to_spectrum: the RGB cube, other spaces, out of gamut",
              "colour.sd_to_XYZ of the spectrum = normalised_primary_matrix(primaries, fitter "
              "white) · RGB", FIT_ROUND_TRIP,
              "the sRGB cube's 8 corners and a 3³ grid, Display P3 and Rec. 2020 colours inside "
              "the object-colour solid; components outside [0, 1] and Rec. 2020's green "
              "primary (outside the solid under D65) must be refused, not clamped",
              scaled_only=True)
    steps = (0.0, 0.25, 0.6, 1.0)
    cube = np.array([[r, g, b] for r in steps for g in steps for b in steps])
    for space, colours in [("sRGB", cube), ("Display P3", [[0.7, 0.3, 0.2], [0.2, 0.6, 0.4]]),
                           ("ITU-R BT.2020", [[0.6, 0.4, 0.2], [0.3, 0.5, 0.6]])]:
        colours = np.array(colours, float)
        m = colour.normalised_primary_matrix(colour.RGB_COLOURSPACES[space].primaries, white_xy)
        want = colours @ m.T

        def round_trip(space=space, colours=colours):
            c, de = tr.Fitter().fit_rgb(colours, space)
            out = []
            for ci in c:
                s = tr.SigmoidPolynomial(*ci).to_spectrum((360, 780, 5))
                sd = colour.SpectralDistribution(s.values, s.wavelengths)
                out.append(colour.sd_to_XYZ(sd, cmfs, d65, method="Integration") / 100)
            return out
        row.case(round_trip, want, label=space)
    for rgb, space, message in [([1.2, 0.0, 0.0], "sRGB", "each component must be 0 to 1"),
                                ([0.5, -0.01, 0.5], "sRGB", "each component must be 0 to 1"),
                                ([0.0, 1.0, 0.0], "ITU-R BT.2020", "outside the object-colour solid"),
                                ([0.2, 0.2, 0.2], "no such space", "unknown RGB space")]:
        row.case(lambda rgb=rgb, space=space: tr.Fitter().fit_rgb(rgb, space), None, error=message)
    row.case(lambda: tr.Fitter().fit([1.2, 1.2, 1.2]), None, error="outside the object-colour solid")
    row.case(lambda: tr.Fitter().fit([-0.1, 0.2, 0.2]), None, error="negative component")
    rows.append(row)
    return rows
