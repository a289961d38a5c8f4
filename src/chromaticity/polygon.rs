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
            if distance_to_segment(p, a, b) <= tolerance {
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

    /// Whether `p` is inside by the crossing number alone (half-open in y,
    /// so a vertex is counted once; no boundary band): the cheap test for
    /// a point known not to lie on an edge, such as a white point.
    pub(crate) fn inside_by_crossings(&self, p: Xy) -> bool {
        let n = self.vertices.len();
        let mut inside = false;
        for i in 0..n {
            let (a, b) = (self.vertices[i], self.vertices[(i + 1) % n]);
            if (a.y > p.y) != (b.y > p.y) {
                let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if p.x < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Whether the polygon is convex (every turn the same way, collinear
    /// vertices allowed).
    pub fn is_convex(&self) -> bool {
        let n = self.vertices.len();
        let mut sign = 0.0f64;
        for i in 0..n {
            let c = cross(
                self.vertices[i],
                self.vertices[(i + 1) % n],
                self.vertices[(i + 2) % n],
            );
            if c != 0.0 {
                if sign != 0.0 && c.signum() != sign {
                    return false;
                }
                sign = c.signum();
            }
        }
        true
    }

    /// The part of `self` inside the convex polygon `clip`
    /// (Sutherland–Hodgman); `None` when nothing is left or `clip` is not
    /// convex. `self` may be any simple polygon whose intersection with
    /// `clip` is one piece (true when both are convex).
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
    /// convex (the other is clipped to it; the other may be any simple
    /// polygon, such as the spectral locus, whose part inside the convex one
    /// is a single piece, as for a gamut triangle and the locus). `None`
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
