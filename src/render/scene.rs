//! The renderer's native scene description: plain data, with serde
//! `Serialize`/`Deserialize` under the `serde` feature, so a scene can be
//! written by hand as JSON or produced from a Mitsuba 3 XML file by
//! [`super::mitsuba`].
//!
//! A [`Scene`] holds one [`Integrator`], one [`Sensor`] (camera, film,
//! reconstruction filter and sample count), the [`Shape`]s, each with its
//! [`Bsdf`] by value and an optional [`AreaEmitter`], and the [`Emitter`]s
//! that are not shapes (point, spot and constant lights).
//!
//! # Conventions
//! Every default is Mitsuba 3's documented default for the same parameter,
//! so a Mitsuba scene that leaves a parameter out means the same thing here;
//! each field names its default and the Mitsuba source that sets it. Like
//! Mitsuba's XML format (and unlike the rest of this library), angles are in
//! degrees, and every field holding one says so in its name (`fov_deg`).
//! Lengths are in scene units; wavelengths in nm; temperatures in K.
//!
//! Transforms are 4×4 matrices acting on column vectors, stored row-major
//! ([`Transform`]); `to_world` maps an object's local space to world space.
//!
//! A [`SpectrumValue`] means what Mitsuba 3's spectral variants make of the
//! same value in the same place; the field it sits in says which of three
//! contexts applies:
//! - a *reflectance* (`reflectance`, `diffuse_reflectance`,
//!   `specular_reflectance`, `specular_transmittance`): an RGB triple is
//!   upsampled to a bounded reflectance spectrum (values in [0, 1]);
//! - an *unbounded* quantity (`eta`, `k` of a conductor, a dispersive IOR):
//!   an RGB triple is upsampled without the [0, 1] bound;
//! - an *illuminant* (`radiance`, `intensity` of an emitter): Mitsuba 3
//!   multiplies the value by the CIE D65 illuminant, normalised so that D65
//!   gives sRGB (1, 1, 1): `Uniform(v)` is v·D65, `Rgb` is the upsampled
//!   reflectance spectrum times D65, while a `Spectrum` list of λ:value pairs
//!   or a `File` is spectral radiance (W·m⁻²·sr⁻¹·nm⁻¹) as given, 0
//!   outside its wavelengths (the loader reads `<spectrum value="v">` as
//!   such a list, constant over 360–830 nm: equal-energy white in an
//!   emitter, as in Mitsuba 3.9.1); `Blackbody` is Planck's law
//!   (W·m⁻²·sr⁻¹·nm⁻¹) times its scale, not normalised.
//!
//! # References
//! - W. Jakob, S. Speierer, N. Roussel, M. Nimier-David, D. Vicini,
//!   T. Zeltner, B. Nicolet, M. Crespo, V. Leroy, Z. Zhang (2022), *Mitsuba 3
//!   renderer*, <https://mitsuba-renderer.org>; plugin reference
//!   <https://mitsuba.readthedocs.io/en/latest/src/plugin_reference.html>.
//!   The defaults quoted below are from its sources (repository
//!   `mitsuba-renderer/mitsuba3`): `src/render/sensor.cpp` (`parse_fov`,
//!   clip planes, focus distance), `src/sensors/thinlens.cpp`,
//!   `src/films/hdrfilm.cpp`, `src/rfilters/gaussian.cpp`,
//!   `src/samplers/independent.cpp`, `src/integrators/path.cpp`,
//!   `src/bsdfs/{diffuse,conductor,roughconductor,plastic,roughplastic,dielectric}.cpp`,
//!   `include/mitsuba/render/ior.h` (named IORs), `src/emitters/{point,spot,constant,area}.cpp`,
//!   `src/shapes/sphere.cpp` and `src/core/xml.cpp` (the XML semantics).
//! - T. Duff, J. Burgess, P. Christensen, C. Hery, A. Kensler, M. Liani,
//!   R. Villemin (2017), *Building an orthonormal basis, revisited*, JCGT
//!   6(1), 1–8: the basis [`Transform::look_at`] falls back on, as Mitsuba's
//!   `coordinate_system`.

use std::ops::Mul;
use std::path::PathBuf;

use nalgebra::Matrix4;

/// A whole scene: how to integrate, what sees it, what is in it.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Scene {
    /// The light-transport settings (Mitsuba's `<integrator type="path">`).
    pub integrator: Integrator,
    /// The camera, its film and its sampler.
    pub sensor: Sensor,
    /// The surfaces, each with its BSDF and optional area light.
    pub shapes: Vec<Shape>,
    /// The lights that are not shapes.
    pub emitters: Vec<Emitter>,
}

impl Scene {
    /// Every file the scene refers to, in the order the scene lists them,
    /// each once: the OBJ meshes ([`ShapeKind::Obj`]) and the spectrum files
    /// ([`SpectrumValue::File`]) of emitters and materials, as the loader
    /// resolved them (relative to the scene file's directory). The scene
    /// file itself is not among them. A program that writes files next to a
    /// render uses this to refuse to overwrite one of its inputs.
    ///
    /// ```
    /// use std::path::PathBuf;
    /// use tristimulus::render::scene::{
    ///     AreaEmitter, Bsdf, Scene, Shape, ShapeKind, SpectrumValue, Transform,
    /// };
    /// let mesh = PathBuf::from("meshes/box.obj");
    /// let light = PathBuf::from("data/led.spd");
    /// let mut scene = Scene::default();
    /// for _ in 0..2 {
    ///     scene.shapes.push(Shape {
    ///         kind: ShapeKind::Obj { path: mesh.clone(), face_normals: false },
    ///         to_world: Transform::IDENTITY,
    ///         flip_normals: false,
    ///         bsdf: Bsdf::TwoSided(Box::new(Bsdf::default())),
    ///         emitter: Some(AreaEmitter { radiance: SpectrumValue::File(light.clone()) }),
    ///         id: None,
    ///     });
    /// }
    /// // Each file once, though two shapes name both.
    /// assert_eq!(scene.input_files(), [mesh, light]);
    /// ```
    pub fn input_files(&self) -> Vec<PathBuf> {
        let mut files = Vec::new();
        for shape in &self.shapes {
            if let ShapeKind::Obj { path, .. } = &shape.kind {
                files.push(path.clone());
            }
            bsdf_files(&shape.bsdf, &mut files);
            if let Some(e) = &shape.emitter {
                spectrum_file(&e.radiance, &mut files);
            }
        }
        for emitter in &self.emitters {
            match emitter {
                Emitter::Point { intensity, .. } | Emitter::Spot { intensity, .. } => {
                    spectrum_file(intensity, &mut files);
                }
                Emitter::Constant { radiance } => spectrum_file(radiance, &mut files),
            }
        }
        let mut seen = std::collections::HashSet::new();
        files.retain(|f| seen.insert(f.clone()));
        files
    }
}

/// Adds the file of `value` to `files`, if it is one.
fn spectrum_file(value: &SpectrumValue, files: &mut Vec<PathBuf>) {
    match value {
        SpectrumValue::File(path) => files.push(path.clone()),
        SpectrumValue::Uniform(_)
        | SpectrumValue::Rgb(_)
        | SpectrumValue::Spectrum(_)
        | SpectrumValue::Blackbody { .. } => {}
    }
}

/// Adds the spectrum files of an index of refraction to `files`.
fn ior_files(ior: &Ior, files: &mut Vec<PathBuf>) {
    match ior {
        Ior::Constant(_) => {}
        Ior::Dispersive(value) => spectrum_file(value, files),
    }
}

/// Adds the spectrum files of a conductor's index to `files`.
fn conductor_files(ior: &ConductorIor, files: &mut Vec<PathBuf>) {
    match ior {
        ConductorIor::Named(_) => {}
        ConductorIor::Explicit { eta, k } => {
            spectrum_file(eta, files);
            spectrum_file(k, files);
        }
    }
}

/// Adds the spectrum files of a material to `files`. Every variant is
/// matched by name, so that a new field is not forgotten here.
fn bsdf_files(bsdf: &Bsdf, files: &mut Vec<PathBuf>) {
    match bsdf {
        Bsdf::Diffuse { reflectance } => spectrum_file(reflectance, files),
        Bsdf::Conductor {
            ior,
            specular_reflectance,
        }
        | Bsdf::RoughConductor {
            ior,
            specular_reflectance,
            distribution: _,
            alpha: _,
            sample_visible: _,
        } => {
            conductor_files(ior, files);
            spectrum_file(specular_reflectance, files);
        }
        Bsdf::Plastic {
            diffuse_reflectance,
            specular_reflectance,
            int_ior,
            ext_ior,
            nonlinear: _,
        }
        | Bsdf::RoughPlastic {
            diffuse_reflectance,
            specular_reflectance,
            int_ior,
            ext_ior,
            distribution: _,
            alpha: _,
            nonlinear: _,
            sample_visible: _,
        } => {
            spectrum_file(diffuse_reflectance, files);
            spectrum_file(specular_reflectance, files);
            ior_files(int_ior, files);
            ior_files(ext_ior, files);
        }
        Bsdf::Dielectric {
            int_ior,
            ext_ior,
            specular_reflectance,
            specular_transmittance,
        } => {
            ior_files(int_ior, files);
            ior_files(ext_ior, files);
            spectrum_file(specular_reflectance, files);
            spectrum_file(specular_transmittance, files);
        }
        Bsdf::TwoSided(inner) => bsdf_files(inner, files),
    }
}

/// Path-tracing settings, as Mitsuba 3's `path` integrator takes them
/// (`src/integrators/path.cpp`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Integrator {
    /// The longest path, in segments: 1 renders directly visible emitters
    /// only, 2 adds direct lighting, and so on; −1 means no limit (Mitsuba's
    /// default).
    pub max_depth: i32,
    /// The depth from which Russian roulette may end a path (≥ 1; Mitsuba's
    /// default 5).
    pub rr_depth: u32,
    /// Whether directly visible emitters render black (default `false`).
    pub hide_emitters: bool,
}

impl Default for Integrator {
    /// Mitsuba's defaults: unlimited depth, roulette from depth 5, emitters
    /// visible.
    fn default() -> Self {
        Integrator {
            max_depth: -1,
            rr_depth: 5,
            hide_emitters: false,
        }
    }
}

/// The camera model.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum SensorKind {
    /// A pinhole camera (Mitsuba's `perspective`).
    Perspective,
    /// A thin lens with a circular aperture (Mitsuba's `thinlens`).
    ThinLens {
        /// The aperture radius in scene units (> 0; required in Mitsuba).
        aperture_radius: f64,
        /// The distance from the aperture to the plane in focus, in scene
        /// units; Mitsuba's default is `far_clip` (`src/render/sensor.cpp`;
        /// its thinlens docs say 0, but the code reads `far_clip`).
        focus_distance: f64,
    },
}

/// The image axis a field of view applies to (Mitsuba's `fov_axis`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum FovAxis {
    /// The horizontal axis (Mitsuba's default).
    #[default]
    X,
    /// The vertical axis.
    Y,
    /// The image diagonal.
    Diagonal,
    /// The shorter image side (`y` when width > height, else `x`).
    Smaller,
    /// The longer image side (`x` when width > height, else `y`).
    Larger,
}

/// A camera with its film and sampler.
///
/// Camera space, as in Mitsuba: the camera sits at the origin looking along
/// +z with +y up, and `to_world` places it (usually built with
/// [`Transform::look_at`]). A film position (u, v) ∈ [0, 1]², u to the right
/// and v down the image, is seen along the camera-space direction
/// ∝ ((1 − 2u)·t, (1 − 2v)·t / a, 1), where t = tan(½·[`Sensor::fov_x_deg`])
/// and a = width / height; camera +x is thus the image's left.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sensor {
    /// Pinhole or thin lens.
    pub kind: SensorKind,
    /// The field of view in degrees along `fov_axis`, in (0, 180).
    /// Mitsuba's default comes from its default 50 mm focal length on 35 mm
    /// film: a diagonal field of view of 2·atan(√(36² + 24²) / (2·50)) =
    /// 46.793°.
    pub fov_deg: f64,
    /// The axis `fov_deg` applies to (Mitsuba's default `x`; `diagonal` when
    /// the view is given as a focal length).
    pub fov_axis: FovAxis,
    /// The near clipping distance (> 0; Mitsuba's default 0.01).
    pub near_clip: f64,
    /// The far clipping distance (> `near_clip`; Mitsuba's default 10⁴).
    pub far_clip: f64,
    /// Camera-to-world, a rigid motion (Mitsuba rejects scale factors here).
    pub to_world: Transform,
    /// The image size, reconstruction filter and output format.
    pub film: Film,
    /// Samples per pixel (≥ 1; Mitsuba's default 4).
    pub sample_count: u32,
    /// The sampler's seed offset (Mitsuba's default 0).
    pub seed: u64,
}

/// The diagonal field of view in degrees of a lens of focal length
/// `focal_length_mm` on 35 mm film (36 × 24 mm), 2·atan(√(36² + 24²) / 2f),
/// as Mitsuba converts a `focal_length` (`parse_fov` in
/// `src/render/sensor.cpp`).
///
/// ```
/// use tristimulus::render::scene::fov_deg_from_focal_length_mm;
/// assert!((fov_deg_from_focal_length_mm(50.0) - 46.793).abs() < 1e-3);
/// ```
pub fn fov_deg_from_focal_length_mm(focal_length_mm: f64) -> f64 {
    2.0 * ((36.0f64 * 36.0 + 24.0 * 24.0).sqrt() / (2.0 * focal_length_mm))
        .atan()
        .to_degrees()
}

impl Default for Sensor {
    /// Mitsuba's default sensor: a perspective camera at the origin looking
    /// along +z, 50 mm focal length, the default film and 4 samples per pixel.
    fn default() -> Self {
        Sensor {
            kind: SensorKind::Perspective,
            fov_deg: fov_deg_from_focal_length_mm(50.0),
            fov_axis: FovAxis::Diagonal,
            near_clip: 1e-2,
            far_clip: 1e4,
            to_world: Transform::IDENTITY,
            film: Film::default(),
            sample_count: 4,
            seed: 0,
        }
    }
}

impl Sensor {
    /// The horizontal field of view in degrees, from `fov_deg`, `fov_axis`
    /// and the film's aspect ratio, as Mitsuba's `parse_fov` converts it.
    ///
    /// ```
    /// use tristimulus::render::scene::{Film, FovAxis, Sensor};
    /// let film = Film { width: 512, height: 256, ..Film::default() };
    /// let sensor = Sensor { fov_deg: 30.0, fov_axis: FovAxis::Smaller, film, ..Sensor::default() };
    /// // 30° across the 256 rows is 2·atan(2·tan 15°) = 56.37° across the 512 columns.
    /// assert!((sensor.fov_x_deg() - 56.3736).abs() < 1e-4);
    /// ```
    pub fn fov_x_deg(&self) -> f64 {
        let aspect = f64::from(self.film.width) / f64::from(self.film.height);
        let axis = match self.fov_axis {
            FovAxis::Smaller if aspect > 1.0 => FovAxis::Y,
            FovAxis::Smaller => FovAxis::X,
            FovAxis::Larger if aspect > 1.0 => FovAxis::X,
            FovAxis::Larger => FovAxis::Y,
            axis => axis,
        };
        let half_tan = (0.5 * self.fov_deg.to_radians()).tan();
        match axis {
            FovAxis::Y => 2.0 * (half_tan * aspect).atan().to_degrees(),
            FovAxis::Diagonal => {
                let width = 2.0 * half_tan / (1.0 + 1.0 / (aspect * aspect)).sqrt();
                2.0 * (0.5 * width).atan().to_degrees()
            }
            _ => self.fov_deg,
        }
    }
}

/// The image: its size, reconstruction filter and pixel format (Mitsuba's
/// `hdrfilm`, `src/films/hdrfilm.cpp`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Film {
    /// Width in pixels (≥ 1; Mitsuba's default 768).
    pub width: u32,
    /// Height in pixels (≥ 1; Mitsuba's default 576).
    pub height: u32,
    /// The pixel reconstruction filter (Mitsuba's default: Gaussian, σ = 0.5).
    pub filter: Filter,
    /// The channels written (Mitsuba's default `rgb`).
    pub pixel_format: PixelFormat,
    /// The number type written (Mitsuba's default `float16`).
    pub component_format: ComponentFormat,
}

impl Default for Film {
    /// Mitsuba's default film: 768 × 576, Gaussian filter, RGB, float16.
    fn default() -> Self {
        Film {
            width: 768,
            height: 576,
            filter: Filter::default(),
            pixel_format: PixelFormat::Rgb,
            component_format: ComponentFormat::Float16,
        }
    }
}

/// A pixel reconstruction filter, applied separably along x and y, with
/// offsets in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Filter {
    /// Weight 1 within half a pixel of the centre (Mitsuba's `box`, radius
    /// 0.5).
    Box,
    /// Mitsuba's windowed Gaussian: weight max(0, exp(−x²/2σ²) −
    /// exp(−r²/2σ²)) with radius r = 4σ (`src/rfilters/gaussian.cpp`).
    Gaussian {
        /// The standard deviation σ in pixels (> 0; Mitsuba's default 0.5).
        stddev: f64,
    },
}

impl Default for Filter {
    /// Mitsuba's default filter: Gaussian with σ = 0.5 pixel.
    fn default() -> Self {
        Filter::Gaussian { stddev: 0.5 }
    }
}

impl Filter {
    /// The filter's support radius in pixels: 0.5 for the box, 4σ for the
    /// Gaussian.
    pub fn radius(&self) -> f64 {
        match *self {
            Filter::Box => 0.5,
            Filter::Gaussian { stddev } => 4.0 * stddev,
        }
    }

    /// The 1-D weight at offset `x` pixels from the pixel centre (not
    /// normalised; 0 outside the radius).
    ///
    /// ```
    /// use tristimulus::render::scene::Filter;
    /// let g = Filter::default();
    /// assert_eq!(g.eval(2.0), 0.0); // the window ends at 4σ = 2 pixels
    /// assert!(g.eval(0.0) > g.eval(0.5));
    /// ```
    pub fn eval(&self, x: f64) -> f64 {
        match *self {
            Filter::Box => {
                if x.abs() <= 0.5 {
                    1.0
                } else {
                    0.0
                }
            }
            Filter::Gaussian { stddev } => {
                let alpha = -1.0 / (2.0 * stddev * stddev);
                let radius = 4.0 * stddev;
                ((alpha * x * x).exp() - (alpha * radius * radius).exp()).max(0.0)
            }
        }
    }
}

/// The channels of the output image (Mitsuba's `pixel_format`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum PixelFormat {
    /// Y only.
    Luminance,
    /// Y and alpha.
    LuminanceAlpha,
    /// Linear sRGB (Rec. 709 primaries, D65 white).
    Rgb,
    /// Linear sRGB and alpha.
    Rgba,
    /// CIE XYZ.
    Xyz,
    /// CIE XYZ and alpha.
    Xyza,
}

/// The number type of the output image (Mitsuba's `component_format`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ComponentFormat {
    /// IEEE half precision.
    Float16,
    /// IEEE single precision.
    Float32,
    /// 32-bit unsigned integers.
    UInt32,
}

/// A 4×4 matrix acting on column vectors (p' = M·p), stored row-major so
/// that it serialises without nalgebra's serde feature; [`Transform::matrix`]
/// gives it as nalgebra's `Matrix4`. `a * b` applies `b` first.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Transform {
    /// The matrix rows: `rows[i][j]` is row i, column j.
    pub rows: [[f64; 4]; 4],
}

impl Default for Transform {
    /// The identity.
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Mul for Transform {
    type Output = Transform;

    /// The matrix product: `(a * b)` applies `b`, then `a`.
    fn mul(self, rhs: Transform) -> Transform {
        let mut rows = [[0.0; 4]; 4];
        for (i, row) in rows.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell = (0..4).map(|k| self.rows[i][k] * rhs.rows[k][j]).sum();
            }
        }
        Transform { rows }
    }
}

impl Transform {
    /// The identity transform.
    pub const IDENTITY: Transform = Transform {
        rows: [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
    };

    /// The transform as a nalgebra matrix.
    pub fn matrix(&self) -> Matrix4<f64> {
        Matrix4::from_fn(|i, j| self.rows[i][j])
    }

    /// The transform holding a nalgebra matrix.
    pub fn from_matrix(m: &Matrix4<f64>) -> Transform {
        let mut rows = [[0.0; 4]; 4];
        for (i, row) in rows.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell = m[(i, j)];
            }
        }
        Transform { rows }
    }

    /// A translation by `offset`.
    pub fn translate(offset: [f64; 3]) -> Transform {
        let mut t = Transform::IDENTITY;
        for (row, d) in t.rows.iter_mut().zip(offset) {
            row[3] = d;
        }
        t
    }

    /// A scaling by `factors` along x, y and z.
    pub fn scale(factors: [f64; 3]) -> Transform {
        let mut t = Transform::IDENTITY;
        for (i, s) in factors.into_iter().enumerate() {
            t.rows[i][i] = s;
        }
        t
    }

    /// A rotation by `angle_deg` degrees about `axis`, counter-clockwise when
    /// the axis points at the viewer (right-handed, as Mitsuba's `rotate`);
    /// `None` when the axis is zero or not finite.
    ///
    /// ```
    /// use tristimulus::render::scene::Transform;
    /// let r = Transform::rotate([0.0, 0.0, 1.0], 90.0).unwrap();
    /// let p = r.transform_point([1.0, 0.0, 0.0]);
    /// assert!((p[0] - 0.0).abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15);
    /// assert!(Transform::rotate([0.0; 3], 90.0).is_none());
    /// ```
    pub fn rotate(axis: [f64; 3], angle_deg: f64) -> Option<Transform> {
        let norm = dot(axis, axis).sqrt();
        if !(norm > 0.0 && norm.is_finite() && angle_deg.is_finite()) {
            return None;
        }
        let a = axis.map(|c| c / norm);
        let (sin, cos) = angle_deg.to_radians().sin_cos();
        let mut t = Transform::IDENTITY;
        // Rodrigues: R = cos·I + sin·[a]× + (1 − cos)·a·aᵀ.
        let cross = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                let identity = if i == j { cos } else { 0.0 };
                t.rows[i][j] = identity + sin * cross[i][j] + (1.0 - cos) * a[i] * a[j];
            }
        }
        Some(t)
    }

    /// Mitsuba's `look_at`: the camera-to-world transform of a camera at
    /// `origin` looking at `target`, local +z along the view direction d,
    /// local +x = normalise(up × d) and local +y = d × x. A zero `up` is
    /// replaced by a vector perpendicular to d (Duff et al. 2017), as
    /// Mitsuba's XML loader does; `None` when `origin` equals `target`, `up`
    /// is parallel to the view, or a value is not finite.
    ///
    /// ```
    /// use tristimulus::render::scene::Transform;
    /// let t = Transform::look_at([0.0, 0.0, 3.9], [0.0; 3], [0.0, 1.0, 0.0]).unwrap();
    /// assert_eq!(t.rows[0], [-1.0, 0.0, 0.0, 0.0]);
    /// assert_eq!(t.rows[2], [0.0, 0.0, -1.0, 3.9]);
    /// ```
    pub fn look_at(origin: [f64; 3], target: [f64; 3], up: [f64; 3]) -> Option<Transform> {
        let d = normalise(sub(target, origin))?;
        let up = if dot(up, up) == 0.0 {
            coordinate_system(d).0
        } else {
            up
        };
        let left = normalise(cross(up, d))?;
        let new_up = cross(d, left);
        let mut t = Transform::IDENTITY;
        for i in 0..3 {
            t.rows[i] = [left[i], new_up[i], d[i], origin[i]];
        }
        t.rows.iter().flatten().all(|v| v.is_finite()).then_some(t)
    }

    /// The image of the point `p` (homogeneous coordinate 1, divided out).
    pub fn transform_point(&self, p: [f64; 3]) -> [f64; 3] {
        let h = [p[0], p[1], p[2], 1.0];
        let r = |i: usize| -> f64 { (0..4).map(|k| self.rows[i][k] * h[k]).sum() };
        let w = r(3);
        [r(0) / w, r(1) / w, r(2) / w]
    }

    /// The image of the direction `v` (the translation ignored).
    pub fn transform_vector(&self, v: [f64; 3]) -> [f64; 3] {
        let r = |i: usize| -> f64 { (0..3).map(|k| self.rows[i][k] * v[k]).sum() };
        [r(0), r(1), r(2)]
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalise(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = dot(v, v).sqrt();
    (n > 0.0 && n.is_finite()).then(|| v.map(|c| c / n))
}

/// Two unit vectors completing the unit vector `n` to an orthonormal basis
/// (Duff et al. 2017, as Mitsuba's `coordinate_system`).
fn coordinate_system(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let sign = if n[2] >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (sign + n[2]);
    let b = n[0] * n[1] * a;
    (
        [1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]],
        [b, sign + n[1] * n[1] * a, -n[1]],
    )
}

/// A surface: its geometry, placement, material and optional area light.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Shape {
    /// The geometry in object space.
    pub kind: ShapeKind,
    /// Object-to-world (default identity).
    pub to_world: Transform,
    /// Whether the normals point the other way (inwards for closed shapes;
    /// default `false`). One-sided BSDFs and area lights face the normal.
    pub flip_normals: bool,
    /// The material (Mitsuba's default: diffuse with reflectance 0.5).
    pub bsdf: Bsdf,
    /// The shape's light, if it is one.
    pub emitter: Option<AreaEmitter>,
    /// The identifier the scene file gave the shape (`id="..."`), if any.
    pub id: Option<String>,
}

/// Shape geometry in object space, as Mitsuba's shape plugins define it.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ShapeKind {
    /// The square [−1, 1]² in the plane z = 0, normal +z.
    Rectangle,
    /// The cube [−1, 1]³, normals outwards.
    Cube,
    /// A sphere, normals outwards. Its world placement is
    /// `to_world · translate(center) · scale(radius)`, as in Mitsuba
    /// (`src/shapes/sphere.cpp`).
    Sphere {
        /// The centre (Mitsuba's default: the origin).
        center: [f64; 3],
        /// The radius (> 0; Mitsuba's default 1).
        radius: f64,
    },
    /// The unit disk in the plane z = 0, centred at the origin, normal +z.
    Disk,
    /// A Wavefront OBJ triangle mesh.
    Obj {
        /// The file, resolved relative to the scene file's directory.
        path: PathBuf,
        /// Whether to shade with face normals instead of the file's vertex
        /// normals (Mitsuba's default `false`).
        face_normals: bool,
    },
}

/// A surface's light: it emits `radiance` from the side its normal faces.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AreaEmitter {
    /// Emitted radiance, an illuminant value (see the module docs; Mitsuba's
    /// default `Uniform(1.0)`, i.e. D65).
    pub radiance: SpectrumValue,
}

/// A light that is not a shape.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Emitter {
    /// An isotropic point light (Mitsuba's `point`).
    Point {
        /// Its position in world space.
        position: [f64; 3],
        /// Radiant intensity per steradian, an illuminant value (Mitsuba's
        /// default `Uniform(1.0)`).
        intensity: SpectrumValue,
    },
    /// A spot light at the local origin shining along local +z (Mitsuba's
    /// `spot`). The intensity is full within `beam_width_deg` of the axis and
    /// falls linearly in angle to 0 at `cutoff_angle_deg`.
    Spot {
        /// Light-to-world, usually a [`Transform::look_at`].
        to_world: Transform,
        /// Radiant intensity on the axis, an illuminant value (Mitsuba's
        /// default `Uniform(1.0)`).
        intensity: SpectrumValue,
        /// The half-angle of the cone beyond which the light is black
        /// (Mitsuba's default 20°).
        cutoff_angle_deg: f64,
        /// The half-angle of the fully lit core (≤ `cutoff_angle_deg`;
        /// Mitsuba's default ¾ of the cutoff angle).
        beam_width_deg: f64,
    },
    /// Light arriving equally from every direction at infinity (Mitsuba's
    /// `constant`).
    Constant {
        /// Radiance, an illuminant value (Mitsuba's default `Uniform(1.0)`).
        radiance: SpectrumValue,
    },
}

/// A value that varies with wavelength (its context, reflectance, unbounded
/// or illuminant, is the field it sits in: see the module docs).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum SpectrumValue {
    /// The same value at every wavelength (Mitsuba's `<spectrum value="0.5">`
    /// or a `<float>`).
    Uniform(f64),
    /// A linear sRGB triple, upsampled to a spectrum (Mitsuba's `<rgb>`).
    Rgb([f64; 3]),
    /// (wavelength in nm, value) pairs with increasing wavelengths,
    /// interpolated linearly (Mitsuba's `<spectrum value="400:0.1, 500:0.2">`).
    Spectrum(Vec<(f64, f64)>),
    /// A file of "wavelength value" lines (Mitsuba's `.spd` format, `#`
    /// comments), resolved relative to the scene file's directory.
    File(PathBuf),
    /// Planck's law at a temperature, in W·m⁻²·sr⁻¹·nm⁻¹, times `scale`.
    Blackbody {
        /// The temperature in K (> 0).
        temperature_k: f64,
        /// A factor on Planck's law (1 unless the scene gives one).
        scale: f64,
    },
}

/// A scalar index of refraction, or one that varies with wavelength.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Ior {
    /// The same index at every wavelength (a number, or one of Mitsuba's
    /// names resolved through [`named_ior`]).
    Constant(f64),
    /// A dispersive index, an unbounded spectrum value (for instance
    /// `Spectrum` pairs from a Sellmeier fit).
    Dispersive(SpectrumValue),
}

/// Mitsuba's named indices of refraction, from Hecht, *Optics*, 4th ed.,
/// measured at 0–20 °C near 589 nm, exactly as `include/mitsuba/render/ior.h`
/// in Mitsuba 3 lists them.
pub const MITSUBA_NAMED_IORS: [(&str, f64); 23] = [
    ("vacuum", 1.0),
    ("helium", 1.000036),
    ("hydrogen", 1.000132),
    ("air", 1.000277),
    ("carbon dioxide", 1.00045),
    ("water", 1.3330),
    ("acetone", 1.36),
    ("ethanol", 1.361),
    ("carbon tetrachloride", 1.461),
    ("glycerol", 1.4729),
    ("benzene", 1.501),
    ("silicone oil", 1.52045),
    ("bromine", 1.661),
    ("water ice", 1.31),
    ("fused quartz", 1.458),
    ("pyrex", 1.470),
    ("acrylic glass", 1.49),
    ("polypropylene", 1.49),
    ("bk7", 1.5046),
    ("sodium chloride", 1.544),
    ("amber", 1.55),
    ("pet", 1.5750),
    ("diamond", 2.419),
];

/// The index of refraction Mitsuba gives a material name (case-insensitive,
/// as its `lookup_ior`), from [`MITSUBA_NAMED_IORS`].
///
/// ```
/// use tristimulus::render::scene::named_ior;
/// assert_eq!(named_ior("BK7"), Some(1.5046));
/// assert_eq!(named_ior("unobtainium"), None);
/// ```
pub fn named_ior(name: &str) -> Option<f64> {
    let lower = name.to_lowercase();
    MITSUBA_NAMED_IORS
        .iter()
        .find(|(n, _)| *n == lower)
        .map(|&(_, v)| v)
}

/// Mitsuba 3's conductor presets (`material` of `conductor` and
/// `roughconductor`, the table in `src/bsdfs/conductor.cpp`): measured
/// complex indices from the Luxpop database, Palik et al. (1998) and CXRO/LLNL,
/// the same data pbrt ships. The names are case-sensitive (they are file
/// names); `none`, a perfect mirror, is not listed here because it needs no
/// data (η = 0, k = 1).
pub const MITSUBA_CONDUCTORS: [&str; 65] = [
    "a-C",
    "Ag",
    "Al",
    "AlAs",
    "AlAs_palik",
    "AlSb",
    "AlSb_palik",
    "Au",
    "Be",
    "Be_palik",
    "Cr",
    "CsI",
    "CsI_palik",
    "Cu",
    "Cu_palik",
    "Cu2O",
    "Cu2O_palik",
    "CuO",
    "CuO_palik",
    "d-C",
    "d-C_palik",
    "Hg",
    "Hg_palik",
    "HgTe",
    "HgTe_palik",
    "Ir",
    "Ir_palik",
    "K",
    "K_palik",
    "Li",
    "Li_palik",
    "MgO",
    "MgO_palik",
    "Mo",
    "Mo_palik",
    "Na_palik",
    "Nb",
    "Nb_palik",
    "Ni_palik",
    "Rh",
    "Rh_palik",
    "Se",
    "Se_palik",
    "SiC",
    "SiC_palik",
    "SnTe",
    "SnTe_palik",
    "Ta",
    "Ta_palik",
    "Te",
    "Te_palik",
    "ThF4",
    "ThF4_palik",
    "TiC",
    "TiC_palik",
    "TiN",
    "TiN_palik",
    "TiO2",
    "TiO2_palik",
    "VC",
    "VC_palik",
    "V_palik",
    "VN",
    "VN_palik",
    "W",
];

/// The complex index of refraction η + i·k of a conductor.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ConductorIor {
    /// One of Mitsuba's measured presets ([`MITSUBA_CONDUCTORS`]), by name;
    /// the spectral data are looked up by the renderer.
    Named(String),
    /// Explicit η and k, unbounded spectrum values. Mitsuba's default (its
    /// material `none`) is η = 0, k = 1: a perfect mirror.
    Explicit {
        /// The real part η.
        eta: SpectrumValue,
        /// The imaginary part k (the extinction coefficient).
        k: SpectrumValue,
    },
}

impl Default for ConductorIor {
    /// Mitsuba's `none`: η = 0, k = 1, reflecting everything.
    fn default() -> Self {
        ConductorIor::Explicit {
            eta: SpectrumValue::Uniform(0.0),
            k: SpectrumValue::Uniform(1.0),
        }
    }
}

/// A microfacet normal distribution (Mitsuba's `distribution`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum MicrofacetDistribution {
    /// Beckmann's, from Gaussian random surfaces (Mitsuba's default).
    #[default]
    Beckmann,
    /// GGX (Trowbridge–Reitz; Walter et al. 2007).
    Ggx,
}

/// Microfacet roughness α (for Beckmann, the RMS slope).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Roughness {
    /// The same α along both tangents (Mitsuba's `alpha`, default 0.1).
    Isotropic(f64),
    /// Different α along the first and second tangent (`alpha_u`,
    /// `alpha_v`), aligned with the surface's uv parameterisation.
    Anisotropic {
        /// α along the first tangent.
        alpha_u: f64,
        /// α along the second tangent.
        alpha_v: f64,
    },
}

/// A surface material, with Mitsuba 3's parameters and defaults. Every
/// model except `Dielectric` is one-sided (black from behind) unless wrapped
/// in `TwoSided`.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Bsdf {
    /// Lambertian reflection (Mitsuba's `diffuse`).
    Diffuse {
        /// The albedo, a reflectance (default `Uniform(0.5)`).
        reflectance: SpectrumValue,
    },
    /// A smooth metal: Fresnel reflection off a complex index (Mitsuba's
    /// `conductor`).
    Conductor {
        /// η + i·k (default: η = 0, k = 1, a perfect mirror).
        ior: ConductorIor,
        /// A factor on the reflection, a reflectance (default `Uniform(1.0)`;
        /// physically always 1).
        specular_reflectance: SpectrumValue,
    },
    /// A rough metal: Walter et al.'s (2007) microfacet model with a
    /// conductor's Fresnel term (Mitsuba's `roughconductor`).
    RoughConductor {
        /// The normal distribution (default Beckmann).
        distribution: MicrofacetDistribution,
        /// The roughness (default `Isotropic(0.1)`).
        alpha: Roughness,
        /// η + i·k (default: η = 0, k = 1).
        ior: ConductorIor,
        /// A factor on the reflection, a reflectance (default `Uniform(1.0)`).
        specular_reflectance: SpectrumValue,
        /// Whether to sample visible normals (Heitz & d'Eon 2014; default
        /// `true`).
        sample_visible: bool,
    },
    /// A diffuse base under a smooth dielectric coat, with internal
    /// scattering (Mitsuba's `plastic`).
    Plastic {
        /// The base albedo, a reflectance (default `Uniform(0.5)`).
        diffuse_reflectance: SpectrumValue,
        /// A factor on the coat's reflection (default `Uniform(1.0)`).
        specular_reflectance: SpectrumValue,
        /// The coat's index (default polypropylene, 1.49).
        int_ior: Ior,
        /// The outside index (default air, 1.000277).
        ext_ior: Ior,
        /// Whether internal scattering shifts colours (default `false`).
        nonlinear: bool,
    },
    /// A diffuse base under a rough dielectric coat (Mitsuba's
    /// `roughplastic`; isotropic only).
    RoughPlastic {
        /// The normal distribution (default Beckmann).
        distribution: MicrofacetDistribution,
        /// The coat's roughness α (default 0.1).
        alpha: f64,
        /// The base albedo, a reflectance (default `Uniform(0.5)`).
        diffuse_reflectance: SpectrumValue,
        /// A factor on the coat's reflection (default `Uniform(1.0)`).
        specular_reflectance: SpectrumValue,
        /// The coat's index (default polypropylene, 1.49).
        int_ior: Ior,
        /// The outside index (default air, 1.000277).
        ext_ior: Ior,
        /// Whether internal scattering shifts colours (default `false`).
        nonlinear: bool,
        /// Whether to sample visible normals (default `true`).
        sample_visible: bool,
    },
    /// A smooth interface between two dielectrics, reflecting and refracting
    /// (Mitsuba's `dielectric`); "interior" is the side away from the normal.
    Dielectric {
        /// The interior index (default BK7 glass, 1.5046).
        int_ior: Ior,
        /// The exterior index (default air, 1.000277).
        ext_ior: Ior,
        /// A factor on reflection (default `Uniform(1.0)`).
        specular_reflectance: SpectrumValue,
        /// A factor on transmission (default `Uniform(1.0)`).
        specular_transmittance: SpectrumValue,
    },
    /// A one-sided model seen the same from both sides (Mitsuba's
    /// `twosided` with one nested BSDF).
    TwoSided(Box<Bsdf>),
}

impl Default for Bsdf {
    /// Mitsuba's material for a shape that names none: diffuse, reflectance
    /// 0.5.
    fn default() -> Self {
        Bsdf::Diffuse {
            reflectance: SpectrumValue::Uniform(0.5),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composed matrices are compared to 1e-12: a few roundings of O(1)
    /// products in f64.
    const TOL: f64 = 1e-12;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < TOL)
    }

    #[test]
    fn rotation_about_x_by_90_degrees_takes_y_to_z() {
        let r = Transform::rotate([1.0, 0.0, 0.0], 90.0).unwrap();
        assert!(close(r.transform_vector([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]));
        assert!(close(r.transform_vector([0.0, 0.0, 1.0]), [0.0, -1.0, 0.0]));
    }

    #[test]
    fn product_applies_right_factor_first() {
        let t = Transform::translate([1.0, 0.0, 0.0]);
        let s = Transform::scale([2.0, 2.0, 2.0]);
        assert!(close(
            (t * s).transform_point([1.0, 0.0, 0.0]),
            [3.0, 0.0, 0.0]
        ));
        assert!(close(
            (s * t).transform_point([1.0, 0.0, 0.0]),
            [4.0, 0.0, 0.0]
        ));
    }

    #[test]
    fn matrix_round_trips_through_nalgebra() {
        let r = Transform::rotate([1.0, 2.0, 3.0], 33.0).unwrap()
            * Transform::translate([1.0, -2.0, 0.5]);
        assert_eq!(Transform::from_matrix(&r.matrix()), r);
        assert_eq!(r.matrix()[(0, 3)], r.rows[0][3]);
    }

    #[test]
    fn look_at_is_a_rotation_with_the_view_along_z() {
        let t = Transform::look_at([1.0, 2.0, 3.0], [0.0, 0.5, -1.0], [0.0, 1.0, 0.0]).unwrap();
        let m = t.matrix().fixed_view::<3, 3>(0, 0).into_owned();
        assert!((m.determinant() - 1.0).abs() < TOL);
        assert!((m.transpose() * m - nalgebra::Matrix3::identity()).norm() < TOL);
        let d = t.transform_vector([0.0, 0.0, 1.0]);
        let expected = normalise([-1.0, -1.5, -4.0]).unwrap();
        assert!(close(d, expected));
        assert!(close(t.transform_point([0.0; 3]), [1.0, 2.0, 3.0]));
    }

    #[test]
    fn look_at_without_up_picks_a_perpendicular_one() {
        let t = Transform::look_at([0.0; 3], [0.0, 0.0, -2.0], [0.0; 3]).unwrap();
        let m = t.matrix().fixed_view::<3, 3>(0, 0).into_owned();
        assert!((m.transpose() * m - nalgebra::Matrix3::identity()).norm() < TOL);
        assert!(close(t.transform_vector([0.0, 0.0, 1.0]), [0.0, 0.0, -1.0]));
    }

    #[test]
    fn degenerate_look_at_and_rotate_give_none() {
        assert!(Transform::look_at([1.0; 3], [1.0; 3], [0.0, 1.0, 0.0]).is_none());
        assert!(Transform::look_at([0.0; 3], [0.0, 2.0, 0.0], [0.0, 1.0, 0.0]).is_none());
        assert!(Transform::look_at([f64::NAN; 3], [0.0; 3], [0.0, 1.0, 0.0]).is_none());
        assert!(Transform::rotate([f64::INFINITY, 0.0, 0.0], 1.0).is_none());
        assert!(Transform::rotate([1.0, 0.0, 0.0], f64::NAN).is_none());
    }

    #[test]
    fn default_fov_is_mitsubas_50mm_diagonal() {
        // 2·atan(√(36² + 24²)/100) = 46.79300334...°
        let sensor = Sensor::default();
        assert!((sensor.fov_deg - 46.793_003_344).abs() < 1e-9);
        assert_eq!(sensor.fov_axis, FovAxis::Diagonal);
        // On a 3:2 film the diagonal view of 35 mm film has its x extent,
        // 2·atan(36/100).
        let mut s = sensor.clone();
        s.film.width = 36;
        s.film.height = 24;
        assert!((s.fov_x_deg() - 2.0 * 0.36f64.atan().to_degrees()).abs() < 1e-12);
    }

    #[test]
    fn fov_along_y_converts_through_the_aspect_ratio() {
        let mut s = Sensor {
            fov_deg: 30.0,
            fov_axis: FovAxis::Y,
            film: Film {
                width: 200,
                height: 100,
                ..Film::default()
            },
            ..Sensor::default()
        };
        let expected = 2.0 * (2.0 * 15f64.to_radians().tan()).atan().to_degrees();
        assert!((s.fov_x_deg() - expected).abs() < 1e-12);
        s.fov_axis = FovAxis::Smaller;
        assert!((s.fov_x_deg() - expected).abs() < 1e-12);
        s.fov_axis = FovAxis::Larger;
        assert_eq!(s.fov_x_deg(), 30.0);
    }

    #[test]
    fn gaussian_filter_window_ends_at_four_sigma() {
        let g = Filter::Gaussian { stddev: 0.25 };
        assert_eq!(g.radius(), 1.0);
        assert_eq!(g.eval(1.0), 0.0);
        assert!(g.eval(0.999) > 0.0);
        assert_eq!(Filter::Box.eval(0.5), 1.0);
        assert_eq!(Filter::Box.eval(0.5001), 0.0);
        assert_eq!(Filter::default(), Filter::Gaussian { stddev: 0.5 });
    }

    #[test]
    fn named_iors_match_mitsubas_table() {
        assert_eq!(named_ior("air"), Some(1.000277));
        assert_eq!(named_ior("Water"), Some(1.333));
        assert_eq!(named_ior("polypropylene"), Some(1.49));
        assert_eq!(named_ior("diamond"), Some(2.419));
        assert_eq!(named_ior(""), None);
    }

    #[test]
    fn input_files_lists_meshes_and_every_spectrum_file_once() {
        let file = |n: &str| SpectrumValue::File(PathBuf::from(n));
        let shape = |kind: ShapeKind, bsdf: Bsdf| Shape {
            kind,
            to_world: Transform::IDENTITY,
            flip_normals: false,
            bsdf,
            emitter: None,
            id: None,
        };
        let scene = Scene {
            shapes: vec![
                shape(
                    ShapeKind::Obj {
                        path: PathBuf::from("m.obj"),
                        face_normals: false,
                    },
                    Bsdf::Dielectric {
                        int_ior: Ior::Dispersive(file("glass.spd")),
                        ext_ior: Ior::Constant(1.0),
                        specular_reflectance: SpectrumValue::Uniform(1.0),
                        specular_transmittance: file("t.spd"),
                    },
                ),
                shape(
                    ShapeKind::Cube,
                    Bsdf::TwoSided(Box::new(Bsdf::RoughConductor {
                        distribution: MicrofacetDistribution::Ggx,
                        alpha: Roughness::Isotropic(0.2),
                        ior: ConductorIor::Explicit {
                            eta: file("eta.spd"),
                            k: file("k.spd"),
                        },
                        specular_reflectance: file("t.spd"),
                        sample_visible: true,
                    })),
                ),
            ],
            emitters: vec![Emitter::Constant {
                radiance: file("sky.spd"),
            }],
            ..Scene::default()
        };
        let names: Vec<PathBuf> = ["m.obj", "glass.spd", "t.spd", "eta.spd", "k.spd", "sky.spd"]
            .iter()
            .map(PathBuf::from)
            .collect();
        assert_eq!(scene.input_files(), names);
        assert!(Scene::default().input_files().is_empty());
    }

    #[test]
    fn conductor_preset_names_are_unique_and_exclude_none() {
        let mut names = MITSUBA_CONDUCTORS.to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), MITSUBA_CONDUCTORS.len());
        assert!(!names.contains(&"none"));
    }
}
