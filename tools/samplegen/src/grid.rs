//! A ring-and-column lattice (what a lathe or a swept tube gives) turned into
//! an indexed triangle mesh with UVs. Rows and columns sit on chosen texel
//! coordinates of a UV region, so the texel rows and columns of the line
//! texture fall exactly on rings and columns of mesh edges (CONVENTIONS.md §6:
//! the topology follows the drawn lines).
//!
//! Each region is a cell of the atlas; its UV island stays [`GUTTER`] texels
//! inside the cell on every side, so neighbouring islands are two gutters
//! apart and no island touches the texture's edge: bilinear filtering at an
//! island's border reads only its own cell (the gutter texels are painted
//! with the island's colours and lines), however the sampler wraps.
//!
//! A row may be a pole (all its columns meet in one point: no degenerate
//! triangles are emitted there) or a hard edge (two vertex rings at one
//! position, one per side, so each side gets its own smoothing group). The
//! last column repeats the first one's position: the UV seam. Positions of
//! split copies are computed once and shared, so coincident corners are
//! bit-identical. Winding is made outward by the sign of the enclosed volume.

use glam::Vec3;

/// Side of the square texture atlas every sample texture uses, in texels.
pub const ATLAS: u32 = 256;

/// Texels between a UV island and the edge of its atlas cell, on every side.
pub const GUTTER: f32 = 1.0;

/// A rectangle of the atlas, in texels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// Left edge.
    pub x: f32,
    /// Top edge.
    pub y: f32,
    /// Width.
    pub w: f32,
    /// Height.
    pub h: f32,
}

impl Region {
    /// A region from its texel rectangle.
    pub const fn new(x: f32, y: f32, w: f32, h: f32) -> Region {
        Region { x, y, w, h }
    }

    /// The region's texel row (from its top) of lattice parameter `t`: the
    /// island runs from row [`GUTTER`] (t = 0) to `h − GUTTER` (t = 1).
    pub fn island_row(&self, t: f32) -> f32 {
        GUTTER + t * (self.h - 2.0 * GUTTER)
    }
}

/// One ring of the lattice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// Texel row inside the region (0 at the region's top; the island's
    /// first row is [`GUTTER`]).
    pub texel: f32,
    /// The ring is a hard edge: split into two vertex rings.
    pub hard: bool,
    /// The ring collapses to one point.
    pub pole: bool,
}

/// A mesh built by [`build`], before normals and colours.
#[derive(Debug, Clone, Default)]
pub struct Surface {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// `TEXCOORD_0` (glTF convention: v grows downwards in the image).
    pub uvs: Vec<[f32; 2]>,
    /// Smoothing group of each vertex: hard rows start a new group.
    pub groups: Vec<u32>,
    /// Lattice parameter `t` in [0, 1] (row position on the island) of each vertex.
    pub t: Vec<f32>,
    /// Triangle list.
    pub indices: Vec<u32>,
}

impl Surface {
    /// Appends `other`, shifting its indices and smoothing groups.
    pub fn append(&mut self, other: Surface) {
        let base = self.positions.len() as u32;
        let group_base = self.groups.iter().max().map_or(0, |g| g + 1);
        self.positions.extend(other.positions);
        self.uvs.extend(other.uvs);
        self.groups
            .extend(other.groups.into_iter().map(|g| g + group_base));
        self.t.extend(other.t);
        self.indices
            .extend(other.indices.into_iter().map(|i| i + base));
    }

    /// Triangles as index triples.
    pub fn triangles(&self) -> impl Iterator<Item = [usize; 3]> + '_ {
        self.indices
            .chunks_exact(3)
            .map(|c| [c[0] as usize, c[1] as usize, c[2] as usize])
    }
}

/// The grid lines of an island from [`GUTTER`] to `size − GUTTER`: both
/// ends, every multiple of `step` (counted from the cell's edge) between
/// them, and `extra`, sorted, duplicates merged.
fn grid_lines(size: f32, step: f32, extra: &[f32]) -> Vec<f32> {
    let (first, last) = (GUTTER, size - GUTTER);
    let mut lines: Vec<f32> = (1..)
        .map(|k| k as f32 * step)
        .take_while(|&v| v < last)
        .filter(|&v| v > first)
        .chain([first, last])
        .chain(extra.iter().copied())
        .collect();
    lines.sort_by(f32::total_cmp);
    lines.dedup();
    lines
}

/// Rows of an island of a region `height` texels tall (see [`grid_lines`]),
/// poles at both ends, plus the `extra` rows, with `hard` rows marked.
pub fn rows(height: f32, step: f32, extra: &[f32], hard: &[f32]) -> Vec<Row> {
    let all: Vec<f32> = extra.iter().chain(hard).copied().collect();
    grid_lines(height, step, &all)
        .into_iter()
        .map(|texel| Row {
            texel,
            hard: hard.contains(&texel),
            pole: texel == GUTTER || texel == height - GUTTER,
        })
        .collect()
}

/// Columns of an island of a region `width` texels wide (see [`grid_lines`]), plus `extra`.
pub fn columns(width: f32, step: f32, extra: &[f32]) -> Vec<f32> {
    grid_lines(width, step, extra)
}

/// Builds the lattice: `place(t, s)` gives the position for row parameter
/// `t` and column parameter `s` in [0, 1) over the island (`t` = 0 at row
/// [`GUTTER`], 1 at `height − GUTTER`; likewise `s` across).
pub fn build(
    region: Region,
    rows: &[Row],
    cols: &[f32],
    place: impl Fn(f32, f32) -> Vec3,
) -> Surface {
    let atlas = ATLAS as f32;
    let ncols = cols.len();
    let mut surface = Surface::default();
    // For each row: the ring below it (towards smaller t) and the ring above.
    let mut rings: Vec<(usize, usize)> = Vec::with_capacity(rows.len());
    let mut group = 0u32;
    for row in rows {
        let t = (row.texel - GUTTER) / (region.h - 2.0 * GUTTER);
        // Adding zero turns -0.0 into 0.0, so printed positions stay tidy.
        let place = |t: f32, s: f32| place(t, s) + Vec3::ZERO;
        let ring_positions: Vec<Vec3> = if row.pole {
            vec![place(t, 0.0); ncols]
        } else {
            let mut ring: Vec<Vec3> = cols[..ncols - 1]
                .iter()
                .map(|&c| place(t, (c - GUTTER) / (region.w - 2.0 * GUTTER)))
                .collect();
            ring.push(ring[0]);
            ring
        };
        let push_ring = |surface: &mut Surface, group: u32| {
            let start = surface.positions.len();
            for (k, &p) in ring_positions.iter().enumerate() {
                surface.positions.push(p);
                surface
                    .uvs
                    .push([(region.x + cols[k]) / atlas, (region.y + row.texel) / atlas]);
                surface.groups.push(group);
                surface.t.push(t);
            }
            start
        };
        let below = push_ring(&mut surface, group);
        let above = if row.hard {
            group += 1;
            push_ring(&mut surface, group)
        } else {
            below
        };
        rings.push((below, above));
    }
    for r in 0..rows.len() - 1 {
        let upper = rings[r].1;
        let lower = rings[r + 1].0;
        for c in 0..ncols - 1 {
            let (a, b) = ((upper + c) as u32, (upper + c + 1) as u32);
            let (c0, d) = ((lower + c) as u32, (lower + c + 1) as u32);
            if !rows[r].pole {
                surface.indices.extend([a, d, b]);
            }
            if !rows[r + 1].pole {
                surface.indices.extend([a, c0, d]);
            }
        }
    }
    if signed_volume(&surface) < 0.0 {
        for tri in surface.indices.chunks_exact_mut(3) {
            tri.swap(1, 2);
        }
    }
    surface
}

/// Six times the signed volume the triangles enclose (positive when they
/// wind counter-clockwise seen from outside).
pub fn signed_volume(surface: &Surface) -> f32 {
    let n = surface.positions.len().max(1) as f32;
    let centre = surface.positions.iter().copied().sum::<Vec3>() / n;
    surface
        .triangles()
        .map(|[a, b, c]| {
            let (p, q, r) = (
                surface.positions[a] - centre,
                surface.positions[b] - centre,
                surface.positions[c] - centre,
            );
            p.dot(q.cross(r))
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere() -> Surface {
        let region = Region::new(0.0, 0.0, 32.0, 16.0);
        let rows = rows(16.0, 4.0, &[], &[8.0]);
        let cols = columns(32.0, 4.0, &[]);
        build(region, &rows, &cols, |t, s| {
            let (theta, phi) = (std::f32::consts::PI * t, std::f32::consts::TAU * s);
            let ring = if t == 0.0 || t == 1.0 {
                0.0
            } else {
                theta.sin()
            };
            Vec3::new(ring * phi.sin(), theta.cos(), ring * phi.cos())
        })
    }

    #[test]
    fn sphere_has_no_degenerate_triangles_and_winds_outwards() {
        let s = sphere();
        assert!(signed_volume(&s) > 0.0);
        for [a, b, c] in s.triangles() {
            let (p, q, r) = (s.positions[a], s.positions[b], s.positions[c]);
            assert!(
                (q - p).cross(r - p).length() > 1e-6,
                "degenerate {a} {b} {c}"
            );
        }
        // 4 bands of 8 quads, the 2 pole bands give one triangle per quad.
        assert_eq!(s.indices.len() / 3, 8 * 2 * 2 + 8 * 2);
        // The island keeps its gutter inside the region.
        for uv in &s.uvs {
            let (x, y) = (uv[0] * 256.0, uv[1] * 256.0);
            assert!((GUTTER..=32.0 - GUTTER).contains(&x), "{x}");
            assert!((GUTTER..=16.0 - GUTTER).contains(&y), "{y}");
        }
    }

    #[test]
    fn hard_row_splits_into_two_groups_at_one_position() {
        let s = sphere();
        let at_equator: Vec<usize> = (0..s.positions.len())
            .filter(|&i| (s.uvs[i][1] - 8.0 / 256.0).abs() < 1e-6)
            .collect();
        assert_eq!(at_equator.len(), 2 * 9);
        let groups: std::collections::BTreeSet<u32> =
            at_equator.iter().map(|&i| s.groups[i]).collect();
        assert_eq!(groups.len(), 2);
        assert_eq!(s.positions[at_equator[0]], s.positions[at_equator[9]]);
    }

    #[test]
    fn seam_column_repeats_the_first_position_bit_for_bit() {
        let s = sphere();
        let ring = 9; // second row's ring starts after the 9 pole vertices
        assert_eq!(s.positions[ring], s.positions[ring + 8]);
        assert_ne!(s.uvs[ring], s.uvs[ring + 8]);
    }
}
