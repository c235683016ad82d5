//! Integration tests of `cel-scene`, in one binary: a module per area.

mod assets;
mod save;
