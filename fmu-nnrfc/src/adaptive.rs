//! The adaptive element: a radial basis function network ν_ad = Wᵀσ(x̄) that learns the
//! inversion error of both axes online (thesis 5.1, eq. 5.15), with the Lyapunov-based
//! update Ẇ = −Γ (σ rᵀ + κ‖e‖ W), r = eᵀ P b (e-modification, Narendra and Annaswamy 1987)
//! and a norm projection on each output's weights, so the weights stay bounded whatever the
//! data; trained on the hedged error only (the reference model absorbs the saturation).

use nalgebra::{Matrix3, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::config::DesiredDynamics;

/// Network inputs: φ, θ, p, q, a1, b1 (perturbations from trim) and the cyclic δ_lat, δ_lon
/// applied over the previous step (an effectiveness fault makes the inversion error depend
/// on the control).
pub const N_INPUTS: usize = 8;
/// Gaussian units (the bias unit comes on top).
pub const N_CENTRES: usize = 30;
/// Outputs: roll and pitch pseudo-control corrections.
pub const N_OUTPUTS: usize = 2;

/// Input scales: the size of a large perturbation of each input (rad, rad/s, rad); the
/// network works on inputs divided by these.
pub const INPUT_SCALE: [f64; N_INPUTS] = [0.3, 0.3, 1.5, 1.5, 0.05, 0.05, 0.05, 0.05];
/// Width of each Gaussian in scaled inputs: σ = exp(−‖x̄ − c‖² / (2 w²)).
pub const WIDTH: f64 = 0.8;

const UNITS: usize = N_CENTRES + 1;

/// The network, its weights and the Lyapunov matrices of the error dynamics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveElement {
    centres: Vec<[f64; N_INPUTS]>,
    weights: [[f64; UNITS]; N_OUTPUTS],
    /// P b of each axis (the last column of P).
    pb: [[f64; 3]; N_OUTPUTS],
    /// Learning rate Γ of each output [roll, pitch] (1).
    learning_rate: [f64; N_OUTPUTS],
    e_modification: f64,
    bound: f64,
}

impl AdaptiveElement {
    /// Whether a network read back from a serialized state has its centres and finite
    /// weights; what is wrong if not.
    pub fn check(&self) -> Result<(), String> {
        if self.centres.len() != N_CENTRES {
            return Err(format!("{} centres, not {N_CENTRES}", self.centres.len()));
        }
        let finite = self.weights.iter().flatten().all(|w| w.is_finite())
            && self.pb.iter().flatten().all(|v| v.is_finite())
            && self.centres.iter().flatten().all(|v| v.is_finite());
        if finite {
            Ok(())
        } else {
            Err("non-finite network weights".into())
        }
    }
}

/// The i-th point of the Halton sequence in base `b` (in [0, 1)).
fn halton(mut i: usize, b: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= b as f64;
        r += f * (i % b) as f64;
        i /= b;
    }
    r
}

/// The companion matrix of the error dynamics `d` (state [e, e', e'']).
fn companion(d: &DesiredDynamics) -> Matrix3<f64> {
    let [k0, k1, k2] = d.gains();
    Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -k0, -k1, -k2)
}

/// Weight ε of the rate and acceleration errors in Q, [roll, pitch] (1): Q = diag(k0²,
/// (ε k1)², (ε k2)²).
///
/// The training signal r = eᵀPb leans on the rate and acceleration errors in proportion to ε,
/// and those are what the servos and the sample delay lag by most near each axis's error
/// dynamics frequency. `evaluation/python/adaptive_margin.py` closes the weight update in the
/// sampled-data loop (heli.fmu through Model Exchange held over each step, nnrfc.fmu through
/// its directional derivatives and its discrete update) and gives the learning rate at which
/// it loses stability. With ε = 1 on pitch that limit was about 2 (a continuous version of
/// the tool: 2.1 at 14.5 rad/s), flown as a 16 rad/s pitch cycle from Γ = 2.5. With the
/// shipped ε and the 30 rad/s low-pass it is roll 7.6 (17 rad/s) and pitch 9.0–10.9
/// (15 rad/s) at 0–20 m/s; flown after the hub fault at hover with the 35 rad/s low-pass
/// (predicted roll 7.4, pitch 8.7), roll cycled from Γ = 7–8 and pitch from 8.5.
/// Roll keeps ε = 1: its tracking lives on the rate error (ε 0.8 raises its RMS error by a
/// quarter). Pitch's ε trades phase margin for gain margin in the broken-loop sweep at hover
/// (calm): at Γ = 4.5, ε 0.35 gave 40° / 8.0 dB, 0.5 50° / 6.3 dB, 0.7 58° / 2.6 dB; at the
/// shipped Γ = 3.5, 0.5 gave 51° / 7.2 dB and 0.55 54° / 6.6 dB, and 0.55 keeps 47.6° after
/// the longitudinal effectiveness fault, where 0.5 keeps 45.0°.
pub const RATE_ERROR_WEIGHT: [f64; N_OUTPUTS] = [1.0, 0.55];

/// The learning law's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Learning {
    /// Learning rate Γ of each output, [roll, pitch] (1).
    pub rate: [f64; N_OUTPUTS],
    /// e-modification gain κ (1).
    pub e_modification: f64,
    /// Projection bound on each weight vector's norm (rad/s³).
    pub bound: f64,
    /// Weight ε of the rate and acceleration errors, [roll, pitch] (1).
    pub rate_error_weight: [f64; N_OUTPUTS],
}

/// P b for ė = A e + b (·), A the companion matrix of `d`, b = e3, where Aᵀ P + P A = −Q,
/// Q = diag(k0², (ε k1)², (ε k2)²): errors weighted in jerk units, which makes P b's first
/// entry k0/2 whatever ε, so a constant inversion error is learnt at the rate Γ/2 (1/s)
/// whatever the gains; `None` unless `d` is stable (P positive definite).
fn lyapunov_pb(d: &DesiredDynamics, eps: f64) -> Option<[f64; 3]> {
    let p = lyapunov(d, eps)?;
    p.cholesky()?;
    Some([p[(0, 2)], p[(1, 2)], p[(2, 2)]])
}

/// The solution P of Aᵀ P + P A = −diag(k0², (ε k1)², (ε k2)²) for the companion matrix of
/// `d`.
fn lyapunov(d: &DesiredDynamics, eps: f64) -> Option<Matrix3<f64>> {
    let a = companion(d);
    // Column-major vec: vec(AᵀP) = (I ⊗ Aᵀ) vec(P), vec(PA) = (Aᵀ ⊗ I) vec(P).
    let mut m = SMatrix::<f64, 9, 9>::zeros();
    for j in 0..3 {
        for i in 0..3 {
            for k in 0..3 {
                m[(3 * j + i, 3 * j + k)] += a[(k, i)];
                m[(3 * j + i, 3 * k + i)] += a[(k, j)];
            }
        }
    }
    let k = d.gains();
    let mut q = SVector::<f64, 9>::zeros();
    let weights = [1.0, eps, eps];
    for i in 0..3 {
        q[3 * i + i] = -(weights[i] * k[i]).powi(2);
    }
    let p = m.lu().solve(&q)?;
    Some(Matrix3::from_column_slice(p.as_slice()))
}

/// Why the adaptive element cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AdaptiveError {
    /// The error dynamics of an axis have no Lyapunov solution (not stable).
    #[error("the {axis} error dynamics {dynamics:?} are not stable: no Lyapunov matrix")]
    Unstable {
        /// roll or pitch.
        axis: &'static str,
        /// The dynamics.
        dynamics: DesiredDynamics,
    },
}

impl AdaptiveElement {
    /// A network with zero weights for error dynamics `roll` and `pitch`.
    pub fn new(
        roll: &DesiredDynamics,
        pitch: &DesiredDynamics,
        learning: &Learning,
    ) -> Result<Self, AdaptiveError> {
        let pb = |axis, d: &DesiredDynamics, eps| {
            lyapunov_pb(d, eps).ok_or(AdaptiveError::Unstable { axis, dynamics: *d })
        };
        const BASES: [usize; N_INPUTS] = [2, 3, 5, 7, 11, 13, 17, 19];
        let centres = (1..=N_CENTRES)
            .map(|i| BASES.map(|b| 2.0 * halton(i, b) - 1.0))
            .collect();
        Ok(Self {
            centres,
            weights: [[0.0; UNITS]; N_OUTPUTS],
            pb: [
                pb("roll", roll, learning.rate_error_weight[0])?,
                pb("pitch", pitch, learning.rate_error_weight[1])?,
            ],
            learning_rate: learning.rate,
            e_modification: learning.e_modification,
            bound: learning.bound,
        })
    }

    /// The basis vector σ(x̄) (last entry: bias 1) for raw inputs `x`.
    pub fn basis(&self, x: &[f64; N_INPUTS]) -> [f64; UNITS] {
        let xs = scaled(x);
        let mut s = [1.0; UNITS];
        for (si, c) in s.iter_mut().zip(&self.centres) {
            let d2: f64 = xs.iter().zip(c).map(|(a, b)| (a - b) * (a - b)).sum();
            *si = (-d2 / (2.0 * WIDTH * WIDTH)).exp();
        }
        s
    }

    /// ν_ad = Wᵀσ(x) for both axes (rad/s³).
    pub fn output(&self, x: &[f64; N_INPUTS]) -> [f64; N_OUTPUTS] {
        let s = self.basis(x);
        self.weights
            .map(|w| w.iter().zip(&s).map(|(a, b)| a * b).sum())
    }

    /// dν_ad/dx (rows: outputs, columns: inputs) at `x`.
    pub fn jacobian(&self, x: &[f64; N_INPUTS]) -> [[f64; N_INPUTS]; N_OUTPUTS] {
        let xs = scaled(x);
        let s = self.basis(x);
        let mut j = [[0.0; N_INPUTS]; N_OUTPUTS];
        for (o, w) in self.weights.iter().enumerate() {
            for (u, c) in self.centres.iter().enumerate() {
                for k in 0..N_INPUTS {
                    let ds = -s[u] * (xs[k] - c[k]) / (WIDTH * WIDTH) / INPUT_SCALE[k];
                    j[o][k] += w[u] * ds;
                }
            }
        }
        j
    }

    /// One Euler step of length `h` (s) of the update law with the tracking errors of both
    /// axes (`[y_r − y, y_r' − y', y_r'' − y'']`) at inputs `x`.
    pub fn update(&mut self, x: &[f64; N_INPUTS], errors: &[[f64; 3]; N_OUTPUTS], h: f64) {
        let s = self.basis(x);
        for (o, w) in self.weights.iter_mut().enumerate() {
            let e = &errors[o];
            let r: f64 = e.iter().zip(&self.pb[o]).map(|(a, b)| a * b).sum();
            let norm_e = e.iter().map(|v| v * v).sum::<f64>().sqrt();
            for (wi, si) in w.iter_mut().zip(&s) {
                *wi -= h * self.learning_rate[o] * (si * r + self.e_modification * norm_e * *wi);
            }
            let norm_w = w.iter().map(|v| v * v).sum::<f64>().sqrt();
            if norm_w > self.bound {
                let k = self.bound / norm_w;
                w.iter_mut().for_each(|v| *v *= k);
            }
        }
    }

    /// Euclidean norm of each output's weights (rad/s³).
    pub fn weight_norms(&self) -> [f64; N_OUTPUTS] {
        self.weights
            .map(|w| w.iter().map(|v| v * v).sum::<f64>().sqrt())
    }
}

fn scaled(x: &[f64; N_INPUTS]) -> [f64; N_INPUTS] {
    let mut s = [0.0; N_INPUTS];
    for k in 0..N_INPUTS {
        s[k] = x[k] / INPUT_SCALE[k];
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn learning(rate: f64, e_modification: f64, bound: f64) -> Learning {
        Learning {
            rate: [rate; N_OUTPUTS],
            e_modification,
            bound,
            rate_error_weight: RATE_ERROR_WEIGHT,
        }
    }

    const D: DesiredDynamics = DesiredDynamics {
        pole: 3.0,
        zeta: 0.4,
        omega: 16.0,
    };

    #[test]
    fn the_lyapunov_matrix_solves_the_equation() {
        let a = companion(&D);
        let [k0, k1, k2] = D.gains();
        for eps in [1.0, 0.5] {
            let p = lyapunov(&D, eps).expect("solvable");
            let q = Matrix3::from_diagonal(&nalgebra::Vector3::new(
                k0 * k0,
                (eps * k1).powi(2),
                (eps * k2).powi(2),
            ));
            let residual = a.transpose() * p + p * a + q;
            assert!(residual.amax() < 1e-9 * p.amax(), "{residual}");
            assert!((p - p.transpose()).amax() < 1e-9 * p.amax());
            let pb = lyapunov_pb(&D, eps).expect("stable");
            // The rate of learning a constant error does not depend on ε; the weight of the
            // rate and acceleration errors falls with it.
            assert!((pb[0] - k0 / 2.0).abs() < 1e-9 * k0);
            if eps < 1.0 {
                let full = lyapunov_pb(&D, 1.0).expect("stable");
                assert!(pb[1] < full[1] && pb[2] < full[2]);
            }
        }
    }

    #[test]
    fn an_unstable_design_is_refused() {
        let d = DesiredDynamics {
            pole: -1.0,
            zeta: 0.4,
            omega: 16.0,
        };
        assert!(AdaptiveElement::new(&d, &D, &learning(1.0, 0.1, 10.0)).is_err());
    }

    #[test]
    fn the_jacobian_is_the_output_differentiated() {
        let mut n = AdaptiveElement::new(&D, &D, &learning(50.0, 0.0, 1e9)).expect("stable");
        let x = [0.05, -0.02, 0.3, -0.1, 0.004, -0.006, 0.01, -0.02];
        for _ in 0..20 {
            n.update(&x, &[[0.1, 0.2, 0.3], [-0.2, 0.1, 0.05]], 0.02);
        }
        let j = n.jacobian(&x);
        for k in 0..N_INPUTS {
            let step = 1e-6 * INPUT_SCALE[k];
            let (mut xp, mut xm) = (x, x);
            xp[k] += step;
            xm[k] -= step;
            let (op, om) = (n.output(&xp), n.output(&xm));
            for o in 0..N_OUTPUTS {
                let fd = (op[o] - om[o]) / (2.0 * step);
                assert!(
                    (fd - j[o][k]).abs() <= 1e-6 * fd.abs().max(1.0),
                    "{o},{k}: {fd} {}",
                    j[o][k]
                );
            }
        }
    }

    #[test]
    fn the_weights_stay_within_the_bound() {
        let mut n = AdaptiveElement::new(&D, &D, &learning(1e4, 0.0, 7.0)).expect("stable");
        for _ in 0..1000 {
            n.update(&[0.0; N_INPUTS], &[[10.0, 10.0, 10.0]; 2], 0.02);
        }
        assert!(n.weight_norms().iter().all(|&w| w <= 7.0 + 1e-9));
    }

    #[test]
    fn the_update_reduces_a_constant_inversion_error() {
        // ẽ''' = −K ẽ + ν_ad − Δ with Δ constant: the weights learn Δ through the bias unit.
        let [k0, k1, k2] = D.gains();
        let mut n = AdaptiveElement::new(&D, &D, &learning(2.0, 0.0, 1e9)).expect("stable");
        let delta = 40.0;
        let mut e = [0.0; 3];
        let x = [0.0; N_INPUTS];
        let h = 0.002;
        for _ in 0..10_000 {
            let nu_ad = n.output(&x)[0];
            let e3 = -k0 * e[0] - k1 * e[1] - k2 * e[2] + nu_ad - delta;
            n.update(&x, &[e, [0.0; 3]], h);
            e = [e[0] + h * e[1], e[1] + h * e[2], e[2] + h * e3];
        }
        assert!(
            (n.output(&x)[0] - delta).abs() < 0.05 * delta,
            "{:?}",
            n.output(&x)
        );
        assert!(e[0].abs() < 1e-3);
    }
}
