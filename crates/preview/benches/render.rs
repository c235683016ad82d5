#![allow(missing_docs)] // criterion_group! generates an undocumented function
//! Criterion benchmark of one frame: the benchmark sphere at several sizes
//! (triangle counts) and resolutions, 4× supersampling, hull and post outlines.

use cel_preview::geometry::Geometry;
use cel_preview::shapes::bumpy_sphere;
use cel_preview::{render, Model, OutlineMode, RenderOptions};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn frame(c: &mut Criterion) {
    let profile = cel_profile::Profile::ggxrd();
    let mut group = c.benchmark_group("frame");
    group.sample_size(10);
    for (segments, rings) in [(50, 41), (250, 201)] {
        let sphere = bumpy_sphere(segments, rings, 0.04);
        let triangles = sphere.triangles().len();
        let model = Model::from_geometry(Geometry::from_primitives(&[sphere], &profile));
        for size in [256u32, 1024] {
            for outline in [OutlineMode::Hull, OutlineMode::Post] {
                let options = RenderOptions {
                    width: size,
                    height: size,
                    ssaa: 4,
                    outline,
                    ..RenderOptions::default()
                };
                let id = BenchmarkId::new(format!("{outline:?}/{triangles}tris"), size);
                group.bench_with_input(id, &options, |b, o| {
                    b.iter(|| render(&model, &profile, o).unwrap())
                });
            }
        }
    }
    group.finish();
}

criterion_group!(benches, frame);
criterion_main!(benches);
