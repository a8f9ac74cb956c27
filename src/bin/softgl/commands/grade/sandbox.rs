//! Running one untrusted program (a student's submission) so that it cannot
//! hurt the machine or the other runs: limits on CPU time, address space,
//! file size and the number of processes, a wall-clock timeout, and every
//! process it leaves behind killed afterwards.
//!
//! The limits are set by a small helper, `softgl __sandbox`, which the tool
//! starts in place of the program: it joins the run's pids cgroup, sets its
//! rlimits and then execs the program (as `nobody` when softgl runs as root).
//! Doing it in the helper, before the exec, leaves no moment in which the
//! program runs unlimited.
//!
//! The number of processes: `RLIMIT_NPROC` does not apply to root, so when
//! the machine has a writable pids cgroup (v1 `/sys/fs/cgroup/pids` or a v2
//! hierarchy with the pids controller) each run gets its own group with
//! `pids.max`; without one, runs as root drop to `nobody`, where
//! `RLIMIT_NPROC` applies again. It counts all the user's processes, so it is
//! set to the number the user has when the run starts plus the limit.

use std::ffi::OsString;
use std::fs::File;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

use nix::sys::resource::{Resource, setrlimit};
use nix::sys::signal::{Signal, kill, killpg};
use nix::unistd::Pid;

use crate::args::{Arg, Args};
use crate::error::{Failure, Result};

/// The limits of one run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// CPU seconds (RLIMIT_CPU); SIGXCPU at this, SIGKILL a second later.
    pub cpu_seconds: u64,
    /// Address space in bytes (RLIMIT_AS).
    pub memory: u64,
    /// Largest file the program may write, in bytes (RLIMIT_FSIZE); this
    /// also bounds its log.
    pub file_size: u64,
    /// Processes and threads at once (pids.max, or RLIMIT_NPROC).
    pub processes: u64,
}

pub const MIB: u64 = 1024 * 1024;

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            cpu_seconds: 10,
            memory: 2048 * MIB,
            file_size: 64 * MIB,
            processes: 64,
        }
    }
}

/// The unprivileged user runs drop to when softgl runs as root.
#[derive(Clone, Copy, Debug)]
struct User {
    uid: u32,
    gid: u32,
}

/// How runs are contained on this machine; made once per `softgl grade`.
pub struct Sandbox {
    limits: Limits,
    /// softgl itself, which runs the `__sandbox` helper.
    helper: PathBuf,
    /// This grading's own pids cgroup; each run gets a child group in it.
    cgroup: Option<PathBuf>,
    user: Option<User>,
}

/// How a contained run ended.
pub struct Ran {
    /// `None` when the wall-clock timeout killed it.
    pub status: Option<ExitStatus>,
    /// The most processes the run had at once (from the pids cgroup).
    pub processes_peak: Option<u64>,
}

impl Sandbox {
    /// Finds a pids cgroup to use and whether to drop to `nobody`.
    pub fn new(limits: Limits) -> Result<Sandbox> {
        let helper =
            std::env::current_exe().map_err(|e| Failure::setup(format!("cannot find the softgl executable: {e}")))?;
        let root = nix::unistd::geteuid().is_root();
        let cgroup = make_cgroup();
        let user = if root {
            let nobody = nix::unistd::User::from_name("nobody").ok().flatten();
            Some(nobody.map_or(User { uid: 65534, gid: 65534 }, |u| User {
                uid: u.uid.as_raw(),
                gid: u.gid.as_raw(),
            }))
        } else {
            None
        };
        Ok(Sandbox {
            limits,
            helper,
            cgroup,
            user,
        })
    }

    /// One line for the log: which mechanism limits what.
    pub fn describe(&self) -> String {
        let l = &self.limits;
        let processes = match &self.cgroup {
            Some(dir) => format!("at most {} processes by the pids cgroup {}", l.processes, dir.display()),
            None => format!(
                "at most {} processes more than the user has by RLIMIT_NPROC",
                l.processes
            ),
        };
        let user = match self.user {
            Some(u) => format!(", run as uid {} gid {} (nobody)", u.uid, u.gid),
            None => String::new(),
        };
        format!(
            "each run: {} s CPU, {} MiB address space, {} MiB per file, {processes}{user}",
            l.cpu_seconds,
            l.memory / MIB,
            l.file_size / MIB
        )
    }

    /// Lets the run's user write into `dir` (it runs as `nobody` under root).
    pub fn hand_over(&self, dir: &Path) -> std::io::Result<()> {
        if let Some(u) = self.user {
            std::os::unix::fs::chown(dir, Some(u.uid), Some(u.gid))?;
        }
        Ok(())
    }

    /// Runs `program` in `cwd` with `env` added, output to `log`, within the
    /// limits and `timeout`; every process of the run is gone on return.
    pub fn run(
        &self,
        program: &Path,
        args: &[OsString],
        env: &[(String, OsString)],
        cwd: &Path,
        log: &Path,
        timeout: Duration,
    ) -> std::io::Result<Ran> {
        let group = match &self.cgroup {
            Some(parent) => Some(make_run_group(parent, self.limits.processes)?),
            None => None,
        };
        let out = File::create(log)?;
        let err = out.try_clone()?;
        let mut cmd = Command::new(&self.helper);
        cmd.arg("__sandbox");
        let l = &self.limits;
        cmd.arg(format!("--cpu={}", l.cpu_seconds))
            .arg(format!("--memory={}", l.memory))
            .arg(format!("--file-size={}", l.file_size));
        match &group {
            Some(g) => {
                cmd.arg("--cgroup").arg(g);
            }
            None => {
                cmd.arg(format!("--processes={}", l.processes));
            }
        }
        if let Some(u) = self.user {
            cmd.arg(format!("--uid={}", u.uid)).arg(format!("--gid={}", u.gid));
        }
        cmd.arg("--").arg(program).args(args);
        cmd.envs(env.iter().map(|(k, v)| (k, v)))
            .current_dir(cwd)
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            // its own process group, so that what it forks can be killed
            // even without a cgroup
            .process_group(0);
        let mut child = cmd.spawn()?;
        let pgid = Pid::from_raw(child.id() as i32);
        let start = Instant::now();
        let status = loop {
            if let Some(status) = child.try_wait()? {
                break Some(status);
            }
            if start.elapsed() >= timeout {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        // what the program left running (background children) goes too;
        // again until none is left, in case one was forking meanwhile
        for _ in 0..100 {
            if killpg(pgid, Signal::SIGKILL).is_err() {
                break;
            }
            std::thread::sleep(Duration::from_millis(5));
        }
        let processes_peak = group.as_deref().and_then(|g| {
            empty_group(g);
            let peak = std::fs::read_to_string(g.join("pids.peak"))
                .ok()
                .and_then(|s| s.trim().parse().ok());
            let _ = std::fs::remove_dir(g);
            peak
        });
        Ok(Ran { status, processes_peak })
    }
}

impl Drop for Sandbox {
    fn drop(&mut self) {
        if let Some(dir) = &self.cgroup {
            let _ = std::fs::remove_dir(dir);
        }
    }
}

/// A group for this grading inside the pids cgroup softgl itself is in (so
/// that limits already on softgl still hold), or `None` when there is no
/// writable one (not root, no cgroups, a read-only mount).
fn make_cgroup() -> Option<PathBuf> {
    let name = format!("softgl-grade-{}", std::process::id());
    let own = std::fs::read_to_string("/proc/self/cgroup").unwrap_or_default();
    // cgroup v1: a line `N:pids:/path`, the hierarchy mounted on its own
    let v1 = Path::new("/sys/fs/cgroup/pids");
    if let Some(path) = own.lines().find_map(|l| l.split_once(":pids:").map(|(_, p)| p))
        && v1.join("cgroup.procs").exists()
    {
        let dir = v1.join(path.trim_start_matches('/')).join(&name);
        if std::fs::create_dir(&dir).is_ok() {
            return Some(dir);
        }
    }
    // cgroup v2: the line `0::/path`, in the unified hierarchy when it offers
    // pids. A v2 group with processes cannot have children with controllers,
    // so this only works where softgl runs in a group of its own making.
    let path = own.lines().find_map(|l| l.strip_prefix("0::"))?;
    for root in [Path::new("/sys/fs/cgroup"), Path::new("/sys/fs/cgroup/unified")] {
        let parent = root.join(path.trim_start_matches('/'));
        let controllers = std::fs::read_to_string(parent.join("cgroup.controllers")).unwrap_or_default();
        if !controllers.split_whitespace().any(|c| c == "pids") {
            continue;
        }
        let _ = std::fs::write(parent.join("cgroup.subtree_control"), "+pids");
        let dir = parent.join(&name);
        if std::fs::create_dir(&dir).is_err() {
            continue;
        }
        let _ = std::fs::write(dir.join("cgroup.subtree_control"), "+pids");
        let probe = dir.join("probe");
        let works = std::fs::create_dir(&probe).is_ok() && probe.join("pids.max").exists();
        let _ = std::fs::remove_dir(&probe);
        if works {
            return Some(dir);
        }
        let _ = std::fs::remove_dir(&dir);
    }
    None
}

/// A fresh child group of `parent` allowing `processes` tasks.
fn make_run_group(parent: &Path, processes: u64) -> std::io::Result<PathBuf> {
    static NEXT: AtomicU32 = AtomicU32::new(0);
    let dir = parent.join(format!("run-{}", NEXT.fetch_add(1, Ordering::Relaxed)));
    std::fs::create_dir(&dir)?;
    if let Err(e) = std::fs::write(dir.join("pids.max"), processes.to_string()) {
        let _ = std::fs::remove_dir(&dir);
        return Err(e);
    }
    Ok(dir)
}

/// Kills every process in the group until it is empty; processes may still
/// be forking while this runs, but pids.max bounds how many there can be.
fn empty_group(group: &Path) {
    for _ in 0..500 {
        let procs = std::fs::read_to_string(group.join("cgroup.procs")).unwrap_or_default();
        let pids: Vec<i32> = procs.split_whitespace().filter_map(|p| p.parse().ok()).collect();
        if pids.is_empty() {
            return;
        }
        for pid in pids {
            let _ = kill(Pid::from_raw(pid), Signal::SIGKILL);
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// The processes and threads user `uid` has, from /proc.
fn tasks_of(uid: u32) -> u64 {
    let Ok(dir) = std::fs::read_dir("/proc") else {
        return 0;
    };
    let mut tasks = 0;
    for entry in dir.flatten() {
        if !entry.file_name().to_string_lossy().bytes().all(|b| b.is_ascii_digit()) {
            continue;
        }
        let status = std::fs::read_to_string(entry.path().join("status")).unwrap_or_default();
        let field = |name: &str| {
            status
                .lines()
                .find_map(|l| l.strip_prefix(name))
                .and_then(|v| v.split_whitespace().next())
                .and_then(|v| v.parse::<u64>().ok())
        };
        if field("Uid:") == Some(u64::from(uid)) {
            tasks += field("Threads:").unwrap_or(1);
        }
    }
    tasks
}

/// `softgl __sandbox [limits] -- PROGRAM ARGS...`: join the cgroup, set the
/// limits, drop to the given user and become the program. Internal to
/// `softgl grade`; exits 126 when the limits cannot be set.
pub fn helper_main(mut args: Args) -> Result<i32> {
    let mut cgroup: Option<PathBuf> = None;
    let mut limits: Vec<(Resource, u64)> = vec![(Resource::RLIMIT_CORE, 0)];
    let mut uid: Option<u32> = None;
    let mut gid: Option<u32> = None;
    let mut command: Vec<OsString> = Vec::new();
    let mut processes: Option<u64> = None;
    let number = |name: &str, value: String| {
        value
            .parse::<u64>()
            .map_err(|_| Failure::usage(format!("__sandbox: bad {name} `{value}`")))
    };
    while let Some(arg) = args.next_arg()? {
        match arg {
            Arg::Option(name) => {
                let value = args.value(&name)?;
                match name.as_str() {
                    "--cgroup" => cgroup = Some(PathBuf::from(value)),
                    "--cpu" => limits.push((Resource::RLIMIT_CPU, number(&name, value)?)),
                    "--memory" => limits.push((Resource::RLIMIT_AS, number(&name, value)?)),
                    "--file-size" => limits.push((Resource::RLIMIT_FSIZE, number(&name, value)?)),
                    "--processes" => processes = Some(number(&name, value)?),
                    "--uid" => uid = Some(number(&name, value)? as u32),
                    "--gid" => gid = Some(number(&name, value)? as u32),
                    _ => return Err(Failure::usage(format!("__sandbox: unknown option {name}"))),
                }
            }
            Arg::Positional(_) => return Err(Failure::usage("__sandbox: the program goes after --")),
            Arg::Rest => command = args.rest(),
        }
    }
    let Some((program, program_args)) = command.split_first() else {
        return Err(Failure::usage("__sandbox: no program given"));
    };
    let refuse = |what: String| {
        eprintln!("softgl: sandbox: {what}; the program was not started");
        Ok(126)
    };
    if let Some(group) = &cgroup
        && let Err(e) = std::fs::write(group.join("cgroup.procs"), std::process::id().to_string())
    {
        return refuse(format!("cannot join the cgroup {}: {e}", group.display()));
    }
    // RLIMIT_NPROC counts every process and thread of the user, so the
    // run may have `processes` more than the user has now
    if let Some(n) = processes {
        let uid = uid.unwrap_or_else(|| nix::unistd::getuid().as_raw());
        limits.push((Resource::RLIMIT_NPROC, tasks_of(uid).saturating_add(n)));
    }
    for (resource, value) in limits {
        // CPU: SIGXCPU at the limit, SIGKILL a second later
        let hard = if resource == Resource::RLIMIT_CPU {
            value.saturating_add(1)
        } else {
            value
        };
        if let Err(e) = setrlimit(resource, value, hard) {
            return refuse(format!("cannot set {resource:?} to {value}: {e}"));
        }
    }
    let mut cmd = Command::new(program);
    cmd.args(program_args);
    if let Some(gid) = gid {
        cmd.gid(gid);
    }
    if let Some(uid) = uid {
        cmd.uid(uid);
    }
    // exec returns only when it failed
    let e = cmd.exec();
    refuse(format!("cannot start {}: {e}", Path::new(program).display()))
}
