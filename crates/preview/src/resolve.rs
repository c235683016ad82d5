//! The resolve: every pixel as the box-filtered mean of its samples in
//! linear light, each clamped to [0, 1] first (background samples weighted
//! by the background's alpha),
//! encoded to 8-bit sRGB through a table. A frame is resolved whole after
//! rasterizing it whole, or band by band, each band rasterized and resolved
//! while its buffers are in cache; both give the same bytes.

use cel_sampling::linear_to_srgb;
use rayon::prelude::*;

use crate::frame::{Frame, RowsDone};
use crate::image_out::Image;
use crate::raster::{bin_by_band, draw_band, Visibility, BAND_ROWS, EMPTY};
use crate::shading::{Prepared, RunCache, Shading};

/// 14-bit linear → 8-bit sRGB table.
fn srgb_lut() -> Vec<u8> {
    (0..16384)
        .map(|i| (linear_to_srgb(i as f32 / 16383.0) * 255.0).round() as u8)
        .collect()
}

/// The RGBA8 bytes of a pixel whose samples sum to `acc` (linear RGB
/// premultiplied, then coverage), `inv` being one over the sample count.
#[inline]
fn encode_pixel(acc: [f32; 4], inv: f32, lut: &[u8]) -> [u8; 4] {
    let encode = |v: f32| lut[((v.clamp(0.0, 1.0) * 16383.0) + 0.5) as usize];
    let alpha = acc[3] * inv;
    let mut out = [0u8; 4];
    for c in 0..3 {
        let premultiplied = acc[c] * inv;
        out[c] = encode(if alpha == 1.0 {
            // A pixel wholly covered (the most of them): x / 1 is x.
            premultiplied
        } else if alpha > 0.0 {
            premultiplied / alpha
        } else {
            0.0
        });
    }
    out[3] = (alpha.clamp(0.0, 1.0) * 255.0).round() as u8;
    out
}

/// What the resolve of one output row reuses from row to row: per sample
/// row of the pixel row, the colours of the samples shaded ahead and the
/// texels its textured lookups last decoded; and the triangles prepared
/// last.
#[derive(Default)]
pub(crate) struct RowScratch<'a> {
    colours: [Vec<[f32; 3]>; 4],
    runs: [RunCache; 4],
    prepared: Recent<'a>,
}

/// The triangles prepared last: a row's runs meet the triangles of the
/// sample rows above it again.
struct Recent<'a> {
    /// The id of each slot's triangle ([`EMPTY`] for none), apart from
    /// the slots so that finding one reads one cache line.
    ids: [u32; RECENT],
    slots: [Option<Prepared<'a>>; RECENT],
    /// The slot found last, tried first.
    last: usize,
    /// The slot filled next.
    next: usize,
}

/// Triangles [`Recent`] keeps.
const RECENT: usize = 16;

impl Default for Recent<'_> {
    fn default() -> Self {
        Recent {
            ids: [EMPTY; RECENT],
            slots: Default::default(),
            last: 0,
            next: 0,
        }
    }
}

impl<'a> Recent<'a> {
    /// Triangle `id` prepared, from the kept ones or made now.
    #[inline]
    fn get(&mut self, shading: &'a Shading, id: u32) -> &Prepared<'a> {
        if self.ids[self.last] != id {
            self.last = match self.ids.iter().position(|&kept| kept == id) {
                Some(slot) => slot,
                None => {
                    let slot = self.next;
                    self.next = (slot + 1) % RECENT;
                    self.slots[slot] = Some(shading.prepare(id));
                    self.ids[slot] = id;
                    slot
                }
            };
        }
        self.slots[self.last].as_ref().expect("prepared")
    }
}

/// Shades and resolves output row `py` into `row` (RGBA8). `ids` holds
/// the visibility of sample rows from `ids_row0` on; `edges` (post
/// outline), when given, covers the whole frame.
fn resolve_row<'a>(
    frame: &Frame,
    shading: &'a Shading,
    py: u32,
    row: &mut [u8],
    (ids, ids_row0): (&[u32], u32),
    edges: Option<&[bool]>,
    (lut, scratch): (&[u8], &mut RowScratch<'a>),
) {
    let options = frame.options;
    let f = options.samples_per_side();
    let bg = options.background;
    let inv = 1.0 / (f * f) as f32;
    let w = frame.grid.width;
    // A pixel of background samples only, summed as the loop below sums it.
    let background = {
        let mut acc = [0.0f32; 4];
        for _ in 0..f * f {
            for c in 0..3 {
                acc[c] += bg[c] * bg[3];
            }
            acc[3] += bg[3];
        }
        encode_pixel(acc, inv, lut)
    };
    let lines: [usize; 4] = std::array::from_fn(|sy| {
        let y = (py * f + (sy as u32).min(f - 1) - ids_row0) * w;
        y as usize
    });
    // Where each sample row's colours shaded ahead (a run on a textured
    // triangle, shaded as one when its first sample is met) end.
    let mut ahead = [0usize; 4];
    for colours in &mut scratch.colours[..f as usize] {
        colours.resize(w as usize, [0.0; 3]);
    }
    for px in 0..options.width {
        let o = px as usize * 4;
        let x0 = (px * f) as usize;
        let empty = (0..f as usize).all(|sy| {
            ids[lines[sy] + x0..lines[sy] + x0 + f as usize]
                .iter()
                .all(|&id| id == EMPTY)
        });
        if empty {
            row[o..o + 4].copy_from_slice(&background);
            continue;
        }
        let mut acc = [0.0f32; 4];
        for sy in 0..f as usize {
            let y = py * f + sy as u32;
            let line = lines[sy];
            let edge = |x: usize| edges.is_some_and(|e| e[y as usize * w as usize + x]);
            for x in x0..x0 + f as usize {
                let id = ids[line + x];
                if id == EMPTY {
                    for c in 0..3 {
                        acc[c] += bg[c] * bg[3];
                    }
                    acc[3] += bg[3];
                    continue;
                }
                let c = match shading.fixed(id) {
                    Some(c) if !edge(x) => c,
                    _ if x < ahead[sy] => scratch.colours[sy][x],
                    _ => {
                        let p = scratch.prepared.get(shading, id);
                        let run = &mut scratch.runs[sy];
                        if Shading::textured(p) && !edge(x) {
                            // The run of samples on this triangle from here.
                            let mut end = x + 1;
                            while end < w as usize && ids[line + end] == id && !edge(end) {
                                end += 1;
                            }
                            let colours = &mut scratch.colours[sy][x..end];
                            shading.shade_textured_run(p, (x as u32, y), colours, run);
                            ahead[sy] = end;
                            scratch.colours[sy][x]
                        } else {
                            shading.shade_prepared(p, x as u32, y, edge(x), run)
                        }
                    }
                };
                // Each sample is clamped to what the target holds before the
                // mean, as an engine's 8-bit multisampled target stores it,
                // so a highlight above 1 does not brighten its neighbours.
                acc[0] += c[0].clamp(0.0, 1.0);
                acc[1] += c[1].clamp(0.0, 1.0);
                acc[2] += c[2].clamp(0.0, 1.0);
                acc[3] += 1.0;
            }
        }
        row[o..o + 4].copy_from_slice(&encode_pixel(acc, inv, lut));
    }
}

fn image(frame: &Frame, rgba: Vec<u8>) -> Image {
    Image {
        width: frame.options.width,
        height: frame.options.height,
        rgba,
    }
}

/// Resolves a frame rasterized whole (the post outline needs every
/// sample's neighbours before any pixel can be shaded).
pub(crate) fn resolve(
    frame: &Frame,
    shading: &Shading,
    visibility: &Visibility,
    edges: Option<&[bool]>,
    rows_done: RowsDone,
) -> Image {
    let lut = srgb_lut();
    let options = frame.options;
    let mut rgba = vec![0u8; options.width as usize * options.height as usize * 4];
    rgba.par_chunks_mut(options.width as usize * 4)
        .enumerate()
        .for_each_init(RowScratch::default, |scratch, (py, row)| {
            resolve_row(
                frame,
                shading,
                py as u32,
                row,
                (&visibility.ids, 0),
                edges,
                (&lut, scratch),
            );
            rows_done(1);
        });
    image(frame, rgba)
}

/// Rasterizes and resolves band by band: each band's visibility is
/// shaded while it is still in cache, and the frame never holds a
/// whole-frame depth or id buffer. Same bytes as [`resolve`] after
/// [`crate::raster::rasterize`].
pub(crate) fn render_in_bands(frame: &Frame, shading: &Shading, rows_done: RowsDone) -> Image {
    let lut = srgb_lut();
    let options = frame.options;
    let f = options.samples_per_side() as usize;
    let width = frame.grid.width as usize;
    let bins = bin_by_band(frame.grid, &frame.triangles);
    let row_bytes = options.width as usize * 4;
    let mut rgba = vec![0u8; row_bytes * options.height as usize];
    rgba.par_chunks_mut(row_bytes * BAND_ROWS / f)
        .zip(bins.par_iter())
        .enumerate()
        .for_each_init(
            || (Vec::new(), Vec::new(), RowScratch::default()),
            |(depth, ids, scratch): &mut (Vec<f32>, Vec<u32>, RowScratch),
             (band, (pixels, bin))| {
                let sample_rows = pixels.len() / row_bytes * f;
                depth.resize(sample_rows * width, 0.0);
                ids.resize(sample_rows * width, 0);
                draw_band(width, band, &frame.triangles, bin, frame.late, depth, ids);
                let row0 = (band * BAND_ROWS) as u32;
                for (k, row) in pixels.chunks_mut(row_bytes).enumerate() {
                    let py = row0 / f as u32 + k as u32;
                    resolve_row(frame, shading, py, row, (ids, row0), None, (&lut, scratch));
                }
                rows_done((pixels.len() / row_bytes) as u32);
            },
        );
    image(frame, rgba)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Geometry;
    use crate::options::{OutlineMode, RenderOptions};
    use crate::raster::rasterize;
    use crate::render_model::Model;
    use crate::shapes::bumpy_sphere;
    use cel_profile::Profile;

    #[test]
    fn band_by_band_gives_the_bytes_of_the_whole_frame_path() {
        let profile = Profile::ggxrd();
        let model = Model::from_geometry(Geometry::from_primitives(
            &[bumpy_sphere(60, 41, 0.04)],
            &profile,
        ));
        for (ssaa, outline) in [
            (1, OutlineMode::Hull),
            (4, OutlineMode::Hull),
            (16, OutlineMode::None),
        ] {
            // 77 rows: the last band is a partial one at every ssaa.
            let options = RenderOptions {
                width: 90,
                height: 77,
                ssaa,
                outline,
                ..RenderOptions::default()
            };
            let frame = Frame::new(&model, &profile, &options).unwrap();
            let shading = Shading::new(&frame);
            let whole = rasterize(frame.grid, &frame.triangles, frame.late);
            let expected = resolve(&frame, &shading, &whole, None, &|_| {});
            let banded = render_in_bands(&frame, &shading, &|_| {});
            assert!(banded == expected, "ssaa {ssaa}, {outline:?}");
            assert!(whole.ids.contains(&EMPTY));
            assert!(
                whole
                    .ids
                    .iter()
                    .any(|&id| id as usize >= frame.late && id != EMPTY)
                    == (outline == OutlineMode::Hull)
            );
        }
    }
}
