//! Chromatic adaptation of the von Kries family: XYZ scaling, von Kries,
//! Bradford, CAT02, CAT16 and the other cone-response transforms
//! colour-science offers.
//!
//! A von Kries transform maps XYZ to a cone-like response with a matrix M,
//! scales each response by the ratio of the destination white's response to
//! the source white's, and maps back:
//!
//! ```text
//! XYZ_dst = M⁻¹ · diag(ρ_dst / ρ_src) · M · XYZ_src,   ρ = M · XYZ_white
//! ```
//!
//! [`dst_from_src`] gives that matrix, as colour-science's
//! `matrix_chromatic_adaptation_VonKries(XYZ_w, XYZ_wr, transform)`. For
//! CAT02 and CAT16, whose papers define a degree of adaptation D,
//! [`dst_from_src_partial`] gives the incomplete adaptation of CIECAM02 and
//! CAM16 (Li et al. 2017's one-step form), and [`degree_of_adaptation`] the
//! CIECAM02 formula for D.
//!
//! ```
//! use tristimulus::adaptation::{adapt, Cat};
//! use tristimulus::xyz::{Xy, Xyz};
//!
//! let d65 = Xy::new(0.3127, 0.3290).to_xyz();
//! let d50 = Xy::new(0.3457, 0.3585).to_xyz();
//! // The source white lands exactly on the destination white.
//! let w = adapt(d65, d65, d50, Cat::Bradford);
//! assert!((w.x - d50.x).abs() < 1e-15 && (w.z - d50.z).abs() < 1e-15);
//! ```
//!
//! # References
//! - von Kries, J. (1905). Die Gesichtsempfindungen. *Handbuch der
//!   Physiologie des Menschen* 3, 109–282.
//! - Lam, K. M. (1985). *Metamerism and colour constancy*. PhD thesis,
//!   University of Bradford (the Bradford matrix).
//! - Moroney, N. et al. (2002). The CIECAM02 color appearance model. *Proc.
//!   IS&T/SID 10th Color Imaging Conference*, 23–27 (CAT02, and D).
//! - Li, C. et al. (2017). Comprehensive color solutions: CAM16, CAT16, and
//!   CAM16-UCS. *Color Research & Application* 42(6), 703–718.
//!   doi:10.1002/col.22131
//! - Brill, M. H. & Süsstrunk, S. (2008). Repairing gamut problems in CIECAM02:
//!   A progress report. *Color Research & Application* 33(5), 424–426.
//!   doi:10.1002/col.20432
//! - Bianco, S. & Schettini, R. (2010). Two new von Kries based chromatic
//!   adaptation transforms found by numerical optimization. *Color Research
//!   & Application* 35(3), 184–192. doi:10.1002/col.20573
//! - Westland, S., Ripamonti, C. & Cheung, V. (2012). *Computational Colour
//!   Science Using MATLAB*, 2nd ed. (Fairchild, Sharp, CMCCAT97, CMCCAT2000
//!   matrices as colour-science cites them).

use nalgebra::{Matrix3, Vector3};

use crate::error::{Error, Result};
use crate::xyz::Xyz;

/// A von Kries-family chromatic adaptation transform, named by its cone
/// response matrix. The matrices are colour-science 0.4.7's
/// `CHROMATIC_ADAPTATION_TRANSFORMS`, digit for digit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Cat {
    /// The identity: each XYZ component scaled by the white's ratio ("wrong
    /// von Kries").
    XyzScaling,
    /// von Kries (1905), with the Hunt–Pointer–Estévez cone fundamentals.
    VonKries,
    /// Bradford (Lam 1985), linearised as in ICC profiles.
    Bradford,
    /// Sharp (Finlayson & Süsstrunk 2000).
    Sharp,
    /// Fairchild (1991).
    Fairchild,
    /// CMCCAT97 (the CMC's Bradford variant, transposed as colour-science
    /// holds it).
    Cmccat97,
    /// CMCCAT2000 (Li, Luo, Rigg & Hunt 2002).
    Cmccat2000,
    /// CAT02 of CIECAM02 (Moroney et al. 2002).
    Cat02,
    /// CAT02 with Brill & Süsstrunk's (2008) repaired third row.
    Cat02Brill2008,
    /// CAT16 of CAM16 (Li et al. 2017).
    Cat16,
    /// Bianco & Schettini (2010).
    Bianco2010,
    /// Bianco & Schettini (2010), with positive cone responses.
    BiancoPc2010,
}

impl Cat {
    /// Every transform, in the order above.
    pub const ALL: [Cat; 12] = [
        Cat::XyzScaling,
        Cat::VonKries,
        Cat::Bradford,
        Cat::Sharp,
        Cat::Fairchild,
        Cat::Cmccat97,
        Cat::Cmccat2000,
        Cat::Cat02,
        Cat::Cat02Brill2008,
        Cat::Cat16,
        Cat::Bianco2010,
        Cat::BiancoPc2010,
    ];

    /// The CLI name: `xyz-scaling`, `von-kries`, `bradford`, `sharp`,
    /// `fairchild`, `cmccat97`, `cmccat2000`, `cat02`, `cat02-brill2008`,
    /// `cat16`, `bianco2010`, `bianco-pc2010`.
    pub fn name(self) -> &'static str {
        match self {
            Cat::XyzScaling => "xyz-scaling",
            Cat::VonKries => "von-kries",
            Cat::Bradford => "bradford",
            Cat::Sharp => "sharp",
            Cat::Fairchild => "fairchild",
            Cat::Cmccat97 => "cmccat97",
            Cat::Cmccat2000 => "cmccat2000",
            Cat::Cat02 => "cat02",
            Cat::Cat02Brill2008 => "cat02-brill2008",
            Cat::Cat16 => "cat16",
            Cat::Bianco2010 => "bianco2010",
            Cat::BiancoPc2010 => "bianco-pc2010",
        }
    }

    /// colour-science's key for the transform (`"CAT02"`, `"Von Kries"`).
    pub fn colour_science_name(self) -> &'static str {
        match self {
            Cat::XyzScaling => "XYZ Scaling",
            Cat::VonKries => "Von Kries",
            Cat::Bradford => "Bradford",
            Cat::Sharp => "Sharp",
            Cat::Fairchild => "Fairchild",
            Cat::Cmccat97 => "CMCCAT97",
            Cat::Cmccat2000 => "CMCCAT2000",
            Cat::Cat02 => "CAT02",
            Cat::Cat02Brill2008 => "CAT02 Brill 2008",
            Cat::Cat16 => "CAT16",
            Cat::Bianco2010 => "Bianco 2010",
            Cat::BiancoPc2010 => "Bianco PC 2010",
        }
    }

    /// The transform called `name` (the CLI name or colour-science's key,
    /// ignoring case, spaces, `_` and `-`); the error lists the valid names.
    pub fn from_name(name: &str) -> Result<Cat> {
        let key = |s: &str| {
            s.chars()
                .filter(|c| !matches!(c, ' ' | '-' | '_'))
                .flat_map(char::to_lowercase)
                .collect::<String>()
        };
        let wanted = key(name);
        Cat::ALL
            .into_iter()
            .find(|c| key(c.name()) == wanted || key(c.colour_science_name()) == wanted)
            .ok_or_else(|| {
                Error::invalid(
                    "chromatic adaptation",
                    format!(
                        "unknown transform {name:?}; the transforms are {}",
                        Cat::ALL.map(Cat::name).join(", ")
                    ),
                )
            })
    }

    /// The cone response from XYZ, ρ = M · XYZ.
    pub fn cone_from_xyz(self) -> Matrix3<f64> {
        let m = match self {
            Cat::XyzScaling => [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            Cat::VonKries => [
                [0.40024, 0.7076, -0.08081],
                [-0.2263, 1.16532, 0.0457],
                [0.0, 0.0, 0.91822],
            ],
            Cat::Bradford => [
                [0.8951, 0.2664, -0.1614],
                [-0.7502, 1.7135, 0.0367],
                [0.0389, -0.0685, 1.0296],
            ],
            Cat::Sharp => [
                [1.2694, -0.0988, -0.1706],
                [-0.8364, 1.8006, 0.0357],
                [0.0297, -0.0315, 1.0018],
            ],
            Cat::Fairchild => [
                [0.8562, 0.3372, -0.1934],
                [-0.836, 1.8327, 0.0033],
                [0.0357, -0.0469, 1.0112],
            ],
            Cat::Cmccat97 => [
                [0.8951, -0.7502, 0.0389],
                [0.2664, 1.7135, 0.0685],
                [-0.1614, 0.0367, 1.0296],
            ],
            Cat::Cmccat2000 => [
                [0.7982, 0.3389, -0.1371],
                [-0.5918, 1.5512, 0.0406],
                [0.0008, 0.0239, 0.9753],
            ],
            Cat::Cat02 => [
                [0.7328, 0.4296, -0.1624],
                [-0.7036, 1.6975, 0.0061],
                [0.003, 0.0136, 0.9834],
            ],
            Cat::Cat02Brill2008 => [
                [0.7328, 0.4296, -0.1624],
                [-0.7036, 1.6975, 0.0061],
                [0.0, 0.0, 1.0],
            ],
            Cat::Cat16 => [
                [0.401288, 0.650173, -0.051461],
                [-0.250268, 1.204414, 0.045854],
                [-0.002079, 0.048952, 0.953127],
            ],
            Cat::Bianco2010 => [
                [0.8752, 0.2787, -0.1539],
                [-0.8904, 1.8709, 0.0195],
                [-0.0061, 0.0162, 0.9899],
            ],
            Cat::BiancoPc2010 => [
                [0.6489, 0.3915, -0.0404],
                [-0.3775, 1.3055, 0.072],
                [-0.0271, 0.0888, 0.9383],
            ],
        };
        matrix(m)
    }

    /// Whether the method's paper defines a degree of adaptation D (CAT02
    /// and CAT16, whose appearance models define it).
    pub fn defines_degree_of_adaptation(self) -> bool {
        matches!(self, Cat::Cat02 | Cat::Cat16)
    }
}

/// A 3 × 3 matrix from rows.
pub(crate) fn matrix(rows: [[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::new(
        rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2], rows[2][0],
        rows[2][1], rows[2][2],
    )
}

/// `m · xyz`.
pub(crate) fn apply(m: &Matrix3<f64>, xyz: Xyz) -> Xyz {
    let v = m * Vector3::new(xyz.x, xyz.y, xyz.z);
    Xyz::new(v.x, v.y, v.z)
}

fn vector(xyz: Xyz) -> Vector3<f64> {
    Vector3::new(xyz.x, xyz.y, xyz.z)
}

/// The full (D = 1) adaptation matrix taking colours seen under the white
/// `src_white` to corresponding colours under `dst_white`:
/// M⁻¹ · diag(M·dst / M·src) · M. colour-science's
/// `matrix_chromatic_adaptation_VonKries(src_white, dst_white, transform)`.
///
/// A cone response of the source white that is 0 makes that channel's ratio
/// 0 (colour-science's "ignore zero" division), so nothing is infinite.
pub fn dst_from_src(src_white: Xyz, dst_white: Xyz, cat: Cat) -> Matrix3<f64> {
    let m = cat.cone_from_xyz();
    let src = m * vector(src_white);
    let dst = m * vector(dst_white);
    let ratio = |d: f64, s: f64| if s == 0.0 { 0.0 } else { d / s };
    let d = Matrix3::from_diagonal(&Vector3::new(
        ratio(dst.x, src.x),
        ratio(dst.y, src.y),
        ratio(dst.z, src.z),
    ));
    xyz_from_cone(cat) * d * m
}

/// M⁻¹ for `cat`. Every matrix of [`Cat`] is invertible (their
/// determinants are between 0.35 and 2.2).
fn xyz_from_cone(cat: Cat) -> Matrix3<f64> {
    cat.cone_from_xyz()
        .try_inverse()
        .expect("the published cone matrices are invertible")
}

/// The incomplete adaptation of CIECAM02 and CAM16 with degree `d` in
/// [0, 1], in Li et al. (2017)'s one-step form: each cone response is
/// scaled by D·(Y_src/Y_dst)·(ρ_dst/ρ_src) + 1 − D. D = 1 is
/// [`dst_from_src`] (when the two whites have the same Y); D = 0 leaves the
/// colour unchanged. colour-science's
/// `chromatic_adaptation_Zhai2018(XYZ, src, dst, D_b=D, D_d=1, XYZ_wo=dst)`.
///
/// Errors if `cat` does not define D (see
/// [`Cat::defines_degree_of_adaptation`]) or `d` is outside [0, 1].
pub fn dst_from_src_partial(
    src_white: Xyz,
    dst_white: Xyz,
    cat: Cat,
    d: f64,
) -> Result<Matrix3<f64>> {
    if !cat.defines_degree_of_adaptation() {
        return Err(Error::invalid(
            "degree of adaptation",
            format!(
                "{} defines no degree of adaptation; CAT02 and CAT16 do",
                cat.colour_science_name()
            ),
        ));
    }
    if !(0.0..=1.0).contains(&d) {
        return Err(Error::invalid(
            "degree of adaptation",
            format!("D must be in [0, 1], got {d}"),
        ));
    }
    let m = cat.cone_from_xyz();
    let src = m * vector(src_white);
    let dst = m * vector(dst_white);
    let y_ratio = src_white.y / dst_white.y;
    let gain = |ds: f64, ss: f64| d * y_ratio * (ds / ss) + 1.0 - d;
    let g = Matrix3::from_diagonal(&Vector3::new(
        gain(dst.x, src.x),
        gain(dst.y, src.y),
        gain(dst.z, src.z),
    ));
    Ok(xyz_from_cone(cat) * g * m)
}

/// `xyz` seen under `src_white`, adapted to `dst_white` with `cat` (full
/// adaptation): colour-science's `chromatic_adaptation(XYZ, src, dst,
/// method="Von Kries", transform=...)`.
pub fn adapt(xyz: Xyz, src_white: Xyz, dst_white: Xyz, cat: Cat) -> Xyz {
    apply(&dst_from_src(src_white, dst_white, cat), xyz)
}

/// The CIECAM02 degree of adaptation D = F·(1 − e^((−L_A − 42)/92)/3.6) for
/// the surround factor `f` (1 average, 0.9 dim, 0.8 dark) and the adapting
/// luminance `l_a` in cd/m². colour-science's `degree_of_adaptation`; not
/// clipped, so it reaches slightly below 0 only for L_A below about −160.
pub fn degree_of_adaptation(f: f64, l_a: f64) -> f64 {
    f * (1.0 - (1.0 / 3.6) * ((-l_a - 42.0) / 92.0).exp())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::xyz::Xy;

    #[test]
    fn white_maps_to_white_for_every_transform() {
        let src = Xy::new(0.44758, 0.40745).to_xyz();
        let dst = Xy::new(0.3127, 0.329).to_xyz();
        for cat in Cat::ALL {
            let w = adapt(src, src, dst, cat);
            for (a, b) in [(w.x, dst.x), (w.y, dst.y), (w.z, dst.z)] {
                assert!((a - b).abs() < 1e-14, "{cat:?}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn partial_adaptation_spans_identity_to_full() {
        let src = Xy::new(0.44758, 0.40745).to_xyz();
        let dst = Xy::new(0.3127, 0.329).to_xyz();
        for cat in [Cat::Cat02, Cat::Cat16] {
            let none = dst_from_src_partial(src, dst, cat, 0.0).unwrap();
            assert!((none - Matrix3::identity()).abs().max() < 1e-15);
            let full = dst_from_src_partial(src, dst, cat, 1.0).unwrap();
            assert!((full - dst_from_src(src, dst, cat)).abs().max() < 1e-15);
        }
        assert!(dst_from_src_partial(src, dst, Cat::Bradford, 0.5).is_err());
        assert!(dst_from_src_partial(src, dst, Cat::Cat02, 1.5).is_err());
        assert!(dst_from_src_partial(src, dst, Cat::Cat02, f64::NAN).is_err());
    }

    #[test]
    fn names_round_trip_and_unknown_lists_all() {
        for cat in Cat::ALL {
            assert_eq!(Cat::from_name(cat.name()).unwrap(), cat);
            assert_eq!(Cat::from_name(cat.colour_science_name()).unwrap(), cat);
        }
        let err = Cat::from_name("bradfrd").unwrap_err().to_string();
        assert!(err.contains("bradford") && err.contains("cat16"), "{err}");
    }
}
