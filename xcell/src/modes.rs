//! Natural modes of a linear model (thesis 3.2.3): eigenvalue, damping, natural frequency,
//! period, time to half or double amplitude, and the states that dominate each mode.

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// One eigenvalue (or complex pair) of the state matrix.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Real part n (1/s).
    pub real: f64,
    /// Imaginary part ω ≥ 0 (rad/s); a pair is listed once.
    pub imag: f64,
    /// Undamped natural frequency ω_n = |λ| (rad/s), eq. 3.7.
    pub natural_frequency: f64,
    /// Damping ratio ζ = −n/ω_n, eq. 3.8 (1 for a stable real root, −1 unstable).
    pub damping: f64,
    /// Period 2π/ω (s) of an oscillatory mode, eq. 3.9 applied to the damped frequency.
    pub period: Option<f64>,
    /// Time to half (stable) or double (unstable) amplitude ln 2/|n| (s), eq. 3.10.
    pub time_to_half_or_double: Option<f64>,
    /// Whether the mode grows.
    pub unstable: bool,
    /// States with the largest share of the scaled eigenvector, largest first.
    pub dominant_states: Vec<String>,
}

/// The modes of `a`, with state names and nominal magnitudes to rank eigenvector entries.
pub fn modes(a: &DMatrix<f64>, names: &[&str], scales: &[f64]) -> Vec<Mode> {
    let eigen = a.clone().complex_eigenvalues();
    let mut out = Vec::new();
    for lambda in eigen.iter() {
        if lambda.im < -1e-9 {
            continue; // the conjugate is listed
        }
        let n = lambda.re;
        let w = lambda.im.max(0.0);
        let wn = lambda.norm();
        let damping = if wn > 1e-12 { -n / wn } else { 0.0 };
        let vector = eigenvector(a, *lambda);
        let mut shares: Vec<(f64, &str)> = vector
            .iter()
            .zip(names.iter().zip(scales))
            .map(|(v, (name, s))| (v.norm() / s, *name))
            .collect();
        shares.sort_by(|x, y| y.0.total_cmp(&x.0));
        let top = shares.first().map(|s| s.0).unwrap_or(0.0);
        let dominant_states = shares
            .iter()
            .filter(|s| s.0 >= 0.3 * top && top > 0.0)
            .take(3)
            .map(|s| s.1.to_owned())
            .collect();
        out.push(Mode {
            real: n,
            imag: w,
            natural_frequency: wn,
            damping,
            period: (w > 1e-9).then(|| 2.0 * std::f64::consts::PI / w),
            time_to_half_or_double: (n.abs() > 1e-9).then(|| std::f64::consts::LN_2 / n.abs()),
            unstable: n > 1e-9,
            dominant_states,
        });
    }
    out.sort_by(|x, y| y.natural_frequency.total_cmp(&x.natural_frequency));
    out
}

/// An eigenvector for eigenvalue λ by inverse iteration on (A − (λ + ε) I).
fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let shift = lambda + Complex::new(1e-8 * (1.0 + lambda.norm()), 0.0);
    let mut m: DMatrix<Complex<f64>> = a.map(|x| Complex::new(x, 0.0));
    for i in 0..n {
        m[(i, i)] -= shift;
    }
    let lu = m.lu();
    let mut v = DVector::from_element(n, Complex::new(1.0, 0.0));
    for _ in 0..3 {
        match lu.solve(&v) {
            Some(next) => {
                let norm = next.norm();
                if !(norm.is_finite() && norm > 0.0) {
                    break;
                }
                v = next / Complex::new(norm, 0.0);
            }
            None => break,
        }
    }
    v
}
