//! Accessor decoding (glTF 2.0 spec §3.6 "Accessors"): element size, byte
//! stride and matrix column padding, normalized integers (§3.11, the
//! `max(c / (2^(n-1) − 1), −1)` and `c / (2^n − 1)` formulas), sparse
//! substitution, and zero fill for accessors without a buffer view.
//! Every declared count, offset and stride is checked against the bytes
//! that back it, in u64 arithmetic, before anything is allocated.

use serde_json::Value;

use crate::buffers::Buffers;
use crate::json::Fields;
use crate::{AccessorFormat, ComponentType, Dimensions, SceneError};

/// Elements an accessor without a buffer view may declare (it has no bytes
/// to bound it): 4 M, beyond any real mesh that leans on zero fill.
const MAX_ZERO_FILLED: u64 = 1 << 22;

/// A parsed accessor header.
#[derive(Debug, Clone)]
pub(crate) struct Accessor {
    /// Index in `accessors`.
    pub index: usize,
    /// `/accessors/N`.
    pub pointer: String,
    /// Declared format.
    pub format: AccessorFormat,
    /// Element count.
    pub count: usize,
    view: Option<usize>,
    offset: u64,
    sparse: Option<Sparse>,
}

#[derive(Debug, Clone)]
struct Sparse {
    count: u64,
    indices_view: usize,
    indices_offset: u64,
    indices_component: ComponentType,
    values_view: usize,
    values_offset: u64,
}

/// Reads accessor `index` of `doc`.
pub(crate) fn parse(
    f: Fields<'_>,
    doc: &Value,
    index: usize,
    views: usize,
) -> Result<Accessor, SceneError> {
    let list = f.list(doc, "accessors", "")?;
    let at = format!("/accessors/{index}");
    let a = list.get(index).ok_or_else(|| {
        f.invalid(
            at.clone(),
            format!(
                "accessor {index} does not exist (the file has {})",
                list.len()
            ),
        )
    })?;
    let code = f.u64(a, "componentType", &at)?;
    let component = ComponentType::from_code(code).ok_or_else(|| {
        f.invalid(
            format!("{at}/componentType"),
            format!("unknown componentType {code}"),
        )
    })?;
    let kind = f.opt_str(a, "type", &at)?.unwrap_or("");
    let dimensions = Dimensions::from_name(kind).ok_or_else(|| {
        f.invalid(
            format!("{at}/type"),
            format!("unknown accessor type `{kind}`"),
        )
    })?;
    let normalized = a
        .get("normalized")
        .and_then(Value::as_bool)
        .unwrap_or(false);
    let count = f.u64(a, "count", &at)?;
    let view = f.opt_index(a, "bufferView", &at, views, "buffer view")?;
    let offset = f.opt_u64(a, "byteOffset", &at)?.unwrap_or(0);
    let sparse = match a.get("sparse") {
        None => None,
        Some(s) => {
            let sat = format!("{at}/sparse");
            let iat = format!("{sat}/indices");
            let vat = format!("{sat}/values");
            let indices = s
                .get("indices")
                .ok_or_else(|| f.invalid(iat.clone(), "required field is missing"))?;
            let values = s
                .get("values")
                .ok_or_else(|| f.invalid(vat.clone(), "required field is missing"))?;
            let icode = f.u64(indices, "componentType", &iat)?;
            let indices_component = match ComponentType::from_code(icode) {
                Some(c @ (ComponentType::U8 | ComponentType::U16 | ComponentType::U32)) => c,
                _ => {
                    return Err(f.invalid(
                        format!("{iat}/componentType"),
                        format!(
                            "sparse indices must be unsigned integers, found componentType {icode}"
                        ),
                    ))
                }
            };
            let sparse_count = f.u64(s, "count", &sat)?;
            if sparse_count > count {
                return Err(f.invalid(
                    format!("{sat}/count"),
                    format!("{sparse_count} sparse values for an accessor of {count} elements"),
                ));
            }
            Some(Sparse {
                count: sparse_count,
                indices_view: f.index(indices, "bufferView", &iat, views, "buffer view")?,
                indices_offset: f.opt_u64(indices, "byteOffset", &iat)?.unwrap_or(0),
                indices_component,
                values_view: f.index(values, "bufferView", &vat, views, "buffer view")?,
                values_offset: f.opt_u64(values, "byteOffset", &vat)?.unwrap_or(0),
            })
        }
    };
    if view.is_none() && count > MAX_ZERO_FILLED {
        return Err(f.invalid(
            format!("{at}/count"),
            format!("{count} elements without a buffer view (at most {MAX_ZERO_FILLED} are zero-filled)"),
        ));
    }
    Ok(Accessor {
        index,
        pointer: at,
        format: AccessorFormat {
            component,
            normalized,
            dimensions,
        },
        count: count as usize,
        view,
        offset,
        sparse,
    })
}

impl Accessor {
    /// True when the accessor has no buffer view: its values are zeros
    /// (plus any sparse substitution).
    pub fn zero_filled(&self) -> bool {
        self.view.is_none()
    }

    /// True when sparse values replace some elements.
    pub fn has_sparse(&self) -> bool {
        self.sparse.is_some()
    }
}

/// Byte offsets of the components within one element, with matrix columns
/// padded to 4 bytes (spec §3.6.2.4), and the element's size.
fn layout(format: &AccessorFormat) -> ([usize; 16], usize) {
    let size = format.component.size();
    let (columns, rows) = match format.dimensions {
        Dimensions::Mat2 => (2, 2),
        Dimensions::Mat3 => (3, 3),
        Dimensions::Mat4 => (4, 4),
        d => (1, d.components()),
    };
    let column_bytes = if columns > 1 {
        (rows * size).div_ceil(4) * 4
    } else {
        rows * size
    };
    let mut offsets = [0usize; 16];
    for c in 0..columns {
        for r in 0..rows {
            offsets[c * rows + r] = c * column_bytes + r * size;
        }
    }
    (offsets, columns * column_bytes)
}

/// Checks that `count` elements of `elem` bytes every `stride` bytes from
/// `offset` fit in `len` bytes; returns the byte range they span.
fn span(count: u64, offset: u64, stride: u64, elem: u64, len: u64) -> Option<(usize, usize)> {
    if count == 0 {
        return Some((0, 0));
    }
    let end = (count - 1)
        .checked_mul(stride)?
        .checked_add(offset)?
        .checked_add(elem)?;
    (end <= len).then_some((offset as usize, end as usize))
}

/// Reads one element of an accessor's format: its first `take` components
/// (each `S` bytes, at their offsets within the element) with `read`, the
/// rest of the `N` slots from `fill`.
struct ElementReader<T, const N: usize, const S: usize, R> {
    offsets: [usize; 16],
    size: usize,
    take: usize,
    fill: [T; N],
    read: R,
}

impl<T: Copy, const N: usize, const S: usize, R: Fn(&[u8; S]) -> T> ElementReader<T, N, S, R> {
    fn new(format: &AccessorFormat, fill: [T; N], read: R) -> Self {
        let (offsets, size) = layout(format);
        ElementReader {
            offsets,
            size,
            take: format.dimensions.components().min(N),
            fill,
            read,
        }
    }

    /// The element whose bytes start `e`.
    fn element(&self, e: &[u8]) -> [T; N] {
        let mut v = self.fill;
        for (slot, &o) in v.iter_mut().zip(&self.offsets).take(self.take) {
            if let Some(c) = e.get(o..).and_then(<[u8]>::first_chunk::<S>) {
                *slot = (self.read)(c);
            }
        }
        v
    }

    /// Appends `count` elements found every `stride` bytes from `start`
    /// (a range `span` has checked, so every element has its bytes).
    fn gather(
        &self,
        bytes: &[u8],
        start: usize,
        stride: usize,
        count: usize,
        out: &mut Vec<[T; N]>,
    ) {
        out.extend(
            bytes[start..]
                .chunks(stride)
                .take(count)
                .map(|e| self.element(e)),
        );
    }
}

/// Decodes `acc` into `N`-wide elements of `T`: the first `min(N, components)`
/// components (each `S` bytes) are read with `read`, the rest come from
/// `fill`. The dense elements are read first, then the sparse values are
/// laid over them, as gltf-rs's accessor iterators do.
fn decode_with<T: Copy, const N: usize, const S: usize>(
    f: Fields<'_>,
    bufs: &Buffers,
    acc: &Accessor,
    fill: [T; N],
    zero: T,
    read: impl Fn(&[u8; S]) -> T,
) -> Result<Vec<[T; N]>, SceneError> {
    let reader = ElementReader::new(&acc.format, fill, read);
    let mut out = gather_dense(f, bufs, acc, &reader, zero)?;
    if let Some(sparse) = &acc.sparse {
        overlay_sparse(f, bufs, acc, sparse, &reader, &mut out)?;
    }
    Ok(out)
}

/// The accessor's elements before sparse substitution: read from its buffer
/// view (stride and range checked), or zeros when it has none.
fn gather_dense<T: Copy, const N: usize, const S: usize>(
    f: Fields<'_>,
    bufs: &Buffers,
    acc: &Accessor,
    reader: &ElementReader<T, N, S, impl Fn(&[u8; S]) -> T>,
    zero: T,
) -> Result<Vec<[T; N]>, SceneError> {
    let elem = reader.size;
    let Some(view) = acc.view else {
        let mut zeroed = reader.fill;
        zeroed[..reader.take].fill(zero);
        return Ok(vec![zeroed; acc.count]);
    };
    let (bytes, stride) = bufs.view_bytes(f, view, &format!("{}/bufferView", acc.pointer), true)?;
    let stride = stride.unwrap_or(elem as u64);
    if stride < elem as u64 {
        return Err(f.invalid(
            format!("{}/bufferView", acc.pointer),
            format!(
                "byteStride {stride} of buffer view {view} is smaller than the {elem}-byte {} element",
                acc.format.describe()
            ),
        ));
    }
    let (start, _) = span(acc.count as u64, acc.offset, stride, elem as u64, bytes.len() as u64)
        .ok_or_else(|| {
            f.invalid(
                format!("{}/count", acc.pointer),
                format!(
                    "{} elements of {elem} bytes from byte {} every {stride} bytes do not fit in buffer view {view} ({} bytes)",
                    acc.count,
                    acc.offset,
                    bytes.len()
                ),
            )
        })?;
    let mut out = Vec::with_capacity(acc.count);
    reader.gather(&bytes, start, stride as usize, acc.count, &mut out);
    Ok(out)
}

/// Sparse substitution (spec §3.6.2.3): `sparse.count` indices and as many
/// tightly packed values, each value replacing the dense element at its
/// index. Both ranges and every index are checked.
fn overlay_sparse<T: Copy, const N: usize, const S: usize>(
    f: Fields<'_>,
    bufs: &Buffers,
    acc: &Accessor,
    sparse: &Sparse,
    reader: &ElementReader<T, N, S, impl Fn(&[u8; S]) -> T>,
    out: &mut [[T; N]],
) -> Result<(), SceneError> {
    let sat = format!("{}/sparse", acc.pointer);
    let n = sparse.count;
    let elem = reader.size as u64;
    let isize = sparse.indices_component.size() as u64;
    let (ibytes, _) = bufs.view_bytes(
        f,
        sparse.indices_view,
        &format!("{sat}/indices/bufferView"),
        false,
    )?;
    let (istart, _) = span(n, sparse.indices_offset, isize, isize, ibytes.len() as u64)
        .ok_or_else(|| {
            f.invalid(
                format!("{sat}/indices"),
                format!("{n} sparse indices do not fit in their buffer view"),
            )
        })?;
    let (vbytes, _) = bufs.view_bytes(
        f,
        sparse.values_view,
        &format!("{sat}/values/bufferView"),
        false,
    )?;
    let (vstart, _) =
        span(n, sparse.values_offset, elem, elem, vbytes.len() as u64).ok_or_else(|| {
            f.invalid(
                format!("{sat}/values"),
                format!("{n} sparse values do not fit in their buffer view"),
            )
        })?;
    let values_bytes = n.saturating_mul(std::mem::size_of::<[T; N]>() as u64);
    f.charge(&sat, values_bytes, 1)?;
    let mut values = Vec::with_capacity(n as usize);
    reader.gather(&vbytes, vstart, elem as usize, n as usize, &mut values);
    let overlaid = overlay_values(f, acc, sparse, &ibytes, istart, values, out);
    f.meter.release(values_bytes);
    overlaid
}

/// Lays `values` over `out` at the sparse indices starting at byte
/// `istart` of `ibytes`, each index checked.
fn overlay_values<T: Copy, const N: usize>(
    f: Fields<'_>,
    acc: &Accessor,
    sparse: &Sparse,
    ibytes: &[u8],
    istart: usize,
    values: Vec<[T; N]>,
    out: &mut [[T; N]],
) -> Result<(), SceneError> {
    let sat = format!("{}/sparse", acc.pointer);
    let isize = sparse.indices_component.size();
    for (i, value) in values.into_iter().enumerate() {
        let b = &ibytes[istart + i * isize..];
        let target = match sparse.indices_component {
            ComponentType::U8 => u64::from(b[0]),
            ComponentType::U16 => u64::from(u16::from_le_bytes([b[0], b[1]])),
            _ => u64::from(u32::from_le_bytes([b[0], b[1], b[2], b[3]])),
        };
        let slot = out.get_mut(target as usize).ok_or_else(|| {
            f.invalid(
                format!("{sat}/indices"),
                format!(
                    "sparse index {target} (entry {i}) is outside the accessor's {} elements",
                    acc.count
                ),
            )
        })?;
        *slot = value;
    }
    Ok(())
}

fn f32_le(b: &[u8; 4]) -> f32 {
    f32::from_le_bytes(*b)
}

fn u16_le(b: &[u8; 2]) -> u16 {
    u16::from_le_bytes(*b)
}

fn u32_le(b: &[u8; 4]) -> u32 {
    u32::from_le_bytes(*b)
}

fn u8_of(b: &[u8; 1]) -> u8 {
    b[0]
}

/// Reads an accessor whose stored components are exactly `T` (4-byte
/// little-endian floats or u32), `N` to an element and tightly packed, from
/// its file straight into the output allocation: no scratch copy and no
/// per-element decode. `None` when the accessor does not qualify (it is
/// then decoded element by element); sparse values are not handled here.
fn read_packed<T: bytemuck::Pod, const N: usize>(
    bufs: &Buffers,
    acc: &Accessor,
    stored: ComponentType,
) -> Result<Option<Vec<[T; N]>>, SceneError> {
    let (Some(view), None) = (acc.view, &acc.sparse) else {
        return Ok(None);
    };
    let elem = (4 * N) as u64;
    let fits = cfg!(target_endian = "little")
        && acc.format.component == stored
        && acc.format.dimensions.components() == N
        && !matches!(
            acc.format.dimensions,
            Dimensions::Mat2 | Dimensions::Mat3 | Dimensions::Mat4
        )
        && bufs.views[view].stride.is_none_or(|s| s == elem);
    let Some(len) = bufs.file_view_len(view).filter(|_| fits) else {
        return Ok(None);
    };
    if span(acc.count as u64, acc.offset, elem, elem, len).is_none() {
        return Ok(None); // decode_with reports it
    }
    // Zeroed by the allocator (fresh pages), then overwritten by the read.
    let mut out = vec![[T::zeroed(); N]; acc.count];
    let bytes: &mut [u8] = bytemuck::cast_slice_mut(out.as_flattened_mut());
    Ok(bufs.read_view_into(view, acc.offset, bytes)?.then_some(out))
}

/// Charges the decoded elements of `acc` (`N` of `T` each) to the memory
/// budget, before they are allocated: a count read from the file, with or
/// without bytes behind it (zero-filled and sparse accessors too).
fn charge_output<T, const N: usize>(f: Fields<'_>, acc: &Accessor) -> Result<(), SceneError> {
    f.charge(
        &acc.pointer,
        acc.count as u64,
        (N * std::mem::size_of::<T>()) as u64,
    )
}

/// Decodes `acc` to floats. Integer components are mapped to [0, 1] / [−1, 1]
/// when `normalized` (pass the accessor's flag, or `true` to force it);
/// otherwise converted as they are (KHR_mesh_quantization positions).
pub(crate) fn decode_f32<const N: usize>(
    f: Fields<'_>,
    bufs: &Buffers,
    acc: &Accessor,
    fill: [f32; N],
    normalized: bool,
) -> Result<Vec<[f32; N]>, SceneError> {
    use ComponentType as C;
    charge_output::<f32, N>(f, acc)?;
    if let Some(out) = read_packed(bufs, acc, C::F32)? {
        return Ok(out);
    }
    match (acc.format.component, normalized) {
        (C::F32, _) => decode_with(f, bufs, acc, fill, 0.0, f32_le),
        (C::U8, true) => decode_with(f, bufs, acc, fill, 0.0, |b| f32::from(u8_of(b)) / 255.0),
        (C::I8, true) => decode_with(f, bufs, acc, fill, 0.0, |b| {
            (f32::from(u8_of(b) as i8) / 127.0).max(-1.0)
        }),
        (C::U16, true) => decode_with(f, bufs, acc, fill, 0.0, |b| f32::from(u16_le(b)) / 65535.0),
        (C::I16, true) => decode_with(f, bufs, acc, fill, 0.0, |b| {
            (f32::from(u16_le(b) as i16) / 32767.0).max(-1.0)
        }),
        (C::U32, true) => decode_with(f, bufs, acc, fill, 0.0, |b| {
            (f64::from(u32_le(b)) / f64::from(u32::MAX)) as f32
        }),
        (C::U8, false) => decode_with(f, bufs, acc, fill, 0.0, |b| f32::from(u8_of(b))),
        (C::I8, false) => decode_with(f, bufs, acc, fill, 0.0, |b| f32::from(u8_of(b) as i8)),
        (C::U16, false) => decode_with(f, bufs, acc, fill, 0.0, |b| f32::from(u16_le(b))),
        (C::I16, false) => decode_with(f, bufs, acc, fill, 0.0, |b| f32::from(u16_le(b) as i16)),
        (C::U32, false) => decode_with(f, bufs, acc, fill, 0.0, |b| u32_le(b) as f32),
    }
}

/// Decodes `acc` to unsigned integers (indices, joints). Floats are
/// truncated and negative values clamp to 0.
pub(crate) fn decode_u32<const N: usize>(
    f: Fields<'_>,
    bufs: &Buffers,
    acc: &Accessor,
) -> Result<Vec<[u32; N]>, SceneError> {
    use ComponentType as C;
    charge_output::<u32, N>(f, acc)?;
    if let Some(out) = read_packed(bufs, acc, C::U32)? {
        return Ok(out);
    }
    let fill = [0u32; N];
    match acc.format.component {
        C::U8 | C::I8 => decode_with(f, bufs, acc, fill, 0, |b| u32::from(u8_of(b))),
        C::U16 | C::I16 => decode_with(f, bufs, acc, fill, 0, |b| u32::from(u16_le(b))),
        C::U32 => decode_with(f, bufs, acc, fill, 0, u32_le),
        C::F32 => decode_with(f, bufs, acc, fill, 0, |b| f32_le(b) as u32),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::buffers::{read_views, Buffers};
    use serde_json::json;

    fn fields() -> Fields<'static> {
        Fields::for_tests("t.gltf")
    }

    fn setup(doc: &Value, bytes: Vec<u8>) -> Buffers {
        read_views(fields(), doc, (vec![bytes], vec![None])).unwrap()
    }

    #[test]
    fn strided_normalized_bytes_decode_with_fill() {
        let doc = json!({
            "buffers": [{"byteLength": 8}],
            "bufferViews": [{"buffer": 0, "byteLength": 8, "byteStride": 4}],
            "accessors": [{"bufferView": 0, "componentType": 5121, "normalized": true, "count": 2, "type": "VEC3"}]
        });
        let bufs = setup(&doc, vec![255, 0, 51, 9, 0, 255, 0, 9]);
        let acc = parse(fields(), &doc, 0, 1).unwrap();
        let v = decode_f32(fields(), &bufs, &acc, [0.0, 0.0, 0.0, 1.0], true).unwrap();
        assert_eq!(v, vec![[1.0, 0.0, 0.2, 1.0], [0.0, 1.0, 0.0, 1.0]]);
    }

    #[test]
    fn sparse_values_replace_zero_fill() {
        let mut bytes = vec![1u8, 0]; // u16 index 1
        bytes.extend_from_slice(&[0, 0]);
        bytes.extend_from_slice(&7.5f32.to_le_bytes());
        let doc = json!({
            "bufferViews": [{"buffer": 0, "byteLength": 2}, {"buffer": 0, "byteOffset": 4, "byteLength": 4}],
            "accessors": [{"componentType": 5126, "count": 3, "type": "SCALAR",
                "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5123}, "values": {"bufferView": 1}}}]
        });
        let bufs = setup(&doc, bytes);
        let acc = parse(fields(), &doc, 0, 2).unwrap();
        let v = decode_f32(fields(), &bufs, &acc, [0.0], false).unwrap();
        assert_eq!(v, vec![[0.0], [7.5], [0.0]]);
    }

    #[test]
    fn declared_count_beyond_the_bytes_is_an_error_not_an_allocation() {
        let doc = json!({
            "bufferViews": [{"buffer": 0, "byteLength": 12}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4000000000u64, "type": "VEC3"}]
        });
        let bufs = setup(&doc, vec![0; 12]);
        let acc = parse(fields(), &doc, 0, 1).unwrap();
        let e = decode_f32(fields(), &bufs, &acc, [0.0; 3], false)
            .unwrap_err()
            .to_string();
        assert!(e.contains("/accessors/0/count"), "{e}");
    }

    #[test]
    fn signed_normalized_clamps_at_minus_one() {
        let doc = json!({
            "bufferViews": [{"buffer": 0, "byteLength": 4}],
            "accessors": [{"bufferView": 0, "componentType": 5122, "normalized": true, "count": 1, "type": "VEC2"}]
        });
        let bufs = setup(
            &doc,
            [i16::MIN.to_le_bytes(), 32767i16.to_le_bytes()].concat(),
        );
        let acc = parse(fields(), &doc, 0, 1).unwrap();
        assert_eq!(
            decode_f32(fields(), &bufs, &acc, [0.0; 2], true).unwrap(),
            vec![[-1.0, 1.0]]
        );
    }

    #[test]
    fn matrix_columns_are_padded() {
        let (offsets, size) = layout(&AccessorFormat {
            component: ComponentType::U8,
            normalized: true,
            dimensions: Dimensions::Mat3,
        });
        assert_eq!(size, 12);
        assert_eq!(&offsets[..4], &[0, 1, 2, 4]);
    }
}
