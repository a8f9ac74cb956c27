//! Finding the C (or C++) compiler and building a program against softgl.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::error::{Failure, Result, exit};
use crate::locate::Install;

/// Which compiler a set of sources needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    C,
    Cxx,
}

impl Language {
    /// The compiler variable, the compilers tried after it, and the old
    /// standard retried when the compiler's default one fails (course code
    /// of the 1990s often needs implicit `int` and declarations).
    fn candidates(self) -> (&'static str, &'static [&'static str], &'static str) {
        match self {
            Language::C => ("CC", &["gcc", "cc"], "-std=gnu89"),
            Language::Cxx => ("CXX", &["g++", "c++"], "-std=gnu++98"),
        }
    }

    /// The language of a source file by its extension, `None` for anything
    /// else (objects, libraries, executables).
    pub fn of(path: &Path) -> Option<Language> {
        let name = path.file_name()?.to_str()?;
        let ext = name.rsplit_once('.')?.1;
        match ext {
            "c" => Some(Language::C),
            "cc" | "cpp" | "cxx" | "c++" | "C" => Some(Language::Cxx),
            _ => None,
        }
    }
}

/// A compiler command: the program and any words that came with it in
/// $CC (e.g. `CC="ccache gcc"`).
#[derive(Clone, Debug)]
pub struct Compiler {
    pub program: PathBuf,
    pub leading_args: Vec<String>,
}

impl Compiler {
    /// $CC (or $CXX) when set, else gcc, else cc (g++, c++), from PATH.
    ///
    /// A compiler that is softgl itself is never chosen: `make CC="softgl cc"`
    /// exports CC, and `softgl cc` running $CC would then run itself without
    /// end. Such a $CC is skipped, and so is $CC altogether when softgl runs
    /// the compiler for softgl (e.g. `CC="ccache softgl cc"`, whose inner
    /// `softgl cc` must not run ccache again).
    pub fn find(language: Language) -> Result<Compiler> {
        let (var, defaults, _) = language.candidates();
        let noun = match language {
            Language::C => "C compiler",
            Language::Cxx => "C++ compiler",
        };
        let value = std::env::var_os(var).and_then(|v| v.into_string().ok());
        if let Some(value) = value.filter(|_| crate::depth::current() == 0) {
            let mut words = value.split_whitespace().map(str::to_string);
            if let Some(first) = words.next() {
                match find_program(&first) {
                    Some(program) if is_this_tool(&program) => {}
                    Some(program) => {
                        return Ok(Compiler {
                            program,
                            leading_args: words.collect(),
                        });
                    }
                    None => {
                        return Err(Failure::setup(format!(
                            "the {noun} {var}={value} was not found; set {var} to an installed compiler or unset it"
                        )));
                    }
                }
            }
        }
        for name in defaults {
            if let Some(program) = find_program(name).filter(|p| !is_this_tool(p)) {
                return Ok(Compiler {
                    program,
                    leading_args: Vec::new(),
                });
            }
        }
        let package = match language {
            Language::C => "gcc",
            Language::Cxx => "g++",
        };
        Err(Failure::setup(format!(
            "no {noun} found (looked for ${var}, {} in PATH); install one (apt-get install {package}) or set {var}",
            defaults.join(" and ")
        )))
    }

    /// The compiler's command, marked as run by softgl (see `depth`).
    pub fn command(&self) -> Command {
        let mut cmd = Command::new(&self.program);
        cmd.args(&self.leading_args);
        crate::depth::mark_child(&mut cmd);
        cmd
    }

    /// How the compiler is shown in messages.
    pub fn name(&self) -> String {
        let mut s = self.program.display().to_string();
        for a in &self.leading_args {
            s.push(' ');
            s.push_str(a);
        }
        s
    }
}

/// What `build` needs to know.
pub struct BuildRequest<'a> {
    pub sources: &'a [PathBuf],
    pub output: &'a Path,
    /// Extra compiler words from `--cflags`.
    pub extra: &'a [String],
    pub verbose: bool,
}

/// A successful build.
pub struct Built {
    /// `Some("-std=gnu89")` when only the old standard compiled the sources.
    pub fallback_std: Option<&'static str>,
}

/// Compiles and links `sources` against softgl: `-w`, softgl's headers, the
/// sources' folder, `-L` + run path of the libdir and
/// `-lglut -lGLU -lGL -lm`. The compiler's default standard is tried
/// first, then the old one.
pub fn build(install: &Install, request: &BuildRequest<'_>) -> Result<Built> {
    let language = if request.sources.iter().any(|s| Language::of(s) == Some(Language::Cxx)) {
        Language::Cxx
    } else {
        Language::C
    };
    let compiler = Compiler::find(language)?;
    let (_, _, old_std) = language.candidates();
    let mut logs = Vec::new();
    for std in [None, Some(old_std)] {
        let mut cmd = compiler.command();
        cmd.arg("-w");
        if let Some(std) = std {
            cmd.arg(std);
        }
        cmd.args(install.include_flags());
        if let Some(dir) = request.sources.first().and_then(|s| s.parent()) {
            let dir = if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            };
            cmd.arg(format!("-I{}", dir.display()));
        }
        cmd.arg("-o").arg(request.output);
        cmd.args(request.sources);
        cmd.args(request.extra);
        cmd.args(install.link_flags());
        cmd.args(["-lglut", "-lGLU", "-lGL", "-lm"]);
        if request.verbose {
            eprintln!("softgl: {}", show_command(&cmd));
        }
        let out = cmd
            .output()
            .map_err(|e| Failure::setup(format!("cannot start the compiler {}: {e}; check $CC", compiler.name())))?;
        if out.status.success() {
            return Ok(Built { fallback_std: std });
        }
        let mut log = String::from_utf8_lossy(&out.stdout).into_owned();
        log.push_str(&String::from_utf8_lossy(&out.stderr));
        logs.push((std, log));
    }
    Err(compile_failure(&compiler, request.sources, &logs))
}

/// The compiler's complaints (both tries when they differ) and one line
/// that says what to do.
fn compile_failure(compiler: &Compiler, sources: &[PathBuf], logs: &[(Option<&str>, String)]) -> Failure {
    const MAX_LINES: usize = 60;
    let mut detail = String::new();
    for (i, (std, log)) in logs.iter().enumerate() {
        if i > 0 && without_temp_names(log) == without_temp_names(&logs[0].1) {
            continue;
        }
        detail.push_str(&format!(
            "---- {} {} ----\n",
            compiler.name(),
            std.unwrap_or("(default -std)")
        ));
        let lines: Vec<&str> = log.lines().collect();
        for line in lines.iter().take(MAX_LINES) {
            detail.push_str(line);
            detail.push('\n');
        }
        if lines.len() > MAX_LINES {
            detail.push_str(&format!("... ({} more lines)\n", lines.len() - MAX_LINES));
        }
    }
    let names: Vec<String> = sources.iter().map(|s| s.display().to_string()).collect();
    let names = names.join(" ");
    let missing = missing_gl_functions(&logs[0].1);
    let message = if missing.is_empty() {
        format!("compiling {names} failed (see the compiler's output); fix the source, or add flags with --cflags")
    } else {
        const SHOWN: usize = 5;
        let mut list = missing.iter().take(SHOWN).cloned().collect::<Vec<_>>().join(", ");
        if missing.len() > SHOWN {
            list.push_str(", ...");
        }
        format!(
            "linking {names} failed: softgl's libraries lack {} function{} it calls ({list}); softgl does not provide them yet, or SOFTGL_LIBDIR points at an old build",
            missing.len(),
            if missing.len() == 1 { "" } else { "s" }
        )
    };
    Failure::new(exit::COMPILE_FAILED, message).with_detail(detail)
}

/// The GL/GLU/GLUT/OSMesa names the linker reports as undefined, in order.
fn missing_gl_functions(log: &str) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for line in log.lines() {
        let Some((_, rest)) = line.split_once("undefined reference to `") else {
            continue;
        };
        let Some((name, _)) = rest.split_once('\'') else {
            continue;
        };
        let ours = ["gl", "OSMesa"].iter().any(|p| name.starts_with(p));
        if ours && !names.iter().any(|n| n == name) {
            names.push(name.to_string());
        }
    }
    names
}

/// The log with gcc's temporary object names (`/tmp/ccAbC123.o`) made
/// equal, so that two tries that failed alike compare equal.
fn without_temp_names(log: &str) -> String {
    let mut out = String::with_capacity(log.len());
    let mut rest = log;
    while let Some(at) = rest.find("/cc") {
        out.push_str(&rest[..at]);
        let tail = &rest[at + 3..];
        let stem_len = tail.bytes().take_while(u8::is_ascii_alphanumeric).count();
        if stem_len > 0 && tail[stem_len..].starts_with(".o") {
            out.push_str("/cc.o");
            rest = &tail[stem_len + 2..];
        } else {
            out.push_str("/cc");
            rest = tail;
        }
    }
    out.push_str(rest);
    out
}

/// Looks a program name up the way a shell would: names with a slash as
/// they are, others in each folder of PATH.
pub fn find_program(name: &str) -> Option<PathBuf> {
    if name.contains('/') {
        let p = PathBuf::from(name);
        return is_executable(&p).then_some(p);
    }
    let path = std::env::var_os("PATH").unwrap_or_else(|| OsString::from("/usr/bin:/bin"));
    std::env::split_paths(&path)
        .map(|dir| dir.join(name))
        .find(|candidate| is_executable(candidate))
}

/// Whether `program` is this very softgl executable (by any link to it).
fn is_this_tool(program: &Path) -> bool {
    let Ok(me) = std::env::current_exe().and_then(std::fs::canonicalize) else {
        return false;
    };
    std::fs::canonicalize(program).is_ok_and(|p| p == me)
}

pub fn is_executable(path: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    path.metadata()
        .map(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
        .unwrap_or(false)
}

/// A command line as a shell user would type it (for --verbose).
pub fn show_command(cmd: &Command) -> String {
    let mut words = vec![cmd.get_program().to_string_lossy().into_owned()];
    words.extend(cmd.get_args().map(|a| a.to_string_lossy().into_owned()));
    words.iter().map(|w| shell_quote(w)).collect::<Vec<_>>().join(" ")
}

fn shell_quote(word: &str) -> String {
    let plain = !word.is_empty()
        && word
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=,:+%@".contains(c));
    if plain {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn language_by_extension() {
        assert_eq!(Language::of(Path::new("a/b.c")), Some(Language::C));
        assert_eq!(Language::of(Path::new("x.cpp")), Some(Language::Cxx));
        assert_eq!(Language::of(Path::new("x.C")), Some(Language::Cxx));
        assert_eq!(Language::of(Path::new("x.o")), None);
        assert_eq!(Language::of(Path::new("prog")), None);
    }

    #[test]
    fn temp_object_names_do_not_count() {
        let a = "/usr/bin/ld: /tmp/ccAb12Cd.o: in function `f':\nx.c:(.text+0x1): undefined reference to `glBegin'";
        let b = "/usr/bin/ld: /tmp/ccZZ99zz.o: in function `f':\nx.c:(.text+0x1): undefined reference to `glBegin'";
        assert_eq!(without_temp_names(a), without_temp_names(b));
        assert_ne!(without_temp_names(a), without_temp_names("/tmp/cc.c: error"));
    }

    #[test]
    fn undefined_gl_functions_are_listed_once() {
        let log = "ld: a.o: undefined reference to `glBegin'\nld: undefined reference to `glBegin'\n\
                   ld: undefined reference to `helper'\nld: undefined reference to `glutInit'\n";
        assert_eq!(missing_gl_functions(log), vec!["glBegin", "glutInit"]);
        assert!(missing_gl_functions("x.c:3: error: expected ';'").is_empty());
    }

    #[test]
    fn quoting_for_display() {
        assert_eq!(shell_quote("-I/usr/include"), "-I/usr/include");
        assert_eq!(shell_quote("key:x key:y"), "'key:x key:y'");
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
    }
}
