//! The renderer: a Mitsuba XML scene to a numpy array (submodule `render`).

use pyo3::prelude::*;

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "render")?;
    let _ = sub;
    Ok(())
}
