//! Every function of freeglut 3's `freeglut_std.h` and `freeglut_ext.h`
//! links against softgl, and those for what a headless GLUT lacks (colour
//! index colormaps, overlays, game mode, extra input devices, video resizing)
//! answer as freeglut 3.4 does on an RGBA window (the expected answers were
//! printed by freeglut under Xvfb).

use std::path::{Path, PathBuf};
use std::process::Command;

const SOFTGL: &str = env!("CARGO_BIN_EXE_softgl");

/// The functions a freeglut header declares (`FGAPI ... FGAPIENTRY name(`),
/// without the Windows-only `__glut*WithExit` ones.
fn declared(header: &str) -> Vec<String> {
    let text = std::fs::read_to_string(header).unwrap();
    let mut names = Vec::new();
    for line in text.lines() {
        let Some(rest) = line.trim().strip_prefix("FGAPI ") else {
            continue;
        };
        let Some((_, after)) = rest.split_once("FGAPIENTRY") else {
            continue;
        };
        let name: String = after
            .trim_start()
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() && !name.starts_with("__") {
            names.push(name);
        }
    }
    names
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("softgl-freeglut-api-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Queries whose answers must be freeglut's on an RGBA window.
const QUERIES: &str = r#"
#include <GL/freeglut.h>
#include <stdio.h>
static void show(const char *when)
{
    printf("%s: %d %d %d %d %d %d %d\n", when, glutGameModeGet(GLUT_GAME_MODE_ACTIVE),
           glutGameModeGet(GLUT_GAME_MODE_POSSIBLE), glutGameModeGet(GLUT_GAME_MODE_WIDTH),
           glutGameModeGet(GLUT_GAME_MODE_HEIGHT), glutGameModeGet(GLUT_GAME_MODE_PIXEL_DEPTH),
           glutGameModeGet(GLUT_GAME_MODE_REFRESH_RATE), glutGameModeGet(GLUT_GAME_MODE_DISPLAY_CHANGED));
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(64, 48);
    glutCreateWindow("queries");
    glutSetColor(1, 1.0f, 0.5f, 0.25f);
    glutCopyColormap(1);
    printf("colour %g %g\n", glutGetColor(1, GLUT_RED), glutGetColor(0, GLUT_GREEN));
    printf("layers %d %d %d %d %d %d\n", glutLayerGet(GLUT_OVERLAY_POSSIBLE), glutLayerGet(GLUT_LAYER_IN_USE),
           glutLayerGet(GLUT_HAS_OVERLAY), glutLayerGet(GLUT_TRANSPARENT_INDEX),
           glutLayerGet(GLUT_NORMAL_DAMAGED), glutLayerGet(GLUT_OVERLAY_DAMAGED));
    printf("video %d\n", glutVideoResizeGet(GLUT_VIDEO_RESIZE_POSSIBLE));
    printf("joystick %d\n", glutDeviceGet(GLUT_HAS_JOYSTICK));
    show("before");
    glutGameModeString("320x200");
    show("asked");
    return 0;
}
"#;

#[test]
fn every_freeglut_function_links() {
    let mut names = Vec::new();
    for header in ["/usr/include/GL/freeglut_std.h", "/usr/include/GL/freeglut_ext.h"] {
        if !Path::new(header).exists() {
            eprintln!("notice: {header} is missing (freeglut3-dev); skipped");
            return;
        }
        names.extend(declared(header));
    }
    assert!(names.len() > 150, "{names:?}");
    // take the address of each, through softgl's own headers
    let mut c = String::from(
        "#include <GL/freeglut.h>\n#include <stdio.h>\ntypedef void (*any)(void);\nstatic any all[] = {\n",
    );
    for n in &names {
        c.push_str(&format!("    (any){n},\n"));
    }
    c.push_str("};\nint main(void) { printf(\"%d\\n\", (int)(sizeof all / sizeof all[0])); return 0; }\n");
    let dir = scratch("all");
    std::fs::write(dir.join("all.c"), c).unwrap();
    let out = Command::new(SOFTGL)
        .current_dir(&dir)
        .args(["cc", "-o", "all", "all.c", "-lglut", "-lGL"])
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let run = Command::new(dir.join("all")).output().unwrap();
    assert_eq!(String::from_utf8_lossy(&run.stdout).trim(), names.len().to_string());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn what_a_headless_glut_lacks_answers_as_freeglut_on_an_rgba_window() {
    let dir = scratch("queries");
    std::fs::write(dir.join("q.c"), QUERIES).unwrap();
    let out = Command::new(SOFTGL)
        .current_dir(&dir)
        .args(["cc", "-o", "q", "q.c", "-lglut", "-lGL"])
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let ours = Command::new(dir.join("q")).env_remove("SOFTGL_SIZE").output().unwrap();
    let ours = String::from_utf8_lossy(&ours.stdout).into_owned();
    // what freeglut 3.4 prints on an RGBA window under Xvfb, except that a
    // 320x200 game mode is possible here (a headless screen takes any size;
    // Xvfb's cannot change)
    let expected = "colour -1 -1\nlayers 0 0 0 0 0 -1\nvideo 0\njoystick 0\n\
                    before: 0 0 -1 -1 -1 -1 0\nasked: 0 1 320 200 -1 -1 0\n";
    assert_eq!(ours, expected);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn game_mode_is_a_window_of_the_asked_size() {
    let dir = scratch("game");
    let src = r#"
#include <GL/freeglut.h>
#include <stdio.h>
static void display(void) { glClearColor(1, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glutSwapBuffers(); }
int main(int argc, char **argv)
{
    int w;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutGameModeString("320x200:24@60");
    w = glutEnterGameMode();
    printf("%d %d %dx%d %d %d\n", w > 0, glutGameModeGet(GLUT_GAME_MODE_ACTIVE), glutGet(GLUT_WINDOW_WIDTH),
           glutGet(GLUT_WINDOW_HEIGHT), glutGameModeGet(GLUT_GAME_MODE_PIXEL_DEPTH),
           glutGameModeGet(GLUT_GAME_MODE_REFRESH_RATE));
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#;
    std::fs::write(dir.join("g.c"), src).unwrap();
    let out = Command::new(SOFTGL)
        .current_dir(&dir)
        .args(["run", "g.c", "-o", "g.png"])
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8_lossy(&out.stdout), "1 1 320x200 24 60\ng.png\n");
    let png = softgl_harness::compare::read_image(&dir.join("g.png")).unwrap();
    assert_eq!((png.width(), png.height()), (320, 200));
    let _ = std::fs::remove_dir_all(&dir);
}
