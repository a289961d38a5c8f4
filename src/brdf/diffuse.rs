//! Diffuse BRDFs: Lambert and Oren–Nayar, both sampled by the cosine.
//!
//! # References
//! - Oren, M. & Nayar, S. K. (1994). Generalization of Lambert's
//!   reflectance model. *SIGGRAPH '94*, 239–246. doi:10.1145/192161.192213
//!   (the "qualitative model", their eq. 30, with A and B as printed).

use std::f64::consts::FRAC_1_PI;

use nalgebra::Vector3;

use super::{Brdf, BrdfSample, above, capped, param, usable};
use crate::error::Result;
use crate::radiometry::hemisphere::sample_cosine;

fn cosine_sample(
    wo: Vector3<f64>,
    u: [f64; 2],
    eval: impl Fn(Vector3<f64>) -> f64,
) -> Option<BrdfSample> {
    if !usable(wo) {
        return None;
    }
    let wi = sample_cosine(u);
    usable(wi).then(|| BrdfSample {
        wi,
        value: eval(wi),
        pdf: wi.z * FRAC_1_PI,
    })
}

fn cosine_pdf(wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
    if above(wo, wi) { wi.z * FRAC_1_PI } else { 0.0 }
}

/// Lambert's perfectly diffuse reflector, f_r = R/π: its albedo is R at
/// every angle.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Lambert {
    reflectance: f64,
}

impl Lambert {
    /// A Lambertian surface of reflectance R ∈ [0, 1].
    pub fn new(reflectance: f64) -> Result<Self> {
        Ok(Lambert {
            reflectance: param("reflectance", reflectance, 0.0, 1.0)?,
        })
    }

    /// R.
    pub fn reflectance(&self) -> f64 {
        self.reflectance
    }
}

impl Brdf for Lambert {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if above(wo, wi) {
            self.reflectance * FRAC_1_PI
        } else {
            0.0
        }
    }

    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        cosine_sample(wo, u, |wi| self.eval(wo, wi))
    }

    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        cosine_pdf(wo, wi)
    }
}

/// Oren and Nayar's rough diffuse surface (the qualitative model): V-groove
/// facets with slopes of standard deviation σ (radians),
/// f_r = R/π · (A + B · max(0, cos(φi − φo)) · sin α · tan β), α = max(θi, θo),
/// β = min(θi, θo), A = 1 − σ²/(2(σ² + 0.33)), B = 0.45 σ²/(σ² + 0.09).
///
/// σ = 0 is Lambert. It is an approximation and does not conserve energy
/// exactly: the albedo is R·A at normal incidence (below R: the
/// interreflections it leaves out) but tends to R(A + B/2) as θo → 90°,
/// which exceeds R for small σ (by up to 1.5 %, at σ ≈ 0.2; below R again
/// for σ above about 0.65). f_r itself grows without bound as both
/// directions approach grazing (tan β), while f_r cos θi stays below
/// R(A + B)/π; values beyond f64's range are returned as `f64::MAX`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OrenNayar {
    reflectance: f64,
    a: f64,
    b: f64,
}

impl OrenNayar {
    /// Reflectance R ∈ [0, 1] and roughness σ ≥ 0 in radians.
    pub fn new(reflectance: f64, sigma: f64) -> Result<Self> {
        let reflectance = param("reflectance", reflectance, 0.0, 1.0)?;
        let sigma = param("Oren–Nayar σ", sigma, 0.0, f64::MAX)?;
        // A = 1 − σ²/(2(σ² + 0.33)), B = 0.45 σ²/(σ² + 0.09), written so that
        // σ² overflowing to ∞ gives their limits 1/2 and 0.45, not NaN.
        let s2 = sigma * sigma;
        let (a, b) = if s2 == 0.0 {
            (1.0, 0.0)
        } else {
            (1.0 - 0.5 / (1.0 + 0.33 / s2), 0.45 / (1.0 + 0.09 / s2))
        };
        Ok(OrenNayar { reflectance, a, b })
    }
}

impl Brdf for OrenNayar {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        let sin_i = (wi.x * wi.x + wi.y * wi.y).sqrt();
        let sin_o = (wo.x * wo.x + wo.y * wo.y).sqrt();
        // max(0, cos Δφ) · sin α · tan β = max(0, cos Δφ) sin θi sin θo /
        // max(cos θi, cos θo), and cos Δφ sin θi sin θo is the dot product
        // of the two directions' projections on the surface.
        let term = if sin_i > 0.0 && sin_o > 0.0 {
            (wi.x * wo.x + wi.y * wo.y).max(0.0) / wi.z.max(wo.z)
        } else {
            0.0
        };
        capped(self.reflectance * FRAC_1_PI * (self.a + self.b * term))
    }

    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        cosine_sample(wo, u, |wi| self.eval(wo, wi))
    }

    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        cosine_pdf(wo, wi)
    }
}
