//! The pictures of a checked model's page, all from the preview: each
//! finding's picture (`cel_preview::finding_pictures`, or a crop of its
//! texture's overlay), the four findings views and every other debug view
//! with its legend, a turntable of the shaded model and the thumbnail for
//! a batch's index; encoded as PNG in parallel.

use anyhow::{bail, Result};
use cel_config::ReportSettings;
use cel_preview::finding_pictures::{finding_pictures, picture_around, PictureOptions, SIDES};
use cel_preview::legends::{findings_legend, legend};
use cel_preview::{
    render, render_views_observed, DebugView, Image, Model, PreviewError, RenderOptions,
};
use cel_profile::Profile;
use cel_report::html::{ModelPage, Picture, View};
use cel_report::{Finding, Report};
use glam::Vec2;
use rayon::prelude::*;

use super::checks::{CheckedModel, Pictured};

/// The sizes and supersampling of a page's pictures.
#[derive(Debug, Clone, Copy)]
pub struct PictureSizes {
    /// Side of the four views the finding pictures are cropped from.
    pub sides: u32,
    /// Side of a finding's picture.
    pub finding: u32,
    /// Side of a debug view in the gallery.
    pub view: u32,
    /// Side of one turntable frame.
    pub turntable: u32,
    /// Samples per pixel.
    pub ssaa: u32,
}

impl PictureSizes {
    /// The sizes for side views of `sides` pixels.
    pub fn new(sides: u32, ssaa: u32) -> Result<PictureSizes> {
        PictureSizes::checked(sides, ssaa, "--size", "--ssaa")
    }

    /// The sizes of effective report settings (flags over celkit.toml's
    /// `[report]`); an error names the flag or the config line.
    pub fn of(report: &ReportSettings) -> Result<PictureSizes> {
        let (size, ssaa) = (&report.size, &report.ssaa);
        PictureSizes::checked(
            size.value,
            ssaa.value,
            &size.blame("--size", "report.size"),
            &ssaa.blame("--ssaa", "report.ssaa"),
        )
    }

    fn checked(sides: u32, ssaa: u32, size_by: &str, ssaa_by: &str) -> Result<PictureSizes> {
        if !(128..=4096).contains(&sides) {
            bail!("{size_by} {sides}: use 128 to 4096 pixels");
        }
        if ![1, 4, 16].contains(&ssaa) {
            bail!("{ssaa_by} {ssaa}: use 1, 4 or 16");
        }
        Ok(PictureSizes {
            sides,
            finding: 280,
            view: 300,
            turntable: 200,
            ssaa,
        })
    }

    fn options(&self, side: u32) -> RenderOptions {
        RenderOptions {
            width: side,
            height: side,
            ssaa: self.ssaa,
            ..RenderOptions::default()
        }
    }
}

/// An image as a page picture.
fn picture(image: &Image, alt: String, caption: String) -> Result<Picture> {
    Ok(Picture {
        png: image.to_png()?,
        width: image.width,
        height: image.height,
        alt,
        caption,
    })
}

/// The places a texture finding lists, as pixels of its overlay.
fn texel_points(finding: &Finding, scale: f32) -> Vec<Vec2> {
    finding
        .location
        .iter()
        .flat_map(|l| &l.first)
        .filter_map(|s| s.texel)
        .map(|[x, y]| Vec2::new((x as f32 + 0.5) * scale, (y as f32 + 0.5) * scale))
        .collect()
}

/// Adds every picture to the checked model's page and returns the page,
/// with whether a checker could not run.
pub fn picture_model(
    checked: CheckedModel,
    profile: &Profile,
    sizes: &PictureSizes,
) -> Result<(ModelPage<'static>, bool)> {
    let CheckedModel {
        scene,
        mut page,
        pictured,
        incomplete,
    } = checked;
    for check in &mut page.checks {
        check.pictures = vec![None; check.report.findings.len()];
    }
    match Model::from_scene(&scene, profile) {
        Ok(model) => {
            if let Err(error) = picture_on_model(model, &mut page, &pictured, profile, sizes) {
                // The checkers have said what is wrong; the page keeps their findings.
                page.notes
                    .push(format!("no pictures of the model: {error:#}"));
            }
        }
        Err(error) => page.notes.push(format!(
            "no pictures of the model: the preview cannot draw it: {error}"
        )),
    }
    picture_on_textures(&mut page, &pictured, sizes)?;
    Ok((page, incomplete))
}

/// The pictures of the findings the model places, the debug views, the
/// turntable and the thumbnail.
fn picture_on_model(
    mut model: Model,
    page: &mut ModelPage<'static>,
    pictured: &[Pictured],
    profile: &Profile,
    sizes: &PictureSizes,
) -> Result<()> {
    let on_model: Vec<usize> = (0..page.checks.len())
        .filter(|&c| pictured[c].on_model)
        .collect();
    let reports: Vec<Report> = on_model
        .iter()
        .map(|&c| page.checks[c].report.clone().into_owned())
        .collect();
    model.mark_findings(&reports);
    let findings: Vec<&Finding> = reports.iter().flat_map(|r| &r.findings).collect();
    let options = PictureOptions {
        render: sizes.options(sizes.sides),
        size: sizes.finding,
    };
    let pictures = match finding_pictures(&model, profile, &findings, &options) {
        Ok(pictures) => pictures,
        Err(PreviewError::Empty { reason, .. }) => bail!("nothing to render ({reason})"),
        Err(error) => return Err(error.into()),
    };
    // Finding pictures, check by check, encoded in parallel.
    let encoded: Vec<Option<Picture>> = pictures
        .findings
        .par_iter()
        .zip(findings.par_iter())
        .map(|(p, f)| {
            p.as_ref()
                .map(|p| {
                    picture(
                        &p.image,
                        format!("{} seen from the {}", f.code, p.view),
                        p.caption(),
                    )
                })
                .transpose()
        })
        .collect::<Result<_>>()?;
    let mut next = encoded.into_iter();
    for &c in &on_model {
        let n = page.checks[c].report.findings.len();
        page.checks[c].pictures = next.by_ref().take(n).collect();
    }
    page.picture_legends.push(findings_legend(true));
    page.views = views(&model, profile, sizes, &pictures.sides)?;
    let (turntable, thumbnail) = turntable(&model, profile, sizes)?;
    page.turntable = Some(turntable);
    page.thumbnail = Some(thumbnail);
    Ok(())
}

/// The pictures on a texture's overlay: every finding of a texture check,
/// and each finding of another check that lists texels and has no picture
/// on the model; with the overlay's legend where it pictured any.
fn picture_on_textures(
    page: &mut ModelPage<'static>,
    pictured: &[Pictured],
    sizes: &PictureSizes,
) -> Result<()> {
    for (c, how) in pictured.iter().enumerate() {
        let Some(overlay) = &how.overlay else {
            continue;
        };
        let check = &mut page.checks[c];
        let uri = check.report.uri.clone();
        let made: Vec<Option<Picture>> = check
            .report
            .findings
            .par_iter()
            .zip(check.pictures.par_iter())
            .map(|(f, done)| {
                let points = texel_points(f, overlay.scale);
                if done.is_some() || (how.on_model && points.is_empty()) {
                    return Ok(done.clone());
                }
                let image = picture_around(&overlay.image, &points, sizes.finding);
                let caption = if points.is_empty() {
                    format!("{uri} (the whole texture)")
                } else {
                    format!("the texture: {} listed texels, ringed", points.len())
                };
                picture(&image, format!("{} on the texture", f.code), caption).map(Some)
            })
            .collect::<Result<_>>()?;
        let any = made
            .iter()
            .zip(&check.pictures)
            .any(|(new, old)| new.is_some() && old.is_none());
        check.pictures = made;
        if any {
            let legend = if how.on_model {
                cel_lines::overlay::overlay_legend()
            } else {
                cel_texpack::check::overlay_legend()
            };
            if !page.picture_legends.contains(&legend) {
                page.picture_legends.push(legend);
            }
        }
    }
    Ok(())
}

/// The four findings views (scaled down) and every other debug view from
/// the front, each with its legend.
fn views(
    model: &Model,
    profile: &Profile,
    sizes: &PictureSizes,
    sides: &[Image],
) -> Result<Vec<View>> {
    let side_pictures: Vec<Picture> = sides
        .par_iter()
        .zip(SIDES.par_iter())
        .map(|(image, side)| {
            picture(
                &image.resized(sizes.view, sizes.view),
                format!("the findings view from the {}", side.name),
                format!("findings · {}", side.name),
            )
        })
        .collect::<Result<_>>()?;
    let mut views = vec![View {
        pictures: side_pictures,
        legend: findings_legend(false),
    }];
    // The other views of the front share one frame's rasterization.
    let others: Vec<DebugView> = DebugView::ALL
        .into_iter()
        .filter(|v| *v != DebugView::Findings)
        .collect();
    let mut images = Vec::with_capacity(others.len());
    render_views_observed(
        model,
        profile,
        &sizes.options(sizes.view),
        &others.iter().copied().map(Some).collect::<Vec<_>>(),
        &|_| {},
        |_, image| -> Result<(), PreviewError> {
            images.push(image);
            Ok(())
        },
    )?;
    let others: Vec<View> = others
        .par_iter()
        .zip(images.par_iter())
        .map(|(&view, image)| {
            Ok(View {
                pictures: vec![picture(
                    image,
                    format!("the {} debug view", view.name()),
                    format!("{} · front", view.name()),
                )?],
                legend: legend(view, profile),
            })
        })
        .collect::<Result<_>>()?;
    views.extend(others);
    Ok(views)
}

/// Eight shaded views a turn apart on one sheet, and the first as the thumbnail.
fn turntable(model: &Model, profile: &Profile, sizes: &PictureSizes) -> Result<(Picture, Picture)> {
    const FRAMES: u32 = 8;
    let frames: Vec<Image> = (0..FRAMES)
        .into_par_iter()
        .map(|k| {
            let mut options = sizes.options(sizes.turntable);
            options.camera.yaw_deg = 360.0 * k as f32 / FRAMES as f32;
            render(model, profile, &options)
        })
        .collect::<Result<_, _>>()?;
    let sheet = Image::sheet(&frames, FRAMES / 2, [0, 0, 0, 0]);
    Ok((
        picture(
            &sheet,
            "the shaded model from eight sides".into(),
            "turntable · the shaded model, 45° apart from the front".into(),
        )?,
        picture(
            &frames[0],
            "the shaded model from the front".into(),
            String::new(),
        )?,
    ))
}
