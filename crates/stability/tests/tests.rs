//! The stability tests: each scene of `cel-stability` rendered small and
//! its measured values asserted, a module per input family.

mod hard_edges;
mod z_offset;
