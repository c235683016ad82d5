//! Channel views built in code for the rule tests.

use cel_profile::Profile;

use super::{ChannelView, ShadowShares};
use crate::{Depth, Plane, Preset, Role, Slot};

fn slot(role: Role) -> &'static Slot {
    let preset = Preset::builtin("ggxrd-ilm").expect("built-in preset");
    let slot = preset
        .slots()
        .into_iter()
        .find(|(_, s)| s.role == role)
        .expect("ggxrd-ilm has a slot of every role")
        .1
        .clone();
    Box::leak(Box::new(slot))
}

fn profile() -> &'static Profile {
    Box::leak(Box::new(Profile::ggxrd()))
}

/// A line channel drawn as text rows: `#` ink, `.` paper, a digit `d` the
/// value `d / 10` (8-bit).
pub fn lines_view(rows: &[&str]) -> ChannelView<'static> {
    let values = rows
        .iter()
        .flat_map(|r| r.chars())
        .map(|c| match c {
            '#' => 0,
            '.' => 255,
            d => (f32::from(d.to_digit(10).expect("#, . or a digit") as u8) / 10.0 * 255.0).round()
                as u16,
        })
        .collect();
    let plane = Plane {
        width: rows[0].len() as u32,
        height: rows.len() as u32,
        depth: Depth::Eight,
        values,
    };
    ChannelView::new('a', slot(Role::Lines), Some(plane), 4, profile())
}

/// A one-row shadow-threshold channel holding exactly `values` under `profile`.
pub fn threshold_view(values: &[f32], profile: &Profile) -> ChannelView<'static> {
    let profile: &'static Profile = Box::leak(Box::new(profile.clone()));
    let width = values.len() as u32;
    ChannelView {
        ch: 'g',
        slot: slot(Role::ShadowThreshold),
        plane: Some(Plane::filled(width, 1, Depth::Eight, 0)),
        values: values.to_vec(),
        width,
        height: 1,
        channels: 4,
        profile,
        ink: None,
        shadow: Some(ShadowShares::measure('g', values, profile)),
    }
}
