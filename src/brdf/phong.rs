//! Phong's specular lobe (as Phong wrote it, and energy-normalised) and the
//! normalised Blinn–Phong lobe.
//!
//! With r the mirror direction of ωo and h the halfway vector,
//! cos α = r · ωi and cos θh = h · n; Phong's lobe is 0 where cos α ≤ 0
//! (so n = 0 is a hemisphere about r, not the whole sphere):
//!
//! - Phong (1975) read as a BRDF: k_s cosⁿα / cos θi. The division by
//!   cos θi makes its reflected radiance k_s cosⁿα E: it is not reciprocal,
//!   its albedo reaches k_s · 2π/(n + 1) (above 1 for k_s = 1, n < 5.3) and
//!   f_r is unbounded as θi → 90° (f_r cos θi stays ≤ k_s; values beyond
//!   f64's range are returned as `f64::MAX`).
//! - Energy-normalised Phong: k_s (n + 2)/(2π) cosⁿα; reciprocal, albedo
//!   k_s at normal incidence and less elsewhere (Lafortune & Willems).
//! - Blinn–Phong: k_s N(n) cosⁿθh with Giesen's exact factor
//!   N = (n + 2)(n + 4) / (8π (2^(−n/2) + n)), which makes the albedo at
//!   normal incidence exactly k_s (the common (n + 8)/(8π) exceeds it by up
//!   to 7.5 %, at n ≈ 8.8); n = 0 is Lambert.
//!
//! Phong samples its lobe about r (pdf (n + 1)/(2π) cosⁿα), Blinn–Phong
//! the halfway vector (pdf (n + 1)/(2π) cosⁿθh, ÷ 4(ωo · h) per ωi); draws
//! that fall below the horizon return `None`.
//!
//! # References
//! - Phong, B. T. (1975). Illumination for computer generated pictures.
//!   *CACM* 18(6), 311–317. doi:10.1145/360825.360839
//! - Blinn, J. F. (1977). Models of light reflection for computer
//!   synthesized pictures. *SIGGRAPH '77*, 192–198. doi:10.1145/563858.563893
//! - Lafortune, E. P. & Willems, Y. D. (1994). Using the modified Phong
//!   reflectance model for physically based rendering. Report CW 197,
//!   KU Leuven.
//! - Giesen, F. (2009). Phong normalization factor derivation.
//!   <https://www.farbrausch.de/~fg/stuff/phong.pdf>

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;

use super::{
    Brdf, BrdfSample, above, capped, halfway, orthonormal_basis, param, reflect, reflect_about,
    reflected_pdf, sampled, usable,
};
use crate::error::Result;

/// The exponent's upper bound: cosⁿ of the largest f64 below 1 is about
/// 1 − 1.1 × 10⁻⁸ at n = 10⁸, so larger n would be a mirror in all but name.
const MAX_EXPONENT: f64 = 1e8;

/// A direction about `axis` with cos(angle) = u0^(1/(n+1)) (pdf
/// (n + 1)/(2π) cosⁿ about the axis).
fn sample_lobe(axis: Vector3<f64>, n: f64, u: [f64; 2]) -> Vector3<f64> {
    // 1 − u0 ∈ (0, 1] so that the power never takes 0^(1/(n+1)).
    let c = (1.0 - u[0]).powf(1.0 / (n + 1.0));
    let s = (1.0 - c * c).max(0.0).sqrt();
    let phi = TAU * u[1];
    let (t, b) = orthonormal_basis(axis);
    (s * phi.cos()) * t + (s * phi.sin()) * b + c * axis
}

/// Phong's specular lobe k_s cosⁿα (see the module docs for the two forms).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Phong {
    ks: f64,
    n: f64,
    normalised: bool,
}

impl Phong {
    /// Phong's own lobe, k_s cosⁿα / cos θi: neither reciprocal nor energy
    /// conserving, kept for comparison with old renderers.
    pub fn original(ks: f64, n: f64) -> Result<Self> {
        Ok(Phong {
            ks: param("Phong k_s", ks, 0.0, 1.0)?,
            n: param("Phong exponent", n, 0.0, MAX_EXPONENT)?,
            normalised: false,
        })
    }

    /// The energy-normalised lobe k_s (n + 2)/(2π) cosⁿα.
    pub fn normalised(ks: f64, n: f64) -> Result<Self> {
        Ok(Phong {
            normalised: true,
            ..Phong::original(ks, n)?
        })
    }
}

impl Brdf for Phong {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        let cos_alpha = reflect(wo).dot(&wi).min(1.0);
        if cos_alpha <= 0.0 {
            // Outside the lobe (also for n = 0, where 0⁰ would be 1).
            return 0.0;
        }
        let lobe = self.ks * cos_alpha.powf(self.n);
        if self.normalised {
            lobe * (self.n + 2.0) / TAU
        } else {
            // Unbounded as θi → 90°, by definition (f_r cos θi ≤ k_s).
            capped(lobe / wi.z)
        }
    }

    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        if !usable(wo) {
            return None;
        }
        let wi = sample_lobe(reflect(wo), self.n, u);
        sampled(self, wo, wi)
    }

    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        let cos_alpha = reflect(wo).dot(&wi).min(1.0);
        if cos_alpha <= 0.0 {
            return 0.0;
        }
        (self.n + 1.0) / TAU * cos_alpha.powf(self.n)
    }

    fn is_reciprocal(&self) -> bool {
        self.normalised
    }
}

/// The normalised Blinn–Phong lobe k_s N(n) cosⁿθh (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BlinnPhong {
    ks: f64,
    n: f64,
    norm: f64,
}

impl BlinnPhong {
    /// k_s ∈ [0, 1] and exponent n ∈ [0, 10⁸].
    pub fn new(ks: f64, n: f64) -> Result<Self> {
        let ks = param("Blinn–Phong k_s", ks, 0.0, 1.0)?;
        let n = param("Blinn–Phong exponent", n, 0.0, MAX_EXPONENT)?;
        let norm = (n + 2.0) * (n + 4.0) / (8.0 * PI * ((-n / 2.0).exp2() + n));
        Ok(BlinnPhong { ks, n, norm })
    }
}

impl Brdf for BlinnPhong {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        let Some(h) = halfway(wo, wi) else {
            return 0.0;
        };
        self.ks * self.norm * h.z.clamp(0.0, 1.0).powf(self.n)
    }

    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        if !usable(wo) {
            return None;
        }
        let h = sample_lobe(Vector3::z(), self.n, u);
        if wo.dot(&h) <= 0.0 {
            return None;
        }
        sampled(self, wo, reflect_about(wo, h))
    }

    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        reflected_pdf(wo, wi, |h| {
            (self.n + 1.0) / TAU * h.z.clamp(0.0, 1.0).powf(self.n)
        })
    }
}
