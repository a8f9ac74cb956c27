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
    for header in [
        "/usr/include/GL/freeglut_std.h",
        "/usr/include/GL/freeglut_ext.h",
        "/usr/include/GL/freeglut_ucall.h",
    ] {
        if !Path::new(header).exists() {
            eprintln!("notice: {header} is missing (freeglut3-dev); skipped");
            return;
        }
        names.extend(declared(header));
    }
    assert!(names.len() > 150, "{names:?}");
    // take the address of each, through softgl's own headers
    let mut c = String::from(
        "#include <GL/freeglut.h>\n#include <GL/freeglut_ucall.h>\n#include <stdio.h>\ntypedef void (*any)(void);\nstatic any all[] = {\n",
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

/// A program registering every callback a headless session calls through
/// freeglut 3.4's `*Ucall` functions, each with its own user data: each
/// callback prints its name and whether it got its pointer back.
const UCALL: &str = r#"
#include <GL/freeglut.h>
#include <GL/freeglut_ucall.h>
#include <stdarg.h>
#include <stdio.h>
enum { DISPLAY, RESHAPE, KEYBOARD, KEYBOARD_UP, SPECIAL, SPECIAL_UP, MOUSE, MOTION, PASSIVE, WHEEL,
       VISIBILITY, STATUS, IDLE, TIMER, MENU, MENU_STATUS, MENU_DESTROY, CLOSE, WARNING, ERROR, N };
static const char *names[N] = {"display", "reshape", "keyboard", "keyboard_up", "special", "special_up",
    "mouse", "motion", "passive", "wheel", "visibility", "status", "idle", "timer", "menu", "menu_status",
    "menu_destroy", "close", "warning", "error"};
static int data[N];
static int menu;
static void seen(int which, void *user) { printf("%s %s\n", names[which], user == &data[which] ? "ok" : "WRONG"); }
static void display(void *u) { seen(DISPLAY, u); glClear(GL_COLOR_BUFFER_BIT); glutSwapBuffers(); }
static void reshape(int w, int h, void *u) { (void)w; (void)h; seen(RESHAPE, u); }
static void keyboard(unsigned char k, int x, int y, void *u) { (void)k; (void)x; (void)y; seen(KEYBOARD, u); }
static void keyboard_up(unsigned char k, int x, int y, void *u) { (void)k; (void)x; (void)y; seen(KEYBOARD_UP, u); }
static void special(int k, int x, int y, void *u) { (void)k; (void)x; (void)y; seen(SPECIAL, u); }
static void special_up(int k, int x, int y, void *u) { (void)k; (void)x; (void)y; seen(SPECIAL_UP, u); }
static void mouse(int b, int s, int x, int y, void *u) { (void)b; (void)s; (void)x; (void)y; seen(MOUSE, u); }
static void motion(int x, int y, void *u) { (void)x; (void)y; seen(MOTION, u); }
static void passive(int x, int y, void *u) { (void)x; (void)y; seen(PASSIVE, u); }
static void wheel(int w, int d, int x, int y, void *u) { (void)w; (void)d; (void)x; (void)y; seen(WHEEL, u); }
static void visibility(int v, void *u) { (void)v; seen(VISIBILITY, u); }
static void status(int s, void *u) { (void)s; seen(STATUS, u); }
static void idle(void *u) { seen(IDLE, u); glutIdleFuncUcall(NULL, NULL); }
static void timer(int value, void *u) { seen(TIMER, u); printf("timer value %d\n", value); }
static void on_menu(int value, void *u) { seen(MENU, u); printf("menu value %d\n", value); }
static void menu_status(int s, int x, int y, void *u) { (void)s; (void)x; (void)y; seen(MENU_STATUS, u); }
static void menu_destroy(void *u) { seen(MENU_DESTROY, u); }
static void close_window(void *u) { seen(CLOSE, u); glutDestroyMenu(menu); }
static void warning(const char *fmt, va_list ap, void *u) { (void)fmt; (void)ap; seen(WARNING, u); }
static void error(const char *fmt, va_list ap, void *u) { (void)fmt; (void)ap; seen(ERROR, u); }
int main(int argc, char **argv)
{
    glutInitErrorFuncUcall(error, &data[ERROR]);
    glutInitWarningFuncUcall(warning, &data[WARNING]);
    /* before glutInit: an error, which the handler takes */
    glutTimerFuncUcall(0, timer, 0, &data[TIMER]);
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(32, 32);
    glutCreateWindow("ucall");
    glutDisplayFuncUcall(display, &data[DISPLAY]);
    glutReshapeFuncUcall(reshape, &data[RESHAPE]);
    glutKeyboardFuncUcall(keyboard, &data[KEYBOARD]);
    glutKeyboardUpFuncUcall(keyboard_up, &data[KEYBOARD_UP]);
    glutSpecialFuncUcall(special, &data[SPECIAL]);
    glutSpecialUpFuncUcall(special_up, &data[SPECIAL_UP]);
    glutMouseFuncUcall(mouse, &data[MOUSE]);
    glutMotionFuncUcall(motion, &data[MOTION]);
    glutPassiveMotionFuncUcall(passive, &data[PASSIVE]);
    glutMouseWheelFuncUcall(wheel, &data[WHEEL]);
    glutVisibilityFuncUcall(visibility, &data[VISIBILITY]);
    glutWindowStatusFuncUcall(status, &data[STATUS]);
    glutCloseFuncUcall(close_window, &data[CLOSE]);
    glutIdleFuncUcall(idle, &data[IDLE]);
    glutTimerFuncUcall(20, timer, 7, &data[TIMER]);
    glutMenuStatusFuncUcall(menu_status, &data[MENU_STATUS]);
    menu = glutCreateMenuUcall(on_menu, &data[MENU]);
    glutMenuDestroyFuncUcall(menu_destroy, &data[MENU_DESTROY]);
    glutAddMenuEntry("Pick", 42);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    /* a warning: freeglut warns of a NULL timer callback */
    glutTimerFuncUcall(0, NULL, 0, NULL);
    glutMainLoop();
    return 0;
}
"#;

#[test]
fn ucall_callbacks_get_their_user_data() {
    let dir = scratch("ucall");
    std::fs::write(dir.join("u.c"), UCALL).unwrap();
    let events = "key:a special:F1 click:left:5,5 move:3,3 drag:left:1,1:4,4:2 wheel:up idle:2 wait:50 \
                  menu:right:Pick";
    let out = Command::new(SOFTGL)
        .current_dir(&dir)
        .args(["run", "u.c", "-o", "u.png", "--timeout", "60", "--events", events])
        .env_remove("SOFTGL_LIBDIR")
        .env_remove("SOFTGL_INCLUDE")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(!stdout.contains("WRONG"), "{stdout}");
    for name in [
        "error",
        "warning",
        "display",
        "reshape",
        "keyboard",
        "keyboard_up",
        "special",
        "special_up",
        "mouse",
        "motion",
        "passive",
        "wheel",
        "visibility",
        "status",
        "idle",
        "timer",
        "menu",
        "menu_status",
        "close",
        "menu_destroy",
    ] {
        assert!(
            stdout.lines().any(|l| l == format!("{name} ok")),
            "{name} was not called:\n{stdout}"
        );
    }
    // the values travel beside the user data
    assert!(
        stdout.contains("timer value 7\n") && stdout.contains("menu value 42\n"),
        "{stdout}"
    );
    // the idle callback unregistered itself after its first call
    assert_eq!(stdout.matches("idle ok").count(), 1, "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}
