//! How much spectrum a scene needs: the wavelength density and the number
//! of wavelengths per path, chosen from the scene's light spectra before
//! rendering.
//!
//! # The rule
//! 1. The scene's emission spectrum E(λ) = Σₗ Gₗ Lₗ(λ) sums its lights'
//!    spectra weighted by their geometric power factors Gₗ (π·area for an
//!    area light, 4π for a point light, 2π(1 − cos cutoff) for a spot,
//!    π·4πR² for an environment seen by a scene of bounding radius R), so
//!    each light counts by the power it emits.
//! 2. Noise is measured as CIELAB sees it, linearised about the white:
//!    ΔL* ∝ 116 ΔY, Δa* ∝ 500 (ΔX/Xₙ − ΔY), Δb* ∝ 200 (ΔY − ΔZ/Zₙ) (D65
//!    white, Y = 1), so the noise of an estimate (X̂, Ŷ, Ẑ) of a colour of
//!    luminance Y is W = E[ΔL*² + Δa*² + Δb*²] / (116 Y)² ([`lab_noise`]):
//!    chromatic noise counts 4.3 and 1.7 times more than luminance noise,
//!    as it does in a colour difference. The spectral part is that of
//!    estimating the lights' own tristimulus values ∫ E c̄ₖ dλ from the
//!    path's wavelengths: for a density p and n hero wavelengths, V(p, n)
//!    is W of that estimate, exact by [`WavelengthDensity::hero_moments`]
//!    (the three combinations are linear, so their variances are those of
//!    estimates of their own integrals).
//! 3. Two densities are candidates: pbrt-v4's fixed visible density, and
//!    one tabulated on 1 nm cells ∝ E(λ)·(x̄ + ȳ + z̄)(λ), mixed with the
//!    visible density at weight [`DEFENSIVE_WEIGHT`] so that wavelengths
//!    the lights barely emit but the surfaces might still carry keep some
//!    samples (Hesterberg's defensive mixture).
//! 4. The analysis says which density suits the lights, but the image's
//!    noise also comes from the surfaces' spectra and the paths, so the
//!    choice is measured: a pilot render traces two paths in each pixel of
//!    a grid of about [`PILOT_PIXELS`] pixels for each density and each
//!    count n ∈ [`ADAPTIVE_COUNTS`] (4, 8, 16: chart four shows 1 and 2
//!    never competitive), measures their noise W(p, n) in the CIELAB
//!    measure above from the pairs' differences (the square of their mean
//!    amplitude, which a rare bright path does not dominate as it does
//!    their mean square), and keeps the pair that
//!    minimises the work-normalised noise W(p, n)·(1 + γ n), with γ =
//!    [`WAVELENGTH_COST`] the cost of one more wavelength relative to a
//!    path's fixed cost. So a smooth scene buys only the wavelengths that
//!    lower its error per second, and a spiky one gets the emission density.
//!    The pilot costs about 6 × 2 × [`PILOT_PIXELS`] paths (2 % of a
//!    256 × 256 render at 16 spp); its seed is fixed, so the same scene and
//!    seed give the same plan. A known weakness: under FL11 the emission
//!    density's counts come within about 20 % of each other, and the pick
//!    among them varies with the seed; the mean amplitude understates what
//!    a bright path costs at a finite sample count, so it can buy more
//!    wavelengths than pay (16 on the 256 × 256 FL11 box with seed 1,
//!    12–15 % worse at equal time than 8 there).
//!
//! Under D65, V(p, n) for n = 1, 2, 4, 8, 16 is 37, 13, 0.84, 0.016,
//! 1.2e-4 with the visible density and 30, 5.4, 0.65, 0.018, 3.2e-3 with
//! the emission density (better at few wavelengths, worse at many, where
//! the visible density's stratification wins). Under FL11 it is 81, 37,
//! 8.8, 1.35, 0.29 with the visible density and 25, 5.5, 0.38, 0.12, 0.022
//! with the emission density: 23 times lower at n = 4.
//! (`cargo test --lib render::plan -- --nocapture` prints these.)

use crate::error::Result;
use crate::spectrum::dense::{DenselySampled, SpectralFunction};
use crate::spectrum::sampling::WavelengthDensity;

/// The weight of the visible density in the emission density's defensive
/// mixture.
pub const DEFENSIVE_WEIGHT: f64 = 0.25;

/// The cost of one wavelength per path relative to the rest of a path
/// (ray casting, sampling): t(n) ≈ t₀ (1 + γ n). Measured by chart four
/// (`examples/chart_render_spectra.rs`, Cornell box at 128 × 128, 64 spp,
/// both threads): 2.38 s with 1 visible-density wavelength, 3.10 s with 4,
/// 3.87 s with 8 and 5.33 s with 16, so γ ≈ 0.09.
pub const WAVELENGTH_COST: f64 = 0.09;

/// About how many pixels the pilot render traces (two paths each, for each
/// candidate). The estimates themselves vary by about 30 % (coefficient of
/// variation) from seed to seed on the 256 × 256 Cornell box, but all
/// candidates share the pilot's random numbers, so their ranking varies
/// far less: 12 seeds out of 12 pick the same plan there.
pub const PILOT_PIXELS: usize = 1024;

/// The counts the adaptive choice considers.
pub const ADAPTIVE_COUNTS: [usize; 3] = [4, 8, 16];

/// The D65 white's X and Z at Y = 1 (from x, y = 0.3127, 0.3290).
const WHITE_XZ: (f64, f64) = (0.3127 / 0.3290, (1.0 - 0.3127 - 0.3290) / 0.3290);

/// (Y, X/Xₙ − Y, Y − Z/Zₙ) of (X, Y, Z): the directions of L*, a* and b*
/// about the white, before their weights 116, 500 and 200.
pub fn lab_axes(xyz: [f64; 3]) -> [f64; 3] {
    [
        xyz[1],
        xyz[0] / WHITE_XZ.0 - xyz[1],
        xyz[1] - xyz[2] / WHITE_XZ.1,
    ]
}

/// W = (116² v₀ + 500² v₁ + 200² v₂) / (116 y)², the linearised CIELAB
/// noise of variances `var` along [`lab_axes`] for a colour of luminance
/// `y` (0 when y ≤ 0).
pub fn lab_noise(var: &[f64; 3], y: f64) -> f64 {
    if y.is_nan() || y <= 0.0 {
        return 0.0;
    }
    (116f64.powi(2) * var[0] + 500f64.powi(2) * var[1] + 200f64.powi(2) * var[2])
        / (116.0 * y).powi(2)
}

/// The wavelength counts the renderer is built for.
pub const COUNTS: [usize; 5] = [1, 2, 4, 8, 16];

/// A candidate density.
#[derive(Debug, Clone)]
pub struct Candidate {
    /// "visible" or "emission".
    pub name: &'static str,
    /// The density.
    pub density: WavelengthDensity,
}

/// The scene's spectral analysis: both candidate densities.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// The visible and the emission density, in that order (the visible
    /// one alone when the lights emit nothing the observer sees).
    pub candidates: Vec<Candidate>,
}

impl Analysis {
    /// Builds the candidate densities for the emission spectrum `emission`
    /// (E(λ), any scale) with the colour-matching functions `cmfs` (x̄, ȳ,
    /// z̄) on `range`.
    pub fn new(
        emission: impl Fn(f64) -> f64,
        cmfs: &[DenselySampled; 3],
        range: (f64, f64),
    ) -> Result<Analysis> {
        let visible = WavelengthDensity::visible();
        let cells = (range.1 - range.0).round().max(1.0) as usize;
        let weight = |l: f64| {
            emission(l).max(0.0) * (cmfs[0].evaluate(l) + cmfs[1].evaluate(l) + cmfs[2].evaluate(l))
        };
        let mut candidates = vec![Candidate {
            name: "visible",
            density: visible.clone(),
        }];
        // A scene without light (or with light only outside the CMFs'
        // reach) has no emission density: the visible one is used.
        if let Ok(tab) = WavelengthDensity::tabulated(range.0, range.1, cells, weight) {
            candidates.push(Candidate {
                name: "emission",
                density: tab.mixed_with(&visible, DEFENSIVE_WEIGHT, cells)?,
            });
        }
        Ok(Analysis { candidates })
    }
}

/// V(p, n): the noise W ([`lab_noise`]) of estimating the tristimulus
/// values of the emission spectrum `emission` (E(λ), any scale; `cmfs` are
/// x̄, ȳ, z̄) from `n` hero wavelengths drawn from `density`, exact by
/// [`WavelengthDensity::hero_moments`].
pub fn spectral_variance(
    density: &WavelengthDensity,
    n: usize,
    emission: impl Fn(f64) -> f64,
    cmfs: &[DenselySampled; 3],
) -> Result<f64> {
    let integrand = |l: f64| {
        let e = emission(l).max(0.0);
        lab_axes([
            e * cmfs[0].evaluate(l),
            e * cmfs[1].evaluate(l),
            e * cmfs[2].evaluate(l),
        ])
    };
    let (mean, var) = density.hero_moments(n, 4096, integrand)?;
    Ok(lab_noise(&var, mean[0]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colorimetry::Observer;
    use crate::spectrum::{SpectralShape, Spectrum};

    fn cmfs() -> [DenselySampled; 3] {
        let shape = SpectralShape::new(360.0, 830.0, 1.0).unwrap();
        let observer = Observer::cie1931_2();
        let c = observer.cmfs();
        [0, 1, 2].map(|j| DenselySampled::new(&c.column(j).unwrap(), shape).unwrap())
    }

    fn named(name: &str) -> DenselySampled {
        let s = Spectrum::named(name)
            .unwrap()
            .with_interpolator(crate::spectrum::Interpolator::Linear);
        DenselySampled::new(&s, SpectralShape::new(360.0, 830.0, 1.0).unwrap()).unwrap()
    }

    /// V(p, n) at each of [`COUNTS`] for both candidates of `emission`.
    fn variances(emission: &DenselySampled) -> [[f64; 5]; 2] {
        let c = cmfs();
        let a = Analysis::new(|l| emission.evaluate(l), &c, (360.0, 830.0)).unwrap();
        assert_eq!(a.candidates.len(), 2);
        [0, 1].map(|k| {
            COUNTS.map(|n| {
                spectral_variance(&a.candidates[k].density, n, |l| emission.evaluate(l), &c)
                    .unwrap()
            })
        })
    }

    /// Under FL11 the emission density beats the visible one by more than
    /// 3 times at every count, and the spectral variance falls with the
    /// count; under D65 the visible density wins once there are enough
    /// wavelengths to stratify it.
    #[test]
    fn a_line_spectrum_gets_the_emission_density() {
        let [vis, emi] = variances(&named("FL11"));
        println!("FL11 visible {vis:?}\nFL11 emission {emi:?}");
        for i in 0..5 {
            assert!(emi[i] * 3.0 < vis[i], "{vis:?} {emi:?}");
        }
        for v in [vis, emi] {
            assert!(v.windows(2).all(|w| w[1] < w[0]), "{v:?}");
        }
        let [vis, emi] = variances(&named("D65"));
        println!("D65 visible {vis:?}\nD65 emission {emi:?}");
        assert!(vis[4] < emi[4], "{vis:?} {emi:?}");
    }

    /// A scene whose lights emit nothing visible has only the visible
    /// density.
    #[test]
    fn dark_lights_leave_the_visible_density() {
        let a = Analysis::new(|_| 0.0, &cmfs(), (360.0, 830.0)).unwrap();
        assert_eq!(a.candidates.len(), 1);
        assert_eq!(a.candidates[0].name, "visible");
    }
}
