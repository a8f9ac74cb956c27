//! `softgl grade` on a small class (c_tests/grade/): a correct submission
//! (a file, a folder of two files, a folder with a Makefile), a wrong colour, one that does not
//! compile, one that segfaults, one that loops forever, one that never
//! draws, a fork bomb, a memory hog and one that makes the compiler read
//! /dev/zero. Each must get its status, the
//! limits must hold (the fork bomb stays within its process cap), the HTML
//! report must load in headless chromium with one row per submission, and
//! two shards merged must equal one whole grading, and `--animation` must
//! write each run's every presented frame into one GIF or APNG.
//!
//! Every grading runs inside caps of the test's own, which hold even if
//! grade's containment failed: a pids cgroup of at most 200 processes (where
//! the machine has a writable one; RLIMIT_NPROC otherwise), 4 GiB of address
//! space per process and a wall-clock limit after which everything in it is
//! killed.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

use softgl_harness::compare;

const SOFTGL: &str = env!("CARGO_BIN_EXE_softgl");
const CRATE_ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The fork bomb's cap, given to grade with --processes.
const PROCESSES: u64 = 16;
/// The test's own cap on everything a grading starts.
const GUARD_PROCESSES: u64 = 200;
const GUARD_WALL: Duration = Duration::from_secs(300);

fn class_dir() -> PathBuf {
    Path::new(CRATE_ROOT).join("c_tests/grade")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("softgl-gradetest-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every submission of the class, as paths.
fn submissions() -> Vec<PathBuf> {
    let mut subs: Vec<PathBuf> = std::fs::read_dir(class_dir().join("class"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    subs.sort();
    subs
}

/// A pids cgroup for one grading, inside the test's own one, or `None`
/// where there is none to write.
fn guard_group(name: &str) -> Option<PathBuf> {
    let own = std::fs::read_to_string("/proc/self/cgroup").ok()?;
    let path = own.lines().find_map(|l| l.split_once(":pids:").map(|(_, p)| p))?;
    let dir = Path::new("/sys/fs/cgroup/pids")
        .join(path.trim_start_matches('/'))
        .join(format!("softgl-gradetest-{}-{name}", std::process::id()));
    std::fs::create_dir(&dir).ok()?;
    if std::fs::write(dir.join("pids.max"), GUARD_PROCESSES.to_string()).is_err() {
        let _ = std::fs::remove_dir(&dir);
        return None;
    }
    Some(dir)
}

fn group_pids(group: &Path) -> Vec<i32> {
    std::fs::read_to_string(group.join("cgroup.procs"))
        .unwrap_or_default()
        .split_whitespace()
        .filter_map(|p| p.parse().ok())
        .collect()
}

fn kill_group(group: &Path) {
    for _ in 0..200 {
        let pids = group_pids(group);
        if pids.is_empty() {
            return;
        }
        for pid in pids {
            let _ = Command::new("kill").args(["-KILL", &pid.to_string()]).status();
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

struct Graded {
    status: Option<i32>,
    stderr: String,
    /// Processes left in the guard group once grade had exited.
    leftover: Vec<i32>,
}

/// `softgl ARGS` inside the test's caps; stdout and stderr go to files in
/// `dir` (not pipes, which a stray process could hold open).
fn guarded(name: &str, dir: &Path, args: &[String]) -> Graded {
    guarded_as(name, dir, &[], args)
}

/// The same, with softgl started through `prefix` (e.g. setpriv).
fn guarded_as(name: &str, dir: &Path, prefix: &[&str], args: &[String]) -> Graded {
    let group = guard_group(name);
    let mut cmd = Command::new("sh");
    cmd.arg("-c")
        .arg(
            r#"if [ -n "$GUARD" ]; then echo $$ > "$GUARD/cgroup.procs" || exit 99; fi
exec prlimit --as=4294967296 --nproc=4000 -- "$@""#,
        )
        .arg("sh")
        .args(prefix)
        .arg(SOFTGL)
        .args(args)
        .env("GUARD", group.as_deref().unwrap_or(Path::new("")))
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .env_remove("CC")
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(dir.join("stdout.txt")).unwrap())
        .stderr(std::fs::File::create(dir.join("stderr.txt")).unwrap());
    let mut child = cmd.spawn().expect("sh runs");
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code();
        }
        if start.elapsed() > GUARD_WALL {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let leftover = group.as_deref().map(group_pids).unwrap_or_default();
    if let Some(g) = &group {
        kill_group(g);
        let _ = std::fs::remove_dir(g);
    }
    assert!(status.is_some(), "softgl {args:?} did not finish in {GUARD_WALL:?}");
    Graded {
        status,
        stderr: std::fs::read_to_string(dir.join("stderr.txt")).unwrap_or_default(),
        leftover,
    }
}

/// The options every grading of the class uses.
fn grade_args(out: &Path) -> Vec<String> {
    let mut args: Vec<String> = [
        "grade",
        "--reference",
        &class_dir().join("solution.c").to_string_lossy(),
        "--events",
        "key:g",
        "--timeout",
        "3",
        "--memory",
        "256",
        "--processes",
        &PROCESSES.to_string(),
        "--jobs",
        "2",
        "--sheet",
        "--animation",
        "gif",
        "--out",
        &out.to_string_lossy(),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.extend(submissions().iter().map(|p| p.to_string_lossy().into_owned()));
    args
}

/// Held while a grading runs programs as nobody: RLIMIT_NPROC counts all
/// of nobody's processes, so a fork bomb of one grading would starve a
/// grading that relies on it.
static AS_NOBODY: Mutex<()> = Mutex::new(());

fn nobody_lock() -> std::sync::MutexGuard<'static, ()> {
    AS_NOBODY.lock().unwrap_or_else(|e| e.into_inner())
}

/// The whole class graded once, shared by the tests.
fn whole() -> &'static (PathBuf, Graded) {
    static WHOLE: OnceLock<(PathBuf, Graded)> = OnceLock::new();
    WHOLE.get_or_init(|| {
        let _nobody = nobody_lock();
        let dir = scratch("whole");
        let out = dir.join("out");
        let graded = guarded("whole", &dir, &grade_args(&out));
        assert_eq!(graded.status, Some(0), "softgl grade failed:\n{}", graded.stderr);
        (out, graded)
    })
}

/// The frames of an animated GIF or APNG, decoded.
fn animation_frames(path: &Path) -> Vec<compare::RgbaImage> {
    use image::AnimationDecoder;
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let frames = if path.extension().is_some_and(|e| e == "gif") {
        image::codecs::gif::GifDecoder::new(file).unwrap().into_frames()
    } else {
        let png = image::codecs::png::PngDecoder::new(file).unwrap();
        assert!(png.is_apng().unwrap(), "{} is animated", path.display());
        png.apng().unwrap().into_frames()
    };
    frames
        .collect_frames()
        .unwrap()
        .into_iter()
        .map(image::Frame::into_buffer)
        .collect()
}

fn results(out: &Path) -> Vec<serde_json::Value> {
    let text = std::fs::read_to_string(out.join("results.json")).unwrap();
    serde_json::from_str::<serde_json::Value>(&text)
        .unwrap()
        .as_array()
        .expect("results.json is a list")
        .clone()
}

#[test]
fn each_submission_gets_its_status() {
    let (out, graded) = whole();
    let by_name: BTreeMap<String, serde_json::Value> = results(out)
        .into_iter()
        .map(|e| (e["submission"].as_str().unwrap().to_string(), e))
        .collect();
    let status = |name: &str| by_name[name]["status"].as_str().unwrap().to_string();
    let expected = [
        ("correct.c", "match"),
        ("folder_ok", "match"),
        ("make_ok", "match"),
        ("wrong_colour.c", "differs"),
        ("not_compiling.c", "compile-error"),
        // the compiler runs within the limits too: out of memory
        ("compiler_hog.c", "compile-error"),
        ("segfault.c", "crash"),
        ("loops_forever.c", "timeout"),
        ("never_draws.c", "no-frame"),
        // fork fails at the cap and the bomb keeps trying until killed
        ("fork_bomb.c", "timeout"),
        // malloc fails at the address-space cap; memset(NULL) then segfaults
        ("memory_hog.c", "crash"),
    ];
    assert_eq!(by_name.len(), expected.len(), "{by_name:?}");
    for (name, want) in expected {
        assert_eq!(status(name), want, "{name}: {}", by_name[name]);
    }
    // the metrics: the match is exact, the wrong colour is far off
    assert_eq!(by_name["correct.c"]["bad"].as_f64(), Some(0.0));
    assert_eq!(by_name["correct.c"]["max"].as_u64(), Some(0));
    let wrong = &by_name["wrong_colour.c"];
    assert!(wrong["bad"].as_f64().unwrap() > 0.2, "{wrong}");
    assert_eq!(wrong["max"].as_u64(), Some(255), "{wrong}");
    // frames, heat maps and logs exist where the results say
    for e in by_name.values() {
        for key in ["frames", "heat_maps"] {
            for f in e[key].as_array().unwrap() {
                assert!(out.join(f.as_str().unwrap()).is_file(), "{e}");
            }
        }
        assert!(out.join(e["compile_log"].as_str().unwrap()).is_file(), "{e}");
    }
    assert_eq!(by_name["wrong_colour.c"]["heat_maps"].as_array().unwrap().len(), 1);
    // --sheet: a contact sheet per run that drew
    let sheet = by_name["correct.c"]["sheet"].as_str().expect("a sheet");
    assert!(out.join(sheet).is_file());
    // --animation gif: both presented frames (red, then green after `g`),
    // the last one as the frame compared
    let gif = out.join(by_name["correct.c"]["animation"].as_str().expect("an animation"));
    let frames = animation_frames(&gif);
    assert_eq!(frames.len(), 2, "one frame per presented frame");
    let last = compare::read_image(&out.join(by_name["correct.c"]["frames"][0].as_str().unwrap())).unwrap();
    let m = compare::compare(&last, &frames[1], compare::Options::default()).unwrap();
    assert!(
        m.max_diff <= 8,
        "the GIF's last frame is the last PNG (palette rounding aside): {m:?}"
    );
    let first = compare::compare(&last, &frames[0], compare::Options::default()).unwrap();
    assert!(first.max_diff > 200, "the first frame is still red");
    assert!(by_name["never_draws.c"]["animation"].is_null());
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        html.contains("<a class=\"animation\" href=\"submissions/correct.c/animation.gif\""),
        "the report links the animation"
    );
    assert!(html.contains("href=\"reference/animation.gif\""), "and the reference's");
    let hog_log =
        std::fs::read_to_string(out.join(by_name["compiler_hog.c"]["compile_log"].as_str().unwrap())).unwrap();
    assert!(hog_log.contains("out of memory"), "{hog_log}");
    // the Makefile was used: its own link line is in the compile log
    let make_log = std::fs::read_to_string(out.join(by_name["make_ok"]["compile_log"].as_str().unwrap())).unwrap();
    assert!(make_log.contains("-o hw1 main.o"), "{make_log}");
    assert!(
        std::fs::read_to_string(out.join(by_name["not_compiling.c"]["compile_log"].as_str().unwrap()))
            .unwrap()
            .contains("error"),
    );
    let run_log = std::fs::read_to_string(out.join(by_name["correct.c"]["run_log"].as_str().unwrap())).unwrap();
    assert!(
        run_log.contains("softgl --check"),
        "the misuse report is in the run log: {run_log}"
    );
    // the CSV has the same rows
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + expected.len(), "{csv}");
    assert!(csv.lines().any(|l| l.starts_with("wrong_colour.c,differs,")), "{csv}");
    // nothing of any run is left running
    assert!(
        graded.leftover.is_empty(),
        "processes left behind: {:?}",
        graded.leftover
    );
}

#[test]
fn the_fork_bomb_stays_within_its_process_cap() {
    let (out, graded) = whole();
    let bomb = results(out)
        .into_iter()
        .find(|e| e["submission"] == "fork_bomb.c")
        .unwrap();
    if graded.stderr.contains("pids cgroup") {
        let peak = bomb["processes_peak"].as_u64().expect("the cgroup counts processes");
        assert!(peak <= PROCESSES, "the fork bomb had {peak} processes, cap {PROCESSES}");
        // it did try: more than the one process it started as
        assert!(peak > 1, "peak {peak}");
    } else {
        // no cgroup: RLIMIT_NPROC, as nobody when root
        assert!(graded.stderr.contains("RLIMIT_NPROC"), "{}", graded.stderr);
    }
}

#[test]
fn the_report_loads_in_chromium_with_a_row_per_submission() {
    let (out, _) = whole();
    let page = out.join("index.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "the page needs no network"
    );
    let dir = scratch("chromium");
    // sorted by the largest difference, descending, through the page's own script
    let url = format!("file://{}#sort=-max", page.display());
    let profile = dir.join("profile");
    let mut cmd = Command::new("chromium");
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--no-first-run",
        "--enable-logging=stderr",
        "--v=0",
        &format!("--user-data-dir={}", profile.display()),
        "--dump-dom",
        &url,
    ])
    .stdin(Stdio::null())
    .stdout(std::fs::File::create(dir.join("dom.html")).unwrap())
    .stderr(std::fs::File::create(dir.join("chromium.txt")).unwrap());
    let mut child = match cmd.spawn() {
        Ok(c) => c,
        Err(e) => panic!("cannot start chromium ({e}): install it with apt-get install -y chromium"),
    };
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        assert!(start.elapsed() < Duration::from_secs(90), "chromium did not finish");
        std::thread::sleep(Duration::from_millis(50));
    }
    let dom = std::fs::read_to_string(dir.join("dom.html")).unwrap();
    let log = std::fs::read_to_string(dir.join("chromium.txt")).unwrap();
    assert!(!log.contains("Uncaught"), "a JavaScript error:\n{log}");
    assert!(
        dom.contains("data-ready=\"yes\""),
        "the script did not run to its end:\n{log}"
    );
    assert!(dom.contains("data-sorted=\"-max\""), "the script did not sort");
    let rows: Vec<&str> = dom.split("<tr class=\"submission\"").skip(1).collect();
    assert_eq!(rows.len(), submissions().len(), "one row per submission");
    // the wrong colour (max 255) comes first, rows without a max last
    assert!(rows[0].contains("data-submission=\"wrong_colour.c\""), "{}", rows[0]);
    assert!(rows.last().unwrap().contains("data-max=\"\""));
    // thumbnails are embedded: the reference's once, each row's own
    assert!(dom.contains("data:image/png;base64,"));
    assert!(rows[0].matches("<img").count() >= 2, "frame and heat map: {}", rows[0]);
}

#[test]
fn an_apng_has_every_presented_frame_beside_the_compared_pngs() {
    let dir = scratch("apng");
    let out = dir.join("out");
    let correct = class_dir().join("class/correct.c");
    let args: Vec<String> = [
        "grade",
        "--reference",
        &class_dir().join("solution.c").to_string_lossy(),
        "--events",
        "key:g",
        "--frames",
        "all",
        "--animation",
        "apng",
        "--timeout",
        "10",
        "--out",
        &out.to_string_lossy(),
        &correct.to_string_lossy(),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let graded = {
        let _nobody = nobody_lock();
        guarded("apng", &dir, &args)
    };
    assert_eq!(graded.status, Some(0), "softgl grade failed:\n{}", graded.stderr);
    let entry = results(&out).remove(0);
    assert_eq!(entry["status"], "match", "{entry}");
    let pngs = entry["frames"].as_array().unwrap();
    assert_eq!(pngs.len(), 2, "{entry}");
    // lossless: each APNG frame is its PNG, pixel for pixel
    let apng = out.join(entry["animation"].as_str().expect("an animation"));
    let frames = animation_frames(&apng);
    assert_eq!(frames.len(), pngs.len(), "one frame per presented frame");
    for (png, frame) in pngs.iter().zip(&frames) {
        let want = compare::read_image(&out.join(png.as_str().unwrap())).unwrap();
        assert_eq!(&want, frame, "{png}");
    }
    assert_ne!(frames[0], frames[1], "the key press changed the picture");
    let settings: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("grading.json")).unwrap()).unwrap();
    assert_eq!(settings["animation"], "apng");
    assert!(out.join(settings["reference_animation"].as_str().unwrap()).is_file());
}

#[test]
fn shards_merged_equal_one_grading() {
    let (whole_out, _) = whole();
    let dir = scratch("shards");
    let _nobody = nobody_lock();
    let mut shard_outs = Vec::new();
    for i in 1..=2 {
        let out = dir.join(format!("shard{i}"));
        let mut args = grade_args(&out);
        args.insert(1, "--shard".into());
        args.insert(2, format!("{i}/2"));
        let graded = guarded(&format!("shard{i}"), &dir, &args);
        assert_eq!(graded.status, Some(0), "{}", graded.stderr);
        shard_outs.push(out);
    }
    // the shards split the class
    let n1 = results(&shard_outs[0]).len();
    let n2 = results(&shard_outs[1]).len();
    assert_eq!(n1 + n2, submissions().len());
    assert!(n1 > 0 && n2 > 0);
    let merged = dir.join("merged");
    let mut args = vec!["grade".to_string(), "--merge".to_string()];
    args.extend(shard_outs.iter().map(|p| p.to_string_lossy().into_owned()));
    args.extend(["--out".to_string(), merged.to_string_lossy().into_owned()]);
    let graded = guarded("merge", &dir, &args);
    assert_eq!(graded.status, Some(0), "{}", graded.stderr);
    // the same results, table and page as the whole grading (the process
    // peaks aside, which count a fork bomb racing its own cap)
    let strip = |mut v: Vec<serde_json::Value>| {
        for e in &mut v {
            e.as_object_mut().unwrap().remove("processes_peak");
        }
        v
    };
    assert_eq!(strip(results(&merged)), strip(results(whole_out)));
    for file in ["results.csv", "grading.json"] {
        assert_eq!(
            std::fs::read_to_string(merged.join(file)).unwrap(),
            std::fs::read_to_string(whole_out.join(file)).unwrap(),
            "{file}"
        );
    }
    // the page too, but for the logs shown in it: they are the compiler's
    // and the programs' own words, which may vary (cc1 says how much it had
    // allocated when it ran out of memory)
    let page = |dir: &Path| without_logs(&std::fs::read_to_string(dir.join("index.html")).unwrap());
    assert_eq!(page(&merged), page(whole_out));
    for e in results(&merged) {
        for f in e["frames"].as_array().unwrap() {
            assert!(merged.join(f.as_str().unwrap()).is_file(), "{e}");
        }
    }
}

/// The page with the text of every `<pre>` (the logs) left out.
fn without_logs(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(start) = rest.find("<pre>") {
        out.push_str(&rest[..start + 5]);
        rest = &rest[start..];
        rest = rest.find("</pre>").map_or("", |end| &rest[end..]);
    }
    out.push_str(rest);
    out
}

#[test]
fn bad_command_lines_are_refused() {
    let dir = scratch("usage");
    let g = guarded("usage1", &dir, &["grade".into(), "x.c".into()]);
    assert_eq!(g.status, Some(2), "{}", g.stderr);
    assert!(g.stderr.contains("--reference"), "{}", g.stderr);
    let g = guarded(
        "usage2",
        &dir,
        &[
            "grade".into(),
            "--shard".into(),
            "3/2".into(),
            "--reference".into(),
            "a.c".into(),
            "b.c".into(),
        ],
    );
    assert_eq!(g.status, Some(2), "{}", g.stderr);
    let g = guarded(
        "usage3",
        &dir,
        &[
            "grade".into(),
            "--merge".into(),
            dir.join("none").to_string_lossy().into(),
        ],
    );
    assert_eq!(g.status, Some(2), "{}", g.stderr);
}

/// Without a writable cgroup (here: softgl running as nobody, who cannot
/// write the cgroup tree) the fork bomb is held by RLIMIT_NPROC instead.
/// Only where the test runs as root, which can start softgl as nobody.
#[test]
fn without_a_cgroup_rlimit_nproc_holds_the_fork_bomb() {
    if !std::fs::read_to_string("/proc/self/status")
        .unwrap()
        .lines()
        .any(|l| l.starts_with("Uid:") && l.split_whitespace().nth(1) == Some("0"))
    {
        eprintln!("not root: softgl cannot be started as nobody here; skipped");
        return;
    }
    let dir = scratch("nobody");
    let _nobody = nobody_lock();
    std::os::unix::fs::chown(&dir, Some(65534), Some(65534)).unwrap();
    let out = dir.join("out");
    let class = class_dir().join("class");
    let args: Vec<String> = [
        "grade",
        "--reference",
        &class_dir().join("solution.c").to_string_lossy(),
        "--events",
        "key:g",
        "--timeout",
        "3",
        "--processes",
        &PROCESSES.to_string(),
        "--out",
        &out.to_string_lossy(),
        &class.join("fork_bomb.c").to_string_lossy(),
        &class.join("correct.c").to_string_lossy(),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let prefix = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"];
    let graded = guarded_as("nobody", &dir, &prefix, &args);
    assert_eq!(graded.status, Some(0), "{}", graded.stderr);
    assert!(graded.stderr.contains("by RLIMIT_NPROC"), "{}", graded.stderr);
    let statuses: Vec<(String, String)> = results(&out)
        .iter()
        .map(|e| {
            (
                e["submission"].as_str().unwrap().into(),
                e["status"].as_str().unwrap().into(),
            )
        })
        .collect();
    assert_eq!(
        statuses,
        [
            ("correct.c".into(), "match".into()),
            ("fork_bomb.c".into(), "timeout".into())
        ]
    );
    assert!(
        graded.leftover.is_empty(),
        "processes left behind: {:?}",
        graded.leftover
    );
}
