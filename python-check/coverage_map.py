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
# The colourspace and transform arguments: colour's exact names first (the
# constructors, Cat::colour_science_name), any other spelling by the library.
_RGB_ARG = ["RgbSpace::named"] + [f"RgbSpace::{c}" for c in [
    "srgb", "display_p3", "rec2020", "rec709", "dci_p3", "adobe_rgb", "prophoto_rgb", "aces2065_1",
    "acescg", "cie_rgb", "ntsc1953", "smpte_c"]]
_CAT_ARG = ["Cat::from_name", "Cat::colour_science_name"]
_TRANSFER_ARG = ["Transfer::named"]
_METHOD_ARG = ["Method::named"]
MODELS = {
    "XYZ_to_xyY": ["Xyz::to_xyy"],
    "xyY_to_XYZ": ["XyY::to_xyz", "Xyz::to_array"],
    "XYZ_to_xy": ["Xyz::to_xyy"],
    "xy_to_XYZ": ["Xy::to_xyz", "Xyz::to_array"],
    "XYZ_to_Lab": ["lab::xyz_to_lab", "XyzToLab::new", "XyzToLab::f64_to_f64", "Xy::to_xyz"],
    "Lab_to_XYZ": ["lab::lab_to_xyz", "Xy::to_xyz", "Xyz::to_array"],
    "Lab_to_LCHab": ["Lab::to_lch"],
    "LCHab_to_Lab": ["Lch::to_lab"],
    "XYZ_to_Luv": ["luv::xyz_to_luv", "Xy::to_xyz"],
    "Luv_to_XYZ": ["luv::luv_to_xyz", "Xy::to_xyz", "Xyz::to_array"],
    "Luv_to_LCHuv": ["Luv::to_lch"],
    "LCHuv_to_Luv": ["LchUv::to_luv"],
    "Luv_to_uv": ["luv::luv_to_xyz", "Uv1976::from_xyz", "Xy::to_xyz"],
    "xy_to_Luv_uv": ["Uv1976::from_xy"],
    "Luv_uv_to_xy": ["Uv1976::to_xy"],
    "XYZ_to_UCS": [],
    "UCS_to_XYZ": ["Xyz::to_array"],
    "UCS_to_uv": ["Uv1960::from_xyz"],
    "uv_to_UCS": ["ucs::uvy_1960_to_xyz", "Xyz::to_array"],
    "xy_to_UCS_uv": ["Uv1960::from_xy"],
    "UCS_uv_to_xy": ["Uv1960::to_xy"],
    "XYZ_to_CIE1960UCS": ["ucs::xyz_to_uvy_1960"],
    "CIE1960UCS_to_XYZ": ["ucs::uvy_1960_to_xyz", "Xyz::to_array"],
    "XYZ_to_CIE1976UCS": ["ucs::xyz_to_uvl_1976", "Xy::to_xyz"],
    "CIE1976UCS_to_XYZ": ["ucs::uvl_1976_to_xyz", "Xy::to_xyz", "Xyz::to_array"],
    "RGB_to_XYZ": _RGB_ARG + _CAT_ARG + ["RgbTransform::to_xyz", "RgbTransform::to_xyz_under",
                                          "RgbTransform::f64_to_f64", "RgbSpace::xyz_from_rgb_under",
                                          "RgbSpace::xyz_from_rgb", "RgbSpace::decode"],
    "XYZ_to_RGB": _RGB_ARG + _CAT_ARG + ["RgbTransform::from_xyz", "RgbTransform::from_xyz_under",
                                          "RgbTransform::f64_to_f64", "RgbSpace::rgb_from_xyz_under",
                                          "RgbSpace::rgb_from_xyz", "RgbSpace::encode"],
    "sRGB_to_XYZ": _CAT_ARG + ["RgbSpace::srgb", "RgbTransform::to_xyz_under",
                               "RgbTransform::f64_to_f64", "RgbSpace::xyz_from_rgb_under",
                               "RgbSpace::decode"],
    "XYZ_to_sRGB": _CAT_ARG + ["RgbSpace::srgb", "RgbTransform::from_xyz_under",
                               "RgbTransform::f64_to_f64", "RgbSpace::rgb_from_xyz_under",
                               "RgbSpace::encode"],
    "RGB_to_RGB": _RGB_ARG + _CAT_ARG + ["RgbTransform::between", "RgbTransform::f64_to_f64"],
    "matrix_RGB_to_RGB": _RGB_ARG + _CAT_ARG + ["RgbSpace::matrix_to"],
    "normalised_primary_matrix": ["rgb::xyz_from_rgb_primaries"],
    "RGB_to_HSV": ["hsv::rgb_to_hsv"],
    "HSV_to_RGB": ["hsv::hsv_to_rgb"],
    "RGB_to_HSL": ["hsv::rgb_to_hsl"],
    "HSL_to_RGB": ["hsv::hsl_to_rgb"],
    "RGB_to_CMY": ["cmy::rgb_to_cmy"],
    "CMY_to_RGB": ["cmy::cmy_to_rgb"],
    "CMY_to_CMYK": ["cmy::cmy_to_cmyk"],
    "CMYK_to_CMY": ["cmy::cmyk_to_cmy"],
    "RGB_to_YCbCr": ["ycbcr::rgb_to_ycbcr", "LumaWeights::named"],
    "YCbCr_to_RGB": ["ycbcr::ycbcr_to_rgb", "LumaWeights::named"],
    "cctf_encoding": _TRANSFER_ARG + ["Transfer::encode"],
    "cctf_decoding": _TRANSFER_ARG + ["Transfer::decode"],
    "chromatic_adaptation": _CAT_ARG + ["adaptation::dst_from_src", "adaptation::adapt", "Xyz::to_array",
                                        "adaptation::dst_from_src_partial"],
    "chromatic_adaptation_VonKries": _CAT_ARG + ["adaptation::dst_from_src", "adaptation::adapt",
                                                 "Xyz::to_array"],
    "matrix_chromatic_adaptation_VonKries": _CAT_ARG + ["adaptation::dst_from_src"],
    "delta_E": _METHOD_ARG + ["difference::delta_e_many", "difference::delta_e"],
    "delta_E_CIE1976": ["difference::delta_e_many", "cie1976::delta_e_1976"],
    "delta_E_CIE1994": ["difference::delta_e_many", "cie1994::delta_e_1994"],
    "delta_E_CIE2000": ["difference::delta_e_many", "ciede2000::delta_e_2000",
                        "ciede2000::delta_e_2000_weighted"],
    "delta_E_CMC": ["difference::delta_e_many", "cmc::delta_e_cmc"],
    "models.rgb_space": _RGB_ARG + ["RgbSpace::with_derived_matrices", "RgbSpace::primaries",
                                    "RgbSpace::white", "RgbSpace::white_name", "RgbSpace::transfer",
                                    "Transfer::name", "RgbSpace::xyz_from_rgb",
                                    "RgbSpace::rgb_from_xyz"],
    "models.rgb_space_names": ["RgbSpace::names"],
    "models.convert": ["Space::named", "Space::components", "Space::rgb_space", "Converter::new",
                       "Converter::convert", "LumaWeights::named"] + _CAT_ARG,
    "models.RGB_to_YIQ": ["yiq::rgb_to_yiq"],
    "models.YIQ_to_RGB": ["yiq::yiq_to_rgb"],
    "models.matrix_RGB_to_YIQ": ["YiqMatrix::yiq_from_rgb"],
    "models.matrix_YIQ_to_RGB": ["YiqMatrix::rgb_from_yiq"],
    "models.cone_from_xyz": _CAT_ARG + ["Cat::cone_from_xyz"],
    "models.dst_from_src_partial": _CAT_ARG + ["adaptation::dst_from_src_partial"],
    "models.degree_of_adaptation": ["adaptation::degree_of_adaptation"],
    "models.illuminant_xy": ["datasets::illuminant_xy"],
    "models.illuminant_names": ["datasets::illuminant_names"],
    "models.hex_parse": ["hex::parse"],
    "models.hex_format": ["hex::format"],
    "models.uv1960_to_uv1976": ["Uv1960::to_1976"],
    "models.uv1976_to_uv1960": ["Uv1976::to_1960"],
    "models.srgb_to_lab": _RGB_ARG + ["RgbSpace::srgb", "RgbSpace::white", "Xy::to_xyz",
                                      "SrgbToLab::new", "SrgbToLab::with_space",
                                      "SrgbToLab::u8_to_f32", "SrgbToLab::f32_to_f32",
                                      "SrgbToLab::f64_to_f64"],
    "models.xyz_to_lab": ["Xy::to_xyz", "XyzToLab::new", "XyzToLab::f32_to_f32",
                          "XyzToLab::f64_to_f64"],
    "models.rgb_transform": _RGB_ARG + _CAT_ARG + ["RgbTransform::between", "RgbTransform::to_xyz",
                                                   "RgbTransform::from_xyz",
                                                   "RgbTransform::f64_to_f64",
                                                   "RgbTransform::f32_to_f32"],
    "models.rgb_to_hsv": ["bulk::rgb_to_hsv_f32", "bulk::rgb_to_hsv_f64"],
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
