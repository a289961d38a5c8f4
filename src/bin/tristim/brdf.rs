//! `tristim brdf albedo`: the directional albedo of a BRDF model.

use std::io::Write;

use clap::{Args, Subcommand};
use tristimulus::brdf::{
    AshikhminShirley, BlinnPhong, Brdf, Distribution, Fresnel, Integrator, Lambert, Microfacet,
    OrenNayar, Phong, Smith, adaptive, albedo,
};
use tristimulus::radiometry::hemisphere::direction;
use tristimulus::spectrum::io::format_f64;

use crate::table::CsvOptions;
use crate::{CliError, input};

#[derive(Debug, Subcommand)]
pub enum BrdfCommand {
    /// The directional albedo ∫ f_r cos θi dωi at incidence --theta-deg:
    /// one number, or `theta_deg,albedo` lines for a list A,B,... or a
    /// range START:END:STEP; to --tolerance (1e-6 by default) by the
    /// adaptive integrator.
    Albedo(AlbedoArgs),
}

/// The models, as named on the command line.
const MODELS: [&str; 8] = [
    "lambert",
    "phong",
    "phong-original",
    "blinn-phong",
    "beckmann",
    "ggx",
    "ashikhmin-shirley",
    "oren-nayar",
];

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  tristim brdf albedo --model ggx --alpha 0.3 --theta-deg 60
  tristim brdf albedo --model lambert --reflectance 0.5 --theta-deg 0:90:30 --header
  tristim brdf albedo --model ggx --fresnel conductor --eta 0.2 --kappa 3.9 --theta-deg 45")]
pub struct AlbedoArgs {
    /// lambert, phong (energy-normalised), phong-original, blinn-phong,
    /// beckmann, ggx, ashikhmin-shirley, oren-nayar.
    #[arg(long)]
    model: String,
    /// Polar angle of incidence in degrees (0–90), a list A,B,... or an
    /// inclusive range START:END:STEP (at most 10,000 angles).
    #[arg(long = "theta-deg", allow_hyphen_values = true)]
    theta_deg: String,
    /// Azimuth of incidence in degrees (matters for anisotropic models).
    #[arg(long = "phi-deg", default_value_t = 0.0, allow_hyphen_values = true)]
    phi_deg: f64,
    /// Reflectance: R of lambert and oren-nayar, k_s of the Phong lobes,
    /// R_d of ashikhmin-shirley [default: 1].
    #[arg(long, allow_negative_numbers = true)]
    reflectance: Option<f64>,
    /// R_s of ashikhmin-shirley [default: 0.05].
    #[arg(long, allow_negative_numbers = true)]
    specular: Option<f64>,
    /// Microfacet roughness α, along both tangents unless --alpha-u or
    /// --alpha-v is given [default: 0.3].
    #[arg(long, allow_negative_numbers = true)]
    alpha: Option<f64>,
    /// Microfacet roughness along the tangent u (Mitsuba's alpha_u), for
    /// an anisotropic surface [default: --alpha].
    #[arg(long = "alpha-u", allow_negative_numbers = true)]
    alpha_u: Option<f64>,
    /// Microfacet roughness along the bitangent v (Mitsuba's alpha_v)
    /// [default: --alpha]; --alpha-y is the older name.
    #[arg(
        long = "alpha-v",
        visible_alias = "alpha-y",
        allow_negative_numbers = true
    )]
    alpha_v: Option<f64>,
    /// Phong / Blinn–Phong exponent [default: 20]; Ashikhmin–Shirley's
    /// along both tangents unless --exponent-u or --exponent-v is given
    /// [default: 10].
    #[arg(long, allow_negative_numbers = true)]
    exponent: Option<f64>,
    /// Ashikhmin–Shirley exponent along the tangent u [default: --exponent];
    /// --nu is the older name.
    #[arg(
        long = "exponent-u",
        visible_alias = "nu",
        allow_negative_numbers = true
    )]
    exponent_u: Option<f64>,
    /// Ashikhmin–Shirley exponent along the bitangent v [default:
    /// --exponent]; --nv is the older name.
    #[arg(
        long = "exponent-v",
        visible_alias = "nv",
        allow_negative_numbers = true
    )]
    exponent_v: Option<f64>,
    /// Oren–Nayar roughness σ in radians [default: 0.3].
    #[arg(long, allow_negative_numbers = true)]
    sigma: Option<f64>,
    /// Microfacet Fresnel term: none, schlick (--f0), dielectric (--eta),
    /// conductor (--eta, --kappa).
    #[arg(long, default_value = "none")]
    fresnel: String,
    /// Schlick's F0 [default: 0.04].
    #[arg(long, allow_negative_numbers = true)]
    f0: Option<f64>,
    /// Relative index of refraction [default: 1.5].
    #[arg(long, allow_negative_numbers = true)]
    eta: Option<f64>,
    /// Conductor extinction coefficient κ (the imaginary part of the index
    /// of refraction) [default: 0]; --k is the older name.
    #[arg(long, visible_alias = "k", allow_negative_numbers = true)]
    kappa: Option<f64>,
    /// Smith masking–shadowing: height-correlated or separable.
    #[arg(long, default_value = "height-correlated")]
    smith: String,
    /// adaptive (deterministic, to --tolerance), or one of the fixed-budget
    /// integrators gauss-legendre, stratified, halton, cosine,
    /// brdf-sampling.
    #[arg(long, default_value = "adaptive")]
    integrator: String,
    /// The largest error estimate accepted, absolute: the adaptive
    /// integrator refines until it is met; a fixed integrator's result is
    /// refused above it [default: 1e-6 adaptive, 1e-3 fixed].
    #[arg(long, allow_negative_numbers = true)]
    tolerance: Option<f64>,
    /// Evaluations of the integrand per albedo: the adaptive integrator's
    /// budget [default: 10,000,000] or a fixed integrator's size
    /// [default: 1,000,000]; 16 to 2^30.
    #[arg(long, allow_negative_numbers = true)]
    samples: Option<i64>,
    /// Seed of the Monte Carlo integrators.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print the error estimate, the evaluations spent and the integrator
    /// after the albedo.
    #[arg(long = "with-error")]
    with_error: bool,
    #[command(flatten)]
    csv: CsvOptions,
}

pub fn run(command: BrdfCommand, out: &mut impl Write) -> Result<(), CliError> {
    match command {
        BrdfCommand::Albedo(args) => run_albedo(args, out),
    }
}

/// Complains about options that the model does not read.
fn unused(args: &AlbedoArgs, model: &str, allowed: &[&str]) -> Result<(), CliError> {
    let given = [
        ("--reflectance", args.reflectance.is_some()),
        ("--specular", args.specular.is_some()),
        ("--alpha", args.alpha.is_some()),
        ("--alpha-u", args.alpha_u.is_some()),
        ("--alpha-v", args.alpha_v.is_some()),
        ("--exponent", args.exponent.is_some()),
        ("--exponent-u", args.exponent_u.is_some()),
        ("--exponent-v", args.exponent_v.is_some()),
        ("--sigma", args.sigma.is_some()),
        ("--f0", args.f0.is_some()),
        ("--eta", args.eta.is_some()),
        ("--kappa", args.kappa.is_some()),
        ("--fresnel", args.fresnel != "none"),
        ("--smith", args.smith != "height-correlated"),
    ];
    for (name, set) in given {
        if set && !allowed.contains(&name) {
            return Err(CliError::Usage(format!(
                "{name} does not apply to --model {model}"
            )));
        }
    }
    Ok(())
}

fn fresnel(args: &AlbedoArgs) -> Result<Fresnel, CliError> {
    let f = match args.fresnel.as_str() {
        "none" => Fresnel::None,
        "schlick" => Fresnel::schlick(args.f0.unwrap_or(0.04))?,
        "dielectric" => Fresnel::dielectric(args.eta.unwrap_or(1.5))?,
        "conductor" => Fresnel::conductor(args.eta.unwrap_or(1.5), args.kappa.unwrap_or(0.0))?,
        other => {
            return Err(CliError::Usage(format!(
                "--fresnel {other:?}: expected none, schlick, dielectric or conductor"
            )));
        }
    };
    let wanted: &[&str] = match args.fresnel.as_str() {
        "schlick" => &["--f0"],
        "dielectric" => &["--eta"],
        "conductor" => &["--eta", "--kappa"],
        _ => &[],
    };
    for (name, set) in [
        ("--f0", args.f0.is_some()),
        ("--eta", args.eta.is_some()),
        ("--kappa", args.kappa.is_some()),
    ] {
        if set && !wanted.contains(&name) {
            return Err(CliError::Usage(format!(
                "{name} does not apply to --fresnel {}",
                args.fresnel
            )));
        }
    }
    Ok(f)
}

fn model(args: &AlbedoArgs) -> Result<Box<dyn Brdf>, CliError> {
    let m = args.model.as_str();
    let r = args.reflectance.unwrap_or(1.0);
    let n = args.exponent.unwrap_or(20.0);
    Ok(match m {
        "lambert" => {
            unused(args, m, &["--reflectance"])?;
            Box::new(Lambert::new(r)?)
        }
        "oren-nayar" => {
            unused(args, m, &["--reflectance", "--sigma"])?;
            Box::new(OrenNayar::new(r, args.sigma.unwrap_or(0.3))?)
        }
        "phong" | "phong-original" | "blinn-phong" => {
            unused(args, m, &["--reflectance", "--exponent"])?;
            match m {
                "phong" => Box::new(Phong::normalised(r, n)?),
                "phong-original" => Box::new(Phong::original(r, n)?),
                _ => Box::new(BlinnPhong::new(r, n)?),
            }
        }
        "beckmann" | "ggx" => {
            let names = [
                "--alpha",
                "--alpha-u",
                "--alpha-v",
                "--fresnel",
                "--smith",
                "--f0",
                "--eta",
                "--kappa",
            ];
            unused(args, m, &names)?;
            let smith = match args.smith.as_str() {
                "height-correlated" => Smith::HeightCorrelated,
                "separable" => Smith::Separable,
                other => {
                    return Err(CliError::Usage(format!(
                        "--smith {other:?}: expected height-correlated or separable"
                    )));
                }
            };
            let alpha = args.alpha.unwrap_or(0.3);
            let ax = args.alpha_u.unwrap_or(alpha);
            let ay = args.alpha_v.unwrap_or(alpha);
            let d: Distribution = m.parse()?;
            Box::new(Microfacet::new(d, ax, ay, smith, fresnel(args)?)?)
        }
        "ashikhmin-shirley" => {
            let names = [
                "--reflectance",
                "--specular",
                "--exponent",
                "--exponent-u",
                "--exponent-v",
            ];
            unused(args, m, &names)?;
            let exponent = args.exponent.unwrap_or(10.0);
            Box::new(AshikhminShirley::new(
                args.specular.unwrap_or(0.05),
                r,
                args.exponent_u.unwrap_or(exponent),
                args.exponent_v.unwrap_or(exponent),
            )?)
        }
        other => {
            return Err(CliError::Usage(format!(
                "--model {other:?}: expected one of {}",
                MODELS.join(", ")
            )));
        }
    })
}

/// The most angles `--theta-deg` may ask for.
const MAX_ANGLES: usize = 10_000;

/// The default tolerance of the adaptive integrator.
const ADAPTIVE_TOLERANCE: f64 = 1e-6;

/// The default tolerance of a fixed integrator: what 10⁶ BRDF samples reach
/// on the lobes of the README (a standard error of 1e-4 to 1e-3).
const FIXED_TOLERANCE: f64 = 1e-3;

/// The default size of a fixed integrator.
const FIXED_SAMPLES: usize = 1_000_000;

/// The largest --samples (the library's Monte Carlo limit, 2^30).
const MAX_SAMPLES: i64 = 1 << 30;

/// Monte Carlo estimates agree with the reference within this many of
/// their standard errors (a normal error exceeds 5σ with probability
/// 6e-7), Gauss–Legendre within one of its error estimates.
const STANDARD_ERRORS: f64 = 5.0;

/// The angles of `--theta-deg`: one, a comma-separated list, or an
/// inclusive START:END:STEP range; whether a table is printed.
fn thetas(arg: &str) -> Result<(Vec<f64>, bool), CliError> {
    let check = |t: f64| {
        if (0.0..=90.0).contains(&t) {
            Ok(t)
        } else {
            Err(CliError::Usage(format!(
                "--theta-deg {arg:?}: {}° is outside 0–90° (the hemisphere above the surface)",
                format_f64(t)
            )))
        }
    };
    let parts: Vec<&str> = arg.split(':').collect();
    match parts[..] {
        [list] => {
            let angles = input::numbers(list, "--theta-deg")?
                .into_iter()
                .map(check)
                .collect::<Result<Vec<f64>, CliError>>()?;
            if angles.len() > MAX_ANGLES {
                return Err(CliError::Usage(format!(
                    "--theta-deg: {} angles; at most {MAX_ANGLES}",
                    angles.len()
                )));
            }
            let table = angles.len() > 1;
            Ok((angles, table))
        }
        [a, b, s] => {
            let one = |p: &str| -> Result<f64, CliError> {
                match input::numbers(p, "--theta-deg")?[..] {
                    [v] => Ok(v),
                    _ => Err(CliError::Usage(format!(
                        "--theta-deg {arg:?}: expected START:END:STEP, three numbers \
                         (a list A,B,... cannot be mixed with a range)"
                    ))),
                }
            };
            let (start, stop, step) = (check(one(a)?)?, check(one(b)?)?, one(s)?);
            if step <= 0.0 || stop < start {
                return Err(CliError::Usage(format!(
                    "--theta-deg {arg:?}: expected START:END:STEP with START ≤ END and STEP > 0"
                )));
            }
            // In f64 first: a tiny step must not overflow the count.
            let count = ((stop - start) / step + 1e-9).floor() + 1.0;
            if count > MAX_ANGLES as f64 {
                return Err(CliError::Usage(format!(
                    "--theta-deg {arg:?}: more than {MAX_ANGLES} angles; use a step of at \
                     least {}°",
                    format_f64((stop - start) / (MAX_ANGLES - 1) as f64)
                )));
            }
            let count = count as usize;
            Ok((
                (0..count)
                    .map(|i| (start + i as f64 * step).min(stop))
                    .collect(),
                true,
            ))
        }
        _ => Err(CliError::Usage(format!(
            "--theta-deg {arg:?}: expected DEGREES, A,B,... or START:END:STEP"
        ))),
    }
}

/// How the albedo is integrated: the adaptive integrator to a tolerance,
/// or a fixed one whose result is checked against the adaptive one.
enum Method {
    Adaptive {
        tolerance: f64,
        budget: usize,
    },
    Fixed {
        integrator: Integrator,
        tolerance: f64,
    },
}

fn method(args: &AlbedoArgs) -> Result<Method, CliError> {
    let samples = match args.samples {
        None => None,
        Some(n) if (Integrator::MIN_BUDGET as i64..=MAX_SAMPLES).contains(&n) => Some(n as usize),
        Some(n) => {
            return Err(CliError::Usage(format!(
                "--samples {n}: expected {} to {MAX_SAMPLES} evaluations",
                Integrator::MIN_BUDGET
            )));
        }
    };
    let tolerance = match args.tolerance {
        Some(t) if !(t.is_finite() && t >= adaptive::MIN_TOLERANCE) => {
            return Err(CliError::Usage(format!(
                "--tolerance {t}: expected a finite number of at least {} \
                 (below it rounding is what the error estimate measures)",
                adaptive::MIN_TOLERANCE
            )));
        }
        t => t,
    };
    if args.integrator == "adaptive" {
        return Ok(Method::Adaptive {
            tolerance: tolerance.unwrap_or(ADAPTIVE_TOLERANCE),
            budget: samples.unwrap_or(adaptive::DEFAULT_BUDGET),
        });
    }
    if !Integrator::NAMES.contains(&args.integrator.as_str()) {
        return Err(CliError::Usage(format!(
            "--integrator {:?}: expected adaptive or one of {}",
            args.integrator,
            Integrator::NAMES.join(", ")
        )));
    }
    Ok(Method::Fixed {
        integrator: Integrator::with_budget(&args.integrator, samples.unwrap_or(FIXED_SAMPLES))?,
        tolerance: tolerance.unwrap_or(FIXED_TOLERANCE),
    })
}

/// The albedo at `t` degrees (for the messages) and `wo`: (value, error,
/// evaluations).
fn albedo_at(
    brdf: &dyn Brdf,
    t: f64,
    wo: nalgebra::Vector3<f64>,
    method: &Method,
    args: &AlbedoArgs,
) -> Result<(f64, f64, usize), CliError> {
    let g = format_f64;
    match *method {
        Method::Adaptive { tolerance, budget } => {
            let a = adaptive::albedo(brdf, wo, tolerance, budget)?;
            let e = a.estimate;
            if !a.converged {
                return Err(CliError::Usage(format!(
                    "--theta-deg {t}: the adaptive integrator's error estimate {} is above \
                     --tolerance {tolerance} after {} evaluations (best estimate {} ± {}); \
                     raise --tolerance or --samples (the evaluation budget)",
                    g(e.error),
                    e.evaluations,
                    g(e.value),
                    g(e.error)
                )));
            }
            Ok((e.value, e.error, e.evaluations))
        }
        Method::Fixed {
            integrator,
            tolerance,
        } => {
            let e = albedo(brdf, wo, integrator, args.seed)?;
            let name = &args.integrator;
            if e.error > tolerance {
                return Err(CliError::Usage(format!(
                    "--theta-deg {t}: --integrator {name} reaches an error estimate of {} \
                     (albedo {}), above --tolerance {tolerance}: the lobe is too narrow for \
                     it or --samples too small; use --integrator adaptive (the default)",
                    g(e.error),
                    g(e.value)
                )));
            }
            // Its error estimate is only honest where it resolves the lobe:
            // check against the adaptive integrator, which does.
            let reference_tolerance = (tolerance / 10.0).max(adaptive::MIN_TOLERANCE);
            let r = adaptive::albedo(brdf, wo, reference_tolerance, adaptive::DEFAULT_BUDGET)?;
            let k = if matches!(integrator, Integrator::GaussLegendre { .. }) {
                1.0
            } else {
                STANDARD_ERRORS
            };
            let allowed = k * e.error + r.estimate.error;
            if !r.converged || (e.value - r.estimate.value).abs() > allowed {
                return Err(CliError::Usage(format!(
                    "--theta-deg {t}: --integrator {name} gives {} ± {} but the adaptive \
                     integrator {} ± {}: its error estimate is not to be trusted here (a lobe \
                     too narrow for it); use --integrator adaptive (the default)",
                    g(e.value),
                    g(e.error),
                    g(r.estimate.value),
                    g(r.estimate.error)
                )));
            }
            Ok((e.value, e.error, e.evaluations))
        }
    }
}

fn run_albedo(args: AlbedoArgs, out: &mut impl Write) -> Result<(), CliError> {
    let brdf = model(&args)?;
    let method = method(&args)?;
    if !args.phi_deg.is_finite() {
        return Err(CliError::Usage(format!(
            "--phi-deg {}: not a finite number",
            args.phi_deg
        )));
    }
    let (angles, table) = thetas(&args.theta_deg)?;
    // Every angle first, so that a failure leaves no partial table.
    let mut rows = Vec::with_capacity(angles.len());
    for t in angles {
        // 90° is f64's π/2, whose cosine is 6.1e-17: just above the surface.
        let wo = direction(t.to_radians(), args.phi_deg.to_radians());
        rows.push((t, albedo_at(brdf.as_ref(), t, wo, &method, &args)?));
    }
    let csv = args.csv;
    let mut header = if table { vec!["theta_deg"] } else { vec![] };
    header.push("albedo");
    if args.with_error {
        header.extend(["error", "evaluations", "integrator"]);
    }
    csv.write_header(out, &header)?;
    for (t, (value, error, evaluations)) in rows {
        let mut cells = Vec::new();
        if table {
            cells.push(csv.number(t));
        }
        cells.push(csv.number(value));
        if args.with_error {
            cells.push(csv.number(error));
            cells.push(evaluations.to_string());
            cells.push(args.integrator.clone());
        }
        writeln!(out, "{}", cells.join(","))?;
    }
    Ok(())
}
