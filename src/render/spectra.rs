//! Scene spectra as the renderer evaluates them: reflectances, illuminants
//! and unbounded values (indices of refraction) converted once at load into
//! forms that are cheap per wavelength.
//!
//! RGB reflectances are upsampled by Jakob & Hanika's sigmoid polynomials
//! ([`crate::recovery::jakob2019`]); RGB illuminants as Mitsuba's
//! `srgb_d65` (2·max(rgb) times the reflectance fitted to rgb / (2·max(rgb)),
//! times D65 normalised to Y = 1); a constant is D65 scaled to Y = 1 in an
//! emitter and itself elsewhere; λ:value lists and `.spd` files are
//! interpolated linearly, 0 outside their range, and used as given (in an
//! emitter, spectral radiance in W·m⁻²·sr⁻¹·nm⁻¹), as Mitsuba 3.9.1 uses
//! them (checked by rendering: python-check/render_compare.py --features).
//!
//! An RGB render ([`Transport::Rgb`], Mitsuba's `scalar_rgb` for our
//! purposes) carries linear Rec.709/sRGB instead: RGB values are used as
//! given, a constant c is (c, c, c) (in an emitter, D65 at Y = c, which is
//! RGB (c, c, c)), and a spectrum is reduced to the RGB of its tristimulus
//! values once at load: a reflectance's under D65 (white at Y = 1), an
//! emitter's in the film's units (Y = ∫ L ȳ dλ / ∫ ȳ dλ), and an index of
//! refraction's with the equal-energy weighting, divided by that of a
//! constant 1 so that a constant stays (c, c, c). Sums over 360–830 nm at
//! 1 nm. Such a [`RenderSpectrum::Rgb`] is piecewise constant in three
//! bands ([`RGB_BANDS`]), and the RGB render traces one wavelength per
//! band ([`RGB_WAVELENGTHS`]), so the spectral integrator carries it
//! unchanged.

use crate::colorimetry::Observer;
use crate::error::{Error, Result};
use crate::models::rgb::RgbSpace;
use crate::recovery::jakob2019::{Fitter, SigmoidPolynomial};
use crate::spectrum::blackbody::PlanckConstants;
use crate::spectrum::dense::{Blackbody, DenselySampled, SpectralFunction};
use crate::spectrum::extrapolation::Extrapolator;
use crate::spectrum::io::read_spd;
use crate::spectrum::{SpectralShape, Spectrum};

use super::scene::SpectrumValue;

/// Mitsuba's tabulated spectra are 0 outside their wavelengths.
const ZERO: Extrapolator = Extrapolator::Fill {
    left: 0.0,
    right: 0.0,
};

/// How a render carries colour along its paths.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Transport {
    /// Spectrally, at hero wavelengths (the default).
    #[default]
    Spectral,
    /// In linear Rec.709/sRGB, three channels, as an RGB renderer
    /// (Mitsuba's `scalar_rgb`) does: RGB values are used as given, a
    /// constant c is (c, c, c), and a spectrum becomes the RGB of its
    /// tristimulus values once at load (a reflectance's under D65, an
    /// emitter's in the film's units, an index of refraction's with
    /// equal-energy weights, scaled so that a constant stays constant). A
    /// dispersive index becomes its ȳ-weighted mean. RGB transport is
    /// faster per path and free of colour noise, but biased wherever
    /// spectra interact: a reflectance under a spiky light such as FL11
    /// reflects a different colour than the product of their RGBs.
    Rgb,
}

/// The bands in which an RGB spectrum holds its blue, green and red
/// values: below 490 nm, 490–590 nm, above 590 nm (nm).
pub(crate) const RGB_BANDS: (f64, f64) = (490.0, 590.0);

/// The wavelengths an RGB render traces, one in each band: red, green,
/// blue (nm).
pub(crate) const RGB_WAVELENGTHS: [f64; 3] = [610.0, 550.0, 465.0];

/// A spectrum as the renderer evaluates it.
#[derive(Debug, Clone)]
pub(crate) enum RenderSpectrum {
    Constant(f64),
    /// Linear sRGB (r, g, b), held in the bands of [`RGB_BANDS`].
    Rgb([f64; 3]),
    /// `scale` · R(λ) · (`illuminant`(λ) or 1).
    Sigmoid {
        poly: SigmoidPolynomial,
        scale: f64,
        illuminant: Option<DenselySampled>,
    },
    Table {
        table: DenselySampled,
        scale: f64,
    },
}

impl RenderSpectrum {
    pub(crate) fn eval(&self, lambda: f64) -> f64 {
        match self {
            RenderSpectrum::Constant(v) => *v,
            RenderSpectrum::Rgb(c) => c[rgb_channel(lambda)],
            RenderSpectrum::Sigmoid {
                poly,
                scale,
                illuminant,
            } => {
                let r = scale * poly.eval(lambda);
                match illuminant {
                    Some(i) => r * i.evaluate(lambda),
                    None => r,
                }
            }
            RenderSpectrum::Table { table, scale } => scale * table.evaluate(lambda),
        }
    }

    /// The values at each of `lambdas` (the variant matched once).
    #[inline]
    pub(crate) fn eval_all<const N: usize>(&self, lambdas: &[f64; N]) -> [f64; N] {
        match self {
            RenderSpectrum::Constant(v) => [*v; N],
            RenderSpectrum::Rgb(c) => lambdas.map(|l| c[rgb_channel(l)]),
            RenderSpectrum::Sigmoid {
                poly,
                scale,
                illuminant,
            } => {
                let r = lambdas.map(|l| scale * poly.eval(l));
                match illuminant {
                    Some(i) => std::array::from_fn(|j| r[j] * i.evaluate(lambdas[j])),
                    None => r,
                }
            }
            RenderSpectrum::Table { table, scale } => lambdas.map(|l| scale * table.evaluate(l)),
        }
    }
}

/// An error naming `what` and the wavelength where `s` (a `quantity`) is
/// negative or not finite, checked at every nm of [`RANGE`].
pub(crate) fn non_negative(s: &RenderSpectrum, what: &str, quantity: &str) -> Result<()> {
    for i in 0..=((RANGE.1 - RANGE.0) as usize) {
        let lambda = RANGE.0 + i as f64;
        let v = s.eval(lambda);
        if !(v >= 0.0 && v.is_finite()) {
            return Err(Error::invalid(
                "scene",
                format!(
                    "{what}: its {quantity} is {v} at {lambda} nm; expected a finite value ≥ 0"
                ),
            ));
        }
    }
    Ok(())
}

/// The channel (0 red, 1 green, 2 blue) whose band holds `lambda`.
#[inline]
fn rgb_channel(lambda: f64) -> usize {
    if lambda < RGB_BANDS.0 {
        2
    } else if lambda < RGB_BANDS.1 {
        1
    } else {
        0
    }
}

/// What a spectrum stands for, which decides how it becomes RGB.
#[derive(Clone, Copy)]
enum Role {
    Reflectance,
    Emission,
    Unbounded,
}

/// Converts scene spectra: the fitter, D65 normalised to Y = 1, ∫ȳ.
pub(crate) struct Spectra {
    transport: Transport,
    fitter: Fitter,
    srgb: RgbSpace,
    d65: DenselySampled,
    /// x̄, ȳ, z̄ on 360–830 nm at 1 nm, and ∫ȳ dλ there.
    pub(crate) cmfs: [DenselySampled; 3],
    pub(crate) int_y: f64,
}

pub(crate) const RANGE: (f64, f64) = (360.0, 830.0);

impl Spectra {
    pub(crate) fn new(observer: &Observer, transport: Transport) -> Result<Self> {
        let shape = SpectralShape::new(RANGE.0, RANGE.1, 1.0)?;
        let cmfs = observer.cmfs();
        let table = |j| -> Result<DenselySampled> { DenselySampled::new(&cmfs.column(j)?, shape) };
        let cmfs = [table(0)?, table(1)?, table(2)?];
        let w = shape.wavelengths();
        let d = Spectrum::named("D65")?.sample(&w)?;
        let int_y: f64 = w.iter().map(|&l| cmfs[1].evaluate(l)).sum();
        let int_dy: f64 = w
            .iter()
            .zip(&d)
            .map(|(&l, v)| v * cmfs[1].evaluate(l))
            .sum();
        // D65 · ∫ȳ / ∫D65 ȳ has Y = 1 in the film's units.
        let normalised = Spectrum::new(w, d.iter().map(|v| v * int_y / int_dy).collect())?;
        Ok(Spectra {
            transport,
            fitter: Fitter::cie1931_d65()?,
            srgb: RgbSpace::srgb(),
            d65: DenselySampled::new(&normalised, shape)?,
            cmfs,
            int_y,
        })
    }

    /// Whether this converts for an RGB render.
    pub(crate) fn is_rgb(&self) -> bool {
        self.transport == Transport::Rgb
    }

    /// A reflectance (bounded by 1 where physical); an error when it is
    /// negative or not finite anywhere in 360–830 nm.
    pub(crate) fn reflectance(&self, v: &SpectrumValue, what: &str) -> Result<RenderSpectrum> {
        match (self.transport, v) {
            (Transport::Spectral, _) | (_, SpectrumValue::Uniform(_)) => {
                self.reflectance_spectral(v, what)
            }
            (Transport::Rgb, SpectrumValue::Rgb(c)) => Ok(RenderSpectrum::Rgb(*c)),
            (Transport::Rgb, _) => {
                Ok(self.to_rgb(&self.reflectance_spectral(v, what)?, Role::Reflectance))
            }
        }
    }

    /// An emitter's radiance or intensity.
    pub(crate) fn illuminant(&self, v: &SpectrumValue, what: &str) -> Result<RenderSpectrum> {
        match (self.transport, v) {
            (Transport::Spectral, _) => self.illuminant_spectral(v, what),
            (Transport::Rgb, SpectrumValue::Rgb(c)) => Ok(RenderSpectrum::Rgb(*c)),
            // D65 at Y = c is RGB (c, c, c).
            (Transport::Rgb, SpectrumValue::Uniform(c)) => Ok(RenderSpectrum::Rgb([*c; 3])),
            (Transport::Rgb, _) => {
                Ok(self.to_rgb(&self.illuminant_spectral(v, what)?, Role::Emission))
            }
        }
    }

    /// An unbounded value (an index of refraction η or k): constants and
    /// spectra as given, no normalisation.
    pub(crate) fn unbounded(&self, v: &SpectrumValue, what: &str) -> Result<RenderSpectrum> {
        let s = self.unbounded_spectral(v, what)?;
        Ok(self.unbounded_for_transport(s))
    }

    /// `s`, an unbounded spectrum, as this transport carries it.
    pub(crate) fn unbounded_for_transport(&self, s: RenderSpectrum) -> RenderSpectrum {
        match self.transport {
            Transport::Spectral => s,
            Transport::Rgb => self.to_rgb(&s, Role::Unbounded),
        }
    }

    /// The ȳ-weighted mean of `s` over 360–830 nm (an RGB render's single
    /// index of refraction for a dispersive one).
    pub(crate) fn luminous_mean(&self, s: &RenderSpectrum) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..=((RANGE.1 - RANGE.0) as usize) {
            let l = RANGE.0 + i as f64;
            let y = self.cmfs[1].evaluate(l);
            num += s.eval(l) * y;
            den += y;
        }
        num / den
    }

    /// The RGB of spectrum `s` in its `role` (module docs); constants and
    /// RGB values pass unchanged.
    fn to_rgb(&self, s: &RenderSpectrum, role: Role) -> RenderSpectrum {
        if matches!(s, RenderSpectrum::Constant(_) | RenderSpectrum::Rgb(_)) {
            return s.clone();
        }
        let xyz_of = |f: &dyn Fn(f64) -> f64| {
            let mut xyz = [0.0; 3];
            for i in 0..=((RANGE.1 - RANGE.0) as usize) {
                let l = RANGE.0 + i as f64;
                let v = f(l);
                for (k, c) in xyz.iter_mut().enumerate() {
                    *c += v * self.cmfs[k].evaluate(l);
                }
            }
            xyz.map(|c| c / self.int_y)
        };
        // The film's own matrices (exact inverses of each other).
        let srgb = self.srgb.with_derived_matrices();
        let rgb_of =
            |xyz: [f64; 3]| srgb.xyz_to_rgb(crate::xyz::Xyz::new(xyz[0], xyz[1], xyz[2]), false);
        let rgb = match role {
            // D65 is normalised to Y = 1, so a white reflectance has Y = 1.
            Role::Reflectance => rgb_of(xyz_of(&|l| s.eval(l) * self.d65.evaluate(l))),
            Role::Emission => rgb_of(xyz_of(&|l| s.eval(l))),
            Role::Unbounded => {
                let v = rgb_of(xyz_of(&|l| s.eval(l)));
                let one = rgb_of(xyz_of(&|_| 1.0));
                std::array::from_fn(|k| v[k] / one[k])
            }
        };
        RenderSpectrum::Rgb(rgb)
    }

    /// The spectral form of a reflectance (an RGB render reduces it to
    /// RGB after), checked: negative or non-finite values are errors (an
    /// RGB reduction may be negative, out of the sRGB gamut; the
    /// reflectance may not).
    fn reflectance_spectral(&self, v: &SpectrumValue, what: &str) -> Result<RenderSpectrum> {
        let s = self.reflectance_spectral_unchecked(v, what)?;
        non_negative(&s, what, "reflectance")?;
        Ok(s)
    }

    fn reflectance_spectral_unchecked(
        &self,
        v: &SpectrumValue,
        what: &str,
    ) -> Result<RenderSpectrum> {
        match v {
            SpectrumValue::Uniform(x) => Ok(RenderSpectrum::Constant(*x)),
            SpectrumValue::Rgb(rgb) => Ok(RenderSpectrum::Sigmoid {
                poly: self.fitter.fit_rgb(*rgb, &self.srgb)?.coefficients,
                scale: 1.0,
                illuminant: None,
            }),
            SpectrumValue::Spectrum(pairs) => self.table(pairs, 1.0),
            SpectrumValue::File(path) => self.file(path, 1.0),
            SpectrumValue::Blackbody { .. } => Err(Error::invalid(
                "scene",
                format!("{what}: a blackbody is an emission spectrum, not a reflectance"),
            )),
        }
    }

    pub(crate) fn unbounded_spectral(
        &self,
        v: &SpectrumValue,
        what: &str,
    ) -> Result<RenderSpectrum> {
        match v {
            SpectrumValue::Uniform(x) => Ok(RenderSpectrum::Constant(*x)),
            SpectrumValue::Spectrum(pairs) => self.table(pairs, 1.0),
            SpectrumValue::File(path) => self.file(path, 1.0),
            other => Err(Error::invalid(
                "scene",
                format!(
                    "{what}: {other:?} as an index of refraction; give a number, \
                     λ:value pairs or a file"
                ),
            )),
        }
    }

    fn illuminant_spectral(&self, v: &SpectrumValue, what: &str) -> Result<RenderSpectrum> {
        match v {
            SpectrumValue::Uniform(x) => Ok(RenderSpectrum::Table {
                table: self.d65.clone(),
                scale: *x,
            }),
            SpectrumValue::Rgb(rgb) => {
                let scale = 2.0 * rgb.iter().cloned().fold(0.0, f64::max);
                if scale == 0.0 {
                    return Ok(RenderSpectrum::Constant(0.0));
                }
                let reduced = rgb.map(|c| c / scale);
                Ok(RenderSpectrum::Sigmoid {
                    poly: self.fitter.fit_rgb(reduced, &self.srgb)?.coefficients,
                    scale,
                    illuminant: Some(self.d65.clone()),
                })
            }
            SpectrumValue::Spectrum(pairs) => self.table(pairs, 1.0),
            SpectrumValue::File(path) => self.file(path, 1.0),
            // Planck's law in W·m⁻²·sr⁻¹·nm⁻¹, as Mitsuba's `blackbody`.
            SpectrumValue::Blackbody {
                temperature_k,
                scale,
            } => {
                let bb = Blackbody::new(*temperature_k, PlanckConstants::CODATA_2018)
                    .map_err(|e| Error::invalid("scene", format!("{what}: {e}")))?;
                let shape = SpectralShape::new(RANGE.0, RANGE.1, 1.0)?;
                let w = shape.wavelengths();
                let v = w.iter().map(|&l| bb.evaluate(l)).collect();
                Ok(RenderSpectrum::Table {
                    table: DenselySampled::new(&Spectrum::new(w, v)?, shape)?,
                    scale: *scale,
                })
            }
        }
    }

    fn file(&self, path: &std::path::Path, scale: f64) -> Result<RenderSpectrum> {
        let s = read_spd(path)?
            .with_interpolator(crate::spectrum::Interpolator::Linear)
            .with_extrapolator(ZERO);
        overlaps_range(&s, &path.display().to_string())?;
        Ok(RenderSpectrum::Table {
            table: DenselySampled::new(&s, SpectralShape::new(RANGE.0, RANGE.1, 1.0)?)?,
            scale,
        })
    }

    fn table(&self, pairs: &[(f64, f64)], scale: f64) -> Result<RenderSpectrum> {
        let (w, v): (Vec<f64>, Vec<f64>) = pairs.iter().cloned().unzip();
        let s = Spectrum::new(w, v)?
            .with_interpolator(crate::spectrum::Interpolator::Linear)
            .with_extrapolator(ZERO);
        overlaps_range(&s, "the λ:value pairs")?;
        Ok(RenderSpectrum::Table {
            table: DenselySampled::new(&s, SpectralShape::new(RANGE.0, RANGE.1, 1.0)?)?,
            scale,
        })
    }
}

/// Refuses a spectrum whose wavelengths all lie outside [`RANGE`]: zero
/// beyond its data, it would render black (a file in metres or µm, say).
fn overlaps_range(s: &Spectrum, source: &str) -> Result<()> {
    let w = s.wavelengths();
    let (lo, hi) = (w[0], w[w.len() - 1]);
    if hi < RANGE.0 || lo > RANGE.1 {
        return Err(Error::invalid(
            "scene",
            format!(
                "spectrum {source}: its wavelengths {}–{} nm lie outside the rendered {}–{} nm \
                 (wavelengths are in nanometres), so it would be zero at every one drawn",
                crate::spectrum::io::format_f64(lo),
                crate::spectrum::io::format_f64(hi),
                RANGE.0,
                RANGE.1
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spectrum_outside_the_rendered_range_is_refused_not_rendered_black() {
        let spectra = rgb_spectra();
        for pairs in [
            vec![(4e-7, 1.0), (7e-7, 1.0)],
            vec![(1e-300, 1.0), (2e-300, 1.0)],
            vec![(900.0, 1.0), (1000.0, 1.0)],
        ] {
            let err = spectra.table(&pairs, 1.0).unwrap_err().to_string();
            assert!(err.contains("outside the rendered 360–830 nm"), "{err}");
        }
        // One that reaches into the range is taken.
        assert!(spectra.table(&[(300.0, 1.0), (400.0, 1.0)], 1.0).is_ok());
    }

    fn rgb_spectra() -> Spectra {
        Spectra::new(&Observer::cie1931_2(), Transport::Rgb).unwrap()
    }

    fn rgb_of(s: RenderSpectrum) -> [f64; 3] {
        match s {
            RenderSpectrum::Rgb(c) => c,
            other => panic!("expected RGB, got {other:?}"),
        }
    }

    /// How far the CIE D65 table's white (integrated at 1 nm with the
    /// CIE 1931 CMFs) may lie from sRGB's rounded x, y = 0.3127, 0.3290
    /// white, in linear sRGB: measured 2.4e-4 (blue channel; the test
    /// prints it), allowed 5e-4.
    const D65_TABLE_VS_SRGB_WHITE: f64 = 5e-4;

    /// A flat reflectance and D65 itself become grey and white, RGB inputs
    /// pass unchanged, and a constant index stays that constant.
    #[test]
    fn spectra_reduce_to_the_rgb_of_their_tristimulus_values() {
        let s = rgb_spectra();
        let flat = SpectrumValue::Spectrum(vec![(360.0, 0.5), (830.0, 0.5)]);
        for c in rgb_of(s.reflectance(&flat, "t").unwrap()) {
            assert!((c - 0.5).abs() < 0.5 * D65_TABLE_VS_SRGB_WHITE, "{c}");
        }
        let white = rgb_of(s.illuminant(&SpectrumValue::Uniform(3.0), "t").unwrap());
        assert_eq!(white, [3.0; 3]);
        let given = [0.2, 0.4, 0.6];
        assert_eq!(
            rgb_of(s.reflectance(&SpectrumValue::Rgb(given), "t").unwrap()),
            given
        );
        assert_eq!(
            rgb_of(s.illuminant(&SpectrumValue::Rgb(given), "t").unwrap()),
            given
        );
        // D65 as a table (Y = 1 in the film's units) is white.
        let d65 = s
            .illuminant_spectral(&SpectrumValue::Uniform(1.0), "t")
            .unwrap();
        let d65_rgb = rgb_of(s.to_rgb(&d65, Role::Emission));
        println!("D65 table in linear sRGB: {d65_rgb:?}");
        for c in d65_rgb {
            assert!((c - 1.0).abs() < D65_TABLE_VS_SRGB_WHITE, "{c}");
        }
        let flat_ior = SpectrumValue::Spectrum(vec![(360.0, 1.5), (830.0, 1.5)]);
        for c in rgb_of(s.unbounded(&flat_ior, "t").unwrap()) {
            assert!((c - 1.5).abs() < 1e-12, "{c}");
        }
        // A red-only reflectance is red.
        let red =
            SpectrumValue::Spectrum(vec![(360.0, 0.0), (599.0, 0.0), (600.0, 1.0), (830.0, 1.0)]);
        let [r, g, b] = rgb_of(s.reflectance(&red, "t").unwrap());
        assert!(r > 0.5 && g < 0.2 && b < 0.1, "{r} {g} {b}");
    }

    /// An RGB spectrum holds each channel in its band.
    #[test]
    fn rgb_spectra_hold_their_channels_in_bands() {
        let s = RenderSpectrum::Rgb([0.1, 0.2, 0.3]);
        assert_eq!(s.eval_all(&RGB_WAVELENGTHS), [0.1, 0.2, 0.3]);
        assert_eq!(
            s.eval_all(&[360.0, 489.9, 490.0, 589.9, 590.0, 830.0]),
            [0.3, 0.3, 0.2, 0.2, 0.1, 0.1]
        );
    }

    /// Spectral transport keeps spectra spectral.
    #[test]
    fn spectral_transport_keeps_spectra() {
        let s = Spectra::new(&Observer::cie1931_2(), Transport::Spectral).unwrap();
        let r = s
            .reflectance(&SpectrumValue::Rgb([0.2, 0.4, 0.6]), "t")
            .unwrap();
        assert!(matches!(r, RenderSpectrum::Sigmoid { .. }));
    }
}
