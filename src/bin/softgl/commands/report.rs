//! `softgl report`: a Markdown table of how far softgl is from Mesa's two
//! software drivers over the C corpus (`c_tests/render/`, OSMesa programs
//! that write their image to argv[1]) and the examples (`examples_c/`, GLUT
//! programs rendered as `softgl demo` renders them), plus side-by-side
//! pictures (softgl | Mesa | heat map) of a few programs.
//!
//! Every picture is made as `softgl diff` makes it: one build against softgl,
//! run on softgl and with Mesa's OSMesa and GLU preloaded.

use softgl_harness::jobs::parallel_map;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use softgl_harness::compare::{self, Metrics, Options, RgbaImage};

use crate::args::{Arg, Args};
use crate::commands::demo;
use crate::commands::diff::{self, Setup};
use crate::commands::run::RunFlags;
use crate::error::{Failure, Result, exit};
use crate::locate::{CRATE_ROOT, Install};
use crate::runner::{self, Gl, MesaDriver, Program};
use crate::tempdir::TempDir;

pub const HELP: &str = "\
usage: softgl report [--out FILE] [options]

Renders every program of c_tests/render/ (OSMesa programs: each writes its
image to the path given as argv[1]; RGBA compared) and every render of every
program in examples_c/ (the `softgl-demo` lines, as softgl demo renders them;
RGB compared) on softgl, Mesa llvmpipe and Mesa softpipe, as softgl diff does,
and writes a Markdown table: per program its feature, and against each driver
the share of pixels off by more than 2/255, the largest channel difference and
the PSNR; also how far llvmpipe and softpipe are from each other. For a few
programs it writes side-by-side pictures (softgl | Mesa llvmpipe | heat map)
that the Markdown shows.

options:
  --out FILE            the Markdown file (default report.md)
  --images DIR          where the side-by-side pictures go (default: images/
                        beside FILE); the Markdown links them relatively
  --side-by-side NAMES  comma-separated renders to picture (default
                        sphere,projections,twoside,shade_smooth,line_widths);
                        `none` for none
  --only NAMES          comma-separated renders to include: c_tests program
                        names, example renders such as sphere or
                        sphere-coarse, or a whole corpus: c_tests, examples_c
  --c-tests DIR         the OSMesa programs (default c_tests/render of the
                        source tree)
  --examples DIR        the GLUT programs (default examples_c of the source tree)
  --jobs N              renders at a time (default 2)
  --timeout SECS        time limit of each run (default 60)
  -v, --verbose         a line per render on stderr
  -h, --help            this help

exit status: 0 every render was compared, 1 some failed (their rows say why),
2 bad usage, 4 something is missing (Mesa's libosmesa6 or libglu1-mesa).
";

const DEFAULT_PICTURES: &str = "sphere,projections,twoside,shade_smooth,line_widths";

/// The two corpora.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Corpus {
    /// c_tests/render: OSMesa programs, image path as argv[1], RGBA.
    CTests,
    /// examples_c: GLUT programs, RGB.
    Examples,
}

/// One picture to make: a program and how to render it.
#[derive(Clone, Debug)]
struct Item {
    corpus: Corpus,
    /// `prim_quads`, `sphere`, `sphere-coarse`.
    name: String,
    source: PathBuf,
    feature: String,
    setup: Setup,
}

/// A rendered item: the metrics, or why there are none.
struct Row {
    item: Item,
    outcome: std::result::Result<Rendered, String>,
}

struct Rendered {
    vs_llvmpipe: Metrics,
    vs_softpipe: Metrics,
    mesa_drivers: Metrics,
    /// softgl and llvmpipe images, kept only for the pictured items.
    images: Option<(RgbaImage, RgbaImage)>,
}

struct ReportOptions {
    out: PathBuf,
    images: Option<PathBuf>,
    pictures: Vec<String>,
    only: Option<Vec<String>>,
    c_tests: PathBuf,
    examples: PathBuf,
    jobs: usize,
    timeout: Option<std::time::Duration>,
    verbose: bool,
}

fn names(list: &str) -> Vec<String> {
    list.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty() && *s != "none")
        .map(str::to_string)
        .collect()
}

pub fn main(mut args: Args) -> Result<i32> {
    let root = Path::new(CRATE_ROOT);
    let mut o = ReportOptions {
        out: PathBuf::from("report.md"),
        images: None,
        pictures: names(DEFAULT_PICTURES),
        only: None,
        c_tests: root.join("c_tests").join("render"),
        examples: root.join("examples_c"),
        jobs: 2,
        timeout: None,
        verbose: false,
    };
    while let Some(arg) = args.next_arg()? {
        let Arg::Option(name) = arg else {
            return Err(Failure::usage(
                "softgl report takes only options (see softgl report --help)",
            ));
        };
        match name.as_str() {
            "-h" | "--help" => {
                print!("{HELP}");
                return Ok(0);
            }
            "--out" | "-o" => o.out = PathBuf::from(args.value(&name)?),
            "--images" => o.images = Some(PathBuf::from(args.value(&name)?)),
            "--side-by-side" => o.pictures = names(&args.value(&name)?),
            "--only" => o.only = Some(names(&args.value(&name)?)),
            "--c-tests" => o.c_tests = PathBuf::from(args.value(&name)?),
            "--examples" => o.examples = PathBuf::from(args.value(&name)?),
            "--jobs" => {
                let v = args.value(&name)?;
                o.jobs = v
                    .parse()
                    .ok()
                    .filter(|n| *n >= 1)
                    .ok_or_else(|| Failure::usage(format!("bad --jobs `{v}`: give a number from 1")))?;
            }
            "--timeout" | "-v" | "--verbose" => {
                let mut flags = RunFlags::default();
                flags.take(&name, &mut args)?;
                o.timeout = flags.timeout.or(o.timeout);
                o.verbose |= flags.verbose;
            }
            _ => {
                return Err(Failure::usage(format!(
                    "unknown option {name} for softgl report (see softgl report --help)"
                )));
            }
        }
    }

    let install = Install::locate()?;
    diff::check_mesa(&diff::mesa_libraries())?;
    let mut items = c_test_items(&o.c_tests)?;
    items.extend(example_items(&o.examples)?);
    for item in &mut items {
        item.setup.flags.timeout = o.timeout;
    }
    if let Some(only) = &o.only {
        let group = |name: &str| match name {
            "c_tests" => Some(Corpus::CTests),
            "examples_c" => Some(Corpus::Examples),
            _ => None,
        };
        if let Some(unknown) = only
            .iter()
            .find(|n| group(n).is_none() && !items.iter().any(|i| &i.name == *n))
        {
            return Err(Failure::usage(format!(
                "--only: there is no render `{unknown}`; give c_tests, examples_c, c_tests program names or example renders such as sphere or sphere-coarse"
            )));
        }
        items.retain(|i| only.iter().any(|n| *n == i.name || group(n) == Some(i.corpus)));
    }

    let rows = render_items(&install, items, &o);
    let images_dir = o.images.clone().unwrap_or_else(|| {
        o.out
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .join("images")
    });
    let pictures = write_pictures(&rows, &images_dir)?;
    let markdown = markdown(&rows, &pictures, &o.out);
    if let Some(dir) = o.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Failure::setup(format!("cannot create {}: {e}", dir.display())))?;
    }
    std::fs::write(&o.out, markdown).map_err(|e| Failure::setup(format!("cannot write {}: {e}", o.out.display())))?;

    let failed: Vec<&str> = rows
        .iter()
        .filter(|r| r.outcome.is_err())
        .map(|r| r.item.name.as_str())
        .collect();
    println!(
        "softgl report: {} renders compared{}; table in {}{}",
        rows.len() - failed.len(),
        if failed.is_empty() {
            String::new()
        } else {
            format!(", {} failed ({})", failed.len(), failed.join(", "))
        },
        o.out.display(),
        if pictures.is_empty() {
            String::new()
        } else {
            format!(", {} side-by-side pictures in {}", pictures.len(), images_dir.display())
        }
    );
    Ok(if failed.is_empty() { 0 } else { exit::PROGRAM_FAILED })
}

/// The `.c` files of a folder, in name order.
fn c_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let entries = std::fs::read_dir(dir).map_err(|e| Failure::usage(format!("cannot read {}: {e}", dir.display())))?;
    let mut v: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c") && p.is_file())
        .collect();
    v.sort();
    Ok(v)
}

fn c_test_items(dir: &Path) -> Result<Vec<Item>> {
    // the short descriptions of docs/conformance.md's table, when there is one
    let docs = std::fs::read_to_string(Path::new(CRATE_ROOT).join("docs").join("conformance.md")).unwrap_or_default();
    let mut items = Vec::new();
    for source in c_files(dir)? {
        let name = runner::file_stem(&source);
        let text = std::fs::read_to_string(&source).unwrap_or_default();
        let feature = table_feature(&docs, &name).unwrap_or_else(|| first_sentence(&leading_comment(&text)));
        items.push(Item {
            corpus: Corpus::CTests,
            name,
            source,
            feature,
            setup: Setup {
                osmesa: true,
                flags: RunFlags {
                    alpha: true,
                    ..RunFlags::default()
                },
                cwd: None,
            },
        });
    }
    Ok(items)
}

fn example_items(dir: &Path) -> Result<Vec<Item>> {
    let mut items = Vec::new();
    for source in c_files(dir)? {
        let stem = runner::file_stem(&source);
        let text = std::fs::read_to_string(&source)
            .map_err(|e| Failure::usage(format!("cannot read {}: {e}", source.display())))?;
        let renders = demo::parse_metadata(&text)
            .map_err(|e| Failure::usage(format!("bad softgl-demo metadata in {}: {e}", source.display())))?;
        let comment = leading_comment(&text);
        // "sphere.c -- a sphere by ..." → "a sphere by ..."
        let about = comment.split_once(" -- ").map_or(comment.as_str(), |(_, rest)| rest);
        let feature = first_sentence(about);
        for render in renders {
            let (name, feature) = match &render.suffix {
                None => (stem.clone(), feature.clone()),
                Some(s) => {
                    let events = render.flags.events.as_deref().unwrap_or("");
                    (format!("{stem}-{s}"), format!("{feature}; after `{events}`"))
                }
            };
            items.push(Item {
                corpus: Corpus::Examples,
                name,
                source: source.clone(),
                feature,
                setup: Setup {
                    flags: render.flags,
                    osmesa: false,
                    cwd: source.parent().map(Path::to_path_buf),
                },
            });
        }
    }
    Ok(items)
}

/// The text of a program's first `/* ... */` comment, as one line.
fn leading_comment(text: &str) -> String {
    let Some(start) = text.find("/*") else {
        return String::new();
    };
    let body = &text[start + 2..];
    let body = &body[..body.find("*/").unwrap_or(body.len())];
    body.lines()
        .map(|l| l.trim().trim_start_matches('*').trim())
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Up to the first full stop that ends a sentence.
fn first_sentence(text: &str) -> String {
    let mut end = text.len();
    for (i, c) in text.char_indices() {
        if c == '.' && text[i + 1..].chars().next().is_none_or(char::is_whitespace) {
            end = i;
            break;
        }
    }
    text[..end].trim().to_string()
}

/// The description in a two-column `| name | description |` table row
/// (rows of wider tables, e.g. of measurements, are not descriptions).
fn table_feature(markdown: &str, name: &str) -> Option<String> {
    let prefix = format!("| {name} | ");
    markdown
        .lines()
        .filter(|l| l.trim_end().ends_with('|') && l.replace("\\|", "").matches('|').count() == 3)
        .find_map(|l| l.strip_prefix(&prefix))
        .map(|rest| rest.trim_end().trim_end_matches('|').trim().to_string())
}

/// Renders every item (`jobs` at a time), keeping their order. Programs
/// with several renders are built once.
fn render_items(install: &Install, items: Vec<Item>, o: &ReportOptions) -> Vec<Row> {
    // one build per source, shared by its renders
    let mut sources: Vec<PathBuf> = items.iter().map(|i| i.source.clone()).collect();
    sources.dedup();
    let builds: Vec<std::result::Result<Program, String>> = parallel_map(&sources, o.jobs, |source| {
        let item = items
            .iter()
            .find(|i| &i.source == source)
            .expect("every source has an item");
        diff::build_program(install, std::slice::from_ref(source), &item.setup).map_err(|f| f.message)
    });
    parallel_map(&items, o.jobs, |item| {
        let at = sources.iter().position(|s| s == &item.source).expect("built");
        let outcome = match &builds[at] {
            Ok(program) => render_item(install, program, item, o.pictures.contains(&item.name)),
            Err(e) => Err(e.clone()),
        };
        if o.verbose {
            match &outcome {
                Ok(r) => eprintln!("ok    {:<28} {}", item.name, r.vs_llvmpipe),
                Err(e) => eprintln!("FAIL  {:<28} {e}", item.name),
            }
        }
        Row {
            item: item.clone(),
            outcome,
        }
    })
}

fn render_item(install: &Install, program: &Program, item: &Item, keep: bool) -> std::result::Result<Rendered, String> {
    let work = TempDir::new("report").map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    let last = |gl: Gl| -> std::result::Result<RgbaImage, String> {
        let frames = diff::render(install, program, gl, &item.setup, work.path()).map_err(|f| f.message)?;
        frames
            .into_iter()
            .last()
            .map(|f| f.image)
            .ok_or_else(|| format!("no frame on {}", diff::gl_label(gl)))
    };
    let softgl = last(Gl::Softgl)?;
    let llvmpipe = last(Gl::Mesa(MesaDriver::Llvmpipe))?;
    let softpipe = last(Gl::Mesa(MesaDriver::Softpipe))?;
    let options = if item.setup.flags.alpha {
        Options::with_alpha()
    } else {
        Options::default()
    };
    let cmp = |a: &RgbaImage, b: &RgbaImage| compare::compare(a, b, options).map_err(|e| e.to_string());
    Ok(Rendered {
        vs_llvmpipe: cmp(&llvmpipe, &softgl)?,
        vs_softpipe: cmp(&softpipe, &softgl)?,
        mesa_drivers: cmp(&llvmpipe, &softpipe)?,
        images: keep.then_some((softgl, llvmpipe)),
    })
}

/// Grey gap between the pictures of a side-by-side image.
const GAP: u32 = 6;

/// Pictures lower than this are enlarged by a whole factor (pixel blocks),
/// so that single pixels stay visible.
const MIN_HEIGHT: u32 = 256;

/// softgl | Mesa | heat map, side by side on a grey ground.
pub fn side_by_side(softgl: &RgbaImage, mesa: &RgbaImage, options: Options) -> Option<RgbaImage> {
    let heat = compare::heat_map(mesa, softgl, options).ok()?;
    let (w, h) = softgl.dimensions();
    let k = MIN_HEIGHT.div_ceil(h.max(1)).max(1);
    let (sw, sh) = (w * k, h * k);
    let mut out = RgbaImage::from_pixel(3 * sw + 2 * GAP, sh, image::Rgba([128, 128, 128, 255]));
    for (i, img) in [softgl, mesa, &heat].into_iter().enumerate() {
        let x0 = i as u32 * (sw + GAP);
        for (x, y, p) in img.enumerate_pixels() {
            // shown as a window shows it: opaque
            let px = image::Rgba([p.0[0], p.0[1], p.0[2], 255]);
            for dy in 0..k {
                for dx in 0..k {
                    out.put_pixel(x0 + x * k + dx, y * k + dy, px);
                }
            }
        }
    }
    Some(out)
}

/// Writes `diff-<name>.png` for each pictured row; returns (name, path).
fn write_pictures(rows: &[Row], dir: &Path) -> Result<Vec<(String, PathBuf)>> {
    let mut written = Vec::new();
    for row in rows {
        let Ok(Rendered {
            images: Some((softgl, mesa)),
            ..
        }) = &row.outcome
        else {
            continue;
        };
        let options = if row.item.setup.flags.alpha {
            Options::with_alpha()
        } else {
            Options::default()
        };
        let Some(picture) = side_by_side(softgl, mesa, options) else {
            continue;
        };
        std::fs::create_dir_all(dir).map_err(|e| Failure::setup(format!("cannot create {}: {e}", dir.display())))?;
        let path = dir.join(format!("diff-{}.png", row.item.name));
        compare::write_png(&picture, &path, false)
            .map_err(|e| Failure::setup(format!("cannot write {}: {e}", path.display())))?;
        written.push((row.item.name.clone(), path));
    }
    Ok(written)
}

/// A path as seen from the folder of `from` (for Markdown links).
fn relative_to(path: &Path, from: &Path) -> String {
    let base = from
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let abs = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let (path, base) = (abs(path), abs(base));
    let common = path
        .components()
        .zip(base.components())
        .take_while(|(a, b)| a == b)
        .count();
    let mut rel = PathBuf::new();
    for _ in base.components().skip(common) {
        rel.push("..");
    }
    for c in path.components().skip(common) {
        rel.push(c);
    }
    rel.display().to_string()
}

fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

fn share(m: &Metrics) -> String {
    format!("{:.3}%", 100.0 * m.share_over_2())
}

/// softgl is at least as close to llvmpipe as llvmpipe is to softpipe.
fn as_close(r: &Rendered) -> bool {
    r.vs_llvmpipe.over_2 <= r.mesa_drivers.over_2 && r.vs_llvmpipe.max_diff <= r.mesa_drivers.max_diff.max(3)
}

fn mesa_version() -> Option<String> {
    let out = std::process::Command::new("dpkg-query")
        .args(["-W", "-f", "${Version}", runner::MESA_OSMESA_PACKAGE])
        .output()
        .ok()?;
    let v = String::from_utf8_lossy(&out.stdout).trim().to_string();
    (out.status.success() && !v.is_empty()).then_some(v)
}

fn markdown(rows: &[Row], pictures: &[(String, PathBuf)], out: &Path) -> String {
    let mut s = String::new();
    s.push_str("# softgl against Mesa\n\n");
    let version = mesa_version().map(|v| format!(" ({} {v})", runner::MESA_OSMESA_PACKAGE));
    let _ = writeln!(
        s,
        "Made by `softgl report`: every program rendered on softgl and on Mesa's OSMesa{} with the\n\
         llvmpipe and softpipe drivers, from one build against softgl with Mesa's OSMesa and GLU\n\
         preloaded for the Mesa runs (as `softgl diff` does). Per driver: the share of pixels with a\n\
         channel off by more than 2/255, the largest channel difference (0–255) and the PSNR in dB\n\
         (`inf`: identical). The last column is llvmpipe against softpipe: how far two correct\n\
         implementations are apart on the same program. ✓ marks renders where softgl is at least as\n\
         close to llvmpipe as softpipe is (no more pixels off by more than 2/255, largest difference no\n\
         larger, or at most 3).\n",
        version.unwrap_or_default()
    );
    for (corpus, title, about) in [
        (
            Corpus::CTests,
            "c_tests/render",
            "OSMesa programs, one feature each; RGBA compared.",
        ),
        (
            Corpus::Examples,
            "examples_c",
            "The lecture's GLUT programs, each render of their `softgl-demo` lines; RGB compared (as a window shows).",
        ),
    ] {
        let rows: Vec<&Row> = rows.iter().filter(|r| r.item.corpus == corpus).collect();
        if rows.is_empty() {
            continue;
        }
        let _ = writeln!(s, "## {title}\n\n{about}\n");
        s.push_str(
            "| program | feature | vs llvmpipe >2/255 | max | PSNR | vs softpipe >2/255 | max | PSNR | llvmpipe vs softpipe >2/255 | max | |\n",
        );
        s.push_str("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
        let mut close = 0;
        let mut compared = 0;
        for row in &rows {
            let name = cell(&row.item.name);
            let feature = cell(&row.item.feature);
            match &row.outcome {
                Ok(r) => {
                    compared += 1;
                    let mark = if as_close(r) {
                        close += 1;
                        "✓"
                    } else {
                        ""
                    };
                    let _ = writeln!(
                        s,
                        "| {name} | {feature} | {} | {} | {} | {} | {} | {} | {} | {} | {mark} |",
                        share(&r.vs_llvmpipe),
                        r.vs_llvmpipe.max_diff,
                        compare::format_psnr(r.vs_llvmpipe.psnr),
                        share(&r.vs_softpipe),
                        r.vs_softpipe.max_diff,
                        compare::format_psnr(r.vs_softpipe.psnr),
                        share(&r.mesa_drivers),
                        r.mesa_drivers.max_diff,
                    );
                }
                Err(e) => {
                    let _ = writeln!(s, "| {name} | {feature} | failed: {} | | | | | | | | |", cell(e));
                }
            }
        }
        let _ = writeln!(
            s,
            "\n{compared} of {} renders compared; softgl is at least as close to llvmpipe as softpipe is on {close}.\n",
            rows.len()
        );
    }
    if !pictures.is_empty() {
        s.push_str("## Side by side\n\nsoftgl | Mesa llvmpipe | heat map (grey: off by 1 or 2; blue to cyan: 3 to 16; red to yellow: more).\n\n");
        for (name, path) in pictures {
            let _ = writeln!(s, "**{name}**\n\n![{name}]({})\n", relative_to(path, out));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn features_from_comments_and_tables() {
        let src = "/* sphere.c -- a sphere by recursive subdivision of a tetrahedron,\n * shown three times. More.\n */\nint x;";
        let c = leading_comment(src);
        assert!(c.starts_with("sphere.c -- a sphere"), "{c}");
        assert_eq!(
            first_sentence(c.split_once(" -- ").unwrap().1),
            "a sphere by recursive subdivision of a tetrahedron, shown three times"
        );
        assert_eq!(
            first_sentence("glColor3f(0.5, 1.0) ends here. Next"),
            "glColor3f(0.5, 1.0) ends here"
        );
        assert_eq!(leading_comment("int x;"), "");
        let md = "| program | pixels | max |\n| prim_quads | 16384 | 255 |\n\
                  | program | feature |\n|---|---|\n| prim_quads | GL_QUADS, per-vertex colours |\n";
        assert_eq!(
            table_feature(md, "prim_quads").as_deref(),
            Some("GL_QUADS, per-vertex colours")
        );
        assert_eq!(table_feature(md, "prim"), None);
        assert_eq!(table_feature("| a | 1 | 2 |\n", "a"), None);
    }

    #[test]
    fn links_are_relative_to_the_report() {
        assert_eq!(
            relative_to(Path::new("docs/images/a.png"), Path::new("docs/report.md")),
            "images/a.png"
        );
        assert_eq!(
            relative_to(Path::new("images/a.png"), Path::new("report.md")),
            "images/a.png"
        );
        assert_eq!(relative_to(Path::new("x/a.png"), Path::new("docs/r.md")), "../x/a.png");
    }

    #[test]
    fn side_by_side_is_three_pictures_wide() {
        let a = RgbaImage::from_pixel(4, MIN_HEIGHT, image::Rgba([200, 0, 0, 0]));
        let mut b = a.clone();
        b.put_pixel(1, 1, image::Rgba([0, 0, 0, 0]));
        let p = side_by_side(&a, &b, Options::default()).unwrap();
        assert_eq!(p.dimensions(), (3 * 4 + 2 * GAP, MIN_HEIGHT));
        assert_eq!(p.get_pixel(0, 0).0, [200, 0, 0, 255]);
        assert_eq!(p.get_pixel(4 + GAP + 1, 1).0, [0, 0, 0, 255]);
        assert_eq!(p.get_pixel(4, 0).0, [128, 128, 128, 255]);
        assert_eq!(p.get_pixel(2 * (4 + GAP) + 1, 1).0, compare::heat_colour(200, 0));
        assert_eq!(p.get_pixel(2 * (4 + GAP), 1).0, compare::heat_colour(0, 59));
        // a small picture is enlarged in whole pixel blocks
        let small = RgbaImage::from_pixel(2, MIN_HEIGHT / 2, image::Rgba([9, 9, 9, 255]));
        let p = side_by_side(&small, &small, Options::default()).unwrap();
        assert_eq!(p.dimensions(), (3 * 4 + 2 * GAP, MIN_HEIGHT));
        assert!(side_by_side(&a, &RgbaImage::new(1, 1), Options::default()).is_none());
    }

    #[test]
    fn name_lists() {
        assert_eq!(names("a, b,,c"), vec!["a", "b", "c"]);
        assert!(names("none").is_empty());
    }
}
