//! What a grading writes: results.json (one object per submission),
//! results.csv, grading.json (the settings and the reference's frames, which
//! `--merge` checks are the same in every shard) and index.html; and the
//! merging of shard folders into one.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::{Value, json};

use crate::error::{Failure, Result};

pub const DEFAULT_TOLERANCE: &str = "0.5%@2";

/// One grade.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Match,
    Differs,
    CompileError,
    Crash,
    Timeout,
    NoFrame,
}

pub const STATUSES: [Status; 6] = [
    Status::Match,
    Status::Differs,
    Status::CompileError,
    Status::Crash,
    Status::Timeout,
    Status::NoFrame,
];

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Match => "match",
            Status::Differs => "differs",
            Status::CompileError => "compile-error",
            Status::Crash => "crash",
            Status::Timeout => "timeout",
            Status::NoFrame => "no-frame",
        }
    }

    pub fn parse(name: &str) -> Option<Status> {
        STATUSES.into_iter().find(|s| s.name() == name)
    }
}

/// The result of one submission; paths are relative to the output folder.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The file or folder name, as given.
    pub submission: String,
    /// Where its frames, heat maps and logs are.
    pub folder: String,
    pub status: Status,
    /// Share (0..=1) of pixels off by more than 2/255, worst frame.
    pub bad: Option<f64>,
    /// Largest channel difference of any frame.
    pub max: Option<u8>,
    pub frames: Vec<String>,
    pub heat_maps: Vec<String>,
    /// The contact sheet of its frames (with --sheet).
    pub sheet: Option<String>,
    /// Every presented frame in one GIF or APNG (with --animation).
    pub animation: Option<String>,
    pub compile_log: String,
    pub run_log: Option<String>,
    /// Why the status, in a line (empty for a match).
    pub message: String,
    /// The most processes the run had at once, when a cgroup counted them.
    pub processes_peak: Option<u64>,
}

impl Entry {
    pub fn new(submission: &str, folder: &str) -> Entry {
        Entry {
            submission: submission.to_string(),
            folder: folder.to_string(),
            status: Status::Crash,
            bad: None,
            max: None,
            frames: Vec::new(),
            heat_maps: Vec::new(),
            sheet: None,
            animation: None,
            compile_log: format!("{folder}/compile.log"),
            run_log: None,
            message: String::new(),
            processes_peak: None,
        }
    }

    fn to_json(&self) -> Value {
        json!({
            "submission": self.submission,
            "status": self.status.name(),
            "bad": self.bad,
            "max": self.max,
            "frames": self.frames,
            "heat_maps": self.heat_maps,
            "sheet": self.sheet,
            "animation": self.animation,
            "folder": self.folder,
            "compile_log": self.compile_log,
            "run_log": self.run_log,
            "message": self.message,
            "processes_peak": self.processes_peak,
        })
    }

    fn from_json(v: &Value) -> Option<Entry> {
        let text = |k: &str| v.get(k)?.as_str().map(str::to_string);
        let list = |k: &str| -> Option<Vec<String>> {
            v.get(k)?
                .as_array()?
                .iter()
                .map(|s| s.as_str().map(str::to_string))
                .collect()
        };
        Some(Entry {
            submission: text("submission")?,
            folder: text("folder")?,
            status: Status::parse(&text("status")?)?,
            bad: v.get("bad").and_then(Value::as_f64),
            max: v.get("max").and_then(Value::as_u64).map(|m| m.min(255) as u8),
            frames: list("frames")?,
            heat_maps: list("heat_maps")?,
            sheet: text("sheet"),
            animation: text("animation"),
            compile_log: text("compile_log")?,
            run_log: text("run_log"),
            message: text("message").unwrap_or_default(),
            processes_peak: v.get("processes_peak").and_then(Value::as_u64),
        })
    }
}

/// What every submission was graded with.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub reference: String,
    pub events: Option<String>,
    pub frames: String,
    pub size: Option<String>,
    pub tolerance: String,
    /// Whether each run made a contact sheet.
    pub sheet: bool,
    /// The format of each run's animated file (`gif` or `apng`), if any.
    pub animation: Option<String>,
    /// `I/N` for a shard, `None` for a whole (or merged) grading.
    pub shard: Option<String>,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            reference: String::new(),
            events: None,
            frames: "last".to_string(),
            size: None,
            tolerance: DEFAULT_TOLERANCE.to_string(),
            sheet: false,
            animation: None,
            shard: None,
        }
    }
}

impl Settings {
    fn to_json(&self, reference: &ReferenceFiles) -> Value {
        json!({
            "reference": self.reference,
            "events": self.events,
            "frames": self.frames,
            "size": self.size,
            "tolerance": self.tolerance,
            "sheet": self.sheet,
            "animation": self.animation,
            "shard": self.shard,
            "reference_frames": reference.frames,
            "reference_sheet": reference.sheet,
            "reference_animation": reference.animation,
        })
    }

    fn from_json(v: &Value) -> Option<(Settings, ReferenceFiles)> {
        let text = |k: &str| v.get(k).and_then(Value::as_str).map(str::to_string);
        let frames = v
            .get("reference_frames")?
            .as_array()?
            .iter()
            .map(|s| s.as_str().map(str::to_string))
            .collect::<Option<Vec<_>>>()?;
        Some((
            Settings {
                reference: text("reference")?,
                events: text("events"),
                frames: text("frames")?,
                size: text("size"),
                tolerance: text("tolerance")?,
                sheet: v.get("sheet").and_then(Value::as_bool).unwrap_or(false),
                animation: text("animation"),
                shard: text("shard"),
            },
            ReferenceFiles {
                frames,
                sheet: text("reference_sheet"),
                animation: text("reference_animation"),
            },
        ))
    }
}

/// The reference's files, relative to the output folder.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceFiles {
    pub frames: Vec<String>,
    pub sheet: Option<String>,
    pub animation: Option<String>,
}

/// Writes results.json, results.csv, grading.json and index.html.
pub fn write_all(out: &Path, settings: &Settings, reference: &ReferenceFiles, entries: &[Entry]) -> Result<()> {
    let write = |name: &str, text: String| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| Failure::setup(format!("cannot write {}: {e}", path.display())))
    };
    let list: Vec<Value> = entries.iter().map(Entry::to_json).collect();
    write("results.json", pretty(&Value::Array(list)))?;
    write("results.csv", csv(entries))?;
    write("grading.json", pretty(&settings.to_json(reference)))?;
    write(
        "index.html",
        super::report_html::page(out, settings, reference, entries),
    )
}

fn pretty(v: &Value) -> String {
    let mut s = serde_json::to_string_pretty(v).expect("JSON values always serialise");
    s.push('\n');
    s
}

/// One line per submission; frames separated by spaces.
fn csv(entries: &[Entry]) -> String {
    let mut s = String::from("submission,status,bad,max,frames,heat_maps,message\n");
    for e in entries {
        let fields = [
            e.submission.clone(),
            e.status.name().to_string(),
            e.bad.map(|b| format!("{b:.6}")).unwrap_or_default(),
            e.max.map(|m| m.to_string()).unwrap_or_default(),
            e.frames.join(" "),
            e.heat_maps.join(" "),
            e.message.clone(),
        ];
        let quoted: Vec<String> = fields.iter().map(|f| csv_field(f)).collect();
        let _ = writeln!(s, "{}", quoted.join(","));
    }
    s
}

fn csv_field(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_string()
    }
}

/// `3 match, 1 differs, ...`, the statuses that occur, in their order.
pub fn count_statuses(entries: &[Entry]) -> String {
    let parts: Vec<String> = STATUSES
        .iter()
        .filter_map(|s| {
            let n = entries.iter().filter(|e| e.status == *s).count();
            (n > 0).then(|| format!("{n} {}", s.name()))
        })
        .collect();
    if parts.is_empty() {
        "no submissions".to_string()
    } else {
        parts.join(", ")
    }
}

/// `softgl grade --merge DIR... --out OUT`: the shards' results as one
/// unsharded grading, its files copied into OUT.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<i32> {
    let read = |path: PathBuf| -> Result<Value> {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            Failure::usage(format!(
                "cannot read {}: {e}; give the --out folders of softgl grade --shard runs",
                path.display()
            ))
        })?;
        serde_json::from_str(&text).map_err(|e| Failure::usage(format!("{} is not valid JSON: {e}", path.display())))
    };
    let mut merged: Option<(Settings, ReferenceFiles)> = None;
    let mut entries: Vec<Entry> = Vec::new();
    for dir in dirs {
        let (mut settings, reference) = Settings::from_json(&read(dir.join("grading.json"))?).ok_or_else(|| {
            Failure::usage(format!(
                "{} is not a grading's settings",
                dir.join("grading.json").display()
            ))
        })?;
        settings.shard = None;
        match &merged {
            None => {
                copy_tree(&dir.join("reference"), &out.join("reference"))?;
                merged = Some((settings, reference));
            }
            Some(first) if *first != (settings.clone(), reference) => {
                return Err(Failure::usage(format!(
                    "{} was graded with other settings than {} (reference, events, frames, size or tolerance differ); merge only shards of one grading",
                    dir.display(),
                    dirs[0].display()
                )));
            }
            Some(_) => {}
        }
        let list = read(dir.join("results.json"))?;
        for v in list.as_array().map(Vec::as_slice).unwrap_or_default() {
            let e = Entry::from_json(v).ok_or_else(|| {
                Failure::usage(format!(
                    "{} has an entry softgl cannot read",
                    dir.join("results.json").display()
                ))
            })?;
            if entries.iter().any(|o| o.submission == e.submission) {
                return Err(Failure::usage(format!(
                    "{} is in more than one shard; were the shards run with different submission lists?",
                    e.submission
                )));
            }
            copy_tree(&dir.join(&e.folder), &out.join(&e.folder))?;
            entries.push(e);
        }
    }
    let (settings, reference) = merged.expect("at least one folder");
    entries.sort_by(|a, b| a.submission.cmp(&b.submission));
    write_all(out, &settings, &reference, &entries)?;
    println!("{}: {}", out.join("index.html").display(), count_statuses(&entries));
    Ok(0)
}

/// Copies the files of `from` (one level, as grade writes them) into `to`.
fn copy_tree(from: &Path, to: &Path) -> Result<()> {
    if from == to {
        return Ok(());
    }
    let fail = |e: std::io::Error| Failure::setup(format!("cannot copy {} to {}: {e}", from.display(), to.display()));
    std::fs::create_dir_all(to).map_err(fail)?;
    for entry in std::fs::read_dir(from).map_err(fail)? {
        let path = entry.map_err(fail)?.path();
        if path.is_file() {
            std::fs::copy(&path, to.join(path.file_name().expect("files have names"))).map_err(fail)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_survive_json() {
        let mut e = Entry::new("ann, \"lee\".c", "submissions/ann");
        e.status = Status::Differs;
        e.bad = Some(0.25);
        e.max = Some(200);
        e.frames = vec!["submissions/ann/frame.png".into()];
        e.heat_maps = vec!["submissions/ann/heat-0001.png".into()];
        e.run_log = Some("submissions/ann/run.log".into());
        e.processes_peak = Some(3);
        assert_eq!(Entry::from_json(&e.to_json()), Some(e.clone()));
        let line = csv(&[e]).lines().nth(1).unwrap().to_string();
        assert!(
            line.starts_with("\"ann, \"\"lee\"\".c\",differs,0.250000,200,"),
            "{line}"
        );
    }

    #[test]
    fn statuses_round_trip_and_count() {
        for s in STATUSES {
            assert_eq!(Status::parse(s.name()), Some(s));
        }
        let mut a = Entry::new("a", "a");
        a.status = Status::Match;
        let b = Entry::new("b", "b");
        assert_eq!(count_statuses(&[a.clone(), b, a]), "2 match, 1 crash");
    }
}
