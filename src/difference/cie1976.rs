//! ΔE*ab (CIE 1976): the Euclidean distance in CIELAB.
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, 4th ed., §8.3.1. doi:10.25039/TR.015.2018

use crate::models::lab::Lab;

/// ΔE*ab = √(ΔL*² + Δa*² + Δb*²); colour-science's `delta_E_CIE1976`.
pub fn delta_e_1976(lab1: Lab, lab2: Lab) -> f64 {
    let (dl, da, db) = (lab1.l - lab2.l, lab1.a - lab2.a, lab1.b - lab2.b);
    (dl * dl + da * da + db * db).sqrt()
}
