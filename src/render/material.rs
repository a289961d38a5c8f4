//! The renderer's materials: Mitsuba 3's BSDFs, evaluated spectrally at a
//! path's hero wavelengths.
//!
//! Directions are in the local shading frame (normal +z, first tangent
//! +x), unit, pointing away from the surface: `wo` towards the previous
//! vertex (the camera side), `wi` the sampled or light direction. Values
//! are f(ωo, ωi)·|cos θi|, per wavelength; transport is radiance (camera
//! paths), so a refraction's weight carries Mitsuba's (η_i/η_t)² factor.
//! Mitsuba's names are swapped: its `si.wi` is our `wo` and its `wo` our
//! `wi`.
//!
//! | scene model | Mitsuba 3 source | here |
//! |---|---|---|
//! | `diffuse` | `src/bsdfs/diffuse.cpp` | one-sided Lambert R/π; cosine sampling |
//! | `conductor` | `src/bsdfs/conductor.cpp` | mirror × complex Fresnel F(η(λ) + ik(λ)) × `specular_reflectance` |
//! | `roughconductor` | `src/bsdfs/roughconductor.cpp` | F D G₁G₁ / (4 cos θo), Beckmann or GGX, α_u, α_v; visible-normal or D cos θh sampling |
//! | `dielectric` | `src/bsdfs/dielectric.cpp` | reflect with probability F, refract otherwise; two-sided |
//! | `plastic` | `src/bsdfs/plastic.cpp` | Fresnel mirror over a diffuse base with internal scattering |
//! | `roughplastic` | `src/bsdfs/roughplastic.cpp` | a rough dielectric coat over the same base, the coat's transmittance tabulated |
//! | `twosided` | `src/bsdfs/twosided.cpp` | the nested model, mirrored to the back |
//!
//! The formulas, all Mitsuba 3.9.1's (`include/mitsuba/render/fresnel.h`,
//! `microfacet.h`, the plugins above):
//! - Conductor Fresnel: the exact unpolarised reflectance of a complex
//!   index, in Moeller's real form (`fresnel_conductor`); η = 0, k = 1 gives
//!   1 at every angle (Mitsuba's `none`).
//! - Dielectric Fresnel of the relative index η = int_ior / ext_ior, with
//!   1/η from the inside and 1 under total internal reflection (`fresnel`).
//! - Microfacets: D and Smith's separable G = G₁(ωo) G₁(ωi) of
//!   [`crate::brdf::Microfacet`] (Walter et al. 2007), G₁ = 0 when
//!   (ω·h) cos θ ≤ 0 as Mitsuba's `smith_g1`; α is raised to 10⁻⁴ as in
//!   Mitsuba. `sample_visible` draws the visible normals (Heitz & d'Eon
//!   2014: Heitz 2018 for GGX, Jakob 2014 for Beckmann), with pdf
//!   D G₁(ωo) / (4 cos θo); otherwise D cos θh, pdf D cos θh / (4 ωi·h).
//! - Plastic (Mitsuba after Weidlich & Wilkie 2007's layered reasoning):
//!   the coat reflects F(cos θo) as a mirror; the base's albedo R becomes
//!   R' = R / (1 − F_dr,int) (or R / (1 − R F_dr,int) with `nonlinear`), and
//!   the diffuse lobe is R' (1/η²) (1 − F(cos θo)) (1 − F(cos θi)) cos θi/π.
//!   F_dr is Mitsuba's `fresnel_diffuse_reflectance` fit (Egan & Hilgeman
//!   1973 below η = 1, d'Eon & Irving 2011 above), F_dr,int = F_dr(1/η).
//!   The specular lobe is chosen with probability ∝ F(cos θo) w against
//!   (1 − F(cos θo))(1 − w), w = s̄ / (d̄ + s̄) from the mean specular (s̄)
//!   and diffuse (d̄) reflectances.
//! - Rough plastic: the coat is a Beckmann/GGX dielectric microfacet
//!   reflector, F D G / (4 cos θo), over the base R' (1/η²) T(cos θo)
//!   T(cos θi) cos θi/π, R' with F_dr,int replaced by Mitsuba's
//!   `m_internal_reflectance` = 2 · mean over μ of μ R_int(μ). T(μ) (the
//!   coat's transmittance, `eval_transmittance`) and R_int(μ) (its
//!   reflectance from inside, index 1/η, `eval_reflectance`) are computed at
//!   load exactly as Mitsuba computes its table: at 64 cosines μ = i/63
//!   (the first raised to 10⁻⁶), as the expectation over visible normals of
//!   (1 − F) G₁(ωt) (resp. F G₁(ωr)), by a Gauss–Legendre product rule on
//!   the sampler's unit square (32² nodes for η > 1, 128² otherwise); T is
//!   looked up by linear interpolation in μ. Lobe choice uses 1 − T(cos θo)
//!   in place of F.
//! - Dielectric: reflection with probability F(λ₀), weight
//!   `specular_reflectance`; refraction otherwise, weight
//!   `specular_transmittance` (η_i/η_t)² (radiance mode), `eta` = η_t/η_i.
//!
//! Spectra: reflectances by [`Spectra::reflectance`], η and k by
//! [`Spectra::unbounded`]. A dispersive dielectric (an `Ior::Dispersive`
//! side) chooses its lobe and its refracted direction with the hero
//! wavelength `lambdas[0]` and sets `terminate_secondary` (Wilkie et al.
//! 2014; pbrt-v4 terminates the same way at every dispersive interface):
//! only `weight[0]` is then meaningful, and the others are 0.
//!
//! Named conductors are Mitsuba's measured data (see
//! [`super::conductors`]), read as Mitsuba reads them: linear between
//! samples and 0 outside the data (so η = k = 0, F = 1, where a preset's
//! data end inside 360–830 nm).
//!
//! # Where this differs from Mitsuba 3
//! - Beckmann's G₁ is exact here (erfc); Mitsuba uses a rational fit with
//!   "< 0.35 %" relative error (`smith_g1`). Our sampling weights thereby
//!   equal eval/pdf exactly; Mitsuba's visible-normal sampler draws the
//!   exact distribution while its pdf uses the fit.
//! - Beckmann visible normals: the same inversion of the same CDF, solved
//!   to convergence instead of Mitsuba's three Newton steps from a clamped
//!   sample (u ∈ [10⁻⁶, 1 − 10⁻⁶]).
//! - The mean reflectances d̄, s̄ of the lobe-selection weight are means over
//!   360–830 nm at 1 nm; they steer sampling only, never the expectation.
//! - f64 throughout (Mitsuba's scalar variants are f32).
//! - `plastic`, `roughplastic` take scalar indices only, as Mitsuba's
//!   (`lookup_ior`); a dispersive index there is an error. `dielectric`
//!   also accepts dispersive indices, which Mitsuba's `dielectric` does not.
//!
//! # References
//! - W. Jakob et al. (2022), *Mitsuba 3 renderer*, version 3.9.1,
//!   <https://mitsuba-renderer.org>: the plugins and headers named above.
//! - B. Walter, S. R. Marschner, H. Li, K. E. Torrance (2007), Microfacet
//!   models for refraction through rough surfaces, *EGSR*,
//!   doi:10.2312/EGWR/EGSR07/195-206.
//! - E. Heitz, E. d'Eon (2014), Importance sampling microfacet-based BSDFs
//!   using the distribution of visible normals, *CGF* 33(4),
//!   doi:10.1111/cgf.12417.
//! - A. Weidlich, A. Wilkie (2007), Arbitrarily layered micro-facet
//!   surfaces, *GRAPHITE*, doi:10.1145/1321261.1321292.
//! - W. P. Egan, T. W. Hilgeman (1979), *Optical Properties of
//!   Inhomogeneous Materials*, Academic Press; E. d'Eon, G. Irving (2011),
//!   A quantized-diffusion model for rendering translucent materials,
//!   *ACM TOG* 30(4), doi:10.1145/2010324.1964951 (the F_dr fits).
//! - A. Wilkie, S. Nawaz, M. Droske, A. Weidlich, J. Hanika (2014), Hero
//!   wavelength spectral sampling, *CGF* 33(4), doi:10.1111/cgf.12419.

use std::f64::consts::FRAC_1_PI;

use nalgebra::Vector3;

use super::conductors::named_conductor;
use super::scene::{
    Bsdf, ConductorIor, Ior, MITSUBA_CONDUCTORS, MicrofacetDistribution, Roughness,
};
use super::spectra::{RANGE, RenderSpectrum, Spectra};
use crate::brdf::{Distribution, Fresnel, Microfacet, Smith};
use crate::error::{Error, Result};
use crate::quadrature::gauss_legendre;
use crate::radiometry::hemisphere::sample_cosine;
use crate::spectrum::dense::DenselySampled;
use crate::spectrum::io::parse_spd;
use crate::spectrum::{Extrapolator, Interpolator, SpectralShape};

/// Cosines at which rough plastic tabulates its coat's transmittance
/// (Mitsuba's `MI_ROUGH_TRANSMITTANCE_RES`).
const TRANSMITTANCE_RES: usize = 64;

/// A surface's BSDF, ready to evaluate (see the module docs).
#[derive(Debug, Clone)]
pub(crate) struct Material {
    model: Model,
    /// Mirrored to the back (Mitsuba's `twosided`).
    two_sided: bool,
}

/// A direction drawn by [`Material::sample`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MaterialSample<const N: usize> {
    pub wi: Vector3<f64>,
    /// f·|cos θi| / pdf per wavelength (for a delta lobe: the lobe's weight
    /// over its selection probability).
    pub weight: [f64; N],
    /// The pdf of wi (for delta lobes: the probability of choosing that
    /// lobe; only used with `delta`).
    pub pdf: f64,
    pub delta: bool,
    /// The relative index crossed (η_t/η_i for a refraction, else 1).
    pub eta: f64,
    /// The direction was chosen with the hero wavelength's dispersive index:
    /// terminate the secondary wavelengths; only `weight[0]` matters.
    pub terminate_secondary: bool,
}

/// A material's spectra at a path's wavelengths ([`Material::at`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct AtWavelengths<const N: usize> {
    /// Diffuse: R, –, –. Conductors: `specular_reflectance`, η, k.
    /// Dielectric: `specular_reflectance`, `specular_transmittance`, and
    /// the relative index at the hero wavelength in `values[2][0]`.
    /// Plastics: the base's R' and `specular_reflectance`.
    values: [[f64; N]; 3],
}

#[derive(Debug, Clone)]
enum Model {
    Diffuse {
        reflectance: RenderSpectrum,
    },
    Conductor {
        ior: ComplexIor,
        specular: RenderSpectrum,
    },
    RoughConductor {
        ior: ComplexIor,
        specular: RenderSpectrum,
        facets: Facets,
    },
    Dielectric {
        eta: Eta,
        reflectance: RenderSpectrum,
        transmittance: RenderSpectrum,
    },
    Plastic(Box<Coat>),
    RoughPlastic(Box<Coat>),
}

/// η(λ) + i k(λ).
#[derive(Debug, Clone)]
struct ComplexIor {
    eta: RenderSpectrum,
    k: RenderSpectrum,
}

/// The relative index int_ior / ext_ior.
#[derive(Debug, Clone)]
enum Eta {
    Constant(f64),
    Dispersive {
        int: RenderSpectrum,
        ext: RenderSpectrum,
    },
}

impl Eta {
    fn at(&self, lambda: f64) -> f64 {
        match self {
            Eta::Constant(e) => *e,
            Eta::Dispersive { int, ext } => int.eval(lambda) / ext.eval(lambda),
        }
    }
}

/// A microfacet distribution with Mitsuba's sampling choice.
#[derive(Debug, Clone, Copy)]
struct Facets {
    m: Microfacet,
    visible: bool,
}

impl Facets {
    fn new(
        distribution: MicrofacetDistribution,
        ax: f64,
        ay: f64,
        visible: bool,
        what: &str,
    ) -> Result<Self> {
        for (name, a) in [("alpha_u", ax), ("alpha_v", ay)] {
            if !(a.is_finite() && a >= 0.0) {
                return Err(Error::invalid(
                    "scene",
                    format!("{what}: roughness {name} = {a}; expected a number ≥ 0"),
                ));
            }
        }
        let d = match distribution {
            MicrofacetDistribution::Beckmann => Distribution::Beckmann,
            MicrofacetDistribution::Ggx => Distribution::Ggx,
        };
        let m = Microfacet::new(d, ax, ay, Smith::Separable, Fresnel::None)
            .map_err(|e| Error::invalid("scene", format!("{what}: {e}")))?;
        Ok(Facets { m, visible })
    }

    /// Mitsuba's `smith_g1(v, m)`: 0 when v sees the back of the facet.
    fn g1(&self, v: &Vector3<f64>, h: &Vector3<f64>) -> f64 {
        if v.dot(h) * v.z <= 0.0 {
            return 0.0;
        }
        self.m.g1(Vector3::new(v.x, v.y, v.z.abs()))
    }

    fn sample(&self, wo: &Vector3<f64>, u: [f64; 2]) -> Vector3<f64> {
        if self.visible {
            self.m.sample_visible_normal(*wo, u)
        } else {
            self.m.sample_normal(u)
        }
    }

    /// The pdf of the reflected direction wi drawn through h (both above).
    fn reflection_pdf(&self, wo: &Vector3<f64>, wi: &Vector3<f64>, h: &Vector3<f64>) -> f64 {
        if self.visible {
            self.m.d(*h) * self.g1(wo, h) / (4.0 * wo.z)
        } else {
            let c = wi.dot(h);
            if c <= 0.0 {
                return 0.0;
            }
            self.m.d(*h) * h.z / (4.0 * c)
        }
    }
}

/// Plastic and rough plastic: a dielectric coat over a diffuse base.
#[derive(Debug, Clone)]
struct Coat {
    diffuse: RenderSpectrum,
    specular: RenderSpectrum,
    eta: f64,
    inv_eta2: f64,
    /// F_dr,int (plastic) or Mitsuba's internal reflectance (rough plastic).
    internal: f64,
    specular_weight: f64,
    nonlinear: bool,
    /// Rough plastic only: the facets and T(μ) at μ = i/63.
    facets: Option<Facets>,
    transmittance: [f64; TRANSMITTANCE_RES],
}

impl Coat {
    /// R' at each wavelength.
    fn base<const N: usize>(&self, lambdas: &[f64; N]) -> [f64; N] {
        self.diffuse.eval_all(lambdas).map(|r| {
            let denominator = 1.0
                - if self.nonlinear {
                    r * self.internal
                } else {
                    self.internal
                };
            r / denominator
        })
    }

    /// Mitsuba's `lerp_gather` of T at cos θ.
    fn t(&self, cos_theta: f64) -> f64 {
        let x = cos_theta.clamp(0.0, 1.0) * (TRANSMITTANCE_RES - 1) as f64;
        let i = (x as usize).min(TRANSMITTANCE_RES - 2);
        let f = x - i as f64;
        self.transmittance[i] * (1.0 - f) + self.transmittance[i + 1] * f
    }

    /// The probability of choosing the specular lobe seen from `wo`.
    fn p_specular(&self, wo: &Vector3<f64>) -> f64 {
        let reflect = match self.facets {
            None => fresnel(wo.z, self.eta).0,
            Some(_) => 1.0 - self.t(wo.z),
        };
        let s = reflect * self.specular_weight;
        let d = (1.0 - reflect) * (1.0 - self.specular_weight);
        if s + d > 0.0 { s / (s + d) } else { 0.0 }
    }
}

fn invalid(what: &str, message: String) -> Error {
    Error::invalid("scene", format!("{what}: {message}"))
}

/// The mean of `s` over 360–830 nm at 1 nm (of its channels for RGB).
fn mean(s: &RenderSpectrum) -> f64 {
    if let RenderSpectrum::Rgb(c) = s {
        return (c[0] + c[1] + c[2]) / 3.0;
    }
    let n = (RANGE.1 - RANGE.0) as usize + 1;
    (0..n).map(|i| s.eval(RANGE.0 + i as f64)).sum::<f64>() / n as f64
}

fn complex_ior(ior: &ConductorIor, spectra: &Spectra, what: &str) -> Result<ComplexIor> {
    match ior {
        ConductorIor::Named(name) if name == "none" => Ok(ComplexIor {
            eta: RenderSpectrum::Constant(0.0),
            k: RenderSpectrum::Constant(1.0),
        }),
        ConductorIor::Named(name) => {
            let Some((eta, k)) = named_conductor(name) else {
                return Err(invalid(
                    what,
                    format!(
                        "unknown conductor material `{name}`; it must be `none` or one of {}",
                        MITSUBA_CONDUCTORS.join(", ")
                    ),
                ));
            };
            let table = |text: &str, part: &str| -> Result<RenderSpectrum> {
                // Mitsuba's irregular spectrum: linear, 0 outside the data.
                let s = parse_spd(text, &format!("data/ior/{name}.{part}.spd"))?
                    .with_interpolator(Interpolator::Linear)
                    .with_extrapolator(Extrapolator::Fill {
                        left: 0.0,
                        right: 0.0,
                    });
                Ok(RenderSpectrum::Table {
                    table: DenselySampled::new(&s, SpectralShape::new(RANGE.0, RANGE.1, 1.0)?)?,
                    scale: 1.0,
                })
            };
            Ok(ComplexIor {
                eta: spectra.unbounded_for_transport(table(eta, "eta")?),
                k: spectra.unbounded_for_transport(table(k, "k")?),
            })
        }
        ConductorIor::Explicit { eta, k } => {
            let c = ComplexIor {
                eta: spectra.unbounded(eta, &format!("{what}: eta"))?,
                k: spectra.unbounded(k, &format!("{what}: k"))?,
            };
            for (name, s) in [("eta", &c.eta), ("k", &c.k)] {
                check_nonnegative(s, &format!("conductor {name}"), what)?;
            }
            Ok(c)
        }
    }
}

/// Errors when `s` is negative or not finite somewhere in 360–830 nm.
fn check_nonnegative(s: &RenderSpectrum, name: &str, what: &str) -> Result<()> {
    let n = (RANGE.1 - RANGE.0) as usize + 1;
    for i in 0..n {
        let l = RANGE.0 + i as f64;
        let v = s.eval(l);
        if !(v.is_finite() && v >= 0.0) {
            return Err(invalid(
                what,
                format!("{name} is {v} at {l} nm; expected a finite number ≥ 0"),
            ));
        }
    }
    Ok(())
}

/// A scalar index (plastic), with the name of the parameter for errors.
fn scalar_ior(ior: &Ior, name: &str, model: &str, what: &str) -> Result<f64> {
    match ior {
        Ior::Constant(v) if v.is_finite() && *v > 0.0 => Ok(*v),
        Ior::Constant(v) => Err(invalid(
            what,
            format!("{name} = {v}; expected a number > 0"),
        )),
        Ior::Dispersive(_) => Err(invalid(
            what,
            format!(
                "{model} takes a scalar {name}, as Mitsuba's; a dispersive index is supported \
                 by the dielectric only"
            ),
        )),
    }
}

/// A dielectric's index as a spectrum (in an RGB render too: the caller
/// reduces it to one number there).
fn spectral_ior(ior: &Ior, name: &str, spectra: &Spectra, what: &str) -> Result<RenderSpectrum> {
    let s = match ior {
        Ior::Constant(v) => RenderSpectrum::Constant(*v),
        Ior::Dispersive(v) => spectra.unbounded_spectral(v, &format!("{what}: {name}"))?,
    };
    let n = (RANGE.1 - RANGE.0) as usize + 1;
    for i in 0..n {
        let l = RANGE.0 + i as f64;
        let v = s.eval(l);
        if !(v.is_finite() && v > 0.0) {
            return Err(invalid(
                what,
                format!("{name} is {v} at {l} nm; expected a number > 0"),
            ));
        }
    }
    Ok(s)
}

/// Mitsuba's `fresnel(cos θi, η)`: (R, cos θt, η_it, η_ti), from either
/// side (cos θi < 0 is inside, where the index is 1/η).
fn fresnel(cos_theta_i: f64, eta: f64) -> (f64, f64, f64, f64) {
    let (eta_it, eta_ti) = if cos_theta_i >= 0.0 {
        (eta, 1.0 / eta)
    } else {
        (1.0 / eta, eta)
    };
    let cos_t2 = 1.0 - (1.0 - cos_theta_i * cos_theta_i) * eta_ti * eta_ti;
    let ci = cos_theta_i.abs();
    let ct = cos_t2.max(0.0).sqrt();
    let r = if eta == 1.0 {
        0.0
    } else if ci == 0.0 || cos_t2 <= 0.0 {
        1.0
    } else {
        let a_s = (ci - eta_it * ct) / (ci + eta_it * ct);
        let a_p = (ct - eta_it * ci) / (ct + eta_it * ci);
        0.5 * (a_s * a_s + a_p * a_p)
    };
    let cos_t = if cos_theta_i >= 0.0 { -ct } else { ct };
    (r, cos_t, eta_it, eta_ti)
}

/// Mitsuba's `fresnel_conductor`: the unpolarised reflectance of the
/// complex index η + ik at cos θi ∈ [0, 1] (after Moeller, *Optics*, 1988).
fn fresnel_conductor(cos_theta_i: f64, eta: f64, k: f64) -> f64 {
    let c2 = cos_theta_i * cos_theta_i;
    let s2 = 1.0 - c2;
    let s4 = s2 * s2;
    let t1 = eta * eta - k * k - s2;
    let a2pb2 = (t1 * t1 + 4.0 * k * k * eta * eta).max(0.0).sqrt();
    let a = (0.5 * (a2pb2 + t1)).max(0.0).sqrt();
    let term1 = a2pb2 + c2;
    let term2 = 2.0 * cos_theta_i * a;
    let rs = (term1 - term2) / (term1 + term2);
    let term3 = a2pb2 * c2 + s4;
    let term4 = term2 * s2;
    let rp = rs * (term3 - term4) / (term3 + term4);
    0.5 * (rs + rp)
}

/// Mitsuba's `fresnel_diffuse_reflectance(η)`: Egan & Hilgeman's fit below
/// η = 1, d'Eon & Irving's above.
fn fresnel_diffuse_reflectance(eta: f64) -> f64 {
    if eta < 1.0 {
        0.0636 / eta + eta * (eta * -1.4399 + 0.7099) + 0.6681
    } else {
        let x = 1.0 / eta;
        [0.919_317, -3.4793, 6.753_35, -7.809_89, 4.985_54, -1.368_81]
            .iter()
            .rev()
            .fold(0.0, |p, c| c + p * x)
    }
}

fn reflect_about(w: &Vector3<f64>, h: &Vector3<f64>) -> Vector3<f64> {
    2.0 * w.dot(h) * h - w
}

/// Mitsuba's `eval_transmittance` (`reflect` false) or `eval_reflectance`
/// (true) of a dielectric microfacet coat of index `eta` seen at cos θ =
/// `mu`: E over visible normals of (1 − F) G₁(ωt) or F G₁(ωr), by the
/// Gauss–Legendre product rule on the sampler's square.
fn coat_albedo(facets: &Facets, mu: f64, eta: f64, reflect: bool, rule: &[(f64, f64)]) -> f64 {
    let wi = Vector3::new((1.0 - mu * mu).max(0.0).sqrt(), 0.0, mu);
    let mut sum = 0.0;
    for &(x0, w0) in rule {
        for &(x1, w1) in rule {
            let h = facets
                .m
                .sample_visible_normal(wi, [0.5 * x0 + 0.5, 0.5 * x1 + 0.5]);
            let (f, cos_t, _, eta_ti) = fresnel(wi.dot(&h), eta);
            let value = if reflect {
                let wr = reflect_about(&wi, &h);
                if wr.z <= 0.0 {
                    0.0
                } else {
                    facets.g1(&wr, &h) * f
                }
            } else {
                let wt = h * (wi.dot(&h) * eta_ti + cos_t) - wi * eta_ti;
                if wt.z * wi.z >= 0.0 {
                    0.0
                } else {
                    facets.g1(&wt, &h) * (1.0 - f)
                }
            };
            if value.is_finite() {
                sum += value * w0 * w1 * 0.25;
            }
        }
    }
    sum
}

impl Material {
    /// Builds from the scene description; `what` names the shape for errors.
    pub(crate) fn new(bsdf: &Bsdf, spectra: &Spectra, what: &str) -> Result<Material> {
        let model = match bsdf {
            Bsdf::TwoSided(inner) => {
                let m = Material::new(inner, spectra, what)?;
                if let Model::Dielectric { .. } = m.model {
                    return Err(invalid(
                        what,
                        "twosided cannot hold a dielectric: it nests only models without \
                         transmission, as Mitsuba's"
                            .into(),
                    ));
                }
                return Ok(Material {
                    two_sided: true,
                    ..m
                });
            }
            Bsdf::Diffuse { reflectance } => Model::Diffuse {
                reflectance: spectra.reflectance(reflectance, what)?,
            },
            Bsdf::Conductor {
                ior,
                specular_reflectance,
            } => Model::Conductor {
                ior: complex_ior(ior, spectra, what)?,
                specular: spectra.reflectance(specular_reflectance, what)?,
            },
            Bsdf::RoughConductor {
                distribution,
                alpha,
                ior,
                specular_reflectance,
                sample_visible,
            } => {
                let (ax, ay) = match *alpha {
                    Roughness::Isotropic(a) => (a, a),
                    Roughness::Anisotropic { alpha_u, alpha_v } => (alpha_u, alpha_v),
                };
                Model::RoughConductor {
                    ior: complex_ior(ior, spectra, what)?,
                    specular: spectra.reflectance(specular_reflectance, what)?,
                    facets: Facets::new(*distribution, ax, ay, *sample_visible, what)?,
                }
            }
            Bsdf::Dielectric {
                int_ior,
                ext_ior,
                specular_reflectance,
                specular_transmittance,
            } => {
                let eta = match (int_ior, ext_ior) {
                    (Ior::Constant(_), Ior::Constant(_)) => Eta::Constant(
                        scalar_ior(int_ior, "int_ior", "dielectric", what)?
                            / scalar_ior(ext_ior, "ext_ior", "dielectric", what)?,
                    ),
                    _ => {
                        let int = spectral_ior(int_ior, "int_ior", spectra, what)?;
                        let ext = spectral_ior(ext_ior, "ext_ior", spectra, what)?;
                        if spectra.is_rgb() {
                            // Three channels cannot disperse: one index.
                            Eta::Constant(spectra.luminous_mean(&int) / spectra.luminous_mean(&ext))
                        } else {
                            Eta::Dispersive { int, ext }
                        }
                    }
                };
                Model::Dielectric {
                    eta,
                    reflectance: spectra.reflectance(specular_reflectance, what)?,
                    transmittance: spectra.reflectance(specular_transmittance, what)?,
                }
            }
            Bsdf::Plastic {
                diffuse_reflectance,
                specular_reflectance,
                int_ior,
                ext_ior,
                nonlinear,
            } => {
                let eta = scalar_ior(int_ior, "int_ior", "plastic", what)?
                    / scalar_ior(ext_ior, "ext_ior", "plastic", what)?;
                let mut coat = coat(
                    spectra,
                    what,
                    diffuse_reflectance,
                    specular_reflectance,
                    eta,
                    *nonlinear,
                )?;
                coat.internal = fresnel_diffuse_reflectance(1.0 / eta);
                Model::Plastic(Box::new(coat))
            }
            Bsdf::RoughPlastic {
                distribution,
                alpha,
                diffuse_reflectance,
                specular_reflectance,
                int_ior,
                ext_ior,
                nonlinear,
                sample_visible,
            } => {
                let (int, ext) = (
                    scalar_ior(int_ior, "int_ior", "roughplastic", what)?,
                    scalar_ior(ext_ior, "ext_ior", "roughplastic", what)?,
                );
                if int == ext {
                    return Err(invalid(
                        what,
                        format!(
                            "roughplastic int_ior and ext_ior are both {int}; they must \
                             differ (as in Mitsuba)"
                        ),
                    ));
                }
                let eta = int / ext;
                let facets = Facets::new(*distribution, *alpha, *alpha, *sample_visible, what)?;
                let mut coat = coat(
                    spectra,
                    what,
                    diffuse_reflectance,
                    specular_reflectance,
                    eta,
                    *nonlinear,
                )?;
                // Mitsuba's tables use visible-normal sampling whatever the
                // BSDF samples.
                let table = Facets {
                    visible: true,
                    ..facets
                };
                let outer = gauss_legendre(if eta > 1.0 { 32 } else { 128 });
                let inner = gauss_legendre(if 1.0 / eta > 1.0 { 32 } else { 128 });
                let mut internal = 0.0;
                for i in 0..TRANSMITTANCE_RES {
                    let mu = (i as f64 / (TRANSMITTANCE_RES - 1) as f64).max(1e-6);
                    coat.transmittance[i] = coat_albedo(&table, mu, eta, false, &outer);
                    internal += coat_albedo(&table, mu, 1.0 / eta, true, &inner) * mu;
                }
                coat.internal = 2.0 * internal / TRANSMITTANCE_RES as f64;
                coat.facets = Some(facets);
                Model::RoughPlastic(Box::new(coat))
            }
        };
        Ok(Material {
            model,
            two_sided: false,
        })
    }

    /// Whether some lobe is not a Dirac delta (so next-event estimation and
    /// MIS apply).
    pub(crate) fn has_smooth_lobe(&self) -> bool {
        !matches!(
            self.model,
            Model::Conductor { .. } | Model::Dielectric { .. }
        )
    }

    /// Whether sampling may pick a direction that depends on wavelength (a
    /// dispersive dielectric).
    pub(crate) fn is_dispersive(&self) -> bool {
        matches!(
            self.model,
            Model::Dielectric {
                eta: Eta::Dispersive { .. },
                ..
            }
        )
    }

    /// The directions in the one-sided model's frame, and whether they were
    /// mirrored.
    fn orient(&self, wo: &Vector3<f64>, wi: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        if self.two_sided && wo.z < 0.0 {
            (
                Vector3::new(wo.x, wo.y, -wo.z),
                Vector3::new(wi.x, wi.y, -wi.z),
            )
        } else {
            (*wo, *wi)
        }
    }

    /// The material's spectra at `lambdas`, for [`Self::eval_at`] and
    /// [`Self::sample_at`]: evaluated once per hit rather than once per call.
    #[inline]
    pub(crate) fn at<const N: usize>(&self, lambdas: &[f64; N]) -> AtWavelengths<N> {
        let zero = [0.0; N];
        let values = match &self.model {
            Model::Diffuse { reflectance } => [reflectance.eval_all(lambdas), zero, zero],
            Model::Conductor { ior, specular } | Model::RoughConductor { ior, specular, .. } => [
                specular.eval_all(lambdas),
                ior.eta.eval_all(lambdas),
                ior.k.eval_all(lambdas),
            ],
            Model::Dielectric {
                eta,
                reflectance,
                transmittance,
            } => {
                let mut hero = zero;
                if let (Some(h), Some(&l)) = (hero.first_mut(), lambdas.first()) {
                    *h = eta.at(l);
                }
                [
                    reflectance.eval_all(lambdas),
                    transmittance.eval_all(lambdas),
                    hero,
                ]
            }
            Model::Plastic(coat) | Model::RoughPlastic(coat) => {
                [coat.base(lambdas), coat.specular.eval_all(lambdas), zero]
            }
        };
        AtWavelengths { values }
    }

    /// f(wo, wi)·|cos θi| at each wavelength of `lambdas` (delta lobes
    /// contribute 0): [`Self::eval_at`] of [`Self::at`].
    #[cfg(test)]
    pub(crate) fn eval<const N: usize>(
        &self,
        wo: &Vector3<f64>,
        wi: &Vector3<f64>,
        lambdas: &[f64; N],
    ) -> [f64; N] {
        self.eval_at(wo, wi, &self.at(lambdas))
    }

    /// f(wo, wi)·|cos θi| at each wavelength of `spectra` (delta lobes
    /// contribute 0).
    pub(crate) fn eval_at<const N: usize>(
        &self,
        wo: &Vector3<f64>,
        wi: &Vector3<f64>,
        spectra: &AtWavelengths<N>,
    ) -> [f64; N] {
        let (wo, wi) = self.orient(wo, wi);
        let zero = [0.0; N];
        if matches!(
            self.model,
            Model::Conductor { .. } | Model::Dielectric { .. }
        ) || !(wo.z > 0.0 && wi.z > 0.0)
        {
            return zero;
        }
        match &self.model {
            Model::Diffuse { .. } => {
                let c = wi.z * FRAC_1_PI;
                spectra.values[0].map(|r| r * c)
            }
            Model::RoughConductor { facets, .. } => {
                let h = (wo + wi).normalize();
                let dg = facets.m.d(h) * facets.g1(&wo, &h) * facets.g1(&wi, &h) / (4.0 * wo.z);
                if !(dg > 0.0 && dg.is_finite()) {
                    return zero;
                }
                let c = wo.dot(&h);
                let [s, eta, k] = &spectra.values;
                std::array::from_fn(|j| s[j] * fresnel_conductor(c, eta[j], k[j]) * dg)
            }
            Model::Plastic(coat) => {
                let fo = fresnel(wo.z, coat.eta).0;
                let fi = fresnel(wi.z, coat.eta).0;
                let c = wi.z * FRAC_1_PI * coat.inv_eta2 * (1.0 - fo) * (1.0 - fi);
                spectra.values[0].map(|r| r * c)
            }
            Model::RoughPlastic(coat) => {
                let Some(facets) = &coat.facets else {
                    return zero;
                };
                let h = (wo + wi).normalize();
                let specular = fresnel(wo.dot(&h), coat.eta).0
                    * facets.m.d(h)
                    * facets.g1(&wo, &h)
                    * facets.g1(&wi, &h)
                    / (4.0 * wo.z);
                let specular = if specular.is_finite() { specular } else { 0.0 };
                let c = FRAC_1_PI * coat.inv_eta2 * wi.z * coat.t(wo.z) * coat.t(wi.z);
                let [r, s, _] = &spectra.values;
                std::array::from_fn(|j| s[j] * specular + r[j] * c)
            }
            Model::Conductor { .. } | Model::Dielectric { .. } => zero,
        }
    }

    /// The solid-angle pdf with which `sample` draws wi (non-delta part
    /// only), for MIS.
    pub(crate) fn pdf(&self, wo: &Vector3<f64>, wi: &Vector3<f64>) -> f64 {
        let (wo, wi) = self.orient(wo, wi);
        if !(wo.z > 0.0 && wi.z > 0.0) {
            return 0.0;
        }
        match &self.model {
            Model::Diffuse { .. } => wi.z * FRAC_1_PI,
            Model::RoughConductor { facets, .. } => {
                let h = (wo + wi).normalize();
                let p = facets.reflection_pdf(&wo, &wi, &h);
                if p.is_finite() { p } else { 0.0 }
            }
            Model::Plastic(coat) => (1.0 - coat.p_specular(&wo)) * wi.z * FRAC_1_PI,
            Model::RoughPlastic(coat) => {
                let Some(facets) = &coat.facets else {
                    return 0.0;
                };
                let ps = coat.p_specular(&wo);
                let h = (wo + wi).normalize();
                let spec = facets.reflection_pdf(&wo, &wi, &h);
                let spec = if spec.is_finite() { spec } else { 0.0 };
                ps * spec + (1.0 - ps) * wi.z * FRAC_1_PI
            }
            Model::Conductor { .. } | Model::Dielectric { .. } => 0.0,
        }
    }

    /// Draws wi at the wavelengths `lambdas`: [`Self::sample_at`] of
    /// [`Self::at`].
    #[cfg(test)]
    pub(crate) fn sample<const N: usize>(
        &self,
        wo: &Vector3<f64>,
        lambdas: &[f64; N],
        u_lobe: f64,
        u: [f64; 2],
    ) -> Option<MaterialSample<N>> {
        self.sample_at(wo, &self.at(lambdas), u_lobe, u)
    }

    /// Draws wi; `spectra` are this material's at the path's wavelengths
    /// ([`Self::at`]). `u_lobe` picks a lobe, `u` the direction. `None` =
    /// absorbed / below the horizon.
    pub(crate) fn sample_at<const N: usize>(
        &self,
        wo: &Vector3<f64>,
        spectra: &AtWavelengths<N>,
        u_lobe: f64,
        u: [f64; 2],
    ) -> Option<MaterialSample<N>> {
        let flip = self.two_sided && wo.z < 0.0;
        let wo = if flip {
            Vector3::new(wo.x, wo.y, -wo.z)
        } else {
            *wo
        };
        let mut s = self.sample_front(&wo, spectra, u_lobe, u)?;
        if flip {
            s.wi.z = -s.wi.z;
        }
        let finite = s.wi.iter().all(|c| c.is_finite())
            && s.pdf > 0.0
            && s.pdf.is_finite()
            && s.weight.iter().all(|w| w.is_finite());
        finite.then_some(s)
    }

    fn sample_front<const N: usize>(
        &self,
        wo: &Vector3<f64>,
        spectra: &AtWavelengths<N>,
        u_lobe: f64,
        u: [f64; 2],
    ) -> Option<MaterialSample<N>> {
        let smooth = |wi: Vector3<f64>, weight: [f64; N], pdf: f64| MaterialSample {
            wi,
            weight,
            pdf,
            delta: false,
            eta: 1.0,
            terminate_secondary: false,
        };
        let mirror = Vector3::new(-wo.x, -wo.y, wo.z);
        if let Model::Dielectric { eta, .. } = &self.model {
            if wo.z == 0.0 {
                return None;
            }
            let dispersive = matches!(eta, Eta::Dispersive { .. });
            let (r, cos_t, eta_it, eta_ti) = fresnel(wo.z, spectra.values[2][0]);
            let keep = |w: [f64; N]| -> [f64; N] {
                if dispersive {
                    std::array::from_fn(|j| if j == 0 { w[0] } else { 0.0 })
                } else {
                    w
                }
            };
            return Some(if u_lobe < r {
                MaterialSample {
                    wi: mirror,
                    weight: keep(spectra.values[0]),
                    pdf: r,
                    delta: true,
                    eta: 1.0,
                    terminate_secondary: dispersive,
                }
            } else {
                let factor = eta_ti * eta_ti;
                MaterialSample {
                    wi: Vector3::new(-eta_ti * wo.x, -eta_ti * wo.y, cos_t),
                    weight: keep(spectra.values[1].map(|t| t * factor)),
                    pdf: 1.0 - r,
                    delta: true,
                    eta: eta_it,
                    terminate_secondary: dispersive,
                }
            });
        }
        if wo.z <= 0.0 {
            return None;
        }
        match &self.model {
            Model::Diffuse { .. } => {
                let wi = sample_cosine(u);
                (wi.z > 0.0).then(|| smooth(wi, spectra.values[0], wi.z * FRAC_1_PI))
            }
            Model::Conductor { .. } => {
                let [s, eta, k] = &spectra.values;
                let weight = std::array::from_fn(|j| s[j] * fresnel_conductor(wo.z, eta[j], k[j]));
                Some(MaterialSample {
                    wi: mirror,
                    weight,
                    pdf: 1.0,
                    delta: true,
                    eta: 1.0,
                    terminate_secondary: false,
                })
            }
            Model::RoughConductor { facets, .. } => {
                let h = facets.sample(wo, u);
                let wi = reflect_about(wo, &h);
                if wi.z.is_nan() || wi.z <= 0.0 {
                    return None;
                }
                let pdf = self.pdf(wo, &wi);
                if pdf.is_nan() || pdf <= 0.0 {
                    return None;
                }
                // Mitsuba's weights: G₁(ωi) for visible normals, else
                // G (ωo·h) / (cos θo cos θh); times F and the factor.
                let h = (wo + wi).normalize();
                let g = if facets.visible {
                    facets.g1(&wi, &h)
                } else {
                    facets.g1(wo, &h) * facets.g1(&wi, &h) * wo.dot(&h) / (wo.z * h.z)
                };
                let c = wo.dot(&h);
                let [s, eta, k] = &spectra.values;
                let weight = std::array::from_fn(|j| s[j] * fresnel_conductor(c, eta[j], k[j]) * g);
                Some(smooth(wi, weight, pdf))
            }
            Model::Plastic(coat) => {
                let ps = coat.p_specular(wo);
                let fo = fresnel(wo.z, coat.eta).0;
                if u_lobe < ps {
                    Some(MaterialSample {
                        wi: mirror,
                        weight: spectra.values[1].map(|s| s * fo / ps),
                        pdf: ps,
                        delta: true,
                        eta: 1.0,
                        terminate_secondary: false,
                    })
                } else {
                    let wi = sample_cosine(u);
                    if wi.z.is_nan() || wi.z <= 0.0 {
                        return None;
                    }
                    let fi = fresnel(wi.z, coat.eta).0;
                    let pd = 1.0 - ps;
                    let c = coat.inv_eta2 * (1.0 - fo) * (1.0 - fi) / pd;
                    Some(smooth(
                        wi,
                        spectra.values[0].map(|r| r * c),
                        pd * wi.z * FRAC_1_PI,
                    ))
                }
            }
            Model::RoughPlastic(coat) => {
                let facets = coat.facets.as_ref()?;
                let wi = if u_lobe < coat.p_specular(wo) {
                    reflect_about(wo, &facets.sample(wo, u))
                } else {
                    sample_cosine(u)
                };
                if wi.z.is_nan() || wi.z <= 0.0 {
                    return None;
                }
                let pdf = self.pdf(wo, &wi);
                if pdf.is_nan() || pdf <= 0.0 {
                    return None;
                }
                let f = self.eval_at(wo, &wi, spectra);
                Some(smooth(wi, f.map(|f| f / pdf), pdf))
            }
            Model::Dielectric { .. } => None,
        }
    }
}

/// The parts plastic and rough plastic share.
fn coat(
    spectra: &Spectra,
    what: &str,
    diffuse: &super::scene::SpectrumValue,
    specular: &super::scene::SpectrumValue,
    eta: f64,
    nonlinear: bool,
) -> Result<Coat> {
    let diffuse = spectra.reflectance(diffuse, what)?;
    let specular = spectra.reflectance(specular, what)?;
    let (d, s) = (mean(&diffuse), mean(&specular));
    let specular_weight = if d + s > 0.0 { s / (d + s) } else { 0.5 };
    Ok(Coat {
        diffuse,
        specular,
        eta,
        inv_eta2: 1.0 / (eta * eta),
        internal: 0.0,
        specular_weight,
        nonlinear,
        facets: None,
        transmittance: [0.0; TRANSMITTANCE_RES],
    })
}

#[cfg(test)]
mod tests;
