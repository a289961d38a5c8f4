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
use crate::xyz::Xy;

/// CCT of `xy` (colour-science's `xy_to_CCT_McCamy1992`; y = 0.1858 gives
/// n = 0 there, by its "ignore zero" division; here it is an error).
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
    let n = (xy.x - 0.332) / (xy.y - 0.1858);
    Ok(-449.0 * n * n * n + 3525.0 * n * n - 6823.3 * n + 5520.33)
}
