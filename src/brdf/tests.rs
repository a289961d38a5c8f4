//! Tests of every BRDF: closed forms, energy conservation, reciprocity,
//! positivity and finiteness at the edges, and χ² tests of every sampler
//! against its pdf.

use std::f64::consts::{FRAC_1_PI, FRAC_PI_2, PI, TAU};

use nalgebra::Vector3;

use super::*;
use crate::quadrature::gauss_legendre;
use crate::radiometry::hemisphere::{SplitMix64, direction};

/// Monte Carlo estimates are held to five of their own standard errors
/// (a normal error beyond that has probability 6e-7; the seeds are fixed).
const STANDARD_ERRORS: f64 = 5.0;
/// Quadrature of a smooth integrand with a few hundred nodes each way, and
/// same-arithmetic identities, agree to this.
const QUADRATURE: f64 = 1e-10;
/// χ² significance level for the whole family of sampler tests (Šidák
/// corrected per test, as pbrt-v3's `chi2test`).
const SIGNIFICANCE: f64 = 0.01;

fn ggx(alpha: f64, smith: Smith, fresnel: Fresnel) -> Microfacet {
    Microfacet::isotropic(Distribution::Ggx, alpha, smith, fresnel).unwrap()
}

fn beckmann(alpha: f64, smith: Smith, fresnel: Fresnel) -> Microfacet {
    Microfacet::isotropic(Distribution::Beckmann, alpha, smith, fresnel).unwrap()
}

/// Every energy-conserving model, at several roughnesses, with F = 1 for
/// the microfacet ones (the hardest case for conservation).
fn conserving() -> Vec<(String, Box<dyn Brdf>)> {
    let mut v: Vec<(String, Box<dyn Brdf>)> =
        vec![("lambert".into(), Box::new(Lambert::new(1.0).unwrap()))];
    for n in [0.0, 1.0, 10.0, 100.0, 10_000.0] {
        v.push((
            format!("phong-normalised n={n}"),
            Box::new(Phong::normalised(1.0, n).unwrap()),
        ));
        v.push((
            format!("blinn-phong n={n}"),
            Box::new(BlinnPhong::new(1.0, n).unwrap()),
        ));
    }
    for alpha in [0.0, 0.01, 0.1, 0.3, 0.7, 1.0, 2.0] {
        for smith in [Smith::Separable, Smith::HeightCorrelated] {
            v.push((
                format!("ggx α={alpha} {smith:?}"),
                Box::new(ggx(alpha, smith, Fresnel::None)),
            ));
            v.push((
                format!("beckmann α={alpha} {smith:?}"),
                Box::new(beckmann(alpha, smith, Fresnel::None)),
            ));
        }
    }
    v.push((
        "ggx anisotropic 0.05 × 0.8".into(),
        Box::new(
            Microfacet::new(
                Distribution::Ggx,
                0.05,
                0.8,
                Smith::HeightCorrelated,
                Fresnel::None,
            )
            .unwrap(),
        ),
    ));
    for (nu, nv) in [(1.0, 1.0), (10.0, 1000.0), (1e6, 1.0), (100.0, 100.0)] {
        for (rs, rd) in [(1.0, 0.0), (0.05, 1.0), (0.5, 1.0)] {
            v.push((
                format!("ashikhmin-shirley nu={nu} nv={nv} rs={rs} rd={rd}"),
                Box::new(AshikhminShirley::new(rs, rd, nu, nv).unwrap()),
            ));
        }
    }
    v
}

/// Every reciprocal model: the conserving ones and Oren–Nayar, whose
/// qualitative model reflects up to 1.5 % more than R near grazing.
fn reciprocal() -> Vec<(String, Box<dyn Brdf>)> {
    let mut v = conserving();
    for sigma in [0.0, 0.3, 1.0, 10.0, 1e200] {
        v.push((
            format!("oren-nayar σ={sigma}"),
            Box::new(OrenNayar::new(1.0, sigma).unwrap()),
        ));
    }
    v
}

const THETAS_DEG: [f64; 9] = [0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0, 89.99];

fn wo_at(theta_deg: f64) -> Vector3<f64> {
    direction(theta_deg.to_radians(), 0.3)
}

#[test]
fn lambert_albedo_is_its_reflectance_at_every_angle() {
    for r in [0.0, 0.18, 0.5, 1.0] {
        let b = Lambert::new(r).unwrap();
        for t in THETAS_DEG {
            for integrator in [
                Integrator::GaussLegendre {
                    n_theta: 16,
                    n_phi: 8,
                },
                Integrator::CosineWeighted { n: 64 },
                Integrator::BrdfSampling { n: 64 },
            ] {
                let a = albedo(&b, wo_at(t), integrator, 3).unwrap();
                // cos θ / π is exact for GL; the cosine sampler's weight is
                // R in every sample.
                assert!(
                    (a.value - r).abs() < 1e-14,
                    "R={r} θ={t} {integrator:?}: {a:?}"
                );
            }
        }
    }
}

#[test]
fn ggx_at_alpha_one_has_albedo_one_minus_ln_2() {
    // D = 1/π at α = 1; with F = 1 and height-correlated Smith at normal
    // incidence f cos θi = μ/(2π(1 + μ)), whose integral is 1 − ln 2.
    let b = ggx(1.0, Smith::HeightCorrelated, Fresnel::None);
    let wo = Vector3::z();
    let a = albedo(
        &b,
        wo,
        Integrator::GaussLegendre {
            n_theta: 64,
            n_phi: 8,
        },
        0,
    )
    .unwrap();
    let exact = 1.0 - 2f64.ln();
    assert!((a.value - exact).abs() < 1e-14, "{a:?} vs {exact}");
    // And the sampler agrees within its error.
    let s = albedo(&b, wo, Integrator::BrdfSampling { n: 100_000 }, 11).unwrap();
    assert!(
        (s.value - exact).abs() <= STANDARD_ERRORS * s.error,
        "{s:?}"
    );
    // At normal incidence G₁(ωo) = 1, so the separable form is the same;
    // away from it the separable form shadows more.
    let sep = ggx(1.0, Smith::Separable, Fresnel::None);
    let gl = Integrator::GaussLegendre {
        n_theta: 64,
        n_phi: 64,
    };
    let a_sep = albedo(&sep, wo, gl, 0).unwrap();
    assert!((a_sep.value - exact).abs() < 1e-14, "{a_sep:?}");
    let oblique = wo_at(60.0);
    let (s60, h60) = (
        albedo(&sep, oblique, gl, 0).unwrap(),
        albedo(&b, oblique, gl, 0).unwrap(),
    );
    assert!(s60.value < h60.value - 0.01, "{s60:?} vs {h60:?}");
}

#[test]
fn normalised_lobes_have_albedo_ks_at_normal_incidence() {
    for n in [0.0, 1.0, 5.0, 20.0] {
        for (name, b) in [
            (
                "phong",
                Box::new(Phong::normalised(0.7, n).unwrap()) as Box<dyn Brdf>,
            ),
            ("blinn-phong", Box::new(BlinnPhong::new(0.7, n).unwrap())),
        ] {
            let a = albedo(
                &b,
                Vector3::z(),
                Integrator::GaussLegendre {
                    n_theta: 400,
                    n_phi: 8,
                },
                0,
            )
            .unwrap();
            assert!((a.value - 0.7).abs() < QUADRATURE, "{name} n={n}: {a:?}");
        }
    }
    // Blinn–Phong with n = 0 is Lambert.
    let b = BlinnPhong::new(1.0, 0.0).unwrap();
    assert!((b.eval(wo_at(40.0), wo_at(70.0)) - FRAC_1_PI).abs() < 1e-16);
}

#[test]
fn oren_nayar_closed_forms_at_normal_and_grazing_incidence() {
    for sigma in [0.0, 0.25, 0.5, 1.0] {
        let b = OrenNayar::new(0.8, sigma).unwrap();
        let s2 = sigma * sigma;
        let (a, bb) = (1.0 - s2 / (2.0 * (s2 + 0.33)), 0.45 * s2 / (s2 + 0.09));
        // Normal incidence: the B term vanishes (sin θo = 0): R·A.
        let n = albedo(&b, Vector3::z(), Integrator::CosineWeighted { n: 16 }, 0).unwrap();
        assert!((n.value - 0.8 * a).abs() < 1e-14, "σ={sigma}: {n:?}");
        // θo → 90°: R(A + B/2) (∫ max(0, cos Δφ) dφ = 2, ∫ sin²θ dθ = π/4).
        let wo = direction(FRAC_PI_2 - 1e-7, 0.0);
        let g = albedo(
            &b,
            wo,
            Integrator::GaussLegendre {
                n_theta: 800,
                n_phi: 800,
            },
            0,
        )
        .unwrap();
        // The kink of max(0, cos Δφ) at ±90° limits the product rule to
        // about 1e-8 here (measured: the half rule differs by g.error).
        assert!(
            (g.value - 0.8 * (a + bb / 2.0)).abs() < 1e-6,
            "σ={sigma}: {g:?}"
        );
    }
}

#[test]
fn albedo_never_exceeds_one() {
    // Deterministic where product Gauss–Legendre converges (its half-rule
    // difference below 1e-7): the albedo must be ≤ 1 within that error.
    // Elsewhere (narrow lobes) BRDF sampling, within five standard errors.
    let gl = Integrator::GaussLegendre {
        n_theta: 96,
        n_phi: 192,
    };
    let (mut by_quadrature, mut by_sampling) = (0, 0);
    for (name, b) in conserving() {
        for t in THETAS_DEG {
            let g = albedo(&b, wo_at(t), gl, 0).unwrap();
            let (value, allowance) = if g.error < 1e-7 {
                by_quadrature += 1;
                // Plus the rounding of the 18,432-term sum.
                (g.value, g.error + 1e-12)
            } else {
                by_sampling += 1;
                let a = albedo(&b, wo_at(t), Integrator::BrdfSampling { n: 20_000 }, 5).unwrap();
                (a.value, STANDARD_ERRORS * a.error)
            };
            assert!(value.is_finite() && value >= 0.0, "{name} θ={t}: {value}");
            assert!(
                value <= 1.0 + allowance,
                "{name} θ={t}: albedo {value} (allowed {allowance} above 1)"
            );
        }
    }
    // Both paths are exercised.
    assert!(
        by_quadrature > 100 && by_sampling > 100,
        "{by_quadrature} / {by_sampling}"
    );
}

#[test]
fn oren_nayar_exceeds_its_reflectance_near_grazing() {
    // The qualitative model's documented excess: R(A + B/2) → 1.0152 R at
    // σ = 0.2 as θo → 90°, and the quadrature (deterministic) sees it.
    let b = OrenNayar::new(1.0, 0.2).unwrap();
    let gl = Integrator::GaussLegendre {
        n_theta: 400,
        n_phi: 400,
    };
    let g = albedo(&b, wo_at(89.99), gl, 0).unwrap();
    assert!(g.value > 1.01 && g.value < 1.0153, "{g:?}");
    // And never beyond R·max(A, A + B/2) at any angle or σ.
    for sigma in [0.1, 0.2, 0.5, 1.0] {
        let b = OrenNayar::new(1.0, sigma).unwrap();
        let s2: f64 = sigma * sigma;
        let bound = 1.0 - s2 / (2.0 * (s2 + 0.33)) + 0.45 * s2 / (s2 + 0.09) / 2.0;
        for t in THETAS_DEG {
            let g = albedo(&b, wo_at(t), gl, 0).unwrap();
            assert!(
                g.value <= bound.max(1.0) + g.error,
                "σ={sigma} θ={t}: {g:?}"
            );
        }
    }
}

#[test]
fn phong_as_phong_wrote_it_creates_energy() {
    // The test above would catch a non-conserving model: Phong's own lobe,
    // k_s = 1 and n = 1, sends radiance ∫ cos α dω = 2π/(n + 1) = π towards
    // the normal under unit incident radiance.
    let b = Phong::original(1.0, 1.0).unwrap();
    let a = albedo(
        &b,
        Vector3::z(),
        Integrator::GaussLegendre {
            n_theta: 64,
            n_phi: 8,
        },
        0,
    )
    .unwrap();
    assert!((a.value - PI).abs() < 1e-12, "{a:?}");
    assert!(!b.is_reciprocal());
}

#[test]
fn sampling_and_quadrature_agree_on_broad_lobes() {
    // Where product Gauss–Legendre converges (the broad lobes below; its
    // half-rule error is checked too), the BRDF-sampling estimate must
    // match it: this ties each sampler's value and pdf to eval.
    let broad: Vec<(&str, Box<dyn Brdf>)> = vec![
        ("oren-nayar", Box::new(OrenNayar::new(0.9, 0.6).unwrap())),
        (
            "phong-normalised n=3",
            Box::new(Phong::normalised(1.0, 3.0).unwrap()),
        ),
        (
            "blinn-phong n=5",
            Box::new(BlinnPhong::new(1.0, 5.0).unwrap()),
        ),
        (
            "ggx α=0.5",
            Box::new(ggx(0.5, Smith::HeightCorrelated, Fresnel::None)),
        ),
        (
            "ggx α=0.7 conductor",
            Box::new(ggx(
                0.7,
                Smith::Separable,
                Fresnel::conductor(0.2, 3.0).unwrap(),
            )),
        ),
        (
            "beckmann α=0.5",
            Box::new(beckmann(
                0.5,
                Smith::Separable,
                Fresnel::schlick(0.04).unwrap(),
            )),
        ),
        (
            "ashikhmin-shirley 4 × 8",
            Box::new(AshikhminShirley::new(0.2, 0.8, 4.0, 8.0).unwrap()),
        ),
    ];
    for (name, b) in broad {
        for t in [0.0, 30.0, 60.0, 80.0] {
            let gl = Integrator::GaussLegendre {
                n_theta: 128,
                n_phi: 256,
            };
            let g = albedo(&b, wo_at(t), gl, 0).unwrap();
            assert!(
                g.error < 1e-4,
                "{name} θ={t}: quadrature not converged {g:?}"
            );
            let s = albedo(&b, wo_at(t), Integrator::BrdfSampling { n: 40_000 }, 9).unwrap();
            assert!(
                (s.value - g.value).abs() <= STANDARD_ERRORS * s.error + g.error,
                "{name} θ={t}: sampled {s:?} vs quadrature {g:?}"
            );
        }
    }
}

#[test]
fn reciprocity_and_positivity() {
    let mut rng = SplitMix64::new(42);
    let mut random_dir = || {
        let (u, v) = (rng.next_f64(), rng.next_f64());
        direction((1.0 - u).acos(), TAU * v)
    };
    let pairs: Vec<_> = (0..500).map(|_| (random_dir(), random_dir())).collect();
    for (name, b) in reciprocal() {
        assert!(b.is_reciprocal(), "{name}");
        for &(wo, wi) in &pairs {
            let (f, r) = (b.eval(wo, wi), b.eval(wi, wo));
            assert!(f >= 0.0 && f.is_finite(), "{name}: {f}");
            assert!(
                (f - r).abs() <= 1e-12 * f.abs().max(1e-300),
                "{name}: {f} vs {r}"
            );
        }
    }
}

#[test]
fn edges_stay_finite() {
    // Grazing and below-horizon directions, roughness at its limits.
    // Opposite azimuths make ωo + ωi = (0, 0, 2z), whose squared norm
    // underflows for z below 1e-154.
    let zs = [
        1.0, 0.5, 1e-3, 1e-8, 1e-150, 1e-160, 1e-300, 5e-324, 0.0, -1e-300, -0.5,
    ];
    let dirs: Vec<Vector3<f64>> = zs
        .iter()
        .flat_map(|&z: &f64| {
            let s = (1.0 - z * z).max(0.0).sqrt();
            [
                Vector3::new(s, 0.0, z),
                Vector3::new(-s, 0.0, z),
                Vector3::new(-s * 0.6, s * 0.8, z),
            ]
        })
        .collect();
    let mut models = reciprocal();
    models.push((
        "phong-original".into(),
        Box::new(Phong::original(1.0, 10.0).unwrap()),
    ));
    models.push((
        "ggx conductor α=100".into(),
        Box::new(ggx(
            100.0,
            Smith::Separable,
            Fresnel::conductor(0.2, 3.0).unwrap(),
        )),
    ));
    models.push((
        "beckmann α=0 dielectric".into(),
        Box::new(beckmann(
            0.0,
            Smith::HeightCorrelated,
            Fresnel::dielectric(1.5).unwrap(),
        )),
    ));
    models.push((
        "ashikhmin-shirley 1e8 × 0".into(),
        Box::new(AshikhminShirley::new(0.5, 0.5, 1e8, 0.0).unwrap()),
    ));
    for (name, b) in &models {
        for &wo in &dirs {
            for &wi in &dirs {
                let (f, p) = (b.eval(wo, wi), b.pdf(wo, wi));
                assert!(f.is_finite() && f >= 0.0, "{name} {wo:?} {wi:?}: f = {f}");
                assert!(p.is_finite() && p >= 0.0, "{name} {wo:?} {wi:?}: pdf = {p}");
                if wo.z <= 0.0 || wi.z <= 0.0 {
                    assert_eq!((f, p), (0.0, 0.0), "{name}: below the horizon");
                }
            }
            for u in [
                [0.0, 0.0],
                [0.5, 0.5],
                [1.0 - f64::EPSILON, 0.999_999],
                [0.25, 0.0],
            ] {
                if let Some(s) = b.sample(wo, u) {
                    assert!(
                        s.wi.z > 0.0 && s.pdf > 0.0 && s.pdf.is_finite(),
                        "{name} {wo:?}: {s:?}"
                    );
                    assert!(
                        s.value.is_finite() && s.weight().is_finite(),
                        "{name}: {s:?}"
                    );
                } else if wo.z >= 0.5 && name.starts_with("lambert") {
                    panic!("{name}: a cosine draw cannot fail");
                }
            }
        }
    }
}

#[test]
fn microfacet_distributions_are_normalised_and_smith_is_consistent() {
    // ∫ D(h) cos θh dωh = 1 and ∫ G₁(ωo) max(0, ωo·h) D(h) dωh = cos θo
    // (the visible-normal normalisation that ties Λ to D; Heitz 2014 eq. 7).
    for d in [Distribution::Beckmann, Distribution::Ggx] {
        for (ax, ay) in [(0.3, 0.3), (0.5, 0.2), (1.0, 1.0)] {
            let m = Microfacet::new(d, ax, ay, Smith::Separable, Fresnel::None).unwrap();
            let (n_theta, n_phi) = (512, 512);
            let norm =
                hemisphere::gauss_legendre_product(|h| m.d(h) * h.z, n_theta, n_phi).unwrap();
            assert!((norm.value - 1.0).abs() < 1e-9, "{d:?} {ax}×{ay}: {norm:?}");
            for t in [20.0, 60.0, 85.0] {
                let wo = wo_at(t);
                let vis = hemisphere::gauss_legendre_product(
                    |h| m.g1(wo) * wo.dot(&h).max(0.0) * m.d(h),
                    n_theta,
                    n_phi,
                )
                .unwrap();
                // The kink of max(0, ωo·h) limits the rule near grazing.
                assert!(
                    (vis.value - wo.z).abs() < 2e-6,
                    "{d:?} {ax}×{ay} θ={t}: {vis:?} vs {}",
                    wo.z
                );
            }
        }
    }
}

#[test]
fn roughness_to_zero_is_a_mirror() {
    for d in [Distribution::Beckmann, Distribution::Ggx] {
        let m = Microfacet::isotropic(d, 0.0, Smith::HeightCorrelated, Fresnel::None).unwrap();
        assert_eq!(m.alpha(), (microfacet::ALPHA_MIN, microfacet::ALPHA_MIN));
        let a = albedo(&m, wo_at(45.0), Integrator::BrdfSampling { n: 2000 }, 1).unwrap();
        assert!((a.value - 1.0).abs() < 1e-3, "{d:?}: {a:?}");
        // Its draws are the mirror direction.
        let s = m.sample(wo_at(45.0), [0.3, 0.6]).unwrap();
        assert!((s.wi - reflect(wo_at(45.0))).norm() < 1e-3, "{s:?}");
    }
}

#[test]
fn reflection_equation_with_every_integrator() {
    // A Lambertian surface under the sky L_i = 1 + ω_x + 2 cos θ:
    // L_o = R/π (π + 0 + 4π/3) = R (1 + 4/3).
    let b = Lambert::new(0.6).unwrap();
    let sky = |w: Vector3<f64>| 1.0 + w.x + 2.0 * w.z;
    let exact = 0.6 * (1.0 + 4.0 / 3.0);
    for name in Integrator::NAMES {
        let integrator = Integrator::with_budget(name, 40_000).unwrap();
        let e = reflected_radiance(&b, wo_at(30.0), sky, integrator, 17).unwrap();
        let tolerance = if name == "gauss-legendre" {
            1e-12
        } else {
            STANDARD_ERRORS * e.error
        };
        assert!(
            (e.value - exact).abs() <= tolerance,
            "{name}: {e:?} vs {exact}"
        );
    }
    assert!(
        reflected_radiance(
            &b,
            Vector3::new(0.0, 0.0, -1.0),
            sky,
            Integrator::Halton { n: 8 },
            0
        )
        .is_err()
    );
    assert!(
        reflected_radiance(
            &b,
            Vector3::new(0.0, 0.0, 2.0),
            sky,
            Integrator::Halton { n: 8 },
            0
        )
        .is_err()
    );
    assert!(Integrator::with_budget("simpson", 100).is_err());
}

#[test]
fn mixture_sums_its_parts_and_needs_a_proper_probability() {
    // (Its sampler is checked by the χ² test below.)
    let m = Mixture::new(
        Lambert::new(0.5).unwrap(),
        ggx(
            0.2,
            Smith::HeightCorrelated,
            Fresnel::schlick(0.04).unwrap(),
        ),
        0.5,
    )
    .unwrap();
    let (wo, wi) = (wo_at(30.0), wo_at(50.0));
    let l = Lambert::new(0.5).unwrap();
    let g = ggx(
        0.2,
        Smith::HeightCorrelated,
        Fresnel::schlick(0.04).unwrap(),
    );
    assert_eq!(m.eval(wo, wi), l.eval(wo, wi) + g.eval(wo, wi));
    assert!(Mixture::new(l, g, 1.0).is_err());
}

#[test]
fn bad_parameters_are_errors() {
    assert!(Lambert::new(1.5).is_err());
    assert!(Lambert::new(f64::NAN).is_err());
    assert!(Phong::normalised(0.5, -1.0).is_err());
    assert!(BlinnPhong::new(0.5, f64::INFINITY).is_err());
    assert!(
        Microfacet::isotropic(Distribution::Ggx, -0.1, Smith::Separable, Fresnel::None).is_err()
    );
    assert!(AshikhminShirley::new(0.5, 0.5, -1.0, 1.0).is_err());
    assert!(OrenNayar::new(0.5, -0.1).is_err());
    assert!("phong".parse::<Distribution>().is_err());
}

/// The χ² goodness-of-fit test of a sampler against its pdf, after pbrt-v3
/// (`src/tests/bsdfs.cpp`) and Mitsuba's `ChiSquareTest`: draw `SAMPLES`
/// directions, histogram them in θ × φ cells, compare with the counts
/// that the pdf integrated over each cell predicts (plus one cell for the
/// draws that return `None`, whose mass is 1 − ∫ pdf), pool cells expected
/// below 5, and reject when the p-value falls below the Šidák-corrected
/// significance.
pub(crate) mod chi2 {
    use super::*;

    const THETA_BINS: usize = 10;
    const PHI_BINS: usize = 20;
    const SAMPLES: usize = 100_000;
    /// Gauss–Legendre nodes per sub-cell and direction, and sub-cells per
    /// cell and direction, for the expected counts (a cell is 9° × 18°).
    const NODES: usize = 8;
    const SUB: usize = 4;

    fn cell(w: Vector3<f64>) -> usize {
        let theta = w.z.clamp(-1.0, 1.0).acos();
        let phi = w.y.atan2(w.x).rem_euclid(TAU);
        let i = ((theta / FRAC_PI_2 * THETA_BINS as f64) as usize).min(THETA_BINS - 1);
        let j = ((phi / TAU * PHI_BINS as f64) as usize).min(PHI_BINS - 1);
        i * PHI_BINS + j
    }

    fn expected(b: &dyn Brdf, wo: Vector3<f64>) -> Vec<f64> {
        let nodes = gauss_legendre(NODES);
        let (dt, dp) = (
            FRAC_PI_2 / (THETA_BINS * SUB) as f64,
            TAU / (PHI_BINS * SUB) as f64,
        );
        let mut e = vec![0.0; THETA_BINS * PHI_BINS];
        for i in 0..THETA_BINS * SUB {
            for j in 0..PHI_BINS * SUB {
                let mut sum = 0.0;
                for &(xt, wt) in &nodes {
                    let theta = dt * (i as f64 + (xt + 1.0) / 2.0);
                    for &(xp, wp) in &nodes {
                        let phi = dp * (j as f64 + (xp + 1.0) / 2.0);
                        sum += wt * wp * b.pdf(wo, direction(theta, phi)) * theta.sin();
                    }
                }
                e[(i / SUB) * PHI_BINS + j / SUB] += sum * dt * dp / 4.0 * SAMPLES as f64;
            }
        }
        e
    }

    /// The p-value of the sampler of `b` at `wo`.
    pub(crate) fn p_value(b: &dyn Brdf, wo: Vector3<f64>, seed: u64) -> (f64, f64) {
        let mut observed = vec![0.0; THETA_BINS * PHI_BINS + 1];
        let mut rng = SplitMix64::new(seed);
        for _ in 0..SAMPLES {
            match b.sample(wo, [rng.next_f64(), rng.next_f64()]) {
                Some(s) => {
                    // Each draw's pdf must be the one pdf() reports.
                    let p = b.pdf(wo, s.wi);
                    assert!(
                        (s.pdf - p).abs() <= 1e-9 * p,
                        "sample pdf {} vs pdf {p}",
                        s.pdf
                    );
                    observed[cell(s.wi)] += 1.0;
                }
                None => observed[THETA_BINS * PHI_BINS] += 1.0,
            }
        }
        let mut expected = expected(b, wo);
        let total: f64 = expected.iter().sum();
        let mass = total / SAMPLES as f64;
        assert!(mass <= 1.0 + 1e-6, "the pdf integrates to {mass} > 1");
        expected.push((SAMPLES as f64 - total).max(0.0));
        // Pool the cells expected to hold fewer than 5 draws.
        let mut order: Vec<usize> = (0..expected.len()).collect();
        order.sort_by(|&a, &b| expected[a].total_cmp(&expected[b]));
        let (mut chi2, mut dof, mut pool_e, mut pool_o) = (0.0, 0usize, 0.0, 0.0);
        for &k in &order {
            if expected[k] == 0.0 {
                assert_eq!(observed[k], 0.0, "a draw where the pdf is 0 (cell {k})");
            } else if expected[k] < 5.0 {
                pool_e += expected[k];
                pool_o += observed[k];
            } else {
                chi2 += (observed[k] - expected[k]).powi(2) / expected[k];
                dof += 1;
            }
        }
        if pool_e > 0.0 {
            chi2 += (pool_o - pool_e).powi(2) / pool_e;
            dof += 1;
        }
        let dof = dof.saturating_sub(1).max(1) as f64;
        (
            statrs::function::gamma::gamma_ur(dof / 2.0, chi2 / 2.0),
            chi2,
        )
    }
}

#[test]
fn every_sampler_matches_its_pdf() {
    let cases: Vec<(String, Box<dyn Brdf>)> = vec![
        ("lambert".into(), Box::new(Lambert::new(0.8).unwrap())),
        (
            "oren-nayar".into(),
            Box::new(OrenNayar::new(0.8, 0.5).unwrap()),
        ),
        (
            "phong-normalised n=20".into(),
            Box::new(Phong::normalised(1.0, 20.0).unwrap()),
        ),
        (
            "phong-original n=5".into(),
            Box::new(Phong::original(1.0, 5.0).unwrap()),
        ),
        (
            "blinn-phong n=20".into(),
            Box::new(BlinnPhong::new(1.0, 20.0).unwrap()),
        ),
        (
            "ggx α=0.3".into(),
            Box::new(ggx(0.3, Smith::HeightCorrelated, Fresnel::None)),
        ),
        (
            "ggx α=1".into(),
            Box::new(ggx(1.0, Smith::Separable, Fresnel::None)),
        ),
        (
            "ggx 0.1 × 0.6".into(),
            Box::new(
                Microfacet::new(
                    Distribution::Ggx,
                    0.1,
                    0.6,
                    Smith::HeightCorrelated,
                    Fresnel::None,
                )
                .unwrap(),
            ),
        ),
        (
            "beckmann α=0.3".into(),
            Box::new(beckmann(0.3, Smith::HeightCorrelated, Fresnel::None)),
        ),
        (
            "beckmann 0.6 × 0.15".into(),
            Box::new(
                Microfacet::new(
                    Distribution::Beckmann,
                    0.6,
                    0.15,
                    Smith::Separable,
                    Fresnel::None,
                )
                .unwrap(),
            ),
        ),
        (
            "ashikhmin-shirley 10 × 100".into(),
            Box::new(AshikhminShirley::new(0.3, 0.7, 10.0, 100.0).unwrap()),
        ),
        (
            "ashikhmin-shirley 1000 × 10".into(),
            Box::new(AshikhminShirley::new(0.8, 0.2, 1000.0, 10.0).unwrap()),
        ),
        (
            "mixture lambert + ggx".into(),
            Box::new(
                Mixture::new(
                    Lambert::new(0.5).unwrap(),
                    ggx(
                        0.2,
                        Smith::HeightCorrelated,
                        Fresnel::dielectric(1.5).unwrap(),
                    ),
                    0.3,
                )
                .unwrap(),
            ),
        ),
    ];
    let incidences = [10.0, 45.0, 80.0];
    let tests = (cases.len() * incidences.len()) as f64;
    let alpha = 1.0 - (1.0 - SIGNIFICANCE).powf(1.0 / tests);
    let mut report = Vec::new();
    for (k, (name, b)) in cases.iter().enumerate() {
        for (j, &t) in incidences.iter().enumerate() {
            let (p, chi2) = chi2::p_value(b.as_ref(), wo_at(t), 1000 + (k * 10 + j) as u64);
            report.push(format!("{name} θo={t}: χ² = {chi2:.1}, p = {p:.3}"));
            assert!(p >= alpha, "{name} θo={t}: χ² = {chi2}, p = {p} < {alpha}");
        }
    }
    // Printed with --nocapture; the closing notes quote them.
    println!("{}", report.join("\n"));
}

#[test]
fn the_chi2_test_rejects_a_wrong_pdf() {
    // Cosine-distributed draws that claim the uniform pdf: consistent with
    // pdf(), so only the histogram can tell, and it must.
    struct Wrong;
    impl Brdf for Wrong {
        fn eval(&self, _: Vector3<f64>, _: Vector3<f64>) -> f64 {
            FRAC_1_PI
        }
        fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
            let s = Lambert::new(1.0).unwrap().sample(wo, u)?;
            Some(BrdfSample {
                pdf: 1.0 / TAU,
                ..s
            })
        }
        fn pdf(&self, _: Vector3<f64>, wi: Vector3<f64>) -> f64 {
            if wi.z > 0.0 { 1.0 / TAU } else { 0.0 }
        }
    }
    let (p, chi2) = chi2::p_value(&Wrong, wo_at(30.0), 1);
    assert!(p < 1e-6, "χ² = {chi2}, p = {p}");
}

/// A microfacet BRDF drawn through one of the public normal samplers
/// (`visible`: [`Microfacet::sample_visible_normal`], else
/// [`Microfacet::sample_normal`]), for the χ² test of each.
struct ThroughNormals {
    m: Microfacet,
    visible: bool,
}

impl Brdf for ThroughNormals {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        self.m.eval(wo, wi)
    }
    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let h = if self.visible {
            self.m.sample_visible_normal(wo, u)
        } else {
            self.m.sample_normal(u)
        };
        sampled(self, wo, reflect_about(wo, h))
    }
    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        reflected_pdf(wo, wi, |h| {
            if self.visible {
                self.m.visible_normal_pdf(wo, h)
            } else {
                self.m.normal_pdf(h)
            }
        })
    }
}

#[test]
fn both_normal_samplers_match_their_pdfs_for_both_distributions() {
    // The samplers `Brdf::sample` does not already exercise (every sampler
    // matches its pdf covers GGX visible and Beckmann plain).
    let mut cases = Vec::new();
    for (d, ax, ay, visible) in [
        (Distribution::Beckmann, 0.3, 0.3, true),
        (Distribution::Beckmann, 0.6, 0.15, true),
        (Distribution::Ggx, 0.15, 0.6, false),
    ] {
        let m = Microfacet::new(d, ax, ay, Smith::Separable, Fresnel::None).unwrap();
        cases.push((format!("{d:?} {ax}×{ay} visible={visible}"), m, visible));
    }
    let incidences = [20.0, 80.0];
    let tests = (cases.len() * incidences.len()) as f64;
    let alpha = 1.0 - (1.0 - SIGNIFICANCE).powf(1.0 / tests);
    for (k, (name, m, visible)) in cases.into_iter().enumerate() {
        let b = ThroughNormals { m, visible };
        for (j, &t) in incidences.iter().enumerate() {
            let (p, chi2) = chi2::p_value(&b, wo_at(t), 5000 + (k * 10 + j) as u64);
            assert!(p >= alpha, "{name} θo={t}: χ² = {chi2}, p = {p} < {alpha}");
        }
    }
}

/// Visible-normal sampling weights a reflection by G₁(ωi) alone (Heitz &
/// d'Eon 2014), so with F = 1 and separable Smith every weight is ≤ 1 and
/// the sample mean is the albedo: it must agree with D cos θh sampling.
#[test]
fn beckmann_visible_and_plain_normal_sampling_agree_on_the_albedo() {
    let m = Microfacet::isotropic(Distribution::Beckmann, 0.5, Smith::Separable, Fresnel::None)
        .unwrap();
    let wo = wo_at(60.0);
    let n = 200_000;
    let mut stats = [(0.0, 0.0); 2];
    for (v, st) in stats.iter_mut().enumerate() {
        let b = ThroughNormals { m, visible: v == 0 };
        let mut rng = SplitMix64::new(77 + v as u64);
        for _ in 0..n {
            let w = b
                .sample(wo, [rng.next_f64(), rng.next_f64()])
                .map_or(0.0, |s| s.weight());
            if v == 0 {
                assert!(w <= 1.0 + 1e-12, "visible weight {w} > 1");
            }
            st.0 += w;
            st.1 += w * w;
        }
    }
    let (m0, m1) = (stats[0].0 / n as f64, stats[1].0 / n as f64);
    let var = |s: (f64, f64), m: f64| (s.1 / n as f64 - m * m) / n as f64;
    let se = (var(stats[0], m0) + var(stats[1], m1)).sqrt();
    assert!(
        (m0 - m1).abs() <= STANDARD_ERRORS * se,
        "{m0} vs {m1} ± {se}"
    );
}

/// erf⁻¹ inverts libm's erf to a few ulps, in the middle and both tails.
#[test]
fn erf_inv_inverts_erf() {
    use super::microfacet::erf_inv;
    for i in -999..=999 {
        let x = i as f64 / 1000.0;
        let y = erf_inv(x);
        assert!((libm::erf(y) - x).abs() <= 4.0 * f64::EPSILON, "x = {x}");
    }
    for t in [1e-3, 1e-6, 1e-10, 1e-15] {
        // 1 − x is exact (Sterbenz), unlike t itself after rounding 1 − t.
        let x = 1.0 - t;
        let y = erf_inv(x);
        let r = libm::erfc(y) / (1.0 - x) - 1.0;
        assert!(r.abs() < 1e-12, "1 − {t}: erfc relative error {r}");
        assert_eq!(erf_inv(-x), -y);
    }
    assert_eq!(erf_inv(1.0), f64::INFINITY);
    assert_eq!(erf_inv(-1.0), f64::NEG_INFINITY);
    assert!(erf_inv(1.5).is_nan() && erf_inv(f64::NAN).is_nan());
    assert_eq!(erf_inv(0.0), 0.0);
}

/// An independent reference for a microfacet albedo: the integral over the
/// microfacet normal h in the stretched configuration h̃ (h ∝ (α_x h̃_x,
/// α_y h̃_y, h̃_z), where D is the α = 1 distribution, so the lobe is
/// broad for every α), with ωi = reflect(ωo, h), dωi = 4 (ωo·h) dωh and
/// dωh = α_x α_y / |S h̃|³ dωh̃; integrated by the same adaptive cubature on
/// (θ̃, φ̃) ∈ [0, π/2] × [0, 2π] but never through the sampler or its pdf.
fn stretched_reference(
    m: &Microfacet,
    wo: Vector3<f64>,
    tolerance: f64,
) -> adaptive::AdaptiveEstimate {
    let (ax, ay) = m.alpha();
    let g = |u: [f64; 2]| -> Result<f64> {
        let (theta, phi) = (FRAC_PI_2 * u[0], TAU * u[1]);
        let ht = direction(theta, phi);
        let hs = Vector3::new(ax * ht.x, ay * ht.y, ht.z);
        let l = hs.norm();
        let h = hs / l;
        let c = wo.dot(&h);
        if c <= 0.0 {
            return Ok(0.0);
        }
        let wi = reflect_about(wo, h);
        if wi.z <= 0.0 {
            return Ok(0.0);
        }
        let jacobian = ax * ay / (l * l * l) * theta.sin() * FRAC_PI_2 * TAU;
        Ok(m.eval(wo, wi) * wi.z * 4.0 * c * jacobian)
    };
    adaptive::integrate_square(g, &[], tolerance, 100_000_000).unwrap()
}

/// The error estimates of the adaptive integrator are honest: over GGX and
/// Beckmann (F = 1, and one conductor) at α from 1e-3 to 1 and θ from 0 to
/// 89°, at the CLI's default tolerance 1e-6, each result converges and
/// lies within its error estimate of an independent reference (the
/// stretched-normal integral above at 1e-8, whose own estimate is added),
/// and the closed form 1 − ln 2 (GGX, α = 1, normal incidence: D = 1/π,
/// Λ(ωo) = 0, G = 2μ/(1 + μ), so ∫ f cos θi dωi = ∫₀¹ μ/(1 + μ) dμ) is met
/// within the estimate too. Deterministic: no seed, no confidence level.
/// Measured: the largest |result − reference| / (both estimates) is 0.8,
/// and the estimate exceeds the actual error by 1.3 to 10⁴ times.
#[test]
fn adaptive_error_estimates_are_honest_over_alpha_and_theta() {
    use rayon::prelude::*;
    const TOLERANCE: f64 = 1e-6;
    const REFERENCE: f64 = 1e-8;
    let exact = 1.0 - 2f64.ln();
    let a = adaptive::albedo(
        &ggx(1.0, Smith::HeightCorrelated, Fresnel::None),
        Vector3::z(),
        TOLERANCE,
        adaptive::DEFAULT_BUDGET,
    )
    .unwrap();
    assert!(
        a.converged && (a.estimate.value - exact).abs() <= a.estimate.error,
        "{a:?}"
    );
    let mut cases = Vec::new();
    for d in [Distribution::Ggx, Distribution::Beckmann] {
        for alpha in [1e-3, 1e-2, 0.1, 0.5, 1.0] {
            for t in [0.0, 30.0, 60.0, 80.0, 89.0] {
                cases.push((d, alpha, t, Fresnel::None));
            }
        }
    }
    let conductor = Fresnel::conductor(0.2, 3.0).unwrap();
    cases.push((Distribution::Ggx, 0.2, 60.0, conductor));
    cases.push((Distribution::Beckmann, 0.05, 0.0, conductor));
    let ratios: Vec<f64> = cases
        .par_iter()
        .map(|&(d, alpha, t, fresnel)| {
            let m = Microfacet::isotropic(d, alpha, Smith::HeightCorrelated, fresnel).unwrap();
            let wo = wo_at(t);
            let a = adaptive::albedo(&m, wo, TOLERANCE, adaptive::DEFAULT_BUDGET).unwrap();
            let r = stretched_reference(&m, wo, REFERENCE);
            let label = format!("{d:?} α={alpha} θ={t} {fresnel:?}");
            assert!(a.converged, "{label}: {a:?}");
            assert!(r.converged, "{label}: reference {r:?}");
            let allowed = a.estimate.error + r.estimate.error;
            let actual = (a.estimate.value - r.estimate.value).abs();
            assert!(actual <= allowed, "{label}: {a:?} vs reference {r:?}");
            actual / allowed
        })
        .collect();
    assert_eq!(ratios.len(), 52);
    let worst = ratios.iter().copied().fold(0.0, f64::max);
    eprintln!("worst |result − reference| / (both estimates): {worst}");
}

/// Every public BRDF model under hostile input (issue 15): NaN and infinite
/// components, non-unit, grazing and below-horizon directions, α = 0,
/// α → 0 and α = 100, exponents up to 10⁸, a conductor of index 10³⁰⁸, and
/// sampler inputs at and beyond [0, 1). eval and pdf are finite and ≥ 0
/// (0 for a direction with a NaN or infinite component or at or below the
/// horizon); a sample is `None` or finite with wi above the horizon and a
/// positive finite pdf; the albedo is finite and ≥ 0 or an error for an
/// unusable ωo.
#[test]
fn every_model_survives_hostile_directions_and_parameters() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let mut dirs: Vec<Vector3<f64>> = vec![
        Vector3::new(nan, 0.0, 0.5),
        Vector3::new(0.0, 0.0, nan),
        Vector3::new(nan, nan, nan),
        Vector3::new(inf, 0.0, 0.5),
        Vector3::new(0.0, 0.0, inf),
        Vector3::new(-inf, inf, 1.0),
        Vector3::new(0.0, 0.0, 2.0),
        Vector3::new(1e300, 0.0, 1e300),
        Vector3::new(0.0, 0.0, 1e-300),
        Vector3::zeros(),
    ];
    for z in [1.0, 0.5, 1e-8, 1e-160, 5e-324, 0.0, -0.0, -1e-300, -1.0] {
        let s = (1.0f64 - z * z).max(0.0).sqrt();
        dirs.push(Vector3::new(s, 0.0, z));
        dirs.push(Vector3::new(-s * 0.6, -s * 0.8, z));
    }
    let mut models: Vec<(String, Box<dyn Brdf>)> = reciprocal();
    models.push((
        "phong-original n=1e8".into(),
        Box::new(Phong::original(1.0, 1e8).unwrap()),
    ));
    models.push((
        "phong-normalised n=1e8".into(),
        Box::new(Phong::normalised(1.0, 1e8).unwrap()),
    ));
    models.push((
        "blinn-phong n=1e8".into(),
        Box::new(BlinnPhong::new(1.0, 1e8).unwrap()),
    ));
    for d in [Distribution::Ggx, Distribution::Beckmann] {
        for alpha in [0.0, 1e-300, 100.0] {
            for f in [
                Fresnel::conductor(1e308, 3.0).unwrap(),
                Fresnel::dielectric(f64::MAX).unwrap(),
                Fresnel::dielectric(5e-324).unwrap(),
            ] {
                models.push((
                    format!("{d:?} α={alpha} {f:?}"),
                    Box::new(Microfacet::isotropic(d, alpha, Smith::Separable, f).unwrap()),
                ));
            }
        }
        models.push((
            format!("{d:?} 0 × 100"),
            Box::new(
                Microfacet::new(d, 0.0, 100.0, Smith::HeightCorrelated, Fresnel::None).unwrap(),
            ),
        ));
    }
    models.push((
        "ashikhmin-shirley 1e8 × 1e8".into(),
        Box::new(AshikhminShirley::new(1.0, 1.0, 1e8, 1e8).unwrap()),
    ));
    models.push((
        "mixture".into(),
        Box::new(
            Mixture::new(
                Lambert::new(0.5).unwrap(),
                ggx(0.0, Smith::HeightCorrelated, Fresnel::None),
                0.3,
            )
            .unwrap(),
        ),
    ));
    let us = [
        [0.0, 0.0],
        [0.5, 0.5],
        [1.0 - f64::EPSILON / 2.0, 1.0 - f64::EPSILON / 2.0],
        [1.0, 1.0],
        [nan, 0.5],
        [0.5, nan],
        [-1.0, 2.0],
        [inf, -inf],
    ];
    for (name, b) in &models {
        for &wo in &dirs {
            let ok = |w: Vector3<f64>| {
                w.z > 0.0 && w.iter().all(|c| c.is_finite()) && (w.norm() - 1.0).abs() < 1e-9
            };
            let wo_usable = ok(wo);
            for &wi in &dirs {
                let (f, p) = (b.eval(wo, wi), b.pdf(wo, wi));
                assert!(f.is_finite() && f >= 0.0, "{name} {wo:?} {wi:?}: f = {f}");
                assert!(p.is_finite() && p >= 0.0, "{name} {wo:?} {wi:?}: pdf = {p}");
                let wi_usable = ok(wi);
                if !(wo_usable && wi_usable) {
                    assert_eq!((f, p), (0.0, 0.0), "{name} {wo:?} {wi:?}");
                }
            }
            for u in us {
                if let Some(s) = b.sample(wo, u) {
                    assert!(wo_usable, "{name} {wo:?}: a sample for an unusable ωo");
                    assert!(
                        s.wi.z > 0.0
                            && s.wi.iter().all(|c| c.is_finite())
                            && s.pdf > 0.0
                            && s.pdf.is_finite()
                            && s.value.is_finite()
                            && s.value >= 0.0
                            && s.weight().is_finite(),
                        "{name} {wo:?} {u:?}: {s:?}"
                    );
                }
            }
        }
        for &wo in &dirs {
            let unit = (wo.norm() - 1.0).abs() < 1e-9 && wo.z > 0.0;
            match adaptive::albedo(b, wo, 1e-3, 2_000_000) {
                Ok(a) => {
                    assert!(unit, "{name} {wo:?}: an albedo for a bad ωo: {a:?}");
                    let e = a.estimate;
                    assert!(
                        e.value.is_finite() && e.value >= 0.0 && e.error.is_finite(),
                        "{name} {wo:?}: {a:?}"
                    );
                }
                Err(e) => assert!(!unit, "{name} {wo:?}: {e}"),
            }
        }
    }
}
