//! YIQ, the luma and chroma of NTSC colour television.
//!
//! Two matrices are in use, and both are here:
//! - [`YiqMatrix::Fcc1953`], the FCC's rule (47 CFR §73.682(a)(20), 1953):
//!   Y = 0.30R + 0.59G + 0.11B, I = 0.74(R − Y) − 0.27(B − Y),
//!   Q = 0.48(R − Y) + 0.41(B − Y). Python's `colorsys.rgb_to_yiq` computes
//!   exactly this. The default.
//! - [`YiqMatrix::Ntsc`], the rounded matrix of textbooks (Foley et al.,
//!   *Computer Graphics*, 2nd ed., §13.3.3), built on Y = 0.299R + 0.587G +
//!   0.114B: I = 0.596R − 0.274G − 0.322B, Q = 0.211R − 0.523G + 0.312B.
//!
//! The inverse of each is its exact matrix inverse (not a second set of
//! rounded coefficients), so a round trip returns the input to rounding.
//! colour-science has no YIQ; the harness checks the FCC form against
//! `colorsys` and both against numpy.

use nalgebra::{Matrix3, Vector3};

use crate::adaptation::matrix;

/// Which YIQ matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum YiqMatrix {
    /// The FCC 1953 rule (as Python's `colorsys`).
    #[default]
    Fcc1953,
    /// The textbook matrix on Y = 0.299R + 0.587G + 0.114B.
    Ntsc,
}

impl YiqMatrix {
    /// YIQ from RGB.
    pub fn yiq_from_rgb(self) -> Matrix3<f64> {
        match self {
            YiqMatrix::Fcc1953 => {
                // Rows expanded from the FCC's difference form.
                let y = [0.30, 0.59, 0.11];
                let i = [0.74 - 0.47 * y[0], -0.47 * y[1], -0.27 - 0.47 * y[2]];
                let q = [0.48 - 0.89 * y[0], -0.89 * y[1], 0.41 - 0.89 * y[2]];
                matrix([y, i, q])
            }
            YiqMatrix::Ntsc => matrix([
                [0.299, 0.587, 0.114],
                [0.596, -0.274, -0.322],
                [0.211, -0.523, 0.312],
            ]),
        }
    }

    /// RGB from YIQ: the exact inverse of [`YiqMatrix::yiq_from_rgb`].
    pub fn rgb_from_yiq(self) -> Matrix3<f64> {
        self.yiq_from_rgb()
            .try_inverse()
            .expect("both YIQ matrices are invertible")
    }
}

/// YIQ of `rgb` with `m`.
pub fn rgb_to_yiq(rgb: [f64; 3], m: YiqMatrix) -> [f64; 3] {
    (m.yiq_from_rgb() * Vector3::from(rgb)).into()
}

/// RGB of `yiq` with `m`.
pub fn yiq_to_rgb(yiq: [f64; 3], m: YiqMatrix) -> [f64; 3] {
    (m.rgb_from_yiq() * Vector3::from(yiq)).into()
}
