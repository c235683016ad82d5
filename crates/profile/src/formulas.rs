//! The formulas of CONVENTIONS.md §4 and §5, as the one implementation that
//! lint, lines and preview share. Angles are radians unless a name says `deg`.

use crate::{LengthUnit, Profile, ShadeFormula};

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

impl Profile {
    /// The shade term `t` for vertex-colour R, `N·L` and ilm.G.
    ///
    /// Additive (default): `t = 0.5·(N·L + R) + R·k_g·(ilm.G − 0.5)`.
    /// Scaled: `t = R·(0.5·(N·L + 1) + k_g·(ilm.G − 0.5))`.
    /// Multiplicative: `t = N·L · 2·ilm.G · R`.
    /// The pixel is lit when `t ≥ 0.5` (see [`Profile::is_lit`]).
    pub fn shade_term(&self, r_vc: f32, n_dot_l: f32, ilm_g: f32) -> f32 {
        let k_g = self.shade.k_g;
        match self.shade.formula {
            ShadeFormula::Additive => 0.5 * (n_dot_l + r_vc) + r_vc * k_g * (ilm_g - 0.5),
            ShadeFormula::Scaled => r_vc * (0.5 * (n_dot_l + 1.0) + k_g * (ilm_g - 0.5)),
            ShadeFormula::Multiplicative => n_dot_l * 2.0 * ilm_g * r_vc,
        }
    }

    /// True where the toon shader puts the surface in light: `t ≥ 0.5`.
    /// Two places are shadow whatever the term says (CONVENTIONS.md §5):
    /// R = 0 under the additive formula, whose term reaches 0.5 there only
    /// for a light exactly along the normal; and ilm.G < 0.25 under the
    /// multiplicative one.
    pub fn is_lit(&self, r_vc: f32, n_dot_l: f32, ilm_g: f32) -> bool {
        if self.always_shadow_by_rule(r_vc, ilm_g) {
            return false;
        }
        self.shade_term(r_vc, n_dot_l, ilm_g) >= 0.5
    }

    /// The places [`Profile::is_lit`] puts in shadow before the shade term.
    fn always_shadow_by_rule(&self, r_vc: f32, ilm_g: f32) -> bool {
        match self.shade.formula {
            ShadeFormula::Additive => r_vc <= 0.0,
            ShadeFormula::Scaled => false,
            ShadeFormula::Multiplicative => ilm_g < 0.25,
        }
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
    /// the box lie at the corners; where the formula's rule (additive
    /// R ≤ 0, multiplicative ilm.G < 0.25) covers part of the box, that part
    /// is shadow and the rest is judged by its corners. The box is first widened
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
        let g = [ilm_g[0] - MARGIN, ilm_g[1] + MARGIN];
        // Whether the term reaches 0.5 at each corner of a box.
        let corners = |r: [f32; 2], g: [f32; 2]| {
            let mut lit = [false; 8];
            for (k, l) in lit.iter_mut().enumerate() {
                let term = self.shade_term(r[k & 1], nl[(k >> 1) & 1], g[k >> 2]);
                *l = term >= 0.5;
            }
            lit
        };
        // The formula's rule (additive: R ≤ 0; multiplicative: ilm.G below
        // the step) makes part of the box shadow whatever the term says: the
        // box has one answer, shadow, only when the term stays under 0.5
        // over the rest of it (its corners again).
        match self.shade.formula {
            ShadeFormula::Additive if r[0] <= 0.0 => {
                // R exactly 0 at every corner stays exactly 0 in any mix of them.
                if r[1] <= 0.0 || r_vc == [0.0, 0.0] {
                    return Some(false);
                }
                return (!corners([0.0, r[1]], g).contains(&true)).then_some(false);
            }
            ShadeFormula::Multiplicative if g[0] < STEP => {
                if g[1] < STEP {
                    return Some(false);
                }
                return (!corners(r, [STEP, g[1]]).contains(&true)).then_some(false);
            }
            _ => {}
        }
        let lit = corners(r, g);
        lit.iter().all(|&l| l == lit[0]).then_some(lit[0])
    }

    /// The smallest `N·L` that is lit at this R and ilm.G (CONVENTIONS.md
    /// §5: additive `1 − R·(1 + 2·k_g·(ilm.G − 0.5))`), or infinity where no
    /// light direction lights it.
    pub fn lit_threshold(&self, r_vc: f32, ilm_g: f32) -> f32 {
        if self.always_shadow_by_rule(r_vc, ilm_g) {
            return f32::INFINITY;
        }
        let k_g = self.shade.k_g;
        // t = slope·N·L + offset for each formula.
        let (slope, offset) = match self.shade.formula {
            ShadeFormula::Additive => (0.5, r_vc * (0.5 + k_g * (ilm_g - 0.5))),
            ShadeFormula::Scaled => (0.5 * r_vc, r_vc * (0.5 + k_g * (ilm_g - 0.5))),
            ShadeFormula::Multiplicative => (2.0 * ilm_g * r_vc, 0.0),
        };
        if slope > 0.0 {
            (0.5 - offset) / slope
        } else if offset >= 0.5 {
            f32::NEG_INFINITY
        } else {
            f32::INFINITY
        }
    }

    /// Specular weight: ilm.R where `max(N·H, 0)^shininess ≥ 1 − ilm.B`, else 0.
    #[inline]
    pub fn specular(&self, ilm_r: f32, ilm_b: f32, n_dot_h: f32) -> f32 {
        if self.highlight(ilm_b, n_dot_h) {
            ilm_r
        } else {
            0.0
        }
    }

    /// `max(N·H, 0)^shininess ≥ 1 − ilm.B`, as `f32::powf` decides it. For
    /// a whole shininess up to 256 the power is first taken in `f64` by
    /// multiplication (relative error below 2⁻⁴⁴); `powf` is within one
    /// `f32` ulp (2⁻²³) of the true power, so wherever the two sides differ
    /// by more than 2⁻²⁰ of a (normal, positive) threshold the answer is
    /// `powf`'s, and only the few samples closer than that pay for the call.
    #[inline]
    fn highlight(&self, ilm_b: f32, n_dot_h: f32) -> bool {
        let x = n_dot_h.max(0.0);
        let threshold = 1.0 - ilm_b;
        let s = self.shade.shininess;
        let whole = (1.0..=256.0).contains(&s) && s == (s as u32) as f32;
        if whole && threshold <= 0.0 {
            // A power of a number that is not negative is not below 0.
            return true;
        }
        if !whole || threshold.is_nan() || threshold <= 1e-30 {
            // Not a whole power, a threshold of 0 or less, near the
            // subnormals or not a number: powf decides.
            return powf_at_least(x, s, threshold);
        }
        let power = whole_power(x as f64, s as u32);
        let t = threshold as f64;
        let margin = t * (1.0 / (1u32 << 20) as f64);
        if power >= t + margin {
            true
        } else if power <= t - margin {
            false
        } else {
            powf_at_least(x, s, threshold)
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

    /// The profile's optional pixel clamp of the outline width
    /// (`outline.min_px`, `outline.max_px`) applied to a width of `px`
    /// pixels. A width of 0 (A = 0: no line) stays 0.
    pub fn clamp_outline_pixels(&self, px: f32) -> f32 {
        if px <= 0.0 {
            return px;
        }
        let o = &self.outline;
        let px = o.min_px.map_or(px, |min| px.max(min));
        o.max_px.map_or(px, |max| px.min(max))
    }

    /// Outline width in pixels on a viewport `height` pixels tall: the
    /// formula's world width at `depth` on screen, then the pixel clamp
    /// ([`Profile::clamp_outline_pixels`]).
    pub fn outline_width_pixels(&self, a: f32, g: f32, depth: f32, fov: f32, height: f32) -> f32 {
        let world = self.outline_width_world(a, g, depth, fov);
        self.clamp_outline_pixels(world_to_pixels(world, depth, fov, height))
    }

    /// Outline width in world units at view depth `depth` on a viewport
    /// `height` pixels tall: [`Profile::outline_width_world`] scaled so that
    /// it shows as [`Profile::outline_width_pixels`], the pixel clamp
    /// applied. Without a clamp it is the formula's width.
    pub fn outline_width_world_on_viewport(
        &self,
        a: f32,
        g: f32,
        depth: f32,
        fov: f32,
        height: f32,
    ) -> f32 {
        let world = self.outline_width_world(a, g, depth, fov);
        let px = world_to_pixels(world, depth, fov, height);
        if px > 0.0 && px.is_finite() {
            world * (self.clamp_outline_pixels(px) / px)
        } else {
            world
        }
    }

    /// Outline width in pixels at the profile's target view and `distance`.
    pub fn outline_width_target_pixels(&self, a: f32, g: f32, distance: f32) -> f32 {
        self.clamp_outline_pixels(self.outline_width_target_pixels_unclamped(a, g, distance))
    }

    /// [`Profile::outline_width_target_pixels`] before the pixel clamp:
    /// linear in A, for a caller that scales one value of A to many and
    /// then applies [`Profile::clamp_outline_pixels`].
    pub fn outline_width_target_pixels_unclamped(&self, a: f32, g: f32, distance: f32) -> f32 {
        let fov = self.target.fov_deg.to_radians();
        let world = self.outline_width_world(a, g, distance, fov);
        world_to_pixels(world, distance, fov, self.target.resolution[1] as f32)
    }

    /// Outline width in world units at the profile's target view and
    /// `distance`, the pixel clamp applied at the target resolution
    /// ([`Profile::outline_width_world_on_viewport`]).
    pub fn outline_width_target_world(&self, a: f32, g: f32, distance: f32) -> f32 {
        let fov = self.target.fov_deg.to_radians();
        let height = self.target.resolution[1] as f32;
        self.outline_width_world_on_viewport(a, g, distance, fov, height)
    }

    /// The farthest target camera distance (`target.distances`), or the
    /// reference distance `outline.d_ref` when the profile lists none.
    pub fn farthest_target_distance(&self) -> f32 {
        let far = self.target.distances.iter().copied().fold(0.0, f32::max);
        if far > 0.0 {
            far
        } else {
            self.outline.d_ref
        }
    }

    /// The length of a mesh edge `world_length` long in the unit of
    /// `tolerances.thickness_jump_per`: pixels at the target view from the
    /// farthest target distance (seen square-on), or world units.
    pub fn thickness_jump_length(&self, world_length: f32) -> f32 {
        match self.tolerances.thickness_jump_per {
            LengthUnit::WorldUnit => world_length,
            LengthUnit::TargetPixel => world_to_pixels(
                world_length,
                self.farthest_target_distance(),
                self.target.fov_deg.to_radians(),
                self.target.resolution[1] as f32,
            ),
        }
    }

    /// How far the hull is pushed away from the eye, view-space world units: `B·z_max`.
    pub fn outline_z_offset(&self, b: f32) -> f32 {
        b * self.outline.z_max
    }

    /// The camera distance beyond which the outline of a vertex with
    /// thickness `a` and distance coefficient `g` is under `min_pixels` wide
    /// at the target view, the pixel clamp applied; `None` when it never
    /// gets that thin, `Some(0)` when it is that thin at every distance.
    pub fn outline_subpixel_distance(&self, a: f32, g: f32, min_pixels: f32) -> Option<f32> {
        let o = &self.outline;
        if a > 0.0 {
            // A clamp on the right side of `min_pixels` decides alone; one
            // on the other side does not move the distance.
            if o.max_px.is_some_and(|max| max < min_pixels) {
                return Some(0.0);
            }
            if o.min_px.is_some_and(|min| min >= min_pixels) {
                return None;
            }
        }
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

/// `x^n` by repeated squaring: for `n ≤ 256` at most 16 products, each
/// rounding once, so within 2⁻⁴⁴ of the true power.
#[inline]
fn whole_power(mut x: f64, mut n: u32) -> f64 {
    let mut power = 1.0;
    while n > 0 {
        if n & 1 == 1 {
            power *= x;
        }
        x *= x;
        n >>= 1;
    }
    power
}

/// `x^s ≥ threshold` through `f32::powf`; kept out of line and cold so the
/// compiler does not call it ahead of the cheap test that makes it rare.
#[cold]
#[inline(never)]
fn powf_at_least(x: f32, s: f32, threshold: f32) -> bool {
    x.powf(s) >= threshold
}

#[cfg(test)]
mod tests {
    use super::world_to_pixels;
    use crate::Profile;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() < 1e-4 * b.abs().max(1.0)
    }

    #[test]
    fn the_highlight_test_answers_as_powf_does() {
        let mut p = Profile::ggxrd();
        let mut near = 0;
        for shininess in [32.0, 1.0, 7.0, 256.0, 2.5] {
            p.shade.shininess = shininess;
            for b in 0..=64 {
                let ilm_b = b as f32 / 64.0;
                let threshold = 1.0 - ilm_b;
                // The N·H whose power is the threshold, and its f32 neighbours.
                let root = threshold.max(0.0).powf(1.0 / shininess);
                let mut cases = vec![-0.5, 0.0, 0.3, 0.999, 1.0, 1.0001, f32::NAN];
                let mut x = root;
                for _ in 0..40 {
                    cases.extend([
                        x,
                        f32::from_bits(root.to_bits().saturating_sub(x.to_bits() - root.to_bits())),
                    ]);
                    x = f32::from_bits(x.to_bits() + 1);
                }
                for n_dot_h in cases {
                    let expected = n_dot_h.max(0.0).powf(shininess) >= threshold;
                    assert_eq!(
                        p.highlight(ilm_b, n_dot_h),
                        expected,
                        "shininess {shininess}, ilm.B {ilm_b}, N·H {n_dot_h}"
                    );
                    near += (n_dot_h.max(0.0).powf(shininess) == threshold) as usize;
                }
            }
        }
        assert!(near > 0, "no case on the threshold itself");
    }

    #[test]
    fn additive_shade_matches_conventions() {
        let p = Profile::ggxrd();
        // R = 1 and neutral ilm.G: the terminator at N·L = 0.
        assert!(p.is_lit(1.0, 0.0, 0.5));
        assert!(!p.is_lit(1.0, -0.001, 0.5));
        // R = 0.5 moves it to N·L = 0.5 (60° from the light).
        assert!(p.is_lit(0.5, 0.5, 0.5));
        assert!(!p.is_lit(0.5, 0.499, 0.5));
        // R = 0 is shadow whatever ilm.G and the light say.
        assert!(!p.is_lit(0.0, 1.0, 1.0));
        assert!(p.is_permanent_shadow(0.0, 0.5));
        // Every painted R above 0 can be lit; only ilm.G < 0.25 takes that away.
        assert!(!p.is_permanent_shadow(0.05, 0.5));
        assert!(p.is_permanent_shadow(1.0, 0.25 - 1e-3));
        assert!(p.is_permanent_shadow(0.3, 0.2));
        assert!(p.is_lit(1.0, -1.0, 0.75));
        // The closed form of CONVENTIONS §5: lit where N·L ≥ 1 − R·(1 + 2·k_g·(ilm.G − 0.5)).
        for (r, g) in [(1.0, 0.5), (0.5, 0.5), (0.8, 0.3), (0.2, 0.9)] {
            let threshold: f32 = 1.0 - r * (1.0 + 2.0 * p.shade.k_g * (g - 0.5));
            assert!(
                (p.lit_threshold(r, g) - threshold).abs() < 1e-6,
                "R {r} G {g}"
            );
            assert!(p.is_lit(r, threshold + 1e-4, g) && !p.is_lit(r, threshold - 1e-4, g));
        }
        assert_eq!(p.lit_threshold(0.0, 0.9), f32::INFINITY);
    }

    #[test]
    fn scaled_shade_keeps_the_earlier_default() {
        let p = Profile::builtin("ggxrd-scaled").unwrap();
        assert!(p.is_lit(1.0, 0.0, 0.5));
        assert!(!p.is_lit(1.0, -0.001, 0.5));
        // Any R below 0.5 is permanent shadow at neutral ilm.G.
        assert!(p.is_permanent_shadow(0.49, 0.5));
        assert!(!p.is_permanent_shadow(0.51, 0.5));
        assert!((p.lit_threshold(0.8, 0.5) - (1.0 / 0.8 - 1.0)).abs() < 1e-6);
    }

    #[test]
    fn the_lit_threshold_agrees_with_the_lit_test_under_every_profile() {
        for name in Profile::builtin_names() {
            let p = Profile::builtin(name).unwrap();
            for (r, g) in [(1.0, 0.5), (0.6, 0.4), (0.9, 0.7), (0.3, 0.6), (0.0, 0.5)] {
                let threshold = p.lit_threshold(r, g);
                for nl in [-1.0f32, -0.5, 0.0, 0.25, 0.5, 0.75, 1.0] {
                    if (nl - threshold).abs() > 1e-4 {
                        assert_eq!(
                            p.is_lit(r, nl, g),
                            nl > threshold,
                            "{name} R {r} G {g} N·L {nl}"
                        );
                    }
                }
            }
        }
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
                // A quarter of the boxes start at R = 0, where the additive
                // formula's R ≤ 0 rule meets the term.
                let r0 = if next() < 0.25 { 0.0 } else { next() };
                let (nl0, g0) = (next() * 2.0 - 1.0, next());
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
        // Boxes at R = 0 that reach the light have no single answer; those
        // that stay away from it, or are exactly 0, are shadow.
        let p = Profile::ggxrd();
        assert_eq!(p.lit_over([0.0, 0.0], [-1.0, 1.0], 1.0), Some(false));
        assert_eq!(p.lit_over([0.0, 0.3], [-1.0, -0.5], 0.5), Some(false));
        assert_eq!(p.lit_over([0.0, 0.3], [0.5, 1.0], 0.5), None);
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

    #[test]
    fn the_pixel_clamp_bounds_every_width_but_no_line() {
        let mut p = Profile::ggxrd();
        let fov = p.target.fov_deg.to_radians();
        let unclamped: Vec<f32> = [0.01, 0.5, 1.0]
            .iter()
            .flat_map(|&a| [0.5, 3.0, 40.0].map(|d| p.outline_width_target_pixels(a, 0.0, d)))
            .collect();
        assert!(unclamped.iter().any(|&px| px < 1.5) && unclamped.iter().any(|&px| px > 4.0));
        p.outline.min_px = Some(1.5);
        p.outline.max_px = Some(4.0);
        for a in [0.01, 0.5, 1.0] {
            for d in [0.5, 3.0, 40.0] {
                let px = p.outline_width_target_pixels(a, 0.0, d);
                assert!((1.5..=4.0).contains(&px), "A {a} at {d}: {px}");
                // The world width the hull uses shows as that many pixels.
                let world = p.outline_width_target_world(a, 0.0, d);
                assert!(
                    close(world_to_pixels(world, d, fov, 1080.0), px),
                    "A {a} at {d}"
                );
            }
        }
        // A = 0 is no line, clamp or not.
        assert_eq!(p.outline_width_target_pixels(0.0, 0.5, 3.0), 0.0);
        assert_eq!(p.outline_width_target_world(0.0, 0.5, 3.0), 0.0);
        // A width inside the bounds is the formula's.
        let q = Profile::ggxrd();
        assert_eq!(
            p.outline_width_target_pixels(0.5, 0.5, 3.0),
            q.outline_width_target_pixels(0.5, 0.5, 3.0)
        );
    }

    #[test]
    fn the_subpixel_distance_sees_the_pixel_clamp() {
        let mut p = Profile::ggxrd();
        let plain = p.outline_subpixel_distance(0.1, 0.0, 1.0).unwrap();
        // A floor at or above the limit: never under it.
        p.outline.min_px = Some(1.0);
        assert_eq!(p.outline_subpixel_distance(0.1, 0.0, 1.0), None);
        // A floor below the limit does not move where the width crosses it.
        p.outline.min_px = Some(0.5);
        assert_eq!(p.outline_subpixel_distance(0.1, 0.0, 1.0), Some(plain));
        // A ceiling below the limit: under it everywhere.
        p.outline.min_px = None;
        p.outline.max_px = Some(0.8);
        assert_eq!(p.outline_subpixel_distance(0.5, 1.0, 1.0), Some(0.0));
        p.outline.max_px = Some(3.0);
        assert_eq!(p.outline_subpixel_distance(0.1, 0.0, 1.0), Some(plain));
        // Where the width is crossed, the clamped width is the limit.
        p.outline.min_px = Some(0.5);
        let px = p.outline_width_target_pixels(0.1, 0.0, plain);
        assert!(close(px, 1.0), "{px}");
    }
}
