//! CIE 1976 L*a*b* (CIELAB) from XYZ and back.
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
