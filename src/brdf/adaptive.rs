//! Adaptive, deterministic integration of a BRDF's albedo (or reflected
//! radiance) to a stated tolerance.
//!
//! # Method
//! The integral over the hemisphere is carried to the unit square of the
//! BRDF's own sampler: with ωi = s(u) the direction [`Brdf::sample`] draws
//! from u ∈ [0, 1)² and p its pdf, ∫ f cos θi L dωi = ∫ f cos θi L / p du
//! over the square (the draws returning `None` contribute 0). The sampler
//! concentrates a lobe of any width (GGX at α = 10⁻⁴, Phong at n = 10⁸)
//! into features of size about 1 on the square, so a quadrature there does
//! not have to find the lobe: this is what makes the error estimate
//! trustworthy where a product rule in (θ, φ) silently misses a narrow
//! peak. The square is first cut at the lines u₀ = const where the sampler
//! switches branch ([`Brdf::sampler_breaks`]: the mixture weights of
//! Ashikhmin–Shirley and [`super::Mixture`]), then into a 4 × 4 grid whose
//! columns are graded geometrically towards u₀ = 0 and u₀ = 1 (where
//! samplers put the centre and the far tail of a lobe), and
//! each cell is integrated by the tensor product of the 15-point
//! Gauss–Kronrod rule (QUADPACK's `qk15`) with itself, on the whole cell
//! and on each of its four quarters; the cell's value is the quarters' sum.
//! Its error estimate is the larger of two: the change from the whole to
//! the quarters, and the quarters' |Kronrod − Gauss| (the difference that
//! dropping to the embedded 7-point Gauss rule along each axis makes,
//! without QUADPACK's heuristic scaling). Both estimate the error of a
//! coarser rule than the one whose value is returned, so for a converging
//! cell they over-estimate, usually by orders of magnitude; each alone can
//! be fooled (|K − G| by a kink along a cell's diagonal, where both rules
//! err alike), which is why both are taken. The cell with the largest
//! estimate is quartered until the summed estimate is at most the
//! tolerance or the evaluation budget is spent; the result says which.
//!
//! Where it converges slowly: across a jump of the warped integrand along a
//! curve (Phong's original lobe cut by the horizon), the cells along the
//! curve must shrink to about the tolerance, so 10⁻⁶ may exceed the budget;
//! then [`AdaptiveEstimate::converged`] is false and the error estimate
//! states what was reached.
//!
//! # References
//! - Piessens, R., de Doncker-Kapenga, E., Überhuber, C. W. & Kahaner,
//!   D. K. (1983). *QUADPACK*, Springer (the 15-point Kronrod rule `qk15`,
//!   its nodes and weights below).
//! - Berntsen, J., Espelid, T. O. & Genz, A. (1991). An adaptive algorithm
//!   for the approximate calculation of multiple integrals. *ACM TOMS*
//!   17(4), 437–451 (the global subdivision strategy).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use nalgebra::Vector3;

use super::Brdf;
use crate::error::{Error, Result};
use crate::radiometry::hemisphere::Estimate;

/// Abscissae of the 15-point Kronrod rule on [−1, 1], x ≥ 0 (QUADPACK
/// `qk15`'s `xgk`); the odd-indexed ones and 0 are the 7-point Gauss nodes.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// The Kronrod weights of [`XGK`] (`wgk`).
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// The 7-point Gauss weights at `XGK[1]`, `XGK[3]`, `XGK[5]`, `XGK[7]` (`wg`).
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// The smallest tolerance accepted: below it the rounding of sums of 10⁵
/// to 10⁷ terms (about 10⁻¹³ relative) would be what the error estimate
/// measures.
pub const MIN_TOLERANCE: f64 = 1e-12;

/// The default evaluation budget of [`integrate_square`] (about a second for a
/// microfacet BRDF on one core).
pub const DEFAULT_BUDGET: usize = 10_000_000;

/// Evaluations per leaf: 15 × 15 on the leaf and on each of its quarters.
const PER_CELL: usize = 5 * 225;

/// The 15 nodes on [−1, 1] (ascending) with their Kronrod and Gauss weights
/// (0 where the node is not a Gauss node).
fn rule() -> [(f64, f64, f64); 15] {
    let mut r = [(0.0, 0.0, 0.0); 15];
    for i in 0..8 {
        let g = if i % 2 == 1 { WG[i / 2] } else { 0.0 };
        r[i] = (-XGK[i], WGK[i], g);
        r[14 - i] = (XGK[i], WGK[i], g);
    }
    r
}

/// What [`integrate_square`] reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveEstimate {
    /// The estimate, its error estimate (the summed |Kronrod − Gauss| of
    /// the cells) and the evaluations spent.
    pub estimate: Estimate,
    /// How many cells the square ended in.
    pub cells: usize,
    /// Whether the error estimate met the tolerance within the budget.
    pub converged: bool,
}

/// A leaf of the subdivision: a rectangle integrated by the tensor
/// Kronrod rule on itself and on each of its four quarters; its value is
/// the quarters' sum.
#[derive(Debug, Clone, Copy)]
struct Cell {
    x: [f64; 2],
    y: [f64; 2],
    value: f64,
    error: f64,
}

impl PartialEq for Cell {
    fn eq(&self, other: &Self) -> bool {
        self.error.total_cmp(&other.error) == Ordering::Equal
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Cell {
    fn cmp(&self, other: &Self) -> Ordering {
        self.error.total_cmp(&other.error)
    }
}

/// The tensor Kronrod and Gauss–Kronrod-difference estimates on one
/// rectangle: (the 15 × 15 Kronrod value, its |K − G| along both axes).
fn kronrod(
    g: &impl Fn([f64; 2]) -> Result<f64>,
    r: &[(f64, f64, f64); 15],
    x: [f64; 2],
    y: [f64; 2],
) -> Result<(f64, f64)> {
    let (cx, hx) = ((x[0] + x[1]) / 2.0, (x[1] - x[0]) / 2.0);
    let (cy, hy) = ((y[0] + y[1]) / 2.0, (y[1] - y[0]) / 2.0);
    // kk: Kronrod both ways; gk: Gauss along x, Kronrod along y; kg the
    // other way round.
    let (mut kk, mut gk, mut kg) = (0.0, 0.0, 0.0);
    for &(xi, wki, wgi) in r {
        let (mut k_row, mut g_row) = (0.0, 0.0);
        for &(yj, wkj, wgj) in r {
            let v = g([cx + hx * xi, cy + hy * yj])?;
            k_row += wkj * v;
            g_row += wgj * v;
        }
        kk += wki * k_row;
        gk += wgi * k_row;
        kg += wki * g_row;
    }
    let area = hx * hy;
    Ok((kk * area, ((kk - gk).abs() + (kk - kg).abs()) * area))
}

/// A leaf on `x` × `y`: the Kronrod value of the whole and of its quarters;
/// the error estimate is the larger of |whole − Σ quarters| (what halving
/// the cells changed) and the quarters' summed |K − G|. Either alone can
/// be fooled: |K − G| by a kink along a cell's diagonal, where both rules
/// err alike (measured: 2e-8 reported for 4e-5 true), the two-level
/// difference by a feature only the quarters resolve.
fn cell(
    g: &impl Fn([f64; 2]) -> Result<f64>,
    r: &[(f64, f64, f64); 15],
    x: [f64; 2],
    y: [f64; 2],
) -> Result<Cell> {
    let (whole, _) = kronrod(g, r, x, y)?;
    let (mx, my) = ((x[0] + x[1]) / 2.0, (y[0] + y[1]) / 2.0);
    let (mut value, mut kg) = (0.0, 0.0);
    for qx in [[x[0], mx], [mx, x[1]]] {
        for qy in [[y[0], my], [my, y[1]]] {
            let (v, e) = kronrod(g, r, qx, qy)?;
            value += v;
            kg += e;
        }
    }
    Ok(Cell {
        x,
        y,
        value,
        error: (whole - value).abs().max(kg),
    })
}

/// ∫∫ over [0, 1]² of `g` by adaptive tensor Gauss–Kronrod (see the module
/// docs), with the square first cut at the u₀ values `breaks` (in (0, 1));
/// stops when the summed error estimate is at most `tolerance` or when
/// `budget` evaluations are spent. An error when `g` returns one (a
/// non-finite value, say) or the tolerance or budget are out of range.
pub fn integrate_square(
    g: impl Fn([f64; 2]) -> Result<f64>,
    breaks: &[f64],
    tolerance: f64,
    budget: usize,
) -> Result<AdaptiveEstimate> {
    if !(tolerance.is_finite() && tolerance >= MIN_TOLERANCE) {
        return Err(Error::invalid(
            "adaptive tolerance",
            format!("{tolerance}; expected a finite number of at least {MIN_TOLERANCE}"),
        ));
    }
    const GRID: usize = 4;
    let mut xs: Vec<f64> = (0..=GRID).map(|i| i as f64 / GRID as f64).collect();
    xs.extend(breaks.iter().copied().filter(|b| *b > 0.0 && *b < 1.0));
    // Columns graded geometrically towards u₀ = 0 and 1 down to a width of
    // tolerance / 100: a sampler sends the far tail of its lobe (and the
    // draws that leave the hemisphere) to a strip along u₀ = 1 whose width
    // shrinks with the lobe, and a strip the first grid does not see is
    // one no error estimate sees (measured: GGX α = 0.02 at 30° lost
    // 2.2e-4 in a strip at u₀ ≈ 1 while reporting 9.7e-5). A strip
    // narrower than the finest column holds less than the tolerance
    // where the weight is at most about 100.
    let levels = (100.0 / tolerance).log2().ceil().clamp(2.0, 45.0) as i32;
    for k in 2..=levels {
        let w = 0.5f64.powi(k);
        xs.push(w);
        xs.push(1.0 - w);
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let first = (xs.len() - 1) * GRID * PER_CELL;
    if budget < first {
        return Err(Error::invalid(
            "adaptive budget",
            format!("{budget} evaluations; at least {first} (the first grid of cells)"),
        ));
    }
    let r = rule();
    let mut heap = BinaryHeap::new();
    for w in xs.windows(2) {
        for j in 0..GRID {
            let y = [j as f64 / GRID as f64, (j + 1) as f64 / GRID as f64];
            heap.push(cell(&g, &r, [w[0], w[1]], y)?);
        }
    }
    let mut evaluations = first;
    let mut error: f64 = heap.iter().map(|c| c.error).sum();
    while error > tolerance && evaluations + 4 * PER_CELL <= budget {
        let c = heap.pop().expect("the heap is never empty");
        let (mx, my) = ((c.x[0] + c.x[1]) / 2.0, (c.y[0] + c.y[1]) / 2.0);
        error -= c.error;
        for qx in [[c.x[0], mx], [mx, c.x[1]]] {
            for qy in [[c.y[0], my], [my, c.y[1]]] {
                let q = cell(&g, &r, qx, qy)?;
                error += q.error;
                heap.push(q);
            }
        }
        evaluations += 4 * PER_CELL;
        if heap.len() % 1024 == 0 {
            // Re-sum now and then: the running total drifts by rounding.
            error = heap.iter().map(|c| c.error).sum();
        }
    }
    // Sum the small cells first.
    let mut cells: Vec<Cell> = heap.into_vec();
    cells.sort_by(|a, b| a.value.abs().total_cmp(&b.value.abs()));
    let value: f64 = cells.iter().map(|c| c.value).sum();
    let error: f64 = cells.iter().map(|c| c.error).sum();
    if !(value.is_finite() && error.is_finite()) {
        return Err(Error::invalid(
            "adaptive integral",
            format!("{value} ± {error} is not finite"),
        ));
    }
    Ok(AdaptiveEstimate {
        estimate: Estimate {
            value,
            error,
            evaluations,
        },
        cells: cells.len(),
        converged: error <= tolerance,
    })
}

/// L_o(ωo) = ∫ f_r(ωo, ωi) L_i(ωi) cos θi dωi to `tolerance` (absolute)
/// within `budget` evaluations, on the unit square of `brdf`'s sampler (see
/// the module docs). `wo` must be a unit vector above the horizon; an error
/// too when the integrand is not finite somewhere.
pub fn reflected_radiance(
    brdf: &(impl Brdf + ?Sized),
    wo: Vector3<f64>,
    incident: impl Fn(Vector3<f64>) -> f64,
    tolerance: f64,
    budget: usize,
) -> Result<AdaptiveEstimate> {
    super::check_direction("outgoing direction", wo)?;
    let g = |u: [f64; 2]| -> Result<f64> {
        let Some(s) = brdf.sample(wo, u) else {
            return Ok(0.0);
        };
        let w = s.weight() * incident(s.wi);
        if w.is_finite() {
            Ok(w)
        } else {
            Err(Error::invalid(
                "BRDF sample weight",
                format!(
                    "{w} at ωi = ({}, {}, {}); the integrand must be finite",
                    s.wi.x, s.wi.y, s.wi.z
                ),
            ))
        }
    };
    integrate_square(g, &brdf.sampler_breaks(), tolerance, budget)
}

/// The directional albedo to `tolerance` within `budget` evaluations
/// ([`reflected_radiance`] under unit incident radiance).
pub fn albedo(
    brdf: &(impl Brdf + ?Sized),
    wo: Vector3<f64>,
    tolerance: f64,
    budget: usize,
) -> Result<AdaptiveEstimate> {
    reflected_radiance(brdf, wo, |_| 1.0, tolerance, budget)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 15-point Kronrod rule integrates x^k exactly for k ≤ 22 and the
    /// embedded 7-point Gauss rule for k ≤ 13 (to rounding).
    #[test]
    fn the_kronrod_and_gauss_rules_have_their_degrees() {
        let r = rule();
        for k in 0..=22 {
            let exact = if k % 2 == 1 {
                0.0
            } else {
                2.0 / (k + 1) as f64
            };
            let kr: f64 = r.iter().map(|&(x, w, _)| w * x.powi(k)).sum();
            assert!((kr - exact).abs() < 1e-15, "Kronrod x^{k}: {kr} vs {exact}");
            if k <= 13 {
                let g: f64 = r.iter().map(|&(x, _, w)| w * x.powi(k)).sum();
                assert!((g - exact).abs() < 1e-15, "Gauss x^{k}: {g} vs {exact}");
            }
        }
        // And the 7-point rule is not exact one degree beyond.
        let g14: f64 = r.iter().map(|&(x, _, w)| w * x.powi(14)).sum();
        assert!((g14 - 2.0 / 15.0).abs() > 1e-6);
    }

    #[test]
    fn a_smooth_integrand_converges_and_a_jump_is_refined() {
        let smooth =
            integrate_square(|u| Ok((u[0] * 3.0).exp() * u[1]), &[], 1e-10, 1_000_000).unwrap();
        let exact = ((3f64).exp() - 1.0) / 3.0 / 2.0;
        assert!(smooth.converged);
        assert!((smooth.estimate.value - exact).abs() <= smooth.estimate.error);
        // A kink along the diagonal (∫∫ max(0, 1 − u₀ − u₁) = 1/6): refined
        // until the estimate meets 1e-7.
        let kink =
            integrate_square(|u| Ok((1.0 - u[0] - u[1]).max(0.0)), &[], 1e-7, 50_000_000).unwrap();
        assert!(kink.converged, "{kink:?}");
        assert!(
            (kink.estimate.value - 1.0 / 6.0).abs() <= kink.estimate.error,
            "{kink:?}"
        );
        // A budget too small to meet the tolerance says so.
        let short = integrate_square(
            |u| Ok(if u[0] + u[1] < 1.0 { 1.0 } else { 0.0 }),
            &[],
            1e-9,
            500_000,
        )
        .unwrap();
        assert!(!short.converged && short.estimate.error > 1e-9, "{short:?}");
        assert!(integrate_square(|_| Ok(1.0), &[], 0.0, 100_000).is_err());
        assert!(integrate_square(|_| Ok(1.0), &[], 1e-6, 10).is_err());
    }
}
