//! Writes samples/: the clean and the seeded-mistake sample character.
fn main() {}
