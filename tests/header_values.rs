//! softgl's headers must say what the system's Mesa, GLU and freeglut
//! headers say: every enumerant the same value, every typedef the same size
//! and signedness, every function the same prototype. A C program prints
//! the values under each header set; a second one declares each system
//! prototype after including softgl's header, so any mismatch is a
//! "conflicting types" compile error.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("softgl-header-values-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn require_system_header(h: &str) {
    assert!(
        Path::new("/usr/include/GL").join(h).exists(),
        "/usr/include/GL/{h} is missing: apt-get install libgl1-mesa-dev libglu1-mesa-dev libosmesa6-dev freeglut3-dev"
    );
}

/// `#define NAME value` names in one of softgl's headers.
fn defined_names(header: &str, prefix: &str) -> Vec<String> {
    let text = std::fs::read_to_string(root().join("include/GL").join(header)).unwrap();
    text.lines()
        .filter_map(|l| l.strip_prefix("#define "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|n| n.starts_with(prefix) && !n.ends_with("_H") && !n.starts_with("__"))
        .map(str::to_string)
        .collect()
}

fn compile_and_run(src: &str, name: &str, include: Option<&Path>) -> String {
    let c = scratch(&format!("{name}.c"));
    let exe = scratch(name);
    std::fs::write(&c, src).unwrap();
    let mut cmd = Command::new("cc");
    cmd.arg("-w");
    if let Some(i) = include {
        cmd.arg(format!("-I{}", i.display()));
    }
    let out = cmd
        .arg(&c)
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("a C compiler (cc) is needed");
    assert!(
        out.status.success(),
        "compiling {name} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&exe).output().unwrap();
    assert!(run.status.success());
    String::from_utf8(run.stdout).unwrap()
}

fn values_program(includes: &[&str], names: &[String]) -> String {
    let mut s = String::from("#include <stdio.h>\n");
    for i in includes {
        s.push_str(&format!("#include <GL/{i}>\n"));
    }
    s.push_str("int main(void) {\n");
    for n in names {
        if n.starts_with("GLUT_BITMAP_") || n == "GLUT_STROKE_ROMAN" || n == "GLUT_STROKE_MONO_ROMAN" {
            // Font handles are addresses of library symbols: only their presence is compared.
            s.push_str(&format!(
                "#ifdef {n}\n  printf(\"{n} defined\\n\");\n#else\n  printf(\"{n} missing\\n\");\n#endif\n"
            ));
        } else if n == "GLU_TESS_MAX_COORD" {
            s.push_str(&format!(
                "#ifdef {n}\n  printf(\"{n} %g\\n\", (double)({n}));\n#else\n  printf(\"{n} missing\\n\");\n#endif\n"
            ));
        } else {
            s.push_str(&format!(
                "#ifdef {n}\n  printf(\"{n} %lld\\n\", (long long)({n}));\n#else\n  printf(\"{n} missing\\n\");\n#endif\n"
            ));
        }
    }
    for t in [
        "GLenum",
        "GLboolean",
        "GLbitfield",
        "GLbyte",
        "GLshort",
        "GLint",
        "GLubyte",
        "GLushort",
        "GLuint",
        "GLsizei",
        "GLfloat",
        "GLclampf",
        "GLdouble",
        "GLclampd",
    ] {
        s.push_str(&format!(
            "  printf(\"{t} %zu %d\\n\", sizeof({t}), ({t})-1 < ({t})0);\n"
        ));
    }
    s.push_str("  printf(\"GLvoid %zu\\n\", sizeof(GLvoid *));\n  return 0;\n}\n");
    s
}

fn parse(out: &str) -> BTreeMap<String, String> {
    out.lines()
        .filter_map(|l| l.split_once(' '))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn enumerants_and_typedefs_match_the_system_headers() {
    for h in ["gl.h", "glu.h", "osmesa.h", "freeglut.h"] {
        require_system_header(h);
    }
    let mut names = defined_names("gl.h", "GL_");
    names.extend(defined_names("glut.h", "GLUT_"));
    names.extend(defined_names("glut.h", "FREEGLUT"));
    names.extend(defined_names("glext.h", "GL_"));
    names.extend(defined_names("glu.h", "GLU_"));
    names.extend(defined_names("osmesa.h", "OSMESA_"));
    assert!(names.len() > 1000, "only {} names found", names.len());
    let includes = ["gl.h", "glu.h", "osmesa.h", "freeglut.h"];
    let prog = values_program(&includes, &names);
    let ours = parse(&compile_and_run(&prog, "values-softgl", Some(&root().join("include"))));
    let theirs = parse(&compile_and_run(&prog, "values-system", None));
    let mut wrong = Vec::new();
    for (k, v) in &ours {
        match theirs.get(k) {
            Some(t) if t == v => {}
            Some(t) if t == "missing" => wrong.push(format!("{k}: softgl {v}, not in the system headers")),
            Some(t) => wrong.push(format!("{k}: softgl {v}, system {t}")),
            None => wrong.push(format!("{k}: not printed for the system headers")),
        }
    }
    assert!(wrong.is_empty(), "{} mismatches:\n{}", wrong.len(), wrong.join("\n"));
}

/// `GLAPI ret GLAPIENTRY name(params);` declarations of a system header
/// (freeglut's say FGAPI and FGAPIENTRY).
fn system_prototypes(header: &str, stop_at: Option<&str>) -> Vec<(String, String)> {
    let text = std::fs::read_to_string(Path::new("/usr/include/GL").join(header)).unwrap();
    let text = text.replace("FGAPIENTRY", "GLAPIENTRY").replace("FGAPI ", "GLAPI ");
    let text = match stop_at.and_then(|s| text.find(s)) {
        Some(i) => &text[..i],
        None => &text[..],
    };
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("GLAPI ") {
        rest = &rest[i + 6..];
        let Some(end) = rest.find(';') else { break };
        let decl = rest[..end].split_whitespace().collect::<Vec<_>>().join(" ");
        rest = &rest[end..];
        if decl.contains('#') || !decl.contains("GLAPIENTRY") {
            continue;
        }
        let name = decl
            .split("GLAPIENTRY")
            .nth(1)
            .and_then(|s| s.trim().split('(').next())
            .map(|s| s.trim().to_string())
            .unwrap_or_default();
        // freeglut's __glut*WithExit exist on Windows only.
        if !name.is_empty() && !name.starts_with("__") {
            out.push((name, decl));
        }
    }
    out
}

#[test]
fn prototypes_match_the_system_headers() {
    for h in [
        "gl.h",
        "glu.h",
        "osmesa.h",
        "freeglut_std.h",
        "freeglut_ext.h",
        "freeglut_ucall.h",
    ] {
        require_system_header(h);
    }
    let mut decls = system_prototypes("gl.h", Some("#ifndef GL_MESA_packed_depth_stencil"));
    decls.extend(system_prototypes("glu.h", None));
    decls.extend(system_prototypes("osmesa.h", None));
    decls.extend(system_prototypes("freeglut_std.h", None));
    decls.extend(system_prototypes("freeglut_ext.h", None));
    decls.extend(system_prototypes("freeglut_ucall.h", None));
    assert!(decls.len() > 400, "only {} prototypes found", decls.len());
    let mut src =
        String::from("#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n#include <GL/freeglut.h>\n");
    src.push_str("#include <GL/freeglut_ucall.h>\n");
    src.push_str("#undef GLAPI\n#define GLAPI extern\n");
    for (_, d) in &decls {
        src.push_str(d);
        src.push_str(";\n");
    }
    // Every function must also exist in softgl's header set: take its address.
    src.push_str("int main(void) {\n  void *p;\n");
    for (n, _) in &decls {
        src.push_str(&format!("  p = (void *){n}; (void)p;\n"));
    }
    src.push_str("  return 0;\n}\n");
    let c = scratch("protos.c");
    std::fs::write(&c, &src).unwrap();
    let out = Command::new("cc")
        .arg("-c")
        .arg("-Werror=implicit-function-declaration")
        .arg(format!("-I{}", root().join("include").display()))
        .arg(&c)
        .arg("-o")
        .arg(scratch("protos.o"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "prototype mismatch:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// freeglut's header includes <stdlib.h> "to get the prototype for exit()", and course programs
/// (the Red Book's clip.c among them) call exit() having included only <GL/glut.h>: with a compiler
/// that makes implicit declarations errors (GCC 14) they must still compile against softgl.
#[test]
fn glut_h_declares_exit_as_freeglut_does() {
    require_system_header("freeglut_std.h");
    let system = std::fs::read_to_string("/usr/include/GL/freeglut_std.h").unwrap();
    assert!(
        system.contains("#include <stdlib.h>"),
        "the system freeglut_std.h no longer includes <stdlib.h>"
    );
    let c = scratch("exit_only_glut.c");
    std::fs::write(
        &c,
        "#include <GL/glut.h>\nvoid quit(unsigned char key, int x, int y) { if (key == 27) exit(0); }\n",
    )
    .unwrap();
    let out = Command::new("cc")
        .arg("-c")
        .arg("-Werror=implicit-function-declaration")
        .arg(format!("-I{}", root().join("include").display()))
        .arg(&c)
        .arg("-o")
        .arg(scratch("exit_only_glut.o"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "exit() undeclared after <GL/glut.h>:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn every_declared_function_is_exported() {
    // softgl's libdir (target/<profile>/lib) links to the library this test run built.
    let profile = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .to_path_buf();
    let lib = profile.join("lib/libGL.so");
    assert!(lib.exists(), "{} is missing", lib.display());
    let nm = Command::new("nm")
        .arg("-D")
        .arg("--defined-only")
        .arg(&lib)
        .output()
        .expect("nm (binutils) is needed");
    let syms = String::from_utf8_lossy(&nm.stdout).to_string();
    let exported: std::collections::BTreeSet<&str> = syms.lines().filter_map(|l| l.split_whitespace().nth(2)).collect();
    let mut missing = Vec::new();
    for h in ["gl.h", "glext.h", "glu.h", "osmesa.h", "glut.h"] {
        let text = std::fs::read_to_string(root().join("include/GL").join(h)).unwrap();
        for line in text.lines() {
            let line = line.trim_start();
            if let Some(open) = line.find('(') {
                let head = &line[..open];
                if head.contains("typedef") || head.starts_with('#') || !head.contains(' ') {
                    continue;
                }
                let name = head.rsplit([' ', '*']).next().unwrap_or("");
                if (name.starts_with("gl") || name.starts_with("OSMesa")) && !exported.contains(name) {
                    missing.push(name.to_string());
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "declared but not exported by {}: {missing:?}",
        lib.display()
    );
}

/// The names of the functions softgl's `glext.h` declares (under
/// `GL_GLEXT_PROTOTYPES`).
fn glext_declared_functions() -> std::collections::BTreeSet<String> {
    let text = std::fs::read_to_string(root().join("include/GL/glext.h")).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.contains("typedef"))
        .filter_map(|l| l.split('(').next())
        .filter_map(|head| head.rsplit([' ', '*']).next())
        .filter(|n| n.starts_with("gl"))
        .map(str::to_string)
        .collect()
}

/// The text of one `#ifndef NAME` ... `#endif /* NAME */` block of the
/// system glext.h (a version's or an extension's).
fn system_glext_block(text: &str, name: &str) -> Option<String> {
    let start = text.find(&format!("#ifndef {name}\n"))?;
    let end = text[start..].find(&format!("#endif /* {name} */"))?;
    Some(text[start..start + end].to_string())
}

/// glext.h carries, for every extension softgl lists that the system glext.h
/// knows, its `#ifdef` macro, its enumerants, and the system's prototypes and
/// `PFNGL*PROC` types of its functions (and those of GL 1.4 and 1.5), with the same types.
#[test]
fn glext_h_has_the_listed_extensions_macros_and_prototypes() {
    require_system_header("glext.h");
    let system = std::fs::read_to_string("/usr/include/GL/glext.h").unwrap();
    // Parsed as the other headers' prototypes are: `APIENTRY` is glext.h's
    // spelling of `GLAPIENTRY`.
    let system_named = system
        .replace("APIENTRY gl", "GLAPIENTRY gl")
        .replace("GLGLAPIENTRY", "GLAPIENTRY");
    let ours_gl = std::fs::read_to_string(root().join("include/GL/gl.h")).unwrap();
    let ours_glext = std::fs::read_to_string(root().join("include/GL/glext.h")).unwrap();
    let declared = glext_declared_functions();
    let mut wrong = Vec::new();
    let mut decls = Vec::new();
    let mut typedefs = Vec::new();
    let groups = ["GL_VERSION_1_4", "GL_VERSION_1_5"]
        .into_iter()
        .chain(softgl::gl::version::EXTENSIONS.iter().copied());
    for group in groups {
        let Some(block) = system_glext_block(&system_named, group) else {
            continue;
        };
        let define = format!("#define {group} 1\n");
        if !ours_gl.contains(&define) && !ours_glext.contains(&define) {
            wrong.push(format!("{group} is not defined"));
        }
        // Its enumerants (their values are compared above).
        for line in block.lines().filter(|l| l.starts_with("#define GL_")) {
            let name = line.split_whitespace().nth(1).unwrap_or("");
            let ours_define = format!("#define {name} ");
            if name != group && !ours_gl.contains(&ours_define) && !ours_glext.contains(&ours_define) {
                wrong.push(format!("{group}'s {name} is not defined"));
            }
        }
        let path = scratch(&format!("{group}.h"));
        std::fs::write(&path, &block).unwrap();
        for typedef in block
            .lines()
            .filter(|l| l.starts_with("typedef") && l.contains("PFNGL"))
        {
            let pfn = typedef
                .split("APIENTRYP ")
                .nth(1)
                .and_then(|s| s.split(')').next())
                .unwrap_or("");
            if !ours_glext.contains(&format!("(*{pfn})")) {
                wrong.push(format!("{group}'s {pfn} is not declared"));
            }
            typedefs.push(typedef.to_string());
        }
        for (name, decl) in system_prototypes(path.to_str().unwrap(), None) {
            if !declared.contains(&name) && !ours_gl.contains(&format!(" {name}(")) {
                wrong.push(format!("{group}'s {name} is not declared"));
            }
            decls.push(decl);
        }
    }
    // And the pointer types Mesa's gl.h has (GL 1.2, 1.3, ARB_multitexture).
    // (Those of the extensions after them are not softgl's.)
    let system_gl = std::fs::read_to_string("/usr/include/GL/gl.h").unwrap();
    let system_gl = system_gl.split("#ifndef GL_MESA_packed_depth_stencil").next().unwrap();
    for typedef in system_gl
        .lines()
        .filter(|l| l.starts_with("typedef") && l.contains("PFNGL"))
    {
        let pfn = typedef
            .split("APIENTRYP ")
            .nth(1)
            .and_then(|s| s.split(')').next())
            .unwrap_or("");
        if !ours_glext.contains(&format!("(*{pfn})")) {
            wrong.push(format!("gl.h's {pfn} is not declared"));
        }
        typedefs.push(typedef.to_string());
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(decls.len() > 150, "only {} prototypes found", decls.len());
    let mut src = String::from("#define GL_GLEXT_PROTOTYPES 1\n#include <GL/gl.h>\n#include <GL/glext.h>\n");
    src.push_str("#undef GLAPI\n#define GLAPI extern\n");
    for d in &decls {
        src.push_str(d);
        src.push_str(";\n");
    }
    // The same function-pointer types again: C11 allows a typedef repeated
    // with the same type, and a different one is an error.
    for t in &typedefs {
        src.push_str(t);
        src.push('\n');
    }
    let c = scratch("glext_protos.c");
    std::fs::write(&c, &src).unwrap();
    let out = Command::new("cc")
        .arg("-c")
        .arg("-std=gnu11")
        .arg(format!("-I{}", root().join("include").display()))
        .arg(&c)
        .arg("-o")
        .arg(scratch("glext_protos.o"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "glext.h prototype mismatch:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
