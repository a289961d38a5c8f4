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
    # Spectrum → XYZ. Every call reads its arguments through spectra.rs:
    # spectra by value (Spectrum::new) or by name (Spectrum::named,
    # MultiSpectrum::named), observers by name (Observer::named) or CMFs
    # (Observer::from_cmfs), colour's default observer trimmed to 360–780 nm.
    "sd_to_XYZ": ["colorimetry::sd_to_xyz", "integration::sd_to_xyz_integration",
                  "astm_e308::sd_to_xyz_astm_e308", "gauss_legendre::sd_to_xyz_gauss_legendre",
                  "integration::msds_to_xyz_integration", "quadrature::gauss_legendre",
                  "Weights::new", "Weights::apply", "Observer::named", "Observer::from_cmfs",
                  "Observer::cmfs", "Observer::shape", "MultiSpectrum::trim", "MultiSpectrum::align",
                  "MultiSpectrum::named", "Spectrum::named", "Spectrum::align", "Spectrum::sample"],
    "msds_to_XYZ": ["integration::rows_to_xyz", "integration::msds_to_xyz_integration",
                    "colorimetry::sd_to_xyz", "astm_e308::sd_to_xyz_astm_e308", "Weights::new",
                    "Observer::named", "Observer::from_cmfs", "Observer::cmfs", "Observer::shape",
                    "MultiSpectrum::trim", "MultiSpectrum::align", "MultiSpectrum::to_spectra",
                    "MultiSpectrum::from_spectra", "Spectrum::named", "Spectrum::align"],
    "wavelength_to_XYZ": ["Observer::wavelength_to_xyz", "Observer::named", "Observer::from_cmfs",
                          "MultiSpectrum::trim", "MultiSpectrum::column", "Spectrum::value_at"],
    "planck_law": ["blackbody::planck_law"],
    "sd_blackbody": ["Spectrum::blackbody", "blackbody::blackbody", "SpectralShape::wavelengths"],
    "sd_CIE_illuminant_D_series": ["Spectrum::cie_daylight", "daylight::d_series_from_xy",
                                   "Spectrum::align"],
    "luminous_flux": ["photometry::luminous_flux", "Vision::efficiency_function", "Spectrum::sample",
                      "datasets::find"],
    "luminous_efficiency": ["photometry::luminous_efficiency", "Vision::efficiency_function",
                            "Spectrum::sample", "datasets::find"],
    "luminous_efficacy": ["photometry::luminous_efficacy", "photometry::luminous_efficiency",
                          "Vision::efficiency_function", "datasets::find"],
    "RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs": ["cie_rgb::rgb_cmfs_to_xyz_cmfs", "MultiSpectrum::named"],
    # Spectrum and MultiSpectrum methods.
    "Spectrum.interpolate": ["Spectrum::interpolate", "Interpolator::from_name", "SpectralShape::new"],
    "Spectrum.extrapolate": ["Spectrum::extrapolate", "Extrapolator::from_name"],
    "Spectrum.align": ["Spectrum::align", "Spectrum::interpolate", "Spectrum::extrapolate"],
    "Spectrum.trim": ["Spectrum::trim"],
    "Spectrum.normalise": ["Spectrum::normalise"],
    "Spectrum.arithmetical_operation": ["Spectrum::try_add", "Spectrum::try_sub", "Spectrum::try_mul",
                                        "Spectrum::try_div", "Spectrum::zip_with", "Spectrum::scaled",
                                        "Spectrum::map", "Spectrum::sample"],
    "Spectrum.sample": ["Spectrum::sample"],
    "Spectrum.value_at": ["Spectrum::value_at"],
    "Spectrum.evaluate": ["Spectrum::evaluator", "Evaluator::values"],
    "Spectrum.is_uniform": ["Spectrum::is_regular"],
    "Spectrum.peak": ["Spectrum::peak"],
    "Spectrum.regular_shape": ["Spectrum::shape"],
    "Spectrum.copy": [],
    "MultiSpectrum.interpolate": ["MultiSpectrum::interpolate", "MultiSpectrum::to_spectra",
                                  "MultiSpectrum::from_spectra", "Spectrum::interpolate"],
    "MultiSpectrum.extrapolate": ["MultiSpectrum::extrapolate", "Spectrum::extrapolate"],
    "MultiSpectrum.align": ["MultiSpectrum::align", "Spectrum::align"],
    "MultiSpectrum.trim": ["MultiSpectrum::trim", "Spectrum::trim"],
    "MultiSpectrum.normalise": ["MultiSpectrum::normalise"],
    "MultiSpectrum.column": ["MultiSpectrum::column", "MultiSpectrum::column_by_label"],
    "MultiSpectrum.to_spectra": ["MultiSpectrum::to_spectra"],
    "MultiSpectrum.sample": ["MultiSpectrum::to_spectra", "Spectrum::sample"],
    "MultiSpectrum.copy": [],
    # tristimulus.spectrum.
    "spectrum.dataset": ["datasets::find"],
    "spectrum.datasets": ["datasets::all"],
    "spectrum.read_csv": ["io::read_csv", "io::read_text_file", "io::parse_csv"],
    "spectrum.parse_csv": ["io::parse_csv", "io::is_header_row"],
    "spectrum.gauss_legendre": ["quadrature::gauss_legendre"],
    "spectrum.wyman2013_cmfs": ["wyman2013::cmfs_1931"],
    "spectrum.wyman2013_observer": ["wyman2013::observer", "Observer::cmfs"],
    "spectrum.cie_rgb_primaries": ["cie_rgb::cie_rgb_primaries", "Observer::wavelength_to_xyz",
                                   "Observer::named"],
    "spectrum.xyz_from_cie_rgb_primaries": ["cie_rgb::cie_rgb_primaries", "rgb::xyz_from_rgb_primaries",
                                            "Observer::named"],
    "spectrum.xyz_from_cie_rgb_1931": ["cie_rgb::xyz_from_cie_rgb_1931"],
    "spectrum.cie_rgb_from_xyz_1931": ["cie_rgb::cie_rgb_from_xyz_1931"],
    "spectrum.sd_to_cie_rgb": ["cie_rgb::sd_to_cie_rgb", "datasets::find"],
    "spectrum.spectral_locus": ["Observer::spectral_locus", "Observer::named"],
    "spectrum.spectral_radiance": ["blackbody::spectral_radiance", "blackbody::planck_law"],
    "spectrum.wien_peak_nm": ["blackbody::wien_peak_nm"],
    "spectrum.blackbody_evaluate": ["Blackbody::new", "Blackbody::normalised", "blackbody::planck_law"],
    "spectrum.blackbody_max_value": ["Blackbody::new", "Blackbody::normalised",
                                     "blackbody::wien_peak_nm"],
    "spectrum.densely_sampled": ["DenselySampled::new", "Spectrum::sample"],
    "spectrum.daylight_xy_from_cct": ["daylight::daylight_xy_from_cct", "daylight::daylight_locus_y"],
    "spectrum.d_series_from_cct": ["daylight::d_series_from_cct", "daylight::d_series_from_nominal_cct",
                                   "daylight::d_series_from_xy", "daylight::daylight_xy_from_cct"],
    "spectrum.is_uniform": ["interpolation::is_uniform"],
    "spectrum.cie167_interpolator": ["Interpolator::resolve"],
    "spectrum.WavelengthDensity.pdf": ["WavelengthDensity::pdf"],
    "spectrum.WavelengthDensity.cdf": ["WavelengthDensity::cdf"],
    "spectrum.WavelengthDensity.sample": ["WavelengthDensity::sample"],
    "spectrum.WavelengthDensity.range": ["WavelengthDensity::range"],
    # The library's mixed_with, done in the binding so that the mixture pickles.
    "spectrum.WavelengthDensity.mixed_with": ["WavelengthDensity::tabulated", "WavelengthDensity::pdf",
                                              "WavelengthDensity::range"],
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
