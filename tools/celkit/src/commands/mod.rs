//! One module per command (or group of commands). Each exposes its clap
//! arguments, a `run` that returns the exit code, and the per-file entry
//! points that `celkit demo` (crate::demo) calls.

pub mod bake;
pub mod config;
pub mod info;
pub mod lines;
pub mod lint;
pub mod ninja;
pub mod render;
pub mod report;
pub mod shell;
pub mod texture;
