//! The renderer: a Mitsuba XML scene to a numpy array (submodule `render`).
//!
//! `render` does what `tristim render` does between loading the scene and
//! writing the EXR (src/bin/tristim/render.rs), with the same limits, and
//! returns the developed film as float64 arrays instead of 32-bit EXR
//! channels.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyInt, PyString, PyTuple};
use tristimulus::models::rgb::RgbSpace;
use tristimulus::render::film::{self, SpectralBins};
use tristimulus::render::mitsuba;
use tristimulus::render::path::{
    DensityChoice, MAX_DEPTH, MAX_SPP, RenderOptions, Transport, Wavelengths, World,
};

use crate::arrays;
use crate::errors;

const NAME: &str = "render";

/// `threads` takes at most this many per core (the CLI's `--threads` limit).
const MAX_THREADS_PER_CORE: usize = 16;

/// The default spectral bins: 10 nm over the sampled range (the CLI's).
const DEFAULT_BINS: (f64, f64, usize) = (360.0, 830.0, 47);

fn wavelengths_of(
    w: &Bound<'_, PyAny>,
    density: Option<&str>,
) -> PyResult<(Wavelengths, Transport)> {
    let density_choice = match density {
        None | Some("visible") => DensityChoice::Visible,
        Some("emission") => DensityChoice::Emission,
        Some(other) => {
            return Err(errors::invalid(
                NAME,
                format!("density {other:?}: expected visible or emission"),
            ));
        }
    };
    if let Ok(s) = w.cast::<PyString>() {
        let s = s.to_cow()?;
        return match s.as_ref() {
            "adaptive" | "rgb" if density.is_some() => Err(errors::invalid(
                NAME,
                format!(
                    "density: the {s:?} wavelength choice picks its own; give wavelengths=N too"
                ),
            )),
            "adaptive" => Ok((Wavelengths::Adaptive, Transport::Spectral)),
            "rgb" => Ok((Wavelengths::Adaptive, Transport::Rgb)),
            other => Err(errors::invalid(
                NAME,
                format!("wavelengths {other:?}: expected 1, 2, 4, 8, 16, \"adaptive\" or \"rgb\""),
            )),
        };
    }
    if w.is_instance_of::<PyInt>() {
        let n: i64 = w.extract()?;
        return match n {
            1 | 2 | 4 | 8 | 16 => Ok((
                Wavelengths::Fixed {
                    count: n as usize,
                    density: density_choice,
                },
                Transport::Spectral,
            )),
            _ => Err(errors::invalid(
                NAME,
                format!("wavelengths {n}: expected 1, 2, 4, 8, 16, \"adaptive\" or \"rgb\""),
            )),
        };
    }
    Err(errors::invalid(
        NAME,
        "wavelengths: expected 1, 2, 4, 8, 16, \"adaptive\" or \"rgb\"",
    ))
}

fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    py.import("warnings")?.call_method1(
        "warn",
        (message, py.get_type::<pyo3::exceptions::PyUserWarning>(), 2),
    )?;
    Ok(())
}

/// Renders a Mitsuba 3 scene with the library's spectral path tracer and
/// returns the image as float64 numpy arrays.
///
/// ``scene``: the XML file (str or path; OBJ meshes and spectrum files it
/// names are read relative to it). ``spp`` (1 to 2^20, at most 2^32 paths in
/// all) and ``seed`` override the scene's sampler; ``threads`` (1 to 16 × the
/// cores, default all cores) sizes the pool; ``defines`` maps scene
/// parameters to values as ``mitsuba -D NAME=VALUE``; ``wavelengths`` is 1,
/// 2, 4, 8, 16, ``"adaptive"`` (chosen from the lights' spectra and a pilot
/// render) or ``"rgb"`` (render in linear sRGB), with ``density``
/// ``"visible"`` or ``"emission"`` for a fixed count; ``max_film_memory``
/// (bytes, default 4 GiB) bounds the film.
///
/// ``output``: ``"rgb"`` — linear Rec.709 RGB ``(height, width, 3)``, the
/// values ``tristim render`` writes to its EXR's R, G, B (there as 32-bit
/// floats); ``"xyz"`` — CIE 1931 XYZ ``(height, width, 3)`` with Y = 1 for a
/// constant spectral radiance 1 (the CLI's ``--xyz`` channels); or
/// ``"spectral"`` — ``(image, wavelengths)``: the mean spectral radiance over
/// each bin ``(height, width, n_bins)`` and the bins' centres in nm
/// ``(n_bins,)``, bins ``spectral_bins`` = ``(start, end, count)`` (default
/// ``(360, 830, 47)``, 10 nm over the sampled range; the CLI's
/// ``--spectral-exr`` channels). Rows run from the top of the image.
///
/// The GIL is released while the scene loads and renders (it cannot be
/// interrupted). The loader's warnings, paths cut at 1024 segments and
/// dropped non-finite samples are reported by ``warnings.warn``. Raises
/// ValueError for a scene the library refuses (with the file and line),
/// arguments out of range, or a film beyond the memory limit.
///
/// Reference: Mitsuba 3's scene format and ``path`` integrator (Jakob et
/// al. 2022); Veach (1997) for MIS; Fichet, Pacanowski & Wilkie (2021),
/// JCGT 10(3), for the spectral bins' layout.
#[pyfunction]
#[pyo3(signature = (scene, spp=None, seed=None, threads=None, output="rgb", *, wavelengths=None, density=None, spectral_bins=None, defines=None, max_film_memory=None))]
#[allow(clippy::too_many_arguments)]
fn render<'py>(
    py: Python<'py>,
    scene: PathBuf,
    spp: Option<i64>,
    seed: Option<&Bound<'py, PyAny>>,
    threads: Option<i64>,
    output: &str,
    wavelengths: Option<&Bound<'py, PyAny>>,
    density: Option<&str>,
    spectral_bins: Option<(f64, f64, i64)>,
    defines: Option<&Bound<'py, PyDict>>,
    max_film_memory: Option<i64>,
) -> PyResult<Bound<'py, PyAny>> {
    let spectral_out = match output {
        "rgb" | "xyz" => false,
        "spectral" => true,
        other => {
            return Err(errors::invalid(
                NAME,
                format!("output {other:?}: expected \"rgb\", \"xyz\" or \"spectral\""),
            ));
        }
    };
    let bins = match (spectral_bins, spectral_out) {
        (Some(_), false) => {
            return Err(errors::invalid(
                NAME,
                "spectral_bins: bins are for output=\"spectral\"",
            ));
        }
        (b, true) => {
            let (start, end, count) =
                b.unwrap_or((DEFAULT_BINS.0, DEFAULT_BINS.1, DEFAULT_BINS.2 as i64));
            if count < 1 {
                return Err(errors::invalid(
                    NAME,
                    format!("spectral_bins: count {count}; expected at least 1"),
                ));
            }
            Some(
                SpectralBins::new(start, end, count as usize)
                    .map_err(|e| errors::invalid(NAME, format!("spectral_bins: {e}")))?,
            )
        }
        (None, false) => None,
    };
    let spp = match spp {
        None => None,
        Some(s) if s >= 1 && s <= i64::from(MAX_SPP) => Some(s as u32),
        Some(s) => {
            return Err(errors::invalid(
                NAME,
                format!("spp {s}: expected 1 to {MAX_SPP} samples per pixel"),
            ));
        }
    };
    let seed = match seed {
        None => None,
        Some(s) => Some(s.extract::<u64>().map_err(|_| {
            errors::invalid(NAME, "seed: expected a whole number from 0 to 2^64 − 1")
        })?),
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let max_threads = MAX_THREADS_PER_CORE * cores;
    let threads = match threads {
        None => cores,
        Some(t) if t >= 1 && t as u64 <= max_threads as u64 => t as usize,
        Some(t) => {
            return Err(errors::invalid(
                NAME,
                format!(
                    "threads {t}: expected 1 to {max_threads} ({MAX_THREADS_PER_CORE} × the {cores} cores)"
                ),
            ));
        }
    };
    let max_memory = match max_film_memory {
        None => film::DEFAULT_MEMORY_LIMIT,
        Some(m) if m >= 1 => m as u64,
        Some(m) => {
            return Err(errors::invalid(
                NAME,
                format!("max_film_memory {m}: expected a positive number of bytes"),
            ));
        }
    };
    let (wavelengths, transport) = match wavelengths {
        Some(w) => wavelengths_of(w, density)?,
        None => wavelengths_of(&PyString::new(py, "adaptive").into_any(), density)?,
    };
    if transport == Transport::Rgb && spectral_out {
        return Err(errors::invalid(
            NAME,
            "output=\"spectral\": an RGB render has no spectrum; drop wavelengths=\"rgb\"",
        ));
    }
    let mut params = Vec::new();
    if let Some(d) = defines {
        for (k, v) in d.iter() {
            let k: String = k
                .extract()
                .map_err(|_| errors::invalid(NAME, "defines: parameter names must be strings"))?;
            if k.is_empty() {
                return Err(errors::invalid(NAME, "defines: a parameter name is empty"));
            }
            params.push((k, v.str()?.to_cow()?.into_owned()));
        }
    }

    type Rendered = (Vec<f64>, Vec<usize>, Option<Vec<f64>>, Vec<String>);
    let result: Result<Rendered, String> = py.detach(|| {
        let (scene_data, loader_warnings) =
            mitsuba::load_with_params(&scene, &params).map_err(|e| e.to_string())?;
        let mut notes: Vec<String> = loader_warnings.iter().map(|w| w.to_string()).collect();
        let world = World::with_transport(&scene_data, transport).map_err(|e| format!("{}: {e}", scene.display()))?;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| format!("threads {threads}: {e}"))?;
        let options = RenderOptions {
            spp,
            seed,
            progress: None,
            spectral: bins,
            wavelengths,
            max_memory: Some(max_memory),
        };
        let (film, plan) = pool
            .install(|| world.render_reported(&options))
            .map_err(|e| format!("{}: {e}", scene.display()))?;
        if plan.capped_paths > 0 {
            notes.push(format!(
                "{} paths reached the cap of {MAX_DEPTH} segments and were cut there; the image lacks their further light",
                plan.capped_paths
            ));
        }
        if plan.dropped_samples > 0 {
            notes.push(format!(
                "{} samples were not finite and were dropped (as Mitsuba drops them)",
                plan.dropped_samples
            ));
        }
        let (w, h) = film.size();
        match output {
            "rgb" => {
                let srgb = RgbSpace::srgb().with_derived_matrices();
                let v = film.rgb(&srgb).into_iter().flatten().collect();
                Ok((v, vec![h, w, 3], None, notes))
            }
            "xyz" => {
                let v = film.xyz().into_iter().flat_map(|p| [p.x, p.y, p.z]).collect();
                Ok((v, vec![h, w, 3], None, notes))
            }
            _ => {
                if let Some(b) = &bins {
                    let (lo, hi) = plan.density.range();
                    if b.start_nm < lo || b.end_nm > hi {
                        notes.push(format!(
                            "spectral_bins ({}, {}, {}): the render draws wavelengths in {lo}–{hi} nm only; \
                             the bins' parts outside that range hold 0",
                            b.start_nm, b.end_nm, b.count
                        ));
                    }
                }
                let s = film.spectral().ok_or_else(|| "the render kept no spectra (an internal error)".to_string())?;
                let n = s.planes.len();
                let mut v = vec![0.0; w * h * n];
                for (b, plane) in s.planes.iter().enumerate() {
                    for (p, value) in plane.iter().enumerate() {
                        v[p * n + b] = *value;
                    }
                }
                Ok((v, vec![h, w, n], Some(s.centres_nm), notes))
            }
        }
    });
    let (values, shape, centres, notes) = result.map_err(|e| errors::invalid(NAME, e))?;
    for note in &notes {
        warn(py, note)?;
    }
    let image = arrays::from_vec(py, values, &shape)?;
    match centres {
        Some(c) => {
            let n = c.len();
            let c = arrays::from_vec(py, c, &[n])?;
            Ok(PyTuple::new(py, [image, c])?.into_any())
        }
        None => Ok(image),
    }
}

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "render")?;
    sub.add_function(wrap_pyfunction!(render, &sub)?)?;
    sub.add("MAX_SPP", MAX_SPP)?;
    Ok(())
}
