//! Gives the one softgl library the names C programs link and load it by.
//!
//! cargo builds `libsoftgl.so`. Here it gets the soname `libGL.so.1` (so a
//! program linked with `-lGL -lGLU -lglut` records one dependency, on
//! `libGL.so.1`), and `<profile>/lib/` gets one symlink per library name that
//! programs link against (`libGL.so`, ...) or that already-built binaries ask
//! the loader for (`libGL.so.1`, `libglut.so.3.12`, ...). All of them point
//! at `../libsoftgl.so`, so the loader maps the library once whichever names
//! a binary asks for.

use std::path::PathBuf;

/// Every file name a program may link or load softgl by.
const LIBRARY_NAMES: &[&str] = &[
    "libGL.so",
    "libGL.so.1",
    "libGLU.so",
    "libGLU.so.1",
    "libglut.so",
    "libglut.so.3",
    "libglut.so.3.12",
    "libOSMesa.so",
    "libOSMesa.so.8",
];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");

    // OUT_DIR is <profile>/build/softgl-<hash>/out.
    let out_dir = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let Some(profile_dir) = out_dir.ancestors().nth(3) else {
        return;
    };
    let lib_dir = profile_dir.join("lib");
    if let Err(e) = std::fs::create_dir_all(&lib_dir) {
        println!("cargo:warning=cannot create {}: {e}", lib_dir.display());
        return;
    }
    for name in LIBRARY_NAMES {
        let link = lib_dir.join(name);
        let _ = std::fs::remove_file(&link);
        if let Err(e) = std::os::unix::fs::symlink("../libsoftgl.so", &link) {
            println!("cargo:warning=cannot link {}: {e}", link.display());
        }
    }
}
