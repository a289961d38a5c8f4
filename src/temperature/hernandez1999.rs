//! Hernández-Andrés, Lee & Romero (1999): CCT from xy by sums of
//! exponentials in n = (x − xe)/(y − ye), with a second set of constants
//! above 50,000 K. Stated for 3,000 K to 800,000 K near the daylight locus;
//! no inverse is defined.
//!
//! # References
//! - Hernández-Andrés, J., Lee, R. L. & Romero, J. (1999). Calculating
//!   correlated color temperatures across the entire gamut of daylight and
//!   skylight chromaticities. *Applied Optics* 38(27), 5703–5709.
//!   doi:10.1364/AO.38.005703

use crate::error::{Error, Result};
use crate::models::ucs::Uv1960;
use crate::temperature::formulas::{check_near_locus, finite_answer, pair};
use crate::xyz::Xy;

/// The stated domain, K: Hernández-Andrés et al. (1999) fit one set of
/// constants for 3,000–50,000 K and a second for 50,000–800,000 K (Table 1),
/// near the locus (|Duv| ≤ [`crate::temperature::MAX_ABS_DUV`]).
pub const DOMAIN_K: (f64, f64) = (3000.0, 800_000.0);

const METHOD: &str = "Hernández-Andrés et al. (1999)";

/// CCT of `xy` (colour-science's `xy_to_CCT_Hernandez1999`). Errors where
/// the point's true CCT (its nearest Planckian point) is outside
/// [`DOMAIN_K`] or it is farther than [`crate::temperature::MAX_ABS_DUV`]
/// from the locus, where colour-science answers with the sums regardless
/// (590 K for a point whose true CCT is 1,499 K).
pub fn cct(xy: Xy) -> Result<f64> {
    if !(xy.x.is_finite() && xy.y.is_finite()) || xy.y == 0.1735 {
        return Err(Error::invalid(
            "xy",
            format!(
                "({}, {}): the method's n needs finite x, y and y ≠ 0.1735",
                xy.x, xy.y
            ),
        ));
    }
    let shown = pair(xy.x, xy.y);
    let uv = Uv1960::from_xy(xy);
    check_near_locus([uv.u, uv.v], "xy", &shown, METHOD, Some(DOMAIN_K))?;
    let n = (xy.x - 0.3366) / (xy.y - 0.1735);
    let cct = -949.86315
        + 6253.80338 * (-n / 0.92159).exp()
        + 28.70599 * (-n / 0.20039).exp()
        + 4e-05 * (-n / 0.07125).exp();
    if cct > 50000.0 {
        let n = (xy.x - 0.3356) / (xy.y - 0.1691);
        return finite_answer(
            36284.48953 + 0.00228 * (-n / 0.07861).exp() + 5.4535e-36 * (-n / 0.01543).exp(),
            &shown,
            METHOD,
        );
    }
    finite_answer(cct, &shown, METHOD)
}
