//! Krystek (1985): the Planckian locus in CIE 1960 uv as rational
//! functions of T, for 1,000–15,000 K; the inverse by minimising the uv
//! distance (colour-science minimises with Nelder–Mead from 6,500 K).
//!
//! # References
//! - Krystek, M. (1985). An algorithm to calculate correlated colour
//!   temperature. *Color Research & Application* 10(1), 38–40.
//!   doi:10.1002/col.5080100109

use crate::error::{Error, Result};
use crate::temperature::formulas::{check_near_locus, minimise_in_domain, pair};
use crate::temperature::planck::Uv;

/// The stated domain, K.
pub const DOMAIN_K: (f64, f64) = (1000.0, 15000.0);

/// uv at `cct` (colour-science's `CCT_to_uv_Krystek1985`, which does not
/// check the domain). Errors outside [`DOMAIN_K`], where the rational
/// functions are not fitted to the locus (colour-science evaluates any T).
pub fn uv(cct: f64) -> Result<Uv> {
    if !(DOMAIN_K.0..=DOMAIN_K.1).contains(&cct) {
        return Err(Error::OutOfDomain {
            what: "CCT (K)",
            value: cct,
            min: DOMAIN_K.0,
            max: DOMAIN_K.1,
            method: "Krystek (1985)",
        });
    }
    Ok(formula(cct))
}

fn formula(t: f64) -> Uv {
    let t2 = t * t;
    let u = (0.860117757 + 1.54118254e-4 * t + 1.28641212e-7 * t2)
        / (1.0 + 8.42420235e-4 * t + 7.08145163e-7 * t2);
    let v = (0.317398726 + 4.22806245e-5 * t + 4.20481691e-8 * t2)
        / (1.0 - 2.89741816e-5 * t + 1.61456053e-7 * t2);
    [u, v]
}

/// The CCT whose Krystek uv is nearest `uv`, within [`DOMAIN_K`]. Errors
/// when that nearest point is at an end of the domain (the curve's nearest
/// point lies beyond it) or `uv` is farther than
/// [`crate::temperature::MAX_ABS_DUV`] from the Planckian locus.
pub fn cct(uv: Uv) -> Result<f64> {
    if !(uv[0].is_finite() && uv[1].is_finite()) {
        return Err(Error::invalid("uv", format!("{uv:?} is not finite")));
    }
    check_near_locus(uv, "uv", &pair(uv[0], uv[1]), "Krystek (1985)", None)?;
    minimise_in_domain(
        |t| {
            let p = formula(t);
            (p[0] - uv[0]).hypot(p[1] - uv[1])
        },
        DOMAIN_K,
        "Krystek (1985)",
        "uv",
        &pair(uv[0], uv[1]),
    )
}
