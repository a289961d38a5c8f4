//! Mitsuba 3 XML scene files, read into the native [`Scene`].
//!
//! [`load`] reads a file; [`parse`] reads text, with `$name` parameters as
//! `mitsuba -D name=value` gives them, and returns the warnings for what it
//! ignored. Every fault is an error naming the file, the line and the
//! culprit, with the accepted alternatives where there is a short list:
//!
//! ```text
//! invalid scene file: cornell.xml line 12: <bsdf type="hair"> is not supported; supported: diffuse, conductor, roughconductor, plastic, roughplastic, dielectric, twosided
//! ```
//!
//! # What is read
//! The format is that of Mitsuba 3's `src/core/xml.cpp`:
//! - the root `<scene version="2.x.x|3.x.x">`; `<default name= value=>`
//!   directly inside it; `$name` in any attribute value, replaced by the
//!   caller's parameter or else the default (the longest matching name wins,
//!   as in Mitsuba); an undefined `$name` is an error;
//! - properties `<float>`, `<integer>`, `<boolean>`, `<string>`,
//!   `<point>`/`<vector>` (`value="x, y, z"`, one value for all three, or
//!   `x= y= z=`), `<rgb value="r, g, b">` (or one value for all three),
//!   `<spectrum value="0.5">` (uniform), `<spectrum value="λ:v, λ:v, ...">`,
//!   `<spectrum filename=...>`, Mitsuba 0.6's `<blackbody temperature=
//!   scale=>`, nested spectrum plugins (`uniform`, `regular`, `irregular`,
//!   `blackbody`), `<ref id=>` and `<transform name="to_world">` holding
//!   `translate`, `rotate`, `scale`, `lookat` and `matrix` (16 or 9 values,
//!   row-major), each operation left-multiplying the transform so far;
//! - the plugins and parameters of [`super::scene`]: integrator `path`;
//!   sensors `perspective`, `thinlens` with a `hdrfilm` film, a `box` or
//!   `gaussian` rfilter and any of Mitsuba's samplers (only its
//!   `sample_count` and `seed` are used, with a warning); shapes
//!   `rectangle`, `cube`, `sphere`, `disk`, `obj` with a nested or
//!   referenced BSDF and an `area` emitter; BSDFs `diffuse`, `conductor`,
//!   `roughconductor`, `plastic`, `roughplastic`, `dielectric`, `twosided`;
//!   emitters `point`, `spot`, `constant`.
//!
//! An element, plugin or parameter outside that list is an error, except a
//! few that change the image little or not at all, which are ignored with a
//! [`Warning`]: a film's `sample_border`, `banner`, `compensate`,
//! `high_quality_edges` and a `file_format` other than OpenEXR, an
//! rfilter's `radius`, a sensor's shutter times, an integrator's
//! `samples_per_pass` and `timeout`, an emitter's `sampling_weight`. There
//! are warnings too for a second sensor (only the first is used), a sampler
//! other than `independent`, a thin lens of aperture 0 (made 2⁻²⁴, as
//! Mitsuba does), a sphere whose `to_world` shears or scales unevenly (as
//! Mitsuba warns), and a parameter passed in that the file never uses.
//! Malformed numbers, wrong arities, missing attributes, undefined
//! parameters, dangling references, reference cycles and duplicate ids are
//! errors; no input makes the loader panic, and nesting and reference
//! fan-out are bounded.
//!
//! File names (`obj` meshes, spectrum files) are resolved relative to the
//! scene file's directory and not opened here.
//!
//! One deliberate difference: a `<rotate>` axis is normalised, with a
//! warning when it is not a unit vector; Mitsuba 3 hands it to Dr.Jit's
//! `rotate` as given, which distorts the matrix for a non-unit axis.
//!
//! # References
//! - Mitsuba 3 (Jakob et al. 2022), *Scene format* and *Plugin reference*,
//!   <https://mitsuba.readthedocs.io/en/latest/src/key_topics/scene_format.html>;
//!   the XML semantics here follow `src/core/xml.cpp` of
//!   `mitsuba-renderer/mitsuba3`, and each plugin's defaults its source file
//!   (listed in [`super::scene`]).

use std::cell::Cell;
use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};

use roxmltree::{Document, Node, NodeType};

use super::film::{MAX_FILTER_STDDEV, MAX_PIXELS, PIXEL_BYTES, format_bytes};
use super::path::{MAX_DEPTH, MAX_EMISSION, MAX_SPP};
use super::scene::{
    AreaEmitter, Bsdf, ComponentFormat, ConductorIor, Emitter, Film, Filter, FovAxis, Integrator,
    Ior, MITSUBA_CONDUCTORS, MITSUBA_NAMED_IORS, MicrofacetDistribution, PixelFormat, Roughness,
    Scene, Sensor, SensorKind, Shape, ShapeKind, SpectrumValue, Transform,
    fov_deg_from_focal_length_mm, named_ior,
};
use crate::error::{Error, Location, Result};
use crate::spectrum::io::format_f64;

/// How deeply objects may nest, references included (Mitsuba's own scenes
/// nest at most four deep; the limit keeps hostile input from exhausting the
/// stack).
const MAX_NESTING: usize = 32;

/// The range over which `<spectrum value="v">` is the constant v: every
/// wavelength the renderer samples.
const UNIFORM_RANGE: (f64, f64) = (360.0, 830.0);

/// How many objects one file may expand to, references counted each time
/// they are followed (a guard against references fanning out
/// exponentially).
const MAX_OBJECTS: usize = 1_000_000;

/// Element names that hold plugins (a `<spectrum>` does too when it has a
/// `type`).
const OBJECT_TAGS: [&str; 12] = [
    "integrator",
    "sensor",
    "film",
    "sampler",
    "rfilter",
    "bsdf",
    "shape",
    "emitter",
    "texture",
    "medium",
    "phase",
    "volume",
];

/// Element names that hold one property.
const PROPERTY_TAGS: [&str; 10] = [
    "float",
    "integer",
    "boolean",
    "string",
    "point",
    "vector",
    "rgb",
    "spectrum",
    "blackbody",
    "transform",
];

/// Mitsuba 3's sampler plugins.
const MITSUBA_SAMPLERS: [&str; 5] = [
    "independent",
    "stratified",
    "multijitter",
    "orthogonal",
    "ldsampler",
];

/// Something in a scene file that was ignored, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Warning {
    /// The file and line (no column).
    pub location: Location,
    /// What was ignored and why.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.location, self.message)
    }
}

/// Reads a Mitsuba 3 XML scene file, with every `$parameter` at its
/// `<default>`; warnings are dropped (see [`load_with_params`] to keep them).
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; otherwise as [`parse`].
pub fn load(path: &Path) -> Result<Scene> {
    load_with_params(path, &[]).map(|(scene, _)| scene)
}

/// Reads a Mitsuba 3 XML scene file with `(name, value)` parameters, as
/// `mitsuba -D name=value` passes them, and returns the scene and the
/// warnings.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read, is not a regular file or is
/// larger than [`MAX_TEXT_FILE_BYTES`](crate::spectrum::io::MAX_TEXT_FILE_BYTES)
/// (see [`read_text_file`](crate::spectrum::io::read_text_file)); otherwise
/// as [`parse`].
pub fn load_with_params(path: &Path, params: &[(String, String)]) -> Result<(Scene, Vec<Warning>)> {
    let text = crate::spectrum::io::read_text_file(path)?;
    let base_dir = match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    };
    parse(&text, &path.display().to_string(), base_dir, params)
}

/// Parses the text of a Mitsuba 3 XML scene; `source_name` names it in
/// messages, relative file names are resolved against `base_dir`, and
/// `params` override the file's `<default>`s (later pairs override earlier
/// ones).
///
/// ```
/// use std::path::Path;
/// use tristimulus::render::{mitsuba, scene::{Bsdf, SpectrumValue}};
/// let xml = r#"<scene version="3.0.0">
///     <default name="albedo" value="0.5"/>
///     <shape type="sphere">
///         <bsdf type="diffuse"><float name="reflectance" value="$albedo"/></bsdf>
///     </shape>
/// </scene>"#;
/// let params = [("albedo".to_string(), "0.8".to_string())];
/// let (scene, warnings) = mitsuba::parse(xml, "ball.xml", Path::new("."), &params)?;
/// assert!(warnings.is_empty());
/// let expected = Bsdf::Diffuse { reflectance: SpectrumValue::Uniform(0.8) };
/// assert_eq!(scene.shapes[0].bsdf, expected);
///
/// let err = mitsuba::parse("<scene version=\"3.0.0\">\n<bsdf type=\"hair\"/>\n</scene>",
///     "hair.xml", Path::new("."), &[]).unwrap_err();
/// assert!(err.to_string().starts_with(
///     "invalid scene file: hair.xml line 2: <bsdf type=\"hair\"> is not supported; supported: diffuse,"));
/// # Ok::<(), tristimulus::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidArgument`] (what: `scene file`) for malformed XML and for
/// anything the module docs list as an error, with the line; (what: `scene
/// parameter`) for a parameter with an empty name.
pub fn parse(
    text: &str,
    source_name: &str,
    base_dir: &Path,
    params: &[(String, String)],
) -> Result<(Scene, Vec<Warning>)> {
    parse_limited(text, source_name, base_dir, params, MAX_OBJECTS)
}

/// [`parse`] with a given object budget.
fn parse_limited(
    text: &str,
    source_name: &str,
    base_dir: &Path,
    params: &[(String, String)],
    max_objects: usize,
) -> Result<(Scene, Vec<Warning>)> {
    let doc = Document::parse(text).map_err(|e| {
        Error::invalid(
            "scene file",
            format!("{source_name} line {}: malformed XML: {e}", e.pos().row),
        )
    })?;
    let mut parser = Parser::new(&doc, source_name, base_dir, params)?;
    parser.max_objects = max_objects;
    let scene = parser.scene()?;
    Ok((scene, parser.warnings))
}

/// A `$name` parameter: passed in by the caller or defaulted by the file.
struct Param {
    name: String,
    value: String,
    from_caller: bool,
    used: Cell<bool>,
}

/// A parsed plugin element (`<bsdf type="diffuse">` and the like) before it
/// is turned into scene data.
struct Object<'a, 'i> {
    node: Node<'a, 'i>,
    tag: String,
    kind: String,
    id: Option<String>,
    /// The named properties (and named nested objects), in file order.
    props: Vec<Prop<'a, 'i>>,
    /// Nested objects without a name (a shape's BSDF, a sensor's film).
    children: Vec<Object<'a, 'i>>,
    /// The parameter names the builder asked for, for "accepted: ..." hints.
    queried: Vec<&'static str>,
}

/// One named property of an object, and the element that gave it.
struct Prop<'a, 'i> {
    name: String,
    node: Node<'a, 'i>,
    value: Value<'a, 'i>,
}

/// A property's value as the file wrote it.
enum Value<'a, 'i> {
    Float(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
    Point([f64; 3]),
    Vector([f64; 3]),
    Rgb([f64; 3]),
    Spectrum(SpectrumValue),
    Transform(Transform),
    Object(Box<Object<'a, 'i>>),
}

impl Value<'_, '_> {
    /// The element that gives such a value, for messages.
    fn element(&self) -> String {
        match self {
            Value::Float(_) => "<float>".into(),
            Value::Integer(_) => "<integer>".into(),
            Value::Boolean(_) => "<boolean>".into(),
            Value::String(_) => "<string>".into(),
            Value::Point(_) => "<point>".into(),
            Value::Vector(_) => "<vector>".into(),
            Value::Rgb(_) => "<rgb>".into(),
            Value::Spectrum(_) => "<spectrum>".into(),
            Value::Transform(_) => "<transform>".into(),
            Value::Object(o) => o.describe(),
        }
    }
}

impl<'a, 'i> Object<'a, 'i> {
    fn describe(&self) -> String {
        format!("<{} type=\"{}\">", self.tag, self.kind)
    }

    /// Removes and returns the property `name`, noting that it was asked for.
    fn take(&mut self, name: &'static str) -> Option<Prop<'a, 'i>> {
        self.queried.push(name);
        let index = self.props.iter().position(|p| p.name == name)?;
        Some(self.props.remove(index))
    }

    fn has(&self, name: &str) -> bool {
        self.props.iter().any(|p| p.name == name)
    }

    /// Removes and returns the nested objects with element name `tag`,
    /// named or not, in file order.
    fn take_children(&mut self, tag: &str) -> Vec<Object<'a, 'i>> {
        let mut taken = Vec::new();
        let mut kept = Vec::new();
        for child in std::mem::take(&mut self.children) {
            if child.tag == tag {
                taken.push(child);
            } else {
                kept.push(child);
            }
        }
        self.children = kept;
        let mut kept = Vec::new();
        for prop in std::mem::take(&mut self.props) {
            match prop.value {
                Value::Object(o) if o.tag == tag => taken.push(*o),
                value => kept.push(Prop { value, ..prop }),
            }
        }
        self.props = kept;
        taken.sort_by_key(|o| o.node.range().start);
        taken
    }
}

struct Parser<'a, 'i> {
    doc: &'a Document<'i>,
    source_name: &'a str,
    base_dir: &'a Path,
    params: Vec<Param>,
    /// Every object element with an `id`, for `<ref>`.
    ids: HashMap<String, Node<'a, 'i>>,
    /// The ids being resolved, outermost first, to catch reference cycles.
    resolving: Vec<String>,
    /// Objects read so far, against `max_objects`.
    objects_read: usize,
    /// The object budget ([`MAX_OBJECTS`] unless a test lowers it).
    max_objects: usize,
    warnings: Vec<Warning>,
}

/// The tokens of a list attribute: separated by commas and/or white space,
/// as Mitsuba's `string::tokenize`.
fn tokens(text: &str) -> impl Iterator<Item = &str> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
}

/// The first negative part of a spectral value as written ("-25", "-0.1
/// at 500 nm", "rgb -1, 0.5, 0.5", "a blackbody scaled by -2"), if any.
fn negative_part(v: &SpectrumValue) -> Option<String> {
    match v {
        SpectrumValue::Uniform(x) if *x < 0.0 => Some(format_f64(*x)),
        SpectrumValue::Rgb(c) if c.iter().any(|x| *x < 0.0) => Some(format!(
            "rgb {}, {}, {}",
            format_f64(c[0]),
            format_f64(c[1]),
            format_f64(c[2])
        )),
        SpectrumValue::Spectrum(pairs) if pairs.iter().all(|p| p.1 == pairs[0].1) => {
            pairs.first().filter(|p| p.1 < 0.0).map(|p| format_f64(p.1))
        }
        SpectrumValue::Spectrum(pairs) => pairs
            .iter()
            .find(|p| p.1 < 0.0)
            .map(|(l, v)| format!("{} at {l} nm", format_f64(*v))),
        SpectrumValue::Blackbody { scale, .. } if *scale < 0.0 => {
            Some(format!("a blackbody scaled by {}", format_f64(*scale)))
        }
        _ => None,
    }
}

fn is_object_element(node: Node) -> bool {
    let tag = node.tag_name().name();
    OBJECT_TAGS.contains(&tag) || (tag == "spectrum" && node.has_attribute("type"))
}

/// The element as it would be named in a message: `<float name="fov">`,
/// `<bsdf type="diffuse">`, `<translate>`.
fn describe(node: Node) -> String {
    let tag = node.tag_name().name();
    match (node.attribute("type"), node.attribute("name")) {
        (Some(kind), _) => format!("<{tag} type=\"{kind}\">"),
        (None, Some(name)) => format!("<{tag} name=\"{name}\">"),
        (None, None) => format!("<{tag}>"),
    }
}

/// "a <float>", "an <integer>", "an <rgb>".
fn with_article(element: &str) -> String {
    let vowel = element
        .trim_start_matches('<')
        .starts_with(['a', 'e', 'i', 'o', 'u', 'r']);
    format!("{} {element}", if vowel { "an" } else { "a" })
}

fn unsupported_kind(obj: &Object, supported: &[&str]) -> String {
    format!(
        "{} is not supported; supported: {}",
        obj.describe(),
        supported.join(", ")
    )
}

/// Mitsuba's test for scale in a camera transform (`Transform::has_scale`):
/// the rows of the 3×3 part must be orthonormal to 10⁻³.
fn is_rigid(t: &Transform) -> bool {
    let affine = t.rows[3] == [0.0, 0.0, 0.0, 1.0];
    let orthonormal = (0..3).all(|i| {
        (i..3).all(|j| {
            let dot: f64 = (0..3).map(|k| t.rows[i][k] * t.rows[j][k]).sum();
            let expected = if i == j { 1.0 } else { 0.0 };
            (dot - expected).abs() <= 1e-3
        })
    });
    affine && orthonormal
}

/// Whether the 3×3 part is a rotation times a uniform scale (columns
/// orthogonal and of one length, to 10⁻⁶ relative, as Mitsuba's sphere
/// checks).
fn is_similarity(t: &Transform) -> bool {
    let column = |j: usize| [t.rows[0][j], t.rows[1][j], t.rows[2][j]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let s2 = dot(column(0), column(0));
    (0..3).all(|i| {
        (0..3).all(|j| {
            let expected = if i == j { s2 } else { 0.0 };
            (dot(column(i), column(j)) - expected).abs() <= 1e-6 * s2
        })
    })
}

fn determinant3(t: &Transform) -> f64 {
    let m = &t.rows;
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

impl<'a, 'i> Parser<'a, 'i> {
    /// Checks the root, gathers the `<default>`s (in file order, a caller's
    /// parameter taking precedence) and the ids.
    fn new(
        doc: &'a Document<'i>,
        source_name: &'a str,
        base_dir: &'a Path,
        params: &[(String, String)],
    ) -> Result<Self> {
        let mut list: Vec<Param> = Vec::new();
        for (name, value) in params {
            if name.is_empty() {
                return Err(Error::invalid(
                    "scene parameter",
                    format!("a parameter with value {value:?} has an empty name"),
                ));
            }
            match list.iter_mut().find(|p| p.name == *name) {
                Some(p) => p.value.clone_from(value),
                None => list.push(Param {
                    name: name.clone(),
                    value: value.clone(),
                    from_caller: true,
                    used: Cell::new(false),
                }),
            }
        }
        let mut parser = Parser {
            doc,
            source_name,
            base_dir,
            params: list,
            ids: HashMap::new(),
            resolving: Vec::new(),
            objects_read: 0,
            max_objects: MAX_OBJECTS,
            warnings: Vec::new(),
        };
        let root = doc.root_element();
        if root.tag_name().name() != "scene" {
            return Err(parser.fail(
                root,
                format!(
                    "the root element is <{}>; a Mitsuba scene file has <scene version=\"3.0.0\"> at its root",
                    root.tag_name().name()
                ),
            ));
        }
        for node in root.children() {
            if node.is_element() && node.tag_name().name() == "default" {
                parser.check_attrs(node, &["name", "value"])?;
                let name = parser.required(node, "name")?;
                let value = parser.required(node, "value")?;
                if name.is_empty() {
                    return Err(parser.fail(node, "<default> needs a non-empty name"));
                }
                if !parser.params.iter().any(|p| p.name == name) {
                    parser.params.push(Param {
                        name,
                        value,
                        from_caller: false,
                        used: Cell::new(false),
                    });
                }
            }
        }
        for node in root.descendants().filter(|n| is_object_element(*n)) {
            let Some(id) = parser.attr(node, "id")? else {
                continue;
            };
            if id.is_empty() || id.starts_with('_') {
                return Err(parser.fail(
                    node,
                    format!(
                        "invalid id \"{id}\" in {}: ids must be non-empty and must not start with an underscore",
                        describe(node)
                    ),
                ));
            }
            if let Some(&previous) = parser.ids.get(&id) {
                return Err(parser.fail(
                    node,
                    format!(
                        "{} has duplicate id \"{id}\" (first defined at line {})",
                        describe(node),
                        parser.line(previous)
                    ),
                ));
            }
            parser.ids.insert(id, node);
        }
        Ok(parser)
    }

    fn line(&self, node: Node) -> u64 {
        u64::from(self.doc.text_pos_at(node.range().start).row)
    }

    fn fail(&self, node: Node, message: impl fmt::Display) -> Error {
        Error::invalid(
            "scene file",
            format!("{} line {}: {message}", self.source_name, self.line(node)),
        )
    }

    fn warn(&mut self, node: Node, message: String) {
        let warning = Warning {
            location: Location {
                source_name: self.source_name.to_string(),
                line: self.line(node),
                column: None,
            },
            message,
        };
        // A referenced object is read once per reference; say things once.
        if !self.warnings.contains(&warning) {
            self.warnings.push(warning);
        }
    }

    /// Replaces each `$name` in an attribute value by its parameter, the
    /// longest matching name first.
    fn substitute(&self, node: Node, raw: &str) -> Result<String> {
        let mut out = String::with_capacity(raw.len());
        let mut rest = raw;
        while let Some(at) = rest.find('$') {
            out.push_str(&rest[..at]);
            let after = &rest[at + 1..];
            let best = self
                .params
                .iter()
                .filter(|p| after.starts_with(p.name.as_str()))
                .max_by_key(|p| p.name.len());
            let Some(param) = best else {
                let name: String = after
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                let message = if name.is_empty() {
                    format!("a lone '$' in \"{raw}\" in {}", describe(node))
                } else {
                    format!(
                        "undefined parameter ${name} in \"{raw}\" in {}; define it with <default name=\"{name}\" value=\"...\"/> or pass it in",
                        describe(node)
                    )
                };
                return Err(self.fail(node, message));
            };
            param.used.set(true);
            out.push_str(&param.value);
            rest = &after[param.name.len()..];
        }
        out.push_str(rest);
        Ok(out)
    }

    /// The attribute's value with parameters substituted.
    fn attr(&self, node: Node, name: &str) -> Result<Option<String>> {
        node.attribute(name)
            .map(|raw| self.substitute(node, raw))
            .transpose()
    }

    fn required(&self, node: Node, name: &str) -> Result<String> {
        self.attr(node, name)?.ok_or_else(|| {
            self.fail(
                node,
                format!("{} needs a \"{name}\" attribute", describe(node)),
            )
        })
    }

    fn check_attrs(&self, node: Node, allowed: &[&str]) -> Result<()> {
        for attribute in node.attributes() {
            if attribute.namespace().is_some() || !allowed.contains(&attribute.name()) {
                return Err(self.fail(
                    node,
                    format!(
                        "unexpected attribute \"{}\" in {}; allowed: {}",
                        attribute.name(),
                        describe(node),
                        allowed.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The element children of `node`; text other than white space is an
    /// error, comments and processing instructions are skipped.
    fn elements(&self, node: Node<'a, 'i>) -> Result<Vec<Node<'a, 'i>>> {
        let mut elements = Vec::new();
        for child in node.children() {
            match child.node_type() {
                NodeType::Element => elements.push(child),
                NodeType::Text if !child.text().unwrap_or("").trim().is_empty() => {
                    return Err(
                        self.fail(child, format!("unexpected text inside {}", describe(node)))
                    );
                }
                _ => {}
            }
        }
        Ok(elements)
    }

    /// The error for an element that has no place inside `parent`.
    fn misplaced(&self, child: Node, parent: Node) -> Error {
        let tag = child.tag_name().name();
        let message = match tag {
            "default" => "<default> may appear only directly inside <scene>".to_string(),
            "include" | "alias" | "path" => format!("<{tag}> is not supported"),
            "translate" | "rotate" | "scale" | "lookat" | "matrix" => {
                format!("<{tag}> may appear only inside a <transform>")
            }
            "scene" => "a <scene> cannot nest inside another element".to_string(),
            _ if PROPERTY_TAGS.contains(&tag) || OBJECT_TAGS.contains(&tag) || tag == "ref" => {
                format!(
                    "{} cannot appear inside {}",
                    describe(child),
                    describe(parent)
                )
            }
            _ => format!(
                "unknown element <{tag}> inside {}; Mitsuba 3 elements: {}, {}, ref, default",
                describe(parent),
                OBJECT_TAGS.join(", "),
                PROPERTY_TAGS.join(", ")
            ),
        };
        self.fail(child, message)
    }

    fn number(&self, node: Node, attribute: &str, token: &str) -> Result<f64> {
        let token = token.trim();
        match token.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.fail(
                node,
                format!(
                    "malformed number \"{token}\" in the \"{attribute}\" attribute of {}",
                    describe(node)
                ),
            )),
        }
    }

    fn numbers(&self, node: Node, attribute: &str, text: &str) -> Result<Vec<f64>> {
        tokens(text)
            .map(|t| self.number(node, attribute, t))
            .collect()
    }

    /// Exactly three numbers from one attribute.
    fn triple(&self, node: Node, attribute: &str, text: &str) -> Result<[f64; 3]> {
        match self.numbers(node, attribute, text)?[..] {
            [x, y, z] => Ok([x, y, z]),
            ref other => Err(self.fail(
                node,
                format!(
                    "the \"{attribute}\" attribute of {} needs 3 numbers, got {}",
                    describe(node),
                    other.len()
                ),
            )),
        }
    }

    /// One number for all three components, or three.
    fn one_or_three(&self, node: Node, attribute: &str, text: &str) -> Result<[f64; 3]> {
        match self.numbers(node, attribute, text)?[..] {
            [v] => Ok([v; 3]),
            [x, y, z] => Ok([x, y, z]),
            ref other => Err(self.fail(
                node,
                format!(
                    "the \"{attribute}\" attribute of {} needs 1 or 3 numbers, got {}",
                    describe(node),
                    other.len()
                ),
            )),
        }
    }

    /// The x, y, z of a transform operation: `value` (1 or 3 numbers) or the
    /// separate attributes, each defaulting to `default`.
    fn xyz(&self, node: Node, default: f64) -> Result<[f64; 3]> {
        if let Some(value) = self.attr(node, "value")? {
            if ["x", "y", "z"].iter().any(|a| node.has_attribute(*a)) {
                return Err(self.fail(
                    node,
                    format!(
                        "{} mixes \"value\" with \"x\"/\"y\"/\"z\"; give one or the other",
                        describe(node)
                    ),
                ));
            }
            return self.one_or_three(node, "value", &value);
        }
        let mut v = [default; 3];
        for (c, name) in v.iter_mut().zip(["x", "y", "z"]) {
            if let Some(text) = self.attr(node, name)? {
                *c = self.number(node, name, &text)?;
            }
        }
        Ok(v)
    }

    /// The wavelength:value pairs of a `<spectrum value=...>`.
    fn pairs(&self, node: Node, text: &str) -> Result<Vec<(f64, f64)>> {
        let mut pairs: Vec<(f64, f64)> = Vec::new();
        for token in tokens(text) {
            let Some((lambda, value)) = token.split_once(':') else {
                return Err(self.fail(
                    node,
                    format!(
                        "\"{token}\" in {} is not a wavelength:value pair",
                        describe(node)
                    ),
                ));
            };
            let lambda = self.number(node, "value", lambda)?;
            let value = self.number(node, "value", value)?;
            self.check_wavelength(node, pairs.last().map(|p| p.0), lambda)?;
            pairs.push((lambda, value));
        }
        Ok(pairs)
    }

    fn check_wavelength(&self, node: Node, previous: Option<f64>, lambda: f64) -> Result<()> {
        if lambda <= 0.0 {
            return Err(self.fail(
                node,
                format!(
                    "wavelength {lambda} nm in {} must be positive",
                    describe(node)
                ),
            ));
        }
        match previous {
            Some(p) if lambda <= p => Err(self.fail(
                node,
                format!(
                    "wavelength {lambda} nm after {p} nm in {}; wavelengths must increase",
                    describe(node)
                ),
            )),
            _ => Ok(()),
        }
    }

    fn resolve_path(&self, file: &str) -> PathBuf {
        self.base_dir.join(file)
    }

    // ---------------------------------------------------------------
    // Elements to objects and properties
    // ---------------------------------------------------------------

    /// Reads a plugin element and everything inside it.
    fn object(&mut self, node: Node<'a, 'i>, depth: usize) -> Result<Object<'a, 'i>> {
        if depth > MAX_NESTING {
            return Err(self.fail(
                node,
                format!("objects nest more than {MAX_NESTING} deep here"),
            ));
        }
        self.objects_read += 1;
        if self.objects_read > self.max_objects {
            return Err(self.fail(
                node,
                format!(
                    "the file expands to more than {} objects (references fanning out?)",
                    self.max_objects
                ),
            ));
        }
        self.check_attrs(node, &["type", "id", "name"])?;
        let mut obj = Object {
            node,
            tag: node.tag_name().name().to_string(),
            kind: self.required(node, "type")?,
            id: self.attr(node, "id")?,
            props: Vec::new(),
            children: Vec::new(),
            queried: Vec::new(),
        };
        for child in self.elements(node)? {
            let tag = child.tag_name().name();
            if tag == "ref" {
                self.check_attrs(child, &["id", "name"])?;
                let id = self.required(child, "id")?;
                let target = self.resolve(child, &id, depth)?;
                self.add(&mut obj, child, Value::Object(Box::new(target)))?;
            } else if is_object_element(child) {
                let nested = self.object(child, depth + 1)?;
                self.add(&mut obj, child, Value::Object(Box::new(nested)))?;
            } else if PROPERTY_TAGS.contains(&tag) {
                let value = self.property(child)?;
                self.add(&mut obj, child, value)?;
            } else {
                return Err(self.misplaced(child, node));
            }
        }
        Ok(obj)
    }

    /// Adds a property (named) or a nested object (named or not) to `obj`.
    fn add(
        &self,
        obj: &mut Object<'a, 'i>,
        node: Node<'a, 'i>,
        value: Value<'a, 'i>,
    ) -> Result<()> {
        let (name, value) = match (self.attr(node, "name")?, value) {
            (Some(name), value) => (name, value),
            (None, Value::Object(nested)) => {
                obj.children.push(*nested);
                return Ok(());
            }
            (None, _) => {
                return Err(self.fail(
                    node,
                    format!("{} needs a \"name\" attribute", describe(node)),
                ));
            }
        };
        if name.is_empty() || name.starts_with('_') {
            return Err(self.fail(
                node,
                format!(
                    "invalid parameter name \"{name}\" in {}: names must be non-empty and must not start with an underscore",
                    describe(node)
                ),
            ));
        }
        if let Some(previous) = obj.props.iter().find(|p| p.name == name) {
            return Err(self.fail(
                node,
                format!(
                    "parameter \"{name}\" of {} is given twice (first at line {})",
                    obj.describe(),
                    self.line(previous.node)
                ),
            ));
        }
        obj.props.push(Prop { name, node, value });
        Ok(())
    }

    /// Reads the object a `<ref>` at `at` names.
    fn resolve(&mut self, at: Node<'a, 'i>, id: &str, depth: usize) -> Result<Object<'a, 'i>> {
        let Some(&target) = self.ids.get(id) else {
            let mut known: Vec<&str> = self.ids.keys().map(String::as_str).collect();
            known.sort_unstable();
            let known = if known.is_empty() {
                "none".to_string()
            } else {
                known.join(", ")
            };
            return Err(self.fail(
                at,
                format!("<ref id=\"{id}\"> refers to no object; ids defined: {known}"),
            ));
        };
        if self.resolving.iter().any(|r| r == id) {
            let mut chain = self.resolving.clone();
            chain.push(id.to_string());
            return Err(self.fail(at, format!("reference cycle: {}", chain.join(" → "))));
        }
        self.resolving.push(id.to_string());
        let result = self.object(target, depth + 1);
        self.resolving.pop();
        result
    }

    /// Reads a property element.
    fn property(&mut self, node: Node<'a, 'i>) -> Result<Value<'a, 'i>> {
        let tag = node.tag_name().name();
        let allowed: &[&str] = match tag {
            "point" | "vector" => &["name", "value", "x", "y", "z"],
            "spectrum" => &["name", "value", "filename"],
            "blackbody" => &["name", "temperature", "scale"],
            "transform" => &["name"],
            _ => &["name", "value"],
        };
        self.check_attrs(node, allowed)?;
        if tag == "transform" {
            return self.transform_element(node).map(Value::Transform);
        }
        if let Some(&child) = self.elements(node)?.first() {
            return Err(self.fail(
                child,
                format!("{} cannot hold other elements", describe(node)),
            ));
        }
        let value = match tag {
            "float" => Value::Float(self.number(node, "value", &self.required(node, "value")?)?),
            "integer" => {
                let text = self.required(node, "value")?;
                let text = text.trim();
                Value::Integer(text.parse::<i64>().map_err(|_| {
                    self.fail(
                        node,
                        format!("malformed integer \"{text}\" in {}", describe(node)),
                    )
                })?)
            }
            "boolean" => {
                let text = self.required(node, "value")?;
                match text.trim().to_lowercase().as_str() {
                    "true" => Value::Boolean(true),
                    "false" => Value::Boolean(false),
                    _ => {
                        return Err(self.fail(
                            node,
                            format!(
                                "malformed boolean \"{text}\" in {}; expected true or false",
                                describe(node)
                            ),
                        ));
                    }
                }
            }
            "string" => Value::String(self.required(node, "value")?),
            "point" | "vector" => {
                let v = match self.attr(node, "value")? {
                    Some(value) => {
                        if ["x", "y", "z"].iter().any(|a| node.has_attribute(*a)) {
                            return Err(self.fail(
                                node,
                                format!(
                                    "{} mixes \"value\" with \"x\"/\"y\"/\"z\"; give one or the other",
                                    describe(node)
                                ),
                            ));
                        }
                        self.one_or_three(node, "value", &value)?
                    }
                    None => {
                        let mut v = [0.0; 3];
                        for (c, name) in v.iter_mut().zip(["x", "y", "z"]) {
                            *c = self.number(node, name, &self.required(node, name)?)?;
                        }
                        v
                    }
                };
                if tag == "point" {
                    Value::Point(v)
                } else {
                    Value::Vector(v)
                }
            }
            "rgb" => {
                Value::Rgb(self.one_or_three(node, "value", &self.required(node, "value")?)?)
            }
            "spectrum" => {
                let value = self.attr(node, "value")?;
                let filename = self.attr(node, "filename")?;
                match (value, filename) {
                    (Some(value), None) => {
                        let mut list = tokens(&value);
                        match (list.next(), list.next()) {
                            // Mitsuba's `uniform` spectrum: equal energy
                            // in an emitter, where a <float> would be D65.
                            (Some(only), None) if !only.contains(':') => {
                                let v = self.number(node, "value", only)?;
                                Value::Spectrum(SpectrumValue::Spectrum(vec![
                                    (UNIFORM_RANGE.0, v),
                                    (UNIFORM_RANGE.1, v),
                                ]))
                            }
                            (None, _) => {
                                return Err(self.fail(
                                    node,
                                    format!(
                                        "the \"value\" attribute of {} is empty",
                                        describe(node)
                                    ),
                                ));
                            }
                            _ => {
                                Value::Spectrum(SpectrumValue::Spectrum(self.pairs(node, &value)?))
                            }
                        }
                    }
                    (None, Some(file)) => {
                        Value::Spectrum(SpectrumValue::File(self.resolve_path(&file)))
                    }
                    _ => {
                        return Err(self.fail(
                            node,
                            format!(
                                "{} needs exactly one of \"value\" and \"filename\"",
                                describe(node)
                            ),
                        ));
                    }
                }
            }
            "blackbody" => {
                let text = self.required(node, "temperature")?;
                let trimmed = text.trim();
                let trimmed = trimmed.strip_suffix(['K', 'k']).unwrap_or(trimmed);
                let temperature_k = self.number(node, "temperature", trimmed)?;
                if temperature_k <= 0.0 {
                    return Err(self.fail(
                        node,
                        format!("the temperature of {} must be positive", describe(node)),
                    ));
                }
                let scale = match self.attr(node, "scale")? {
                    Some(s) => self.number(node, "scale", &s)?,
                    None => 1.0,
                };
                Value::Spectrum(SpectrumValue::Blackbody {
                    temperature_k,
                    scale,
                })
            }
            _ => return Err(self.misplaced(node, node)),
        };
        Ok(value)
    }

    /// Reads a `<transform>`: each operation left-multiplies what came
    /// before, so the first listed is applied first.
    fn transform_element(&mut self, node: Node) -> Result<Transform> {
        let mut t = Transform::IDENTITY;
        for op in self.elements(node)? {
            let step = match op.tag_name().name() {
                "translate" => {
                    self.check_attrs(op, &["value", "x", "y", "z"])?;
                    Transform::translate(self.xyz(op, 0.0)?)
                }
                "scale" => {
                    self.check_attrs(op, &["value", "x", "y", "z"])?;
                    Transform::scale(self.xyz(op, 1.0)?)
                }
                "rotate" => {
                    self.check_attrs(op, &["value", "x", "y", "z", "angle"])?;
                    let axis = self.xyz(op, 0.0)?;
                    let angle = self.number(op, "angle", &self.required(op, "angle")?)?;
                    let norm = axis.iter().map(|c| c * c).sum::<f64>().sqrt();
                    if norm > 0.0 && (norm - 1.0).abs() > 1e-6 {
                        self.warn(
                            op,
                            format!(
                                "the rotation axis ({}, {}, {}) is not a unit vector; it is normalised here, while Mitsuba 3 uses it as given",
                                axis[0], axis[1], axis[2]
                            ),
                        );
                    }
                    Transform::rotate(axis, angle).ok_or_else(|| {
                        self.fail(
                            op,
                            "the rotation axis of <rotate> is zero; give x, y, z or value",
                        )
                    })?
                }
                "lookat" => {
                    self.check_attrs(op, &["origin", "target", "up"])?;
                    let origin = self.triple(op, "origin", &self.required(op, "origin")?)?;
                    let target = self.triple(op, "target", &self.required(op, "target")?)?;
                    let up = match self.attr(op, "up")? {
                        Some(up) => self.triple(op, "up", &up)?,
                        None => [0.0; 3],
                    };
                    Transform::look_at(origin, target, up).ok_or_else(|| {
                        self.fail(
                            op,
                            "invalid <lookat>: origin equals target, or up is parallel to the view direction",
                        )
                    })?
                }
                "matrix" => {
                    self.check_attrs(op, &["value"])?;
                    let values = self.numbers(op, "value", &self.required(op, "value")?)?;
                    let mut m = Transform::IDENTITY;
                    match values.len() {
                        16 => {
                            for (k, v) in values.into_iter().enumerate() {
                                m.rows[k / 4][k % 4] = v;
                            }
                        }
                        9 => {
                            for (k, v) in values.into_iter().enumerate() {
                                m.rows[k / 3][k % 3] = v;
                            }
                        }
                        n => {
                            return Err(self.fail(
                                op,
                                format!("<matrix> needs 16 or 9 numbers (row-major), got {n}"),
                            ));
                        }
                    }
                    m
                }
                tag => {
                    return Err(self.fail(
                        op,
                        format!(
                            "<{tag}> cannot appear inside <transform>; allowed: translate, rotate, scale, lookat, matrix"
                        ),
                    ));
                }
            };
            if let Some(&child) = self.elements(op)?.first() {
                return Err(self.fail(
                    child,
                    format!("{} cannot hold other elements", describe(op)),
                ));
            }
            t = step * t;
        }
        Ok(t)
    }

    // ---------------------------------------------------------------
    // Typed parameters
    // ---------------------------------------------------------------

    fn type_error(&self, obj: &Object, prop: &Prop, expected: &str) -> Error {
        self.fail(
            prop.node,
            format!(
                "parameter \"{}\" of {} must be {expected}, not {}",
                prop.name,
                obj.describe(),
                with_article(&prop.value.element())
            ),
        )
    }

    fn range_error(
        &self,
        obj: &Object,
        node: Node,
        name: &str,
        value: impl fmt::Display,
        expected: &str,
    ) -> Error {
        self.fail(
            node,
            format!(
                "parameter \"{name}\" of {} is {value}; expected {expected}",
                obj.describe()
            ),
        )
    }

    /// A float (an integer is accepted, as Mitsuba accepts it).
    fn float(&self, obj: &mut Object<'a, 'i>, name: &'static str) -> Result<Option<f64>> {
        self.float_where(obj, name, |_| true, "")
    }

    /// A float for which `ok` holds; `expected` says what `ok` asks for.
    fn float_where(
        &self,
        obj: &mut Object<'a, 'i>,
        name: &'static str,
        ok: impl Fn(f64) -> bool,
        expected: &str,
    ) -> Result<Option<f64>> {
        let Some(prop) = obj.take(name) else {
            return Ok(None);
        };
        let v = match prop.value {
            Value::Float(v) => v,
            Value::Integer(i) => i as f64,
            _ => return Err(self.type_error(obj, &prop, "a <float>")),
        };
        if !ok(v) {
            return Err(self.range_error(obj, prop.node, name, v, expected));
        }
        Ok(Some(v))
    }

    /// An integer in `min..=max`.
    fn integer(
        &self,
        obj: &mut Object<'a, 'i>,
        name: &'static str,
        min: i64,
        max: i64,
    ) -> Result<Option<i64>> {
        let Some(prop) = obj.take(name) else {
            return Ok(None);
        };
        let Value::Integer(v) = prop.value else {
            return Err(self.type_error(obj, &prop, "an <integer>"));
        };
        if v < min || v > max {
            let expected = if max == i64::MAX {
                format!("at least {min}")
            } else {
                format!("a value in {min}..={max}")
            };
            return Err(self.range_error(obj, prop.node, name, v, &expected));
        }
        Ok(Some(v))
    }

    fn boolean(&self, obj: &mut Object<'a, 'i>, name: &'static str) -> Result<Option<bool>> {
        let Some(prop) = obj.take(name) else {
            return Ok(None);
        };
        match prop.value {
            Value::Boolean(b) => Ok(Some(b)),
            _ => Err(self.type_error(obj, &prop, "a <boolean>")),
        }
    }

    fn string(
        &self,
        obj: &mut Object<'a, 'i>,
        name: &'static str,
    ) -> Result<Option<(String, Node<'a, 'i>)>> {
        let Some(prop) = obj.take(name) else {
            return Ok(None);
        };
        match prop.value {
            Value::String(s) => Ok(Some((s, prop.node))),
            _ => Err(self.type_error(obj, &prop, "a <string>")),
        }
    }

    /// A string from a short list, compared case-insensitively as Mitsuba
    /// does; returned in lower case.
    fn choice(
        &self,
        obj: &mut Object<'a, 'i>,
        name: &'static str,
        options: &[&str],
    ) -> Result<Option<String>> {
        let Some((s, node)) = self.string(obj, name)? else {
            return Ok(None);
        };
        let lower = s.to_lowercase();
        if options.contains(&lower.as_str()) {
            Ok(Some(lower))
        } else {
            Err(self.range_error(
                obj,
                node,
                name,
                format!("\"{s}\""),
                &format!("one of {}", options.join(", ")),
            ))
        }
    }

    fn point(&self, obj: &mut Object<'a, 'i>, name: &'static str) -> Result<Option<[f64; 3]>> {
        let Some(prop) = obj.take(name) else {
            return Ok(None);
        };
        match prop.value {
            Value::Point(p) | Value::Vector(p) => Ok(Some(p)),
            _ => Err(self.type_error(obj, &prop, "a <point>")),
        }
    }

    fn transform(&self, obj: &mut Object<'a, 'i>, name: &'static str) -> Result<Option<Transform>> {
        let Some(prop) = obj.take(name) else {
            return Ok(None);
        };
        match prop.value {
            Value::Transform(t) => Ok(Some(t)),
            _ => Err(self.type_error(obj, &prop, "a <transform>")),
        }
    }

    /// A spectral value: a float or integer (uniform), an `<rgb>`, a
    /// `<spectrum>`, or a nested spectrum plugin; an error with its line
    /// when any of its values is negative (every spectral parameter the
    /// loader reads is a radiance, an intensity, a reflectance or
    /// transmittance, or a conductor's η or k, none of which can be).
    fn spectrum(
        &mut self,
        obj: &mut Object<'a, 'i>,
        name: &'static str,
    ) -> Result<Option<SpectrumValue>> {
        Ok(self.spectrum_at(obj, name)?.map(|(v, _)| v))
    }

    /// An emitter's `radiance` or `intensity`, as [`Self::spectrum`], and
    /// an error with its line when a value exceeds [`MAX_EMISSION`] (a
    /// blackbody's is its scale times Planck's law at its peak in
    /// 360–830 nm).
    fn emission(
        &mut self,
        obj: &mut Object<'a, 'i>,
        name: &'static str,
    ) -> Result<Option<SpectrumValue>> {
        let Some((value, node)) = self.spectrum_at(obj, name)? else {
            return Ok(None);
        };
        let largest = match &value {
            SpectrumValue::Uniform(v) => *v,
            SpectrumValue::Rgb(c) => c.iter().cloned().fold(0.0, f64::max),
            SpectrumValue::Spectrum(pairs) => pairs.iter().map(|p| p.1).fold(0.0, f64::max),
            SpectrumValue::Blackbody {
                temperature_k,
                scale,
            } => {
                use crate::spectrum::dense::{Blackbody, SpectralFunction};
                match Blackbody::new(
                    *temperature_k,
                    crate::spectrum::blackbody::PlanckConstants::CODATA_2018,
                ) {
                    Ok(bb) => {
                        let steps = (UNIFORM_RANGE.1 - UNIFORM_RANGE.0) as usize;
                        (0..=steps)
                            .map(|i| scale * bb.evaluate(UNIFORM_RANGE.0 + i as f64))
                            .fold(
                                0.0,
                                |a, b| if b.is_nan() { f64::INFINITY } else { a.max(b) },
                            )
                    }
                    Err(_) => f64::INFINITY,
                }
            }
            // Read when the scene is rendered, and checked there.
            SpectrumValue::File(_) => 0.0,
        };
        if largest.is_nan() || largest > MAX_EMISSION {
            return Err(self.fail(
                node,
                format!(
                    "parameter \"{name}\" of {} reaches {}; the renderer takes emission up to \
                     {MAX_EMISSION:e} (its images are 32-bit floats); scale the scene's units down",
                    obj.describe(),
                    format_f64(largest)
                ),
            ));
        }
        Ok(Some(value))
    }

    /// [`Self::spectrum`] and the element that gave it.
    fn spectrum_at(
        &mut self,
        obj: &mut Object<'a, 'i>,
        name: &'static str,
    ) -> Result<Option<(SpectrumValue, Node<'a, 'i>)>> {
        let Some(prop) = obj.take(name) else {
            return Ok(None);
        };
        let node = prop.node;
        let value = match prop.value {
            Value::Float(v) => SpectrumValue::Uniform(v),
            Value::Integer(i) => SpectrumValue::Uniform(i as f64),
            Value::Rgb(c) => SpectrumValue::Rgb(c),
            Value::Spectrum(s) => s,
            Value::Object(o) if o.tag == "spectrum" || o.tag == "texture" => {
                self.spectrum_plugin(*o)?
            }
            _ => {
                return Err(self.type_error(obj, &prop, "a <float>, an <rgb> or a <spectrum>"));
            }
        };
        if let Some(negative) = negative_part(&value) {
            return Err(self.fail(
                node,
                format!(
                    "parameter \"{name}\" of {} is {negative}; {name} cannot be negative",
                    obj.describe()
                ),
            ));
        }
        Ok(Some((value, node)))
    }

    /// An index of refraction: a number, one of Mitsuba's names, or a
    /// spectrum (dispersive); absent, the named `default`.
    fn ior(&mut self, obj: &mut Object<'a, 'i>, name: &'static str, default: &str) -> Result<Ior> {
        let Some(prop) = obj.take(name) else {
            return Ok(Ior::Constant(named_ior(default).unwrap_or(1.0)));
        };
        let node = prop.node;
        let ior = match prop.value {
            Value::Float(v) => Ior::Constant(v),
            Value::Integer(i) => Ior::Constant(i as f64),
            Value::String(s) => match named_ior(&s) {
                Some(v) => Ior::Constant(v),
                None => {
                    let names: Vec<&str> = MITSUBA_NAMED_IORS.iter().map(|(n, _)| *n).collect();
                    return Err(self.range_error(
                        obj,
                        node,
                        name,
                        format!("\"{s}\""),
                        &format!("a number or one of Mitsuba's names: {}", names.join(", ")),
                    ));
                }
            },
            Value::Spectrum(SpectrumValue::Uniform(v)) => Ior::Constant(v),
            Value::Spectrum(SpectrumValue::Spectrum(pairs)) => {
                if let Some((l, v)) = pairs.iter().find(|p| p.1 <= 0.0) {
                    return Err(self.range_error(
                        obj,
                        node,
                        name,
                        format!("{v} at {l} nm"),
                        "a positive index at every wavelength",
                    ));
                }
                Ior::Dispersive(SpectrumValue::Spectrum(pairs))
            }
            Value::Spectrum(s) => Ior::Dispersive(s),
            Value::Object(o) if o.tag == "spectrum" || o.tag == "texture" => {
                match self.spectrum_plugin(*o)? {
                    SpectrumValue::Uniform(v) => Ior::Constant(v),
                    s => Ior::Dispersive(s),
                }
            }
            _ => {
                return Err(self.type_error(
                    obj,
                    &prop,
                    "a <float>, a <string> naming a material, or a <spectrum>",
                ));
            }
        };
        if let Ior::Constant(v) = ior {
            if v <= 0.0 {
                return Err(self.range_error(obj, node, name, v, "a positive index"));
            }
        }
        Ok(ior)
    }

    /// Leftover parameters are errors, except those in `ignorable`, which
    /// give warnings; leftover nested objects are errors.
    fn finish(&mut self, obj: Object<'a, 'i>, ignorable: &[&str]) -> Result<()> {
        let what = obj.describe();
        for prop in &obj.props {
            if ignorable.contains(&prop.name.as_str()) {
                self.warn(
                    prop.node,
                    format!("parameter \"{}\" of {what} is ignored", prop.name),
                );
            } else {
                let mut accepted: Vec<&str> = Vec::new();
                for name in &obj.queried {
                    if !accepted.contains(name) {
                        accepted.push(name);
                    }
                }
                let accepted = if accepted.is_empty() {
                    "none".to_string()
                } else {
                    accepted.join(", ")
                };
                return Err(self.fail(
                    prop.node,
                    format!(
                        "unknown parameter \"{}\" ({}) for {what}; accepted: {accepted}",
                        prop.name,
                        prop.value.element()
                    ),
                ));
            }
        }
        if let Some(child) = obj.children.first() {
            return Err(self.fail(
                child.node,
                format!("{} cannot appear inside {what}", child.describe()),
            ));
        }
        Ok(())
    }

    /// Errors for a known Mitsuba parameter that this renderer lacks.
    fn reject(&self, obj: &Object, names: &[&str]) -> Result<()> {
        match obj.props.iter().find(|p| names.contains(&p.name.as_str())) {
            Some(prop) => Err(self.fail(
                prop.node,
                format!(
                    "parameter \"{}\" of {} is not supported",
                    prop.name,
                    obj.describe()
                ),
            )),
            None => Ok(()),
        }
    }

    /// At most one nested object with element name `tag`.
    fn at_most_one(&self, obj: &mut Object<'a, 'i>, tag: &str) -> Result<Option<Object<'a, 'i>>> {
        let mut found = obj.take_children(tag);
        if found.len() > 1 {
            return Err(self.fail(
                found[1].node,
                format!(
                    "{} takes one <{tag}>; the first is at line {}",
                    obj.describe(),
                    self.line(found[0].node)
                ),
            ));
        }
        Ok(found.pop())
    }

    // ---------------------------------------------------------------
    // Objects to scene data
    // ---------------------------------------------------------------

    fn scene(&mut self) -> Result<Scene> {
        let root = self.doc.root_element();
        self.check_attrs(root, &["version"])?;
        let version = self.required(root, "version")?;
        let parts: Vec<Option<u32>> = version.trim().split('.').map(|p| p.parse().ok()).collect();
        let major = match parts[..] {
            [Some(major), Some(_), Some(_)] => major,
            _ => {
                return Err(self.fail(
                    root,
                    format!("malformed version \"{version}\"; expected three numbers, e.g. 3.0.0"),
                ));
            }
        };
        if major < 2 {
            return Err(self.fail(
                root,
                format!(
                    "version {version} files use Mitsuba 0.6's camelCase names; this loader reads versions 2.0.0 and later (Mitsuba 3 upgrades old files when it loads them)"
                ),
            ));
        }
        if major > 3 {
            self.warn(
                root,
                format!(
                    "version {version} is newer than this loader knows (3.x); reading it as 3.x"
                ),
            );
        }

        let mut integrator: Option<(Integrator, Node)> = None;
        let mut sensor: Option<(Sensor, Node)> = None;
        let mut shapes = Vec::new();
        let mut emitters = Vec::new();
        for child in self.elements(root)? {
            let tag = child.tag_name().name();
            match tag {
                "default" => {}
                "integrator" => {
                    let obj = self.object(child, 1)?;
                    if let Some((_, first)) = integrator {
                        return Err(self.fail(
                            child,
                            format!(
                                "a scene takes one <integrator>; the first is at line {}",
                                self.line(first)
                            ),
                        ));
                    }
                    integrator = Some((self.integrator(obj)?, child));
                }
                "sensor" => {
                    let obj = self.object(child, 1)?;
                    let built = self.sensor(obj)?;
                    match sensor {
                        None => sensor = Some((built, child)),
                        Some((_, first)) => {
                            let message = format!(
                                "only the first <sensor> (line {}) is rendered; this one is ignored",
                                self.line(first)
                            );
                            self.warn(child, message);
                        }
                    }
                }
                "shape" => {
                    let obj = self.object(child, 1)?;
                    shapes.push(self.shape(obj)?);
                }
                "emitter" => {
                    let obj = self.object(child, 1)?;
                    emitters.push(self.emitter(obj)?);
                }
                "bsdf" => {
                    // Checked here; used through <ref>.
                    let obj = self.object(child, 1)?;
                    self.bsdf(obj)?;
                }
                "texture" | "spectrum" if child.has_attribute("type") => {
                    let obj = self.object(child, 1)?;
                    self.spectrum_plugin(obj)?;
                }
                "film" | "sampler" => {
                    return Err(self.fail(child, format!("<{tag}> must be nested in a <sensor>")));
                }
                "rfilter" => {
                    return Err(self.fail(child, "<rfilter> must be nested in a <film>"));
                }
                "medium" | "phase" | "volume" => {
                    return Err(self.fail(
                        child,
                        format!("<{tag}>: participating media are not supported"),
                    ));
                }
                "ref" => {
                    return Err(
                        self.fail(child, "a <ref> directly inside <scene> is not supported")
                    );
                }
                _ if PROPERTY_TAGS.contains(&tag) => {
                    return Err(self.fail(
                        child,
                        format!("{} cannot appear directly inside <scene>: the scene takes no parameters", describe(child)),
                    ));
                }
                _ => return Err(self.misplaced(child, root)),
            }
        }
        let unused: Vec<String> = self
            .params
            .iter()
            .filter(|p| p.from_caller && !p.used.get())
            .map(|p| p.name.clone())
            .collect();
        for name in unused {
            self.warn(
                root,
                format!("parameter \"{name}\" was passed in but the file never uses ${name}"),
            );
        }
        Ok(Scene {
            integrator: integrator.map(|(i, _)| i).unwrap_or_default(),
            sensor: sensor.map(|(s, _)| s).unwrap_or_default(),
            shapes,
            emitters,
        })
    }

    fn integrator(&mut self, mut obj: Object<'a, 'i>) -> Result<Integrator> {
        if obj.kind != "path" {
            return Err(self.fail(obj.node, unsupported_kind(&obj, &["path"])));
        }
        let d = Integrator::default();
        let max_depth = self.integer(&mut obj, "max_depth", -1, i64::from(i32::MAX))?;
        let rr_depth = self.integer(&mut obj, "rr_depth", 1, i64::from(u32::MAX))?;
        let hide_emitters = self.boolean(&mut obj, "hide_emitters")?;
        for name in ["clamp_direct", "clamp_indirect"] {
            if let Some(v) = self.float(&mut obj, name)? {
                if v != 0.0 {
                    return Err(self.fail(
                        obj.node,
                        format!(
                            "parameter \"{name}\" of {} is not supported (only 0, no clamping)",
                            obj.describe()
                        ),
                    ));
                }
            }
        }
        let node = obj.node;
        self.finish(obj, &["samples_per_pass", "timeout"])?;
        match (max_depth, rr_depth) {
            (Some(d), _) if d > i64::from(MAX_DEPTH) => self.warn(
                node,
                format!(
                    "max_depth {d} is beyond the renderer's cap of {MAX_DEPTH} segments; \
                     paths end there"
                ),
            ),
            (d, Some(rr)) if rr >= i64::from(MAX_DEPTH) && d.is_none_or(|d| d < 0 || d > rr) => {
                self.warn(
                    node,
                    format!(
                        "rr_depth {rr} is beyond the renderer's cap of {MAX_DEPTH} segments: \
                         Russian roulette never starts, and paths end at the cap"
                    ),
                )
            }
            _ => {}
        }
        Ok(Integrator {
            max_depth: max_depth
                .and_then(|v| i32::try_from(v).ok())
                .unwrap_or(d.max_depth),
            rr_depth: rr_depth
                .and_then(|v| u32::try_from(v).ok())
                .unwrap_or(d.rr_depth),
            hide_emitters: hide_emitters.unwrap_or(d.hide_emitters),
        })
    }

    fn sensor(&mut self, mut obj: Object<'a, 'i>) -> Result<Sensor> {
        let thin_lens = match obj.kind.as_str() {
            "perspective" => false,
            "thinlens" => true,
            _ => {
                return Err(self.fail(
                    obj.node,
                    unsupported_kind(&obj, &["perspective", "thinlens"]),
                ));
            }
        };
        let d = Sensor::default();
        let fov = self.float_where(
            &mut obj,
            "fov",
            |v| v > 0.0 && v < 180.0,
            "a value in (0, 180)",
        )?;
        let focal_length = self.string(&mut obj, "focal_length")?;
        let fov_axis = self.choice(
            &mut obj,
            "fov_axis",
            &["x", "y", "diagonal", "smaller", "larger"],
        )?;
        let (fov_deg, fov_axis) = match (fov, focal_length) {
            (Some(_), Some((_, node))) => {
                return Err(self.fail(node, "give either fov or focal_length, not both"));
            }
            (Some(fov), None) => {
                let axis = match fov_axis.as_deref() {
                    Some("y") => FovAxis::Y,
                    Some("diagonal") => FovAxis::Diagonal,
                    Some("smaller") => FovAxis::Smaller,
                    Some("larger") => FovAxis::Larger,
                    _ => FovAxis::X,
                };
                (fov, axis)
            }
            (None, focal_length) => {
                if fov_axis.is_some() {
                    return Err(self.fail(obj.node, "fov_axis applies only when fov is given"));
                }
                match focal_length {
                    None => (d.fov_deg, d.fov_axis),
                    Some((text, node)) => {
                        let trimmed = text.trim();
                        let mm = trimmed.strip_suffix("mm").unwrap_or(trimmed);
                        match mm.trim().parse::<f64>() {
                            Ok(f) if f > 0.0 && f.is_finite() => {
                                (fov_deg_from_focal_length_mm(f), FovAxis::Diagonal)
                            }
                            _ => {
                                return Err(self.fail(
                                    node,
                                    format!(
                                        "malformed focal_length \"{text}\"; expected e.g. \"50mm\""
                                    ),
                                ));
                            }
                        }
                    }
                }
            }
        };
        let near_clip = self
            .float_where(&mut obj, "near_clip", |v| v > 0.0, "a positive distance")?
            .unwrap_or(d.near_clip);
        let far_clip = self
            .float_where(&mut obj, "far_clip", |v| v > 0.0, "a positive distance")?
            .unwrap_or(d.far_clip);
        if near_clip >= far_clip {
            return Err(self.fail(
                obj.node,
                format!("near_clip {near_clip} must be less than far_clip {far_clip}"),
            ));
        }
        let focus_distance = self.float_where(
            &mut obj,
            "focus_distance",
            |v| v > 0.0,
            "a positive distance",
        )?;
        let kind = if thin_lens {
            let Some(aperture_radius) =
                self.float_where(&mut obj, "aperture_radius", |v| v >= 0.0, "a radius ≥ 0")?
            else {
                return Err(self.fail(
                    obj.node,
                    "<sensor type=\"thinlens\"> needs an aperture_radius",
                ));
            };
            // Mitsuba replaces a zero radius by its single-precision epsilon.
            let aperture_radius = if aperture_radius == 0.0 {
                self.warn(
                    obj.node,
                    "aperture_radius 0 is replaced by 2⁻²⁴, as Mitsuba does; the lens renders as a pinhole".to_string(),
                );
                f64::from(f32::EPSILON) / 2.0
            } else {
                aperture_radius
            };
            SensorKind::ThinLens {
                aperture_radius,
                focus_distance: focus_distance.unwrap_or(far_clip),
            }
        } else {
            // Mitsuba's perspective camera accepts focus_distance and ignores it.
            SensorKind::Perspective
        };
        for name in ["principal_point_offset_x", "principal_point_offset_y"] {
            if let Some(v) = self.float(&mut obj, name)? {
                if v != 0.0 {
                    return Err(self.fail(
                        obj.node,
                        format!(
                            "parameter \"{name}\" of {} is not supported (only 0)",
                            obj.describe()
                        ),
                    ));
                }
            }
        }
        self.reject(&obj, &["srf"])?;
        let to_world = self.transform(&mut obj, "to_world")?.unwrap_or_default();
        if !is_rigid(&to_world) {
            return Err(self.fail(
                obj.node,
                "the to_world of a sensor must be a rotation and translation; Mitsuba rejects scale factors there",
            ));
        }
        let film = match self.at_most_one(&mut obj, "film")? {
            Some(f) => self.film(f)?,
            None => d.film,
        };
        let (sample_count, seed) = match self.at_most_one(&mut obj, "sampler")? {
            Some(s) => self.sampler(s)?,
            None => (d.sample_count, d.seed),
        };
        self.finish(obj, &["shutter_open", "shutter_close"])?;
        Ok(Sensor {
            kind,
            fov_deg,
            fov_axis,
            near_clip,
            far_clip,
            to_world,
            film,
            sample_count,
            seed,
        })
    }

    fn film(&mut self, mut obj: Object<'a, 'i>) -> Result<Film> {
        if obj.kind != "hdrfilm" {
            return Err(self.fail(obj.node, unsupported_kind(&obj, &["hdrfilm"])));
        }
        let d = Film::default();
        let side =
            |v: Option<i64>, default: u32| v.and_then(|v| u32::try_from(v).ok()).unwrap_or(default);
        let width = side(
            self.integer(&mut obj, "width", 1, i64::from(u32::MAX))?,
            d.width,
        );
        let height = side(
            self.integer(&mut obj, "height", 1, i64::from(u32::MAX))?,
            d.height,
        );
        let pixels = u64::from(width) * u64::from(height);
        if pixels > MAX_PIXELS as u64 {
            return Err(self.fail(
                obj.node,
                format!(
                    "{} of {width} × {height} pixels needs {} for its accumulators alone; \
                     a film holds at most 2^28 pixels (16384 × 16384)",
                    obj.describe(),
                    format_bytes(pixels.saturating_mul(PIXEL_BYTES))
                ),
            ));
        }
        let pixel_format = match self
            .choice(
                &mut obj,
                "pixel_format",
                &["luminance", "luminance_alpha", "rgb", "rgba", "xyz", "xyza"],
            )?
            .as_deref()
        {
            Some("luminance") => PixelFormat::Luminance,
            Some("luminance_alpha") => PixelFormat::LuminanceAlpha,
            Some("rgba") => PixelFormat::Rgba,
            Some("xyz") => PixelFormat::Xyz,
            Some("xyza") => PixelFormat::Xyza,
            _ => d.pixel_format,
        };
        let component_format = match self
            .choice(
                &mut obj,
                "component_format",
                &["float16", "float32", "uint32"],
            )?
            .as_deref()
        {
            Some("float32") => ComponentFormat::Float32,
            Some("uint32") => ComponentFormat::UInt32,
            _ => d.component_format,
        };
        if let Some(format) =
            self.choice(&mut obj, "file_format", &["openexr", "exr", "rgbe", "pfm"])?
        {
            if format != "openexr" && format != "exr" {
                self.warn(
                    obj.node,
                    format!("file_format \"{format}\" is ignored; the renderer writes OpenEXR"),
                );
            }
        }
        self.reject(
            &obj,
            &[
                "crop_offset_x",
                "crop_offset_y",
                "crop_width",
                "crop_height",
            ],
        )?;
        let filter = match self.at_most_one(&mut obj, "rfilter")? {
            Some(f) => self.rfilter(f)?,
            None => d.filter,
        };
        self.finish(
            obj,
            &[
                "sample_border",
                "banner",
                "compensate",
                "high_quality_edges",
            ],
        )?;
        Ok(Film {
            width,
            height,
            filter,
            pixel_format,
            component_format,
        })
    }

    fn rfilter(&mut self, mut obj: Object<'a, 'i>) -> Result<Filter> {
        let filter = match obj.kind.as_str() {
            "box" => Filter::Box,
            "gaussian" => Filter::Gaussian {
                stddev: self
                    .float_where(
                        &mut obj,
                        "stddev",
                        |v| v > 0.0 && v <= MAX_FILTER_STDDEV,
                        &format!("a width in (0, {MAX_FILTER_STDDEV}] pixels"),
                    )?
                    .unwrap_or(0.5),
            },
            _ => return Err(self.fail(obj.node, unsupported_kind(&obj, &["box", "gaussian"]))),
        };
        self.finish(obj, &["radius"])?;
        Ok(filter)
    }

    fn sampler(&mut self, mut obj: Object<'a, 'i>) -> Result<(u32, u64)> {
        if !MITSUBA_SAMPLERS.contains(&obj.kind.as_str()) {
            return Err(self.fail(obj.node, unsupported_kind(&obj, &MITSUBA_SAMPLERS)));
        }
        let count = self
            .integer(&mut obj, "sample_count", 1, i64::from(MAX_SPP))?
            .and_then(|v| u32::try_from(v).ok())
            .unwrap_or(4);
        let seed = self
            .integer(&mut obj, "seed", 0, i64::MAX)?
            .and_then(|v| u64::try_from(v).ok())
            .unwrap_or(0);
        if obj.kind == "independent" {
            self.finish(obj, &[])?;
        } else {
            self.warn(
                obj.node,
                format!(
                    "{}: only sample_count and seed are used; samples are drawn independently",
                    obj.describe()
                ),
            );
        }
        Ok((count, seed))
    }

    fn shape(&mut self, mut obj: Object<'a, 'i>) -> Result<Shape> {
        let kind = match obj.kind.as_str() {
            "rectangle" => ShapeKind::Rectangle,
            "cube" => ShapeKind::Cube,
            "disk" => ShapeKind::Disk,
            "sphere" => ShapeKind::Sphere {
                center: self.point(&mut obj, "center")?.unwrap_or([0.0; 3]),
                radius: self
                    .float_where(&mut obj, "radius", |v| v > 0.0, "a positive radius")?
                    .unwrap_or(1.0),
            },
            "obj" => {
                let Some((file, _)) = self.string(&mut obj, "filename")? else {
                    return Err(
                        self.fail(obj.node, "<shape type=\"obj\"> needs a filename parameter")
                    );
                };
                let face_normals = self.boolean(&mut obj, "face_normals")?.unwrap_or(false);
                // Texture coordinates are not used, so their orientation is moot.
                self.boolean(&mut obj, "flip_tex_coords")?;
                ShapeKind::Obj {
                    path: self.resolve_path(&file),
                    face_normals,
                }
            }
            _ => {
                return Err(self.fail(
                    obj.node,
                    unsupported_kind(&obj, &["rectangle", "cube", "sphere", "disk", "obj"]),
                ));
            }
        };
        let to_world = self.transform(&mut obj, "to_world")?.unwrap_or_default();
        let det = determinant3(&to_world);
        if !(det.is_finite() && det != 0.0) {
            return Err(self.fail(
                obj.node,
                format!("the to_world of {} is singular", obj.describe()),
            ));
        }
        if matches!(kind, ShapeKind::Sphere { .. }) && !is_similarity(&to_world) {
            self.warn(
                obj.node,
                "the to_world of a sphere should not shear or scale unevenly; Mitsuba warns and renders a sphere of radius |to_world · (1, 0, 0)|".to_string(),
            );
        }
        let flip_normals = self.boolean(&mut obj, "flip_normals")?.unwrap_or(false);
        let bsdf = match self.at_most_one(&mut obj, "bsdf")? {
            Some(b) => self.bsdf(b)?,
            None => Bsdf::default(),
        };
        let emitter = match self.at_most_one(&mut obj, "emitter")? {
            Some(e) => Some(self.area_emitter(e)?),
            None => None,
        };
        let id = obj.id.clone();
        self.finish(obj, &[])?;
        Ok(Shape {
            kind,
            to_world,
            flip_normals,
            bsdf,
            emitter,
            id,
        })
    }

    fn area_emitter(&mut self, mut obj: Object<'a, 'i>) -> Result<AreaEmitter> {
        if obj.kind != "area" {
            return Err(self.fail(
                obj.node,
                format!(
                    "{} cannot be attached to a shape: only area emitters can; put it directly in <scene>",
                    obj.describe()
                ),
            ));
        }
        if obj.has("to_world") {
            return Err(self.fail(
                obj.node,
                "an area emitter takes its placement from its shape; remove its to_world",
            ));
        }
        let radiance = self
            .emission(&mut obj, "radiance")?
            .unwrap_or(SpectrumValue::Uniform(1.0));
        self.finish(obj, &["sampling_weight"])?;
        Ok(AreaEmitter { radiance })
    }

    fn emitter(&mut self, mut obj: Object<'a, 'i>) -> Result<Emitter> {
        let one = SpectrumValue::Uniform(1.0);
        let emitter = match obj.kind.as_str() {
            "point" => {
                let position = self.point(&mut obj, "position")?;
                let to_world = self.transform(&mut obj, "to_world")?;
                let position = match (position, to_world) {
                    (Some(_), Some(_)) => {
                        return Err(self.fail(
                            obj.node,
                            "give either position or to_world for a point emitter, not both",
                        ));
                    }
                    (Some(p), None) => p,
                    (None, Some(t)) => t.transform_point([0.0; 3]),
                    (None, None) => [0.0; 3],
                };
                if position.iter().any(|c| !c.is_finite()) {
                    return Err(self.fail(obj.node, "the point emitter's position is not finite"));
                }
                Emitter::Point {
                    position,
                    intensity: self.emission(&mut obj, "intensity")?.unwrap_or(one),
                }
            }
            "spot" => {
                let to_world = self.transform(&mut obj, "to_world")?.unwrap_or_default();
                let intensity = self.emission(&mut obj, "intensity")?.unwrap_or(one);
                let cutoff_angle_deg = self
                    .float_where(
                        &mut obj,
                        "cutoff_angle",
                        |v| v > 0.0 && v <= 180.0,
                        "an angle in (0, 180]",
                    )?
                    .unwrap_or(20.0);
                let beam_width_deg = self
                    .float_where(&mut obj, "beam_width", |v| v >= 0.0, "an angle ≥ 0")?
                    .unwrap_or(0.75 * cutoff_angle_deg);
                if beam_width_deg > cutoff_angle_deg {
                    return Err(self.fail(
                        obj.node,
                        format!(
                            "beam_width {beam_width_deg}° exceeds cutoff_angle {cutoff_angle_deg}°"
                        ),
                    ));
                }
                self.reject(&obj, &["texture"])?;
                Emitter::Spot {
                    to_world,
                    intensity,
                    cutoff_angle_deg,
                    beam_width_deg,
                }
            }
            "constant" => Emitter::Constant {
                radiance: self.emission(&mut obj, "radiance")?.unwrap_or(one),
            },
            "area" => {
                return Err(self.fail(obj.node, "an area emitter must be nested in a <shape>"));
            }
            _ => {
                return Err(self.fail(
                    obj.node,
                    unsupported_kind(
                        &obj,
                        &["point", "spot", "constant", "area (inside a shape)"],
                    ),
                ));
            }
        };
        self.finish(obj, &["sampling_weight"])?;
        Ok(emitter)
    }

    fn bsdf(&mut self, mut obj: Object<'a, 'i>) -> Result<Bsdf> {
        let one = || SpectrumValue::Uniform(1.0);
        let half = || SpectrumValue::Uniform(0.5);
        let bsdf = match obj.kind.as_str() {
            "diffuse" => Bsdf::Diffuse {
                reflectance: self.spectrum(&mut obj, "reflectance")?.unwrap_or_else(half),
            },
            "conductor" => Bsdf::Conductor {
                ior: self.conductor_ior(&mut obj)?,
                specular_reflectance: self
                    .spectrum(&mut obj, "specular_reflectance")?
                    .unwrap_or_else(one),
            },
            "roughconductor" => Bsdf::RoughConductor {
                distribution: self.distribution(&mut obj)?,
                alpha: self.roughness(&mut obj)?,
                ior: self.conductor_ior(&mut obj)?,
                specular_reflectance: self
                    .spectrum(&mut obj, "specular_reflectance")?
                    .unwrap_or_else(one),
                sample_visible: self.boolean(&mut obj, "sample_visible")?.unwrap_or(true),
            },
            "plastic" => Bsdf::Plastic {
                diffuse_reflectance: self
                    .spectrum(&mut obj, "diffuse_reflectance")?
                    .unwrap_or_else(half),
                specular_reflectance: self
                    .spectrum(&mut obj, "specular_reflectance")?
                    .unwrap_or_else(one),
                int_ior: self.ior(&mut obj, "int_ior", "polypropylene")?,
                ext_ior: self.ior(&mut obj, "ext_ior", "air")?,
                nonlinear: self.boolean(&mut obj, "nonlinear")?.unwrap_or(false),
            },
            "roughplastic" => {
                if obj.has("alpha_u") || obj.has("alpha_v") {
                    return Err(self.fail(
                        obj.node,
                        "<bsdf type=\"roughplastic\"> is isotropic: give alpha, not alpha_u/alpha_v",
                    ));
                }
                Bsdf::RoughPlastic {
                    distribution: self.distribution(&mut obj)?,
                    alpha: self
                        .float_where(&mut obj, "alpha", |v| v > 0.0, "a positive roughness")?
                        .unwrap_or(0.1),
                    diffuse_reflectance: self
                        .spectrum(&mut obj, "diffuse_reflectance")?
                        .unwrap_or_else(half),
                    specular_reflectance: self
                        .spectrum(&mut obj, "specular_reflectance")?
                        .unwrap_or_else(one),
                    int_ior: self.ior(&mut obj, "int_ior", "polypropylene")?,
                    ext_ior: self.ior(&mut obj, "ext_ior", "air")?,
                    nonlinear: self.boolean(&mut obj, "nonlinear")?.unwrap_or(false),
                    sample_visible: self.boolean(&mut obj, "sample_visible")?.unwrap_or(true),
                }
            }
            "dielectric" => Bsdf::Dielectric {
                int_ior: self.ior(&mut obj, "int_ior", "bk7")?,
                ext_ior: self.ior(&mut obj, "ext_ior", "air")?,
                specular_reflectance: self
                    .spectrum(&mut obj, "specular_reflectance")?
                    .unwrap_or_else(one),
                specular_transmittance: self
                    .spectrum(&mut obj, "specular_transmittance")?
                    .unwrap_or_else(one),
            },
            "twosided" => {
                let mut nested = obj.take_children("bsdf");
                match nested.len() {
                    0 => {
                        return Err(
                            self.fail(obj.node, "<bsdf type=\"twosided\"> needs a nested <bsdf>")
                        );
                    }
                    1 => {}
                    _ => {
                        return Err(self.fail(
                            nested[1].node,
                            "a twosided BSDF with different front and back BSDFs is not supported",
                        ));
                    }
                }
                let inner_node = nested[0].node;
                let inner = self.bsdf(nested.remove(0))?;
                if matches!(inner, Bsdf::TwoSided(_) | Bsdf::Dielectric { .. }) {
                    return Err(self.fail(
                        inner_node,
                        "twosided wraps a one-sided BSDF; this one is two-sided already",
                    ));
                }
                Bsdf::TwoSided(Box::new(inner))
            }
            _ => {
                return Err(self.fail(
                    obj.node,
                    unsupported_kind(
                        &obj,
                        &[
                            "diffuse",
                            "conductor",
                            "roughconductor",
                            "plastic",
                            "roughplastic",
                            "dielectric",
                            "twosided",
                        ],
                    ),
                ));
            }
        };
        self.finish(obj, &[])?;
        Ok(bsdf)
    }

    fn distribution(&self, obj: &mut Object<'a, 'i>) -> Result<MicrofacetDistribution> {
        Ok(
            match self
                .choice(obj, "distribution", &["beckmann", "ggx"])?
                .as_deref()
            {
                Some("ggx") => MicrofacetDistribution::Ggx,
                _ => MicrofacetDistribution::Beckmann,
            },
        )
    }

    fn roughness(&self, obj: &mut Object<'a, 'i>) -> Result<Roughness> {
        let positive = |v: f64| v > 0.0;
        let alpha = self.float_where(obj, "alpha", positive, "a positive roughness")?;
        let alpha_u = self.float_where(obj, "alpha_u", positive, "a positive roughness")?;
        let alpha_v = self.float_where(obj, "alpha_v", positive, "a positive roughness")?;
        match (alpha, alpha_u, alpha_v) {
            (None, None, None) => Ok(Roughness::Isotropic(0.1)),
            (Some(a), None, None) => Ok(Roughness::Isotropic(a)),
            (None, Some(alpha_u), Some(alpha_v)) => Ok(Roughness::Anisotropic { alpha_u, alpha_v }),
            (Some(_), _, _) => Err(self.fail(
                obj.node,
                "give either alpha or alpha_u and alpha_v, not both",
            )),
            _ => Err(self.fail(obj.node, "alpha_u and alpha_v go together; give both")),
        }
    }

    /// A conductor's η + i·k: a `material` preset or explicit `eta`/`k`
    /// (Mitsuba's default material `none`: η = 0, k = 1).
    fn conductor_ior(&mut self, obj: &mut Object<'a, 'i>) -> Result<ConductorIor> {
        let material = self.string(obj, "material")?;
        let eta = self.spectrum(obj, "eta")?;
        let k = self.spectrum(obj, "k")?;
        match material {
            Some((name, node)) if name != "none" => {
                if eta.is_some() || k.is_some() {
                    return Err(self.fail(node, "give either material or eta and k, not both"));
                }
                if !MITSUBA_CONDUCTORS.contains(&name.as_str()) {
                    let hint = MITSUBA_CONDUCTORS
                        .iter()
                        .find(|m| m.eq_ignore_ascii_case(&name))
                        .map(|m| format!(" (did you mean \"{m}\"? the names are case-sensitive)"))
                        .unwrap_or_default();
                    return Err(self.fail(
                        node,
                        format!(
                            "unknown conductor material \"{name}\"{hint}; Mitsuba's presets: none, {}",
                            MITSUBA_CONDUCTORS.join(", ")
                        ),
                    ));
                }
                Ok(ConductorIor::Named(name))
            }
            _ => Ok(ConductorIor::Explicit {
                eta: eta.unwrap_or(SpectrumValue::Uniform(0.0)),
                k: k.unwrap_or(SpectrumValue::Uniform(1.0)),
            }),
        }
    }

    /// A nested `<spectrum type=...>` or `<texture type=...>`.
    fn spectrum_plugin(&mut self, mut obj: Object<'a, 'i>) -> Result<SpectrumValue> {
        let value = match obj.kind.as_str() {
            "uniform" => SpectrumValue::Uniform(self.float(&mut obj, "value")?.unwrap_or(1.0)),
            "blackbody" => {
                let Some(temperature_k) = self.float_where(
                    &mut obj,
                    "temperature",
                    |v| v > 0.0,
                    "a positive temperature in K",
                )?
                else {
                    return Err(
                        self.fail(obj.node, format!("{} needs a temperature", obj.describe()))
                    );
                };
                SpectrumValue::Blackbody {
                    temperature_k,
                    scale: 1.0,
                }
            }
            "regular" => {
                let (Some(min), Some(max)) = (
                    self.float(&mut obj, "wavelength_min")?,
                    self.float(&mut obj, "wavelength_max")?,
                ) else {
                    return Err(self.fail(
                        obj.node,
                        format!("{} needs wavelength_min and wavelength_max", obj.describe()),
                    ));
                };
                let Some((text, node)) = self.string(&mut obj, "values")? else {
                    return Err(self.fail(obj.node, format!("{} needs values", obj.describe())));
                };
                let values = self.numbers(node, "value", &text)?;
                if values.len() < 2 || !(min > 0.0 && min < max) {
                    return Err(self.fail(
                        obj.node,
                        format!(
                            "{} needs 0 < wavelength_min < wavelength_max and at least 2 values",
                            obj.describe()
                        ),
                    ));
                }
                let step = (max - min) / (values.len() - 1) as f64;
                SpectrumValue::Spectrum(
                    values
                        .into_iter()
                        .enumerate()
                        .map(|(k, v)| (min + step * k as f64, v))
                        .collect(),
                )
            }
            "irregular" => {
                let (Some((lambdas, lambda_node)), Some((values, value_node))) = (
                    self.string(&mut obj, "wavelengths")?,
                    self.string(&mut obj, "values")?,
                ) else {
                    return Err(self.fail(
                        obj.node,
                        format!("{} needs wavelengths and values", obj.describe()),
                    ));
                };
                let lambdas = self.numbers(lambda_node, "value", &lambdas)?;
                let values = self.numbers(value_node, "value", &values)?;
                if lambdas.len() != values.len() || lambdas.is_empty() {
                    return Err(self.fail(
                        obj.node,
                        format!(
                            "{} has {} wavelengths and {} values; they must pair up",
                            obj.describe(),
                            lambdas.len(),
                            values.len()
                        ),
                    ));
                }
                for k in 0..lambdas.len() {
                    self.check_wavelength(
                        lambda_node,
                        k.checked_sub(1).map(|j| lambdas[j]),
                        lambdas[k],
                    )?;
                }
                SpectrumValue::Spectrum(lambdas.into_iter().zip(values).collect())
            }
            _ => {
                return Err(self.fail(
                    obj.node,
                    format!(
                        "{} is not supported: textures are not, and the spectrum plugins supported are uniform, regular, irregular, blackbody",
                        obj.describe()
                    ),
                ));
            }
        };
        self.finish(obj, &[])?;
        Ok(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The harness's Cornell box: Mitsuba 3's `cornell_box()` as XML.
    const CORNELL: &str = include_str!("../../python-check/scenes/cornell-box.xml");

    /// Composed transforms agree to 1e-12: a few roundings of O(1) products
    /// in f64.
    const TOL: f64 = 1e-12;

    fn parse_with(xml: &str, params: &[(&str, &str)]) -> Result<(Scene, Vec<Warning>)> {
        let params: Vec<(String, String)> = params
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        parse(xml, "test.xml", Path::new("/scenes"), &params)
    }

    /// `body` inside `<scene version="3.0.0">`, starting on line 2.
    fn wrap(body: &str) -> String {
        format!("<scene version=\"3.0.0\">\n{body}\n</scene>\n")
    }

    fn scene_of(body: &str) -> (Scene, Vec<Warning>) {
        match parse_with(&wrap(body), &[]) {
            Ok(parsed) => parsed,
            Err(e) => panic!("{e}"),
        }
    }

    fn error_of(body: &str) -> String {
        match parse_with(&wrap(body), &[]) {
            Ok(_) => panic!("expected an error for {body}"),
            Err(e) => e.to_string(),
        }
    }

    /// Asserts that `message` names `test.xml line {line}` and contains
    /// `text`.
    fn assert_error(message: &str, line: u64, text: &str) {
        let at = format!("invalid scene file: test.xml line {line}: ");
        assert!(
            message.starts_with(&at),
            "{message:?} should start with {at:?}"
        );
        assert!(
            message.contains(text),
            "{message:?} should contain {text:?}"
        );
    }

    fn close(a: &Transform, b: &Transform) -> bool {
        a.rows
            .iter()
            .flatten()
            .zip(b.rows.iter().flatten())
            .all(|(x, y)| (x - y).abs() < TOL)
    }

    fn close3(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < TOL)
    }

    fn rotate(axis: [f64; 3], angle_deg: f64) -> Transform {
        Transform::rotate(axis, angle_deg).unwrap()
    }

    fn to_world_of(ops: &str) -> Transform {
        let (scene, _) = scene_of(&format!(
            "<shape type=\"cube\"><transform name=\"to_world\">{ops}</transform></shape>"
        ));
        scene.shapes[0].to_world
    }

    fn bsdf_of(body: &str) -> Bsdf {
        let (scene, _) = scene_of(&format!("<shape type=\"sphere\">{body}</shape>"));
        scene.shapes[0].bsdf.clone()
    }

    fn radiance_of(body: &str) -> SpectrumValue {
        let (scene, _) = scene_of(&format!(
            "<shape type=\"sphere\"><emitter type=\"area\">{body}</emitter></shape>"
        ));
        scene.shapes[0].emitter.clone().unwrap().radiance
    }

    // -----------------------------------------------------------------
    // The Cornell box
    // -----------------------------------------------------------------

    /// The scene `mitsuba.cornell_box()` describes (Mitsuba 3,
    /// `src/python/python/util.py`), built by hand from the dictionary's
    /// values and Python's transform chains T·R·S.
    fn expected_cornell_box() -> Scene {
        let x = [1.0, 0.0, 0.0];
        let y = [0.0, 1.0, 0.0];
        let t = Transform::translate;
        let s = Transform::scale;
        let diffuse = |rgb| Bsdf::Diffuse {
            reflectance: SpectrumValue::Rgb(rgb),
        };
        let white = diffuse([0.885809, 0.698859, 0.666422]);
        let green = diffuse([0.105421, 0.37798, 0.076425]);
        let red = diffuse([0.570068, 0.0430135, 0.0443706]);
        let shape = |id: &str, kind: ShapeKind, to_world: Transform, bsdf: &Bsdf| Shape {
            kind,
            to_world,
            flip_normals: false,
            bsdf: bsdf.clone(),
            emitter: None,
            id: Some(id.to_string()),
        };
        let mut light = shape(
            "light",
            ShapeKind::Rectangle,
            t([0.0, 0.99, 0.01]) * rotate(x, 90.0) * s([0.23, 0.19, 0.19]),
            &white,
        );
        light.emitter = Some(AreaEmitter {
            radiance: SpectrumValue::Rgb([18.387, 13.9873, 6.75357]),
        });
        Scene {
            integrator: Integrator {
                max_depth: 8,
                rr_depth: 5,
                hide_emitters: false,
            },
            sensor: Sensor {
                kind: SensorKind::Perspective,
                fov_deg: 39.3077,
                fov_axis: FovAxis::Smaller,
                near_clip: 0.001,
                far_clip: 100.0,
                to_world: Transform::look_at([0.0, 0.0, 3.9], [0.0; 3], y).unwrap(),
                film: Film {
                    width: 256,
                    height: 256,
                    filter: Filter::Gaussian { stddev: 0.5 },
                    pixel_format: PixelFormat::Rgb,
                    component_format: ComponentFormat::Float32,
                },
                sample_count: 64,
                seed: 0,
            },
            shapes: vec![
                light,
                shape(
                    "floor",
                    ShapeKind::Rectangle,
                    t([0.0, -1.0, 0.0]) * rotate(x, -90.0),
                    &white,
                ),
                shape(
                    "ceiling",
                    ShapeKind::Rectangle,
                    t([0.0, 1.0, 0.0]) * rotate(x, 90.0),
                    &white,
                ),
                shape("back", ShapeKind::Rectangle, t([0.0, 0.0, -1.0]), &white),
                shape(
                    "green-wall",
                    ShapeKind::Rectangle,
                    t([1.0, 0.0, 0.0]) * rotate(y, -90.0),
                    &green,
                ),
                shape(
                    "red-wall",
                    ShapeKind::Rectangle,
                    t([-1.0, 0.0, 0.0]) * rotate(y, 90.0),
                    &red,
                ),
                shape(
                    "small-box",
                    ShapeKind::Cube,
                    t([0.335, -0.7, 0.38]) * rotate(y, -17.0) * s([0.3; 3]),
                    &white,
                ),
                shape(
                    "large-box",
                    ShapeKind::Cube,
                    t([-0.33, -0.4, -0.28]) * rotate(y, 18.25) * s([0.3, 0.61, 0.3]),
                    &white,
                ),
            ],
            emitters: vec![],
        }
    }

    #[test]
    fn cornell_box_parses_to_mitsubas_scene() {
        let (mut scene, warnings) = parse_with(CORNELL, &[]).unwrap();
        assert!(warnings.is_empty(), "{warnings:?}");
        let expected = expected_cornell_box();
        // Transforms to 1e-12 (the loader multiplies S, then R, then T);
        // everything else exactly.
        assert!(close(&scene.sensor.to_world, &expected.sensor.to_world));
        scene.sensor.to_world = expected.sensor.to_world;
        assert_eq!(scene.shapes.len(), expected.shapes.len());
        for (got, want) in scene.shapes.iter_mut().zip(&expected.shapes) {
            assert!(close(&got.to_world, &want.to_world), "{:?}", got.id);
            got.to_world = want.to_world;
        }
        assert_eq!(scene, expected);
    }

    #[test]
    fn cornell_light_hangs_below_the_ceiling_facing_down() {
        let (scene, _) = parse_with(CORNELL, &[]).unwrap();
        let light = &scene.shapes[0];
        assert!(light.emitter.is_some());
        // The rectangle's corners (±1, ±1, 0) land at x = ±0.23, y = 0.99,
        // z = 0.01 ± 0.19: a 0.46 × 0.38 patch 0.01 below the ceiling.
        for (u, v) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
            let p = light.to_world.transform_point([u, v, 0.0]);
            assert!(close3(p, [0.23 * u, 0.99, 0.01 + 0.19 * v]), "{p:?}");
        }
        let normal = light.to_world.transform_vector([0.0, 0.0, 1.0]);
        assert!(close3(normal, [0.0, -0.19, 0.0]), "{normal:?}");
        // The camera at z = 3.9 looks down −z with +y up.
        let camera = &scene.sensor.to_world;
        assert!(close3(camera.transform_point([0.0; 3]), [0.0, 0.0, 3.9]));
        assert!(close3(
            camera.transform_vector([0.0, 0.0, 1.0]),
            [0.0, 0.0, -1.0]
        ));
        assert!(close3(
            camera.transform_vector([0.0, 1.0, 0.0]),
            [0.0, 1.0, 0.0]
        ));
        assert_eq!(scene.sensor.fov_x_deg(), 39.3077);
    }

    #[test]
    fn cornell_box_parameters_override_its_defaults() {
        let (scene, warnings) = parse_with(
            CORNELL,
            &[("spp", "4"), ("resx", "320"), ("max_depth", "-1")],
        )
        .unwrap();
        assert!(warnings.is_empty(), "{warnings:?}");
        assert_eq!(scene.sensor.sample_count, 4);
        assert_eq!(
            (scene.sensor.film.width, scene.sensor.film.height),
            (320, 256)
        );
        assert_eq!(scene.integrator.max_depth, -1);
    }

    // -----------------------------------------------------------------
    // Transforms
    // -----------------------------------------------------------------

    #[test]
    fn lookat_equals_the_hand_built_camera_matrix() {
        let camera = |ops: &str| {
            let (scene, _) = scene_of(&format!(
                "<sensor type=\"perspective\"><transform name=\"to_world\">{ops}</transform></sensor>"
            ));
            scene.sensor.to_world
        };
        let lookat = camera(r#"<lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/>"#);
        let matrix = camera(r#"<matrix value="-1 0 0 0  0 1 0 0  0 0 -1 3.9  0 0 0 1"/>"#);
        assert_eq!(lookat, matrix);

        // An oblique view against Mitsuba's definition, written with
        // nalgebra: z = d, x = normalise(up × d), y = d × x, origin last.
        let general = camera(r#"<lookat origin="1, 2, 3" target="0, 0.5, -1" up="0, 0, 1"/>"#);
        let origin = nalgebra::Vector3::new(1.0, 2.0, 3.0);
        let d = (nalgebra::Vector3::new(0.0, 0.5, -1.0) - origin).normalize();
        let left = nalgebra::Vector3::z().cross(&d).normalize();
        let up = d.cross(&left);
        let mut m = nalgebra::Matrix4::identity();
        m.fixed_view_mut::<3, 1>(0, 0).copy_from(&left);
        m.fixed_view_mut::<3, 1>(0, 1).copy_from(&up);
        m.fixed_view_mut::<3, 1>(0, 2).copy_from(&d);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&origin);
        assert!(close(&general, &Transform::from_matrix(&m)));
    }

    #[test]
    fn each_transform_operation_applies_after_the_ones_before_it() {
        // Rotate about y, then translate: the origin ends at (1, 0, 0).
        let rt = to_world_of(r#"<rotate y="1" angle="90"/><translate x="1"/>"#);
        assert!(close3(rt.transform_point([0.0; 3]), [1.0, 0.0, 0.0]));
        // Translate, then rotate: (1, 0, 0) turns to (0, 0, −1).
        let tr = to_world_of(r#"<translate x="1"/><rotate y="1" angle="90"/>"#);
        assert!(close3(tr.transform_point([0.0; 3]), [0.0, 0.0, -1.0]));
        let expected = rotate([0.0, 1.0, 0.0], 90.0) * Transform::translate([1.0, 0.0, 0.0]);
        assert!(close(&tr, &expected));
    }

    #[test]
    fn transform_operations_take_every_mitsuba_syntax() {
        let uniform = to_world_of(r#"<scale value="2"/>"#);
        assert_eq!(uniform, Transform::scale([2.0; 3]));
        assert_eq!(
            to_world_of(r#"<scale x="2"/>"#),
            Transform::scale([2.0, 1.0, 1.0])
        );
        assert_eq!(
            to_world_of(r#"<translate value="1, 2, 3"/>"#),
            Transform::translate([1.0, 2.0, 3.0])
        );
        assert_eq!(
            to_world_of(r#"<translate y="-2"/>"#),
            Transform::translate([0.0, -2.0, 0.0])
        );
        let axis = to_world_of(r#"<rotate value="0, 0, 1" angle="30"/>"#);
        assert!(close(&axis, &rotate([0.0, 0.0, 1.0], 30.0)));
        let three = to_world_of(r#"<matrix value="2 0 0, 0 3 0, 0 0 4"/>"#);
        assert_eq!(three, Transform::scale([2.0, 3.0, 4.0]));
    }

    // -----------------------------------------------------------------
    // Parameters
    // -----------------------------------------------------------------

    const SAMPLER: &str = r#"<default name="spp" value="16"/>
<default name="sp" value="3"/>
<sensor type="perspective">
<sampler type="independent">
<integer name="sample_count" value="$spp"/>
<integer name="seed" value="$sp"/>
</sampler>
</sensor>"#;

    #[test]
    fn parameters_default_and_the_longest_name_wins() {
        let (scene, warnings) = scene_of(SAMPLER);
        assert!(warnings.is_empty());
        assert_eq!(scene.sensor.sample_count, 16);
        assert_eq!(scene.sensor.seed, 3);
    }

    #[test]
    fn passed_parameters_override_defaults() {
        let (scene, warnings) =
            parse_with(&wrap(SAMPLER), &[("spp", "64"), ("spp", "128")]).unwrap();
        assert!(warnings.is_empty());
        assert_eq!(scene.sensor.sample_count, 128);
        assert_eq!(scene.sensor.seed, 3);
    }

    #[test]
    fn parameters_substitute_into_any_attribute() {
        let xml = wrap(r#"<shape type="$shape"><bsdf type="$material"/></shape>"#);
        let (scene, _) = parse_with(&xml, &[("shape", "disk"), ("material", "diffuse")]).unwrap();
        assert_eq!(scene.shapes[0].kind, ShapeKind::Disk);
        assert_eq!(scene.shapes[0].bsdf, Bsdf::default());
    }

    #[test]
    fn undefined_parameter_is_an_error_with_its_line() {
        let e = error_of(
            "<sensor type=\"perspective\">\n<float name=\"fov\" value=\"$fov\"/>\n</sensor>",
        );
        assert_error(&e, 3, "undefined parameter $fov in \"$fov\"");
        let e = error_of("<shape type=\"sphere\">\n<float name=\"radius\" value=\"2$\"/></shape>");
        assert_error(&e, 3, "a lone '$'");
    }

    #[test]
    fn unused_parameter_gives_a_warning() {
        let (_, warnings) = parse_with(&wrap(""), &[("spp", "4")]).unwrap();
        assert_eq!(warnings.len(), 1);
        assert!(
            warnings[0].message.contains("\"spp\" was passed in"),
            "{}",
            warnings[0]
        );
        assert!(parse_with(&wrap(""), &[("", "4")]).is_err());
    }

    // -----------------------------------------------------------------
    // Errors
    // -----------------------------------------------------------------

    #[test]
    fn unknown_element_is_an_error_with_its_line() {
        let e = error_of("<shape type=\"cube\">\n<foo/>\n</shape>");
        assert_error(&e, 3, "unknown element <foo> inside <shape type=\"cube\">");
        let e = error_of("<camera type=\"perspective\"/>");
        assert_error(&e, 2, "unknown element <camera>");
    }

    #[test]
    fn unknown_plugin_type_names_the_supported_ones() {
        let e = error_of("<bsdf type=\"hair\" id=\"h\"/>");
        assert_error(
            &e,
            2,
            "<bsdf type=\"hair\"> is not supported; supported: diffuse, conductor, roughconductor, plastic, roughplastic, dielectric, twosided",
        );
        assert_error(
            &error_of("<integrator type=\"volpath\"/>"),
            2,
            "supported: path",
        );
        assert_error(
            &error_of("<shape type=\"ply\"/>"),
            2,
            "supported: rectangle, cube, sphere, disk, obj",
        );
        assert_error(
            &error_of("<emitter type=\"envmap\"/>"),
            2,
            "<emitter type=\"envmap\"> is not supported",
        );
        let e = error_of(
            "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n<rfilter type=\"tent\"/></film></sensor>",
        );
        assert_error(&e, 3, "supported: box, gaussian");
    }

    #[test]
    fn unknown_parameter_is_an_error_listing_the_accepted_ones() {
        let e = error_of(
            "<bsdf type=\"diffuse\" id=\"d\">\n\n<float name=\"roughness\" value=\"0.1\"/>\n</bsdf>",
        );
        assert_error(
            &e,
            4,
            "unknown parameter \"roughness\" (<float>) for <bsdf type=\"diffuse\">; accepted: reflectance",
        );
    }

    #[test]
    fn malformed_numbers_are_errors_with_their_line() {
        let e = error_of(
            "<sensor type=\"perspective\">\n<float name=\"fov\" value=\"4o\"/>\n</sensor>",
        );
        assert_error(
            &e,
            3,
            "malformed number \"4o\" in the \"value\" attribute of <float name=\"fov\">",
        );
        let e = error_of(
            "<integrator type=\"path\">\n<integer name=\"max_depth\" value=\"8.5\"/>\n</integrator>",
        );
        assert_error(&e, 3, "malformed integer \"8.5\"");
        let e =
            error_of("<shape type=\"sphere\">\n<float name=\"radius\" value=\"inf\"/>\n</shape>");
        assert_error(&e, 3, "malformed number \"inf\"");
        let e = error_of(
            "<shape type=\"cube\">\n<boolean name=\"flip_normals\" value=\"yes\"/>\n</shape>",
        );
        assert_error(&e, 3, "malformed boolean \"yes\"");
    }

    #[test]
    fn wrong_arity_is_an_error_with_its_line() {
        let e =
            error_of("<shape type=\"sphere\">\n<point name=\"center\" value=\"1, 2\"/>\n</shape>");
        assert_error(&e, 3, "needs 1 or 3 numbers, got 2");
        let e = error_of(
            "<shape type=\"sphere\"><bsdf type=\"diffuse\">\n<rgb name=\"reflectance\" value=\"0.1 0.2\"/></bsdf></shape>",
        );
        assert_error(&e, 3, "needs 1 or 3 numbers, got 2");
        let e = error_of(
            "<sensor type=\"perspective\"><transform name=\"to_world\">\n<lookat origin=\"0,0\" target=\"0,0,1\"/></transform></sensor>",
        );
        assert_error(
            &e,
            3,
            "the \"origin\" attribute of <lookat> needs 3 numbers, got 2",
        );
        let e = error_of(
            "<shape type=\"cube\"><transform name=\"to_world\">\n<matrix value=\"1 0 0 0\"/></transform></shape>",
        );
        assert_error(&e, 3, "<matrix> needs 16 or 9 numbers (row-major), got 4");
    }

    #[test]
    fn missing_attributes_are_errors_with_their_line() {
        let e = error_of("<sensor type=\"perspective\">\n<float name=\"fov\"/>\n</sensor>");
        assert_error(&e, 3, "<float name=\"fov\"> needs a \"value\" attribute");
        assert_error(
            &error_of("\n<shape/>"),
            3,
            "<shape> needs a \"type\" attribute",
        );
        let e = error_of("<shape type=\"cube\">\n<float value=\"1\"/></shape>");
        assert_error(&e, 3, "<float> needs a \"name\" attribute");
        let e = error_of(
            "<shape type=\"cube\"><transform name=\"to_world\">\n<rotate x=\"1\"/></transform></shape>",
        );
        assert_error(&e, 3, "<rotate> needs a \"angle\" attribute");
        assert_error(
            &error_of("<shape type=\"obj\"/>"),
            2,
            "<shape type=\"obj\"> needs a filename parameter",
        );
        let e =
            error_of("<shape type=\"sphere\">\n<point name=\"center\" x=\"1\" y=\"2\"/></shape>");
        assert_error(&e, 3, "needs a \"z\" attribute");
    }

    #[test]
    fn unexpected_attribute_is_an_error() {
        let e = error_of(
            "<shape type=\"cube\"><transform name=\"to_world\">\n<rotate axis=\"0 1 0\" angle=\"9\"/></transform></shape>",
        );
        assert_error(
            &e,
            3,
            "unexpected attribute \"axis\" in <rotate>; allowed: value, x, y, z, angle",
        );
    }

    #[test]
    fn dangling_reference_is_an_error_with_its_line() {
        let e = error_of(
            "<bsdf type=\"diffuse\" id=\"white\"/>\n<shape type=\"cube\">\n<ref id=\"whtie\"/>\n</shape>",
        );
        assert_error(
            &e,
            4,
            "<ref id=\"whtie\"> refers to no object; ids defined: white",
        );
    }

    #[test]
    fn duplicate_id_is_an_error_naming_both_lines() {
        let e = error_of("<bsdf type=\"diffuse\" id=\"w\"/>\n<shape type=\"cube\" id=\"w\"/>");
        assert_error(
            &e,
            3,
            "<shape type=\"cube\"> has duplicate id \"w\" (first defined at line 2)",
        );
    }

    #[test]
    fn reference_cycle_is_an_error() {
        let e = error_of(
            "<bsdf type=\"twosided\" id=\"a\"><ref id=\"b\"/></bsdf>\n<bsdf type=\"twosided\" id=\"b\">\n<ref id=\"a\"/></bsdf>",
        );
        assert!(e.contains("reference cycle: "), "{e}");
    }

    #[test]
    fn wrong_property_type_is_an_error() {
        let e = error_of(
            "<sensor type=\"perspective\">\n<string name=\"fov\" value=\"45\"/>\n</sensor>",
        );
        assert_error(
            &e,
            3,
            "parameter \"fov\" of <sensor type=\"perspective\"> must be a <float>, not a <string>",
        );
        let e = error_of(
            "<integrator type=\"path\">\n<float name=\"max_depth\" value=\"8\"/></integrator>",
        );
        assert_error(&e, 3, "must be an <integer>, not a <float>");
    }

    #[test]
    fn out_of_range_values_are_errors() {
        let e = error_of(
            "<integrator type=\"path\">\n<integer name=\"max_depth\" value=\"-2\"/></integrator>",
        );
        assert_error(
            &e,
            3,
            "parameter \"max_depth\" of <integrator type=\"path\"> is -2; expected a value in -1..=2147483647",
        );
        let e = error_of(
            "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n<integer name=\"width\" value=\"0\"/></film></sensor>",
        );
        assert_error(&e, 3, "expected a value in 1..=4294967295");
        let e =
            error_of("<sensor type=\"perspective\">\n<float name=\"fov\" value=\"180\"/></sensor>");
        assert_error(&e, 3, "expected a value in (0, 180)");
        let e = error_of(
            "<sensor type=\"perspective\">\n<float name=\"near_clip\" value=\"200\"/><float name=\"far_clip\" value=\"100\"/></sensor>",
        );
        assert_error(&e, 2, "near_clip 200 must be less than far_clip 100");
    }

    #[test]
    fn structural_mistakes_are_errors() {
        let e = error_of("<integrator type=\"path\"/>\n<integrator type=\"path\"/>");
        assert_error(
            &e,
            3,
            "a scene takes one <integrator>; the first is at line 2",
        );
        assert_error(
            &error_of("\n<film type=\"hdrfilm\"/>"),
            3,
            "<film> must be nested in a <sensor>",
        );
        assert_error(
            &error_of("<emitter type=\"area\"/>"),
            2,
            "an area emitter must be nested in a <shape>",
        );
        let e = error_of("<shape type=\"cube\">\n<emitter type=\"point\"/></shape>");
        assert_error(
            &e,
            3,
            "<emitter type=\"point\"> cannot be attached to a shape",
        );
        let e = error_of(
            "<shape type=\"cube\">\n<bsdf type=\"diffuse\"/>\n<bsdf type=\"diffuse\"/></shape>",
        );
        assert_error(
            &e,
            4,
            "<shape type=\"cube\"> takes one <bsdf>; the first is at line 3",
        );
        let e = error_of("<shape type=\"cube\">\nstray text</shape>");
        assert_error(&e, 2, "unexpected text inside <shape type=\"cube\">");
        assert_error(
            &error_of("<float name=\"x\" value=\"1\"/>"),
            2,
            "the scene takes no parameters",
        );
        let e = error_of(
            "<sensor type=\"perspective\"><transform name=\"to_world\"><scale value=\"2\"/></transform></sensor>",
        );
        assert_error(&e, 2, "Mitsuba rejects scale factors there");
        let e = error_of(
            "<shape type=\"cube\"><transform name=\"to_world\"><scale x=\"0\"/></transform></shape>",
        );
        assert_error(&e, 2, "the to_world of <shape type=\"cube\"> is singular");
        let e = error_of("<shape type=\"cube\">\n<translate x=\"1\"/></shape>");
        assert_error(&e, 3, "<translate> may appear only inside a <transform>");
        let e = error_of("<bsdf type=\"twosided\" id=\"t\">\n<bsdf type=\"dielectric\"/></bsdf>");
        assert_error(&e, 3, "twosided wraps a one-sided BSDF");
    }

    #[test]
    fn malformed_xml_and_versions_are_errors() {
        let e = parse_with(
            "<scene version=\"3.0.0\">\n<shape type=\"cube\">\n</scene>",
            &[],
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("invalid scene file: test.xml line 3: malformed XML:"),
            "{e}"
        );
        let e = parse_with("<scene>\n</scene>", &[])
            .unwrap_err()
            .to_string();
        assert_error(&e, 1, "<scene> needs a \"version\" attribute");
        let e = parse_with("<scene version=\"0.6.0\"/>", &[])
            .unwrap_err()
            .to_string();
        assert_error(&e, 1, "Mitsuba 0.6's camelCase names");
        let e = parse_with("<scene version=\"3.0\"/>", &[])
            .unwrap_err()
            .to_string();
        assert_error(&e, 1, "malformed version \"3.0\"");
        let e = parse_with("<shape type=\"cube\"/>", &[])
            .unwrap_err()
            .to_string();
        assert_error(&e, 1, "the root element is <shape>");
        assert!(parse_with("", &[]).is_err());
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        let depth = 20_000;
        let mut xml = String::from("<scene version=\"3.0.0\"><bsdf type=\"twosided\" id=\"t\">");
        xml.push_str(&"<bsdf type=\"twosided\">".repeat(depth));
        xml.push_str(&"</bsdf>".repeat(depth));
        xml.push_str("</bsdf></scene>");
        let e = parse_with(&xml, &[]).unwrap_err().to_string();
        assert!(e.contains("objects nest more than 32 deep"), "{e}");
    }

    #[test]
    fn references_fanning_out_are_cut_off() {
        // A shape refers to l0; each level refers twice to the next, so
        // following every reference would read 2^25 objects. The budget
        // (lowered here to keep the test fast) stops it.
        let mut body = String::from(
            "<shape type=\"cube\"><bsdf type=\"diffuse\"><ref name=\"reflectance\" id=\"l0\"/></bsdf></shape>\n",
        );
        for level in 0..25 {
            let next = level + 1;
            body.push_str(&format!(
                "<texture type=\"uniform\" id=\"l{level}\"><ref name=\"a\" id=\"l{next}\"/><ref name=\"b\" id=\"l{next}\"/></texture>\n"
            ));
        }
        body.push_str("<texture type=\"uniform\" id=\"l25\"/>");
        let e = parse_limited(&wrap(&body), "test.xml", Path::new("."), &[], 10_000).unwrap_err();
        assert!(
            e.to_string().contains("expands to more than 10000 objects"),
            "{e}"
        );
    }

    /// Every truncation of a valid file before its closing tag is an error,
    /// and no corruption of it panics.
    #[test]
    fn truncated_or_garbled_files_give_errors_not_panics() {
        let end = CORNELL.rfind("</scene>").unwrap() + "</scene>".len();
        // Every 7th byte, and every byte of the last 200 (kept fast in debug
        // builds: each parse reads the whole prefix).
        let cuts = (0..end).filter(|&k| k % 7 == 0 || k + 200 >= end);
        for cut in cuts.filter(|&k| CORNELL.is_char_boundary(k)) {
            assert!(
                parse_with(&CORNELL[..cut], &[]).is_err(),
                "truncated at byte {cut}"
            );
        }
        // Replace one byte with a character from a troublesome set, at
        // positions drawn by a fixed linear congruential generator.
        let nasty = [
            '<', '>', '"', '$', '/', '=', ' ', ',', ':', '-', 'e', '9', '&', 'x',
        ];
        let mut state: u64 = 0x2545_F491_4F6C_DD1D;
        let mut errors = 0;
        for _ in 0..1000 {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let at = (state >> 33) as usize % CORNELL.len();
            let with = nasty[(state >> 20) as usize % nasty.len()];
            if !CORNELL.is_char_boundary(at) || !CORNELL.is_char_boundary(at + 1) {
                continue;
            }
            let mut garbled = CORNELL.to_string();
            garbled.replace_range(at..at + 1, &with.to_string());
            if parse_with(&garbled, &[]).is_err() {
                errors += 1;
            }
        }
        // Most single-byte corruptions hit the markup or a number.
        assert!(errors > 100, "only {errors} corruptions were rejected");
    }

    // -----------------------------------------------------------------
    // Warnings
    // -----------------------------------------------------------------

    #[test]
    fn ignorable_parameters_give_warnings_with_their_line() {
        let (scene, warnings) = scene_of(
            "<sensor type=\"perspective\"><film type=\"hdrfilm\">\n<boolean name=\"sample_border\" value=\"true\"/>\n<rfilter type=\"box\">\n<float name=\"radius\" value=\"1\"/></rfilter></film></sensor>",
        );
        assert_eq!(scene.sensor.film.filter, Filter::Box);
        let lines: Vec<u64> = warnings.iter().map(|w| w.location.line).collect();
        assert_eq!(lines, [5, 3]);
        assert_eq!(
            warnings[1].to_string(),
            "test.xml line 3: parameter \"sample_border\" of <film type=\"hdrfilm\"> is ignored"
        );
    }

    #[test]
    fn other_samplers_keep_their_count_with_a_warning() {
        let (scene, warnings) = scene_of(
            "<sensor type=\"perspective\">\n<sampler type=\"stratified\"><integer name=\"sample_count\" value=\"9\"/><boolean name=\"jitter\" value=\"false\"/></sampler></sensor>",
        );
        assert_eq!(scene.sensor.sample_count, 9);
        assert_eq!(warnings.len(), 1);
        assert!(
            warnings[0]
                .message
                .contains("only sample_count and seed are used")
        );
        assert_eq!(warnings[0].location.line, 3);
        assert_error(
            &error_of("<sensor type=\"perspective\"><sampler type=\"sobol\"/></sensor>"),
            2,
            "supported: independent",
        );
    }

    #[test]
    fn a_non_unit_rotation_axis_is_normalised_with_a_warning() {
        let (scene, warnings) = scene_of(
            "<shape type=\"cube\"><transform name=\"to_world\">\n<rotate value=\"0, 0, 2\" angle=\"30\"/></transform></shape>",
        );
        assert!(close(
            &scene.shapes[0].to_world,
            &rotate([0.0, 0.0, 1.0], 30.0)
        ));
        assert_eq!(warnings.len(), 1);
        assert_eq!(warnings[0].location.line, 3);
        assert!(warnings[0].message.contains("is not a unit vector"));
    }

    #[test]
    fn an_unevenly_scaled_sphere_gives_a_warning() {
        let (_, warnings) = scene_of(
            "<shape type=\"sphere\"><transform name=\"to_world\"><scale x=\"2\"/></transform></shape>",
        );
        assert_eq!(warnings.len(), 1);
        assert!(
            warnings[0]
                .message
                .contains("should not shear or scale unevenly")
        );
        let (_, warnings) = scene_of(
            "<shape type=\"sphere\"><transform name=\"to_world\"><scale value=\"2\"/><rotate y=\"1\" angle=\"40\"/></transform></shape>",
        );
        assert!(warnings.is_empty());
    }

    #[test]
    fn a_second_sensor_is_ignored_with_a_warning() {
        let (scene, warnings) = scene_of(
            "<sensor type=\"perspective\"><float name=\"fov\" value=\"30\"/></sensor>\n<sensor type=\"perspective\"/>",
        );
        assert_eq!(scene.sensor.fov_deg, 30.0);
        assert_eq!(warnings.len(), 1);
        assert!(
            warnings[0]
                .message
                .contains("only the first <sensor> (line 2)")
        );
    }

    // -----------------------------------------------------------------
    // Defaults
    // -----------------------------------------------------------------

    #[test]
    fn an_empty_scene_gets_mitsubas_defaults() {
        let (scene, _) = scene_of("");
        assert_eq!(scene, Scene::default());
        assert_eq!(scene.integrator.max_depth, -1);
        assert_eq!(scene.integrator.rr_depth, 5);
        assert_eq!(scene.sensor.sample_count, 4);
        assert_eq!(
            (scene.sensor.film.width, scene.sensor.film.height),
            (768, 576)
        );
        let (scene, _) = scene_of("<sensor type=\"perspective\"/><integrator type=\"path\"/>");
        assert_eq!(scene, Scene::default());
    }

    #[test]
    fn thin_lens_focuses_at_the_far_clip_by_default() {
        let (scene, _) = scene_of(
            "<sensor type=\"thinlens\"><float name=\"aperture_radius\" value=\"0.1\"/><float name=\"far_clip\" value=\"50\"/><string name=\"focal_length\" value=\"35mm\"/></sensor>",
        );
        assert_eq!(
            scene.sensor.kind,
            SensorKind::ThinLens {
                aperture_radius: 0.1,
                focus_distance: 50.0
            }
        );
        assert_eq!(scene.sensor.fov_axis, FovAxis::Diagonal);
        assert_eq!(scene.sensor.fov_deg, fov_deg_from_focal_length_mm(35.0));
        assert_error(
            &error_of("<sensor type=\"thinlens\"/>"),
            2,
            "needs an aperture_radius",
        );
        let (scene, warnings) = scene_of(
            "<sensor type=\"thinlens\"><float name=\"aperture_radius\" value=\"0\"/></sensor>",
        );
        let SensorKind::ThinLens {
            aperture_radius, ..
        } = scene.sensor.kind
        else {
            panic!("{:?}", scene.sensor.kind);
        };
        assert_eq!(aperture_radius, 2f64.powi(-24));
        assert_eq!(warnings.len(), 1);
    }

    #[test]
    fn emitters_take_mitsubas_defaults() {
        let (scene, _) = scene_of(
            r#"<emitter type="point"><point name="position" value="1, 2, 3"/></emitter>
<emitter type="point"><transform name="to_world"><translate x="4"/></transform><rgb name="intensity" value="2"/></emitter>
<emitter type="spot"/>
<emitter type="constant"><spectrum name="radiance" value="0.25"/></emitter>"#,
        );
        let one = SpectrumValue::Uniform(1.0);
        assert_eq!(
            scene.emitters,
            [
                Emitter::Point {
                    position: [1.0, 2.0, 3.0],
                    intensity: one.clone()
                },
                Emitter::Point {
                    position: [4.0, 0.0, 0.0],
                    intensity: SpectrumValue::Rgb([2.0; 3])
                },
                Emitter::Spot {
                    to_world: Transform::IDENTITY,
                    intensity: one.clone(),
                    cutoff_angle_deg: 20.0,
                    beam_width_deg: 15.0
                },
                Emitter::Constant {
                    radiance: SpectrumValue::Spectrum(vec![(360.0, 0.25), (830.0, 0.25)])
                },
            ]
        );
        let (scene, _) = scene_of("<shape type=\"disk\"><emitter type=\"area\"/></shape>");
        assert_eq!(scene.shapes[0].emitter, Some(AreaEmitter { radiance: one }));
    }

    #[test]
    fn shapes_read_their_geometry() {
        let (scene, _) = scene_of(
            r#"<shape type="sphere"><point name="center" x="1" y="2" z="3"/><float name="radius" value="0.5"/><boolean name="flip_normals" value="true"/></shape>
<shape type="obj"><string name="filename" value="meshes/bunny.obj"/><boolean name="face_normals" value="true"/></shape>"#,
        );
        assert_eq!(
            scene.shapes[0].kind,
            ShapeKind::Sphere {
                center: [1.0, 2.0, 3.0],
                radius: 0.5
            }
        );
        assert!(scene.shapes[0].flip_normals);
        assert_eq!(
            scene.shapes[1].kind,
            ShapeKind::Obj {
                path: PathBuf::from("/scenes/meshes/bunny.obj"),
                face_normals: true
            }
        );
        assert_eq!(scene.shapes[1].bsdf, Bsdf::default());
    }

    // -----------------------------------------------------------------
    // Spectra, IORs, BSDFs
    // -----------------------------------------------------------------

    #[test]
    fn spectra_in_every_syntax() {
        use SpectrumValue::*;
        assert_eq!(
            radiance_of(r#"<spectrum name="radiance" value="0.5"/>"#),
            Spectrum(vec![(360.0, 0.5), (830.0, 0.5)]),
            "a single-valued <spectrum> is Mitsuba's uniform spectrum, equal energy"
        );
        assert_eq!(
            radiance_of(r#"<float name="radiance" value="3"/>"#),
            Uniform(3.0)
        );
        assert_eq!(
            radiance_of(r#"<integer name="radiance" value="3"/>"#),
            Uniform(3.0)
        );
        assert_eq!(
            radiance_of(r#"<rgb name="radiance" value="0.2"/>"#),
            Rgb([0.2; 3])
        );
        assert_eq!(
            radiance_of(r#"<spectrum name="radiance" value="400:0.1, 500:0.2 600:0.3"/>"#),
            Spectrum(vec![(400.0, 0.1), (500.0, 0.2), (600.0, 0.3)])
        );
        assert_eq!(
            radiance_of(r#"<spectrum name="radiance" filename="data/led.spd"/>"#),
            File(PathBuf::from("/scenes/data/led.spd"))
        );
        assert_eq!(
            radiance_of(r#"<blackbody name="radiance" temperature="5000K" scale="2"/>"#),
            Blackbody {
                temperature_k: 5000.0,
                scale: 2.0
            }
        );
        assert_eq!(
            radiance_of(
                r#"<spectrum name="radiance" type="blackbody"><float name="temperature" value="3000"/></spectrum>"#
            ),
            Blackbody {
                temperature_k: 3000.0,
                scale: 1.0
            }
        );
        assert_eq!(
            radiance_of(
                r#"<spectrum name="radiance" type="regular"><float name="wavelength_min" value="400"/><float name="wavelength_max" value="600"/><string name="values" value="1, 2, 3"/></spectrum>"#
            ),
            Spectrum(vec![(400.0, 1.0), (500.0, 2.0), (600.0, 3.0)])
        );
        assert_eq!(
            radiance_of(
                r#"<spectrum name="radiance" type="irregular"><string name="wavelengths" value="450, 550"/><string name="values" value="1, 2"/></spectrum>"#
            ),
            Spectrum(vec![(450.0, 1.0), (550.0, 2.0)])
        );
        assert_eq!(
            radiance_of(
                r#"<texture name="radiance" type="uniform"><float name="value" value="7"/></texture>"#
            ),
            Uniform(7.0)
        );
    }

    #[test]
    fn malformed_spectra_are_errors() {
        let e = error_of(
            "<shape type=\"disk\"><emitter type=\"area\">\n<spectrum name=\"radiance\" value=\"500:1, 400:2\"/></emitter></shape>",
        );
        assert_error(&e, 3, "wavelength 400 nm after 500 nm");
        let e = error_of(
            "<shape type=\"disk\"><emitter type=\"area\">\n<spectrum name=\"radiance\" value=\"500:1, 600\"/></emitter></shape>",
        );
        assert_error(
            &e,
            3,
            "\"600\" in <spectrum name=\"radiance\"> is not a wavelength:value pair",
        );
        let e = error_of(
            "<shape type=\"disk\"><emitter type=\"area\">\n<spectrum name=\"radiance\" value=\"1\" filename=\"a.spd\"/></emitter></shape>",
        );
        assert_error(&e, 3, "needs exactly one of \"value\" and \"filename\"");
        let e = error_of(
            "<shape type=\"disk\"><bsdf type=\"diffuse\">\n<texture name=\"reflectance\" type=\"bitmap\"/></bsdf></shape>",
        );
        assert_error(
            &e,
            3,
            "<texture type=\"bitmap\"> is not supported: textures are not",
        );
        let e = error_of(
            "<shape type=\"disk\"><emitter type=\"area\">\n<blackbody name=\"radiance\" temperature=\"-5\"/></emitter></shape>",
        );
        assert_error(&e, 3, "must be positive");
    }

    #[test]
    fn named_iors_resolve_to_mitsubas_values() {
        let dielectric =
            |body: &str| match bsdf_of(&format!("<bsdf type=\"dielectric\">{body}</bsdf>")) {
                Bsdf::Dielectric {
                    int_ior, ext_ior, ..
                } => (int_ior, ext_ior),
                other => panic!("{other:?}"),
            };
        assert_eq!(
            dielectric(""),
            (Ior::Constant(1.5046), Ior::Constant(1.000277))
        );
        assert_eq!(
            dielectric(
                r#"<string name="int_ior" value="water"/><float name="ext_ior" value="1"/>"#
            ),
            (Ior::Constant(1.333), Ior::Constant(1.0))
        );
        assert_eq!(
            dielectric(r#"<string name="int_ior" value="Diamond"/>"#).0,
            Ior::Constant(2.419)
        );
        assert_eq!(
            dielectric(r#"<spectrum name="int_ior" value="400:1.53, 700:1.51"/>"#).0,
            Ior::Dispersive(SpectrumValue::Spectrum(vec![(400.0, 1.53), (700.0, 1.51)]))
        );
        match bsdf_of("<bsdf type=\"plastic\"/>") {
            Bsdf::Plastic {
                int_ior, ext_ior, ..
            } => {
                assert_eq!(
                    (int_ior, ext_ior),
                    (Ior::Constant(1.49), Ior::Constant(1.000277))
                );
            }
            other => panic!("{other:?}"),
        }
        let e = error_of(
            "<shape type=\"disk\"><bsdf type=\"dielectric\">\n<string name=\"int_ior\" value=\"glass\"/></bsdf></shape>",
        );
        assert_error(
            &e,
            3,
            "is \"glass\"; expected a number or one of Mitsuba's names: vacuum, helium,",
        );
        let e = error_of(
            "<shape type=\"disk\"><bsdf type=\"dielectric\">\n<float name=\"int_ior\" value=\"-1.5\"/></bsdf></shape>",
        );
        assert_error(&e, 3, "expected a positive index");
    }

    #[test]
    fn conductors_take_a_preset_or_eta_and_k() {
        let conductor =
            |body: &str| match bsdf_of(&format!("<bsdf type=\"conductor\">{body}</bsdf>")) {
                Bsdf::Conductor { ior, .. } => ior,
                other => panic!("{other:?}"),
            };
        assert_eq!(conductor(""), ConductorIor::default());
        assert_eq!(
            conductor(r#"<string name="material" value="none"/>"#),
            ConductorIor::default()
        );
        assert_eq!(
            conductor(r#"<string name="material" value="Au"/>"#),
            ConductorIor::Named("Au".into())
        );
        assert_eq!(
            conductor(r#"<spectrum name="eta" value="0.2"/><rgb name="k" value="3, 2, 1"/>"#),
            ConductorIor::Explicit {
                eta: SpectrumValue::Spectrum(vec![(360.0, 0.2), (830.0, 0.2)]),
                k: SpectrumValue::Rgb([3.0, 2.0, 1.0])
            }
        );
        let e = error_of(
            "<bsdf type=\"conductor\" id=\"c\">\n<string name=\"material\" value=\"au\"/></bsdf>",
        );
        assert_error(
            &e,
            3,
            "unknown conductor material \"au\" (did you mean \"Au\"?",
        );
        let e = error_of(
            "<bsdf type=\"conductor\" id=\"c\">\n<string name=\"material\" value=\"Cu\"/><float name=\"eta\" value=\"1\"/></bsdf>",
        );
        assert_error(&e, 3, "give either material or eta and k, not both");
    }

    #[test]
    fn rough_models_take_mitsubas_defaults() {
        assert_eq!(
            bsdf_of("<bsdf type=\"roughconductor\"/>"),
            Bsdf::RoughConductor {
                distribution: MicrofacetDistribution::Beckmann,
                alpha: Roughness::Isotropic(0.1),
                ior: ConductorIor::default(),
                specular_reflectance: SpectrumValue::Uniform(1.0),
                sample_visible: true,
            }
        );
        match bsdf_of(
            r#"<bsdf type="roughconductor"><string name="distribution" value="GGX"/><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/></bsdf>"#,
        ) {
            Bsdf::RoughConductor {
                distribution,
                alpha,
                ..
            } => {
                assert_eq!(distribution, MicrofacetDistribution::Ggx);
                assert_eq!(
                    alpha,
                    Roughness::Anisotropic {
                        alpha_u: 0.05,
                        alpha_v: 0.3
                    }
                );
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(
            bsdf_of("<bsdf type=\"roughplastic\"/>"),
            Bsdf::RoughPlastic {
                distribution: MicrofacetDistribution::Beckmann,
                alpha: 0.1,
                diffuse_reflectance: SpectrumValue::Uniform(0.5),
                specular_reflectance: SpectrumValue::Uniform(1.0),
                int_ior: Ior::Constant(1.49),
                ext_ior: Ior::Constant(1.000277),
                nonlinear: false,
                sample_visible: true,
            }
        );
        let e = error_of(
            "<bsdf type=\"roughconductor\" id=\"r\">\n<float name=\"alpha_u\" value=\"0.1\"/></bsdf>",
        );
        assert_error(&e, 2, "alpha_u and alpha_v go together");
    }

    #[test]
    fn twosided_wraps_a_referenced_bsdf() {
        let (scene, _) = scene_of(
            r#"<bsdf type="conductor" id="gold"><string name="material" value="Au"/></bsdf>
<bsdf type="twosided" id="both"><ref id="gold"/></bsdf>
<shape type="rectangle"><ref name="bsdf" id="both"/></shape>"#,
        );
        let gold = Bsdf::Conductor {
            ior: ConductorIor::Named("Au".into()),
            specular_reflectance: SpectrumValue::Uniform(1.0),
        };
        assert_eq!(scene.shapes[0].bsdf, Bsdf::TwoSided(Box::new(gold)));
    }

    // -----------------------------------------------------------------
    // Files
    // -----------------------------------------------------------------

    /// Prints a sample of messages (`cargo test -- --nocapture messages`).
    #[test]
    fn messages_read_well() {
        for body in [
            "<bsdf type=\"hair\" id=\"h\"/>",
            "<shape type=\"cube\">\n<ref id=\"whtie\"/></shape>",
            "<shape type=\"sphere\">\n<float name=\"raduis\" value=\"1\"/></shape>",
            "<shape type=\"cube\">\n</scene>",
        ] {
            let message = match parse_with(&wrap(body), &[]) {
                Ok(_) => panic!("{body}"),
                Err(e) => e.to_string(),
            };
            println!("{message}");
            assert!(message.starts_with("invalid scene file: test.xml line "));
        }
    }

    #[test]
    fn load_resolves_files_next_to_the_scene() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("scene.xml");
        std::fs::write(
            &path,
            wrap(r#"<shape type="obj"><string name="filename" value="meshes/box.obj"/></shape>"#),
        )
        .unwrap();
        let scene = load(&path).unwrap();
        assert_eq!(
            scene.shapes[0].kind,
            ShapeKind::Obj {
                path: dir.path().join("meshes/box.obj"),
                face_normals: false
            }
        );
        let missing = load(&dir.path().join("missing.xml")).unwrap_err();
        assert!(
            matches!(missing, Error::Io { action: "read", .. }),
            "{missing}"
        );
    }

    #[cfg(all(feature = "serde", feature = "cli"))]
    #[test]
    fn cornell_box_round_trips_through_json() {
        let (scene, _) = parse_with(CORNELL, &[]).unwrap();
        let json = serde_json::to_string(&scene).unwrap();
        let back: Scene = serde_json::from_str(&json).unwrap();
        assert_eq!(back, scene);
    }
}
