//! A line chart in SVG for the chart programs under examples/ (included
//! with `#[path]`): series of (x, y) points on linear or log axes, dashed
//! reference lines and a legend. Points with a non-finite or (on a log axis)
//! non-positive coordinate are left out, breaking the line there.

#![allow(dead_code)]

use std::fmt::Write as _;

/// One axis: its label, range, and whether it is logarithmic.
#[derive(Debug, Clone)]
pub struct Axis {
    /// The label under (or beside) the axis.
    pub label: String,
    /// The lower bound (data units).
    pub lo: f64,
    /// The upper bound (data units).
    pub hi: f64,
    /// Log10 scale.
    pub log: bool,
}

/// One series: a name for the legend, a colour and its points.
#[derive(Debug, Clone)]
pub struct Series {
    /// The legend's text.
    pub name: String,
    /// An SVG colour.
    pub colour: String,
    /// The points, in x order.
    pub points: Vec<(f64, f64)>,
    /// Dashed (for a second family of the same colours).
    pub dashed: bool,
}

/// A dashed reference line across the plot, with a label.
#[derive(Debug, Clone)]
pub struct Marker {
    /// Vertical (at x = value) or horizontal (at y = value).
    pub vertical: bool,
    /// Where, in data units.
    pub value: f64,
    /// The label beside it.
    pub label: String,
    /// An SVG colour.
    pub colour: String,
}

/// A chart.
#[derive(Debug, Clone)]
pub struct Chart {
    /// The title.
    pub title: String,
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// The series.
    pub series: Vec<Series>,
    /// The reference lines.
    pub markers: Vec<Marker>,
}

/// Ten well-separated colours.
pub const PALETTE: [&str; 10] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
    "#7f7f7f", "#bcbd22",
];

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Axis {
    fn t(&self, v: f64) -> Option<f64> {
        if !v.is_finite() || (self.log && v <= 0.0) {
            return None;
        }
        let (a, b, v) = if self.log {
            (self.lo.log10(), self.hi.log10(), v.log10())
        } else {
            (self.lo, self.hi, v)
        };
        Some((v - a) / (b - a))
    }

    fn ticks(&self) -> Vec<(f64, String)> {
        if self.log {
            let (a, b) = (
                self.lo.log10().ceil() as i32,
                self.hi.log10().floor() as i32,
            );
            let step = ((b - a) / 10 + 1).max(1);
            (a..=b)
                .step_by(step as usize)
                .map(|e| (10f64.powi(e), format!("1e{e}")))
                .collect()
        } else {
            let span = self.hi - self.lo;
            let raw = span / 8.0;
            let mag = 10f64.powf(raw.log10().floor());
            let step = [1.0, 2.0, 2.5, 5.0, 10.0]
                .iter()
                .map(|m| m * mag)
                .find(|s| span / s <= 10.0)
                .unwrap_or(10.0 * mag);
            let mut v = (self.lo / step).ceil() * step;
            let mut out = Vec::new();
            while v <= self.hi + step * 1e-9 {
                let label = if step >= 1.0 {
                    format!("{}", (v * 1e6).round() / 1e6)
                } else {
                    format!("{:.*}", (-step.log10().floor()) as usize, v)
                };
                out.push((v, label));
                v += step;
            }
            out
        }
    }
}

impl Chart {
    /// The chart as an SVG document, 1000 × 560 px.
    pub fn svg(&self) -> String {
        let (w, h) = (1000.0, 560.0);
        let (left, top, pw, ph) = (90.0, 56.0, 600.0, 420.0);
        let px = |v: f64| self.x.t(v).map(|t| left + t * pw);
        let py = |v: f64| self.y.t(v).map(|t| top + (1.0 - t) * ph);
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="Helvetica, Arial, sans-serif" font-size="12">"#
        );
        let _ = writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##);
        let _ = writeln!(
            s,
            r##"<text x="{}" y="28" font-size="15" text-anchor="middle" fill="#222">{}</text>"##,
            w / 2.0,
            esc(&self.title)
        );
        let _ = writeln!(
            s,
            r##"<clipPath id="plot"><rect x="{left}" y="{top}" width="{pw}" height="{ph}"/></clipPath>"##
        );
        let _ = writeln!(
            s,
            r##"<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="#fafafa" stroke="#999"/>"##
        );
        for (v, label) in self.x.ticks() {
            if let Some(x) = px(v) {
                let _ = writeln!(
                    s,
                    r##"<line x1="{x:.1}" y1="{top}" x2="{x:.1}" y2="{}" stroke="#e4e4e4"/><text x="{x:.1}" y="{}" text-anchor="middle" fill="#444">{}</text>"##,
                    top + ph,
                    top + ph + 16.0,
                    esc(&label)
                );
            }
        }
        for (v, label) in self.y.ticks() {
            if let Some(y) = py(v) {
                let _ = writeln!(
                    s,
                    r##"<line x1="{left}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#e4e4e4"/><text x="{}" y="{:.1}" text-anchor="end" fill="#444">{}</text>"##,
                    left + pw,
                    left - 6.0,
                    y + 4.0,
                    esc(&label)
                );
            }
        }
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" fill="#222">{}</text>"##,
            left + pw / 2.0,
            top + ph + 36.0,
            esc(&self.x.label)
        );
        let _ = writeln!(
            s,
            r##"<text transform="translate({},{}) rotate(-90)" text-anchor="middle" fill="#222">{}</text>"##,
            left - 62.0,
            top + ph / 2.0,
            esc(&self.y.label)
        );
        for m in &self.markers {
            let line = if m.vertical {
                px(m.value).map(|x| {
                    format!(
                        r##"<line x1="{x:.1}" y1="{top}" x2="{x:.1}" y2="{}" stroke="{}" stroke-dasharray="5 4"/><text x="{:.1}" y="{}" fill="{}" font-size="10">{}</text>"##,
                        top + ph,
                        m.colour,
                        x + 3.0,
                        top + 12.0,
                        m.colour,
                        esc(&m.label)
                    )
                })
            } else {
                py(m.value).map(|y| {
                    format!(
                        r##"<line x1="{left}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="{}" stroke-dasharray="5 4"/><text x="{}" y="{:.1}" fill="{}" font-size="10">{}</text>"##,
                        left + pw,
                        m.colour,
                        left + 4.0,
                        y - 4.0,
                        m.colour,
                        esc(&m.label)
                    )
                })
            };
            if let Some(l) = line {
                let _ = writeln!(s, "{l}");
            }
        }
        let _ = writeln!(s, r##"<g clip-path="url(#plot)">"##);
        for se in &self.series {
            let mut path = String::new();
            let mut pen_down = false;
            for &(xv, yv) in &se.points {
                match (px(xv), py(yv)) {
                    (Some(x), Some(y)) => {
                        let y = y.clamp(top - 50.0, top + ph + 50.0);
                        let _ = write!(path, "{}{x:.1},{y:.1} ", if pen_down { "L" } else { "M" });
                        pen_down = true;
                    }
                    _ => pen_down = false,
                }
            }
            let dash = if se.dashed {
                r#" stroke-dasharray="6 3""#
            } else {
                ""
            };
            let _ = writeln!(
                s,
                r##"<path d="{}" fill="none" stroke="{}" stroke-width="1.6"{dash}/>"##,
                path.trim_end(),
                se.colour
            );
        }
        let _ = writeln!(s, "</g>");
        for (i, se) in self.series.iter().enumerate() {
            let ly = top + 8.0 + i as f64 * 18.0;
            let lx = left + pw + 16.0;
            let dash = if se.dashed {
                r#" stroke-dasharray="6 3""#
            } else {
                ""
            };
            let _ = writeln!(
                s,
                r##"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{}" stroke-width="2"{dash}/><text x="{}" y="{}" fill="#222">{}</text>"##,
                lx + 22.0,
                se.colour,
                lx + 28.0,
                ly + 4.0,
                esc(&se.name)
            );
        }
        s.push_str("</svg>\n");
        s
    }
}
