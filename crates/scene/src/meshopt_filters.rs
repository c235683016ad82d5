//! The `EXT_meshopt_compression` filters, applied in place after a buffer
//! view is decoded. Written from the extension spec (KhronosGroup/glTF,
//! `extensions/2.0/Vendor/EXT_meshopt_compression/README.md`, "Filters")
//! and meshoptimizer's reference `decodeFilterOct/Quat/Exp`, because the
//! `meshopt` crate does not expose them.

/// A filter named by a compressed buffer view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Filter {
    /// No filter.
    None,
    /// Octahedral normals/tangents: 4 × i8 or 4 × i16 per element.
    Octahedral,
    /// Quaternions in 4 × i16, the largest component dropped.
    Quaternion,
    /// Exponential floats: 24-bit mantissa, 8-bit exponent per 4 bytes.
    Exponential,
}

fn round(v: f32) -> i32 {
    (v + if v >= 0.0 { 0.5 } else { -0.5 }) as i32
}

/// Octahedral decode of one element in `max`-scaled integers: x, y, and a
/// z that encodes 1.0 at full scale; w is left as it is.
fn octahedral(x: f32, y: f32, z: f32, max: f32) -> [i32; 3] {
    let z = z - x.abs() - y.abs();
    let t = z.min(0.0);
    let x = x + if x >= 0.0 { t } else { -t };
    let y = y + if y >= 0.0 { t } else { -t };
    let l = (x * x + y * y + z * z).sqrt();
    let s = if l > 0.0 { max / l } else { 0.0 };
    [round(x * s), round(y * s), round(z * s)]
}

fn quaternion(c: [i16; 4]) -> [i16; 4] {
    let scale = std::f32::consts::FRAC_1_SQRT_2;
    let sf = i32::from(c[3]) | 3;
    let ss = scale / sf as f32;
    let x = f32::from(c[0]) * ss;
    let y = f32::from(c[1]) * ss;
    let z = f32::from(c[2]) * ss;
    let w = (1.0 - x * x - y * y - z * z).max(0.0).sqrt();
    let qc = (c[3] & 3) as usize;
    let mut out = [0i16; 4];
    out[(qc + 1) & 3] = round(x * 32767.0) as i16;
    out[(qc + 2) & 3] = round(y * 32767.0) as i16;
    out[(qc + 3) & 3] = round(z * 32767.0) as i16;
    out[qc] = (w * 32767.0 + 0.5) as i16;
    out
}

fn exponential(v: u32) -> u32 {
    let mantissa = ((v << 8) as i32) >> 8;
    let exponent = (v as i32) >> 24;
    (mantissa as f32 * 2f32.powi(exponent)).to_bits()
}

/// Applies `filter` to `data`, elements of `stride` bytes.
pub(crate) fn apply_filter(filter: Filter, data: &mut [u8], stride: usize) -> Result<(), String> {
    match (filter, stride) {
        (Filter::None, _) => {}
        (Filter::Octahedral, 4) => {
            for e in data.chunks_exact_mut(4) {
                let v = |i: usize| f32::from(e[i] as i8);
                let o = octahedral(v(0), v(1), v(2), 127.0);
                for k in 0..3 {
                    e[k] = (o[k] as i8) as u8;
                }
            }
        }
        (Filter::Octahedral, 8) => {
            for e in data.chunks_exact_mut(8) {
                let v = |i: usize| f32::from(i16::from_le_bytes([e[2 * i], e[2 * i + 1]]));
                let o = octahedral(v(0), v(1), v(2), 32767.0);
                for k in 0..3 {
                    e[2 * k..2 * k + 2].copy_from_slice(&(o[k] as i16).to_le_bytes());
                }
            }
        }
        (Filter::Quaternion, 8) => {
            for e in data.chunks_exact_mut(8) {
                let c = [0, 1, 2, 3].map(|i| i16::from_le_bytes([e[2 * i], e[2 * i + 1]]));
                for (k, q) in quaternion(c).iter().enumerate() {
                    e[2 * k..2 * k + 2].copy_from_slice(&q.to_le_bytes());
                }
            }
        }
        (Filter::Exponential, s) if s % 4 == 0 => {
            for e in data.chunks_exact_mut(4) {
                let v = exponential(u32::from_le_bytes([e[0], e[1], e[2], e[3]]));
                e.copy_from_slice(&v.to_le_bytes());
            }
        }
        (f, s) => return Err(format!("filter {f:?} cannot apply to {s}-byte elements")),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn octahedral_axis_and_diagonal() {
        // +Z: x = y = 0, z = 127 encodes 1.0.
        let mut d = [0u8, 0, 127, 9];
        apply_filter(Filter::Octahedral, &mut d, 4).unwrap();
        assert_eq!(d, [0, 0, 127, 9]);
        // x = 127, y = 0, z-code 127: z = 127 − 127 = 0 → +X.
        let mut d = [127u8, 0, 127, 0];
        apply_filter(Filter::Octahedral, &mut d, 4).unwrap();
        assert_eq!(d, [127, 0, 0, 0]);
    }

    #[test]
    fn quaternion_identity() {
        // Dropped component w (index 3 → qc = 3), x = y = z = 0.
        let mut d = [0u8; 8];
        d[6..8].copy_from_slice(&(3i16 | (0x7F << 2)).to_le_bytes());
        apply_filter(Filter::Quaternion, &mut d, 8).unwrap();
        let q: Vec<i16> = d
            .chunks(2)
            .map(|c| i16::from_le_bytes([c[0], c[1]]))
            .collect();
        assert_eq!(q, vec![0, 0, 0, 32767]);
    }

    #[test]
    fn exponential_scales_the_mantissa() {
        let v = (3u32 & 0x00FF_FFFF) | ((-1i32 as u32) << 24);
        assert_eq!(f32::from_bits(exponential(v)), 1.5);
        let mut d = [0u8; 6];
        assert!(apply_filter(Filter::Quaternion, &mut d, 6).is_err());
    }
}
