//! Animated output: `softgl run -o x.gif` / `x.apng` writes every presented
//! frame into one file, each shown for as long as the virtual clock says,
//! `--sheet` a contact sheet of the frames, and `SOFTGL_ANIMATION` an
//! animated file beside the PNG frames. Checked by decoding the
//! files and comparing each frame with the PNGs `--frames all` writes.

use std::path::{Path, PathBuf};
use std::process::Command;

use image::AnimationDecoder;
use softgl_harness::compare::{self, RgbaImage};

const SOFTGL: &str = env!("CARGO_BIN_EXE_softgl");
const CRATE_ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Four frames: the first display and three key presses, at 0, 0, 40 and
/// 110 ms of virtual time.
const EVENTS: &str = "special:LEFT wait:40 special:LEFT wait:70 special:LEFT";
/// How long each is shown: the next frame's time minus its own, 100 ms when
/// that is nothing (the second frame came at the same instant) and for the
/// last.
const DURATIONS_MS: [u32; 4] = [100, 40, 70, 100];

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("softgl-animtest-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(dir: &Path, extra: &[&str]) {
    let program = Path::new(CRATE_ROOT).join("c_tests/glut/spin.c");
    let out = Command::new(SOFTGL)
        .arg("run")
        .arg(&program)
        .args(["--size", "80x60", "--events", EVENTS, "--timeout", "60"])
        .args(extra)
        .current_dir(dir)
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "softgl run {extra:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The frames as separate PNGs, for comparison.
fn reference_frames(dir: &Path) -> Vec<RgbaImage> {
    run(dir, &["--frames", "all", "-o", "png/f-%04d.png"]);
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir.join("png"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    names.sort();
    names.iter().map(|p| compare::read_image(p).unwrap()).collect()
}

fn decoded(frames: Vec<image::Frame>) -> Vec<(RgbaImage, u32)> {
    frames
        .into_iter()
        .map(|f| {
            let (num, den) = f.delay().numer_denom_ms();
            let ms = num / den.max(1);
            (f.into_buffer(), ms)
        })
        .collect()
}

fn check(animation: &[(RgbaImage, u32)], pngs: &[RgbaImage], exact: bool) {
    assert_eq!(animation.len(), pngs.len(), "one animation frame per presented frame");
    assert_eq!(animation.len(), DURATIONS_MS.len());
    let durations: Vec<u32> = animation.iter().map(|(_, ms)| *ms).collect();
    assert_eq!(durations, DURATIONS_MS, "frame times from the virtual clock");
    for (i, ((img, _), png)) in animation.iter().zip(pngs).enumerate() {
        let m = compare::compare(png, img, compare::Options::default()).unwrap();
        if exact {
            assert!(m.identical(), "frame {}: {m}", i + 1);
        } else {
            // GIF: 256 colours per frame
            assert!(m.max_diff <= 24 && m.mean_abs_diff < 2.0, "frame {}: {m}", i + 1);
        }
        // every frame is its own picture: the sphere turned
        if i > 0 {
            let prev = &animation[i - 1].0;
            let d = compare::compare(prev, img, compare::Options::default()).unwrap();
            assert!(d.over_16 > 0, "frames {} and {} look the same: {d}", i, i + 1);
        }
    }
}

#[test]
fn gif_has_every_frame_with_virtual_timing() {
    let dir = scratch("gif");
    let pngs = reference_frames(&dir);
    run(&dir, &["-o", "spin.gif"]);
    let file = std::fs::File::open(dir.join("spin.gif")).unwrap();
    let decoder = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(file)).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    check(&decoded(frames), &pngs, false);
}

#[test]
fn apng_has_every_frame_exactly() {
    let dir = scratch("apng");
    let pngs = reference_frames(&dir);
    run(&dir, &["-o", "spin.apng"]);
    let file = std::fs::File::open(dir.join("spin.apng")).unwrap();
    let decoder = image::codecs::png::PngDecoder::new(std::io::BufReader::new(file)).unwrap();
    assert!(decoder.is_apng().unwrap());
    let frames = decoder.apng().unwrap().into_frames().collect_frames().unwrap();
    check(&decoded(frames), &pngs, true);
}

#[test]
fn the_contact_sheet_shows_every_frame_in_a_grid() {
    let dir = scratch("sheet");
    let pngs = reference_frames(&dir);
    run(&dir, &["-o", "last.png", "--sheet", "sheet.png"]);
    // the ordinary output is unchanged: the last frame
    let last = compare::read_image(&dir.join("last.png")).unwrap();
    assert!(
        compare::compare(pngs.last().unwrap(), &last, Default::default())
            .unwrap()
            .identical()
    );
    // 4 frames of 80x60 (no scaling below 160): 2x2 cells with 4-pixel gaps
    let sheet = compare::read_image(&dir.join("sheet.png")).unwrap();
    assert_eq!((sheet.width(), sheet.height()), (2 * 80 + 3 * 4, 2 * 60 + 3 * 4));
    for (i, png) in pngs.iter().enumerate() {
        let (x, y) = (4 + (i as u32 % 2) * 84, 4 + (i as u32 / 2) * 64);
        let cell = image::imageops::crop_imm(&sheet, x, y, 80, 60).to_image();
        let m = compare::compare(png, &cell, Default::default()).unwrap();
        assert!(m.identical(), "cell {}: {m}", i + 1);
    }
}

#[test]
fn softgl_animation_is_written_beside_the_png_frames() {
    let dir = scratch("side");
    let program = Path::new(CRATE_ROOT).join("c_tests/glut/spin.c");
    let run_with = |animation: &str| {
        Command::new(SOFTGL)
            .arg("run")
            .arg(&program)
            .args(["--size", "80x60", "--events", EVENTS, "--timeout", "60"])
            .args(["--frames", "all", "-o", "png/f-%04d.png"])
            .current_dir(&dir)
            .env("SOFTGL_ANIMATION", animation)
            .env_remove("SOFTGL_LIBDIR")
            .env_remove("SOFTGL_INCLUDE")
            .output()
            .unwrap()
    };
    let out = run_with("side.apng");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // the PNGs are written as without it
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir.join("png"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    names.sort();
    let pngs: Vec<RgbaImage> = names.iter().map(|p| compare::read_image(p).unwrap()).collect();
    let file = std::fs::File::open(dir.join("side.apng")).unwrap();
    let decoder = image::codecs::png::PngDecoder::new(std::io::BufReader::new(file)).unwrap();
    assert!(decoder.is_apng().unwrap());
    let frames = decoder.apng().unwrap().into_frames().collect_frames().unwrap();
    check(&decoded(frames), &pngs, true);
    // a path that names no animated format is refused
    let bad = run_with("side.png");
    assert_eq!(bad.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(stderr.contains("SOFTGL_ANIMATION"), "{stderr}");
}
