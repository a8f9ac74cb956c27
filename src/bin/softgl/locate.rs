//! Where softgl's libraries and headers are.
//!
//! The libdir is `<folder of the softgl executable>/lib` (build.rs fills it
//! with libGL.so.1 & co.), the headers are `<crate root>/include`; both can be
//! overridden with SOFTGL_LIBDIR and SOFTGL_INCLUDE.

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

fn default_libdir() -> Result<PathBuf> {
    let exe = std::env::current_exe().map_err(|e| {
        Failure::setup(format!(
            "cannot find the softgl executable itself: {e}; set SOFTGL_LIBDIR"
        ))
    })?;
    let dir = exe.parent().unwrap_or(Path::new("/"));
    Ok(dir.join("lib"))
}

fn default_include() -> PathBuf {
    Path::new(CRATE_ROOT).join("include")
}

/// SOFTGL_INCLUDE when set (used as given); otherwise `<crate root>/include`
/// once it holds `GL/gl.h`; otherwise none (the system's `/usr/include/GL`).
fn include_dir() -> Option<PathBuf> {
    if let Some(dir) = std::env::var_os("SOFTGL_INCLUDE").filter(|d| !d.is_empty()) {
        return Some(PathBuf::from(dir));
    }
    let dir = default_include();
    dir.join("GL").join("gl.h").is_file().then_some(dir)
}
