//! Values of a spectrum beyond its first and last samples.
//!
//! CIE 015:2018 §7.2.2.1 (and CIE 167:2005) recommend repeating the nearest
//! measured value when data must be extended; colour-science's default
//! `Extrapolator(method="Constant")` does the same.

use crate::error::{Error, Result};

/// How a spectrum is extended beyond its first and last samples.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Extrapolator {
    /// The nearest end value (CIE 015:2018 recommendation; colour-science's default).
    #[default]
    Constant,
    /// The straight line through the two samples nearest that end.
    Linear,
    /// Fixed values: `left` below the first sample, `right` above the last
    /// (colour-science's `left=`/`right=`; zeros for a luminous efficiency function).
    Fill {
        /// The value below the first sample.
        left: f64,
        /// The value above the last sample.
        right: f64,
    },
}

impl Extrapolator {
    /// Parses `constant`, `linear` or `zero` (fill with zeros).
    pub fn from_name(name: &str) -> Result<Self> {
        match name.to_ascii_lowercase().as_str() {
            "constant" => Ok(Extrapolator::Constant),
            "linear" => Ok(Extrapolator::Linear),
            "zero" | "zeros" => Ok(Extrapolator::Fill {
                left: 0.0,
                right: 0.0,
            }),
            other => Err(Error::invalid(
                "extrapolator",
                format!("unknown extrapolator {other:?}; expected constant, linear or zero"),
            )),
        }
    }

    /// The extrapolated value at `xq`, for `xq < x[0]` or `xq > x[n−1]`.
    pub(crate) fn eval(self, x: &[f64], y: &[f64], xq: f64) -> f64 {
        let n = x.len();
        let below = xq < x[0];
        match self {
            Extrapolator::Constant => {
                if below {
                    y[0]
                } else {
                    y[n - 1]
                }
            }
            Extrapolator::Fill { left, right } => {
                if below {
                    left
                } else {
                    right
                }
            }
            Extrapolator::Linear => {
                if n < 2 {
                    return y[0];
                }
                if below {
                    y[0] + (xq - x[0]) * ((y[1] - y[0]) / (x[1] - x[0]))
                } else {
                    y[n - 1] + (xq - x[n - 1]) * ((y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]))
                }
            }
        }
    }
}
