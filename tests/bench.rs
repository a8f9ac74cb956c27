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
        5,
        "wall, CPU, ratio, first frame and memory rows:\n{stdout}"
    );
    for row in [rows[0], rows[1], rows[3], rows[4]] {
        let cells: Vec<&str> = row.split('|').map(str::trim).filter(|c| !c.is_empty()).collect();
        assert_eq!(cells.len(), 5, "{row}");
        for c in &cells[1..] {
            let value: f64 = c.split_whitespace().next().unwrap().parse().unwrap_or(-1.0);
            assert!(value > 0.0, "{c} in {row}");
        }
    }
    // the ratio of llvmpipe with one thread to itself
    assert!(rows[2].contains("| 1.00× / 1.00× |"), "{}", rows[2]);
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
