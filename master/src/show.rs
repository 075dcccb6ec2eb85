//! Numbers as a user reads them: values rounded to what matters, sizes in kB/MB/GB.

/// `x` rounded to 12 significant digits and printed in its shortest form (0.9, not
/// 0.8999999999999999), in exponent form outside 1e-4 to 1e15 (1e-300, 5e15).
pub fn number(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return x.to_string();
    }
    let rounded: f64 = format!("{x:.11e}").parse().unwrap_or(x);
    if (1e-4..1e15).contains(&rounded.abs()) {
        rounded.to_string()
    } else {
        format!("{rounded:e}")
    }
}

/// A byte count in decimal units (bytes, kB, MB, GB, TB), three significant digits.
pub fn bytes(n: f64) -> String {
    const UNITS: [&str; 5] = ["bytes", "kB", "MB", "GB", "TB"];
    let mut value = n;
    let mut unit = 0;
    while value >= 1000.0 && unit + 1 < UNITS.len() {
        value /= 1000.0;
        unit += 1;
    }
    if unit == 0 {
        format!("{value:.0} {}", UNITS[0])
    } else if value < 10.0 {
        format!("{value:.2} {}", UNITS[unit])
    } else if value < 100.0 {
        format!("{value:.1} {}", UNITS[unit])
    } else {
        format!("{value:.0} {}", UNITS[unit])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_lose_their_rounding_noise() {
        assert_eq!(number(0.8999999999999999), "0.9");
        assert_eq!(number(1.0 / 3.0), "0.333333333333");
        assert_eq!(number(10.0), "10");
        assert_eq!(number(1e-300), "1e-300");
        assert_eq!(number(0.02), "0.02");
        assert_eq!(number(5e15), "5e15");
    }

    #[test]
    fn sizes_in_decimal_units() {
        assert_eq!(bytes(512.0), "512 bytes");
        assert_eq!(bytes(437_527.0), "438 kB");
        assert_eq!(bytes(2.0e9), "2.00 GB");
        assert_eq!(bytes(8.7e12), "8.70 TB");
        assert_eq!(bytes(4.2e16), "42000 TB");
    }
}
