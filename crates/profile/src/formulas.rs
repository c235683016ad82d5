//! The formulas of CONVENTIONS.md §4 and §5, as the one implementation that
//! lint, lines and preview share. Angles are radians unless a name says `deg`.

use crate::{Profile, ShadeFormula};

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

impl Profile {
    /// The shade term `t` for vertex-colour R, `N·L` and ilm.G.
    ///
    /// Additive (default): `t = R·(0.5·(N·L + 1) + k_g·(ilm.G − 0.5))`.
    /// Multiplicative: `t = N·L · 2·ilm.G · R`.
    /// Either way the pixel is lit when `t ≥ 0.5` (see [`Profile::is_lit`]).
    pub fn shade_term(&self, r_vc: f32, n_dot_l: f32, ilm_g: f32) -> f32 {
        match self.shade.formula {
            ShadeFormula::Additive => {
                r_vc * (0.5 * (n_dot_l + 1.0) + self.shade.k_g * (ilm_g - 0.5))
            }
            ShadeFormula::Multiplicative => n_dot_l * 2.0 * ilm_g * r_vc,
        }
    }

    /// True where the toon shader puts the surface in light.
    pub fn is_lit(&self, r_vc: f32, n_dot_l: f32, ilm_g: f32) -> bool {
        if self.shade.formula == ShadeFormula::Multiplicative && ilm_g < 0.25 {
            return false;
        }
        self.shade_term(r_vc, n_dot_l, ilm_g) >= 0.5
    }

    /// True where no light direction can light the surface (R = 0, or ilm.G
    /// low enough): the "always in shadow" areas the lint reports.
    pub fn is_permanent_shadow(&self, r_vc: f32, ilm_g: f32) -> bool {
        !self.is_lit(r_vc, 1.0, ilm_g)
    }

    /// The lit test's one answer over a box of inputs, if it has one:
    /// `Some(lit)` when every shadow offset in `r_vc = [lo, hi]` and every
    /// `N·L` in `n_dot_l = [lo, hi]` gives `lit`, `None` when the box holds
    /// both answers. See [`Profile::lit_over_range`].
    pub fn lit_over(&self, r_vc: [f32; 2], n_dot_l: [f32; 2], ilm_g: f32) -> Option<bool> {
        self.lit_over_range(r_vc, n_dot_l, [ilm_g, ilm_g])
    }

    /// [`Profile::lit_over`] with ilm.G too in a range `[lo, hi]` (a
    /// triangle of a textured material: the texels its UVs reach). Every
    /// shade term is multilinear in R, N·L and ilm.G, so its extremes over
    /// the box lie at the corners; the multiplicative variant's step at
    /// ilm.G = 0.25 adds the corners on that plane. The box is first widened
    /// by a margin far above float rounding, so that a sample evaluated on
    /// its own inside the box cannot come out the other way.
    pub fn lit_over_range(
        &self,
        r_vc: [f32; 2],
        n_dot_l: [f32; 2],
        ilm_g: [f32; 2],
    ) -> Option<bool> {
        const MARGIN: f32 = 1e-4;
        const STEP: f32 = 0.25;
        let r = [r_vc[0] - MARGIN, r_vc[1] + MARGIN];
        let nl = [n_dot_l[0] - MARGIN, n_dot_l[1] + MARGIN];
        let (g0, g1) = (ilm_g[0] - MARGIN, ilm_g[1] + MARGIN);
        let step = self.shade.formula == ShadeFormula::Multiplicative && g0 < STEP && STEP < g1;
        let gs = [g0, g1, if step { STEP } else { g1 }];
        let first = self.is_lit(r[0], nl[0], g0);
        gs.iter()
            .all(|&g| {
                r.iter()
                    .all(|&r| nl.iter().all(|&nl| self.is_lit(r, nl, g) == first))
            })
            .then_some(first)
    }

    /// Specular weight: ilm.R where `max(N·H, 0)^shininess ≥ 1 − ilm.B`, else 0.
    pub fn specular(&self, ilm_r: f32, ilm_b: f32, n_dot_h: f32) -> f32 {
        if n_dot_h.max(0.0).powf(self.shade.shininess) >= 1.0 - ilm_b {
            ilm_r
        } else {
            0.0
        }
    }

    /// The factor a colour channel is multiplied by for the inner-line mask:
    /// `lerp(line_colour, 1, ilm.A)`.
    pub fn line_factor(&self, line_mask: f32, line_colour: f32) -> f32 {
        lerp(line_colour, 1.0, line_mask)
    }

    /// Outline (hull) width in world units at view depth `depth` for a
    /// vertical field of view `fov`:
    /// `w = W·(2·A)·lerp(1, (d/d_ref)·(tan(fov/2)/tan(fov_ref/2)), G)`.
    pub fn outline_width_world(&self, a: f32, g: f32, depth: f32, fov: f32) -> f32 {
        let o = &self.outline;
        let screen_scale =
            (depth / o.d_ref) * ((fov * 0.5).tan() / (o.fov_ref_deg.to_radians() * 0.5).tan());
        o.width * (2.0 * a) * lerp(1.0, screen_scale, g)
    }

    /// Outline width in pixels on a viewport `height` pixels tall.
    pub fn outline_width_pixels(&self, a: f32, g: f32, depth: f32, fov: f32, height: f32) -> f32 {
        let world = self.outline_width_world(a, g, depth, fov);
        world_to_pixels(world, depth, fov, height)
    }

    /// Outline width in pixels at the profile's target view and `distance`.
    pub fn outline_width_target_pixels(&self, a: f32, g: f32, distance: f32) -> f32 {
        let fov = self.target.fov_deg.to_radians();
        self.outline_width_pixels(a, g, distance, fov, self.target.resolution[1] as f32)
    }

    /// How far the hull is pushed away from the eye, view-space world units: `B·z_max`.
    pub fn outline_z_offset(&self, b: f32) -> f32 {
        b * self.outline.z_max
    }

    /// The camera distance beyond which the outline of a vertex with
    /// thickness `a` and distance coefficient `g` is under `min_pixels` wide
    /// at the target view; `None` when it never gets that thin, `Some(0)`
    /// when it is that thin at every distance.
    pub fn outline_subpixel_distance(&self, a: f32, g: f32, min_pixels: f32) -> Option<f32> {
        let o = &self.outline;
        let t = (self.target.fov_deg.to_radians() * 0.5).tan();
        let t_ref = (o.fov_ref_deg.to_radians() * 0.5).tan();
        let h = self.target.resolution[1] as f32;
        // px(d) = k·((1−G) + G·d·t/(d_ref·t_ref)) / (2·d·t / H·min), with k = W·2A.
        let k = o.width * 2.0 * a * h / min_pixels;
        if k <= 0.0 {
            return Some(0.0);
        }
        let denominator = t * (2.0 - k * g / (o.d_ref * t_ref));
        if denominator <= 0.0 {
            return None;
        }
        Some(k * (1.0 - g) / denominator)
    }
}

/// A length in world units at view depth `depth` as pixels on a viewport
/// `height` pixels tall with vertical field of view `fov`.
pub fn world_to_pixels(world: f32, depth: f32, fov: f32, height: f32) -> f32 {
    world / (2.0 * depth * (fov * 0.5).tan()) * height
}

#[cfg(test)]
mod tests {
    use crate::Profile;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() < 1e-4 * b.abs().max(1.0)
    }

    #[test]
    fn additive_shade_matches_conventions() {
        let p = Profile::ggxrd();
        assert!(p.is_lit(1.0, 0.0, 0.5));
        assert!(!p.is_lit(1.0, -0.001, 0.5));
        assert!(p.is_permanent_shadow(0.0, 0.5));
        assert!(p.is_permanent_shadow(1.0, 0.25 - 1e-3));
        assert!(p.is_lit(1.0, -1.0, 0.75));
    }

    #[test]
    fn lit_over_a_box_agrees_with_every_point_in_it() {
        // A small deterministic generator: no crate for a few lines.
        let mut state = 0x2545_f491_u32;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            state as f32 / u32::MAX as f32
        };
        let mut decided = [0u32; 2];
        for name in Profile::builtin_names() {
            let profile = Profile::builtin(name).expect("built in");
            for _ in 0..4000 {
                let (r0, nl0, g0) = (next(), next() * 2.0 - 1.0, next());
                let (dr, dnl, dg) = (next() * 0.3, next() * 0.6, next() * 0.2);
                let box_r = [r0, (r0 + dr).min(1.0)];
                let box_nl = [nl0, (nl0 + dnl).min(1.0)];
                // Half the boxes hold one ilm.G, half a range of them.
                let box_g = [g0, if next() < 0.5 { g0 } else { (g0 + dg).min(1.0) }];
                let answer = profile.lit_over_range(box_r, box_nl, box_g);
                if box_g[0] == box_g[1] {
                    assert_eq!(answer, profile.lit_over(box_r, box_nl, g0));
                }
                let Some(lit) = answer else {
                    continue;
                };
                decided[lit as usize] += 1;
                for _ in 0..16 {
                    let r = box_r[0] + (box_r[1] - box_r[0]) * next();
                    let nl = box_nl[0] + (box_nl[1] - box_nl[0]) * next();
                    let g = box_g[0] + (box_g[1] - box_g[0]) * next();
                    assert_eq!(profile.is_lit(r, nl, g), lit, "R {r} N·L {nl} G {g}");
                }
            }
        }
        // Both answers occur, so the test is not vacuous.
        assert!(decided[0] > 100 && decided[1] > 100, "{decided:?}");
        // A box across the terminator has no single answer.
        let p = Profile::ggxrd();
        assert_eq!(p.lit_over([1.0, 1.0], [-0.1, 0.1], 0.5), None);
        assert_eq!(p.lit_over([1.0, 1.0], [0.2, 0.9], 0.5), Some(true));
        assert_eq!(p.lit_over([1.0, 1.0], [-0.9, -0.2], 0.5), Some(false));
        // ilm.G from neutral to "always lit" on a lit face stays lit; a range
        // that reaches permanent shadow does not.
        assert_eq!(
            p.lit_over_range([1.0, 1.0], [0.2, 0.9], [0.5, 0.8]),
            Some(true)
        );
        assert_eq!(p.lit_over_range([1.0, 1.0], [0.2, 0.9], [0.1, 0.5]), None);
        // The multiplicative step inside the range: no single answer on a lit face.
        let m = Profile::builtin("ggxrd-multiplicative").unwrap();
        assert_eq!(m.lit_over_range([1.0, 1.0], [0.9, 1.0], [0.2, 0.9]), None);
        assert_eq!(
            m.lit_over_range([1.0, 1.0], [0.9, 1.0], [0.3, 0.9]),
            Some(true)
        );
    }

    #[test]
    fn multiplicative_shade() {
        let p = Profile::builtin("ggxrd-multiplicative").unwrap();
        assert!(p.is_lit(1.0, 0.5, 0.5));
        assert!(!p.is_lit(1.0, 0.49, 0.5));
        assert!(!p.is_lit(1.0, 1.0, 0.24));
    }

    #[test]
    fn outline_width_follows_g() {
        let p = Profile::ggxrd();
        let fov = p.outline.fov_ref_deg.to_radians();
        let d = p.outline.d_ref;
        // At the reference view, G does not matter and A = 0.5 gives W.
        assert!(close(
            p.outline_width_world(0.5, 0.0, d, fov),
            p.outline.width
        ));
        assert!(close(
            p.outline_width_world(0.5, 1.0, d, fov),
            p.outline.width
        ));
        // G = 0: fixed world width, so pixels halve when distance doubles.
        let px1 = p.outline_width_pixels(0.5, 0.0, d, fov, 1080.0);
        let px2 = p.outline_width_pixels(0.5, 0.0, 2.0 * d, fov, 1080.0);
        assert!(close(px1, 2.0 * px2));
        // G = 1: fixed on screen, for any distance and zoom.
        let s1 = p.outline_width_pixels(0.5, 1.0, d, fov, 1080.0);
        let s2 = p.outline_width_pixels(0.5, 1.0, 3.0 * d, fov * 0.5, 1080.0);
        assert!(close(s1, s2));
        // Doubling A doubles the width.
        assert!(close(
            p.outline_width_world(1.0, 0.3, 5.0, fov),
            2.0 * p.outline_width_world(0.5, 0.3, 5.0, fov)
        ));
    }

    #[test]
    fn subpixel_distance_is_where_width_reaches_one_pixel() {
        let p = Profile::ggxrd();
        for g in [0.0, 0.25, 0.4] {
            let d = p.outline_subpixel_distance(0.5, g, 1.0).unwrap();
            assert!(
                close(p.outline_width_target_pixels(0.5, g, d), 1.0),
                "g={g} d={d}"
            );
        }
        // With G = 0.5 the width tends to about 1.007 px far away: never under one pixel.
        assert_eq!(p.outline_subpixel_distance(0.5, 0.5, 1.0), None);
        assert_eq!(p.outline_subpixel_distance(0.5, 1.0, 1.0), None);
        assert_eq!(p.outline_subpixel_distance(0.0, 0.0, 1.0), Some(0.0));
    }
}
