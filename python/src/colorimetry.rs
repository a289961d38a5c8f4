//! Spectrum → XYZ (sd_to_XYZ, msds_to_XYZ), Planck's law and the CIE D series, photometry, datasets, the CIE RGB CMFs, quadrature.

use pyo3::prelude::*;

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // What colour-science lacks: datasets, CSV, quadrature, wavelength densities.
    let sub = crate::submodule(m, "spectrum")?;
    let _ = sub;
    Ok(())
}
