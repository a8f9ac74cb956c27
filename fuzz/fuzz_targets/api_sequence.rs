//! libFuzzer target: `cargo fuzz run api_sequence --sanitizer none`
//! (see docs/robustness.md). Any broken invariant aborts: a crash.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = softgl_fuzz::run(data) {
        eprintln!("invariant broken: {e}");
        std::process::abort();
    }
});
