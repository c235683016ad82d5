//! Fuzzes the pack_job reader (see `fuzz/src/readers.rs`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = celkit_fuzz::readers::pack_job(data);
});
