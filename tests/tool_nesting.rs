//! `softgl cc` as $CC of itself: `CC="softgl cc" softgl cc`, `make
//! CC="softgl cc"`, and a wrapper in between. Each run is contained by the
//! test itself, so that a regression can never fork without bound: the
//! command runs in its own process group, which is killed as soon as it holds
//! more than [`MAX_PROCESSES`] processes or runs longer than [`TIMEOUT`].

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const SOFTGL: &str = env!("CARGO_BIN_EXE_softgl");

/// More processes than a working `softgl cc` ever needs (softgl, a wrapper,
/// softgl, gcc and its cc1/as/collect2/ld, make).
const MAX_PROCESSES: usize = 24;
const TIMEOUT: Duration = Duration::from_secs(60);

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("softgl-nesttest-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write_script(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    std::fs::set_permissions(&path, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    path
}

/// The processes whose process group is `group`.
fn processes_in_group(group: u32) -> Vec<u32> {
    let mut found = Vec::new();
    let Ok(entries) = std::fs::read_dir("/proc") else {
        return found;
    };
    for entry in entries.flatten() {
        let Some(pid) = entry.file_name().to_str().and_then(|n| n.parse::<u32>().ok()) else {
            continue;
        };
        let Ok(stat) = std::fs::read_to_string(entry.path().join("stat")) else {
            continue;
        };
        // pid (comm) state ppid pgrp ...; comm may hold spaces and parentheses
        let Some(after) = stat.rsplit_once(')').map(|(_, rest)| rest) else {
            continue;
        };
        let fields: Vec<&str> = after.split_whitespace().collect();
        if fields.get(2).and_then(|g| g.parse::<u32>().ok()) == Some(group) {
            found.push(pid);
        }
    }
    found
}

struct Contained {
    status: Option<i32>,
    stdout: String,
    stderr: String,
    /// The most processes seen in the group at once.
    peak: usize,
    /// Why the group was killed, if it was.
    killed: Option<String>,
}

/// Runs `cmd` in a new process group under the caps above.
fn run_contained(mut cmd: Command, dir: &Path) -> Contained {
    use std::os::unix::process::CommandExt;
    let out_path = dir.join("stdout.txt");
    let err_path = dir.join("stderr.txt");
    cmd.process_group(0)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out_path).unwrap())
        .stderr(std::fs::File::create(&err_path).unwrap());
    let mut child = cmd.spawn().unwrap();
    let group = child.id();
    let start = Instant::now();
    let mut peak = 0;
    let mut killed = None;
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status.code();
        }
        let n = processes_in_group(group).len();
        peak = peak.max(n);
        let why = if n > MAX_PROCESSES {
            Some(format!("{n} processes at once"))
        } else if start.elapsed() > TIMEOUT {
            Some(format!("still running after {TIMEOUT:?}"))
        } else {
            None
        };
        if let Some(why) = why {
            let _ = Command::new("kill")
                .args(["-KILL", "--", &format!("-{group}")])
                .status();
            let _ = child.wait();
            killed = Some(why);
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Contained {
        status,
        stdout: std::fs::read_to_string(&out_path).unwrap_or_default(),
        stderr: std::fs::read_to_string(&err_path).unwrap_or_default(),
        peak,
        killed,
    }
}

fn softgl(args: &[&str]) -> Command {
    let mut cmd = Command::new(SOFTGL);
    cmd.args(args)
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .env_remove("SOFTGL_TOOL_DEPTH");
    cmd
}

#[test]
fn cc_with_itself_as_cc_runs_the_real_compiler() {
    let dir = scratch("self");
    // a gcc in front of the real one that records how deep it was started
    let bin = dir.join("bin");
    std::fs::create_dir(&bin).unwrap();
    let log = dir.join("gcc-depth.txt");
    write_script(
        &bin,
        "gcc",
        &format!(
            "#!/bin/sh\necho \"${{SOFTGL_TOOL_DEPTH:-unset}}\" >> '{}'\nexec /usr/bin/gcc \"$@\"\n",
            log.display()
        ),
    );
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default());
    let mut cmd = softgl(&["cc", "--version"]);
    cmd.env("CC", format!("{SOFTGL} cc")).env("PATH", &path);
    let r = run_contained(cmd, &dir);
    assert_eq!(r.killed, None, "softgl cc ran itself (peak {} processes)", r.peak);
    assert_eq!(r.status, Some(0), "{}", r.stderr);
    assert!(r.stdout.contains("gcc"), "{}", r.stdout);
    // softgl skipped the $CC that is itself: gcc was its own child
    assert_eq!(std::fs::read_to_string(&log).unwrap(), "1\n");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_wrapper_that_runs_softgl_cc_again_ends() {
    let dir = scratch("wrapper");
    // `CC="ccache softgl cc"`-like: a wrapper that runs `softgl cc`, counting
    // its calls and refusing past 5 (the test's own cap)
    let count = dir.join("count.txt");
    let wrapper = write_script(
        &dir,
        "wrap",
        &format!(
            "#!/bin/sh\nn=$(cat '{c}' 2>/dev/null || echo 0)\nn=$((n+1))\necho $n > '{c}'\n\
             [ $n -le 5 ] || exit 99\nexec '{SOFTGL}' cc \"$@\"\n",
            c = count.display()
        ),
    );
    let mut cmd = softgl(&["cc", "--version"]);
    cmd.env("CC", &wrapper);
    let r = run_contained(cmd, &dir);
    assert_eq!(r.killed, None);
    assert_eq!(r.status, Some(0), "{}", r.stderr);
    assert_eq!(std::fs::read_to_string(&count).unwrap().trim(), "1");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn make_with_cc_softgl_cc_builds() {
    let dir = scratch("make");
    std::fs::write(
        dir.join("hello.c"),
        "#include <GL/gl.h>\nint main(void) { return GL_TRIANGLES == 4 ? 0 : 1; }\n",
    )
    .unwrap();
    std::fs::write(dir.join("Makefile"), "hello: hello.o\n\t$(CC) -o hello hello.o -lGL\n").unwrap();
    let mut cmd = Command::new("make");
    cmd.arg("-C")
        .arg(&dir)
        .arg(format!("CC={SOFTGL} cc"))
        .env_remove("SOFTGL_TOOL_DEPTH");
    let r = run_contained(cmd, &dir);
    assert_eq!(r.killed, None);
    assert_eq!(r.status, Some(0), "{}{}", r.stdout, r.stderr);
    let hello = dir.join("hello");
    assert!(Command::new(&hello).status().unwrap().success());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn nesting_past_the_cap_is_refused() {
    let dir = scratch("cap");
    for command in [&["cc", "--version"][..], &["run", "x.c"], &["--version"]] {
        let mut cmd = softgl(command);
        cmd.env("SOFTGL_TOOL_DEPTH", "4");
        let r = run_contained(cmd, &dir);
        assert_eq!(r.status, Some(4), "{command:?}: {}", r.stderr);
        assert!(r.stderr.contains("levels deep"), "{}", r.stderr);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
