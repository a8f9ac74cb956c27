//! The virtual clock and the timer queue (glutTimerFunc, glutIdleFunc).
//!
//! Time in a headless session is a number of milliseconds since glutInit
//! that only the event script moves forward (`wait:MS`, and each `idle`
//! tick), so every run of a program sees the same times.

use super::GlutResult;
use super::state::Glut;
use crate::client::callbacks::{IntCb, VoidCb};

/// How far one idle tick moves the clock, in milliseconds.
pub const IDLE_TICK_MS: u64 = 10;

/// A glutTimerFunc registration.
#[derive(Clone, Copy, Debug)]
pub struct Timer {
    pub due: u64,
    /// Registration order: timers due at the same time fire in this order.
    pub seq: u64,
    pub callback: IntCb,
    pub value: i32,
}

#[derive(Default, Debug)]
pub struct Clock {
    now: u64,
    timers: Vec<Timer>,
    next_seq: u64,
}

impl Clock {
    /// Milliseconds since glutInit.
    pub fn now(&self) -> u64 {
        self.now
    }

    /// GLUT_ELAPSED_TIME, as the `int` glutGet returns.
    pub fn elapsed_ms(&self) -> i32 {
        self.now.min(i32::MAX as u64) as i32
    }

    pub fn add_timer(&mut self, delay_ms: u32, callback: IntCb, value: i32) {
        let seq = self.next_seq;
        self.next_seq += 1;
        self.timers.push(Timer {
            due: self.now + delay_ms as u64,
            seq,
            callback,
            value,
        });
    }

    /// Removes and returns the first timer due at or before `limit`, moving
    /// the clock to its due time (never backwards).
    pub fn pop_due(&mut self, limit: u64) -> Option<Timer> {
        let (index, _) = self
            .timers
            .iter()
            .enumerate()
            .filter(|(_, t)| t.due <= limit)
            .min_by_key(|(_, t)| (t.due, t.seq))?;
        let timer = self.timers.remove(index);
        self.now = self.now.max(timer.due);
        Some(timer)
    }

    /// Moves the clock forward to `t` (never backwards).
    pub fn advance_to(&mut self, t: u64) {
        self.now = self.now.max(t);
    }

    pub fn pending_timers(&self) -> usize {
        self.timers.len()
    }

    pub fn clear_timers(&mut self) {
        self.timers.clear();
    }
}

impl Glut {
    pub fn add_timer(&mut self, ms: u32, f: Option<IntCb>, value: i32) -> GlutResult<()> {
        self.require_init("glutTimerFunc")?;
        match f {
            Some(f) => self.clock.add_timer(ms, f, value),
            None => self.warn("Fatal error in program.  NULL timer callback not permitted"),
        }
        Ok(())
    }

    pub fn set_idle(&mut self, f: Option<VoidCb>) -> GlutResult<()> {
        self.require_init("glutIdleFunc")?;
        self.idle = f;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    extern "C" fn nothing_fn(_: i32) {}
    #[allow(non_upper_case_globals)]
    const nothing: IntCb = crate::client::callbacks::Handler::Plain(nothing_fn);

    #[test]
    fn timers_fire_by_due_time_then_registration() {
        let mut c = Clock::default();
        c.add_timer(30, nothing, 1);
        c.add_timer(10, nothing, 2);
        c.add_timer(30, nothing, 3);
        c.add_timer(10, nothing, 4);
        assert!(c.pop_due(5).is_none());
        let mut fired = Vec::new();
        while let Some(t) = c.pop_due(100) {
            fired.push((c.now(), t.value));
        }
        assert_eq!(fired, vec![(10, 2), (10, 4), (30, 1), (30, 3)]);
        assert_eq!(c.now(), 30);
        c.advance_to(100);
        c.add_timer(0, nothing, 5);
        assert_eq!(c.pop_due(100).map(|t| (t.due, t.value)), Some((100, 5)));
        c.advance_to(50);
        assert_eq!(c.elapsed_ms(), 100, "the clock never goes back");
    }
}
