//! Selection and feedback against Mesa: every program in `c_tests/select/`
//! prints hit records, feedback buffers, render-mode state and errors, and
//! whether a selection pass wrote pixels; softgl must print what Mesa's
//! llvmpipe prints line for line, except where Mesa departs from the
//! specification (the rules below, each checked, never a line skipped).

mod support;

use std::path::Path;
use support::{Driver, Target};

/// softpipe crashes (SIGSEGV, in its LLVM vertex path: with
/// `DRAW_USE_LLVM=0` it prints what llvmpipe prints) in feedback mode with a
/// user clip plane enabled; this program is compared with llvmpipe only.
const LLVMPIPE_ONLY: &[&str] = &["feedback_clip"];

/// The line stipple restarts at every `GL_LINES` segment and at the first
/// segment of a strip or loop, which feedback reports as
/// `GL_LINE_RESET_TOKEN` (OpenGL 1.5 §5.3); Mesa 22.3's feedback reports
/// `GL_LINE_TOKEN` for them (it resets only polygon outlines). The programs
/// mark each line primitive with a pass-through token: 100 before
/// `GL_LINES`, 101 before a strip or loop.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Resets {
    None,
    EverySegment,
    FirstSegment,
}

/// Mesa's feedback reports each vertex's own colour under `GL_FLAT`; the
/// colours after flat shading (§2.14.7, before clipping and feedback) are
/// the provoking vertex's. In sections named `flat.*` the positions must
/// match Mesa's and every vertex of a primitive must carry one colour.
fn flat_section(line: &str) -> bool {
    line.starts_with("flat.")
}

/// A window depth that clipping at the far plane gives: Mesa's single
/// precision puts the new vertex at 1 − 2^-24 (scaled: 4294967040),
/// softgl's on the plane (1.0, scaled to 2^32 − 1).
const MESA_FAR_CLIPPED: &str = "4294967040";
const SOFTGL_FAR_CLIPPED: &str = "4294967295";

/// Polygon offset moves the depth of a polygon's fragments (§3.5.5), not
/// the window coordinates feedback and selection report (the
/// glPolygonOffset manual: it has "no effect on depth coordinates placed in
/// the feedback buffer" and "no effect on selection"). Mesa 22.3 adds the
/// factor · slope term (not the units) to the depths it feeds back and to
/// the hit depths. A section `offset.MODE.VARIANT` (suffixes such as
/// `.select` kept) is the scene of section `MODE` with offset on: softgl's
/// line must be Mesa's line of `MODE` at the same place, and Mesa's own
/// line may differ from that one only in its depths.
fn offset_reference(section: &str) -> Option<String> {
    let rest = section.strip_prefix("offset.")?;
    let (mode, rest) = rest.split_once('.')?;
    let suffix = rest.find('.').map_or("", |i| &rest[i..]);
    Some(format!("{mode}{suffix}"))
}

/// Whether `line` differs from `reference` only in its depths: a feedback
/// vertex's third value, a hit record's two depths.
fn differs_in_depth_only(line: &str, reference: &str) -> bool {
    let (a, b): (Vec<&str>, Vec<&str>) = (numbers(line), numbers(reference));
    let depth: Vec<usize> = if a.first() == Some(&"names") {
        (0..a.len())
            .filter(|&i| (i >= 1 && a[i - 1] == "z") || (i >= 2 && a[i - 2] == "z"))
            .collect()
    } else if token_of(line).is_none() && a.len() >= 3 && !line.contains(".count") {
        vec![2]
    } else {
        vec![]
    };
    a.len() == b.len() && (0..a.len()).all(|i| a[i] == b[i] || depth.contains(&i))
}

fn token_of(line: &str) -> Option<&str> {
    let mut words = line.split_whitespace();
    let _section = words.next()?;
    // Vertex lines are indented: their first word is a number.
    let w = words.next()?;
    w.chars().next().filter(|c| c.is_ascii_alphabetic()).map(|_| w)
}

fn numbers(line: &str) -> Vec<&str> {
    line.split_whitespace().skip(1).collect()
}

/// The differences between Mesa's and softgl's output that the rules do
/// not explain.
fn differences(mesa: &str, softgl: &str) -> Vec<String> {
    let m: Vec<&str> = mesa.lines().collect();
    let s: Vec<&str> = softgl.lines().collect();
    let mut out = Vec::new();
    if m.len() != s.len() {
        out.push(format!("Mesa printed {} lines, softgl {}", m.len(), s.len()));
    }
    let mut resets = Resets::None;
    let mut flat_colors: Option<Vec<String>> = None;
    // Mesa's lines by section, and how many of each section came so far.
    let mut sections: std::collections::HashMap<&str, Vec<&str>> = std::collections::HashMap::new();
    for line in &m {
        let section = line.split_whitespace().next().unwrap_or("");
        sections.entry(section).or_default().push(line);
    }
    let mut seen: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
    for (i, (a, b)) in m.iter().zip(&s).enumerate() {
        let section = a.split_whitespace().next().unwrap_or("");
        let place = *seen.entry(section).and_modify(|n| *n += 1).or_insert(0);
        let offset_line = offset_reference(section).map(|r| {
            let reference = sections
                .get(r.as_str())
                .and_then(|lines| lines.get(place))
                .map(|l| l.replacen(&r, section, 1));
            reference.is_some_and(|r| r == *b && differs_in_depth_only(a, &r))
        });
        let token = token_of(a);
        if let Some(t) = token {
            flat_colors = None;
            match t {
                "PASS_THROUGH" => {
                    resets = match numbers(a).get(1).copied() {
                        Some("100") => Resets::EverySegment,
                        Some("101") => Resets::FirstSegment,
                        _ => Resets::None,
                    }
                }
                "LINE" | "LINE_RESET" => {}
                _ => resets = Resets::None,
            }
        }
        let explained = if let Some(explained) = offset_line {
            explained
        } else if token.is_none() && flat_section(a) {
            // A vertex: position as Mesa's, colour as the primitive's first
            // (checked even where softgl's line equals Mesa's).
            let (na, nb) = (numbers(a), numbers(b));
            let position_same = na.len() == nb.len() && na.iter().take(3).eq(nb.iter().take(3));
            let colour: Vec<String> = nb.iter().skip(3).map(|v| v.to_string()).collect();
            let same_colour = flat_colors.get_or_insert_with(|| colour.clone()) == &colour;
            position_same && same_colour
        } else if a == b {
            true
        } else if token == Some("LINE") && resets != Resets::None {
            a.replace(" LINE", " LINE_RESET") == *b
        } else {
            a.contains(MESA_FAR_CLIPPED) && a.replace(MESA_FAR_CLIPPED, SOFTGL_FAR_CLIPPED) == *b
        };
        if matches!(token, Some("LINE" | "LINE_RESET")) && resets == Resets::FirstSegment {
            resets = Resets::None;
        }
        if !explained {
            out.push(format!("line {}: Mesa `{a}`, softgl `{b}`", i + 1));
        }
    }
    out
}

fn run_program(source: &Path, target: Target) -> String {
    let run = support::build_and_run(source, target, &[]);
    assert!(
        run.success(),
        "{} on {}: {}",
        support::program_name(source),
        target.name(),
        run.describe()
    );
    run.stdout
}

fn require_mesa() {
    if let Err(e) = support::mesa_available() {
        panic!("{e}");
    }
}

#[test]
fn mesa_drivers_agree() {
    require_mesa();
    for p in support::c_programs("select") {
        let name = support::program_name(&p);
        if LLVMPIPE_ONLY.contains(&name.as_str()) {
            continue;
        }
        let a = run_program(&p, Target::Mesa(Driver::Llvmpipe));
        let b = run_program(&p, Target::Mesa(Driver::Softpipe));
        assert!(a.lines().count() > 10, "{name}: prints too little");
        assert_eq!(a, b, "{name}: llvmpipe and softpipe differ");
    }
}

#[test]
fn softgl_matches_mesa() {
    require_mesa();
    let mut failures = Vec::new();
    let programs = support::c_programs("select");
    assert!(programs.len() >= 5, "the select programs are missing");
    for p in programs {
        let name = support::program_name(&p);
        let mesa = run_program(&p, Target::Mesa(Driver::Llvmpipe));
        let softgl = run_program(&p, Target::Softgl);
        let d = differences(&mesa, &softgl);
        if !d.is_empty() {
            failures.push(format!(
                "{name}:\n  {}",
                d.into_iter().take(40).collect::<Vec<_>>().join("\n  ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_rules_explain_only_what_they_name() {
    // A LINE_RESET outside a marked line primitive is a difference.
    let mesa = "s PASS_THROUGH 1\ns LINE\ns   1.0000 2.0000\n";
    let softgl = "s PASS_THROUGH 1\ns LINE_RESET\ns   1.0000 2.0000\n";
    assert_eq!(differences(mesa, softgl).len(), 1);
    let marked = mesa.replace("THROUGH 1", "THROUGH 101");
    assert!(differences(&marked, &softgl.replace("THROUGH 1", "THROUGH 101")).is_empty());
    // After a strip's first segment, a second reset is a difference.
    let two = "s PASS_THROUGH 101\ns LINE\ns   1 2\ns LINE\ns   3 4\n";
    assert_eq!(differences(two, &two.replace("LINE\n", "LINE_RESET\n")).len(), 1);
    // Flat sections: a position differing, or colours varying, is caught.
    let flat = "flat.x POLYGON 3\nflat.x   1 2 3 0.5 0\nflat.x   4 5 6 1 0\n";
    assert!(differences(flat, "flat.x POLYGON 3\nflat.x   1 2 3 1 1\nflat.x   4 5 6 1 1\n").is_empty());
    assert_eq!(
        differences(flat, "flat.x POLYGON 3\nflat.x   1 2 3 1 1\nflat.x   4 5 6 1 0\n").len(),
        1
    );
    assert_eq!(
        differences(flat, "flat.x POLYGON 3\nflat.x   1 2 9 1 1\nflat.x   4 5 6 1 1\n").len(),
        1
    );
    // Offset sections: softgl's depths must be those without offset, and
    // Mesa's lines may differ from those only in depth.
    let mesa = "f   1 2 3\nf.select names 1 z 5 6 : 1\noffset.f.x   1 2 4\noffset.f.x.select names 1 z 7 8 : 1\n";
    let same = "f   1 2 3\nf.select names 1 z 5 6 : 1\noffset.f.x   1 2 3\noffset.f.x.select names 1 z 5 6 : 1\n";
    assert!(differences(mesa, same).is_empty());
    assert_eq!(differences(mesa, &same.replace("x   1 2 3", "x   1 2 4")).len(), 1);
    assert_eq!(differences(mesa, &same.replace("z 5 6 : 1\n", "z 5 6 : 2\n")).len(), 2);
    assert_eq!(differences(&mesa.replace("x   1 2 4", "x   9 2 4"), same).len(), 1);
}
