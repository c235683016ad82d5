//! Transcendental functions for the generator, evaluated in f64 and rounded
//! to f32. The platform's f32 `sinf`/`expf`/… may differ in the last bit
//! from one C library to another; an f64 result within an f64 ulp or so
//! rounds to the same f32 except in vanishingly rare ties, so the samples
//! come out byte-identical on more platforms than the one that wrote them.

/// Sine.
pub fn sin(x: f32) -> f32 {
    (x as f64).sin() as f32
}

/// Cosine.
pub fn cos(x: f32) -> f32 {
    (x as f64).cos() as f32
}

/// `e^x`.
pub fn exp(x: f32) -> f32 {
    (x as f64).exp() as f32
}

/// `x^y`.
pub fn powf(x: f32, y: f32) -> f32 {
    (x as f64).powf(y as f64) as f32
}

/// Arc cosine.
pub fn acos(x: f32) -> f32 {
    (x as f64).acos() as f32
}

#[cfg(test)]
mod tests {
    #[test]
    fn agrees_with_std_to_an_ulp() {
        for k in 0..100 {
            let x = k as f32 * 0.07 - 3.0;
            assert!((super::sin(x) - x.sin()).abs() <= f32::EPSILON);
            assert!((super::exp(x) - x.exp()).abs() <= 2.0 * f32::EPSILON * x.exp());
        }
        assert_eq!(super::acos(1.0), 0.0);
        assert_eq!(super::powf(4.0, 0.5), 2.0);
    }
}
