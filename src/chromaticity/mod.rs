//! Chromaticity geometry: the spectral locus and the line of purples,
//! gamut polygons, dominant and complementary wavelength, excitation and
//! colorimetric purity.
//!
//! # Dominant wavelength: exact and snapped
//! The dominant wavelength of a colour P seen against a white W is where the
//! ray from W through P meets the spectral locus (CIE 015:2018 §9.1). The
//! locus is the polyline through the observer's samples (1 nm for the CIE
//! tables) closed by the line of purples. [`SpectralLocus::dominant`]
//! returns the wavelength of that intersection *interpolated along the
//! segment it falls on* — the exact answer for the polyline — and also
//! the wavelength of the sample nearest the intersection point, which is what
//! colour-science's `dominant_wavelength` returns (snapped to the samples:
//! up to half a nm off at 1 nm, and much more past 700 nm, where the CIE
//! 1931 locus folds back on itself so that the nearest sample can be tens of
//! nm from the segment hit). When the ray meets the line of purples first,
//! the colour has no dominant wavelength; the answer is then the negative of
//! the complementary wavelength (where the opposite ray meets the locus), as
//! CIE 015 and colour-science give it.
//!
//! The locus's two end samples belong to the line of purples: a colour on
//! the ray through either end gets the negative (complementary) answer, as
//! in colour-science.
//!
//! Defined behaviour at the edges: at the white point itself (P = W) there
//! is no direction and the functions return an error (colour-science returns
//! 360 nm and NaN points); on the locus the answer is that point (purity 1);
//! outside the locus the ray still meets the locus once, between W and P
//! (purity above 1); a NaN coordinate is an error.
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, 4th ed., §9.1–9.2 (dominant and
//!   complementary wavelength, excitation and colorimetric purity).
//!   doi:10.25039/TR.015.2018

pub mod polygon;

use crate::colorimetry::Observer;
use crate::error::{Error, Result};
use crate::xyz::Xy;

pub use polygon::{Containment, Polygon};

/// The spectral locus of an observer: the chromaticity of each sampled
/// wavelength, in order, and the polygon it makes with the line of purples.
#[derive(Debug, Clone)]
pub struct SpectralLocus {
    wavelengths: Vec<f64>,
    points: Vec<Xy>,
    polygon: Polygon,
}

/// Where a ray from the white point leaves the locus polygon.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Hit {
    /// Index of the segment: `k` for samples k → k+1; `n − 1` for the line
    /// of purples (last sample → first).
    segment: usize,
    /// Position along the segment, 0 to 1.
    u: f64,
    /// The point.
    point: Xy,
}

/// The answer of [`SpectralLocus::dominant`] and
/// [`SpectralLocus::complementary`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Dominant {
    /// The wavelength in nm, interpolated along the locus segment the ray
    /// meets; negative when the ray meets the line of purples (then it is
    /// minus the wavelength in the opposite direction).
    pub wavelength: f64,
    /// The same, snapped to the sample nearest the intersection point, as
    /// colour-science's `dominant_wavelength` returns it.
    pub snapped: f64,
    /// Where the ray from the white through the colour meets the locus or
    /// the line of purples (colour-science's second return value).
    pub point: Xy,
    /// Where the answer's wavelength lies on the locus: `point` itself,
    /// or, for a negative wavelength, the opposite ray's hit (colour-science's
    /// third return value).
    pub locus_point: Xy,
}

impl SpectralLocus {
    /// The locus of `observer`, one point per CMF sample (x = x̄/(x̄+ȳ+z̄), …).
    /// Samples whose x̄ + ȳ + z̄ is 0 are skipped (they have no chromaticity).
    pub fn new(observer: &Observer) -> Result<SpectralLocus> {
        let mut wavelengths = Vec::new();
        let mut points = Vec::new();
        for (w, xyz) in observer.spectral_locus() {
            if let Some(xy) = xyz.try_xy() {
                wavelengths.push(w);
                points.push(xy);
            }
        }
        let polygon = Polygon::new(points.clone()).ok_or_else(|| {
            Error::unsuitable(
                "spectral locus",
                "fewer than three samples with a chromaticity",
            )
        })?;
        Ok(SpectralLocus {
            wavelengths,
            points,
            polygon,
        })
    }

    /// The CIE 1931 2° locus (360–830 nm), built once and shared.
    pub fn cie1931_2() -> &'static SpectralLocus {
        static LOCUS: std::sync::OnceLock<SpectralLocus> = std::sync::OnceLock::new();
        LOCUS.get_or_init(|| {
            SpectralLocus::new(&Observer::cie1931_2())
                .expect("the CIE 1931 observer has a chromaticity at every sample")
        })
    }

    /// `white` if it is finite and strictly inside this locus: a white
    /// point must be a real colour (one on or beyond the locus makes Lab's
    /// and Luv's ratios to it meaningless: L* of −1,357,347 for a white of
    /// (1e-9, 1e-9), b* of 3.6e12 for the 700 nm point). `what` names the
    /// white in the error (e.g. `working white`).
    pub fn check_white(&self, what: &'static str, white: Xy) -> Result<Xy> {
        let shown = || {
            use crate::spectrum::io::format_f64 as g;
            format!("({}, {})", g(white.x), g(white.y))
        };
        if !(white.x.is_finite() && white.y.is_finite()) {
            return Err(Error::invalid(what, format!("{} is not finite", shown())));
        }
        if self.polygon.contains(white) != Containment::Inside {
            return Err(Error::invalid(
                what,
                format!(
                    "{} is not strictly inside the spectral locus; a white must be a real \
                     colour, such as D65 (0.3127, 0.329)",
                    shown()
                ),
            ));
        }
        Ok(white)
    }

    /// The sampled wavelengths, nm.
    pub fn wavelengths(&self) -> &[f64] {
        &self.wavelengths
    }

    /// The chromaticity of each sample.
    pub fn points(&self) -> &[Xy] {
        &self.points
    }

    /// The polygon of the locus closed by the line of purples.
    pub fn polygon(&self) -> &Polygon {
        &self.polygon
    }

    /// The two ends of the line of purples (the first and last samples).
    pub fn line_of_purples(&self) -> (Xy, Xy) {
        (self.points[0], self.points[self.points.len() - 1])
    }

    /// Whether `xy` is inside the locus polygon, on its boundary, or
    /// outside (not a real colour).
    pub fn contains(&self, xy: Xy) -> Containment {
        self.polygon.contains(xy)
    }

    /// The first point where the ray from `from` in direction `d` crosses
    /// the polygon's boundary (smallest positive ray parameter).
    fn hit(&self, from: Xy, d: Xy) -> Option<Hit> {
        polygon::first_crossing(&self.points, from, d).map(|(segment, u, point)| Hit {
            segment,
            u,
            point,
        })
    }

    fn is_purple(&self, h: &Hit) -> bool {
        h.segment == self.points.len() - 1
    }

    /// The wavelength along a locus segment.
    fn wavelength_of(&self, h: &Hit) -> f64 {
        let (a, b) = (self.wavelengths[h.segment], self.wavelengths[h.segment + 1]);
        a + h.u * (b - a)
    }

    /// The sample nearest `p` (the first of equals), as colour-science's
    /// `closest_spectral_locus_wavelength`.
    fn nearest_sample(&self, p: Xy) -> f64 {
        let mut best = (f64::INFINITY, self.wavelengths[0]);
        for (w, q) in self.wavelengths.iter().zip(&self.points) {
            let (dx, dy) = (p.x - q.x, p.y - q.y);
            let d = dx * dx + dy * dy;
            if d < best.0 {
                best = (d, *w);
            }
        }
        best.1
    }

    fn direction(xy: Xy, white: Xy) -> Result<Xy> {
        for (what, p) in [("colour", xy), ("white", white)] {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return Err(Error::invalid(
                    "chromaticity",
                    format!("the {what} ({}, {}) is not finite", p.x, p.y),
                ));
            }
        }
        let d = Xy::new(xy.x - white.x, xy.y - white.y);
        if d.x == 0.0 && d.y == 0.0 {
            return Err(Error::invalid(
                "chromaticity",
                format!(
                    "({}, {}) is the white point itself, which has no dominant wavelength",
                    xy.x, xy.y
                ),
            ));
        }
        Ok(d)
    }

    /// This locus seen from the white point `white`, checked once for many
    /// colours: errors if `white` is not finite or not inside the locus.
    pub fn against(&self, white: Xy) -> Result<AgainstWhite<'_>> {
        if !(white.x.is_finite() && white.y.is_finite()) {
            return Err(Error::invalid(
                "chromaticity",
                format!("the white ({}, {}) is not finite", white.x, white.y),
            ));
        }
        if self.polygon.contains(white) != Containment::Inside {
            return Err(Error::invalid(
                "white",
                format!(
                    "the white ({}, {}) is not strictly inside the spectral locus",
                    white.x, white.y
                ),
            ));
        }
        Ok(AgainstWhite { locus: self, white })
    }

    fn answer(&self, white: Xy, d: Xy) -> Result<Dominant> {
        let outside = || {
            Error::invalid(
                "white",
                format!(
                    "the white ({}, {}) is not inside the spectral locus",
                    white.x, white.y
                ),
            )
        };
        let forward = self.hit(white, d).ok_or_else(outside)?;
        if !self.is_purple(&forward) {
            return Ok(Dominant {
                wavelength: self.wavelength_of(&forward),
                snapped: self.nearest_sample(forward.point),
                point: forward.point,
                locus_point: forward.point,
            });
        }
        let back = self.hit(white, Xy::new(-d.x, -d.y)).ok_or_else(outside)?;
        if self.is_purple(&back) {
            return Err(outside());
        }
        Ok(Dominant {
            wavelength: -self.wavelength_of(&back),
            snapped: -self.nearest_sample(back.point),
            point: forward.point,
            locus_point: back.point,
        })
    }

    /// The dominant wavelength of `xy` against `white` (negative: the
    /// complementary wavelength, for purples). colour-science's
    /// `dominant_wavelength(xy, white, cmfs)`, with the exact wavelength
    /// beside its snapped one. Errors at the white point, for non-finite
    /// input, or if `white` is not inside the locus.
    pub fn dominant(&self, xy: Xy, white: Xy) -> Result<Dominant> {
        self.against(white)?.dominant(xy)
    }

    /// The complementary wavelength of `xy` against `white`: where the ray
    /// from the colour through the white meets the locus (negative: the
    /// dominant wavelength, when that ray meets the line of purples).
    /// colour-science's `complementary_wavelength`.
    pub fn complementary(&self, xy: Xy, white: Xy) -> Result<Dominant> {
        self.against(white)?.complementary(xy)
    }

    /// Excitation purity |W − P| / |W − B|, B the boundary point in P's
    /// direction (on the line of purples for purples); 1 on the locus,
    /// above 1 outside it. colour-science's `excitation_purity`.
    pub fn excitation_purity(&self, xy: Xy, white: Xy) -> Result<f64> {
        self.against(white)?.excitation_purity(xy)
    }

    /// Colorimetric purity p_e · y_B / y_P (CIE 015 §9.2); colour-science's
    /// `colorimetric_purity`. Errors as [`SpectralLocus::dominant`], and for
    /// y = 0.
    pub fn colorimetric_purity(&self, xy: Xy, white: Xy) -> Result<f64> {
        self.against(white)?.colorimetric_purity(xy)
    }
}

/// A [`SpectralLocus`] with a white point checked to be inside it, for
/// answering many colours against the same white (what the CLI does).
#[derive(Debug, Clone, Copy)]
pub struct AgainstWhite<'a> {
    locus: &'a SpectralLocus,
    white: Xy,
}

impl AgainstWhite<'_> {
    /// The white.
    pub fn white(&self) -> Xy {
        self.white
    }

    /// As [`SpectralLocus::dominant`].
    pub fn dominant(&self, xy: Xy) -> Result<Dominant> {
        let d = SpectralLocus::direction(xy, self.white)?;
        self.locus.answer(self.white, d)
    }

    /// As [`SpectralLocus::complementary`].
    pub fn complementary(&self, xy: Xy) -> Result<Dominant> {
        let d = SpectralLocus::direction(xy, self.white)?;
        self.locus.answer(self.white, Xy::new(-d.x, -d.y))
    }

    /// As [`SpectralLocus::excitation_purity`].
    pub fn excitation_purity(&self, xy: Xy) -> Result<f64> {
        let b = self.dominant(xy)?.point;
        let w = self.white;
        Ok((xy.x - w.x).hypot(xy.y - w.y) / (b.x - w.x).hypot(b.y - w.y))
    }

    /// As [`SpectralLocus::colorimetric_purity`].
    pub fn colorimetric_purity(&self, xy: Xy) -> Result<f64> {
        if xy.y == 0.0 {
            return Err(Error::invalid(
                "chromaticity",
                "colorimetric purity divides by y, and y is 0",
            ));
        }
        let b = self.dominant(xy)?.point;
        Ok(self.excitation_purity(xy)? * b.y / xy.y)
    }
}

/// The point where the segment from `white` to `xy` leaves `gamut`: `xy`
/// itself when it is inside or on the boundary; otherwise the colour of the
/// same hue (against that white) on the gamut's edge. Errors if `white` is
/// not inside `gamut` or a coordinate is not finite.
pub fn clip_to_gamut(xy: Xy, white: Xy, gamut: &Polygon) -> Result<Xy> {
    if !(xy.x.is_finite() && xy.y.is_finite()) {
        return Err(Error::invalid(
            "chromaticity",
            format!("({}, {}) is not finite", xy.x, xy.y),
        ));
    }
    if gamut.contains(white) != Containment::Inside {
        return Err(Error::invalid(
            "white",
            format!(
                "the white ({}, {}) is not inside the gamut",
                white.x, white.y
            ),
        ));
    }
    if gamut.contains(xy) != Containment::Outside {
        return Ok(xy);
    }
    let d = Xy::new(xy.x - white.x, xy.y - white.y);
    polygon::first_crossing(gamut.vertices(), white, d)
        .map(|(_, _, p)| p)
        .ok_or_else(|| Error::unsuitable("gamut clipping", "the ray from the white meets no edge"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn locus() -> SpectralLocus {
        SpectralLocus::new(&Observer::cie1931_2()).unwrap()
    }

    const D65: Xy = Xy::new(0.3127, 0.329);

    #[test]
    fn a_locus_point_is_its_own_dominant_wavelength() {
        let l = locus();
        let i = l.wavelengths().iter().position(|&w| w == 520.0).unwrap();
        let p = l.points()[i];
        let d = l.dominant(p, D65).unwrap();
        assert!((d.wavelength - 520.0).abs() < 1e-9, "{d:?}");
        assert_eq!(d.snapped, 520.0);
        assert!((l.excitation_purity(p, D65).unwrap() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn purples_have_negative_wavelengths_and_the_white_is_an_error() {
        let l = locus();
        let d = l.dominant(Xy::new(0.35, 0.2), D65).unwrap();
        assert!(d.wavelength < 0.0 && d.snapped < 0.0, "{d:?}");
        let c = l.complementary(Xy::new(0.35, 0.2), D65).unwrap();
        assert!(c.wavelength > 0.0, "{c:?}");
        assert!(l.dominant(D65, D65).is_err());
        assert!(l.dominant(Xy::new(f64::NAN, 0.3), D65).is_err());
        assert!(l.dominant(Xy::new(0.3, 0.3), Xy::new(0.9, 0.9)).is_err());
    }

    /// A ray through each locus vertex, for both observers and three whites
    /// (a reviewer found rays through 423 nm missed when the crossing was
    /// tested by two formulas that rounded differently).
    #[test]
    fn rays_through_every_vertex_meet_the_locus() {
        for observer in [
            Observer::cie1931_2(),
            Observer::named("cie1964-10").unwrap(),
        ] {
            let l = SpectralLocus::new(&observer).unwrap();
            for white in [
                D65,
                Xy::new(0.44758, 0.40745),
                Xy::new(1.0 / 3.0, 1.0 / 3.0),
            ] {
                let a = l.against(white).unwrap();
                for (i, p) in l.points().iter().enumerate() {
                    for scale in [0.5, 1.7] {
                        let q = Xy::new(
                            white.x + scale * (p.x - white.x),
                            white.y + scale * (p.y - white.y),
                        );
                        let d = a.dominant(q);
                        assert!(d.is_ok(), "vertex {i} × {scale}, white {white:?}: {d:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_white_on_the_locus_is_refused() {
        let l = locus();
        let edge = l.points()[200];
        assert!(l.against(edge).is_err());
    }

    #[test]
    fn clipping_moves_an_outside_point_onto_the_edge() {
        let srgb = Polygon::new(vec![
            Xy::new(0.64, 0.33),
            Xy::new(0.3, 0.6),
            Xy::new(0.15, 0.06),
        ])
        .unwrap();
        let p = clip_to_gamut(Xy::new(0.7, 0.3), D65, &srgb).unwrap();
        assert_eq!(srgb.contains(p), Containment::OnBoundary, "{p:?}");
        let inside = Xy::new(0.3, 0.3);
        assert_eq!(clip_to_gamut(inside, D65, &srgb).unwrap(), inside);
        // Through a primary (a reviewer's case).
        let c = clip_to_gamut(Xy::new(0.748009, 0.33033), D65, &srgb).unwrap();
        assert!(
            (c.x - 0.64).abs() < 1e-4 && (c.y - 0.33).abs() < 1e-4,
            "{c:?}"
        );
    }
}
