//! Interpolation between the samples of a spectrum: linear, Sprague (1880)
//! and the not-a-knot cubic spline, and the CIE 167:2005 rule that chooses
//! between them.
//!
//! # References
//! - CIE 167:2005, *Recommended practice for tabulating spectral data for use
//!   in colour computations*, International Commission on Illumination.
//!   Recommends Sprague (fifth-order) interpolation for regularly spaced data
//!   and a cubic spline otherwise.
//! - Sprague, T. B. (1880). Explanation of a new formula for interpolation.
//!   *Journal of the Institute of Actuaries* 22, 270–285.
//!   doi:10.1017/S2046167400048188
//! - Westland, S., Ripamonti, C. & Cheung, V. (2012). *Computational Colour
//!   Science Using MATLAB*, 2nd ed., Wiley, section 4.5 (the Sprague
//!   coefficients and the boundary padding used here, as in colour-science).
//! - de Boor, C. (1978). *A Practical Guide to Splines*, Springer (the
//!   not-a-knot end condition, as in `scipy.interpolate.interp1d(kind="cubic")`).

use crate::error::{Error, Result};

/// How a spectrum's values are interpolated between its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Interpolator {
    /// The CIE 167:2005 recommendation, colour-science's default: Sprague for
    /// regularly spaced data with at least 6 samples, else the cubic spline
    /// (at least 4 samples), else linear (2 or 3 samples). colour-science
    /// raises instead for regular data of fewer than 6 samples (its Sprague
    /// needs 6) and irregular data of fewer than 4 (scipy's spline needs 4).
    #[default]
    Cie167,
    /// Piecewise linear, as `numpy.interp`.
    Linear,
    /// Sprague (1880) fifth-order interpolation; regular data, at least 6 samples.
    Sprague,
    /// Cubic spline with not-a-knot ends, as `scipy.interpolate.interp1d(kind="cubic")`;
    /// at least 4 samples.
    CubicSpline,
}

impl Interpolator {
    /// The interpolator's name as the CLI spells it.
    pub fn name(self) -> &'static str {
        match self {
            Interpolator::Cie167 => "cie167",
            Interpolator::Linear => "linear",
            Interpolator::Sprague => "sprague",
            Interpolator::CubicSpline => "cubic",
        }
    }

    /// Parses `cie167`, `linear`, `sprague` or `cubic` (also `cubic-spline`).
    pub fn from_name(name: &str) -> Result<Self> {
        match name.to_ascii_lowercase().as_str() {
            "cie167" | "default" => Ok(Interpolator::Cie167),
            "linear" => Ok(Interpolator::Linear),
            "sprague" => Ok(Interpolator::Sprague),
            "cubic" | "cubic-spline" | "spline" => Ok(Interpolator::CubicSpline),
            other => Err(Error::invalid(
                "interpolator",
                format!(
                    "unknown interpolator {other:?}; expected cie167, linear, sprague or cubic"
                ),
            )),
        }
    }

    /// The concrete interpolator the CIE 167 rule picks for these wavelengths.
    ///
    /// Regularity is tested as colour-science's `is_uniform` does: every
    /// difference between neighbours bit-for-bit equal.
    pub fn resolve(self, wavelengths: &[f64]) -> Interpolator {
        match self {
            Interpolator::Cie167 => {
                let n = wavelengths.len();
                if n >= 6 && is_uniform(wavelengths) {
                    Interpolator::Sprague
                } else if n >= 4 {
                    Interpolator::CubicSpline
                } else {
                    Interpolator::Linear
                }
            }
            other => other,
        }
    }
}

/// True when all neighbouring differences are bit-for-bit equal (as
/// colour-science's `colour.utilities.is_uniform`).
pub fn is_uniform(wavelengths: &[f64]) -> bool {
    if wavelengths.len() < 3 {
        return true;
    }
    let d0 = (wavelengths[1] - wavelengths[0]).abs();
    wavelengths.windows(2).all(|w| (w[1] - w[0]).abs() == d0)
}

/// An interpolant built once from samples and evaluated many times.
///
/// Valid only on `[x[0], x[n−1]]`; callers extrapolate outside.
#[derive(Debug, Clone)]
pub(crate) enum Interpolant<'a> {
    Linear {
        x: &'a [f64],
        y: &'a [f64],
    },
    Sprague {
        x: &'a [f64],
        y: &'a [f64],
        /// The ordinates padded with two CIE 167 boundary values each side.
        yp: Vec<f64>,
    },
    Cubic {
        x: &'a [f64],
        y: &'a [f64],
        /// Second derivatives at the knots.
        m: Vec<f64>,
    },
}

/// Sprague's boundary coefficients (CIE 167:2005 Table; divide by 209).
const SPRAGUE_C: [[f64; 6]; 4] = [
    [884.0, -1960.0, 3033.0, -2648.0, 1080.0, -180.0],
    [508.0, -540.0, 488.0, -367.0, 144.0, -24.0],
    [-24.0, 144.0, -367.0, 488.0, -540.0, 508.0],
    [-180.0, 1080.0, -2648.0, 3033.0, -1960.0, 884.0],
];

/// Sprague's weights for the five polynomial coefficients a1..a5 (divide by 24).
const SPRAGUE_W: [[f64; 6]; 5] = [
    [2.0, -16.0, 0.0, 16.0, -2.0, 0.0],
    [-1.0, 16.0, -30.0, 16.0, -1.0, 0.0],
    [-9.0, 39.0, -70.0, 66.0, -33.0, 7.0],
    [13.0, -64.0, 126.0, -124.0, 61.0, -12.0],
    [-5.0, 25.0, -50.0, 50.0, -25.0, 5.0],
];

impl<'a> Interpolant<'a> {
    /// Builds the interpolant `kind` (resolved through the CIE 167 rule) for
    /// samples `x` (strictly increasing) and `y`.
    pub(crate) fn new(kind: Interpolator, x: &'a [f64], y: &'a [f64]) -> Result<Self> {
        debug_assert_eq!(x.len(), y.len());
        let n = x.len();
        if n == 0 {
            return Err(Error::unsuitable("interpolation", "no samples"));
        }
        match kind.resolve(x) {
            Interpolator::Linear | Interpolator::Cie167 => Ok(Interpolant::Linear { x, y }),
            Interpolator::Sprague => {
                if n < 6 {
                    return Err(Error::unsuitable(
                        "Sprague interpolation",
                        format!("needs at least 6 samples, got {n}"),
                    ));
                }
                if !is_uniform(x) {
                    return Err(Error::unsuitable(
                        "Sprague interpolation",
                        "needs regularly spaced wavelengths; use the cubic spline (CIE 167) for irregular data",
                    ));
                }
                let head = &y[..6];
                let tail = &y[n - 6..];
                let pad = |c: &[f64; 6], v: &[f64]| -> f64 {
                    c.iter().zip(v).map(|(c, v)| c * v).sum::<f64>() / 209.0
                };
                let mut yp = Vec::with_capacity(n + 4);
                yp.extend([pad(&SPRAGUE_C[0], head), pad(&SPRAGUE_C[1], head)]);
                yp.extend_from_slice(y);
                yp.extend([pad(&SPRAGUE_C[2], tail), pad(&SPRAGUE_C[3], tail)]);
                Ok(Interpolant::Sprague { x, y, yp })
            }
            Interpolator::CubicSpline => {
                if n < 4 {
                    return Err(Error::unsuitable(
                        "cubic spline interpolation",
                        format!("needs at least 4 samples, got {n}"),
                    ));
                }
                Ok(Interpolant::Cubic {
                    x,
                    y,
                    m: not_a_knot_second_derivatives(x, y),
                })
            }
        }
    }

    /// Evaluates at `xq`, which must lie in `[x[0], x[n−1]]`. Exact at the samples.
    #[cfg(test)]
    pub(crate) fn eval(&self, xq: f64) -> f64 {
        self.eval_near(xq, &mut Cursor::default())
    }

    /// Evaluates at `xq` in `[x[0], x[n−1]]`, starting the search for its
    /// interval where `cursor` was left, so that ascending queries cost O(1)
    /// each and Sprague's coefficients are computed once per interval.
    #[inline]
    pub(crate) fn eval_near(&self, xq: f64, cursor: &mut Cursor) -> f64 {
        let (x, y) = match self {
            Interpolant::Linear { x, y }
            | Interpolant::Sprague { x, y, .. }
            | Interpolant::Cubic { x, y, .. } => (*x, *y),
        };
        let n = x.len();
        if n == 1 {
            return y[0];
        }
        // The interval [x[j], x[j+1]] holding xq.
        let mut j = cursor.interval.min(n - 2);
        if !(x[j] <= xq && xq <= x[j + 1]) {
            if j + 2 < n && x[j + 1] <= xq && xq <= x[j + 2] {
                j += 1;
            } else {
                j = x.partition_point(|&v| v <= xq).saturating_sub(1).min(n - 2);
            }
        }
        cursor.interval = j;
        // Exact at the samples.
        if xq == x[j] {
            return y[j];
        }
        if xq == x[j + 1] {
            return y[j + 1];
        }
        match self {
            Interpolant::Linear { .. } => {
                // numpy.interp: slope·(x − x_j) + y_j.
                let slope = (y[j + 1] - y[j]) / (x[j + 1] - x[j]);
                slope * (xq - x[j]) + y[j]
            }
            Interpolant::Sprague { yp, .. } => {
                if cursor.coefficients_of != Some(j) {
                    // Interval j spans padded ordinates j+2, j+3; its quintic
                    // uses padded j ..= j+5.
                    let r = &yp[j..j + 6];
                    cursor.coefficients =
                        SPRAGUE_W.map(|w| w.iter().zip(r).map(|(w, r)| w * r).sum::<f64>() / 24.0);
                    cursor.coefficients_of = Some(j);
                }
                let t = (xq - x[j]) / (x[j + 1] - x[j]);
                let [a1, a2, a3, a4, a5] = cursor.coefficients;
                y[j] + t * (a1 + t * (a2 + t * (a3 + t * (a4 + t * a5))))
            }
            Interpolant::Cubic { m, .. } => {
                let h = x[j + 1] - x[j];
                let a = x[j + 1] - xq;
                let b = xq - x[j];
                m[j] * a * a * a / (6.0 * h)
                    + m[j + 1] * b * b * b / (6.0 * h)
                    + (y[j] / h - m[j] * h / 6.0) * a
                    + (y[j + 1] / h - m[j + 1] * h / 6.0) * b
            }
        }
    }
}

/// Where the last evaluation left off: its interval, and the Sprague
/// coefficients computed for an interval.
#[derive(Debug, Clone, Default)]
pub(crate) struct Cursor {
    interval: usize,
    coefficients_of: Option<usize>,
    coefficients: [f64; 5],
}

/// Second derivatives of the not-a-knot cubic spline through `(x, y)`, n ≥ 4.
///
/// For n > 4 the not-a-knot conditions (third derivative continuous at
/// `x[1]` and `x[n−2]`) eliminate `M[0]` and `M[n−1]`, leaving a tridiagonal
/// system in `M[1..n−1]` solved by the Thomas algorithm; n = 4 is the
/// interpolating cubic, from divided differences.
fn not_a_knot_second_derivatives(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n == 4 {
        // Through four points the not-a-knot spline is the one cubic p, with
        // p″(x) = 2 f[x0,x1,x2] + 2 f[x0,x1,x2,x3]·((x − x0) + (x − x1) + (x − x2))
        // from Newton's divided differences; eliminating M[0] and M[3] would
        // divide by a small h twice where two knots nearly coincide.
        let f01 = (y[1] - y[0]) / (x[1] - x[0]);
        let f12 = (y[2] - y[1]) / (x[2] - x[1]);
        let f23 = (y[3] - y[2]) / (x[3] - x[2]);
        let f012 = (f12 - f01) / (x[2] - x[0]);
        let f123 = (f23 - f12) / (x[3] - x[1]);
        let f0123 = (f123 - f012) / (x[3] - x[0]);
        return x
            .iter()
            .map(|&xi| 2.0 * f012 + 2.0 * f0123 * ((xi - x[0]) + (xi - x[1]) + (xi - x[2])))
            .collect();
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Rows i = 1..=n−2: sub[i]·M[i−1] + diag[i]·M[i] + sup[i]·M[i+1] = rhs[i].
    let k = n - 2;
    let mut sub = vec![0.0; k];
    let mut diag = vec![0.0; k];
    let mut sup = vec![0.0; k];
    let mut rhs = vec![0.0; k];
    for r in 0..k {
        let i = r + 1;
        sub[r] = h[i - 1];
        diag[r] = 2.0 * (h[i - 1] + h[i]);
        sup[r] = h[i];
        rhs[r] = 6.0 * (d[i] - d[i - 1]);
    }
    // M[0] = ((h0 + h1)·M[1] − h0·M[2]) / h1.
    let (h0, h1) = (h[0], h[1]);
    diag[0] += h0 * (h0 + h1) / h1;
    sup[0] -= h0 * h0 / h1;
    // M[n−1] = ((h[n−3] + h[n−2])·M[n−2] − h[n−2]·M[n−3]) / h[n−3].
    let (ha, hb) = (h[n - 3], h[n - 2]);
    diag[k - 1] += hb * (ha + hb) / ha;
    sub[k - 1] -= hb * hb / ha;
    // Thomas algorithm.
    for r in 1..k {
        let w = sub[r] / diag[r - 1];
        diag[r] -= w * sup[r - 1];
        rhs[r] -= w * rhs[r - 1];
    }
    let mut inner = vec![0.0; k];
    inner[k - 1] = rhs[k - 1] / diag[k - 1];
    for r in (0..k - 1).rev() {
        inner[r] = (rhs[r] - sup[r] * inner[r + 1]) / diag[r];
    }
    // n ≥ 4, so k = n − 2 ≥ 2 inner values: M[1], M[2] and M[n−3], M[n−2] exist.
    let mut m = Vec::with_capacity(n);
    m.push(((h0 + h1) * inner[0] - h0 * inner[1]) / h1);
    m.extend_from_slice(&inner);
    m.push(((ha + hb) * inner[k - 1] - hb * inner[k - 2]) / ha);
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cie167_picks_sprague_for_regular_and_spline_for_irregular() {
        let regular: Vec<f64> = (0..10).map(|i| 400.0 + 10.0 * i as f64).collect();
        assert_eq!(
            Interpolator::Cie167.resolve(&regular),
            Interpolator::Sprague
        );
        let mut irregular = regular.clone();
        irregular[3] += 1.0;
        assert_eq!(
            Interpolator::Cie167.resolve(&irregular),
            Interpolator::CubicSpline
        );
        assert_eq!(
            Interpolator::Cie167.resolve(&regular[..3]),
            Interpolator::Linear
        );
    }

    #[test]
    fn four_point_not_a_knot_spline_is_the_interpolating_cubic() {
        // Through four points a not-a-knot spline is the single cubic.
        let f = |x: f64| 0.5 * x * x * x - 2.0 * x * x + x - 3.0;
        let x = [0.0, 1.0, 2.5, 4.0];
        let y = x.map(f);
        let s = Interpolant::new(Interpolator::CubicSpline, &x, &y).unwrap();
        for q in [0.3, 1.7, 3.2, 3.9] {
            assert!((s.eval(q) - f(q)).abs() < 1e-12, "at {q}");
        }
    }

    #[test]
    fn sprague_rejects_irregular_and_short_data() {
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        let y = [1.0; 5];
        assert!(Interpolant::new(Interpolator::Sprague, &x, &y).is_err());
        let x = [1.0, 2.0, 3.0, 4.0, 5.0, 7.0];
        let y = [1.0; 6];
        assert!(Interpolant::new(Interpolator::Sprague, &x, &y).is_err());
    }
}
