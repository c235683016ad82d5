//! Criterion benchmarks of the lint: every rule on one primitive (a split
//! quad grid with seams and hard edges, like an exported character mesh),
//! and the coincident-corner index alone, over several vertex counts.

use cel_scene::{AccessorFormat, ColorSet, ComponentType, Dimensions, Primitive};
use criterion::{criterion_main, BenchmarkId, Criterion, Throughput};

/// A grid of `quads`×`quads` quads, each with its own four vertices (every
/// inner corner split four ways, as along UV seams), painted and with normals.
fn split_grid(quads: usize) -> Primitive {
    let mut positions = Vec::with_capacity(quads * quads * 4);
    let mut normals = Vec::with_capacity(quads * quads * 4);
    let mut colors = Vec::with_capacity(quads * quads * 4);
    let mut indices = Vec::with_capacity(quads * quads * 6);
    for y in 0..quads {
        for x in 0..quads {
            let base = positions.len() as u32;
            for (dx, dy) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                let (px, py) = (
                    (x + dx) as f32 / quads as f32,
                    (y + dy) as f32 / quads as f32,
                );
                positions.push([px, py, (px * 6.0).sin() * 0.1]);
                normals.push([0.0, 0.0, 1.0]);
                colors.push([1.0, 0.5, 0.0, 0.4 + 0.2 * px]);
            }
            indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    let mut prim = Primitive::from_positions(positions);
    prim.normals = Some(normals);
    prim.indices = Some(indices);
    prim.colors.push(ColorSet {
        set: 0,
        values: colors,
        format: AccessorFormat {
            component: ComponentType::F32,
            normalized: false,
            dimensions: Dimensions::Vec4,
        },
        pointer: prim.attribute_pointer("COLOR_0"),
        accessor: 0,
    });
    prim
}

fn bench(c: &mut Criterion) {
    let profile = cel_profile::Profile::ggxrd();
    let mut group = c.benchmark_group("lint_primitive");
    group.sample_size(10);
    for quads in [32usize, 128, 256] {
        let prim = split_grid(quads);
        group.throughput(Throughput::Elements(prim.positions.len() as u64));
        group.bench_with_input(
            BenchmarkId::from_parameter(prim.positions.len()),
            &prim,
            |b, prim| b.iter(|| cel_lint::lint_primitive(prim, &profile)),
        );
    }
    group.finish();
    let mut group = c.benchmark_group("coincident_corners");
    group.sample_size(10);
    for quads in [32usize, 128, 256] {
        let prim = split_grid(quads);
        group.throughput(Throughput::Elements(prim.positions.len() as u64));
        group.bench_with_input(
            BenchmarkId::from_parameter(prim.positions.len()),
            &prim,
            |b, prim| b.iter(|| cel_lint::corners::Corners::build(&prim.positions, 1e-5)),
        );
    }
    group.finish();
}

// criterion's macro generates an undocumented function.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::bench);
}

criterion_main!(group::benches);
