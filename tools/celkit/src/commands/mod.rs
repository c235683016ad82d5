//! One module per command (or group of commands). Each exposes its clap
//! arguments and a `run` that returns the exit code, and a `demo` stage.

pub mod bake;
pub mod demo;
pub mod info;
pub mod lines;
pub mod lint;
pub mod render;
pub mod texture;
