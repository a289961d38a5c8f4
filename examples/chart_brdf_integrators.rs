//! Time per albedo estimate against its error for each of the five
//! hemisphere integrators ([`Integrator::NAMES`]), on seven BRDFs from
//! broad to narrow, at incidence θo = 60°.
//!
//! `cargo run --release --example chart_brdf_integrators` measures and
//! writes `docs/charts/brdf-integrators.csv` and
//! `docs/charts/brdf-integrators.svg` (about 90 s); with `--json` it prints
//! the times per estimate only; with `--from-csv` it redraws the SVG from
//! the committed CSV without measuring anything.
//!
//! Each integrator gets budgets of 2⁶, 2⁸, …, 2¹⁸ evaluations of the
//! integrand ([`Integrator::with_budget`]). The error is |estimate −
//! reference|; for the Monte Carlo integrators it is the root mean square
//! over the seeds 1–8 (one seed's error is as noisy as the estimate), with
//! the mean of their own error estimates (one standard error) beside it;
//! Gauss–Legendre is deterministic and reports its half-rule difference.
//! (The seeds run in parallel; the timing runs alone, on one thread.)
//! The time is one seed's whole library call, the best of three batches in
//! each of two rounds over every case (the rounds apart in time, so a burst
//! of other load spoils at most one). Gauss–Legendre's rules are built once
//! per size and then shared (`quadrature::gauss_legendre_shared`), so the
//! times are of later calls; the CSV gives what building the rules costs a
//! first call.
//!
//! The reference of each non-Lambert BRDF is product Gauss–Legendre on
//! panels split at the integrand's kinks: θi ∈ [0, θo], [θo, 90°] (the
//! max(cos θi, cos θo) of Oren–Nayar and Ashikhmin–Shirley) times
//! φi − φo ∈ [−180°, −90°], [−90°, 90°], [90°, 180°] (Oren–Nayar's
//! max(0, cos Δφ)), 512 × 512 nodes on each, accepted when it differs from
//! 256 × 256 by at most 1e-12. On one panel over the whole hemisphere the
//! kinks leave Gauss–Legendre converging only algebraically (2048 × 4096
//! still has a half-rule difference of 1e-7 for Oren–Nayar), and where it
//! does converge its 10⁷-term sum carries about 1e-13 of rounding (Lambert:
//! 2.4e-13 off R), which the panel rule's 2·10⁶ terms do not. Lambert's
//! albedo is R exactly. Every reference is checked against Gauss–Legendre
//! 2048 × 4096 (4096 × 4096 when that is not converged to 1e-9) and against
//! BRDF-lobe sampling with 2²² samples (within five standard errors); the
//! CSV's `#` lines give all three values and what each cost.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Instant;

use nalgebra::Vector3;
use rayon::prelude::*;
use tristimulus::Result;
use tristimulus::brdf::{
    self, AshikhminShirley, BlinnPhong, Brdf, Distribution, Fresnel, Integrator, Lambert,
    Microfacet, OrenNayar, Phong, Smith,
};
use tristimulus::quadrature::gauss_legendre;
use tristimulus::radiometry::hemisphere::{Estimate, direction};

#[path = "support/mod.rs"]
mod support;
use support::best_ns_per_call;
#[path = "support/svg.rs"]
mod svg;

/// Evaluation budgets, 2⁶ to 2¹⁸ by factors of 4.
const BUDGETS: [usize; 7] = [1 << 6, 1 << 8, 1 << 10, 1 << 12, 1 << 14, 1 << 16, 1 << 18];
/// Seeds of the Monte Carlo integrators' RMS error.
const SEEDS: std::ops::RangeInclusive<u64> = 1..=8;
/// Timing: rounds over every case, batches per round (the best is kept).
const ROUNDS: usize = 2;
const REPEATS: usize = 3;
/// The smallest error drawn; smaller ones (zeros) are drawn at it.
const FLOOR: f64 = 1e-16;
/// The half-rule difference below which the plain Gauss–Legendre check
/// counts as converged.
const CONVERGED: f64 = 1e-9;
/// The largest half-rule difference accepted of the panel-rule reference.
const PANEL_CONVERGED: f64 = 1e-12;
/// Samples of the BRDF-sampling check of the reference.
const CHECK_SAMPLES: usize = 1 << 22;
/// Nodes per dimension on each panel of the kink-aligned rule.
const PANEL_NODES: usize = 512;
/// The error levels whose first arrival the CSV reports.
const TARGETS: [f64; 2] = [1e-4, 1e-6];

/// A BRDF behind one virtual call per estimate (the integrators' loops stay
/// monomorphised).
trait Subject: Sync {
    fn albedo(&self, wo: Vector3<f64>, integrator: Integrator, seed: u64) -> Result<Estimate>;
    fn panels(&self, wo: Vector3<f64>, n: usize) -> Estimate;
}

impl<B: Brdf> Subject for B {
    fn albedo(&self, wo: Vector3<f64>, integrator: Integrator, seed: u64) -> Result<Estimate> {
        brdf::albedo(self, wo, integrator, seed)
    }
    fn panels(&self, wo: Vector3<f64>, n: usize) -> Estimate {
        let f = |wi: Vector3<f64>| self.eval(wo, wi) * wi.z;
        let fine = panel_rule(&f, wo, n);
        let coarse = panel_rule(&f, wo, n / 2);
        Estimate {
            value: fine,
            error: (fine - coarse).abs(),
            evaluations: 6 * (n * n + (n / 2) * (n / 2)),
        }
    }
}

/// ∫ f dω by an `n` × `n` Gauss–Legendre product rule on each of the panels
/// θ ∈ [0, θo], [θo, 90°] × φ − φo ∈ [−180°, −90°], [−90°, 90°], [90°, 180°].
fn panel_rule(f: &impl Fn(Vector3<f64>) -> f64, wo: Vector3<f64>, n: usize) -> f64 {
    let g = gauss_legendre(n);
    let theta_o = wo.z.acos();
    let phi_o = wo.y.atan2(wo.x);
    let thetas = [0.0, theta_o, FRAC_PI_2];
    let phis = [-PI, -FRAC_PI_2, FRAC_PI_2, PI].map(|p| p + phi_o);
    let mut sum = 0.0;
    for t in thetas.windows(2) {
        let (tm, th) = ((t[0] + t[1]) / 2.0, (t[1] - t[0]) / 2.0);
        for p in phis.windows(2) {
            let (pm, ph) = ((p[0] + p[1]) / 2.0, (p[1] - p[0]) / 2.0);
            let mut panel = 0.0;
            for &(xt, wt) in &g {
                let theta = tm + th * xt;
                let st = theta.sin();
                let mut row = 0.0;
                for &(xp, wp) in &g {
                    row += wp * f(direction(theta, pm + ph * xp));
                }
                panel += wt * st * row;
            }
            sum += panel * th * ph;
        }
    }
    sum
}

struct Point {
    integrator: &'static str,
    method: Integrator,
    evaluations: usize,
    ns: f64,
    rms: f64,
    reported: f64,
}

struct Case {
    name: &'static str,
    label: &'static str,
    brdf: Box<dyn Subject>,
    exact: Option<f64>,
    reference: f64,
    notes: Vec<String>,
    points: Vec<Point>,
}

impl Case {
    /// The BRDF `brdf` (its parameters valid), named `name` in the CSV and
    /// `label` on the chart; `exact` its albedo at θo = 60° when known.
    fn new(
        name: &'static str,
        label: &'static str,
        brdf: Result<impl Subject + 'static>,
        exact: Option<f64>,
    ) -> Self {
        Case {
            name,
            label,
            brdf: Box::new(brdf.expect("valid BRDF parameters")),
            exact,
            reference: f64::NAN,
            notes: Vec::new(),
            points: Vec::new(),
        }
    }
}

/// The CSV the chart is drawn from.
const CSV: &str = "docs/charts/brdf-integrators.csv";
/// The SVG.
const SVG: &str = "docs/charts/brdf-integrators.svg";

/// The seven BRDFs, their references and points not yet computed.
fn cases() -> Vec<Case> {
    let hc = Smith::HeightCorrelated;
    vec![
        Case::new("lambert", "Lambert R = 0.8", Lambert::new(0.8), Some(0.8)),
        Case::new(
            "oren-nayar",
            "Oren–Nayar R = 0.8, σ = 0.5",
            OrenNayar::new(0.8, 0.5),
            None,
        ),
        Case::new(
            "phong-normalised",
            "Phong normalised, ks = 1, n = 50",
            Phong::normalised(1.0, 50.0),
            None,
        ),
        Case::new(
            "blinn-phong",
            "Blinn–Phong ks = 1, n = 50",
            BlinnPhong::new(1.0, 50.0),
            None,
        ),
        Case::new(
            "beckmann",
            "Beckmann α = 0.2, F = 1",
            Microfacet::isotropic(Distribution::Beckmann, 0.2, hc, Fresnel::None),
            None,
        ),
        Case::new(
            "ggx",
            "GGX α = 0.2, F = 1",
            Microfacet::isotropic(Distribution::Ggx, 0.2, hc, Fresnel::None),
            None,
        ),
        Case::new(
            "ashikhmin-shirley",
            "Ashikhmin–Shirley 0.05, 0.8, 10, 200",
            AshikhminShirley::new(0.05, 0.8, 10.0, 200.0),
            None,
        ),
    ]
}

/// The cases with their references and points as [`measure`] wrote them
/// to `path`.
fn read_csv(path: &str) -> std::result::Result<Vec<Case>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let mut cases = cases();
    for (i, line) in text.lines().enumerate().skip(1) {
        let at = |what: &str| format!("line {}: {what}", i + 1);
        if let Some(comment) = line.strip_prefix("# ") {
            // "# NAME: reference VALUE" gives a case's reference.
            if let Some((name, value)) = comment.split_once(": reference ") {
                if let Some(c) = cases.iter_mut().find(|c| c.name == name) {
                    c.reference = value.parse().map_err(|_| at("reference is not a number"))?;
                }
            }
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 6 {
            return Err(at(&format!("{} fields, expected 6", f.len())));
        }
        let case = cases
            .iter_mut()
            .find(|c| c.name == f[0])
            .ok_or_else(|| at(&format!("unknown BRDF `{}`", f[0])))?;
        let integrator = *Integrator::NAMES
            .iter()
            .find(|n| **n == f[1])
            .ok_or_else(|| at(&format!("unknown integrator `{}`", f[1])))?;
        // A case's rows for one integrator come in the order of BUDGETS.
        let k = case
            .points
            .iter()
            .filter(|p| p.integrator == integrator)
            .count();
        let budget = *BUDGETS.get(k).ok_or_else(|| at("more rows than budgets"))?;
        let num = |k: usize| -> std::result::Result<f64, String> {
            f[k].parse()
                .map_err(|_| at(&format!("field {} is not a number", k + 1)))
        };
        case.points.push(Point {
            integrator,
            method: Integrator::with_budget(integrator, budget).unwrap(),
            evaluations: num(2)? as usize,
            ns: num(3)?,
            rms: num(4)?,
            reported: num(5)?,
        });
    }
    if let Some(c) = cases
        .iter()
        .find(|c| c.reference.is_nan() || c.points.is_empty())
    {
        return Err(format!("no reference or no rows for `{}`", c.name));
    }
    Ok(cases)
}

fn main() {
    match std::env::args().nth(1).as_deref() {
        None => measure(false),
        Some("--json") => measure(true),
        Some("--from-csv") => {
            let cases = read_csv(CSV).unwrap_or_else(|e| {
                eprintln!("chart_brdf_integrators: {CSV}: {e}");
                std::process::exit(1)
            });
            let wo = direction(60f64.to_radians(), 0.0);
            std::fs::write(SVG, svg(&cases, wo)).unwrap();
            eprintln!("wrote {SVG} from {CSV}");
        }
        Some(other) => {
            eprintln!(
                "chart_brdf_integrators: unknown argument `{other}`; expected --json, --from-csv or nothing"
            );
            std::process::exit(2)
        }
    }
}

/// Measures every case and writes the CSV and the chart (or, with `json`,
/// prints the times only).
fn measure(json: bool) {
    let start = Instant::now();
    let wo = direction(60f64.to_radians(), 0.0);
    let mut cases = cases();
    for c in &mut cases {
        if !json {
            c.reference = reference(c.brdf.as_ref(), wo, c.exact, &mut c.notes);
        }
        for integrator in Integrator::NAMES {
            for budget in BUDGETS {
                let method = Integrator::with_budget(integrator, budget).unwrap();
                let seeds: Vec<u64> = if json || integrator == "gauss-legendre" {
                    vec![*SEEDS.start()]
                } else {
                    SEEDS.collect()
                };
                let (mut sq, mut reported, mut evaluations) = (0.0, 0.0, 0);
                let brdf = c.brdf.as_ref();
                let estimates: Vec<Estimate> = seeds
                    .par_iter()
                    .map(|&seed| brdf.albedo(wo, method, seed).unwrap())
                    .collect();
                for e in &estimates {
                    sq += (e.value - c.reference).powi(2);
                    reported += e.error;
                    evaluations = e.evaluations;
                }
                c.points.push(Point {
                    integrator,
                    method,
                    evaluations,
                    ns: f64::INFINITY,
                    rms: (sq / seeds.len() as f64).sqrt(),
                    reported: reported / seeds.len() as f64,
                });
            }
        }
        eprintln!(
            "{}: errors done at {:.1} s",
            c.name,
            start.elapsed().as_secs_f64()
        );
    }
    for round in 0..ROUNDS {
        for c in &mut cases {
            let brdf = c.brdf.as_ref();
            for p in &mut c.points {
                let method = p.method;
                let ns = best_ns_per_call(REPEATS, || {
                    black_box(brdf.albedo(black_box(wo), method, *SEEDS.start())).ok();
                });
                p.ns = p.ns.min(ns);
            }
        }
        eprintln!(
            "timing round {} done at {:.1} s",
            round + 1,
            start.elapsed().as_secs_f64()
        );
    }
    // What a first Gauss–Legendre call spends building its four node sets.
    let nodes: Vec<(usize, f64)> = BUDGETS
        .iter()
        .map(|&b| {
            let Integrator::GaussLegendre { n_theta, n_phi } =
                Integrator::with_budget("gauss-legendre", b).unwrap()
            else {
                unreachable!()
            };
            let ns = best_ns_per_call(REPEATS, || {
                for n in [n_theta, n_phi, n_theta.div_ceil(2), n_phi.div_ceil(2)] {
                    black_box(gauss_legendre(black_box(n)));
                }
            });
            (
                n_theta * n_phi + n_theta.div_ceil(2) * n_phi.div_ceil(2),
                ns,
            )
        })
        .collect();
    let total = start.elapsed().as_secs_f64();
    if json {
        let mut s = String::from("{");
        for (i, c) in cases.iter().enumerate() {
            if i > 0 {
                s.push_str(", ");
            }
            write!(s, "\"{}\": {{", c.name).unwrap();
            for (j, p) in c.points.iter().enumerate() {
                if j > 0 {
                    s.push_str(", ");
                }
                write!(s, "\"{} {}\": {:.1}", p.integrator, p.evaluations, p.ns).unwrap();
            }
            s.push('}');
        }
        s.push('}');
        println!("{s}");
        return;
    }
    let mut csv = String::from(
        "brdf,integrator,evaluations,ns_per_estimate,rms_abs_error,mean_reported_error\n",
    );
    for c in &cases {
        for p in &c.points {
            writeln!(
                csv,
                "{},{},{},{:.1},{:.3e},{:.3e}",
                c.name, p.integrator, p.evaluations, p.ns, p.rms, p.reported
            )
            .unwrap();
        }
    }
    writeln!(
        csv,
        "# directional albedo at θo = 60° (wo = direction(60°, 0)); rms_abs_error: |estimate − reference|, RMS over seeds {}–{} for the Monte Carlo integrators, the one value for gauss-legendre; mean_reported_error: the mean of the integrator's own error estimate (half-rule difference, or one standard error) over the same seeds; ns_per_estimate: seed {}, best of {REPEATS} batches in each of {ROUNDS} rounds",
        SEEDS.start(),
        SEEDS.end(),
        SEEDS.start()
    )
    .unwrap();
    for c in &cases {
        writeln!(csv, "# {}: reference {:.15}", c.name, c.reference).unwrap();
        for n in &c.notes {
            writeln!(csv, "#   {n}").unwrap();
        }
    }
    let nodes_s: Vec<String> = nodes
        .iter()
        .map(|(e, ns)| format!("{e}: {ns:.0}"))
        .collect();
    writeln!(
        csv,
        "# gauss-legendre: ns to build the four node sets, paid once per size by a first call (evaluations: ns): {}",
        nodes_s.join(", ")
    )
    .unwrap();
    for c in &cases {
        for target in TARGETS {
            writeln!(
                csv,
                "# {}: first below {target:.0e} (and below it at every larger budget): {}",
                c.name,
                first_below(c, target)
            )
            .unwrap();
        }
    }
    writeln!(csv, "# total runtime {total:.1} s").unwrap();
    std::fs::create_dir_all("docs/charts").unwrap();
    std::fs::write(CSV, &csv).unwrap();
    std::fs::write(SVG, svg(&cases, wo)).unwrap();
    print!("{csv}");
}

/// The albedo the errors are measured from (see the module docs), with how
/// it was obtained in `notes`.
fn reference(
    brdf: &dyn Subject,
    wo: Vector3<f64>,
    exact: Option<f64>,
    notes: &mut Vec<String>,
) -> f64 {
    let timed = |method: Integrator| {
        let t = Instant::now();
        let e = brdf.albedo(wo, method, 1).unwrap();
        (e, t.elapsed().as_secs_f64())
    };
    let describe = |what: &str, e: &Estimate, secs: f64, error: &str| {
        format!(
            "{what}: {:.15} ({error} {:.2e}, {} evaluations, {secs:.2} s)",
            e.value, e.error, e.evaluations
        )
    };
    let gl = |n_theta, n_phi| Integrator::GaussLegendre { n_theta, n_phi };
    let (plain, plain_s) = timed(gl(2048, 4096));
    notes.push(describe(
        "Gauss–Legendre 2048 × 4096",
        &plain,
        plain_s,
        "half-rule difference",
    ));
    let t = Instant::now();
    let panels = brdf.panels(wo, PANEL_NODES);
    notes.push(describe(
        &format!(
            "Gauss–Legendre {PANEL_NODES} × {PANEL_NODES} on each of 2 × 3 panels split at θi = θo and φi − φo = ±90°"
        ),
        &panels,
        t.elapsed().as_secs_f64(),
        &format!("difference from {0} × {0}", PANEL_NODES / 2),
    ));
    notes.push(format!(
        "panels − 2048 × 4096 = {:.2e}",
        panels.value - plain.value
    ));
    if plain.error > CONVERGED {
        notes.push(format!(
            "Gauss–Legendre 2048 × 4096 NOT converged (half-rule difference {:.2e} > {CONVERGED:.0e})",
            plain.error
        ));
        let (finer, finer_s) = timed(gl(4096, 4096));
        notes.push(describe(
            "Gauss–Legendre 4096 × 4096 (the most the library takes)",
            &finer,
            finer_s,
            "half-rule difference",
        ));
        notes.push(format!(
            "4096 × 4096 − 2048 × 4096 = {:.2e}; panels − 4096 × 4096 = {:.2e}{}",
            finer.value - plain.value,
            panels.value - finer.value,
            if finer.error > CONVERGED {
                " (4096 × 4096 NOT converged either)"
            } else {
                ""
            }
        ));
    }
    let chosen = (panels.error <= PANEL_CONVERGED).then_some((panels.value, "the panel rule"));
    let (check, check_s) = timed(Integrator::BrdfSampling { n: CHECK_SAMPLES });
    notes.push(describe(
        "BRDF sampling 2^22",
        &check,
        check_s,
        "standard error",
    ));
    let value = match (exact, chosen) {
        (Some(x), _) => {
            notes.push(format!(
                "used the closed form {x} (2048 × 4096 − closed form = {:.2e}, panels − closed form = {:.2e})",
                plain.value - x,
                panels.value - x
            ));
            x
        }
        (None, Some((v, how))) => {
            notes.push(format!(
                "used {how} (its difference from half the nodes ≤ {PANEL_CONVERGED:.0e})"
            ));
            v
        }
        (None, None) => {
            notes.push(format!(
                "NO converged reference: used the panel rule anyway, errors below {:.1e} are not resolved",
                panels.error
            ));
            panels.value
        }
    };
    let z = (check.value - value).abs() / check.error.max(1e-300);
    let agrees = (check.value - value).abs() <= 5.0 * check.error + 1e-15;
    notes.push(format!(
        "BRDF sampling − reference = {:.2e} = {z:.2} standard errors: {}",
        check.value - value,
        if agrees {
            "agrees (≤ 5)"
        } else {
            "DISAGREES (> 5)"
        }
    ));
    if !agrees {
        eprintln!("warning: the reference disagrees with BRDF sampling: {notes:?}");
    }
    value
}

/// Which integrator gets below `target` first in time, staying below it at
/// every larger budget, and at what time.
fn first_below(c: &Case, target: f64) -> String {
    let mut best: Option<&Point> = None;
    for integrator in Integrator::NAMES {
        let pts: Vec<&Point> = c
            .points
            .iter()
            .filter(|p| p.integrator == integrator)
            .collect();
        let first = (0..pts.len()).find(|&i| pts[i..].iter().all(|p| p.rms <= target));
        if let Some(i) = first {
            if best.is_none_or(|b| pts[i].ns < b.ns) {
                best = Some(pts[i]);
            }
        }
    }
    match best {
        Some(p) => format!(
            "{} at {} evaluations, {:.0} ns (error {:.2e})",
            p.integrator, p.evaluations, p.ns, p.rms
        ),
        None => "none within 2^18 evaluations".to_string(),
    }
}

/// Small multiples, one log–log panel per BRDF: time per estimate against
/// the RMS error, a line per integrator.
fn svg(cases: &[Case], wo: Vector3<f64>) -> String {
    let (cols, rows) = (4usize, 2usize);
    let (pw, ph) = (250.0, 200.0);
    let (gap_x, gap_y) = (100.0, 104.0);
    let (left, top) = (80.0, 100.0);
    let w = left + cols as f64 * (pw + gap_x) - gap_x + 24.0;
    let h = top + rows as f64 * (ph + gap_y) - gap_y + 48.0;
    let all = cases.iter().flat_map(|c| &c.points);
    let x_lo = all
        .clone()
        .map(|p| p.ns.log10().floor())
        .fold(f64::INFINITY, f64::min);
    let x_hi = all
        .clone()
        .map(|p| p.ns.log10().ceil())
        .fold(f64::NEG_INFINITY, f64::max);
    let y_lo = FLOOR.log10();
    let y_hi = all
        .map(|p| p.rms.max(FLOOR).log10().ceil())
        .fold(f64::NEG_INFINITY, f64::max)
        .max(y_lo + 1.0);
    let colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"];
    let mut s = String::new();
    writeln!(s, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="Helvetica, Arial, sans-serif" font-size="11">"#).unwrap();
    writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##).unwrap();
    writeln!(s, r##"<text x="{}" y="26" font-size="16" text-anchor="middle" fill="#222">BRDF albedo at θo = {:.0}°: time per estimate against RMS |albedo − reference|, five integrators, 2⁶–2¹⁸ evaluations</text>"##, w / 2.0, wo.z.acos().to_degrees()).unwrap();
    writeln!(s, r##"<text x="{}" y="46" text-anchor="middle" fill="#444">Monte Carlo: RMS over seeds 1–8; Gauss–Legendre: its one (deterministic) error. Dashed: 1e-4 and 1e-6. Errors below 1e-16 (zeros) are drawn at 1e-16.</text>"##, w / 2.0).unwrap();
    let decade_label = |e: i32| match e {
        0 => "1 ns".to_string(),
        1 => "10 ns".to_string(),
        2 => "100 ns".to_string(),
        3 => "1 µs".to_string(),
        4 => "10 µs".to_string(),
        5 => "100 µs".to_string(),
        6 => "1 ms".to_string(),
        7 => "10 ms".to_string(),
        8 => "100 ms".to_string(),
        9 => "1 s".to_string(),
        _ => format!("1e{e} ns"),
    };
    for (k, c) in cases.iter().enumerate() {
        let (col, row) = (k % cols, k / cols);
        let x0 = left + col as f64 * (pw + gap_x);
        let y0 = top + row as f64 * (ph + gap_y);
        let px = |ns: f64| x0 + (ns.log10() - x_lo) / (x_hi - x_lo) * pw;
        let py = |e: f64| y0 + (y_hi - e.max(FLOOR).log10()) / (y_hi - y_lo) * ph;
        writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" font-size="13" fill="#222">{}</text>"##,
            x0 + pw / 2.0,
            y0 - 22.0,
            c.label
        )
        .unwrap();
        writeln!(s, r##"<text x="{}" y="{}" text-anchor="middle" font-size="10.5" fill="#555">albedo {:.9}</text>"##, x0 + pw / 2.0, y0 - 7.0, c.reference).unwrap();
        writeln!(
            s,
            r##"<rect x="{x0}" y="{y0}" width="{pw}" height="{ph}" fill="#fafafa" stroke="#999"/>"##
        )
        .unwrap();
        for e in (x_lo as i32)..=(x_hi as i32) {
            let x = px(10f64.powi(e));
            writeln!(s, r##"<line x1="{x:.1}" y1="{y0}" x2="{x:.1}" y2="{}" stroke="#e4e4e4"/><text x="{x:.1}" y="{}" text-anchor="middle" fill="#444" font-size="10">{}</text>"##, y0 + ph, y0 + ph + 13.0, decade_label(e)).unwrap();
        }
        for e in ((y_lo as i32)..=(y_hi as i32)).rev().step_by(2) {
            let y = py(10f64.powi(e));
            writeln!(s, r##"<line x1="{x0}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#e4e4e4"/><text x="{}" y="{:.1}" text-anchor="end" fill="#444" font-size="10">1e{e}</text>"##, x0 + pw, x0 - 4.0, y + 3.5).unwrap();
        }
        for t in TARGETS {
            let y = py(t);
            writeln!(s, r##"<line x1="{x0}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#888" stroke-dasharray="4 3"/>"##, x0 + pw).unwrap();
        }
        if row == rows - 1 || k + cols >= cases.len() {
            writeln!(s, r##"<text x="{}" y="{}" text-anchor="middle" fill="#222">time per estimate</text>"##, x0 + pw / 2.0, y0 + ph + 30.0).unwrap();
        }
        if col == 0 {
            writeln!(s, r##"<text transform="translate({},{}) rotate(-90)" text-anchor="middle" fill="#222">RMS |albedo − reference|</text>"##, x0 - 50.0, y0 + ph / 2.0).unwrap();
        }
        for (i, name) in Integrator::NAMES.iter().enumerate() {
            let pts: Vec<&Point> = c.points.iter().filter(|p| p.integrator == *name).collect();
            let line: Vec<String> = pts
                .iter()
                .map(|p| format!("{:.1},{:.1}", px(p.ns), py(p.rms)))
                .collect();
            writeln!(
                s,
                r##"<polyline points="{}" fill="none" stroke="{}" stroke-width="1.6"/>"##,
                line.join(" "),
                colours[i]
            )
            .unwrap();
            for p in pts {
                let title = format!(
                    "{}, {}: {} evaluations, {:.0} ns, RMS error {:.3e}, reported {:.3e}",
                    c.label,
                    svg::integrator_label(name),
                    p.evaluations,
                    p.ns,
                    p.rms,
                    p.reported
                );
                s.push_str(&marker(i, px(p.ns), py(p.rms), colours[i], &title));
            }
        }
    }
    // The legend in the grid's empty cell (or below the grid when full).
    let k = cases.len();
    let (lx, ly) = if k < cols * rows {
        (
            left + (k % cols) as f64 * (pw + gap_x) - 20.0,
            top + (k / cols) as f64 * (ph + gap_y) + 4.0,
        )
    } else {
        (left, h - 20.0)
    };
    writeln!(
        s,
        r##"<text x="{lx}" y="{ly}" font-size="12" fill="#222">integrator</text>"##
    )
    .unwrap();
    for (i, name) in Integrator::NAMES.iter().enumerate() {
        let y = ly + 22.0 + i as f64 * 20.0;
        writeln!(
            s,
            r##"<line x1="{lx}" y1="{y}" x2="{}" y2="{y}" stroke="{}" stroke-width="1.6"/>"##,
            lx + 28.0,
            colours[i]
        )
        .unwrap();
        let label = svg::integrator_label(name);
        s.push_str(&marker(i, lx + 14.0, y, colours[i], label));
        writeln!(
            s,
            r##"<text x="{}" y="{}" font-size="12" fill="#222">{label}</text>"##,
            lx + 36.0,
            y + 4.0
        )
        .unwrap();
    }
    let notes = [
        "Markers: budgets 2⁶, 2⁸, …, 2¹⁸ evaluations".to_string(),
        "(Integrator::with_budget).".to_string(),
        format!("Time: one seed, whole call, best of {ROUNDS} × {REPEATS} batches:"),
        "Gauss–Legendre's nodes are built once, reused.".to_string(),
        "Reference: Gauss–Legendre on 2 × 3 panels split".to_string(),
        format!("at the kinks, {PANEL_NODES} × {PANEL_NODES} nodes each; checked"),
        "against 2048 × 4096 nodes and 2²² BRDF samples.".to_string(),
        "Lambert: R exactly.".to_string(),
    ];
    for (i, n) in notes.iter().enumerate() {
        writeln!(
            s,
            r##"<text x="{lx}" y="{}" font-size="10" fill="#444">{n}</text>"##,
            ly + 126.0 + i as f64 * 13.0
        )
        .unwrap();
    }
    s.push_str("</svg>\n");
    s
}

/// Marker `i` (circle, square, triangle, diamond, cross) at (x, y).
fn marker(i: usize, x: f64, y: f64, c: &str, title: &str) -> String {
    let r = 3.5;
    let shape = match i % 5 {
        0 => format!(r##"<circle cx="{x:.1}" cy="{y:.1}" r="{r}" fill="{c}">"##),
        1 => format!(
            r##"<rect x="{:.1}" y="{:.1}" width="{}" height="{}" fill="{c}">"##,
            x - r,
            y - r,
            2.0 * r,
            2.0 * r
        ),
        2 => format!(
            r##"<polygon points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="{c}">"##,
            x,
            y - 1.2 * r,
            x - 1.1 * r,
            y + 0.8 * r,
            x + 1.1 * r,
            y + 0.8 * r
        ),
        3 => format!(
            r##"<polygon points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="{c}">"##,
            x,
            y - 1.3 * r,
            x + 1.3 * r,
            y,
            x,
            y + 1.3 * r,
            x - 1.3 * r,
            y
        ),
        _ => format!(
            r##"<path d="M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}" stroke="{c}" stroke-width="2.2" fill="none">"##,
            x - r,
            y - r,
            x + r,
            y + r,
            x - r,
            y + r,
            x + r,
            y - r
        ),
    };
    let tag = match i % 5 {
        0 => "circle",
        1 => "rect",
        2 | 3 => "polygon",
        _ => "path",
    };
    format!("{shape}<title>{title}</title></{tag}>\n")
}
