//! BRDF models: evaluation, sampling and albedo (submodule `brdf`).

use pyo3::prelude::*;

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "brdf")?;
    let _ = sub;
    Ok(())
}
