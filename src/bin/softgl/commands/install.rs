//! `softgl install --prefix DIR`: softgl laid out as a system library is,
//! so that programs build with pkg-config and the tool runs from anywhere.

use std::path::{Path, PathBuf};

use crate::args::{Arg, Args};
use crate::error::{Failure, Result};
use crate::locate::{self, Install};

pub const HELP: &str = "\
usage: softgl install --prefix DIR

Copies softgl into DIR:
  DIR/bin/softgl                  this tool
  DIR/lib/libsoftgl.so            the library, and beside it one relative
                                  link per name programs link or load it by
                                  (libGL.so, libGL.so.1, libGLU.so.1,
                                  libglut.so.3, libOSMesa.so.8, ...)
  DIR/include/GL/                 gl.h, glu.h, glut.h, freeglut*.h, osmesa.h
  DIR/lib/pkgconfig/              gl.pc, glu.pc, glut.pc, osmesa.pc, whose
                                  Libs carry -Wl,-rpath,DIR/lib
Then, from any folder:
  cc prog.c $(PKG_CONFIG_PATH=DIR/lib/pkgconfig pkg-config --cflags --libs glut glu gl) -lm
  ./a.out                         # loads softgl from DIR/lib, writes a.out.png
  DIR/bin/softgl run prog.c       # finds DIR/lib and DIR/include by itself
The links are relative, so a copy of DIR (cp -a) keeps them; the .pc files
name DIR itself (run install again for another prefix). Files already in
DIR are replaced.
";

/// The pkg-config modules: file stem, library, what it is.
const MODULES: [(&str, &str, &str); 4] = [
    ("gl", "GL", "OpenGL 1.x"),
    ("glu", "GLU", "the OpenGL Utility library"),
    ("glut", "glut", "a headless GLUT (freeglut's API)"),
    ("osmesa", "OSMesa", "the OSMesa off-screen API"),
];

pub fn main(mut args: Args) -> Result<i32> {
    let mut prefix: Option<PathBuf> = None;
    while let Some(arg) = args.next_arg()? {
        match arg {
            Arg::Option(name) if name == "-h" || name == "--help" => {
                print!("{HELP}");
                return Ok(0);
            }
            Arg::Option(name) if name == "--prefix" => prefix = Some(PathBuf::from(args.value(&name)?)),
            Arg::Option(name) => {
                return Err(Failure::usage(format!(
                    "unknown option {name} for softgl install (see softgl install --help)"
                )));
            }
            Arg::Positional(p) => {
                return Err(Failure::usage(format!(
                    "unexpected `{}`: give the folder as --prefix DIR",
                    p.to_string_lossy()
                )));
            }
            Arg::Rest => {
                return Err(Failure::usage("softgl install takes no -- arguments"));
            }
        }
    }
    let prefix = prefix.ok_or_else(|| Failure::usage("softgl install needs --prefix DIR"))?;
    let install = Install::locate()?;
    let headers = install.include.clone().ok_or_else(|| {
        Failure::setup("softgl's headers (include/GL/gl.h) are not there; build softgl from its source tree first")
    })?;
    let prefix = make_dir(&prefix).and_then(|()| canonical(&prefix))?;
    let installed = lay_out(&install.libdir, &headers.join("GL"), &prefix)?;
    println!(
        "installed softgl {} into {}:",
        env!("CARGO_PKG_VERSION"),
        prefix.display()
    );
    for line in installed {
        println!("  {line}");
    }
    println!(
        "build with: cc prog.c $(PKG_CONFIG_PATH={}/lib/pkgconfig pkg-config --cflags --libs glut glu gl) -lm",
        prefix.display()
    );
    Ok(0)
}

/// Copies everything; returns one line per part installed.
fn lay_out(libdir: &Path, gl_headers: &Path, prefix: &Path) -> Result<Vec<String>> {
    let bin = prefix.join("bin");
    let lib = prefix.join("lib");
    let include = prefix.join("include").join("GL");
    let pkgconfig = lib.join("pkgconfig");
    for dir in [&bin, &lib, &include, &pkgconfig] {
        make_dir(dir)?;
    }
    let mut done = Vec::new();

    let exe = std::env::current_exe()
        .and_then(std::fs::canonicalize)
        .map_err(|e| Failure::setup(format!("cannot find the softgl executable itself: {e}")))?;
    copy(&exe, &bin.join("softgl"))?;
    done.push(format!("{}", bin.join("softgl").display()));

    let (library, names) = locate::library_and_names(libdir)?;
    const FILE: &str = "libsoftgl.so";
    copy(&library, &lib.join(FILE))?;
    let names: Vec<String> = names.into_iter().filter(|n| n != FILE).collect();
    for name in &names {
        let link = lib.join(name);
        if link.symlink_metadata().is_ok() {
            std::fs::remove_file(&link).map_err(|e| io_failure(&link, e))?;
        }
        // relative: the tree can be copied or moved as a whole
        std::os::unix::fs::symlink(FILE, &link).map_err(|e| io_failure(&link, e))?;
    }
    done.push(format!("{} and links {}", lib.join(FILE).display(), names.join(" ")));

    let mut headers: Vec<PathBuf> = std::fs::read_dir(gl_headers)
        .map_err(|e| io_failure(gl_headers, e))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "h"))
        .collect();
    headers.sort();
    for h in &headers {
        copy(h, &include.join(h.file_name().expect("read_dir entries have names")))?;
    }
    let shown: Vec<String> = headers
        .iter()
        .filter_map(|h| h.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    done.push(format!("{}/ {}", include.display(), shown.join(" ")));

    for (stem, library, what) in MODULES {
        let path = pkgconfig.join(format!("{stem}.pc"));
        std::fs::write(&path, pc_file(prefix, stem, library, what)).map_err(|e| io_failure(&path, e))?;
    }
    done.push(format!("{}/ gl.pc glu.pc glut.pc osmesa.pc", pkgconfig.display()));
    Ok(done)
}

/// A pkg-config file; `Libs` has the run path, so that programs find softgl
/// in the prefix without LD_LIBRARY_PATH.
fn pc_file(prefix: &Path, stem: &str, library: &str, what: &str) -> String {
    format!(
        "prefix={}\nlibdir=${{prefix}}/lib\nincludedir=${{prefix}}/include\n\n\
         Name: {stem}\nDescription: softgl: {what}, in software\nVersion: {}\n\
         Libs: -L${{libdir}} -Wl,-rpath,${{libdir}} -l{library}\nCflags: -I${{includedir}}\n",
        prefix.display(),
        env!("CARGO_PKG_VERSION")
    )
}

fn make_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| io_failure(dir, e))
}

fn canonical(dir: &Path) -> Result<PathBuf> {
    std::fs::canonicalize(dir).map_err(|e| io_failure(dir, e))
}

/// Copies a file over whatever is at `to` (a file being run or mapped is
/// replaced, not overwritten in place: the new one goes next to it first).
fn copy(from: &Path, to: &Path) -> Result<()> {
    if canonical(to).is_ok_and(|t| canonical(from).is_ok_and(|f| f == t)) {
        return Ok(());
    }
    let tmp = to.with_extension("softgl-install-tmp");
    std::fs::copy(from, &tmp).map_err(|e| io_failure(&tmp, e))?;
    std::fs::rename(&tmp, to).map_err(|e| io_failure(to, e))
}

fn io_failure(path: &Path, e: std::io::Error) -> Failure {
    Failure::setup(format!("cannot install {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pc_files_carry_the_run_path() {
        let pc = pc_file(Path::new("/opt/softgl"), "glut", "glut", "x");
        assert!(pc.starts_with("prefix=/opt/softgl\n"), "{pc}");
        assert!(pc.contains("\nName: glut\n"), "{pc}");
        assert!(pc.contains("\nLibs: -L${libdir} -Wl,-rpath,${libdir} -lglut\n"), "{pc}");
        assert!(pc.contains("\nCflags: -I${includedir}\n"), "{pc}");
    }
}
