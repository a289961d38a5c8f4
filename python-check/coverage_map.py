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
#    The Brdf trait's eval/sample/pdf are not `pub fn` items (report.py counts
#    inherent methods), so a model's eval maps to the public functions that
#    its eval reaches; albedo maps to the integrators it dispatches to.
_ALBEDO = ["brdf::albedo", "brdf::reflected_radiance", "hemisphere::direction",
           "hemisphere::gauss_legendre_product", "hemisphere::stratified", "hemisphere::halton",
           "hemisphere::cosine_weighted", "hemisphere::importance_sampled",
           "adaptive::reflected_radiance", "adaptive::integrate_square"]
_MICROFACET = ["Microfacet::new", "Microfacet::d", "Microfacet::g", "Microfacet::lambda",
               "Microfacet::g1", "Fresnel::eval", "Fresnel::validate", "brdf::halfway"]
BRDF = {
    "brdf.Lambert.eval": ["Lambert::new"],
    "brdf.Lambert.albedo": ["Lambert::new", *_ALBEDO],
    "brdf.Lambert.sample": ["Lambert::new", "hemisphere::sample_cosine"],
    "brdf.Lambert.pdf": ["Lambert::new"],
    "brdf.Lambert.reflectance": ["Lambert::reflectance"],
    "brdf.OrenNayar.eval": ["OrenNayar::new"],
    "brdf.OrenNayar.albedo": ["OrenNayar::new", "hemisphere::sample_cosine", *_ALBEDO],
    "brdf.Phong.eval": ["Phong::normalised", "brdf::reflect"],
    "brdf.Phong.original": ["Phong::original"],
    "brdf.Phong.normalised": ["Phong::normalised"],
    "brdf.Phong.albedo": ["Phong::normalised", "brdf::reflect", "brdf::orthonormal_basis", *_ALBEDO],
    "brdf.BlinnPhong.eval": ["BlinnPhong::new", "brdf::halfway"],
    "brdf.BlinnPhong.albedo": ["BlinnPhong::new", "brdf::halfway", "brdf::reflect_about",
                               "brdf::orthonormal_basis", *_ALBEDO],
    "brdf.Microfacet.eval": _MICROFACET,
    "brdf.Microfacet.albedo": [*_MICROFACET, "Microfacet::sample_visible_normal",
                               "Microfacet::sample_normal", "Microfacet::visible_normal_pdf",
                               "Microfacet::normal_pdf", "microfacet::erf_inv",
                               "brdf::reflect_about", *_ALBEDO],
    "brdf.Microfacet.isotropic": ["Microfacet::isotropic", "Microfacet::new"],
    "brdf.Microfacet.with_fresnel": ["Microfacet::with_fresnel"],
    "brdf.Microfacet.alpha": ["Microfacet::alpha"],
    "brdf.Microfacet.d": ["Microfacet::d"],
    "brdf.Microfacet.lambda_": ["Microfacet::lambda"],
    "brdf.Microfacet.g1": ["Microfacet::g1", "Microfacet::lambda"],
    "brdf.Microfacet.g": ["Microfacet::g", "Microfacet::g1", "Microfacet::lambda"],
    "brdf.Microfacet.normal_pdf": ["Microfacet::normal_pdf", "Microfacet::d"],
    "brdf.Microfacet.sample_normal": ["Microfacet::sample_normal"],
    "brdf.Microfacet.visible_normal_pdf": ["Microfacet::visible_normal_pdf", "Microfacet::g1",
                                           "Microfacet::d"],
    "brdf.Microfacet.sample_visible_normal": ["Microfacet::sample_visible_normal",
                                              "microfacet::erf_inv"],
    "brdf.AshikhminShirley.eval": ["AshikhminShirley::new", "AshikhminShirley::specular",
                                   "AshikhminShirley::diffuse"],
    "brdf.AshikhminShirley.albedo": ["AshikhminShirley::new", "AshikhminShirley::specular",
                                     "AshikhminShirley::diffuse", "hemisphere::sample_cosine",
                                     *_ALBEDO],
    "brdf.AshikhminShirley.specular": ["AshikhminShirley::specular"],
    "brdf.AshikhminShirley.diffuse": ["AshikhminShirley::diffuse"],
    "brdf.Mixture.eval": ["Mixture::new"],
    "brdf.Mixture.albedo": ["Mixture::new", *_ALBEDO],
    "brdf.Fresnel.none": [],
    "brdf.Fresnel.schlick": ["Fresnel::schlick"],
    "brdf.Fresnel.dielectric": ["Fresnel::dielectric"],
    "brdf.Fresnel.conductor": ["Fresnel::conductor"],
    "brdf.Fresnel.eval": ["Fresnel::eval"],
    "brdf.fresnel_schlick": ["Fresnel::schlick", "Fresnel::eval"],
    "brdf.fresnel_dielectric": ["Fresnel::dielectric", "Fresnel::eval"],
    "brdf.fresnel_conductor": ["Fresnel::conductor", "Fresnel::eval"],
    "brdf.erf_inv": ["microfacet::erf_inv"],
    "brdf.hemisphere_integral": ["hemisphere::gauss_legendre_product", "hemisphere::stratified",
                                 "hemisphere::halton", "hemisphere::cosine_weighted",
                                 "hemisphere::sample_cosine", "SplitMix64::next_f64"],
    "brdf.LocalModel.shade": ["LocalModel::shade", "LocalModel::attenuation_at"],
    "brdf.LocalModel.attenuation_at": ["LocalModel::attenuation_at"],
    "radiometry.spectral_luminous": ["Spectral::luminous", "Spectral::total",
                                     "Spectral::luminous_efficacy", "photometry::luminous_flux"],
    "recovery.Fitter.cie1931_d65": ["Fitter::cie1931_d65"],
    "recovery.Fitter.fit": ["Fitter::fit"],
    "recovery.Fitter.fit_rgb": ["Fitter::fit_rgb", "Fitter::fit", "RgbSpace::named",
                                "RgbSpace::primaries", "rgb::xyz_from_rgb_primaries",
                                "SigmoidPolynomial::constant"],
    "recovery.Fitter.white": ["Fitter::white"],
    "recovery.Fitter.xyz_of": ["Fitter::xyz_of"],
    "recovery.SigmoidPolynomial.constant": ["SigmoidPolynomial::constant"],
    "recovery.SigmoidPolynomial.eval": ["SigmoidPolynomial::eval"],
    "recovery.SigmoidPolynomial.max_value": ["SigmoidPolynomial::max_value"],
    "recovery.SigmoidPolynomial.to_spectrum": ["SigmoidPolynomial::to_spectrum",
                                               "SigmoidPolynomial::eval"],
    **{f"brdf.{cls}.{method}": [f"{lib}::new" if lib != "Phong" else "Phong::normalised",
                                *extra]
       for cls, lib, extra in [
           ("Lambert", "Lambert", ["hemisphere::sample_cosine"]),
           ("OrenNayar", "OrenNayar", ["hemisphere::sample_cosine"]),
           ("Phong", "Phong", ["brdf::reflect", "brdf::orthonormal_basis"]),
           ("BlinnPhong", "BlinnPhong", ["brdf::halfway", "brdf::reflect_about",
                                         "brdf::orthonormal_basis"]),
           ("Microfacet", "Microfacet", ["Microfacet::sample_visible_normal",
                                         "Microfacet::sample_normal",
                                         "Microfacet::visible_normal_pdf",
                                         "Microfacet::normal_pdf", "brdf::reflect_about",
                                         "brdf::halfway"]),
           ("AshikhminShirley", "AshikhminShirley", ["hemisphere::sample_cosine",
                                                     "brdf::halfway", "brdf::reflect_about"]),
           ("Mixture", "Mixture", [])]
       for method in ("sample", "pdf", "is_reciprocal", "sampler_breaks")},
    "render.render": ["mitsuba::load_with_params", "World::with_transport",
                      "World::render_reported", "World::check_limits", "World::plan",
                      "Film::rgb", "Film::xyz", "Film::spectral", "Film::size",
                      "SpectralBins::new", "RgbSpace::srgb", "RgbSpace::with_derived_matrices"],
}

for _part in (SPECTRA, MODELS, CHROMATICITY, BRDF):
    LIBRARY.update(_part)
