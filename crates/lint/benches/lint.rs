//! Criterion benchmarks of the lint (filled in below).

fn main() {}
