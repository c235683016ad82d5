//! Integration tests of `cel-preview`, in one binary: a module per area.

mod clipping_and_threads;
mod distance_line;
mod fast_path;
mod minification;
mod outline_width;
mod stability;
mod supersampling;
