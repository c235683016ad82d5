//! `EXT_meshopt_compression` buffer views: the compressed bytes are decoded
//! with the `meshopt` crate (meshoptimizer's vertex and index codecs) for
//! `ATTRIBUTES` and `TRIANGLES`, and here for `INDICES`, the index-sequence
//! codec (meshoptimizer `decodeIndexSequence`, see the extension spec
//! KhronosGroup/glTF `extensions/2.0/Vendor/EXT_meshopt_compression`
//! "Mode 2: indices"). Filters are applied afterwards (`meshopt_filters.rs`).
//! Declared sizes are checked before the decoder allocates.

use serde_json::Value;

use crate::json::Fields;
use crate::meshopt_filters::{apply_filter, Filter};
use crate::SceneError;

/// The most one compressed byte can expand to. meshoptimizer's vertex codec
/// spends at least 2 bits per 16 bytes of output, its index codecs at least
/// one byte per triangle or index, so 64× bounds every honest stream; the
/// margin covers headers and tails.
const MAX_EXPANSION: u64 = 128;

#[derive(Clone, Copy)]
struct Element<const N: usize>([u8; N]);

impl<const N: usize> Default for Element<N> {
    fn default() -> Self {
        Element([0; N])
    }
}

fn vertices<const N: usize>(encoded: &[u8], count: usize) -> Result<Vec<u8>, String> {
    let decoded = meshopt::decode_vertex_buffer::<Element<N>>(encoded, count)
        .map_err(|e| format!("meshopt vertex stream does not decode: {e:?}"))?;
    Ok(decoded.into_iter().flat_map(|e| e.0).collect())
}

macro_rules! by_stride {
    ($stride:expr, $encoded:expr, $count:expr; $($n:literal)*) => {
        match $stride {
            $($n => vertices::<$n>($encoded, $count),)*
            s => Err(format!("byteStride {s} is not a multiple of 4 between 4 and 256")),
        }
    };
}

fn decode_vertices(encoded: &[u8], count: usize, stride: usize) -> Result<Vec<u8>, String> {
    by_stride!(stride, encoded, count; 4 8 12 16 20 24 28 32 36 40 44 48 52 56 60 64 68 72 76 80 84 88 92 96 100 104 108 112 116 120 124 128 132 136 140 144 148 152 156 160 164 168 172 176 180 184 188 192 196 200 204 208 212 216 220 224 228 232 236 240 244 248 252 256)
}

fn decode_triangles(encoded: &[u8], count: usize, stride: usize) -> Result<Vec<u8>, String> {
    if !count.is_multiple_of(3) {
        return Err(format!(
            "TRIANGLES mode needs a count divisible by 3, found {count}"
        ));
    }
    let fail = |e| format!("meshopt index stream does not decode: {e:?}");
    match stride {
        2 => Ok(meshopt::decode_index_buffer::<u16>(encoded, count)
            .map_err(fail)?
            .into_iter()
            .flat_map(u16::to_le_bytes)
            .collect()),
        4 => Ok(meshopt::decode_index_buffer::<u32>(encoded, count)
            .map_err(fail)?
            .into_iter()
            .flat_map(u32::to_le_bytes)
            .collect()),
        s => Err(format!("index byteStride must be 2 or 4, found {s}")),
    }
}

/// meshoptimizer's index-sequence codec: a `0xD0 | version` header, one
/// varint per index (zig-zag delta against one of two baselines, the
/// baseline chosen by the low bit), and a 4-byte tail.
pub(crate) fn decode_index_sequence(
    encoded: &[u8],
    count: usize,
    stride: usize,
) -> Result<Vec<u8>, String> {
    if stride != 2 && stride != 4 {
        return Err(format!("index byteStride must be 2 or 4, found {stride}"));
    }
    if encoded.len() < 1 + count + 4 {
        return Err("index sequence is shorter than its count allows".into());
    }
    if encoded[0] & 0xF0 != 0xD0 || encoded[0] & 0x0F > 1 {
        return Err(format!(
            "index sequence header byte 0x{:02x} is not 0xD0 or 0xD1",
            encoded[0]
        ));
    }
    let end = encoded.len() - 4;
    let mut at = 1usize;
    let mut last = [0u32; 2];
    let mut out = Vec::with_capacity(count * stride);
    for _ in 0..count {
        let mut v = 0u32;
        let mut shift = 0;
        loop {
            if at >= end {
                return Err("index sequence ends inside a value".into());
            }
            let byte = encoded[at];
            at += 1;
            v |= u32::from(byte & 0x7F).checked_shl(shift).unwrap_or(0);
            shift += 7;
            if byte < 0x80 || shift >= 35 {
                break;
            }
        }
        let baseline = (v & 1) as usize;
        let v = v >> 1;
        let delta = (v >> 1) ^ (v & 1).wrapping_neg();
        let index = last[baseline].wrapping_add(delta);
        last[baseline] = index;
        if stride == 2 {
            out.extend_from_slice(&(index as u16).to_le_bytes());
        } else {
            out.extend_from_slice(&index.to_le_bytes());
        }
    }
    if at != end {
        return Err("index sequence has bytes left over after its count".into());
    }
    Ok(out)
}

/// Decodes the compressed buffer view at `at` described by `ext` (its
/// `extensions.EXT_meshopt_compression` object) from `buffers`.
pub(crate) fn decode_view(
    f: Fields<'_>,
    at: &str,
    ext: &Value,
    buffers: &[Vec<u8>],
) -> Result<Vec<u8>, SceneError> {
    let at = format!("{at}/extensions/EXT_meshopt_compression");
    let buffer = f.index(ext, "buffer", &at, buffers.len(), "buffer")?;
    let offset = f.opt_u64(ext, "byteOffset", &at)?.unwrap_or(0);
    let length = f.u64(ext, "byteLength", &at)?;
    let stride = f.u64(ext, "byteStride", &at)?;
    let count = f.u64(ext, "count", &at)?;
    let mode = f.opt_str(ext, "mode", &at)?.unwrap_or("");
    let filter = match f.opt_str(ext, "filter", &at)?.unwrap_or("NONE") {
        "NONE" => Filter::None,
        "OCTAHEDRAL" => Filter::Octahedral,
        "QUATERNION" => Filter::Quaternion,
        "EXPONENTIAL" => Filter::Exponential,
        other => return Err(f.invalid(format!("{at}/filter"), format!("unknown filter `{other}`"))),
    };
    let data = &buffers[buffer];
    let end = offset
        .checked_add(length)
        .filter(|&e| e <= data.len() as u64)
        .ok_or_else(|| {
            f.invalid(
                format!("{at}/byteLength"),
                format!(
                    "bytes {offset}..{} lie outside buffer {buffer}, which has {} bytes",
                    offset.saturating_add(length),
                    data.len()
                ),
            )
        })?;
    let encoded = &data[offset as usize..end as usize];
    let decoded_len = count.saturating_mul(stride);
    if stride == 0 || decoded_len > (length.saturating_mul(MAX_EXPANSION)).saturating_add(4096) {
        return Err(f.invalid(
            format!("{at}/count"),
            format!(
                "{count} elements of {stride} bytes cannot come from {length} compressed bytes"
            ),
        ));
    }
    // The codecs decode into elements that are then laid out as bytes:
    // twice the output for a moment.
    f.charge(&at, decoded_len, 2)?;
    let (count, stride) = (count as usize, stride as usize);
    let decoded = match mode {
        "ATTRIBUTES" => decode_vertices(encoded, count, stride),
        "TRIANGLES" => decode_triangles(encoded, count, stride),
        "INDICES" => decode_index_sequence(encoded, count, stride),
        other => Err(format!("unknown mode `{other}`")),
    }
    .map_err(|reason| f.invalid(at.clone(), reason));
    f.meter.release(decoded_len);
    let mut decoded = decoded?;
    apply_filter(filter, &mut decoded, stride)
        .map_err(|reason| f.invalid(format!("{at}/filter"), reason))?;
    Ok(decoded)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertex_streams_round_trip_through_the_codec() {
        let values: Vec<[u8; 12]> = (0..100u8).map(|i| [i; 12]).collect();
        let encoded = meshopt::encode_vertex_buffer(&values).unwrap();
        let decoded = decode_vertices(&encoded, 100, 12).unwrap();
        assert_eq!(decoded, values.concat());
        assert!(decode_vertices(&encoded, 100, 6).is_err());
    }

    #[test]
    fn index_streams_round_trip_through_the_codec() {
        let indices: Vec<u32> = vec![0, 1, 2, 2, 1, 3, 3, 1, 4];
        let encoded = meshopt::encode_index_buffer(&indices, 5).unwrap();
        let decoded = decode_triangles(&encoded, 9, 2).unwrap();
        let back: Vec<u16> = decoded
            .chunks(2)
            .map(|c| u16::from_le_bytes([c[0], c[1]]))
            .collect();
        assert_eq!(back, vec![0, 1, 2, 2, 1, 3, 3, 1, 4]);
        assert!(decode_triangles(&encoded, 8, 2).is_err());
    }

    #[test]
    fn index_sequences_decode_deltas_against_two_baselines() {
        // Values 5, 6 on baseline 0: deltas +5 (zig-zag 10), +1 (zig-zag 2);
        // each token is (zigzag << 1) | baseline.
        let encoded = [0xD1, 20, 4, 0, 0, 0, 0];
        let decoded = decode_index_sequence(&encoded, 2, 4).unwrap();
        assert_eq!(decoded, [5, 0, 0, 0, 6, 0, 0, 0]);
        assert!(decode_index_sequence(&encoded[..5], 2, 4).is_err());
        assert!(decode_index_sequence(&[0xE0, 20, 4, 0, 0, 0, 0], 2, 4).is_err());
    }
}
