//! `tristim eval` functions for colour models, adaptation and differences.

use serde_json::{Value, json};
use tristimulus::adaptation::{self, Cat};
use tristimulus::datasets;
use tristimulus::difference::{self, Method};
use tristimulus::models::bulk::{self, RgbTransform, SrgbToLab, XyzToLab};
use tristimulus::models::convert::{Converter, Options, Space};
use tristimulus::models::hex;
use tristimulus::models::rgb::{RgbSpace, Transfer};
use tristimulus::models::ucs::{Uv1960, Uv1976};
use tristimulus::models::ycbcr::{LumaWeights, Range};
use tristimulus::models::yiq::{self, YiqMatrix};
use tristimulus::xyz::{Xy, Xyz};

use super::{Answer, field, lib, numbers, text};

/// The functions served here, with the library items each reaches.
pub const FUNCTIONS: &[(&str, &[&str])] = &[
    (
        "convert",
        &[
            "Converter::new",
            "Converter::convert",
            "Space::named",
            "lab::lab_to_xyz",
            "Lab::to_lch",
            "Lch::to_lab",
            "luv::xyz_to_luv",
            "luv::luv_to_xyz",
            "Luv::to_lch",
            "LchUv::to_luv",
            "ucs::xyz_to_uvl_1976",
            "ucs::uvl_1976_to_xyz",
            "ucs::xyz_to_uvy_1960",
            "ucs::uvy_1960_to_xyz",
            "RgbSpace::xyz_from_rgb_under",
            "RgbSpace::rgb_from_xyz_under",
            "cmy::rgb_to_cmy",
            "cmy::cmy_to_rgb",
            "cmy::cmy_to_cmyk",
            "cmy::cmyk_to_cmy",
            "hsv::rgb_to_hsv",
            "hsv::hsv_to_rgb",
            "hsv::rgb_to_hsl",
            "hsv::hsl_to_rgb",
            "ycbcr::rgb_to_ycbcr",
            "ycbcr::ycbcr_to_rgb",
            "yiq::rgb_to_yiq",
            "yiq::yiq_to_rgb",
        ],
    ),
    (
        "rgb_space",
        &[
            "RgbSpace::named",
            "RgbSpace::xyz_from_rgb",
            "RgbSpace::rgb_from_xyz",
            "RgbSpace::with_derived_matrices",
            "rgb::xyz_from_rgb_primaries",
            "RgbSpace::primaries",
            "RgbSpace::white",
        ],
    ),
    (
        "rgb_to_rgb",
        &["RgbSpace::matrix_to", "RgbSpace::convert_to"],
    ),
    (
        "transfer",
        &["Transfer::encode", "Transfer::decode", "Transfer::named"],
    ),
    (
        "adaptation",
        &[
            "adaptation::dst_from_src",
            "adaptation::adapt",
            "adaptation::dst_from_src_partial",
            "Cat::from_name",
            "Cat::cone_from_xyz",
        ],
    ),
    (
        "degree_of_adaptation",
        &["adaptation::degree_of_adaptation"],
    ),
    (
        "delta_e",
        &[
            "difference::delta_e",
            "cie1976::delta_e_1976",
            "cie1994::delta_e_1994",
            "cmc::delta_e_cmc",
            "Method::named",
        ],
    ),
    (
        "uv",
        &[
            "Uv1960::from_xy",
            "Uv1960::to_xy",
            "Uv1976::from_xy",
            "Uv1976::to_xy",
            "Uv1960::from_xyz",
            "Uv1976::from_xyz",
        ],
    ),
    (
        "yiq_matrix",
        &["YiqMatrix::yiq_from_rgb", "YiqMatrix::rgb_from_yiq"],
    ),
    ("hex", &["hex::parse", "hex::format"]),
    (
        "illuminant_xy",
        &["datasets::illuminant_xy", "datasets::illuminant_names"],
    ),
    (
        "bulk",
        &[
            "SrgbToLab::new",
            "SrgbToLab::with_space",
            "SrgbToLab::u8_to_f32",
            "SrgbToLab::f32_to_f32",
            "SrgbToLab::f64_to_f64",
            "XyzToLab::new",
            "XyzToLab::f64_to_f64",
            "XyzToLab::f32_to_f32",
            "RgbTransform::between",
            "RgbTransform::to_xyz",
            "RgbTransform::from_xyz",
            "RgbTransform::to_xyz_under",
            "RgbTransform::from_xyz_under",
            "RgbTransform::f64_to_f64",
            "RgbTransform::f32_to_f32",
            "bulk::rgb_to_hsv_f64",
            "bulk::rgb_to_hsv_f32",
        ],
    ),
];

pub(super) fn rows(request: &Value, key: &str, n: usize) -> Result<Vec<Vec<f64>>, String> {
    field(request, key)?
        .as_array()
        .ok_or_else(|| format!("argument {key:?} must be an array of arrays"))?
        .iter()
        .map(|row| {
            let v: Vec<f64> = row
                .as_array()
                .ok_or_else(|| format!("{key:?}: a row must be an array"))?
                .iter()
                .map(|x| x.as_f64().ok_or_else(|| format!("{key:?}: non-number {x}")))
                .collect::<Result<_, _>>()?;
            if n > 0 && v.len() != n {
                return Err(format!("{key:?}: rows of {n} numbers expected"));
            }
            Ok(v)
        })
        .collect()
}

/// A boolean argument, false when absent.
fn flag(request: &Value, key: &str) -> bool {
    request.get(key).and_then(Value::as_bool).unwrap_or(false)
}

fn triple(request: &Value, key: &str) -> Result<[f64; 3], String> {
    <[f64; 3]>::try_from(numbers(request, key)?).map_err(|_| format!("{key:?} must be 3 numbers"))
}

fn matrix_json(m: &nalgebra::Matrix3<f64>) -> Value {
    json!(
        (0..3)
            .map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)]])
            .collect::<Vec<_>>()
    )
}

fn cat(request: &Value) -> Result<Option<Cat>, String> {
    match request.get("cat") {
        None => Ok(Some(Cat::Cat02)),
        Some(Value::Null) => Ok(None),
        Some(v) => Ok(Some(lib(Cat::from_name(
            v.as_str().ok_or("\"cat\" must be a name or null")?,
        ))?)),
    }
}

fn options(request: &Value) -> Result<Options, String> {
    let mut o = Options::default();
    if request.get("white").is_some() {
        let w = numbers(request, "white")?;
        let [x, y] = w[..] else {
            return Err("\"white\" must be [x, y]".into());
        };
        o.white = Xy::new(x, y);
    }
    o.cat = cat(request)?;
    if let Some(name) = request.get("rgb").and_then(Value::as_str) {
        o.rgb = lib(Space::named(name))?
            .rgb_space()
            .ok_or("\"rgb\" must be an RGB space")?;
    }
    if let Some(m) = request.get("yiq").and_then(Value::as_str) {
        o.yiq = yiq_matrix(m)?;
    }
    if let Some(w) = request.get("ycbcr_weights").and_then(Value::as_str) {
        o.ycbcr_weights = lib(LumaWeights::named(w))?;
    }
    if let Some(r) = request.get("ycbcr_range") {
        o.ycbcr_range = match r {
            Value::Null => Range::Full,
            v => match v.as_u64().and_then(|b| u32::try_from(b).ok()) {
                Some(bits) => Range::Legal { bits },
                None => return Err("\"ycbcr_range\" must be a bit depth or null (full)".into()),
            },
        };
    }
    Ok(o)
}

fn yiq_matrix(name: &str) -> Result<YiqMatrix, String> {
    match name {
        "fcc1953" => Ok(YiqMatrix::Fcc1953),
        "ntsc" => Ok(YiqMatrix::Ntsc),
        other => Err(format!("unknown YIQ matrix {other:?}")),
    }
}

fn space_named(request: &Value, key: &str) -> Result<RgbSpace, String> {
    let space = lib(RgbSpace::named(text(request, key)?))?;
    Ok(
        if request.get("derived").and_then(Value::as_bool) == Some(true) {
            space.with_derived_matrices()
        } else {
            space
        },
    )
}

/// Answers `name` if it is one of [`FUNCTIONS`].
pub fn dispatch(name: &str, request: &Value) -> Option<Answer> {
    Some(match name {
        "convert" => convert(request),
        "rgb_space" => (|| {
            let s = space_named(request, "name")?;
            let derived = lib(tristimulus::models::rgb::xyz_from_rgb_primaries(
                s.primaries(),
                s.white(),
            ))?;
            Ok(json!({
                "xyz_from_rgb": matrix_json(&s.xyz_from_rgb()),
                "rgb_from_xyz": matrix_json(&s.rgb_from_xyz()),
                "npm": matrix_json(&derived),
                "primaries": s.primaries().map(|p| [p.x, p.y]),
                "white": [s.white().x, s.white().y],
                "white_name": s.white_name(),
                "transfer": s.transfer().name(),
            }))
        })(),
        "rgb_to_rgb" => (|| {
            let src = space_named(request, "from")?;
            let dst = space_named(request, "to")?;
            let c = cat(request)?;
            let (decode, encode) = (flag(request, "decode"), flag(request, "encode"));
            let out: Vec<[f64; 3]> = rows(request, "rgb", 3)?
                .iter()
                .map(|v| src.convert_to(&dst, [v[0], v[1], v[2]], c, decode, encode))
                .collect();
            Ok(json!({"matrix": matrix_json(&src.matrix_to(&dst, c)), "rgb": out}))
        })(),
        "transfer" => (|| {
            let t = lib(Transfer::named(text(request, "name")?))?;
            let t = match (t, request.get("peak").and_then(Value::as_f64)) {
                (Transfer::St2084 { .. }, Some(peak)) => Transfer::St2084 { peak },
                (t, _) => t,
            };
            let v = numbers(request, "values")?;
            Ok(json!({
                "encode": v.iter().map(|&x| t.encode(x)).collect::<Vec<_>>(),
                "decode": v.iter().map(|&x| t.decode(x)).collect::<Vec<_>>(),
            }))
        })(),
        "adaptation" => (|| {
            let c = lib(Cat::from_name(text(request, "cat")?))?;
            let src = Xyz::from_array(triple(request, "src")?);
            let dst = Xyz::from_array(triple(request, "dst")?);
            let m = match request.get("d").and_then(Value::as_f64) {
                Some(d) => lib(adaptation::dst_from_src_partial(src, dst, c, d))?,
                None => adaptation::dst_from_src(src, dst, c),
            };
            let xyz: Vec<[f64; 3]> = rows(request, "xyz", 3)?
                .iter()
                .map(|v| {
                    let x = Xyz::new(v[0], v[1], v[2]);
                    if request.get("d").is_some() {
                        let r = m * nalgebra::Vector3::new(x.x, x.y, x.z);
                        [r.x, r.y, r.z]
                    } else {
                        adaptation::adapt(x, src, dst, c).to_array()
                    }
                })
                .collect();
            Ok(
                json!({"matrix": matrix_json(&m), "cone": matrix_json(&c.cone_from_xyz()), "xyz": xyz}),
            )
        })(),
        "degree_of_adaptation" => (|| {
            let f = numbers(request, "f")?;
            let l_a = numbers(request, "l_a")?;
            Ok(json!(
                f.iter()
                    .zip(&l_a)
                    .map(|(&f, &l)| adaptation::degree_of_adaptation(f, l))
                    .collect::<Vec<_>>()
            ))
        })(),
        "delta_e" => (|| {
            let mut method = lib(Method::named(text(request, "method")?))?;
            if let Some(k) = request.get("k") {
                let k: Vec<f64> = k
                    .as_array()
                    .ok_or("\"k\" must be an array")?
                    .iter()
                    .map(|v| v.as_f64().ok_or("\"k\" must hold numbers"))
                    .collect::<Result<_, _>>()?;
                method = match (method, &k[..]) {
                    (Method::Ciede2000 { .. }, [k_l, k_c, k_h]) => Method::Ciede2000 {
                        k_l: *k_l,
                        k_c: *k_c,
                        k_h: *k_h,
                    },
                    (Method::Cmc { .. }, [l, c]) => Method::Cmc { l: *l, c: *c },
                    _ => {
                        return Err(
                            "\"k\" must be [kL,kC,kH] for ciede2000 or [l,c] for cmc".into()
                        );
                    }
                };
            }
            use tristimulus::models::lab::Lab;
            Ok(json!(
                rows(request, "pairs", 6)?
                    .iter()
                    .map(|p| difference::delta_e(
                        Lab::new(p[0], p[1], p[2]),
                        Lab::new(p[3], p[4], p[5]),
                        method
                    ))
                    .collect::<Vec<_>>()
            ))
        })(),
        "uv" => (|| {
            let xy = rows(request, "xy", 2)?;
            let out: Vec<Value> = xy
                .iter()
                .map(|v| {
                    let p = Xy::new(v[0], v[1]);
                    let a = Uv1960::from_xy(p);
                    let b = Uv1976::from_xy(p);
                    let xyz = p.to_xyz();
                    let c = Uv1960::from_xyz(xyz);
                    let d = Uv1976::from_xyz(xyz);
                    let (ax, bx) = (a.to_xy(), b.to_xy());
                    json!({"uv1960": [a.u, a.v], "uv1976": [b.u, b.v], "uv1960_xyz": [c.u, c.v],
                           "uv1976_xyz": [d.u, d.v], "xy_from_1960": [ax.x, ax.y], "xy_from_1976": [bx.x, bx.y]})
                })
                .collect();
            Ok(json!(out))
        })(),
        "yiq_matrix" => (|| {
            let m = yiq_matrix(text(request, "matrix")?)?;
            let rgb = rows(request, "rgb", 3)?;
            let yiq_values: Vec<[f64; 3]> = rgb
                .iter()
                .map(|v| yiq::rgb_to_yiq([v[0], v[1], v[2]], m))
                .collect();
            let back: Vec<[f64; 3]> = rgb
                .iter()
                .map(|v| yiq::yiq_to_rgb([v[0], v[1], v[2]], m))
                .collect();
            Ok(
                json!({"yiq_from_rgb": matrix_json(&m.yiq_from_rgb()), "rgb_from_yiq": matrix_json(&m.rgb_from_yiq()),
                      "yiq": yiq_values, "rgb_of_input_as_yiq": back}),
            )
        })(),
        "hex" => (|| {
            let parsed: Vec<Value> = field(request, "parse")?
                .as_array()
                .ok_or("\"parse\" must be an array of strings")?
                .iter()
                .map(|s| match s.as_str().map(hex::parse) {
                    Some(Ok(v)) => json!(v),
                    Some(Err(e)) => json!({"error": e.to_string()}),
                    None => json!({"error": "not a string"}),
                })
                .collect();
            let formatted: Vec<Value> = rows(request, "format", 3)?
                .iter()
                .map(|v| match hex::format([v[0], v[1], v[2]]) {
                    Ok(s) => json!(s),
                    Err(e) => json!({"error": e.to_string()}),
                })
                .collect();
            Ok(json!({"parse": parsed, "format": formatted}))
        })(),
        "illuminant_xy" => (|| {
            let observer = text(request, "observer")?;
            let names = lib(datasets::illuminant_names(observer))?;
            let mut out = serde_json::Map::new();
            for n in names {
                let xy = lib(datasets::illuminant_xy(n, observer))?;
                out.insert(n.to_string(), json!([xy.x, xy.y]));
            }
            Ok(Value::Object(out))
        })(),
        "bulk" => bulk_request(request),
        _ => return None,
    })
}

fn convert(request: &Value) -> Answer {
    let from = lib(Space::named(text(request, "from")?))?;
    let to = lib(Space::named(text(request, "to")?))?;
    let c = lib(Converter::new(from, to, &options(request)?))?;
    let out = rows(request, "values", from.components())?
        .iter()
        .map(|v| lib(c.convert(v)))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(json!(out))
}

fn bulk_request(request: &Value) -> Answer {
    let kind = text(request, "kind")?;
    let pixels = rows(request, "pixels", 3)?;
    let as64: Vec<[f64; 3]> = pixels.iter().map(|p| [p[0], p[1], p[2]]).collect();
    let as32: Vec<[f32; 3]> = as64.iter().map(|p| p.map(|v| v as f32)).collect();
    let white = || -> Result<Xyz, String> { Ok(Xyz::from_array(triple(request, "white")?)) };
    let widen = |v: Vec<[f32; 3]>| json!(v.iter().map(|p| p.map(f64::from)).collect::<Vec<_>>());
    match kind {
        "srgb8_lab" => {
            let bytes = as64
                .iter()
                .map(|p| {
                    let ok = p
                        .iter()
                        .all(|v| v.fract() == 0.0 && (0.0..=255.0).contains(v));
                    ok.then(|| p.map(|v| v as u8))
                        .ok_or_else(|| format!("srgb8_lab: {p:?} is not three integers 0-255"))
                })
                .collect::<Result<Vec<[u8; 3]>, String>>()?;
            let mut out = vec![[0f32; 3]; bytes.len()];
            lib(SrgbToLab::new(white()?).u8_to_f32(&bytes, &mut out))?;
            Ok(widen(out))
        }
        "srgb_f32_lab" => {
            let mut out = vec![[0f32; 3]; as32.len()];
            lib(SrgbToLab::new(white()?).f32_to_f32(&as32, &mut out))?;
            Ok(widen(out))
        }
        "rgb_f64_lab" => {
            let space = space_named(request, "space")?;
            let mut out = vec![[0f64; 3]; as64.len()];
            lib(SrgbToLab::with_space(&space, white()?).f64_to_f64(&as64, &mut out))?;
            Ok(json!(out))
        }
        "xyz_lab_f64" => {
            let mut out = vec![[0f64; 3]; as64.len()];
            lib(XyzToLab::new(white()?).f64_to_f64(&as64, &mut out))?;
            Ok(json!(out))
        }
        "xyz_lab_f32" => {
            let mut out = vec![[0f32; 3]; as32.len()];
            lib(XyzToLab::new(white()?).f32_to_f32(&as32, &mut out))?;
            Ok(widen(out))
        }
        "rgb_transform_f64" | "rgb_transform_f32" => {
            let (decode, encode) = (flag(request, "decode"), flag(request, "encode"));
            let t = match (
                request.get("from").and_then(Value::as_str),
                request.get("to").and_then(Value::as_str),
            ) {
                (Some(_), Some(_)) => RgbTransform::between(
                    &space_named(request, "from")?,
                    &space_named(request, "to")?,
                    cat(request)?,
                    decode,
                    encode,
                ),
                (Some(_), None) => RgbTransform::to_xyz(&space_named(request, "from")?, decode),
                (None, Some(_)) => RgbTransform::from_xyz(&space_named(request, "to")?, encode),
                (None, None) => {
                    return Err("bulk rgb_transform needs \"from\" and/or \"to\"".into());
                }
            };
            if kind == "rgb_transform_f64" {
                let mut out = vec![[0f64; 3]; as64.len()];
                lib(t.f64_to_f64(&as64, &mut out))?;
                Ok(json!(out))
            } else {
                let mut out = vec![[0f32; 3]; as32.len()];
                lib(t.f32_to_f32(&as32, &mut out))?;
                Ok(widen(out))
            }
        }
        "hsv_f64" => {
            let mut out = vec![tristimulus::models::hsv::Hsv::default(); as64.len()];
            lib(bulk::rgb_to_hsv_f64(&as64, &mut out))?;
            Ok(json!(
                out.iter().map(|h| [h.h, h.s, h.v]).collect::<Vec<_>>()
            ))
        }
        "hsv_f32" => {
            let mut out = vec![[0f32; 3]; as32.len()];
            lib(bulk::rgb_to_hsv_f32(&as32, &mut out))?;
            Ok(widen(out))
        }
        other => Err(format!("unknown bulk kind {other:?}")),
    }
}
