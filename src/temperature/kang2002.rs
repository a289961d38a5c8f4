//! Kang et al. (2002): xy from CCT by cubics in 1/T (x) and in x (y),
//! for 1,667–25,000 K; the inverse by minimising the xy distance over that
//! range (colour-science minimises with Nelder–Mead from 6,500 K).
//!
//! # References
//! - Kang, B. et al. (2002). Design of advanced color temperature control
//!   system for HDTV applications. *Journal of the Korean Physical Society*
//!   41(6), 865–871.

use crate::error::{Error, Result};
use crate::models::ucs::Uv1960;
use crate::temperature::formulas::{check_near_locus, minimise_in_domain, pair};
use crate::xyz::Xy;

/// The stated domain, K.
pub const DOMAIN_K: (f64, f64) = (1667.0, 25000.0);

/// xy at `cct` (colour-science's `CCT_to_xy_Kang2002`). Errors outside
/// [`DOMAIN_K`] (colour-science warns and extrapolates).
pub fn xy(cct: f64) -> Result<Xy> {
    if !(DOMAIN_K.0..=DOMAIN_K.1).contains(&cct) {
        return Err(Error::OutOfDomain {
            what: "CCT (K)",
            value: cct,
            min: DOMAIN_K.0,
            max: DOMAIN_K.1,
            method: "Kang et al. (2002)",
        });
    }
    Ok(formula(cct))
}

fn formula(t: f64) -> Xy {
    let (t2, t3) = (t * t, t * t * t);
    let x = if t <= 4000.0 {
        -0.2661239e9 / t3 - 0.2343589e6 / t2 + 0.8776956e3 / t + 0.17991
    } else {
        -3.0258469e9 / t3 + 2.1070379e6 / t2 + 0.2226347e3 / t + 0.24039
    };
    let (x2, x3) = (x * x, x * x * x);
    let y = if t <= 2222.0 {
        -1.1063814 * x3 - 1.3481102 * x2 + 2.18555832 * x - 0.20219683
    } else if t <= 4000.0 {
        -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867
    } else {
        3.081758 * x3 - 5.8733867 * x2 + 3.75112997 * x - 0.37001483
    };
    Xy::new(x, y)
}

/// The CCT whose Kang xy is nearest `xy`, within [`DOMAIN_K`]
/// (colour-science's `xy_to_CCT_Kang2002`). Errors when that nearest point
/// is at an end of the domain (the curve's nearest point lies beyond it) or
/// `xy` is farther than [`crate::temperature::MAX_ABS_DUV`] from the
/// Planckian locus.
pub fn cct(xy: Xy) -> Result<f64> {
    if !(xy.x.is_finite() && xy.y.is_finite()) {
        return Err(Error::invalid(
            "xy",
            format!("({}, {}) is not finite", xy.x, xy.y),
        ));
    }
    let uv = Uv1960::from_xy(xy);
    check_near_locus(
        [uv.u, uv.v],
        "xy",
        &pair(xy.x, xy.y),
        "Kang et al. (2002)",
        None,
    )?;
    minimise_in_domain(
        |t| {
            let p = formula(t);
            (p.x - xy.x).hypot(p.y - xy.y)
        },
        DOMAIN_K,
        "Kang et al. (2002)",
        "xy",
        &pair(xy.x, xy.y),
    )
}
