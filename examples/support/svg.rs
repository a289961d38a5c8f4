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

/// `s` with the characters SVG text must escape escaped.
pub fn esc(s: &str) -> String {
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
        // The reference lines go under the series, their labels (on a
        // white ground) over them.
        let mut marker_labels = Vec::new();
        for m in &self.markers {
            if m.vertical {
                if let Some(x) = px(m.value) {
                    let _ = writeln!(
                        s,
                        r##"<line x1="{x:.1}" y1="{top}" x2="{x:.1}" y2="{}" stroke="{}" stroke-dasharray="5 4"/>"##,
                        top + ph,
                        m.colour
                    );
                    // A label that would run past the plot's right edge goes
                    // on the line's left.
                    let width = 6.5 * m.label.chars().count() as f64 + 4.0;
                    let (lx, anchor) = if x + 3.0 + width > left + pw {
                        (x - 3.0, "end")
                    } else {
                        (x + 3.0, "start")
                    };
                    let bx = if anchor == "end" {
                        lx - width + 2.0
                    } else {
                        lx - 2.0
                    };
                    marker_labels.push(format!(
                        r##"<rect x="{bx:.1}" y="{}" width="{width:.1}" height="13" fill="#ffffff" fill-opacity="0.85"/><text x="{lx:.1}" y="{}" fill="{}" font-size="10" text-anchor="{anchor}">{}</text>"##,
                        top + 2.0,
                        top + 12.0,
                        m.colour,
                        esc(&m.label)
                    ));
                }
            } else if let Some(y) = py(m.value) {
                let _ = writeln!(
                    s,
                    r##"<line x1="{left}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="{}" stroke-dasharray="5 4"/>"##,
                    left + pw,
                    m.colour
                );
                let width = 6.5 * m.label.chars().count() as f64 + 4.0;
                marker_labels.push(format!(
                    r##"<rect x="{}" y="{:.1}" width="{width:.1}" height="13" fill="#ffffff" fill-opacity="0.85"/><text x="{}" y="{:.1}" fill="{}" font-size="10">{}</text>"##,
                    left + 2.0,
                    y - 15.0,
                    left + 4.0,
                    y - 4.0,
                    m.colour,
                    esc(&m.label)
                ));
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
        for l in &marker_labels {
            let _ = writeln!(s, "{l}");
        }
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

/// A box on the page, in pixels: left, top, right, bottom.
#[derive(Debug, Clone, Copy)]
pub struct Rect {
    /// Left edge.
    pub x0: f64,
    /// Top edge.
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge.
    pub y1: f64,
}

impl Rect {
    fn overlap(&self, o: &Rect) -> f64 {
        let w = self.x1.min(o.x1) - self.x0.max(o.x0);
        let h = self.y1.min(o.y1) - self.y0.max(o.y0);
        if w > 0.0 && h > 0.0 { w * h } else { 0.0 }
    }

    fn inside(&self, o: &Rect) -> bool {
        self.x0 >= o.x0 && self.x1 <= o.x1 && self.y0 >= o.y0 && self.y1 <= o.y1
    }
}

/// A label placed by [`Labels::solve`]: where its text is anchored.
#[derive(Debug, Clone, Copy)]
pub struct Placed {
    /// The text's x (its anchor point).
    pub x: f64,
    /// The text's baseline.
    pub y: f64,
    /// `start`, `middle` or `end`.
    pub anchor: &'static str,
}

/// Point labels that keep clear of each other and of the points. Each
/// label has twelve places around its point (beside it on the right or the
/// left, level, one line above or below, or two; centred above or below),
/// and [`Labels::solve`] picks the arrangement with the least overlap
/// (other labels, every point, the plot's edge). Text width is estimated at 0.6 em per character (DejaVu
/// Sans and Helvetica average about 0.53), so the estimate errs wide.
#[derive(Debug, Clone)]
pub struct Labels {
    bounds: Rect,
    points: Vec<Rect>,
    labels: Vec<(f64, f64, f64, f64, f64)>, // x, y, r, width, height
}

impl Labels {
    /// Labels kept inside `bounds`.
    pub fn new(bounds: Rect) -> Self {
        Labels {
            bounds,
            points: Vec::new(),
            labels: Vec::new(),
        }
    }

    /// Keeps labels off `rect` (a point, a legend).
    pub fn avoid(&mut self, rect: Rect) {
        self.points.push(rect);
    }

    /// A label of `text` at `font_size` for the point (x, y) of radius `r`
    /// (which labels then keep off too); its place comes from
    /// [`Labels::solve`], in the order of these calls.
    pub fn add(&mut self, x: f64, y: f64, r: f64, text: &str, font_size: f64) {
        self.avoid(Rect {
            x0: x - r,
            y0: y - r,
            x1: x + r,
            y1: y + r,
        });
        let w = 0.6 * font_size * text.chars().count() as f64;
        self.labels.push((x, y, r, w, font_size));
    }

    /// Label `i`'s places: each a box, its anchor, and what it costs for
    /// being further from the point (level beside it is free; one line off,
    /// or centred, a little; two lines off, as much as a small overlap,
    /// since it is less clear which point it names).
    fn candidates(&self, i: usize) -> Vec<(Rect, &'static str, f64)> {
        let (x, y, r, w, h) = self.labels[i];
        let gap = r + 2.0;
        let rows = [
            (y - h / 2.0, 0.0),
            (y - gap - h, 4.0),
            (y + gap, 4.0),
            (y - gap - 2.0 * h - 2.0, 40.0),
            (y + gap + h + 2.0, 40.0),
        ];
        let mut out = Vec::new();
        for (k, &(top, away)) in rows.iter().enumerate() {
            out.push((x + gap, top, "start", away));
            out.push((x - gap - w, top, "end", away + 1.0));
            if k == 2 {
                out.push((x - w / 2.0, y - gap - h, "middle", 8.0));
                out.push((x - w / 2.0, y + gap, "middle", 8.0));
            }
        }
        out.into_iter()
            .map(|(bx, by, anchor, away)| {
                (
                    Rect {
                        x0: bx,
                        y0: by,
                        x1: bx + w,
                        y1: by + h,
                    },
                    anchor,
                    away,
                )
            })
            .collect()
    }

    /// What placing a label at `rect` costs: its overlap with the points,
    /// with `others` and, doubled, with what lies outside the plot.
    fn cost(&self, rect: &Rect, others: &[Rect]) -> f64 {
        // Two pixels of clearance all round.
        let padded = Rect {
            x0: rect.x0 - 2.0,
            y0: rect.y0 - 2.0,
            x1: rect.x1 + 2.0,
            y1: rect.y1 + 2.0,
        };
        let mut cost: f64 = self.points.iter().map(|p| padded.overlap(p)).sum::<f64>()
            + others.iter().map(|o| padded.overlap(o)).sum::<f64>();
        if !rect.inside(&self.bounds) {
            cost += 2.0 * (rect.x1 - rect.x0) * (rect.y1 - rect.y0);
        }
        cost
    }

    /// Every label's place, in the order they were added: the least total
    /// cost found by moving one label at a time to its cheapest place until
    /// no move helps, from the first places of all and from 200 random
    /// starts (a fixed LCG, so the same inputs give the same chart).
    pub fn solve(&self) -> Vec<Placed> {
        let n = self.labels.len();
        let candidates: Vec<_> = (0..n).map(|i| self.candidates(i)).collect();
        let total = |chosen: &[usize]| -> f64 {
            let rects: Vec<Rect> = (0..n).map(|j| candidates[j][chosen[j]].0).collect();
            (0..n)
                .map(|i| {
                    let (rect, _, away) = candidates[i][chosen[i]];
                    // Each pair's overlap counts once.
                    self.cost(&rect, &rects[i + 1..]) + away
                })
                .sum()
        };
        let descend = |chosen: &mut Vec<usize>| {
            for _round in 0..50 {
                let mut moved = false;
                for i in 0..n {
                    let rest: Vec<Rect> = (0..n)
                        .filter(|&j| j != i)
                        .map(|j| candidates[j][chosen[j]].0)
                        .collect();
                    let mut best = (f64::INFINITY, chosen[i]);
                    for (c, (rect, _, away)) in candidates[i].iter().enumerate() {
                        let cost = self.cost(rect, &rest) + away;
                        if cost < best.0 - 1e-9 {
                            best = (cost, c);
                        }
                    }
                    if best.1 != chosen[i] {
                        chosen[i] = best.1;
                        moved = true;
                    }
                }
                if !moved {
                    break;
                }
            }
        };
        let mut best = vec![0usize; n];
        descend(&mut best);
        let mut best_cost = total(&best);
        let mut state = 0x853c_49e6_748f_ea9bu64;
        for _ in 0..200 {
            let mut chosen: Vec<usize> = (0..n)
                .map(|i| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (state >> 33) as usize % candidates[i].len()
                })
                .collect();
            descend(&mut chosen);
            let cost = total(&chosen);
            if cost < best_cost - 1e-9 {
                best = chosen;
                best_cost = cost;
            }
        }
        best.iter()
            .enumerate()
            .map(|(i, &c)| {
                let (rect, anchor, _) = candidates[i][c];
                let x = match anchor {
                    "start" => rect.x0,
                    "end" => rect.x1,
                    _ => (rect.x0 + rect.x1) / 2.0,
                };
                // The baseline sits about a fifth of the em above the box's
                // bottom.
                Placed {
                    x,
                    y: rect.y1 - 0.2 * (rect.y1 - rect.y0),
                    anchor,
                }
            })
            .collect()
    }
}

/// The name an integrator of [`tristimulus::brdf::Integrator::NAMES`] goes
/// by in a chart's legend.
pub fn integrator_label(name: &str) -> &str {
    match name {
        "gauss-legendre" => "Gauss–Legendre",
        "stratified" => "stratified",
        "halton" => "Halton",
        "cosine" => "cosine-weighted",
        "brdf-sampling" => "BRDF sampling",
        other => other,
    }
}
