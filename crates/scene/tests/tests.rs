//! Integration tests of `cel-scene`, in one binary: a module per area.

mod assets;
mod root;
mod save;
