//! Chromaticity geometry: dominant and complementary wavelength and purity (top level, colour's names); gamuts, the spectral locus and clipping (submodule `chromaticity`).

use pyo3::prelude::*;

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "chromaticity")?;
    let _ = sub;
    Ok(())
}
