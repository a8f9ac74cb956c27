//! A smoke test of the benchmark runner `softgl-bench`: with tiny frame
//! counts it builds the programs, runs them on softgl and on Mesa, and
//! writes its tables. Nothing here looks at the times themselves (timing is
//! never a pass/fail criterion); only that every run produced them.

mod support;

use std::process::Command;

const BENCH: &str = env!("CARGO_BIN_EXE_softgl-bench");

#[test]
fn the_runner_builds_runs_and_writes_its_tables() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let dir = support::output_dir("bench-smoke");
    let doc = dir.join("benchmarks.md");
    std::fs::write(&doc, "# Benchmarks\n\nprose kept\n\n<!-- softgl-bench results: begin (written by softgl-bench --write) -->\nold\n<!-- softgl-bench results: end -->\n\ntail kept\n").unwrap();
    let out = Command::new(BENCH)
        .args([
            "--frames",
            "2",
            "--repeat",
            "1",
            "--process-runs",
            "1",
            "--scenes",
            "lecture_sphere,gears_lists,process_sphere",
            "--write",
            doc.to_str().unwrap(),
        ])
        .env_remove("SOFTGL_LIBDIR")
        .output()
        .expect("softgl-bench runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stdout}\n{stderr}");
    assert!(!stdout.contains("failed"), "{stdout}");

    // one row per scene in the time table, a number in every cell
    let rows: Vec<&str> = stdout.lines().filter(|l| l.starts_with("| lecture_sphere |")).collect();
    assert_eq!(
        rows.len(),
        6,
        "wall, CPU, ratio, against llvmpipe's default threads, first frame and memory rows:\n{stdout}"
    );
    for row in [rows[0], rows[1], rows[4], rows[5]] {
        let cells: Vec<&str> = row.split('|').map(str::trim).filter(|c| !c.is_empty()).collect();
        // the scene, softgl (default threads and one), llvmpipe (1 and 2), softpipe
        assert_eq!(cells.len(), 6, "{row}");
        for c in &cells[1..] {
            let value: f64 = c.split_whitespace().next().unwrap().parse().unwrap_or(-1.0);
            assert!(value > 0.0, "{c} in {row}");
        }
    }
    // the ratio of llvmpipe with one thread to itself
    assert!(rows[2].contains("| 1.00× / 1.00× |"), "{}", rows[2]);
    // wall, CPU and memory against llvmpipe with 2 threads, and thread
    // scaling: four ratios
    let ratios: Vec<&str> = rows[3].split('|').map(str::trim).filter(|c| !c.is_empty()).collect();
    assert_eq!(ratios.len(), 5, "{}", rows[3]);
    for c in &ratios[1..] {
        let value: f64 = c.trim_end_matches('×').parse().unwrap_or(-1.0);
        assert!(value > 0.0, "{c} in {}", rows[3]);
    }
    // softgl has no display lists yet and says so; Mesa uses them
    let lists = stdout.lines().find(|l| l.starts_with("| gears_lists |")).unwrap();
    assert!(lists.contains("[lists]"), "{lists}");
    assert!(stdout.contains("| process_sphere |"), "{stdout}");

    let written = std::fs::read_to_string(&doc).unwrap();
    assert!(written.starts_with("# Benchmarks\n\nprose kept\n"), "{written}");
    assert!(written.ends_with("\n\ntail kept\n"), "{written}");
    assert!(!written.contains("\nold\n"), "{written}");
    assert!(
        written.contains("Command: `cargo run --release --bin softgl-bench -- --frames 2"),
        "{written}"
    );
    assert!(written.contains("nproc "), "{written}");
    assert!(written.contains(rows[0]), "{written}");
}

/// The cells of the Markdown table row that starts with `| {first} |`
/// under the heading `heading`.
fn table_row(markdown: &str, heading: &str, first: &str) -> Vec<String> {
    let start = markdown
        .find(heading)
        .unwrap_or_else(|| panic!("no `{heading}` in:\n{markdown}"));
    let prefix = format!("| {first} |");
    let line = markdown[start..]
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("no row `{first}` under `{heading}`:\n{markdown}"));
    line.split('|')
        .map(|c| c.trim().to_string())
        .filter(|c| !c.is_empty())
        .collect()
}

#[test]
fn the_trade_report_measures_the_lit_sphere_against_its_truth() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
    let dir = support::output_dir("bench-trade-smoke");
    let doc = dir.join("trade.md");
    let plot = dir.join("images").join("trade.svg");
    let _ = std::fs::remove_file(&doc);
    let _ = std::fs::remove_file(&plot);
    std::fs::write(&doc, "# Trade\n\nprose kept\n").unwrap();
    let out = Command::new(BENCH)
        .args([
            "--trade",
            "--scenes",
            "lit_sphere",
            "--levels",
            "1,6",
            "--modes",
            "conformant",
            "--no-corpus",
            "--no-toggles",
            "--repeat",
            "1",
            "--frames",
            "1",
            "--write",
            doc.to_str().unwrap(),
        ])
        .env_remove("SOFTGL_LIBDIR")
        .output()
        .expect("softgl-bench runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stdout}\n{stderr}");

    // mean abs / max / PSNR against the true sphere, coarse then fine
    let row = table_row(
        &stdout,
        "### Against the true sphere",
        "**conformant/gouraud/blinn** (default)",
    );
    assert_eq!(row.len(), 3, "{row:?}");
    let mean = |cell: &str| -> f64 { cell.split(" / ").next().unwrap().parse().unwrap() };
    let (coarse, fine) = (mean(&row[1]), mean(&row[2]));
    // 16 triangles, Gouraud: the facets and the interpolated highlight are
    // far from the sphere; 16,384 triangles: within a fraction of a step
    assert!(coarse > 5.0, "depth 1 is {coarse}/255 from the truth: {row:?}");
    assert!(fine < 0.5, "depth 6 is {fine}/255 from the truth: {row:?}");
    let max_fine: u32 = row[2].split(" / ").nth(1).unwrap().parse().unwrap();
    assert!(max_fine <= 8, "{row:?}");
    // Mesa's pictures are as close to the truth at depth 6
    let llvmpipe = table_row(&stdout, "### Against the true sphere", "Mesa llvmpipe, 1 thread");
    assert!(mean(&llvmpipe[2]) < 0.5, "{llvmpipe:?}");
    // the silhouette ring left out shrinks with the facets
    let left_out = |depth: u32| -> u64 {
        let line = stdout
            .lines()
            .find(|l| l.starts_with(&format!("- lit_sphere-d{depth}: ")))
            .unwrap_or_else(|| panic!("no line for depth {depth}:\n{stdout}"));
        let after = line.split("left out: ").nth(1).unwrap();
        after.split_whitespace().next().unwrap().parse().unwrap()
    };
    assert!(left_out(1) > 10 * left_out(6).max(1), "{stdout}");

    let written = std::fs::read_to_string(&doc).unwrap();
    assert!(written.starts_with("# Trade\n\nprose kept\n"), "{written}");
    assert!(written.contains("<!-- softgl-bench trade: begin"), "{written}");
    assert!(written.contains("![CPU time against the error of the lit sphere](images/trade.svg)"));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains(">conformant<") && svg.contains(">llvmpipe<"),
        "{svg}"
    );
}

#[test]
fn the_toggles_run_every_variant() {
    let out = Command::new(BENCH)
        .args(["--toggles", "--impls", "softgl", "--repeat", "1", "--frames", "2"])
        .env_remove("SOFTGL_LIBDIR")
        .output()
        .expect("softgl-bench runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<&str> = stdout
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| variant"))
        .collect();
    assert_eq!(rows.len(), 9, "{stdout}");
    assert!(
        rows[0].starts_with("| base |") && rows[0].ends_with("| 1.00× |"),
        "{}",
        rows[0]
    );
    for row in rows {
        let cells: Vec<&str> = row.split('|').map(str::trim).filter(|c| !c.is_empty()).collect();
        let value: f64 = cells[2].parse().unwrap_or(-1.0);
        assert!(value > 0.0, "{row}");
        assert!(cells[3].ends_with('×'), "{row}");
    }
}
