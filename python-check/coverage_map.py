"""The one table from package functions to the library items they call.

The harness records, for every row, the package's C functions its cases
actually entered (``rows.Row.run``); this table maps each of them to the
public library functions (``Type::name`` or ``module::name``, as
``report.public_functions`` names them) that it calls. A recorded function
missing here, or an item here that is not a public library function, fails
the harness's coverage row; public library functions no row reaches are
printed.

Keys: top-level functions by name (``XYZ_to_Lab``), methods as
``Class.method`` (``Spectrum.align``), submodule functions as
``submodule.name`` (``chromaticity.gamut_area``).
"""

LIBRARY = {}

# -- spectra, datasets, colorimetry, photometry (python/src/spectra.rs, colorimetry.rs)
SPECTRA = {
}

# -- colour models, adaptation, difference (python/src/models.rs)
MODELS = {
    "XYZ_to_Lab": ["lab::xyz_to_lab", "XyzToLab::new", "XyzToLab::f64_to_f64", "Xy::to_xyz"],
}

# -- chromaticity, dominant wavelength, temperature, radiometry
#    (python/src/chromaticity.rs, temperature.rs, radiometry.rs)
CHROMATICITY = {
}

# -- BRDFs, recovery, render (python/src/brdf.rs, recovery.rs, render.rs)
BRDF = {
}

for _part in (SPECTRA, MODELS, CHROMATICITY, BRDF):
    LIBRARY.update(_part)
