//! Derivatives from a trained network: the Delta Method (thesis 4.5.3, central differences of
//! the network of absolute values) and the Modified Delta Method (thesis 4.5.4, the network
//! of differential values driven by one input with all others zero), one value per window
//! sample, reduced by [`crate::statistics::robust_mean`].

use crate::rbf::Network;
use crate::signals::N_INPUTS;

/// How derivatives are read off the networks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Method {
    /// Delta Method: networks of absolute values, central differences.
    Delta,
    /// Modified Delta Method: networks of sample-to-sample differences.
    ModifiedDelta,
}

/// Delta Method values at each sample: (f(x + h e_i) − f(x − h e_i)) / 2h (thesis 4.56).
pub fn delta_values(
    net: &Network,
    samples: &[f64],
    rows: usize,
    input: usize,
    h: f64,
    out: &mut Vec<f64>,
) {
    out.clear();
    let mut x = [0.0; N_INPUTS];
    for s in 0..rows {
        x.copy_from_slice(&samples[s * N_INPUTS..(s + 1) * N_INPUTS]);
        let x0 = x[input];
        x[input] = x0 + h;
        let up = net.eval(&x);
        x[input] = x0 - h;
        let down = net.eval(&x);
        let v = (up - down) / (2.0 * h);
        if v.is_finite() {
            out.push(v);
        }
    }
}

/// Modified Delta Method values: f(Δx_i e_i) / Δx_i at each sample whose |Δx_i| is at least
/// `min_step` (thesis 4.58, appendix C); with `zero_corrected`, the network's response to
/// all-zero differences f(0) is subtracted first (the thesis divides f itself, whose bias then
/// grows without bound as Δx_i shrinks).
pub fn modified_delta_values(
    net: &Network,
    differences: &[f64],
    rows: usize,
    input: usize,
    min_step: f64,
    zero_corrected: bool,
    out: &mut Vec<f64>,
) {
    out.clear();
    let mut x = [0.0; N_INPUTS];
    let f0 = if zero_corrected { net.eval(&x) } else { 0.0 };
    for s in 0..rows {
        let dx = differences[s * N_INPUTS + input];
        // A NaN step fails the comparison and is skipped too.
        if dx.abs() >= min_step {
            x[input] = dx;
        } else {
            continue;
        }
        let v = (net.eval(&x) - f0) / dx;
        if v.is_finite() {
            out.push(v);
        }
    }
}
