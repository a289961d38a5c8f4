//! Cook–Torrance microfacet reflection with the Beckmann or GGX
//! (Trowbridge–Reitz) distribution, Smith masking–shadowing (separable or
//! height-correlated) and any [`Fresnel`] term:
//!
//! f_r(ωo, ωi) = D(h) G(ωo, ωi) F(ωo · h) / (4 cos θo cos θi),  h = (ωo + ωi)/|ωo + ωi|.
//!
//! Roughness is α_x along +x and α_y along +y (α = the RMS slope for
//! Beckmann, Walter et al.'s α for GGX). α below [`ALPHA_MIN`] is raised to
//! it: a perfect mirror is a Dirac delta, which no function can evaluate, and
//! 10⁻⁴ is far narrower than any pixel footprint. With Λ the Smith
//! auxiliary function of each distribution,
//! - separable: G = G₁(ωo) G₁(ωi), G₁ = 1/(1 + Λ);
//! - height-correlated: G = 1/(1 + Λ(ωo) + Λ(ωi)) (Heitz 2014, the more
//!   accurate). At normal incidence Λ(ωo) = 0 and the two agree (the
//!   1 − ln 2 closed form holds for both).
//!
//! Sampling: GGX draws the distribution of visible normals (Heitz 2018), so
//! the weight f cos θi / pdf = F G / G₁(ωo) ≤ 1; Beckmann draws D(h) cos θh
//! (Walter et al. 2007). Draws reflected below the horizon return `None`.
//! Both samplers are public for both distributions:
//! [`Microfacet::sample_normal`] draws D(h) cos θh and
//! [`Microfacet::sample_visible_normal`] the normals visible from ωo (for
//! Beckmann by Jakob's 2014 inversion of the visible-slope CDF), with
//! their pdfs [`Microfacet::normal_pdf`] and
//! [`Microfacet::visible_normal_pdf`].
//!
//! Single scattering only: energy that a real rough surface would return
//! after several bounces between facets is lost, so the albedo with F = 1
//! falls below 1 as α grows (1 − ln 2 ≈ 0.307 for GGX, height-correlated,
//! at α = 1 and normal incidence).
//!
//! # References
//! - Cook, R. L. & Torrance, K. E. (1982). A reflectance model for computer
//!   graphics. *ACM TOG* 1(1), 7–24. doi:10.1145/357290.357293
//! - Walter, B., Marschner, S. R., Li, H. & Torrance, K. E. (2007).
//!   Microfacet models for refraction through rough surfaces. *EGSR 2007*.
//!   doi:10.2312/EGWR/EGSR07/195-206
//! - Heitz, E. (2014). Understanding the masking-shadowing function in
//!   microfacet-based BRDFs. *JCGT* 3(2), 48–107.
//! - Heitz, E. (2018). Sampling the GGX distribution of visible normals.
//!   *JCGT* 7(4), 1–13.
//! - Heitz, E. & d'Eon, E. (2014). Importance sampling microfacet-based
//!   BSDFs using the distribution of visible normals. *Computer Graphics
//!   Forum* 33(4), 103–112. doi:10.1111/cgf.12417
//! - Jakob, W. (2014). An improved visible normal sampling routine for the
//!   Beckmann distribution. Technical note, ETH Zürich.
//! - Giles, M. (2010). Approximating the erfinv function. *GPU Computing
//!   Gems*, Jade ed., 109–116 ([`erf_inv`]).

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;

use super::{
    Brdf, BrdfSample, Fresnel, above, capped, halfway, param, reflect_about, reflected_pdf,
    sampled, usable,
};
use crate::error::{Error, Result};

/// The smallest roughness used; smaller α are raised to it.
pub const ALPHA_MIN: f64 = 1e-4;
/// The largest roughness accepted.
pub const ALPHA_MAX: f64 = 100.0;

/// The microfacet normal distribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Distribution {
    /// Beckmann (1963): Gaussian slopes.
    Beckmann,
    /// GGX / Trowbridge–Reitz (1975): long-tailed.
    Ggx,
}

/// The Smith masking–shadowing form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Smith {
    /// G₁(ωo) G₁(ωi).
    Separable,
    /// 1/(1 + Λ(ωo) + Λ(ωi)).
    #[default]
    HeightCorrelated,
}

/// A Cook–Torrance microfacet BRDF (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Microfacet {
    distribution: Distribution,
    ax: f64,
    ay: f64,
    smith: Smith,
    fresnel: Fresnel,
}

impl Microfacet {
    /// Roughness `alpha_x`, `alpha_y` ∈ [0, 100] (below [`ALPHA_MIN`] raised
    /// to it) and a valid `fresnel` ([`Fresnel::validate`]: a variant built
    /// directly with a NaN, infinite or out-of-range parameter is an error).
    pub fn new(
        distribution: Distribution,
        alpha_x: f64,
        alpha_y: f64,
        smith: Smith,
        fresnel: Fresnel,
    ) -> Result<Self> {
        let ax = param("microfacet α_x", alpha_x, 0.0, ALPHA_MAX)?.max(ALPHA_MIN);
        let ay = param("microfacet α_y", alpha_y, 0.0, ALPHA_MAX)?.max(ALPHA_MIN);
        fresnel.validate()?;
        Ok(Microfacet {
            distribution,
            ax,
            ay,
            smith,
            fresnel,
        })
    }

    /// The isotropic model, α_x = α_y = `alpha`.
    pub fn isotropic(
        distribution: Distribution,
        alpha: f64,
        smith: Smith,
        fresnel: Fresnel,
    ) -> Result<Self> {
        Self::new(distribution, alpha, alpha, smith, fresnel)
    }

    /// The same surface with another Fresnel term (one wavelength of a
    /// [`super::SpectralFresnel`], say); an error when `fresnel` is not
    /// valid ([`Fresnel::validate`]).
    pub fn with_fresnel(self, fresnel: Fresnel) -> Result<Self> {
        fresnel.validate()?;
        Ok(Microfacet { fresnel, ..self })
    }

    /// The roughness (α_x, α_y) in use.
    pub fn alpha(&self) -> (f64, f64) {
        (self.ax, self.ay)
    }

    /// The normal distribution D(h), sr⁻¹ (∫ D(h) cos θh dωh = 1); 0 for
    /// h at or below the horizon.
    pub fn d(&self, h: Vector3<f64>) -> f64 {
        if h.z <= 0.0 {
            return 0.0;
        }
        let (sx, sy) = (h.x / self.ax, h.y / self.ay);
        match self.distribution {
            Distribution::Ggx => {
                let e = sx * sx + sy * sy + h.z * h.z;
                1.0 / (PI * self.ax * self.ay * e * e)
            }
            Distribution::Beckmann => {
                let z2 = h.z * h.z;
                let t = (sx * sx + sy * sy) / z2;
                if t > 745.0 {
                    // exp(−t) underflows; also keeps 0/0 away at h.z → 0.
                    return 0.0;
                }
                (-t).exp() / (PI * self.ax * self.ay * z2 * z2)
            }
        }
    }

    /// Smith's Λ(ω): infinite at and below the horizon, 0 along the normal.
    pub fn lambda(&self, w: Vector3<f64>) -> f64 {
        if w.z <= 0.0 {
            return f64::INFINITY;
        }
        // α(φ)² tan²θ, without forming tan θ.
        let (px, py) = (w.x * self.ax, w.y * self.ay);
        let a2t2 = (px * px + py * py) / (w.z * w.z);
        if a2t2 == 0.0 {
            return 0.0;
        }
        if !a2t2.is_finite() {
            return f64::INFINITY;
        }
        match self.distribution {
            // (−1 + √(1 + α²tan²θ))/2 written without the cancellation.
            Distribution::Ggx => a2t2 / (2.0 * (1.0 + (1.0 + a2t2).sqrt())),
            Distribution::Beckmann => {
                // a = cot θ / α: Λ = (e^(−a²)/(a√π) − erfc a)/2.
                let a = 1.0 / a2t2.sqrt();
                ((-a * a).exp() / (a * PI.sqrt()) - libm::erfc(a)) / 2.0
            }
        }
    }

    /// G₁(ω) = 1/(1 + Λ(ω)).
    pub fn g1(&self, w: Vector3<f64>) -> f64 {
        1.0 / (1.0 + self.lambda(w))
    }

    /// G(ωo, ωi) in the chosen Smith form.
    pub fn g(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        match self.smith {
            Smith::Separable => self.g1(wo) * self.g1(wi),
            Smith::HeightCorrelated => 1.0 / (1.0 + self.lambda(wo) + self.lambda(wi)),
        }
    }

    /// The pdf of drawing microfacet normal `h` seen from `wo`, per sr of h,
    /// for the sampler [`Brdf::sample`] uses (visible normals for GGX,
    /// D(h) cos θh for Beckmann).
    fn pdf_h(&self, wo: Vector3<f64>, h: Vector3<f64>) -> f64 {
        match self.distribution {
            Distribution::Ggx => self.visible_normal_pdf(wo, h),
            Distribution::Beckmann => self.normal_pdf(h),
        }
    }

    fn sample_h(&self, wo: Vector3<f64>, u: [f64; 2]) -> Vector3<f64> {
        match self.distribution {
            Distribution::Ggx => self.sample_visible_normal(wo, u),
            Distribution::Beckmann => self.sample_normal(u),
        }
    }

    /// The pdf per steradian of h of [`Microfacet::sample_normal`]:
    /// D(h) cos θh (0 at and below the horizon).
    pub fn normal_pdf(&self, h: Vector3<f64>) -> f64 {
        self.d(h) * h.z.max(0.0)
    }

    /// Draws a microfacet normal h from D(h) cos θh, whatever the viewing
    /// direction (Walter et al. 2007, eqs. 28 and 35, anisotropic through
    /// the stretch of the slopes by (α_x, α_y)), from two uniform numbers in
    /// [0, 1).
    pub fn sample_normal(&self, u: [f64; 2]) -> Vector3<f64> {
        // |slope| for α = 1: GGX tan²θ = u/(1 − u), Beckmann tan²θ = −ln(1 − u).
        let r = match self.distribution {
            Distribution::Ggx => (u[0] / (1.0 - u[0])).sqrt(),
            Distribution::Beckmann => (-(1.0 - u[0]).ln()).sqrt(),
        };
        let phi = TAU * u[1];
        Vector3::new(self.ax * r * phi.cos(), self.ay * r * phi.sin(), 1.0).normalize()
    }

    /// The pdf per steradian of h of [`Microfacet::sample_visible_normal`],
    /// the distribution of normals visible from `wo`:
    /// G₁(ωo) max(0, ωo·h) D(h) / cos θo (Heitz & d'Eon 2014, eq. 2); 0 when
    /// `wo` is at or below the horizon.
    pub fn visible_normal_pdf(&self, wo: Vector3<f64>, h: Vector3<f64>) -> f64 {
        if wo.z <= 0.0 {
            return 0.0;
        }
        self.g1(wo) * wo.dot(&h).max(0.0) * self.d(h) / wo.z
    }

    /// Draws a microfacet normal h visible from `wo` (z > 0), with pdf
    /// [`Microfacet::visible_normal_pdf`], from two uniform numbers in
    /// [0, 1): for GGX Heitz's (2018) hemisphere construction, for
    /// Beckmann the inversion of the visible-slope CDF of Jakob (2014),
    /// solved here by safeguarded Newton iteration to full precision.
    /// Both stretch `wo` to the α = 1 configuration and unstretch the
    /// normal (Heitz & d'Eon 2014).
    pub fn sample_visible_normal(&self, wo: Vector3<f64>, u: [f64; 2]) -> Vector3<f64> {
        match self.distribution {
            Distribution::Ggx => {
                // Heitz (2018), listing 1: the hemisphere of visible normals
                // in the stretched configuration.
                let vh = Vector3::new(self.ax * wo.x, self.ay * wo.y, wo.z).normalize();
                let lensq = vh.x * vh.x + vh.y * vh.y;
                let t1 = if lensq > 0.0 {
                    Vector3::new(-vh.y, vh.x, 0.0) / lensq.sqrt()
                } else {
                    Vector3::x()
                };
                let t2 = vh.cross(&t1);
                let r = u[0].sqrt();
                let phi = TAU * u[1];
                let p1 = r * phi.cos();
                let s = 0.5 * (1.0 + vh.z);
                let p2 = (1.0 - s) * (1.0 - p1 * p1).max(0.0).sqrt() + s * r * phi.sin();
                let nh = p1 * t1 + p2 * t2 + (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt() * vh;
                Vector3::new(self.ax * nh.x, self.ay * nh.y, nh.z.max(0.0)).normalize()
            }
            Distribution::Beckmann => {
                // Stretch ωo to the α = 1 configuration.
                let v = Vector3::new(self.ax * wo.x, self.ay * wo.y, wo.z).normalize();
                let sin_theta = (v.x * v.x + v.y * v.y).sqrt();
                let (cos_phi, sin_phi) = if sin_theta > 0.0 {
                    (v.x / sin_theta, v.y / sin_theta)
                } else {
                    (1.0, 0.0)
                };
                let (sx, sy) = beckmann_visible_slopes_11(v.z, sin_theta, u);
                // Rotate to ωo's azimuth and unstretch; h ∝ (−slope, 1).
                let slope_x = (cos_phi * sx - sin_phi * sy) * self.ax;
                let slope_y = (sin_phi * sx + cos_phi * sy) * self.ay;
                Vector3::new(-slope_x, -slope_y, 1.0).normalize()
            }
        }
    }
}

/// The slopes (x̃, ỹ) of a Beckmann surface with α = 1 visible from a
/// direction at cos θ = `cos_theta` in the x–z plane, with x̃ towards the
/// viewer's side negative (h ∝ (−x̃, −ỹ, 1)). ỹ is Gaussian, erf⁻¹(2u₁ − 1);
/// x̃ has density ∝ (1 − x̃ tan θ)⁺ e^(−x̃²), whose CDF in the variable
/// x = erf(x̃) is (1 + x + tan θ e^(−x̃²)/√π)/C with
/// C = 1 + erf(cot θ) + tan θ e^(−cot²θ)/√π (Jakob 2014); it is increasing
/// and concave in x, so Newton's method with a bisection bracket finds the
/// root.
fn beckmann_visible_slopes_11(cos_theta: f64, sin_theta: f64, u: [f64; 2]) -> (f64, f64) {
    let sy = erf_inv(2.0 * u[1] - 1.0);
    if cos_theta.is_nan() || cos_theta <= 0.0 {
        return (f64::NAN, sy);
    }
    let tan_theta = sin_theta / cos_theta;
    if tan_theta == 0.0 {
        return (erf_inv(2.0 * u[0] - 1.0), sy);
    }
    let cot_theta = cos_theta / sin_theta;
    let inv_sqrt_pi = 1.0 / PI.sqrt();
    let maxval = libm::erf(cot_theta);
    let c = 1.0 + maxval + inv_sqrt_pi * tan_theta * (-cot_theta * cot_theta).exp();
    let target = u[0] * c;
    let (mut lo, mut hi) = (-1.0, maxval);
    // Jakob's initial guess: the exact solution at θ = π/2.
    let mut x = maxval - (maxval + 1.0) * libm::erf((-u[0].ln()).sqrt());
    if !(x > lo && x < hi) {
        x = 0.5 * (lo + hi);
    }
    for _ in 0..100 {
        let s = erf_inv(x);
        let g = 1.0 + x + inv_sqrt_pi * tan_theta * (-s * s).exp() - target;
        if g > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let dg = 1.0 - s * tan_theta;
        let mut next = x - g / dg;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let done = (next - x).abs() <= 4.0 * f64::EPSILON * x.abs().max(1e-300) || hi - lo <= 0.0;
        x = next;
        if done {
            break;
        }
    }
    (erf_inv(x), sy)
}

/// The inverse error function: erf(erf⁻¹(x)) = x for x ∈ (−1, 1), ±∞ at
/// ±1, NaN outside. Giles's (2010) single-precision approximation refined
/// by Halley's method on erf (or erfc in the tails, where 1 ∓ x is exact),
/// to within a few ulps.
///
/// M. Giles (2010), Approximating the erfinv function, *GPU Computing Gems*
/// Jade ed., 109–116.
pub fn erf_inv(x: f64) -> f64 {
    if x.is_nan() || x.abs() > 1.0 {
        return f64::NAN;
    }
    if x.abs() == 1.0 {
        return x * f64::INFINITY;
    }
    let w = -((1.0 - x) * (1.0 + x)).ln();
    let p = if w < 5.0 {
        let w = w - 2.5;
        [
            2.810_226_36e-08,
            3.432_739_39e-07,
            -3.523_387_7e-06,
            -4.391_506_54e-06,
            0.000_218_580_87,
            -0.001_253_725_03,
            -0.004_177_681_64,
            0.246_640_727,
            1.501_409_41,
        ]
        .iter()
        .fold(0.0, |p, c| c + p * w)
    } else {
        let w = w.sqrt() - 3.0;
        [
            -0.000_200_214_257,
            0.000_100_950_558,
            0.001_349_343_22,
            -0.003_673_428_44,
            0.005_739_507_73,
            -0.007_622_461_3,
            0.009_438_870_47,
            1.001_674_06,
            2.832_976_82,
        ]
        .iter()
        .fold(0.0, |p, c| c + p * w)
    };
    let mut y = p * x;
    let two_over_sqrt_pi = 2.0 / PI.sqrt();
    // Halley converges cubically from the single-precision guess; the cap
    // only guards the far tails.
    for _ in 0..12 {
        // erf(y) − x, without cancellation in the tails.
        let e = if x > 0.5 {
            (1.0 - x) - libm::erfc(y)
        } else if x < -0.5 {
            libm::erfc(-y) - (1.0 + x)
        } else {
            libm::erf(y) - x
        };
        let d = two_over_sqrt_pi * (-y * y).exp();
        if e == 0.0 || d == 0.0 {
            break;
        }
        let step = e / (d + y * e);
        y -= step;
        if step.abs() <= f64::EPSILON * y.abs() {
            break;
        }
    }
    y
}

impl Brdf for Microfacet {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        let Some(h) = halfway(wo, wi) else {
            return 0.0;
        };
        let g = self.g(wo, wi);
        let denominator = 4.0 * wo.z * wi.z;
        if g == 0.0 || denominator == 0.0 {
            return 0.0;
        }
        capped(self.d(h) * g * self.fresnel.eval(wo.dot(&h)) / denominator)
    }

    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        if !usable(wo) {
            return None;
        }
        let h = self.sample_h(wo, u);
        let wi = reflect_about(wo, h);
        sampled(self, wo, wi)
    }

    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        reflected_pdf(wo, wi, |h| self.pdf_h(wo, h))
    }
}

impl std::str::FromStr for Distribution {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "beckmann" => Ok(Distribution::Beckmann),
            "ggx" | "trowbridge-reitz" => Ok(Distribution::Ggx),
            _ => Err(Error::invalid(
                "microfacet distribution",
                format!("`{s}`; expected beckmann or ggx"),
            )),
        }
    }
}
