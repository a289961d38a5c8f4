//! Tests of every material: sampling weights against eval/pdf, the pdf's
//! mass, white furnaces, reciprocity, χ² of the samplers, measured gold
//! against the closed form, dispersion, and errors.

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::sync::Mutex;

use super::*;
use crate::brdf::tests::chi2;
use crate::brdf::{Brdf, BrdfSample};
use crate::colorimetry::Observer;
use crate::radiometry::hemisphere::SplitMix64;
use crate::render::scene::SpectrumValue;
use crate::render::spectra::Transport;

/// A weight recomputed as eval/pdf in the same f64 arithmetic (h from the
/// sum wo + wi instead of the drawn normal) agrees to this, relatively.
const SAME_ARITHMETIC: f64 = 1e-12;
/// Monte Carlo means are held to 5 standard errors (a normal deviation
/// beyond that has probability 6e-7; the seeds are fixed).
const STANDARD_ERRORS: f64 = 5.0;
/// The pdf's integral over the sphere by a 2 × 192 × 192 Gauss–Legendre
/// product rule, for lobes no narrower than α = 0.2: the rule's own error.
const SPHERE_QUADRATURE: f64 = 2e-3;
/// χ² significance for the whole family of sampler tests (Šidák corrected).
const SIGNIFICANCE: f64 = 0.01;

const LAMBDAS: [f64; 4] = [420.0, 510.0, 600.0, 690.0];

fn spectra() -> Spectra {
    Spectra::new(&Observer::cie1931_2(), Transport::Spectral).unwrap()
}

fn u(v: f64) -> SpectrumValue {
    SpectrumValue::Uniform(v)
}

fn wo_at(theta_deg: f64) -> Vector3<f64> {
    let t = theta_deg.to_radians();
    Vector3::new(t.sin() * 0.8, t.sin() * 0.6, t.cos())
}

/// One case of every model (with a smooth lobe or not), white where the
/// furnace must hold.
fn cases() -> Vec<(&'static str, Bsdf)> {
    let rough = |distribution, alpha, sample_visible| Bsdf::RoughConductor {
        distribution,
        alpha,
        ior: ConductorIor::Named("Au".into()),
        specular_reflectance: u(1.0),
        sample_visible,
    };
    vec![
        (
            "diffuse",
            Bsdf::Diffuse {
                reflectance: u(0.7),
            },
        ),
        (
            "conductor Cu",
            Bsdf::Conductor {
                ior: ConductorIor::Named("Cu".into()),
                specular_reflectance: u(1.0),
            },
        ),
        (
            "roughconductor beckmann 0.3 visible",
            rough(
                MicrofacetDistribution::Beckmann,
                Roughness::Isotropic(0.3),
                true,
            ),
        ),
        (
            "roughconductor ggx 0.2×0.5 visible",
            rough(
                MicrofacetDistribution::Ggx,
                Roughness::Anisotropic {
                    alpha_u: 0.2,
                    alpha_v: 0.5,
                },
                true,
            ),
        ),
        (
            "roughconductor beckmann 0.4×0.2 plain",
            rough(
                MicrofacetDistribution::Beckmann,
                Roughness::Anisotropic {
                    alpha_u: 0.4,
                    alpha_v: 0.2,
                },
                false,
            ),
        ),
        (
            "roughconductor ggx 0.3 plain",
            rough(
                MicrofacetDistribution::Ggx,
                Roughness::Isotropic(0.3),
                false,
            ),
        ),
        (
            "dielectric",
            Bsdf::Dielectric {
                int_ior: Ior::Constant(1.5046),
                ext_ior: Ior::Constant(1.000277),
                specular_reflectance: u(1.0),
                specular_transmittance: u(1.0),
            },
        ),
        (
            "plastic",
            Bsdf::Plastic {
                diffuse_reflectance: SpectrumValue::Rgb([0.2, 0.5, 0.8]),
                specular_reflectance: u(1.0),
                int_ior: Ior::Constant(1.49),
                ext_ior: Ior::Constant(1.000277),
                nonlinear: true,
            },
        ),
        (
            "roughplastic beckmann 0.3",
            Bsdf::RoughPlastic {
                distribution: MicrofacetDistribution::Beckmann,
                alpha: 0.3,
                diffuse_reflectance: u(0.5),
                specular_reflectance: u(1.0),
                int_ior: Ior::Constant(1.49),
                ext_ior: Ior::Constant(1.000277),
                nonlinear: false,
                sample_visible: true,
            },
        ),
        (
            "roughplastic ggx 0.25 plain",
            Bsdf::RoughPlastic {
                distribution: MicrofacetDistribution::Ggx,
                alpha: 0.25,
                diffuse_reflectance: u(0.8),
                specular_reflectance: u(1.0),
                int_ior: Ior::Constant(1.6),
                ext_ior: Ior::Constant(1.0),
                nonlinear: false,
                sample_visible: false,
            },
        ),
        (
            "twosided diffuse",
            Bsdf::TwoSided(Box::new(Bsdf::Diffuse {
                reflectance: u(0.7),
            })),
        ),
    ]
}

fn build(b: &Bsdf) -> Material {
    Material::new(b, &spectra(), "test").unwrap()
}

#[test]
fn sample_weights_are_eval_over_pdf_and_pdfs_agree() {
    for (name, b) in cases() {
        let m = build(&b);
        let mut rng = SplitMix64::new(11);
        let mut smooth = 0;
        for t in [5.0, 40.0, 75.0] {
            for flip in [false, true] {
                let mut wo = wo_at(t);
                if flip {
                    wo.z = -wo.z;
                }
                for _ in 0..2000 {
                    let Some(s) = m.sample(
                        &wo,
                        &LAMBDAS,
                        rng.next_f64(),
                        [rng.next_f64(), rng.next_f64()],
                    ) else {
                        continue;
                    };
                    assert!(
                        (s.wi.norm() - 1.0).abs() < 1e-12,
                        "{name}: |wi| = {}",
                        s.wi.norm()
                    );
                    if s.delta {
                        continue;
                    }
                    smooth += 1;
                    let pdf = m.pdf(&wo, &s.wi);
                    assert!(
                        (s.pdf - pdf).abs() <= SAME_ARITHMETIC * pdf,
                        "{name}: pdf {} vs {pdf}",
                        s.pdf
                    );
                    let f = m.eval(&wo, &s.wi, &LAMBDAS);
                    for (j, fj) in f.iter().enumerate() {
                        let want = fj / pdf;
                        assert!(
                            (s.weight[j] - want).abs() <= SAME_ARITHMETIC * want.abs().max(1e-300),
                            "{name} θo={t}: weight {} vs eval/pdf {want}",
                            s.weight[j]
                        );
                    }
                }
            }
        }
        assert_eq!(smooth > 0, m.has_smooth_lobe(), "{name}");
    }
}

/// ∫ pdf over the sphere, by Gauss–Legendre in cos θ on each hemisphere
/// and in φ.
fn pdf_mass(m: &Material, wo: &Vector3<f64>) -> f64 {
    let rule = gauss_legendre(192);
    let mut sum = 0.0;
    for side in [-1.0, 1.0] {
        for &(x, wx) in &rule {
            let z = side * 0.5 * (x + 1.0);
            let r = (1.0 - z * z).max(0.0).sqrt();
            for &(y, wy) in &rule {
                let phi = PI * (y + 1.0);
                let wi = Vector3::new(r * phi.cos(), r * phi.sin(), z);
                sum += wx * wy * 0.5 * PI * m.pdf(wo, &wi);
            }
        }
    }
    sum
}

/// The pdf integrates to at most 1, and to the probability that `sample`
/// returns a non-delta draw (estimated from 40 000 draws).
#[test]
fn pdf_integrates_to_the_mass_of_smooth_draws() {
    for (name, b) in cases() {
        let m = build(&b);
        for t in [10.0, 60.0] {
            let wo = wo_at(t);
            let mass = pdf_mass(&m, &wo);
            assert!(
                mass <= 1.0 + SPHERE_QUADRATURE,
                "{name} θo={t}: ∫pdf = {mass}"
            );
            let n = 40_000;
            let mut rng = SplitMix64::new(21);
            let hits = (0..n)
                .filter(|_| {
                    m.sample(
                        &wo,
                        &LAMBDAS,
                        rng.next_f64(),
                        [rng.next_f64(), rng.next_f64()],
                    )
                    .is_some_and(|s| !s.delta)
                })
                .count() as f64
                / n as f64;
            let se = (hits * (1.0 - hits) / n as f64).sqrt().max(1.0 / n as f64);
            assert!(
                (mass - hits).abs() <= STANDARD_ERRORS * se + SPHERE_QUADRATURE,
                "{name} θo={t}: ∫pdf = {mass}, smooth draws {hits} ± {se}"
            );
        }
    }
}

/// Mean and standard error of weight[0] · (extra factor) over `n` draws.
fn furnace(m: &Material, wo: &Vector3<f64>, n: usize, seed: u64, eta2: bool) -> (f64, f64) {
    let mut rng = SplitMix64::new(seed);
    let (mut s1, mut s2) = (0.0, 0.0);
    for _ in 0..n {
        let w = m
            .sample(
                wo,
                &LAMBDAS,
                rng.next_f64(),
                [rng.next_f64(), rng.next_f64()],
            )
            .map_or(0.0, |s| {
                s.weight[0] * if eta2 { s.eta * s.eta } else { 1.0 }
            });
        s1 += w;
        s2 += w * w;
    }
    let mean = s1 / n as f64;
    (
        mean,
        ((s2 / n as f64 - mean * mean).max(0.0) / n as f64).sqrt(),
    )
}

fn white(b: Bsdf) -> Material {
    build(&b)
}

/// White furnaces: no model reflects more than it receives, and the
/// lossless ones reflect exactly all of it.
#[test]
fn white_furnace() {
    let mirror = white(Bsdf::Conductor {
        ior: ConductorIor::Named("none".into()),
        specular_reflectance: u(1.0),
    });
    let explicit = white(Bsdf::Conductor {
        ior: ConductorIor::default(),
        specular_reflectance: u(1.0),
    });
    let glass = white(Bsdf::Dielectric {
        int_ior: Ior::Constant(1.5),
        ext_ior: Ior::Constant(1.0),
        specular_reflectance: u(1.0),
        specular_transmittance: u(1.0),
    });
    let lambert = white(Bsdf::Diffuse {
        reflectance: u(1.0),
    });
    for t in [0.0, 30.0, 60.0, 85.0] {
        for wo in [wo_at(t), -wo_at(t)] {
            // Exactly 1 for every draw: weights are R/pdf = 1, or T·η²·(1/η²).
            let (g, _) = furnace(&glass, &wo, 2000, 1, true);
            assert!((g - 1.0).abs() < 1e-14, "dielectric θo={t}: {g}");
            if wo.z > 0.0 {
                for (name, m) in [
                    ("none", &mirror),
                    ("η=0,k=1", &explicit),
                    ("lambert", &lambert),
                ] {
                    let (v, _) = furnace(m, &wo, 2000, 2, false);
                    assert!((v - 1.0).abs() < 1e-14, "{name} θo={t}: {v}");
                }
            }
        }
    }
    let rough = |distribution, alpha, sample_visible| {
        white(Bsdf::RoughConductor {
            distribution,
            alpha: Roughness::Isotropic(alpha),
            ior: ConductorIor::Named("none".into()),
            specular_reflectance: u(1.0),
            sample_visible,
        })
    };
    let plastic = |nonlinear| {
        white(Bsdf::Plastic {
            diffuse_reflectance: u(1.0),
            specular_reflectance: u(1.0),
            int_ior: Ior::Constant(1.49),
            ext_ior: Ior::Constant(1.000277),
            nonlinear,
        })
    };
    let roughplastic = white(Bsdf::RoughPlastic {
        distribution: MicrofacetDistribution::Beckmann,
        alpha: 0.3,
        diffuse_reflectance: u(1.0),
        specular_reflectance: u(1.0),
        int_ior: Ior::Constant(1.49),
        ext_ior: Ior::Constant(1.000277),
        nonlinear: false,
        sample_visible: true,
    });
    let models: Vec<(&str, Material, f64)> = vec![
        // Single scattering loses energy: ≤ 1.
        (
            "rough mirror beckmann 0.1",
            rough(MicrofacetDistribution::Beckmann, 0.1, true),
            0.0,
        ),
        (
            "rough mirror ggx 0.8",
            rough(MicrofacetDistribution::Ggx, 0.8, true),
            0.0,
        ),
        (
            "rough mirror ggx 0.5 plain",
            rough(MicrofacetDistribution::Ggx, 0.5, false),
            0.0,
        ),
        // Plastic's F_dr fits are good to 0.1–0.6 % near η = 1.5 (Mitsuba's
        // comment in fresnel.h), and so is its energy balance.
        ("plastic", plastic(false), 0.01),
        ("plastic nonlinear", plastic(true), 0.01),
        ("roughplastic", roughplastic, 0.01),
    ];
    let mut report = Vec::new();
    for (name, m, slack) in &models {
        for t in [0.0, 45.0, 80.0] {
            let (mean, se) = furnace(m, &wo_at(t), 40_000, 3, false);
            report.push(format!("{name} θo={t}: {mean:.5} ± {se:.5}"));
            assert!(
                mean <= 1.0 + slack + STANDARD_ERRORS * se,
                "{name} θo={t}: furnace {mean} ± {se}"
            );
            if *slack > 0.0 {
                // A white coat over a white base loses only what single
                // scattering loses: nothing for the smooth coat beyond the
                // fits' error, and for Mitsuba's rough coat the masking in
                // both of its tables (measured 0.850–0.875 at α = 0.3, θo = 80°–0°).
                assert!(mean >= 0.8 - STANDARD_ERRORS * se, "{name} θo={t}: {mean}");
            }
        }
    }
    println!("{}", report.join("\n"));
}

#[test]
fn reflection_models_are_reciprocal() {
    let mut rng = SplitMix64::new(5);
    for (name, b) in cases() {
        let m = build(&b);
        if !m.has_smooth_lobe() {
            continue;
        }
        for _ in 0..500 {
            let d = |rng: &mut SplitMix64| {
                let z: f64 = rng.next_f64();
                let phi = TAU * rng.next_f64();
                let r = (1.0 - z * z).sqrt();
                Vector3::new(r * phi.cos(), r * phi.sin(), z)
            };
            let (a, b) = (d(&mut rng), d(&mut rng));
            let fab = m.eval(&a, &b, &LAMBDAS);
            let fba = m.eval(&b, &a, &LAMBDAS);
            for j in 0..4 {
                let (x, y) = (fab[j] / b.z, fba[j] / a.z);
                assert!(
                    (x - y).abs() <= SAME_ARITHMETIC * x.abs().max(y.abs()).max(1e-300) * 100.0,
                    "{name}: f(a,b) {x} vs f(b,a) {y}"
                );
            }
        }
    }
}

/// The material at 550 nm as a [`Brdf`] for the χ² helper; delta draws
/// count as draws outside the pdf (the `None` cell).
struct AtWavelength<'a> {
    m: &'a Material,
    rng: Mutex<SplitMix64>,
}

const ONE: [f64; 1] = [550.0];

impl Brdf for AtWavelength<'_> {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if wi.z <= 0.0 {
            return 0.0;
        }
        self.m.eval(&wo, &wi, &ONE)[0] / wi.z
    }
    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        let u_lobe = self.rng.lock().unwrap().next_f64();
        let s = self.m.sample(&wo, &ONE, u_lobe, u)?;
        (!s.delta).then(|| BrdfSample {
            wi: s.wi,
            value: self.eval(wo, s.wi),
            pdf: s.pdf,
        })
    }
    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        self.m.pdf(&wo, &wi)
    }
}

#[test]
fn draws_follow_the_pdf() {
    let picked: Vec<(&str, Bsdf)> = cases()
        .into_iter()
        .filter(|(n, _)| n.starts_with("rough") || *n == "plastic")
        .collect();
    let incidences = [30.0, 75.0];
    let tests = (picked.len() * incidences.len()) as f64;
    let alpha = 1.0 - (1.0 - SIGNIFICANCE).powf(1.0 / tests);
    for (k, (name, b)) in picked.iter().enumerate() {
        let m = build(b);
        let brdf = AtWavelength {
            m: &m,
            rng: Mutex::new(SplitMix64::new(99 + k as u64)),
        };
        for (j, &t) in incidences.iter().enumerate() {
            let (p, chi2) = chi2::p_value(&brdf, wo_at(t), 300 + (10 * k + j) as u64);
            assert!(p >= alpha, "{name} θo={t}: χ² = {chi2}, p = {p} < {alpha}");
        }
    }
}

/// The η, k of `text` (an .spd) at `lambda`, linear between samples.
fn lerp_spd(text: &str, lambda: f64) -> f64 {
    let rows: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let mut f = l.split_whitespace().map(|x| x.parse::<f64>().unwrap());
            (f.next().unwrap(), f.next().unwrap())
        })
        .collect();
    let i = rows.iter().position(|r| r.0 > lambda).unwrap();
    let ((a, va), (b, vb)) = (rows[i - 1], rows[i]);
    va + (vb - va) * (lambda - a) / (b - a)
}

/// Gold at normal incidence: R = |(η − 1 + ik)/(η + 1 + ik)|² with η, k
/// interpolated from Mitsuba's Au data (Born & Wolf §14.2).
#[test]
fn gold_at_normal_incidence_is_the_closed_form() {
    let m = build(&Bsdf::Conductor {
        ior: ConductorIor::Named("Au".into()),
        specular_reflectance: u(1.0),
    });
    let lambdas = [400.0, 500.0, 600.0, 700.0];
    let s = m.sample(&Vector3::z(), &lambdas, 0.5, [0.5, 0.5]).unwrap();
    let (eta_text, k_text) = named_conductor("Au").unwrap();
    for (j, &l) in lambdas.iter().enumerate() {
        let (n, k) = (lerp_spd(eta_text, l), lerp_spd(k_text, l));
        let r = ((n - 1.0).powi(2) + k * k) / ((n + 1.0).powi(2) + k * k);
        assert!(
            (s.weight[j] - r).abs() < 1e-12,
            "{l} nm: {} vs {r}",
            s.weight[j]
        );
    }
    // Gold is yellow: it reflects red far better than blue.
    assert!(s.weight[3] > 0.9 && s.weight[0] < 0.4, "{:?}", s.weight);
}

#[test]
fn only_a_dispersive_dielectric_terminates_secondary_wavelengths() {
    let glass = |int_ior| {
        build(&Bsdf::Dielectric {
            int_ior,
            ext_ior: Ior::Constant(1.0),
            specular_reflectance: u(1.0),
            specular_transmittance: u(1.0),
        })
    };
    let constant = glass(Ior::Constant(1.5));
    let dispersive = glass(Ior::Dispersive(SpectrumValue::Spectrum(vec![
        (360.0, 1.56),
        (830.0, 1.50),
    ])));
    assert!(!constant.is_dispersive() && dispersive.is_dispersive());
    assert!(!constant.has_smooth_lobe() && !dispersive.has_smooth_lobe());
    let wo = wo_at(40.0);
    for u_lobe in [0.0, 0.999] {
        let c = constant.sample(&wo, &LAMBDAS, u_lobe, [0.5; 2]).unwrap();
        assert!(!c.terminate_secondary && c.delta);
        assert!(c.weight.iter().all(|&w| w == c.weight[0]));
        let d = dispersive.sample(&wo, &LAMBDAS, u_lobe, [0.5; 2]).unwrap();
        assert!(d.terminate_secondary && d.delta);
        assert_eq!(d.weight[1..], [0.0; 3]);
    }
    // The refraction follows Snell's law at the hero wavelength.
    let d = dispersive.sample(&wo, &LAMBDAS, 0.999, [0.5; 2]).unwrap();
    let eta0 = 1.56 - 0.06 * (LAMBDAS[0] - 360.0) / 470.0;
    let sin_o = (1.0 - wo.z * wo.z).sqrt();
    let sin_i = (1.0 - d.wi.z * d.wi.z).sqrt();
    assert!(
        (sin_o - eta0 * sin_i).abs() < 1e-9,
        "{sin_o} vs {}",
        eta0 * sin_i
    );
    assert!((d.eta - eta0).abs() < 1e-9 && d.wi.z < 0.0);
}

#[test]
fn a_back_facing_one_sided_model_is_black_and_twosided_mirrors_it() {
    let one = build(&Bsdf::Diffuse {
        reflectance: u(0.7),
    });
    let two = build(&Bsdf::TwoSided(Box::new(Bsdf::Diffuse {
        reflectance: u(0.7),
    })));
    let (wo, wi) = (-wo_at(30.0), -wo_at(50.0));
    assert_eq!(one.eval(&wo, &wi, &LAMBDAS), [0.0; 4]);
    assert!(one.sample(&wo, &LAMBDAS, 0.5, [0.3, 0.3]).is_none());
    let f = two.eval(&wo, &wi, &LAMBDAS);
    assert!((f[0] - 0.7 * wi.z.abs() / PI).abs() < 1e-15);
    let s = two.sample(&wo, &LAMBDAS, 0.5, [0.3, 0.3]).unwrap();
    assert!(s.wi.z < 0.0);
    // Light and viewer on opposite sides: nothing.
    assert_eq!(two.eval(&wo, &wo_at(50.0), &LAMBDAS), [0.0; 4]);
}

#[test]
fn bad_parameters_are_errors_that_name_them() {
    let err = |b: Bsdf| {
        Material::new(&b, &spectra(), "shape 3 (lamp)")
            .unwrap_err()
            .to_string()
    };
    let e = err(Bsdf::Conductor {
        ior: ConductorIor::Named("Unobtainium".into()),
        specular_reflectance: u(1.0),
    });
    assert!(
        e.contains("shape 3 (lamp)") && e.contains("`Unobtainium`"),
        "{e}"
    );
    assert!(
        e.contains("one of") && e.contains("Au") && e.contains("VN_palik"),
        "{e}"
    );
    let rough = |alpha| Bsdf::RoughConductor {
        distribution: MicrofacetDistribution::Ggx,
        alpha,
        ior: ConductorIor::default(),
        specular_reflectance: u(1.0),
        sample_visible: true,
    };
    let e = err(rough(Roughness::Isotropic(-0.1)));
    assert!(e.contains("-0.1") && e.contains("alpha"), "{e}");
    let e = err(rough(Roughness::Anisotropic {
        alpha_u: 0.1,
        alpha_v: f64::NAN,
    }));
    assert!(e.contains("alpha_v"), "{e}");
    let e = err(Bsdf::Dielectric {
        int_ior: Ior::Constant(-1.5),
        ext_ior: Ior::Constant(1.0),
        specular_reflectance: u(1.0),
        specular_transmittance: u(1.0),
    });
    assert!(e.contains("int_ior = -1.5"), "{e}");
    let e = err(Bsdf::Dielectric {
        int_ior: Ior::Dispersive(SpectrumValue::Spectrum(vec![(360.0, 1.5), (830.0, -1.0)])),
        ext_ior: Ior::Constant(1.0),
        specular_reflectance: u(1.0),
        specular_transmittance: u(1.0),
    });
    assert!(e.contains("int_ior is"), "{e}");
    let e = err(Bsdf::Plastic {
        diffuse_reflectance: u(0.5),
        specular_reflectance: u(1.0),
        int_ior: Ior::Dispersive(SpectrumValue::Uniform(1.5)),
        ext_ior: Ior::Constant(1.0),
        nonlinear: false,
    });
    assert!(e.contains("scalar int_ior"), "{e}");
    let e = err(Bsdf::RoughPlastic {
        distribution: MicrofacetDistribution::Beckmann,
        alpha: 0.1,
        diffuse_reflectance: u(0.5),
        specular_reflectance: u(1.0),
        int_ior: Ior::Constant(1.3),
        ext_ior: Ior::Constant(1.3),
        nonlinear: false,
        sample_visible: true,
    });
    assert!(e.contains("must differ"), "{e}");
    let e = err(Bsdf::TwoSided(Box::new(Bsdf::Dielectric {
        int_ior: Ior::Constant(1.5),
        ext_ior: Ior::Constant(1.0),
        specular_reflectance: u(1.0),
        specular_transmittance: u(1.0),
    })));
    assert!(e.contains("twosided"), "{e}");
    let e = err(Bsdf::Conductor {
        ior: ConductorIor::Explicit {
            eta: u(0.2),
            k: u(-3.0),
        },
        specular_reflectance: u(1.0),
    });
    assert!(e.contains("conductor k"), "{e}");
}

/// NaN directions and grazing ones give no NaN and no panic.
#[test]
fn edge_directions_stay_finite() {
    let nan = Vector3::new(f64::NAN, 0.0, f64::NAN);
    let grazing = Vector3::new(1.0, 0.0, 0.0);
    for (name, b) in cases() {
        let m = build(&b);
        for (wo, wi) in [
            (nan, Vector3::z()),
            (Vector3::z(), nan),
            (grazing, Vector3::z()),
            (Vector3::z(), grazing),
        ] {
            assert!(
                m.eval(&wo, &wi, &LAMBDAS).iter().all(|v| v.is_finite()),
                "{name}"
            );
            assert!(m.pdf(&wo, &wi).is_finite(), "{name}");
        }
        for wo in [nan, grazing] {
            if let Some(s) = m.sample(&wo, &LAMBDAS, 0.5, [0.5, 0.5]) {
                assert!(s.weight.iter().all(|v| v.is_finite()), "{name}");
            }
        }
    }
}

/// The coat's tables: T(1) of a smooth-ish coat approaches 1 − F(1), and
/// the internal reflectance lies between the smooth F_dr fit's and 1.
#[test]
fn rough_plastic_tables_are_physical() {
    let m = build(&Bsdf::RoughPlastic {
        distribution: MicrofacetDistribution::Ggx,
        alpha: 0.01,
        diffuse_reflectance: u(0.5),
        specular_reflectance: u(1.0),
        int_ior: Ior::Constant(1.5),
        ext_ior: Ior::Constant(1.0),
        nonlinear: false,
        sample_visible: true,
    });
    let Model::RoughPlastic(c) = &m.model else {
        panic!()
    };
    // α = 0.01: transmittance within 1e-3 of the smooth 1 − 0.04.
    assert!((c.t(1.0) - 0.96).abs() < 1e-3, "T(1) = {}", c.t(1.0));
    let fdr = fresnel_diffuse_reflectance(1.0 / 1.5);
    println!(
        "internal reflectance {} vs smooth F_dr,int fit {fdr}",
        c.internal
    );
    assert!((c.internal - fdr).abs() < 0.02, "{} vs {fdr}", c.internal);
    let _ = FRAC_PI_2;
}
