//! `celkit report`: the page of the seeded-mistake sample shows every
//! mistake of samples/README.md with a picture that is a real PNG; the page
//! is self-contained (nothing to fetch), the same bytes for any `--jobs`; a
//! batch opens with its models worst first; a texture finding is pictured on
//! its texture (texcheck's overlay, or the lines check's); a model that cannot be read is an error on the page and
//! exit code 2; outputs over inputs or folders are refused.

use std::path::Path;

use base64::Engine;

use crate::support::files::{copy_samples, triangle};
use crate::support::samples_readme::{mesh_name, mesh_of, seeded_mistakes};
use crate::support::{celkit, code, s, sample, stderr};

/// Small, single-sampled pictures: the page's structure, not its looks, is tested here.
const FAST: [&str; 4] = ["--size", "320", "--ssaa", "1"];

/// Runs `celkit report ARGS -o OUT` with the fast sizes, returning the exit
/// code and the page.
fn report(args: &[&str], out: &Path) -> (i32, String) {
    let mut all: Vec<&str> = vec!["report"];
    all.extend_from_slice(args);
    all.extend_from_slice(&FAST);
    all.extend_from_slice(&["-o", s(out)]);
    let run = celkit(&all);
    let page =
        std::fs::read_to_string(out).unwrap_or_else(|e| panic!("no page ({e}): {}", stderr(&run)));
    (code(&run), page)
}

/// The value of attribute `name` in the start tag `tag`.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    Some(&tag[at..at + tag[at..].find('"')?])
}

/// Every `<article …>…</article>`: its start tag and its whole text.
fn articles(page: &str) -> Vec<(&str, &str)> {
    page.match_indices("<article ")
        .map(|(at, _)| {
            let rest = &page[at..];
            let tag = &rest[..rest.find('>').expect("tag end") + 1];
            let body = &rest[..rest.find("</article>").expect("article end")];
            (tag, body)
        })
        .collect()
}

/// Every inlined image of `html`, decoded.
fn images(html: &str) -> Vec<image::DynamicImage> {
    html.match_indices("src=\"data:image/png;base64,")
        .map(|(at, m)| {
            let rest = &html[at + m.len()..];
            let bytes = base64::engine::general_purpose::STANDARD
                .decode(&rest[..rest.find('"').expect("end of the URI")])
                .expect("base64");
            image::load_from_memory(&bytes).expect("a PNG")
        })
        .collect()
}

/// True when the picture has more than a couple of colours (not blank).
fn has_content(picture: &image::DynamicImage) -> bool {
    let rgba = picture.to_rgba8();
    let first = rgba.get_pixel(0, 0);
    rgba.pixels().filter(|p| *p != first).count() > rgba.len() / 4 / 50
}

/// The page asks for nothing outside itself.
fn assert_self_contained(page: &str) {
    for needle in [
        "http://",
        "https://",
        "<link",
        "src=\"/",
        "src=\"file",
        "url(",
    ] {
        assert!(!page.contains(needle), "the page refers out: {needle}");
    }
    assert_eq!(
        page.matches("<img ").count(),
        page.matches("<img class=\"").count()
    );
    assert_eq!(
        page.matches("src=\"").count(),
        page.matches("src=\"data:image/png;base64,").count()
    );
}

#[test]
fn the_mistakes_page_shows_each_seeded_mistake_with_its_picture_and_is_the_same_for_any_jobs() {
    let dir = tempfile::tempdir().unwrap();
    let (one, two) = (dir.path().join("one.html"), dir.path().join("two.html"));
    let model = sample("character_mistakes.gltf");
    let (exit, page) = report(&[&model, "--jobs", "1"], &one);
    assert_eq!(exit, 1, "the sample has errors");
    assert!(page.starts_with("<!DOCTYPE html>") && page.ends_with("</html>\n"));
    assert_self_contained(&page);
    let cards = articles(&page);
    for (rule, pointer) in seeded_mistakes() {
        let (tag, body) = cards
            .iter()
            .find(|(tag, _)| {
                attribute(tag, "data-rule") == Some(&rule)
                    && attribute(tag, "data-pointer") == Some(&pointer)
            })
            .unwrap_or_else(|| panic!("no card for {rule} at {pointer}"));
        let pictures = images(body);
        assert_eq!(pictures.len(), 1, "{rule}: {tag}");
        assert_eq!((pictures[0].width(), pictures[0].height()), (280, 280));
        assert!(has_content(&pictures[0]), "{rule}: a blank picture");
        assert!(body.contains("<figcaption>"), "{rule}: a labelled picture");
        assert!(
            body.contains("<details class=\"rule\">"),
            "{rule}: explained"
        );
        // Under the heading of its mesh, by the name the samples README gives it.
        if let Some(mesh) = mesh_of(&pointer) {
            let heading = format!("<h3>Mesh {mesh} · {}</h3>", mesh_name(mesh));
            let card_at = page.find(tag).unwrap();
            let heading_at = page[..card_at].rfind("<h3>Mesh ").expect("a mesh heading");
            assert!(
                page[heading_at..].starts_with(&heading),
                "{rule} is not under {heading}"
            );
        }
    }
    // Every picture on the page is a PNG with something on it.
    let all = images(&page);
    assert!(
        all.len() > seeded_mistakes().len() + 12,
        "{} pictures",
        all.len()
    );
    assert!(all.iter().all(has_content));
    // The COLOR_0 charts, the legends, the turntable.
    assert!(page.matches("<svg class=\"chart\"").count() >= 4 * 9);
    assert!(page.contains("<ul class=\"legend\">"));
    assert!(page.contains("class=\"turntable\""));
    let (exit, again) = report(&[&model, "--jobs", "3"], &two);
    assert_eq!(exit, 1);
    assert!(
        page == again,
        "the page differs between --jobs 1 and --jobs 3"
    );
}

#[test]
fn a_batch_page_opens_with_an_index_worst_first() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("batch.html");
    let (clean, mistakes) = (sample("character.gltf"), sample("character_mistakes.gltf"));
    let (exit, page) = report(
        &[
            &clean,
            &mistakes,
            "--jobs",
            "2",
            "--only",
            "COLOR_RANGE,LINE_WIDTH",
        ],
        &out,
    );
    assert_eq!(exit, 1);
    let index = &page[page.find("<table class=\"index\">").expect("an index")..];
    let index = &index[..index.find("</table>").unwrap()];
    // The mistakes sample (input 1) has an error: it comes first.
    let first = index
        .find("href=\"#m1\"")
        .expect("a row for the mistakes sample");
    let second = index
        .find("href=\"#m0\"")
        .expect("a row for the clean sample");
    assert!(first < second, "{index}");
    assert_eq!(images(index).len(), 2, "a thumbnail each");
    assert!(page.contains("<section class=\"model\" id=\"m0\">"));
    assert!(page.contains("<section class=\"model\" id=\"m1\">"));
    // --only kept only those codes, across the checkers.
    for (tag, _) in articles(&page) {
        let rule = attribute(tag, "data-rule").unwrap();
        assert!(rule == "COLOR_RANGE" || rule == "LINE_WIDTH", "{rule}");
    }
}

#[test]
fn a_texture_finding_is_pictured_on_its_texture() {
    let dir = tempfile::tempdir().unwrap();
    let samples = copy_samples(dir.path());
    // Two ink texels touching only at a corner in the ilm's line channel (A).
    let ilm = samples.join("textures/ilm.png");
    let mut pixels = image::open(&ilm).unwrap().to_rgba8();
    for (x, y) in [(10, 10), (11, 11)] {
        pixels.get_pixel_mut(x, y).0[3] = 0;
    }
    pixels.save(&ilm).unwrap();
    let out = dir.path().join("texture.html");
    let model = samples.join("character.gltf");
    let (exit, page) = report(&[s(&model), "--only", "LINE_DIAGONAL"], &out);
    assert_eq!(exit, 1, "lines check gives LINE_DIAGONAL as an error");
    let cards = articles(&page);
    let texcheck = cards
        .iter()
        .find(|(_, body)| body.contains("<span class=\"checker\">texcheck"))
        .expect("texcheck's finding");
    assert!(texcheck.1.contains("textures/ilm.png"), "{}", texcheck.1);
    let picture = images(texcheck.1);
    assert_eq!(picture.len(), 1);
    // The overlay paints the diagonal contact red.
    let red = picture[0]
        .to_rgba8()
        .pixels()
        .filter(|p| p.0[0] > 200 && p.0[1] < 40 && p.0[2] < 40)
        .count();
    assert!(red > 20, "{red} red pixels");
    assert!(page.contains("texture overlay: the texels a finding lists"));
    // The lines check finds the same contact on the texture (its pointer is
    // the texture, not a mesh): pictured on its own overlay.
    let lines = cards
        .iter()
        .find(|(_, body)| body.contains("<span class=\"checker\">lines check"))
        .expect("the lines check's finding");
    assert!(attribute(lines.0, "data-pointer")
        .unwrap()
        .starts_with("/textures/"));
    assert_eq!(images(lines.1).len(), 1, "{}", lines.1);
    assert!(page.contains("line texture overlay (lines check)"));
    // The texture is checked once, though three materials name it.
    assert_eq!(page.matches("texcheck (preset ggxrd-ilm) of").count(), 1);
}

#[test]
fn an_unreadable_model_is_an_error_on_the_page_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let good = triangle(dir.path(), "good.gltf");
    let bad = dir.path().join("bad.gltf");
    std::fs::write(&bad, "{ not json").unwrap();
    let out = dir.path().join("page.html");
    let (exit, page) = report(&[s(&good), s(&bad)], &out);
    assert_eq!(exit, 2);
    assert!(page.contains("Could not be checked:"), "{page}");
    // Unreadable models come first in the index.
    let index = &page[page.find("<table class=\"index\">").unwrap()..];
    assert!(index.find("unreadable").unwrap() < index.find("good.gltf").unwrap());
}

#[test]
fn the_page_is_never_written_over_an_input_or_into_a_folder_name() {
    let dir = tempfile::tempdir().unwrap();
    let model = triangle(dir.path(), "m.gltf");
    let over = celkit(&["report", s(&model), "-o", s(&model)]);
    assert_eq!(code(&over), 2, "{}", stderr(&over));
    let bin = dir.path().join("m.bin");
    let over_bin = celkit(&["report", s(&model), "-o", s(&bin)]);
    assert_eq!(code(&over_bin), 2, "{}", stderr(&over_bin));
    let folder = celkit(&["report", s(&model), "-o", s(dir.path())]);
    assert_eq!(code(&folder), 2, "{}", stderr(&folder));
    assert!(std::fs::read(&model).unwrap().starts_with(b"{"));
}
