//! Criterion micro-benchmarks of packing four greyscale maps into one RGBA
//! texture, over several sizes: the channel interleave alone, and the PNG
//! encode at each compression level.

#![allow(missing_docs)] // criterion_group! generates an undocumented function.

use std::path::Path;

use cel_texpack::{
    encode_png, pack_rasters, Compression, PackOptions, Preset, Raster, SlotValue, Source,
};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

/// A smooth gradient with a little hashed noise, like painted masks.
fn map(size: u32, seed: u32) -> Raster {
    let img = image::GrayImage::from_fn(size, size, |x, y| {
        let noise = (x.wrapping_mul(374761393) ^ y.wrapping_mul(668265263) ^ seed)
            .wrapping_mul(2246822519)
            >> 29;
        image::Luma([((x + y + seed * 40) / 8 % 256) as u8 ^ noise as u8])
    });
    Raster::new(img.into())
}

fn bench(c: &mut Criterion) {
    let preset = Preset::builtin("ggxrd-ilm").expect("built in");
    let mut group = c.benchmark_group("pack");
    for size in [256u32, 512, 1024] {
        let maps: Vec<Raster> = (0..4).map(|s| map(size, s)).collect();
        let inputs: [Option<SlotValue>; 4] = std::array::from_fn(|i| {
            Some(SlotValue::Image {
                raster: &maps[i],
                path: Path::new("map.png"),
                source: Source::R,
            })
        });
        group.throughput(Throughput::Elements(u64::from(size * size)));
        group.bench_with_input(BenchmarkId::new("interleave", size), &size, |b, _| {
            b.iter(|| pack_rasters(&preset, &inputs, &PackOptions::default()).expect("packs"))
        });
        let packed = pack_rasters(&preset, &inputs, &PackOptions::default()).expect("packs");
        // zlib levels are one to two orders of magnitude slower: smallest size only.
        let levels: &[Compression] = if size == 256 {
            &Compression::ALL
        } else {
            &[Compression::Fastest, Compression::Fast]
        };
        for &level in levels {
            group.bench_with_input(
                BenchmarkId::new(format!("encode-{}", level.name()), size),
                &size,
                |b, _| b.iter(|| encode_png(&packed, level).expect("encodes")),
            );
        }
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
