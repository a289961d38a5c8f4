//! `tristim eval` functions for chromaticity geometry and colour temperature.

use serde_json::{Value, json};
use tristimulus::chromaticity::{Containment, Polygon, SpectralLocus, clip_to_gamut};
use tristimulus::colorimetry::Observer;
use tristimulus::spectrum::SpectralShape;
use tristimulus::spectrum::blackbody::PlanckConstants;
use tristimulus::temperature::{
    PlanckianLocus, cie_d, hernandez1999, kang2002, krystek1985, mccamy1992, ohno2013,
    robertson1968,
};
use tristimulus::xyz::Xy;

use super::{Answer, lib, numbers, text};

/// The functions served here, with the library items each reaches.
pub const FUNCTIONS: &[(&str, &[&str])] = &[
    (
        "dominant",
        &[
            "SpectralLocus::new",
            "SpectralLocus::dominant",
            "SpectralLocus::complementary",
            "SpectralLocus::excitation_purity",
            "SpectralLocus::colorimetric_purity",
            "SpectralLocus::against",
            "AgainstWhite::dominant",
            "AgainstWhite::complementary",
            "AgainstWhite::excitation_purity",
            "AgainstWhite::colorimetric_purity",
        ],
    ),
    (
        "locus_contains",
        &[
            "SpectralLocus::contains",
            "SpectralLocus::polygon",
            "Polygon::contains",
        ],
    ),
    (
        "polygon",
        &[
            "Polygon::new",
            "Polygon::area",
            "Polygon::signed_area",
            "Polygon::clip_to_convex",
            "Polygon::coverage_by",
            "Polygon::intersection_area",
            "Polygon::is_convex",
            "chromaticity::clip_to_gamut",
        ],
    ),
    (
        "cct",
        &[
            "ohno2013::cct_duv",
            "ohno2013::table",
            "ohno2013::table_temperatures",
            "ohno2013::cct_duv_refined",
            "PlanckianLocus::nearest",
            "robertson1968::cct_duv",
            "mccamy1992::cct",
            "hernandez1999::cct",
            "kang2002::cct",
            "cie_d::cct",
            "krystek1985::cct",
        ],
    ),
    (
        "cct_inverse",
        &[
            "ohno2013::uv_from_cct_duv",
            "PlanckianLocus::uv_from",
            "robertson1968::uv_from_cct_duv",
            "kang2002::xy",
            "cie_d::xy",
            "krystek1985::uv",
        ],
    ),
    (
        "solid_angle",
        &[
            "solid_angle::cone",
            "solid_angle::triangle",
            "solid_angle::polygon",
            "solid_angle::rectangle",
            "solid_angle::disk_irradiance",
            "solid_angle::sphere_irradiance",
            "solid_angle::point_source_irradiance",
            "solid_angle::lambertian_exitance",
        ],
    ),
    (
        "planck_uv",
        &[
            "PlanckianLocus::new",
            "PlanckianLocus::exact",
            "PlanckianLocus::exact_with_derivative",
            "PlanckianLocus::cie1931_ohno",
        ],
    ),
];

fn pairs(request: &Value, key: &str) -> Result<Vec<[f64; 2]>, String> {
    Ok(super::models::rows(request, key, 2)?
        .into_iter()
        .map(|v| [v[0], v[1]])
        .collect())
}

fn xy_of(p: [f64; 2]) -> Xy {
    Xy::new(p[0], p[1])
}

fn observer(request: &Value) -> Result<Observer, String> {
    match request.get("observer").and_then(Value::as_str) {
        Some(name) => lib(Observer::named(name)),
        None => Ok(Observer::cie1931_2()),
    }
}

fn containment(c: Containment) -> &'static str {
    match c {
        Containment::Inside => "inside",
        Containment::OnBoundary => "boundary",
        Containment::Outside => "outside",
    }
}

/// Per item: the answer or `{"error": ...}`, so one bad point does not hide
/// the others.
fn each<T>(items: &[T], f: impl Fn(&T) -> Result<Value, String>) -> Value {
    json!(
        items
            .iter()
            .map(|i| f(i).unwrap_or_else(|e| json!({"error": e})))
            .collect::<Vec<_>>()
    )
}

/// Answers `name` if it is one of [`FUNCTIONS`].
pub fn dispatch(name: &str, request: &Value) -> Option<Answer> {
    Some(match name {
        "dominant" => (|| {
            let locus = lib(SpectralLocus::new(&observer(request)?))?;
            let white = xy_of(
                <[f64; 2]>::try_from(numbers(request, "white")?)
                    .map_err(|_| "\"white\" must be [x, y]")?,
            );
            let xy = pairs(request, "xy")?;
            let inverse = request.get("inverse").and_then(Value::as_bool) == Some(true);
            let against = match locus.against(white) {
                Ok(a) => a,
                Err(e) => return Ok(each(&xy, |_| Err(e.to_string()))),
            };
            Ok(each(&xy, |p| {
                let p = xy_of(*p);
                let d = if inverse {
                    lib(against.complementary(p))?
                } else {
                    lib(against.dominant(p))?
                };
                let purity = against.excitation_purity(p).ok();
                let colorimetric = against.colorimetric_purity(p).ok();
                Ok(json!({
                    "wavelength": d.wavelength, "snapped": d.snapped,
                    "point": [d.point.x, d.point.y], "locus_point": [d.locus_point.x, d.locus_point.y],
                    "excitation_purity": purity, "colorimetric_purity": colorimetric,
                }))
            }))
        })(),
        "locus_contains" => (|| {
            let locus = lib(SpectralLocus::new(&observer(request)?))?;
            let xy = pairs(request, "xy")?;
            Ok(json!(
                xy.iter()
                    .map(|p| containment(locus.contains(xy_of(*p))))
                    .collect::<Vec<_>>()
            ))
        })(),
        "polygon" => (|| {
            let vertices = pairs(request, "vertices")?;
            let poly = Polygon::new(vertices.iter().copied().map(xy_of).collect())
                .ok_or("a polygon needs 3 or more finite vertices")?;
            match text(request, "op")? {
                "area" => Ok(json!({"area": poly.area(), "signed": poly.signed_area(),
                                    "convex": poly.is_convex()})),
                "contains" => Ok(json!(
                    pairs(request, "xy")?
                        .iter()
                        .map(|p| containment(poly.contains(xy_of(*p))))
                        .collect::<Vec<_>>()
                )),
                "coverage" => {
                    let other = pairs(request, "other")?;
                    let clip = Polygon::new(other.iter().copied().map(xy_of).collect())
                        .ok_or("\"other\" needs 3 or more finite vertices")?;
                    let part = poly.clip_to_convex(&clip);
                    Ok(json!({
                        "coverage": poly.coverage_by(&clip),
                        "intersection_area": part.as_ref().map(|p| p.area()),
                    }))
                }
                "clip" => {
                    let white = xy_of(
                        <[f64; 2]>::try_from(numbers(request, "white")?)
                            .map_err(|_| "\"white\" must be [x, y]")?,
                    );
                    let xy = pairs(request, "xy")?;
                    Ok(each(&xy, |p| {
                        let c = lib(clip_to_gamut(xy_of(*p), white, &poly))?;
                        Ok(json!([c.x, c.y]))
                    }))
                }
                other => Err(format!("unknown polygon op {other:?}")),
            }
        })(),
        "cct" => cct(request),
        "solid_angle" => solid_angle(request),
        "cct_inverse" => cct_inverse(request),
        "planck_uv" => (|| {
            let locus = planckian(request)?;
            let t = numbers(request, "cct")?;
            Ok(json!(
                t.iter()
                    .map(|&t| {
                        let (uv, d) = locus.exact_with_derivative(t);
                        json!({"uv": uv, "d_uv_dt": d})
                    })
                    .collect::<Vec<_>>()
            ))
        })(),
        _ => return None,
    })
}

fn planckian(request: &Value) -> Result<PlanckianLocus, String> {
    match (request.get("observer"), request.get("range")) {
        (None, None) => Ok(PlanckianLocus::cie1931_ohno()),
        _ => {
            let range = match request.get("range") {
                Some(_) => {
                    let r = numbers(request, "range")?;
                    let [s, e] = r[..] else {
                        return Err("\"range\" must be [start, end]".into());
                    };
                    lib(SpectralShape::new(s, e, 1.0))?
                }
                None => lib(SpectralShape::new(360.0, 780.0, 1.0))?,
            };
            lib(PlanckianLocus::new(
                &observer(request)?,
                range,
                PlanckConstants::CIE_015,
            ))
        }
    }
}

fn cct(request: &Value) -> Answer {
    let method = text(request, "method")?;
    let points = pairs(request, "points")?;
    let pair = |(t, d): (f64, f64)| json!([t, d]);
    Ok(match method {
        "ohno2013" => {
            let locus = planckian(request)?;
            let rows = ohno2013::table(&locus);
            each(&points, |p| Ok(pair(lib(ohno2013::cct_duv(*p, &rows))?)))
        }
        "ohno2013-refined" | "true" => {
            let locus = planckian(request)?;
            each(&points, |p| {
                Ok(pair(lib(ohno2013::cct_duv_refined(*p, &locus))?))
            })
        }
        "robertson1968" => each(&points, |p| Ok(pair(lib(robertson1968::cct_duv(*p))?))),
        "krystek1985" => each(&points, |p| Ok(json!(lib(krystek1985::cct(*p))?))),
        "mccamy1992" => each(&points, |p| Ok(json!(lib(mccamy1992::cct(xy_of(*p)))?))),
        "hernandez1999" => each(&points, |p| Ok(json!(lib(hernandez1999::cct(xy_of(*p)))?))),
        "kang2002" => each(&points, |p| Ok(json!(lib(kang2002::cct(xy_of(*p)))?))),
        "cie-d" => each(&points, |p| Ok(json!(lib(cie_d::cct(xy_of(*p)))?))),
        other => return Err(format!("unknown CCT method {other:?}")),
    })
}

fn cct_inverse(request: &Value) -> Answer {
    let method = text(request, "method")?;
    let values = pairs(request, "values")?;
    Ok(match method {
        "ohno2013" => {
            let locus = planckian(request)?;
            each(&values, |v| {
                Ok(json!(lib(ohno2013::uv_from_cct_duv(v[0], v[1], &locus))?))
            })
        }
        "robertson1968" => each(&values, |v| {
            Ok(json!(lib(robertson1968::uv_from_cct_duv(v[0], v[1]))?))
        }),
        "krystek1985" => each(&values, |v| Ok(json!(lib(krystek1985::uv(v[0]))?))),
        "kang2002" => each(&values, |v| {
            let p = lib(kang2002::xy(v[0]))?;
            Ok(json!([p.x, p.y]))
        }),
        "cie-d" => each(&values, |v| {
            let p = lib(cie_d::xy(v[0]))?;
            Ok(json!([p.x, p.y]))
        }),
        other => return Err(format!("no inverse for CCT method {other:?}")),
    })
}

fn solid_angle(request: &Value) -> Answer {
    use tristimulus::radiometry::solid_angle as sa;
    use tristimulus::radiometry::units::{Radiance, RadiantIntensity};
    let v = numbers(request, "args")?;
    let vec3 = |i: usize| nalgebra::Vector3::new(v[i], v[i + 1], v[i + 2]);
    let need = |n: usize| {
        if v.len() == n {
            Ok(())
        } else {
            Err(format!("\"args\" must hold {n} numbers"))
        }
    };
    let value = match text(request, "kind")? {
        "cone" => {
            need(1)?;
            lib(sa::cone(v[0]))?.value()
        }
        "triangle" => {
            need(9)?;
            lib(sa::triangle(vec3(0), vec3(3), vec3(6)))?.value()
        }
        "polygon" => {
            if v.len() % 3 != 0 {
                return Err("\"args\" must hold x,y,z triples".into());
            }
            let pts: Vec<_> = (0..v.len() / 3).map(|i| vec3(3 * i)).collect();
            lib(sa::polygon(&pts))?.value()
        }
        "rectangle" => {
            need(3)?;
            lib(sa::rectangle(v[0], v[1], v[2]))?.value()
        }
        "disk" => {
            need(3)?;
            lib(sa::disk_irradiance(Radiance::new(v[0]), v[1], v[2]))?.value()
        }
        "sphere" => {
            need(3)?;
            lib(sa::sphere_irradiance(Radiance::new(v[0]), v[1], v[2]))?.value()
        }
        "point" => {
            need(3)?;
            lib(sa::point_source_irradiance(
                RadiantIntensity::new(v[0]),
                v[1],
                v[2],
            ))?
            .value()
        }
        "lambertian" => {
            need(1)?;
            sa::lambertian_exitance(Radiance::new(v[0])).value()
        }
        other => return Err(format!("unknown solid-angle kind {other:?}")),
    };
    Ok(json!(value))
}
