//! Solid angles of cones, triangles, polygons and rectangles, accurate for
//! tiny angles and near the full sphere; and the closed-form irradiances of
//! point, disk, sphere and rectangle sources.
//!
//! Convention: ω = (sin θ cos φ, sin θ sin φ, cos θ), dω = sin θ dθ dφ.
//!
//! # References
//! - Van Oosterom, A. & Strackee, J. (1983). The solid angle of a plane
//!   triangle. *IEEE Transactions on Biomedical Engineering* BME-30(2),
//!   125–126. doi:10.1109/TBME.1983.325207
//! - Pharr, M., Jakob, W. & Humphreys, G. (2023). *Physically Based
//!   Rendering*, 4th ed., §4.2 and §6.5 (spherical geometry, solid angles).

use std::f64::consts::PI;

use nalgebra::Vector3;

use crate::error::{Error, Result};
use crate::radiometry::units::{
    Illuminance, Irradiance, LuminousIntensity, Radiance, RadiantIntensity, SolidAngle,
};
use crate::spectrum::io::format_f64 as g;

/// The solid angle of a cone (spherical cap) of half-angle `theta` radians
/// (0 to π): 2π(1 − cos θ), computed as 4π sin²(θ/2), which keeps its digits
/// for tiny θ (1 − cos θ loses all of them below θ ≈ 1e-8) and near π.
pub fn cone(theta: f64) -> Result<SolidAngle> {
    if !(0.0..=PI).contains(&theta) {
        return Err(Error::invalid(
            "cone half-angle",
            format!("{} rad; must be in [0, π]", g(theta)),
        ));
    }
    let s = (theta / 2.0).sin();
    Ok(SolidAngle::new(4.0 * PI * s * s))
}

/// The solid angle subtended at the origin by the triangle with vertices
/// `a`, `b`, `c` (Van Oosterom–Strackee on the unit vectors: tan(Ω/2) =
/// |â·(b̂×ĉ)| / (1 + â·b̂ + â·ĉ + b̂·ĉ), by `atan2`, so it is right for tiny
/// and for near-hemispherical triangles). Each vertex is scaled by its
/// largest component before it is normalised, so coordinates near the
/// overflow or underflow thresholds (1e308, 1e-320) give the same answer as
/// moderate ones. Errors for a vertex at the origin or a non-finite
/// coordinate.
pub fn triangle(a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>) -> Result<SolidAngle> {
    let unit = |v: Vector3<f64>| {
        let m = v.amax();
        if !(v.iter().all(|c| c.is_finite()) && m > 0.0) {
            return Err(Error::invalid(
                "triangle",
                format!(
                    "vertex ({}, {}, {}): vertices must be finite and away from the viewpoint",
                    v.x, v.y, v.z
                ),
            ));
        }
        Ok((v / m).normalize())
    };
    let (a, b, c) = (unit(a)?, unit(b)?, unit(c)?);
    let numerator = a.dot(&b.cross(&c)).abs();
    let denominator = 1.0 + a.dot(&b) + a.dot(&c) + b.dot(&c);
    let half = numerator.atan2(denominator);
    Ok(SolidAngle::new(
        2.0 * if half < 0.0 { half + PI } else { half },
    ))
}

/// The solid angle of a planar convex polygon (vertices in order), as the
/// sum of the triangles of a fan from its first vertex.
pub fn polygon(vertices: &[Vector3<f64>]) -> Result<SolidAngle> {
    if vertices.len() < 3 {
        return Err(Error::invalid("polygon", "needs at least 3 vertices"));
    }
    let mut sum = 0.0;
    for i in 1..vertices.len() - 1 {
        sum += triangle(vertices[0], vertices[i], vertices[i + 1])?.value();
    }
    Ok(SolidAngle::new(sum))
}

/// The solid angle of a `w` × `h` rectangle seen on its axis from distance
/// `d`: Ω = 4 arcsin(w h / √((w² + 4d²)(h² + 4d²))), written with atan2 so
/// it stays accurate up to the hemisphere (2π as d → 0). With w ≥ h (the
/// formula is symmetric), sin(Ω/4) = s(w) s(h) and cos(Ω/4) = c(h)
/// √(1 + (h/w)² s(w)²), where s(x) = x/√(x² + 4d²) and c(x) = 2d/√(x² +
/// 4d²) are computed from the ratio of the smaller of x and 2d to the
/// larger: every factor lies in [0, √2] and no square overflows or
/// underflows (w = 1e155 at d = 1 is 1.8546 sr, as at w = 1e5). Errors for
/// sides or a distance that are not positive and finite, and where Ω
/// itself underflows to 0.
pub fn rectangle(w: f64, h: f64, d: f64) -> Result<SolidAngle> {
    if !(w > 0.0 && h > 0.0 && d > 0.0 && w.is_finite() && h.is_finite() && d.is_finite()) {
        return Err(Error::invalid(
            "rectangle",
            format!("sides {w}, {h} and distance {d} must be positive and finite"),
        ));
    }
    let (w, h) = if w >= h { (w, h) } else { (h, w) };
    // (x/√(x² + 4d²), 2d/√(x² + 4d²)), by t = x/(2d) ≤ 1 or u = 2d/x < 1.
    let sc = |x: f64| {
        if d >= x {
            let t = (x / d) / 2.0;
            let n = (1.0 + t * t).sqrt();
            (t / n, 1.0 / n)
        } else {
            let u = (d / x) * 2.0;
            let n = (1.0 + u * u).sqrt();
            (1.0 / n, u / n)
        }
    };
    let ((sw, _), (sh, ch)) = (sc(w), sc(h));
    let k = (h / w) * sw;
    let omega = 4.0 * (sw * sh).atan2(ch * (1.0 + k * k).sqrt());
    if omega == 0.0 {
        return Err(Error::invalid(
            "rectangle",
            format!(
                "sides {}, {} at distance {}: the solid angle is below the smallest \
                 double (5e-324 sr)",
                g(w),
                g(h),
                g(d)
            ),
        ));
    }
    Ok(SolidAngle::new(omega))
}

/// `Err` naming `what` unless `v` is finite and non-negative (a radiance or
/// an intensity: negative ones have no physical meaning).
fn non_negative(what: &'static str, v: f64, unit: &str) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::invalid(
            what,
            format!("{} {unit}; must be finite and non-negative", g(v)),
        ))
    }
}

/// `Ok(v)` if the computed `v` is finite and, when the true value is
/// positive (`positive`), not rounded to 0; else an error saying that `of`
/// (the inputs, named for `what`) overflows or underflows a double.
fn finite_result<Q>(
    v: f64,
    positive: bool,
    q: impl Fn(f64) -> Q,
    what: &'static str,
    of: String,
) -> Result<Q> {
    if !v.is_finite() {
        return Err(Error::invalid(
            what,
            format!("{of}: the result overflows a double (above 1.8e308)"),
        ));
    }
    if positive && v == 0.0 {
        return Err(Error::invalid(
            what,
            format!("{of}: the result underflows a double (below 5e-324)"),
        ));
    }
    Ok(q(v))
}

/// Irradiance at distance `d` from a point source of intensity `i`, on a
/// surface tilted `theta` (0 to π radians) from the line of sight: E =
/// I cos θ / d² (0 beyond π/2, the source behind the surface), as
/// (I/d)/d so that d² does not underflow. Errors for a negative or
/// non-finite intensity, a distance that is not positive and finite, an
/// angle outside [0, π], and an irradiance that overflows.
pub fn point_source_irradiance(i: RadiantIntensity, d: f64, theta: f64) -> Result<Irradiance> {
    let intensity = non_negative("intensity", i.value(), "W/sr")?;
    if !(d > 0.0 && d.is_finite()) {
        return Err(Error::invalid(
            "distance",
            format!("{} m must be positive and finite", g(d)),
        ));
    }
    if !(0.0..=PI).contains(&theta) {
        return Err(Error::invalid(
            "incidence angle",
            format!("{} rad; must be in [0, π]", g(theta)),
        ));
    }
    let cos = theta.cos().max(0.0);
    finite_result(
        intensity * cos / d / d,
        intensity > 0.0 && cos > 0.0,
        Irradiance::new,
        "distance",
        format!("intensity {} W/sr at {} m", g(intensity), g(d)),
    )
}

/// The photometric form: illuminance (lx) at distance `d` (m) from a point
/// source of luminous intensity `i` (cd), E_v = I_v cos θ / d² (the same
/// domain as [`point_source_irradiance`]).
pub fn point_source_illuminance(i: LuminousIntensity, d: f64, theta: f64) -> Result<Illuminance> {
    let e = point_source_irradiance(RadiantIntensity::new(i.value()), d, theta)?;
    Ok(Illuminance::new(e.value()))
}

/// Irradiance on the axis of a uniform Lambertian disk of radiance `l` and
/// radius `r` at distance `d`, on a surface facing it: E = π L sin²θ with
/// sin²θ = r²/(r² + d²) (the edge's angle from the axis), computed from the
/// ratio of the smaller to the larger of r and d so that neither square
/// overflows or underflows (r = 1e155 at d = 2 is πL, r = d = 1e-300 is
/// πL/2). Errors for a negative or non-finite radiance, a radius that is
/// not positive and finite, a negative or non-finite distance, and an
/// irradiance that overflows.
pub fn disk_irradiance(l: Radiance, r: f64, d: f64) -> Result<Irradiance> {
    let radiance = non_negative("radiance", l.value(), "W/(m²·sr)")?;
    if !(r > 0.0 && d >= 0.0 && r.is_finite() && d.is_finite()) {
        return Err(Error::invalid(
            "disk",
            format!("radius {r} and distance {d} must be positive and finite"),
        ));
    }
    let sin2 = if d <= r {
        let q = d / r;
        1.0 / (1.0 + q * q)
    } else {
        let q = r / d;
        q * q / (1.0 + q * q)
    };
    finite_result(
        PI * radiance * sin2,
        radiance > 0.0,
        Irradiance::new,
        "disk",
        format!(
            "radiance {} W/(m²·sr), radius {} m at {} m",
            g(radiance),
            g(r),
            g(d)
        ),
    )
}

/// Irradiance from a uniform Lambertian sphere of radiance `l` and radius
/// `r`, its centre at distance `d` ≥ r, on a surface facing it:
/// E = π L (r/d)² (= π L sin²θ, θ the half-angle it subtends). Errors for a
/// negative or non-finite radiance, radii and distances outside 0 < r ≤ d
/// < ∞, and an irradiance that overflows.
pub fn sphere_irradiance(l: Radiance, r: f64, d: f64) -> Result<Irradiance> {
    let radiance = non_negative("radiance", l.value(), "W/(m²·sr)")?;
    if !(r > 0.0 && d >= r && d.is_finite()) {
        return Err(Error::invalid(
            "sphere",
            format!("radius {r} and centre distance {d} must have 0 < r ≤ d"),
        ));
    }
    finite_result(
        PI * radiance * (r / d) * (r / d),
        radiance > 0.0,
        Irradiance::new,
        "sphere",
        format!(
            "radiance {} W/(m²·sr), radius {} m at {} m",
            g(radiance),
            g(r),
            g(d)
        ),
    )
}

/// Radiant exitance of a Lambertian emitter of radiance `l`: M = π L (no
/// check: infinite for |L| above 5.7e307; the CLI refuses that).
pub fn lambertian_exitance(l: Radiance) -> Irradiance {
    Irradiance::new(PI * l.value())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cones_are_accurate_for_tiny_and_full_angles() {
        assert!((cone(PI / 2.0).unwrap().value() - 2.0 * PI).abs() < 1e-15);
        assert!((cone(PI).unwrap().value() - 4.0 * PI).abs() < 1e-14);
        let t = 1e-9;
        // 2π(1 − cos θ) = πθ² (1 − θ²/12 + …).
        let tiny = cone(t).unwrap().value();
        assert!((tiny / (PI * t * t) - 1.0).abs() < 1e-15, "{tiny}");
        assert!(cone(-0.1).is_err() && cone(4.0).is_err());
    }

    #[test]
    fn an_octant_triangle_is_an_eighth_of_the_sphere() {
        let x = Vector3::new(1.0, 0.0, 0.0);
        let y = Vector3::new(0.0, 1.0, 0.0);
        let z = Vector3::new(0.0, 0.0, 1.0);
        let o = triangle(x, y, z).unwrap().value();
        assert!((o - PI / 2.0).abs() < 1e-15, "{o}");
        // Two triangles of a unit square at distance 1 equal the rectangle formula.
        let (p, q, r, s) = (
            Vector3::new(-0.5, -0.5, 1.0),
            Vector3::new(0.5, -0.5, 1.0),
            Vector3::new(0.5, 0.5, 1.0),
            Vector3::new(-0.5, 0.5, 1.0),
        );
        let two = polygon(&[p, q, r, s]).unwrap().value();
        let rect = rectangle(1.0, 1.0, 1.0).unwrap().value();
        assert!((two - rect).abs() < 1e-15, "{two} {rect}");
        // A huge square close by falls short of the hemisphere by
        // 4·√(8)·d/w to first order (arcsin near 1, kept by the atan2 form:
        // the arcsin form would lose it to rounding).
        let near = rectangle(1e6, 1e6, 1e-3).unwrap().value();
        let deficit = 8.0 * 2f64.sqrt() * 1e-3 / 1e6;
        assert!((near - (2.0 * PI - deficit)).abs() < 1e-14, "{near}");
        // A tiny one far away is its area over d².
        let far = rectangle(1e-4, 2e-4, 10.0).unwrap().value();
        assert!((far / (2e-8 / 100.0) - 1.0).abs() < 1e-9, "{far}");
    }

    #[test]
    fn closed_form_irradiances() {
        let l = Radiance::new(10.0);
        assert!((lambertian_exitance(l).value() - 10.0 * PI).abs() < 1e-14);
        // A disk far away acts as a point source of intensity L·πr².
        let far = disk_irradiance(l, 0.01, 100.0).unwrap().value();
        assert!((far / (10.0 * PI * 1e-4 / 1e4) - 1.0).abs() < 1e-7);
        // Touching a sphere, or a disk at d = 0, the irradiance is πL.
        assert!((sphere_irradiance(l, 1.0, 1.0).unwrap().value() - 10.0 * PI).abs() < 1e-14);
        assert!((disk_irradiance(l, 1.0, 0.0).unwrap().value() - 10.0 * PI).abs() < 1e-14);
        let e = point_source_irradiance(RadiantIntensity::new(4.0), 2.0, 0.0).unwrap();
        assert_eq!(e.value(), 1.0);
        assert!(sphere_irradiance(l, 2.0, 1.0).is_err());
    }

    /// Hostile values for every argument of the functions here.
    const HOSTILE: [f64; 14] = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        5e-324,
        1e308,
        -1e308,
        1e-308,
        -1e-308,
        -1.0,
        1.0,
        1e155,
        1e-155,
    ];

    #[test]
    fn every_function_gives_err_or_a_finite_value_for_hostile_input() {
        let ok = |what: &str, r: Result<f64>| {
            if let Ok(v) = r {
                assert!(v.is_finite(), "{what}: Ok({v})");
            }
        };
        for &a in &HOSTILE {
            ok(&format!("cone({a})"), cone(a).map(|o| o.value()));
            for &b in &HOSTILE {
                for &c in &HOSTILE {
                    let at = format!("({a}, {b}, {c})");
                    ok(
                        &format!("rectangle{at}"),
                        rectangle(a, b, c).map(|o| o.value()),
                    );
                    ok(
                        &format!("disk_irradiance{at}"),
                        disk_irradiance(Radiance::new(a), b, c).map(|e| e.value()),
                    );
                    ok(
                        &format!("sphere_irradiance{at}"),
                        sphere_irradiance(Radiance::new(a), b, c).map(|e| e.value()),
                    );
                    ok(
                        &format!("point_source_irradiance{at}"),
                        point_source_irradiance(RadiantIntensity::new(a), b, c).map(|e| e.value()),
                    );
                    let v = Vector3::new(a, b, c);
                    ok(
                        &format!("triangle{at}"),
                        triangle(v, Vector3::new(b, c, a), Vector3::new(1.0, 0.0, 1.0))
                            .map(|o| o.value()),
                    );
                    ok(
                        &format!("polygon{at}"),
                        polygon(&[v, Vector3::new(0.0, 1.0, 1.0), Vector3::new(c, a, b)])
                            .map(|o| o.value()),
                    );
                }
            }
        }
    }

    /// Two results of one formula that differ only in rounding.
    const ROUNDING: f64 = 1e-15;

    #[test]
    fn disk_irradiance_is_scale_invariant_where_the_squares_overflow() {
        // Was NaN: r² = inf over inf.
        let big = disk_irradiance(Radiance::new(1.0), 1e155, 2.0)
            .unwrap()
            .value();
        assert!((big - PI).abs() < ROUNDING * PI, "{big}");
        // Was NaN: r² = d² = 0.
        let tiny = disk_irradiance(Radiance::new(1.0), 1e-300, 1e-300)
            .unwrap()
            .value();
        assert!((tiny - PI / 2.0).abs() < ROUNDING * PI, "{tiny}");
        assert_eq!(
            disk_irradiance(Radiance::new(1.0), 1e-300, 1e-300).unwrap(),
            disk_irradiance(Radiance::new(1.0), 1.0, 1.0).unwrap()
        );
    }

    #[test]
    fn rectangle_is_scale_invariant_where_the_squares_overflow() {
        // Was 0: atan2(1e155, inf). 4 atan(1/2) = 4 arcsin(1/√5).
        let want = 4.0 * 0.5f64.atan();
        for (w, h, d) in [
            (1e155, 1.0, 1.0),
            (1e300, 1e-300, 1e-300),
            (f64::MAX, 1e-300, 1e-300),
            (1e308, 5e-324, 5e-324),
        ] {
            let o = rectangle(w, h, d).unwrap().value();
            assert!((o - want).abs() < 4.0 * ROUNDING, "({w}, {h}, {d}): {o}");
        }
        // Scaling all three lengths leaves the angle.
        let one = rectangle(2.0, 0.5, 0.3).unwrap().value();
        for k in [1e-300, 1e300] {
            let o = rectangle(2.0 * k, 0.5 * k, 0.3 * k).unwrap().value();
            assert!((o - one).abs() < 4.0 * ROUNDING, "{k}: {o} vs {one}");
        }
        // Below the smallest double: an error, not 0.
        assert!(rectangle(5e-324, 5e-324, 1e300).is_err());
    }

    #[test]
    fn triangle_is_scale_invariant_near_overflow_and_underflow() {
        let v = |x, y, z| Vector3::new(x, y, z);
        let one = triangle(v(1.0, 0.0, 1.0), v(0.0, 1.0, 1.0), v(0.0, 0.0, 1.0))
            .unwrap()
            .value();
        for k in [1e308, 1e-320] {
            let o = triangle(v(k, 0.0, k), v(0.0, k, k), v(0.0, 0.0, k))
                .unwrap()
                .value();
            assert!((o - one).abs() < 4.0 * ROUNDING, "{k}: {o} vs {one}");
        }
    }

    #[test]
    fn point_source_refuses_negative_intensity_wrapped_angles_and_overflow() {
        let i = RadiantIntensity::new(100.0);
        // Was inf: 100 / 1e-310.
        assert!(point_source_irradiance(i, 1e-155, 0.0).is_err());
        // (I/d)/d: representable although d² is subnormal.
        let e = point_source_irradiance(RadiantIntensity::new(1e-300), 1e-160, 0.0)
            .unwrap()
            .value();
        assert!((e / 1e20 - 1.0).abs() < 4.0 * ROUNDING, "{e}");
        assert!(point_source_irradiance(RadiantIntensity::new(-1.0), 1.0, 0.0).is_err());
        // 1000° once wrapped to 280°.
        assert!(point_source_irradiance(i, 1.0, 1000f64.to_radians()).is_err());
        assert!(point_source_irradiance(i, 1.0, -0.1).is_err());
        // Behind the surface: 0, a true zero.
        assert_eq!(point_source_irradiance(i, 1.0, PI).unwrap().value(), 0.0);
        assert!(disk_irradiance(Radiance::new(-1.0), 1.0, 1.0).is_err());
        assert!(sphere_irradiance(Radiance::new(-1.0), 1.0, 1.0).is_err());
        assert!(sphere_irradiance(Radiance::new(1e308), 1.0, 1.0).is_err());
    }
}
