//! The tristimulus value types every module stands on: CIE XYZ, the
//! chromaticity xy, and xyY.
//!
//! Scale convention: XYZ is relative, with Y = 1 for the reference white (the
//! perfect reflecting diffuser under the illuminant); CIE's 0–100 form is
//! this times 100.

/// CIE XYZ tristimulus values (Y = 1 for the reference white).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Xyz {
    /// X, roughly the red–green response; 0 and up, about 0.95 for D65 white.
    pub x: f64,
    /// Y, the luminance factor; 0 for black, 1 for the reference white.
    pub y: f64,
    /// Z, roughly the blue response; 0 and up, about 1.09 for D65 white.
    pub z: f64,
}

impl Xyz {
    /// XYZ from its three components.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Xyz { x, y, z }
    }

    /// The chromaticity x = X/(X+Y+Z), y = Y/(X+Y+Z), or `None` where
    /// X + Y + Z is 0 (black) or not finite.
    pub fn try_xy(self) -> Option<Xy> {
        let sum = self.x + self.y + self.z;
        if sum == 0.0 || !sum.is_finite() {
            return None;
        }
        Some(Xy::new(self.x / sum, self.y / sum))
    }

    /// The chromaticity, or `fallback` for black (a white point, say).
    pub fn xy_or(self, fallback: Xy) -> Xy {
        self.try_xy().unwrap_or(fallback)
    }

    /// xyY; black gives x = y = 0, as colour-science 0.4.7's `XYZ_to_xyY`
    /// (its division by zero gives 0).
    pub fn to_xyy(self) -> XyY {
        self.to_xyy_or(Xy::new(0.0, 0.0))
    }

    /// xyY, with `black_xy` as the chromaticity of black.
    pub fn to_xyy_or(self, black_xy: Xy) -> XyY {
        let xy = self.xy_or(black_xy);
        XyY::new(xy.x, xy.y, self.y)
    }

    /// Every component times `k`.
    pub fn scaled(self, k: f64) -> Xyz {
        Xyz::new(self.x * k, self.y * k, self.z * k)
    }

    /// `[X, Y, Z]`.
    pub const fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }

    /// XYZ from `[X, Y, Z]`.
    pub const fn from_array(v: [f64; 3]) -> Self {
        Xyz::new(v[0], v[1], v[2])
    }
}

/// CIE 1931 (or 1964) chromaticity coordinates x = X/(X+Y+Z), y = Y/(X+Y+Z).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Xy {
    /// x, between 0 and about 0.735 inside the spectral locus.
    pub x: f64,
    /// y, between 0 and about 0.834 inside the spectral locus.
    pub y: f64,
}

impl Xy {
    /// xy from its two components.
    pub const fn new(x: f64, y: f64) -> Self {
        Xy { x, y }
    }

    /// The XYZ of this chromaticity with Y = 1 (a white point's XYZ);
    /// (0, 1, 0) where y = 0, as colour-science's `xy_to_XYZ`.
    pub fn to_xyz(self) -> Xyz {
        XyY::new(self.x, self.y, 1.0).to_xyz()
    }
}

/// Chromaticity xy with the luminance factor Y.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct XyY {
    /// Chromaticity x.
    pub x: f64,
    /// Chromaticity y.
    pub y: f64,
    /// Luminance factor Y (1 for the reference white).
    pub big_y: f64,
}

impl XyY {
    /// xyY from its three components.
    pub const fn new(x: f64, y: f64, big_y: f64) -> Self {
        XyY { x, y, big_y }
    }

    /// XYZ: X = xY/y, Z = (1 − x − y)Y/y; where y = 0, X = Z = 0 and Y is
    /// kept (colour-science's `xyY_to_XYZ`, whose division by zero gives 0).
    pub fn to_xyz(self) -> Xyz {
        if self.y == 0.0 {
            return Xyz::new(0.0, self.big_y, 0.0);
        }
        let ratio = self.big_y / self.y;
        Xyz::new(self.x * ratio, self.big_y, (1.0 - self.x - self.y) * ratio)
    }
}

crate::impl_approx!(Xyz { x, y, z });
crate::impl_approx!(Xy { x, y });
crate::impl_approx!(XyY { x, y, big_y });
