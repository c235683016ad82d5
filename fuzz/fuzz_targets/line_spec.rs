//! Fuzzes the line_spec reader (see `fuzz/src/readers.rs`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = celkit_fuzz::readers::line_spec(data);
});
