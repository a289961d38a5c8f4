//! Spectrum → XYZ by Gauss–Legendre quadrature: the integrand R·S·x̄ is
//! evaluated at N nodes over the observer's range (every factor through its
//! own interpolator) and summed with the Gauss weights.
//!
//! Exact for polynomials of degree 2N − 1; the colour-matching functions
//! and measured spectra are far from polynomials near their kinks and
//! spikes, which is what the speed-vs-accuracy chart measures.
//!
//! # References
//! - Golub, G. H. & Welsch, J. H. (1969). Calculation of Gauss quadrature
//!   rules. *Math. Comp.* 23, 221–230 (nodes here by Newton's method on the
//!   Legendre recurrence instead, as in Press et al., *Numerical Recipes*,
//!   3rd ed., §4.6).

use super::{Normalisation, Observer};
use crate::error::{Error, Result};
use crate::spectrum::Spectrum;
use crate::xyz::Xyz;

/// The most nodes [`sd_to_xyz_gauss_legendre`] takes: finding them costs
/// O(N²), and far fewer already resolve every tabulated sample.
pub const MAX_NODES: usize = 4096;

pub use crate::quadrature::gauss_legendre as nodes_and_weights;

/// XYZ of `sample` under `illuminant` (E when `None`) by an `n`-point
/// Gauss–Legendre rule over the observer's range.
pub fn sd_to_xyz_gauss_legendre(
    sample: &Spectrum,
    observer: &Observer,
    illuminant: Option<&Spectrum>,
    n: usize,
    normalisation: Normalisation,
) -> Result<Xyz> {
    if !(1..=MAX_NODES).contains(&n) {
        return Err(Error::invalid(
            "nodes",
            format!("{n} nodes; a Gauss–Legendre rule here takes 1 to {MAX_NODES}"),
        ));
    }
    let w = observer.wavelengths();
    let (a, b) = (w[0], w[w.len() - 1]);
    let rule = nodes_and_weights(n);
    let lambdas: Vec<f64> = rule
        .iter()
        .map(|(x, _)| 0.5 * (b - a) * x + 0.5 * (a + b))
        .collect();
    super::check_inputs(sample, illuminant)?;
    let r = sample.sample(&lambdas)?;
    let s = match illuminant {
        Some(s) => s.sample(&lambdas)?,
        None => vec![1.0; n],
    };
    let cmf: Vec<Vec<f64>> = (0..3)
        .map(|j| observer.cmfs().column(j).and_then(|c| c.sample(&lambdas)))
        .collect::<Result<_>>()?;
    let half = 0.5 * (b - a);
    let (mut x, mut y, mut z, mut norm) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..n {
        let ws = rule[i].1 * half * s[i];
        x += ws * r[i] * cmf[0][i];
        y += ws * r[i] * cmf[1][i];
        z += ws * r[i] * cmf[2][i];
        norm += ws * cmf[1][i];
    }
    let k = match normalisation {
        Normalisation::PerfectDiffuser if norm != 0.0 => 1.0 / norm,
        Normalisation::PerfectDiffuser => {
            return Err(Error::invalid(
                "illuminant",
                "Σ w ȳ S = 0; no luminance to normalise by",
            ));
        }
        Normalisation::Absolute(k) => k,
    };
    super::finite_xyz(Xyz::new(k * x, k * y, k * z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rule_integrates_polynomials_of_degree_2n_minus_1_exactly() {
        for n in [1, 2, 5, 16, 64] {
            let rule = nodes_and_weights(n);
            let total: f64 = rule.iter().map(|(_, w)| w).sum();
            assert!((total - 2.0).abs() < 1e-13, "n = {n}: Σw = {total}");
            // ∫_{-1}^{1} x^(2n−2) dx = 2/(2n−1).
            let d = 2 * n - 2;
            let got: f64 = rule.iter().map(|(x, w)| w * x.powi(d as i32)).sum();
            assert!(
                (got - 2.0 / (d as f64 + 1.0)).abs() < 1e-13,
                "n = {n}: {got}"
            );
        }
    }
}
