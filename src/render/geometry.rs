//! Geometry for the spectral renderer: rays and their hits, the shapes of a
//! Mitsuba 3 scene (triangle meshes, spheres, rectangles, disks, cubes), a
//! uniform-by-area sampler for each, axis-aligned bounding boxes, and a
//! Wavefront OBJ loader. The acceleration structure over these shapes is
//! [`super::bvh`].
//!
//! # Conventions
//! - A [`Ray`] is the half-open segment `origin + t · direction`,
//!   0 < t < `t_max`. The direction need not be unit length: `t` counts
//!   lengths of `direction`, so a ray from `a` with direction `b − a`
//!   reaches `b` at t = 1, which is how [`spawn_ray_to`] bounds a shadow ray.
//!   A ray whose origin or direction is not finite, whose direction is zero,
//!   or whose `t_max` is not positive hits nothing ([`Ray::is_valid`]).
//! - Normals are unit vectors facing the way the shape defines, whichever
//!   side the ray comes from (never flipped towards it): outward for a sphere and for a cube; the object-space
//!   +z axis for a rectangle and a disk; the winding normal
//!   (p₁ − p₀) × (p₂ − p₀) for a triangle. A ray arrived at the front when
//!   `hit.geometric_normal.dot(&ray.direction) < 0`.
//! - Placement follows Mitsuba 3. A rectangle is the square [−1, 1]² in the
//!   plane z = 0, a disk the unit disk at z = 0, a cube [−1, 1]³, each put in
//!   the world by an affine 4×4 `to_world` matrix ([`Transform`]). Normals
//!   transform by the inverse transpose, so they stay perpendicular to the
//!   surface under non-uniform scale and shear. Rectangles and disks are
//!   analytic shapes here, as in Mitsuba 3 (`rectangle.cpp` and `disk.cpp`
//!   intersect the plane directly); the cube is a 12-triangle [`Mesh`], as in
//!   Mitsuba 3's `cube.cpp`, with its 24 vertices, normals and uvs.
//! - A transform that mirrors (negative determinant) keeps normals as the
//!   inverse transpose gives them, and [`Mesh::transformed`] rewinds each
//!   triangle so that its winding normal agrees with them (a choice of this
//!   crate): a mirrored cube's normals stay outward, and a mirrored mesh
//!   rectangle faces the way a mirrored analytic [`Rectangle`] does.
//! - uv coordinates are Mitsuba 3's: sphere (φ/2π, θ/π) with θ measured from
//!   +z; disk (r, φ/2π); rectangle ((x + 1)/2, (y + 1)/2); triangles their
//!   interpolated vertex uvs, or the barycentrics (b₁, b₂) when the mesh has
//!   none.
//! - Every hit and every sampled point carries a conservative bound on the
//!   rounding error of its position (`point_error`, pbrt-v4 §6.8).
//!   [`spawn_ray`], [`spawn_ray_to`] and [`spawn_ray_between`] move a new
//!   ray's origin just past that bound along the normal, so a ray cannot
//!   hit again the surface it leaves, without an ad hoc epsilon.
//!
//! # References
//! - Woop, S., Benthin, C. & Wald, I. (2013). Watertight ray/triangle
//!   intersection. *Journal of Computer Graphics Techniques* 2(1), 65–82.
//!   The triangle test, with pbrt-v4's error bound on t, exact-sign edge
//!   functions (Kahan's difference of products where the plain one could
//!   have the wrong sign), and a tie-break for a ray exactly on an edge so
//!   that a ray through a shared edge or vertex hits exactly one triangle.
//! - Haines, E., Günther, J. & Akenine-Möller, T. (2019). Precision
//!   improvements for ray/sphere intersection. In *Ray Tracing Gems*,
//!   ch. 7, 87–94. doi:10.1007/978-1-4842-4427-2_7
//! - Pharr, M., Jakob, W. & Humphreys, G. (2023). *Physically Based
//!   Rendering*, 4th ed.: §6.2.4 (sampling the cone a sphere subtends),
//!   §6.5.4 (triangle sampling), §6.8 (managing rounding error: the
//!   conservative slab test of `Bounds3::IntersectP` in §6.8.2, the error
//!   bounds of hit points and transforms in §6.8.5, `OffsetRayOrigin` in
//!   §6.8.6).
//! - Higham, N. J. (2002). *Accuracy and Stability of Numerical
//!   Algorithms*, 2nd ed. SIAM. doi:10.1137/1.9780898718027 (γₙ)
//! - Heitz, E. (2019). A low-distortion map between triangle and square.
//!   hal-02073696.
//! - Shirley, P. & Chiu, K. (1997). A low distortion map between disk and
//!   square. *Journal of Graphics Tools* 2(3), 45–52.
//!   doi:10.1080/10867651.1997.10487479
//! - Duff, T. et al. (2017). Building an orthonormal basis, revisited.
//!   *Journal of Computer Graphics Techniques* 6(1), 1–8.
//! - Wavefront Technologies. *Object Files (.obj)*, Appendix B1 of the
//!   Advanced Visualizer manual (the `v`, `vt`, `vn`, `f` statements).
//! - Jakob, W. et al. (2022). Mitsuba 3 renderer, shape plugins
//!   `rectangle`, `disk`, `cube`, `sphere`. <https://mitsuba.readthedocs.io>

use std::borrow::Cow;
use std::cmp::Ordering;
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};
use std::sync::OnceLock;

use nalgebra::{Matrix3, Matrix4, Point2, Point3, Vector3};

use crate::error::{Error, Result};

/// The unit roundoff u = 2⁻⁵³ of f64 (half of `f64::EPSILON`).
const UNIT_ROUNDOFF: f64 = f64::EPSILON * 0.5;

/// γₙ = n·u / (1 − n·u), the bound on the relative error that n successive
/// roundings can accumulate (Higham 2002, Lemma 3.1; pbrt-v4 §6.8.1).
pub(crate) const fn gamma(n: u32) -> f64 {
    let nu = n as f64 * UNIT_ROUNDOFF;
    nu / (1.0 - nu)
}

/// The fraction of a shadow ray's segment left untested at its far end, as
/// in pbrt-v4: [`spawn_ray_to`] sets `t_max = 1 − SHADOW_EPSILON`, so a
/// shadow ray does not hit the surface it is aimed at.
pub const SHADOW_EPSILON: f64 = 1e-4;

/// The least f64 greater than `x` (`x` itself for +∞ and NaN).
fn next_float_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    // −0 and +0 both step to the least positive subnormal.
    let x = if x == 0.0 { 0.0 } else { x };
    let bits = x.to_bits();
    f64::from_bits(if x >= 0.0 { bits + 1 } else { bits - 1 })
}

/// The greatest f64 less than `x` (`x` itself for −∞ and NaN).
fn next_float_down(x: f64) -> f64 {
    -next_float_up(-x)
}

/// a·b − c·d with an error of at most 1.5 ulp, so with the exact sign
/// (Kahan's algorithm; Jeannerod, Louvet & Muller 2013,
/// doi:10.1090/S0025-5718-2013-02679-8).
fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let cd = c * d;
    let error = (-c).mul_add(d, cd);
    let dop = a.mul_add(b, -cd);
    dop + error
}

/// Two unit vectors that complete the unit vector `n` to a right-handed
/// orthonormal basis (Duff et al. 2017).
pub(crate) fn coordinate_system(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let sign = 1f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        Vector3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        Vector3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// `v` normalised, or `None` when its length is zero or not finite.
fn try_normalize(v: Vector3<f64>) -> Option<Vector3<f64>> {
    let length = v.norm();
    (length > 0.0 && length.is_finite()).then(|| v / length)
}

/// A tangent ∂p/∂u for the frame at a hit: `dpdu` if usable, else a vector
/// perpendicular to `n` (so a shading frame can always be built).
fn usable_tangent(dpdu: Vector3<f64>, n: &Vector3<f64>) -> Vector3<f64> {
    let usable = dpdu.iter().all(|c| c.is_finite()) && dpdu.cross(n).norm_squared() > 0.0;
    if usable { dpdu } else { coordinate_system(n).0 }
}

// ---------------------------------------------------------------------------
// Rays and hits
// ---------------------------------------------------------------------------

/// A ray: the points `origin + t · direction` for 0 < t < `t_max` (see the
/// module docs for the convention on t).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Where the ray starts (t = 0, excluded).
    pub origin: Point3<f64>,
    /// Its direction; any finite, non-zero length.
    pub direction: Vector3<f64>,
    /// The end of the ray, in lengths of `direction` (excluded; may be +∞).
    pub t_max: f64,
}

impl Ray {
    /// An unbounded ray (`t_max` = +∞).
    pub fn new(origin: Point3<f64>, direction: Vector3<f64>) -> Self {
        Ray {
            origin,
            direction,
            t_max: f64::INFINITY,
        }
    }

    /// A ray that ends at `t_max` (a segment when `t_max` is finite).
    pub fn with_t_max(origin: Point3<f64>, direction: Vector3<f64>, t_max: f64) -> Self {
        Ray {
            origin,
            direction,
            t_max,
        }
    }

    /// The point at parameter `t`.
    pub fn at(&self, t: f64) -> Point3<f64> {
        self.origin + self.direction * t
    }

    /// Whether the ray can hit anything: finite origin, a direction whose
    /// squared length is finite and positive, and `t_max` > 0 (NaN is not).
    /// Every intersection routine returns no hit for an invalid ray.
    pub fn is_valid(&self) -> bool {
        let length_squared = self.direction.norm_squared();
        self.origin.iter().all(|c| c.is_finite())
            && length_squared > 0.0
            && length_squared.is_finite()
            && self.t_max > 0.0
    }
}

/// The closest point where a ray meets a surface, with what shading needs
/// there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// The ray parameter of the hit, in lengths of the ray's direction.
    pub t: f64,
    /// The hit point, on the surface up to `point_error`.
    pub point: Point3<f64>,
    /// A conservative bound on the absolute rounding error of each
    /// coordinate of `point` (pbrt-v4 §6.8); used by [`Hit::spawn_ray`].
    pub point_error: Vector3<f64>,
    /// The unit surface normal, facing as the shape defines (module docs),
    /// whichever side the ray came from.
    pub geometric_normal: Vector3<f64>,
    /// The unit normal for shading: a triangle's interpolated vertex normal
    /// when its mesh has normals, else equal to `geometric_normal`. It can
    /// lie on the other side of the surface from `geometric_normal`.
    pub shading_normal: Vector3<f64>,
    /// ∂p/∂u, a tangent for building a shading frame; neither unit nor
    /// necessarily perpendicular to `shading_normal`. Where the
    /// parameterisation degenerates (a sphere's poles) it is some vector
    /// perpendicular to `geometric_normal`.
    pub dpdu: Vector3<f64>,
    /// The surface's uv coordinates (module docs).
    pub uv: Point2<f64>,
    /// The index of the shape in the scene's list ([`super::bvh::Bvh::shapes`]);
    /// 0 when a shape is intersected on its own.
    pub shape: usize,
    /// The triangle's index within its mesh; 0 for the analytic shapes.
    pub primitive: usize,
}

impl Hit {
    /// A ray leaving the hit point in `direction`, its origin moved past the
    /// point's error bound to the side `direction` points to.
    pub fn spawn_ray(&self, direction: Vector3<f64>) -> Ray {
        spawn_ray(
            self.point,
            self.point_error,
            self.geometric_normal,
            direction,
        )
    }

    /// A shadow ray from the hit point to `target` (reached at t = 1), with
    /// `t_max = 1 − SHADOW_EPSILON`.
    pub fn spawn_ray_to(&self, target: Point3<f64>) -> Ray {
        spawn_ray_to(self.point, self.point_error, self.geometric_normal, target)
    }

    /// A shadow ray from the hit point to a point on another surface, both
    /// ends offset past their error bounds (for a light sample, pass its
    /// `point`, `point_error` and `normal`).
    pub fn spawn_ray_to_surface(
        &self,
        point: Point3<f64>,
        point_error: Vector3<f64>,
        normal: Vector3<f64>,
    ) -> Ray {
        spawn_ray_between(
            self.point,
            self.point_error,
            self.geometric_normal,
            point,
            point_error,
            normal,
        )
    }
}

/// `point` moved along `normal`, to the side `direction` points to, just
/// past the box ±`point_error` around it (pbrt-v4 `OffsetRayOrigin`): the
/// offset is |n|·error along n, and each coordinate is then rounded one
/// ulp further away, so a ray from the result cannot re-hit the surface
/// that `point` lies on within its error bound.
pub fn offset_ray_origin(
    point: Point3<f64>,
    point_error: Vector3<f64>,
    normal: Vector3<f64>,
    direction: Vector3<f64>,
) -> Point3<f64> {
    let distance = normal.abs().dot(&point_error);
    let mut offset = normal * distance;
    if direction.dot(&normal) < 0.0 {
        offset = -offset;
    }
    let mut origin = point + offset;
    for i in 0..3 {
        if offset[i] > 0.0 {
            origin[i] = next_float_up(origin[i]);
        } else if offset[i] < 0.0 {
            origin[i] = next_float_down(origin[i]);
        }
    }
    origin
}

/// A ray leaving a surface point in `direction`, its origin offset by
/// [`offset_ray_origin`]; `t_max` = +∞.
pub fn spawn_ray(
    point: Point3<f64>,
    point_error: Vector3<f64>,
    normal: Vector3<f64>,
    direction: Vector3<f64>,
) -> Ray {
    Ray::new(
        offset_ray_origin(point, point_error, normal, direction),
        direction,
    )
}

/// A shadow ray from a surface point towards `target`: the origin offset by
/// [`offset_ray_origin`], direction `target − origin` (so t = 1 at the
/// target) and `t_max = 1 − SHADOW_EPSILON`.
pub fn spawn_ray_to(
    point: Point3<f64>,
    point_error: Vector3<f64>,
    normal: Vector3<f64>,
    target: Point3<f64>,
) -> Ray {
    let origin = offset_ray_origin(point, point_error, normal, target - point);
    Ray::with_t_max(origin, target - origin, 1.0 - SHADOW_EPSILON)
}

/// A shadow ray between two surface points with both ends offset past their
/// error bounds, towards each other (pbrt-v4 `SpawnRayTo` between two
/// interactions); t = 1 at the offset far end, `t_max = 1 − SHADOW_EPSILON`.
pub fn spawn_ray_between(
    from_point: Point3<f64>,
    from_error: Vector3<f64>,
    from_normal: Vector3<f64>,
    to_point: Point3<f64>,
    to_error: Vector3<f64>,
    to_normal: Vector3<f64>,
) -> Ray {
    let origin = offset_ray_origin(from_point, from_error, from_normal, to_point - from_point);
    let target = offset_ray_origin(to_point, to_error, to_normal, origin - to_point);
    Ray::with_t_max(origin, target - origin, 1.0 - SHADOW_EPSILON)
}

// ---------------------------------------------------------------------------
// Samples of points on surfaces
// ---------------------------------------------------------------------------

/// A point drawn on a surface with a density per unit area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AreaSample {
    /// The sampled point.
    pub point: Point3<f64>,
    /// The unit geometric normal there (as a [`Hit`] at that point reports it).
    pub normal: Vector3<f64>,
    /// A bound on the rounding error of `point`, as in [`Hit::point_error`].
    pub point_error: Vector3<f64>,
    /// The density with respect to surface area, in inverse units of area
    /// (1/area for a uniform sampler).
    pub pdf_area: f64,
}

impl AreaSample {
    /// The sample as seen from `reference`: the unit direction to it, the
    /// distance, and the density converted to solid angle,
    /// pdf_ω = pdf_A · d² / |cos θ| (from dω = cos θ dA / d², θ between the
    /// normal and the direction). `None` when the point coincides with `reference` or
    /// the direction grazes the surface (the density would be infinite).
    pub fn toward(&self, reference: &Point3<f64>) -> Option<DirectionSample> {
        let to_point = self.point - reference;
        let distance_squared = to_point.norm_squared();
        let distance = distance_squared.sqrt();
        let wi = try_normalize(to_point)?;
        let cos_theta = self.normal.dot(&wi).abs();
        let pdf = self.pdf_area * distance_squared / cos_theta;
        (pdf.is_finite() && pdf > 0.0).then_some(DirectionSample {
            point: self.point,
            normal: self.normal,
            point_error: self.point_error,
            wi,
            distance,
            pdf_solid_angle: pdf,
        })
    }
}

/// A point on a surface drawn for a reference point, with its density per
/// unit solid angle at the reference point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionSample {
    /// The sampled point.
    pub point: Point3<f64>,
    /// The unit geometric normal there.
    pub normal: Vector3<f64>,
    /// A bound on the rounding error of `point`.
    pub point_error: Vector3<f64>,
    /// The unit direction from the reference point to `point`.
    pub wi: Vector3<f64>,
    /// The distance from the reference point to `point`.
    pub distance: f64,
    /// The density of `wi` with respect to solid angle at the reference
    /// point, sr⁻¹.
    pub pdf_solid_angle: f64,
}

/// The solid-angle density at `reference` of a point drawn with area
/// density `pdf_area` at `point` with unit normal `normal`:
/// pdf_A · d² / |cos θ|, or 0 where that is infinite or undefined (a
/// grazing direction, or `point` at `reference`), as pbrt-v4's
/// `Shape::PDF` does.
pub fn solid_angle_pdf(
    pdf_area: f64,
    reference: &Point3<f64>,
    point: &Point3<f64>,
    normal: &Vector3<f64>,
) -> f64 {
    let to_point = point - reference;
    let distance_squared = to_point.norm_squared();
    let cos_theta = normal.dot(&to_point).abs() / distance_squared.sqrt();
    let pdf = pdf_area * distance_squared / cos_theta;
    if pdf.is_finite() { pdf } else { 0.0 }
}

// ---------------------------------------------------------------------------
// Affine transforms
// ---------------------------------------------------------------------------

/// An invertible affine map from object space to world space, with its
/// inverse and the matrix that maps normals (the inverse transpose of the
/// linear part).
#[derive(Debug, Clone, PartialEq)]
pub struct Transform {
    to_world: Matrix4<f64>,
    to_object: Matrix4<f64>,
    normal_to_world: Matrix3<f64>,
    determinant: f64,
}

impl Transform {
    /// The identity.
    pub fn identity() -> Self {
        Transform {
            to_world: Matrix4::identity(),
            to_object: Matrix4::identity(),
            normal_to_world: Matrix3::identity(),
            determinant: 1.0,
        }
    }

    /// The transform with world-from-object matrix `to_world`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when an entry is not finite, the last row
    /// is not (0, 0, 0, 1) (a projective matrix), or the linear part is
    /// singular (a scale of 0 in some direction).
    pub fn new(to_world: Matrix4<f64>) -> Result<Self> {
        if to_world.iter().any(|m| !m.is_finite()) {
            return Err(Error::invalid(
                "to_world",
                format!("matrix {to_world} has non-finite entries"),
            ));
        }
        if to_world.row(3) != Matrix4::<f64>::identity().row(3) {
            return Err(Error::invalid(
                "to_world",
                format!(
                    "last row is {}; an affine transform needs (0, 0, 0, 1)",
                    to_world.row(3)
                ),
            ));
        }
        let linear: Matrix3<f64> = to_world.fixed_view::<3, 3>(0, 0).into_owned();
        let determinant = linear.determinant();
        let inverse = match linear.try_inverse() {
            Some(inverse) if determinant != 0.0 && inverse.iter().all(|m| m.is_finite()) => inverse,
            _ => {
                return Err(Error::invalid(
                    "to_world",
                    format!(
                        "matrix {to_world} is singular (determinant {determinant}); \
                         a scale of 0 flattens the shape"
                    ),
                ));
            }
        };
        let translation = to_world.fixed_view::<3, 1>(0, 3).into_owned();
        let mut to_object = Matrix4::identity();
        to_object.fixed_view_mut::<3, 3>(0, 0).copy_from(&inverse);
        to_object
            .fixed_view_mut::<3, 1>(0, 3)
            .copy_from(&(-(inverse * translation)));
        Ok(Transform {
            to_world,
            to_object,
            normal_to_world: inverse.transpose(),
            determinant,
        })
    }

    /// The world-from-object matrix.
    pub fn matrix(&self) -> &Matrix4<f64> {
        &self.to_world
    }

    /// The object-from-world matrix.
    pub fn inverse_matrix(&self) -> &Matrix4<f64> {
        &self.to_object
    }

    /// The determinant of the linear part: the factor by which volumes
    /// scale; negative for a transform that mirrors.
    pub fn determinant(&self) -> f64 {
        self.determinant
    }

    /// An object-space point in world space.
    pub fn point(&self, p: &Point3<f64>) -> Point3<f64> {
        affine_point(&self.to_world, p)
    }

    /// An object-space vector (a direction or a difference of points) in
    /// world space.
    pub fn vector(&self, v: &Vector3<f64>) -> Vector3<f64> {
        affine_vector(&self.to_world, v)
    }

    /// An object-space normal in world space, by the inverse transpose, and
    /// normalised (zero stays zero).
    pub fn normal(&self, n: &Vector3<f64>) -> Vector3<f64> {
        try_normalize(self.normal_to_world * n).unwrap_or_else(Vector3::zeros)
    }

    /// A world-space point in object space.
    pub fn point_to_object(&self, p: &Point3<f64>) -> Point3<f64> {
        affine_point(&self.to_object, p)
    }

    /// A world-space vector in object space.
    pub fn vector_to_object(&self, v: &Vector3<f64>) -> Vector3<f64> {
        affine_vector(&self.to_object, v)
    }
}

/// m·p for an affine m, in pbrt's order of operations.
#[inline]
fn affine_point(m: &Matrix4<f64>, p: &Point3<f64>) -> Point3<f64> {
    // Column-major: m[(i, j)] = m[i + 4j].
    let m = m.as_slice();
    let (x, y, z) = (p.x, p.y, p.z);
    let row = |i: usize| (m[i] * x + m[i + 4] * y) + (m[i + 8] * z + m[i + 12]);
    Point3::new(row(0), row(1), row(2))
}

/// The linear part of an affine m applied to v.
#[inline]
fn affine_vector(m: &Matrix4<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let m = m.as_slice();
    let (x, y, z) = (v.x, v.y, v.z);
    let row = |i: usize| m[i] * x + m[i + 4] * y + m[i + 8] * z;
    Vector3::new(row(0), row(1), row(2))
}

// ---------------------------------------------------------------------------
// Bounding boxes
// ---------------------------------------------------------------------------

/// An axis-aligned bounding box; empty when `min` exceeds `max` in some
/// axis ([`Aabb::EMPTY`] has min = +∞, max = −∞).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// The least corner.
    pub min: Point3<f64>,
    /// The greatest corner.
    pub max: Point3<f64>,
}

impl Default for Aabb {
    fn default() -> Self {
        Aabb::EMPTY
    }
}

impl Aabb {
    /// The empty box, identity of [`Aabb::union`].
    pub const EMPTY: Aabb = Aabb {
        min: Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY),
        max: Point3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY),
    };

    /// The least box holding two points (in any order).
    pub fn new(a: Point3<f64>, b: Point3<f64>) -> Self {
        Aabb {
            min: a.inf(&b),
            max: a.sup(&b),
        }
    }

    /// The box holding just `p`.
    pub fn from_point(p: Point3<f64>) -> Self {
        Aabb { min: p, max: p }
    }

    /// Whether the box holds no point.
    pub fn is_empty(&self) -> bool {
        (0..3).any(|i| {
            !matches!(
                self.min[i].partial_cmp(&self.max[i]),
                Some(Ordering::Less | Ordering::Equal)
            )
        })
    }

    /// The least box holding both boxes.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: self.min.inf(&other.min),
            max: self.max.sup(&other.max),
        }
    }

    /// The least box holding this box and `p`.
    pub fn union_point(&self, p: &Point3<f64>) -> Aabb {
        Aabb {
            min: self.min.inf(p),
            max: self.max.sup(p),
        }
    }

    /// The box grown by `pad` on every side.
    pub fn padded(&self, pad: &Vector3<f64>) -> Aabb {
        Aabb {
            min: self.min - pad,
            max: self.max + pad,
        }
    }

    /// `max − min` (zero for an empty box).
    pub fn diagonal(&self) -> Vector3<f64> {
        if self.is_empty() {
            Vector3::zeros()
        } else {
            self.max - self.min
        }
    }

    /// The surface area 2(dx·dy + dy·dz + dz·dx); 0 for an empty box.
    pub fn surface_area(&self) -> f64 {
        let d = self.diagonal();
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }

    /// The centre (NaN for an empty box).
    pub fn centroid(&self) -> Point3<f64> {
        nalgebra::center(&self.min, &self.max)
    }

    /// The axis (0, 1, 2 for x, y, z) along which the box is longest.
    pub fn max_extent_axis(&self) -> usize {
        let d = self.diagonal();
        if d.x >= d.y && d.x >= d.z {
            0
        } else if d.y >= d.z {
            1
        } else {
            2
        }
    }

    /// Whether `p` lies in the closed box.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        (0..3).all(|i| self.min[i] <= p[i] && p[i] <= self.max[i])
    }

    /// The parameter interval [t₀, t₁] ⊆ [0, `ray.t_max`] over which the ray
    /// lies in the box, or `None` when it misses (see [`Aabb::hit_by`]).
    pub fn intersect_ray(&self, ray: &Ray) -> Option<(f64, f64)> {
        if !ray.is_valid() {
            return None;
        }
        self.slab_interval(&SlabRay::new(ray), ray.t_max)
    }

    /// Whether the ray meets the box for some t in [0, `t_max`]: the slab
    /// test of pbrt-v4's `Bounds3::IntersectP`, whose far distances are
    /// enlarged by 1 + 2γ₃ so that rounding never misses a box the exact ray
    /// meets. A direction component of ±0 (or one so small that its inverse
    /// overflows) is handled without arithmetic: the ray meets that slab iff
    /// its origin lies in it, boundary included, so no 0 · ∞ = NaN arises.
    pub fn hit_by(&self, ray: &SlabRay, t_max: f64) -> bool {
        self.slab_interval(ray, t_max).is_some()
    }

    #[inline]
    fn slab_interval(&self, ray: &SlabRay, t_max: f64) -> Option<(f64, f64)> {
        slab_interval(
            [self.min.x, self.min.y, self.min.z],
            [self.max.x, self.max.y, self.max.z],
            ray,
            t_max,
        )
    }
}

/// 1 + 2γ₃, the factor by which the slab test enlarges far distances
/// (pbrt-v4 `Bounds3::IntersectP`).
const SLAB_FAR_SCALE: f64 = 1.0 + 2.0 * gamma(3);

/// The slab test of [`Aabb::hit_by`] on a box given by its corners.
///
/// Branch free: the near and far planes of each slab are chosen by the
/// sign of the inverse direction (so −0, whose inverse is −∞, counts as
/// negative), and a distance that is NaN (0 · ∞, an origin on the plane of
/// a slab the ray is parallel to) constrains nothing, since the comparisons
/// that keep the larger near and the smaller far distance are false for
/// NaN. For a direction component of ±0 this gives what the exact ray
/// does: outside the slab both distances are +∞ (then t₀ = +∞ is a miss)
/// or both −∞ (then t₁ = −∞); inside it the near one is −∞ or NaN and the
/// far one +∞ or NaN, no constraint either way.
#[inline(always)]
pub(crate) fn slab_interval(
    min: [f64; 3],
    max: [f64; 3],
    ray: &SlabRay,
    t_max: f64,
) -> Option<(f64, f64)> {
    let mut t0 = 0.0_f64;
    let mut t1 = t_max;
    for axis in 0..3 {
        let (near, far) = if ray.negative[axis] {
            (max[axis], min[axis])
        } else {
            (min[axis], max[axis])
        };
        let o = ray.origin[axis];
        let t_near = (near - o) * ray.inverse_direction[axis];
        let t_far = (far - o) * ray.far_inverse_direction[axis];
        if t_near > t0 {
            t0 = t_near;
        }
        if t_far < t1 {
            t1 = t_far;
        }
    }
    (t0 <= t1 && t0 < f64::INFINITY).then_some((t0, t1))
}

/// A ray prepared for many slab tests: its inverse direction (±∞ for a
/// component of ±0, or one so small that its inverse overflows), that
/// inverse enlarged by 1 + 2γ₃ for far distances, and the signs of the
/// inverse, which pick each slab's near plane.
#[derive(Debug, Clone, Copy)]
pub struct SlabRay {
    pub(crate) origin: [f64; 3],
    pub(crate) inverse_direction: [f64; 3],
    /// `inverse_direction` × (1 + 2γ₃): (far − o) times this has the two
    /// roundings of pbrt's (far − o) · inverse · (1 + 2γ₃), so the same
    /// bound.
    pub(crate) far_inverse_direction: [f64; 3],
    /// Whether each inverse component is negative (−0 included): the slab's
    /// near plane is then its upper one.
    pub(crate) negative: [bool; 3],
    /// Whether each direction component is negative (−0 not).
    direction_negative: [bool; 3],
}

impl SlabRay {
    /// Prepares `ray` (whose validity the caller has checked, [`Ray::is_valid`]).
    #[inline]
    pub fn new(ray: &Ray) -> Self {
        let d = [ray.direction.x, ray.direction.y, ray.direction.z];
        let inverse_direction = d.map(|c| 1.0 / c);
        SlabRay {
            origin: [ray.origin.x, ray.origin.y, ray.origin.z],
            inverse_direction,
            far_inverse_direction: inverse_direction.map(|c| c * SLAB_FAR_SCALE),
            negative: inverse_direction.map(|c| c < 0.0),
            direction_negative: d.map(|c| c < 0.0),
        }
    }

    /// Whether the direction's component along `axis` is negative (−0 is
    /// not), the order in which to visit children split along that axis.
    pub fn direction_is_negative(&self, axis: usize) -> bool {
        self.direction_negative[axis]
    }
}

// ---------------------------------------------------------------------------
// Triangles
// ---------------------------------------------------------------------------

/// A triangle with optional per-vertex normals and uvs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    /// The vertices p₀, p₁, p₂; the winding normal is (p₁ − p₀) × (p₂ − p₀).
    pub vertices: [Point3<f64>; 3],
    /// Vertex normals for shading (any non-zero length; interpolated and
    /// normalised at a hit).
    pub normals: Option<[Vector3<f64>; 3]>,
    /// Vertex uvs.
    pub uvs: Option<[Point2<f64>; 3]>,
}

impl Triangle {
    /// A flat triangle without uvs.
    pub fn new(p0: Point3<f64>, p1: Point3<f64>, p2: Point3<f64>) -> Self {
        Triangle {
            vertices: [p0, p1, p2],
            normals: None,
            uvs: None,
        }
    }

    /// The area ½|(p₁ − p₀) × (p₂ − p₀)|.
    pub fn area(&self) -> f64 {
        triangle_area(&self.vertices)
    }

    /// The unit winding normal, or `None` for a degenerate triangle.
    pub fn geometric_normal(&self) -> Option<Vector3<f64>> {
        let [p0, p1, p2] = self.vertices;
        try_normalize((p1 - p0).cross(&(p2 - p0)))
    }

    /// The bounding box of the vertices.
    pub fn bounds(&self) -> Aabb {
        let [p0, p1, p2] = self.vertices;
        Aabb::new(p0, p1).union_point(&p2)
    }

    /// The hit of `ray` on the triangle, by the watertight test of Woop et
    /// al. (2013) (module docs); `None` for a miss, an invalid ray, or a
    /// degenerate triangle. `shape` and `primitive` of the hit are 0.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        if !ray.is_valid() {
            return None;
        }
        let candidate = intersect_triangle(&TriangleRay::new(ray), &self.vertices, ray.t_max)?;
        Some(triangle_hit(
            &self.vertices,
            self.normals.as_ref(),
            self.uvs.as_ref(),
            &candidate,
        ))
    }

    /// A point uniformly distributed over the triangle from two uniform
    /// numbers in [0, 1), by Heitz's (2019) low-distortion map as in
    /// pbrt-v4; `pdf_area` = 1/area (+∞ for a degenerate triangle).
    pub fn sample_point(&self, u: [f64; 2]) -> AreaSample {
        let b = sample_uniform_triangle(u);
        let [p0, p1, p2] = self.vertices;
        let point = Point3::from(p0.coords * b[0] + p1.coords * b[1] + p2.coords * b[2]);
        let point_error = gamma(6)
            * ((p0.coords * b[0]).abs() + (p1.coords * b[1]).abs() + (p2.coords * b[2]).abs());
        AreaSample {
            point,
            normal: self.geometric_normal().unwrap_or_else(Vector3::z),
            point_error,
            pdf_area: 1.0 / self.area(),
        }
    }
}

fn triangle_area(p: &[Point3<f64>; 3]) -> f64 {
    0.5 * (p[1] - p[0]).cross(&(p[2] - p[0])).norm()
}

/// Barycentrics (b₀, b₁, b₂) uniform over the triangle (Heitz 2019).
fn sample_uniform_triangle(u: [f64; 2]) -> [f64; 3] {
    let (b0, b1) = if u[0] < u[1] {
        let b0 = u[0] / 2.0;
        (b0, u[1] - b0)
    } else {
        let b1 = u[1] / 2.0;
        (u[0] - b1, b1)
    };
    [b0, b1, 1.0 - b0 - b1]
}

/// The result of a ray–primitive test before the full [`Hit`] is built:
/// the ray parameter, and barycentrics (triangles) or object-space x, y
/// (rectangles, disks) in `b`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Candidate {
    pub(crate) t: f64,
    pub(crate) b: [f64; 3],
}

/// The per-ray part of the watertight triangle test: the permutation that
/// makes the direction's largest component z, and the shear that maps the
/// direction to +z (Woop et al. 2013, §3).
#[derive(Debug, Clone, Copy)]
pub(crate) struct TriangleRay {
    origin: Point3<f64>,
    k: [usize; 3],
    shear: [f64; 3],
}

impl TriangleRay {
    pub(crate) fn new(ray: &Ray) -> Self {
        let d = ray.direction;
        let kz = d.iamax();
        let kx = (kz + 1) % 3;
        let ky = (kx + 1) % 3;
        let dz = d[kz];
        TriangleRay {
            origin: ray.origin,
            k: [kx, ky, kz],
            shear: [-d[kx] / dz, -d[ky] / dz, 1.0 / dz],
        }
    }
}

/// The 2-D edge function a.x·b.y − a.y·b.x with the exact sign: the plain
/// formula where its value exceeds its rounding-error bound, Kahan's
/// difference of products otherwise. Swapping a and b negates the sign
/// exactly, so two triangles sharing an edge see it from opposite sides.
#[inline]
fn edge_function(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let ab = a[0] * b[1];
    let cd = a[1] * b[0];
    let e = ab - cd;
    if e.abs() > gamma(3) * (ab.abs() + cd.abs()) {
        e
    } else {
        difference_of_products(a[0], b[1], a[1], b[0])
    }
}

/// Whether a triangle owns its edge from `a` to `b` when the ray passes
/// exactly through it (edge function 0), `sign` being the sign of the
/// triangle's determinant: the rule of an infinitesimal shift of the ray
/// to (−ε, η) in the sheared plane, η ≪ ε, so that of the triangles sharing
/// the edge (or a vertex) exactly one is hit.
#[inline]
fn owns_edge(a: &[f64; 3], b: &[f64; 3], sign: f64) -> bool {
    let dx = (b[0] - a[0]) * sign;
    let dy = (b[1] - a[1]) * sign;
    dy > 0.0 || (dy == 0.0 && dx > 0.0)
}

/// The watertight ray/triangle test (Woop, Benthin & Wald 2013, as in
/// pbrt-v4 `IntersectTriangle`), for 0 < t < `t_max`.
#[inline]
pub(crate) fn intersect_triangle(
    ray: &TriangleRay,
    p: &[Point3<f64>; 3],
    t_max: f64,
) -> Option<Candidate> {
    // Translate to the ray origin, permute, and shear x and y (in scalars:
    // this is the innermost loop of every render).
    let [kx, ky, kz] = ray.k;
    let [sx, sy, sz] = ray.shear;
    let o = [ray.origin.x, ray.origin.y, ray.origin.z];
    let q = p.map(|v| {
        let v = [v.x - o[0], v.y - o[1], v.z - o[2]];
        [v[kx] + sx * v[kz], v[ky] + sy * v[kz], v[kz]]
    });
    // Edge functions; the ray hits iff all have one sign.
    let e0 = edge_function(&q[1], &q[2]);
    let e1 = edge_function(&q[2], &q[0]);
    let e2 = edge_function(&q[0], &q[1]);
    if (e0 < 0.0 || e1 < 0.0 || e2 < 0.0) && (e0 > 0.0 || e1 > 0.0 || e2 > 0.0) {
        return None;
    }
    let det = e0 + e1 + e2;
    if det == 0.0 || is_degenerate(p) {
        return None;
    }
    // A ray exactly on an edge belongs to one of the triangles sharing it.
    if e0 == 0.0 || e1 == 0.0 || e2 == 0.0 {
        let sign = det.signum();
        let owned = (e0 != 0.0 || owns_edge(&q[1], &q[2], sign))
            && (e1 != 0.0 || owns_edge(&q[2], &q[0], sign))
            && (e2 != 0.0 || owns_edge(&q[0], &q[1], sign));
        if !owned {
            return None;
        }
    }
    // Scaled distance, and the barycentric coordinates and t.
    let z = [q[0][2] * sz, q[1][2] * sz, q[2][2] * sz];
    let t_scaled = e0 * z[0] + e1 * z[1] + e2 * z[2];
    let inverse_det = 1.0 / det;
    let t = t_scaled * inverse_det;
    if t >= t_max || t.is_nan() {
        return None;
    }
    // Require t to exceed its rounding-error bound (pbrt-v4 §6.8.4).
    let max_z = z[0].abs().max(z[1].abs()).max(z[2].abs());
    let max_x = q[0][0].abs().max(q[1][0].abs()).max(q[2][0].abs());
    let max_y = q[0][1].abs().max(q[1][1].abs()).max(q[2][1].abs());
    let delta_z = gamma(3) * max_z;
    let delta_x = gamma(5) * (max_x + max_z);
    let delta_y = gamma(5) * (max_y + max_z);
    let delta_e = 2.0 * (gamma(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
    let max_e = e0.abs().max(e1.abs()).max(e2.abs());
    let delta_t =
        3.0 * (gamma(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) * inverse_det.abs();
    if t <= delta_t {
        return None;
    }
    Some(Candidate {
        t,
        b: [e0 * inverse_det, e1 * inverse_det, e2 * inverse_det],
    })
}

/// Whether the triangle's vertices are collinear (its cross product is 0).
#[inline]
fn is_degenerate(p: &[Point3<f64>; 3]) -> bool {
    let a = [p[2].x - p[0].x, p[2].y - p[0].y, p[2].z - p[0].z];
    let b = [p[1].x - p[0].x, p[1].y - p[0].y, p[1].z - p[0].z];
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    c[0] * c[0] + c[1] * c[1] + c[2] * c[2] == 0.0
}

/// The full hit on a triangle from its test's candidate.
pub(crate) fn triangle_hit(
    p: &[Point3<f64>; 3],
    normals: Option<&[Vector3<f64>; 3]>,
    uvs: Option<&[Point2<f64>; 3]>,
    candidate: &Candidate,
) -> Hit {
    let [b0, b1, b2] = candidate.b;
    let point = Point3::from(p[0].coords * b0 + p[1].coords * b1 + p[2].coords * b2);
    let point_error =
        gamma(7) * ((p[0].coords * b0).abs() + (p[1].coords * b1).abs() + (p[2].coords * b2).abs());
    let dp02 = p[0] - p[2];
    let dp12 = p[1] - p[2];
    let geometric_normal = try_normalize(dp02.cross(&dp12)).unwrap_or_else(Vector3::z);
    let default_uvs = [
        Point2::new(0.0, 0.0),
        Point2::new(1.0, 0.0),
        Point2::new(0.0, 1.0),
    ];
    let uv_vertices = uvs.unwrap_or(&default_uvs);
    let uv = Point2::from(
        uv_vertices[0].coords * b0 + uv_vertices[1].coords * b1 + uv_vertices[2].coords * b2,
    );
    // ∂p/∂u from the uv parameterisation (pbrt-v4 §6.5.3).
    let duv02 = uv_vertices[0] - uv_vertices[2];
    let duv12 = uv_vertices[1] - uv_vertices[2];
    let uv_det = duv02.x * duv12.y - duv02.y * duv12.x;
    let dpdu = usable_tangent(
        (dp02 * duv12.y - dp12 * duv02.y) / uv_det,
        &geometric_normal,
    );
    let shading_normal = normals
        .and_then(|n| try_normalize(n[0] * b0 + n[1] * b1 + n[2] * b2))
        .unwrap_or(geometric_normal);
    Hit {
        t: candidate.t,
        point,
        point_error,
        geometric_normal,
        shading_normal,
        dpdu,
        uv,
        shape: 0,
        primitive: 0,
    }
}

// ---------------------------------------------------------------------------
// Meshes
// ---------------------------------------------------------------------------

/// A triangle mesh: vertex positions, optional vertex normals and uvs, and
/// triangles as triples of vertex indices.
#[derive(Debug, Clone)]
pub struct Mesh {
    positions: Vec<Point3<f64>>,
    normals: Option<Vec<Vector3<f64>>>,
    uvs: Option<Vec<Point2<f64>>>,
    indices: Vec<[u32; 3]>,
    /// Cumulative triangle areas, built on the first [`Mesh::sample_point`].
    area_cdf: OnceLock<Vec<f64>>,
}

impl PartialEq for Mesh {
    fn eq(&self, other: &Self) -> bool {
        self.positions == other.positions
            && self.normals == other.normals
            && self.uvs == other.uvs
            && self.indices == other.indices
    }
}

impl Mesh {
    /// A mesh from its parts.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when a coordinate, normal or uv is not
    /// finite, `normals` or `uvs` is not one per vertex, an index is out of
    /// range, or there are more vertices than a `u32` can index.
    pub fn new(
        positions: Vec<Point3<f64>>,
        indices: Vec<[u32; 3]>,
        normals: Option<Vec<Vector3<f64>>>,
        uvs: Option<Vec<Point2<f64>>>,
    ) -> Result<Mesh> {
        let n = positions.len();
        if u32::try_from(n).is_err() {
            return Err(Error::invalid(
                "mesh",
                format!("{n} vertices; at most {} can be indexed", u32::MAX),
            ));
        }
        if let Some(i) = positions
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            return Err(Error::invalid(
                "mesh",
                format!(
                    "vertex {i} at {:?} is not finite",
                    positions[i].coords.as_slice()
                ),
            ));
        }
        if let Some(normals) = &normals {
            if normals.len() != n {
                return Err(Error::invalid(
                    "mesh",
                    format!(
                        "{} normals for {n} vertices; give one per vertex",
                        normals.len()
                    ),
                ));
            }
            if let Some(i) = normals
                .iter()
                .position(|v| !v.iter().all(|c| c.is_finite()))
            {
                return Err(Error::invalid("mesh", format!("normal {i} is not finite")));
            }
        }
        if let Some(uvs) = &uvs {
            if uvs.len() != n {
                return Err(Error::invalid(
                    "mesh",
                    format!("{} uvs for {n} vertices; give one per vertex", uvs.len()),
                ));
            }
            if let Some(i) = uvs.iter().position(|v| !v.iter().all(|c| c.is_finite())) {
                return Err(Error::invalid("mesh", format!("uv {i} is not finite")));
            }
        }
        for (t, triangle) in indices.iter().enumerate() {
            if let Some(&bad) = triangle.iter().find(|&&i| i as usize >= n) {
                return Err(Error::invalid(
                    "mesh",
                    format!("triangle {t} refers to vertex {bad}, but the mesh has {n} vertices"),
                ));
            }
        }
        Ok(Mesh {
            positions,
            normals,
            uvs,
            indices,
            area_cdf: OnceLock::new(),
        })
    }

    /// Mitsuba 3's `cube`: [−1, 1]³ as 12 triangles over 24 vertices with
    /// outward face normals and each face's uvs covering [0, 1]², placed by
    /// `to_world`.
    ///
    /// # Errors
    /// As [`Transform::new`] for a bad `to_world`.
    pub fn cube(to_world: &Matrix4<f64>) -> Result<Mesh> {
        #[rustfmt::skip]
        const P: [[f64; 3]; 24] = [
            [1., -1., -1.], [1., -1., 1.], [-1., -1., 1.], [-1., -1., -1.],
            [1., 1., -1.], [-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.],
            [1., -1., -1.], [1., 1., -1.], [1., 1., 1.], [1., -1., 1.],
            [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.], [-1., -1., 1.],
            [-1., -1., 1.], [-1., 1., 1.], [-1., 1., -1.], [-1., -1., -1.],
            [1., 1., -1.], [1., -1., -1.], [-1., -1., -1.], [-1., 1., -1.],
        ];
        #[rustfmt::skip]
        const N: [[f64; 3]; 6] = [
            [0., -1., 0.], [0., 1., 0.], [1., 0., 0.], [0., 0., 1.], [-1., 0., 0.], [0., 0., -1.],
        ];
        const UV: [[f64; 2]; 4] = [[0., 1.], [1., 1.], [1., 0.], [0., 0.]];
        let positions = P.iter().map(|p| Point3::new(p[0], p[1], p[2])).collect();
        let normals = (0..24).map(|i| Vector3::from(N[i / 4])).collect();
        let uvs = (0..24)
            .map(|i| Point2::new(UV[i % 4][0], UV[i % 4][1]))
            .collect();
        let indices = (0..6u32)
            .flat_map(|f| {
                let b = 4 * f;
                [[b, b + 1, b + 2], [b + 3, b, b + 2]]
            })
            .collect();
        let cube = Mesh::new(positions, indices, Some(normals), Some(uvs))?;
        cube.transformed(to_world)
    }

    /// The mesh placed in the world by `to_world`: positions by the matrix,
    /// normals by its inverse transpose (normalised); when the matrix
    /// mirrors, each triangle is rewound so its winding normal still agrees
    /// with the transformed normals (module docs).
    ///
    /// # Errors
    /// As [`Transform::new`] for a bad `to_world`.
    pub fn transformed(&self, to_world: &Matrix4<f64>) -> Result<Mesh> {
        Ok(self.transformed_by(&Transform::new(*to_world)?))
    }

    /// The mesh placed in the world by `transform` (see [`Mesh::transformed`]).
    pub fn transformed_by(&self, transform: &Transform) -> Mesh {
        let mirror = transform.determinant() < 0.0;
        Mesh {
            positions: self.positions.iter().map(|p| transform.point(p)).collect(),
            normals: self
                .normals
                .as_ref()
                .map(|ns| ns.iter().map(|n| transform.normal(n)).collect()),
            uvs: self.uvs.clone(),
            indices: if mirror {
                self.indices.iter().map(|&[a, b, c]| [a, c, b]).collect()
            } else {
                self.indices.clone()
            },
            area_cdf: OnceLock::new(),
        }
    }

    /// The vertex positions.
    pub fn positions(&self) -> &[Point3<f64>] {
        &self.positions
    }

    /// The vertex normals, if the mesh has them.
    pub fn normals(&self) -> Option<&[Vector3<f64>]> {
        self.normals.as_deref()
    }

    /// The vertex uvs, if the mesh has them.
    pub fn uvs(&self) -> Option<&[Point2<f64>]> {
        self.uvs.as_deref()
    }

    /// The triangles, as vertex indices.
    pub fn indices(&self) -> &[[u32; 3]] {
        &self.indices
    }

    /// The number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len()
    }

    /// The three vertex positions of triangle `i`.
    ///
    /// # Panics
    /// If `i` ≥ [`Mesh::triangle_count`].
    #[inline]
    pub fn triangle_positions(&self, i: usize) -> [Point3<f64>; 3] {
        self.indices[i].map(|v| self.positions[v as usize])
    }

    /// Triangle `i` with its normals and uvs.
    ///
    /// # Panics
    /// If `i` ≥ [`Mesh::triangle_count`].
    pub fn triangle(&self, i: usize) -> Triangle {
        let index = self.indices[i];
        Triangle {
            vertices: index.map(|v| self.positions[v as usize]),
            normals: self.normals.as_ref().map(|n| index.map(|v| n[v as usize])),
            uvs: self.uvs.as_ref().map(|uv| index.map(|v| uv[v as usize])),
        }
    }

    /// The sum of the triangles' areas.
    pub fn surface_area(&self) -> f64 {
        (0..self.indices.len())
            .map(|i| triangle_area(&self.triangle_positions(i)))
            .sum()
    }

    /// The bounding box of the vertices that triangles use.
    pub fn bounds(&self) -> Aabb {
        self.indices.iter().flatten().fold(Aabb::EMPTY, |b, &v| {
            b.union_point(&self.positions[v as usize])
        })
    }

    /// The closest hit of `ray` on any triangle, by testing each in turn (for
    /// a few triangles or for testing; use [`super::bvh::Bvh`] for a scene).
    /// The hit's `primitive` is the triangle's index.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        Shape::intersect_primitives(
            ray,
            self.indices.len(),
            |i, triangle_ray, t_max| self.candidate(i, triangle_ray, t_max),
            |i, candidate| self.hit(i, candidate),
        )
    }

    #[inline]
    pub(crate) fn candidate(&self, i: usize, ray: &TriangleRay, t_max: f64) -> Option<Candidate> {
        intersect_triangle(ray, &self.triangle_positions(i), t_max)
    }

    pub(crate) fn hit(&self, i: usize, candidate: &Candidate) -> Hit {
        let triangle = self.triangle(i);
        let mut hit = triangle_hit(
            &triangle.vertices,
            triangle.normals.as_ref(),
            triangle.uvs.as_ref(),
            candidate,
        );
        hit.primitive = i;
        hit
    }

    /// A point uniformly distributed over the whole mesh by area: `u[0]`
    /// picks a triangle in proportion to its area and is reused inside it.
    /// `pdf_area` = 1/[`Mesh::surface_area`]. `None` for a mesh of zero
    /// area. The first call builds (and keeps) a table of the areas.
    pub fn sample_point(&self, u: [f64; 2]) -> Option<AreaSample> {
        let cdf = self.area_cdf.get_or_init(|| {
            let mut total = 0.0;
            (0..self.indices.len())
                .map(|i| {
                    total += triangle_area(&self.triangle_positions(i));
                    total
                })
                .collect()
        });
        let total = *cdf.last()?;
        if !(total > 0.0 && total.is_finite()) {
            return None;
        }
        let target = u[0] * total;
        let i = cdf.partition_point(|&c| c <= target).min(cdf.len() - 1);
        let below = if i == 0 { 0.0 } else { cdf[i - 1] };
        let area = cdf[i] - below;
        let u0 = ((target - below) / area).clamp(0.0, 1.0 - f64::EPSILON / 2.0);
        let mut sample = self.triangle(i).sample_point([u0, u[1]]);
        sample.pdf_area = 1.0 / total;
        Some(sample)
    }

    /// The mesh in a Wavefront OBJ text (`source_name` names it in errors).
    ///
    /// Reads `v x y z [w]` (or `v x y z r g b`; w and colours are ignored),
    /// `vt u [v [w]]`, `vn x y z`, and `f` with corners `v`, `v/vt`,
    /// `v//vn` or `v/vt/vn`, indices counting from 1, or back from −1 for
    /// the most recent. A polygon of n corners becomes n − 2 triangles
    /// fanned around its first corner. `#` starts a comment, and a line
    /// ending in `\` continues on the next. `o`, `g`, `s`, `usemtl` and
    /// `mtllib` are ignored, and so are `l` and `p` (lines and points,
    /// which have no area to render).
    ///
    /// Corners are merged into one vertex where they share (v, vt, vn). When
    /// some corners carry normals and others do not, the latter get their
    /// polygon's (Newell) normal, flat shading; corners without uvs when
    /// others have them get uv (0, 0). A file without faces gives an empty
    /// mesh.
    ///
    /// ```
    /// use tristimulus::render::geometry::Mesh;
    ///
    /// let quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    /// let mesh = Mesh::from_obj(quad, "quad.obj")?;
    /// assert_eq!(mesh.triangle_count(), 2);
    /// assert_eq!(mesh.surface_area(), 1.0);
    ///
    /// let error = Mesh::from_obj("v 0 0 0\nf 1 2 3\n", "bad.obj").unwrap_err();
    /// assert!(error.to_string().contains("bad.obj line 2: vertex index 2 is out of range"));
    /// # Ok::<(), tristimulus::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the source and line for: an
    /// unknown statement, a number that does not parse or is not finite, a
    /// wrong count of numbers, a face of fewer than 3 corners, a malformed
    /// corner, and an index that is 0 or refers to an element not yet
    /// defined.
    pub fn from_obj(text: &str, source_name: &str) -> Result<Mesh> {
        parse_obj(text, source_name)
    }
}

// ---------------------------------------------------------------------------
// Wavefront OBJ
// ---------------------------------------------------------------------------

#[derive(Debug, Clone, Copy)]
struct ObjCorner {
    v: usize,
    vt: Option<usize>,
    vn: Option<usize>,
}

/// The normal a merged vertex carries: a given `vn`, its face's own normal
/// (when other corners have normals and this one does not), or none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum ObjNormal {
    None,
    Given(usize),
    Face(usize),
}

fn strip_comment(line: &str) -> &str {
    line.find('#').map_or(line, |i| &line[..i])
}

/// Parses up to `N` finite numbers from `tokens`; returns them and how many.
fn obj_numbers<'a, const N: usize>(
    tokens: impl Iterator<Item = &'a str>,
) -> std::result::Result<([f64; N], usize), String> {
    let mut values = [0.0; N];
    let mut count = 0;
    for token in tokens {
        if count == N {
            return Err(format!("more than {N} numbers"));
        }
        let value: f64 = token
            .parse()
            .map_err(|_| format!("`{token}` is not a number"))?;
        if !value.is_finite() {
            return Err(format!("`{token}` is not a finite number"));
        }
        values[count] = value;
        count += 1;
    }
    Ok((values, count))
}

/// Resolves an OBJ index (1-based, or negative from the end) against the
/// `count` elements defined so far.
fn obj_index(
    token: &str,
    count: usize,
    (what, plural): (&str, &str),
) -> std::result::Result<usize, String> {
    let index: i64 = token
        .parse()
        .map_err(|_| format!("`{token}` is not a {what} index"))?;
    let noun = if count == 1 { what } else { plural };
    let out_of_range =
        || format!("{what} index {index} is out of range; {count} {noun} defined before this line");
    match index {
        0 => Err(format!(
            "{what} index 0; OBJ indices count from 1, or back from -1"
        )),
        i if i > 0 => usize::try_from(i - 1)
            .ok()
            .filter(|&i| i < count)
            .ok_or_else(out_of_range),
        i => usize::try_from(i.unsigned_abs())
            .ok()
            .filter(|&back| back <= count)
            .map(|back| count - back)
            .ok_or_else(out_of_range),
    }
}

fn obj_corner(
    token: &str,
    counts: (usize, usize, usize),
) -> std::result::Result<ObjCorner, String> {
    let mut parts = token.split('/');
    let v = parts.next().unwrap_or("");
    let vt = parts.next();
    let vn = parts.next();
    if parts.next().is_some() {
        return Err(format!(
            "corner `{token}` has more than three indices; expected v, v/vt, v//vn or v/vt/vn"
        ));
    }
    if v.is_empty() {
        return Err(format!("corner `{token}` has no vertex index"));
    }
    let v = obj_index(v, counts.0, ("vertex", "vertices"))?;
    let vt = match vt {
        None => None,
        Some("") if vn.is_some() => None,
        Some("") => return Err(format!("corner `{token}` has an empty texture index")),
        Some(vt) => Some(obj_index(
            vt,
            counts.1,
            ("texture coordinate", "texture coordinates"),
        )?),
    };
    let vn = match vn {
        None => None,
        Some("") => return Err(format!("corner `{token}` has an empty normal index")),
        Some(vn) => Some(obj_index(vn, counts.2, ("normal", "normals"))?),
    };
    Ok(ObjCorner { v, vt, vn })
}

/// The polygon's normal by Newell's method (robust for non-planar and
/// concave polygons); +z for a degenerate one.
fn newell_normal(points: impl Iterator<Item = Point3<f64>> + Clone) -> Vector3<f64> {
    let mut n = Vector3::zeros();
    let next = points.clone().cycle().skip(1);
    for (a, b) in points.zip(next) {
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    try_normalize(n).unwrap_or_else(Vector3::z)
}

fn parse_obj(text: &str, source_name: &str) -> Result<Mesh> {
    let fail = |line: usize, message: String| {
        Error::invalid(
            "Wavefront OBJ",
            format!("{source_name} line {line}: {message}"),
        )
    };
    let mut positions: Vec<Point3<f64>> = Vec::new();
    let mut texcoords: Vec<Point2<f64>> = Vec::new();
    let mut normals: Vec<Vector3<f64>> = Vec::new();
    let mut corners: Vec<ObjCorner> = Vec::new();
    // Each face: the range of its corners in `corners`.
    let mut faces: Vec<(usize, usize)> = Vec::new();

    let mut lines = text.lines().enumerate();
    while let Some((index, first)) = lines.next() {
        let line = index + 1;
        let mut statement = Cow::Borrowed(strip_comment(first));
        while let Some(stripped) = statement.trim_end().strip_suffix('\\') {
            let mut joined = stripped.to_owned();
            if let Some((_, next)) = lines.next() {
                joined.push(' ');
                joined.push_str(strip_comment(next));
            }
            statement = Cow::Owned(joined);
        }
        let mut tokens = statement.split_ascii_whitespace();
        let Some(keyword) = tokens.next() else {
            continue;
        };
        match keyword {
            "v" => {
                let (c, n) =
                    obj_numbers::<6>(tokens).map_err(|m| fail(line, format!("vertex: {m}")))?;
                if !matches!(n, 3 | 4 | 6) {
                    return Err(fail(
                        line,
                        format!("vertex has {n} numbers; expected x y z, x y z w, or x y z r g b"),
                    ));
                }
                positions.push(Point3::new(c[0], c[1], c[2]));
            }
            "vt" => {
                let (c, n) = obj_numbers::<3>(tokens)
                    .map_err(|m| fail(line, format!("texture coordinate: {m}")))?;
                if n == 0 {
                    return Err(fail(
                        line,
                        "texture coordinate has no numbers; expected u [v [w]]".into(),
                    ));
                }
                texcoords.push(Point2::new(c[0], c[1]));
            }
            "vn" => {
                let (c, n) =
                    obj_numbers::<3>(tokens).map_err(|m| fail(line, format!("normal: {m}")))?;
                if n != 3 {
                    return Err(fail(
                        line,
                        format!("normal has {n} numbers; expected x y z"),
                    ));
                }
                normals.push(Vector3::new(c[0], c[1], c[2]));
            }
            "f" => {
                let start = corners.len();
                let counts = (positions.len(), texcoords.len(), normals.len());
                for token in tokens {
                    corners.push(obj_corner(token, counts).map_err(|m| fail(line, m))?);
                }
                let count = corners.len() - start;
                if count < 3 {
                    return Err(fail(
                        line,
                        format!("face has {count} corners; a face needs at least 3"),
                    ));
                }
                faces.push((start, corners.len()));
            }
            "o" | "g" | "s" | "usemtl" | "mtllib" | "l" | "p" => {}
            other => {
                return Err(fail(
                    line,
                    format!(
                        "unknown statement `{other}`; expected v, vt, vn, f \
                         (o, g, s, usemtl, mtllib, l and p are ignored)"
                    ),
                ));
            }
        }
    }

    // Merge corners into vertices and fan-triangulate the polygons.
    let has_uvs = corners.iter().any(|c| c.vt.is_some());
    let has_normals = corners.iter().any(|c| c.vn.is_some());
    let mut merged: HashMap<(usize, Option<usize>, ObjNormal), u32> = HashMap::new();
    let mut out_positions = Vec::new();
    let mut out_normals = Vec::new();
    let mut out_uvs = Vec::new();
    let mut indices = Vec::new();
    let too_many = || {
        Error::invalid(
            "Wavefront OBJ",
            format!("{source_name}: more than {} distinct vertices", u32::MAX),
        )
    };
    for (face, &(start, end)) in faces.iter().enumerate() {
        let polygon = &corners[start..end];
        let face_normal = (has_normals && polygon.iter().any(|c| c.vn.is_none()))
            .then(|| newell_normal(polygon.iter().map(|c| positions[c.v])));
        let mut vertex_ids = Vec::with_capacity(polygon.len());
        for corner in polygon {
            let normal_key = match (has_normals, corner.vn) {
                (false, _) => ObjNormal::None,
                (true, Some(vn)) => ObjNormal::Given(vn),
                (true, None) => ObjNormal::Face(face),
            };
            let key = (corner.v, corner.vt, normal_key);
            let id = match merged.get(&key) {
                Some(&id) => id,
                None => {
                    let id = u32::try_from(out_positions.len()).map_err(|_| too_many())?;
                    out_positions.push(positions[corner.v]);
                    if has_uvs {
                        out_uvs.push(corner.vt.map_or(Point2::origin(), |vt| texcoords[vt]));
                    }
                    match normal_key {
                        ObjNormal::None => {}
                        ObjNormal::Given(vn) => out_normals.push(normals[vn]),
                        ObjNormal::Face(_) => {
                            out_normals.push(face_normal.unwrap_or_else(Vector3::z));
                        }
                    }
                    merged.insert(key, id);
                    id
                }
            };
            vertex_ids.push(id);
        }
        for k in 1..vertex_ids.len() - 1 {
            indices.push([vertex_ids[0], vertex_ids[k], vertex_ids[k + 1]]);
        }
    }
    Mesh::new(
        out_positions,
        indices,
        has_normals.then_some(out_normals),
        has_uvs.then_some(out_uvs),
    )
}

// ---------------------------------------------------------------------------
// Spheres
// ---------------------------------------------------------------------------

/// A sphere, its normal outward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    center: Point3<f64>,
    radius: f64,
}

impl Sphere {
    /// The sphere of `radius` about `center`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] when the centre is not finite or the
    /// radius is not finite and positive.
    pub fn new(center: Point3<f64>, radius: f64) -> Result<Self> {
        if !center.iter().all(|c| c.is_finite()) {
            return Err(Error::invalid(
                "sphere center",
                format!("{:?} is not finite", center.coords.as_slice()),
            ));
        }
        if !(radius > 0.0 && radius.is_finite()) {
            return Err(Error::invalid(
                "sphere radius",
                format!("{radius}; expected a finite radius > 0"),
            ));
        }
        Ok(Sphere { center, radius })
    }

    /// The centre.
    pub fn center(&self) -> Point3<f64> {
        self.center
    }

    /// The radius.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The surface area 4πr².
    pub fn area(&self) -> f64 {
        4.0 * PI * self.radius * self.radius
    }

    /// The bounding box, padded by the rounding error of centre ± radius.
    pub fn bounds(&self) -> Aabb {
        let r = Vector3::repeat(self.radius);
        let pad = (self.center.coords.abs() + r) * gamma(2);
        Aabb::new(self.center - r, self.center + r).padded(&pad)
    }

    /// The closest hit of `ray` with 0 < t < `t_max`, by the quadratic in
    /// the form of Haines et al. (2019): the discriminant from the distance
    /// of the centre to the ray's line, so it stays accurate for a small or
    /// distant sphere, and the smaller root from c/q (Press et al.), so it
    /// does not cancel. A ray from inside hits the far side, its normal
    /// still outward. A tangent ray (discriminant exactly 0) hits once.
    ///
    /// ```
    /// use nalgebra::{Point3, Vector3};
    /// use tristimulus::render::geometry::{Ray, Sphere};
    ///
    /// let sphere = Sphere::new(Point3::origin(), 1.0)?;
    /// let hit = sphere.intersect(&Ray::new(Point3::new(0.0, 0.0, -3.0), Vector3::z())).unwrap();
    /// assert_eq!(hit.t, 2.0);
    /// assert_eq!(hit.geometric_normal, -Vector3::z());
    /// # Ok::<(), tristimulus::Error>(())
    /// ```
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        if !ray.is_valid() {
            return None;
        }
        let candidate = self.candidate(ray, ray.t_max)?;
        Some(self.hit(ray, &candidate))
    }

    #[inline]
    pub(crate) fn candidate(&self, ray: &Ray, t_max: f64) -> Option<Candidate> {
        // In scalars, for speed in the innermost loop.
        let r = self.radius;
        let (o, c, d) = (&ray.origin, &self.center, &ray.direction);
        let f = [o.x - c.x, o.y - c.y, o.z - c.z];
        let d = [d.x, d.y, d.z];
        let a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let b = f[0] * d[0] + f[1] * d[1] + f[2] * d[2];
        // The centre's distance from the ray's line, and r² − that².
        let s = b / a;
        let l = [f[0] - d[0] * s, f[1] - d[1] * s, f[2] - d[2] * s];
        let perpendicular = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
        let discriminant = (r - perpendicular) * (r + perpendicular);
        if discriminant < 0.0 {
            return None;
        }
        let distance = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        let c = (distance - r) * (distance + r);
        let q = -(b + (a * discriminant).sqrt().copysign(b));
        if q == 0.0 {
            return None;
        }
        let (t0, t1) = {
            let (x, y) = (c / q, q / a);
            if x <= y { (x, y) } else { (y, x) }
        };
        let t = if t0 > 0.0 { t0 } else { t1 };
        (t > 0.0 && t < t_max).then_some(Candidate { t, b: [0.0; 3] })
    }

    pub(crate) fn hit(&self, ray: &Ray, candidate: &Candidate) -> Hit {
        // Reproject the point onto the sphere (pbrt-v4 §6.8.5).
        let local = ray.at(candidate.t) - self.center;
        let local = local * (self.radius / local.norm());
        let point = self.center + local;
        let point_error = gamma(5) * local.abs() + gamma(2) * point.coords.abs();
        let normal = local / self.radius;
        let mut phi = local.y.atan2(local.x);
        if phi < 0.0 {
            phi += TAU;
        }
        let theta = normal.z.clamp(-1.0, 1.0).acos();
        Hit {
            t: candidate.t,
            point,
            point_error,
            geometric_normal: normal,
            shading_normal: normal,
            dpdu: usable_tangent(Vector3::new(-TAU * local.y, TAU * local.x, 0.0), &normal),
            uv: Point2::new(phi / TAU, theta / PI),
            shape: 0,
            primitive: 0,
        }
    }

    fn surface_sample(&self, normal: Vector3<f64>) -> (Point3<f64>, Vector3<f64>) {
        let local = normal * self.radius;
        let point = self.center + local;
        (
            point,
            gamma(5) * local.abs() + gamma(2) * point.coords.abs(),
        )
    }

    /// A point uniformly distributed over the sphere from two uniform
    /// numbers in [0, 1): z = 1 − 2u₀, φ = 2πu₁; `pdf_area` = 1/(4πr²).
    pub fn sample_point(&self, u: [f64; 2]) -> AreaSample {
        let z = 1.0 - 2.0 * u[0];
        let s = (1.0 - z * z).max(0.0).sqrt();
        let (sin_phi, cos_phi) = (TAU * u[1]).sin_cos();
        let normal = Vector3::new(s * cos_phi, s * sin_phi, z);
        let (point, point_error) = self.surface_sample(normal);
        AreaSample {
            point,
            normal,
            point_error,
            pdf_area: 1.0 / self.area(),
        }
    }

    /// A point on the sphere drawn for the reference point `reference`
    /// (pbrt-v4 `Sphere::Sample(ctx, u)`). From outside, the direction is
    /// uniform over the cone the sphere subtends (half-angle θmax,
    /// sin θmax = r/d), pdf 1/(2π(1 − cos θmax)), with a Taylor expansion
    /// below 1.5° so tiny cones keep their precision; the point is the
    /// visible one where that direction meets the sphere. From inside (or
    /// on) the sphere, the point is uniform by area and its density is
    /// converted to solid angle. `None` when that conversion is infinite.
    pub fn sample_toward(&self, reference: &Point3<f64>, u: [f64; 2]) -> Option<DirectionSample> {
        let r = self.radius;
        let axis = self.center - reference;
        let distance_squared = axis.norm_squared();
        if distance_squared <= r * r {
            return self.sample_point(u).toward(reference);
        }
        let distance = distance_squared.sqrt();
        let (sin2_max, one_minus_cos_max) = self.cone(distance_squared);
        let sin_max = r / distance;
        let cos_max = 1.0 - one_minus_cos_max;
        // θ in the cone, by its Taylor form for small angles.
        let (cos_theta, sin2_theta) = if sin2_max < SMALL_CONE_SIN2 {
            let sin2 = sin2_max * u[0];
            ((1.0 - sin2).sqrt(), sin2)
        } else {
            let cos = (cos_max - 1.0) * u[0] + 1.0;
            (cos, 1.0 - cos * cos)
        };
        // The angle α at the centre between the axis and the sampled point.
        let cos_alpha = sin2_theta / sin_max
            + cos_theta * (1.0 - sin2_theta / (sin_max * sin_max)).max(0.0).sqrt();
        let sin_alpha = (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt();
        let (sin_phi, cos_phi) = (TAU * u[1]).sin_cos();
        let w = axis / distance;
        let (t1, t2) = coordinate_system(&w);
        let normal = -(t1 * (sin_alpha * cos_phi) + t2 * (sin_alpha * sin_phi) + w * cos_alpha);
        let (point, point_error) = self.surface_sample(normal);
        let to_point = point - reference;
        let distance_to_point = to_point.norm();
        Some(DirectionSample {
            point,
            normal,
            point_error,
            wi: to_point / distance_to_point,
            distance: distance_to_point,
            pdf_solid_angle: 1.0 / (TAU * one_minus_cos_max),
        })
    }

    /// The density [`Sphere::sample_toward`] gives the direction `wi` (any
    /// length) at `reference`, sr⁻¹: the cone's constant inside it and 0
    /// outside, from outside the sphere; from inside, the area density at
    /// the point `wi` hits, converted to solid angle.
    pub fn pdf_toward(&self, reference: &Point3<f64>, wi: &Vector3<f64>) -> f64 {
        let r = self.radius;
        let axis = self.center - reference;
        let distance_squared = axis.norm_squared();
        if distance_squared <= r * r {
            let ray = Ray::new(*reference, *wi);
            let Some(hit) = self.intersect(&ray) else {
                return 0.0;
            };
            return solid_angle_pdf(
                1.0 / self.area(),
                reference,
                &hit.point,
                &hit.geometric_normal,
            );
        }
        let Some(w) = try_normalize(*wi) else {
            return 0.0;
        };
        let (sin2_max, one_minus_cos_max) = self.cone(distance_squared);
        // sin²θ from the cross product stays accurate for tiny cones.
        let axis = axis / distance_squared.sqrt();
        let inside = w.dot(&axis) > 0.0 && w.cross(&axis).norm_squared() <= sin2_max;
        if inside {
            1.0 / (TAU * one_minus_cos_max)
        } else {
            0.0
        }
    }

    /// sin²θmax and 1 − cos θmax of the cone seen from squared distance
    /// `distance_squared` (> r²), the latter by Taylor expansion for cones
    /// narrower than 1.5° (pbrt-v4).
    fn cone(&self, distance_squared: f64) -> (f64, f64) {
        let sin2_max = self.radius * self.radius / distance_squared;
        let one_minus_cos_max = if sin2_max < SMALL_CONE_SIN2 {
            sin2_max / 2.0
        } else {
            1.0 - (1.0 - sin2_max).max(0.0).sqrt()
        };
        (sin2_max, one_minus_cos_max)
    }
}

/// sin²(1.5°): below it, cone sampling uses Taylor expansions (pbrt-v4).
const SMALL_CONE_SIN2: f64 = 0.000_685_23;

// ---------------------------------------------------------------------------
// Rectangles and disks
// ---------------------------------------------------------------------------

/// The object-space (x, y) where `ray` meets the plane z = 0 of
/// `transform`'s object space, with its t, for 0 < t < `t_max`.
#[inline]
fn plane_candidate(transform: &Transform, ray: &Ray, t_max: f64) -> Option<(f64, f64, f64)> {
    // Object-space z first: most rays miss the plane within (0, t_max),
    // and x, y are needed only for those that do not (the same arithmetic
    // as `point_to_object` and `vector_to_object`, row by row).
    let m = transform.to_object.as_slice();
    let (o, d) = (&ray.origin, &ray.direction);
    let point_row = |i: usize| (m[i] * o.x + m[i + 4] * o.y) + (m[i + 8] * o.z + m[i + 12]);
    let vector_row = |i: usize| m[i] * d.x + m[i + 4] * d.y + m[i + 8] * d.z;
    let dz = vector_row(2);
    if dz == 0.0 {
        return None;
    }
    let t = -point_row(2) / dz;
    if !(t > 0.0 && t < t_max) {
        return None;
    }
    Some((
        t,
        point_row(0) + t * vector_row(0),
        point_row(1) + t * vector_row(1),
    ))
}

/// The world point of object point (x, y, 0) and its error bound. Beyond
/// the transform's own rounding (pbrt-v4 §6.8.5), the bound includes twice
/// the error with which a point there maps back to object-space z, scaled
/// to world units along the normal, so that an origin offset past it by
/// [`offset_ray_origin`] lands on the correct side of the plane as the
/// inverse transform computes it. `z_scale` is the plane's
/// [`plane_z_scale`]. The object point (x, y, 0) is exact, so the
/// transform's bound is its rounding term alone, γ₃ (|mᵢ₀ x| + |mᵢ₁ y| +
/// |mᵢ₃|) per coordinate (the z term is 0).
#[inline]
fn plane_point(
    transform: &Transform,
    normal: &Vector3<f64>,
    z_scale: f64,
    x: f64,
    y: f64,
) -> (Point3<f64>, Vector3<f64>) {
    let m = &transform.to_world;
    let mut error = Vector3::from_fn(|i, _| {
        gamma(3) * ((m[(i, 0)] * x).abs() + (m[(i, 1)] * y).abs() + m[(i, 3)].abs())
    });
    let point = affine_point(m, &Point3::new(x, y, 0.0));
    let m = transform.inverse_matrix();
    let z_error = gamma(3)
        * ((m[(2, 0)] * point.x).abs()
            + (m[(2, 1)] * point.y).abs()
            + (m[(2, 2)] * point.z).abs()
            + m[(2, 3)].abs());
    error += normal.abs() * (2.0 * z_error / z_scale);
    (point, error)
}

/// The length of the gradient of object-space z in world space: the factor
/// from an error in object z to a distance along a plane's normal
/// ([`plane_point`]).
fn plane_z_scale(transform: &Transform) -> f64 {
    let m = transform.inverse_matrix();
    Vector3::new(m[(2, 0)], m[(2, 1)], m[(2, 2)]).norm()
}

/// The world-space plane data shared by rectangles and disks: the unit
/// normal and the factor by which the transform scales areas in the plane.
fn plane_frame(transform: &Transform) -> (Vector3<f64>, f64) {
    let normal = transform.normal(&Vector3::z());
    let scale = transform
        .vector(&Vector3::x())
        .cross(&transform.vector(&Vector3::y()))
        .norm();
    (normal, scale)
}

/// Mitsuba 3's `rectangle`: the square [−1, 1]² at z = 0 with normal +z,
/// placed by `to_world`; an analytic shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Rectangle {
    transform: Transform,
    normal: Vector3<f64>,
    area: f64,
    /// [`plane_z_scale`], for [`plane_point`].
    z_scale: f64,
    /// ∂p/∂u, the same at every point.
    dpdu: Vector3<f64>,
}

impl Rectangle {
    /// The rectangle placed by `to_world`.
    ///
    /// # Errors
    /// As [`Transform::new`].
    pub fn new(to_world: &Matrix4<f64>) -> Result<Self> {
        Ok(Rectangle::from_transform(Transform::new(*to_world)?))
    }

    /// The rectangle placed by `transform`.
    pub fn from_transform(transform: Transform) -> Self {
        let (normal, scale) = plane_frame(&transform);
        Rectangle {
            z_scale: plane_z_scale(&transform),
            dpdu: usable_tangent(transform.vector(&Vector3::new(2.0, 0.0, 0.0)), &normal),
            transform,
            normal,
            area: 4.0 * scale,
        }
    }

    /// The object-to-world transform.
    pub fn transform(&self) -> &Transform {
        &self.transform
    }

    /// The unit world-space normal (the transformed +z).
    pub fn normal(&self) -> Vector3<f64> {
        self.normal
    }

    /// The area: 4 times the transform's area scale in the plane.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The bounding box of the four corners, padded by their error bounds.
    pub fn bounds(&self) -> Aabb {
        [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .iter()
            .fold(Aabb::EMPTY, |b, &(x, y)| {
                let (p, e) = plane_point(&self.transform, &self.normal, self.z_scale, x, y);
                b.union(&Aabb::from_point(p).padded(&e))
            })
    }

    /// The hit of `ray`, edges included (|x|, |y| ≤ 1 in object space); a
    /// ray parallel to the plane misses.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        if !ray.is_valid() {
            return None;
        }
        let candidate = self.candidate(ray, ray.t_max)?;
        Some(self.hit(&candidate))
    }

    #[inline]
    pub(crate) fn candidate(&self, ray: &Ray, t_max: f64) -> Option<Candidate> {
        let (t, x, y) = plane_candidate(&self.transform, ray, t_max)?;
        (x.abs() <= 1.0 && y.abs() <= 1.0).then_some(Candidate { t, b: [x, y, 0.0] })
    }

    pub(crate) fn hit(&self, candidate: &Candidate) -> Hit {
        let [x, y, _] = candidate.b;
        let (point, point_error) = plane_point(&self.transform, &self.normal, self.z_scale, x, y);
        Hit {
            t: candidate.t,
            point,
            point_error,
            geometric_normal: self.normal,
            shading_normal: self.normal,
            dpdu: self.dpdu,
            uv: Point2::new(0.5 * x + 0.5, 0.5 * y + 0.5),
            shape: 0,
            primitive: 0,
        }
    }

    /// A point uniformly distributed over the rectangle; `pdf_area` = 1/area
    /// (an affine map scales all areas in a plane alike, so uniform in
    /// object space is uniform in the world).
    pub fn sample_point(&self, u: [f64; 2]) -> AreaSample {
        let (x, y) = (2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0);
        let (point, point_error) = plane_point(&self.transform, &self.normal, self.z_scale, x, y);
        AreaSample {
            point,
            normal: self.normal,
            point_error,
            pdf_area: 1.0 / self.area,
        }
    }
}

/// Mitsuba 3's `disk`: the unit disk at z = 0 with normal +z, placed by
/// `to_world`; an analytic shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Disk {
    transform: Transform,
    normal: Vector3<f64>,
    area: f64,
    /// [`plane_z_scale`], for [`plane_point`].
    z_scale: f64,
}

impl Disk {
    /// The disk placed by `to_world`.
    ///
    /// # Errors
    /// As [`Transform::new`].
    pub fn new(to_world: &Matrix4<f64>) -> Result<Self> {
        Ok(Disk::from_transform(Transform::new(*to_world)?))
    }

    /// The disk placed by `transform`.
    pub fn from_transform(transform: Transform) -> Self {
        let (normal, scale) = plane_frame(&transform);
        Disk {
            z_scale: plane_z_scale(&transform),
            transform,
            normal,
            area: PI * scale,
        }
    }

    /// The object-to-world transform.
    pub fn transform(&self) -> &Transform {
        &self.transform
    }

    /// The unit world-space normal (the transformed +z).
    pub fn normal(&self) -> Vector3<f64> {
        self.normal
    }

    /// The area: π times the transform's area scale in the plane (πab for
    /// an ellipse of semi-axes a, b).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The tight bounding box of the (elliptical) image of the disk, padded
    /// by the transform's rounding error.
    pub fn bounds(&self) -> Aabb {
        let m = self.transform.matrix();
        let mut min = Point3::origin();
        let mut max = Point3::origin();
        for i in 0..3 {
            let (a, b, c) = (m[(i, 0)], m[(i, 1)], m[(i, 3)]);
            let half = a.hypot(b);
            let pad = gamma(4) * (a.abs() + b.abs() + c.abs());
            min[i] = c - half - pad;
            max[i] = c + half + pad;
        }
        Aabb { min, max }
    }

    /// The hit of `ray`, rim included (x² + y² ≤ 1 in object space); a ray
    /// parallel to the plane misses.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        if !ray.is_valid() {
            return None;
        }
        let candidate = self.candidate(ray, ray.t_max)?;
        Some(self.hit(&candidate))
    }

    #[inline]
    pub(crate) fn candidate(&self, ray: &Ray, t_max: f64) -> Option<Candidate> {
        let (t, x, y) = plane_candidate(&self.transform, ray, t_max)?;
        (x * x + y * y <= 1.0).then_some(Candidate { t, b: [x, y, 0.0] })
    }

    pub(crate) fn hit(&self, candidate: &Candidate) -> Hit {
        let [x, y, _] = candidate.b;
        let (point, point_error) = plane_point(&self.transform, &self.normal, self.z_scale, x, y);
        let r = x.hypot(y);
        let mut phi = y.atan2(x);
        if phi < 0.0 {
            phi += TAU;
        }
        let (sin_phi, cos_phi) = phi.sin_cos();
        Hit {
            t: candidate.t,
            point,
            point_error,
            geometric_normal: self.normal,
            shading_normal: self.normal,
            dpdu: usable_tangent(
                self.transform.vector(&Vector3::new(cos_phi, sin_phi, 0.0)),
                &self.normal,
            ),
            uv: Point2::new(r, phi / TAU),
            shape: 0,
            primitive: 0,
        }
    }

    /// A point uniformly distributed over the disk, by Shirley and Chiu's
    /// (1997) concentric map as Mitsuba 3 does; `pdf_area` = 1/area.
    pub fn sample_point(&self, u: [f64; 2]) -> AreaSample {
        let (x, y) = concentric_disk(u);
        let (point, point_error) = plane_point(&self.transform, &self.normal, self.z_scale, x, y);
        AreaSample {
            point,
            normal: self.normal,
            point_error,
            pdf_area: 1.0 / self.area,
        }
    }
}

/// Shirley and Chiu's (1997) concentric map of [0, 1)² onto the unit disk.
fn concentric_disk(u: [f64; 2]) -> (f64, f64) {
    let (a, b) = (2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0);
    if a == 0.0 && b == 0.0 {
        return (0.0, 0.0);
    }
    let (r, theta) = if a.abs() > b.abs() {
        (a, FRAC_PI_4 * (b / a))
    } else {
        (b, FRAC_PI_2 - FRAC_PI_4 * (a / b))
    };
    let (sin, cos) = theta.sin_cos();
    (r * cos, r * sin)
}

// ---------------------------------------------------------------------------
// Shapes
// ---------------------------------------------------------------------------

/// One shape of a scene.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A triangle mesh (also Mitsuba's `cube`, from [`Mesh::cube`]).
    Mesh(Mesh),
    /// A sphere.
    Sphere(Sphere),
    /// Mitsuba's `rectangle`.
    Rectangle(Rectangle),
    /// Mitsuba's `disk`.
    Disk(Disk),
}

impl From<Mesh> for Shape {
    fn from(mesh: Mesh) -> Self {
        Shape::Mesh(mesh)
    }
}

impl From<Sphere> for Shape {
    fn from(sphere: Sphere) -> Self {
        Shape::Sphere(sphere)
    }
}

impl From<Rectangle> for Shape {
    fn from(rectangle: Rectangle) -> Self {
        Shape::Rectangle(rectangle)
    }
}

impl From<Disk> for Shape {
    fn from(disk: Disk) -> Self {
        Shape::Disk(disk)
    }
}

impl Shape {
    /// The total surface area.
    pub fn surface_area(&self) -> f64 {
        match self {
            Shape::Mesh(mesh) => mesh.surface_area(),
            Shape::Sphere(sphere) => sphere.area(),
            Shape::Rectangle(rectangle) => rectangle.area(),
            Shape::Disk(disk) => disk.area(),
        }
    }

    /// The bounding box.
    pub fn bounds(&self) -> Aabb {
        match self {
            Shape::Mesh(mesh) => mesh.bounds(),
            Shape::Sphere(sphere) => sphere.bounds(),
            Shape::Rectangle(rectangle) => rectangle.bounds(),
            Shape::Disk(disk) => disk.bounds(),
        }
    }

    /// How many primitives the shape has for a BVH: a mesh's triangle count,
    /// 1 for an analytic shape.
    pub fn primitive_count(&self) -> usize {
        match self {
            Shape::Mesh(mesh) => mesh.triangle_count(),
            _ => 1,
        }
    }

    /// The bounding box of primitive `index` ([`Shape::primitive_count`]).
    ///
    /// # Panics
    /// If `index` is out of range for a mesh.
    pub fn primitive_bounds(&self, index: usize) -> Aabb {
        match self {
            Shape::Mesh(mesh) => {
                let [p0, p1, p2] = mesh.triangle_positions(index);
                Aabb::new(p0, p1).union_point(&p2)
            }
            other => other.bounds(),
        }
    }

    /// A point uniformly distributed over the shape by area, `pdf_area` =
    /// 1/[`Shape::surface_area`]; `None` for a mesh of zero area.
    pub fn sample_point(&self, u: [f64; 2]) -> Option<AreaSample> {
        match self {
            Shape::Mesh(mesh) => mesh.sample_point(u),
            Shape::Sphere(sphere) => Some(sphere.sample_point(u)),
            Shape::Rectangle(rectangle) => Some(rectangle.sample_point(u)),
            Shape::Disk(disk) => Some(disk.sample_point(u)),
        }
    }

    /// The closest hit of `ray` on the shape, testing each primitive in turn.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        Shape::intersect_primitives(
            ray,
            self.primitive_count(),
            |i, triangle_ray, t_max| self.candidate(i, ray, triangle_ray, t_max),
            |i, candidate| self.hit(i, ray, candidate),
        )
    }

    /// The closest of `count` primitives' candidates, finished into a hit.
    fn intersect_primitives(
        ray: &Ray,
        count: usize,
        candidate: impl Fn(usize, &TriangleRay, f64) -> Option<Candidate>,
        hit: impl Fn(usize, &Candidate) -> Hit,
    ) -> Option<Hit> {
        if !ray.is_valid() {
            return None;
        }
        let triangle_ray = TriangleRay::new(ray);
        let mut t_max = ray.t_max;
        let mut best = None;
        for i in 0..count {
            if let Some(c) = candidate(i, &triangle_ray, t_max) {
                t_max = c.t;
                best = Some((i, c));
            }
        }
        best.map(|(i, c)| hit(i, &c))
    }

    /// The test of primitive `index` against a valid ray, for 0 < t < `t_max`.
    #[inline]
    pub(crate) fn candidate(
        &self,
        index: usize,
        ray: &Ray,
        triangle_ray: &TriangleRay,
        t_max: f64,
    ) -> Option<Candidate> {
        match self {
            Shape::Mesh(mesh) => mesh.candidate(index, triangle_ray, t_max),
            Shape::Sphere(sphere) => sphere.candidate(ray, t_max),
            Shape::Rectangle(rectangle) => rectangle.candidate(ray, t_max),
            Shape::Disk(disk) => disk.candidate(ray, t_max),
        }
    }

    /// The full hit on primitive `index` from its candidate.
    pub(crate) fn hit(&self, index: usize, ray: &Ray, candidate: &Candidate) -> Hit {
        match self {
            Shape::Mesh(mesh) => mesh.hit(index, candidate),
            Shape::Sphere(sphere) => sphere.hit(ray, candidate),
            Shape::Rectangle(rectangle) => rectangle.hit(candidate),
            Shape::Disk(disk) => disk.hit(candidate),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radiometry::hemisphere::SplitMix64;

    /// Closed forms evaluated in f64 after a handful of roundings.
    const CLOSE: f64 = 1e-12;
    /// Monte Carlo checks accept 4 standard errors: a false failure has
    /// probability 6e-5 for a normal error, and the seeds are fixed.
    const SIGMAS: f64 = 4.0;

    fn assert_close(a: f64, b: f64, tolerance: f64, what: &str) {
        assert!(
            (a - b).abs() <= tolerance,
            "{what}: {a} vs {b}, difference {:e} > tolerance {tolerance:e}",
            (a - b).abs()
        );
    }

    fn assert_vector_close(a: &Vector3<f64>, b: &Vector3<f64>, tolerance: f64, what: &str) {
        assert!(
            (a - b).amax() <= tolerance,
            "{what}: {a:?} vs {b:?}, difference {:e} > tolerance {tolerance:e}",
            (a - b).amax()
        );
    }

    fn unit_vector(rng: &mut SplitMix64) -> Vector3<f64> {
        let z = 1.0 - 2.0 * rng.next_f64();
        let s = (1.0 - z * z).max(0.0).sqrt();
        let (sin, cos) = (TAU * rng.next_f64()).sin_cos();
        Vector3::new(s * cos, s * sin, z)
    }

    fn uniform(rng: &mut SplitMix64, low: f64, high: f64) -> f64 {
        low + (high - low) * rng.next_f64()
    }

    fn translation(x: f64, y: f64, z: f64) -> Matrix4<f64> {
        Matrix4::new_translation(&Vector3::new(x, y, z))
    }

    fn scaling(x: f64, y: f64, z: f64) -> Matrix4<f64> {
        Matrix4::new_nonuniform_scaling(&Vector3::new(x, y, z))
    }

    fn rotation(axis: Vector3<f64>, angle: f64) -> Matrix4<f64> {
        Matrix4::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle)
    }

    /// A shear that keeps z = 0 planar: x += 0.7 y, z += 0.3 x.
    fn shear() -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m[(0, 1)] = 0.7;
        m[(2, 0)] = 0.3;
        m
    }

    // --- Rays -------------------------------------------------------------

    #[test]
    fn invalid_rays_hit_nothing() {
        let sphere = Sphere::new(Point3::origin(), 1.0).unwrap();
        let triangle = Triangle::new(
            Point3::new(-1.0, -1.0, 0.0),
            Point3::new(1.0, -1.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
        );
        let rectangle = Rectangle::new(&Matrix4::identity()).unwrap();
        let o = Point3::new(0.0, 0.0, -2.0);
        let rays = [
            Ray::new(o, Vector3::zeros()),
            Ray::new(o, Vector3::new(0.0, f64::NAN, 1.0)),
            Ray::new(Point3::new(f64::INFINITY, 0.0, -2.0), Vector3::z()),
            Ray::new(o, Vector3::new(0.0, 0.0, 1e300)),
            Ray::new(o, Vector3::new(0.0, 0.0, 1e-300)),
            Ray::with_t_max(o, Vector3::z(), f64::NAN),
            Ray::with_t_max(o, Vector3::z(), 0.0),
        ];
        for ray in rays {
            assert!(!ray.is_valid(), "{ray:?}");
            assert!(sphere.intersect(&ray).is_none(), "{ray:?}");
            assert!(triangle.intersect(&ray).is_none(), "{ray:?}");
            assert!(rectangle.intersect(&ray).is_none(), "{ray:?}");
            assert!(
                Aabb::new(Point3::new(-1.0, -1.0, -1.0), Point3::new(1.0, 1.0, 1.0))
                    .intersect_ray(&ray)
                    .is_none()
            );
        }
    }

    // --- Spheres ----------------------------------------------------------

    #[test]
    fn sphere_hit_from_outside_is_the_near_side() {
        // Unit sphere, ray along +x at height 0.6: enters at x = −0.8.
        let sphere = Sphere::new(Point3::origin(), 1.0).unwrap();
        let hit = sphere
            .intersect(&Ray::new(Point3::new(-5.0, 0.6, 0.0), Vector3::x()))
            .unwrap();
        assert_close(hit.t, 4.2, CLOSE, "t");
        assert_vector_close(
            &hit.point.coords,
            &Vector3::new(-0.8, 0.6, 0.0),
            CLOSE,
            "point",
        );
        assert_vector_close(
            &hit.geometric_normal,
            &Vector3::new(-0.8, 0.6, 0.0),
            CLOSE,
            "normal",
        );
        // A direction of length 2 halves t; an offset centre moves the hit.
        let sphere = Sphere::new(Point3::new(1.0, 2.0, 3.0), 2.0).unwrap();
        let hit = sphere
            .intersect(&Ray::new(
                Point3::new(1.0, 2.0, -7.0),
                Vector3::new(0.0, 0.0, 2.0),
            ))
            .unwrap();
        assert_close(hit.t, 4.0, CLOSE, "t, direction of length 2");
        assert_vector_close(
            &hit.geometric_normal,
            &-Vector3::z(),
            CLOSE,
            "normal at the pole",
        );
        assert_close(hit.uv.y, 1.0, CLOSE, "v = θ/π at the −z pole");
        assert!(
            hit.dpdu.cross(&hit.geometric_normal).norm() > 0.0,
            "usable tangent at the pole"
        );
        assert_eq!(hit.shading_normal, hit.geometric_normal);
    }

    #[test]
    fn sphere_hit_from_inside_is_the_far_side_with_outward_normal() {
        let sphere = Sphere::new(Point3::origin(), 1.0).unwrap();
        let ray = Ray::new(Point3::new(0.5, 0.0, 0.0), Vector3::new(-1.0, 0.0, 0.0));
        let hit = sphere.intersect(&ray).unwrap();
        assert_close(hit.t, 1.5, CLOSE, "t");
        assert_vector_close(
            &hit.geometric_normal,
            &-Vector3::x(),
            CLOSE,
            "outward normal",
        );
        assert!(
            hit.geometric_normal.dot(&ray.direction) > 0.0,
            "seen from the back"
        );
        // From the centre with a direction of length 3.
        let hit = sphere
            .intersect(&Ray::new(Point3::origin(), Vector3::new(0.0, 0.0, 3.0)))
            .unwrap();
        assert_close(hit.t, 1.0 / 3.0, CLOSE, "t from the centre");
    }

    #[test]
    fn sphere_tangent_ray_hits_once_and_neighbours_split_cleanly() {
        let sphere = Sphere::new(Point3::origin(), 1.0).unwrap();
        // Exactly tangent at (0, 1, 0): the discriminant is exactly 0.
        let hit = sphere
            .intersect(&Ray::new(Point3::new(-5.0, 1.0, 0.0), Vector3::x()))
            .unwrap();
        assert_close(hit.t, 5.0, CLOSE, "tangent t");
        assert_vector_close(
            &hit.geometric_normal,
            &Vector3::y(),
            CLOSE,
            "tangent normal",
        );
        assert!(
            sphere
                .intersect(&Ray::new(Point3::new(-5.0, 1.0 + 1e-9, 0.0), Vector3::x()))
                .is_none()
        );
        // Just inside: two roots 2·sqrt(2e-9) apart around x = 0.
        let hit = sphere
            .intersect(&Ray::new(Point3::new(-5.0, 1.0 - 1e-9, 0.0), Vector3::x()))
            .unwrap();
        let half_chord = (1.0 - (1.0 - 1e-9_f64).powi(2)).sqrt();
        assert_close(hit.t, 5.0 - half_chord, 1e-12, "near-tangent entry");
    }

    #[test]
    fn sphere_misses_behind_and_beyond_t_max() {
        let sphere = Sphere::new(Point3::origin(), 1.0).unwrap();
        assert!(
            sphere
                .intersect(&Ray::new(Point3::new(0.0, 0.0, 5.0), Vector3::z()))
                .is_none()
        );
        let o = Point3::new(0.0, 0.0, -3.0);
        assert!(
            sphere
                .intersect(&Ray::with_t_max(o, Vector3::z(), 1.9))
                .is_none()
        );
        assert_eq!(
            sphere
                .intersect(&Ray::with_t_max(o, Vector3::z(), 2.1))
                .unwrap()
                .t,
            2.0
        );
        // From inside, t_max short of the far side.
        assert!(
            sphere
                .intersect(&Ray::with_t_max(Point3::origin(), Vector3::z(), 0.99))
                .is_none()
        );
    }

    #[test]
    fn sphere_far_away_keeps_precision() {
        // A unit sphere 10⁶ away: b² − c cancels twelve digits, while
        // Haines et al.'s discriminant r² − |l|² does not. Exact entry at
        // z = −0.8 for a ray at height 0.6, t = 10⁶ − 0.8.
        let sphere = Sphere::new(Point3::origin(), 1.0).unwrap();
        let hit = sphere
            .intersect(&Ray::new(Point3::new(0.0, 0.6, -1e6), Vector3::z()))
            .unwrap();
        assert_close(
            hit.t,
            1e6 - 0.8,
            1e-9,
            "t (the naive formula is off by ~1e-4)",
        );
        assert_vector_close(
            &hit.point.coords,
            &Vector3::new(0.0, 0.6, -0.8),
            1e-9,
            "point",
        );
        // A tiny sphere: radius 1e-6 at distance 1.
        let sphere = Sphere::new(Point3::new(0.0, 0.0, 1.0), 1e-6).unwrap();
        let hit = sphere
            .intersect(&Ray::new(Point3::new(0.0, 0.6e-6, 0.0), Vector3::z()))
            .unwrap();
        // Within 1e-9 of the radius (a few ulps of t = 1).
        assert_close(hit.t, 1.0 - 0.8e-6, 1e-15, "tiny sphere t");
    }

    #[test]
    fn sphere_uv_follows_mitsuba() {
        let sphere = Sphere::new(Point3::new(1.0, 1.0, 1.0), 2.0).unwrap();
        // Aim at θ = 60°, φ = 135°.
        let (theta, phi) = (PI / 3.0, 0.75 * PI);
        let n = Vector3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        );
        let target = sphere.center() + n * 2.0;
        let hit = sphere.intersect(&Ray::new(target + n * 3.0, -n)).unwrap();
        assert_close(hit.uv.x, phi / TAU, CLOSE, "u = φ/2π");
        assert_close(hit.uv.y, theta / PI, CLOSE, "v = θ/π");
        assert_close(hit.dpdu.dot(&n), 0.0, CLOSE, "dp/du is tangent");
    }

    #[test]
    fn sphere_rejects_bad_parameters() {
        assert!(Sphere::new(Point3::origin(), 0.0).is_err());
        assert!(Sphere::new(Point3::origin(), -1.0).is_err());
        assert!(Sphere::new(Point3::origin(), f64::NAN).is_err());
        assert!(Sphere::new(Point3::origin(), f64::INFINITY).is_err());
        assert!(Sphere::new(Point3::new(f64::NAN, 0.0, 0.0), 1.0).is_err());
    }

    // --- Triangles --------------------------------------------------------

    fn textured_triangle() -> Triangle {
        Triangle {
            vertices: [
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(2.0, 0.0, 0.0),
                Point3::new(0.0, 2.0, 0.0),
            ],
            normals: Some([Vector3::z(), Vector3::x(), Vector3::y()]),
            uvs: Some([
                Point2::new(0.1, 0.2),
                Point2::new(0.9, 0.2),
                Point2::new(0.1, 0.6),
            ]),
        }
    }

    #[test]
    fn triangle_hit_interpolates_barycentrics_uvs_and_normals() {
        let triangle = textured_triangle();
        // (0.5, 0.5): b = (0.5, 0.25, 0.25).
        let hit = triangle
            .intersect(&Ray::new(Point3::new(0.5, 0.5, 1.0), -Vector3::z()))
            .unwrap();
        assert_close(hit.t, 1.0, CLOSE, "t");
        assert_vector_close(
            &hit.point.coords,
            &Vector3::new(0.5, 0.5, 0.0),
            CLOSE,
            "point",
        );
        assert_vector_close(
            &hit.geometric_normal,
            &Vector3::z(),
            CLOSE,
            "winding normal",
        );
        assert_close(hit.uv.x, 0.5 * 0.1 + 0.25 * 0.9 + 0.25 * 0.1, CLOSE, "u");
        assert_close(hit.uv.y, 0.5 * 0.2 + 0.25 * 0.2 + 0.25 * 0.6, CLOSE, "v");
        let shading = Vector3::new(0.25, 0.25, 0.5).normalize();
        assert_vector_close(&hit.shading_normal, &shading, CLOSE, "interpolated normal");
        // u grows along x at 0.4 per 2 units of x: ∂p/∂u = (2/0.8, 0, 0).
        assert_vector_close(&hit.dpdu, &Vector3::new(2.5, 0.0, 0.0), CLOSE, "dp/du");
        // From below the normal is unchanged.
        let below = triangle
            .intersect(&Ray::new(Point3::new(0.5, 0.5, -1.0), Vector3::z()))
            .unwrap();
        assert_eq!(below.geometric_normal, hit.geometric_normal);
    }

    #[test]
    fn triangle_without_uvs_uses_barycentrics_like_mitsuba() {
        let mut triangle = textured_triangle();
        triangle.uvs = None;
        triangle.normals = None;
        let hit = triangle
            .intersect(&Ray::new(Point3::new(0.5, 0.3, 1.0), -Vector3::z()))
            .unwrap();
        assert_close(hit.uv.x, 0.25, CLOSE, "u = b1");
        assert_close(hit.uv.y, 0.15, CLOSE, "v = b2");
        assert_vector_close(
            &hit.dpdu,
            &Vector3::new(2.0, 0.0, 0.0),
            CLOSE,
            "dp/du = p1 − p0",
        );
        assert_eq!(hit.shading_normal, hit.geometric_normal);
    }

    #[test]
    fn triangle_misses_parallel_outside_and_degenerate() {
        let triangle = textured_triangle();
        // In the plane, through the triangle.
        assert!(
            triangle
                .intersect(&Ray::new(Point3::new(-1.0, 0.5, 0.0), Vector3::x()))
                .is_none()
        );
        // Parallel above it.
        assert!(
            triangle
                .intersect(&Ray::new(Point3::new(-1.0, 0.5, 0.1), Vector3::x()))
                .is_none()
        );
        // Outside the hypotenuse.
        assert!(
            triangle
                .intersect(&Ray::new(Point3::new(1.1, 1.1, 1.0), -Vector3::z()))
                .is_none()
        );
        // Behind the origin, and beyond t_max.
        assert!(
            triangle
                .intersect(&Ray::new(Point3::new(0.5, 0.5, 1.0), Vector3::z()))
                .is_none()
        );
        let short = Ray::with_t_max(Point3::new(0.5, 0.5, 1.0), -Vector3::z(), 0.999);
        assert!(triangle.intersect(&short).is_none());
        // Collinear vertices.
        let flat = Triangle::new(
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 1.0, 1.0),
            Point3::new(2.0, 2.0, 2.0),
        );
        assert_eq!(flat.area(), 0.0);
        assert!(flat.geometric_normal().is_none());
        let mut rng = SplitMix64::new(7);
        for _ in 0..1000 {
            let o = Point3::from(unit_vector(&mut rng) * 5.0);
            assert!(
                flat.intersect(&Ray::new(o, Point3::new(1.0, 1.0, 1.0) - o))
                    .is_none()
            );
        }
    }

    /// Whether the watertight test hits `p` (no Hit built, for speed).
    fn hits(p: &[Point3<f64>; 3], ray: &Ray) -> bool {
        intersect_triangle(&TriangleRay::new(ray), p, ray.t_max).is_some()
    }

    #[test]
    fn shared_edge_has_no_crack_and_no_double_hit() {
        // Two non-coplanar triangles sharing the edge p1–p2; p0 and p3 lie
        // on opposite sides of it. 100,000 rays aimed at points of the edge
        // (rounded to f64, so on either side of it or on it) from random
        // directions must hit exactly one triangle, for the second triangle
        // wound either way. Directions from which the two triangles face
        // opposite ways (the edge is a silhouette, so 0 or 2 hits are right)
        // are skipped.
        let p = [
            Point3::new(0.3, -0.2, 0.1),
            Point3::new(1.7, 0.4, -0.6),
            Point3::new(0.1, 1.9, 0.8),
            Point3::new(1.9, 2.3, -0.3),
        ];
        let a = [p[0], p[1], p[2]];
        let b = [p[2], p[1], p[3]];
        let b_flipped = [p[1], p[2], p[3]];
        let normal_a = (a[1] - a[0]).cross(&(a[2] - a[0])).normalize();
        let normal_b = (b[1] - b[0]).cross(&(b[2] - b[0])).normalize();
        let mut rng = SplitMix64::new(2013);
        let mut tested = 0;
        while tested < 100_000 {
            let s = rng.next_f64();
            let target = p[1] + (p[2] - p[1]) * s;
            let origin = target + unit_vector(&mut rng) * uniform(&mut rng, 0.5, 10.0);
            let direction = (target - origin) * uniform(&mut rng, 0.1, 3.0);
            let (ca, cb) = (normal_a.dot(&direction), normal_b.dot(&direction));
            if ca * cb <= 0.0
                || ca.abs() < 1e-3 * direction.norm()
                || cb.abs() < 1e-3 * direction.norm()
            {
                continue;
            }
            tested += 1;
            let ray = Ray::new(origin, direction);
            let triangle_ray = TriangleRay::new(&ray);
            let hits =
                |t: &[Point3<f64>; 3]| intersect_triangle(&triangle_ray, t, ray.t_max).is_some();
            let count = [&a, &b].iter().filter(|t| hits(t)).count();
            assert_eq!(count, 1, "ray {ray:?} at s = {s} hit {count} triangles");
            let count = [&a, &b_flipped].iter().filter(|t| hits(t)).count();
            assert_eq!(
                count, 1,
                "ray {ray:?} hit {count} triangles (flipped winding)"
            );
        }
    }

    #[test]
    fn shared_vertex_of_a_fan_is_hit_exactly_once() {
        // Seven triangles fanned around a vertex, in a tilted plane; rays
        // aimed exactly at the vertex, including along axes (edge functions
        // exactly 0), hit exactly one.
        let to_world = translation(0.3, -0.1, 0.2) * rotation(Vector3::new(1.0, 2.0, 0.5), 0.7);
        let transform = Transform::new(to_world).unwrap();
        let centre = transform.point(&Point3::origin());
        let rim: Vec<Point3<f64>> = (0..7)
            .map(|k| {
                let angle = TAU * (k as f64 + 0.3 * (k % 2) as f64) / 7.0;
                transform.point(&Point3::new(angle.cos(), angle.sin(), 0.0))
            })
            .collect();
        let fan: Vec<[Point3<f64>; 3]> =
            (0..7).map(|k| [centre, rim[k], rim[(k + 1) % 7]]).collect();
        let normal = transform.normal(&Vector3::z());
        let mut rng = SplitMix64::new(99);
        let mut directions: Vec<Vector3<f64>> =
            (0..10_000).map(|_| unit_vector(&mut rng)).collect();
        directions.extend([
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            -Vector3::z(),
            normal,
        ]);
        for d in directions {
            if normal.dot(&d).abs() < 0.05 {
                continue;
            }
            let ray = Ray::new(centre - d * 3.0, d);
            let count = fan.iter().filter(|t| hits(t, &ray)).count();
            assert_eq!(count, 1, "ray {ray:?} hit {count} triangles of the fan");
        }
        // An axis-aligned fan with an axis-aligned ray: the edge functions
        // are exactly 0 and the tie-break alone decides.
        let c = Point3::new(0.0, 0.0, 0.0);
        let square = [
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(-1.0, 0.0, 0.0),
            Point3::new(0.0, -1.0, 0.0),
        ];
        for z in [1.0, -1.0] {
            let ray = Ray::new(Point3::new(0.0, 0.0, z), Vector3::new(0.0, 0.0, -z));
            let count = (0..4)
                .filter(|&k| hits(&[c, square[k], square[(k + 1) % 4]], &ray))
                .count();
            assert_eq!(
                count, 1,
                "axis-aligned ray at the centre of an axis-aligned fan"
            );
            // And along an edge of it: x = 0.5, y = 0 lies on the edge c–square[0].
            let ray = Ray::new(Point3::new(0.5, 0.0, z), Vector3::new(0.0, 0.0, -z));
            let count = (0..4)
                .filter(|&k| hits(&[c, square[k], square[(k + 1) % 4]], &ray))
                .count();
            assert_eq!(count, 1, "axis-aligned ray on a shared edge");
        }
    }

    // --- Rectangles, disks, transforms -------------------------------------

    #[test]
    fn rectangle_hit_uv_normal_and_edges() {
        let rectangle = Rectangle::new(&Matrix4::identity()).unwrap();
        assert_eq!(rectangle.area(), 4.0);
        let hit = rectangle
            .intersect(&Ray::new(Point3::new(0.5, -0.25, 2.0), -Vector3::z()))
            .unwrap();
        assert_close(hit.t, 2.0, CLOSE, "t");
        assert_eq!(hit.geometric_normal, Vector3::z());
        assert_close(hit.uv.x, 0.75, CLOSE, "u");
        assert_close(hit.uv.y, 0.375, CLOSE, "v");
        assert_vector_close(&hit.dpdu, &Vector3::new(2.0, 0.0, 0.0), CLOSE, "dp/du");
        // Edges are inside; just beyond is outside.
        assert!(
            rectangle
                .intersect(&Ray::new(Point3::new(1.0, 1.0, 1.0), -Vector3::z()))
                .is_some()
        );
        assert!(
            rectangle
                .intersect(&Ray::new(Point3::new(1.0 + 1e-12, 0.0, 1.0), -Vector3::z()))
                .is_none()
        );
        // Parallel above, and in the plane itself.
        assert!(
            rectangle
                .intersect(&Ray::new(Point3::new(-2.0, 0.0, 0.5), Vector3::x()))
                .is_none()
        );
        assert!(
            rectangle
                .intersect(&Ray::new(Point3::new(-2.0, 0.0, 0.0), Vector3::x()))
                .is_none()
        );
        // From below, the normal is still +z.
        let below = rectangle
            .intersect(&Ray::new(Point3::new(0.0, 0.0, -1.0), Vector3::z()))
            .unwrap();
        assert_eq!(below.geometric_normal, Vector3::z());
    }

    #[test]
    fn disk_hit_uv_and_rim() {
        let disk = Disk::new(&Matrix4::identity()).unwrap();
        assert_close(disk.area(), PI, CLOSE, "area");
        let hit = disk
            .intersect(&Ray::new(Point3::new(0.0, 0.5, 1.0), -Vector3::z()))
            .unwrap();
        assert_close(hit.uv.x, 0.5, CLOSE, "u = r");
        assert_close(hit.uv.y, 0.25, CLOSE, "v = φ/2π");
        assert_vector_close(&hit.dpdu, &Vector3::y(), CLOSE, "dp/du = radial");
        assert!(
            disk.intersect(&Ray::new(Point3::new(1.0, 0.0, 1.0), -Vector3::z()))
                .is_some()
        );
        assert!(
            disk.intersect(&Ray::new(Point3::new(0.8, 0.61, 1.0), -Vector3::z()))
                .is_none()
        );
        assert!(
            disk.intersect(&Ray::new(Point3::new(0.8, 0.59, 1.0), -Vector3::z()))
                .is_some()
        );
    }

    #[test]
    fn transformed_rectangle_keeps_normal_perpendicular_under_shear() {
        // Translation · rotation · shear · non-uniform scale.
        let to_world = translation(1.0, 2.0, 3.0)
            * rotation(Vector3::x(), PI / 6.0)
            * shear()
            * scaling(2.0, 0.5, 1.0);
        let rectangle = Rectangle::new(&to_world).unwrap();
        let t = rectangle.transform();
        let (ex, ey) = (t.vector(&Vector3::x()), t.vector(&Vector3::y()));
        let n = rectangle.normal();
        assert_close(n.dot(&ex), 0.0, CLOSE, "n · ∂p/∂x");
        assert_close(n.dot(&ey), 0.0, CLOSE, "n · ∂p/∂y");
        assert_close(n.norm(), 1.0, CLOSE, "|n|");
        assert_close(rectangle.area(), 4.0 * ex.cross(&ey).norm(), CLOSE, "area");
        // A ray at the world image of (0.3, −0.4).
        let target = t.point(&Point3::new(0.3, -0.4, 0.0));
        let ray = Ray::new(
            target + Vector3::new(1.0, 2.0, 3.0),
            -Vector3::new(1.0, 2.0, 3.0),
        );
        let hit = rectangle.intersect(&ray).unwrap();
        assert_close(hit.t, 1.0, CLOSE, "t");
        assert_vector_close(&hit.point.coords, &target.coords, CLOSE, "point");
        assert_eq!(hit.geometric_normal, n);
        assert_close(hit.uv.x, 0.65, CLOSE, "u");
        assert_close(hit.uv.y, 0.3, CLOSE, "v");
        // The image of (1.01, 0) is outside.
        let outside = t.point(&Point3::new(1.01, 0.0, 0.0));
        assert!(rectangle.intersect(&Ray::new(outside + n, -n)).is_none());
        // The corners are in the bounding box.
        let bounds = rectangle.bounds();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            assert!(bounds.contains(&t.point(&Point3::new(x, y, 0.0))));
        }
    }

    #[test]
    fn transformed_disk_is_an_ellipse() {
        // Semi-axes 3 (along world y after the rotation) and 1.
        let to_world =
            translation(0.0, 0.0, 5.0) * rotation(Vector3::z(), FRAC_PI_2) * scaling(3.0, 1.0, 1.0);
        let disk = Disk::new(&to_world).unwrap();
        assert_close(disk.area(), 3.0 * PI, CLOSE, "area πab");
        assert_vector_close(&disk.normal(), &Vector3::z(), CLOSE, "normal");
        let down = -Vector3::z();
        assert!(
            disk.intersect(&Ray::new(Point3::new(0.0, 2.99, 6.0), down))
                .is_some()
        );
        assert!(
            disk.intersect(&Ray::new(Point3::new(0.0, 3.01, 6.0), down))
                .is_none()
        );
        assert!(
            disk.intersect(&Ray::new(Point3::new(0.99, 0.0, 6.0), down))
                .is_some()
        );
        assert!(
            disk.intersect(&Ray::new(Point3::new(1.01, 0.0, 6.0), down))
                .is_none()
        );
        let hit = disk
            .intersect(&Ray::new(Point3::new(0.0, 1.5, 6.0), down))
            .unwrap();
        assert_close(hit.uv.x, 0.5, CLOSE, "u = object-space radius");
        let b = disk.bounds();
        assert!(b.min.y <= -3.0 && b.max.y >= 3.0 && b.max.x >= 1.0 && b.max.x < 1.0 + 1e-12);
    }

    #[test]
    fn transform_rejects_bad_matrices() {
        assert!(Transform::new(scaling(1.0, 0.0, 1.0)).is_err(), "singular");
        let mut projective = Matrix4::identity();
        projective[(3, 2)] = 1.0;
        assert!(Transform::new(projective).is_err(), "projective");
        let mut nan = Matrix4::identity();
        nan[(0, 3)] = f64::NAN;
        assert!(Transform::new(nan).is_err(), "NaN");
        assert!(Rectangle::new(&scaling(0.0, 1.0, 1.0)).is_err());
        assert!(Mesh::cube(&scaling(1.0, 1.0, 0.0)).is_err());
        let t = Transform::new(translation(1.0, 2.0, 3.0) * rotation(Vector3::y(), 0.4)).unwrap();
        let p = Point3::new(0.3, -0.7, 2.0);
        assert_vector_close(
            &t.point_to_object(&t.point(&p)).coords,
            &p.coords,
            CLOSE,
            "round trip",
        );
    }

    // --- Meshes and the cube -------------------------------------------------

    #[test]
    fn cube_has_outward_normals_from_outside_and_inside() {
        let cube = Mesh::cube(&Matrix4::identity()).unwrap();
        assert_eq!(cube.triangle_count(), 12);
        assert_close(cube.surface_area(), 24.0, CLOSE, "area");
        for axis in [Vector3::x(), Vector3::y(), Vector3::z()] {
            for sign in [1.0, -1.0] {
                let n = axis * sign;
                let outside = cube
                    .intersect(&Ray::new(Point3::from(n * 3.0), -n))
                    .unwrap();
                assert_close(outside.t, 2.0, CLOSE, "t from outside");
                assert_vector_close(&outside.geometric_normal, &n, CLOSE, "outward");
                assert_vector_close(&outside.shading_normal, &n, CLOSE, "vertex normal");
                let inside = cube
                    .intersect(&Ray::new(Point3::new(0.1, -0.2, 0.05), n))
                    .unwrap();
                assert_vector_close(&inside.geometric_normal, &n, CLOSE, "outward from inside");
            }
        }
    }

    #[test]
    fn transformed_cubes_keep_outward_normals_even_mirrored() {
        let mut rng = SplitMix64::new(3);
        let transforms = [
            translation(1.0, -2.0, 0.5) * scaling(3.0, 0.5, 1.5),
            rotation(Vector3::new(1.0, 1.0, 0.0), 0.9) * shear(),
            translation(0.0, 1.0, 0.0) * scaling(-2.0, 1.0, 1.0),
            scaling(-1.0, -1.0, -1.0),
        ];
        for to_world in transforms {
            let cube = Mesh::cube(&to_world).unwrap();
            let t = Transform::new(to_world).unwrap();
            let centre = t.point(&Point3::origin());
            for _ in 0..300 {
                let target = t.point(&Point3::from(
                    Vector3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 1.8
                        - Vector3::repeat(0.9),
                ));
                let origin = centre + unit_vector(&mut rng) * 20.0;
                let hit = cube.intersect(&Ray::new(origin, target - origin)).unwrap();
                assert!(
                    hit.geometric_normal.dot(&(hit.point - centre)) > 0.0,
                    "inward normal on the cube {to_world}"
                );
                assert_vector_close(
                    &hit.shading_normal,
                    &hit.geometric_normal,
                    1e-12,
                    "flat faces",
                );
            }
        }
    }

    #[test]
    fn mesh_transformed_uses_inverse_transpose_for_normals() {
        let p = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.2, 0.1),
            Point3::new(0.3, 1.0, -0.2),
        ];
        let n = (p[1] - p[0]).cross(&(p[2] - p[0])).normalize();
        let mesh = Mesh::new(p.to_vec(), vec![[0, 1, 2]], Some(vec![n; 3]), None).unwrap();
        let to_world = rotation(Vector3::z(), 0.3) * shear() * scaling(1.0, 4.0, 0.5);
        let moved = mesh.transformed(&to_world).unwrap();
        let q = moved.positions();
        for normal in moved.normals().unwrap() {
            assert_close(normal.dot(&(q[1] - q[0])), 0.0, CLOSE, "n ⟂ edge 1");
            assert_close(normal.dot(&(q[2] - q[0])), 0.0, CLOSE, "n ⟂ edge 2");
            assert_close(normal.norm(), 1.0, CLOSE, "unit");
        }
        let winding = moved.triangle(0).geometric_normal().unwrap();
        assert!(
            winding.dot(&moved.normals().unwrap()[0]) > 0.0,
            "winding agrees"
        );
        // Mirrored: rewound so the winding still agrees.
        let mirrored = mesh.transformed(&scaling(-1.0, 1.0, 1.0)).unwrap();
        let winding = mirrored.triangle(0).geometric_normal().unwrap();
        assert!(
            winding.dot(&mirrored.normals().unwrap()[0]) > 0.0,
            "mirrored winding agrees"
        );
    }

    #[test]
    fn mesh_new_validates() {
        let p = vec![
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
        ];
        assert!(
            Mesh::new(p.clone(), vec![[0, 1, 3]], None, None).is_err(),
            "index"
        );
        assert!(
            Mesh::new(
                p.clone(),
                vec![[0, 1, 2]],
                Some(vec![Vector3::z(); 2]),
                None
            )
            .is_err()
        );
        assert!(
            Mesh::new(
                p.clone(),
                vec![[0, 1, 2]],
                None,
                Some(vec![Point2::origin(); 4])
            )
            .is_err()
        );
        let mut bad = p.clone();
        bad[1].x = f64::NAN;
        assert!(Mesh::new(bad, vec![[0, 1, 2]], None, None).is_err(), "NaN");
        let empty = Mesh::new(Vec::new(), Vec::new(), None, None).unwrap();
        assert_eq!(empty.surface_area(), 0.0);
        assert!(empty.sample_point([0.5, 0.5]).is_none());
        assert!(empty.bounds().is_empty());
    }

    // --- Area samplers -----------------------------------------------------

    /// Asserts that the mean of `values` is `expected` within SIGMAS
    /// standard errors (each coordinate; the standard error from the sample).
    fn assert_mean(values: &[Vector3<f64>], expected: &Vector3<f64>, what: &str) {
        let n = values.len() as f64;
        let mean = values.iter().sum::<Vector3<f64>>() / n;
        for i in 0..3 {
            let variance = values.iter().map(|v| (v[i] - mean[i]).powi(2)).sum::<f64>() / (n - 1.0);
            let standard_error = (variance / n).sqrt().max(1e-15);
            assert!(
                (mean[i] - expected[i]).abs() <= SIGMAS * standard_error,
                "{what}, coordinate {i}: mean {} vs {}, {:.2} standard errors",
                mean[i],
                expected[i],
                (mean[i] - expected[i]).abs() / standard_error
            );
        }
    }

    fn draws(seed: u64, n: usize) -> Vec<[f64; 2]> {
        let mut rng = SplitMix64::new(seed);
        (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect()
    }

    #[test]
    fn triangle_sampler_is_uniform() {
        let triangle = Triangle::new(
            Point3::new(0.3, -1.0, 2.0),
            Point3::new(4.0, 0.5, -1.0),
            Point3::new(-2.0, 3.0, 0.5),
        );
        let n = triangle.geometric_normal().unwrap();
        let [p0, p1, p2] = triangle.vertices;
        let mut points = Vec::new();
        let mut second = Vec::new();
        for u in draws(11, 20_000) {
            let s = triangle.sample_point(u);
            assert_close(s.pdf_area, 1.0 / triangle.area(), 1e-15, "pdf = 1/area");
            assert_close((s.point - p0).dot(&n), 0.0, 1e-12, "in the plane");
            assert_eq!(s.normal, n);
            points.push(s.point.coords);
            // (p − p0)⊗(p − p0) diagonal: E = (e1² + e2² + e1·e2)/6 per axis.
            second.push((s.point - p0).component_mul(&(s.point - p0)));
        }
        assert_mean(
            &points,
            &((p0.coords + p1.coords + p2.coords) / 3.0),
            "triangle centroid",
        );
        let (e1, e2) = (p1 - p0, p2 - p0);
        let expected =
            (e1.component_mul(&e1) + e2.component_mul(&e2) + e1.component_mul(&e2)) / 6.0;
        assert_mean(&second, &expected, "triangle second moment");
    }

    #[test]
    fn rectangle_and_disk_samplers_are_uniform_after_transforms() {
        let to_world = translation(-1.0, 2.0, 0.5)
            * rotation(Vector3::y(), 0.8)
            * shear()
            * scaling(2.0, 0.5, 1.0);
        let rectangle = Rectangle::new(&to_world).unwrap();
        let disk = Disk::new(&to_world).unwrap();
        let t = Transform::new(to_world).unwrap();
        let centre = t.point(&Point3::origin()).coords;
        let (mut rect_points, mut rect_moments) = (Vec::new(), Vec::new());
        let (mut disk_points, mut disk_moments) = (Vec::new(), Vec::new());
        for u in draws(12, 20_000) {
            let s = rectangle.sample_point(u);
            assert_close(s.pdf_area, 1.0 / rectangle.area(), 1e-15, "rectangle pdf");
            let local = t.point_to_object(&s.point);
            assert!(
                local.z.abs() < 1e-12
                    && local.x.abs() <= 1.0 + 1e-12
                    && local.y.abs() <= 1.0 + 1e-12
            );
            rect_points.push(s.point.coords);
            rect_moments.push(Vector3::new(local.x * local.x, local.y * local.y, 0.0));
            let s = disk.sample_point(u);
            assert_close(s.pdf_area, 1.0 / disk.area(), 1e-15, "disk pdf");
            let local = t.point_to_object(&s.point);
            assert!(local.z.abs() < 1e-12 && local.x.hypot(local.y) <= 1.0 + 1e-12);
            disk_points.push(s.point.coords);
            disk_moments.push(Vector3::new(
                local.x * local.x + local.y * local.y,
                local.x * local.y,
                0.0,
            ));
        }
        assert_mean(&rect_points, &centre, "rectangle centroid");
        // Uniform on [−1, 1]: E[x²] = 1/3.
        assert_mean(
            &rect_moments,
            &Vector3::new(1.0 / 3.0, 1.0 / 3.0, 0.0),
            "rectangle E[x²]",
        );
        assert_mean(&disk_points, &centre, "disk centroid");
        // Uniform on the unit disk: E[r²] = 1/2, E[xy] = 0.
        assert_mean(&disk_moments, &Vector3::new(0.5, 0.0, 0.0), "disk E[r²]");
    }

    #[test]
    fn sphere_sampler_is_uniform() {
        let sphere = Sphere::new(Point3::new(1.0, -2.0, 3.0), 1.5).unwrap();
        let (mut points, mut moments) = (Vec::new(), Vec::new());
        for u in draws(13, 20_000) {
            let s = sphere.sample_point(u);
            assert_close(s.pdf_area, 1.0 / (4.0 * PI * 1.5 * 1.5), 1e-15, "pdf");
            assert_close(
                (s.point - sphere.center()).norm(),
                1.5,
                1e-12,
                "on the sphere",
            );
            assert_vector_close(
                &s.normal,
                &((s.point - sphere.center()) / 1.5),
                1e-12,
                "normal",
            );
            points.push(s.point.coords);
            let d = s.point - sphere.center();
            moments.push(d.component_mul(&d));
        }
        assert_mean(&points, &sphere.center().coords, "sphere centroid");
        assert_mean(
            &moments,
            &Vector3::repeat(1.5 * 1.5 / 3.0),
            "sphere E[x²] = r²/3",
        );
    }

    #[test]
    fn mesh_sampler_picks_triangles_by_area() {
        // A box 3 × 0.5 × 1.5: faces of different areas.
        let to_world = translation(1.0, 2.0, 3.0) * scaling(1.5, 0.25, 0.75);
        let cube = Mesh::cube(&to_world).unwrap();
        let area = cube.surface_area();
        assert_close(
            area,
            2.0 * (3.0 * 0.5 + 0.5 * 1.5 + 3.0 * 1.5),
            1e-12,
            "box area",
        );
        let shape = Shape::Mesh(cube);
        let mut points = Vec::new();
        let mut on_x_faces = 0usize;
        let samples = draws(14, 20_000);
        for &u in &samples {
            let s = shape.sample_point(u).unwrap();
            assert_close(s.pdf_area, 1.0 / area, 1e-15, "pdf = 1/area");
            points.push(s.point.coords);
            if s.normal.x.abs() > 0.5 {
                on_x_faces += 1;
            }
        }
        assert_mean(&points, &Vector3::new(1.0, 2.0, 3.0), "box centroid");
        // The ±x faces hold 2 · 0.5 · 1.5 of the area.
        let p = 2.0 * 0.5 * 1.5 / area;
        let n = samples.len() as f64;
        let sigma = (p * (1.0 - p) / n).sqrt();
        assert!(
            (on_x_faces as f64 / n - p).abs() <= SIGMAS * sigma,
            "±x faces: {on_x_faces}"
        );
    }

    // --- Sphere cone sampling ----------------------------------------------

    #[test]
    fn sphere_cone_samples_are_visible_and_uniform_in_the_cone() {
        let sphere = Sphere::new(Point3::new(0.2, -0.1, 0.3), 1.0).unwrap();
        let reference = Point3::new(0.5, -0.4, 2.8);
        let axis = sphere.center() - reference;
        let distance = axis.norm();
        let cos_max = (1.0 - 1.0 / (distance * distance)).sqrt();
        let mut cosines = Vec::new();
        for u in draws(21, 20_000) {
            let s = sphere.sample_toward(&reference, u).unwrap();
            assert_close(
                (s.point - sphere.center()).norm(),
                1.0,
                1e-12,
                "on the sphere",
            );
            assert_close(
                s.pdf_solid_angle,
                1.0 / (TAU * (1.0 - cos_max)),
                1e-12,
                "cone pdf",
            );
            assert_close(
                sphere.pdf_toward(&reference, &s.wi),
                s.pdf_solid_angle,
                1e-12,
                "pdf_toward",
            );
            // The sampled point is the first one the direction meets.
            let hit = sphere.intersect(&Ray::new(reference, s.wi)).unwrap();
            assert_vector_close(&hit.point.coords, &s.point.coords, 1e-9, "visible point");
            assert!(s.normal.dot(&s.wi) <= 1e-12, "faces the reference point");
            cosines.push(Vector3::new(s.wi.dot(&axis) / distance, 0.0, 0.0));
        }
        // Uniform in the cone: E[cos θ] = (1 + cos θmax)/2.
        assert_mean(
            &cosines,
            &Vector3::new((1.0 + cos_max) / 2.0, 0.0, 0.0),
            "E[cos θ]",
        );
    }

    /// ∫ pdf_toward dω over the sphere of directions by Monte Carlo with
    /// uniform directions; returns the estimate and its standard error.
    fn integrate_pdf(sphere: &Sphere, reference: &Point3<f64>, n: usize, seed: u64) -> (f64, f64) {
        let mut rng = SplitMix64::new(seed);
        let (mut sum, mut sum2) = (0.0, 0.0);
        for _ in 0..n {
            let value = 4.0 * PI * sphere.pdf_toward(reference, &unit_vector(&mut rng));
            sum += value;
            sum2 += value * value;
        }
        let mean = sum / n as f64;
        (
            mean,
            ((sum2 / n as f64 - mean * mean) / (n as f64 - 1.0)).sqrt(),
        )
    }

    #[test]
    fn sphere_cone_pdf_integrates_to_one() {
        let sphere = Sphere::new(Point3::new(0.2, -0.1, 0.3), 1.0).unwrap();
        for reference in [Point3::new(0.5, -0.4, 2.8), Point3::new(1.4, 0.2, 0.9)] {
            let (value, error) = integrate_pdf(&sphere, &reference, 50_000, 31);
            assert!(
                (value - 1.0).abs() <= SIGMAS * error,
                "∫ pdf dω = {value} ± {error} from {reference:?}"
            );
        }
        // From inside, the area density converted to solid angle.
        let inside = Point3::new(0.5, 0.1, 0.0);
        let (value, error) = integrate_pdf(&sphere, &inside, 20_000, 32);
        assert!(
            (value - 1.0).abs() <= SIGMAS * error,
            "inside: {value} ± {error}"
        );
        for u in draws(33, 1000) {
            let s = sphere.sample_toward(&inside, u).unwrap();
            assert_close(
                sphere.pdf_toward(&inside, &s.wi),
                s.pdf_solid_angle,
                1e-9 * s.pdf_solid_angle,
                "inside pdf",
            );
        }
    }

    #[test]
    fn sphere_tiny_cone_uses_taylor_expansion() {
        // sin²θmax = 1e-8, far below sin²(1.5°): 1 − cos θmax would lose
        // half its digits without the expansion.
        let sphere = Sphere::new(Point3::new(0.0, 0.0, 1e4), 1.0).unwrap();
        let reference = Point3::origin();
        let sin2 = 1e-8;
        let exact_solid_angle = TAU * sin2 / (1.0 + (1.0 - sin2).sqrt());
        for u in draws(41, 2000) {
            let s = sphere.sample_toward(&reference, u).unwrap();
            assert_close(s.pdf_solid_angle * exact_solid_angle, 1.0, 1e-8, "pdf · Ω");
            assert_close(
                (s.point - sphere.center()).norm(),
                1.0,
                1e-9,
                "on the sphere",
            );
            let sin2_theta = s.wi.cross(&Vector3::z()).norm_squared();
            assert!(sin2_theta <= sin2 * (1.0 + 1e-9), "inside the cone");
            assert!(sphere.pdf_toward(&reference, &s.wi) > 0.0);
        }
        let outside = Vector3::new(2e-4, 0.0, 1.0);
        assert_eq!(sphere.pdf_toward(&reference, &outside), 0.0);
    }

    // --- Ray origins -------------------------------------------------------

    #[test]
    fn spawned_rays_do_not_reintersect_their_surface() {
        // Shapes far from the origin, where rounding errors are large; rays
        // leaving a hit in random directions must not hit the same surface
        // again at its point of departure.
        let far = translation(1e4, -3e3, 7e2);
        let shapes: Vec<Shape> = vec![
            Sphere::new(Point3::new(1e3, 2e3, -5e2), 0.5)
                .unwrap()
                .into(),
            Rectangle::new(
                &(far
                    * rotation(Vector3::new(1.0, 2.0, 3.0), 0.7)
                    * shear()
                    * scaling(3.0, 0.2, 1.0)),
            )
            .unwrap()
            .into(),
            Disk::new(
                &(far * rotation(Vector3::new(-1.0, 0.5, 0.2), 1.3) * scaling(0.3, 2.0, 5.0)),
            )
            .unwrap()
            .into(),
            Mesh::new(
                vec![
                    Point3::new(-2e3, 5e2, 1e3),
                    Point3::new(-2e3 + 1.3, 5e2 + 0.2, 1e3 - 0.4),
                    Point3::new(-2e3 + 0.1, 5e2 + 0.9, 1e3 + 0.7),
                ],
                vec![[0, 1, 2]],
                None,
                None,
            )
            .unwrap()
            .into(),
        ];
        let mut rng = SplitMix64::new(5);
        for shape in &shapes {
            let mut tested = 0;
            while tested < 2000 {
                let target = shape
                    .sample_point([rng.next_f64(), rng.next_f64()])
                    .unwrap()
                    .point;
                let origin = target + unit_vector(&mut rng) * 3.0;
                let Some(hit) = shape.intersect(&Ray::new(origin, target - origin)) else {
                    continue;
                };
                tested += 1;
                let d = unit_vector(&mut rng);
                let again = shape.intersect(&hit.spawn_ray(d));
                let leaving = d.dot(&hit.geometric_normal) > 0.0;
                match (shape, again) {
                    (Shape::Sphere(_), Some(h)) if !leaving => {
                        assert!(
                            h.geometric_normal.dot(&d) > 0.0,
                            "inward ray re-hit the near side"
                        );
                    }
                    (Shape::Sphere(_), None) if !leaving => panic!("inward ray escaped the sphere"),
                    (_, Some(h)) => panic!("{shape:?}: self-intersection at t = {}", h.t),
                    _ => {}
                }
            }
        }
    }

    // --- Bounding boxes ----------------------------------------------------

    #[test]
    fn aabb_union_area_centroid() {
        let a = Aabb::new(Point3::new(1.0, 2.0, 3.0), Point3::new(0.0, 0.0, 0.0));
        assert_eq!(a.min, Point3::origin());
        let b = a.union(&Aabb::from_point(Point3::new(-1.0, 0.5, 4.0)));
        assert_eq!(b.min, Point3::new(-1.0, 0.0, 0.0));
        assert_eq!(b.max, Point3::new(1.0, 2.0, 4.0));
        assert_eq!(b.surface_area(), 2.0 * (2.0 * 2.0 + 2.0 * 4.0 + 2.0 * 4.0));
        assert_eq!(b.centroid(), Point3::new(0.0, 1.0, 2.0));
        assert_eq!(b.max_extent_axis(), 2);
        assert!(Aabb::EMPTY.is_empty() && Aabb::EMPTY.surface_area() == 0.0);
        assert_eq!(Aabb::EMPTY.union(&a), a);
    }

    #[test]
    fn aabb_slab_test_handles_zero_and_signed_zero_directions() {
        let unit = Aabb::new(Point3::origin(), Point3::new(1.0, 1.0, 1.0));
        let (t0, t1) = unit
            .intersect_ray(&Ray::new(Point3::new(0.5, 0.5, -1.0), Vector3::z()))
            .unwrap();
        assert_eq!(t0, 1.0);
        // The far end is enlarged by 1 + 2γ₃ on purpose.
        assert!(
            (2.0..=2.0 * (1.0 + 4.0 * gamma(3))).contains(&t1),
            "far end {t1}"
        );
        // Touching an edge or a corner exactly counts as a hit.
        let corner = Ray::new(Point3::new(-1.0, -1.0, -1.0), Vector3::new(1.0, 1.0, 1.0));
        assert!(unit.intersect_ray(&corner).is_some(), "through the corner");
        let edge = Ray::new(Point3::new(0.0, 1.0, -3.0), Vector3::z());
        assert!(unit.intersect_ray(&edge).is_some(), "along an edge");
        let grazing = Ray::new(Point3::new(-1.0, 2.0, 0.5), Vector3::new(1.0, -1.0, 0.0));
        assert!(
            unit.intersect_ray(&grazing).is_some(),
            "touching the edge x = 0, y = 1"
        );
        // Zero components of either sign, origins on the slabs' planes
        // (where 0 · ∞ would give NaN).
        for dx in [0.0, -0.0] {
            for dy in [0.0, -0.0] {
                let d = Vector3::new(dx, dy, 1.0);
                for (x, y, inside) in [
                    (0.5, 0.5, true),
                    (0.0, 0.0, true),
                    (1.0, 1.0, true),
                    (0.0, 1.0, true),
                    (-1e-300, 0.5, false),
                    (0.5, 1.0 + 1e-15, false),
                ] {
                    let ray = Ray::new(Point3::new(x, y, -1.0), d);
                    let result = unit.intersect_ray(&ray);
                    assert_eq!(result.is_some(), inside, "{ray:?}");
                    if let Some((t0, t1)) = result {
                        assert!(!t0.is_nan() && !t1.is_nan() && t0 <= t1);
                    }
                }
            }
        }
        // A subnormal component whose inverse overflows counts as zero.
        let ray = Ray::new(Point3::new(0.0, 0.5, -1.0), Vector3::new(5e-324, 0.0, 1.0));
        assert!(unit.intersect_ray(&ray).is_some());
        // A flat box, hit face on, and a ray along one of its edges.
        let flat = Aabb::new(Point3::new(0.0, 0.0, 2.0), Point3::new(1.0, 1.0, 2.0));
        assert!(
            flat.intersect_ray(&Ray::new(Point3::new(0.5, 0.5, 0.0), Vector3::z()))
                .is_some()
        );
        assert!(
            flat.intersect_ray(&Ray::new(Point3::new(-1.0, 0.0, 2.0), Vector3::x()))
                .is_some()
        );
        // t_max before the box, and a box behind the origin.
        assert!(
            unit.intersect_ray(&Ray::with_t_max(
                Point3::new(0.5, 0.5, -1.0),
                Vector3::z(),
                0.99
            ))
            .is_none()
        );
        assert!(
            unit.intersect_ray(&Ray::new(Point3::new(0.5, 0.5, 2.0), Vector3::z()))
                .is_none()
        );
        assert!(
            Aabb::EMPTY
                .intersect_ray(&Ray::new(Point3::origin(), Vector3::x()))
                .is_none()
        );
    }

    #[test]
    fn aabb_slab_test_is_conservative() {
        // Rays aimed at points on the faces of a box (axis-aligned
        // directions included) all report a hit. (The rounded origin puts
        // the exact ray within ~1e-13 of the aimed-at point, so only face
        // points, not edges or corners, are certain to be hit exactly.)
        let bounds = Aabb::new(
            Point3::new(-0.3, 1e3, -7.0),
            Point3::new(0.9, 1e3 + 2.5, 1e-3),
        );
        let mut rng = SplitMix64::new(17);
        let d = bounds.diagonal();
        for i in 0..10_000 {
            let mut p = bounds.min
                + Vector3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()).component_mul(&d);
            // Snap one coordinate to the boundary.
            let axis = i % 3;
            p[axis] = if rng.next_f64() < 0.5 {
                bounds.min[axis]
            } else {
                bounds.max[axis]
            };
            let mut direction = unit_vector(&mut rng);
            if i % 4 == 0 {
                let keep = (rng.next_u64() % 3) as usize;
                for axis in 0..3 {
                    if axis != keep {
                        direction[axis] = if rng.next_f64() < 0.5 { 0.0 } else { -0.0 };
                    }
                }
            }
            let ray = Ray::new(p - direction * 10.0, direction);
            assert!(
                bounds.intersect_ray(&ray).is_some(),
                "missed {p:?} along {direction:?}"
            );
        }
    }

    // --- Wavefront OBJ ----------------------------------------------------

    #[test]
    fn obj_reads_every_face_form() {
        let text = "\
# a comment
mtllib scene.mtl
o thing
g group
s 1
usemtl red
v 0 0 0
v 1 0 0
v 1 1 0 1.0
v 0 1 0 0.5 0.5 0.5
vt 0 0
vt 1 0
vt 1 1
vn 0 0 1
vn 0 0 2
f 1 2 3
f 1/1 2/2 3/3
f 1//1 2//1 3//2
f 1/1/1 2/2/1 3/3/2
l 1 2
p 3
";
        let mesh = Mesh::from_obj(text, "forms.obj").unwrap();
        assert_eq!(mesh.triangle_count(), 4);
        // Faces with and without normals/uvs coexist: corners without a vn
        // get the face normal, corners without a vt get (0, 0).
        let normals = mesh.normals().unwrap();
        let uvs = mesh.uvs().unwrap();
        assert_eq!(normals.len(), mesh.positions().len());
        let [a, b, c] = mesh.indices()[3];
        assert_eq!(uvs[b as usize], Point2::new(1.0, 0.0));
        assert_eq!(normals[c as usize], Vector3::new(0.0, 0.0, 2.0));
        assert_eq!(mesh.positions()[a as usize], Point3::origin());
        let [a, _, _] = mesh.indices()[0];
        assert_eq!(
            normals[a as usize],
            Vector3::z(),
            "face normal for a corner without vn"
        );
        assert_eq!(uvs[a as usize], Point2::origin());
        // Merged vertices: (v, vt, vn) triples are shared.
        let hit = mesh
            .intersect(&Ray::new(Point3::new(0.9, 0.2, 1.0), -Vector3::z()))
            .unwrap();
        assert_close(hit.t, 1.0, CLOSE, "hit on the OBJ mesh");
    }

    #[test]
    fn obj_negative_indices_polygons_crlf_and_continuations() {
        let text = "v 0 0 0\r\nv 2 0 0\r\nv 2 2 0\r\nv 0 2 0\r\nv -1 1 0\r\nvt 0 0\r\nvt 1 0\r\nvt 1 1\r\n\
f -5/-3 -4/-2 -3/-1 -2/-1 \\\r\n -1/-1\r\n";
        let mesh = Mesh::from_obj(text, "fan.obj").unwrap();
        assert_eq!(
            mesh.triangle_count(),
            3,
            "a pentagon fans into three triangles"
        );
        assert_close(mesh.surface_area(), 4.0 + 1.0, CLOSE, "square plus the cap");
        assert_eq!(
            mesh.indices()[0][0],
            mesh.indices()[2][0],
            "fanned around the first corner"
        );
        // Relative indices refer to what is defined before the line.
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf -3 -2 -1\n";
        let mesh = Mesh::from_obj(text, "relative.obj").unwrap();
        assert_eq!(mesh.triangle(1).vertices[0], Point3::new(5.0, 5.0, 5.0));
        assert_eq!(
            Mesh::from_obj("# nothing\n\n", "empty.obj")
                .unwrap()
                .triangle_count(),
            0
        );
    }

    #[test]
    fn obj_errors_name_the_line_and_the_fault() {
        let cases = [
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                "bad.obj line 4: vertex index 4 is out of range; 3 vertices",
            ),
            (
                "v 0 0 0\nf 1 -2 1\n",
                "line 2: vertex index -2 is out of range",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
                "line 4: vertex index 0",
            ),
            (
                "v 0 0 0\nv 1 nan 0\n",
                "line 2: vertex: `nan` is not a finite number",
            ),
            (
                "v 0 0 inf\n",
                "line 1: vertex: `inf` is not a finite number",
            ),
            ("v 0 0\n", "line 1: vertex has 2 numbers"),
            ("v 0 0 0 0 0\n", "line 1: vertex has 5 numbers"),
            ("v 0 zero 0\n", "line 1: vertex: `zero` is not a number"),
            ("vn 0 1\n", "line 1: normal has 2 numbers"),
            ("vt\n", "line 1: texture coordinate has no numbers"),
            ("v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: face has 2 corners"),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n",
                "line 5: texture coordinate index 2 is out of range",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n",
                "line 4: normal index 1 is out of range; 0 normals",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n",
                "line 4: corner `1/1/1/1` has more than three indices",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n",
                "line 4: corner `1/` has an empty texture index",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf a 2 3\n",
                "line 4: `a` is not a vertex index",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 99999999999999999999 2 3\n",
                "is not a vertex index",
            ),
            (
                "v 0 0 0\ncurv 0 1 1 2\n",
                "line 2: unknown statement `curv`",
            ),
        ];
        for (text, expected) in cases {
            let message = Mesh::from_obj(text, "bad.obj").unwrap_err().to_string();
            assert!(
                message.contains(expected),
                "{text:?}: got {message:?}, expected {expected:?}"
            );
        }
    }

    #[test]
    fn obj_never_panics_on_garbage() {
        // Random lines of plausible tokens: every outcome is Ok or Err.
        let tokens = [
            "v",
            "vt",
            "vn",
            "f",
            "o",
            "#",
            "1",
            "-1",
            "0",
            "2/3",
            "1//2",
            "-2/-1/-1",
            "/",
            "//",
            "1.5",
            "nan",
            "-inf",
            "1e400",
            "\\",
            "x",
            "3/",
            "/4",
            "9223372036854775808",
            "-9223372036854775808",
        ];
        let mut rng = SplitMix64::new(123);
        for _ in 0..300 {
            let mut text = String::new();
            for _ in 0..(rng.next_u64() % 12) {
                for _ in 0..(rng.next_u64() % 6) {
                    text.push_str(tokens[(rng.next_u64() % tokens.len() as u64) as usize]);
                    text.push(' ');
                }
                text.push('\n');
            }
            let _ = Mesh::from_obj(&text, "garbage.obj");
        }
    }
}
