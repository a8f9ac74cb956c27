//! The deterministic driver: random inputs from a seeded generator, run
//! through the same sequences as the libFuzzer target, on the stable
//! toolchain without libFuzzer.
//!
//!     cargo run --release --bin drive -- [--runs N] [--seed S] [--max-len BYTES] [--save DIR]
//!     cargo run --release --bin drive -- --case CASE_SEED      (one input, timed; saved as case-SEED.bin)
//!     cargo run --release --bin drive -- --replay FILE | --replay-dir DIR
//!
//! Prints the number of sequences and calls run, the slowest sequence and
//! the maximum resident size; a broken invariant prints the seed and
//! writes the input to DIR (replay it with `drive --replay FILE`).

use std::time::{Duration, Instant};

/// SplitMix64: small, fast and the same everywhere.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// The input of one case: its length and bytes from the case seed.
fn input(case_seed: u64, max_len: usize) -> Vec<u8> {
    let mut rng = Rng(case_seed);
    let len = (rng.next() as usize % max_len) + 1;
    (0..len).map(|_| rng.next() as u8).collect()
}

fn max_rss_kib() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(-1)
}

fn main() {
    let mut runs: u64 = 10_000;
    let mut seed: u64 = 1;
    let mut max_len: usize = 2048;
    let mut save = std::path::PathBuf::from("drive-failures");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().expect("a value");
        match a.as_str() {
            "--runs" => runs = value().parse().expect("a number"),
            "--seed" => seed = value().parse().expect("a number"),
            "--max-len" => max_len = value().parse().expect("a number"),
            "--save" => save = value().into(),
            "--case" => {
                // One generated input, by its case seed (as printed).
                let case_seed: u64 = value().parse().expect("a number");
                let data = input(case_seed, max_len);
                let t = Instant::now();
                let r = softgl_fuzz::run(&data);
                println!("{r:?} in {:.1?}", t.elapsed());
                std::fs::write(format!("case-{case_seed}.bin"), &data).ok();
                return;
            }
            "--replay-dir" => {
                // Every saved input of a folder (the regression corpus).
                let mut failed = 0;
                let mut files: Vec<_> = std::fs::read_dir(value())
                    .expect("a folder")
                    .flatten()
                    .map(|e| e.path())
                    .collect();
                files.sort();
                for f in &files {
                    let data = std::fs::read(f).expect("readable");
                    if let Err(e) = softgl_fuzz::run(&data) {
                        failed += 1;
                        println!("FAILED {}: {e}", f.display());
                    }
                }
                println!("{} inputs replayed, {failed} failed", files.len());
                std::process::exit(i32::from(failed > 0));
            }
            "--replay" => {
                let data = std::fs::read(value()).expect("the input file");
                match softgl_fuzz::run(&data) {
                    Ok(calls) => println!("ok: {calls} calls"),
                    Err(e) => {
                        println!("FAILED: {e}");
                        std::process::exit(1);
                    }
                }
                return;
            }
            other => panic!("unknown argument {other}"),
        }
    }
    let start = Instant::now();
    let (mut calls, mut failures) = (0u64, 0u64);
    let mut slowest = (Duration::ZERO, 0u64);
    for run in 0..runs {
        let case_seed = seed.wrapping_mul(1_000_003).wrapping_add(run);
        let data = input(case_seed, max_len);
        let t = Instant::now();
        match softgl_fuzz::run(&data) {
            Ok(n) => calls += n as u64,
            Err(e) => {
                failures += 1;
                std::fs::create_dir_all(&save).ok();
                let path = save.join(format!("seed-{case_seed}.bin"));
                std::fs::write(&path, &data).ok();
                println!("FAILED (seed {case_seed}, saved {}): {e}", path.display());
            }
        }
        let took = t.elapsed();
        if took > slowest.0 {
            slowest = (took, case_seed);
        }
        if (run + 1) % 100_000 == 0 {
            eprintln!("{} sequences, {calls} calls, {:?}", run + 1, start.elapsed());
        }
    }
    let checked = softgl_fuzz::CHECKED.load(std::sync::atomic::Ordering::Relaxed);
    let drew = softgl_fuzz::DREW.load(std::sync::atomic::Ordering::Relaxed);
    println!(
        "{runs} sequences, {calls} calls ({checked} checked against the viewport/scissor, {drew} of them drew), \
         {failures} failures in {:.1?}; slowest sequence {:.1?} (seed {}); max resident {} KiB",
        start.elapsed(),
        slowest.0,
        slowest.1,
        max_rss_kib()
    );
    if failures > 0 {
        std::process::exit(1);
    }
}
