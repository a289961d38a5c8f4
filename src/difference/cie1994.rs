//! ΔE*94 (CIE 1994), for graphic arts and for textiles.
//!
//! ```text
//! ΔE94 = √((ΔL/(k_L S_L))² + (ΔC/(k_C S_C))² + (ΔH/(k_H S_H))²)
//! S_L = 1, S_C = 1 + K₁ C₁, S_H = 1 + K₂ C₁
//! graphic arts: k_L = 1, K₁ = 0.045, K₂ = 0.015;  textiles: k_L = 2, K₁ = 0.048, K₂ = 0.014
//! ```
//!
//! Not symmetric: C₁ is the reference (first) colour's chroma. ΔH² =
//! Δa² + Δb² − ΔC², taken as 0 where rounding makes it negative.
//!
//! # References
//! - CIE 116-1995 *Industrial colour-difference evaluation*.

use crate::models::lab::Lab;

/// The application a ΔE*94 is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Application {
    /// k_L = 1, K₁ = 0.045, K₂ = 0.015.
    #[default]
    GraphicArts,
    /// k_L = 2, K₁ = 0.048, K₂ = 0.014.
    Textiles,
}

/// ΔE*94 of `sample` from `reference`; colour-science's
/// `delta_E_CIE1994(reference, sample, textiles=...)`.
pub fn delta_e_1994(reference: Lab, sample: Lab, application: Application) -> f64 {
    let (k_l, k1, k2) = match application {
        Application::GraphicArts => (1.0, 0.045, 0.015),
        Application::Textiles => (2.0, 0.048, 0.014),
    };
    let c1 = reference.a.hypot(reference.b);
    let c2 = sample.a.hypot(sample.b);
    let s_c = 1.0 + k1 * c1;
    let s_h = 1.0 + k2 * c1;
    let dl = reference.l - sample.l;
    let dc = c1 - c2;
    let (da, db) = (reference.a - sample.a, reference.b - sample.b);
    let radical = da * da + db * db - dc * dc;
    let dh = if radical > 0.0 { radical.sqrt() } else { 0.0 };
    let (l, c, h) = (dl / k_l, dc / s_c, dh / s_h);
    (l * l + c * c + h * h).sqrt()
}
