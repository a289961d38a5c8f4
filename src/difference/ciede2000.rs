//! CIEDE2000 colour difference.
//!
//! Implemented as Sharma, Wu & Dalal (2005) spell it out, with parametric
//! factors k_L, k_C, k_H (1 for reference conditions).
//!
//! # Hues exactly 180° apart (Sharma's pair 14)
//! The formula branches on |h′₁ − h′₂| ≤ 180° for the hue difference Δh′ and
//! the mean hue h̄′, and at exactly 180° the two branches give different
//! answers (the mean hue jumps by 180°). When (a′₂, b₂) is a negative
//! multiple of (a′₁, b₁), the hues are 180° apart exactly, but the two
//! angles from `atan2` carry their own rounding: for Sharma's pair 14,
//! (50, −0.001, 2.49) and (50, 0.001, −2.49), hues computed as
//! `degrees(atan2(b, a′)) % 360` with Python's `math` give h′₂ − h′₁ =
//! 180.00000000000006°, which takes the other branch and ΔE₀₀ = 4.7461
//! instead of the published 4.8045 (adding 360° to the negative angle, as
//! below, happens to give exactly 180° for this pair, and not for others);
//! numpy's vectorised `arctan2` gives exactly 180° on some platforms and not
//! others, which is why colour-science leaves pair 14 out of its tests. Here exact antipodality is decided without angles — the
//! cross product a′₁b₂ − a′₂b₁ is exactly 0 and the dot product negative —
//! and then |h′₁ − h′₂| is taken as exactly 180°, as the paper's equations
//! say: Δh′ = ±180° (the sign of h′₂ − h′₁) and h̄′ the plain mean. All 34
//! of Sharma's pairs, 14 included, reproduce the published values to 4
//! decimals on every platform (tests/golden.rs).
//!
//! # References
//! - CIE 142-2001 *Improvement to industrial colour-difference evaluation*.
//! - Sharma, G., Wu, W. & Dalal, E. N. (2005). The CIEDE2000 color-difference
//!   formula: implementation notes, supplementary test data, and
//!   mathematical observations. *Color Research & Application* 30(1), 21–30.
//!   doi:10.1002/col.20070

use crate::difference::lanes::{F4, Real};
use crate::models::lab::Lab;

/// The parametric factors k_L, k_C, k_H.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weights {
    /// Lightness factor (2 for textiles, 1 otherwise).
    pub k_l: f64,
    /// Chroma factor.
    pub k_c: f64,
    /// Hue factor.
    pub k_h: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Weights {
            k_l: 1.0,
            k_c: 1.0,
            k_h: 1.0,
        }
    }
}

/// ΔE₀₀ between two CIELAB colours with reference factors (k = 1).
pub fn delta_e_2000(lab1: Lab, lab2: Lab) -> f64 {
    delta_e_2000_weighted(lab1, lab2, Weights::default())
}

/// ΔE₀₀ with the parametric factors `k`.
///
/// The paper's formula, computed with one `atan2`, one `sin` and one `exp`
/// instead of two `atan2`s, seven `cos`/`sin`s and an `exp`: the hue
/// difference comes from the cross and dot products of the two (a′, b)
/// vectors, the mean hue h̄′ is the direction of the sum of their unit
/// vectors (the bisector of the shorter arc, which is what the paper's
/// three-way rule selects), and T's four cosines follow from cos h̄′ and
/// sin h̄′ by the multiple-angle formulas. The test module keeps the paper's
/// form with angles and checks the two agree to 2e-12 relative, on random
/// pairs and on nearly opposite hues down to 1e-11 rad from 180° (closer
/// than that, which of its branches the paper's form takes is decided by
/// the rounding of its two `atan2`s).
pub fn delta_e_2000_weighted(lab1: Lab, lab2: Lab, k: Weights) -> f64 {
    formula([lab1.l, lab1.a, lab1.b], [lab2.l, lab2.a, lab2.b], k)
}

/// ΔE₀₀ of each pair `(reference[i], sample[i])` into `out[i]`, four pairs
/// per step (the same arithmetic as [`delta_e_2000_weighted`], lane by
/// lane, so the same numbers). Lengths must match (checked by the caller,
/// [`crate::difference::delta_e_many`]).
pub(crate) fn delta_e_2000_slice(reference: &[Lab], sample: &[Lab], k: Weights, out: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has just been found to support AVX2 and FMA.
        unsafe { slice_avx2(reference, sample, k, out) };
        return;
    }
    slice_body(reference, sample, k, out);
}

/// [`slice_body`] compiled for AVX2 and FMA. No operation is contracted
/// into an FMA that the portable build does not also fuse (`mul_add` is
/// correctly rounded either way), so both builds give the same numbers.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn slice_avx2(reference: &[Lab], sample: &[Lab], k: Weights, out: &mut [f64]) {
    slice_body(reference, sample, k, out)
}

#[inline(always)]
fn slice_body(reference: &[Lab], sample: &[Lab], k: Weights, out: &mut [f64]) {
    let mut r4 = reference.chunks_exact(4);
    let mut s4 = sample.chunks_exact(4);
    let mut o4 = out.chunks_exact_mut(4);
    for ((r, s), o) in (&mut r4).zip(&mut s4).zip(&mut o4) {
        let lane = |labs: &[Lab], f: fn(&Lab) -> f64| F4(std::array::from_fn(|i| f(&labs[i])));
        let d = formula(
            [lane(r, |c| c.l), lane(r, |c| c.a), lane(r, |c| c.b)],
            [lane(s, |c| c.l), lane(s, |c| c.a), lane(s, |c| c.b)],
            k,
        );
        o.copy_from_slice(&d.0);
    }
    for ((r, s), o) in r4
        .remainder()
        .iter()
        .zip(s4.remainder())
        .zip(o4.into_remainder())
    {
        *o = delta_e_2000_weighted(*r, *s, k);
    }
}

/// The formula over any lane type.
#[inline(always)]
fn formula<T: Real>(lab1: [T; 3], lab2: [T; 3], k: Weights) -> T {
    let n = T::splat;
    let zero = n(0.0);
    let [l1, a1_in, b1] = lab1;
    let [l2, a2_in, b2] = lab2;
    let pow25_7 = n(6103515625.0); // 25⁷
    let c1 = (a1_in * a1_in + b1 * b1).sqrt();
    let c2 = (a2_in * a2_in + b2 * b2).sqrt();
    let c_bar7 = ((c1 + c2) / n(2.0)).powi7();
    let g = n(0.5) * (n(1.0) - (c_bar7 / (c_bar7 + pow25_7)).sqrt());
    let a1 = (n(1.0) + g) * a1_in;
    let a2 = (n(1.0) + g) * a2_in;
    let c1p = (a1 * a1 + b1 * b1).sqrt();
    let c2p = (a2 * a2 + b2 * b2).sqrt();
    let c12 = c1p * c2p;
    let grey = c12.eq(zero);

    // Hue difference: cross = C′₁C′₂ sin Δh′, dot = C′₁C′₂ cos Δh′; the
    // cross product without cancellation (Kahan's 2 × 2 determinant).
    let w = a2 * b1;
    let cross = a1.mul_add(b2, -w) + (-a2).mul_add(b1, w);
    let dot = a1 * a2 + b1 * b2;
    let antipodal = T::and(cross.eq(zero), dot.lt(zero));
    // The upper-half-plane vector has the smaller hue in [0°, 360°).
    let upper1 = T::or(b1.gt(zero), T::and(b1.eq(zero), a1.gt(zero)));
    // ΔH′ = 2√(C′₁C′₂) sin(Δh′/2) = sign(Δh′) √(2 C′₁C′₂ (1 − cos Δh′)),
    // with 1 − cos Δh′ = sin²Δh′ / (1 + cos Δh′) where that is stable.
    let magnitude = T::select(
        dot.ge(zero),
        cross.abs() * (n(2.0) / (c12 + dot)).sqrt(),
        (n(2.0) * (c12 - dot)).sqrt(),
    );
    // Exactly 180° apart: Δh′ = h′₂ − h′₁ = ±180°, positive when colour 1
    // has the smaller hue.
    let positive = T::select(
        antipodal,
        bool_lane::<T>(upper1),
        bool_lane::<T>(cross.gt(zero)),
    );
    let dh = T::select(
        grey,
        zero,
        T::select(positive.gt(zero), magnitude, -magnitude),
    );

    // Mean hue as a unit vector (cos h̄′, sin h̄′).
    // Not both grey: the paper's h̄′ = h′₁ + h′₂ is the hue of the other.
    let one_grey = T::not(c1p.eq(zero));
    let (ga, gb, gc) = (
        T::select(one_grey, a1, a2),
        T::select(one_grey, b1, b2),
        T::select(one_grey, c1p, c2p),
    );
    let both_grey = gc.eq(zero);
    let (grey_c, grey_s) = (
        T::select(both_grey, n(1.0), ga / gc),
        T::select(both_grey, zero, gb / gc),
    );
    // |h′₁ − h′₂| = 180° takes the plain mean: 90° past the smaller hue.
    let (ua, ub, uc) = (
        T::select(upper1, a1, a2),
        T::select(upper1, b1, b2),
        T::select(upper1, c1p, c2p),
    );
    let (anti_c, anti_s) = (-ub / uc, ua / uc);
    // Otherwise the bisector of the shorter arc: the sum of the unit vectors
    // where they are less than 90° apart, and beyond that (where the sum
    // cancels) their difference turned a quarter towards the arc: −90° when
    // colour 2 lies counter-clockwise of colour 1 (cross > 0), +90° if not.
    let (u1a, u1b, u2a, u2b) = (a1 / c1p, b1 / c1p, a2 / c2p, b2 / c2p);
    let (sa, sb) = (u1a + u2a, u1b + u2b);
    let (da, db) = (u2a - u1a, u2b - u1b);
    let ccw = cross.gt(zero);
    let near = dot.ge(zero);
    let (ba, bb) = (
        T::select(near, sa, T::select(ccw, db, -db)),
        T::select(near, sb, T::select(ccw, -da, da)),
    );
    let norm = (ba * ba + bb * bb).sqrt();
    let hc = T::select(grey, grey_c, T::select(antipodal, anti_c, ba / norm));
    let hs = T::select(grey, grey_s, T::select(antipodal, anti_s, bb / norm));

    let (c2h, s2h) = (hc * hc - hs * hs, n(2.0) * hs * hc);
    let (c3h, s3h) = (
        hc * (n(4.0) * hc * hc - n(3.0)),
        hs * (n(3.0) - n(4.0) * hs * hs),
    );
    let (c4h, s4h) = (n(2.0) * c2h * c2h - n(1.0), n(2.0) * s2h * c2h);
    let t = n(1.0) - n(0.17) * (hc * n(COS_30) + hs * n(SIN_30))
        + n(0.24) * c2h
        + n(0.32) * (c3h * n(COS_6) - s3h * n(SIN_6))
        - n(0.20) * (c4h * n(COS_63) + s4h * n(SIN_63));
    let h_bar = hs.atan2(hc) * n(180.0 / std::f64::consts::PI);
    let h_bar = T::select(h_bar.lt(zero), h_bar + n(360.0), h_bar);
    let q = (h_bar - n(275.0)) / n(25.0);
    let d_theta = n(30.0) * (-(q * q)).exp();

    let dl = l2 - l1;
    let dc = c2p - c1p;
    let l_bar = (l1 + l2) / n(2.0);
    let c_bar_p = (c1p + c2p) / n(2.0);
    let c_bar_p7 = c_bar_p.powi7();
    let r_c = n(2.0) * (c_bar_p7 / (c_bar_p7 + pow25_7)).sqrt();
    let l50 = (l_bar - n(50.0)) * (l_bar - n(50.0));
    let s_l = n(1.0) + n(0.015) * l50 / (n(20.0) + l50).sqrt();
    let s_c = n(1.0) + n(0.045) * c_bar_p;
    let s_h = n(1.0) + n(0.015) * c_bar_p * t;
    let r_t = -(n(2.0) * d_theta * n(std::f64::consts::PI / 180.0)).sin() * r_c;
    let (l, c, h) = (
        dl / (n(k.k_l) * s_l),
        dc / (n(k.k_c) * s_c),
        dh / (n(k.k_h) * s_h),
    );
    (l * l + c * c + h * h + r_t * c * h).sqrt()
}

/// 1 where `m`, else 0, per lane.
#[inline(always)]
fn bool_lane<T: Real>(m: T::Mask) -> T {
    T::select(m, T::splat(1.0), T::splat(0.0))
}

/// cos 30°, sin 30°, cos 6°, sin 6°, cos 63°, sin 63° (T's phase shifts),
/// each the correctly rounded binary64 value (checked in the tests).
const COS_30: f64 = 0.8660254037844387;
const SIN_30: f64 = 0.5;
const COS_6: f64 = 0.9945218953682733;
const SIN_6: f64 = 0.10452846326765347;
const COS_63: f64 = 0.4539904997395468;
const SIN_63: f64 = 0.8910065241883679;

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's form, with hue angles (the implementation before the
    /// trigonometry was reduced), as the reference for the fast form.
    fn paper_form(lab1: Lab, lab2: Lab, k: Weights) -> f64 {
        let pow25_7 = 25f64.powi(7);
        let c1 = lab1.a.hypot(lab1.b);
        let c2 = lab2.a.hypot(lab2.b);
        let c_bar7 = ((c1 + c2) / 2.0).powi(7);
        let g = 0.5 * (1.0 - (c_bar7 / (c_bar7 + pow25_7)).sqrt());
        let a1 = (1.0 + g) * lab1.a;
        let a2 = (1.0 + g) * lab2.a;
        let c1p = a1.hypot(lab1.b);
        let c2p = a2.hypot(lab2.b);
        let hue = |b: f64, a: f64| {
            if a == 0.0 && b == 0.0 {
                0.0
            } else {
                let h = b.atan2(a).to_degrees();
                if h < 0.0 { h + 360.0 } else { h }
            }
        };
        let h1p = hue(lab1.b, a1);
        let h2p = hue(lab2.b, a2);

        // Exactly opposite hues, found without the rounding of atan2.
        let antipodal = a1 * lab2.b - a2 * lab1.b == 0.0 && a1 * a2 + lab1.b * lab2.b < 0.0;
        let raw = h2p - h1p;
        let apart = if antipodal { 180.0 } else { raw.abs() };

        let dl = lab2.l - lab1.l;
        let dc = c2p - c1p;
        let dh_angle = if c1p * c2p == 0.0 {
            0.0
        } else if apart <= 180.0 {
            if antipodal { 180f64.copysign(raw) } else { raw }
        } else if raw > 180.0 {
            raw - 360.0
        } else {
            raw + 360.0
        };
        let dh = 2.0 * (c1p * c2p).sqrt() * (dh_angle.to_radians() / 2.0).sin();

        let l_bar = (lab1.l + lab2.l) / 2.0;
        let c_bar_p = (c1p + c2p) / 2.0;
        let h_bar = if c1p * c2p == 0.0 {
            h1p + h2p
        } else if apart <= 180.0 {
            (h1p + h2p) / 2.0
        } else if h1p + h2p < 360.0 {
            (h1p + h2p + 360.0) / 2.0
        } else {
            (h1p + h2p - 360.0) / 2.0
        };
        let t = 1.0 - 0.17 * (h_bar - 30.0).to_radians().cos()
            + 0.24 * (2.0 * h_bar).to_radians().cos()
            + 0.32 * (3.0 * h_bar + 6.0).to_radians().cos()
            - 0.20 * (4.0 * h_bar - 63.0).to_radians().cos();
        let d_theta = 30.0 * (-((h_bar - 275.0) / 25.0).powi(2)).exp();
        let c_bar_p7 = c_bar_p.powi(7);
        let r_c = 2.0 * (c_bar_p7 / (c_bar_p7 + pow25_7)).sqrt();
        let l50 = (l_bar - 50.0).powi(2);
        let s_l = 1.0 + 0.015 * l50 / (20.0 + l50).sqrt();
        let s_c = 1.0 + 0.045 * c_bar_p;
        let s_h = 1.0 + 0.015 * c_bar_p * t;
        let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
        let (l, c, h) = (dl / (k.k_l * s_l), dc / (k.k_c * s_c), dh / (k.k_h * s_h));
        (l * l + c * c + h * h + r_t * c * h).sqrt()
    }

    #[test]
    fn four_lane_slices_give_the_scalar_numbers() {
        let labs: Vec<Lab> = (0..103)
            .map(|i| {
                let t = i as f64;
                Lab::new(
                    (t * 7.3) % 100.0,
                    (t * 13.7) % 90.0 - 45.0,
                    (t * 5.1) % 70.0 - 35.0,
                )
            })
            .collect();
        let mut others = labs.clone();
        others.rotate_left(5);
        // Greys and an exactly opposite pair among them.
        others[3] = Lab::new(50.0, 0.0, 0.0);
        let (p, q) = (Lab::new(50.0, -0.001, 2.49), Lab::new(50.0, 0.001, -2.49));
        let mut reference = labs.clone();
        reference[6] = p;
        others[6] = q;
        let k = Weights {
            k_l: 2.0,
            k_c: 1.0,
            k_h: 1.0,
        };
        let mut out = vec![0.0; labs.len()];
        delta_e_2000_slice(&reference, &others, k, &mut out);
        for i in 0..labs.len() {
            assert_eq!(
                out[i],
                delta_e_2000_weighted(reference[i], others[i], k),
                "pair {i}"
            );
        }
    }

    #[test]
    fn phase_constants_are_the_rounded_trigonometric_values() {
        for (value, degrees, sine) in [
            (COS_30, 30.0f64, false),
            (SIN_30, 30.0, true),
            (COS_6, 6.0, false),
            (SIN_6, 6.0, true),
            (COS_63, 63.0, false),
            (SIN_63, 63.0, true),
        ] {
            let r = degrees.to_radians();
            let exact = if sine { r.sin() } else { r.cos() };
            assert!(
                (value - exact).abs() <= f64::EPSILON * exact,
                "{degrees} {sine}"
            );
        }
    }

    #[test]
    fn fast_form_matches_the_papers_form() {
        let mut state = 0x853c_49e6_748f_ea9bu64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = 0f64;
        for i in 0..200_000 {
            let spread = if i % 2 == 0 { 120.0 } else { 4.0 };
            let p = Lab::new(
                100.0 * next(),
                spread * (next() - 0.5),
                spread * (next() - 0.5),
            );
            let q = if i % 3 == 0 {
                Lab::new(
                    p.l + next() - 0.5,
                    p.a + 2.0 * (next() - 0.5),
                    p.b + 2.0 * (next() - 0.5),
                )
            } else {
                Lab::new(
                    100.0 * next(),
                    spread * (next() - 0.5),
                    spread * (next() - 0.5),
                )
            };
            for k in [
                Weights::default(),
                Weights {
                    k_l: 2.0,
                    k_c: 1.0,
                    k_h: 1.0,
                },
            ] {
                let (fast, paper) = (delta_e_2000_weighted(p, q, k), paper_form(p, q, k));
                worst = worst.max((fast - paper).abs() / paper.max(1e-300));
            }
        }
        // Nearly opposite hues, 1e-11 to 1e-3 rad from 180° (closer, the
        // paper's form itself takes its branch by atan2's rounding), where a
        // bisector from the sum of the unit vectors would cancel.
        for i in 0..20_000 {
            let theta = std::f64::consts::TAU * next();
            let offset = 10f64.powf(-11.0 + 8.0 * next()) * if i % 2 == 0 { 1.0 } else { -1.0 };
            let (c1, c2) = (0.5 + 60.0 * next(), 0.5 + 60.0 * next());
            let phi = theta + std::f64::consts::PI + offset;
            let p = Lab::new(100.0 * next(), c1 * theta.cos(), c1 * theta.sin());
            let q = Lab::new(100.0 * next(), c2 * phi.cos(), c2 * phi.sin());
            let (fast, paper) = (delta_e_2000(p, q), paper_form(p, q, Weights::default()));
            assert!(fast.is_finite(), "{p:?} {q:?}");
            worst = worst.max((fast - paper).abs() / paper);
        }
        // Same formula, other algebra. The paper's form carries atan2's
        // rounding of each hue, about 1e-14 degrees, which is 1e-12 of a hue
        // difference of 0.01°: the pairs here reach 5.7e-13.
        assert!(worst < 2e-12, "worst relative difference {worst:e}");
    }

    /// Exactly opposite hues must take the paper's "|h′₁ − h′₂| ≤ 180°"
    /// branch: ΔE equals its limit from pairs just under 180° apart, all
    /// around the hue circle. Decided by the rounding of atan2 instead, some
    /// angles take the other branch and miss by up to 0.5 at this chroma.
    #[test]
    fn exactly_opposite_hues_take_the_under_180_branch() {
        let delta = 1e-4f64.to_radians();
        for i in 0..7200 {
            let theta = (i as f64 / 20.0 + 0.01).to_radians();
            let (a, b) = (2.49 * theta.cos(), 2.49 * theta.sin());
            let p = Lab::new(50.0, a, b);
            let exact = delta_e_2000(p, Lab::new(50.0, -a, -b));
            // Rotate the opposite colour towards p's hue by `delta`: towards
            // the smaller angle difference in [0°, 360°).
            let h1 = b.atan2(a).rem_euclid(std::f64::consts::TAU);
            let h2 = (-b).atan2(-a).rem_euclid(std::f64::consts::TAU);
            let turn = if h2 > h1 { -delta } else { delta };
            let phi = theta + std::f64::consts::PI + turn;
            let near = delta_e_2000(p, Lab::new(50.0, 2.49 * phi.cos(), 2.49 * phi.sin()));
            assert!(
                (exact - near).abs() < 1e-3,
                "at {} degrees: exactly opposite {exact}, just under 180 degrees {near}",
                i as f64 / 20.0 + 0.01
            );
        }
    }
}
