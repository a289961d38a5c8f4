//! Spectral recovery: the Jakob–Hanika 2019 fit and evaluation (submodule `recovery`).

use pyo3::prelude::*;

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "recovery")?;
    let _ = sub;
    Ok(())
}
