//! `cel-bench`: the end-to-end benchmark suite. Each area times celkit's
//! method against its rival in the same run, writes a CSV under
//! `target/bench/`, and draws its charts from that CSV.
//!
//! `cargo run --release -p cel-bench -- <area>`; `--help` lists the areas.

mod accuracy;
mod cache;
mod chart;
mod csv;
mod lines;
mod lint;
mod load;
mod pack;
mod progress;
mod render;
mod render_agreement;
mod render_models;
mod stats;

use clap::{Parser, Subcommand};

/// celkit's end-to-end benchmark suite.
#[derive(Parser)]
struct Cli {
    #[command(subcommand)]
    area: Area,
}

#[derive(Subcommand)]
enum Area {
    /// Error against cost for outlines, supersampling and Motomura line methods (CSV, SVG and PNG charts).
    Accuracy(accuracy::AccuracyArgs),
    /// `celkit --cache` on the shared assets (lint + render): first run, second run, one texture changed, against no cache.
    Cache(cache::CacheArgs),
    /// Draw a chart from an existing CSV (see `chart --help`).
    Chart(chart::ChartArgs),
    /// Motomura strips against painted line textures: staircase, width, flicker, minification remedies.
    Lines(lines::LinesArgs),
    /// `celkit lint` against the Khronos glTF-Validator on generated assets of 250k to 16M vertices.
    Lint(lint::LintArgs),
    /// glTF load + decode throughput and peak memory against the gltf crate.
    Load(load::LoadArgs),
    /// Channel packing against ImageMagick: four greyscale PNGs into one RGBA PNG.
    Pack(pack::PackArgs),
    /// Time a preview frame against the llvmpipe peer (sphere and textured characters), and the memory of whole renders.
    Render(render::RenderArgs),
}

fn main() -> anyhow::Result<()> {
    match Cli::parse().area {
        Area::Accuracy(args) => accuracy::run(args),
        Area::Cache(args) => cache::run(args),
        Area::Chart(args) => chart::run(args),
        Area::Lines(args) => lines::run(args),
        Area::Lint(args) => lint::run(args),
        Area::Load(args) => load::run(args),
        Area::Pack(args) => pack::run(args),
        Area::Render(args) => render::run(args),
    }
}
