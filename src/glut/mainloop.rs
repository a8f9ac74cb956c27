//! glutMainLoop and glutMainLoopEvent: a deterministic session.
//!
//! Each glutMainLoopEvent does one thing: the initial reshape and display
//! of windows not shown yet, or the next scripted event (an `idle:N` event
//! gives one tick per call), followed by the window work it caused (resizes,
//! moves, visibility) and one display of every window with a redisplay
//! pending. glutMainLoop repeats it until the loop stops. When the script is
//! over, the event window is closed as if by the user, and
//! GLUT_ACTION_ON_WINDOW_CLOSE decides what follows.
//!
//! No GLUT lock is held while program code runs: each callback is fetched
//! under the lock, run without it, and the state is looked at again after.

use super::clock::IDLE_TICK_MS;
use super::script::{Event, Phase, Step};
use super::state::Glut;
use super::{GlutError, GlutResult, frames, present, with};
use crate::abi::glut as g;
use crate::client::api;
use crate::client::callbacks::Call;

/// Most timers one scripted event may fire (a timer that re-arms itself
/// with a zero delay would otherwise never let the clock move on).
const MAX_TIMERS_PER_EVENT: u32 = 100_000;
/// Most window work items (resize, move, show) handled in one step.
const MAX_WORK_PER_STEP: u32 = 1_000;
/// glutMainLoopEvent calls tolerated once the script is over and every
/// window is closed, before the session ends the process.
const MAX_CALLS_AFTER_END: u32 = 1_000;

/// glutMainLoop.
pub fn main_loop() -> GlutResult<()> {
    // The program ran before, and runs again if the loop returns.
    present::note_program_code();
    let result = run_main_loop();
    present::note_program_code();
    result
}

fn run_main_loop() -> GlutResult<()> {
    with(|g| -> GlutResult<()> {
        g.require_init("glutMainLoop")?;
        if g.windows.is_empty() {
            return Err(GlutError::new("ERROR:  glutMainLoop called with no windows created."));
        }
        g.session.running = true;
        g.session.stop = false;
        Ok(())
    })?;
    loop {
        step()?;
        if with(|g| g.session.stop || g.windows.is_empty()) {
            break;
        }
    }
    let action = with(|g| {
        g.session.running = false;
        g.options.action_on_close
    });
    frames::finish();
    deinitialize();
    if action == g::GLUT_ACTION_EXIT {
        exit_process();
    }
    Ok(())
}

/// glutMainLoopEvent.
pub fn main_loop_event() -> GlutResult<()> {
    // The program runs between the calls.
    present::note_program_code();
    with(|g| g.require_init("glutMainLoopEvent"))?;
    let result = step();
    present::note_program_code();
    result
}

/// glutExit: closes every window and forgets the session, as freeglut's
/// deinitialisation does.
pub fn glut_exit() -> GlutResult<()> {
    // Before glutInit there is nothing to end (freeglut returns quietly).
    if with(|g| g.require_init("glutExit")).is_err() {
        return Ok(());
    }
    frames::finish();
    deinitialize();
    Ok(())
}

enum Next {
    Event(Step),
    IdleTick,
    End,
    Nothing,
}

fn next_event(g: &mut Glut) -> Next {
    if g.session.idle_left > 0 {
        return Next::IdleTick;
    }
    let Some(step) = g.script.pop_front() else {
        return if g.windows.is_empty() { Next::Nothing } else { Next::End };
    };
    if let Event::Drag {
        button,
        from,
        to,
        steps,
    } = step.event
    {
        // Down, the moves, up: each its own event with its own redisplay.
        let sub = |event| Step {
            event,
            token: step.token.clone(),
            number: step.number,
        };
        let steps = steps.max(1) as i64;
        let mut expanded = vec![sub(Event::Button {
            button,
            phase: Phase::Down,
            at: Some(from),
        })];
        for i in 1..=steps {
            let lerp = |a: i32, b: i32| (a as i64 + (b as i64 - a as i64) * i / steps) as i32;
            expanded.push(sub(Event::Move {
                x: lerp(from.0, to.0),
                y: lerp(from.1, to.1),
            }));
        }
        expanded.push(sub(Event::Button {
            button,
            phase: Phase::Up,
            at: Some(to),
        }));
        for s in expanded.into_iter().rev() {
            g.script.push_front(s);
        }
        return next_event(g);
    }
    Next::Event(step)
}

/// One glutMainLoopEvent's worth of work.
fn step() -> GlutResult<()> {
    // Drawing the program did outside callbacks since the last step.
    with(|g| g.capture_drawing_outside_display(true));
    if process_work()? {
        return Ok(());
    }
    match with(next_event) {
        Next::Event(step) => run_event(&step)?,
        Next::IdleTick => idle_tick()?,
        Next::End => end_of_script()?,
        Next::Nothing => {
            let calls = with(|g| {
                g.session.calls_after_end += 1;
                g.session.calls_after_end
            });
            if calls > MAX_CALLS_AFTER_END {
                eprintln!(
                    "softgl: glutMainLoopEvent was called {MAX_CALLS_AFTER_END} times after the event script \
                     ended and the last window closed; ending the program"
                );
                exit_process();
            }
            return Ok(());
        }
    }
    process_work()?;
    Ok(())
}

/// The runtime error of a scripted event (status 2).
fn script_error(step: &Step, message: impl std::fmt::Display) -> GlutError {
    GlutError::usage(format!(
        "SOFTGL_EVENTS: token {} `{}`: {message}",
        step.number, step.token
    ))
}

fn run_event(step: &Step) -> GlutResult<()> {
    let Some(win) = with(|g| g.event_window()) else {
        // Every window is closed: only the clock can still move.
        match step.event {
            Event::Wait(ms) => wait(ms as u64)?,
            Event::Idle(n) => with(|g| g.session.idle_left = n),
            _ => {}
        }
        return Ok(());
    };
    match &step.event {
        &Event::Key { key, phase } => {
            if phase != Phase::Up {
                input_call(win, |g, w| {
                    w.callbacks.keyboard.map(|f| Call::Key(f, key, g.input.x, g.input.y))
                })?;
            }
            if phase != Phase::Down {
                input_call(win, |g, w| {
                    w.callbacks.keyboard_up.map(|f| Call::Key(f, key, g.input.x, g.input.y))
                })?;
            }
        }
        &Event::Special { key, phase } => {
            if phase != Phase::Up {
                input_call(win, |g, w| {
                    w.callbacks.special.map(|f| Call::Int3(f, key, g.input.x, g.input.y))
                })?;
            }
            if phase != Phase::Down {
                input_call(win, |g, w| {
                    w.callbacks.special_up.map(|f| Call::Int3(f, key, g.input.x, g.input.y))
                })?;
            }
        }
        &Event::Modifiers(bits) => with(|g| g.input.modifiers = bits),
        &Event::Button { button, phase, at } => {
            check_inside(step, win, at)?;
            let has_menu = with(|g| {
                if let Some((x, y)) = at {
                    g.input.x = x;
                    g.input.y = y;
                }
                menu_on_button(g, win, button).is_some()
            });
            if has_menu {
                // The attached menu opens on press and closes on release,
                // picking nothing (menu:... picks an entry).
                if phase != Phase::Up {
                    menu_in_use(win, true)?;
                }
                if phase != Phase::Down {
                    menu_in_use(win, false)?;
                }
            } else {
                if phase != Phase::Up {
                    with(|g| g.input.buttons |= 1 << button);
                    input_call(win, |g, w| {
                        w.callbacks
                            .mouse
                            .map(|f| Call::Int4(f, button, g::GLUT_DOWN, g.input.x, g.input.y))
                    })?;
                }
                if phase != Phase::Down {
                    input_call(win, |g, w| {
                        w.callbacks
                            .mouse
                            .map(|f| Call::Int4(f, button, g::GLUT_UP, g.input.x, g.input.y))
                    })?;
                    with(|g| g.input.buttons &= !(1 << button));
                }
            }
        }
        &Event::Move { x, y } => {
            let held = with(|g| {
                g.input.x = x;
                g.input.y = y;
                g.input.buttons != 0
            });
            // Motion callbacks get no modifiers (glutGetModifiers is invalid there).
            drawing_call(win, |_, w| {
                if held {
                    w.callbacks.motion.map(|f| Call::Int2(f, x, y))
                } else {
                    w.callbacks.passive_motion.map(|f| Call::Int2(f, x, y))
                }
            })?;
        }
        Event::Drag { .. } => unreachable!("drags are expanded by next_event"),
        &Event::Wheel { direction, at } => {
            check_inside(step, win, at)?;
            let has_wheel = with(|g| {
                if let Some((x, y)) = at {
                    g.input.x = x;
                    g.input.y = y;
                }
                g.windows.get(&win).is_some_and(|w| w.callbacks.mouse_wheel.is_some())
            });
            if has_wheel {
                input_call(win, |g, w| {
                    w.callbacks
                        .mouse_wheel
                        .map(|f| Call::Int4(f, 0, direction, g.input.x, g.input.y))
                })?;
            } else {
                // Without a wheel callback, freeglut reports wheel notches as
                // presses of buttons 3 (up) and 4 (down).
                let button = if direction > 0 { 3 } else { 4 };
                for state in [g::GLUT_DOWN, g::GLUT_UP] {
                    input_call(win, |g, w| {
                        w.callbacks
                            .mouse
                            .map(|f| Call::Int4(f, button, state, g.input.x, g.input.y))
                    })?;
                }
            }
        }
        &Event::Entry(entered) => {
            let state = if entered { g::GLUT_ENTERED } else { g::GLUT_LEFT };
            plain_call(win, |_, w| w.callbacks.entry.map(|f| Call::Int(f, state)))?;
        }
        &Event::Reshape { width, height } => with(|g| {
            if let Some(w) = g.windows.get_mut(&win) {
                w.pending_size = Some((width, height));
                w.fullscreen = false;
            }
        }),
        &Event::Idle(n) => {
            with(|g| g.session.idle_left = n);
            if n > 0 {
                idle_tick()?;
            }
        }
        &Event::Wait(ms) => wait(ms as u64)?,
        Event::Redisplay => with(|g| {
            if let Some(w) = g.windows.get_mut(&win) {
                w.needs_redisplay = true;
            }
        }),
        Event::Menu { button, path } => {
            let (menu, value) = with(|g| {
                let root = menu_on_button(g, win, *button)
                    .ok_or_else(|| format!("window {win} has no menu attached to mouse button {button}"))?;
                g.menus.resolve(root, path)
            })
            .map_err(|e| script_error(step, e))?;
            menu_in_use(win, true)?;
            menu_in_use(win, false)?;
            let call = with(|g| {
                let f = g.menus.menus.get(&menu)?.callback?;
                g.menus.current = Some(menu);
                g.set_current(win);
                Some(Call::Int(f, value))
            });
            if let Some(c) = call {
                c.run();
                with(|g| g.capture_drawing_outside_display(true));
            }
        }
        &Event::Window(id) => {
            let ok = with(|g| {
                let ok = g.windows.contains_key(&id);
                if ok {
                    g.session.event_window = Some(id);
                }
                ok
            });
            if !ok {
                let open: Vec<String> = with(|g| g.windows.keys().map(|k| k.to_string()).collect());
                return Err(script_error(
                    step,
                    format!("there is no window {id} (open: {})", open.join(" ")),
                ));
            }
        }
        Event::Show | Event::Hide => {
            let shown = step.event == Event::Show;
            with(|g| {
                if let Some(w) = g.windows.get_mut(&win) {
                    w.pending_shown = Some(shown);
                }
            })
        }
        Event::Close => close_by_user(win)?,
    }
    Ok(())
}

/// A click or wheel notch must land in the window: outside it, a window
/// system would give the event to another window, so the script is wrong.
fn check_inside(step: &Step, win: i32, at: Option<(i32, i32)>) -> GlutResult<()> {
    let Some((x, y)) = at else { return Ok(()) };
    let size = with(|g| g.windows.get(&win).map(|w| (w.width, w.height)));
    match size {
        Some((width, height)) if x < 0 || y < 0 || x >= width || y >= height => Err(script_error(
            step,
            format!(
                "{x},{y} is outside window {win}, which is {width}x{height} (positions go from 0,0 at the top left to {},{})",
                width - 1,
                height - 1
            ),
        )),
        _ => Ok(()),
    }
}

fn menu_on_button(g: &Glut, win: i32, button: i32) -> Option<i32> {
    let w = g.windows.get(&win)?;
    let menu = (*w.menus.get(usize::try_from(button).ok()?)?)?;
    g.menus.exists(menu).then_some(menu)
}

/// glutMenuStatusFunc / glutMenuStateFunc as a menu opens or closes.
fn menu_in_use(win: i32, in_use: bool) -> GlutResult<()> {
    let state = if in_use {
        g::GLUT_MENU_IN_USE
    } else {
        g::GLUT_MENU_NOT_IN_USE
    };
    let calls = with(|g| {
        g.set_current(win);
        let (x, y) = (g.input.x, g.input.y);
        [
            g.menu_status.map(|f| Call::Int3(f, state, x, y)),
            g.menu_state.map(|f| Call::Int(f, state)),
        ]
    });
    for c in calls.into_iter().flatten() {
        c.run();
    }
    Ok(())
}

/// Runs a callback of window `win` (if it still exists and has one) with
/// the window current.
fn plain_call(win: i32, pick: impl FnOnce(&Glut, &super::window::Window) -> Option<Call>) -> GlutResult<bool> {
    callback(win, false, false, pick)
}

/// Like [`plain_call`], for callbacks that may draw (motion): drawing there
/// into a single-buffered window is a frame.
fn drawing_call(win: i32, pick: impl FnOnce(&Glut, &super::window::Window) -> Option<Call>) -> GlutResult<bool> {
    callback(win, false, true, pick)
}

/// Like [`plain_call`], for keyboard/mouse callbacks: glutGetModifiers works inside.
fn input_call(win: i32, pick: impl FnOnce(&Glut, &super::window::Window) -> Option<Call>) -> GlutResult<bool> {
    callback(win, true, true, pick)
}

fn callback(
    win: i32,
    input: bool,
    may_draw: bool,
    pick: impl FnOnce(&Glut, &super::window::Window) -> Option<Call>,
) -> GlutResult<bool> {
    let call = with(|g| {
        let call = pick(g, g.windows.get(&win)?)?;
        g.set_current(win);
        if input {
            g.input.in_input_callback = true;
        }
        Some(call)
    });
    let Some(call) = call else { return Ok(false) };
    call.run();
    with(|g| {
        if input {
            g.input.in_input_callback = false;
        }
        if may_draw {
            g.capture_drawing_outside_display(true);
        }
    });
    Ok(true)
}

/// One idle tick: the idle callback, its redisplay, then the clock moves on
/// by [`IDLE_TICK_MS`] and the timers due by then fire.
fn idle_tick() -> GlutResult<()> {
    let idle = with(|g| {
        g.session.idle_left = g.session.idle_left.saturating_sub(1);
        g.idle
    });
    if let Some(f) = idle {
        Call::Void(f).run();
        with(|g| g.capture_drawing_outside_display(true));
        process_work()?;
    }
    wait(IDLE_TICK_MS)
}

/// The clock advances by `ms`; each timer due on the way fires at its due
/// time (in due order, then registration order), followed by its redisplay.
fn wait(ms: u64) -> GlutResult<()> {
    let target = with(|g| g.clock.now() + ms);
    for _ in 0..MAX_TIMERS_PER_EVENT {
        let Some(timer) = with(|g| g.clock.pop_due(target)) else {
            with(|g| g.clock.advance_to(target));
            return Ok(());
        };
        Call::Int(timer.callback, timer.value).run();
        with(|g| g.capture_drawing_outside_display(true));
        process_work()?;
    }
    with(|g| {
        g.warn(format!(
            "more than {MAX_TIMERS_PER_EVENT} timer callbacks in one scripted event; the rest wait for the next one"
        ));
        g.clock.advance_to(target);
    });
    Ok(())
}

/// Window work, one item at a time.
enum Job {
    Map(i32),
    Resize(i32, i32, i32),
    Move(i32, i32, i32),
    Show(i32, bool),
}

fn next_job(g: &mut Glut) -> Option<Job> {
    for w in g.windows.values_mut() {
        if !w.mapped {
            return Some(Job::Map(w.id));
        }
        if let Some((x, y)) = w.pending_position.take()
            && (x, y) != (w.x, w.y)
        {
            return Some(Job::Move(w.id, x, y));
        }
        if let Some((width, height)) = w.pending_size.take()
            && (width, height) != (w.width, w.height)
        {
            return Some(Job::Resize(w.id, width, height));
        }
        if let Some(shown) = w.pending_shown.take()
            && shown != w.shown
        {
            return Some(Job::Show(w.id, shown));
        }
    }
    None
}

/// Handles pending window work, then displays every window that needs it
/// once. Returns whether a window was shown for the first time.
fn process_work() -> GlutResult<bool> {
    let mut mapped = false;
    for _ in 0..MAX_WORK_PER_STEP {
        let Some(job) = with(next_job) else { break };
        match job {
            Job::Map(id) => {
                mapped = true;
                map_window(id)?;
            }
            Job::Resize(id, width, height) => {
                let ok = with(|g| resize_surface(g, id, width, height));
                if ok {
                    reshape(id)?;
                }
            }
            Job::Move(id, x, y) => {
                with(|g| {
                    if let Some(w) = g.windows.get_mut(&id) {
                        w.x = x;
                        w.y = y;
                    }
                });
                plain_call(id, |_, w| w.callbacks.position.map(|f| Call::Int2(f, x, y)))?;
            }
            Job::Show(id, shown) => {
                with(|g| {
                    if let Some(w) = g.windows.get_mut(&id) {
                        w.shown = shown;
                        w.needs_redisplay |= shown;
                    }
                });
                visibility(id, shown)?;
            }
        }
    }
    redisplay_all()?;
    Ok(mapped)
}

fn resize_surface(g: &mut Glut, id: i32, width: i32, height: i32) -> bool {
    let Some(w) = g.windows.get_mut(&id) else {
        return false;
    };
    if !w.surface.resize(api(), width, height) {
        let msg = format!("cannot resize window {id} to {width}x{height}");
        g.warn(msg);
        return false;
    }
    (w.width, w.height) = w.surface.size();
    w.last_frame_hash = w.surface.new_buffer_hash();
    // The resized context is current now.
    g.current = Some(id);
    g.set_current(id);
    true
}

/// The reshape callback (or the default glViewport) with the window's size,
/// then a redisplay.
fn reshape(id: i32) -> GlutResult<()> {
    let size = with(|g| {
        let w = g.windows.get_mut(&id)?;
        w.needs_redisplay = true;
        let size = (w.width, w.height);
        Some(size)
    });
    let Some((width, height)) = size else {
        return Ok(());
    };
    // A reshape callback may draw (some course programs call their display
    // function from it): in a single-buffered window that is a frame.
    let called = drawing_call(id, |_, w| w.callbacks.reshape.map(|f| Call::Int2(f, width, height)))?;
    if !called {
        // freeglut's default reshape.
        with(|g| {
            if g.set_current(id) {
                api().viewport(0, 0, width, height);
            }
        });
    }
    Ok(())
}

/// The window appears: its pending geometry takes effect without callbacks,
/// then the initial reshape, the visibility callbacks and a redisplay.
fn map_window(id: i32) -> GlutResult<()> {
    let shown = with(|g| {
        let w = g.windows.get_mut(&id)?;
        w.mapped = true;
        if let Some((x, y)) = w.pending_position.take() {
            (w.x, w.y) = (x, y);
        }
        if let Some(s) = w.pending_shown.take() {
            w.shown = s;
        }
        let shown = w.shown;
        if let Some((width, height)) = w.pending_size.take() {
            resize_surface(g, id, width, height);
        }
        Some(shown)
    });
    let Some(shown) = shown else { return Ok(()) };
    reshape(id)?;
    if shown {
        visibility(id, true)?;
    }
    Ok(())
}

fn visibility(id: i32, shown: bool) -> GlutResult<()> {
    let status = if shown { g::GLUT_FULLY_RETAINED } else { g::GLUT_HIDDEN };
    let visible = if shown { g::GLUT_VISIBLE } else { g::GLUT_NOT_VISIBLE };
    plain_call(id, |_, w| w.callbacks.window_status.map(|f| Call::Int(f, status)))?;
    plain_call(id, |_, w| w.callbacks.visibility.map(|f| Call::Int(f, visible)))?;
    Ok(())
}

/// One display of each shown window that has a redisplay pending (a display
/// that posts another one is displayed again after the next event).
fn redisplay_all() -> GlutResult<()> {
    let ids: Vec<i32> = with(|g| {
        g.windows
            .values()
            .filter(|w| w.needs_redisplay && w.mapped && w.shown)
            .map(|w| w.id)
            .collect()
    });
    for id in ids {
        display(id)?;
    }
    Ok(())
}

fn display(id: i32) -> GlutResult<()> {
    let call = with(|g| -> GlutResult<Option<Call>> {
        let Some(w) = g.windows.get_mut(&id) else {
            return Ok(None);
        };
        if !w.needs_redisplay {
            return Ok(None);
        }
        w.needs_redisplay = false;
        let f = w
            .callbacks
            .display
            .ok_or_else(|| GlutError::new(format!("ERROR:  No display callback registered for window {id}")))?;
        g.set_current(id);
        if g.in_display == 0 {
            g.session.display_swaps = 0;
            g.session.display_flushes = 0;
        }
        g.in_display += 1;
        Ok(Some(Call::Void(f)))
    })?;
    let Some(call) = call else { return Ok(()) };
    call.run();
    with(|g| {
        g.in_display -= 1;
        if g.in_display == 0 && g.windows.get(&id).is_some_and(|w| !w.is_double()) {
            // A single-buffered frame ends with its display callback.
            g.capture(id);
            if g.current == Some(id) {
                // What the next check for drawing outside callbacks would
                // find is this frame, until program code runs again.
                present::forget_program_code();
            }
        }
        if g.gldebug {
            let _ = g.report_gl_errors();
        }
    });
    Ok(())
}

/// Swaps in one display callback after which it is taken to draw in a loop
/// of its own, when nothing is left to do but return (a second swap could
/// still be a display that fills both buffers, and then returns: ending
/// there loses nothing but its close callback).
const LOOP_SWAPS_AT_END: u32 = 2;
/// The same with scripted events left, which a loop keeps from ever
/// running: only said, so it must be beyond doubt.
const LOOP_SWAPS_WITH_EVENTS: u32 = 100;

/// After glutSwapBuffers: a display callback that swaps again and again
/// without returning draws in a loop of its own (`for (;;) { draw; swap; }`);
/// see [`end_display_loop`].
pub fn after_swap() {
    let swaps = with(|g| {
        if g.in_display == 0 || !g.session.running {
            return 0;
        }
        g.session.display_swaps = g.session.display_swaps.saturating_add(1);
        g.session.display_swaps
    });
    if swaps >= LOOP_SWAPS_AT_END {
        end_display_loop("swapped buffers", swaps);
    }
}

/// Program flushes in one single-buffered display callback after which it
/// is taken to draw in a loop of its own (`for (;;) { draw; glFlush(); }`).
/// Higher than for swaps: a display that flushes after each of a few
/// objects and then returns is common, and ending it early would lose
/// what it draws after.
const LOOP_FLUSHES: u32 = 8;

/// After the program's glFlush/glFinish: in a single-buffered window, a
/// display callback that has flushed [`LOOP_FLUSHES`] times without
/// returning draws in a loop. From then on each flush is a frame (as each
/// swap is in a double-buffered window), and the program ends as
/// [`after_swap`] ends one that swaps in a loop.
pub fn after_flush() {
    if frames::in_own_flush() {
        return;
    }
    let flushes = with(|g| {
        let window = g.current?;
        let single = g.windows.get(&window).is_some_and(|w| !w.is_double());
        if g.in_display == 0 || !g.session.running || !single {
            return None;
        }
        g.session.display_flushes = g.session.display_flushes.saturating_add(1);
        let n = g.session.display_flushes;
        if n >= LOOP_FLUSHES {
            g.capture(window);
        }
        Some(n)
    });
    if let Some(n) = flushes.filter(|&n| n >= LOOP_FLUSHES) {
        end_display_loop("flushed", n);
    }
}

/// A display callback that presented `count` frames without returning
/// (`what`: how it presents them) draws in a loop of its own and would
/// never give the session back. When no scripted event is left (so the
/// session would end as soon as it returned) and the frames asked for have
/// been presented, the program ends here, as the session's end would end
/// it: the frames are written and the status is 0. With events left, they
/// can never run: that is said once, and the program runs on (until the
/// tool's timeout).
fn end_display_loop(what: &str, count: u32) {
    let events_left = with(|g| g.script.len() + g.session.idle_left as usize);
    if events_left > 0 {
        if count < LOOP_SWAPS_WITH_EVENTS {
            return;
        }
        with(|g| {
            if !std::mem::replace(&mut g.session.loop_reported, true) {
                g.warn(format!(
                    "the display callback {what} {count} times without returning: it draws in a loop, so \
                     the {events_left} scripted event(s) left can never run and the program will not end by itself"
                ));
            }
        });
        return;
    }
    if !frames::all_wanted_presented() {
        return;
    }
    if with(|g| g.config.verbose) {
        eprintln!(
            "softgl: the display callback draws in a loop ({what} without returning) and no scripted \
             event is left: the program ends after frame {}",
            frames::count()
        );
    }
    frames::finish();
    std::process::exit(if frames::write_failed() { 1 } else { 0 })
}

/// Destroys a window and its subwindows (deepest first), each after its
/// close callback.
pub fn destroy_window(id: i32) {
    let children = with(|g| {
        let w = g.windows.get_mut(&id)?;
        if w.closing {
            return None;
        }
        w.closing = true;
        Some(w.children.clone())
    });
    let Some(children) = children else { return };
    for c in children {
        destroy_window(c);
    }
    let _ = plain_call(id, |_, w| w.callbacks.close.map(Call::Void));
    with(|g| g.remove_window(id));
}

/// The user closes window `id` (the `close` event, or the end of the script).
fn close_by_user(id: i32) -> GlutResult<()> {
    destroy_window(id);
    match with(|g| g.options.action_on_close) {
        g::GLUT_ACTION_EXIT => exit_process(),
        g::GLUT_ACTION_GLUTMAINLOOP_RETURNS => with(|g| g.session.stop = true),
        _ => {}
    }
    Ok(())
}

fn end_of_script() -> GlutResult<()> {
    with(|g| g.session.ended = true);
    match with(|g| g.event_window()) {
        Some(id) => close_by_user(id),
        None => Ok(()),
    }
}

/// Destroys every window (with their close callbacks) and resets GLUT.
fn deinitialize() {
    while let Some(id) = with(|g| g.windows.values().find(|w| w.parent.is_none()).map(|w| w.id)) {
        destroy_window(id);
    }
    with(|g| g.deinitialize());
}

/// The session is over: the frames go out and the process exits like
/// freeglut's exit(0) (the program's atexit handlers run).
fn exit_process() -> ! {
    deinitialize();
    frames::finish();
    std::process::exit(if frames::write_failed() { 1 } else { 0 })
}
