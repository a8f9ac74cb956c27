//! Running one benchmark process and measuring it: its output, its wall
//! time from start to exit, and its peak memory (the maximum resident set
//! size the kernel reports for it through wait4).
//!
//! The standard library's `Child::wait` does not give the child's resource
//! usage, so the child is waited for here with `waitid`/`wait4` directly:
//! the only `unsafe` of the benchmark runner, kept to these few calls.

use std::io::Read;
use std::process::{Command, Stdio};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

/// What a finished (or killed) run gave.
pub struct Measured {
    pub stdout: String,
    pub stderr: String,
    /// Exit code, or `None` when a signal ended it.
    pub code: Option<i32>,
    pub signal: Option<i32>,
    /// From spawn to exit.
    pub wall: Duration,
    /// Peak resident set size in KiB (`ru_maxrss`).
    pub max_rss_kib: u64,
    /// User plus system CPU time of the process (every thread).
    pub cpu: Duration,
    pub timed_out: bool,
}

impl Measured {
    pub fn success(&self) -> bool {
        self.code == Some(0) && !self.timed_out
    }

    /// Why a run failed, in a few words and its last lines of stderr.
    pub fn failure(&self) -> String {
        let how = if self.timed_out {
            "timed out".to_string()
        } else if let Some(s) = self.signal {
            format!("killed by signal {s}")
        } else {
            format!("exit status {}", self.code.unwrap_or(-1))
        };
        let tail: Vec<&str> = self.stderr.lines().rev().take(5).collect();
        let tail: Vec<&str> = tail.into_iter().rev().collect();
        if tail.is_empty() {
            how
        } else {
            format!("{how}: {}", tail.join(" | "))
        }
    }
}

/// Waits (without reaping) until process `pid` has exited.
fn wait_for_exit(pid: libc::pid_t) -> std::io::Result<()> {
    loop {
        // SAFETY: `info` is a plain C struct that waitid fills in; zeroed is a
        // valid value for it, and it lives across the call.
        let mut info: libc::siginfo_t = unsafe { std::mem::zeroed() };
        // SAFETY: waits for our own child `pid`; WNOWAIT leaves it unreaped,
        // so the pid stays ours until `reap` below.
        let r = unsafe { libc::waitid(libc::P_PID, pid as libc::id_t, &mut info, libc::WEXITED | libc::WNOWAIT) };
        if r == 0 {
            return Ok(());
        }
        let e = std::io::Error::last_os_error();
        if e.kind() != std::io::ErrorKind::Interrupted {
            return Err(e);
        }
    }
}

/// Reaps the exited process `pid`: its wait status and resource usage.
fn reap(pid: libc::pid_t) -> std::io::Result<(libc::c_int, libc::rusage)> {
    loop {
        let mut status: libc::c_int = 0;
        // SAFETY: `usage` is a plain C struct that wait4 fills in; zeroed is a
        // valid value for it.
        let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
        // SAFETY: `pid` is our exited, unreaped child; both out-pointers point
        // at live locals.
        let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
        if r == pid {
            return Ok((status, usage));
        }
        let e = std::io::Error::last_os_error();
        if e.kind() != std::io::ErrorKind::Interrupted {
            return Err(e);
        }
    }
}

/// Sends SIGKILL to `pid`.
fn kill(pid: libc::pid_t) {
    // SAFETY: called only while `pid` is our unreaped child (see `run`), so
    // it cannot name another process.
    unsafe {
        libc::kill(pid, libc::SIGKILL);
    }
}

fn timeval(t: libc::timeval) -> Duration {
    Duration::from_secs(u64::try_from(t.tv_sec).unwrap_or(0))
        + Duration::from_micros(u64::try_from(t.tv_usec).unwrap_or(0))
}

/// Runs `cmd` to the end (killing it after `timeout`), capturing its output.
pub fn run(mut cmd: Command, timeout: Duration) -> std::io::Result<Measured> {
    cmd.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::piped());
    let start = Instant::now();
    let mut child = cmd.spawn()?;
    let pid = child.id() as libc::pid_t;
    let mut out = child.stdout.take().expect("stdout is piped");
    let mut err = child.stderr.take().expect("stderr is piped");
    let out_thread = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let err_thread = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });

    // The watchdog kills the child when the time is up, but only while it
    // has not exited: `exited` is set under the lock before the child is
    // reaped, so a kill never reaches a recycled pid.
    let state = Arc::new((Mutex::new((false, false)), Condvar::new())); // (exited, killed)
    let watchdog = {
        let state = Arc::clone(&state);
        std::thread::spawn(move || {
            let (lock, cv) = &*state;
            let guard = lock.lock().unwrap_or_else(|e| e.into_inner());
            let (mut guard, result) = cv
                .wait_timeout_while(guard, timeout, |(exited, _)| !*exited)
                .unwrap_or_else(|e| e.into_inner());
            if result.timed_out() && !guard.0 {
                kill(pid);
                guard.1 = true;
            }
        })
    };
    let waited = wait_for_exit(pid);
    let wall = start.elapsed();
    let killed = {
        let (lock, cv) = &*state;
        let mut guard = lock.lock().unwrap_or_else(|e| e.into_inner());
        guard.0 = true;
        cv.notify_all();
        guard.1
    };
    let _ = watchdog.join();
    waited?;
    let (status, usage) = reap(pid)?;
    // the Child would otherwise try to reap a process that is gone
    drop(child);
    let stdout = out_thread.join().unwrap_or_default();
    let stderr = err_thread.join().unwrap_or_default();
    let (code, signal) = if libc::WIFEXITED(status) {
        (Some(libc::WEXITSTATUS(status)), None)
    } else if libc::WIFSIGNALED(status) {
        (None, Some(libc::WTERMSIG(status)))
    } else {
        (None, None)
    };
    Ok(Measured {
        stdout,
        stderr,
        code,
        signal,
        wall,
        max_rss_kib: u64::try_from(usage.ru_maxrss).unwrap_or(0),
        cpu: timeval(usage.ru_utime) + timeval(usage.ru_stime),
        timed_out: killed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measures_output_status_and_memory() {
        let mut cmd = Command::new("sh");
        cmd.args(["-c", "echo hello; echo oops >&2; exit 3"]);
        let m = run(cmd, Duration::from_secs(10)).unwrap();
        assert_eq!(m.stdout, "hello\n");
        assert_eq!(m.stderr, "oops\n");
        assert_eq!(m.code, Some(3));
        assert!(!m.success() && !m.timed_out);
        assert!(m.max_rss_kib > 0);
        assert!(m.failure().contains("exit status 3: oops"), "{}", m.failure());
    }

    #[test]
    fn a_run_past_its_time_is_killed() {
        let mut cmd = Command::new("sleep");
        cmd.arg("30");
        let m = run(cmd, Duration::from_millis(200)).unwrap();
        assert!(m.timed_out);
        assert_eq!(m.signal, Some(libc::SIGKILL));
        assert!(m.wall < Duration::from_secs(10));
    }
}
