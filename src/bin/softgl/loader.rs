//! Which GL libraries a binary loads, asked of the dynamic loader itself
//! (`ld.so --list`, which never runs the program).
//!
//! A program built for softgl by hand from another folder (`-L` and
//! `-Wl,-rpath` relative to a source tree that is not there) silently loads
//! the system's libGL, which then fails with "failed to open display"; one
//! linked with a DT_RPATH to the system folder loads the system's libraries
//! even with softgl first on LD_LIBRARY_PATH. Both are told here.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The x86-64 dynamic loader.
const LOADER: &str = "/lib64/ld-linux-x86-64.so.2";

/// The library names that are softgl when softgl is loaded.
const GL_LIBRARIES: [&str; 4] = ["libGL.so", "libGLU.so", "libglut.so", "libOSMesa.so"];

/// A GL library the loader resolved: its name and where it found it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Loaded {
    pub name: String,
    pub path: PathBuf,
}

/// The GL libraries `exe` loads with LD_LIBRARY_PATH set to `library_path`
/// (or unset); `None` when it is not a dynamic executable or the loader
/// cannot tell.
pub fn gl_libraries(exe: &Path, library_path: Option<&OsStr>) -> Option<Vec<Loaded>> {
    if !is_elf(exe) || !Path::new(LOADER).exists() {
        return None;
    }
    let mut cmd = Command::new(LOADER);
    cmd.arg("--list").arg(exe).stdin(Stdio::null()).stderr(Stdio::null());
    cmd.env_remove("LD_PRELOAD");
    match library_path {
        Some(p) => cmd.env("LD_LIBRARY_PATH", p),
        None => cmd.env_remove("LD_LIBRARY_PATH"),
    };
    let out = cmd.output().ok()?;
    if !out.status.success() {
        return None;
    }
    Some(parse_list(&String::from_utf8_lossy(&out.stdout)))
}

/// `\tlibGL.so.1 => /usr/lib/x86_64-linux-gnu/libGL.so.1 (0x...)` lines.
fn parse_list(text: &str) -> Vec<Loaded> {
    let mut found = Vec::new();
    for line in text.lines() {
        let Some((name, rest)) = line.trim().split_once(" => ") else {
            continue;
        };
        if !GL_LIBRARIES.iter().any(|l| name.starts_with(l)) {
            continue;
        }
        let path = rest.rsplit_once(" (").map_or(rest, |(p, _)| p).trim();
        if path.starts_with('/') {
            found.push(Loaded {
                name: name.to_string(),
                path: PathBuf::from(path),
            });
        }
    }
    found
}

/// The libraries of `loaded` that are not softgl's library.
pub fn not_softgl(loaded: &[Loaded], libdir: &Path) -> Vec<Loaded> {
    let softgl = std::fs::canonicalize(libdir.join("libGL.so.1")).ok();
    loaded
        .iter()
        .filter(|l| std::fs::canonicalize(&l.path).ok() != softgl)
        .cloned()
        .collect()
}

/// `libGL.so.1 (/usr/lib/x86_64-linux-gnu/libGL.so.1)`, ...
pub fn describe(loaded: &[Loaded]) -> String {
    loaded
        .iter()
        .map(|l| format!("{} ({})", l.name, l.path.display()))
        .collect::<Vec<_>>()
        .join(", ")
}

fn is_elf(path: &Path) -> bool {
    use std::io::Read;
    let mut magic = [0u8; 4];
    std::fs::File::open(path)
        .and_then(|mut f| f.read_exact(&mut magic))
        .is_ok_and(|()| magic == *b"\x7fELF")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loader_lists_are_read() {
        let text = "\tlinux-vdso.so.1 (0x00007ffd)\n\
                    \tlibGL.so.1 => /usr/lib/x86_64-linux-gnu/libGL.so.1 (0x00007f)\n\
                    \tlibglut.so.3 => not found\n\
                    \tlibm.so.6 => /lib/x86_64-linux-gnu/libm.so.6 (0x00007f)\n";
        assert_eq!(
            parse_list(text),
            vec![Loaded {
                name: "libGL.so.1".into(),
                path: PathBuf::from("/usr/lib/x86_64-linux-gnu/libGL.so.1"),
            }]
        );
    }
}
