//! Correlated colour temperature: uv_to_CCT, CCT_to_uv, xy_to_CCT, CCT_to_xy.

use pyo3::prelude::*;

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let _ = m;
    Ok(())
}
