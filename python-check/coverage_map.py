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
    # Top level, colour-science's names (python/src/chromaticity.rs).
    "dominant_wavelength": ["SpectralLocus::new", "SpectralLocus::against",
                            "AgainstWhite::dominant", "AgainstWhite::complementary",
                            "Observer::from_cmfs", "Observer::cie1931_2", "MultiSpectrum::trim"],
    "complementary_wavelength": ["SpectralLocus::new", "SpectralLocus::against",
                                 "AgainstWhite::complementary"],
    "excitation_purity": ["SpectralLocus::new", "SpectralLocus::against",
                          "AgainstWhite::excitation_purity"],
    "colorimetric_purity": ["SpectralLocus::new", "SpectralLocus::against",
                            "AgainstWhite::colorimetric_purity"],
    # tristimulus.chromaticity.
    "chromaticity.SpectralLocus.wavelengths": ["SpectralLocus::wavelengths"],
    "chromaticity.SpectralLocus.points": ["SpectralLocus::points"],
    "chromaticity.SpectralLocus.polygon": ["SpectralLocus::polygon"],
    "chromaticity.SpectralLocus.line_of_purples": ["SpectralLocus::line_of_purples"],
    "chromaticity.SpectralLocus.contains": ["SpectralLocus::contains", "Polygon::contains"],
    "chromaticity.SpectralLocus.check_white": ["SpectralLocus::check_white"],
    "chromaticity.SpectralLocus.dominant": ["SpectralLocus::against", "AgainstWhite::dominant"],
    "chromaticity.SpectralLocus.complementary": ["SpectralLocus::against",
                                                 "AgainstWhite::complementary"],
    "chromaticity.SpectralLocus.excitation_purity": ["SpectralLocus::against",
                                                     "AgainstWhite::excitation_purity"],
    "chromaticity.SpectralLocus.colorimetric_purity": ["SpectralLocus::against",
                                                       "AgainstWhite::colorimetric_purity"],
    "chromaticity.Polygon.vertices": ["Polygon::vertices"],
    "chromaticity.Polygon.area": ["Polygon::area", "Polygon::signed_area"],
    "chromaticity.Polygon.signed_area": ["Polygon::signed_area"],
    "chromaticity.Polygon.is_convex": ["Polygon::is_convex"],
    "chromaticity.Polygon.contains": ["Polygon::contains"],
    "chromaticity.Polygon.clip_to_convex": ["Polygon::clip_to_convex", "Polygon::is_convex"],
    "chromaticity.Polygon.intersection_area": ["Polygon::intersection_area",
                                               "Polygon::clip_to_convex"],
    "chromaticity.Polygon.coverage_by": ["Polygon::coverage_by", "Polygon::intersection_area",
                                         "Polygon::clip_to_convex", "Polygon::is_convex"],
    "chromaticity.clip_to_gamut": ["chromaticity::clip_to_gamut"],
    # Temperature (python/src/temperature.rs).
    "uv_to_CCT": ["ohno2013::cct_duv", "ohno2013::table", "ohno2013::table_temperatures",
                  "ohno2013::cct_duv_refined", "PlanckianLocus::nearest",
                  "PlanckianLocus::cie1931_ohno", "PlanckianLocus::new",
                  "robertson1968::cct_duv", "krystek1985::cct"],
    "CCT_to_uv": ["ohno2013::uv_from_cct_duv", "PlanckianLocus::uv_from",
                  "PlanckianLocus::exact", "PlanckianLocus::exact_with_derivative",
                  "PlanckianLocus::cie1931_ohno", "PlanckianLocus::new",
                  "robertson1968::uv_from_cct_duv", "krystek1985::uv"],
    "xy_to_CCT": ["cie_d::cct", "hernandez1999::cct", "kang2002::cct", "mccamy1992::cct",
                  "Uv1960::from_xy", "PlanckianLocus::nearest"],
    "CCT_to_xy": ["cie_d::xy", "daylight::daylight_xy_from_cct", "kang2002::xy"],
    # tristimulus.radiometry (python/src/radiometry.rs).
    "radiometry.cone": ["solid_angle::cone"],
    "radiometry.triangle": ["solid_angle::triangle"],
    "radiometry.polygon": ["solid_angle::polygon"],
    "radiometry.rectangle": ["solid_angle::rectangle"],
    "radiometry.point_source_irradiance": ["solid_angle::point_source_irradiance"],
    "radiometry.point_source_illuminance": ["solid_angle::point_source_illuminance"],
    "radiometry.disk_irradiance": ["solid_angle::disk_irradiance"],
    "radiometry.sphere_irradiance": ["solid_angle::sphere_irradiance"],
    "radiometry.lambertian_exitance": ["solid_angle::lambertian_exitance"],
    "radiometry.monochromatic": ["spectral::monochromatic"],
    "radiometry.spectral_total": ["Spectral::total"],
    "radiometry.spectral_luminous": ["Spectral::luminous", "photometry::luminous_flux"],
    "radiometry.spectral_luminous_efficacy": ["Spectral::luminous_efficacy"],
    "radiometry.direction": ["hemisphere::direction"],
    "radiometry.sample_cosine": ["hemisphere::sample_cosine"],
    "radiometry.sample_uniform_sphere": ["hemisphere::sample_uniform_sphere"],
    "radiometry.gauss_legendre_product": ["hemisphere::gauss_legendre_product"],
    "radiometry.stratified": ["hemisphere::stratified", "SplitMix64::next_f64",
                              "SplitMix64::next_u64"],
    "radiometry.halton": ["hemisphere::halton", "SplitMix64::next_f64",
                              "SplitMix64::next_u64"],
    "radiometry.cosine_weighted": ["hemisphere::cosine_weighted", "hemisphere::sample_cosine",
                                   "SplitMix64::next_f64"],
    "radiometry.importance_sampled": ["hemisphere::importance_sampled",
                                      "SplitMix64::next_f64"],
}

# -- BRDFs, recovery, render (python/src/brdf.rs, recovery.rs, render.rs)
BRDF = {
}

for _part in (SPECTRA, MODELS, CHROMATICITY, BRDF):
    LIBRARY.update(_part)
