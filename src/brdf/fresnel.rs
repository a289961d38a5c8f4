//! Fresnel reflectance: none (1), Schlick's approximation, the exact
//! unpolarised dielectric and conductor equations, and spectral indices.
//!
//! Every form takes `cos_theta`, the cosine between the incident direction
//! and the (micro)surface normal, on the outside of the interface; values
//! outside [0, 1] are clamped to it. The relative index η = n_t / n_i is the
//! inside's over the outside's (1.5 for glass in air). Unpolarised
//! reflectance is the mean of the s and p reflectances.
//!
//! # References
//! - Born, M. & Wolf, E. (1999). *Principles of Optics*, 7th ed., §1.5.2
//!   (dielectric), §14.2 (absorbing media).
//! - Schlick, C. (1994). An inexpensive BRDF model for physically-based
//!   rendering. *Computer Graphics Forum* 13(3), 233–246.
//!   doi:10.1111/1467-8659.1330233
//! - Pharr, Jakob & Humphreys (2023). *Physically Based Rendering*, 4th ed.,
//!   §9.3 (complex Fresnel for conductors).

use nalgebra::Complex;

use crate::error::{Error, Result};
use crate::spectrum::Spectrum;

/// A Fresnel term at one wavelength.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Fresnel {
    /// F = 1: the microfacets reflect everything (for albedo tests and
    /// white-furnace checks).
    None,
    /// Schlick's F₀ + (1 − F₀)(1 − cos θ)⁵.
    Schlick {
        /// Reflectance at normal incidence, 0–1.
        f0: f64,
    },
    /// The exact unpolarised reflectance of a dielectric interface of
    /// relative index `eta` (total internal reflection gives 1).
    Dielectric {
        /// Relative index of refraction n_t / n_i, > 0.
        eta: f64,
    },
    /// The exact unpolarised reflectance of a conductor of complex index
    /// η + iκ (relative to the outside medium).
    Conductor {
        /// Real part of the relative index, > 0.
        eta: f64,
        /// Extinction coefficient κ ≥ 0.
        k: f64,
    },
}

fn check(what: &'static str, v: f64, ok: bool, expected: &str) -> Result<()> {
    if ok && v.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(what, format!("{v}; expected {expected}")))
    }
}

impl Fresnel {
    /// Schlick's approximation with reflectance `f0` at normal incidence.
    pub fn schlick(f0: f64) -> Result<Self> {
        check("Schlick F0", f0, (0.0..=1.0).contains(&f0), "0 to 1")?;
        Ok(Fresnel::Schlick { f0 })
    }

    /// A dielectric of relative index `eta`.
    pub fn dielectric(eta: f64) -> Result<Self> {
        check("dielectric index", eta, eta > 0.0, "a positive number")?;
        Ok(Fresnel::Dielectric { eta })
    }

    /// A conductor of complex relative index `eta` + i`k`.
    pub fn conductor(eta: f64, k: f64) -> Result<Self> {
        check("conductor index η", eta, eta > 0.0, "a positive number")?;
        check("conductor extinction κ", k, k >= 0.0, "0 or more")?;
        Ok(Fresnel::Conductor { eta, k })
    }

    /// Checks the parameters of a variant built directly (the constructors
    /// above check theirs): F₀ ∈ [0, 1], η > 0, κ ≥ 0, all finite.
    pub fn validate(&self) -> Result<()> {
        match *self {
            Fresnel::None => Ok(()),
            Fresnel::Schlick { f0 } => Fresnel::schlick(f0).map(drop),
            Fresnel::Dielectric { eta } => Fresnel::dielectric(eta).map(drop),
            Fresnel::Conductor { eta, k } => Fresnel::conductor(eta, k).map(drop),
        }
    }

    /// The reflectance at incidence cosine `cos_theta`, in [0, 1] for every
    /// finite parameter; a NaN cosine is taken as 0 (grazing, where every
    /// form gives 1), so that no NaN reaches a BRDF through F.
    pub fn eval(&self, cos_theta: f64) -> f64 {
        let c = if cos_theta.is_nan() {
            0.0
        } else {
            cos_theta.clamp(0.0, 1.0)
        };
        match *self {
            Fresnel::None => 1.0,
            Fresnel::Schlick { f0 } => {
                let m = 1.0 - c;
                let m2 = m * m;
                f0 + (1.0 - f0) * m2 * m2 * m
            }
            Fresnel::Dielectric { eta } => dielectric(c, eta),
            Fresnel::Conductor { eta, k } => conductor(c, Complex::new(eta, k)),
        }
    }
}

/// Exact unpolarised dielectric reflectance, without squaring η (so that
/// η = 10³⁰⁸ gives its limit 1 and η = 10⁻³⁰⁰ total internal reflection).
fn dielectric(c: f64, eta: f64) -> f64 {
    if eta == 1.0 {
        // No interface (and 0/0 at grazing incidence below).
        return 0.0;
    }
    let s = (1.0 - c * c).max(0.0).sqrt();
    if eta < 1.0 && s >= eta {
        return 1.0;
    }
    // s/η < 1 here; for η > 1 rounding must not make the root's argument
    // negative.
    let q = s / eta;
    let ct = (1.0 - q * q).max(0.0).sqrt();
    let rs = (c - eta * ct) / (c + eta * ct);
    let rp = (eta * c - ct) / (eta * c + ct);
    ((rs * rs + rp * rp) / 2.0).clamp(0.0, 1.0)
}

/// Exact unpolarised conductor reflectance, by complex Snell's law, in
/// forms that neither overflow nor lose the answer for any finite η + iκ
/// (η > 0, κ ≥ 0): with s = sin θ and u = η cos θt = √(η² − s²) (the
/// principal root, in the first quadrant since Im η² ≥ 0: the transmitted
/// wave decays),
/// r_s = (c − u)/(c + u) and r_p = (η² c − u)/(η² c + u). For |η| ≥ 1 both
/// are divided through by η (r_s = (c/η − cos θt)/(c/η + cos θt),
/// r_p = (c − cos θt/η)/(c + cos θt/η), cos θt = √(1 − (s/η)²)), where every
/// term is at most about 1; for |η| < 1 the forms above have terms of at
/// most about 1. R → 1 as |η| → ∞ or → 0.
fn conductor(c: f64, eta: Complex<f64>) -> f64 {
    if eta == Complex::new(1.0, 0.0) {
        return 0.0;
    }
    let one = Complex::new(1.0, 0.0);
    let ci = Complex::new(c, 0.0);
    let s = (1.0 - c * c).max(0.0).sqrt();
    let (rs, rp) = if eta.re.abs().max(eta.im.abs()) >= 1.0 {
        let inv = div(one, eta);
        let z = inv * s;
        let ct = (one - z * z).sqrt();
        let c_eta = inv * c;
        (
            ratio_norm_sqr(c_eta - ct, c_eta + ct),
            ratio_norm_sqr(ci - ct * inv, ci + ct * inv),
        )
    } else {
        let u = (eta * eta - Complex::new(s * s, 0.0)).sqrt();
        let e2c = eta * eta * c;
        (
            ratio_norm_sqr(ci - u, ci + u),
            ratio_norm_sqr(e2c - u, e2c + u),
        )
    };
    ((rs + rp) / 2.0).clamp(0.0, 1.0)
}

/// a / b by Smith's algorithm (no overflow of |b|²).
fn div(a: Complex<f64>, b: Complex<f64>) -> Complex<f64> {
    if b.re.abs() >= b.im.abs() {
        let r = b.im / b.re;
        let d = b.re + b.im * r;
        Complex::new((a.re + a.im * r) / d, (a.im - a.re * r) / d)
    } else {
        let r = b.re / b.im;
        let d = b.re * r + b.im;
        Complex::new((a.re * r + a.im) / d, (a.im * r - a.re) / d)
    }
}

/// |a|² / |b|², both scaled by the largest component first; 1 when both are
/// 0 (the limit of a reflection coefficient whose terms all underflow).
fn ratio_norm_sqr(a: Complex<f64>, b: Complex<f64>) -> f64 {
    let m = a.re.abs().max(a.im.abs()).max(b.re.abs()).max(b.im.abs());
    if m == 0.0 {
        return 1.0;
    }
    let (a, b) = (a / m, b / m);
    let d = b.norm_sqr();
    if d == 0.0 { 1.0 } else { a.norm_sqr() / d }
}

/// A Fresnel term whose indices vary with wavelength: a dispersive
/// dielectric or a conductor with measured η(λ), κ(λ). [`SpectralFresnel::at`]
/// gives the [`Fresnel`] at one wavelength, for a BRDF evaluated there.
#[derive(Debug, Clone)]
pub enum SpectralFresnel {
    /// A dielectric with index η(λ).
    Dielectric {
        /// η(λ).
        eta: Spectrum,
    },
    /// A conductor with η(λ) + iκ(λ).
    Conductor {
        /// η(λ).
        eta: Spectrum,
        /// κ(λ).
        k: Spectrum,
    },
}

impl SpectralFresnel {
    /// The Fresnel term at `lambda_nm` (the spectra interpolated and
    /// extrapolated by their own rules); an error when an index there is not
    /// valid (η ≤ 0, κ < 0, or not finite).
    pub fn at(&self, lambda_nm: f64) -> Result<Fresnel> {
        if !lambda_nm.is_finite() {
            return Err(Error::invalid(
                "wavelength",
                format!("{lambda_nm} nm is not finite"),
            ));
        }
        match self {
            SpectralFresnel::Dielectric { eta } => Fresnel::dielectric(eta.value_at(lambda_nm)?),
            SpectralFresnel::Conductor { eta, k } => {
                Fresnel::conductor(eta.value_at(lambda_nm)?, k.value_at(lambda_nm)?)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed forms below are evaluated in the same f64 arithmetic.
    const CLOSE: f64 = 1e-14;

    #[test]
    fn normal_incidence_closed_forms() {
        // R₀ = ((n − 1)² + κ²) / ((n + 1)² + κ²) (Born & Wolf §14.2).
        let (n, k) = (0.18, 3.42); // about gold at 650 nm
        let r0 = ((n - 1.0f64).powi(2) + k * k) / ((n + 1.0f64).powi(2) + k * k);
        assert!((Fresnel::conductor(n, k).unwrap().eval(1.0) - r0).abs() < CLOSE);
        let g = Fresnel::dielectric(1.5).unwrap();
        assert!((g.eval(1.0) - 0.04).abs() < CLOSE);
        // κ = 0 conductor is the dielectric.
        for c in [0.0, 0.1, 0.5, 0.9, 1.0] {
            let d = Fresnel::conductor(1.5, 0.0).unwrap().eval(c) - g.eval(c);
            assert!(d.abs() < CLOSE, "cos {c}: {d}");
        }
    }

    #[test]
    fn brewster_grazing_and_total_internal_reflection() {
        let eta = 1.5f64;
        // At Brewster's angle p vanishes: R = R_s / 2.
        let tb = eta.atan();
        let (ci, ct) = (tb.cos(), (1.0 - tb.sin().powi(2) / (eta * eta)).sqrt());
        let rs = ((ci - eta * ct) / (ci + eta * ct)).powi(2);
        assert!((Fresnel::dielectric(eta).unwrap().eval(ci) - rs / 2.0).abs() < CLOSE);
        for f in [
            Fresnel::dielectric(eta).unwrap(),
            Fresnel::conductor(0.2, 3.0).unwrap(),
            Fresnel::schlick(0.04).unwrap(),
        ] {
            assert!((f.eval(0.0) - 1.0).abs() < CLOSE, "{f:?} at grazing");
        }
        // Inside glass (η = 1/1.5) beyond the critical angle: 1.
        let inside = Fresnel::dielectric(1.0 / eta).unwrap();
        assert_eq!(inside.eval((1.0 - (1.0 / eta).powi(2)).sqrt() * 0.99), 1.0);
    }

    #[test]
    fn an_index_matched_interface_reflects_nothing() {
        for f in [
            Fresnel::dielectric(1.0).unwrap(),
            Fresnel::conductor(1.0, 0.0).unwrap(),
        ] {
            for c in [0.0, 1e-9, 0.5, 1.0] {
                assert_eq!(f.eval(c), 0.0, "{f:?} at cos {c}");
            }
        }
        // Just above index matching, grazing incidence still reflects all
        // and nothing is NaN.
        let near = Fresnel::dielectric(1.0 + 1e-12).unwrap();
        assert_eq!(near.eval(0.0), 1.0);
        assert!(near.eval(1e-9).is_finite());
    }

    #[test]
    fn bad_indices_are_errors() {
        assert!(Fresnel::dielectric(0.0).is_err());
        assert!(Fresnel::conductor(1.0, -1.0).is_err());
        assert!(Fresnel::conductor(f64::NAN, 1.0).is_err());
        assert!(Fresnel::schlick(1.5).is_err());
    }

    #[test]
    fn spectral_indices_evaluate_per_wavelength() {
        let eta = Spectrum::new(vec![400.0, 700.0], vec![1.6, 1.5]).unwrap();
        let f = SpectralFresnel::Dielectric { eta };
        let Fresnel::Dielectric { eta } = f.at(550.0).unwrap() else {
            panic!("dielectric")
        };
        assert!((eta - 1.55).abs() < CLOSE);
        assert!(f.at(f64::NAN).is_err());
    }

    /// The textbook form (complex Snell's law as written), exact where
    /// nothing overflows: the reference for the rewritten forms.
    fn conductor_textbook(c: f64, eta: Complex<f64>) -> f64 {
        let ci = Complex::new(c, 0.0);
        let sin2_t = Complex::new(1.0 - c * c, 0.0) / (eta * eta);
        let ct = (Complex::new(1.0, 0.0) - sin2_t).sqrt();
        let rs = (ci - eta * ct) / (ci + eta * ct);
        let rp = (eta * ci - ct) / (eta * ci + ct);
        (rs.norm_sqr() + rp.norm_sqr()) / 2.0
    }

    #[test]
    fn the_overflow_free_conductor_form_is_the_textbook_one() {
        // Both regimes (|η| below and above 1) and their boundary (not at
        // η within 1e-9 of 1, where 1 − s²/η² cancels in either form).
        for (n, k) in [
            (0.18, 3.42),
            (0.05, 0.5),
            (0.999, 0.0),
            (0.7, 0.7),
            (1.0, 1e-3),
            (1.001, 0.0),
            (1.5, 0.0),
            (2.9, 3.1),
            (40.0, 100.0),
        ] {
            for c in [0.0, 1e-6, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0] {
                let (got, want) = (
                    Fresnel::conductor(n, k).unwrap().eval(c),
                    conductor_textbook(c, Complex::new(n, k)),
                );
                assert!(
                    (got - want).abs() < CLOSE,
                    "{n}+{k}i at cos {c}: {got} vs {want}"
                );
            }
        }
    }

    /// The regression of issue 15: `--fresnel conductor --eta 1e308 --k 3`
    /// gave NaN (η² overflowed). As |η| → ∞ (or → 0) R → 1: 1 − R is about
    /// 2n(c + 1/c)/|η|², below f64's resolution for |η| = 10³⁰⁸ unless
    /// c < 10⁻³⁰⁰.
    #[test]
    fn a_huge_or_tiny_index_reflects_everything_without_nan() {
        for (n, k) in [
            (1e308, 3.0),
            (f64::MAX, f64::MAX),
            (3.0, 1e308),
            (1e200, 0.0),
            (1e-300, 0.0),
            (5e-324, 0.0),
            (1e-300, 1e-300),
        ] {
            let f = Fresnel::conductor(n, k).unwrap();
            for c in [1e-3, 0.5, 1.0] {
                let r = f.eval(c);
                assert!((r - 1.0).abs() < CLOSE, "{n}+{k}i at cos {c}: {r}");
            }
        }
        for eta in [1e308, f64::MAX, 1e-300, 5e-324] {
            let f = Fresnel::dielectric(eta).unwrap();
            for c in [1e-3, 0.5, 1.0] {
                let r = f.eval(c);
                assert!((r - 1.0).abs() < CLOSE, "η = {eta} at cos {c}: {r}");
            }
        }
    }

    /// Every form, at hostile cosines and indices, gives a reflectance in
    /// [0, 1].
    #[test]
    fn every_form_stays_in_zero_to_one() {
        let values = [
            5e-324,
            1e-300,
            1e-10,
            0.3,
            1.0,
            1.0 + 1e-15,
            1.5,
            1e10,
            1e154,
            1e300,
            f64::MAX,
        ];
        let mut forms = vec![Fresnel::None, Fresnel::schlick(0.0).unwrap()];
        forms.push(Fresnel::schlick(1.0).unwrap());
        for &eta in &values {
            forms.push(Fresnel::dielectric(eta).unwrap());
            for &k in values.iter().chain([0.0].iter()) {
                forms.push(Fresnel::conductor(eta, k).unwrap());
            }
        }
        for f in forms {
            for c in [
                f64::NAN,
                f64::NEG_INFINITY,
                -1.0,
                0.0,
                5e-324,
                1e-300,
                1e-8,
                0.5,
                1.0 - 1e-16,
                1.0,
                2.0,
                f64::INFINITY,
            ] {
                let r = f.eval(c);
                assert!((0.0..=1.0).contains(&r), "{f:?} at cos {c}: {r}");
            }
        }
    }

    /// The regression of issue 15: a variant built directly with a NaN or
    /// infinite parameter is refused by `validate` (and so by
    /// `Microfacet::new`).
    #[test]
    fn validate_refuses_what_the_constructors_refuse() {
        for f in [
            Fresnel::Schlick { f0: f64::NAN },
            Fresnel::Schlick { f0: 1.5 },
            Fresnel::Dielectric { eta: f64::INFINITY },
            Fresnel::Dielectric { eta: 0.0 },
            Fresnel::Conductor {
                eta: f64::NAN,
                k: 1.0,
            },
            Fresnel::Conductor {
                eta: 1.0,
                k: f64::INFINITY,
            },
            Fresnel::Conductor { eta: 1.0, k: -1.0 },
        ] {
            assert!(f.validate().is_err(), "{f:?}");
        }
        assert!(Fresnel::Conductor { eta: 0.2, k: 3.0 }.validate().is_ok());
        assert!(Fresnel::None.validate().is_ok());
    }
}
