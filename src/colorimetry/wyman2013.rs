//! The multi-lobe analytic fit to the CIE 1931 2° colour-matching functions
//! of Wyman, Sloan & Shirley (2013): sums of piecewise Gaussians
//! `g(λ; μ, τ₁, τ₂) = exp(−½ ((λ − μ) τ)²)`, τ = τ₁ below μ and τ₂ above.
//!
//! # References
//! - Wyman, C., Sloan, P.-P. & Shirley, P. (2013). Simple analytic
//!   approximations to the CIE XYZ color matching functions. *Journal of
//!   Computer Graphics Techniques* 2(2), 1–11, Eq. 2 (the multi-lobe fit,
//!   with inverse widths τ in nm⁻¹ as published).

use super::Observer;
use crate::error::Result;
use crate::spectrum::{MultiSpectrum, SpectralShape};
use crate::xyz::Xyz;

#[inline]
fn g(lambda: f64, mu: f64, tau_below: f64, tau_above: f64) -> f64 {
    let t = (lambda - mu) * if lambda < mu { tau_below } else { tau_above };
    (-0.5 * t * t).exp()
}

/// x̄, ȳ, z̄ of the fit at `lambda_nm`.
pub fn cmfs_1931(lambda_nm: f64) -> Xyz {
    let l = lambda_nm;
    Xyz::new(
        1.056 * g(l, 599.8, 0.0264, 0.0323) + 0.362 * g(l, 442.0, 0.0624, 0.0374)
            - 0.065 * g(l, 501.1, 0.0490, 0.0382),
        0.821 * g(l, 568.8, 0.0213, 0.0247) + 0.286 * g(l, 530.9, 0.0613, 0.0322),
        1.217 * g(l, 437.0, 0.0845, 0.0278) + 0.681 * g(l, 459.0, 0.0385, 0.0725),
    )
}

/// An observer tabulating the fit on `shape` (regular).
pub fn observer(shape: SpectralShape) -> Result<Observer> {
    let w = shape.wavelengths();
    let v: Vec<Xyz> = w.iter().map(|&l| cmfs_1931(l)).collect();
    let columns = vec![
        v.iter().map(|c| c.x).collect(),
        v.iter().map(|c| c.y).collect(),
        v.iter().map(|c| c.z).collect(),
    ];
    let labels = vec!["x_bar".into(), "y_bar".into(), "z_bar".into()];
    Observer::from_cmfs("wyman2013", MultiSpectrum::new(w, columns, labels)?)
}
