//! BRDF models: evaluation, sampling and albedo (submodule `brdf`).
//!
//! One Python class per model of `tristimulus::brdf` (Lambert, Oren–Nayar,
//! Phong, Blinn–Phong, the Cook–Torrance microfacet model, Ashikhmin–Shirley,
//! and the mixture of two), each with `eval`, `sample`, `pdf` on arrays of
//! directions and `albedo` through the library's integrators; the Fresnel
//! terms; the microfacet distribution's terms and normal samplers; the
//! classic local shading model; and the hemisphere integrators on a Python
//! integrand. Directions are unit vectors in the local shading frame (normal
//! +z), `(..., 3)`, both pointing away from the surface.

use nalgebra::{Point3, Vector3};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PySlice, PyTuple, PyType};
use rayon::prelude::*;
use tristimulus::brdf::local::{Highlight, LocalModel, PointLight};
use tristimulus::brdf::microfacet::{ALPHA_MAX, ALPHA_MIN, erf_inv as lib_erf_inv};
use tristimulus::brdf::{
    self as lib, AshikhminShirley, BlinnPhong, Brdf, BrdfSample, Distribution, Fresnel, Integrator,
    Lambert, Microfacet, Mixture, OrenNayar, Phong, Smith, adaptive,
};
use tristimulus::radiometry::hemisphere::{self, Estimate, direction};

use crate::arrays::{self, Vectors};
use crate::errors::{self, OrValueError};

/// What `__reduce__` returns: the class and its constructor's arguments.
type Reduced<'py, A> = PyResult<(Bound<'py, PyType>, A)>;

fn v3(s: &[f64]) -> Vector3<f64> {
    Vector3::new(s[0], s[1], s[2])
}

/// Any of this module's models, for a mixture's parts.
#[derive(Debug, Clone)]
enum Model {
    Lambert(Lambert),
    OrenNayar(OrenNayar),
    Phong(Phong),
    BlinnPhong(BlinnPhong),
    Microfacet(Microfacet),
    AshikhminShirley(AshikhminShirley),
    Mixture(Box<Mixture<Model, Model>>),
}

impl Model {
    fn as_brdf(&self) -> &dyn Brdf {
        match self {
            Model::Lambert(b) => b,
            Model::OrenNayar(b) => b,
            Model::Phong(b) => b,
            Model::BlinnPhong(b) => b,
            Model::Microfacet(b) => b,
            Model::AshikhminShirley(b) => b,
            Model::Mixture(b) => b.as_ref(),
        }
    }
}

impl Brdf for Model {
    fn eval(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        self.as_brdf().eval(wo, wi)
    }
    fn sample(&self, wo: Vector3<f64>, u: [f64; 2]) -> Option<BrdfSample> {
        self.as_brdf().sample(wo, u)
    }
    fn pdf(&self, wo: Vector3<f64>, wi: Vector3<f64>) -> f64 {
        self.as_brdf().pdf(wo, wi)
    }
    fn is_reciprocal(&self) -> bool {
        self.as_brdf().is_reciprocal()
    }
    fn sampler_breaks(&self) -> Vec<f64> {
        self.as_brdf().sampler_breaks()
    }
}

/// `a[..., lo:hi]` (a copy) or, with `hi` None, `a[..., lo]`; a Python float
/// when the result has no axes.
fn take<'py>(a: &Bound<'py, PyAny>, lo: usize, hi: Option<usize>) -> PyResult<Bound<'py, PyAny>> {
    let py = a.py();
    let ellipsis = py.Ellipsis().into_bound(py);
    let key = match hi {
        Some(hi) => PyTuple::new(
            py,
            [
                ellipsis,
                PySlice::new(py, lo as isize, hi as isize, 1).into_any(),
            ],
        )?,
        None => PyTuple::new(py, [ellipsis, lo.into_pyobject(py)?.into_any()])?,
    };
    let part = a.get_item(key)?;
    if part.getattr("ndim")?.extract::<usize>()? == 0 {
        let v: f64 = part.call_method0("item")?.extract()?;
        return Ok(PyFloat::new(py, v).into_any());
    }
    part.call_method0("copy")
}

/// Values for each element of `lead`: an array, or a float when `lead` is `()`.
fn scalar_out<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    lead: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    if lead.is_empty() {
        return Ok(PyFloat::new(py, values.first().copied().unwrap_or(f64::NAN)).into_any());
    }
    arrays::from_vec(py, values, lead)
}

fn eval_impl<'py>(
    py: Python<'py>,
    function: &str,
    b: &impl Brdf,
    wo: &Bound<'py, PyAny>,
    wi: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let wo = arrays::vectors(wo, 3, "wo")?;
    let wi = arrays::vectors(wi, 3, "wi")?;
    arrays::map_n(py, function, &[(&wo, "wo"), (&wi, "wi")], None, |a, o| {
        o[0] = b.eval(v3(a[0]), v3(a[1]));
        Ok(())
    })
}

fn pdf_impl<'py>(
    py: Python<'py>,
    function: &str,
    b: &impl Brdf,
    wo: &Bound<'py, PyAny>,
    wi: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let wo = arrays::vectors(wo, 3, "wo")?;
    let wi = arrays::vectors(wi, 3, "wi")?;
    arrays::map_n(py, function, &[(&wo, "wo"), (&wi, "wi")], None, |a, o| {
        o[0] = b.pdf(v3(a[0]), v3(a[1]));
        Ok(())
    })
}

fn sample_impl<'py>(
    py: Python<'py>,
    function: &str,
    b: &impl Brdf,
    wo: &Bound<'py, PyAny>,
    u: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyTuple>> {
    let wo = arrays::vectors(wo, 3, "wo")?;
    let u = arrays::vectors(u, 2, "u")?;
    let all = arrays::map_n(py, function, &[(&wo, "wo"), (&u, "u")], Some(5), |a, o| {
        match b.sample(v3(a[0]), [a[1][0], a[1][1]]) {
            Some(s) => o.copy_from_slice(&[s.wi.x, s.wi.y, s.wi.z, s.value, s.pdf]),
            None => o.copy_from_slice(&[f64::NAN, f64::NAN, f64::NAN, 0.0, 0.0]),
        }
        Ok(())
    })?;
    PyTuple::new(
        py,
        [
            take(&all, 0, Some(3))?,
            take(&all, 3, None)?,
            take(&all, 4, None)?,
        ],
    )
}

/// The integrator of `albedo`'s keyword arguments.
#[allow(clippy::too_many_arguments)]
fn integrator_of(
    function: &str,
    name: &str,
    tolerance: Option<f64>,
    budget: Option<usize>,
    n_theta: Option<usize>,
    n_phi: Option<usize>,
    k: Option<usize>,
    n: Option<usize>,
) -> PyResult<Integrator> {
    let given = [
        ("tolerance", tolerance.is_some()),
        ("budget", budget.is_some()),
        ("n_theta", n_theta.is_some()),
        ("n_phi", n_phi.is_some()),
        ("k", k.is_some()),
        ("n", n.is_some()),
    ];
    let (integrator, takes): (Integrator, &[&str]) = match name {
        "adaptive" => (
            Integrator::Adaptive {
                tolerance: tolerance.unwrap_or(DEFAULT_TOLERANCE),
                budget: budget.unwrap_or(adaptive::DEFAULT_BUDGET),
            },
            &["tolerance", "budget"],
        ),
        "gauss-legendre" => match (n_theta, n_phi) {
            (Some(n_theta), Some(n_phi)) => (
                Integrator::GaussLegendre { n_theta, n_phi },
                &["n_theta", "n_phi"],
            ),
            _ => {
                return Err(errors::invalid(
                    function,
                    "integrator \"gauss-legendre\" needs n_theta and n_phi",
                ));
            }
        },
        "stratified" => match k {
            Some(k) => (Integrator::Stratified { k }, &["k"]),
            None => {
                return Err(errors::invalid(
                    function,
                    "integrator \"stratified\" needs k (strata per axis)",
                ));
            }
        },
        "halton" | "cosine" | "brdf-sampling" => match n {
            Some(n) => (
                match name {
                    "halton" => Integrator::Halton { n },
                    "cosine" => Integrator::CosineWeighted { n },
                    _ => Integrator::BrdfSampling { n },
                },
                &["n"],
            ),
            None => {
                return Err(errors::invalid(
                    function,
                    format!("integrator {name:?} needs n (samples)"),
                ));
            }
        },
        other => {
            return Err(errors::invalid(
                function,
                format!(
                    "unknown integrator {other:?}; expected adaptive, gauss-legendre, stratified, halton, cosine or brdf-sampling"
                ),
            ));
        }
    };
    if let Some((arg, _)) = given.iter().find(|(arg, g)| *g && !takes.contains(arg)) {
        return Err(errors::invalid(
            function,
            format!(
                "{arg} does not apply to the {name:?} integrator (it takes {})",
                takes.join(", ")
            ),
        ));
    }
    Ok(integrator)
}

/// The adaptive integrator's default absolute tolerance.
const DEFAULT_TOLERANCE: f64 = 1e-6;

#[allow(clippy::too_many_arguments)]
fn albedo_impl<'py>(
    py: Python<'py>,
    function: &str,
    b: &impl Brdf,
    theta_o: Option<&Bound<'py, PyAny>>,
    wo: Option<&Bound<'py, PyAny>>,
    integrator: Integrator,
    seed: u64,
) -> PyResult<Bound<'py, PyTuple>> {
    let (lead, directions): (Vec<usize>, Vec<Vector3<f64>>) = match (theta_o, wo) {
        (Some(t), None) => {
            let t = arrays::scalars(t, "theta_o")?;
            (
                t.lead.clone(),
                t.as_slice().iter().map(|&t| direction(t, 0.0)).collect(),
            )
        }
        (None, Some(w)) => {
            let w = arrays::vectors(w, 3, "wo")?;
            (
                w.lead.clone(),
                w.as_slice().chunks_exact(3).map(v3).collect(),
            )
        }
        _ => {
            return Err(errors::invalid(
                function,
                "give theta_o (radians, φ = 0) or wo, not both",
            ));
        }
    };
    let results: Vec<tristimulus::Result<Estimate>> = py.detach(|| {
        directions
            .par_iter()
            .map(|&w| lib::albedo(b, w, integrator, seed))
            .collect()
    });
    let mut values = Vec::with_capacity(results.len());
    let mut errors_ = Vec::with_capacity(results.len());
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(e) => {
                values.push(e.value);
                errors_.push(e.error);
            }
            Err(e) => return Err(crate::arrays::at_element(function, &lead, i, &e)),
        }
    }
    PyTuple::new(
        py,
        [
            scalar_out(py, values, &lead)?,
            scalar_out(py, errors_, &lead)?,
        ],
    )
}

/// The model inside any of this module's BRDF objects.
fn model_of(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Model> {
    if let Ok(b) = obj.cast::<PyLambert>() {
        return Ok(Model::Lambert(b.get().model));
    }
    if let Ok(b) = obj.cast::<PyOrenNayar>() {
        return Ok(Model::OrenNayar(b.get().model));
    }
    if let Ok(b) = obj.cast::<PyPhong>() {
        return Ok(Model::Phong(b.get().model));
    }
    if let Ok(b) = obj.cast::<PyBlinnPhong>() {
        return Ok(Model::BlinnPhong(b.get().model));
    }
    if let Ok(b) = obj.cast::<PyMicrofacet>() {
        return Ok(Model::Microfacet(b.get().model));
    }
    if let Ok(b) = obj.cast::<PyAshikhminShirley>() {
        return Ok(Model::AshikhminShirley(b.get().model));
    }
    if let Ok(b) = obj.cast::<PyMixture>() {
        return Ok(Model::Mixture(Box::new(b.get().model.clone())));
    }
    Err(PyValueError::new_err(format!(
        "Mixture: {what}: expected a BRDF of tristimulus.brdf (Lambert, OrenNayar, Phong, BlinnPhong, \
         Microfacet, AshikhminShirley or Mixture), got {}",
        obj.get_type().name()?
    )))
}

/// The methods every BRDF class has, with the class's own ones.
macro_rules! brdf_class {
    ($ty:ident, $name:literal, { $($extra:tt)* }) => {
        #[pymethods]
        impl $ty {
            $($extra)*

            /// f_r(ωo, ωi) in sr⁻¹, without the cosine.
            ///
            /// ``wo`` (towards the viewer) and ``wi`` (towards the light) are
            /// unit vectors ``(..., 3)`` in the shading frame (normal +z),
            /// broadcast together; a direction at or below the horizon, not
            /// finite or not of unit length (|ω|² within 1e-6 of 1) gives 0.
            /// Returns ``(...)`` (a float for single directions).
            fn eval<'py>(&self, py: Python<'py>, wo: &Bound<'py, PyAny>, wi: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
                eval_impl(py, concat!($name, ".eval"), &self.model, wo, wi)
            }

            /// Draws ωi for ``wo`` from two uniform numbers ``u`` in [0, 1)
            /// (``(..., 2)``, broadcast against ``wo`` ``(..., 3)``).
            ///
            /// Returns ``(wi, value, pdf)``: the direction ``(..., 3)``, f_r
            /// there and its pdf per steradian ``(...)``. A draw that leaves
            /// the hemisphere (or a ``wo`` below it) gives ``wi`` NaN and
            /// value and pdf 0; the Monte Carlo weight is
            /// ``value * wi[..., 2] / pdf`` where ``pdf > 0``.
            fn sample<'py>(&self, py: Python<'py>, wo: &Bound<'py, PyAny>, u: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
                sample_impl(py, concat!($name, ".sample"), &self.model, wo, u)
            }

            /// The pdf per steradian with which ``sample`` draws ``wi`` for
            /// ``wo`` (both ``(..., 3)``, broadcast); 0 below the horizon.
            fn pdf<'py>(&self, py: Python<'py>, wo: &Bound<'py, PyAny>, wi: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
                pdf_impl(py, concat!($name, ".pdf"), &self.model, wo, wi)
            }

            /// The directional albedo ∫ f_r(ωo, ωi) cos θi dωi and its error
            /// estimate, ``(value, error)``.
            ///
            /// ``theta_o``: polar angles of ωo in radians (any shape, φ = 0),
            /// or ``wo=`` unit vectors ``(..., 3)``. ``integrator``:
            /// ``"adaptive"`` (default: adaptive Gauss–Kronrod on the
            /// sampler's unit square to the absolute ``tolerance``, default
            /// 1e-6, at least 1e-12, within ``budget`` evaluations, default
            /// 10⁷; not meeting it is a ValueError giving the best estimate),
            /// ``"gauss-legendre"`` (``n_theta`` × ``n_phi`` product rule; error:
            /// the difference from the half rule), ``"stratified"`` (``k`` ×
            /// ``k`` strata), ``"halton"`` (8 shifts of ``n`` points),
            /// ``"cosine"`` or ``"brdf-sampling"`` (``n`` samples); the Monte
            /// Carlo errors are one standard error, reproducible by ``seed``.
            /// Elements are integrated in parallel with the GIL released.
            /// Raises ValueError for a ωo below the horizon, sizes out of
            /// range or arguments that do not apply to the integrator.
            ///
            /// Reference: Piessens et al. (1983), QUADPACK (qk15); Pharr,
            /// Jakob & Humphreys (2023), PBRT 4th ed. §2.
            #[pyo3(signature = (theta_o=None, *, wo=None, integrator="adaptive", tolerance=None, budget=None, n_theta=None, n_phi=None, k=None, n=None, seed=0))]
            #[allow(clippy::too_many_arguments)]
            fn albedo<'py>(
                &self,
                py: Python<'py>,
                theta_o: Option<&Bound<'py, PyAny>>,
                wo: Option<&Bound<'py, PyAny>>,
                integrator: &str,
                tolerance: Option<f64>,
                budget: Option<usize>,
                n_theta: Option<usize>,
                n_phi: Option<usize>,
                k: Option<usize>,
                n: Option<usize>,
                seed: u64,
            ) -> PyResult<Bound<'py, PyTuple>> {
                const NAME: &str = concat!($name, ".albedo");
                let integrator = integrator_of(NAME, integrator, tolerance, budget, n_theta, n_phi, k, n)?;
                albedo_impl(py, NAME, &self.model, theta_o, wo, integrator, seed)
            }

            /// Whether f_r(ωo, ωi) = f_r(ωi, ωo) (Helmholtz reciprocity).
            fn is_reciprocal(&self) -> bool {
                self.model.is_reciprocal()
            }

            /// The values of u[0] in (0, 1) where ``sample`` switches branch
            /// (a mixture's weights); empty for a sampler continuous in u.
            fn sampler_breaks(&self) -> Vec<f64> {
                self.model.sampler_breaks()
            }
        }
    };
}

/// Lambert's perfectly diffuse reflector, f_r = R/π (albedo R at every angle).
///
/// ``Lambert(reflectance)``: R in [0, 1] (ValueError otherwise). Sampled by
/// the cosine.
#[pyclass(name = "Lambert", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyLambert {
    model: Lambert,
}

brdf_class!(PyLambert, "Lambert", {
    #[new]
    fn py_new(reflectance: f64) -> PyResult<Self> {
        Ok(PyLambert {
            model: Lambert::new(reflectance).or_value_error("Lambert")?,
        })
    }

    /// R.
    fn reflectance(&self) -> f64 {
        self.model.reflectance()
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyType>, (f64,))> {
        Ok((slf.get_type(), (slf.get().model.reflectance(),)))
    }

    fn __repr__(&self) -> String {
        format!("Lambert({})", self.model.reflectance())
    }
});

/// Oren and Nayar's (1994) rough diffuse surface, the qualitative model.
///
/// ``OrenNayar(reflectance, sigma)``: R in [0, 1], facet slope deviation σ ≥ 0
/// in radians (σ = 0 is Lambert). Not exactly energy conserving (see the
/// library's docs). Reference: Oren & Nayar, SIGGRAPH '94, eq. 30.
#[pyclass(name = "OrenNayar", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyOrenNayar {
    model: OrenNayar,
    args: (f64, f64),
}

brdf_class!(PyOrenNayar, "OrenNayar", {
    #[new]
    fn py_new(reflectance: f64, sigma: f64) -> PyResult<Self> {
        Ok(PyOrenNayar {
            model: OrenNayar::new(reflectance, sigma).or_value_error("OrenNayar")?,
            args: (reflectance, sigma),
        })
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyType>, (f64, f64))> {
        Ok((slf.get_type(), slf.get().args))
    }

    fn __repr__(&self) -> String {
        format!("OrenNayar({}, {})", self.args.0, self.args.1)
    }
});

/// Phong's specular lobe about the mirror direction.
///
/// ``Phong(ks, n, normalised=True)``: k_s in [0, 1], exponent n in [0, 1e8].
/// Normalised (``Phong.normalised``, Lafortune & Willems 1994): k_s (n + 2)/(2π)
/// cosⁿα, reciprocal, albedo ≤ k_s. Original (``Phong.original``, Phong 1975):
/// k_s cosⁿα / cos θi, neither reciprocal nor energy conserving.
#[pyclass(name = "Phong", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyPhong {
    model: Phong,
    args: (f64, f64, bool),
}

fn phong(ks: f64, n: f64, normalised: bool) -> PyResult<PyPhong> {
    let model = if normalised {
        Phong::normalised(ks, n)
    } else {
        Phong::original(ks, n)
    };
    Ok(PyPhong {
        model: model.or_value_error("Phong")?,
        args: (ks, n, normalised),
    })
}

brdf_class!(PyPhong, "Phong", {
    #[new]
    #[pyo3(signature = (ks, n, normalised=true))]
    fn py_new(ks: f64, n: f64, normalised: bool) -> PyResult<Self> {
        phong(ks, n, normalised)
    }

    /// Phong's own lobe k_s cosⁿα / cos θi (Phong 1975).
    #[classmethod]
    fn original(_cls: &Bound<'_, PyType>, ks: f64, n: f64) -> PyResult<Self> {
        phong(ks, n, false)
    }

    /// The energy-normalised lobe k_s (n + 2)/(2π) cosⁿα (Lafortune & Willems 1994).
    #[classmethod]
    fn normalised(_cls: &Bound<'_, PyType>, ks: f64, n: f64) -> PyResult<Self> {
        phong(ks, n, true)
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyType>, (f64, f64, bool))> {
        Ok((slf.get_type(), slf.get().args))
    }

    fn __repr__(&self) -> String {
        format!(
            "Phong({}, {}, normalised={})",
            self.args.0,
            self.args.1,
            if self.args.2 { "True" } else { "False" }
        )
    }
});

/// The normalised Blinn–Phong lobe k_s N(n) cosⁿθh (Blinn 1977), with
/// Giesen's exact N(n) = (n + 2)(n + 4)/(8π(2^(−n/2) + n)): albedo k_s at
/// normal incidence.
///
/// ``BlinnPhong(ks, n)``: k_s in [0, 1], n in [0, 1e8].
#[pyclass(name = "BlinnPhong", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyBlinnPhong {
    model: BlinnPhong,
    args: (f64, f64),
}

brdf_class!(PyBlinnPhong, "BlinnPhong", {
    #[new]
    fn py_new(ks: f64, n: f64) -> PyResult<Self> {
        Ok(PyBlinnPhong {
            model: BlinnPhong::new(ks, n).or_value_error("BlinnPhong")?,
            args: (ks, n),
        })
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyType>, (f64, f64))> {
        Ok((slf.get_type(), slf.get().args))
    }

    fn __repr__(&self) -> String {
        format!("BlinnPhong({}, {})", self.args.0, self.args.1)
    }
});

fn distribution_of(function: &str, name: &str) -> PyResult<Distribution> {
    name.parse().or_value_error(function)
}

fn smith_of(function: &str, name: &str) -> PyResult<Smith> {
    match name {
        "height-correlated" => Ok(Smith::HeightCorrelated),
        "separable" => Ok(Smith::Separable),
        other => Err(errors::invalid(
            function,
            format!("unknown smith {other:?}; expected height-correlated or separable"),
        )),
    }
}

fn fresnel_arg(function: &str, obj: Option<&Bound<'_, PyAny>>) -> PyResult<Fresnel> {
    match obj {
        None => Ok(Fresnel::None),
        Some(o) if o.is_none() => Ok(Fresnel::None),
        Some(o) => o.cast::<PyFresnel>().map(|f| f.get().inner).map_err(|_| {
            errors::invalid(
                function,
                "fresnel: expected a tristimulus.brdf.Fresnel or None",
            )
        }),
    }
}

/// The Cook–Torrance microfacet BRDF D G F / (4 cos θo cos θi).
///
/// ``Microfacet(distribution, alpha_x, alpha_y=None, smith="height-correlated",
/// fresnel=None)``: ``distribution`` ``"ggx"`` (Trowbridge–Reitz) or
/// ``"beckmann"``; roughness α_x along +x, α_y along +y in [0, 100] (below
/// 1e-4 raised to it; ``alpha_y=None`` is ``Microfacet.isotropic``); Smith
/// masking ``"height-correlated"`` or ``"separable"``; ``fresnel`` a
/// ``Fresnel`` (None: F = 1). GGX samples visible normals (Heitz 2018),
/// Beckmann D(h) cos θh (Walter et al. 2007).
///
/// References: Cook & Torrance (1982), doi:10.1145/357290.357293; Walter et
/// al. (2007), doi:10.2312/EGWR/EGSR07/195-206; Heitz (2014), JCGT 3(2);
/// Heitz (2018), JCGT 7(4); Jakob (2014), Beckmann visible normals.
#[pyclass(name = "Microfacet", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyMicrofacet {
    model: Microfacet,
    /// (distribution, α_x, α_y as given, smith, fresnel) for pickling.
    distribution: String,
    alpha_x: f64,
    alpha_y: Option<f64>,
    smith: String,
    fresnel: Fresnel,
}

fn microfacet(
    function: &str,
    distribution: &str,
    alpha_x: f64,
    alpha_y: Option<f64>,
    smith: &str,
    fresnel: Fresnel,
) -> PyResult<PyMicrofacet> {
    let d = distribution_of(function, distribution)?;
    let s = smith_of(function, smith)?;
    let model = match alpha_y {
        None => Microfacet::isotropic(d, alpha_x, s, fresnel),
        Some(ay) => Microfacet::new(d, alpha_x, ay, s, fresnel),
    }
    .or_value_error(function)?;
    Ok(PyMicrofacet {
        model,
        distribution: distribution.to_string(),
        alpha_x,
        alpha_y,
        smith: smith.to_string(),
        fresnel,
    })
}

fn map_dirs<'py>(
    py: Python<'py>,
    function: &str,
    w: &Bound<'py, PyAny>,
    name: &str,
    f: impl Fn(Vector3<f64>) -> f64 + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    let w = arrays::vectors(w, 3, name)?;
    arrays::map1(py, function, &w, None, |a, o| {
        o[0] = f(v3(a));
        Ok(())
    })
}

fn map_dir_pairs<'py>(
    py: Python<'py>,
    function: &str,
    a: (&Bound<'py, PyAny>, &str),
    b: (&Bound<'py, PyAny>, &str),
    f: impl Fn(Vector3<f64>, Vector3<f64>) -> f64 + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    let va = arrays::vectors(a.0, 3, a.1)?;
    let vb = arrays::vectors(b.0, 3, b.1)?;
    arrays::map_n(py, function, &[(&va, a.1), (&vb, b.1)], None, |x, o| {
        o[0] = f(v3(x[0]), v3(x[1]));
        Ok(())
    })
}

brdf_class!(PyMicrofacet, "Microfacet", {
    #[new]
    #[pyo3(signature = (distribution, alpha_x, alpha_y=None, smith="height-correlated", fresnel=None))]
    fn py_new(
        distribution: &str,
        alpha_x: f64,
        alpha_y: Option<f64>,
        smith: &str,
        fresnel: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let f = fresnel_arg("Microfacet", fresnel)?;
        microfacet("Microfacet", distribution, alpha_x, alpha_y, smith, f)
    }

    /// The isotropic model, α_x = α_y = ``alpha`` (the library's
    /// ``Microfacet::isotropic``).
    #[classmethod]
    #[pyo3(signature = (distribution, alpha, smith="height-correlated", fresnel=None))]
    fn isotropic(
        _cls: &Bound<'_, PyType>,
        distribution: &str,
        alpha: f64,
        smith: &str,
        fresnel: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let f = fresnel_arg("Microfacet.isotropic", fresnel)?;
        microfacet("Microfacet.isotropic", distribution, alpha, None, smith, f)
    }

    /// The same surface with another Fresnel term.
    fn with_fresnel(&self, fresnel: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let f = fresnel_arg("Microfacet.with_fresnel", fresnel)?;
        Ok(PyMicrofacet {
            model: self
                .model
                .with_fresnel(f)
                .or_value_error("Microfacet.with_fresnel")?,
            distribution: self.distribution.clone(),
            alpha_x: self.alpha_x,
            alpha_y: self.alpha_y,
            smith: self.smith.clone(),
            fresnel: f,
        })
    }

    /// The roughness (α_x, α_y) in use (each at least 1e-4).
    fn alpha(&self) -> (f64, f64) {
        self.model.alpha()
    }

    /// The normal distribution D(h) in sr⁻¹ (∫ D cos θh dωh = 1) at unit
    /// normals ``h`` ``(..., 3)``; 0 at and below the horizon.
    fn d<'py>(&self, py: Python<'py>, h: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dirs(py, "Microfacet.d", h, "h", |h| m.d(h))
    }

    /// Smith's Λ(ω) at unit directions ``w`` ``(..., 3)``: 0 along the
    /// normal, infinite at and below the horizon (named ``lambda_`` since
    /// ``lambda`` is a Python keyword).
    fn lambda_<'py>(&self, py: Python<'py>, w: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dirs(py, "Microfacet.lambda_", w, "w", |w| m.lambda(w))
    }

    /// G₁(ω) = 1/(1 + Λ(ω)) at ``w`` ``(..., 3)``.
    fn g1<'py>(&self, py: Python<'py>, w: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dirs(py, "Microfacet.g1", w, "w", |w| m.g1(w))
    }

    /// G(ωo, ωi) in the model's Smith form (``wo``, ``wi`` ``(..., 3)``,
    /// broadcast).
    fn g<'py>(
        &self,
        py: Python<'py>,
        wo: &Bound<'py, PyAny>,
        wi: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dir_pairs(py, "Microfacet.g", (wo, "wo"), (wi, "wi"), |a, b| m.g(a, b))
    }

    /// The pdf per steradian of ``sample_normal``: D(h) cos θh.
    fn normal_pdf<'py>(
        &self,
        py: Python<'py>,
        h: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dirs(py, "Microfacet.normal_pdf", h, "h", |h| m.normal_pdf(h))
    }

    /// Draws microfacet normals from D(h) cos θh from uniforms ``u``
    /// ``(..., 2)`` in [0, 1); returns ``(..., 3)`` (Walter et al. 2007,
    /// eqs. 28 and 35).
    fn sample_normal<'py>(
        &self,
        py: Python<'py>,
        u: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        let u = arrays::vectors(u, 2, "u")?;
        arrays::map1(py, "Microfacet.sample_normal", &u, Some(3), |a, o| {
            let h = m.sample_normal([a[0], a[1]]);
            o.copy_from_slice(&[h.x, h.y, h.z]);
            Ok(())
        })
    }

    /// The pdf per steradian of ``sample_visible_normal``: G₁(ωo)
    /// max(0, ωo·h) D(h) / cos θo (Heitz & d'Eon 2014, eq. 2).
    fn visible_normal_pdf<'py>(
        &self,
        py: Python<'py>,
        wo: &Bound<'py, PyAny>,
        h: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dir_pairs(
            py,
            "Microfacet.visible_normal_pdf",
            (wo, "wo"),
            (h, "h"),
            |a, b| m.visible_normal_pdf(a, b),
        )
    }

    /// Draws microfacet normals visible from ``wo`` ``(..., 3)`` from uniforms
    /// ``u`` ``(..., 2)``; returns ``(..., 3)`` (GGX: Heitz 2018; Beckmann:
    /// Jakob 2014).
    fn sample_visible_normal<'py>(
        &self,
        py: Python<'py>,
        wo: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        let wo = arrays::vectors(wo, 3, "wo")?;
        let u = arrays::vectors(u, 2, "u")?;
        arrays::map_n(
            py,
            "Microfacet.sample_visible_normal",
            &[(&wo, "wo"), (&u, "u")],
            Some(3),
            |a, o| {
                let h = m.sample_visible_normal(v3(a[0]), [a[1][0], a[1][1]]);
                o.copy_from_slice(&[h.x, h.y, h.z]);
                Ok(())
            },
        )
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let s = slf.get();
        let fresnel = Bound::new(py, PyFresnel { inner: s.fresnel })?;
        let args = (
            s.distribution.clone(),
            s.alpha_x,
            s.alpha_y,
            s.smith.clone(),
            fresnel,
        )
            .into_pyobject(py)?;
        Ok((slf.get_type(), args))
    }

    fn __repr__(&self) -> String {
        let (ax, ay) = self.model.alpha();
        format!(
            "Microfacet({:?}, {ax}, {ay}, smith={:?}, fresnel={})",
            self.distribution,
            self.smith,
            fresnel_repr(&self.fresnel)
        )
    }
});

/// Ashikhmin and Shirley's (2000) anisotropic Phong BRDF: a halfway-vector
/// lobe with Schlick's Fresnel over a matched diffuse term.
///
/// ``AshikhminShirley(rs, rd, nu, nv)``: specular and diffuse reflectances in
/// [0, 1], exponents n_u (along +x) and n_v (along +y) in [0, 1e8].
/// Reference: JGT 5(2), 25–32, doi:10.1080/10867651.2000.10487522.
#[pyclass(
    name = "AshikhminShirley",
    module = "tristimulus._tristimulus.brdf",
    frozen
)]
pub struct PyAshikhminShirley {
    model: AshikhminShirley,
    args: (f64, f64, f64, f64),
}

brdf_class!(PyAshikhminShirley, "AshikhminShirley", {
    #[new]
    fn py_new(rs: f64, rd: f64, nu: f64, nv: f64) -> PyResult<Self> {
        Ok(PyAshikhminShirley {
            model: AshikhminShirley::new(rs, rd, nu, nv).or_value_error("AshikhminShirley")?,
            args: (rs, rd, nu, nv),
        })
    }

    /// The specular term alone at (``wo``, ``wi``) ``(..., 3)``.
    fn specular<'py>(
        &self,
        py: Python<'py>,
        wo: &Bound<'py, PyAny>,
        wi: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dir_pairs(
            py,
            "AshikhminShirley.specular",
            (wo, "wo"),
            (wi, "wi"),
            |a, b| m.specular(a, b),
        )
    }

    /// The diffuse term alone at (``wo``, ``wi``) ``(..., 3)``.
    fn diffuse<'py>(
        &self,
        py: Python<'py>,
        wo: &Bound<'py, PyAny>,
        wi: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = self.model;
        map_dir_pairs(
            py,
            "AshikhminShirley.diffuse",
            (wo, "wo"),
            (wi, "wi"),
            |a, b| m.diffuse(a, b),
        )
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> Reduced<'py, (f64, f64, f64, f64)> {
        Ok((slf.get_type(), slf.get().args))
    }

    fn __repr__(&self) -> String {
        let (a, b, c, d) = self.args;
        format!("AshikhminShirley({a}, {b}, {c}, {d})")
    }
});

/// The sum of two BRDFs, sampling ``a`` with probability ``p_a`` and ``b``
/// otherwise (the pdf is the mixture's).
///
/// ``Mixture(a, b, p_a)``: ``a``, ``b`` any BRDFs of this module; ``p_a``
/// strictly between 0 and 1.
#[pyclass(name = "Mixture", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyMixture {
    model: Mixture<Model, Model>,
    a: Py<PyAny>,
    b: Py<PyAny>,
    p_a: f64,
}

brdf_class!(PyMixture, "Mixture", {
    #[new]
    fn py_new(a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>, p_a: f64) -> PyResult<Self> {
        let ma = model_of(a, "a")?;
        let mb = model_of(b, "b")?;
        Ok(PyMixture {
            model: Mixture::new(ma, mb, p_a).or_value_error("Mixture")?,
            a: a.clone().unbind(),
            b: b.clone().unbind(),
            p_a,
        })
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let s = slf.get();
        let args = (s.a.clone_ref(py), s.b.clone_ref(py), s.p_a).into_pyobject(py)?;
        Ok((slf.get_type(), args))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "Mixture({}, {}, {})",
            self.a.bind(py).repr()?,
            self.b.bind(py).repr()?,
            self.p_a
        ))
    }
});

fn fresnel_repr(f: &Fresnel) -> String {
    match *f {
        Fresnel::None => "Fresnel.none()".to_string(),
        Fresnel::Schlick { f0 } => format!("Fresnel.schlick({f0})"),
        Fresnel::Dielectric { eta } => format!("Fresnel.dielectric({eta})"),
        Fresnel::Conductor { eta, k } => format!("Fresnel.conductor({eta}, {k})"),
    }
}

/// A Fresnel term at one wavelength: none (F = 1), Schlick's approximation,
/// or the exact unpolarised dielectric or conductor reflectance.
///
/// ``Fresnel(kind="none", f0=None, eta=None, k=None)``, or the constructors
/// ``Fresnel.none()``, ``Fresnel.schlick(f0)`` (F₀ in [0, 1]),
/// ``Fresnel.dielectric(eta)`` (relative index n_t/n_i > 0; total internal
/// reflection gives 1) and ``Fresnel.conductor(eta, k)`` (η > 0, κ ≥ 0).
///
/// References: Born & Wolf (1999), Principles of Optics §1.5.2, §14.2;
/// Schlick (1994), doi:10.1111/1467-8659.1330233; PBRT 4th ed. §9.3.
#[pyclass(name = "Fresnel", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyFresnel {
    inner: Fresnel,
}

fn fresnel_new(
    function: &str,
    kind: &str,
    f0: Option<f64>,
    eta: Option<f64>,
    k: Option<f64>,
) -> PyResult<Fresnel> {
    let need = |v: Option<f64>, what: &str| {
        v.ok_or_else(|| errors::invalid(function, format!("a {kind:?} Fresnel term needs {what}")))
    };
    let (f, takes): (Fresnel, &[&str]) = match kind {
        "none" => (Fresnel::None, &[]),
        "schlick" => (
            Fresnel::schlick(need(f0, "f0")?).or_value_error(function)?,
            &["f0"],
        ),
        "dielectric" => (
            Fresnel::dielectric(need(eta, "eta")?).or_value_error(function)?,
            &["eta"],
        ),
        "conductor" => (
            Fresnel::conductor(need(eta, "eta")?, need(k, "k")?).or_value_error(function)?,
            &["eta", "k"],
        ),
        other => {
            return Err(errors::invalid(
                function,
                format!(
                    "unknown Fresnel kind {other:?}; expected none, schlick, dielectric or conductor"
                ),
            ));
        }
    };
    for (name, given) in [
        ("f0", f0.is_some()),
        ("eta", eta.is_some()),
        ("k", k.is_some()),
    ] {
        if given && !takes.contains(&name) {
            return Err(errors::invalid(
                function,
                format!("{name} does not apply to a {kind:?} Fresnel term"),
            ));
        }
    }
    Ok(f)
}

#[pymethods]
impl PyFresnel {
    #[new]
    #[pyo3(signature = (kind="none", f0=None, eta=None, k=None))]
    fn py_new(kind: &str, f0: Option<f64>, eta: Option<f64>, k: Option<f64>) -> PyResult<Self> {
        Ok(PyFresnel {
            inner: fresnel_new("Fresnel", kind, f0, eta, k)?,
        })
    }

    /// F = 1.
    #[classmethod]
    fn none(_cls: &Bound<'_, PyType>) -> Self {
        PyFresnel {
            inner: Fresnel::None,
        }
    }

    /// Schlick's F₀ + (1 − F₀)(1 − cos θ)⁵, F₀ in [0, 1].
    #[classmethod]
    fn schlick(_cls: &Bound<'_, PyType>, f0: f64) -> PyResult<Self> {
        Ok(PyFresnel {
            inner: Fresnel::schlick(f0).or_value_error("Fresnel.schlick")?,
        })
    }

    /// The exact unpolarised reflectance of a dielectric of relative index η > 0.
    #[classmethod]
    fn dielectric(_cls: &Bound<'_, PyType>, eta: f64) -> PyResult<Self> {
        Ok(PyFresnel {
            inner: Fresnel::dielectric(eta).or_value_error("Fresnel.dielectric")?,
        })
    }

    /// The exact unpolarised reflectance of a conductor of index η + iκ.
    #[classmethod]
    fn conductor(_cls: &Bound<'_, PyType>, eta: f64, k: f64) -> PyResult<Self> {
        Ok(PyFresnel {
            inner: Fresnel::conductor(eta, k).or_value_error("Fresnel.conductor")?,
        })
    }

    /// The reflectance at incidence cosines ``cos_theta`` (any shape; clamped
    /// to [0, 1], NaN taken as 0, grazing); in [0, 1].
    fn eval<'py>(
        &self,
        py: Python<'py>,
        cos_theta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let f = self.inner;
        let c = arrays::scalars(cos_theta, "cos_theta")?;
        arrays::map1(py, "Fresnel.eval", &c, None, |a, o| {
            o[0] = f.eval(a[0]);
            Ok(())
        })
    }

    /// ``"none"``, ``"schlick"``, ``"dielectric"`` or ``"conductor"``.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner {
            Fresnel::None => "none",
            Fresnel::Schlick { .. } => "schlick",
            Fresnel::Dielectric { .. } => "dielectric",
            Fresnel::Conductor { .. } => "conductor",
        }
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let args = match slf.get().inner {
            Fresnel::None => ("none", None::<f64>, None::<f64>, None::<f64>),
            Fresnel::Schlick { f0 } => ("schlick", Some(f0), None, None),
            Fresnel::Dielectric { eta } => ("dielectric", None, Some(eta), None),
            Fresnel::Conductor { eta, k } => ("conductor", None, Some(eta), Some(k)),
        }
        .into_pyobject(py)?;
        Ok((slf.get_type(), args))
    }

    fn __repr__(&self) -> String {
        fresnel_repr(&self.inner)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyFresnel>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }
}

fn fresnel_map<'py>(
    py: Python<'py>,
    function: &str,
    cos_theta: &Bound<'py, PyAny>,
    params: &[(&Bound<'py, PyAny>, &str)],
    make: impl Fn(&[f64]) -> tristimulus::Result<Fresnel> + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    let c = arrays::scalars(cos_theta, "cos_theta")?;
    let vs: Vec<Vectors<'py>> = params
        .iter()
        .map(|(o, n)| arrays::scalars(o, n))
        .collect::<PyResult<_>>()?;
    let mut inputs: Vec<(&Vectors<'py>, &str)> = vec![(&c, "cos_theta")];
    for (v, (_, n)) in vs.iter().zip(params) {
        inputs.push((v, n));
    }
    arrays::map_n(py, function, &inputs, None, |a, o| {
        let p: Vec<f64> = a[1..].iter().map(|x| x[0]).collect();
        o[0] = make(&p)?.eval(a[0][0]);
        Ok(())
    })
}

/// Schlick's Fresnel approximation F₀ + (1 − F₀)(1 − cos θ)⁵.
///
/// ``cos_theta`` (clamped to [0, 1]) and ``f0`` (in [0, 1]) of any shapes,
/// broadcast; ValueError for an F₀ outside [0, 1] (with its index).
/// Reference: Schlick (1994), doi:10.1111/1467-8659.1330233.
#[pyfunction]
fn fresnel_schlick<'py>(
    py: Python<'py>,
    cos_theta: &Bound<'py, PyAny>,
    f0: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    fresnel_map(py, "fresnel_schlick", cos_theta, &[(f0, "f0")], |p| {
        Fresnel::schlick(p[0])
    })
}

/// The exact unpolarised Fresnel reflectance of a dielectric interface.
///
/// ``cos_theta`` (on the outside, clamped to [0, 1]) and the relative index
/// ``eta`` = n_t/n_i (> 0; below 1 seen from the denser side, where total
/// internal reflection gives 1), broadcast. Reference: Born & Wolf (1999) §1.5.2.
#[pyfunction]
fn fresnel_dielectric<'py>(
    py: Python<'py>,
    cos_theta: &Bound<'py, PyAny>,
    eta: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    fresnel_map(py, "fresnel_dielectric", cos_theta, &[(eta, "eta")], |p| {
        Fresnel::dielectric(p[0])
    })
}

/// The exact unpolarised Fresnel reflectance of a conductor of complex
/// relative index η + iκ (η > 0, κ ≥ 0), by complex Snell's law.
///
/// ``cos_theta``, ``eta`` and ``k`` of any shapes, broadcast.
/// Reference: Born & Wolf (1999) §14.2; PBRT 4th ed. §9.3.
#[pyfunction]
fn fresnel_conductor<'py>(
    py: Python<'py>,
    cos_theta: &Bound<'py, PyAny>,
    eta: &Bound<'py, PyAny>,
    k: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    fresnel_map(
        py,
        "fresnel_conductor",
        cos_theta,
        &[(eta, "eta"), (k, "k")],
        |p| Fresnel::conductor(p[0], p[1]),
    )
}

/// The inverse error function erf⁻¹(x) for x in [−1, 1] (±inf at ±1, NaN
/// outside), to a few ulps: Giles's (2010) approximation refined by Halley's
/// method (the library's, used by the Beckmann samplers). Any shape.
#[pyfunction]
fn erf_inv<'py>(py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let x = arrays::scalars(x, "x")?;
    arrays::map1(py, "erf_inv", &x, None, |a, o| {
        o[0] = lib_erf_inv(a[0]);
        Ok(())
    })
}

/// ∫ f(ω) dω over the hemisphere above +z, with an error estimate:
/// ``(value, error)``.
///
/// ``f(x, y, z)`` is a Python callable of a unit direction's components
/// returning a float (called once per node or sample, with the GIL held; an
/// exception it raises is re-raised). ``integrator``: ``"gauss-legendre"``
/// (``n_theta`` × ``n_phi`` product rule, each 2–4096; error: the difference
/// from the half rule), ``"stratified"`` (``k`` × ``k`` strata of (cos θ, φ),
/// two samples each; standard error), ``"halton"`` (8 Cranley–Patterson
/// shifts of ``n`` points; standard error of the shifts) or ``"cosine"``
/// (``n`` cosine-weighted samples; standard error); ``seed`` fixes the Monte
/// Carlo streams. A non-finite value of f is a ValueError.
///
/// Reference: PBRT 4th ed. §2.1–2.3, §8.6, §A.5; Cranley & Patterson (1976),
/// doi:10.1137/0713071.
#[pyfunction]
#[pyo3(signature = (f, integrator="gauss-legendre", *, n_theta=None, n_phi=None, k=None, n=None, seed=0))]
#[allow(clippy::too_many_arguments)]
fn hemisphere_integral<'py>(
    py: Python<'py>,
    f: &Bound<'py, PyAny>,
    integrator: &str,
    n_theta: Option<usize>,
    n_phi: Option<usize>,
    k: Option<usize>,
    n: Option<usize>,
    seed: u64,
) -> PyResult<(f64, f64)> {
    const NAME: &str = "hemisphere_integral";
    if !f.is_callable() {
        return Err(errors::invalid(
            NAME,
            "f: expected a callable f(x, y, z) -> float",
        ));
    }
    let integ = integrator_of(NAME, integrator, None, None, n_theta, n_phi, k, n)?;
    let failure: std::cell::RefCell<Option<PyErr>> = std::cell::RefCell::new(None);
    let g = |w: Vector3<f64>| -> f64 {
        if failure.borrow().is_some() {
            return 0.0;
        }
        let r = f.call1((w.x, w.y, w.z)).and_then(|v| v.extract::<f64>());
        match r {
            Ok(v) if v.is_finite() => v,
            Ok(v) => {
                *failure.borrow_mut() = Some(errors::invalid(
                    NAME,
                    format!(
                        "f({}, {}, {}) = {v}; the integrand must be finite",
                        w.x, w.y, w.z
                    ),
                ));
                0.0
            }
            Err(e) => {
                *failure.borrow_mut() = Some(e);
                0.0
            }
        }
    };
    let e = match integ {
        Integrator::GaussLegendre { n_theta, n_phi } => {
            hemisphere::gauss_legendre_product(g, n_theta, n_phi)
        }
        Integrator::Stratified { k } => hemisphere::stratified(g, k, seed),
        Integrator::Halton { n } => hemisphere::halton(g, n, seed),
        Integrator::CosineWeighted { n } => hemisphere::cosine_weighted(g, n, seed),
        _ => {
            return Err(errors::invalid(
                NAME,
                format!(
                    "integrator {integrator:?} needs a BRDF; expected gauss-legendre, stratified, halton or cosine"
                ),
            ));
        }
    };
    if let Some(err) = failure.into_inner() {
        return Err(err);
    }
    let e = e.or_value_error(NAME)?;
    let _ = py;
    Ok((e.value, e.error))
}

/// The classic local illumination model (not a BRDF):
/// I = k_a I_a + Σ f_att I_l (k_d N·L + k_s cosⁿ), f_att = min(1/(c₁ + c₂d + c₃d²), 1).
///
/// ``LocalModel(ambient=0.0, diffuse=1.0, specular=0.0, shininess=1.0,
/// attenuation=(1.0, 0.0, 0.0), highlight="reflection")``: the ambient term
/// k_a I_a, k_d, k_s, the exponent n, (c₁, c₂, c₃), and ``"reflection"``
/// ((R·V)ⁿ, Phong) or ``"halfway"`` ((N·H)ⁿ, Blinn). Every coefficient must
/// be finite and ≥ 0 (checked here by the library's own ``shade``).
///
/// Reference: Foley, van Dam, Feiner & Hughes (1990), Computer Graphics:
/// Principles and Practice, 2nd ed., §16.1 (eq. 16.14–16.16).
#[pyclass(name = "LocalModel", module = "tristimulus._tristimulus.brdf", frozen)]
pub struct PyLocalModel {
    inner: LocalModel,
}

#[pymethods]
impl PyLocalModel {
    #[new]
    #[pyo3(signature = (ambient=0.0, diffuse=1.0, specular=0.0, shininess=1.0, attenuation=(1.0, 0.0, 0.0), highlight="reflection"))]
    fn py_new(
        ambient: f64,
        diffuse: f64,
        specular: f64,
        shininess: f64,
        attenuation: (f64, f64, f64),
        highlight: &str,
    ) -> PyResult<Self> {
        let highlight = match highlight {
            "reflection" => Highlight::Reflection,
            "halfway" => Highlight::Halfway,
            other => {
                return Err(errors::invalid(
                    "LocalModel",
                    format!("unknown highlight {other:?}; expected reflection or halfway"),
                ));
            }
        };
        let inner = LocalModel {
            ambient,
            diffuse,
            specular,
            shininess,
            attenuation: [attenuation.0, attenuation.1, attenuation.2],
            highlight,
        };
        // The library checks the coefficients when shading: once here, lit by nothing.
        inner
            .shade(
                Point3::origin(),
                Vector3::z(),
                Point3::new(0.0, 0.0, 1.0),
                &[],
            )
            .or_value_error("LocalModel")?;
        Ok(PyLocalModel { inner })
    }

    /// I at ``point`` with surface ``normal`` (any non-zero length), seen from
    /// ``eye`` (each ``(..., 3)``, broadcast), lit by ``lights``: rows
    /// ``[x, y, z, intensity]``, ``(n, 4)`` (or one light ``(4,)``), the same
    /// lights for every point. Returns ``(...)``. ValueError (with the index)
    /// for a zero normal, an eye or a light on the point, or a light intensity
    /// that is not finite.
    fn shade<'py>(
        &self,
        py: Python<'py>,
        point: &Bound<'py, PyAny>,
        normal: &Bound<'py, PyAny>,
        eye: &Bound<'py, PyAny>,
        lights: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        const NAME: &str = "LocalModel.shade";
        let l = arrays::vectors(lights, 4, "lights")?;
        if l.lead.len() > 1 {
            return Err(errors::invalid(
                NAME,
                "lights: expected rows [x, y, z, intensity], shape (n, 4)",
            ));
        }
        let lights: Vec<PointLight> = l
            .as_slice()
            .chunks_exact(4)
            .map(|r| PointLight {
                position: Point3::new(r[0], r[1], r[2]),
                intensity: r[3],
            })
            .collect();
        let p = arrays::vectors(point, 3, "point")?;
        let n = arrays::vectors(normal, 3, "normal")?;
        let e = arrays::vectors(eye, 3, "eye")?;
        let model = self.inner;
        arrays::map_n(
            py,
            NAME,
            &[(&p, "point"), (&n, "normal"), (&e, "eye")],
            None,
            |a, o| {
                o[0] = model.shade(
                    Point3::new(a[0][0], a[0][1], a[0][2]),
                    v3(a[1]),
                    Point3::new(a[2][0], a[2][1], a[2][2]),
                    &lights,
                )?;
                Ok(())
            },
        )
    }

    /// f_att = min(1/(c₁ + c₂ d + c₃ d²), 1) at distances ``d`` (any shape).
    fn attenuation_at<'py>(
        &self,
        py: Python<'py>,
        d: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let model = self.inner;
        let d = arrays::scalars(d, "d")?;
        arrays::map1(py, "LocalModel.attenuation_at", &d, None, |a, o| {
            o[0] = model.attenuation_at(a[0]);
            Ok(())
        })
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let m = slf.get().inner;
        let highlight = match m.highlight {
            Highlight::Reflection => "reflection",
            Highlight::Halfway => "halfway",
        };
        let [c1, c2, c3] = m.attenuation;
        let args = (
            m.ambient,
            m.diffuse,
            m.specular,
            m.shininess,
            (c1, c2, c3),
            highlight,
        )
            .into_pyobject(py)?;
        Ok((slf.get_type(), args))
    }
}

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "brdf")?;
    sub.add_class::<PyLambert>()?;
    sub.add_class::<PyOrenNayar>()?;
    sub.add_class::<PyPhong>()?;
    sub.add_class::<PyBlinnPhong>()?;
    sub.add_class::<PyMicrofacet>()?;
    sub.add_class::<PyAshikhminShirley>()?;
    sub.add_class::<PyMixture>()?;
    sub.add_class::<PyFresnel>()?;
    sub.add_class::<PyLocalModel>()?;
    sub.add_function(wrap_pyfunction!(fresnel_schlick, &sub)?)?;
    sub.add_function(wrap_pyfunction!(fresnel_dielectric, &sub)?)?;
    sub.add_function(wrap_pyfunction!(fresnel_conductor, &sub)?)?;
    sub.add_function(wrap_pyfunction!(erf_inv, &sub)?)?;
    sub.add_function(wrap_pyfunction!(hemisphere_integral, &sub)?)?;
    sub.add("ALPHA_MIN", ALPHA_MIN)?;
    sub.add("ALPHA_MAX", ALPHA_MAX)?;
    sub.add("MIN_TOLERANCE", adaptive::MIN_TOLERANCE)?;
    sub.add("DEFAULT_BUDGET", adaptive::DEFAULT_BUDGET)?;
    Ok(())
}
