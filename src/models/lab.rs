//! CIE 1976 L*a*b* (CIELAB) from XYZ and back, and its cylindrical form
//! LCh(ab).
//!
//! ```text
//! L* = 116 f(Y/Yn) − 16,  a* = 500 (f(X/Xn) − f(Y/Yn)),  b* = 200 (f(Y/Yn) − f(Z/Zn))
//! f(t) = t^(1/3)                 for t > ε = 216/24389 = (6/29)³
//! f(t) = (κ t + 16) / 116        otherwise, κ = 24389/27
//! ```
//!
//! The exact rational ε and κ (rather than CIE 015's rounded 0.008856 and
//! 903.3) make the two branches meet continuously, as colour-science does.
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, 4th ed., §8.2.1. doi:10.25039/TR.015.2018
//! - Lindbloom, B. (2003). A continuity study of the CIE L* function.
//!   <http://www.brucelindbloom.com/LContinuity.html> (the rational ε, κ).

use std::f64::consts::TAU;

use crate::xyz::Xyz;

/// ε = 216/24389 = (6/29)³, where the cube root meets the straight line.
pub const EPSILON: f64 = 216.0 / 24389.0;
/// κ = 24389/27 = (29/3)³, the straight line's slope (× 116).
pub const KAPPA: f64 = 24389.0 / 27.0;

/// CIELAB coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Lab {
    /// Lightness L*: 0 for black, 100 for the reference white.
    pub l: f64,
    /// a*: negative towards green, positive towards red; about −128 to 128
    /// for real surface colours.
    pub a: f64,
    /// b*: negative towards blue, positive towards yellow.
    pub b: f64,
}

fn f(t: f64) -> f64 {
    if t > EPSILON {
        t.cbrt()
    } else {
        (KAPPA * t + 16.0) / 116.0
    }
}

/// CIELAB of `xyz` relative to the reference white `white` (both with Y = 1
/// for the white, or both 0–100); colour-science's `XYZ_to_Lab(XYZ,
/// illuminant=xy of white)` when `white` has Y = 1.
///
/// The white's components must be positive: a zero component makes the
/// coordinates that use it non-finite (Yₙ = 0 all three; Xₙ = 0 a*, Zₙ = 0
/// b*).
pub fn xyz_to_lab(xyz: Xyz, white: Xyz) -> Lab {
    let fx = f(xyz.x / white.x);
    let fy = f(xyz.y / white.y);
    let fz = f(xyz.z / white.z);
    Lab {
        l: 116.0 * fy - 16.0,
        a: 500.0 * (fx - fy),
        b: 200.0 * (fy - fz),
    }
}

crate::impl_approx!(Lab { l, a, b });

/// XYZ of the CIELAB colour `lab` relative to the white `white` (the
/// inverse of [`xyz_to_lab`]); colour-science's `Lab_to_XYZ`.
pub fn lab_to_xyz(lab: Lab, white: Xyz) -> Xyz {
    let fy = (lab.l + 16.0) / 116.0;
    let fx = lab.a / 500.0 + fy;
    let fz = fy - lab.b / 200.0;
    Xyz::new(
        white.x * f_inverse(fx),
        white.y * f_inverse(fy),
        white.z * f_inverse(fz),
    )
}

/// The inverse of f: t³ above 6/29 (= ε^(1/3)), the line below.
fn f_inverse(f: f64) -> f64 {
    if f > 24.0 / 116.0 {
        f * f * f
    } else {
        (f - 16.0 / 116.0) * (108.0 / 841.0)
    }
}

impl Lab {
    /// L*, a*, b* from their values.
    pub const fn new(l: f64, a: f64, b: f64) -> Self {
        Lab { l, a, b }
    }

    /// LCh(ab): chroma C* = √(a*² + b*²) and hue angle h = atan2(b*, a*)
    /// in radians in [0, 2π); hue 0 where the chroma is 0 (greys, black), as
    /// colour-science's `Lab_to_LCHab` (which gives degrees).
    pub fn to_lch(self) -> Lch {
        let (c, h) = polar(self.a, self.b);
        Lch { l: self.l, c, h }
    }
}

/// Chroma and hue in [0, 2π) of the Cartesian pair (a, b); hue 0 at the
/// origin, including (−0, −0) (where colour-science's `arctan2` gives
/// −180° and so a hue of 180°). A hue that rounds up to 2π is 0.
pub(crate) fn polar(a: f64, b: f64) -> (f64, f64) {
    if a == 0.0 && b == 0.0 {
        return (0.0, 0.0);
    }
    let h = b.atan2(a).rem_euclid(TAU);
    (a.hypot(b), if h >= TAU { 0.0 } else { h })
}

/// CIE LCh(ab): lightness, chroma and hue of CIELAB in polar form.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Lch {
    /// Lightness L*, as in [`Lab`].
    pub l: f64,
    /// Chroma C*ab ≥ 0.
    pub c: f64,
    /// Hue angle h_ab in radians, [0, 2π); 0 for greys.
    pub h: f64,
}

crate::impl_approx!(Lch { l, c, h });

impl Lch {
    /// L, C, h (radians) from their values.
    pub const fn new(l: f64, c: f64, h: f64) -> Self {
        Lch { l, c, h }
    }

    /// CIELAB: a* = C cos h, b* = C sin h (colour-science's `LCHab_to_Lab`).
    pub fn to_lab(self) -> Lab {
        let (s, c) = self.h.sin_cos();
        Lab {
            l: self.l,
            a: self.c * c,
            b: self.c * s,
        }
    }
}
