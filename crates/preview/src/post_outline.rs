//! The post-effect outline (the rival method of CONVENTIONS.md §4): edge
//! detection on the per-sample view depth and normal, in the manner of
//! Saito & Takahashi, "Comprehensible rendering of 3-D shapes" (SIGGRAPH
//! 1990). A covered sample is an edge when a neighbour `radius` samples away
//! (left, right, up, down) is background, is farther by more than
//! `depth_ratio` of the sample's depth, or has a normal more than
//! `crease_deg` away. Line weight is one width everywhere: a post-effect has
//! no per-vertex control, which is why the hull is the default.

use glam::Vec3;
use rayon::prelude::*;

use crate::raster::Grid;

/// Post-outline thresholds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PostOutline {
    /// Line width in output pixels (a whole number ≥ 1 works best).
    pub width_px: f32,
    /// Relative depth jump that makes an edge.
    pub depth_ratio: f32,
    /// Normal angle that makes a crease, degrees.
    pub crease_deg: f32,
}

impl Default for PostOutline {
    fn default() -> Self {
        PostOutline {
            width_px: 1.0,
            depth_ratio: 0.05,
            crease_deg: 60.0,
        }
    }
}

/// Marks the edge samples. `depth` is view depth (infinite where empty),
/// `normals` unit normals; `samples_per_pixel_side` scales the width.
pub fn detect_edges(
    grid: Grid,
    depth: &[f32],
    normals: &[Vec3],
    options: &PostOutline,
    samples_per_pixel_side: u32,
) -> Vec<bool> {
    let (w, h) = (grid.width as i64, grid.height as i64);
    let radius = ((options.width_px * samples_per_pixel_side as f32).round() as i64).max(1);
    let cos_crease = options.crease_deg.to_radians().cos();
    let mut edges = vec![false; depth.len()];
    edges
        .par_chunks_mut(grid.width as usize)
        .enumerate()
        .for_each(|(y, row)| {
            let y = y as i64;
            for (x, edge) in row.iter_mut().enumerate() {
                let x = x as i64;
                let i = (y * w + x) as usize;
                let d = depth[i];
                if !d.is_finite() {
                    continue;
                }
                let n = normals[i];
                for (dx, dy) in [(radius, 0), (-radius, 0), (0, radius), (0, -radius)] {
                    let (nx, ny) = (x + dx, y + dy);
                    if nx < 0 || ny < 0 || nx >= w || ny >= h {
                        continue;
                    }
                    let j = (ny * w + nx) as usize;
                    let dn = depth[j];
                    if !dn.is_finite()
                        || dn > d * (1.0 + options.depth_ratio)
                        || n.dot(normals[j]) < cos_crease
                    {
                        *edge = true;
                        break;
                    }
                }
            }
        });
    edges
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn silhouette_and_crease_are_edges_flat_interior_is_not() {
        let grid = Grid {
            width: 6,
            height: 1,
        };
        let inf = f32::INFINITY;
        let depth = [inf, 1.0, 1.0, 1.0, 1.0, 1.0];
        let normals = [Vec3::Z, Vec3::Z, Vec3::Z, Vec3::Z, Vec3::X, Vec3::X];
        let e = detect_edges(grid, &depth, &normals, &PostOutline::default(), 1);
        assert_eq!(e, vec![false, true, false, true, true, false]);
    }
}
