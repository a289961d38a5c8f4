//! The CIE daylight locus: xy of the D-series illuminant at a CCT (CIE 015,
//! 4,000–25,000 K; [`crate::spectrum::daylight::daylight_xy_from_cct`]) and
//! its inverse by minimising the xy distance (colour-science's
//! `xy_to_CCT_CIE_D` minimises with Nelder–Mead from 6,500 K).
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, 4th ed., §4.1.2. doi:10.25039/TR.015.2018

use crate::error::{Error, Result};
use crate::models::ucs::Uv1960;
use crate::spectrum::daylight::{DAYLIGHT_CCT_DOMAIN, daylight_xy_from_cct};
use crate::temperature::formulas::{check_near_locus, minimise_in_domain, pair};
use crate::xyz::Xy;

/// xy of daylight at `cct` (errors outside 4,000–25,000 K).
pub fn xy(cct: f64) -> Result<Xy> {
    daylight_xy_from_cct(cct)
}

/// The CCT whose daylight xy is nearest `xy`, within 4,000–25,000 K; an
/// error when the nearest point lies beyond that range or `xy` is farther
/// than [`crate::temperature::MAX_ABS_DUV`] from the Planckian locus.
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
        "CIE daylight locus (CIE 015)",
        None,
    )?;
    minimise_in_domain(
        |t| match daylight_xy_from_cct(t) {
            Ok(p) => (p.x - xy.x).hypot(p.y - xy.y),
            Err(_) => f64::INFINITY,
        },
        DAYLIGHT_CCT_DOMAIN,
        "CIE daylight locus (CIE 015)",
        "xy",
        &pair(xy.x, xy.y),
    )
}
