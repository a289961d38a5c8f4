//! The Planckian locus in CIE 1960 (u, v), exactly (by integration of
//! Planck's law against the colour-matching functions) and fast (a table in
//! mired with cubic Hermite interpolation), and the nearest point of it to
//! a chromaticity: the "true" CCT and Duv.

use std::sync::Arc;

use crate::colorimetry::Observer;
use crate::error::{Error, Result};
use crate::spectrum::SpectralShape;
use crate::spectrum::blackbody::PlanckConstants;

/// CIE 1960 (u, v).
pub type Uv = [f64; 2];

/// A Planckian locus: an observer's CMFs over a range, and Planck's
/// constants.
#[derive(Debug, Clone)]
pub struct PlanckianLocus {
    lambda_m: Vec<f64>,
    cmfs: [Vec<f64>; 3],
    c2: f64,
    table: Arc<Table>,
}

/// uv and d(uv)/dμ at mired steps.
#[derive(Debug)]
struct Table {
    mired_start: f64,
    step: f64,
    rows: Vec<[f64; 4]>,
}

/// Table spacing in mired: measured to keep the Hermite interpolant within
/// 1e-12 of the exact locus (see the tests), which is 4e-9 mired, 0.04 mK
/// at 100,000 K.
const TABLE_STEP_MIRED: f64 = 0.25;
/// The table's range in mired: 1,000,000 K down to 500 K.
const TABLE_MIRED: (f64, f64) = (1.0, 2000.0);

impl PlanckianLocus {
    /// The locus colour-science's Ohno 2013 uses: CIE 1931 2° over
    /// 360–780 nm at 1 nm, c2 = 1.4388e-2 m·K.
    pub fn cie1931_ohno() -> PlanckianLocus {
        static DEFAULT: std::sync::OnceLock<PlanckianLocus> = std::sync::OnceLock::new();
        DEFAULT
            .get_or_init(|| {
                PlanckianLocus::new(
                    &Observer::cie1931_2(),
                    SpectralShape::new(360.0, 780.0, 1.0).expect("a valid shape"),
                    PlanckConstants::CIE_015,
                )
                .expect("the CIE 1931 observer covers 360–780 nm")
            })
            .clone()
    }

    /// The locus of `observer` over `range` (trimmed to the observer's
    /// samples), with Planck's `constants`. Builds the interpolation table
    /// (about 8,000 × the samples' exponentials; a few tens of ms for
    /// 401 samples).
    pub fn new(
        observer: &Observer,
        range: SpectralShape,
        constants: PlanckConstants,
    ) -> Result<PlanckianLocus> {
        let mut lambda_m = Vec::new();
        let mut cmfs = [Vec::new(), Vec::new(), Vec::new()];
        for (w, xyz) in observer.spectral_locus() {
            if w >= range.start() && w <= range.end() {
                lambda_m.push(w * 1e-9 / constants.n);
                cmfs[0].push(xyz.x);
                cmfs[1].push(xyz.y);
                cmfs[2].push(xyz.z);
            }
        }
        if lambda_m.len() < 3 {
            return Err(Error::invalid(
                "Planckian locus",
                format!(
                    "the range {}–{} nm holds fewer than 3 of the observer's samples",
                    range.start(),
                    range.end()
                ),
            ));
        }
        let mut locus = PlanckianLocus {
            lambda_m,
            cmfs,
            c2: constants.c2,
            table: Arc::new(Table {
                mired_start: 0.0,
                step: 1.0,
                rows: Vec::new(),
            }),
        };
        let (lo, hi) = TABLE_MIRED;
        let n = ((hi - lo) / TABLE_STEP_MIRED).round() as usize + 1;
        let rows = (0..n)
            .map(|i| {
                let mu = lo + i as f64 * TABLE_STEP_MIRED;
                let (uv, d) = locus.exact_with_derivative(1e6 / mu);
                // d(uv)/dμ = d(uv)/dT · dT/dμ, dT/dμ = −T²/1e6.
                let t = 1e6 / mu;
                let k = -t * t / 1e6;
                [uv[0], uv[1], d[0] * k, d[1] * k]
            })
            .collect();
        locus.table = Arc::new(Table {
            mired_start: lo,
            step: TABLE_STEP_MIRED,
            rows,
        });
        Ok(locus)
    }

    /// (u, v) of a Planckian radiator at `t_k`, by summing Planck's law
    /// against the CMFs (colour-science's `CCT_to_uv_Planck1900`), and
    /// d(u, v)/dT.
    pub fn exact_with_derivative(&self, t_k: f64) -> (Uv, Uv) {
        let mut s = [0.0; 3];
        let mut ds = [0.0; 3];
        for (i, &l) in self.lambda_m.iter().enumerate() {
            let x = self.c2 / (l * t_k);
            let e = x.exp_m1();
            // M ∝ λ⁻⁵ / (eˣ − 1); dM/dT = M · x eˣ / ((eˣ − 1) T).
            let l5 = l * l * l * l * l;
            let m = 1.0 / (l5 * e);
            let dm = m * x * (e + 1.0) / (e * t_k);
            for c in 0..3 {
                s[c] += m * self.cmfs[c][i];
                ds[c] += dm * self.cmfs[c][i];
            }
        }
        // u = 4X/D, v = 6Y/D, D = X + 15Y + 3Z.
        let d = s[0] + 15.0 * s[1] + 3.0 * s[2];
        let dd = ds[0] + 15.0 * ds[1] + 3.0 * ds[2];
        let u = 4.0 * s[0] / d;
        let v = 6.0 * s[1] / d;
        let du = 4.0 * (ds[0] * d - s[0] * dd) / (d * d);
        let dv = 6.0 * (ds[1] * d - s[1] * dd) / (d * d);
        ([u, v], [du, dv])
    }

    /// (u, v) at `t_k`, exactly (see [`PlanckianLocus::exact_with_derivative`]).
    pub fn exact(&self, t_k: f64) -> Uv {
        self.exact_with_derivative(t_k).0
    }

    /// The interpolated locus at mired `mu` and its derivative d/dμ.
    fn interpolated(&self, mu: f64) -> (Uv, Uv) {
        let (p, d, _) = self.interpolated2(mu);
        (p, d)
    }

    /// The interpolated locus at `mu` with its first and second derivatives.
    fn interpolated2(&self, mu: f64) -> (Uv, Uv, Uv) {
        let t = &self.table;
        let f = ((mu - t.mired_start) / t.step).clamp(0.0, (t.rows.len() - 1) as f64);
        let i = (f.floor() as usize).min(t.rows.len() - 2);
        let s = f - i as f64;
        let (a, b) = (t.rows[i], t.rows[i + 1]);
        let h = t.step;
        let (s2, s3) = (s * s, s * s * s);
        let (h00, h10, h01, h11) = (
            2.0 * s3 - 3.0 * s2 + 1.0,
            s3 - 2.0 * s2 + s,
            -2.0 * s3 + 3.0 * s2,
            s3 - s2,
        );
        let (d00, d10, d01, d11) = (
            (6.0 * s2 - 6.0 * s) / h,
            3.0 * s2 - 4.0 * s + 1.0,
            (-6.0 * s2 + 6.0 * s) / h,
            3.0 * s2 - 2.0 * s,
        );
        let (e00, e10, e01, e11) = (
            (12.0 * s - 6.0) / (h * h),
            (6.0 * s - 4.0) / h,
            (6.0 - 12.0 * s) / (h * h),
            (6.0 * s - 2.0) / h,
        );
        let mut p = [0.0; 2];
        let mut d = [0.0; 2];
        let mut dd = [0.0; 2];
        for c in 0..2 {
            p[c] = h00 * a[c] + h10 * h * a[c + 2] + h01 * b[c] + h11 * h * b[c + 2];
            d[c] = d00 * a[c] + d10 * a[c + 2] + d01 * b[c] + d11 * b[c + 2];
            dd[c] = e00 * a[c] + e10 * a[c + 2] + e01 * b[c] + e11 * b[c + 2];
        }
        (p, d, dd)
    }

    /// The CCT and Duv of `uv`: the temperature of the nearest point of this
    /// locus, and the signed distance to it (positive above the locus, as
    /// Ohno 2013 defines the sign). Found on the interpolated locus by a
    /// bisection over the table for the sign change of (c(μ) − p)·c′(μ), then
    /// Newton's method. Errors outside 500–1,000,000 K, or for |Duv| above
    /// 0.1, where the nearest point is no longer unique enough to mean a
    /// temperature.
    pub fn nearest(&self, uv: Uv) -> Result<(f64, f64)> {
        if !(uv[0].is_finite() && uv[1].is_finite()) {
            return Err(Error::invalid("uv", format!("{uv:?} is not finite")));
        }
        let t = &self.table;
        let g = |row: &[f64; 4]| (row[0] - uv[0]) * row[2] + (row[1] - uv[1]) * row[3];
        // g goes from negative to positive through the nearest point (the
        // distance decreases, then increases, along μ).
        let (mut lo, mut hi) = (0usize, t.rows.len() - 1);
        if g(&t.rows[lo]) > 0.0 || g(&t.rows[hi]) < 0.0 {
            return Err(Error::invalid(
                "uv",
                format!("{uv:?}: the nearest Planckian point is outside 500–1,000,000 K"),
            ));
        }
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if g(&t.rows[mid]) <= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let mut mu = t.mired_start + (lo as f64 + 0.5) * t.step;
        let (a, b) = (
            t.mired_start + lo as f64 * t.step,
            t.mired_start + hi as f64 * t.step,
        );
        for _ in 0..20 {
            let (c, d, dd) = self.interpolated2(mu);
            let (e0, e1) = (c[0] - uv[0], c[1] - uv[1]);
            let gv = e0 * d[0] + e1 * d[1];
            // g′ = |c′|² + (c − p)·c″ (positive at a minimum of the distance).
            let slope = d[0] * d[0] + d[1] * d[1] + e0 * dd[0] + e1 * dd[1];
            let step = gv / slope;
            mu = (mu - step).clamp(a, b);
            if step.abs() < 1e-14 * mu {
                break;
            }
        }
        let (c, d) = self.interpolated(mu);
        let (e0, e1) = (uv[0] - c[0], uv[1] - c[1]);
        let distance = e0.hypot(e1);
        // d is d/dμ, opposite to d/dT; above the locus (the +v side, to the
        // right of the direction of increasing T) is positive.
        let side = d[0] * e1 - d[1] * e0;
        let duv = if side > 0.0 { distance } else { -distance };
        if duv.abs() > 0.1 {
            return Err(Error::invalid(
                "uv",
                format!(
                    "{uv:?} is {duv:.3} from the Planckian locus; CCT is defined for |Duv| ≤ 0.1"
                ),
            ));
        }
        Ok((1e6 / mu, duv))
    }

    /// The (u, v) at temperature `t_k` and distance `duv` from the locus,
    /// along its normal (positive above), as colour-science's
    /// `CCT_to_uv_Ohno2013` (which takes the normal from a 0.01 K chord; this
    /// takes it from the exact derivative).
    pub fn uv_from(&self, t_k: f64, duv: f64) -> Uv {
        let (c, d) = self.exact_with_derivative(t_k);
        let h = d[0].hypot(d[1]);
        // The normal pointing above the locus (towards +v): the tangent
        // d(uv)/dT turned −90°, (dv, −du)/|d|, as colour-science's
        // CCT_to_uv_Ohno2013 turns its chord.
        [c[0] + duv * d[1] / h, c[1] - duv * d[0] / h]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolated_locus_matches_the_exact_one() {
        let l = PlanckianLocus::cie1931_ohno();
        let mut worst = 0f64;
        for i in 0..=4000 {
            // 1 to 2,000 mired, the whole table, its last cell included.
            let mu = 1.0 + i as f64 * 0.49975;
            let (p, _) = l.interpolated(mu);
            let q = l.exact(1e6 / mu);
            worst = worst.max((p[0] - q[0]).abs().max((p[1] - q[1]).abs()));
        }
        assert!(worst < 1e-12, "worst |Δuv| {worst:e}");
    }

    #[test]
    fn a_point_on_the_locus_is_its_own_cct_and_the_offset_comes_back() {
        let l = PlanckianLocus::cie1931_ohno();
        for t in [1000.0, 2856.0, 6504.0, 20000.0, 100000.0] {
            for duv in [-0.05, -0.002, 0.0, 0.01, 0.05] {
                let uv = l.uv_from(t, duv);
                let (tt, d) = l.nearest(uv).unwrap();
                assert!((tt - t).abs() < 1e-6 * t, "{t} {duv}: {tt}");
                assert!((d - duv).abs() < 1e-9, "{t} {duv}: {d}");
            }
        }
    }
}
