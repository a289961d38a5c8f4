//! Wavelength sampling for spectral Monte Carlo: probability densities over
//! wavelength and hero-wavelength sets drawn from them.
//!
//! A spectral renderer estimates ∫ f(λ) dλ (a tristimulus value: f is the
//! radiance times a colour-matching function) from a few wavelengths per
//! path. [`WavelengthDensity`] is the density p(λ) they are drawn from:
//! uniform, pbrt-v4's fixed "visible" density, or one tabulated from any
//! non-negative function (a scene's emission weighted by the CMFs, say), so
//! that the wavelengths go where the integrand is. [`SampledWavelengths`]
//! holds N wavelengths drawn together by Wilkie et al.'s hero scheme: one
//! uniform number u gives λⱼ = P⁻¹((u + j/N) mod 1), j = 0 … N−1, with P
//! the density's CDF. With a uniform density this is their rotation of the
//! hero wavelength by Δλ/N; for any density each λⱼ is marginally
//! distributed as p and the set is stratified in P, so
//! (1/N) Σⱼ f(λⱼ)/p(λⱼ) is an unbiased, low-variance estimate of ∫ f.
//!
//! # References
//! - Wilkie, A., Nawaz, S., Droske, M., Weidlich, A. & Hanika, J. (2014).
//!   Hero wavelength spectral sampling. *Computer Graphics Forum* 33(4),
//!   123–131. doi:10.1111/cgf.12419
//! - Pharr, M., Jakob, W. & Humphreys, G. (2023). *Physically Based
//!   Rendering*, 4th ed., §4.6.5 (`SampleVisibleWavelengths`, its pdf
//!   0.0039398042 / cosh²(0.0072 (λ − 538)) on 360–830 nm).

use crate::error::{Error, Result};

/// A probability density over wavelength (nm⁻¹), with sampling by its
/// inverse CDF.
#[derive(Debug, Clone, PartialEq)]
pub struct WavelengthDensity {
    kind: Kind,
}

#[derive(Debug, Clone, PartialEq)]
enum Kind {
    Uniform {
        lo: f64,
        hi: f64,
    },
    /// pbrt-v4's sech² density on 360–830 nm.
    Visible,
    /// Piecewise constant on `cells` equal cells over [lo, hi].
    Tabulated {
        lo: f64,
        hi: f64,
        /// The density in each cell, nm⁻¹.
        pdf: Vec<f64>,
        /// The CDF at each cell edge (cells + 1 values, 0 to 1).
        cdf: Vec<f64>,
    },
}

/// The visible density's range, nm.
const VISIBLE: (f64, f64) = (360.0, 830.0);

fn check_range(lo: f64, hi: f64) -> Result<()> {
    if lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo {
        Ok(())
    } else {
        Err(Error::invalid(
            "wavelength range",
            format!("{lo}–{hi} nm; expected 0 < start < end, finite"),
        ))
    }
}

impl WavelengthDensity {
    /// The uniform density on [`lo`, `hi`] nm.
    pub fn uniform(lo: f64, hi: f64) -> Result<Self> {
        check_range(lo, hi)?;
        Ok(WavelengthDensity {
            kind: Kind::Uniform { lo, hi },
        })
    }

    /// pbrt-v4's fixed density for visible light, ∝ 1/cosh²(0.0072 (λ − 538))
    /// on 360–830 nm (a fit to the luminance response, wide enough for the
    /// other CMFs).
    pub fn visible() -> Self {
        WavelengthDensity {
            kind: Kind::Visible,
        }
    }

    /// The density ∝ `f` on [`lo`, `hi`] nm, piecewise constant on `cells`
    /// equal cells (f is evaluated at each cell's midpoint and two quarter
    /// points, so a line narrower than a cell is still seen). Errors when f
    /// is negative or not finite somewhere, or zero everywhere.
    pub fn tabulated(lo: f64, hi: f64, cells: usize, f: impl Fn(f64) -> f64) -> Result<Self> {
        check_range(lo, hi)?;
        if !(1..=1_000_000).contains(&cells) {
            return Err(Error::invalid(
                "wavelength cells",
                format!("{cells}; expected 1 to 1,000,000"),
            ));
        }
        let width = (hi - lo) / cells as f64;
        let mut pdf = Vec::with_capacity(cells);
        for i in 0..cells {
            let a = lo + i as f64 * width;
            let mut v = 0.0;
            for q in [0.25, 0.5, 0.75] {
                let x = f(a + q * width);
                if !(x.is_finite() && x >= 0.0) {
                    return Err(Error::invalid(
                        "wavelength density",
                        format!(
                            "the function is {x} at {} nm; it must be finite and ≥ 0",
                            a + q * width
                        ),
                    ));
                }
                v += x / 3.0;
            }
            pdf.push(v);
        }
        let total: f64 = pdf.iter().sum::<f64>() * width;
        if !(total > 0.0 && total.is_finite()) {
            return Err(Error::invalid(
                "wavelength density",
                "the function is zero over the whole range",
            ));
        }
        let mut cdf = Vec::with_capacity(cells + 1);
        cdf.push(0.0);
        let mut acc = 0.0;
        for p in pdf.iter_mut() {
            *p /= total;
            acc += *p * width;
            cdf.push(acc);
        }
        // Exactly 1 at the end, whatever the rounding.
        let last = cdf[cells];
        for c in cdf.iter_mut() {
            *c /= last;
        }
        Ok(WavelengthDensity {
            kind: Kind::Tabulated { lo, hi, pdf, cdf },
        })
    }

    /// The mixture (1 − `w`) · `self` + `w` · `other`, tabulated on `cells`
    /// cells over `self`'s range: a defensive mixture (Hesterberg 1995)
    /// keeps the density away from zero where `self` has none.
    pub fn mixed_with(&self, other: &WavelengthDensity, w: f64, cells: usize) -> Result<Self> {
        if !(0.0..=1.0).contains(&w) {
            return Err(Error::invalid(
                "mixture weight",
                format!("{w}; expected 0 to 1"),
            ));
        }
        let (lo, hi) = self.range();
        Self::tabulated(lo, hi, cells, |l| {
            (1.0 - w) * self.pdf(l) + w * other.pdf(l)
        })
    }

    /// The range [lo, hi] in nm.
    pub fn range(&self) -> (f64, f64) {
        match self.kind {
            Kind::Uniform { lo, hi } | Kind::Tabulated { lo, hi, .. } => (lo, hi),
            Kind::Visible => VISIBLE,
        }
    }

    /// p(λ), nm⁻¹; 0 outside the range (and for NaN).
    pub fn pdf(&self, lambda: f64) -> f64 {
        let (lo, hi) = self.range();
        if !(lambda >= lo && lambda <= hi) {
            return 0.0;
        }
        match &self.kind {
            Kind::Uniform { .. } => 1.0 / (hi - lo),
            Kind::Visible => {
                let c = (0.0072 * (lambda - 538.0)).cosh();
                0.003_939_804_2 / (c * c)
            }
            Kind::Tabulated { pdf, .. } => {
                let n = pdf.len();
                let i = (((lambda - lo) / (hi - lo) * n as f64) as usize).min(n - 1);
                pdf[i]
            }
        }
    }

    /// The CDF P(λ) = ∫ p from the range's start to `lambda` (0 below the
    /// range, 1 above it).
    pub fn cdf(&self, lambda: f64) -> f64 {
        let (lo, hi) = self.range();
        if lambda.is_nan() {
            return f64::NAN;
        }
        if lambda <= lo {
            return 0.0;
        }
        if lambda >= hi {
            return 1.0;
        }
        match &self.kind {
            Kind::Uniform { .. } => (lambda - lo) / (hi - lo),
            Kind::Visible => {
                // ∫ A / cosh²(a (λ − 538)) dλ = (A/a) tanh(a (λ − 538)).
                let (a, c) = (0.0072, 0.003_939_804_2 / 0.0072);
                (c * ((a * (lambda - 538.0)).tanh() - (a * (lo - 538.0)).tanh())).clamp(0.0, 1.0)
            }
            Kind::Tabulated { pdf, cdf, .. } => {
                let n = pdf.len();
                let width = (hi - lo) / n as f64;
                let i = (((lambda - lo) / width) as usize).min(n - 1);
                (cdf[i] + (lambda - (lo + i as f64 * width)) * pdf[i]).clamp(0.0, 1.0)
            }
        }
    }

    /// The wavelength at CDF value `u` ∈ [0, 1).
    pub fn sample(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        match &self.kind {
            Kind::Uniform { lo, hi } => lo + u * (hi - lo),
            Kind::Visible => (538.0 - 138.888_889 * (0.856_910_62 - 1.827_501_97 * u).atanh())
                .clamp(VISIBLE.0, VISIBLE.1),
            Kind::Tabulated { lo, hi, pdf, cdf } => {
                // The cell whose CDF interval holds u, skipping empty cells.
                let i = cdf.partition_point(|&c| c <= u).clamp(1, pdf.len()) - 1;
                let width = (hi - lo) / pdf.len() as f64;
                let within = if pdf[i] > 0.0 {
                    ((u - cdf[i]) / (pdf[i] * width)).clamp(0.0, 1.0)
                } else {
                    0.5
                };
                lo + (i as f64 + within) * width
            }
        }
    }
}

impl WavelengthDensity {
    /// The mean and variance of the `n`-wavelength hero estimator
    /// (1/n) Σⱼ f(λⱼ)/p(λⱼ) of ∫ f dλ under this density, for each of the
    /// K components of `f` (X, Y, Z, say): the estimator is a function of
    /// one uniform u, periodic with period 1/n, so its moments are
    /// integrals over u ∈ [0, 1/n), taken here by the midpoint rule on the
    /// partition made of `steps` equal steps in u and the images of `steps`
    /// equal steps in λ (so that low-density stretches, where f/p is large,
    /// are resolved too), and at a tabulated density's cell edges, where
    /// the pdf jumps. This is how a renderer can compare densities and
    /// wavelength counts for a scene's spectra before rendering: the
    /// variance is the spectral part of the colour noise.
    ///
    /// ```
    /// use tristimulus::spectrum::sampling::WavelengthDensity;
    /// // f ∝ p: the estimator is exact, variance 0.
    /// let d = WavelengthDensity::uniform(400.0, 700.0)?;
    /// let (mean, var) = d.hero_moments(4, 1000, |_| [2.0])?;
    /// assert!((mean[0] - 600.0).abs() < 1e-9 && var[0].abs() < 1e-9);
    /// # Ok::<(), tristimulus::Error>(())
    /// ```
    ///
    /// Errors when `n` or `steps` is 0.
    pub fn hero_moments<const K: usize>(
        &self,
        n: usize,
        steps: usize,
        f: impl Fn(f64) -> [f64; K],
    ) -> Result<([f64; K], [f64; K])> {
        if n == 0 || steps == 0 {
            return Err(Error::invalid(
                "hero moments",
                format!("{n} wavelengths on {steps} steps; both must be at least 1"),
            ));
        }
        // Break [0, 1/n) at `steps` equal steps in u and at the images of
        // `steps` equal steps in λ (u = P(λ) mod 1/n), so that both where
        // the density is high and where it is low are resolved.
        let period = 1.0 / n as f64;
        let (lo, hi) = self.range();
        let mut breaks: Vec<f64> = (0..=steps)
            .map(|k| k as f64 * period / steps as f64)
            .collect();
        for i in 0..=steps {
            let c = self.cdf(lo + (hi - lo) * i as f64 / steps as f64);
            breaks.push(c - (c / period).floor() * period);
        }
        // A tabulated density's pdf jumps at its cell edges: break there.
        if let Kind::Tabulated { cdf, .. } = &self.kind {
            breaks.extend(cdf.iter().map(|&c| c - (c / period).floor() * period));
        }
        breaks.retain(|u| (0.0..=period).contains(u));
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        let (mut sum, mut sum2) = ([0.0; K], [0.0; K]);
        for pair in breaks.windows(2) {
            let (u, width) = (0.5 * (pair[0] + pair[1]), (pair[1] - pair[0]) * n as f64);
            let mut est = [0.0; K];
            for j in 0..n {
                let lambda = self.sample(u + j as f64 * period);
                let p = self.pdf(lambda);
                if p > 0.0 {
                    let v = f(lambda);
                    for k in 0..K {
                        est[k] += v[k] / (p * n as f64);
                    }
                }
            }
            for k in 0..K {
                sum[k] += width * est[k];
                sum2[k] += width * est[k] * est[k];
            }
        }
        let mean = sum;
        let mut var = [0.0; K];
        for k in 0..K {
            var[k] = (sum2[k] - mean[k] * mean[k]).max(0.0);
        }
        Ok((mean, var))
    }
}

/// N wavelengths drawn together (hero wavelength sampling) and the density
/// each was drawn from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledWavelengths<const N: usize> {
    lambda: [f64; N],
    pdf: [f64; N],
}

impl<const N: usize> SampledWavelengths<N> {
    /// Wavelengths `lambda` (nm) chosen by the caller, and the densities
    /// `pdf` (nm⁻¹) they were drawn from, for [`Self::estimate`]; a density
    /// of 0 marks a wavelength that contributes nothing.
    ///
    /// ```
    /// use tristimulus::spectrum::sampling::SampledWavelengths;
    /// let w = SampledWavelengths::from_parts([500.0, 600.0], [0.01, 0.01]);
    /// assert_eq!(w.estimate(&[1.0, 3.0]), 200.0);
    /// ```
    pub fn from_parts(lambda: [f64; N], pdf: [f64; N]) -> Self {
        SampledWavelengths { lambda, pdf }
    }

    /// λⱼ = P⁻¹((u + j/N) mod 1) from `density` (see the module docs).
    pub fn sample(density: &WavelengthDensity, u: f64) -> Self {
        let mut lambda = [0.0; N];
        let mut pdf = [0.0; N];
        for j in 0..N {
            let uj = (u + j as f64 / N as f64).fract();
            lambda[j] = density.sample(uj);
            pdf[j] = density.pdf(lambda[j]);
        }
        SampledWavelengths { lambda, pdf }
    }

    /// The wavelengths, nm; the first is the hero.
    pub fn lambda(&self) -> &[f64; N] {
        &self.lambda
    }

    /// The density each was drawn from, nm⁻¹ (0 once terminated).
    pub fn pdf(&self) -> &[f64; N] {
        &self.pdf
    }

    /// Keeps only the hero wavelength, as when a dispersive interface sends
    /// each wavelength its own way: the others' densities become 0 and the
    /// hero's is divided by N, so the estimator stays unbiased (pbrt-v4's
    /// `TerminateSecondary`).
    pub fn terminate_secondary(&mut self) {
        if self.is_secondary_terminated() {
            return;
        }
        for p in self.pdf.iter_mut().skip(1) {
            *p = 0.0;
        }
        self.pdf[0] /= N as f64;
    }

    /// Whether [`Self::terminate_secondary`] has been called.
    pub fn is_secondary_terminated(&self) -> bool {
        N > 1 && self.pdf[1..].iter().all(|&p| p == 0.0)
    }

    /// The estimate (1/N) Σⱼ f(λⱼ)/p(λⱼ) of ∫ f dλ for values `f` at
    /// these wavelengths (wavelengths with p = 0 contribute nothing).
    pub fn estimate(&self, f: &[f64; N]) -> f64 {
        let s: f64 = f
            .iter()
            .zip(&self.pdf)
            .filter(|&(_, &p)| p > 0.0)
            .map(|(v, p)| v / p)
            .sum();
        s / N as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radiometry::hemisphere::SplitMix64;

    fn densities() -> Vec<(&'static str, WavelengthDensity)> {
        // A spiky density: two narrow lines on a low floor.
        let spiky = |l: f64| {
            0.01 + 50.0 * (-((l - 546.0) / 1.5f64).powi(2)).exp()
                + 30.0 * (-((l - 611.0) / 2.0f64).powi(2)).exp()
        };
        vec![
            ("uniform", WavelengthDensity::uniform(360.0, 830.0).unwrap()),
            ("visible", WavelengthDensity::visible()),
            (
                "spiky",
                WavelengthDensity::tabulated(360.0, 830.0, 470, spiky).unwrap(),
            ),
        ]
    }

    /// The hero moments agree with brute force: the mean of the estimator
    /// over 200,000 fixed-seed draws is within 5 standard errors of the
    /// computed mean (which is ∫ f), and the sample variance within 5 %
    /// (its own relative standard error is about √(2/n) ≈ 0.3 % for a
    /// near-Gaussian estimator, more for a skewed one).
    #[test]
    fn hero_moments_match_brute_force() {
        let f = |l: f64| {
            [
                (-((l - 550.0) / 40.0f64).powi(2)).exp(),
                (l / 500.0).powi(3),
            ]
        };
        for (name, d) in densities() {
            for n in [1usize, 4] {
                let (mean, var) = d.hero_moments(n, 20_000, f).unwrap();
                let draws = 200_000;
                let mut rng = SplitMix64::new(5);
                let (mut s, mut s2) = ([0.0; 2], [0.0; 2]);
                for _ in 0..draws {
                    let u = rng.next_f64();
                    let mut e = [0.0; 2];
                    for j in 0..n {
                        let l = d.sample((u + j as f64 / n as f64).fract());
                        let v = f(l);
                        for k in 0..2 {
                            e[k] += v[k] / (d.pdf(l) * n as f64);
                        }
                    }
                    for k in 0..2 {
                        s[k] += e[k];
                        s2[k] += e[k] * e[k];
                    }
                }
                let (lo, hi) = d.range();
                let exact = [
                    40.0 * std::f64::consts::PI.sqrt() / 2.0
                        * (libm::erf((hi - 550.0) / 40.0) - libm::erf((lo - 550.0) / 40.0)),
                    (hi.powi(4) - lo.powi(4)) / (4.0 * 500f64.powi(3)),
                ];
                for k in 0..2 {
                    let m = s[k] / draws as f64;
                    let v = s2[k] / draws as f64 - m * m;
                    let se = (v / draws as f64).sqrt();
                    assert!(
                        (mean[k] - exact[k]).abs() < 1e-6 * exact[k],
                        "{name} n={n}: {mean:?} vs {exact:?}"
                    );
                    assert!(
                        (m - mean[k]).abs() <= 5.0 * se,
                        "{name} n={n}: {m} vs {}",
                        mean[k]
                    );
                    assert!(
                        (v / var[k] - 1.0).abs() < 0.05,
                        "{name} n={n}: var {v} vs {}",
                        var[k]
                    );
                }
            }
        }
        assert!(
            WavelengthDensity::visible()
                .hero_moments(0, 10, |_| [1.0])
                .is_err()
        );
    }

    #[test]
    fn densities_integrate_to_one() {
        for (name, d) in densities() {
            let (lo, hi) = d.range();
            // 400 steps per nanometre: the tabulated cells' edges fall on
            // step edges, so the midpoint rule is exact for them.
            let n = 188_000;
            let h = (hi - lo) / n as f64;
            let total: f64 = (0..n).map(|i| d.pdf(lo + (i as f64 + 0.5) * h) * h).sum();
            // The visible pdf's constant is pbrt's to 8 digits.
            assert!((total - 1.0).abs() < 1e-6, "{name}: {total}");
            assert_eq!(d.pdf(lo - 1.0), 0.0);
            assert_eq!(d.pdf(f64::NAN), 0.0);
        }
    }

    #[test]
    fn sampling_inverts_the_cdf() {
        // The fraction of draws below λ is the CDF there (Kolmogorov–Smirnov
        // at 100,000 draws: the largest gap stays below 1.63/√n, the 1 %
        // critical value).
        for (name, d) in densities() {
            let (lo, hi) = d.range();
            let mut rng = SplitMix64::new(7);
            let n = 100_000;
            let mut draws: Vec<f64> = (0..n).map(|_| d.sample(rng.next_f64())).collect();
            draws.sort_by(f64::total_cmp);
            let mut worst: f64 = 0.0;
            for k in (0..n).step_by(97) {
                worst = worst.max((d.cdf(draws[k]) - k as f64 / n as f64).abs());
            }
            assert!(worst < 1.63 / (n as f64).sqrt(), "{name}: KS {worst}");
            assert!(draws[0] >= lo && draws[n - 1] <= hi, "{name}");
        }
    }

    #[test]
    fn the_cdf_is_the_integral_of_the_pdf() {
        for (name, d) in densities() {
            let (lo, hi) = d.range();
            for x in [400.0, 546.0, 600.5, 611.0, 700.0] {
                let m = ((x - lo) * 400.0) as usize;
                let h = (x - lo) / m as f64;
                let integral: f64 = (0..m).map(|i| d.pdf(lo + (i as f64 + 0.5) * h) * h).sum();
                // The midpoint rule's error on the smooth densities, and on
                // the tabulated one's partial last cell, stays below 1e-6.
                assert!(
                    (d.cdf(x) - integral).abs() < 1e-6,
                    "{name} at {x}: {} vs {integral}",
                    d.cdf(x)
                );
            }
            assert_eq!((d.cdf(lo), d.cdf(hi)), (0.0, 1.0), "{name}");
        }
    }

    #[test]
    fn hero_sets_are_stratified_and_unbiased() {
        // ∫ f over 360–830 nm for a CMF-like bump, estimated from 4 hero
        // wavelengths per sample: unbiased (within 5 standard errors), and
        // with less variance than 4 independent wavelengths.
        let f = |l: f64| (-((l - 560.0) / 60.0f64).powi(2)).exp();
        let exact = 60.0
            * std::f64::consts::PI.sqrt()
            * 0.5
            * (libm::erf(270.0 / 60.0) + libm::erf(200.0 / 60.0));
        for (name, d) in densities() {
            let mut rng = SplitMix64::new(11);
            let n = 20_000;
            let (mut sum, mut sum2, mut ind_sum2) = (0.0, 0.0, 0.0);
            for _ in 0..n {
                let s = SampledWavelengths::<4>::sample(&d, rng.next_f64());
                let values = s.lambda().map(f);
                let e = s.estimate(&values);
                sum += e;
                sum2 += e * e;
                // Four independent draws for comparison.
                let mut ind = 0.0;
                for _ in 0..4 {
                    let l = d.sample(rng.next_f64());
                    ind += f(l) / d.pdf(l) / 4.0;
                }
                ind_sum2 += (ind - exact) * (ind - exact);
            }
            let mean = sum / n as f64;
            let var = sum2 / n as f64 - mean * mean;
            let se = (var / n as f64).sqrt();
            assert!(
                (mean - exact).abs() <= 5.0 * se + 1e-12,
                "{name}: {mean} vs {exact}"
            );
            assert!(
                var < ind_sum2 / n as f64,
                "{name}: stratification did not help"
            );
        }
    }

    #[test]
    fn terminating_secondaries_keeps_the_estimate_unbiased() {
        let d = WavelengthDensity::uniform(400.0, 700.0).unwrap();
        let mut s = SampledWavelengths::<4>::sample(&d, 0.3);
        s.terminate_secondary();
        assert!(s.is_secondary_terminated());
        assert_eq!(s.pdf()[1..], [0.0; 3]);
        // A constant 1 over 300 nm: the hero alone gives 300 exactly.
        assert!((s.estimate(&[1.0; 4]) - 300.0).abs() < 1e-12);
        s.terminate_secondary();
        assert!((s.estimate(&[1.0; 4]) - 300.0).abs() < 1e-12);
    }

    #[test]
    fn bad_densities_are_errors() {
        assert!(WavelengthDensity::uniform(500.0, 400.0).is_err());
        assert!(WavelengthDensity::tabulated(400.0, 700.0, 10, |_| 0.0).is_err());
        assert!(WavelengthDensity::tabulated(400.0, 700.0, 10, |_| -1.0).is_err());
        assert!(WavelengthDensity::tabulated(400.0, 700.0, 10, |_| f64::NAN).is_err());
        assert!(WavelengthDensity::tabulated(400.0, 700.0, 0, |_| 1.0).is_err());
        let u = WavelengthDensity::uniform(400.0, 700.0).unwrap();
        assert!(
            u.mixed_with(&WavelengthDensity::visible(), 1.5, 10)
                .is_err()
        );
        let m = u
            .mixed_with(&WavelengthDensity::visible(), 0.5, 300)
            .unwrap();
        assert!(m.pdf(550.0) > 0.0);
    }
}
