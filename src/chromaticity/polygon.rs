//! Polygons in a chromaticity plane: area, containment, convex clipping.

use crate::xyz::Xy;

/// A simple polygon in the xy (or u′v′) plane, vertices in order (either
/// orientation), not repeated at the end.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Polygon {
    vertices: Vec<Xy>,
}

/// Where a point is relative to a polygon.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Containment {
    /// Strictly inside.
    Inside,
    /// On an edge or a vertex (to rounding: within [`ON_EDGE`] of it,
    /// relative to the polygon's size).
    OnBoundary,
    /// Strictly outside.
    Outside,
}

/// A point closer to an edge than this fraction of the polygon's diameter
/// counts as on it: a few ulps of coordinates of order 1, so that a vertex or
/// a point computed on an edge (a clipped colour, an intersection) is not
/// classified by rounding.
pub const ON_EDGE: f64 = 1e-12;

fn cross(o: Xy, a: Xy, b: Xy) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

impl Polygon {
    /// A polygon from its vertices; `None` with fewer than three or a
    /// non-finite coordinate.
    pub fn new(vertices: Vec<Xy>) -> Option<Polygon> {
        if vertices.len() < 3
            || vertices
                .iter()
                .any(|p| !(p.x.is_finite() && p.y.is_finite()))
        {
            return None;
        }
        Some(Polygon { vertices })
    }

    /// The vertices.
    pub fn vertices(&self) -> &[Xy] {
        &self.vertices
    }

    /// Signed area by the shoelace formula: positive counter-clockwise.
    pub fn signed_area(&self) -> f64 {
        let n = self.vertices.len();
        let mut sum = 0.0;
        for i in 0..n {
            let (a, b) = (self.vertices[i], self.vertices[(i + 1) % n]);
            sum += a.x * b.y - b.x * a.y;
        }
        sum / 2.0
    }

    /// The area (absolute).
    pub fn area(&self) -> f64 {
        self.signed_area().abs()
    }

    fn diameter(&self) -> f64 {
        let (mut lo, mut hi) = (self.vertices[0], self.vertices[0]);
        for p in &self.vertices {
            lo = Xy::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Xy::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        (hi.x - lo.x).hypot(hi.y - lo.y)
    }

    /// Whether `p` is inside, on the boundary or outside (crossing number,
    /// with points within [`ON_EDGE`] of an edge on the boundary). A NaN
    /// coordinate is outside.
    pub fn contains(&self, p: Xy) -> Containment {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Containment::Outside;
        }
        let tolerance = ON_EDGE * self.diameter();
        let n = self.vertices.len();
        let mut inside = false;
        for i in 0..n {
            let (a, b) = (self.vertices[i], self.vertices[(i + 1) % n]);
            // The exact distance only for edges whose box, grown by the
            // tolerance, holds the point.
            let near = p.x >= a.x.min(b.x) - tolerance
                && p.x <= a.x.max(b.x) + tolerance
                && p.y >= a.y.min(b.y) - tolerance
                && p.y <= a.y.max(b.y) + tolerance;
            if near && distance_to_segment(p, a, b) <= tolerance {
                return Containment::OnBoundary;
            }
            if (a.y > p.y) != (b.y > p.y) {
                let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if p.x < x {
                    inside = !inside;
                }
            }
        }
        if inside {
            Containment::Inside
        } else {
            Containment::Outside
        }
    }

    /// Whether the polygon is convex: every turn the same way (collinear
    /// vertices allowed) and one turn in all, so a self-intersecting star,
    /// whose turns all go the same way but twice round, is not.
    pub fn is_convex(&self) -> bool {
        let n = self.vertices.len();
        let mut sign = 0.0f64;
        let mut turning = 0.0f64;
        for i in 0..n {
            let (a, b, c) = (
                self.vertices[i],
                self.vertices[(i + 1) % n],
                self.vertices[(i + 2) % n],
            );
            let x = cross(a, b, c);
            if x != 0.0 {
                if sign != 0.0 && x.signum() != sign {
                    return false;
                }
                sign = x.signum();
            }
            let (u, v) = (Xy::new(b.x - a.x, b.y - a.y), Xy::new(c.x - b.x, c.y - b.y));
            turning += (u.x * v.y - u.y * v.x).atan2(u.x * v.x + u.y * v.y);
        }
        (turning.abs() - std::f64::consts::TAU).abs() < 1e-6
    }

    /// The part of `self` inside the convex polygon `clip`
    /// (Sutherland–Hodgman); `None` when nothing is left or `clip` is not
    /// convex. `self` may be any simple polygon; where its part inside
    /// `clip` is in several pieces they come back joined along `clip`'s
    /// edges (degenerate edges, no extra area).
    pub fn clip_to_convex(&self, clip: &Polygon) -> Option<Polygon> {
        if !clip.is_convex() {
            return None;
        }
        let orientation = clip.signed_area().signum();
        let mut output = self.vertices.clone();
        let m = clip.vertices.len();
        for i in 0..m {
            let (a, b) = (clip.vertices[i], clip.vertices[(i + 1) % m]);
            let inside = |p: Xy| cross(a, b, p) * orientation >= 0.0;
            let input = std::mem::take(&mut output);
            let k = input.len();
            for j in 0..k {
                let (p, q) = (input[j], input[(j + 1) % k]);
                let (pin, qin) = (inside(p), inside(q));
                if pin {
                    output.push(p);
                }
                if pin != qin {
                    // The crossing of pq with the line ab.
                    let (cp, cq) = (cross(a, b, p), cross(a, b, q));
                    let t = cp / (cp - cq);
                    output.push(Xy::new(p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)));
                }
            }
            if output.is_empty() {
                return None;
            }
        }
        Polygon::new(output)
    }

    /// The area common to `self` and `other`, when at least one of them is
    /// convex (the other, any simple polygon such as the spectral locus, is
    /// clipped to it; where the clipped part falls into pieces the
    /// Sutherland–Hodgman polygon joins them by edges along the clip
    /// boundary, which enclose no area, so the area stays right). `None`
    /// when neither is convex.
    pub fn intersection_area(&self, other: &Polygon) -> Option<f64> {
        if other.is_convex() {
            Some(self.clip_to_convex(other).map_or(0.0, |p| p.area()))
        } else if self.is_convex() {
            Some(other.clip_to_convex(self).map_or(0.0, |p| p.area()))
        } else {
            None
        }
    }

    /// How much of `self`'s area `other` covers (0 to 1), e.g. of Rec.2020
    /// by Display P3, or of a gamut by the visible locus. `None` if neither
    /// is convex or `self` has no area.
    pub fn coverage_by(&self, other: &Polygon) -> Option<f64> {
        let own = self.area();
        if own == 0.0 {
            return None;
        }
        Some(self.intersection_area(other)? / own)
    }
}

/// The first crossing of the ray from `from` in direction `d` with the
/// closed polyline `vertices` (smallest positive ray parameter): the segment
/// index `k` (vertices k → k+1), the position `u` in [0, 1] along it, and
/// the point. The crossing is found from the side of the ray's line each
/// vertex is on, s = (p − from) × d, so a segment crosses where its two
/// ends' sides differ in sign (or one is 0), at u = s_a / (s_a − s_b); a ray
/// through a vertex meets it from both neighbouring segments with the same
/// value, and is never missed by the rounding of two different formulas.
pub(crate) fn first_crossing(vertices: &[Xy], from: Xy, d: Xy) -> Option<(usize, f64, Xy)> {
    let n = vertices.len();
    let side = |p: Xy| (p.x - from.x) * d.y - (p.y - from.y) * d.x;
    let d2 = d.x * d.x + d.y * d.y;
    let first = side(vertices[0]);
    let mut here = first;
    let mut crossings: Vec<(f64, usize, f64, Xy)> = Vec::new();
    for k in 0..n {
        let there = if k + 1 < n {
            side(vertices[k + 1])
        } else {
            first
        };
        let (sa, sb) = (here, there);
        here = there;
        if (sa > 0.0 && sb > 0.0) || (sa < 0.0 && sb < 0.0) || (sa == 0.0 && sb == 0.0) {
            continue;
        }
        let u = sa / (sa - sb);
        let (a, b) = (vertices[k], vertices[(k + 1) % n]);
        let point = Xy::new(a.x + u * (b.x - a.x), a.y + u * (b.y - a.y));
        let t = ((point.x - from.x) * d.x + (point.y - from.y) * d.y) / d2;
        if t > 0.0 {
            crossings.push((t, k, u, point));
        }
    }
    let t_min = crossings.iter().map(|c| c.0).fold(f64::INFINITY, f64::min);
    // Crossings within rounding of the nearest are the same crossing (a ray
    // through a vertex, or through the CIE 1931 locus's fold past 700 nm,
    // where samples lie within 1e-7 of each other): take the first segment
    // in order, except that the closing segment (for the spectral locus,
    // the line of purples) wins, so the locus's ends belong to the line of
    // purples, as colour-science's dominant_wavelength treats them.
    let near: Vec<_> = crossings
        .iter()
        .filter(|c| c.0 <= t_min * (1.0 + TIE))
        .collect();
    near.iter()
        .find(|c| c.1 == n - 1)
        .or_else(|| near.first())
        .map(|&&(_, k, u, p)| (k, u, p))
}

/// Relative difference of ray parameters below which two crossings are one.
const TIE: f64 = 1e-12;

/// Distance from `p` to the segment `ab`.
pub(crate) fn distance_to_segment(p: Xy, a: Xy, b: Xy) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((p.x - a.x) * dx + (p.y - a.y) * dy) / len2).clamp(0.0, 1.0)
    };
    (p.x - (a.x + t * dx)).hypot(p.y - (a.y + t * dy))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Polygon {
        Polygon::new(vec![
            Xy::new(0.0, 0.0),
            Xy::new(1.0, 0.0),
            Xy::new(1.0, 1.0),
            Xy::new(0.0, 1.0),
        ])
        .unwrap()
    }

    #[test]
    fn area_and_containment_of_a_square() {
        let s = square();
        assert_eq!(s.area(), 1.0);
        assert_eq!(s.contains(Xy::new(0.5, 0.5)), Containment::Inside);
        assert_eq!(s.contains(Xy::new(1.0, 0.5)), Containment::OnBoundary);
        assert_eq!(s.contains(Xy::new(0.0, 0.0)), Containment::OnBoundary);
        assert_eq!(s.contains(Xy::new(1.5, 0.5)), Containment::Outside);
        assert_eq!(s.contains(Xy::new(f64::NAN, 0.5)), Containment::Outside);
    }

    #[test]
    fn clipping_two_squares_gives_their_overlap() {
        let moved = Polygon::new(
            square()
                .vertices()
                .iter()
                .map(|p| Xy::new(p.x + 0.5, p.y + 0.25))
                .collect(),
        )
        .unwrap();
        let overlap = square().clip_to_convex(&moved).unwrap();
        assert!((overlap.area() - 0.5 * 0.75).abs() < 1e-15);
        assert!((square().coverage_by(&moved).unwrap() - 0.375).abs() < 1e-15);
        let far = Polygon::new(
            square()
                .vertices()
                .iter()
                .map(|p| Xy::new(p.x + 5.0, p.y))
                .collect(),
        )
        .unwrap();
        assert_eq!(square().coverage_by(&far), Some(0.0));
    }

    #[test]
    fn a_star_is_not_convex() {
        let star = Polygon::new(
            (0..5)
                .map(|i| {
                    let a = std::f64::consts::TAU * (2 * i) as f64 / 5.0;
                    Xy::new(a.cos(), a.sin())
                })
                .collect(),
        )
        .unwrap();
        assert!(!star.is_convex());
        assert!(square().is_convex());
    }

    #[test]
    fn a_convex_gamut_is_covered_by_a_non_convex_polygon() {
        // An L shape (area 3) against the square [0, 2]²'s lower-left unit.
        let l = Polygon::new(vec![
            Xy::new(0.0, 0.0),
            Xy::new(2.0, 0.0),
            Xy::new(2.0, 1.0),
            Xy::new(1.0, 1.0),
            Xy::new(1.0, 2.0),
            Xy::new(0.0, 2.0),
        ])
        .unwrap();
        assert!(!l.is_convex());
        let s = Polygon::new(vec![
            Xy::new(0.5, 0.5),
            Xy::new(1.5, 0.5),
            Xy::new(1.5, 1.5),
            Xy::new(0.5, 1.5),
        ])
        .unwrap();
        // The square loses its upper-right quarter to the L's notch.
        assert!((s.coverage_by(&l).unwrap() - 0.75).abs() < 1e-15);
        assert!((l.intersection_area(&s).unwrap() - 0.75).abs() < 1e-15);
        assert_eq!(l.coverage_by(&l), None);
    }
}
