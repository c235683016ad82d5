//! The stability tests: each scene of `cel-stability` rendered small and
//! its measured values asserted, a module per input family.

mod hard_edges;
mod open_borders;
mod thin_parts;
mod uv_layouts;
mod z_offset;
