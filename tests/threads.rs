//! Shading the binned scene on several threads changes no byte of the
//! output: every rendering program of the conformance corpus (blending,
//! depth, textures, line stipple, fog, ...) and the large benchmark scenes
//! are rendered with `SOFTGL_THREADS` 1, 2 and 3 and their images compared
//! byte for byte.
//!
//! The corpus programs are small, so their flushes would stay below the
//! work at which threads start; `SOFTGL_THREAD_WORK=0` puts every flush on
//! the threads. The benchmark scenes run with the default threshold.
//!
//! With more than one thread, a full scene is shaded on a worker while the
//! program goes on drawing: the benchmark scenes of many triangles (the
//! dense sphere, tiny triangles) overlap so, and
//! `c_tests/state/reads_in_flight.c` reads in every way right after such
//! scenes (it prints the same for any thread count here, and what llvmpipe
//! prints in tests/c_state.rs), as `c_tests/state/reads_after_clear.c` does
//! right after clears recorded for the bands.
//! `c_tests/threads/fork_in_flight.c` forks and destroys its context while
//! a scene is being shaded, and
//! `c_tests/threads/streaming_textures.c` checks that a texture image per
//! quad does not pile up in the binned scene.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use support::Target;

const THREAD_COUNTS: [usize; 3] = [1, 2, 3];

/// Runs `exe` on softgl with `threads` threads, writing `out`; `extra`
/// arguments before it. Returns the image's bytes.
fn render(exe: &Path, args: &[&str], out: &Path, threads: usize, min_work: Option<u64>) -> Result<Vec<u8>, String> {
    let _ = std::fs::remove_file(out);
    let mut cmd = Command::new(exe);
    cmd.args(args).arg(out);
    // The default rendering options, whatever the caller's are.
    cmd.env_remove("LD_PRELOAD")
        .env_remove("GALLIUM_DRIVER")
        .env_remove("SOFTGL_QUALITY")
        .env_remove("SOFTGL_SHADING")
        .env_remove("SOFTGL_SPECULAR")
        .env("SOFTGL_THREADS", threads.to_string());
    match min_work {
        Some(w) => cmd.env("SOFTGL_THREAD_WORK", w.to_string()),
        None => cmd.env_remove("SOFTGL_THREAD_WORK"),
    };
    let run = support::run_with_timeout(cmd, Duration::from_secs(120)).map_err(|e| e.to_string())?;
    if !run.success() {
        return Err(format!("{threads} threads: {}", run.describe()));
    }
    std::fs::read(out).map_err(|e| format!("{threads} threads: {}: {e}", out.display()))
}

/// Renders `source` with each thread count; a problem per mismatch.
fn compare_thread_counts(source: &Path, args: &[&str], min_work: Option<u64>) -> Vec<String> {
    let name = [support::program_name(source)]
        .into_iter()
        .chain(
            args.iter()
                .filter(|a| **a != "-o")
                .map(|a| a.trim_start_matches('-').to_string()),
        )
        .collect::<Vec<_>>()
        .join("_");
    let exe = match support::build(source, Target::Softgl) {
        Ok(exe) => exe,
        Err(e) => return vec![format!("{name}: {e}")],
    };
    let dir = support::output_dir("threads");
    std::fs::create_dir_all(&dir).expect("can create target/threads");
    let mut images: Vec<(usize, Vec<u8>)> = Vec::new();
    let mut problems = Vec::new();
    for threads in THREAD_COUNTS {
        let out = dir.join(format!("{name}.{threads}.pam"));
        match render(&exe, args, &out, threads, min_work) {
            Ok(bytes) => images.push((threads, bytes)),
            Err(e) => problems.push(format!("{name}: {e}")),
        }
    }
    if let Some((_, first)) = images.first() {
        if first.is_empty() {
            problems.push(format!("{name}: empty image"));
        }
        for (threads, bytes) in &images[1..] {
            if bytes != first {
                let differing = bytes.iter().zip(first).filter(|(a, b)| a != b).count();
                problems.push(format!(
                    "{name}: {threads} threads differ from 1 thread in {differing} bytes (sizes {} and {})",
                    bytes.len(),
                    first.len()
                ));
            }
        }
    }
    problems
}

fn report(problems: Vec<String>) {
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn corpus_images_are_the_same_for_any_thread_count() {
    let programs = support::c_programs("render");
    assert!(programs.len() > 50, "the corpus is missing");
    let results = support::parallel_map(&programs, 2, |p| compare_thread_counts(p, &[], Some(0)));
    report(results.into_iter().flatten().collect());
}

#[test]
fn benchmark_scenes_are_the_same_for_any_thread_count() {
    let bench = support::crate_dir().join("bench");
    // Scenes with many triangles over large buffers: gears (lit, depth),
    // tiny triangles (flushes by a full scene), the dense sphere.
    // The lecture sphere: lines drawn at once between triangles, and a
    // scene filled by the frame's last triangle.
    let scenes: [(&str, &[&str]); 5] = [
        ("gears.c", &["-f", "2", "-o"]),
        ("gears.c", &["-f", "2", "-l", "-o"]),
        ("tiny_triangles.c", &["-f", "1", "-o"]),
        ("dense_sphere.c", &["-f", "1", "-o"]),
        ("lecture_sphere.c", &["-f", "3", "-o"]),
    ];
    let sources: Vec<(PathBuf, &[&str])> = scenes.iter().map(|(s, a)| (bench.join(s), *a)).collect();
    let results = support::parallel_map(&sources, 2, |(p, args)| compare_thread_counts(p, args, None));
    report(results.into_iter().flatten().collect());
}

/// Runs `exe` with `threads` threads and the default work threshold.
fn run_with_threads(exe: &Path, threads: usize) -> support::RunOutput {
    let mut cmd = Command::new(exe);
    cmd.env_remove("LD_PRELOAD")
        .env_remove("SOFTGL_THREAD_WORK")
        .env("SOFTGL_THREADS", threads.to_string());
    support::run_with_timeout(cmd, Duration::from_secs(60))
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", exe.display()))
}

/// What `c_tests/state/NAME.c` prints with each of `THREAD_COUNTS`
/// threads (each run must succeed).
fn outputs_for_thread_counts(name: &str) -> Vec<String> {
    let source = support::c_tests_dir().join(format!("state/{name}.c"));
    let exe = support::build(&source, Target::Softgl).unwrap_or_else(|e| panic!("{e}"));
    THREAD_COUNTS
        .iter()
        .map(|&t| {
            let run = run_with_threads(&exe, t);
            assert!(run.success(), "{t} threads: {}", run.describe());
            run.stdout
        })
        .collect()
}

fn assert_all_the_same(outputs: &[String]) {
    for (t, out) in THREAD_COUNTS.iter().zip(outputs).skip(1) {
        assert_eq!(out, &outputs[0], "{t} threads print otherwise than 1 thread");
    }
}

#[test]
fn reads_right_after_full_scenes_print_the_same_for_any_thread_count() {
    let outputs = outputs_for_thread_counts("reads_in_flight");
    // Every grid covers the whole buffer (384 x 256 pixels).
    assert!(outputs[0].contains("read_pixels 98304 "), "{}", outputs[0]);
    assert!(outputs[0].contains("occlusion_samples 98304\n"), "{}", outputs[0]);
    assert_all_the_same(&outputs);
}

#[test]
fn reads_right_after_clears_print_the_same_for_any_thread_count() {
    let outputs = outputs_for_thread_counts("reads_after_clear");
    // The first clear covers the whole buffer (384 x 256 pixels).
    assert!(outputs[0].starts_with("read_pixels 98304 "), "{}", outputs[0]);
    assert_all_the_same(&outputs);
}

#[test]
fn fork_and_destroy_with_a_scene_in_flight_are_contained() {
    let source = support::c_tests_dir().join("threads/fork_in_flight.c");
    let exe = support::build(&source, Target::Softgl).unwrap_or_else(|e| panic!("{e}"));
    for threads in THREAD_COUNTS {
        let run = run_with_threads(&exe, threads);
        assert!(run.success(), "{threads} threads: {}", run.describe());
        for check in ["parent.read ok", "child.read ok", "destroyed.threads ok"] {
            assert!(
                run.stdout.contains(check),
                "{threads} threads: no `{check}` in\n{}",
                run.stdout
            );
        }
    }
}

#[test]
fn streamed_textures_do_not_pile_up_in_the_scene() {
    let source = support::c_tests_dir().join("threads/streaming_textures.c");
    let exe = support::build(&source, Target::Softgl).unwrap_or_else(|e| panic!("{e}"));
    for threads in THREAD_COUNTS {
        let run = run_with_threads(&exe, threads);
        assert!(run.success(), "{threads} threads: {}", run.describe());
        let want = format!("last_quad {0} {0} {0} {0} (want {0})", 999 % 251);
        assert!(run.stdout.contains(&want), "{threads} threads: {}", run.stdout);
        assert!(
            run.stdout.contains("peak_resident ok"),
            "{threads} threads: {}{}",
            run.stdout,
            run.stderr
        );
    }
}
