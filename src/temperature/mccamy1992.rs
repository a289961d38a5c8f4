//! McCamy (1992): CCT from xy by a cubic in n = (x − 0.3320)/(y − 0.1858).
//! Accurate to a few kelvin near the locus between about 2,000 and
//! 12,500 K; far from the locus or outside that range it is wrong by up to
//! tens of thousands of kelvin (chart two). No inverse is defined (the
//! formula is not a bijection).
//!
//! # References
//! - McCamy, C. S. (1992). Correlated color temperature as an explicit
//!   function of chromaticity coordinates. *Color Research & Application*
//!   17(2), 142–144. doi:10.1002/col.5080170211

use crate::error::{Error, Result};
use crate::models::ucs::Uv1960;
use crate::temperature::formulas::{check_near_locus, finite_answer, pair};
use crate::xyz::Xy;

/// The stated domain, K: McCamy (1992) fits the cubic to the isotemperature
/// lines from 2,000 to 12,500 K (and only near the locus: |Duv| ≤
/// [`crate::temperature::MAX_ABS_DUV`]).
pub const DOMAIN_K: (f64, f64) = (2000.0, 12500.0);

/// CCT of `xy` (colour-science's `xy_to_CCT_McCamy1992`; y = 0.1858 gives
/// n = 0 there, by its "ignore zero" division; here it is an error).
/// Errors where the point's true CCT (its nearest Planckian point) is
/// outside [`DOMAIN_K`] or it is farther than
/// [`crate::temperature::MAX_ABS_DUV`] from the locus, where colour-science
/// answers with the cubic regardless.
pub fn cct(xy: Xy) -> Result<f64> {
    if !(xy.x.is_finite() && xy.y.is_finite()) || xy.y == 0.1858 {
        return Err(Error::invalid(
            "xy",
            format!(
                "({}, {}): McCamy's n needs finite x, y and y ≠ 0.1858",
                xy.x, xy.y
            ),
        ));
    }
    let shown = pair(xy.x, xy.y);
    let uv = Uv1960::from_xy(xy);
    check_near_locus([uv.u, uv.v], "xy", &shown, METHOD, Some(DOMAIN_K))?;
    let n = (xy.x - 0.332) / (xy.y - 0.1858);
    finite_answer(
        -449.0 * n * n * n + 3525.0 * n * n - 6823.3 * n + 5520.33,
        &shown,
        METHOD,
    )
}

const METHOD: &str = "McCamy (1992)";
