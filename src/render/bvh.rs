//! A bounding-volume hierarchy over a scene's shapes: built with the
//! surface-area heuristic, collapsed into a 4-wide tree in one array of
//! nodes, and traversed front to back for the closest hit
//! ([`Bvh::intersect`]) or stopped at the first hit for shadow rays
//! ([`Bvh::occluded`]).
//!
//! # Method
//! Every triangle of every mesh and every analytic shape is one
//! [`Primitive`]. The build (pbrt-v4 §7.3.2) first makes a binary tree: it
//! splits a node's primitives at the plane, along any of the three axes,
//! that minimises the surface-area heuristic cost ½ + (N_A·S_A + N_B·S_B)/S
//! (against N for a leaf) — among the 11 planes between 12 equal bins of
//! the centroids for more than 64 primitives, among all the planes between
//! consecutive centroids (the full sweep) for fewer — and makes a leaf of
//! at most 4 primitives unless they cannot be told apart (all centroids
//! equal). Below depth 32 it splits at the median instead, which bounds
//! the depth by 64 for any input, so traversal's stack never overflows.
//! Subtrees of more than 4096 primitives are built in parallel with rayon.
//!
//! The binary tree is then collapsed into a 4-wide one: each node takes its
//! binary node's two children and, while it has fewer than four, replaces
//! the interior one of greatest surface area by that child's two children.
//! Interior nodes are laid out depth first, 128 bytes each: the boxes of
//! their children in f32 rounded outward (so each still holds its f64
//! box), stored `[axis][side][child]` so that one SSE2 register holds a
//! plane of all four, and the children's references (an interior node's
//! index, or a leaf's run of primitives; an unused child has the empty
//! box). Each leaf's primitives are listed with their kind (triangle or
//! analytic shape), so the leaf loop reads no shape to dispatch, and its
//! triangles' vertices are copied beside them in leaf order.
//!
//! Traversal tests the four children of a node at once with the f32 slab
//! test below, sorts the children hit by their entry distances (a sorting
//! network of five exchanges on keys that carry the child's number in the
//! distance's two lowest bits), visits the nearest and keeps the others on
//! a fixed-size stack with their entry distances, skipping one when popped
//! if the closest hit so far is nearer. Primitives are tested for t up to
//! and including the closest hit so far, and a hit at the same t replaces
//! it only if it comes first in the order of the shapes and of each mesh's
//! triangles; so the closest hit is the one that testing every primitive in
//! that order would find, whatever the order of the leaves. Shadow rays
//! visit the children hit in any order and stop at the first hit. A ray
//! (or scene) outside the f32 test's range takes the f64 slab test of
//! [`Aabb::hit_by`] on the same f32 boxes instead.
//!
//! # The f32 box test
//! For a ray whose origin coordinates lie within ±2⁶⁰ and whose direction
//! components are ±0 or of magnitude in [2⁻⁶⁰, 2⁶⁰], in a scene whose boxes
//! lie within ±2⁶⁰, the test is done in f32 and never misses a box that the
//! exact ray meets for some t in [0, t_max]. Per axis, the ray keeps the
//! origin rounded to f32 down and up, o⁻ ≤ o ≤ o⁺, and the inverse
//! direction ι in f32 (relative error under 1.0001 · 2⁻²⁴, exact ±∞ for a
//! component ±0) and ι_f = ι's f64 value × (1 + 2⁻²⁰) in f32. For a
//! positive component the near distance is (lo − o⁺) · ι, from a point no
//! nearer the plane than the origin, so it is at most the exact near
//! distance n (when positive) times (1 + 2⁻²⁴)² (1 + 1.0001 · 2⁻²⁴) for the
//! two roundings and ι, plus 2⁻¹⁵⁰ should the product be subnormal; the
//! far distance (hi − o⁻) · ι_f is at least the exact far distance f ≥ 0
//! times (1 + 2⁻²⁰)(1 − 1.0002 · 2⁻²⁴)(1 − 2⁻²⁴)², more than
//! f (1 + 3.0002 · 2⁻²⁴), less 2⁻¹⁵⁰ (for a negative component, hi and lo,
//! and o⁻ and o⁺, trade places). In range nothing overflows (products stay
//! under 2¹²²) and ι, ι_f are normal. The entry is the largest of 0 and the
//! near distances, the exit the least of the far distances and the f32
//! bound on t_max, at least t_max (1 + 2⁻²⁰) + 2⁻¹²⁰ (or `f32::MAX`, above
//! any entry in range); the box counts as hit when entry ≤ exit + 2⁻¹²⁰.
//! If the exact ray meets the box (exact entry ≤ exact exit), the computed
//! entry is at most (1 + 3.0002 · 2⁻²⁴) times the exact one plus 2⁻¹⁵⁰ and
//! the computed exit at least as much times the exact exit less 2⁻¹⁵⁰, so
//! the test reports the box; the slack 2⁻¹²⁰ covers the subnormal terms,
//! which only arise with distances under 2⁻¹²⁶. For a zero component,
//! (plane − o±) · (±∞) is ±∞ or, where o± falls exactly on the plane, NaN
//! (0 · ∞): the near plane is beyond the rounded-up (or -down) origin only
//! if it is beyond the origin, so +∞ (a miss) only when the exact ray
//! misses the slab, and NaN arises only then too; so whether a NaN is
//! dropped by `maxps`/`minps` or kept (making the box a miss) does not
//! matter. An unused child's box (+∞ below, −∞ above) has near distance
//! +∞ for every ray in range, so it is always missed. The entry distance
//! kept with a child is a lower bound up to those factors, and children
//! are skipped only when it exceeds the f32 bound on the closest hit, so a
//! child that the exact ray enters before (or at) the closest hit is never
//! skipped. These enlargements are far smaller than the f32 rounding of
//! the boxes, so the test almost never reports a box that the f64 test
//! misses. It is written with SSE2 intrinsics on x86-64 (SSE2 is part of
//! the x86-64 baseline) and in plain arithmetic elsewhere, with the same
//! results.
//!
//! Rays leaving a surface must start just off it:
//! [`spawn_ray`], [`spawn_ray_to`] and [`spawn_ray_between`] (re-exported
//! from [`super::geometry`]) offset the origin past the hit point's
//! rounding-error bound (pbrt-v4 §6.8.6), and [`Hit::spawn_ray`] does it for
//! a hit.
//!
//! # References
//! - Pharr, M., Jakob, W. & Humphreys, G. (2023). *Physically Based
//!   Rendering*, 4th ed., §7.3 (bounding volume hierarchies).
//! - MacDonald, J. D. & Booth, K. S. (1990). Heuristics for ray tracing
//!   using space subdivision. *The Visual Computer* 6(3), 153–166.
//!   doi:10.1007/BF01911006 (the surface-area heuristic)
//! - Wald, I. (2007). On fast construction of SAH-based bounding volume
//!   hierarchies. *IEEE Symposium on Interactive Ray Tracing*, 33–40.
//!   doi:10.1109/RT.2007.4342588 (binning)
//! - Wald, I., Benthin, C. & Boulos, S. (2008). Getting rid of packets:
//!   efficient SIMD single-ray traversal using multi-branching BVHs. *IEEE
//!   Symposium on Interactive Ray Tracing*, 49–57.
//!   doi:10.1109/RT.2008.4634620 (one ray against several boxes at once)
//! - Ize, T. (2013). Robust BVH ray traversal. *Journal of Computer
//!   Graphics Techniques* 2(2), 12–27 (conservative rounding in box tests)

use std::mem::MaybeUninit;

use nalgebra::Point3;

use super::geometry::{Aabb, Candidate, Hit, Ray, Shape, SlabRay, TriangleRay, intersect_triangle};
pub use super::geometry::{offset_ray_origin, spawn_ray, spawn_ray_between, spawn_ray_to};

/// The number of bins along the split axis.
const BINS: usize = 12;
/// The most primitives in a leaf, unless they cannot be separated.
const MAX_LEAF: usize = 4;
/// Below this depth the build splits at the median rather than by SAH, so
/// the binary tree's depth stays under [`MAX_DEPTH`] for up to 2³²
/// primitives.
const SAH_DEPTH: usize = 32;
/// A bound on the depth of the binary tree, hence of the 4-wide one (each
/// level of which takes at least one binary level).
const MAX_DEPTH: usize = 64;
/// The children of an interior node.
const WIDTH: usize = 4;
/// Traversal's stack: at most `WIDTH − 1` entries per level.
const STACK_SIZE: usize = (WIDTH - 1) * MAX_DEPTH;
/// Sets of at most this many primitives are split by the full SAH sweep
/// rather than by bins.
const SWEEP_LIMIT: usize = 64;
/// Subtrees with more primitives than this are built in parallel.
const PARALLEL_BUILD: usize = 4096;

/// One thing a BVH leaf refers to: triangle `index` of the mesh
/// `shape`, or the whole analytic shape `shape` (index 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Primitive {
    /// The shape's index in [`Bvh::shapes`].
    pub shape: u32,
    /// The triangle's index in its mesh; 0 for an analytic shape.
    pub index: u32,
}

/// A primitive as a leaf tests it, stored in leaf order: a mesh triangle's
/// vertices, copied so that a leaf's triangles are read from one
/// contiguous run of memory rather than through their meshes, or the index
/// of an analytic shape in [`Bvh::shapes`]; either way the leaf loop knows
/// the kind without reading the shape.
#[derive(Debug, Clone, Copy, PartialEq)]
enum LeafPrimitive {
    Triangle([Point3<f64>; 3]),
    Analytic(u32),
}

/// A subtree as its parent refers to it: an interior node's index in
/// [`Bvh::nodes`] (`count` 0), or a leaf's run of `count` ≥ 1 primitives
/// from `offset` in leaf order.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
struct Child {
    offset: u32,
    count: u32,
}

/// An interior node of the flattened 4-wide tree, 128 bytes (two cache
/// lines): the boxes of its up to four children, so that one visit tests
/// them all, and the children's references. The boxes are in f32, rounded
/// outward so that each still holds the f64 box it stands for, and stored
/// `bounds[axis][side][child]` (side 0 the lower plane, 1 the upper), so
/// the four children's planes along one axis and side form one vector.
/// An unused child has the empty box (+∞ below, −∞ above), which both
/// slab tests miss for every ray (see [`Node::wide_keys`]).
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
struct Node {
    bounds: [[[f32; WIDTH]; 2]; 3],
    children: [Child; WIDTH],
}

impl Node {
    /// The node over `boxes` and `children`, the unused ones given as
    /// [`Aabb::EMPTY`] and [`Child::default`].
    fn new(boxes: [&Aabb; WIDTH], children: [Child; WIDTH]) -> Self {
        let mut bounds = [[[0.0f32; WIDTH]; 2]; 3];
        for (axis, planes) in bounds.iter_mut().enumerate() {
            for (c, b) in boxes.iter().enumerate() {
                planes[0][c] = f32_down(b.min[axis]);
                planes[1][c] = f32_up(b.max[axis]);
            }
        }
        Node { bounds, children }
    }

    /// Whether every plane of every non-empty child box lies within
    /// ±[`WIDE_LIMIT`], so that [`Node::wide_keys`] is conservative.
    fn within_wide_limit(&self) -> bool {
        (0..WIDTH).all(|c| {
            let empty = (0..3).all(|axis| {
                self.bounds[axis][0][c] == f32::INFINITY
                    && self.bounds[axis][1][c] == f32::NEG_INFINITY
            });
            empty
                || self
                    .bounds
                    .iter()
                    .all(|planes| planes.iter().all(|p| f64::from(p[c].abs()) <= WIDE_LIMIT))
        })
    }

    /// The distances at which `ray` enters each child's box, by the slab
    /// test of [`Aabb::hit_by`] for t in [0, `t_max`] (see
    /// `geometry::slab_interval`, whose branch-free reasoning this repeats
    /// for four boxes at once); +∞ for a child the ray misses. The f64
    /// test, for rays and scenes outside the range of [`Node::wide_keys`].
    #[inline(always)]
    fn entry_distances(&self, ray: &SlabRay, t_max: f64) -> [f64; WIDTH] {
        let mut t0 = [0.0f64; WIDTH];
        let mut t1 = [t_max; WIDTH];
        for axis in 0..3 {
            let negative = ray.negative[axis];
            let near = self.bounds[axis][usize::from(negative)];
            let far = self.bounds[axis][usize::from(!negative)];
            let o = ray.origin[axis];
            let inverse = ray.inverse_direction[axis];
            let far_inverse = ray.far_inverse_direction[axis];
            for c in 0..WIDTH {
                let t_near = (f64::from(near[c]) - o) * inverse;
                let t_far = (f64::from(far[c]) - o) * far_inverse;
                // NaN (0 · ∞) constrains nothing: both comparisons are false.
                if t_near > t0[c] {
                    t0[c] = t_near;
                }
                if t_far < t1[c] {
                    t1[c] = t_far;
                }
            }
        }
        let mut entries = [f64::INFINITY; WIDTH];
        for c in 0..WIDTH {
            if t0[c] <= t1[c] && t0[c] < f64::INFINITY {
                entries[c] = t0[c];
            }
        }
        entries
    }

    /// The f32 slab test of the four children (module docs, “The f32 box
    /// test”), for t in [0, `t_max`] (`t_max` from [`wide_t_max`]): the mask
    /// with bit c set for each child c that the ray may hit, and the
    /// children's keys ([`entry_key`]; [`MISS_KEY`] for a child missed). A
    /// box that the exact ray meets is never missed. In SSE2, which every
    /// x86-64 processor has; [`Node::wide_keys_portable`] elsewhere.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn wide_keys(&self, ray: &WideRay, t_max: f32) -> ([u32; WIDTH], u32) {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of x86-64's baseline, so the intrinsics are
        // available; every load and store is of a whole 16-byte-aligned
        // [f32; 4] or [u32; 4] through a reference to it (Node and WideRay
        // are aligned to 64 and 16 bytes, and each array's offset in them
        // is a multiple of 16).
        unsafe {
            let mut t_near = [_mm_setzero_ps(); 3];
            let mut t_far = [_mm_setzero_ps(); 3];
            for axis in 0..3 {
                let negative = ray.negative[axis];
                let near = _mm_load_ps(self.bounds[axis][usize::from(negative)].as_ptr());
                let far = _mm_load_ps(self.bounds[axis][usize::from(!negative)].as_ptr());
                t_near[axis] = _mm_mul_ps(
                    _mm_sub_ps(near, _mm_load_ps(ray.near_origin[axis].as_ptr())),
                    _mm_load_ps(ray.near_inverse[axis].as_ptr()),
                );
                t_far[axis] = _mm_mul_ps(
                    _mm_sub_ps(far, _mm_load_ps(ray.far_origin[axis].as_ptr())),
                    _mm_load_ps(ray.far_inverse[axis].as_ptr()),
                );
            }
            // Reduced as trees, two operations deep (a NaN, 0 · ∞, arises
            // only in a slab that the exact ray never enters, so whether it
            // is dropped or kept, making the box a miss, does not matter).
            let t0 = _mm_max_ps(
                _mm_max_ps(t_near[0], t_near[1]),
                _mm_max_ps(t_near[2], _mm_setzero_ps()),
            );
            let t1 = _mm_min_ps(
                _mm_min_ps(t_far[0], t_far[1]),
                _mm_min_ps(t_far[2], _mm_set1_ps(t_max)),
            );
            let hit = _mm_cmple_ps(t0, _mm_add_ps(t1, _mm_set1_ps(WIDE_SLACK)));
            let mask = _mm_movemask_ps(hit) as u32;
            // Keys: t0's bits, the two lowest replaced by the child's
            // number; +∞ for a child missed (the greater as f32, as keys
            // are not negative).
            let keys = _mm_max_ps(
                _mm_castsi128_ps(_mm_or_si128(
                    _mm_and_si128(_mm_castps_si128(t0), _mm_set1_epi32(!3)),
                    _mm_set_epi32(3, 2, 1, 0),
                )),
                _mm_andnot_ps(hit, _mm_set1_ps(f32::INFINITY)),
            );
            let keys = _mm_castps_si128(keys);
            let mut out = Keys([0; WIDTH]);
            _mm_store_si128(out.0.as_mut_ptr().cast(), keys);
            (out.0, mask)
        }
    }

    #[cfg(not(target_arch = "x86_64"))]
    #[inline(always)]
    fn wide_keys(&self, ray: &WideRay, t_max: f32) -> ([u32; WIDTH], u32) {
        self.wide_keys_portable(ray, t_max)
    }

    /// [`Node::wide_keys`] in plain arithmetic over fixed arrays, for
    /// processors other than x86-64 (LLVM vectorises some of it).
    #[cfg(any(not(target_arch = "x86_64"), test))]
    #[inline(always)]
    fn wide_keys_portable(&self, ray: &WideRay, t_max: f32) -> ([u32; WIDTH], u32) {
        // maxps and minps: the second operand unless the first is greater
        // (or less), so the second when either is NaN.
        let max = |a: f32, b: f32| if a > b { a } else { b };
        let min = |a: f32, b: f32| if a < b { a } else { b };
        let mut t0 = [0.0f32; WIDTH];
        let mut t1 = [t_max; WIDTH];
        for c in 0..WIDTH {
            let distances = |axis: usize| {
                let negative = ray.negative[axis];
                let near = self.bounds[axis][usize::from(negative)][c];
                let far = self.bounds[axis][usize::from(!negative)][c];
                (
                    (near - ray.near_origin[axis][c]) * ray.near_inverse[axis][c],
                    (far - ray.far_origin[axis][c]) * ray.far_inverse[axis][c],
                )
            };
            let [(n0, f0), (n1, f1), (n2, f2)] = [0, 1, 2].map(distances);
            // The same trees as the SSE2 version.
            t0[c] = max(max(n0, n1), max(n2, 0.0));
            t1[c] = min(min(f0, f1), min(f2, t_max));
        }
        let mut keys = [MISS_KEY; WIDTH];
        let mut mask = 0;
        for c in 0..WIDTH {
            if t0[c] <= t1[c] + WIDE_SLACK {
                keys[c] = entry_key(t0[c], c);
                mask |= 1 << c;
            }
        }
        (keys, mask)
    }
}

/// Four keys aligned for an SSE2 load and store.
#[cfg(target_arch = "x86_64")]
#[repr(C, align(16))]
struct Keys([u32; WIDTH]);

/// The key by which traversal orders child `c` entered at `t` ≥ 0: the
/// bits of `t` (which order as integers for t ≥ 0), the two lowest
/// replaced by `c`. As an f32 ([`key_distance`]) it is still a lower
/// bound on the entry distance.
#[inline(always)]
fn entry_key(t: f32, c: usize) -> u32 {
    (t.to_bits() & !3) | c as u32
}

/// The entry distance that a key stands for (≤ the one it was made from).
#[inline(always)]
fn key_distance(key: u32) -> f32 {
    f32::from_bits(key & !3)
}

/// The bound on coordinates and direction components within which the
/// f32 box test is used (module docs): 2⁶⁰.
const WIDE_LIMIT: f64 = 1_152_921_504_606_846_976.0;
/// 1 + 2⁻²⁰, the factor by which the f32 box test enlarges far distances
/// and `t_max`; it exceeds the test's relative rounding errors (at most
/// 3.0002 · 2⁻²⁴ on a near or a far distance, module docs) with room to
/// spare.
const WIDE_FAR_SCALE: f64 = 1.0 + 1.0 / 1_048_576.0;
/// 2⁻¹²⁰, the slack the f32 box test allows between the entry and exit
/// distances, and adds to `t_max`, for the absolute error of products that
/// underflow to subnormals.
const WIDE_SLACK: f32 = f32::from_bits(7 << 23);

/// A ray prepared for the f32 box test of [`Node::wide_keys`], each
/// quantity repeated for the four children: per axis, the origin
/// rounded to f32 down and up (the near and far planes' distances take the
/// rounding that shortens the one and lengthens the other), the inverse
/// direction in f32, and it times [`WIDE_FAR_SCALE`] for far distances.
#[derive(Debug, Clone, Copy)]
#[repr(C, align(16))]
struct WideRay {
    near_origin: [[f32; WIDTH]; 3],
    far_origin: [[f32; WIDTH]; 3],
    near_inverse: [[f32; WIDTH]; 3],
    far_inverse: [[f32; WIDTH]; 3],
    /// Whether each inverse component is negative (−0 included): the
    /// slab's near plane is then its upper one.
    negative: [bool; 3],
    /// Whether a direction component is not zero; then, the origin and
    /// the direction being in range, the direction's squared length is
    /// finite and positive (each square lies in [2⁻¹²⁰, 2¹²⁰] or is 0).
    moves: bool,
}

impl WideRay {
    /// Prepares `ray`, or `None` when a coordinate of its origin exceeds
    /// [`WIDE_LIMIT`] in magnitude or a non-zero direction component lies
    /// outside [1/`WIDE_LIMIT`, `WIDE_LIMIT`] (or is NaN): then the f64 test
    /// is used. In range, the ray is valid ([`Ray::is_valid`]) iff it
    /// [`moves`](WideRay::moves) and `t_max` > 0. In SSE2 on x86-64, two
    /// axes to a register; the same values as [`WideRay::new_portable`].
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn new(ray: &Ray) -> Option<Self> {
        use std::arch::x86_64::*;
        // The third axis is paired with a harmless fourth lane: origin 0,
        // direction 1.
        let o = [ray.origin.x, ray.origin.y, ray.origin.z, 0.0];
        let d = [ray.direction.x, ray.direction.y, ray.direction.z, 1.0];
        let mut wide = WideRay {
            near_origin: [[0.0; WIDTH]; 3],
            far_origin: [[0.0; WIDTH]; 3],
            near_inverse: [[0.0; WIDTH]; 3],
            far_inverse: [[0.0; WIDTH]; 3],
            negative: [false; 3],
            moves: false,
        };
        // SAFETY: SSE2 is part of x86-64's baseline; the loads read the
        // local arrays o and d two elements at a time within their bounds,
        // and the stores write whole 16-byte-aligned [f32; 4] fields of
        // `wide` (WideRay is aligned to 16 bytes, its arrays at multiples
        // of 16).
        unsafe {
            let pd = |i: usize, v: &[f64; 4]| _mm_loadu_pd(v[i..].as_ptr());
            let (o01, o23, d01, d23) = (pd(0, &o), pd(2, &o), pd(0, &d), pd(2, &d));
            let sign = _mm_set1_pd(-0.0);
            let limit = _mm_set1_pd(WIDE_LIMIT);
            let least = _mm_set1_pd(1.0 / WIDE_LIMIT);
            let zero = _mm_setzero_pd();
            let in_range = |o: __m128d, d: __m128d| {
                let m = _mm_andnot_pd(sign, d);
                _mm_and_pd(
                    _mm_cmple_pd(_mm_andnot_pd(sign, o), limit),
                    _mm_or_pd(
                        _mm_cmpeq_pd(d, zero),
                        _mm_and_pd(_mm_cmpge_pd(m, least), _mm_cmple_pd(m, limit)),
                    ),
                )
            };
            if _mm_movemask_pd(_mm_and_pd(in_range(o01, d01), in_range(o23, d23))) != 3 {
                return None;
            }
            wide.moves = (_mm_movemask_pd(_mm_cmpneq_pd(d01, zero))
                | (_mm_movemask_pd(_mm_cmpneq_pd(d23, zero)) & 1))
                != 0;
            let one = _mm_set1_pd(1.0);
            let (i01, i23) = (_mm_div_pd(one, d01), _mm_div_pd(one, d23));
            // As f32_below and f32_above.
            let step = |o: __m128d| {
                _mm_add_pd(
                    _mm_mul_pd(_mm_andnot_pd(sign, o), _mm_set1_pd(F32_STEP)),
                    _mm_set1_pd(F32_TINY),
                )
            };
            let (s01, s23) = (step(o01), step(o23));
            let f32x4 = |a: __m128d, b: __m128d| _mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b));
            let below = f32x4(_mm_sub_pd(o01, s01), _mm_sub_pd(o23, s23));
            let above = f32x4(_mm_add_pd(o01, s01), _mm_add_pd(o23, s23));
            let inverse = f32x4(i01, i23);
            let scale = _mm_set1_pd(WIDE_FAR_SCALE);
            let far_inverse = f32x4(_mm_mul_pd(i01, scale), _mm_mul_pd(i23, scale));
            // The lanes whose inverse is negative (its sign is the
            // direction's, −0 included): near plane from the origin rounded
            // down, far from it rounded up; the other way round otherwise.
            let negative = _mm_castsi128_ps(_mm_srai_epi32(_mm_castps_si128(inverse), 31));
            let select = |yes: __m128, no: __m128| {
                _mm_or_ps(_mm_and_ps(negative, yes), _mm_andnot_ps(negative, no))
            };
            let near = select(below, above);
            let far = select(above, below);
            let bits = _mm_movemask_ps(inverse);
            macro_rules! broadcast {
                ($axis:literal, $imm:literal) => {
                    _mm_store_ps(
                        wide.near_origin[$axis].as_mut_ptr(),
                        _mm_shuffle_ps(near, near, $imm),
                    );
                    _mm_store_ps(
                        wide.far_origin[$axis].as_mut_ptr(),
                        _mm_shuffle_ps(far, far, $imm),
                    );
                    _mm_store_ps(
                        wide.near_inverse[$axis].as_mut_ptr(),
                        _mm_shuffle_ps(inverse, inverse, $imm),
                    );
                    _mm_store_ps(
                        wide.far_inverse[$axis].as_mut_ptr(),
                        _mm_shuffle_ps(far_inverse, far_inverse, $imm),
                    );
                    wide.negative[$axis] = bits >> $axis & 1 != 0;
                };
            }
            broadcast!(0, 0x00);
            broadcast!(1, 0x55);
            broadcast!(2, 0xaa);
        }
        Some(wide)
    }

    #[cfg(not(target_arch = "x86_64"))]
    #[inline(always)]
    fn new(ray: &Ray) -> Option<Self> {
        WideRay::new_portable(ray)
    }

    /// [`WideRay::new`] in plain arithmetic, for processors other than
    /// x86-64.
    #[cfg(any(not(target_arch = "x86_64"), test))]
    #[inline(always)]
    fn new_portable(ray: &Ray) -> Option<Self> {
        let o = [ray.origin.x, ray.origin.y, ray.origin.z];
        let d = [ray.direction.x, ray.direction.y, ray.direction.z];
        // The range test on the bits of the magnitudes, without branches:
        // |o| ≤ L, and d = ±0 or 1/L ≤ |d| ≤ L.
        let magnitude = |x: f64| x.to_bits() & !(1 << 63);
        let (low, high) = ((1.0 / WIDE_LIMIT).to_bits(), WIDE_LIMIT.to_bits());
        let mut in_range = true;
        let mut moves = false;
        for axis in 0..3 {
            let m = magnitude(d[axis]);
            in_range &=
                (magnitude(o[axis]) <= high) & ((m == 0) | (m.wrapping_sub(low) <= high - low));
            moves |= m != 0;
        }
        if !in_range {
            return None;
        }
        let inverse = d.map(|d| 1.0 / d);
        let negative = inverse.map(|i| i < 0.0);
        let below = o.map(f32_below);
        let above = o.map(f32_above);
        // Positive direction: the near plane's distance from the origin
        // rounded up is shorter, the far plane's from it rounded down
        // longer; the other way round for a negative direction.
        let near_origin = [0, 1, 2].map(|i| [if negative[i] { below[i] } else { above[i] }; WIDTH]);
        let far_origin = [0, 1, 2].map(|i| [if negative[i] { above[i] } else { below[i] }; WIDTH]);
        Some(WideRay {
            near_origin,
            far_origin,
            near_inverse: inverse.map(|i| [i as f32; WIDTH]),
            far_inverse: inverse.map(|i| [(i * WIDE_FAR_SCALE) as f32; WIDTH]),
            negative,
            moves,
        })
    }
}

/// The f32 bound that [`Node::wide_keys`] takes for `t_max` > 0: at least
/// `t_max` · [`WIDE_FAR_SCALE`] + [`WIDE_SLACK`], and at most `f32::MAX`.
/// In two f64 operations and a rounding (it is on the path from a hit to
/// the next box test): t · (1 + 2⁻²⁰)(1 + 2⁻²²) + 2 · 2⁻¹²⁰ exceeds the
/// bound by more than the f64 roundings (2⁻⁵² relative) and the rounding
/// to the nearest f32 (2⁻²⁴ relative, or 2⁻¹⁵⁰ for a subnormal) can take
/// away; +∞ becomes `f32::MAX`.
#[inline(always)]
fn wide_t_max(t_max: f64) -> f32 {
    const SCALE: f64 = WIDE_FAR_SCALE * (1.0 + 1.0 / 4_194_304.0);
    const SLACK: f64 = 2.0 * WIDE_SLACK as f64;
    ((t_max * SCALE + SLACK) as f32).min(f32::MAX)
}

/// 2⁻²³, the relative step by which [`f32_below`] and [`f32_above`] move
/// their argument before rounding to f32.
const F32_STEP: f64 = 1.0 / 8_388_608.0;
/// 2⁻¹⁴⁹, the least positive f32, the absolute step they add.
const F32_TINY: f64 = f64::from_bits((1023 - 149) << 52);

/// An f32 ≤ `x` (|x| ≤ 2¹⁰⁰), within three f32 steps, without branches:
/// x − |x| · 2⁻²³ − 2⁻¹⁴⁹ lies below x by more than the f64 roundings
/// (2⁻⁵² |x| at most) plus the half step, 2⁻²⁴ |x| or 2⁻¹⁵⁰ for a
/// subnormal, by which rounding to the nearest f32 may raise it.
#[cfg(any(not(target_arch = "x86_64"), test))]
#[inline(always)]
fn f32_below(x: f64) -> f32 {
    (x - x.abs() * F32_STEP - F32_TINY) as f32
}

/// An f32 ≥ `x` (|x| ≤ 2¹⁰⁰, or +∞), as [`f32_below`]; +∞ for x beyond
/// `f32::MAX`.
#[cfg(any(not(target_arch = "x86_64"), test))]
#[inline(always)]
fn f32_above(x: f64) -> f32 {
    (x + x.abs() * F32_STEP + F32_TINY) as f32
}

/// The greatest f32 ≤ `x`.
fn f32_down(x: f64) -> f32 {
    let y = x as f32;
    if f64::from(y) > x {
        // y > x ≥ −f32::MAX or −∞ < y: step one f32 towards −∞.
        let bits = y.to_bits();
        if y > 0.0 {
            f32::from_bits(bits - 1)
        } else if y == 0.0 {
            -f32::from_bits(1)
        } else {
            f32::from_bits(bits + 1)
        }
    } else {
        y
    }
}

/// The least f32 ≥ `x`.
fn f32_up(x: f64) -> f32 {
    -f32_down(-x)
}

/// The key of a child missed: the bits of +∞, above every entry key.
const MISS_KEY: u32 = 0x7f80_0000;

/// Four keys sorted ascending, by the sorting network of five exchanges
/// (Knuth's for n = 4): as f32 in SSE2 on x86-64 (keys are the bits of
/// non-negative f32s or +∞, so they order alike as f32 and as integers).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn sort4(k: [u32; WIDTH]) -> [u32; WIDTH] {
    use std::arch::x86_64::*;
    let mut out = Keys(k);
    // SAFETY: SSE2 is part of x86-64's baseline; the load and store are of
    // the 16-byte-aligned array in `out`.
    unsafe {
        let v = _mm_load_ps(out.0.as_ptr().cast());
        // Exchanges (0, 1) and (2, 3), leaving [min01, min23, max01, max23].
        let s = _mm_shuffle_ps(v, v, 0b10_11_00_01);
        let v = _mm_shuffle_ps(_mm_min_ps(v, s), _mm_max_ps(v, s), 0b10_00_10_00);
        // Exchanges of min01 with min23 and of max01 with max23, leaving
        // [least, x, y, greatest].
        let s = _mm_shuffle_ps(v, v, 0b10_11_00_01);
        let v = _mm_shuffle_ps(_mm_min_ps(v, s), _mm_max_ps(v, s), 0b10_00_10_00);
        // The exchange of the middle two.
        let s = _mm_shuffle_ps(v, v, 0b11_01_10_00);
        let v = _mm_shuffle_ps(_mm_min_ps(v, s), _mm_max_ps(v, s), 0b11_10_01_00);
        _mm_store_ps(out.0.as_mut_ptr().cast(), v);
    }
    out.0
}

/// [`sort4`] on integers, for processors other than x86-64.
#[cfg(any(not(target_arch = "x86_64"), test))]
#[inline(always)]
fn sort4_portable(mut k: [u32; WIDTH]) -> [u32; WIDTH] {
    for (i, j) in [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)] {
        let (a, b) = (k[i], k[j]);
        k[i] = a.min(b);
        k[j] = a.max(b);
    }
    k
}

#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn sort4(k: [u32; WIDTH]) -> [u32; WIDTH] {
    sort4_portable(k)
}

/// A bounding-volume hierarchy over a list of shapes (module docs). It owns
/// the shapes; it is `Send + Sync`, so threads can share one by reference.
///
/// ```
/// use nalgebra::{Point3, Vector3};
/// use tristimulus::render::bvh::Bvh;
/// use tristimulus::render::geometry::{Ray, Shape, Sphere};
///
/// let shapes: Vec<Shape> = (0..3)
///     .map(|i| Sphere::new(Point3::new(3.0 * i as f64, 0.0, 0.0), 1.0).map(Shape::from))
///     .collect::<Result<_, _>>()?;
/// let bvh = Bvh::new(shapes);
/// let ray = Ray::new(Point3::new(6.0, 0.0, -5.0), Vector3::z());
/// let hit = bvh.intersect(&ray).unwrap();
/// assert_eq!((hit.shape, hit.t), (2, 4.0));
/// assert!(!bvh.occluded(&Ray::with_t_max(ray.origin, ray.direction, 3.5)));
/// # Ok::<(), tristimulus::Error>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct Bvh {
    shapes: Vec<Shape>,
    bounds: Aabb,
    primitives: Vec<Primitive>,
    /// How to test each primitive, in leaf order beside `primitives`.
    leaf_primitives: Vec<LeafPrimitive>,
    /// The interior nodes, depth first: a node's first interior child
    /// follows it.
    nodes: Vec<Node>,
    /// The whole tree: the first node, or a leaf when the tree is one.
    root: Child,
    /// Whether every box lies within ±[`WIDE_LIMIT`], so that rays in
    /// range may take the f32 box test.
    wide: bool,
    /// Interior nodes and leaves.
    node_count: usize,
    depth: usize,
}

/// A primitive while building: its box and centroid.
#[derive(Debug, Clone, Copy)]
struct Item {
    bounds: Aabb,
    centroid: Point3<f64>,
    primitive: Primitive,
}

/// The tree before flattening.
enum BuildNode {
    Leaf {
        bounds: Aabb,
        first: usize,
        count: usize,
    },
    Interior {
        bounds: Aabb,
        children: Box<(BuildNode, BuildNode)>,
    },
}

impl BuildNode {
    fn bounds(&self) -> &Aabb {
        match self {
            BuildNode::Leaf { bounds, .. } | BuildNode::Interior { bounds, .. } => bounds,
        }
    }
}

/// A subtree and its box.
struct Built {
    bounds: Aabb,
    node: BuildNode,
}

/// A flattened subtree: its reference, its count of interior nodes and
/// leaves, and its depth (a lone leaf has depth 0).
struct Flat {
    child: Child,
    nodes: usize,
    depth: usize,
}

/// A ray prepared for one of the two box tests.
trait BoxTest {
    /// The mask of the children of `node` that the ray may hit for t in
    /// [0, `t_max`] (bit c for child c), and the children's keys
    /// ([`entry_key`]; [`MISS_KEY`] for a child missed); `bound` is
    /// [`BoxTest::bound`] of `t_max`.
    fn test(&self, node: &Node, t_max: f64, bound: f32) -> ([u32; WIDTH], u32);
    /// An f32 at least `t_max` that a child's entry distance must not
    /// exceed for it to be visited.
    fn bound(t_max: f64) -> f32;
}

impl BoxTest for WideRay {
    #[inline(always)]
    fn test(&self, node: &Node, _: f64, bound: f32) -> ([u32; WIDTH], u32) {
        node.wide_keys(self, bound)
    }

    #[inline(always)]
    fn bound(t_max: f64) -> f32 {
        wide_t_max(t_max)
    }
}

impl BoxTest for SlabRay {
    #[inline(always)]
    fn test(&self, node: &Node, t_max: f64, _: f32) -> ([u32; WIDTH], u32) {
        let t = node.entry_distances(self, t_max);
        let mut keys = [MISS_KEY; WIDTH];
        let mut mask = 0;
        for c in 0..WIDTH {
            if t[c] < f64::INFINITY {
                keys[c] = entry_key(f32_down(t[c]), c);
                mask |= 1 << c;
            }
        }
        (keys, mask)
    }

    #[inline(always)]
    fn bound(t_max: f64) -> f32 {
        f32_up(t_max)
    }
}

impl Bvh {
    /// Builds the hierarchy over every primitive of `shapes` (module docs).
    /// An empty list gives an empty hierarchy, which nothing hits.
    ///
    /// # Panics
    /// If there are more than `u32::MAX` shapes, or a mesh has more than
    /// `u32::MAX` triangles.
    pub fn new(shapes: Vec<Shape>) -> Bvh {
        let mut items = Vec::with_capacity(shapes.iter().map(Shape::primitive_count).sum());
        for (s, shape) in shapes.iter().enumerate() {
            let shape_index = u32::try_from(s).expect("at most u32::MAX shapes");
            for i in 0..shape.primitive_count() {
                let bounds = shape.primitive_bounds(i);
                // A primitive without a box cannot be hit (none of a valid shape).
                if bounds.is_empty() {
                    continue;
                }
                items.push(Item {
                    bounds,
                    centroid: bounds.centroid(),
                    primitive: Primitive {
                        shape: shape_index,
                        index: u32::try_from(i).expect("at most u32::MAX triangles in a mesh"),
                    },
                });
            }
        }
        if items.is_empty() {
            return Bvh {
                shapes,
                ..Bvh::default()
            };
        }
        let built = build(&mut items, 0, 0);
        let mut nodes = Vec::with_capacity(items.len() / 2);
        let flat = flatten(&built.node, &mut nodes);
        let leaf_primitives = items
            .iter()
            .map(|item| match &shapes[item.primitive.shape as usize] {
                Shape::Mesh(mesh) => {
                    LeafPrimitive::Triangle(mesh.triangle_positions(item.primitive.index as usize))
                }
                _ => LeafPrimitive::Analytic(item.primitive.shape),
            })
            .collect();
        let wide = nodes.iter().all(Node::within_wide_limit);
        Bvh {
            shapes,
            bounds: built.bounds,
            leaf_primitives,
            primitives: items.iter().map(|item| item.primitive).collect(),
            nodes,
            root: flat.child,
            wide,
            node_count: flat.nodes,
            depth: flat.depth,
        }
    }

    /// The shapes, in the order given to [`Bvh::new`] ([`Hit::shape`]
    /// indexes this list).
    pub fn shapes(&self) -> &[Shape] {
        &self.shapes
    }

    /// The primitives in leaf order.
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The number of nodes in the (4-wide) tree, interior nodes and
    /// leaves (0 for an empty tree).
    pub fn node_count(&self) -> usize {
        self.node_count
    }

    /// The depth of the (4-wide) tree (0 for a single leaf or an empty
    /// tree).
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// The bounding box of the whole scene ([`Aabb::EMPTY`] when empty).
    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// The closest hit of `ray` with 0 < t < `ray.t_max`, or `None` (also
    /// for an invalid ray). The hit's `shape` indexes [`Bvh::shapes`] and
    /// its `primitive` is the triangle's index in a mesh. Of hits at the
    /// same t, it is the first in the order of the shapes and of each
    /// mesh's triangles, as testing them in that order finds.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        let (slot, candidate) = self.traverse::<true>(ray)?;
        let primitive = self.primitives[slot];
        let (shape, index) = (primitive.shape as usize, primitive.index as usize);
        // Built in the returned value's place (no copy of the hit).
        let mut hit = Some(self.shapes[shape].hit(index, ray, &candidate));
        if let Some(hit) = &mut hit {
            hit.shape = shape;
            hit.primitive = index;
        }
        hit
    }

    /// Whether anything lies on `ray` with 0 < t < `ray.t_max` (false for an
    /// invalid ray): the test for a shadow ray, stopping at the first hit.
    pub fn occluded(&self, ray: &Ray) -> bool {
        self.traverse::<false>(ray).is_some()
    }

    /// The closest hit's position in leaf order and its candidate if
    /// `CLOSEST`, else the first hit found. Takes the f32 box test when
    /// the scene and the ray are in its range, the f64 one otherwise.
    #[inline(always)]
    fn traverse<const CLOSEST: bool>(&self, ray: &Ray) -> Option<(usize, Candidate)> {
        if self.primitives.is_empty() {
            return None;
        }
        if self.wide {
            if let Some(wide) = WideRay::new(ray) {
                // In range, the ray is valid (Ray::is_valid) iff it has a
                // non-zero direction component and t_max > 0.
                if !(wide.moves && ray.t_max > 0.0) {
                    return None;
                }
                return self.traverse_with::<_, CLOSEST>(ray, &wide);
            }
        }
        if !ray.is_valid() {
            return None;
        }
        self.traverse_with::<_, CLOSEST>(ray, &SlabRay::new(ray))
    }

    /// [`Bvh::traverse`] with the box test of `boxes`. For the closest hit
    /// it visits children front to back, skips those the ray enters
    /// beyond the closest hit so far, and tests primitives for t up to and
    /// including that hit's, so that a tie goes to the primitive first in
    /// shape order whatever the order of the leaves.
    #[inline(always)]
    fn traverse_with<B: BoxTest, const CLOSEST: bool>(
        &self,
        ray: &Ray,
        boxes: &B,
    ) -> Option<(usize, Candidate)> {
        // Prepared at the first triangle test: many rays meet none.
        let mut triangle_ray: Option<TriangleRay> = None;
        let mut best: Option<(usize, Candidate)> = None;
        // The closest hit so far (initially the ray's end); the bound that
        // primitive tests exclude (the next f64 after a hit, so that a
        // primitive at the same t is found too); and the f32 bound for
        // the box tests.
        let mut t_max = ray.t_max;
        let mut limit = ray.t_max;
        let mut bound = B::bound(t_max);
        // Children still to visit, with lower bounds on the distances at
        // which the ray enters them; at most WIDTH − 1 per level. Left
        // uninitialised: zeroing 2 KiB would cost as much as a small
        // scene's whole traversal.
        let mut stack = [const { MaybeUninit::<(Child, f32)>::uninit() }; STACK_SIZE];
        let mut top = 0;
        let mut current = self.root;
        loop {
            if current.count == 0 {
                let node = &self.nodes[current.offset as usize];
                let (keys, mask) = boxes.test(node, t_max, bound);
                if mask != 0 {
                    if mask & (mask - 1) == 0 {
                        // One child: visit it now.
                        current = node.children[mask.trailing_zeros() as usize];
                        continue;
                    }
                    if CLOSEST {
                        // Visit the nearest now; keep the others, the
                        // nearer on top (children missed sort last).
                        let keys = sort4(keys);
                        for &key in keys[1..mask.count_ones() as usize].iter().rev() {
                            let entry = (node.children[(key & 3) as usize], key_distance(key));
                            stack[top] = MaybeUninit::new(entry);
                            top += 1;
                        }
                        current = node.children[(keys[0] & 3) as usize];
                    } else {
                        // Any order: the first child hit now, the others kept.
                        let first = mask.trailing_zeros() as usize;
                        let mut rest = mask & (mask - 1);
                        while rest != 0 {
                            let c = rest.trailing_zeros() as usize;
                            stack[top] =
                                MaybeUninit::new((node.children[c], key_distance(keys[c])));
                            top += 1;
                            rest &= rest - 1;
                        }
                        current = node.children[first];
                    }
                    continue;
                }
            } else {
                let first = current.offset as usize;
                for slot in first..first + current.count as usize {
                    let candidate = match &self.leaf_primitives[slot] {
                        LeafPrimitive::Triangle(vertices) => intersect_triangle(
                            triangle_ray.get_or_insert_with(|| TriangleRay::new(ray)),
                            vertices,
                            limit,
                        ),
                        // Inline for the closest hit; out of line for shadow
                        // rays, whose traversal then keeps fewer values at
                        // hand (each measured the faster).
                        &LeafPrimitive::Analytic(shape) if CLOSEST => {
                            self.analytic_candidate(shape, ray, limit)
                        }
                        &LeafPrimitive::Analytic(shape) => {
                            self.analytic_candidate_out_of_line(shape, ray, limit)
                        }
                    };
                    let Some(candidate) = candidate else {
                        continue;
                    };
                    if !CLOSEST {
                        return Some((slot, candidate));
                    }
                    // candidate.t ≤ t_max; at t_max, the first primitive wins.
                    if let Some((other, _)) = best {
                        if candidate.t == t_max && !self.precedes(slot, other) {
                            continue;
                        }
                    }
                    best = Some((slot, candidate));
                    t_max = candidate.t;
                    // t_max is finite and positive: its bits + 1 are the next f64.
                    limit = f64::from_bits(t_max.to_bits() + 1);
                    bound = B::bound(t_max);
                }
            }
            // The next kept child that the ray enters before the closest
            // hit so far (the box test again, as only t_max has changed).
            loop {
                if top == 0 {
                    return best;
                }
                top -= 1;
                // SAFETY: entries below `top` have been written.
                let (child, t_enter) = unsafe { stack[top].assume_init() };
                if t_enter <= bound {
                    current = child;
                    break;
                }
            }
        }
    }

    /// The test of the analytic shape `shape` for 0 < t < `limit`: a
    /// rectangle's inline (the commonest), others out of line, so that what
    /// they need of the ray is not prepared for every ray.
    #[inline(always)]
    fn analytic_candidate(&self, shape: u32, ray: &Ray, limit: f64) -> Option<Candidate> {
        match &self.shapes[shape as usize] {
            Shape::Rectangle(rectangle) => rectangle.candidate(ray, limit),
            other => Bvh::other_candidate(other, ray, limit),
        }
    }

    /// The test of a disk or a sphere (none for a mesh).
    #[inline(never)]
    fn other_candidate(shape: &Shape, ray: &Ray, limit: f64) -> Option<Candidate> {
        match shape {
            Shape::Rectangle(rectangle) => rectangle.candidate(ray, limit),
            Shape::Disk(disk) => disk.candidate(ray, limit),
            Shape::Sphere(sphere) => sphere.candidate(ray, limit),
            Shape::Mesh(_) => None,
        }
    }

    /// [`Bvh::analytic_candidate`], out of line.
    #[inline(never)]
    fn analytic_candidate_out_of_line(
        &self,
        shape: u32,
        ray: &Ray,
        limit: f64,
    ) -> Option<Candidate> {
        self.analytic_candidate(shape, ray, limit)
    }

    /// Whether the primitive at leaf position `a` comes before that at `b`
    /// in the order of the shapes and of each mesh's triangles.
    fn precedes(&self, a: usize, b: usize) -> bool {
        let (a, b) = (self.primitives[a], self.primitives[b]);
        (a.shape, a.index) < (b.shape, b.index)
    }
}

/// Builds the subtree over `items`, whose first primitive will sit at
/// `first` in the final primitive order, at depth `depth`.
fn build(items: &mut [Item], first: usize, depth: usize) -> Built {
    let n = items.len();
    let bounds = items
        .iter()
        .fold(Aabb::EMPTY, |b, item| b.union(&item.bounds));
    let leaf = || Built {
        bounds,
        node: BuildNode::Leaf {
            bounds,
            first,
            count: n,
        },
    };
    if n == 1 || bounds.surface_area() == 0.0 || (depth >= SAH_DEPTH && n <= MAX_LEAF) {
        return leaf();
    }
    let centroids = items
        .iter()
        .fold(Aabb::EMPTY, |b, item| b.union_point(&item.centroid));
    let axis = centroids.max_extent_axis();
    let (low, high) = (centroids.min[axis], centroids.max[axis]);
    if high <= low {
        // Centroids coincide: no plane separates the primitives.
        return leaf();
    }
    let mid = if n <= 2 || depth >= SAH_DEPTH {
        median_split(items, axis)
    } else {
        let split = if n <= SWEEP_LIMIT {
            sweep_split(items, &bounds)
        } else {
            sah_split(items, &bounds, &centroids)
        };
        match split {
            Some(mid) => mid,
            None => return leaf(),
        }
    };
    let (left, right) = items.split_at_mut(mid);
    let (a, b) = if n > PARALLEL_BUILD {
        rayon::join(
            || build(left, first, depth + 1),
            || build(right, first + mid, depth + 1),
        )
    } else {
        (
            build(left, first, depth + 1),
            build(right, first + mid, depth + 1),
        )
    };
    Built {
        bounds,
        node: BuildNode::Interior {
            bounds,
            children: Box::new((a.node, b.node)),
        },
    }
}

/// Puts the lesser half of the centroids along `axis` first; returns n/2.
fn median_split(items: &mut [Item], axis: usize) -> usize {
    let mid = items.len() / 2;
    items.select_nth_unstable_by(mid, |a, b| a.centroid[axis].total_cmp(&b.centroid[axis]));
    mid
}

/// The SAH split over every plane between consecutive centroids along
/// each axis (the full sweep, for small sets, where bins are too coarse):
/// orders `items` along the best axis and returns the size of the first
/// part, or `None` when a leaf is cheaper (and allowed).
fn sweep_split(items: &mut [Item], bounds: &Aabb) -> Option<usize> {
    let n = items.len();
    let by = |axis: usize| move |a: &Item, b: &Item| a.centroid[axis].total_cmp(&b.centroid[axis]);
    // The cheapest split: (cost, axis, size of the first part).
    let mut best = (f64::INFINITY, 0, n / 2);
    let mut above = vec![0.0f64; n];
    for axis in 0..3 {
        items.sort_by(by(axis));
        let mut b = Aabb::EMPTY;
        for i in (1..n).rev() {
            b = b.union(&items[i].bounds);
            above[i] = b.surface_area();
        }
        let mut b = Aabb::EMPTY;
        for i in 1..n {
            b = b.union(&items[i - 1].bounds);
            let cost = i as f64 * b.surface_area() + (n - i) as f64 * above[i];
            if cost < best.0 {
                best = (cost, axis, i);
            }
        }
    }
    let (min_cost, axis, mid) = best;
    if n <= MAX_LEAF && 0.5 + min_cost / bounds.surface_area() >= n as f64 {
        return None;
    }
    items.sort_by(by(axis));
    Some(mid)
}

/// The binned SAH split (pbrt-v4 §7.3.2, but over all three axes):
/// partitions `items` at the cheapest of the planes between bins along any
/// axis over which the centroids (`centroids`) spread, and returns the size
/// of the first part, or `None` when a leaf is cheaper (and allowed).
fn sah_split(items: &mut [Item], bounds: &Aabb, centroids: &Aabb) -> Option<usize> {
    let n = items.len();
    let bin_of = |item: &Item, axis: usize, low: f64, scale: f64| {
        (((item.centroid[axis] - low) * scale) as usize).min(BINS - 1)
    };
    // The cheapest split: (cost, axis, last bin below).
    let mut best = (f64::INFINITY, centroids.max_extent_axis(), 0);
    for axis in 0..3 {
        let (low, high) = (centroids.min[axis], centroids.max[axis]);
        if high.partial_cmp(&low) != Some(std::cmp::Ordering::Greater) {
            continue;
        }
        let scale = BINS as f64 / (high - low);
        let mut counts = [0usize; BINS];
        let mut boxes = [Aabb::EMPTY; BINS];
        for item in items.iter() {
            let b = bin_of(item, axis, low, scale);
            counts[b] += 1;
            boxes[b] = boxes[b].union(&item.bounds);
        }
        // Cost of splitting after bin i, from a forward and a backward sweep.
        let mut costs = [0.0f64; BINS - 1];
        let (mut count_below, mut box_below) = (0, Aabb::EMPTY);
        for i in 0..BINS - 1 {
            count_below += counts[i];
            box_below = box_below.union(&boxes[i]);
            costs[i] += count_below as f64 * box_below.surface_area();
        }
        let (mut count_above, mut box_above) = (0, Aabb::EMPTY);
        for i in (1..BINS).rev() {
            count_above += counts[i];
            box_above = box_above.union(&boxes[i]);
            costs[i - 1] += count_above as f64 * box_above.surface_area();
        }
        for (i, &c) in costs.iter().enumerate() {
            if c < best.0 {
                best = (c, axis, i);
            }
        }
    }
    let (min_cost, axis, split) = best;
    let leaf_cost = n as f64;
    let split_cost = 0.5 + min_cost / bounds.surface_area();
    if n <= MAX_LEAF && split_cost >= leaf_cost {
        return None;
    }
    // Partition in place: bins up to `split` first.
    let (low, high) = (centroids.min[axis], centroids.max[axis]);
    let scale = BINS as f64 / (high - low);
    let mut mid = 0;
    for i in 0..n {
        if bin_of(&items[i], axis, low, scale) <= split {
            items.swap(i, mid);
            mid += 1;
        }
    }
    if mid == 0 || mid == n {
        return Some(median_split(items, axis));
    }
    Some(mid)
}

/// Appends the 4-wide interior nodes of `node` to `nodes` depth first;
/// returns the reference to it. An interior node takes the children of its
/// binary node, and then, while it has fewer than four, replaces the
/// interior child of greatest surface area by that child's two children
/// (the child most likely to be entered, by the reasoning of the SAH).
fn flatten(node: &BuildNode, nodes: &mut Vec<Node>) -> Flat {
    let children = match node {
        BuildNode::Leaf { first, count, .. } => {
            return Flat {
                child: Child {
                    offset: u32::try_from(*first).expect("fewer than 2^32 primitives"),
                    count: u32::try_from(*count).expect("fewer than 2^32 primitives in a leaf"),
                },
                nodes: 1,
                depth: 0,
            };
        }
        BuildNode::Interior { children, .. } => children,
    };
    let mut group: Vec<&BuildNode> = vec![&children.0, &children.1];
    while group.len() < WIDTH {
        let widest = group
            .iter()
            .enumerate()
            .filter_map(|(i, n)| match n {
                BuildNode::Interior { bounds, children } => Some((i, bounds, children)),
                BuildNode::Leaf { .. } => None,
            })
            .max_by(|a, b| a.1.surface_area().total_cmp(&b.1.surface_area()));
        let Some((i, _, children)) = widest else {
            break;
        };
        group[i] = &children.0;
        group.insert(i + 1, &children.1);
    }
    let index = nodes.len();
    // A placeholder until the children's references are known.
    nodes.push(Node::new([&Aabb::EMPTY; WIDTH], [Child::default(); WIDTH]));
    let mut boxes = [&Aabb::EMPTY; WIDTH];
    let mut references = [Child::default(); WIDTH];
    let (mut count, mut depth) = (1, 0);
    for (c, subtree) in group.iter().enumerate() {
        let flat = flatten(subtree, nodes);
        boxes[c] = subtree.bounds();
        references[c] = flat.child;
        count += flat.nodes;
        depth = depth.max(flat.depth + 1);
    }
    nodes[index] = Node::new(boxes, references);
    Flat {
        child: Child {
            offset: u32::try_from(index).expect("fewer than 2^32 nodes"),
            count: 0,
        },
        nodes: count,
        depth,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radiometry::hemisphere::SplitMix64;
    use crate::render::geometry::{Disk, Mesh, Rectangle, Sphere};
    use nalgebra::{Matrix4, Unit, Vector3};
    use std::f64::consts::TAU;

    fn unit_vector(rng: &mut SplitMix64) -> Vector3<f64> {
        let z = 1.0 - 2.0 * rng.next_f64();
        let s = (1.0 - z * z).max(0.0).sqrt();
        let (sin, cos) = (TAU * rng.next_f64()).sin_cos();
        Vector3::new(s * cos, s * sin, z)
    }

    fn point_in(rng: &mut SplitMix64, half: f64) -> Point3<f64> {
        Point3::new(
            half * (2.0 * rng.next_f64() - 1.0),
            half * (2.0 * rng.next_f64() - 1.0),
            half * (2.0 * rng.next_f64() - 1.0),
        )
    }

    fn placement(rng: &mut SplitMix64) -> Matrix4<f64> {
        Matrix4::new_translation(&point_in(rng, 5.0).coords)
            * Matrix4::from_axis_angle(&Unit::new_normalize(unit_vector(rng)), TAU * rng.next_f64())
            * Matrix4::new_nonuniform_scaling(&Vector3::new(
                0.2 + rng.next_f64(),
                0.2 + rng.next_f64(),
                0.2 + rng.next_f64(),
            ))
    }

    fn random_triangles(rng: &mut SplitMix64, n: usize, half: f64, size: f64) -> Mesh {
        let mut positions = Vec::new();
        for _ in 0..n {
            let centre = point_in(rng, half);
            for _ in 0..3 {
                positions.push(centre + unit_vector(rng) * (size * rng.next_f64()));
            }
        }
        let indices = (0..n as u32)
            .map(|i| [3 * i, 3 * i + 1, 3 * i + 2])
            .collect();
        Mesh::new(positions, indices, None, None).unwrap()
    }

    /// Triangles (two meshes, one a cube), spheres, rectangles and disks
    /// scattered through [−5, 5]³.
    fn random_scene(seed: u64) -> Vec<Shape> {
        let mut rng = SplitMix64::new(seed);
        let mut shapes: Vec<Shape> = vec![
            random_triangles(&mut rng, 100, 5.0, 1.5).into(),
            Mesh::cube(&placement(&mut rng)).unwrap().into(),
        ];
        for _ in 0..15 {
            let centre = point_in(&mut rng, 5.0);
            shapes.push(
                Sphere::new(centre, 0.1 + 0.7 * rng.next_f64())
                    .unwrap()
                    .into(),
            );
        }
        for _ in 0..6 {
            shapes.push(Rectangle::new(&placement(&mut rng)).unwrap().into());
            shapes.push(Disk::new(&placement(&mut rng)).unwrap().into());
        }
        shapes
    }

    /// The closest hit by testing every shape.
    fn brute_force(shapes: &[Shape], ray: &Ray) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        for (s, shape) in shapes.iter().enumerate() {
            let t_max = best.map_or(ray.t_max, |hit| hit.t);
            if let Some(mut hit) = shape.intersect(&Ray { t_max, ..*ray }) {
                hit.shape = s;
                best = Some(hit);
            }
        }
        best
    }

    /// Asserts that `bvh` finds what brute force over `shapes` finds for
    /// `ray`, closest hit and occlusion; whether there was a hit.
    fn agrees_with_brute_force(bvh: &Bvh, shapes: &[Shape], ray: &Ray) -> bool {
        let expected = brute_force(shapes, ray);
        assert_eq!(bvh.intersect(ray), expected, "closest hit of {ray:?}");
        assert_eq!(
            bvh.occluded(ray),
            expected.is_some(),
            "occlusion of {ray:?}"
        );
        expected.is_some()
    }

    fn random_ray(rng: &mut SplitMix64) -> Ray {
        // From anywhere in [−8, 8]³ towards a point of the scene's box.
        let origin = point_in(rng, 8.0);
        let direction = (point_in(rng, 5.0) - origin) * (0.1 + rng.next_f64());
        let t_max = if rng.next_f64() < 0.5 {
            f64::INFINITY
        } else {
            15.0 * rng.next_f64()
        };
        Ray::with_t_max(origin, direction, t_max)
    }

    #[test]
    fn bvh_is_send_and_sync() {
        fn shared<T: Send + Sync>() {}
        shared::<Bvh>();
    }

    #[test]
    fn bvh_matches_brute_force_on_random_scenes() {
        // 10,000 random rays over two random scenes: the same closest hit
        // (every field, bit for bit) and the same occlusion answer.
        let mut rng = SplitMix64::new(7);
        let mut hits = 0;
        for seed in [1, 2] {
            let shapes = random_scene(seed);
            let bvh = Bvh::new(shapes.clone());
            assert_eq!(
                bvh.primitives().len(),
                shapes.iter().map(Shape::primitive_count).sum::<usize>()
            );
            for _ in 0..5_000 {
                let ray = random_ray(&mut rng);
                hits += usize::from(agrees_with_brute_force(&bvh, &shapes, &ray));
            }
        }
        // The scenes are neither empty nor opaque from every ray.
        assert!((2_000..8_000).contains(&hits), "{hits} hits of 10,000");
    }

    /// The shapes of Mitsuba 3's Cornell box (`python-check/scenes/`), as
    /// the renderer builds them: rectangles and two cubes, whose bottoms
    /// lie on the floor and whose faces share edges.
    fn cornell_box() -> Vec<Shape> {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/python-check/scenes/cornell-box.xml"
        );
        let scene = crate::render::mitsuba::load(std::path::Path::new(path)).unwrap();
        scene
            .shapes
            .iter()
            .map(|s| match s.kind {
                crate::render::scene::ShapeKind::Rectangle => {
                    Rectangle::new(&s.to_world.matrix()).unwrap().into()
                }
                crate::render::scene::ShapeKind::Cube => {
                    Mesh::cube(&s.to_world.matrix()).unwrap().into()
                }
                ref other => panic!("the Cornell box has no {other:?}"),
            })
            .collect()
    }

    #[test]
    fn bvh_matches_brute_force_on_bounces_in_the_cornell_box() {
        // Rays as a path tracer casts them: from a hit, offset, in a random
        // direction, and shadow rays from it to the light. Every closest hit
        // agrees bit for bit with testing every shape.
        let shapes = cornell_box();
        let bvh = Bvh::new(shapes.clone());
        let mut rng = SplitMix64::new(12);
        let mut ray = Ray::new(Point3::new(0.0, 0.0, 3.9), Vector3::new(0.1, 0.05, -1.0));
        let mut occluded = 0;
        for _ in 0..20_000 {
            let expected = brute_force(&shapes, &ray);
            assert_eq!(bvh.intersect(&ray), expected, "closest hit of {ray:?}");
            let Some(hit) = expected else {
                // Out of the open front: start again from the camera.
                ray = Ray::new(
                    Point3::new(0.0, 0.0, 3.9),
                    point_in(&mut rng, 0.5) - ray.origin,
                );
                continue;
            };
            let light = shapes[0]
                .sample_point([rng.next_f64(), rng.next_f64()])
                .unwrap();
            let shadow = hit.spawn_ray_to_surface(light.point, light.point_error, light.normal);
            let expected = brute_force(&shapes, &shadow).is_some();
            assert_eq!(bvh.occluded(&shadow), expected, "shadow ray {shadow:?}");
            occluded += usize::from(expected);
            let mut d = unit_vector(&mut rng);
            if d.dot(&hit.geometric_normal) * ray.direction.dot(&hit.geometric_normal) > 0.0 {
                d = -d;
            }
            ray = hit.spawn_ray(d);
        }
        assert!((1_000..19_000).contains(&occluded), "{occluded} shadowed");
    }

    #[test]
    fn child_boxes_agree_with_the_slab_test() {
        // Node::entry_distances tests four boxes at once in f64; it must say
        // hit exactly when Aabb::hit_by does for the same f32 boxes, and
        // give the same entry distance, for rays with zero components of
        // either sign and origins on the boxes' planes.
        let boxes = [
            Aabb::new(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 1.0)),
            Aabb::new(Point3::new(0.5, -2.0, 0.0), Point3::new(0.5, 0.25, 3.0)),
        ];
        let node = Node::new(
            [&boxes[0], &boxes[1], &Aabb::EMPTY, &Aabb::EMPTY],
            [Child::default(); WIDTH],
        );
        let mut rng = SplitMix64::new(13);
        let coordinate = |rng: &mut SplitMix64| match rng.next_u64() % 4 {
            0 => [0.0, 0.5, 1.0, 0.25, -2.0, 3.0][(rng.next_u64() % 6) as usize],
            _ => 4.0 * rng.next_f64() - 2.0,
        };
        let mut hits = 0;
        for _ in 0..20_000 {
            let origin = Point3::new(
                coordinate(&mut rng),
                coordinate(&mut rng),
                coordinate(&mut rng),
            );
            let mut direction = unit_vector(&mut rng);
            for axis in 0..3 {
                if rng.next_f64() < 0.3 {
                    direction[axis] = if rng.next_f64() < 0.5 { 0.0 } else { -0.0 };
                }
            }
            let t_max = [f64::INFINITY, 0.5, 2.0][(rng.next_u64() % 3) as usize];
            let ray = Ray::with_t_max(origin, direction, t_max);
            if !ray.is_valid() {
                continue;
            }
            let slab = SlabRay::new(&ray);
            let t = node.entry_distances(&slab, t_max);
            for (c, b) in boxes.iter().enumerate() {
                let expected = b.intersect_ray(&ray).map(|(t0, _)| t0);
                assert_eq!(
                    (t[c] < f64::INFINITY).then_some(t[c]),
                    expected,
                    "box {c} along {ray:?}"
                );
                hits += usize::from(expected.is_some());
            }
            assert_eq!(t[2..], [f64::INFINITY; 2], "unused children along {ray:?}");
        }
        assert!(hits > 2_000, "{hits} hits");
    }

    #[test]
    fn bvh_built_in_parallel_matches_brute_force() {
        // 5,000 triangles: the build splits subtrees on several threads.
        let mut rng = SplitMix64::new(8);
        let shapes: Vec<Shape> = vec![random_triangles(&mut rng, 5_000, 5.0, 0.4).into()];
        let bvh = Bvh::new(shapes.clone());
        assert!(bvh.depth() < STACK_SIZE);
        for _ in 0..100 {
            let ray = random_ray(&mut rng);
            let expected = brute_force(&shapes, &ray);
            assert_eq!(bvh.intersect(&ray), expected, "closest hit of {ray:?}");
            assert_eq!(bvh.occluded(&ray), expected.is_some());
        }
    }

    #[test]
    fn shared_edges_stay_watertight_through_the_hierarchy() {
        // Two triangles sharing an axis-aligned edge on the boundary of both
        // leaves' boxes (x = 1 is A's max and B's min). Rays aimed at the
        // edge from up to 1000 units away, where the triangle test's
        // rounding is largest, must hit exactly one through the BVH too:
        // the box test must not cull a triangle its own test would hit.
        let shared = [Point3::new(1.0, 0.0, 0.3), Point3::new(1.0, 1.0, -0.2)];
        let mesh = Mesh::new(
            vec![
                Point3::new(0.0, 0.2, 0.0),
                shared[0],
                shared[1],
                Point3::new(2.0, 0.5, 0.1),
            ],
            vec![[0, 1, 2], [2, 1, 3]],
            None,
            None,
        )
        .unwrap();
        let (normal_a, normal_b) = (
            mesh.triangle(0).geometric_normal().unwrap(),
            mesh.triangle(1).geometric_normal().unwrap(),
        );
        let bvh = Bvh::new(vec![mesh.clone().into()]);
        assert_eq!(bvh.node_count(), 3, "one triangle per leaf");
        let mut rng = SplitMix64::new(11);
        let mut tested = 0;
        while tested < 20_000 {
            let target = shared[0] + (shared[1] - shared[0]) * rng.next_f64();
            let distance = 10f64.powf(3.0 * rng.next_f64());
            let origin = target + unit_vector(&mut rng) * distance;
            let direction = target - origin;
            if normal_a.dot(&direction) * normal_b.dot(&direction)
                <= 1e-3 * direction.norm_squared()
            {
                continue; // the edge is (nearly) a silhouette from here
            }
            tested += 1;
            let ray = Ray::new(origin, direction);
            let hit = bvh.intersect(&ray);
            assert!(hit.is_some(), "crack in the hierarchy for {ray:?}");
            assert_eq!(
                hit,
                mesh.intersect(&ray),
                "BVH and mesh disagree for {ray:?}"
            );
        }
    }

    #[test]
    fn empty_scene_hits_nothing() {
        let ray = Ray::new(Point3::origin(), Vector3::x());
        for bvh in [
            Bvh::new(Vec::new()),
            Bvh::default(),
            Bvh::new(vec![
                Mesh::new(Vec::new(), Vec::new(), None, None)
                    .unwrap()
                    .into(),
            ]),
        ] {
            assert!(bvh.intersect(&ray).is_none());
            assert!(!bvh.occluded(&ray));
            assert_eq!(bvh.node_count(), 0);
            assert!(bvh.bounds().is_empty());
        }
    }

    #[test]
    fn invalid_rays_hit_nothing() {
        let bvh = Bvh::new(random_scene(3));
        let o = Point3::origin();
        for ray in [
            Ray::new(o, Vector3::zeros()),
            Ray::new(o, Vector3::new(f64::NAN, 0.0, 1.0)),
            Ray::with_t_max(o, Vector3::x(), f64::NAN),
            Ray::new(Point3::new(f64::NEG_INFINITY, 0.0, 0.0), Vector3::x()),
        ] {
            assert!(bvh.intersect(&ray).is_none());
            assert!(!bvh.occluded(&ray));
        }
    }

    #[test]
    fn t_max_bounds_hits_and_shadow_rays() {
        let sphere = Sphere::new(Point3::new(0.0, 0.0, 5.0), 1.0).unwrap();
        let bvh = Bvh::new(vec![sphere.into()]);
        let o = Point3::origin();
        assert_eq!(bvh.intersect(&Ray::new(o, Vector3::z())).unwrap().t, 4.0);
        assert!(bvh.occluded(&Ray::with_t_max(o, Vector3::z(), 4.01)));
        assert!(!bvh.occluded(&Ray::with_t_max(o, Vector3::z(), 3.99)));
        assert!(
            bvh.intersect(&Ray::with_t_max(o, Vector3::z(), 3.99))
                .is_none()
        );
        assert_eq!(bvh.depth(), 0);
        assert_eq!(bvh.node_count(), 1);
    }

    #[test]
    fn coincident_primitives_share_a_leaf_and_still_hit() {
        // Forty copies of one triangle and one sphere: no plane separates
        // them, so they share leaves; the hit is at the right t.
        let triangle = Mesh::new(
            vec![
                Point3::new(-1.0, -1.0, 0.0),
                Point3::new(1.0, -1.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            vec![[0, 1, 2]],
            None,
            None,
        )
        .unwrap();
        let sphere = Sphere::new(Point3::new(0.0, 0.0, 3.0), 0.5).unwrap();
        let mut shapes: Vec<Shape> = Vec::new();
        for _ in 0..40 {
            shapes.push(triangle.clone().into());
            shapes.push(sphere.into());
        }
        let bvh = Bvh::new(shapes);
        let down = Ray::new(Point3::new(0.0, 0.0, 10.0), -Vector3::z());
        assert_eq!(bvh.intersect(&down).unwrap().t, 6.5);
        let up = Ray::new(Point3::new(0.0, 0.0, -1.0), Vector3::z());
        let hit = bvh.intersect(&up).unwrap();
        assert_eq!(hit.t, 1.0);
        assert_eq!(hit.shape % 2, 0, "a triangle");
    }

    #[test]
    fn degenerate_distributions_keep_the_depth_bounded() {
        // Spheres at x = 1.3^k, radii 0.3 · 1.3^k: SAH peels them off one at
        // a time; below depth 32 median splits take over.
        let shapes: Vec<Shape> = (0..400)
            .map(|k| {
                let s = 1.3f64.powi(k);
                Sphere::new(Point3::new(s, 0.0, 0.0), 0.3 * s)
                    .unwrap()
                    .into()
            })
            .collect();
        let bvh = Bvh::new(shapes.clone());
        assert!(bvh.depth() < STACK_SIZE, "depth {}", bvh.depth());
        let mut rng = SplitMix64::new(9);
        for k in (0..400).step_by(7) {
            let s = 1.3f64.powi(k);
            let origin = Point3::new(s, 0.0, -3.0 * s);
            let ray = Ray::new(origin, Vector3::new(0.1 * rng.next_f64(), 0.0, 1.0));
            assert_eq!(
                bvh.intersect(&ray),
                brute_force(&shapes, &ray),
                "sphere {k}"
            );
        }
    }

    #[test]
    fn shadow_rays_between_surfaces_are_not_self_occluded() {
        // A light rectangle facing a triangle mesh: rays between points on
        // them, both ends offset, pass unless a blocker is put between.
        let light = Rectangle::new(
            &(Matrix4::new_translation(&Vector3::new(100.0, 200.0, 10.0))
                * Matrix4::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)),
        )
        .unwrap();
        let floor = Mesh::cube(
            &(Matrix4::new_translation(&Vector3::new(100.0, 200.0, -1.0))
                * Matrix4::new_nonuniform_scaling(&Vector3::new(5.0, 5.0, 1.0))),
        )
        .unwrap();
        let open = Bvh::new(vec![light.clone().into(), floor.clone().into()]);
        let floor_only = Bvh::new(vec![floor.clone().into()]);
        let blocker = Sphere::new(Point3::new(100.0, 200.0, 5.0), 1.0).unwrap();
        let blocked = Bvh::new(vec![light.clone().into(), floor.into(), blocker.into()]);
        let mut rng = SplitMix64::new(10);
        let mut blocked_count = 0;
        for _ in 0..2000 {
            let target = Point3::new(
                100.0 + 8.0 * (rng.next_f64() - 0.5),
                200.0 + 8.0 * (rng.next_f64() - 0.5),
                5.0,
            );
            let hit = open
                .intersect(&Ray::new(target, -Vector3::z()))
                .expect("the floor's top face");
            let sample = light.sample_point([rng.next_f64(), rng.next_f64()]);
            let shadow = hit.spawn_ray_to_surface(sample.point, sample.point_error, sample.normal);
            assert!(
                !open.occluded(&shadow),
                "self-occluded shadow ray {shadow:?}"
            );
            let to_light = hit.spawn_ray_to(sample.point);
            assert!(
                !floor_only.occluded(&to_light),
                "the floor occludes its own shadow ray"
            );
            blocked_count += usize::from(blocked.occluded(&shadow));
        }
        assert!(blocked_count > 0, "the blocker casts a shadow");
    }

    /// A box of random extent (possibly flat in some axes) about a random
    /// centre, its corners sometimes exactly representable in f32.
    fn random_box(rng: &mut SplitMix64, half: f64) -> Aabb {
        let centre = point_in(rng, half);
        let mut extent = Vector3::new(rng.next_f64(), rng.next_f64(), rng.next_f64());
        for axis in 0..3 {
            if rng.next_f64() < 0.2 {
                extent[axis] = 0.0;
            }
        }
        let (mut min, mut max) = (centre - extent, centre + extent);
        if rng.next_f64() < 0.5 {
            min = min.map(|x| (x * 8.0).floor() / 8.0);
            max = max.map(|x| (x * 8.0).ceil() / 8.0);
        }
        Aabb { min, max }
    }

    /// A node over up to four of `boxes` (the rest empty).
    fn node_of(boxes: &[Aabb]) -> (Node, [Aabb; WIDTH]) {
        let mut all = [Aabb::EMPTY; WIDTH];
        all[..boxes.len()].copy_from_slice(boxes);
        let node = Node::new(all.each_ref(), [Child::default(); WIDTH]);
        (node, all)
    }

    /// Rays for the box tests: origins anywhere or on a box's planes,
    /// directions with components of ±0 or tiny or huge (within the f32
    /// test's range), bounded or not.
    fn box_test_ray(rng: &mut SplitMix64, boxes: &[Aabb; WIDTH], scale: f64) -> Ray {
        let mut origin = point_in(rng, 6.0) * scale;
        let b = &boxes[(rng.next_u64() % WIDTH as u64) as usize];
        for axis in 0..3 {
            if !b.is_empty() && rng.next_f64() < 0.3 {
                origin[axis] = if rng.next_f64() < 0.5 {
                    b.min[axis]
                } else {
                    b.max[axis]
                };
            }
        }
        let target = if b.is_empty() {
            point_in(rng, 6.0) * scale
        } else {
            b.min
                + (b.max - b.min).component_mul(&Vector3::new(
                    rng.next_f64(),
                    rng.next_f64(),
                    rng.next_f64(),
                ))
        };
        let mut direction = target - origin;
        for axis in 0..3 {
            match rng.next_u64() % 10 {
                0 => direction[axis] = 0.0,
                1 => direction[axis] = -0.0,
                2 => direction[axis] *= 1e-12,
                _ => {}
            }
        }
        direction *= [1.0, 1e-6, 1e6][(rng.next_u64() % 3) as usize];
        let t_max = [f64::INFINITY, 0.5, 1.0, 2.0][(rng.next_u64() % 4) as usize];
        Ray::with_t_max(origin, direction, t_max)
    }

    #[test]
    fn wide_box_test_is_conservative() {
        // The f32 test of four boxes never misses a box that the f64 slab
        // test (Aabb::intersect_ray on the same f32 boxes) hits, enters it
        // no later (up to its enlargement of t), misses every unused child,
        // and rarely hits a box that the f64 test misses.
        let mut rng = SplitMix64::new(21);
        let (mut hits, mut extra, mut tests) = (0, 0, 0);
        for _ in 0..2_000 {
            let count = 1 + (rng.next_u64() % WIDTH as u64) as usize;
            let scale = [1.0, 1e-3, 1e3, 1e12][(rng.next_u64() % 4) as usize];
            let boxes: Vec<Aabb> = (0..count)
                .map(|_| {
                    let b = random_box(&mut rng, 5.0);
                    Aabb {
                        min: b.min * scale,
                        max: b.max * scale,
                    }
                })
                .collect();
            let (node, all) = node_of(&boxes);
            // The boxes as the node holds them, rounded outward to f32.
            let rounded = all.map(|b| Aabb {
                min: b.min.map(|x| f64::from(f32_down(x))),
                max: b.max.map(|x| f64::from(f32_up(x))),
            });
            for _ in 0..50 {
                let ray = box_test_ray(&mut rng, &all, scale);
                if !ray.is_valid() {
                    continue;
                }
                let Some(wide) = WideRay::new(&ray) else {
                    continue;
                };
                let (keys, mask) = node.wide_keys(&wide, wide_t_max(ray.t_max));
                assert_eq!(
                    (keys, mask),
                    node.wide_keys_portable(&wide, wide_t_max(ray.t_max)),
                    "SSE2 and portable tests along {ray:?}"
                );
                for c in 0..WIDTH {
                    tests += 1;
                    let hit = mask >> c & 1 != 0;
                    assert_eq!(hit, keys[c] != MISS_KEY, "key of child {c}");
                    if c >= count {
                        assert!(!hit, "unused child {c} hit along {ray:?}");
                        continue;
                    }
                    match rounded[c].intersect_ray(&ray) {
                        Some((t0, _)) => {
                            hits += 1;
                            assert!(hit, "box {:?} missed along {ray:?}", rounded[c]);
                            let t = f64::from(key_distance(keys[c]));
                            assert!(
                                t <= t0 * WIDE_FAR_SCALE + f64::from(WIDE_SLACK),
                                "entry {t} after {t0} into {:?} along {ray:?}",
                                rounded[c]
                            );
                        }
                        None => extra += usize::from(hit),
                    }
                }
            }
        }
        assert!(hits > 5_000, "{hits} hits of {tests}");
        assert!(extra * 200 < tests, "{extra} extra hits of {tests}");
    }

    #[test]
    fn wide_box_test_handles_origins_on_rounded_planes() {
        // A zero direction component with the origin, as rounded for the
        // test, exactly on a box's plane: 0 · ∞ = NaN in the slab test.
        // The exact ray then misses that slab (the rounded origin is beyond
        // the plane only if the origin is), so either answer is right; the
        // SSE2 and portable tests must agree, and every box that the f64
        // test hits must still be hit.
        let mut rng = SplitMix64::new(26);
        let mut nan_lanes = 0;
        for _ in 0..20_000 {
            let mut direction = unit_vector(&mut rng);
            let axis = (rng.next_u64() % 3) as usize;
            direction[axis] = if rng.next_f64() < 0.5 { 0.0 } else { -0.0 };
            let ray = Ray::new(point_in(&mut rng, 4.0), direction);
            let wide = WideRay::new(&ray).expect("in range");
            let negative = wide.negative[axis];
            let (near, far) = (wide.near_origin[axis][0], wide.far_origin[axis][0]);
            let boxes: Vec<Aabb> = (0..WIDTH)
                .map(|c| {
                    let mut b = random_box(&mut rng, 4.0);
                    // Even children: the near plane (lower for +0, upper
                    // for −0) at the origin rounded for it; odd: the far.
                    let (lower, value) = if c % 2 == 0 {
                        (!negative, near)
                    } else {
                        (negative, far)
                    };
                    let value = f64::from(value);
                    if lower {
                        b.min[axis] = value;
                        b.max[axis] = b.max[axis].max(value);
                    } else {
                        b.max[axis] = value;
                        b.min[axis] = b.min[axis].min(value);
                    }
                    b
                })
                .collect();
            let (node, all) = node_of(&boxes);
            let bound = wide_t_max(ray.t_max);
            let (keys, mask) = node.wide_keys(&wide, bound);
            assert_eq!(
                (keys, mask),
                node.wide_keys_portable(&wide, bound),
                "{ray:?}"
            );
            for (c, b) in all.iter().enumerate() {
                let value = if c % 2 == 0 { near } else { far };
                let plane = node.bounds[axis][usize::from((c % 2 == 0) == negative)][c];
                nan_lanes += usize::from(plane == value);
                if b.intersect_ray(&ray).is_some() {
                    assert_ne!(mask >> c & 1, 0, "box {b:?} missed along {ray:?}");
                }
            }
        }
        assert!(nan_lanes > 70_000, "{nan_lanes} lanes with 0 · ∞");
    }

    #[test]
    fn wide_box_test_finds_boxes_touched_at_a_point() {
        // Rays that meet a box only along an edge or at a corner, in exact
        // arithmetic, at scales from 2⁻³⁰ to 2³⁰ and far from the origin:
        // the f32 test must still report the box (the exact ray meets it).
        let mut rng = SplitMix64::new(22);
        let mut tested = 0;
        for _ in 0..20_000 {
            let scale = 2f64.powi((rng.next_u64() % 61) as i32 - 30);
            let int = |rng: &mut SplitMix64, n: u64| (rng.next_u64() % n) as f64 - (n / 2) as f64;
            // The touched corner p, and a box with p as its upper x and y
            // corner (and anything in z about p).
            let p = Point3::new(
                int(&mut rng, 2001),
                int(&mut rng, 2001),
                int(&mut rng, 2001),
            ) * scale;
            let size = Vector3::new(
                1.0 + int(&mut rng, 8).abs(),
                1.0 + int(&mut rng, 8).abs(),
                1.0 + int(&mut rng, 8).abs(),
            ) * scale;
            let b = Aabb::new(p - size, p + Vector3::new(0.0, 0.0, size.z));
            // Along (1, −1, dz) through p at t_p: x ≤ p.x for t ≤ t_p and
            // y ≤ p.y for t ≥ t_p, so it meets the box at t_p alone.
            let dz = int(&mut rng, 5);
            let d = Vector3::new(1.0, -1.0, dz) * 2f64.powi((rng.next_u64() % 21) as i32 - 10);
            let t_p = 2f64.powi((rng.next_u64() % 11) as i32 - 5);
            let origin = p - d * t_p;
            if origin + d * t_p != p || p - origin != d * t_p {
                continue; // not exact in f64
            }
            tested += 1;
            let t_max = if rng.next_f64() < 0.5 {
                f64::INFINITY
            } else {
                t_p
            };
            let ray = Ray::with_t_max(origin, d, t_max);
            let (node, _) = node_of(&[b]);
            let wide = WideRay::new(&ray).expect("in range");
            let (keys, mask) = node.wide_keys(&wide, wide_t_max(ray.t_max));
            assert_eq!(mask & 1, 1, "corner {p:?} of {b:?} missed along {ray:?}");
            assert!(f64::from(key_distance(keys[0])) <= t_p * WIDE_FAR_SCALE);
        }
        assert!(tested > 10_000, "{tested} exact rays");
    }

    #[test]
    fn wide_ray_and_sort_match_their_portable_versions() {
        let mut rng = SplitMix64::new(23);
        let component = |rng: &mut SplitMix64| match rng.next_u64() % 8 {
            0 => 0.0,
            1 => -0.0,
            2 => f64::from_bits(rng.next_u64()),
            3 => (rng.next_f64() - 0.5) * 1e-30,
            4 => (rng.next_f64() - 0.5) * 1e30,
            5 => {
                [WIDE_LIMIT, -WIDE_LIMIT, 1.0 / WIDE_LIMIT, f64::NAN][(rng.next_u64() % 4) as usize]
            }
            _ => 10.0 * (rng.next_f64() - 0.5),
        };
        let mut in_range = 0;
        for _ in 0..100_000 {
            let o = Point3::new(
                component(&mut rng),
                component(&mut rng),
                component(&mut rng),
            );
            let d = Vector3::new(
                component(&mut rng),
                component(&mut rng),
                component(&mut rng),
            );
            let ray = Ray::new(o, d);
            let (a, b) = (WideRay::new(&ray), WideRay::new_portable(&ray));
            assert_eq!(a.is_some(), b.is_some(), "{ray:?}");
            if let (Some(a), Some(b)) = (a, b) {
                in_range += 1;
                let bits = |w: &WideRay| {
                    [w.near_origin, w.far_origin, w.near_inverse, w.far_inverse]
                        .map(|q| q.map(|v| v.map(f32::to_bits)))
                };
                assert_eq!(bits(&a), bits(&b), "{ray:?}");
                assert_eq!((a.negative, a.moves), (b.negative, b.moves), "{ray:?}");
                // The rounded origins bracket the origin.
                for axis in 0..3 {
                    let (below, above) = if a.negative[axis] {
                        (a.near_origin[axis][0], a.far_origin[axis][0])
                    } else {
                        (a.far_origin[axis][0], a.near_origin[axis][0])
                    };
                    assert!(f64::from(below) <= o[axis] && o[axis] <= f64::from(above));
                }
            }
            let keys: [u32; WIDTH] = std::array::from_fn(|c| match rng.next_u64() % 3 {
                0 => MISS_KEY,
                _ => entry_key(
                    (rng.next_f64() * 10f64.powi((rng.next_u64() % 20) as i32 - 10)) as f32,
                    c,
                ),
            });
            let mut expected = keys;
            expected.sort_unstable();
            assert_eq!(sort4(keys), expected);
            assert_eq!(sort4_portable(keys), expected);
        }
        assert!(in_range > 10_000, "{in_range} rays in range");
    }

    #[test]
    fn rays_and_scenes_beyond_the_f32_range_match_brute_force() {
        // Rays with tiny direction components, and a scene beyond 2⁶⁰,
        // take the f64 box test; their hits still agree with testing
        // every shape.
        let mut rng = SplitMix64::new(24);
        let shapes = random_scene(4);
        let bvh = Bvh::new(shapes.clone());
        assert!(bvh.wide);
        let mut f64_rays = 0;
        for _ in 0..3_000 {
            let mut ray = random_ray(&mut rng);
            if rng.next_f64() < 0.5 {
                let axis = (rng.next_u64() % 3) as usize;
                ray.direction[axis] = 1e-25 * (rng.next_f64() - 0.5);
            }
            f64_rays += usize::from(WideRay::new(&ray).is_none());
            agrees_with_brute_force(&bvh, &shapes, &ray);
        }
        assert!(f64_rays > 1_000, "{f64_rays} rays take the f64 test");
        let far: Vec<Shape> = (0..50)
            .map(|_| {
                let centre = point_in(&mut rng, 5.0) * 1e19;
                Sphere::new(centre, 1e18 * (0.2 + rng.next_f64()))
                    .unwrap()
                    .into()
            })
            .collect();
        let bvh = Bvh::new(far.clone());
        assert!(!bvh.wide, "beyond 2^60");
        let mut hits = 0;
        for _ in 0..2_000 {
            // Towards a point near a random sphere's centre.
            let origin = point_in(&mut rng, 8.0) * 1e19;
            let Shape::Sphere(target) = &far[(rng.next_u64() % 50) as usize] else {
                unreachable!()
            };
            let aim = target.center() + point_in(&mut rng, 1e18).coords;
            let ray = Ray::new(origin, aim - origin);
            hits += usize::from(agrees_with_brute_force(&bvh, &far, &ray));
        }
        assert!(hits > 500, "{hits} hits");
    }

    #[test]
    fn ties_go_to_the_first_shape_in_order() {
        // Coplanar copies of one rectangle, and a cube standing on a floor:
        // rays meeting two primitives at the same t get the one that
        // comes first in shape order, as testing every shape finds,
        // whatever the order of the leaves.
        let mut rng = SplitMix64::new(25);
        let rectangle =
            Rectangle::new(&Matrix4::new_translation(&Vector3::new(0.0, 0.0, 1.0))).unwrap();
        let floor = Rectangle::new(
            &(Matrix4::new_translation(&Vector3::new(0.0, -1.0, 0.0))
                * Matrix4::from_axis_angle(&Vector3::x_axis(), -std::f64::consts::FRAC_PI_2)),
        )
        .unwrap();
        let cube = Mesh::cube(
            &(Matrix4::new_translation(&Vector3::new(0.2, -0.7, 0.1)) * Matrix4::new_scaling(0.3)),
        )
        .unwrap();
        let scenes: Vec<Vec<Shape>> = vec![
            vec![
                rectangle.clone().into(),
                rectangle.clone().into(),
                rectangle.clone().into(),
            ],
            vec![floor.clone().into(), cube.clone().into()],
            vec![cube.into(), floor.into()],
        ];
        let mut ties = [0; 3];
        for (scene, shapes) in scenes.into_iter().enumerate() {
            let bvh = Bvh::new(shapes.clone());
            for _ in 0..2_000 {
                let ray = Ray::new(
                    Point3::new(0.2, -0.7, 0.1) + point_in(&mut rng, 0.25).coords,
                    Vector3::new(rng.next_f64() - 0.5, -1.0, rng.next_f64() - 0.5)
                        * (1.0 + rng.next_f64()),
                );
                let ray = if shapes.len() == 3 {
                    Ray::new(
                        point_in(&mut rng, 0.8),
                        Vector3::new(0.1 * rng.next_f64(), 0.1, 1.0),
                    )
                } else {
                    ray
                };
                let expected = brute_force(&shapes, &ray);
                assert_eq!(bvh.intersect(&ray), expected, "closest hit of {ray:?}");
                if let Some(hit) = expected {
                    ties[scene] += usize::from(shapes.iter().enumerate().any(|(s, shape)| {
                        s != hit.shape && shape.intersect(&ray).is_some_and(|h| h.t == hit.t)
                    }));
                }
            }
        }
        assert!(
            ties[0] > 1_000 && ties[1] > 0 && ties[2] > 0,
            "{ties:?} ties"
        );
    }

    #[test]
    fn four_wide_tree_holds_every_primitive_once() {
        // Each primitive in exactly one leaf, each node's child boxes
        // holding their primitives' boxes, at least two children a node,
        // and the depth within MAX_DEPTH.
        for shapes in [random_scene(5), cornell_box()] {
            let bvh = Bvh::new(shapes.clone());
            assert!(bvh.depth() < MAX_DEPTH);
            let mut seen = vec![0; bvh.primitives().len()];
            let mut count = 0;
            fn visit(
                bvh: &Bvh,
                child: Child,
                bounds: &Aabb,
                seen: &mut [usize],
                count: &mut usize,
            ) {
                *count += 1;
                if child.count > 0 {
                    for slot in child.offset..child.offset + child.count {
                        seen[slot as usize] += 1;
                        let p = bvh.primitives()[slot as usize];
                        let b = bvh.shapes()[p.shape as usize].primitive_bounds(p.index as usize);
                        assert!(bounds.contains(&b.min) && bounds.contains(&b.max));
                    }
                    return;
                }
                let node = &bvh.nodes[child.offset as usize];
                let used = (0..WIDTH)
                    .filter(|&c| node.bounds[0][0][c] <= node.bounds[0][1][c])
                    .count();
                assert!(used >= 2, "a node of {used} children");
                for c in 0..used {
                    let b = Aabb {
                        min: Point3::from(std::array::from_fn(|a| f64::from(node.bounds[a][0][c]))),
                        max: Point3::from(std::array::from_fn(|a| f64::from(node.bounds[a][1][c]))),
                    };
                    visit(bvh, node.children[c], &b, seen, count);
                }
            }
            visit(
                &bvh,
                bvh.root,
                &Aabb {
                    min: Point3::from([f64::NEG_INFINITY; 3]),
                    max: Point3::from([f64::INFINITY; 3]),
                },
                &mut seen,
                &mut count,
            );
            assert!(seen.iter().all(|&n| n == 1));
            assert_eq!(count, bvh.node_count());
        }
    }
}
