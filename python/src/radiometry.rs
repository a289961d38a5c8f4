//! Radiometric quantities: solid angles, irradiance (submodule `radiometry`).

use pyo3::prelude::*;

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "radiometry")?;
    let _ = sub;
    Ok(())
}
