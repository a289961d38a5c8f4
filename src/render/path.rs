//! Spectral path tracing (first cut): unidirectional paths with next-event
//! estimation on area lights, multiple importance sampling (power
//! heuristic) between light and BSDF sampling, Russian roulette after
//! `rr_depth` as Mitsuba 3's `path` integrator, and four hero wavelengths
//! per path drawn from pbrt-v4's visible density.
//!
//! Supported so far: shapes of every kind with the `diffuse` BSDF
//! (one-sided, as Mitsuba's), area emitters, and spectrum values given as a
//! constant, RGB (Jakob–Hanika upsampling; emitters as Mitsuba's `srgb_d65`:
//! 2·max(rgb) times the reflectance fitted to rgb / (2·max(rgb)), times D65
//! normalised to Y = 1) or λ:value lists. Anything else is an error naming
//! it, not an approximation.
//!
//! Units: the film's XYZ is (1/∫ȳ dλ) ∫ L(λ) x̄(λ) dλ, so a constant
//! spectral radiance 1 has Y = 1, and so does a Mitsuba RGB (1, 1, 1)
//! emitter.
//!
//! Determinism: every (pixel, sample) draws from its own SplitMix64 stream
//! seeded from the scene's seed and its index, and tiles merge in a fixed
//! order, so the image is the same whatever the number of threads.
//!
//! # Limits
//! Every render terminates and stays within a stated memory:
//! - A path has at most [`MAX_DEPTH`] (1024) segments, whatever
//!   `max_depth` (−1 included) and `rr_depth` say; otherwise depth and
//!   Russian roulette are Mitsuba's. A path cut by the cap rather than by
//!   the scene is counted ([`Plan::capped_paths`]; `tristim render` warns),
//!   and the loader warns of a scene that asks for deeper paths.
//! - At most [`MAX_SPP`] samples per pixel and [`MAX_PATHS`] paths in all
//!   (pixels × spp): some 8 hours on two cores (measured; see [`MAX_PATHS`]).
//! - The film, the tiles in flight and the developed images fit in
//!   [`RenderOptions::max_memory`] ([`super::film::render_bytes`]; 4 GiB by
//!   default), checked before anything is allocated; the big buffers are
//!   allocated fallibly, so that a failure is an error, not an abort.
//! - Emitters' radiance and intensity are finite, non-negative and at most
//!   [`MAX_EMISSION`]; a sample that is not finite anyway (a point light
//!   almost touching a surface) is dropped and counted
//!   ([`Plan::dropped_samples`]), and a film whose sums overflow is an
//!   error, never an image of infinities.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Point3, Vector3};
use rayon::prelude::*;

use super::bvh::Bvh;
use super::camera::Camera;
use super::film::{
    DEFAULT_MEMORY_LIMIT, Film, FilmBlock, TILE, TILES_PER_THREAD, format_bytes, render_bytes,
};
use super::geometry::{self, Disk, Hit, Mesh, Ray, Rectangle, Sphere};
use super::material::Material;
use super::plan::{
    ADAPTIVE_COUNTS, Analysis, Candidate, PILOT_PIXELS, WAVELENGTH_COST, lab_axes, lab_noise,
    spectral_variance,
};
use super::scene::{Emitter, Scene, ShapeKind};
pub use super::spectra::Transport;
use super::spectra::{RANGE, RGB_WAVELENGTHS, RenderSpectrum, Spectra};
use crate::brdf::orthonormal_basis;
use crate::colorimetry::Observer;
use crate::error::{Error, Result};
use crate::models::rgb::RgbSpace;
use crate::radiometry::hemisphere::{SplitMix64, sample_uniform_sphere};
use crate::spectrum::dense::{DenselySampled, Interleaved};
use crate::spectrum::io::format_f64;
use crate::spectrum::sampling::{SampledWavelengths, WavelengthDensity};

/// The most segments a path has, whatever the scene's `max_depth` and
/// `rr_depth`: 1024. A diffuse surface of albedo 0.9 keeps 0.9^1024 ≈
/// 1e-47 of a path's throughput by then, so the cap changes nothing visible
/// in any scene that loses energy; in a closed box of albedo 1 without
/// roulette it is what ends paths.
pub const MAX_DEPTH: u32 = 1024;

/// The most samples per pixel a render takes: 2^20.
pub const MAX_SPP: u32 = 1 << 20;

/// The most paths (pixels × samples per pixel) a render traces: 2^32,
/// about 4.3e9 (a 1920 × 1080 image at 2048 spp). Measured: the Cornell
/// box at 256 × 256 and 16 spp (1.05e6 paths) took 7.3 s on this project's
/// shared two-core machine, some 143,000 paths a second, so 2^32 paths is
/// about 8 hours there (less on more cores).
pub const MAX_PATHS: u64 = 1 << 32;

/// The largest radiance or intensity value an emitter may have: 1e30.
/// The film accumulates in f64 but the images written are 32-bit floats
/// (at most 3.4e38); this leaves eight orders of magnitude for the
/// estimator's weights (1/pdf of light and wavelength sampling, the
/// filter's normalisation) before a pixel could overflow.
pub const MAX_EMISSION: f64 = 1e30;

/// The wavelengths at which an emitter's spectrum is checked against
/// [`MAX_EMISSION`] and for negative values: every nm of the rendered
/// range.
fn emission_checked(spectrum: &RenderSpectrum, what: &str) -> Result<()> {
    let steps = (RANGE.1 - RANGE.0) as usize;
    for i in 0..=steps {
        let lambda = RANGE.0 + i as f64;
        let v = spectrum.eval(lambda);
        if !(v.is_finite() && v.abs() <= MAX_EMISSION) {
            return Err(Error::invalid(
                "scene",
                format!(
                    "{what}: its emission is {} at {lambda} nm; the renderer takes values up to \
                     {MAX_EMISSION:e} (its images are 32-bit floats); scale the scene's units down",
                    format_f64(v)
                ),
            ));
        }
        if v < 0.0 {
            return Err(Error::invalid(
                "scene",
                format!(
                    "{what}: its emission is {} at {lambda} nm; emission cannot be negative",
                    format_f64(v)
                ),
            ));
        }
    }
    Ok(())
}

/// A light source as the integrator samples it.
#[derive(Debug, Clone)]
enum Light {
    /// An emitting shape (one-sided, on the side its normal faces).
    Area {
        shape: usize,
        radiance: RenderSpectrum,
    },
    /// An isotropic point light of radiant intensity `intensity`.
    Point {
        position: Point3<f64>,
        intensity: RenderSpectrum,
    },
    /// Mitsuba's spot light: full intensity within `beam` of its axis,
    /// falling linearly in angle to 0 at `cutoff`.
    Spot {
        position: Point3<f64>,
        /// World to light rotation (the light shines along local +z).
        world_to_local: Matrix3<f64>,
        intensity: RenderSpectrum,
        cos_cutoff: f64,
        cos_beam: f64,
        cutoff: f64,
        beam: f64,
    },
    /// Radiance arriving from every direction at infinity.
    Constant { radiance: RenderSpectrum },
}

/// A light sample seen from a shading point.
struct LightSample<const N: usize> {
    /// Unit direction towards the light.
    wi: Vector3<f64>,
    /// Incident radiance (area and environment lights) or intensity / d²
    /// (point and spot lights) divided by the sample's pdf.
    weight: [f64; N],
    /// The solid-angle pdf of `wi` (including the choice of this light);
    /// 0 for delta lights (no MIS).
    pdf: f64,
    shadow: Ray,
}

impl Light {
    /// The light's radiance (area, environment) or intensity (point, spot)
    /// spectrum.
    fn spectrum(&self) -> &RenderSpectrum {
        match self {
            Light::Area { radiance, .. } | Light::Constant { radiance } => radiance,
            Light::Point { intensity, .. } | Light::Spot { intensity, .. } => intensity,
        }
    }

    /// The spot light's angular falloff for a unit direction in its frame.
    fn spot_falloff(local_z: f64, cos_cutoff: f64, cos_beam: f64, cutoff: f64, beam: f64) -> f64 {
        if local_z <= cos_cutoff {
            0.0
        } else if local_z >= cos_beam {
            1.0
        } else {
            ((cutoff - local_z.clamp(-1.0, 1.0).acos()) / (cutoff - beam)).clamp(0.0, 1.0)
        }
    }
}

/// The scene prepared for tracing.
pub struct World {
    bvh: Bvh,
    /// Each shape's surface area (a mesh's is a sum over its triangles).
    area: Vec<f64>,
    materials: Vec<Material>,
    flip: Vec<bool>,
    /// The light (index into `lights`) each emitting shape is.
    shape_light: Vec<Option<usize>>,
    lights: Vec<Light>,
    /// The index of the environment light, if any.
    environment: Option<usize>,
    /// Each light's geometric power factor G (see [`super::plan`]).
    light_power: Vec<f64>,
    /// A sphere bounding the scene (centre, radius), for environment
    /// shadow rays.
    bounds: (Point3<f64>, f64),
    camera: Camera,
    cmfs: [DenselySampled; 3],
    /// x̄, ȳ, z̄ interleaved, for one lookup per wavelength.
    xyz_bar: Interleaved<3>,
    int_y: f64,
    /// How paths carry colour.
    transport: Transport,
    /// Linear sRGB to XYZ (an RGB render's film input).
    xyz_from_rgb: [[f64; 3]; 3],
    max_depth: i32,
    /// The depth paths stop at: `max_depth`, or [`MAX_DEPTH`] when that is
    /// −1 or larger.
    depth_cap: i32,
    rr_depth: u32,
    hide_emitters: bool,
    width: usize,
    height: usize,
    filter: super::scene::Filter,
    spp: u32,
    seed: u64,
}

impl World {
    /// Builds the world of `scene` (OBJ paths as the scene gives them) for
    /// spectral rendering.
    pub fn new(scene: &Scene) -> Result<Self> {
        Self::with_transport(scene, Transport::Spectral)
    }

    /// Builds the world of `scene` for rendering in `transport` (an RGB
    /// world renders three channels; [`RenderOptions::wavelengths`] must be
    /// [`Wavelengths::Adaptive`] for it, and a spectral film is an error).
    pub fn with_transport(scene: &Scene, transport: Transport) -> Result<Self> {
        let observer = Observer::cie1931_2();
        let spectra = Spectra::new(&observer, transport)?;
        let mut shapes = Vec::new();
        let (mut materials, mut flip, mut shape_light, mut lights) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (i, s) in scene.shapes.iter().enumerate() {
            let m = s.to_world.matrix();
            let shape: geometry::Shape = match &s.kind {
                ShapeKind::Rectangle => Rectangle::new(&m)?.into(),
                ShapeKind::Disk => Disk::new(&m)?.into(),
                ShapeKind::Cube => Mesh::cube(&m)?.into(),
                ShapeKind::Sphere { center, radius } => {
                    let c = m.transform_point(&Point3::new(center[0], center[1], center[2]));
                    // A rigid or uniformly scaled placement (the loader
                    // warns about uneven scales).
                    let scale = m.fixed_view::<3, 1>(0, 0).norm();
                    Sphere::new(c, radius * scale)?.into()
                }
                ShapeKind::Obj { path, .. } => {
                    let text = crate::spectrum::io::read_text_file(path)?;
                    Mesh::from_obj(&text, &path.display().to_string())?
                        .transformed(&m)?
                        .into()
                }
            };
            let what = format!("shape {} ({})", i + 1, s.id.as_deref().unwrap_or("no id"));
            materials.push(Material::new(&s.bsdf, &spectra, &what)?);
            shape_light.push(match &s.emitter {
                Some(a) => {
                    let radiance = spectra.illuminant(&a.radiance, &what)?;
                    emission_checked(&radiance, &what)?;
                    lights.push(Light::Area { shape: i, radiance });
                    Some(lights.len() - 1)
                }
                None => None,
            });
            shapes.push(shape);
            flip.push(s.flip_normals);
        }
        let mut environment = None;
        for (k, e) in scene.emitters.iter().enumerate() {
            let what = format!("emitter {}", k + 1);
            lights.push(match e {
                Emitter::Point {
                    position,
                    intensity,
                } => Light::Point {
                    position: Point3::from(*position),
                    intensity: spectra.illuminant(intensity, &what)?,
                },
                Emitter::Spot {
                    to_world,
                    intensity,
                    cutoff_angle_deg,
                    beam_width_deg,
                } => {
                    let m = to_world.matrix();
                    let rotation = m.fixed_view::<3, 3>(0, 0).into_owned();
                    let world_to_local = rotation.try_inverse().ok_or_else(|| {
                        Error::invalid("scene", format!("{what}: its to_world is singular"))
                    })?;
                    let (cutoff, beam) =
                        (cutoff_angle_deg.to_radians(), beam_width_deg.to_radians());
                    Light::Spot {
                        position: Point3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]),
                        world_to_local,
                        intensity: spectra.illuminant(intensity, &what)?,
                        cos_cutoff: cutoff.cos(),
                        cos_beam: beam.cos(),
                        cutoff,
                        beam,
                    }
                }
                Emitter::Constant { radiance } => {
                    if environment.is_some() {
                        return Err(Error::invalid(
                            "scene",
                            format!(
                                "{what}: a second constant emitter; Mitsuba allows one environment"
                            ),
                        ));
                    }
                    environment = Some(lights.len());
                    Light::Constant {
                        radiance: spectra.illuminant(radiance, &what)?,
                    }
                }
            });
            if let Some(light) = lights.last() {
                emission_checked(light.spectrum(), &what)?;
            }
        }
        let sensor = &scene.sensor;
        if sensor.sample_count == 0 || sensor.sample_count > MAX_SPP {
            return Err(Error::invalid(
                "scene",
                format!(
                    "sample_count {}; expected 1 to {MAX_SPP} samples per pixel",
                    sensor.sample_count
                ),
            ));
        }
        let area: Vec<f64> = shapes.iter().map(|s| s.surface_area()).collect();
        let bvh = Bvh::new(shapes);
        let bounds = if bvh.shapes().is_empty() {
            (Point3::origin(), 1.0)
        } else {
            let b = bvh.bounds();
            let c = nalgebra::center(&b.min, &b.max);
            (c, ((b.max - b.min).norm() * 0.5).max(1e-3))
        };
        let light_power = lights
            .iter()
            .map(|l| match l {
                Light::Area { shape, .. } => PI * area[*shape],
                Light::Point { .. } => 4.0 * PI,
                Light::Spot { cos_cutoff, .. } => 2.0 * PI * (1.0 - cos_cutoff),
                Light::Constant { .. } => PI * 4.0 * PI * bounds.1 * bounds.1,
            })
            .collect();
        Ok(World {
            bvh,
            light_power,
            area,
            materials,
            flip,
            shape_light,
            lights,
            environment,
            bounds,
            camera: Camera::new(sensor)?,
            xyz_bar: Interleaved::new(spectra.cmfs.clone())?,
            cmfs: spectra.cmfs,
            int_y: spectra.int_y,
            transport,
            xyz_from_rgb: {
                // The film's (tristim render's) matrices, exact inverses.
                let m = RgbSpace::srgb().with_derived_matrices().xyz_from_rgb();
                std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
            },
            max_depth: scene.integrator.max_depth,
            depth_cap: match scene.integrator.max_depth {
                d if d < 0 || d as u32 > MAX_DEPTH => MAX_DEPTH as i32,
                d => d,
            },
            rr_depth: scene.integrator.rr_depth,
            hide_emitters: scene.integrator.hide_emitters,
            width: sensor.film.width as usize,
            height: sensor.film.height as usize,
            filter: sensor.film.filter,
            spp: sensor.sample_count,
            seed: sensor.seed,
        })
    }

    fn normal(&self, hit: &Hit) -> (Vector3<f64>, Vector3<f64>) {
        let s = if self.flip[hit.shape] { -1.0 } else { 1.0 };
        (hit.geometric_normal * s, hit.shading_normal * s)
    }

    /// Picks a light uniformly and samples it from `hit`.
    fn sample_light<const N: usize>(
        &self,
        hit: &Hit,
        emitted: &Emitted<'_, N>,
        rng: &mut SplitMix64,
    ) -> Option<LightSample<N>> {
        let n = self.lights.len();
        if n == 0 {
            return None;
        }
        let pick = ((rng.next_f64() * n as f64) as usize).min(n - 1);
        let u = [rng.next_f64(), rng.next_f64()];
        let select = 1.0 / n as f64;
        match &self.lights[pick] {
            Light::Area { shape, .. } => {
                let s = self.bvh.shapes()[*shape].sample_point(u)?;
                let ln = if self.flip[*shape] {
                    -s.normal
                } else {
                    s.normal
                };
                let d = s.point - hit.point;
                let dist2 = d.norm_squared();
                let wi = d / dist2.sqrt();
                let cos_l = -ln.dot(&wi);
                if cos_l.is_nan() || cos_l <= 0.0 {
                    return None;
                }
                let pdf = s.pdf_area * dist2 / cos_l * select;
                let le = emitted.of(pick);
                Some(LightSample {
                    wi,
                    weight: le.map(|v| v / pdf),
                    pdf,
                    shadow: hit.spawn_ray_to_surface(s.point, s.point_error, ln),
                })
            }
            Light::Point { position, .. } => {
                let d = position - hit.point;
                let dist2 = d.norm_squared();
                let i = emitted.of(pick);
                Some(LightSample {
                    wi: d / dist2.sqrt(),
                    weight: i.map(|v| v / (dist2 * select)),
                    pdf: 0.0,
                    shadow: hit.spawn_ray_to(*position),
                })
            }
            Light::Spot {
                position,
                world_to_local,
                cos_cutoff,
                cos_beam,
                cutoff,
                beam,
                ..
            } => {
                let d = position - hit.point;
                let dist2 = d.norm_squared();
                let wi = d / dist2.sqrt();
                let local = world_to_local * (-wi);
                let f = Light::spot_falloff(
                    local.z / local.norm(),
                    *cos_cutoff,
                    *cos_beam,
                    *cutoff,
                    *beam,
                );
                if f == 0.0 {
                    return None;
                }
                let i = emitted.of(pick);
                Some(LightSample {
                    wi,
                    weight: i.map(|v| v * f / (dist2 * select)),
                    pdf: 0.0,
                    shadow: hit.spawn_ray_to(*position),
                })
            }
            Light::Constant { .. } => {
                let wi = sample_uniform_sphere(u);
                let pdf = select / (4.0 * PI);
                let (c, r) = self.bounds;
                // A ray to a point beyond the scene's bounding sphere.
                let reach = (hit.point - c).norm() + 2.0 * r;
                let le = emitted.of(pick);
                Some(LightSample {
                    wi,
                    weight: le.map(|v| v / pdf),
                    pdf,
                    shadow: hit.spawn_ray_to(hit.point + wi * reach),
                })
            }
        }
    }

    /// The pdf with which [`Self::sample_light`] picks the direction that
    /// reaches `hit` (an area light) from `p`.
    fn area_light_pdf(&self, p: &Point3<f64>, hit: &Hit, ng: &Vector3<f64>) -> f64 {
        let d = hit.point - p;
        let dist2 = d.norm_squared();
        let cos_l = (ng.dot(&d) / dist2.sqrt()).abs();
        if cos_l == 0.0 {
            return 0.0;
        }
        dist2 / (cos_l * self.area[hit.shape] * self.lights.len() as f64)
    }

    /// Radiance along a camera ray at the wavelengths of `wl`, which the
    /// path may reduce to its hero (a dispersive interface); `capped` is
    /// set when [`MAX_DEPTH`], not the scene, ended the path.
    fn radiance<const N: usize>(
        &self,
        mut ray: Ray,
        wl: &mut SampledWavelengths<N>,
        rng: &mut SplitMix64,
        capped: &mut bool,
    ) -> [f64; N] {
        let lambdas = *wl.lambda();
        let emitted = Emitted::new(&self.lights, &lambdas);
        let mut l = [0.0; N];
        let mut beta = [1.0; N];
        // The last scattering's solid-angle pdf (for MIS) and whether it
        // was a delta lobe; None before the first bounce.
        let mut prev: Option<(f64, bool, Point3<f64>)> = None;
        let mut eta_scale = 1.0;
        let mut depth: i32 = 0;
        if self.max_depth == 0 {
            // Mitsuba's max_depth 0 renders nothing, not even emitters.
            return l;
        }
        let add = |l: &mut [f64; N], beta: &[f64; N], w: f64, le: &[f64; N]| {
            for j in 0..N {
                l[j] += beta[j] * w * le[j];
            }
        };
        loop {
            let Some(hit) = self.bvh.intersect(&ray) else {
                // The environment, weighted against light sampling.
                if let Some(e) = self.environment {
                    if !(depth == 0 && self.hide_emitters) {
                        let w = match prev {
                            None | Some((_, true, _)) => 1.0,
                            Some((pdf, false, _)) => {
                                power(pdf, 1.0 / (4.0 * PI * self.lights.len() as f64))
                            }
                        };
                        add(&mut l, &beta, w, &emitted.of(e));
                    }
                }
                break;
            };
            let (ng, ns) = self.normal(&hit);
            let wo = -ray.direction.normalize();
            // Emission, weighted against light sampling after the first hit.
            if let Some(k) = self.shape_light[hit.shape] {
                if ng.dot(&wo) > 0.0 && !(depth == 0 && self.hide_emitters) {
                    let w = match prev {
                        None | Some((_, true, _)) => 1.0,
                        Some((pdf, false, p)) => power(pdf, self.area_light_pdf(&p, &hit, &ng)),
                    };
                    add(&mut l, &beta, w, &emitted.of(k));
                }
            }
            if depth + 1 >= self.depth_cap {
                *capped = self.depth_cap != self.max_depth;
                break;
            }
            let material = &self.materials[hit.shape];
            // The shading frame: tangent from ∂p/∂u, normal ns.
            let t = hit.dpdu - ns * ns.dot(&hit.dpdu);
            let t = if t.norm_squared() > 0.0 && t.iter().all(|c| c.is_finite()) {
                t.normalize()
            } else {
                orthonormal_basis(ns).0
            };
            let b = ns.cross(&t);
            let to_local = |v: &Vector3<f64>| Vector3::new(t.dot(v), b.dot(v), ns.dot(v));
            let wo_local = to_local(&wo);
            let spectra = material.at(&lambdas);
            // Next-event estimation.
            if material.has_smooth_lobe() {
                if let Some(s) = self.sample_light(&hit, &emitted, rng) {
                    let wi_local = to_local(&s.wi);
                    // The shading frame and the geometric surface must
                    // agree on whether the light is reflected or
                    // transmitted (shading normals can disagree with it).
                    let reflect = wi_local.z * wo_local.z > 0.0;
                    let geometric = ng.dot(&s.wi) * ng.dot(&wo) > 0.0;
                    let f = material.eval_at(&wo_local, &wi_local, &spectra);
                    if reflect == geometric
                        && f.iter().any(|&v| v > 0.0)
                        && !self.bvh.occluded(&s.shadow)
                    {
                        let w = if s.pdf == 0.0 {
                            1.0
                        } else {
                            power(s.pdf, material.pdf(&wo_local, &wi_local))
                        };
                        for j in 0..N {
                            l[j] += beta[j] * f[j] * s.weight[j] * w;
                        }
                    }
                }
            }
            // BSDF sampling.
            let u_lobe = rng.next_f64();
            let Some(s) = material.sample_at(
                &wo_local,
                &spectra,
                u_lobe,
                [rng.next_f64(), rng.next_f64()],
            ) else {
                break;
            };
            let wi = t * s.wi.x + b * s.wi.y + ns * s.wi.z;
            // A reflection must leave on the side it arrived, a
            // transmission on the other, as the geometric normal sees them.
            let reflected = s.wi.z * wo_local.z > 0.0;
            if (ng.dot(&wi) * ng.dot(&wo) > 0.0) != reflected {
                break;
            }
            if s.terminate_secondary && !wl.is_secondary_terminated() {
                wl.terminate_secondary();
                for v in beta.iter_mut().skip(1) {
                    *v = 0.0;
                }
            }
            for (b, w) in beta.iter_mut().zip(&s.weight) {
                *b *= w;
            }
            eta_scale *= s.eta * s.eta;
            prev = Some((s.pdf, s.delta, hit.point));
            depth += 1;
            if depth as u32 >= self.rr_depth {
                // Mitsuba's: continue with probability min(max β · η², 0.95).
                let q = (beta.iter().cloned().fold(0.0, f64::max) * eta_scale).min(0.95);
                if rng.next_f64() >= q || q.is_nan() {
                    break;
                }
                for v in beta.iter_mut() {
                    *v /= q;
                }
            }
            ray = hit.spawn_ray(wi);
        }
        l
    }

    /// Renders with `spp` samples per pixel (the scene's when `None`).
    pub fn render(&self, spp: Option<u32>, seed: Option<u64>) -> Result<Film> {
        self.render_with(&RenderOptions {
            spp,
            seed,
            ..RenderOptions::default()
        })
    }

    /// Renders with the given options.
    pub fn render_with(&self, options: &RenderOptions<'_>) -> Result<Film> {
        Ok(self.render_reported(options)?.0)
    }

    /// Renders with the given options and says how it sampled wavelengths.
    pub fn render_reported(&self, options: &RenderOptions<'_>) -> Result<(Film, Plan)> {
        let seed = options.seed.unwrap_or(self.seed);
        self.check_limits(options)?;
        let plan = self.plan(options.wavelengths, seed)?;
        if self.transport == Transport::Rgb {
            if options.spectral.is_some() {
                return Err(Error::invalid(
                    "spectral",
                    "a spectral film needs a spectral render, not an RGB one",
                ));
            }
            let (film, stats) = self.render_n::<3>(options, &plan.density)?;
            return Ok((film, plan.with_stats(stats)));
        }
        let (film, stats) = match plan.wavelengths {
            1 => self.render_n::<1>(options, &plan.density),
            2 => self.render_n::<2>(options, &plan.density),
            4 => self.render_n::<4>(options, &plan.density),
            8 => self.render_n::<8>(options, &plan.density),
            16 => self.render_n::<16>(options, &plan.density),
            n => Err(Error::invalid(
                "wavelengths",
                format!("{n} per path; the renderer is built for 1, 2, 4, 8 or 16"),
            )),
        }?;
        Ok((film, plan.with_stats(stats)))
    }

    /// The scene's emission spectrum E(λ) = Σ G L(λ) (see [`super::plan`]).
    fn emission(&self, lambda: f64) -> f64 {
        self.lights
            .iter()
            .zip(&self.light_power)
            .map(|(light, g)| g * light.spectrum().eval(lambda))
            .sum()
    }

    /// The scene's spectral analysis (both candidate densities).
    pub fn analysis(&self) -> Result<Analysis> {
        Analysis::new(|l| self.emission(l), &self.cmfs, RANGE)
    }

    /// Chooses the wavelength density and count (see [`super::plan`]).
    pub fn plan(&self, wavelengths: Wavelengths, seed: u64) -> Result<Plan> {
        if self.transport == Transport::Rgb {
            if let Wavelengths::Fixed { count, .. } = wavelengths {
                return Err(Error::invalid(
                    "wavelengths",
                    format!("{count} per path asked of an RGB world, which carries three channels"),
                ));
            }
            return Ok(Plan {
                density_name: "rgb",
                density: WavelengthDensity::visible(),
                wavelengths: 3,
                pilot_noise: None,
                spectral_variance: None,
                dispersive: false,
                capped_paths: 0,
                dropped_samples: 0,
            });
        }
        let analysis = self.analysis()?;
        let pick = |name: &str| {
            analysis
                .candidates
                .iter()
                .find(|c| c.name == name)
                .unwrap_or(&analysis.candidates[0])
                .clone()
        };
        let (candidate, count, path_variance) = match wavelengths {
            Wavelengths::Fixed { count, density } => {
                let name = match density {
                    DensityChoice::Visible => "visible",
                    DensityChoice::Emission => "emission",
                };
                (pick(name), count, None)
            }
            Wavelengths::Adaptive => {
                // Measure each candidate's noise and keep the one with the
                // least noise per unit of work.
                let mut best: Option<(&Candidate, usize, f64, f64)> = None;
                for c in &analysis.candidates {
                    for n in ADAPTIVE_COUNTS {
                        let w = match n {
                            4 => self.pilot_noise::<4>(&c.density, seed),
                            8 => self.pilot_noise::<8>(&c.density, seed),
                            _ => self.pilot_noise::<16>(&c.density, seed),
                        };
                        let work = w * (1.0 + WAVELENGTH_COST * n as f64);
                        if best.is_none_or(|b| work < b.3) {
                            best = Some((c, n, w, work));
                        }
                    }
                }
                let (c, n, w, _) = best.expect("there is always a candidate");
                (c.clone(), n, Some(w))
            }
        };
        let spectral_variance = Some(spectral_variance(
            &candidate.density,
            count,
            |l| self.emission(l),
            &self.cmfs,
        )?);
        Ok(Plan {
            dispersive: self.materials.iter().any(|m| m.is_dispersive()),
            density_name: candidate.name,
            density: candidate.density,
            wavelengths: count,
            pilot_noise: path_variance,
            spectral_variance,
            capped_paths: 0,
            dropped_samples: 0,
        })
    }

    /// W, a path's noise with `N` wavelengths from `density`, in the
    /// linearised CIELAB measure of [`super::plan::lab_noise`]: two paths in
    /// each pixel of a grid of about [`PILOT_PIXELS`] pixels; each pair's
    /// difference (which removes the image's own variation from pixel to
    /// pixel) gives an amplitude √Wᵢ, and W is the square of their mean. The
    /// mean of the Wᵢ themselves would be the variance, but a rare bright
    /// path dominates it, and it swung the choice from seed to seed; the
    /// error a render is judged by (mean ΔE over pixels) follows the
    /// typical amplitude.
    fn pilot_noise<const N: usize>(&self, density: &WavelengthDensity, seed: u64) -> f64 {
        let stride = ((self.width * self.height) as f64 / PILOT_PIXELS as f64)
            .sqrt()
            .floor()
            .max(1.0) as usize;
        let pixels: Vec<(usize, usize)> = (0..self.height)
            .step_by(stride)
            .flat_map(|y| (0..self.width).step_by(stride).map(move |x| (x, y)))
            .collect();
        let pilot_seed = seed ^ 0x005e_edf9_1707_u64;
        // Each path's (Y, X/Xn − Y, Y − Z/Zn), for two paths per pixel.
        let pairs: Vec<([f64; 3], [f64; 3])> = pixels
            .par_iter()
            .map(|&(x, y)| {
                let index = 2 * (y * self.width + x) as u64;
                let axes_of = |i: u64| {
                    let (_, wl, l, _) = self.sample::<N>(x, y, i, pilot_seed, density);
                    lab_axes(self.tristimulus(&wl, &l))
                };
                (axes_of(index), axes_of(index + 1))
            })
            .collect();
        let finite: Vec<&([f64; 3], [f64; 3])> = pairs
            .iter()
            .filter(|(a, b)| a.iter().chain(b).all(|v| v.is_finite()))
            .collect();
        if finite.is_empty() {
            return 1.0;
        }
        let n = finite.len() as f64;
        let mean_y = finite.iter().map(|(a, b)| a[0] + b[0]).sum::<f64>() / (2.0 * n);
        if mean_y <= 0.0 {
            return 1.0;
        }
        let amplitude = finite
            .iter()
            .map(|(a, b)| {
                let var: [f64; 3] = std::array::from_fn(|k| (a[k] - b[k]).powi(2) / 2.0);
                lab_noise(&var, mean_y).sqrt()
            })
            .sum::<f64>()
            / n;
        amplitude * amplitude
    }

    /// The film's XYZ of radiance `l` at the wavelengths of `wl`: each
    /// (1/∫ȳ) ∫ L c̄ dλ estimated as `wl.estimate` does.
    #[inline]
    fn tristimulus<const N: usize>(&self, wl: &SampledWavelengths<N>, l: &[f64; N]) -> [f64; 3] {
        if self.transport == Transport::Rgb {
            // The channels of `RGB_WAVELENGTHS`: red, green, blue.
            let m = &self.xyz_from_rgb;
            return std::array::from_fn(|i| (0..N.min(3)).map(|j| m[i][j] * l[j]).sum());
        }
        let mut f = [[0.0; N]; 3];
        for (j, (&lam, &lj)) in wl.lambda().iter().zip(l).enumerate() {
            let bar = self.xyz_bar.evaluate(lam);
            for k in 0..3 {
                f[k][j] = lj * bar[k];
            }
        }
        f.map(|fk| wl.estimate(&fk) / self.int_y)
    }

    /// One path through film pixel (x, y): its film position, wavelengths,
    /// radiance and whether [`MAX_DEPTH`] cut it. Stream `index` of `seed`.
    fn sample<const N: usize>(
        &self,
        x: usize,
        y: usize,
        index: u64,
        seed: u64,
        density: &WavelengthDensity,
    ) -> ([f64; 2], SampledWavelengths<N>, [f64; N], bool) {
        let mut rng = SplitMix64::new(seed ^ index.wrapping_mul(0x9e37_79b9_7f4a_7c15));
        let pos = [x as f64 + rng.next_f64(), y as f64 + rng.next_f64()];
        let film_uv = [pos[0] / self.width as f64, pos[1] / self.height as f64];
        let cr = self.camera.ray(film_uv, [rng.next_f64(), rng.next_f64()]);
        let ray = Ray::with_t_max(
            cr.origin + cr.direction * cr.t_min,
            cr.direction,
            cr.t_max - cr.t_min,
        );
        let u = rng.next_f64();
        let mut wl = if self.transport == Transport::Rgb {
            // One wavelength in each channel's band; no density.
            SampledWavelengths::from_parts(
                std::array::from_fn(|j| RGB_WAVELENGTHS[j.min(2)]),
                [1.0; N],
            )
        } else {
            SampledWavelengths::<N>::sample(density, u)
        };
        let mut capped = false;
        let l = self.radiance(ray, &mut wl, &mut rng, &mut capped);
        (pos, wl, l, capped)
    }

    /// The samples per pixel of a render with `options`.
    fn spp_of(&self, options: &RenderOptions<'_>) -> u32 {
        options.spp.unwrap_or(self.spp)
    }

    /// Errors unless a render with `options` is within the [limits](self#limits):
    /// samples per pixel, paths in all, and memory (before the plan's pilot
    /// or anything else is allocated or traced).
    pub fn check_limits(&self, options: &RenderOptions<'_>) -> Result<()> {
        let spp = self.spp_of(options);
        if spp == 0 || spp > MAX_SPP {
            return Err(Error::invalid(
                "spp",
                format!("{spp} samples per pixel; expected 1 to {MAX_SPP}"),
            ));
        }
        let pixels = (self.width as u64).saturating_mul(self.height as u64);
        let paths = pixels.saturating_mul(u64::from(spp));
        if paths > MAX_PATHS {
            return Err(Error::invalid(
                "spp",
                format!(
                    "{} × {} pixels at {spp} samples per pixel is {paths} paths; \
                     a render traces at most 2^32 ({MAX_PATHS}); lower the samples or the film size",
                    self.width, self.height
                ),
            ));
        }
        let bins = options.spectral.map_or(0, |b| b.count);
        let threads = rayon::current_num_threads();
        let need = render_bytes(self.width, self.height, self.filter, bins, threads);
        let limit = options.max_memory.unwrap_or(DEFAULT_MEMORY_LIMIT);
        if need > limit {
            return Err(Error::invalid(
                "film",
                format!(
                    "film {} × {} with {bins} spectral bins needs {} ({need} bytes: film, tiles \
                     in flight on {threads} threads, developed images); the limit is {}",
                    self.width,
                    self.height,
                    format_bytes(need),
                    format_bytes(limit)
                ),
            ));
        }
        Ok(())
    }

    fn render_n<const N: usize>(
        &self,
        options: &RenderOptions<'_>,
        density: &WavelengthDensity,
    ) -> Result<(Film, RenderStats)> {
        self.check_limits(options)?;
        let spp = self.spp_of(options);
        let seed = options.seed.unwrap_or(self.seed);
        let mut film = Film::new(self.width, self.height, self.filter)?;
        if let Some(bins) = options.spectral {
            film = film.with_spectral(bins)?;
        }
        let spectral = options.spectral.is_some();
        let tiles: Vec<(usize, usize)> = (0..self.height.div_ceil(TILE))
            .flat_map(|ty| (0..self.width.div_ceil(TILE)).map(move |tx| (tx * TILE, ty * TILE)))
            .collect();
        let done = std::sync::atomic::AtomicUsize::new(0);
        if let Some(report) = options.progress {
            report(0, tiles.len());
        }
        let mut stats = RenderStats::default();
        // Batches of tiles in flight, merged in tile order after each: the
        // blocks held at once are bounded, and the sums are added in the
        // same order whatever the number of threads.
        let batch = (rayon::current_num_threads() * TILES_PER_THREAD).max(1);
        for chunk in tiles.chunks(batch) {
            let blocks: Vec<(FilmBlock, RenderStats)> = chunk
                .par_iter()
                .map(|&(x0, y0)| {
                    let (w, h) = (TILE.min(self.width - x0), TILE.min(self.height - y0));
                    let mut block = film.block(x0, y0, w, h);
                    let mut stats = RenderStats::default();
                    for y in y0..y0 + h {
                        for x in x0..x0 + w {
                            for s in 0..spp {
                                let index =
                                    ((y * self.width + x) as u64) * u64::from(spp) + u64::from(s);
                                let (pos, wl, l, capped) =
                                    self.sample::<N>(x, y, index, seed, density);
                                stats.capped_paths += u64::from(capped);
                                let xyz = self.tristimulus(&wl, &l);
                                let added = if spectral {
                                    // Each wavelength's share of `estimate`:
                                    // L/(N p), nothing where p = 0 (as after
                                    // terminate_secondary).
                                    let n = N as f64;
                                    let pdf = wl.pdf();
                                    let values: [f64; N] = std::array::from_fn(|j| {
                                        if pdf[j] > 0.0 {
                                            l[j] / (n * pdf[j])
                                        } else {
                                            0.0
                                        }
                                    });
                                    block.add_spectral(pos, xyz, wl.lambda(), &values)
                                } else {
                                    block.add(pos, xyz)
                                };
                                stats.dropped_samples += u64::from(!added);
                            }
                        }
                    }
                    if let Some(report) = options.progress {
                        let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                        report(n, tiles.len());
                    }
                    (block, stats)
                })
                .collect();
            for (b, s) in &blocks {
                film.merge(b);
                stats.capped_paths += s.capped_paths;
                stats.dropped_samples += s.dropped_samples;
            }
        }
        film.check_finite()?;
        Ok((film, stats))
    }
}

/// What a render met that its image does not show.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
struct RenderStats {
    capped_paths: u64,
    dropped_samples: u64,
}

/// How many wavelengths each path carries and where they are drawn from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wavelengths {
    /// Chosen from the scene's spectra and a pilot render (see
    /// [`super::plan`]).
    #[default]
    Adaptive,
    /// A fixed count (1, 2, 4, 8 or 16) from a fixed density.
    Fixed {
        /// Wavelengths per path.
        count: usize,
        /// The density they are drawn from.
        density: DensityChoice,
    },
}

/// A wavelength density to draw from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DensityChoice {
    /// pbrt-v4's visible density (Mitsuba 3 draws from the same).
    Visible,
    /// ∝ the scene's emission times x̄ + ȳ + z̄, with a defensive share of
    /// the visible density (see [`super::plan`]).
    Emission,
}

/// How a render sampled wavelengths.
#[derive(Debug, Clone)]
pub struct Plan {
    /// "visible" or "emission".
    pub density_name: &'static str,
    /// The density.
    pub density: WavelengthDensity,
    /// Wavelengths per path.
    pub wavelengths: usize,
    /// The chosen candidate's noise W measured by the pilot render
    /// (adaptive plans only).
    pub pilot_noise: Option<f64>,
    /// V(p, n) of the lights' spectrum at the chosen density and count
    /// ([`super::plan::spectral_variance`]; `None` in an RGB render).
    pub spectral_variance: Option<f64>,
    /// Whether some material is dispersive (paths through it keep only
    /// their hero wavelength from there on).
    pub dispersive: bool,
    /// How many paths [`MAX_DEPTH`] cut short (the scene asked for deeper
    /// ones): 0 from [`World::plan`], counted by a render.
    pub capped_paths: u64,
    /// How many samples were dropped as not finite (they add nothing to
    /// the film): 0 from [`World::plan`], counted by a render.
    pub dropped_samples: u64,
}

impl Plan {
    fn with_stats(self, stats: RenderStats) -> Plan {
        Plan {
            capped_paths: stats.capped_paths,
            dropped_samples: stats.dropped_samples,
            ..self
        }
    }
}

/// How to render: [`World::render_with`].
#[derive(Default)]
pub struct RenderOptions<'a> {
    /// Samples per pixel (the scene's when `None`).
    pub spp: Option<u32>,
    /// The seed of the sample streams (the scene's when `None`).
    pub seed: Option<u64>,
    /// Called with (0, tiles in all) before the first tile and after each
    /// tile with (tiles done, tiles in all), from the worker threads.
    pub progress: Option<&'a (dyn Fn(usize, usize) + Sync)>,
    /// Also accumulate a spectrum per pixel in these bins
    /// ([`Film::with_spectral`]; read it with [`Film::spectral`]).
    pub spectral: Option<super::film::SpectralBins>,
    /// How many wavelengths per path, from which density.
    pub wavelengths: Wavelengths,
    /// The most bytes the render may hold ([`super::film::render_bytes`]);
    /// [`super::film::DEFAULT_MEMORY_LIMIT`] (4 GiB) when `None`.
    pub max_memory: Option<u64>,
}

/// How many lights' spectra [`Emitted`] evaluates once per path.
const CACHED_LIGHTS: usize = 8;

/// The lights' emitted spectra at one path's wavelengths: the first
/// [`CACHED_LIGHTS`] evaluated once when the path starts (a path asks for
/// them at every bounce), the rest when asked.
struct Emitted<'a, const N: usize> {
    lights: &'a [Light],
    lambdas: &'a [f64; N],
    cached: [[f64; N]; CACHED_LIGHTS],
}

impl<'a, const N: usize> Emitted<'a, N> {
    #[inline]
    fn new(lights: &'a [Light], lambdas: &'a [f64; N]) -> Self {
        let mut cached = [[0.0; N]; CACHED_LIGHTS];
        for (c, light) in cached.iter_mut().zip(lights) {
            *c = light.spectrum().eval_all(lambdas);
        }
        Emitted {
            lights,
            lambdas,
            cached,
        }
    }

    /// Light `k`'s radiance or intensity at the path's wavelengths.
    #[inline]
    fn of(&self, k: usize) -> [f64; N] {
        match self.cached.get(k) {
            Some(c) => *c,
            None => self.lights[k].spectrum().eval_all(self.lambdas),
        }
    }
}

/// The power heuristic (β = 2) weight of the strategy with pdf `a`.
fn power(a: f64, b: f64) -> f64 {
    if a == 0.0 {
        return 0.0;
    }
    let (a2, b2) = (a * a, b * b);
    a2 / (a2 + b2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::scene::{AreaEmitter, Bsdf, Shape, SpectrumValue, Transform};

    /// A closed white box (albedo 1, no roulette before 100,000 bounces,
    /// unlimited depth) ends every path at the cap and says how many.
    #[test]
    fn a_closed_white_box_without_roulette_ends_at_the_depth_cap() {
        let mut scene = Scene::default();
        scene.integrator.max_depth = -1;
        scene.integrator.rr_depth = 100_000;
        scene.sensor.film.width = 2;
        scene.sensor.film.height = 2;
        scene.sensor.sample_count = 1;
        scene.shapes.push(Shape {
            kind: ShapeKind::Sphere {
                center: [0.0; 3],
                radius: 1.0,
            },
            to_world: Transform::IDENTITY,
            flip_normals: true,
            bsdf: Bsdf::Diffuse {
                reflectance: SpectrumValue::Uniform(1.0),
            },
            emitter: Some(AreaEmitter {
                radiance: SpectrumValue::Uniform(1.0),
            }),
            id: None,
        });
        let world = World::new(&scene).unwrap();
        let options = RenderOptions {
            wavelengths: Wavelengths::Fixed {
                count: 4,
                density: DensityChoice::Visible,
            },
            ..RenderOptions::default()
        };
        let (film, plan) = world.render_reported(&options).unwrap();
        assert_eq!(plan.capped_paths, 4);
        assert_eq!(plan.dropped_samples, 0);
        // Each path gathered about one unit of emission per segment.
        let y = film.xyz()[0].y;
        assert!(y > 100.0 && y.is_finite(), "{y}");
        // The scene's own max_depth of exactly the cap is not "capped".
        scene.integrator.max_depth = MAX_DEPTH as i32;
        let (_, plan) = World::new(&scene)
            .unwrap()
            .render_reported(&options)
            .unwrap();
        assert_eq!(plan.capped_paths, 0);
    }

    /// Tiles rendered in batches of 4 per thread merge in tile order: one
    /// thread (batches of 4 of the 9 tiles) and three (one batch of 9)
    /// give the same image bit for bit.
    #[test]
    fn batched_tiles_give_the_same_image_whatever_the_threads() {
        let mut scene = Scene::default();
        scene.integrator.max_depth = 3;
        scene.sensor.film.width = 40;
        scene.sensor.film.height = 40;
        scene.sensor.sample_count = 2;
        scene.shapes.push(Shape {
            kind: ShapeKind::Sphere {
                center: [0.0; 3],
                radius: 1.0,
            },
            to_world: Transform::IDENTITY,
            flip_normals: true,
            bsdf: Bsdf::Diffuse {
                reflectance: SpectrumValue::Uniform(0.5),
            },
            emitter: Some(AreaEmitter {
                radiance: SpectrumValue::Uniform(1.0),
            }),
            id: None,
        });
        let world = World::new(&scene).unwrap();
        let render = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let options = RenderOptions {
                wavelengths: Wavelengths::Fixed {
                    count: 4,
                    density: DensityChoice::Visible,
                },
                ..RenderOptions::default()
            };
            pool.install(|| world.render_with(&options)).unwrap().xyz()
        };
        let (one, three) = (render(1), render(3));
        assert!(one.iter().any(|p| p.y > 0.0));
        for (a, b) in one.iter().zip(&three) {
            assert_eq!(
                [a.x.to_bits(), a.y.to_bits(), a.z.to_bits()],
                [b.x.to_bits(), b.y.to_bits(), b.z.to_bits()]
            );
        }
    }

    /// Limits a hand-built scene meets where the loader is not there to
    /// check: spp, paths, memory, and emission (negative or beyond 1e30).
    #[test]
    fn renders_beyond_the_limits_are_errors_before_rendering() {
        let mut scene = Scene::default();
        scene.sensor.film.width = 4;
        scene.sensor.film.height = 4;
        let world = World::new(&scene).unwrap();
        let with = |spp: u32, max_memory: Option<u64>| RenderOptions {
            spp: Some(spp),
            max_memory,
            ..RenderOptions::default()
        };
        let e = world.render_with(&with(MAX_SPP + 1, None)).unwrap_err();
        assert!(e.to_string().contains("1048577 samples per pixel"), "{e}");
        let e = world.render_with(&with(0, None)).unwrap_err();
        assert!(e.to_string().contains("expected 1 to"), "{e}");
        let e = world.render_with(&with(1, Some(1000))).unwrap_err();
        assert!(e.to_string().contains("the limit is 1000 B"), "{e}");
        scene.sensor.film.width = 1 << 14;
        scene.sensor.film.height = 1 << 14;
        let e = World::new(&scene)
            .unwrap()
            .render_with(&with(MAX_SPP, Some(u64::MAX)))
            .unwrap_err();
        assert!(e.to_string().contains("at most 2^32"), "{e}");
        scene.sensor.film.width = 4;
        scene.sensor.film.height = 4;
        for (v, says) in [(1e31, "up to 1e30"), (-25.0, "cannot be negative")] {
            scene.emitters = vec![Emitter::Point {
                position: [0.0; 3],
                intensity: SpectrumValue::Uniform(v),
            }];
            let e = World::new(&scene).err().expect("refused").to_string();
            assert!(e.contains("emitter 1") && e.contains(says), "{e}");
        }
    }

    /// A closed diffuse sphere of albedo `rho` emitting Y = 1 everywhere,
    /// seen from its centre, rendered at 8 × 8 pixels and 64 spp; the mean
    /// Y over the pixels and its standard error.
    fn glowing_sphere(rho: f64, max_depth: i32, seed: u64) -> (f64, f64, Film) {
        let mut scene = Scene::default();
        scene.integrator.max_depth = max_depth;
        scene.sensor.film.width = 8;
        scene.sensor.film.height = 8;
        scene.sensor.sample_count = 64;
        scene.sensor.to_world = Transform::IDENTITY;
        scene.shapes.push(Shape {
            kind: ShapeKind::Sphere {
                center: [0.0; 3],
                radius: 1.0,
            },
            to_world: Transform::IDENTITY,
            flip_normals: true,
            bsdf: Bsdf::Diffuse {
                reflectance: SpectrumValue::Uniform(rho),
            },
            // A constant spectral radiance of 1 is Y = 1.
            emitter: Some(AreaEmitter {
                radiance: SpectrumValue::Spectrum(vec![(360.0, 1.0), (830.0, 1.0)]),
            }),
            id: None,
        });
        let world = World::new(&scene).unwrap();
        let film = world.render(None, Some(seed)).unwrap();
        let ys: Vec<f64> = film.xyz().iter().map(|p| p.y).collect();
        let n = ys.len() as f64;
        let mean = ys.iter().sum::<f64>() / n;
        let sd = (ys.iter().map(|y| (y - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        (mean, sd / n.sqrt(), film)
    }

    /// Inside a closed diffuse sphere of albedo ρ emitting L_e everywhere,
    /// the radiance is L_e/(1 − ρ) in every direction (the Neumann series);
    /// paths of at most k segments see L_e (1 + ρ + … + ρ^(k−1)). Each
    /// pixel averages 64 paths; the pixels' spread gives the standard error
    /// of the mean, held to 5 standard errors (fixed seeds).
    #[test]
    fn the_inside_of_a_glowing_sphere_has_radiance_le_over_one_minus_rho() {
        let rho = 0.5;
        let (mean, se, film) = glowing_sphere(rho, -1, 3);
        let want = 1.0 / (1.0 - rho);
        assert!(
            (mean - want).abs() <= 5.0 * se,
            "mean Y {mean} ± {se} vs {want}"
        );
        // The same seed gives the same image.
        let (_, _, again) = glowing_sphere(rho, -1, 3);
        assert_eq!(film.xyz(), again.xyz());
        // Mitsuba's max_depth: 1 is the emitter alone, 2 adds one bounce,
        // 0 renders nothing.
        for (depth, want) in [(1, 1.0), (2, 1.0 + rho), (3, 1.0 + rho + rho * rho)] {
            let (mean, se, _) = glowing_sphere(rho, depth, 5);
            assert!(
                (mean - want).abs() <= 5.0 * se,
                "max_depth {depth}: {mean} ± {se} vs {want}"
            );
        }
        let (mean, _, _) = glowing_sphere(rho, 0, 5);
        assert_eq!(mean, 0.0);
    }

    /// Mean Y over the pixels of `scene` and its standard error (the
    /// pixels' spread over √n), rendered at its own settings.
    fn mean_y(scene: &Scene, seed: u64) -> (f64, f64) {
        mean_y_in(scene, seed, Transport::Spectral)
    }

    /// [`mean_y`] rendered in `transport`.
    fn mean_y_in(scene: &Scene, seed: u64, transport: Transport) -> (f64, f64) {
        let film = World::with_transport(scene, transport)
            .unwrap()
            .render(None, Some(seed))
            .unwrap();
        mean_and_se_of_y(&film)
    }

    /// Mean Y over the pixels of `film` and its standard error.
    fn mean_and_se_of_y(film: &Film) -> (f64, f64) {
        let ys: Vec<f64> = film.xyz().iter().map(|p| p.y).collect();
        let n = ys.len() as f64;
        let mean = ys.iter().sum::<f64>() / n;
        let sd = (ys.iter().map(|y| (y - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        (mean, sd / n.sqrt())
    }

    /// [`plane_scene`] at height 5, 30° field, under a uniform sky of Y = 2.
    fn sky_plane_scene(rho: f64) -> Scene {
        let mut scene = plane_scene(rho, 5.0, 30.0);
        scene.emitters.push(Emitter::Constant {
            radiance: SpectrumValue::Uniform(2.0),
        });
        scene
    }

    /// A Lambertian square of albedo `rho` and half-width 10 in the z = 0
    /// plane, facing +z, seen straight down from height `d` by a 16 × 16
    /// pinhole camera (box filter) whose view covers [−a, a]² of it,
    /// a = d·tan(fov/2).
    fn plane_scene(rho: f64, d: f64, fov_deg: f64) -> Scene {
        let mut scene = Scene::default();
        scene.sensor.film.width = 16;
        scene.sensor.film.height = 16;
        scene.sensor.film.filter = crate::render::scene::Filter::Box;
        scene.sensor.sample_count = 16;
        scene.sensor.fov_deg = fov_deg;
        scene.sensor.fov_axis = crate::render::scene::FovAxis::X;
        scene.sensor.to_world =
            Transform::look_at([0.0, 0.0, d], [0.0; 3], [0.0, 1.0, 0.0]).unwrap();
        scene.shapes.push(Shape {
            kind: ShapeKind::Rectangle,
            to_world: Transform::scale([10.0, 10.0, 1.0]),
            flip_normals: false,
            bsdf: Bsdf::Diffuse {
                reflectance: SpectrumValue::Uniform(rho),
            },
            emitter: None,
            id: None,
        });
        scene
    }

    /// Under a uniform environment of radiance L, a Lambertian plane that
    /// sees nothing but the sky has radiance ρL (∫ ρ/π L cos dω = ρL). The
    /// environment's Y is 2 (a `constant` emitter of value 2 is D65 with
    /// Y = 2), so every pixel should read 2ρ; held to 5 standard errors.
    #[test]
    fn a_lambertian_plane_under_a_uniform_sky_has_radiance_rho_l() {
        let rho = 0.6;
        let mut scene = sky_plane_scene(rho);
        let (mean, se) = mean_y(&scene, 1);
        let want = 2.0 * rho;
        assert!((mean - want).abs() <= 5.0 * se, "{mean} ± {se} vs {want}");
        assert!(se < 0.01 * want, "the test should resolve 1 %: se {se}");
        // Looking up, the camera sees the sky itself: Y = 2 exactly (no
        // spectral noise at the hero wavelengths of a Y-normalised D65
        // would make it inexact; the estimate is within 5 se).
        scene.shapes.clear();
        let (sky, se) = mean_y(&scene, 2);
        assert!((sky - 2.0).abs() <= 5.0 * se, "{sky} ± {se}");
    }

    /// A point light of intensity I at height h over a Lambertian plane
    /// gives it radiance ρ I cos³θ / (π h²), so a pixel seeing the square
    /// [x₁, x₂] × [y₁, y₂] of it reads ρ I Ω / (π (x₂ − x₁)(y₂ − y₁)), Ω the
    /// solid angle that square subtends at the light (the corner sum of
    /// atan(x y / (h √(x² + y² + h²)))). The light is D65 with Y = 3. The
    /// residuals from that map give the standard error of their mean (the
    /// only noise is the spectral estimate's), held to 5 standard errors,
    /// and every pixel lies within 6 of its own.
    #[test]
    fn a_point_light_lights_a_plane_as_the_inverse_square_law_says() {
        let (rho, d, fov, h) = (0.5, 4.0, 40.0f64, 1.5);
        let mut scene = plane_scene(rho, d, fov);
        scene.emitters.push(Emitter::Point {
            position: [0.0, 0.0, h],
            intensity: SpectrumValue::Uniform(3.0),
        });
        let a = d * (fov.to_radians() / 2.0).tan();
        let n = scene.sensor.film.width as usize;
        let corner = |x: f64, y: f64| (x * y / (h * (x * x + y * y + h * h).sqrt())).atan();
        let edge = |i: usize| -a + 2.0 * a * i as f64 / n as f64;
        // The map is symmetric in x and in y, so the film's orientation
        // does not matter.
        let want: Vec<f64> = (0..n * n)
            .map(|k| {
                let (x1, x2, y1, y2) = (edge(k % n), edge(k % n + 1), edge(k / n), edge(k / n + 1));
                let omega = corner(x2, y2) - corner(x1, y2) - corner(x2, y1) + corner(x1, y1);
                rho * 3.0 * omega / (PI * (x2 - x1) * (y2 - y1))
            })
            .collect();
        let check = |scene: &Scene, label: &str| {
            let film = World::new(scene).unwrap().render(None, Some(3)).unwrap();
            let r: Vec<f64> = film.xyz().iter().zip(&want).map(|(p, w)| p.y - w).collect();
            let m = r.len() as f64;
            let mean = r.iter().sum::<f64>() / m;
            let sd = (r.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (m - 1.0)).sqrt();
            assert!(
                mean.abs() <= 5.0 * sd / m.sqrt(),
                "{label}: mean residual {mean}, sd {sd}"
            );
            let typical = want.iter().sum::<f64>() / m;
            assert!(
                sd < 0.02 * typical,
                "{label}: the test should resolve 2 % per pixel: sd {sd} for {typical}"
            );
            assert!(
                r.iter().all(|v| v.abs() <= 6.0 * sd),
                "{label}: a pixel is off"
            );
        };
        check(&scene, "point");
        // A spot light whose beam covers the whole view is the point light.
        scene.emitters[0] = Emitter::Spot {
            to_world: Transform::look_at([0.0, 0.0, h], [0.0; 3], [0.0, 1.0, 0.0]).unwrap(),
            intensity: SpectrumValue::Uniform(3.0),
            cutoff_angle_deg: 80.0,
            beam_width_deg: 70.0,
        };
        check(&scene, "spot");
        // Pointing away, it lights nothing.
        scene.emitters[0] = Emitter::Spot {
            to_world: Transform::look_at([0.0, 0.0, h], [0.0, 0.0, 2.0 * h], [0.0, 1.0, 0.0])
                .unwrap(),
            intensity: SpectrumValue::Uniform(3.0),
            cutoff_angle_deg: 80.0,
            beam_width_deg: 70.0,
        };
        assert_eq!(mean_y(&scene, 3).0, 0.0);
    }

    /// The spot light's falloff: 1 inside the beam, 0 beyond the cutoff,
    /// linear in angle between (Mitsuba's `spot`).
    #[test]
    fn the_spot_falloff_is_linear_in_angle() {
        let (cutoff, beam) = (30f64.to_radians(), 20f64.to_radians());
        let f = |deg: f64| {
            Light::spot_falloff(
                deg.to_radians().cos(),
                cutoff.cos(),
                beam.cos(),
                cutoff,
                beam,
            )
        };
        assert_eq!(f(0.0), 1.0);
        assert_eq!(f(19.0), 1.0);
        assert!((f(25.0) - 0.5).abs() < 1e-12);
        assert_eq!(f(31.0), 0.0);
        assert_eq!(f(120.0), 0.0);
    }

    /// A white furnace for every BSDF: a unit sphere of the material under
    /// a uniform sky of Y = 1, filling the view of a 12 × 12 camera. A
    /// convex object sees only the sky, so a lossless material (a white
    /// Lambertian, a perfect mirror, clear glass: light refracted in comes
    /// out again) is invisible, Y = 1, and any other returns at most 1.
    /// Each pixel averages 32 paths; the pixels' spread gives the standard
    /// error, held to 5 of them. Plastic may exceed 1 by its F_dr fit's
    /// error (the material tests measure 1.0014 ± 0.0006 at R = 1), allowed
    /// 0.01.
    #[test]
    fn a_furnace_hides_lossless_materials_and_no_material_makes_light() {
        use crate::render::scene::{ConductorIor, Ior, MicrofacetDistribution, Roughness};
        let u = SpectrumValue::Uniform;
        let air = Ior::Constant(1.000277);
        let cases: Vec<(&str, Bsdf, bool, f64)> = vec![
            (
                "diffuse ρ = 1",
                Bsdf::Diffuse {
                    reflectance: u(1.0),
                },
                true,
                0.0,
            ),
            (
                "twosided diffuse ρ = 1",
                Bsdf::TwoSided(Box::new(Bsdf::Diffuse {
                    reflectance: u(1.0),
                })),
                true,
                0.0,
            ),
            (
                "conductor η = 0, k = 1",
                Bsdf::Conductor {
                    ior: ConductorIor::default(),
                    specular_reflectance: u(1.0),
                },
                true,
                0.0,
            ),
            (
                "dielectric 1.5",
                Bsdf::Dielectric {
                    int_ior: Ior::Constant(1.5),
                    ext_ior: air.clone(),
                    specular_reflectance: u(1.0),
                    specular_transmittance: u(1.0),
                },
                true,
                0.0,
            ),
            (
                "conductor Au",
                Bsdf::Conductor {
                    ior: ConductorIor::Named("Au".into()),
                    specular_reflectance: u(1.0),
                },
                false,
                0.0,
            ),
            (
                "roughconductor GGX 0.3, η = 0, k = 1",
                Bsdf::RoughConductor {
                    distribution: MicrofacetDistribution::Ggx,
                    alpha: Roughness::Isotropic(0.3),
                    ior: ConductorIor::default(),
                    specular_reflectance: u(1.0),
                    sample_visible: true,
                },
                false,
                0.0,
            ),
            (
                "plastic, white base",
                Bsdf::Plastic {
                    diffuse_reflectance: u(1.0),
                    specular_reflectance: u(1.0),
                    int_ior: Ior::Constant(1.49),
                    ext_ior: air.clone(),
                    nonlinear: false,
                },
                false,
                0.01,
            ),
            (
                "roughplastic Beckmann 0.3, white base",
                Bsdf::RoughPlastic {
                    distribution: MicrofacetDistribution::Beckmann,
                    alpha: 0.3,
                    diffuse_reflectance: u(1.0),
                    specular_reflectance: u(1.0),
                    int_ior: Ior::Constant(1.49),
                    ext_ior: air.clone(),
                    nonlinear: false,
                    sample_visible: true,
                },
                false,
                0.01,
            ),
        ];
        for ((name, bsdf, lossless, slack), transport) in cases
            .into_iter()
            .flat_map(|c| [(c.clone(), Transport::Spectral), (c, Transport::Rgb)])
        {
            let mut scene = Scene::default();
            scene.sensor.film.width = 12;
            scene.sensor.film.height = 12;
            scene.sensor.sample_count = 32;
            scene.sensor.fov_deg = 20.0;
            scene.sensor.fov_axis = crate::render::scene::FovAxis::X;
            scene.sensor.to_world =
                Transform::look_at([0.0, 0.0, 4.0], [0.0; 3], [0.0, 1.0, 0.0]).unwrap();
            scene.shapes.push(Shape {
                kind: ShapeKind::Sphere {
                    center: [0.0; 3],
                    radius: 1.0,
                },
                to_world: Transform::IDENTITY,
                flip_normals: false,
                bsdf,
                emitter: None,
                id: None,
            });
            scene.emitters.push(Emitter::Constant { radiance: u(1.0) });
            let (mean, se) = mean_y_in(&scene, 9, transport);
            let name = format!("{name} ({transport:?})");
            println!("furnace {name}: Y = {mean:.4} ± {se:.4}");
            if lossless {
                assert!(
                    (mean - 1.0).abs() <= 5.0 * se,
                    "{name}: Y {mean} ± {se}, want 1"
                );
            } else {
                assert!(
                    mean <= 1.0 + 5.0 * se + slack,
                    "{name}: Y {mean} ± {se} > 1"
                );
                assert!(mean > 0.3, "{name}: Y {mean} is implausibly dark");
            }
        }
    }

    /// In RGB transport a neutral scene carries (c, c, c) on every path, so
    /// every pixel has D65's chromaticity exactly (no colour noise), and
    /// the plane under the sky still reads 2ρ.
    #[test]
    fn rgb_transport_has_no_colour_noise_and_the_same_mean() {
        let rho = 0.6;
        let scene = sky_plane_scene(rho);
        let world = World::with_transport(&scene, Transport::Rgb).unwrap();
        let film = world.render(None, Some(1)).unwrap();
        let (mean, se) = mean_and_se_of_y(&film);
        assert!((mean - 2.0 * rho).abs() <= 5.0 * se, "{mean} ± {se}");
        for p in film.xyz() {
            let sum = p.x + p.y + p.z;
            let (x, y) = (p.x / sum, p.y / sum);
            // sRGB's white, through the film's matrices (1e-12: f64
            // rounding of two 3 × 3 products).
            assert!(
                (x - 0.3127).abs() < 1e-12 && (y - 0.3290).abs() < 1e-12,
                "{x} {y}"
            );
        }
    }

    /// The adaptive plan does not hang on the pilot's seed where one choice
    /// is clearly good: on the smooth Cornell box (in chart four 8 visible
    /// wavelengths tie with 4 emission-density ones for the least error at
    /// equal time) every seed picks 8 visible, and under FL11 every seed
    /// picks the emission density (its
    /// counts are within about 20 % of each other in the pilot's estimate,
    /// so the count may vary). With the mean squared pair difference as
    /// the estimate, which a rare bright path dominates, 5 of 12 seeds
    /// picked something else on the smooth box.
    #[test]
    fn the_adaptive_plan_is_steady_across_pilot_seeds() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("python-check/scenes");
        let params = [
            ("resx".to_string(), "128".to_string()),
            ("resy".to_string(), "128".to_string()),
        ];
        for (scene, density, count) in [
            ("cornell-box.xml", "visible", Some(8)),
            ("cornell-box-spectral.xml", "emission", None),
        ] {
            let (scene_data, _) =
                crate::render::mitsuba::load_with_params(&dir.join(scene), &params).unwrap();
            let world = World::new(&scene_data).unwrap();
            for seed in 1..=12 {
                let plan = world.plan(Wavelengths::Adaptive, seed).unwrap();
                assert_eq!(plan.density_name, density, "{scene}, seed {seed}");
                if let Some(n) = count {
                    assert_eq!(plan.wavelengths, n, "{scene}, seed {seed}");
                }
            }
        }
    }

    /// An RGB world plans three channels, and refuses what needs
    /// wavelengths: a fixed count, a spectral film.
    #[test]
    fn rgb_transport_refuses_wavelength_options() {
        let scene = plane_scene(0.5, 5.0, 30.0);
        let world = World::with_transport(&scene, Transport::Rgb).unwrap();
        let plan = world.plan(Wavelengths::Adaptive, 0).unwrap();
        assert_eq!((plan.density_name, plan.wavelengths), ("rgb", 3));
        let fixed = Wavelengths::Fixed {
            count: 4,
            density: DensityChoice::Visible,
        };
        let e = world.plan(fixed, 0).unwrap_err().to_string();
        assert!(e.contains("RGB"), "{e}");
        let options = RenderOptions {
            spectral: Some(crate::render::film::SpectralBins::new(400.0, 700.0, 3).unwrap()),
            ..RenderOptions::default()
        };
        let e = world.render_with(&options).unwrap_err().to_string();
        assert!(e.contains("spectral film"), "{e}");
    }
}
