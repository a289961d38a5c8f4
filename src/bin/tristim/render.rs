//! `tristim render SCENE.xml -o OUT.exr [--xyz] [--spectral-exr FILE.exr]
//! [--spectral-range START:END:STEP] [--preview FILE.png [--exposure EV]]`:
//! renders a Mitsuba 3 scene with the library's spectral path tracer.
//!
//! - `OUT.exr` holds linear Rec.709 RGB (as Mitsuba's `hdrfilm` with
//!   `pixel_format="rgb"`) in channels R, G, B, 32-bit float, with the
//!   Rec.709/D65 `chromaticities` attribute; `--xyz` adds channels X, Y, Z:
//!   CIE 1931 XYZ with Y = 1 for a constant spectral radiance 1 (the film's
//!   own values, of which RGB is a linear transform).
//! - `--spectral-exr FILE.exr` also writes the image's spectra in the layout
//!   of Fichet, Pacanowski & Wilkie (2021), "An OpenEXR layout for spectral
//!   images", *JCGT* 10(3), 1–18 (<https://jcgt.org/published/0010/03/01/>):
//!   one float channel per wavelength bin named `S0.` + its centre in nm
//!   with six decimals and a comma (`S0.365,000000nm`; S0 is the emissive,
//!   unpolarised Stokes component), the attributes `spectralLayoutVersion`
//!   = `1.0` and `emissiveUnits` = `W.m^-2.sr^-1`, and, as the layout
//!   recommends and its reference code, pbrt-v4 and Mitsuba 3 do, the same
//!   R, G, B channels as `OUT.exr` for viewers that do not read spectra.
//!   A bin holds the mean spectral radiance over the bin (per nm, in the
//!   scene's units: W·m⁻²·sr⁻¹·nm⁻¹ for a scene given in them), an unbiased
//!   estimate made from the same samples as the RGB (see
//!   `tristimulus::render::film`); wavelengths outside the bins are in the
//!   RGB only. Bins beyond the range the render draws wavelengths from
//!   (360–830 nm) hold 0 there, and the command warns of it.
//! - `--spectral-range START:END:STEP` (nm, STEP the bins' width; or the
//!   older `--spectral-bins START:END:COUNT`; default `360:830:10`): 47 bins
//!   of 10 nm over 360–830 nm, the range the renderer draws wavelengths from
//!   (pbrt-v4's visible density) and the range of the CIE 1931 tables, so
//!   that every sampled wavelength is binned, and 10 nm, the interval of
//!   the CIE's and ASTM E308's abridged tables.
//! - `--preview FILE.png`: an 8-bit sRGB PNG for a quick look, tone-mapped
//!   by exposure then clamp: each linear Rec.709 channel is multiplied by
//!   2^EV (`--exposure`, default 0), clamped to [0, 1] (NaN to 0), encoded
//!   with the sRGB transfer function (IEC 61966-2-1) and rounded to 8 bits.
//! - Limits, each checked before the scene is rendered (usage errors,
//!   exit 2): `--spp` from 1 to 2^20 and at most 2^32 paths in all
//!   (pixels × spp; `tristimulus::render::path::MAX_PATHS`, some hours of
//!   rendering); `--threads` from 1 to 16 × the cores; the film, its tiles
//!   in flight and the images written within `--max-film-memory` (default
//!   4 GiB; the error gives the bytes needed, counted from what the film
//!   and each output store per pixel). Paths end at 1024 segments whatever
//!   the scene's `max_depth` (a warning says when the cap cut any), and an
//!   image with a pixel that is not finite or beyond a 32-bit float is an
//!   error (exit 1), never written.
//! - A progress bar (tiles done, time elapsed and an estimate of the time
//!   left) on stderr when stderr is a terminal, unless `--quiet`.
//! - Every file is written only after rendering, each to `.NAME.tmp-PID`
//!   beside it; when all are complete they are renamed over their names.
//!   An error or an interruption during the render leaves no file; on an
//!   error while writing, or SIGINT, SIGTERM or SIGHUP, the temporary files
//!   are removed. As every output of `tristim` (see `output.rs`): a
//!   symbolic link is written through to its target (never replaced), a
//!   FIFO or character device is written through, and a directory, block
//!   device or socket is refused.
//! - `OUT` and `--spectral-exr` must end in `.exr` and `--preview` in
//!   `.png` (the format is not guessed from the name); the outputs must be
//!   three different files, none of them the scene or a file it loads (its
//!   OBJ meshes and `<spectrum filename=...>` files), compared by device
//!   and inode, so not through another name or a link either.

use std::io::IsTerminal;
use std::path::PathBuf;

use clap::Args;
use exr::image::{AnyChannel, AnyChannels, AnyImage, FlatSamples, Image, Layer, Levels};
use exr::meta::attribute::{AttributeValue, Chromaticities, Text};
use exr::prelude::{Encoding, ImageAttributes, IntegerBounds, LayerAttributes, SmallVec, Vec2};
use indicatif::{ProgressBar, ProgressStyle};
use resvg::tiny_skia;
use tristimulus::models::rgb::RgbSpace;
use tristimulus::render::film::{self, Film, SpectralBins, format_bytes};
use tristimulus::render::mitsuba;
use tristimulus::render::path::{
    DensityChoice, MAX_DEPTH, MAX_PATHS, MAX_SPP, RenderOptions, Transport, Wavelengths, World,
};

use crate::CliError;
use crate::image::rgb_chromaticities_of;
use crate::output::{self, Output, Staged, has_extension};

/// The default `--spectral-bins`: 10 nm bins over the sampled range.
const DEFAULT_BINS: &str = "360:830:47";

/// The Fichet et al. (2021) layout version this writes.
const SPECTRAL_LAYOUT_VERSION: &str = "1.0";

/// The layout's unit of emissive (radiance) channels.
const EMISSIVE_UNITS: &str = "W.m^-2.sr^-1";

/// How `render` writes its files, for `--help`.
const OUTPUTS_HELP: &str = "Outputs: -o and --spectral-exr must end in .exr and --preview in \
    .png, and be three different files, none of them the scene or a file it loads (its OBJ \
    meshes and spectrum files). Each is written to .NAME.tmp-PID beside it and renamed over it \
    when all are complete (removed on an error or an interrupt); a symbolic link is written \
    through to its target, a FIFO or character device is written through, and a directory, \
    block device or socket is refused.

Examples:
  tristim render cbox.xml -o cbox.exr --spp 64
  tristim render cbox.xml -o cbox.exr --preview cbox.png --exposure 1
  tristim render cbox.xml -o cbox.exr --spectral-exr cbox-spectral.exr --spectral-range 400:700:10";

#[derive(Debug, Args)]
#[command(after_help = OUTPUTS_HELP)]
pub struct RenderArgs {
    /// The Mitsuba 3 scene (XML).
    scene: PathBuf,
    /// The OpenEXR file to write, FILE.exr (linear Rec.709 R, G, B); not the
    /// scene or a file it loads. A link is written through to its target, a
    /// FIFO or character device written through.
    #[arg(short = 'o', long = "output", value_name = "FILE.exr")]
    output: PathBuf,
    /// Samples per pixel (overrides the scene's sampler).
    #[arg(long)]
    spp: Option<u32>,
    /// Seed of the sample streams (overrides the scene's).
    #[arg(long)]
    seed: Option<u64>,
    /// Worker threads, 1 to 16 × the cores (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// The most memory the film, its tiles and the images written may
    /// take: bytes, or a number with KiB, MiB, GiB or TiB [default: 4GiB].
    #[arg(long, value_name = "SIZE", allow_hyphen_values = true)]
    max_film_memory: Option<String>,
    /// Scene parameters NAME=VALUE, as `mitsuba -D`.
    #[arg(short = 'D', value_name = "NAME=VALUE")]
    define: Vec<String>,
    /// Also write CIE XYZ channels X, Y, Z into OUT.
    #[arg(long)]
    xyz: bool,
    /// Also write a spectral OpenEXR (Fichet et al. 2021 layout: channels
    /// S0.CENTREnm such as S0.365,000000nm, plus R, G, B).
    #[arg(long, value_name = "FILE.exr")]
    spectral_exr: Option<PathBuf>,
    /// The spectral EXR's bins as START:END:STEP in nm, STEP the width of
    /// a bin, which must divide END − START [default: 360:830:10, 47 bins
    /// over the sampled range].
    #[arg(
        long,
        value_name = "START:END:STEP",
        allow_hyphen_values = true,
        conflicts_with = "spectral_bins"
    )]
    spectral_range: Option<String>,
    /// The spectral EXR's bins by their number, START:END:COUNT in nm (the
    /// older form: 360:830:47 is --spectral-range 360:830:10).
    #[arg(long, value_name = "START:END:COUNT", allow_hyphen_values = true)]
    spectral_bins: Option<String>,
    /// Also write a tone-mapped 8-bit sRGB PNG (exposure, then clamp).
    #[arg(long, value_name = "FILE.png")]
    preview: Option<PathBuf>,
    /// The preview's exposure in stops: linear RGB × 2^EV before clamping.
    #[arg(
        long,
        value_name = "EV",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    exposure: f64,
    /// Wavelengths per path: 1, 2, 4, 8 or 16, or `adaptive` (chosen from
    /// the scene's light spectra and a pilot render; see render::plan), or
    /// `rgb` to render in linear sRGB instead of spectrally.
    #[arg(long, default_value = "adaptive")]
    wavelengths: String,
    /// The density a fixed number of wavelengths is drawn from: `visible`
    /// (pbrt-v4's and Mitsuba 3's) or `emission` (the scene's lights times
    /// the CMFs, with a defensive share of the visible one).
    #[arg(long)]
    density: Option<String>,
    /// No progress bar, and no note of the wavelength plan.
    #[arg(short = 'q', long)]
    quiet: bool,
}

/// The wavelength choice of `--wavelengths` and `--density`.
fn wavelengths_of(count: &str, density: Option<&str>) -> Result<Wavelengths, CliError> {
    let density = match density {
        None | Some("visible") => DensityChoice::Visible,
        Some("emission") => DensityChoice::Emission,
        Some(other) => {
            return Err(CliError::Usage(format!(
                "--density {other:?}: expected visible or emission"
            )));
        }
    };
    match count {
        "adaptive" | "rgb" => Ok(Wavelengths::Adaptive),
        n => match n.parse::<usize>() {
            Ok(count @ (1 | 2 | 4 | 8 | 16)) => Ok(Wavelengths::Fixed { count, density }),
            _ => Err(CliError::Usage(format!(
                "--wavelengths {n:?}: expected 1, 2, 4, 8, 16, adaptive or rgb"
            ))),
        },
    }
}

pub fn run(a: RenderArgs) -> Result<(), CliError> {
    // Check every argument and destination before the (long) render.
    let output = Output::new(&a.output, "-o")?;
    let spectral_exr = a
        .spectral_exr
        .as_deref()
        .map(|p| Output::new(p, "--spectral-exr"))
        .transpose()?;
    let preview = a
        .preview
        .as_deref()
        .map(|p| Output::new(p, "--preview"))
        .transpose()?;
    distinct_outputs(&[Some(&output), spectral_exr.as_ref(), preview.as_ref()])?;
    if !a.exposure.is_finite() {
        return Err(CliError::Usage(format!(
            "--exposure {}: expected a finite number of stops",
            a.exposure
        )));
    }
    let given = match (&a.spectral_range, &a.spectral_bins) {
        (Some(r), _) => Some(("--spectral-range", r)),
        (None, Some(b)) => Some(("--spectral-bins", b)),
        (None, None) => None,
    };
    let bins = match (given, &spectral_exr) {
        (Some((flag, b)), None) => {
            return Err(CliError::Usage(format!(
                "{flag} {b}: bins are for the spectral image; add --spectral-exr FILE.exr"
            )));
        }
        (Some(("--spectral-range", r)), Some(_)) => Some(parse_bin_range(r)?),
        (Some((_, b)), Some(_)) => Some(parse_bins(b)?),
        (None, Some(_)) => Some(parse_bins(DEFAULT_BINS)?),
        (None, None) => None,
    };
    let params = a
        .define
        .iter()
        .map(|d| match d.split_once('=') {
            Some((k, v)) if !k.is_empty() => Ok((k.to_string(), v.to_string())),
            _ => Err(CliError::Usage(format!("-D {d:?}: expected NAME=VALUE"))),
        })
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(spp) = a.spp {
        if spp == 0 || spp > MAX_SPP {
            return Err(CliError::Usage(format!(
                "--spp {spp}: expected 1 to {MAX_SPP} samples per pixel"
            )));
        }
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let max_threads = MAX_THREADS_PER_CORE * cores;
    if let Some(t) = a.threads {
        if t == 0 || t > max_threads {
            return Err(CliError::Usage(format!(
                "--threads {t}: expected 1 to {max_threads} ({MAX_THREADS_PER_CORE} × the {cores} cores)"
            )));
        }
    }
    let max_memory = match &a.max_film_memory {
        Some(text) => parse_bytes(text)?,
        None => film::DEFAULT_MEMORY_LIMIT,
    };
    if a.wavelengths == "adaptive" && a.density.is_some() {
        return Err(CliError::Usage(
            "--density: the adaptive choice picks its own density; give --wavelengths N too".into(),
        ));
    }
    let transport = if a.wavelengths == "rgb" {
        if a.density.is_some() {
            return Err(CliError::Usage(
                "--density: an RGB render draws no wavelengths; give --wavelengths N too".into(),
            ));
        }
        if spectral_exr.is_some() {
            return Err(CliError::Usage(
                "--spectral-exr: an RGB render has no spectrum to write; drop --wavelengths rgb"
                    .into(),
            ));
        }
        Transport::Rgb
    } else {
        Transport::Spectral
    };
    let wavelengths = wavelengths_of(&a.wavelengths, a.density.as_deref())?;
    let (scene, warnings) = mitsuba::load_with_params(&a.scene, &params)?;
    refuse_inputs(
        &[Some(&output), spectral_exr.as_ref(), preview.as_ref()],
        &a.scene,
        &scene.input_files(),
    )?;
    for w in warnings {
        eprintln!("tristim: warning: {w}");
    }
    let threads = a.threads.unwrap_or(cores);
    let (width, height) = (
        scene.sensor.film.width as usize,
        scene.sensor.film.height as usize,
    );
    let spp = a.spp.unwrap_or(scene.sensor.sample_count);
    let paths = (width as u64 * height as u64).saturating_mul(u64::from(spp));
    if paths > MAX_PATHS {
        return Err(CliError::Usage(format!(
            "--spp {spp}: {width} × {height} pixels at {spp} samples is {paths} paths; a render \
             traces at most 2^32 ({MAX_PATHS}, some hours); lower --spp or the film size"
        )));
    }
    let need = command_bytes(
        width,
        height,
        scene.sensor.film.filter,
        bins.map_or(0, |b| b.count),
        threads,
        a.xyz,
        preview.is_some(),
    );
    if need > max_memory {
        return Err(CliError::Usage(format!(
            "film {width} × {height} {} needs {} ({need} bytes: its accumulators, tiles in \
             flight on {threads} threads and the images written); the limit is {} \
             (--max-film-memory; or lower -D/--spectral-bins)",
            match bins {
                Some(b) => format!("with {} spectral bins", b.count),
                None => "without spectral bins".to_string(),
            },
            format_bytes(need),
            format_bytes(max_memory)
        )));
    }
    // What the scene holds (its materials, lights and the files they load)
    // is data.
    let world = World::with_transport(&scene, transport)
        .map_err(|e| CliError::Data(format!("{}: {e}", a.scene.display())))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| CliError::Usage(format!("--threads {threads}: {e}")))?;

    let bar = progress_bar(a.quiet);
    let report = |done: usize, total: usize| {
        if done == 0 {
            bar.set_length(total as u64);
            bar.reset_eta();
        } else {
            bar.inc(1);
        }
    };
    let options = RenderOptions {
        spp: a.spp,
        seed: a.seed,
        progress: Some(&report),
        spectral: bins,
        wavelengths,
        max_memory: Some(max_memory),
    };
    let started = std::time::Instant::now();
    let rendered = pool.install(|| world.render_reported(&options));
    let seconds = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let (film, plan) =
        rendered.map_err(|e| CliError::Data(format!("{}: {e}", a.scene.display())))?;
    if plan.capped_paths > 0 {
        eprintln!(
            "tristim: warning: {} paths reached the cap of {MAX_DEPTH} segments and were cut \
             there (the scene's max_depth and rr_depth let them go on); the image lacks their \
             further light",
            plan.capped_paths
        );
    }
    if plan.dropped_samples > 0 {
        eprintln!(
            "tristim: warning: {} samples were not finite and were dropped (as Mitsuba drops \
             them); a point or spot light almost touching a surface, or an emitter near the \
             limit of 1e30, is the likely cause",
            plan.dropped_samples
        );
    }
    if !a.quiet {
        let mut note = if transport == Transport::Rgb {
            "tristim: rendering in linear sRGB (three channels per path)".to_string()
        } else {
            format!(
                "tristim: {} wavelengths per path from the {} density",
                plan.wavelengths, plan.density_name
            )
        };
        if let Some(s2) = plan.pilot_noise {
            note += &format!(" (adaptive: pilot noise {s2:.3}");
            if let Some(v) = plan.spectral_variance {
                note += &format!(", spectral variance {v:.4}");
            }
            note += ")";
        }
        eprintln!("{note}");
        // The render alone (plan, pilot and paths; not loading or writing),
        // which python-check/render_compare.py times against mi.render.
        eprintln!("tristim: rendered in {seconds:.3} s");
    }
    if let Some(b) = &bins {
        // Wavelengths outside the density's range are never drawn, so a
        // bin there stays 0 and one across its edge is short.
        let (lo, hi) = plan.density.range();
        if b.start_nm < lo || b.end_nm > hi {
            eprintln!(
                "tristim: warning: --spectral-bins {}:{}:{}: the render draws wavelengths in \
                 {lo}–{hi} nm only; the bins' parts outside that range hold 0",
                b.start_nm, b.end_nm, b.count
            );
        }
    }

    // Every file complete on disk first, then all renamed.
    let srgb = RgbSpace::srgb().with_derived_matrices();
    let rgb = film.rgb(&srgb);
    check_fits_f32(&film, &rgb)?;
    let mut staged: Vec<Staged<'_>> = Vec::new();
    staged.push(output.stage_exr(&rgb_exr(&film, &rgb, &srgb, a.xyz), |_| {})?);
    if let Some(out) = &spectral_exr {
        staged.push(out.stage_exr(&spectral_image(&film, &rgb, &srgb)?, |_| {})?);
    }
    if let Some(out) = &preview {
        staged.push(out.stage_bytes(&preview_png(&film, &rgb, a.exposure)?)?);
    }
    for s in staged {
        s.commit()?;
    }
    Ok(())
}

/// `--threads` takes at most this many threads per core: more only add
/// start-up time (each thread's stack) and contention.
const MAX_THREADS_PER_CORE: usize = 16;

/// The largest magnitude a 32-bit float EXR channel holds.
const F32_MAX: f64 = f32::MAX as f64;

/// The bytes the command holds at its peak for a film of `width` ×
/// `height` with `bins` spectral bins (0: no --spectral-exr): the library's
/// render ([`film::render_bytes`]), or, while the outputs are made, the
/// film's accumulators ([`film::film_bytes`]), the developed RGB (3 f64)
/// and the larger of OUT's channels (3 f32, and with --xyz the film's XYZ,
/// 3 f64, and 3 f32 more), the spectral image's (the library's planes,
/// `bins` f64, then `bins` + 3 f32) and the preview's (4 bytes, and as
/// many for the PNG's pixmap), per pixel.
fn command_bytes(
    width: usize,
    height: usize,
    filter: tristimulus::render::scene::Filter,
    bins: usize,
    threads: usize,
    xyz: bool,
    preview: bool,
) -> u64 {
    let render = film::render_bytes(width, height, filter, bins, threads);
    let out = 12 + if xyz { 24 + 12 } else { 0 };
    let spectral = if bins > 0 { 12 * bins as u64 + 12 } else { 0 };
    let png = if preview { 8 } else { 0 };
    let per_pixel = 24u64.saturating_add(out.max(spectral).max(png));
    let pixels = (width as u64).saturating_mul(height as u64);
    let writing =
        film::film_bytes(width, height, bins).saturating_add(pixels.saturating_mul(per_pixel));
    render.max(writing)
}

/// `--max-film-memory SIZE`: bytes, or a number with a binary unit.
fn parse_bytes(text: &str) -> Result<u64, CliError> {
    let bad = |why: &str| {
        CliError::Usage(format!(
            "--max-film-memory {text}: {why}; expected bytes or a number with KiB, MiB, GiB or \
             TiB, as 4GiB"
        ))
    };
    let t = text.trim();
    let split = t
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(t.len());
    let (number, unit) = t.split_at(split);
    let scale: u64 = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "b" => 1,
        "kib" => 1 << 10,
        "mib" => 1 << 20,
        "gib" => 1 << 30,
        "tib" => 1 << 40,
        _ => return Err(bad("unknown unit")),
    };
    let v: f64 = number.parse().map_err(|_| bad("not a number"))?;
    let bytes = v * scale as f64;
    if !(bytes >= 1.0 && bytes < u64::MAX as f64) {
        return Err(bad("out of range"));
    }
    Ok(bytes as u64)
}

/// An error (exit 1) naming how many pixels a 32-bit float image cannot
/// hold: a developed value (X, Y, Z, R, G, B or a spectral bin) that is
/// not finite or beyond f32's range; nothing is written then.
fn check_fits_f32(film: &Film, rgb: &[[f64; 3]]) -> Result<(), CliError> {
    let mask = film.beyond_mask(F32_MAX);
    let bad = mask
        .iter()
        .zip(rgb)
        .filter(|(m, p)| **m || p.iter().any(|c| c.is_nan() || c.abs() > F32_MAX))
        .count();
    if bad > 0 {
        return Err(CliError::Data(format!(
            "{bad} of {} pixels are not finite or beyond a 32-bit float (3.4e38) and nothing was \
             written; the likely cause is an emitter far too bright or light concentrated by a \
             degenerate shape",
            rgb.len()
        )));
    }
    Ok(())
}

/// `START:END:COUNT` in nm, checked by the library.
fn parse_bins(text: &str) -> Result<SpectralBins, CliError> {
    let bad = |why: String| {
        CliError::Usage(format!(
            "--spectral-bins {text}: {why}; expected START:END:COUNT in nm, as {DEFAULT_BINS}"
        ))
    };
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let [start, end, count] = parts[..] else {
        return Err(bad(format!("{} fields", parts.len())));
    };
    let number = |s: &str, what: &str| {
        s.parse::<f64>()
            .map_err(|_| bad(format!("{what} {s:?} is not a number")))
    };
    let (start, end) = (number(start, "START")?, number(end, "END")?);
    let count = count
        .parse::<usize>()
        .map_err(|_| bad(format!("COUNT {count:?} is not a whole number")))?;
    SpectralBins::new(start, end, count).map_err(|e| bad(e.to_string()))
}

/// `START:END:STEP` in nm, STEP the bins' width: the same bins as
/// `START:END:COUNT` with COUNT = (END − START)/STEP, which must be whole.
fn parse_bin_range(text: &str) -> Result<SpectralBins, CliError> {
    let bad = |why: String| {
        CliError::Usage(format!(
            "--spectral-range {text}: {why}; expected START:END:STEP in nm, as 360:830:10"
        ))
    };
    let r = crate::range::parse(text, "--spectral-range")?;
    let Some(step) = r.step else {
        return Err(bad("the STEP is missing".into()));
    };
    // Finite (range::parse checks it), so not NaN.
    if step <= 0.0 {
        return Err(bad(format!("STEP {step} is not positive")));
    }
    let count = (r.end - r.start) / step;
    let whole = count.round();
    if !(whole >= 1.0 && (count - whole).abs() <= 1e-9 * whole.max(1.0)) {
        return Err(bad(format!(
            "the step {step} nm does not divide {}–{} nm into whole bins",
            r.start, r.end
        )));
    }
    if whole > 1e9 {
        return Err(bad(format!("{whole} bins")));
    }
    SpectralBins::new(r.start, r.end, whole as usize).map_err(|e| bad(e.to_string()))
}

/// An error when an output's name does not end in the extension of what
/// is written to it, or two outputs are one file.
fn distinct_outputs(outputs: &[Option<&Output>]) -> Result<(), CliError> {
    let outputs: Vec<&Output> = outputs.iter().flatten().copied().collect();
    for o in &outputs {
        let (ext, what, hint) = match o.flag() {
            "--preview" => ("png", "the preview is a PNG", "name it FILE.png"),
            _ => (
                "exr",
                "this writes OpenEXR",
                "name it FILE.exr (--preview FILE.png writes a PNG)",
            ),
        };
        if !has_extension(o.path(), &[ext]) {
            return Err(CliError::Usage(format!(
                "{} {}: {what}; {hint}",
                o.flag(),
                o.path().display()
            )));
        }
    }
    output::distinct(&outputs, "-o, --spectral-exr, --preview")
}

/// An error when an output is the scene file or one of the files it loads.
fn refuse_inputs(
    outputs: &[Option<&Output>],
    scene_file: &std::path::Path,
    loaded: &[PathBuf],
) -> Result<(), CliError> {
    for o in outputs.iter().flatten() {
        o.refuse_input(scene_file, &format!("the scene {}", scene_file.display()))?;
        for file in loaded {
            o.refuse_input(file, &format!("{}, which the scene loads", file.display()))?;
        }
    }
    Ok(())
}

/// The render's bar on stderr: tiles done, elapsed, time left; hidden when
/// stderr is not a terminal or with `--quiet`.
fn progress_bar(quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let style = ProgressStyle::with_template(
        "rendering [{bar:40}] {pos}/{len} tiles {percent:>3}% {elapsed} elapsed, ~{eta} left",
    )
    .map(|s| s.progress_chars("=> "))
    .unwrap_or_else(|_| ProgressStyle::default_bar());
    ProgressBar::new(0).with_style(style)
}

/// A float channel.
fn channel(name: &str, values: Vec<f32>) -> AnyChannel<Levels<FlatSamples>> {
    AnyChannel::new(name, Levels::Singular(FlatSamples::F32(values)))
}

/// R, G, B (linear Rec.709) from the developed pixels.
fn rgb_channels(rgb: &[[f64; 3]]) -> Vec<AnyChannel<Levels<FlatSamples>>> {
    ["R", "G", "B"]
        .iter()
        .enumerate()
        .map(|(k, name)| channel(name, rgb.iter().map(|p| p[k] as f32).collect()))
        .collect()
}

/// A one-layer image of `channels` with `attributes` in its header and the
/// chromaticities of `space`.
fn exr_image(
    film: &Film,
    channels: Vec<AnyChannel<Levels<FlatSamples>>>,
    attributes: &[(&str, &str)],
    space: &RgbSpace,
) -> AnyImage {
    let (w, h) = film.size();
    let mut layer_attributes = LayerAttributes::default();
    for (name, value) in attributes {
        layer_attributes
            .other
            .insert(Text::from(*name), AttributeValue::Text(Text::from(*value)));
    }
    let layer = Layer::new(
        Vec2(w, h),
        layer_attributes,
        Encoding::FAST_LOSSLESS,
        AnyChannels::sort(SmallVec::from_vec(channels)),
    );
    let mut image: AnyImage = Image::from_layers(
        ImageAttributes::new(IntegerBounds::from_dimensions(Vec2(w, h))),
        SmallVec::from_vec(vec![layer]),
    );
    let chroma: Chromaticities = rgb_chromaticities_of(space);
    image.attributes.chromaticities = Some(chroma);
    image
}

/// OUT: R, G, B, and X, Y, Z with `--xyz`.
fn rgb_exr(film: &Film, rgb: &[[f64; 3]], space: &RgbSpace, xyz: bool) -> AnyImage {
    let mut channels = rgb_channels(rgb);
    if xyz {
        let values = film.xyz();
        let plane = |f: fn(&tristimulus::xyz::Xyz) -> f64| -> Vec<f32> {
            values.iter().map(|p| f(p) as f32).collect()
        };
        channels.push(channel("X", plane(|p| p.x)));
        channels.push(channel("Y", plane(|p| p.y)));
        channels.push(channel("Z", plane(|p| p.z)));
    }
    exr_image(film, channels, &[], space)
}

/// The layout's name of the emissive, unpolarised channel at `lambda_nm`:
/// `S0.` + the wavelength with six decimals and a comma for the point (a
/// point separates layers in OpenEXR names) + `nm`.
fn spectral_channel_name(lambda_nm: f64) -> String {
    format!("S0.{}nm", format!("{lambda_nm:.6}").replace('.', ","))
}

/// The Fichet et al. (2021) image: R, G, B and one S0 channel per bin.
fn spectral_image(film: &Film, rgb: &[[f64; 3]], space: &RgbSpace) -> Result<AnyImage, CliError> {
    let spectra = film.spectral().ok_or_else(|| {
        CliError::Usage("the render kept no spectra for --spectral-exr (an internal error)".into())
    })?;
    let mut channels = rgb_channels(rgb);
    for (centre, plane) in spectra.centres_nm.iter().zip(&spectra.planes) {
        let name = spectral_channel_name(*centre);
        channels.push(channel(&name, plane.iter().map(|v| *v as f32).collect()));
    }
    Ok(exr_image(
        film,
        channels,
        &[
            ("spectralLayoutVersion", SPECTRAL_LAYOUT_VERSION),
            ("emissiveUnits", EMISSIVE_UNITS),
        ],
        space,
    ))
}

/// The preview's 8-bit sRGB value of a linear channel: × 2^EV, clamp,
/// encode, round.
fn tone_map(linear: f64, gain: f64, space: &RgbSpace) -> u8 {
    let v = linear * gain;
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    (space.encode([v, 0.0, 0.0])[0] * 255.0).round() as u8
}

/// The preview PNG's bytes.
fn preview_png(film: &Film, rgb: &[[f64; 3]], exposure: f64) -> Result<Vec<u8>, CliError> {
    let (w, h) = film.size();
    let srgb = RgbSpace::srgb();
    let gain = exposure.exp2();
    let mut data = Vec::with_capacity(rgb.len() * 4);
    for p in rgb {
        for c in p {
            data.push(tone_map(*c, gain, &srgb));
        }
        data.push(255);
    }
    let too_big = || CliError::Usage(format!("--preview: {w} × {h} pixels is too large for PNG"));
    let size = tiny_skia::IntSize::from_wh(
        u32::try_from(w).map_err(|_| too_big())?,
        u32::try_from(h).map_err(|_| too_big())?,
    )
    .ok_or_else(too_big)?;
    // Opaque, so premultiplied alpha changes nothing.
    let pixmap = tiny_skia::Pixmap::from_vec(data, size).ok_or_else(too_big)?;
    pixmap
        .encode_png()
        .map_err(|e| CliError::Usage(format!("--preview: encoding the PNG: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channel_names_follow_the_layout() {
        assert_eq!(spectral_channel_name(560.0), "S0.560,000000nm");
        assert_eq!(spectral_channel_name(365.25), "S0.365,250000nm");
    }

    #[test]
    fn the_preview_clamps_and_encodes() {
        let srgb = RgbSpace::srgb();
        assert_eq!(tone_map(0.0, 1.0, &srgb), 0);
        assert_eq!(tone_map(1.0, 1.0, &srgb), 255);
        assert_eq!(tone_map(7.0, 1.0, &srgb), 255);
        assert_eq!(tone_map(-1.0, 1.0, &srgb), 0);
        assert_eq!(tone_map(f64::NAN, 1.0, &srgb), 0);
        // Linear 0.21586 is sRGB 128/255 (IEC 61966-2-1); one stop up from
        // half of it is the same.
        assert_eq!(tone_map(0.215_860_5, 1.0, &srgb), 128);
        assert_eq!(tone_map(0.107_930_25, 2.0, &srgb), 128);
    }

    #[test]
    fn bins_parse_or_say_why_not() {
        let b = parse_bins(DEFAULT_BINS).unwrap();
        assert_eq!((b.start_nm, b.end_nm, b.count), (360.0, 830.0, 47));
        for bad in [
            "360:830",
            "830:360:47",
            "a:830:47",
            "360:830:0",
            "360:830:-3",
            "360:nan:4",
        ] {
            let e = parse_bins(bad).unwrap_err().to_string();
            assert!(e.contains("--spectral-bins") && e.contains(bad), "{e}");
        }
    }

    #[test]
    fn max_film_memory_takes_bytes_and_binary_units() {
        assert_eq!(parse_bytes("4GiB").unwrap(), 4 << 30);
        assert_eq!(parse_bytes("512 mib").unwrap(), 512 << 20);
        assert_eq!(parse_bytes("1.5KiB").unwrap(), 1536);
        assert_eq!(parse_bytes("100").unwrap(), 100);
        for bad in ["", "GiB", "4 GB", "-1", "0", "1e30GiB", "99999999TiB"] {
            assert!(parse_bytes(bad).is_err(), "{bad}");
        }
    }

    /// A pixel a 32-bit float cannot hold, in the XYZ or only in the RGB,
    /// is an error naming the count; nothing is written.
    #[test]
    fn pixels_beyond_f32_are_an_error_not_an_image_of_infinities() {
        use tristimulus::render::scene::Filter;
        let mut film = Film::new(3, 1, Filter::Box).unwrap();
        let mut b = film.block(0, 0, 3, 1);
        assert!(b.add([0.5, 0.5], [1e39, 1.0, 1.0]));
        assert!(b.add([1.5, 0.5], [0.1, 0.2, 0.3]));
        assert!(b.add([2.5, 0.5], [0.1, 0.2, 0.3]));
        film.merge(&b);
        let srgb = RgbSpace::srgb().with_derived_matrices();
        let rgb = film.rgb(&srgb);
        let e = check_fits_f32(&film, &rgb).unwrap_err().to_string();
        assert!(e.contains("1 of 3 pixels"), "{e}");
        let mut rgb = rgb;
        rgb[0] = [0.0; 3];
        rgb[1][2] = f64::NAN;
        let e = check_fits_f32(&film, &rgb).unwrap_err().to_string();
        assert!(e.contains("2 of 3 pixels"), "{e}");
        rgb[1][2] = 0.0;
        let fine = Film::new(3, 1, Filter::Box).unwrap();
        assert!(check_fits_f32(&fine, &rgb).is_ok());
    }

    #[test]
    fn a_bin_range_by_step_gives_the_bins_of_the_count_form() {
        let b = parse_bin_range("360:830:10").unwrap();
        assert_eq!(b, parse_bins(DEFAULT_BINS).unwrap());
        assert_eq!(parse_bin_range("400:700:50").unwrap().count, 6);
        for bad in [
            "400:700:7",
            "400:700",
            "400:700:0",
            "700:400:10",
            "400:700:-50",
        ] {
            let e = parse_bin_range(bad).unwrap_err().to_string();
            assert!(e.contains("--spectral-range") && e.contains(bad), "{e}");
        }
    }

    #[test]
    fn default_bins_are_10_nm_over_the_sampled_range() {
        let b = parse_bins(DEFAULT_BINS).unwrap();
        assert_eq!(b.width_nm(), 10.0);
    }
}
