//! A small scatter plot written as SVG by hand: axes with round ticks (the
//! x axis linear or logarithmic), one coloured group of labelled points per
//! series, and a legend. Enough for the speed-versus-accuracy plot of the
//! trade report; no plotting crate needed for a few dozen points.

use std::fmt::Write as _;

/// A group of points drawn in one colour, named in the legend.
pub struct Series {
    pub name: String,
    /// An SVG colour, e.g. `#1f77b4`.
    pub colour: &'static str,
    /// (label, x, y); points with a non-finite coordinate are left out.
    pub points: Vec<(String, f64, f64)>,
}

pub struct Plot<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    /// A logarithmic x axis (for times that span several factors).
    pub log_x: bool,
    pub series: Vec<Series>,
}

const WIDTH: f64 = 760.0;
const HEIGHT: f64 = 480.0;
const LEFT: f64 = 78.0;
const RIGHT: f64 = 24.0;
const TOP: f64 = 44.0;
const BOTTOM: f64 = 62.0;
/// Room under the plot for the legend, one line per series.
const LEGEND_LINE: f64 = 18.0;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// 1, 2 or 5 times a power of ten, close to `raw`.
fn nice_step(raw: f64) -> f64 {
    let p = 10f64.powf(raw.log10().floor());
    let f = raw / p;
    let m = if f < 1.5 {
        1.0
    } else if f < 3.5 {
        2.0
    } else if f < 7.5 {
        5.0
    } else {
        10.0
    };
    m * p
}

/// Round ticks covering [lo, hi] on a linear axis, and the range they span.
fn linear_ticks(lo: f64, hi: f64) -> (Vec<f64>, f64, f64) {
    let (lo, hi) = if hi - lo < 1e-12 {
        (lo - 0.5, hi + 0.5)
    } else {
        (lo, hi)
    };
    let step = nice_step((hi - lo) / 5.0);
    let start = (lo / step).floor() * step;
    let end = (hi / step).ceil() * step;
    let mut ticks = Vec::new();
    let mut t = start;
    while t <= end + step * 1e-9 {
        ticks.push(if t.abs() < step * 1e-9 { 0.0 } else { t });
        t += step;
    }
    (ticks, start, end)
}

/// Ticks at 1, 2 and 5 times powers of ten covering [lo, hi] (lo > 0).
fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, f64, f64) {
    let mut ticks = Vec::new();
    let mut decade = 10f64.powf(lo.log10().floor());
    let (mut first, mut last) = (f64::NAN, f64::NAN);
    while decade <= hi * 10.0 {
        for m in [1.0, 2.0, 5.0] {
            let t = m * decade;
            if t <= lo {
                first = t;
            }
            if t >= hi && last.is_nan() {
                last = t;
            }
        }
        decade *= 10.0;
    }
    let (first, last) = (
        if first.is_nan() { lo } else { first },
        if last.is_nan() { hi } else { last },
    );
    let mut decade = 10f64.powf(first.log10().floor());
    while decade <= last {
        for m in [1.0, 2.0, 5.0] {
            let t = m * decade;
            if t >= first * (1.0 - 1e-9) && t <= last * (1.0 + 1e-9) {
                ticks.push(t);
            }
        }
        decade *= 10.0;
    }
    (ticks, first, last)
}

/// A tick value without needless digits.
fn tick_text(v: f64) -> String {
    let s = if v.abs() >= 100.0 || v == v.round() {
        format!("{v:.0}")
    } else if v.abs() >= 1.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.3}")
    };
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

impl Plot<'_> {
    /// The SVG document.
    pub fn svg(&self) -> String {
        let points: Vec<(f64, f64)> = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|(_, x, y)| (*x, *y)))
            .filter(|(x, y)| x.is_finite() && y.is_finite() && (!self.log_x || *x > 0.0))
            .collect();
        let fold = |f: fn(&(f64, f64)) -> f64| {
            points
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
        };
        let (x_lo, x_hi) = if points.is_empty() { (0.0, 1.0) } else { fold(|p| p.0) };
        let (y_lo, y_hi) = if points.is_empty() { (0.0, 1.0) } else { fold(|p| p.1) };
        let (x_ticks, x0, x1) = if self.log_x {
            log_ticks(x_lo, x_hi)
        } else {
            linear_ticks(x_lo.min(0.0), x_hi)
        };
        // errors start at 0: the distance from a perfect picture reads true
        let (y_ticks, y0, y1) = linear_ticks(y_lo.min(0.0), y_hi);
        let legend_height = LEGEND_LINE * self.series.len() as f64;
        let height = HEIGHT + legend_height;
        let plot_w = WIDTH - LEFT - RIGHT;
        let plot_h = HEIGHT - TOP - BOTTOM;
        let px = |x: f64| {
            let f = if self.log_x {
                (x.log10() - x0.log10()) / (x1.log10() - x0.log10())
            } else {
                (x - x0) / (x1 - x0)
            };
            LEFT + f * plot_w
        };
        let py = |y: f64| TOP + plot_h - (y - y0) / (y1 - y0) * plot_h;

        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" viewBox="0 0 {WIDTH} {height}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif" font-size="12">"#
        );
        let _ = writeln!(s, r#"<rect width="{WIDTH}" height="{height}" fill="white"/>"#);
        let _ = writeln!(
            s,
            r#"<text x="{}" y="24" text-anchor="middle" font-size="15" font-weight="bold">{}</text>"#,
            WIDTH / 2.0,
            escape(self.title)
        );
        // grid, ticks and their values
        for &t in &x_ticks {
            let x = px(t);
            let _ = writeln!(
                s,
                r##"<line x1="{x:.1}" y1="{TOP}" x2="{x:.1}" y2="{:.1}" stroke="#e4e4e4"/>"##,
                TOP + plot_h
            );
            let _ = writeln!(
                s,
                r#"<text x="{x:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
                TOP + plot_h + 18.0,
                tick_text(t)
            );
        }
        for &t in &y_ticks {
            let y = py(t);
            let _ = writeln!(
                s,
                r##"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#e4e4e4"/>"##,
                LEFT + plot_w
            );
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
                LEFT - 8.0,
                y + 4.0,
                tick_text(t)
            );
        }
        let _ = writeln!(
            s,
            r##"<rect x="{LEFT}" y="{TOP}" width="{plot_w}" height="{plot_h}" fill="none" stroke="#444"/>"##
        );
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            LEFT + plot_w / 2.0,
            TOP + plot_h + 42.0,
            escape(self.x_label)
        );
        let _ = writeln!(
            s,
            r#"<text transform="translate(20 {:.1}) rotate(-90)" text-anchor="middle">{}</text>"#,
            TOP + plot_h / 2.0,
            escape(self.y_label)
        );

        // the points first, then each label where it hides no point and no
        // label placed before it: right of its point, left, above, below, or
        // further away with a thin line to the point
        let drawn: Vec<(&str, &str, f64, f64)> = self
            .series
            .iter()
            .flat_map(|series| {
                series
                    .points
                    .iter()
                    .filter(|(_, x, y)| x.is_finite() && y.is_finite() && (!self.log_x || *x > 0.0))
                    .map(move |(label, x, y)| (series.colour, label.as_str(), px(*x), py(*y)))
            })
            .collect();
        // boxes as (left, top, right, bottom)
        let mut taken: Vec<(f64, f64, f64, f64)> = drawn
            .iter()
            .map(|&(_, _, cx, cy)| (cx - 6.0, cy - 6.0, cx + 6.0, cy + 6.0))
            .collect();
        for &(colour, _, cx, cy) in &drawn {
            let _ = writeln!(
                s,
                r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="5" fill="{colour}" stroke="#222" stroke-width="0.6"/>"##
            );
        }
        for &(_, label, cx, cy) in &drawn {
            let w = 6.8 * label.chars().count() as f64;
            let h = 12.0;
            // (left, baseline) of the text
            let mut candidates = vec![
                (cx + 8.0, cy + 4.0),
                (cx - 8.0 - w, cy + 4.0),
                (cx - w / 2.0, cy - 9.0),
                (cx - w / 2.0, cy + 18.0),
                (cx + 7.0, cy - 7.0),
                (cx + 7.0, cy + 15.0),
                (cx - 7.0 - w, cy - 7.0),
                (cx - 7.0 - w, cy + 15.0),
            ];
            for step in 1..8 {
                let d = 14.0 * step as f64;
                candidates.extend([
                    (cx + 10.0, cy + 4.0 + d),
                    (cx + 10.0, cy + 4.0 - d),
                    (cx - 10.0 - w, cy + 4.0 + d),
                    (cx - 10.0 - w, cy + 4.0 - d),
                ]);
            }
            let fits = |&(lx, ly): &(f64, f64)| {
                let b = (lx, ly - h + 2.0, lx + w, ly + 2.0);
                b.0 >= LEFT + 2.0
                    && b.2 <= LEFT + plot_w - 2.0
                    && b.1 >= TOP + 2.0
                    && b.3 <= TOP + plot_h - 2.0
                    && !taken.iter().any(|t| b.0 < t.2 && t.0 < b.2 && b.1 < t.3 && t.1 < b.3)
            };
            let (lx, ly) = candidates.iter().copied().find(fits).unwrap_or(candidates[0]);
            taken.push((lx, ly - h + 2.0, lx + w, ly + 2.0));
            if (ly - 4.0 - cy).abs() > 14.0 {
                let ex = if lx > cx { lx - 1.0 } else { lx + w + 1.0 };
                let _ = writeln!(
                    s,
                    r##"<line x1="{cx:.1}" y1="{cy:.1}" x2="{ex:.1}" y2="{:.1}" stroke="#888" stroke-width="0.6"/>"##,
                    ly - 4.0
                );
            }
            let _ = writeln!(
                s,
                r##"<text x="{lx:.1}" y="{ly:.1}" fill="#222">{}</text>"##,
                escape(label)
            );
        }
        // the legend, under the axis label
        for (i, series) in self.series.iter().enumerate() {
            let y = HEIGHT - 6.0 + i as f64 * LEGEND_LINE;
            let _ = writeln!(
                s,
                r##"<circle cx="{:.1}" cy="{:.1}" r="5" fill="{}" stroke="#222" stroke-width="0.6"/>"##,
                LEFT + 6.0,
                y - 4.0,
                series.colour
            );
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{y:.1}">{}</text>"#,
                LEFT + 18.0,
                escape(&series.name)
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_data() {
        let (t, lo, hi) = linear_ticks(0.0, 7.3);
        assert_eq!(t, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
        assert_eq!((lo, hi), (0.0, 8.0));
        let (t, lo, hi) = linear_ticks(0.0, 9.0);
        assert_eq!(t, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        assert_eq!((lo, hi), (0.0, 10.0));
        let (t, _, _) = linear_ticks(0.0, 0.42);
        assert_eq!(t.len(), 6, "{t:?}"); // 0, 0.1, ... 0.5
        assert!((t[5] - 0.5).abs() < 1e-12);
        let (t, lo, hi) = log_ticks(3.0, 140.0);
        assert_eq!(t, vec![2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0]);
        assert_eq!((lo, hi), (2.0, 200.0));
        assert_eq!(tick_text(0.5), "0.5");
        assert_eq!(tick_text(20.0), "20");
        assert_eq!(tick_text(0.125), "0.125");
    }

    #[test]
    fn the_svg_has_every_point_and_label() {
        let plot = Plot {
            title: "a & b",
            x_label: "ms",
            y_label: "error",
            log_x: true,
            series: vec![
                Series {
                    name: "softgl".into(),
                    colour: "#1f77b4",
                    points: vec![("fast".into(), 5.0, 1.0), ("exact".into(), 9.0, 0.2)],
                },
                Series {
                    name: "Mesa".into(),
                    colour: "#999999",
                    points: vec![("llvmpipe".into(), 4.0, 0.9), ("bad".into(), f64::NAN, 1.0)],
                },
            ],
        };
        let svg = plot.svg();
        assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
        assert!(svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<circle").count(), 3 + 2, "3 points and 2 legend marks");
        for text in [">fast<", ">exact<", ">llvmpipe<", ">a &amp; b<", ">softgl<", ">Mesa<"] {
            assert!(svg.contains(text), "{text} in {svg}");
        }
        assert!(!svg.contains(">bad<"));
    }
}
