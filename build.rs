//! Gives the one softgl library the names C programs link and load it by.
//!
//! cargo builds `libsoftgl.so`. Here it gets the soname `libGL.so.1` (so a
//! program linked with `-lGL -lGLU -lglut` records one dependency, on
//! `libGL.so.1`), and `<profile>/lib/` gets one symlink per library name that
//! programs link against (`libGL.so`, ...) or that already-built binaries ask
//! the loader for (`libGL.so.1`, `libglut.so.3.12`, ...). All of them point
//! at `../deps/libsoftgl.so` (the file both `cargo build` and `cargo test`
//! write), so the loader maps the library once whichever names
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
    println!("cargo:rerun-if-changed=src/ffi");
    println!("cargo:rerun-if-changed=src/gl/api/functions.txt");
    let exports = write_procs_table();
    write_stand_ins(&exports);
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");
    // References from the library to its own exported functions (the
    // GetProcAddress table takes the address of every one: 950 of its 1040
    // symbol relocations) are bound at link time instead of looked up by
    // name at every start. Not `-Bsymbolic`: that marks the library
    // DT_SYMBOLIC, and glibc's dlsym(RTLD_DEFAULT) called from such a
    // library searches the library itself first, so GLU and GLUT would no
    // longer find a preloaded Mesa's GL and OSMesa first.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-Bsymbolic-functions");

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
        if let Err(e) = std::os::unix::fs::symlink("../deps/libsoftgl.so", &link) {
            println!("cargo:warning=cannot link {}: {e}", link.display());
        }
    }
}

/// Writes `$OUT_DIR/procs_table.rs`: every `extern "C"` function defined in
/// `src/ffi/`, by name, for the GetProcAddress entry points.
fn write_procs_table() -> Vec<(String, String)> {
    let mut entries = Vec::new();
    collect_exports(std::path::Path::new("src/ffi"), "crate::ffi", &mut entries);
    entries.sort();
    entries.dedup_by(|a, b| a.0 == b.0);
    let mut out = String::from("fn exported_functions() -> Vec<(&'static str, usize)> {\n    vec![\n");
    for (name, path) in &entries {
        out.push_str(&format!(
            "        (\"{name}\", {path}::{name} as *const () as usize),\n"
        ));
    }
    out.push_str("    ]\n}\n");
    let dest = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("procs_table.rs");
    std::fs::write(dest, out).expect("OUT_DIR is writable");
    entries
}

/// Writes `$OUT_DIR/stand_ins.rs`: for every GL function of
/// `src/gl/api/functions.txt` that softgl does not export, a stand-in that
/// says so (see `src/ffi/stand_ins.rs`); and the names of the exports that
/// are themselves stand-ins (those of `src/ffi/gl/unimplemented.rs`).
fn write_stand_ins(exports: &[(String, String)]) {
    let list = std::fs::read_to_string("src/gl/api/functions.txt").expect("src/gl/api/functions.txt is readable");
    let exported: std::collections::HashSet<&str> = exports.iter().map(|e| e.0.as_str()).collect();
    let mut missing: Vec<&str> = list
        .lines()
        .filter(|l| l.starts_with("gl"))
        .filter(|n| !exported.contains(n))
        .collect();
    missing.sort_unstable();
    missing.dedup();
    let mut out = String::new();
    for name in &missing {
        out.push_str(&format!(
            "extern \"C\" fn stand_in_{name}() -> usize {{\n    not_implemented(\"{name}\")\n}}\n"
        ));
    }
    out.push_str("fn stand_in_table() -> Vec<(&'static str, usize)> {\n    vec![\n");
    for name in &missing {
        out.push_str(&format!(
            "        (\"{name}\", stand_in_{name} as *const () as usize),\n"
        ));
    }
    out.push_str("    ]\n}\n");
    out.push_str("/// The exports of `src/ffi/gl/unimplemented.rs`.\npub const UNIMPLEMENTED_EXPORTS: &[&str] = &[\n");
    for (name, module) in exports {
        if module == "crate::ffi::gl::unimplemented" {
            out.push_str(&format!("    \"{name}\",\n"));
        }
    }
    out.push_str("];\n");
    let dest = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("stand_ins.rs");
    std::fs::write(dest, out).expect("OUT_DIR is writable");
}

fn collect_exports(dir: &std::path::Path, module: &str, out: &mut Vec<(String, String)>) {
    let Ok(read) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<_> = read.flatten().map(|e| e.path()).collect();
    paths.sort();
    for path in paths {
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default()
            .to_string();
        if path.is_dir() {
            collect_exports(&path, &format!("{module}::{stem}"), out);
            continue;
        }
        if path.extension().and_then(|e| e.to_str()) != Some("rs") {
            continue;
        }
        let module = if stem == "mod" {
            module.to_string()
        } else {
            format!("{module}::{stem}")
        };
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        let mut exported = false;
        for line in text.lines() {
            let line = line.trim();
            if line == "#[unsafe(no_mangle)]" {
                exported = true;
                continue;
            }
            // Other attributes (`#[allow(...)]`) and comments may stand
            // between `#[unsafe(no_mangle)]` and the function.
            if exported && (line.starts_with("#[") || line.starts_with("//")) {
                continue;
            }
            if exported {
                for prefix in ["pub extern \"C\" fn ", "pub unsafe extern \"C\" fn "] {
                    if let Some(rest) = line.strip_prefix(prefix) {
                        let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                        out.push((name, module.clone()));
                    }
                }
                exported = false;
            }
        }
    }
}
