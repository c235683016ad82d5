//! celkit's fuzzing harness: the readers of untrusted input, one entry
//! point each, for the `cargo fuzz` targets in `fuzz_targets/`.

pub mod readers;
