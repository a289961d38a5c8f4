//! Robertson (1968): CCT and Duv by interpolation between 31 isotemperature
//! lines (0 to 600 mired, that is infinity down to 1,667 K), as
//! colour-science computes it (`uv_to_CCT_Robertson1968` /
//! `CCT_to_uv_Robertson1968`).
//!
//! Outside the table (above 100,000 K, below 1,667 K) colour-science's
//! answer clamps to its end lines, 100,000 K or 1,666.7 K; far from the
//! locus it is up to hundreds of kelvin off (chart two). Here both are
//! errors: [`cct_duv`] answers between its end lines, [`DOMAIN_K`], within
//! |Duv| ≤ [`MAX_ABS_DUV`]. The table's uv are printed to 5 decimals.
//!
//! # References
//! - Robertson, A. R. (1968). Computation of correlated color temperature
//!   and distribution temperature. *JOSA* 58(11), 1528–1535.
//!   doi:10.1364/JOSA.58.001528
//! - Wyszecki, G. & Stiles, W. S. (2000). *Color Science*, 2nd ed., Table
//!   1(3.11) (the isotemperature lines).

use crate::error::{Error, Result};
use crate::temperature::formulas::{MAX_ABS_DUV, pair};
use crate::temperature::planck::Uv;

/// The CCTs between which [`cct_duv`] answers, K: the 600-mired line
/// (1,666.7 K) up to the 10-mired one (100,000 K), where colour-science's
/// interpolation stops (a point beyond the 10-mired line is given 100,000 K
/// whatever its temperature). The inverse, [`uv_from_cct_duv`], reaches
/// the 0-mired line (infinity).
pub const DOMAIN_K: (f64, f64) = (1e6 / 600.0, 1e6 / 10.0);

const METHOD: &str = "Robertson (1968)";

/// (mired, u, v, slope t) of the 31 isotemperature lines, as colour-science
/// holds `DATA_ISOTEMPERATURE_LINES_ROBERTSON1968`.
pub const LINES: [[f64; 4]; 31] = [
    [0.0, 0.18006, 0.26352, -0.24341],
    [10.0, 0.18066, 0.26589, -0.25479],
    [20.0, 0.18133, 0.26846, -0.26876],
    [30.0, 0.18208, 0.27119, -0.28539],
    [40.0, 0.18293, 0.27407, -0.3047],
    [50.0, 0.18388, 0.27709, -0.32675],
    [60.0, 0.18494, 0.28021, -0.35156],
    [70.0, 0.18611, 0.28342, -0.37915],
    [80.0, 0.1874, 0.28668, -0.40955],
    [90.0, 0.1888, 0.28997, -0.44278],
    [100.0, 0.19032, 0.29326, -0.47888],
    [125.0, 0.19462, 0.30141, -0.58204],
    [150.0, 0.19962, 0.30921, -0.70471],
    [175.0, 0.20525, 0.31647, -0.84901],
    [200.0, 0.21142, 0.32312, -1.0182],
    [225.0, 0.21807, 0.32909, -1.2168],
    [250.0, 0.22511, 0.33439, -1.4512],
    [275.0, 0.23247, 0.33904, -1.7298],
    [300.0, 0.2401, 0.34308, -2.0637],
    [325.0, 0.24792, 0.34655, -2.4681],
    [350.0, 0.25591, 0.34951, -2.9641],
    [375.0, 0.264, 0.352, -3.5814],
    [400.0, 0.27218, 0.35407, -4.3633],
    [425.0, 0.28039, 0.35577, -5.3762],
    [450.0, 0.28863, 0.35714, -6.7262],
    [475.0, 0.29685, 0.35823, -8.5955],
    [500.0, 0.30505, 0.35907, -11.324],
    [525.0, 0.3132, 0.35968, -15.628],
    [550.0, 0.32129, 0.36011, -23.325],
    [575.0, 0.32931, 0.36038, -40.77],
    [600.0, 0.33724, 0.36051, -116.45],
];

fn unit_direction(t: f64) -> (f64, f64) {
    let length = 1f64.hypot(t);
    (1.0 / length, t / length)
}

/// CCT and Duv of `uv` (colour-science's `uv_to_CCT_Robertson1968`).
/// Errors for a point beyond the table's end lines (hotter than the
/// 10-mired line or cooler than the 600-mired one: [`DOMAIN_K`]) or farther
/// than [`MAX_ABS_DUV`] from the locus, where colour-science clamps to
/// 100,000 K or 1,666.7 K or extrapolates the lines.
pub fn cct_duv(uv: Uv) -> Result<(f64, f64)> {
    if !(uv[0].is_finite() && uv[1].is_finite()) {
        return Err(Error::invalid("uv", format!("{uv:?} is not finite")));
    }
    let dir: Vec<(f64, f64)> = LINES.iter().map(|l| unit_direction(l[3])).collect();
    let dt = |j: usize| -(uv[0] - LINES[j][1]) * dir[j].1 + (uv[1] - LINES[j][2]) * dir[j].0;
    let refuse = |why: String| {
        Error::invalid(
            "uv",
            format!(
                "{} is outside the domain of {METHOD} (CCT {}–{} K within |Duv| ≤ \
                 {MAX_ABS_DUV} of the locus): {why}",
                pair(uv[0], uv[1]),
                DOMAIN_K.0,
                DOMAIN_K.1
            ),
        )
    };
    // The first line (from the second on) with dt ≤ 0; none: the point is
    // beyond the last (600-mired) line; the second with dt < 0: beyond the
    // 10-mired one.
    let Some(i) = (1..31).find(|&j| dt(j) <= 0.0) else {
        return Err(refuse(format!(
            "it lies beyond the {}-mired line, below {} K",
            LINES[30][0], DOMAIN_K.0
        )));
    };
    if i == 1 && dt(1) < 0.0 {
        return Err(refuse(format!(
            "it lies beyond the {}-mired line, above {} K",
            LINES[1][0], DOMAIN_K.1
        )));
    }
    let dt_current = -dt(i).min(0.0);
    let dt_previous = dt(i - 1);
    let f = if i == 1 {
        0.0
    } else {
        dt_current / (dt_previous + dt_current)
    };
    let mired = LINES[i - 1][0] * f + LINES[i][0] * (1.0 - f);
    // i ≥ 1 and f = 0 at i = 1, so mired ≥ 10: the CCT is finite.
    let cct = 1e6 / mired;
    let u_i = LINES[i - 1][1] * f + LINES[i][1] * (1.0 - f);
    let v_i = LINES[i - 1][2] * f + LINES[i][2] * (1.0 - f);
    let mut du = dir[i].0 * (1.0 - f) + dir[i - 1].0 * f;
    let mut dv = dir[i].1 * (1.0 - f) + dir[i - 1].1 * f;
    let length = du.hypot(dv);
    du /= length;
    dv /= length;
    let duv = -((uv[0] - u_i) * du + (uv[1] - v_i) * dv);
    if duv.is_nan() || duv.abs() > MAX_ABS_DUV {
        return Err(refuse(format!("it gives {cct} K at Duv {duv}")));
    }
    Ok((cct, duv))
}

/// (u, v) at `cct` and `duv` (colour-science's `CCT_to_uv_Robertson1968`).
/// Errors below the 600-mired line (1,666.7 K), where colour-science
/// extrapolates the last two lines, and for |Duv| > [`MAX_ABS_DUV`]; an
/// infinite CCT is the 0-mired line.
pub fn uv_from_cct_duv(cct: f64, duv: f64) -> Result<Uv> {
    let r = 1e6 / cct;
    if !(cct > 0.0 && (0.0..=LINES[30][0]).contains(&r) && duv.abs() <= MAX_ABS_DUV) {
        return Err(Error::invalid(
            "CCT, Duv",
            format!(
                "({cct} K, {duv}) is outside the domain of {METHOD}, CCT ≥ {} K \
                 (0–{} mired) and |Duv| ≤ {MAX_ABS_DUV}",
                DOMAIN_K.0, LINES[30][0]
            ),
        ));
    }
    let i = (0..30).find(|&j| r < LINES[j + 1][0]).unwrap_or(29);
    let f = (LINES[i + 1][0] - r) / (LINES[i + 1][0] - LINES[i][0]);
    let (d0, d1) = (unit_direction(LINES[i][3]), unit_direction(LINES[i + 1][3]));
    let u = LINES[i][1] * f + LINES[i + 1][1] * (1.0 - f);
    let v = LINES[i][2] * f + LINES[i + 1][2] * (1.0 - f);
    let mut du = d0.0 * f + d1.0 * (1.0 - f);
    let mut dv = d0.1 * f + d1.1 * (1.0 - f);
    let length = du.hypot(dv);
    du /= length;
    dv /= length;
    Ok([u + du * -duv, v + dv * -duv])
}
