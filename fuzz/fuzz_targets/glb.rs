//! Fuzzes the glb reader (see `fuzz/src/readers.rs`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = celkit_fuzz::readers::glb(data);
});
