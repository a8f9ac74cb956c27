//! softgl against Mesa, pixel by pixel, for every rendering program in
//! `c_tests/render/`.
//!
//! Each program is rendered by Mesa's llvmpipe, Mesa's softpipe and softgl,
//! and softgl's image is compared (RGBA) with both. `c_tests/tolerances.txt`
//! records, per program and per driver, the largest share of pixels that may
//! differ by more than 2/255 and the largest channel difference; softgl
//! fails a program when it is worse than that against either driver. A `-`
//! means the driver is not compared for that program (a documented Mesa bug).
//!
//! The table of results is printed (run with `-- --nocapture` to see it when
//! everything passes) and written to `target/conformance/report.txt`; the
//! three images and the heat maps of every failing program are saved under
//! `target/conformance/` as PNG. `docs/conformance.md` explains the policy.
//!
//! `cargo test --test conformance -- --ignored measure_mesa_drivers --nocapture`
//! prints how far llvmpipe and softpipe are from each other on the corpus.

mod support;

use softgl_harness::compare::{self, Metrics, Options, RgbaImage};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};
use support::{Driver, Target};

const DRIVERS: [Driver; 2] = [Driver::Llvmpipe, Driver::Softpipe];

/// Conformance compares alpha too: OSMesa buffers have it and every program
/// defines it.
fn options() -> Options {
    Options::with_alpha()
}

/// The allowance of one program against one driver.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Allowance {
    /// Largest share of pixels, in percent, off by more than 2/255.
    over_2_percent: f64,
    /// Largest channel difference (0..=255).
    max_diff: u8,
}

#[derive(Clone, Debug)]
struct Tolerance {
    llvmpipe: Option<Allowance>,
    softpipe: Option<Allowance>,
}

impl Tolerance {
    fn for_driver(&self, d: Driver) -> Option<Allowance> {
        match d {
            Driver::Llvmpipe => self.llvmpipe,
            Driver::Softpipe => self.softpipe,
        }
    }
}

fn parse_allowance(pct: &str, max: &str, line: usize) -> Result<Option<Allowance>, String> {
    if pct == "-" && max == "-" {
        return Ok(None);
    }
    let over_2_percent: f64 = pct
        .parse()
        .map_err(|_| format!("tolerances.txt:{line}: bad percentage {pct:?}"))?;
    let max_diff: u8 = max
        .parse()
        .map_err(|_| format!("tolerances.txt:{line}: bad maximum {max:?}"))?;
    Ok(Some(Allowance {
        over_2_percent,
        max_diff,
    }))
}

/// Reads `c_tests/tolerances.txt`: `program llvm% llvm-max soft% soft-max`
/// per line, `#` starts a comment.
fn tolerances() -> Result<HashMap<String, Tolerance>, String> {
    let path = support::c_tests_dir().join("tolerances.txt");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut map = HashMap::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() != 5 {
            return Err(format!("tolerances.txt:{}: expected 5 fields, got {}", i + 1, f.len()));
        }
        let t = Tolerance {
            llvmpipe: parse_allowance(f[1], f[2], i + 1)?,
            softpipe: parse_allowance(f[3], f[4], i + 1)?,
        };
        if map.insert(f[0].to_string(), t).is_some() {
            return Err(format!("tolerances.txt:{}: {} listed twice", i + 1, f[0]));
        }
    }
    Ok(map)
}

fn render_programs() -> Vec<PathBuf> {
    support::c_programs("render")
}

fn image_dir() -> PathBuf {
    let d = support::output_dir("conformance").join("images");
    std::fs::create_dir_all(&d).expect("can create target/conformance/images");
    d
}

/// Renders one program for one target and reads its image back.
fn render(source: &Path, target: Target) -> Result<RgbaImage, String> {
    let name = support::program_name(source);
    let out = image_dir().join(format!("{name}.{}.pam", target.name()));
    let _ = std::fs::remove_file(&out);
    let run = support::build_and_run(source, target, &[&out]);
    if !run.success() {
        return Err(format!("{} run failed: {}", target.name(), run.describe()));
    }
    compare::read_image(&out).map_err(|e| format!("{} image unreadable: {e}", target.name()))
}

type MesaCache = Mutex<HashMap<(PathBuf, Driver), Arc<OnceLock<Result<RgbaImage, String>>>>>;

/// Mesa's image of a program, rendered once per test process.
fn mesa_image(source: &Path, driver: Driver) -> Result<RgbaImage, String> {
    static CACHE: OnceLock<MesaCache> = OnceLock::new();
    let cell = CACHE
        .get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap()
        .entry((source.to_path_buf(), driver))
        .or_default()
        .clone();
    cell.get_or_init(|| render(source, Target::Mesa(driver))).clone()
}

fn require_mesa() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
}

/// True when an image is one colour: the program drew nothing.
fn uniform(img: &RgbaImage) -> bool {
    let first = img.get_pixel(0, 0);
    img.pixels().all(|p| p == first)
}

fn save_png(img: &RgbaImage, path: &Path) {
    if let Err(e) = compare::write_png(img, path, true) {
        eprintln!("cannot write {}: {e}", path.display());
    }
}

#[test]
fn tolerance_table_lists_every_program_once() {
    let table = tolerances().unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<String> = render_programs().iter().map(|p| support::program_name(p)).collect();
    let missing: Vec<&String> = names.iter().filter(|n| !table.contains_key(*n)).collect();
    let extra: Vec<&String> = table.keys().filter(|k| !names.contains(k)).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "c_tests/tolerances.txt is out of step with c_tests/render/: missing {missing:?}, unknown {extra:?}"
    );
    for (name, t) in &table {
        assert!(
            t.llvmpipe.is_some() || t.softpipe.is_some(),
            "{name}: compared with neither driver"
        );
    }
}

/// The corpus itself: every program builds and runs on both Mesa drivers,
/// writes an image of one size on both, and draws something.
#[test]
fn mesa_renders_every_program() {
    require_mesa();
    let programs = render_programs();
    let results = support::parallel_map(&programs, 2, |p| {
        let name = support::program_name(p);
        let mut problems = Vec::new();
        let images: Vec<Option<RgbaImage>> = DRIVERS
            .iter()
            .map(|&d| match mesa_image(p, d) {
                Ok(img) => {
                    if uniform(&img) {
                        problems.push(format!("{name}: {} image is one colour", d.name()));
                    }
                    Some(img)
                }
                Err(e) => {
                    problems.push(format!("{name}: {e}"));
                    None
                }
            })
            .collect();
        if let (Some(a), Some(b)) = (&images[0], &images[1])
            && a.dimensions() != b.dimensions()
        {
            problems.push(format!("{name}: llvmpipe and softpipe image sizes differ"));
        }
        problems
    });
    let problems: Vec<String> = results.into_iter().flatten().collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

struct Row {
    name: String,
    /// Per driver: the metrics, or why there are none.
    vs: Vec<Result<Metrics, String>>,
    failures: Vec<String>,
}

fn fmt_metrics(m: &Result<Metrics, String>) -> String {
    match m {
        Ok(m) => format!(
            "{:>7.3}% {:>3} {:>7}",
            100.0 * m.share_over_2(),
            m.max_diff,
            compare::format_psnr(m.psnr)
        ),
        Err(_) => format!("{:>20}", "n/a"),
    }
}

fn check_program(source: &Path, tolerance: Option<&Tolerance>) -> Row {
    let name = support::program_name(source);
    let mut failures = Vec::new();
    let softgl = render(source, Target::Softgl);
    if let Err(e) = &softgl {
        failures.push(e.clone());
    }
    let mut vs = Vec::new();
    let mut mesa_images = Vec::new();
    for d in DRIVERS {
        let mesa = mesa_image(source, d);
        let m = match (&softgl, &mesa) {
            (Ok(s), Ok(r)) => compare::compare(r, s, options()).map_err(|e| e.to_string()),
            (_, Err(e)) => Err(e.clone()),
            (Err(_), _) => Err("no softgl image".to_string()),
        };
        let allowance = tolerance.and_then(|t| t.for_driver(d));
        match (&m, allowance) {
            (Ok(m), Some(a)) if 100.0 * m.share_over_2() > a.over_2_percent + 1e-9 || m.max_diff > a.max_diff => {
                failures.push(format!(
                    "vs {}: {:.3}% of pixels off by more than 2 (allowed {}%), largest difference {} (allowed {})",
                    d.name(),
                    100.0 * m.share_over_2(),
                    a.over_2_percent,
                    m.max_diff,
                    a.max_diff
                ));
            }
            (Err(e), Some(_)) if softgl.is_ok() => failures.push(format!("vs {}: {e}", d.name())),
            _ => {}
        }
        vs.push(m);
        mesa_images.push(mesa);
    }
    if tolerance.is_none() {
        failures.push("no row in c_tests/tolerances.txt".to_string());
    }
    if !failures.is_empty() {
        // Keep everything needed to see what went wrong.
        let dir = support::output_dir("conformance");
        if let Ok(s) = &softgl {
            save_png(s, &dir.join(format!("{name}.softgl.png")));
        }
        for (d, img) in DRIVERS.iter().zip(&mesa_images) {
            if let Ok(r) = img {
                save_png(r, &dir.join(format!("{name}.{}.png", d.name())));
                if let Ok(s) = &softgl
                    && let Ok(h) = compare::heat_map(r, s, options())
                {
                    save_png(&h, &dir.join(format!("{name}.heat-{}.png", d.name())));
                }
            }
        }
    }
    Row { name, vs, failures }
}

fn table_header() -> String {
    format!(
        "{:<28} {:^20} | {:^20} | verdict\n{:<28} {:>8} {:>3} {:>7} | {:>8} {:>3} {:>7} |\n",
        "", "vs llvmpipe", "vs softpipe", "program", ">2", "max", "PSNR", ">2", "max", "PSNR"
    )
}

#[test]
fn softgl_matches_mesa() {
    require_mesa();
    let table = tolerances().unwrap_or_else(|e| panic!("{e}"));
    let programs = render_programs();
    let rows = support::parallel_map(&programs, 2, |p| check_program(p, table.get(&support::program_name(p))));
    let mut report = table_header();
    for r in &rows {
        let _ = writeln!(
            report,
            "{:<28} {} | {} | {}",
            r.name,
            fmt_metrics(&r.vs[0]),
            fmt_metrics(&r.vs[1]),
            if r.failures.is_empty() { "ok" } else { "FAIL" }
        );
    }
    let failed: Vec<&Row> = rows.iter().filter(|r| !r.failures.is_empty()).collect();
    let _ = writeln!(
        report,
        "\n{} passed, {} failed (images of failures in target/conformance/)",
        rows.len() - failed.len(),
        failed.len()
    );
    for r in &failed {
        for f in &r.failures {
            let _ = writeln!(report, "{}: {f}", r.name);
        }
    }
    let _ = std::fs::write(support::output_dir("conformance").join("report.txt"), &report);
    println!("{report}");
    assert!(
        failed.is_empty(),
        "softgl differs from Mesa beyond tolerance:\n{report}"
    );
}

/// How far Mesa's two software drivers are from each other on the corpus:
/// the measurement behind the tolerances (see docs/conformance.md).
#[test]
#[ignore = "a measurement for docs/conformance.md; run explicitly"]
fn measure_mesa_drivers() {
    require_mesa();
    let programs = render_programs();
    let rows = support::parallel_map(&programs, 2, |p| {
        let a = mesa_image(p, Driver::Llvmpipe);
        let b = mesa_image(p, Driver::Softpipe);
        let m = match (a, b) {
            (Ok(a), Ok(b)) => compare::compare(&a, &b, options()).map_err(|e| e.to_string()),
            (Err(e), _) | (_, Err(e)) => Err(e),
        };
        (support::program_name(p), m)
    });
    println!("| program | pixels | differing | > 2/255 | > 16/255 | max | PSNR (dB) |");
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let mut total = 0u64;
    let mut agree = 0usize;
    for (name, m) in &rows {
        match m {
            Ok(m) => {
                total += m.pixels;
                if m.max_diff <= 3 {
                    agree += 1;
                }
                println!(
                    "| {name} | {} | {} ({:.2}%) | {} ({:.2}%) | {} ({:.2}%) | {} | {} |",
                    m.pixels,
                    m.differing,
                    100.0 * m.share_differing(),
                    m.over_2,
                    100.0 * m.share_over_2(),
                    m.over_16,
                    100.0 * m.share_over_16(),
                    m.max_diff,
                    compare::format_psnr(m.psnr)
                );
            }
            Err(e) => println!("| {name} | error: {e} | | | | | |"),
        }
    }
    println!(
        "\n{} programs, {total} pixels; {agree} programs agree to within 3/255 everywhere",
        rows.len()
    );
    assert!(rows.iter().all(|(_, m)| m.is_ok()));
}
