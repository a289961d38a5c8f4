//! Bidirectional reflectance distribution functions: a trait with `eval`,
//! `sample` and `pdf`, the models a renderer or a colour scientist reaches
//! for, the reflection equation, and directional albedo.
//!
//! # Conventions
//! Every direction is a unit vector in the local shading frame: the normal
//! is +z, the first tangent (the `u` of an anisotropic model) +x. Both `wo`
//! (towards the viewer) and `wi` (towards the light) point away from the
//! surface, ω = (sin θ cos φ, sin θ sin φ, cos θ) as in
//! [`crate::radiometry::hemisphere`]. `eval` is f_r(ωo, ωi) in sr⁻¹, without
//! the cosine; a direction at or below the horizon (z ≤ 0), or with a NaN
//! or infinite component, or not of unit length (within [`UNIT_SLACK`]),
//! gives 0, and so does its pdf, and `sample` gives `None` for such a `wo`. Values are per wavelength (or per channel): a model with a
//! spectral Fresnel term is built for one wavelength with
//! [`fresnel::SpectralFresnel::at`].
//!
//! | model | type | energy | reciprocal |
//! |---|---|---|---|
//! | Lambert | [`Lambert`] | albedo = R at every angle | yes |
//! | Phong (1975), as a BRDF k_s cosⁿα / cos θi | [`Phong::original`] | **not conserving**: albedo up to k_s·2π/(n + 1) | **no** |
//! | Phong, energy-normalised (Lafortune & Willems) | [`Phong::normalised`] | ≤ k_s | yes |
//! | Blinn–Phong, normalised | [`BlinnPhong`] | ≤ k_s | yes |
//! | Cook–Torrance: Beckmann or GGX, Smith separable or height-correlated, any [`Fresnel`] | [`Microfacet`] | ≤ 1 (single scattering loses energy at high roughness) | yes |
//! | Ashikhmin–Shirley (2000), anisotropic | [`AshikhminShirley`] | ≤ 1 | yes |
//! | Oren–Nayar (1994), qualitative model | [`OrenNayar`] | ≤ R·(A + B/2): up to 1.5 % above R near grazing for σ ≈ 0.2 | yes |
//!
//! [`Mixture`] adds two BRDFs and samples each in proportion to a weight;
//! [`local`] has the classic ambient + diffuse + specular shading model with
//! distance attenuation.
//!
//! # Integrals
//! [`reflected_radiance`] evaluates L_o(ωo) = ∫ f_r(ωo, ωi) L_i(ωi) cos θi dωi
//! with any [`Integrator`]: Gauss–Legendre product quadrature, stratified or
//! Halton Monte Carlo, cosine-weighted or BRDF-lobe importance sampling, each
//! with its error estimate. [`albedo`] is its value under unit incident
//! radiance (the white-furnace value, ≤ 1 for an energy-conserving BRDF).

pub mod adaptive;
pub mod ashikhmin_shirley;
pub mod diffuse;
pub mod fresnel;
pub mod local;
pub mod microfacet;
pub mod phong;

pub use ashikhmin_shirley::AshikhminShirley;
pub use diffuse::{Lambert, OrenNayar};
pub use fresnel::{Fresnel, SpectralFresnel};
pub use microfacet::{Distribution, Microfacet, Smith};
pub use phong::{BlinnPhong, Phong};

use nalgebra::Vector3;

use crate::error::{Error, Result};
use crate::radiometry::hemisphere::{self, Estimate};

/// A direction drawn by [`Brdf::sample`]: the incident direction, f_r there
/// and the pdf (per steradian) with which it was drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrdfSample {
    /// The incident direction ωi (z > 0).
    pub wi: Vector3<f64>,
    /// f_r(ωo, ωi), sr⁻¹.
    pub value: f64,
    /// The pdf of ωi, sr⁻¹ (> 0).
    pub pdf: f64,
}

impl BrdfSample {
    /// The Monte Carlo weight f_r cos θi / pdf.
    pub fn weight(&self) -> f64 {
        self.value * self.wi.z / self.pdf
    }
}

/// A BRDF in the local shading frame (see the module docs).
pub trait Brdf: Send + Sync {
    /// f_r(ωo, ωi) in sr⁻¹; 0 when either direction is at or below the
    /// horizon.
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64;

    /// Draws ωi for the outgoing `wo` from two uniform numbers in [0, 1),
    /// in proportion (roughly) to f_r cos θi; `None` when the draw leaves
    /// the hemisphere (a lobe around a grazing reflection) or `wo` is below
    /// it. The pdf is [`Brdf::pdf`]'s; the mass of the `None` draws is what
    /// the pdf lacks of 1 over the hemisphere.
    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample>;

    /// The pdf per steradian with which [`Brdf::sample`] draws `wi`.
    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64;

    /// Whether f_r(ωo, ωi) = f_r(ωi, ωo) (Helmholtz reciprocity).
    fn is_reciprocal(&self) -> bool {
        true
    }

    /// The values of `u[0]` in (0, 1) at which [`Brdf::sample`] switches
    /// from one branch to another (a mixture's weights), where the weight
    /// of its draws jumps as a function of u: [`adaptive`] cuts its square
    /// there. Empty (the default) for a sampler continuous in u.
    fn sampler_breaks(&self) -> Vec<f64> {
        Vec::new()
    }
}

impl<B: Brdf + ?Sized> Brdf for &B {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        (**self).eval(wo, wi)
    }
    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        (**self).sample(wo, u)
    }
    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        (**self).pdf(wo, wi)
    }
    fn is_reciprocal(&self) -> bool {
        (**self).is_reciprocal()
    }
    fn sampler_breaks(&self) -> Vec<f64> {
        (**self).sampler_breaks()
    }
}

impl<B: Brdf + ?Sized> Brdf for Box<B> {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        (**self).eval(wo, wi)
    }
    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        (**self).sample(wo, u)
    }
    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        (**self).pdf(wo, wi)
    }
    fn is_reciprocal(&self) -> bool {
        (**self).is_reciprocal()
    }
    fn sampler_breaks(&self) -> Vec<f64> {
        (**self).sampler_breaks()
    }
}

/// The sum of two BRDFs (a diffuse base and a specular lobe, say), sampled
/// by choosing `a` with probability `p_a` and `b` otherwise; the pdf is the
/// mixture's, so the estimator stays unbiased for any `p_a` in (0, 1).
#[derive(Debug, Clone)]
pub struct Mixture<A, B> {
    a: A,
    b: B,
    p_a: f64,
}

impl<A: Brdf, B: Brdf> Mixture<A, B> {
    /// `a` + `b`, sampling `a` with probability `p_a` ∈ (0, 1).
    pub fn new(a: A, b: B, p_a: f64) -> Result<Self> {
        if !(p_a > 0.0 && p_a < 1.0) {
            return Err(Error::invalid(
                "mixture probability",
                format!("{p_a}; expected strictly between 0 and 1"),
            ));
        }
        Ok(Mixture { a, b, p_a })
    }
}

impl<A: Brdf, B: Brdf> Brdf for Mixture<A, B> {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        capped(self.a.eval(wo, wi) + self.b.eval(wo, wi))
    }

    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        let wi = if u[0] < self.p_a {
            self.a.sample(wo, [u[0] / self.p_a, u[1]])?.wi
        } else {
            let u0 = ((u[0] - self.p_a) / (1.0 - self.p_a)).min(1.0 - f64::EPSILON / 2.0);
            self.b.sample(wo, [u0, u[1]])?.wi
        };
        sampled(self, wo, wi)
    }

    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        capped(self.p_a * self.a.pdf(wo, wi) + (1.0 - self.p_a) * self.b.pdf(wo, wi))
    }

    fn is_reciprocal(&self) -> bool {
        self.a.is_reciprocal() && self.b.is_reciprocal()
    }

    fn sampler_breaks(&self) -> Vec<f64> {
        let p = self.p_a;
        let mut v = vec![p];
        v.extend(self.a.sampler_breaks().iter().map(|b| b * p));
        v.extend(self.b.sampler_breaks().iter().map(|b| p + b * (1.0 - p)));
        v
    }
}

/// How [`reflected_radiance`] and [`albedo`] integrate over the hemisphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Adaptive Gauss–Kronrod cubature on the unit square of the BRDF's
    /// sampler, refined until its error estimate is at most `tolerance`
    /// (absolute) or `budget` evaluations are spent ([`adaptive`]);
    /// deterministic, and the only one that meets a stated accuracy for
    /// every lobe width. Not meeting the tolerance within the budget is an
    /// error (whose message gives the best estimate); [`adaptive::albedo`]
    /// returns that estimate instead.
    Adaptive {
        /// Absolute tolerance, at least [`adaptive::MIN_TOLERANCE`].
        tolerance: f64,
        /// Evaluations allowed ([`adaptive::DEFAULT_BUDGET`] by default).
        budget: usize,
    },
    /// Product Gauss–Legendre with `n_theta` × `n_phi` nodes
    /// ([`hemisphere::gauss_legendre_product`]). Deterministic; best for
    /// smooth, broad lobes.
    GaussLegendre {
        /// Nodes in θ.
        n_theta: usize,
        /// Nodes in φ.
        n_phi: usize,
    },
    /// Stratified Monte Carlo on `k` × `k` strata (2k² evaluations).
    Stratified {
        /// Strata per dimension.
        k: usize,
    },
    /// Randomised Halton, 8 shifts of `n` points.
    Halton {
        /// Points per shift.
        n: usize,
    },
    /// Cosine-weighted importance sampling, `n` samples.
    CosineWeighted {
        /// Samples.
        n: usize,
    },
    /// BRDF-lobe importance sampling ([`Brdf::sample`]), `n` samples: the
    /// one to use for narrow lobes.
    BrdfSampling {
        /// Samples.
        n: usize,
    },
}

impl Integrator {
    /// The smallest budget [`Integrator::with_budget`] takes (8 Halton
    /// shifts of 2 points).
    pub const MIN_BUDGET: usize = 16;

    /// The names used by the CLI and the charts.
    pub const NAMES: [&'static str; 5] = [
        "gauss-legendre",
        "stratified",
        "halton",
        "cosine",
        "brdf-sampling",
    ];

    /// The integrator `name` (one of [`Integrator::NAMES`]) with about
    /// `evaluations` evaluations of the integrand (Gauss–Legendre: n × n/2
    /// nodes plus its half rule; stratified: 2k²).
    /// Fewer than [`Integrator::MIN_BUDGET`] evaluations is an error.
    pub fn with_budget(name: &str, evaluations: usize) -> Result<Self> {
        if evaluations < Self::MIN_BUDGET {
            return Err(Error::invalid(
                "integrator budget",
                format!("{evaluations} evaluations; at least {}", Self::MIN_BUDGET),
            ));
        }
        let e = evaluations;
        Ok(match name {
            "gauss-legendre" => {
                // n² / 2 + n² / 8 ≈ e.
                let n = ((e as f64 / 0.625).sqrt().round() as usize).max(4);
                Integrator::GaussLegendre {
                    n_theta: n / 2,
                    n_phi: n,
                }
            }
            "stratified" => Integrator::Stratified {
                k: ((e as f64 / 2.0).sqrt().round() as usize).max(2),
            },
            "halton" => Integrator::Halton { n: e / 8 },
            "cosine" => Integrator::CosineWeighted { n: e },
            "brdf-sampling" => Integrator::BrdfSampling { n: e },
            _ => {
                return Err(Error::invalid(
                    "integrator",
                    format!("`{name}`; expected one of {}", Self::NAMES.join(", ")),
                ));
            }
        })
    }
}

/// The reflected radiance L_o(ωo) = ∫ f_r(ωo, ωi) L_i(ωi) cos θi dωi for an
/// incident radiance field `incident` (a function of ωi), by `integrator`;
/// `seed` fixes the Monte Carlo streams. An error when `wo` is not a unit
/// vector above the horizon or the integrator's sizes are out of range.
pub fn reflected_radiance(
    brdf: &(impl Brdf + ?Sized),
    wo: Vector3<f64>,
    incident: impl Fn(Vector3<f64>) -> f64,
    integrator: Integrator,
    seed: u64,
) -> Result<Estimate> {
    check_direction("outgoing direction", wo)?;
    let f = |wi: Vector3<f64>| brdf.eval(wo, wi) * incident(wi) * wi.z;
    let e = match integrator {
        Integrator::Adaptive { tolerance, budget } => {
            let a = adaptive::reflected_radiance(brdf, wo, &incident, tolerance, budget)?;
            if !a.converged {
                return Err(Error::unsuitable(
                    "adaptive integrator",
                    format!(
                        "its error estimate {} is above the tolerance {tolerance} after {} \
                         evaluations (best estimate {}); raise the tolerance or the budget",
                        a.estimate.error, a.estimate.evaluations, a.estimate.value
                    ),
                ));
            }
            a.estimate
        }
        Integrator::GaussLegendre { n_theta, n_phi } => {
            hemisphere::gauss_legendre_product(f, n_theta, n_phi)?
        }
        Integrator::Stratified { k } => hemisphere::stratified(f, k, seed)?,
        Integrator::Halton { n } => hemisphere::halton(f, n, seed)?,
        Integrator::CosineWeighted { n } => hemisphere::cosine_weighted(f, n, seed)?,
        Integrator::BrdfSampling { n } => hemisphere::importance_sampled(
            f,
            |u| brdf.sample(wo, u).map(|s| (s.wi, s.pdf)),
            n,
            seed,
        )?,
    };
    if !(e.value.is_finite() && e.error.is_finite()) {
        return Err(Error::unsuitable(
            "hemisphere integral",
            format!(
                "{} ± {} is not finite (the BRDF or the incident radiance overflows)",
                e.value, e.error
            ),
        ));
    }
    Ok(e)
}

/// The directional albedo ∫ f_r(ωo, ωi) cos θi dωi: the radiance reflected
/// towards `wo` under unit incident radiance from every direction (the
/// white-furnace value); for a reciprocal BRDF it is also the fraction of
/// the light arriving from `wo` that is reflected.
pub fn albedo(
    brdf: &(impl Brdf + ?Sized),
    wo: Vector3<f64>,
    integrator: Integrator,
    seed: u64,
) -> Result<Estimate> {
    reflected_radiance(brdf, wo, |_| 1.0, integrator, seed)
}

pub(crate) fn check_direction(what: &'static str, w: Vector3<f64>) -> Result<()> {
    let n = w.norm();
    if !n.is_finite() || (n - 1.0).abs() > 1e-9 || w.z <= 0.0 {
        return Err(Error::invalid(
            what,
            format!(
                "({}, {}, {}); expected a unit vector above the horizon (z > 0)",
                w.x, w.y, w.z
            ),
        ));
    }
    Ok(())
}

/// The mirror direction of `w` about the normal (+z).
pub fn reflect(w: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-w.x, -w.y, w.z)
}

/// The mirror direction of `w` about the unit vector `h`.
pub fn reflect_about(w: Vector3<f64>, h: Vector3<f64>) -> Vector3<f64> {
    2.0 * w.dot(&h) * h - w
}

/// Two unit vectors completing `n` (unit) to a right-handed orthonormal
/// basis, without a branch on a threshold (Duff et al. 2017,
/// doi:10.1145/3057306.3057310).
pub fn orthonormal_basis(n: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let sign = 1.0f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        Vector3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        Vector3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// The unit halfway vector (ωo + ωi)/|ωo + ωi|, or `None` when the sum is 0
/// (opposite directions). The sum is scaled by its largest component first,
/// so two grazing directions of opposite azimuth (sum (0, 0, 2·10⁻²⁰⁰), whose
/// squared norm underflows) still give +z.
pub fn halfway(wo: Vector3<f64>, wi: Vector3<f64>) -> Option<Vector3<f64>> {
    let s = wo + wi;
    let m = s.amax();
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    Some((s / m).normalize())
}

/// `v`, or the largest finite f64 when a model's value diverges there (see
/// the model's docs); NaN is left alone so that a bug stays visible.
pub(crate) fn capped(v: f64) -> f64 {
    v.min(f64::MAX)
}

/// The sample of `wi` that `brdf` drew for `wo`: its value and the pdf
/// [`Brdf::pdf`] gives there (so a draw and the pdf can never disagree), or
/// `None` when `wi` is at or below the horizon or not finite (a NaN `u`),
/// or its pdf is 0.
pub(crate) fn sampled<B: Brdf + ?Sized>(
    brdf: &B,
    wo: Vector3<f64>,
    wi: Vector3<f64>,
) -> Option<BrdfSample> {
    if !usable(wi) {
        return None;
    }
    let pdf = brdf.pdf(wo, wi);
    (pdf > 0.0 && pdf.is_finite()).then(|| BrdfSample {
        wi,
        value: brdf.eval(wo, wi),
        pdf,
    })
}

/// The pdf per steradian of `wi` for a sampler that draws the halfway
/// vector h with pdf `pdf_h` (per steradian of h) and reflects `wo` about
/// it: pdf_h(h) / (4 ωo·h), the Jacobian of reflection (Walter et al. 2007,
/// eq. 14); 0 below the horizon or when ωo·h ≤ 0, and kept finite where
/// 1/(4 ωo·h) diverges as ωo grazes.
pub(crate) fn reflected_pdf(
    wo: Vector3<f64>,
    wi: Vector3<f64>,
    pdf_h: impl Fn(Vector3<f64>) -> f64,
) -> f64 {
    if !above(wo, wi) {
        return 0.0;
    }
    let Some(h) = halfway(wo, wi) else {
        return 0.0;
    };
    let cos_oh = wo.dot(&h);
    if cos_oh <= 0.0 {
        return 0.0;
    }
    capped(pdf_h(h) / (4.0 * cos_oh))
}

/// Whether both directions are strictly above the horizon and finite.
pub(crate) fn above(wo: Vector3<f64>, wi: Vector3<f64>) -> bool {
    usable(wo) && usable(wi)
}

/// How far |ω|² may be from 1 for ω to count as a direction (rounding in a
/// renderer's normalisation is 10⁻¹⁵; 10⁻⁶ leaves room for f32 inputs).
pub const UNIT_SLACK: f64 = 1e-6;

/// Whether `w` is a direction strictly above the horizon: finite, of unit
/// length within [`UNIT_SLACK`] and with z > 0. Anything else (NaN or
/// infinite components, (0, 0, 2)) is treated as below the horizon: eval
/// and pdf 0, no sample.
pub(crate) fn usable(w: Vector3<f64>) -> bool {
    w.z > 0.0 && w.iter().all(|c| c.is_finite()) && (w.norm_squared() - 1.0).abs() <= UNIT_SLACK
}

/// The checked parameter `v` ∈ [lo, hi] (finite).
pub(crate) fn param(what: &'static str, v: f64, lo: f64, hi: f64) -> Result<f64> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(Error::invalid(
            what,
            format!("{v}; expected a number from {lo} to {hi}"),
        ))
    }
}

#[cfg(test)]
pub(crate) mod tests;
