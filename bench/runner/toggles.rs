//! `softgl-bench --toggles`: the feature-toggle benchmarks. One scene
//! (`bench/toggles.c`: nine lit spheres, 147,456 triangles, 1024×1024) is
//! drawn in its base state and with one feature switched at a time —
//! lighting, depth test, the number of lights, a black specular colour,
//! flat shading, GL_NORMALIZE, a positional light, the local viewer — on
//! softgl and on llvmpipe with one thread, each sent both in immediate mode
//! (a call per attribute) and from vertex arrays (glDrawArrays). The table
//! gives each variant's CPU time per frame and its ratio to the base state:
//! a feature switched off should take its cost with it.
//!
//!     cargo run --release --bin softgl-bench -- --toggles --write docs/benchmarks.md

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use crate::{CRATE_ROOT, Impl, OSMESA_LIBS, build, fail, locate, median, ms, timed_run};

pub const BEGIN: &str = "<!-- softgl-bench toggles: begin (written by softgl-bench --toggles --write) -->";
pub const END: &str = "<!-- softgl-bench toggles: end -->";

const HELP: &str = "\
usage: softgl-bench --toggles [options]

Runs bench/toggles.c (nine lit spheres, 147,456 triangles, 1024x1024) in its
base state and with one feature switched at a time, in immediate mode and from
vertex arrays, on softgl and on Mesa llvmpipe with one thread, and prints the
CPU ms per frame of each variant and its ratio to the base state.

options:
  --repeat N      runs of every variant on every implementation (default 3)
  --frames N      frames per run (default 6; the first is not counted)
  --impls LIST    comma-separated: softgl, llvmpipe-1, llvmpipe-2, softpipe
                  (default softgl,llvmpipe-1)
  --write FILE    also write the table into FILE, between its toggles marker
                  comments (appended when it has none)
  --timeout SECS  time limit of one run (default 600)
  -h, --help      this help
";

/// One state of the scene.
pub struct Variant {
    pub name: &'static str,
    /// What is switched, and from what to what.
    pub change: &'static str,
    pub args: &'static [&'static str],
}

pub const VARIANTS: [Variant; 9] = [
    Variant {
        name: "base",
        change: "lighting on: 1 directional light, infinite viewer, white specular (shininess 30); depth test on; smooth; GL_NORMALIZE off",
        args: &[],
    },
    Variant {
        name: "no-lighting",
        change: "lighting on → off (the vertex colours)",
        args: &["-no-lighting"],
    },
    Variant {
        name: "no-depth",
        change: "depth test on → off",
        args: &["-no-depth"],
    },
    Variant {
        name: "lights-8",
        change: "1 → 8 directional lights",
        args: &["-lights", "8"],
    },
    Variant {
        name: "no-specular",
        change: "specular colour white → black",
        args: &["-no-specular"],
    },
    Variant {
        name: "flat",
        change: "smooth → flat shading",
        args: &["-flat"],
    },
    Variant {
        name: "normalize",
        change: "GL_NORMALIZE off → on",
        args: &["-normalize"],
    },
    Variant {
        name: "positional",
        change: "directional → positional light (with attenuation)",
        args: &["-positional"],
    },
    Variant {
        name: "local-viewer",
        change: "infinite → local viewer",
        args: &["-local-viewer"],
    },
];

/// How the vertices are sent: a call per attribute, or glDrawArrays.
pub const SUBMISSIONS: [(&str, &[&str]); 2] = [("immediate", &[]), ("arrays", &["-arrays"])];

/// (variant, implementation, submission)
type Key = (usize, Impl, usize);

/// The CPU ms per frame of every variant on every implementation.
pub struct Toggles {
    pub impls: Vec<Impl>,
    pub repeat: usize,
    pub cpu: BTreeMap<Key, Vec<f64>>,
    pub failures: BTreeMap<Key, String>,
}

impl Toggles {
    /// The median CPU ms of a variant, when it ran.
    pub fn median(&self, key: Key) -> Option<f64> {
        if self.failures.contains_key(&key) {
            return None;
        }
        self.cpu.get(&key).filter(|v| !v.is_empty()).map(|v| median(v))
    }
}

/// Builds bench/toggles.c into `work`.
pub fn build_scene(work: &Path, libdir: &Path, include: &Path) -> PathBuf {
    let source = Path::new(CRATE_ROOT).join("bench/toggles.c");
    let exe = work.join("toggles");
    if let Err(e) = build(&source, &exe, libdir, include, OSMESA_LIBS) {
        eprintln!("{e}");
        fail("bench/toggles.c did not compile");
    }
    exe
}

/// Runs every variant on every implementation, `repeat` times, interleaved.
pub fn measure(exe: &Path, impls: &[Impl], repeat: usize, frames: u32, timeout: Duration) -> Toggles {
    let progress = std::io::stderr().is_terminal();
    let mut t = Toggles {
        impls: impls.to_vec(),
        repeat,
        cpu: BTreeMap::new(),
        failures: BTreeMap::new(),
    };
    for rep in 0..repeat {
        for (vi, variant) in VARIANTS.iter().enumerate() {
            for &imp in impls {
                for (si, (submission, switch)) in SUBMISSIONS.iter().enumerate() {
                    let key = (vi, imp, si);
                    if t.failures.contains_key(&key) {
                        continue;
                    }
                    if progress {
                        eprint!(
                            "\rsoftgl-bench: toggles {}/{repeat}: {:<13} {:<9} on {:<11}",
                            rep + 1,
                            variant.name,
                            submission,
                            imp.name()
                        );
                    }
                    let mut cmd = Command::new(exe);
                    imp.configure(&mut cmd, false);
                    cmd.args(variant.args).args(*switch).arg("-f").arg(frames.to_string());
                    match timed_run(cmd, timeout) {
                        Ok(run) => t.cpu.entry(key).or_default().extend(run.cpu),
                        Err(e) => {
                            t.failures.insert(key, e);
                        }
                    }
                }
            }
        }
    }
    if progress {
        eprintln!();
    }
    t
}

/// The Markdown table: per variant and implementation the median CPU ms
/// per frame and its ratio to the base state.
pub fn table(t: &Toggles) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "CPU ms per frame (median over every frame but the first of {} runs) of bench/toggles.c, and the ratio to the base state on the same implementation and the same submission (below 1: the variant is cheaper). Immediate: glColor3fv/glNormal3fv/glVertex3fv per vertex; arrays: the same vertices from vertex arrays with glDrawArrays.\n",
        t.repeat
    );
    s.push_str("| variant | what changes |");
    for imp in &t.impls {
        for (submission, _) in SUBMISSIONS {
            let _ = write!(s, " {}, {submission} | ×base |", imp.title());
        }
    }
    s.push_str("\n|---|---|");
    for _ in 0..t.impls.len() * SUBMISSIONS.len() {
        s.push_str("---:|---:|");
    }
    s.push('\n');
    for (vi, variant) in VARIANTS.iter().enumerate() {
        let _ = write!(s, "| {} | {} |", variant.name, variant.change);
        for key in t
            .impls
            .iter()
            .flat_map(|&imp| (0..SUBMISSIONS.len()).map(move |si| (vi, imp, si)))
        {
            match (t.median(key), t.median((0, key.1, key.2))) {
                (Some(v), Some(base)) if base > 0.0 => {
                    let _ = write!(s, " {} | {:.2}× |", ms(v), v / base);
                }
                (Some(v), _) => {
                    let _ = write!(s, " {} | – |", ms(v));
                }
                _ => {
                    let why = t.failures.get(&key).map_or("–".to_string(), |e| format!("failed: {e}"));
                    let _ = write!(s, " {} | |", why.replace('|', "\\|"));
                }
            }
        }
        s.push('\n');
    }
    s
}

pub fn main(words: &[String]) -> ! {
    let mut repeat = 3;
    let mut frames = 6;
    let mut impls = vec![Impl::Softgl, Impl::Llvmpipe1];
    let mut write: Option<PathBuf> = None;
    let mut timeout = Duration::from_secs(600);
    let mut i = 0;
    while i < words.len() {
        let w = words[i].as_str();
        if w == "-h" || w == "--help" {
            print!("{HELP}");
            std::process::exit(0);
        }
        let value = words
            .get(i + 1)
            .cloned()
            .unwrap_or_else(|| fail(format!("{w} needs a value (see --toggles --help)")));
        let number = || {
            value
                .parse::<u64>()
                .ok()
                .filter(|n| *n >= 1)
                .unwrap_or_else(|| fail(format!("{w} needs a positive number, not `{value}`")))
        };
        match w {
            "--repeat" => repeat = number() as usize,
            "--frames" => frames = number() as u32,
            "--timeout" => timeout = Duration::from_secs(number()),
            "--write" => write = Some(PathBuf::from(&value)),
            "--impls" => {
                impls = value
                    .split(',')
                    .map(|n| Impl::parse(n).unwrap_or_else(|| fail(format!("no implementation `{n}`"))))
                    .collect();
            }
            _ => fail(format!("unknown argument `{w}` for --toggles (see --toggles --help)")),
        }
        i += 2;
    }
    let (libdir, include) = locate();
    crate::check_mesa(&impls, false);
    let work = std::env::temp_dir().join(format!("softgl-bench-toggles-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", work.display())));
    let exe = build_scene(&work, &libdir, &include);
    let version = crate::softgl_version();
    let load_before = crate::load_average();
    let t = measure(&exe, &impls, repeat, frames, timeout);
    let load_after = crate::load_average();
    let _ = std::fs::remove_dir_all(&work);
    let table = table(&t);
    println!("{table}");
    if let Some(path) = write {
        let command = std::iter::once("--toggles".to_string())
            .chain(words.iter().cloned())
            .collect::<Vec<_>>()
            .join(" ");
        let section = format!(
            "{BEGIN}\n\nCommand: `cargo run --release --bin softgl-bench -- {command}`\n\nMachine: {}; softgl {version}; Mesa {}; load average {load_before} before, {load_after} after{}.\n\n{table}\n{END}\n",
            crate::machine(),
            crate::mesa_version(),
            if cfg!(debug_assertions) {
                "; **debug build**"
            } else {
                ""
            }
        );
        crate::write_section(&path, BEGIN, END, &section);
        eprintln!("softgl-bench: toggles written to {}", path.display());
    }
    std::process::exit(if t.failures.is_empty() { 0 } else { 1 });
}
