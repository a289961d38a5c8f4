//! CIE 1976 L*u*v* (CIELUV) and its cylindrical form LCh(uv).
//!
//! ```text
//! L* = 116 (Y/Yn)^(1/3) − 16   (κ Y/Yn at or below ε, as in CIELAB)
//! u* = 13 L* (u′ − u′n),  v* = 13 L* (v′ − v′n)
//! u′ = 4X / (X + 15Y + 3Z),  v′ = 9Y / (X + 15Y + 3Z)
//! ```
//!
//! Black (X + 15Y + 3Z = 0) has u′ = v′ = 0 in the formula above, so its
//! u*, v* are 0 because L* is; this is colour-science's "ignore zero"
//! division, and [`luv_to_xyz`] maps L* = 0 back to black.
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, 4th ed., §8.2.2. doi:10.25039/TR.015.2018

use crate::models::lab::{EPSILON, KAPPA, polar};
use crate::models::ratio;
use crate::xyz::Xyz;

/// CIELUV coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Luv {
    /// Lightness L*, 0–100 (as CIELAB's).
    pub l: f64,
    /// u*, red–green.
    pub u: f64,
    /// v*, yellow–blue.
    pub v: f64,
}

crate::impl_approx!(Luv { l, u, v });

/// CIE LCh(uv): CIELUV in polar form.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LchUv {
    /// Lightness L*.
    pub l: f64,
    /// Chroma C*uv ≥ 0.
    pub c: f64,
    /// Hue angle h_uv in radians, [0, 2π); 0 for greys.
    pub h: f64,
}

crate::impl_approx!(LchUv { l, c, h });

/// CIE 1976 lightness L* of the luminance factor `y` relative to `y_n`.
pub fn lightness(y: f64, y_n: f64) -> f64 {
    let t = y / y_n;
    if t <= EPSILON {
        KAPPA * t
    } else {
        116.0 * t.cbrt() - 16.0
    }
}

/// The luminance factor Y (relative to `y_n`) of the lightness `l`.
pub fn luminance(l: f64, y_n: f64) -> f64 {
    if l > KAPPA * EPSILON {
        let f = (l + 16.0) / 116.0;
        y_n * f * f * f
    } else {
        y_n * l / KAPPA
    }
}

/// CIELUV of `xyz` relative to `white`; colour-science's `XYZ_to_Luv`.
pub fn xyz_to_luv(xyz: Xyz, white: Xyz) -> Luv {
    let l = lightness(xyz.y, white.y);
    let d = xyz.x + 15.0 * xyz.y + 3.0 * xyz.z;
    let d_n = white.x + 15.0 * white.y + 3.0 * white.z;
    Luv {
        l,
        u: 13.0 * l * (4.0 * ratio(xyz.x, d) - 4.0 * ratio(white.x, d_n)),
        v: 13.0 * l * (9.0 * ratio(xyz.y, d) - 9.0 * ratio(white.y, d_n)),
    }
}

/// XYZ of the CIELUV colour `luv` relative to `white`; colour-science's
/// `Luv_to_XYZ` (the same algebra, so the same numbers to rounding).
pub fn luv_to_xyz(luv: Luv, white: Xyz) -> Xyz {
    let y = luminance(luv.l, white.y);
    let d_n = white.x + 15.0 * white.y + 3.0 * white.z;
    let a1 = luv.u + 13.0 * luv.l * (4.0 * ratio(white.x, d_n));
    let d1 = luv.v + 13.0 * luv.l * (9.0 * ratio(white.y, d_n));
    let a = (52.0 * ratio(luv.l, a1) - 1.0) / 3.0;
    let b = -5.0 * y;
    let c = -1.0 / 3.0;
    let d = y * (39.0 * ratio(luv.l, d1) - 5.0);
    let x = ratio(d - b, a - c);
    Xyz::new(x, y, x * a + b)
}

impl Luv {
    /// L*, u*, v* from their values.
    pub const fn new(l: f64, u: f64, v: f64) -> Self {
        Luv { l, u, v }
    }

    /// LCh(uv); hue in radians, 0 for greys (colour-science's
    /// `Luv_to_LCHuv`, which gives degrees).
    pub fn to_lch(self) -> LchUv {
        let (c, h) = polar(self.u, self.v);
        LchUv { l: self.l, c, h }
    }
}

impl LchUv {
    /// L, C, h (radians) from their values.
    pub const fn new(l: f64, c: f64, h: f64) -> Self {
        LchUv { l, c, h }
    }

    /// CIELUV: u* = C cos h, v* = C sin h.
    pub fn to_luv(self) -> Luv {
        let (s, c) = self.h.sin_cos();
        Luv {
            l: self.l,
            u: self.c * c,
            v: self.c * s,
        }
    }
}
