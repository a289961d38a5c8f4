//! Jakob and Hanika's (2019) sigmoid-polynomial reflectance spectra, and
//! our own optimiser that fits one to a colour.
//!
//! A reflectance is R(λ) = s(c₀λ² + c₁λ + c₂) with the sigmoid
//! s(x) = ½ + x / (2√(1 + x²)): smooth, bounded in [0, 1] for any
//! coefficients, and three numbers per colour, which is what a spectral
//! renderer needs to turn RGB inputs into spectra it can evaluate at any
//! wavelength. [`Fitter::fit`] finds the coefficients whose reflectance,
//! integrated against an observer under an illuminant, has the target
//! CIELAB colour: Newton's method on the Lab residual (3 equations, 3
//! unknowns) with the analytic Jacobian, in the dimensionless wavelength
//! t = (λ − λ_start)/(λ_end − λ_start) as the paper and colour-science use,
//! damped by backtracking, and continued from grey towards the target in
//! steps when a direct solve fails (as colour-science's
//! `find_coefficients_Jakob2019`). It converges to ΔE*ab ≤ 1e-9 (colour-
//! science stops at 0.023 by default), so the round trip RGB → spectrum →
//! RGB is exact to the precision of the integration.
//!
//! Colours a reflectance cannot have (outside the object-colour solid:
//! negative components, or brighter than the white at that chromaticity)
//! are an error naming the residual left.
//!
//! # Reference
//! Jakob, W. & Hanika, J. (2019). A low-dimensional function space for
//! efficient spectral upsampling. *Computer Graphics Forum* 38(2), 147–155.
//! doi:10.1111/cgf.13626

use crate::colorimetry::Observer;
use crate::error::{Error, Result};
use crate::models::rgb::{RgbSpace, xyz_from_rgb_primaries};
use crate::spectrum::{SpectralShape, Spectrum};
use crate::xyz::{Xy, Xyz};

/// s(x) = ½ + x/(2√(1 + x²)), with its limits 0 and 1 at ∓∞.
fn sigmoid(x: f64) -> f64 {
    if x.is_infinite() {
        return if x > 0.0 { 1.0 } else { 0.0 };
    }
    0.5 + x / (2.0 * (1.0 + x * x).sqrt())
}

/// The three coefficients of a sigmoid-polynomial reflectance, λ in nm.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SigmoidPolynomial {
    /// c₀, nm⁻².
    pub c0: f64,
    /// c₁, nm⁻¹.
    pub c1: f64,
    /// c₂.
    pub c2: f64,
}

impl SigmoidPolynomial {
    /// The constant reflectance `r` ∈ [0, 1] (0 and 1 take c₂ = ∓∞).
    pub fn constant(r: f64) -> Result<Self> {
        if !(0.0..=1.0).contains(&r) {
            return Err(Error::invalid(
                "constant reflectance",
                format!("{r}; expected 0 to 1"),
            ));
        }
        // s(x) = r ⇔ x = (2r − 1)/(2√(r(1 − r))).
        let c2 = if r == 0.0 {
            f64::NEG_INFINITY
        } else if r == 1.0 {
            f64::INFINITY
        } else {
            (2.0 * r - 1.0) / (2.0 * (r * (1.0 - r)).sqrt())
        };
        Ok(SigmoidPolynomial {
            c0: 0.0,
            c1: 0.0,
            c2,
        })
    }

    /// R(λ) at `lambda_nm`.
    #[inline]
    pub fn eval(&self, lambda_nm: f64) -> f64 {
        if self.c2.is_infinite() && self.c0 == 0.0 && self.c1 == 0.0 {
            return sigmoid(self.c2);
        }
        // Horner form; colour-science writes c₀λ² + c₁λ + c₂.
        sigmoid((self.c0 * lambda_nm + self.c1) * lambda_nm + self.c2)
    }

    /// The largest value over [lo, hi] nm: at an end or at the vertex of
    /// the polynomial (the sigmoid is monotonic).
    pub fn max_value(&self, lo: f64, hi: f64) -> f64 {
        let mut m = self.eval(lo).max(self.eval(hi));
        if self.c0 != 0.0 {
            let vertex = -self.c1 / (2.0 * self.c0);
            if vertex > lo && vertex < hi {
                m = m.max(self.eval(vertex));
            }
        }
        m
    }

    /// The reflectance sampled on `shape`, as a spectrum.
    pub fn to_spectrum(&self, shape: SpectralShape) -> Result<Spectrum> {
        let w = shape.wavelengths();
        let v = w.iter().map(|&l| self.eval(l)).collect();
        Spectrum::new(w, v)
    }

    /// The coefficients for λ in nm from the dimensionless ones over
    /// t = (λ − start)/span (colour-science's `dimensionalise_coefficients`).
    fn from_dimensionless(c: [f64; 3], start: f64, span: f64) -> Self {
        SigmoidPolynomial {
            c0: c[0] / (span * span),
            c1: c[1] / span - 2.0 * c[0] * start / (span * span),
            c2: c[0] * start * start / (span * span) - c[1] * start / span + c[2],
        }
    }
}

/// What a fit reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// The coefficients (λ in nm).
    pub coefficients: SigmoidPolynomial,
    /// ΔE*ab (CIE 1976) between the target and the reflectance's colour.
    pub delta_e: f64,
}

/// The fit tolerance: ΔE*ab at which Newton's method stops.
pub const DELTA_E_TOLERANCE: f64 = 1e-9;

/// Fits sigmoid polynomials to colours seen by one observer under one
/// illuminant on one wavelength grid; built once, used for many colours.
#[derive(Debug, Clone)]
pub struct Fitter {
    shape: SpectralShape,
    /// t of each sample.
    t: Vec<f64>,
    /// x̄ S Δλ / Σ ȳ S Δλ, per sample, for X, Y, Z.
    weights: Vec<[f64; 3]>,
    white: Xyz,
}

impl Fitter {
    /// The observer's CMFs and the illuminant on `shape` (the illuminant
    /// interpolated and extrapolated by its own rules, the CMFs by theirs,
    /// as colour-science aligns them), integrated by the rectangle rule
    /// (colour-science's "Integration" method).
    pub fn new(observer: &Observer, illuminant: &Spectrum, shape: SpectralShape) -> Result<Self> {
        let wavelengths = shape.wavelengths();
        if wavelengths.len() < 3 {
            return Err(Error::invalid(
                "spectral shape",
                format!("{} samples; need at least 3", wavelengths.len()),
            ));
        }
        let s = illuminant.sample(&wavelengths)?;
        let cmfs = observer.cmfs();
        let mut xyz_bar = Vec::with_capacity(3);
        for j in 0..3 {
            xyz_bar.push(cmfs.column(j)?.sample(&wavelengths)?);
        }
        let step = shape.interval();
        let k: f64 = wavelengths
            .iter()
            .enumerate()
            .map(|(i, _)| xyz_bar[1][i] * s[i] * step)
            .sum();
        if !(k > 0.0 && k.is_finite()) {
            return Err(Error::invalid(
                "illuminant",
                "it has no luminance over the shape's wavelengths",
            ));
        }
        let weights: Vec<[f64; 3]> = (0..wavelengths.len())
            .map(|i| {
                let w = s[i] * step / k;
                [xyz_bar[0][i] * w, xyz_bar[1][i] * w, xyz_bar[2][i] * w]
            })
            .collect();
        let white = weights.iter().fold(Xyz::new(0.0, 0.0, 0.0), |a, w| {
            Xyz::new(a.x + w[0], a.y + w[1], a.z + w[2])
        });
        let span = shape.end() - shape.start();
        let t = wavelengths
            .iter()
            .map(|l| (l - shape.start()) / span)
            .collect();
        Ok(Fitter {
            shape,
            t,
            weights,
            white,
        })
    }

    /// CIE 1931 2° under D65 on 360–780 nm at 5 nm: colour-science's
    /// defaults for `find_coefficients_Jakob2019`.
    pub fn cie1931_d65() -> Result<Self> {
        Self::new(
            &Observer::cie1931_2(),
            &Spectrum::named("D65")?,
            SpectralShape::new(360.0, 780.0, 5.0)?,
        )
    }

    /// The white (the XYZ of R ≡ 1), Y = 1.
    pub fn white(&self) -> Xyz {
        self.white
    }

    /// The XYZ (Y of the white = 1) of a reflectance.
    pub fn xyz_of(&self, r: &SigmoidPolynomial) -> Xyz {
        let w = self.shape.wavelengths();
        let mut xyz = [0.0; 3];
        for (i, &l) in w.iter().enumerate() {
            let v = r.eval(l);
            for (k, x) in xyz.iter_mut().enumerate() {
                *x += self.weights[i][k] * v;
            }
        }
        Xyz::new(xyz[0], xyz[1], xyz[2])
    }

    fn lab_f(&self, v: f64, n: f64) -> (f64, f64) {
        // CIE 1976 f and df/dv.
        let r = v / n;
        let e = (6.0f64 / 29.0).powi(3);
        if r > e {
            let f = r.cbrt();
            (f, f / (3.0 * v))
        } else {
            (841.0 / 108.0 * r + 4.0 / 29.0, 841.0 / 108.0 / n)
        }
    }

    /// Lab of dimensionless coefficients `c`, and d Lab / dc.
    fn lab_and_jacobian(&self, c: [f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
        let mut xyz = [0.0; 3];
        let mut d = [[0.0; 3]; 3]; // d[k][j] = dXYZ_k / dc_j
        for (i, &t) in self.t.iter().enumerate() {
            let u = (c[0] * t + c[1]) * t + c[2];
            let q = (1.0 + u * u).sqrt();
            let r = 0.5 + u / (2.0 * q);
            // ds/du = 1/(2 (1 + u²)^{3/2}).
            let ds = 1.0 / (2.0 * q * q * q);
            let du = [t * t, t, 1.0];
            for k in 0..3 {
                xyz[k] += self.weights[i][k] * r;
                for j in 0..3 {
                    d[k][j] += self.weights[i][k] * ds * du[j];
                }
            }
        }
        let n = [self.white.x, self.white.y, self.white.z];
        let mut f = [0.0; 3];
        let mut df = [0.0; 3];
        for k in 0..3 {
            (f[k], df[k]) = self.lab_f(xyz[k], n[k]);
        }
        let lab = [
            116.0 * f[1] - 16.0,
            500.0 * (f[0] - f[1]),
            200.0 * (f[1] - f[2]),
        ];
        let mut jac = [[0.0; 3]; 3];
        for j in 0..3 {
            let (fx, fy, fz) = (df[0] * d[0][j], df[1] * d[1][j], df[2] * d[2][j]);
            jac[0][j] = 116.0 * fy;
            jac[1][j] = 500.0 * (fx - fy);
            jac[2][j] = 200.0 * (fy - fz);
        }
        (lab, jac)
    }

    fn target_lab(&self, xyz: Xyz) -> [f64; 3] {
        let f = |v: f64, n: f64| self.lab_f(v, n).0;
        let (fx, fy, fz) = (
            f(xyz.x, self.white.x),
            f(xyz.y, self.white.y),
            f(xyz.z, self.white.z),
        );
        [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
    }

    /// Damped Newton from `c` towards `target`; the coefficients and the
    /// ΔE reached.
    fn newton(&self, mut c: [f64; 3], target: [f64; 3]) -> ([f64; 3], f64) {
        let residual = |lab: [f64; 3]| [lab[0] - target[0], lab[1] - target[1], lab[2] - target[2]];
        // Lab and its Jacobian at the current point, kept from the accepted
        // trial so each iteration integrates the spectrum once per trial.
        let (lab, mut jac) = self.lab_and_jacobian(c);
        let mut r = residual(lab);
        let mut err = norm(r);
        for _ in 0..60 {
            if err <= DELTA_E_TOLERANCE {
                break;
            }
            let Some(step) = solve3(jac, r) else { break };
            // Backtrack until the residual falls.
            let mut scale = 1.0;
            let mut improved = false;
            for _ in 0..30 {
                let trial = [
                    c[0] - scale * step[0],
                    c[1] - scale * step[1],
                    c[2] - scale * step[2],
                ];
                let (lab_t, jac_t) = self.lab_and_jacobian(trial);
                let r_t = residual(lab_t);
                let e = norm(r_t);
                if e.is_finite() && e < err {
                    (c, jac, r, err) = (trial, jac_t, r_t, e);
                    improved = true;
                    break;
                }
                scale /= 2.0;
            }
            if !improved {
                break;
            }
        }
        (c, err)
    }

    /// The sigmoid polynomial whose reflectance has the colour `xyz` (Y of
    /// the white = 1) under this fitter's observer and illuminant. Black and
    /// the white itself give the constant 0 and 1; colours no reflectance in
    /// [0, 1] can have are an error with the ΔE*ab left.
    pub fn fit(&self, xyz: Xyz) -> Result<Fit> {
        let v = [xyz.x, xyz.y, xyz.z];
        if v.iter().any(|c| !c.is_finite()) {
            return Err(Error::invalid(
                "colour",
                format!("XYZ ({}, {}, {}) is not finite", xyz.x, xyz.y, xyz.z),
            ));
        }
        if v.iter().any(|&c| c < 0.0) {
            return Err(Error::unsuitable(
                "Jakob–Hanika fit",
                format!(
                    "XYZ ({}, {}, {}) has a negative component; no reflectance has it",
                    xyz.x, xyz.y, xyz.z
                ),
            ));
        }
        if v.iter().all(|&c| c == 0.0) {
            return Ok(Fit {
                coefficients: SigmoidPolynomial::constant(0.0)?,
                delta_e: 0.0,
            });
        }
        let target = self.target_lab(xyz);
        let (start, span) = (self.shape.start(), self.shape.end() - self.shape.start());
        let finish = |c: [f64; 3], e: f64| Fit {
            coefficients: SigmoidPolynomial::from_dimensionless(c, start, span),
            delta_e: e,
        };
        // A direct solve from grey, then continuation from grey towards the
        // target in more and more steps.
        let (c, e) = self.newton([0.0; 3], target);
        if e <= DELTA_E_TOLERANCE {
            return Ok(finish(c, e));
        }
        let grey = self.target_lab(Xyz::new(
            self.white.x / 2.0,
            self.white.y / 2.0,
            self.white.z / 2.0,
        ));
        let mut best = (c, e);
        for steps in [4usize, 16, 64] {
            let mut c = [0.0; 3];
            for i in 1..=steps {
                let s = i as f64 / steps as f64;
                let t = [
                    grey[0] + s * (target[0] - grey[0]),
                    grey[1] + s * (target[1] - grey[1]),
                    grey[2] + s * (target[2] - grey[2]),
                ];
                let (ci, ei) = self.newton(c, t);
                // Intermediate targets only need to be close.
                if ei > 1e-3 && i < steps {
                    break;
                }
                c = ci;
                if i == steps {
                    if ei < best.1 {
                        best = (ci, ei);
                    }
                    if ei <= DELTA_E_TOLERANCE {
                        return Ok(finish(ci, ei));
                    }
                }
            }
        }
        // Reflectances of 0 or 1 somewhere need infinite coefficients: the
        // best is returned when it is visually exact.
        if best.1 <= 1e-4 {
            return Ok(finish(best.0, best.1));
        }
        Err(Error::unsuitable(
            "Jakob–Hanika fit",
            format!(
                "no reflectance in [0, 1] has XYZ ({}, {}, {}) under this illuminant \
                 (closest ΔE*ab {:.3e}); it lies outside the object-colour solid",
                xyz.x, xyz.y, xyz.z, best.1
            ),
        ))
    }
}

impl Fitter {
    /// The fit for linear RGB `rgb` ∈ [0, 1]³ of `space`, read with the
    /// space's primaries and *this fitter's* white (the illuminant's XYZ),
    /// so that RGB (1, 1, 1) is exactly the reflectance 1 and every grey
    /// (r, r, r) exactly the constant r, as a renderer needs. Choose the
    /// fitter's illuminant to be the space's white (D65 for sRGB,
    /// Rec.2020 and Display P3); the space's own white point then differs
    /// from the illuminant's integrated white only in the fourth decimal.
    pub fn fit_rgb(&self, rgb: [f64; 3], space: &RgbSpace) -> Result<Fit> {
        if rgb.iter().any(|c| !(0.0..=1.0).contains(c)) {
            return Err(Error::invalid(
                "reflectance RGB",
                format!(
                    "({}, {}, {}); each component must be 0 to 1",
                    rgb[0], rgb[1], rgb[2]
                ),
            ));
        }
        if rgb[0] == rgb[1] && rgb[1] == rgb[2] {
            return Ok(Fit {
                coefficients: SigmoidPolynomial::constant(rgb[0])?,
                delta_e: 0.0,
            });
        }
        let white = self.white;
        let sum = white.x + white.y + white.z;
        let m = xyz_from_rgb_primaries(space.primaries(), Xy::new(white.x / sum, white.y / sum))?
            * white.y;
        let v = m * nalgebra::Vector3::new(rgb[0], rgb[1], rgb[2]);
        self.fit(Xyz::new(v[0], v[1], v[2]))
    }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// x with A x = b, by Cramer's rule (3 × 3), or None when A is singular.
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
    let x = m.lu().solve(&nalgebra::Vector3::new(b[0], b[1], b[2]))?;
    x.iter().all(|v| v.is_finite()).then(|| [x[0], x[1], x[2]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::rgb::RgbSpace;

    /// The fit stops at ΔE*ab 1e-9; the XYZ it reproduces is within about
    /// 1e-11 of Y = 1 then.
    const ROUND_TRIP: f64 = 1e-10;

    #[test]
    fn sigmoid_limits_and_constants() {
        for r in [0.0, 0.2, 0.5, 0.9, 1.0] {
            let s = SigmoidPolynomial::constant(r).unwrap();
            for l in [360.0, 550.0, 780.0] {
                assert!((s.eval(l) - r).abs() < 1e-15, "{r} at {l}: {}", s.eval(l));
            }
        }
        assert!(SigmoidPolynomial::constant(1.5).is_err());
        // colour-science's doctest: sd_Jakob2019([-9e-05, 8.5e-02, -20]) at
        // 500 nm is 0.5 exactly (the polynomial is 0 there): −22.5 + 42.5 − 20.
        let s = SigmoidPolynomial {
            c0: -9e-5,
            c1: 8.5e-2,
            c2: -20.0,
        };
        assert!((s.eval(500.0) - 0.5).abs() < 1e-12);
        assert!(s.max_value(360.0, 780.0) >= s.eval(472.2));
    }

    #[test]
    fn srgb_colours_round_trip() {
        let fitter = Fitter::cie1931_d65().unwrap();
        let srgb = RgbSpace::srgb();
        let mut worst: f64 = 0.0;
        for rgb in [
            [0.5, 0.5, 0.5],
            [0.8, 0.2, 0.1],
            [0.1, 0.6, 0.2],
            [0.05, 0.1, 0.7],
            [0.9, 0.9, 0.1],
            [0.01, 0.01, 0.01],
            [0.885809, 0.698859, 0.666422],
            [0.105421, 0.37798, 0.076425],
            [0.570068, 0.0430135, 0.0443706],
        ] {
            let xyz = srgb.rgb_to_xyz(rgb, false);
            let fit = fitter.fit(xyz).unwrap();
            let back = fitter.xyz_of(&fit.coefficients);
            let d = (back.x - xyz.x)
                .abs()
                .max((back.y - xyz.y).abs())
                .max((back.z - xyz.z).abs());
            worst = worst.max(d);
            assert!(fit.delta_e <= DELTA_E_TOLERANCE, "{rgb:?}: {fit:?}");
            // Bounded, as every sigmoid polynomial is.
            assert!(fit.coefficients.max_value(360.0, 780.0) <= 1.0);
        }
        assert!(worst < ROUND_TRIP, "{worst}");
    }

    #[test]
    fn rgb_fits_cover_the_srgb_cube() {
        // Every corner and a grid of the sRGB cube (linear) fits; greys are
        // constants; the white is exactly 1.
        let fitter = Fitter::cie1931_d65().unwrap();
        let srgb = RgbSpace::srgb();
        let white = fitter.fit_rgb([1.0; 3], &srgb).unwrap();
        assert_eq!(white.coefficients.eval(600.0), 1.0);
        let steps = [0.0, 0.02, 0.25, 0.6, 1.0];
        let mut worst: f64 = 0.0;
        for r in steps {
            for g in steps {
                for b in steps {
                    let fit = fitter.fit_rgb([r, g, b], &srgb);
                    let fit = fit.unwrap_or_else(|e| panic!("({r}, {g}, {b}): {e}"));
                    worst = worst.max(fit.delta_e);
                }
            }
        }
        // Saturated corners need a reflectance of 0 or 1 over part of the
        // spectrum, which finite coefficients only approach.
        assert!(worst <= 1e-4, "{worst}");
        assert!(fitter.fit_rgb([1.2, 0.0, 0.0], &srgb).is_err());
    }

    #[test]
    fn impossible_colours_are_errors() {
        let fitter = Fitter::cie1931_d65().unwrap();
        // Brighter than the white: no reflectance reaches it.
        assert!(fitter.fit(Xyz::new(1.2, 1.2, 1.2)).is_err());
        assert!(fitter.fit(Xyz::new(-0.1, 0.2, 0.2)).is_err());
        assert!(fitter.fit(Xyz::new(f64::NAN, 0.2, 0.2)).is_err());
        let black = fitter.fit(Xyz::new(0.0, 0.0, 0.0)).unwrap();
        assert_eq!(black.coefficients.eval(500.0), 0.0);
    }
}
