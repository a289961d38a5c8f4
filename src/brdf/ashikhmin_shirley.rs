//! Ashikhmin and Shirley's anisotropic Phong BRDF (2000): an anisotropic
//! Phong lobe on the halfway vector with Schlick's Fresnel, over a diffuse
//! term shaped to take what the specular layer lets through.
//!
//! With h the halfway vector, k either direction (k · h is the same for both):
//!
//! - specular: √((n_u + 1)(n_v + 1))/(8π) · (n · h)^(n_u cos²φh + n_v sin²φh)
//!   / ((k · h) max(cos θi, cos θo)) · F(k · h), F = R_s + (1 − R_s)(1 − k · h)⁵;
//! - diffuse: 28 R_d/(23π) (1 − R_s)(1 − (1 − cos θi/2)⁵)(1 − (1 − cos θo/2)⁵).
//!
//! n_u is the exponent along +x, n_v along +y; n_u = n_v is isotropic.
//! Sampling draws the paper's halfway-vector density for the lobe (its
//! eq. 9–10, pdf √((n_u + 1)(n_v + 1))/(2π) (n · h)^(n_u cos²φ + n_v sin²φ),
//! ÷ 4(k · h) per ωi) or the cosine for the diffuse term. Extreme ratios
//! (n_u = 10⁶, n_v = 1) stay finite: the exponent is formed without
//! tan θh, and h = n takes the exponent's limit 1. The specular term
//! diverges as 1/cos²θ when both directions graze with opposite azimuths
//! (k · h and max(cos θi, cos θo) both → 0), as the paper's formula does;
//! values beyond f64's range are returned as `f64::MAX`.
//!
//! # Reference
//! Ashikhmin, M. & Shirley, P. (2000). An anisotropic Phong BRDF model.
//! *Journal of Graphics Tools* 5(2), 25–32. doi:10.1080/10867651.2000.10487522

use std::f64::consts::{FRAC_1_PI, PI, TAU};

use nalgebra::Vector3;

use super::{
    Brdf, BrdfSample, above, capped, halfway, param, reflect_about, reflected_pdf, sampled, usable,
};
use crate::error::Result;
use crate::radiometry::hemisphere::sample_cosine;

/// The exponents' upper bound.
const MAX_EXPONENT: f64 = 1e8;

/// The Ashikhmin–Shirley BRDF (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AshikhminShirley {
    rs: f64,
    rd: f64,
    nu: f64,
    nv: f64,
    /// The probability of sampling the specular lobe.
    p_specular: f64,
}

impl AshikhminShirley {
    /// Specular reflectance at normal incidence `rs`, diffuse reflectance
    /// `rd` (both 0–1) and the exponents `nu`, `nv` ∈ [0, 10⁸].
    pub fn new(rs: f64, rd: f64, nu: f64, nv: f64) -> Result<Self> {
        let rs = param("Ashikhmin–Shirley R_s", rs, 0.0, 1.0)?;
        let rd = param("Ashikhmin–Shirley R_d", rd, 0.0, 1.0)?;
        let nu = param("Ashikhmin–Shirley n_u", nu, 0.0, MAX_EXPONENT)?;
        let nv = param("Ashikhmin–Shirley n_v", nv, 0.0, MAX_EXPONENT)?;
        let diffuse = rd * (1.0 - rs);
        // The lobe always reflects something (F → 1 at grazing), so it is
        // always sampled; the diffuse term too whenever it is not zero.
        let p_specular = if diffuse == 0.0 {
            1.0
        } else {
            (rs / (rs + diffuse)).clamp(0.1, 0.9)
        };
        Ok(AshikhminShirley {
            rs,
            rd,
            nu,
            nv,
            p_specular,
        })
    }

    /// n_u cos²φh + n_v sin²φh, with its limit (either) at h = n.
    fn exponent(&self, h: Vector3<f64>) -> f64 {
        let s2 = h.x * h.x + h.y * h.y;
        if s2 == 0.0 {
            return 0.0;
        }
        (self.nu * h.x * h.x + self.nv * h.y * h.y) / s2
    }

    fn norm(&self) -> f64 {
        ((self.nu + 1.0) * (self.nv + 1.0)).sqrt()
    }

    /// The specular term alone.
    pub fn specular(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        let Some(h) = halfway(wo, wi) else {
            return 0.0;
        };
        let kh = wi.dot(&h);
        if kh <= 0.0 || h.z <= 0.0 {
            return 0.0;
        }
        let m = 1.0 - kh;
        let f = self.rs + (1.0 - self.rs) * m * m * m * m * m;
        capped(self.norm() / (8.0 * PI) * h.z.powf(self.exponent(h)) / (kh * wi.z.max(wo.z)) * f)
    }

    /// The diffuse term alone.
    pub fn diffuse(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        let p5 = |c: f64| {
            let m = 1.0 - c / 2.0;
            1.0 - m * m * m * m * m
        };
        28.0 * self.rd / (23.0 * PI) * (1.0 - self.rs) * p5(wi.z) * p5(wo.z)
    }

    fn pdf_specular(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        reflected_pdf(wo, wi, |h| {
            if h.z <= 0.0 {
                0.0
            } else {
                self.norm() / TAU * h.z.powf(self.exponent(h))
            }
        })
    }
}

impl Brdf for AshikhminShirley {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        self.specular(wo, wi) + self.diffuse(wo, wi)
    }

    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        if !usable(wo) {
            return None;
        }
        let wi = if u[0] < self.p_specular {
            let u0 = u[0] / self.p_specular;
            let psi = TAU * u0;
            let phi =
                ((self.nu + 1.0).sqrt() * psi.sin()).atan2((self.nv + 1.0).sqrt() * psi.cos());
            let (sp, cp) = phi.sin_cos();
            let e = self.nu * cp * cp + self.nv * sp * sp;
            let c = (1.0 - u[1]).powf(1.0 / (e + 1.0));
            let s = (1.0 - c * c).max(0.0).sqrt();
            let h = Vector3::new(s * cp, s * sp, c);
            reflect_about(wo, h)
        } else {
            let u0 =
                ((u[0] - self.p_specular) / (1.0 - self.p_specular)).min(1.0 - f64::EPSILON / 2.0);
            sample_cosine([u0, u[1]])
        };
        sampled(self, wo, wi)
    }

    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        if !above(wo, wi) {
            return 0.0;
        }
        self.p_specular * self.pdf_specular(wo, wi) + (1.0 - self.p_specular) * wi.z * FRAC_1_PI
    }

    fn sampler_breaks(&self) -> Vec<f64> {
        if self.p_specular < 1.0 {
            vec![self.p_specular]
        } else {
            Vec::new()
        }
    }
}
