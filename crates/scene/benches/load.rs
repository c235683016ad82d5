//! `Scene::load` of a generated grid asset (GLB) at several sizes, decoding
//! every attribute; throughput is in bytes of buffer data.

// `criterion_group!` generates an undocumented function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

use cel_scene::{synthetic_grid, write_new_asset, Scene};

fn load(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut group = c.benchmark_group("scene_load");
    group.sample_size(10);
    for vertices in [10_000usize, 100_000, 1_000_000] {
        let path = dir.path().join(format!("grid_{vertices}.glb"));
        write_new_asset(&synthetic_grid(vertices), &path).expect("asset written");
        let buffer = Scene::load(&path).expect("asset loads").buffer_len(0);
        group.throughput(Throughput::Bytes(buffer));
        group.bench_with_input(BenchmarkId::from_parameter(vertices), &path, |b, path| {
            b.iter(|| Scene::load(path).expect("asset loads"))
        });
    }
    group.finish();
}

criterion_group!(benches, load);
criterion_main!(benches);
