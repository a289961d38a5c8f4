//! Regular wavelength grids: start, end and interval in nanometres.

use crate::error::{Error, Result};

/// A regular wavelength grid `start, start + interval, ..., end`, in nm.
///
/// The grid's sample count is `round((end - start) / interval) + 1` with
/// ties to even, and its wavelengths are spaced evenly from `start` to `end`
/// inclusive, exactly as colour-science's `SpectralShape.range()` (which
/// calls `numpy.linspace`) lays them out. When `end - start` is not a whole
/// multiple of `interval`, the effective interval differs from the one asked
/// for; [`SpectralShape::effective_interval`] tells it.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "ShapeData"))]
pub struct SpectralShape {
    start: f64,
    end: f64,
    interval: f64,
}

impl SpectralShape {
    /// The CIE 1931 and 1964 observers' full range, 360–830 nm at 1 nm.
    pub const CIE_FULL: SpectralShape = SpectralShape {
        start: 360.0,
        end: 830.0,
        interval: 1.0,
    };

    /// ASTM E308's practice range, 360–780 nm at 1 nm (colour-science's
    /// `SPECTRAL_SHAPE_DEFAULT`).
    pub const ASTM_E308_PRACTICE: SpectralShape = SpectralShape {
        start: 360.0,
        end: 780.0,
        interval: 1.0,
    };

    /// A grid from `start_nm` to `end_nm` (inclusive) every `interval_nm`.
    ///
    /// Errors when a bound is not finite or not positive, when `end_nm <
    /// start_nm`, when the interval is not finite and positive, or when the
    /// grid would hold more than ten million samples.
    pub fn new(start_nm: f64, end_nm: f64, interval_nm: f64) -> Result<Self> {
        for (what, v) in [("start", start_nm), ("end", end_nm)] {
            if !v.is_finite() || v <= 0.0 {
                return Err(Error::invalid(
                    "spectral shape",
                    format!("{what} {v} nm must be a positive finite wavelength"),
                ));
            }
        }
        if !interval_nm.is_finite() || interval_nm <= 0.0 {
            return Err(Error::invalid(
                "spectral shape",
                format!("interval {interval_nm} nm must be positive and finite"),
            ));
        }
        if end_nm < start_nm {
            return Err(Error::invalid(
                "spectral shape",
                format!("end {end_nm} nm is below start {start_nm} nm"),
            ));
        }
        let shape = SpectralShape {
            start: start_nm,
            end: end_nm,
            interval: interval_nm,
        };
        if shape.len() > MAX_SAMPLES {
            return Err(Error::invalid(
                "spectral shape",
                format!(
                    "{start_nm}–{end_nm} nm every {interval_nm} nm has about {:e} samples; at most {MAX_SAMPLES}",
                    (end_nm - start_nm) / interval_nm
                ),
            ));
        }
        Ok(shape)
    }

    /// The first wavelength, nm.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The last wavelength, nm.
    pub fn end(&self) -> f64 {
        self.end
    }

    /// The interval asked for, nm.
    pub fn interval(&self) -> f64 {
        self.interval
    }

    /// The number of wavelengths, `round((end - start) / interval) + 1`
    /// (ties to even, as Python's `round`), at least 1.
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        // colour-science's `round((interval + end − start) / interval)`; the
        // sum can overflow for bounds near f64::MAX, where the count is
        // `(end − start) / interval + 1` all the same.
        let mut samples =
            ((self.interval + self.end - self.start) / self.interval).round_ties_even();
        if !samples.is_finite() {
            samples = ((self.end - self.start) / self.interval).round_ties_even() + 1.0;
        }
        (samples as usize).max(1)
    }

    /// The spacing of the wavelengths actually laid out, nm.
    pub fn effective_interval(&self) -> f64 {
        let n = self.len();
        if n < 2 {
            self.interval
        } else {
            (self.end - self.start) / (n - 1) as f64
        }
    }

    /// True when the two shapes lay out the same wavelengths, as
    /// colour-science's `SpectralShape.__eq__` decides (360–830 nm "every 20
    /// nm" and "every 470/23 nm" are the same 24 wavelengths). `==` compares
    /// the three numbers as given.
    pub fn same_wavelengths(&self, other: &SpectralShape) -> bool {
        self.wavelengths() == other.wavelengths()
    }

    /// The wavelengths, nm: `start + i·step` for `i < len − 1`, and `end`
    /// exactly last, as `numpy.linspace` computes them.
    pub fn wavelengths(&self) -> Vec<f64> {
        let n = self.len();
        if n == 1 {
            return vec![self.start];
        }
        let step = (self.end - self.start) / (n - 1) as f64;
        let mut out: Vec<f64> = (0..n).map(|i| i as f64 * step + self.start).collect();
        out[n - 1] = self.end;
        out
    }
}

impl std::fmt::Display for SpectralShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}–{} nm every {} nm",
            self.start, self.end, self.interval
        )
    }
}

/// What a serialised [`SpectralShape`] holds; deserialising goes through
/// [`SpectralShape::new`]'s checks.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct ShapeData {
    start: f64,
    end: f64,
    interval: f64,
}

#[cfg(feature = "serde")]
impl TryFrom<ShapeData> for SpectralShape {
    type Error = Error;

    fn try_from(data: ShapeData) -> Result<Self> {
        SpectralShape::new(data.start, data.end, data.interval)
    }
}

/// The most wavelengths a grid or an extension may hold.
///
/// Ten million: a 1e-4 nm grid over 1000 nm, 80 MB per column of values.
pub(crate) const MAX_SAMPLES: usize = 10_000_000;

/// `numpy.arange(start, stop, step)` for floats: `ceil((stop − start)/step)`
/// values `start + i·δ`, with `δ = (start + step) − start` as numpy computes it.
///
/// Errors when that is more than [`MAX_SAMPLES`] values (a tiny step over a
/// wide span), rather than trying to allocate them.
pub(crate) fn arange(start: f64, stop: f64, step: f64) -> Result<Vec<f64>> {
    let count = ((stop - start) / step).ceil();
    if count.is_nan() || count <= 0.0 {
        return Ok(Vec::new());
    }
    if count > MAX_SAMPLES as f64 {
        return Err(Error::invalid(
            "spectral shape",
            format!(
                "stepping from {start} to {stop} nm every {step} nm takes {count:e} samples; at most {MAX_SAMPLES}"
            ),
        ));
    }
    let delta = (start + step) - start;
    Ok((0..count as usize)
        .map(|i| start + i as f64 * delta)
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cie_full_has_471_wavelengths_ending_at_830() {
        let w = SpectralShape::CIE_FULL.wavelengths();
        assert_eq!(w.len(), 471);
        assert_eq!(w[0], 360.0);
        assert_eq!(w[470], 830.0);
        assert_eq!(w[100], 460.0);
    }

    #[test]
    fn uneven_span_uses_banker_rounded_count_as_numpy() {
        // (20 + 830 - 360) / 20 = 24.5 rounds to 24 (ties to even), so the
        // effective step is 470 / 23.
        let s = SpectralShape::new(360.0, 830.0, 20.0).unwrap();
        assert_eq!(s.len(), 24);
        assert_eq!(s.effective_interval(), 470.0 / 23.0);
        assert_eq!(*s.wavelengths().last().unwrap(), 830.0);
    }

    #[test]
    fn same_wavelengths_compares_the_laid_out_grid() {
        let asked = SpectralShape::new(360.0, 830.0, 20.0).unwrap();
        let effective = SpectralShape::new(360.0, 830.0, asked.effective_interval()).unwrap();
        assert_ne!(asked, effective);
        assert!(asked.same_wavelengths(&effective));
        assert!(!asked.same_wavelengths(&SpectralShape::new(360.0, 830.0, 10.0).unwrap()));
    }

    #[test]
    fn rejects_nan_zero_interval_and_reversed_bounds() {
        assert!(SpectralShape::new(f64::NAN, 830.0, 1.0).is_err());
        assert!(SpectralShape::new(360.0, 830.0, 0.0).is_err());
        assert!(SpectralShape::new(830.0, 360.0, 1.0).is_err());
        assert!(SpectralShape::new(-1.0, 830.0, 1.0).is_err());
        assert!(SpectralShape::new(1.0, 1e9, 1e-3).is_err());
    }

    #[test]
    fn arange_matches_numpy_lengths() {
        assert_eq!(arange(350.0, 360.0, 1.0).unwrap().len(), 10);
        assert_eq!(arange(830.0, 832.0, 5.0).unwrap(), vec![830.0]);
        assert!(arange(360.0, 360.0, 1.0).unwrap().is_empty());
        assert!(arange(1.0, 1e5, f64::EPSILON).is_err());
    }
}
