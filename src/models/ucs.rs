//! The CIE uniform chromaticity scales: CIE 1960 (u, v), still used for
//! correlated colour temperature, and CIE 1976 (u′, v′) of CIELUV.
//!
//! ```text
//! 1960: u = 4X / (X + 15Y + 3Z),  v = 6Y / (X + 15Y + 3Z)
//! 1976: u′ = u,                   v′ = 9Y / (X + 15Y + 3Z) = 1.5 v
//! from xy: u = 4x / (−2x + 12y + 3),  v = 6y / (−2x + 12y + 3)
//! ```
//!
//! A zero denominator (black) gives 0, as colour-science's "ignore zero"
//! division.
//!
//! # References
//! - MacAdam, D. L. (1937). Projective transformations of I.C.I. color
//!   specifications. *JOSA* 27(8), 294–299. doi:10.1364/JOSA.27.000294
//! - CIE 015:2018 *Colorimetry*, 4th ed., §8.1. doi:10.25039/TR.015.2018

use crate::models::luv::{Luv, luv_to_xyz, xyz_to_luv};
use crate::models::ratio;
use crate::xyz::{Xy, Xyz};

/// CIE 1960 UCS chromaticity (u, v).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Uv1960 {
    /// u.
    pub u: f64,
    /// v.
    pub v: f64,
}

/// CIE 1976 UCS chromaticity (u′, v′).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Uv1976 {
    /// u′.
    pub u: f64,
    /// v′.
    pub v: f64,
}

crate::impl_approx!(Uv1960 { u, v });
crate::impl_approx!(Uv1976 { u, v });

impl Uv1960 {
    /// (u, v) of `xy`; colour-science's `xy_to_UCS_uv`.
    pub fn from_xy(xy: Xy) -> Self {
        let d = 12.0 * xy.y - 2.0 * xy.x + 3.0;
        Uv1960 {
            u: ratio(4.0 * xy.x, d),
            v: ratio(6.0 * xy.y, d),
        }
    }

    /// (u, v) of `xyz`; colour-science's `UCS_to_uv(XYZ_to_UCS(XYZ))`.
    pub fn from_xyz(xyz: Xyz) -> Self {
        let d = xyz.x + 15.0 * xyz.y + 3.0 * xyz.z;
        Uv1960 {
            u: ratio(4.0 * xyz.x, d),
            v: ratio(6.0 * xyz.y, d),
        }
    }

    /// xy: x = 3u / (2u − 8v + 4), y = 2v / (2u − 8v + 4); colour-science's
    /// `UCS_uv_to_xy`.
    pub fn to_xy(self) -> Xy {
        let d = 2.0 * self.u - 8.0 * self.v + 4.0;
        Xy::new(ratio(3.0 * self.u, d), ratio(2.0 * self.v, d))
    }

    /// The 1976 (u′, v′) of the same chromaticity: u′ = u, v′ = 1.5 v.
    pub fn to_1976(self) -> Uv1976 {
        Uv1976 {
            u: self.u,
            v: 1.5 * self.v,
        }
    }
}

impl Uv1976 {
    /// (u′, v′) of `xy`; colour-science's `xy_to_Luv_uv`.
    pub fn from_xy(xy: Xy) -> Self {
        let d = -2.0 * xy.x + 12.0 * xy.y + 3.0;
        Uv1976 {
            u: ratio(4.0 * xy.x, d),
            v: ratio(9.0 * xy.y, d),
        }
    }

    /// (u′, v′) of `xyz`.
    pub fn from_xyz(xyz: Xyz) -> Self {
        let d = xyz.x + 15.0 * xyz.y + 3.0 * xyz.z;
        Uv1976 {
            u: ratio(4.0 * xyz.x, d),
            v: ratio(9.0 * xyz.y, d),
        }
    }

    /// xy: x = 9u′ / (6u′ − 16v′ + 12), y = 4v′ / (6u′ − 16v′ + 12);
    /// colour-science's `Luv_uv_to_xy`.
    pub fn to_xy(self) -> Xy {
        let d = 6.0 * self.u - 16.0 * self.v + 12.0;
        Xy::new(ratio(9.0 * self.u, d), ratio(4.0 * self.v, d))
    }

    /// The 1960 (u, v): u = u′, v = v′ / 1.5.
    pub fn to_1960(self) -> Uv1960 {
        Uv1960 {
            u: self.u,
            v: self.v / 1.5,
        }
    }
}

/// colour-science's `XYZ_to_CIE1960UCS`: (u, v, Y).
pub fn xyz_to_uvy_1960(xyz: Xyz) -> [f64; 3] {
    let uv = Uv1960::from_xyz(xyz);
    [uv.u, uv.v, xyz.y]
}

/// The inverse of [`xyz_to_uvy_1960`], as colour-science's
/// `CIE1960UCS_to_XYZ`: U = Y u/v, W = −Y (u + v − 1)/v (0 where v = 0),
/// then X = 1.5 U, Z = 1.5 U − 3Y + 2W.
pub fn uvy_1960_to_xyz(uvy: [f64; 3]) -> Xyz {
    let [u, v, y] = uvy;
    let big_u = y * ratio(u, v);
    let big_w = -y * ratio(u + v - 1.0, v);
    Xyz::new(1.5 * big_u, y, 1.5 * big_u - 3.0 * y + 2.0 * big_w)
}

/// colour-science's `XYZ_to_CIE1976UCS`: (u′, v′, L*) relative to `white`.
/// Black gives (0, 0, 0).
pub fn xyz_to_uvl_1976(xyz: Xyz, white: Xyz) -> [f64; 3] {
    let luv = xyz_to_luv(xyz, white);
    // Luv_to_uv: the u′v′ of the XYZ that luv stands for.
    let uv = Uv1976::from_xyz(luv_to_xyz(luv, white));
    [uv.u, uv.v, luv.l]
}

/// The inverse of [`xyz_to_uvl_1976`] (colour-science's
/// `CIE1976UCS_to_XYZ`): u* = 13 L* (u′ − u′n), v* likewise, then CIELUV.
pub fn uvl_1976_to_xyz(uvl: [f64; 3], white: Xyz) -> Xyz {
    let n = Uv1976::from_xyz(white);
    let l = uvl[2];
    let luv = Luv::new(l, 13.0 * l * (uvl[0] - n.u), 13.0 * l * (uvl[1] - n.v));
    luv_to_xyz(luv, white)
}
