//! index.html: one self-contained page (thumbnails embedded as data: URLs,
//! the style and the script inline, no network) with a table of the
//! submissions that sorts by any column, each submission's frames beside the
//! reference's and the heat maps of their differences, and its logs one
//! click away. Full-size images are linked relative to the page.
//!
//! `index.html#sort=bad` (or `#sort=-max`, descending) opens it sorted.

use std::fmt::Write as _;
use std::path::Path;

use image::ImageEncoder;
use softgl_harness::compare::{self, RgbaImage};

use super::results::{Entry, ReferenceFiles, STATUSES, Settings, count_statuses};

/// Thumbnails are at most this wide and high.
const THUMB: u32 = 120;
/// Frames shown per row (the rest are in results.json).
const SHOWN_FRAMES: usize = 4;
/// The end of each log shown on the page.
const LOG_BYTES: usize = 16 * 1024;

const STYLE: &str = "
body { font-family: sans-serif; margin: 1.5em; }
table { border-collapse: collapse; }
th, td { border: 1px solid #ccc; padding: 4px 6px; vertical-align: top; text-align: left; }
th[data-key] { cursor: pointer; background: #eee; }
th[data-key]:hover { background: #ddd; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.status { font-weight: bold; }
.match { color: #17692b; } .differs { color: #a05a00; }
.compile-error, .crash, .timeout, .no-frame { color: #b00020; }
.frames { display: flex; gap: 10px; flex-wrap: wrap; }
.frame { display: flex; gap: 2px; }
.thumb { display: inline-block; background-size: contain; background-repeat: no-repeat; }
img { image-rendering: pixelated; display: block; }
pre { max-width: 60em; max-height: 30em; overflow: auto; background: #f6f6f6; padding: 4px; }
.message { max-width: 28em; }
";

const SCRIPT: &str = "
(function () {
  var table = document.getElementById('results');
  var body = table.tBodies[0];
  function key(row, name) {
    var v = row.getAttribute('data-' + name);
    var n = parseFloat(v);
    return (v !== '' && !isNaN(n)) ? n : v;
  }
  function sortBy(name, descending) {
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = key(a, name), y = key(b, name);
      if (typeof x !== typeof y) { x = String(x); y = String(y); }
      var c = x < y ? -1 : x > y ? 1 : 0;
      if (c === 0) { c = key(a, 'submission') < key(b, 'submission') ? -1 : 1; }
      return descending ? -c : c;
    });
    rows.forEach(function (r) { body.appendChild(r); });
    table.setAttribute('data-sorted', (descending ? '-' : '') + name);
  }
  Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th) {
    var name = th.getAttribute('data-key');
    if (!name) { return; }
    th.addEventListener('click', function () {
      var now = table.getAttribute('data-sorted');
      sortBy(name, now === name);
    });
  });
  var m = /sort=(-?)([a-z_]+)/.exec(window.location.hash);
  if (m) { sortBy(m[2], m[1] === '-'); }
  document.body.setAttribute('data-ready', 'yes');
})();
";

/// The whole page.
pub fn page(out: &Path, settings: &Settings, reference: &ReferenceFiles, entries: &[Entry]) -> String {
    let reference_frames = &reference.frames;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>softgl grade: {}</title>\n<style>{STYLE}",
        esc(&settings.reference)
    );
    // each reference thumbnail once, shown in every row through its class
    for (k, path) in reference_frames.iter().take(SHOWN_FRAMES).enumerate() {
        if let Some((url, w, hgt)) = thumbnail(&out.join(path)) {
            let _ = writeln!(
                h,
                ".ref{k} {{ background-image: url({url}); width: {w}px; height: {hgt}px; }}"
            );
        }
    }
    h.push_str("</style>\n</head>\n<body>\n");
    let _ = writeln!(h, "<h1>Grading against {}</h1>", esc(&settings.reference));
    let mut facts = vec![format!("tolerance {}", esc(&settings.tolerance))];
    facts.push(format!("frames {}", esc(&settings.frames)));
    if let Some(e) = &settings.events {
        facts.push(format!("events <code>{}</code>", esc(e)));
    }
    if let Some(s) = &settings.size {
        facts.push(format!("size {}", esc(s)));
    }
    let _ = writeln!(
        h,
        "<p>{} submissions: {}. {}.</p>",
        entries.len(),
        esc(&count_statuses(entries)),
        facts.join(", ")
    );
    let _ = writeln!(
        h,
        "<p>Statuses: {}. <i>bad</i>: share of pixels off by more than 2/255 (worst frame); <i>max</i>: largest difference. Each frame: reference, submission, heat map (grey 1–2/255, blue 3–16, red to yellow more). Click a column heading to sort.</p>",
        STATUSES.iter().map(|s| s.name()).collect::<Vec<_>>().join(", ")
    );
    if let Some(sheet) = &reference.sheet {
        h.push_str("<p>The reference's frames: ");
        image_link(&mut h, out, sheet, "contact sheet of the reference");
        h.push_str("</p>\n");
    }
    if let Some(animation) = &reference.animation {
        h.push_str("<p>The reference, animated: ");
        animation_link(&mut h, out, animation, "animation of the reference");
        h.push_str("</p>\n");
    }
    h.push_str(
        "<table id=\"results\">\n<thead><tr><th data-key=\"submission\">submission</th><th data-key=\"status\">status</th>\
         <th data-key=\"bad\">bad</th><th data-key=\"max\">max</th><th data-key=\"message\">why</th>\
         <th>frames</th><th>logs</th></tr></thead>\n<tbody>\n",
    );
    for e in entries {
        row(&mut h, out, reference_frames, e);
    }
    let _ = write!(h, "</tbody>\n</table>\n<script>{SCRIPT}</script>\n</body>\n</html>\n");
    h
}

fn row(h: &mut String, out: &Path, reference_frames: &[String], e: &Entry) {
    let bad = e.bad.map(|b| format!("{b:.6}")).unwrap_or_default();
    let max = e.max.map(|m| m.to_string()).unwrap_or_default();
    let status = e.status.name();
    let _ = write!(
        h,
        "<tr class=\"submission\" data-submission=\"{}\" data-status=\"{status}\" data-bad=\"{bad}\" data-max=\"{max}\" data-message=\"{}\">",
        esc(&e.submission),
        esc(&e.message)
    );
    let _ = write!(
        h,
        "<td>{}</td><td class=\"status {status}\">{status}</td>",
        esc(&e.submission)
    );
    let shown_bad = e.bad.map(|b| format!("{:.3}%", 100.0 * b)).unwrap_or_default();
    let _ = write!(
        h,
        "<td class=\"num\">{shown_bad}</td><td class=\"num\">{max}</td><td class=\"message\">{}</td>",
        esc(&e.message)
    );
    h.push_str("<td><div class=\"frames\">");
    for (k, frame) in e.frames.iter().take(SHOWN_FRAMES).enumerate() {
        h.push_str("<div class=\"frame\">");
        if let Some(r) = reference_frames.get(k) {
            let _ = write!(
                h,
                "<a href=\"{}\" title=\"reference frame {}\"><span class=\"thumb ref{k}\"></span></a>",
                esc(r),
                k + 1
            );
        }
        image_link(h, out, frame, &format!("submission frame {}", k + 1));
        if let Some(heat) = e.heat_maps.get(k) {
            image_link(h, out, heat, &format!("heat map of frame {}", k + 1));
        }
        h.push_str("</div>");
    }
    if e.frames.len() > SHOWN_FRAMES {
        let _ = write!(h, "<span>and {} more</span>", e.frames.len() - SHOWN_FRAMES);
    }
    if let Some(sheet) = &e.sheet {
        image_link(h, out, sheet, "contact sheet of every frame");
    }
    if let Some(animation) = &e.animation {
        animation_link(h, out, animation, "animation of every frame");
    }
    h.push_str("</div></td><td>");
    log(h, out, "compile", &e.compile_log);
    if let Some(run) = &e.run_log {
        log(h, out, "run", run);
    }
    h.push_str("</td></tr>\n");
}

fn image_link(h: &mut String, out: &Path, path: &str, title: &str) {
    let img = match thumbnail(&out.join(path)) {
        Some((url, w, hgt)) => format!("<img src=\"{url}\" width=\"{w}\" height=\"{hgt}\" alt=\"{title}\">"),
        None => format!("({title} unreadable)"),
    };
    let _ = write!(h, "<a href=\"{}\" title=\"{title}\">{img}</a>", esc(path));
}

/// An animated GIF or APNG, shown by the browser itself from its file
/// beside the page (inlining every frame would make the page huge), at
/// the size of a thumbnail.
fn animation_link(h: &mut String, out: &Path, path: &str, title: &str) {
    // by content: the decoder does not know `.apng`
    let dimensions = image::ImageReader::open(out.join(path))
        .and_then(image::ImageReader::with_guessed_format)
        .ok()
        .and_then(|r| r.into_dimensions().ok());
    let (w, hgt) = dimensions
        .map(|(w, hgt)| {
            let scale = (f64::from(THUMB) / f64::from(w.max(hgt))).min(1.0);
            let side = |v: u32| ((f64::from(v) * scale).round() as u32).max(1);
            (side(w), side(hgt))
        })
        .unwrap_or((THUMB, THUMB));
    let _ = write!(
        h,
        "<a class=\"animation\" href=\"{0}\" title=\"{title}\"><img src=\"{0}\" width=\"{w}\" height=\"{hgt}\" alt=\"{title}\"></a>",
        esc(path)
    );
}

/// A log in a collapsed block: its end, and a link to the whole file.
fn log(h: &mut String, out: &Path, what: &str, path: &str) {
    let bytes = std::fs::read(out.join(path)).unwrap_or_default();
    let start = bytes.len().saturating_sub(LOG_BYTES);
    let text = String::from_utf8_lossy(&bytes[start..]);
    let cut = if start > 0 { "…\n" } else { "" };
    let _ = write!(
        h,
        "<details><summary>{what} log</summary><pre>{cut}{}</pre><a href=\"{}\">{what}.log</a></details>",
        esc(&text),
        esc(path)
    );
}

/// A small PNG of the image as a data: URL, with its size.
fn thumbnail(path: &Path) -> Option<(String, u32, u32)> {
    let img: RgbaImage = compare::read_image(path).ok()?;
    let scale = (f64::from(THUMB) / f64::from(img.width().max(img.height()))).min(1.0);
    let w = ((f64::from(img.width()) * scale).round() as u32).max(1);
    let hgt = ((f64::from(img.height()) * scale).round() as u32).max(1);
    let small = image::imageops::thumbnail(&img, w, hgt);
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(small.as_raw(), w, hgt, image::ExtendedColorType::Rgba8)
        .ok()?;
    Some((format!("data:image/png;base64,{}", base64(&png)), w, hgt))
}

/// Standard base64 with padding.
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for i in 0..4 {
            if i <= chunk.len() {
                s.push(ALPHABET[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

/// Text made safe for HTML content and attribute values.
fn esc(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&#39;"),
            c => s.push(c),
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_of_known_strings() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
    }

    #[test]
    fn html_is_escaped() {
        assert_eq!(
            esc("<a href=\"x\">'&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;"
        );
    }
}
