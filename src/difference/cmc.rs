//! ΔE CMC(l:c), the Colour Measurement Committee's formula (1984).
//!
//! l:c = 2:1 for acceptability (colour-science's default), 1:1 for
//! perceptibility. Not symmetric: the weights come from the reference
//! (first) colour.
//!
//! # References
//! - Clarke, F. J. J., McDonald, R. & Rigg, B. (1984). Modification to the
//!   JPC79 colour-difference formula. *J. Soc. Dyers Colourists* 100(4),
//!   128–132. doi:10.1111/j.1478-4408.1984.tb00969.x

use crate::models::lab::Lab;

/// ΔE CMC(l:c) of `sample` from `reference`; colour-science's
/// `delta_E_CMC(reference, sample, l, c)`.
pub fn delta_e_cmc(reference: Lab, sample: Lab, l: f64, c: f64) -> f64 {
    let c1 = reference.a.hypot(reference.b);
    let c2 = sample.a.hypot(sample.b);
    let s_l = if reference.l < 16.0 {
        0.511
    } else {
        0.040975 * reference.l / (1.0 + 0.01765 * reference.l)
    };
    let s_c = 0.0638 * c1 / (1.0 + 0.0131 * c1) + 0.638;
    let h1 = reference
        .b
        .atan2(reference.a)
        .to_degrees()
        .rem_euclid(360.0);
    let t = if (164.0..=345.0).contains(&h1) {
        0.56 + (0.2 * (h1 + 168.0).to_radians().cos()).abs()
    } else {
        0.36 + (0.4 * (h1 + 35.0).to_radians().cos()).abs()
    };
    let c4 = c1 * c1 * c1 * c1;
    let f = (c4 / (c4 + 1900.0)).sqrt();
    let s_h = s_c * (f * t + 1.0 - f);
    let dl = reference.l - sample.l;
    let dc = c1 - c2;
    let (da, db) = (reference.a - sample.a, reference.b - sample.b);
    let dh2 = da * da + db * db - dc * dc;
    let v1 = dl / (l * s_l);
    let v2 = dc / (c * s_c);
    (v1 * v1 + v2 * v2 + dh2 / (s_h * s_h)).sqrt()
}
