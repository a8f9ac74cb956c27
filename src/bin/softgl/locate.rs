//! Where softgl's libraries and headers are.
//!
//! Two layouts are known, both found from the softgl executable itself:
//! the build tree (`target/<profile>/softgl`, with `lib/` beside it, filled
//! by build.rs, and the headers in `<crate root>/include`) and an installed
//! prefix (`PREFIX/bin/softgl`, `PREFIX/lib`, `PREFIX/include`, laid out by
//! `softgl install`). SOFTGL_LIBDIR and SOFTGL_INCLUDE override both.

use std::path::{Path, PathBuf};

use crate::error::{Failure, Result};

/// The crate root at build time: where `include/` and `examples_c/` are.
pub const CRATE_ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The library every program is linked and loaded against.
const PROBE_LIBRARY: &str = "libGL.so.1";

#[derive(Clone, Debug)]
pub struct Install {
    /// Folder with libGL.so(.1), libGLU.so, libglut.so... all being softgl.
    pub libdir: PathBuf,
    /// Folder holding `GL/gl.h` etc.; `None` means "use the system headers".
    pub include: Option<PathBuf>,
}

impl Install {
    /// Finds softgl's libdir and include folder, failing with advice when
    /// the libraries have not been built.
    pub fn locate() -> Result<Install> {
        let libdir = match std::env::var_os("SOFTGL_LIBDIR") {
            Some(dir) if !dir.is_empty() => PathBuf::from(dir),
            _ => default_libdir()?,
        };
        if !libdir.join(PROBE_LIBRARY).exists() {
            let how = if std::env::var_os("SOFTGL_LIBDIR").is_some_and(|d| !d.is_empty()) {
                "fix SOFTGL_LIBDIR or unset it".to_string()
            } else {
                format!("run `cargo build` in {CRATE_ROOT} first")
            };
            return Err(Failure::setup(format!(
                "softgl's libraries are missing ({} not found): {how}",
                libdir.join(PROBE_LIBRARY).display()
            )));
        }
        Ok(Install {
            libdir,
            include: include_dir(),
        })
    }

    /// `-I` for softgl's headers (nothing when the system headers are used).
    pub fn include_flags(&self) -> Vec<String> {
        match &self.include {
            Some(dir) => vec![format!("-I{}", dir.display())],
            None => Vec::new(),
        }
    }

    /// `-L` and the run path, so that `-lGL -lGLU -lglut` find softgl when
    /// linking and the program finds it again when it starts.
    pub fn link_flags(&self) -> Vec<String> {
        let dir = self.libdir.display();
        vec![format!("-L{dir}"), format!("-Wl,-rpath,{dir}")]
    }

    /// The note to print when softgl's own headers are not there yet.
    pub fn header_note(&self) -> Option<String> {
        match self.include {
            Some(_) => None,
            None => Some(format!(
                "softgl's headers ({}/GL/gl.h) are not there; compiling against the system headers",
                default_include().display()
            )),
        }
    }
}

/// The folder of the running softgl executable (links resolved, so that a
/// link to an installed softgl finds the prefix it points into).
fn exe_dir() -> Result<PathBuf> {
    let exe = std::env::current_exe().and_then(std::fs::canonicalize).map_err(|e| {
        Failure::setup(format!(
            "cannot find the softgl executable itself: {e}; set SOFTGL_LIBDIR"
        ))
    })?;
    Ok(exe.parent().unwrap_or(Path::new("/")).to_path_buf())
}

/// `<exe dir>/lib` (the build tree), else `<exe dir>/../lib` when that holds
/// softgl (an installed prefix).
fn default_libdir() -> Result<PathBuf> {
    let dir = exe_dir()?;
    let beside = dir.join("lib");
    let installed = dir.join("../lib");
    if !beside.join(PROBE_LIBRARY).exists() && installed.join(PROBE_LIBRARY).exists() {
        return Ok(normalize(&installed));
    }
    Ok(beside)
}

/// `<exe dir>/../include` of an installed prefix, else `<crate root>/include`.
fn default_include() -> PathBuf {
    if let Ok(dir) = exe_dir() {
        let installed = dir.join("../include");
        if installed.join("GL").join("gl.h").is_file() && dir.join("../lib").join(PROBE_LIBRARY).exists() {
            return normalize(&installed);
        }
    }
    Path::new(CRATE_ROOT).join("include")
}

/// `a/bin/../lib` → `a/lib` (the folders exist, so canonicalize can tell).
fn normalize(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

/// SOFTGL_INCLUDE when set (used as given); otherwise the default folder
/// once it holds `GL/gl.h`; otherwise none (the system's `/usr/include/GL`).
fn include_dir() -> Option<PathBuf> {
    if let Some(dir) = std::env::var_os("SOFTGL_INCLUDE").filter(|d| !d.is_empty()) {
        return Some(PathBuf::from(dir));
    }
    let dir = default_include();
    dir.join("GL").join("gl.h").is_file().then_some(dir)
}

/// The library file itself, and every name in the libdir that leads to it
/// (`libGL.so`, `libGL.so.1`, `libglut.so.3`, ...), sorted.
pub fn library_and_names(libdir: &Path) -> Result<(PathBuf, Vec<String>)> {
    let library = std::fs::canonicalize(libdir.join(PROBE_LIBRARY))
        .map_err(|e| Failure::setup(format!("cannot resolve {}: {e}", libdir.join(PROBE_LIBRARY).display())))?;
    let entries =
        std::fs::read_dir(libdir).map_err(|e| Failure::setup(format!("cannot read {}: {e}", libdir.display())))?;
    let mut names: Vec<String> = entries
        .flatten()
        .filter(|e| e.file_type().is_ok_and(|t| t.is_symlink()))
        .filter(|e| std::fs::canonicalize(e.path()).is_ok_and(|p| p == library))
        .filter_map(|e| e.file_name().into_string().ok())
        .collect();
    names.sort();
    Ok((library, names))
}
