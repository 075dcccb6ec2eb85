//! Saturation that lets a NaN through: `f64::clamp` panics when a bound is NaN, and a bound
//! computed from a corrupted or diverging state can be; here the NaN reaches the state,
//! where the step's finiteness check turns it into a refused step.

/// `x` limited to [`lo`, `hi`]; a NaN `x` stays NaN, a NaN bound limits nothing.
pub fn saturate(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::saturate;

    #[test]
    fn limits_like_clamp_and_never_panics() {
        assert_eq!(saturate(2.0, -1.0, 1.0), 1.0);
        assert_eq!(saturate(-2.0, -1.0, 1.0), -1.0);
        assert_eq!(saturate(0.5, -1.0, 1.0), 0.5);
        assert!(saturate(f64::NAN, -1.0, 1.0).is_nan());
        assert_eq!(saturate(0.5, f64::NAN, f64::NAN), 0.5);
        assert_eq!(saturate(0.5, 1.0, -1.0), 1.0);
    }
}
