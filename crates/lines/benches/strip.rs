//! Criterion micro-benchmarks of the line tools over several sizes: the
//! adaptive strip builder at falling tolerances (more segments), the
//! texture generator at growing texture sizes, and the layout check on
//! strips of growing segment counts.

// criterion_group! generates undocumented items.
#![allow(missing_docs)]

use cel_lines::curve::{Curve, CurveKind, WidthProfile};
use cel_lines::strip::{build_strip, RowTarget, Tolerance};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn s_curve() -> Curve {
    Curve {
        kind: CurveKind::Bezier,
        points: vec![
            [0.0, 0.0, 0.0],
            [0.4, 0.6, 0.0],
            [0.6, -0.6, 0.0],
            [1.0, 0.0, 0.0],
            [1.4, 0.6, 0.0],
            [1.6, -0.6, 0.0],
            [2.0, 0.0, 0.0],
        ],
        up: [0.0, 0.0, 1.0],
        width: WidthProfile {
            keys: vec![(0.0, 0.0), (0.5, 0.02), (1.0, 0.0)],
        },
    }
}

fn strips(c: &mut Criterion) {
    let row = RowTarget {
        texture: [1024, 1024],
        row: 100,
        thickness: 2,
        columns: [0.0, 1024.0],
        margin: 1,
    };
    let mut group = c.benchmark_group("build_strip");
    for tol in [1e-2, 1e-3, 1e-4] {
        group.bench_with_input(BenchmarkId::from_parameter(tol), &tol, |b, &tol| {
            b.iter(|| {
                build_strip(
                    &s_curve(),
                    &row,
                    Tolerance {
                        chord: tol,
                        width: tol,
                    },
                    "c",
                )
                .unwrap()
            })
        });
    }
    group.finish();
}

fn textures(c: &mut Criterion) {
    let mut group = c.benchmark_group("generate");
    for size in [256u32, 1024, 2048] {
        let json = format!(
            r#"{{ "size": [{size}, {size}], "segments": [ {{ "from": [0, 8], "to": [{size}, 8], "width": 2 }} ],
                 "rects": [ {{ "min": [16, 16], "max": [{m}, {m}], "width": 3 }} ] }}"#,
            m = size / 2
        );
        let spec = cel_lines::TextureSpec::from_json(&json, "b").unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(size), &spec, |b, spec| {
            b.iter(|| cel_lines::generate(spec).unwrap())
        });
    }
    group.finish();
}

fn checks(c: &mut Criterion) {
    let mut group = c.benchmark_group("check_primitive");
    let profile = cel_profile::Profile::ggxrd();
    let spec = cel_lines::TextureSpec::from_json(
        r#"{ "size": [1024, 1024], "segments": [ { "from": [0, 100], "to": [1024, 100], "width": 2 } ] }"#,
        "b",
    )
    .unwrap();
    let runs = cel_lines::generate(&spec).unwrap().runs();
    let row = RowTarget {
        texture: [1024, 1024],
        row: 100,
        thickness: 2,
        columns: [0.0, 1024.0],
        margin: 1,
    };
    for tol in [1e-2, 1e-3, 1e-4] {
        let mesh = build_strip(
            &s_curve(),
            &row,
            Tolerance {
                chord: tol,
                width: tol,
            },
            "c",
        )
        .unwrap();
        let p = mesh.to_primitive();
        group.bench_with_input(BenchmarkId::from_parameter(mesh.segments), &p, |b, p| {
            b.iter(|| cel_lines::check::check_primitive(p, 0, &runs, &profile))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = strips, textures, checks
}
criterion_main!(benches);
