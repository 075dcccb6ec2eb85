//! The derivatives the inversion uses: the rotor and flapping terms of thesis 4.5.6,
//!
//! ```text
//! p' = L_b1 b1          a1' = A_a1 a1 − q + A_lon δ_lon
//! q' = M_a1 a1          b1' = B_b1 b1 − p + B_lat δ_lat
//! ```
//!
//! (perturbations about trim), named as the estimator's outputs.

use serde::{Deserialize, Serialize};

/// Number of derivatives the inversion uses.
pub const N_DERIVATIVES: usize = 6;

/// Their names, as estimator.fmu outputs them, and units, in
/// [`AttitudeDerivatives::to_array`] order.
const NAMED: [(&str, &str); N_DERIVATIVES] = [
    ("L_b1", "1/s2"),
    ("M_a1", "1/s2"),
    ("A_a1", "1/s"),
    ("B_b1", "1/s"),
    ("A_lon", "1/s"),
    ("B_lat", "1/s"),
];

/// Column `k` of [`NAMED`].
const fn column(k: usize) -> [&'static str; N_DERIVATIVES] {
    let mut out = [""; N_DERIVATIVES];
    let mut i = 0;
    while i < N_DERIVATIVES {
        out[i] = if k == 0 { NAMED[i].0 } else { NAMED[i].1 };
        i += 1;
    }
    out
}

/// Their names, as estimator.fmu outputs them, in [`AttitudeDerivatives::to_array`] order.
pub const NAMES: [&str; N_DERIVATIVES] = column(0);

/// Indices in [`NAMES`] of the flapping terms A_a1 and B_b1 (−1/τ_e, τ_e = 16/(γΩ) of
/// thesis 2.3: set by the rotor's Lock number and speed, which the governor holds).
pub const FLAPPING_TERMS: [usize; 2] = [2, 3];

/// Their units, in the same order.
pub const UNITS: [&str; N_DERIVATIVES] = column(1);

/// The rotor and flapping derivatives of the roll and pitch axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AttitudeDerivatives {
    /// Roll flapping spring dp'/db1 (1/s²).
    pub l_b1: f64,
    /// Pitch flapping spring dq'/da1 (1/s²).
    pub m_a1: f64,
    /// Longitudinal flapping time constant term da1'/da1 = −1/τ_e (1/s).
    pub a_a1: f64,
    /// Lateral flapping time constant term db1'/db1 = −1/τ_e (1/s).
    pub b_b1: f64,
    /// Longitudinal cyclic to flapping da1'/dδ_lon (1/s).
    pub a_lon: f64,
    /// Lateral cyclic to flapping db1'/dδ_lat (1/s).
    pub b_lat: f64,
}

impl AttitudeDerivatives {
    /// The values in [`NAMES`] order.
    pub fn to_array(&self) -> [f64; N_DERIVATIVES] {
        [
            self.l_b1, self.m_a1, self.a_a1, self.b_b1, self.a_lon, self.b_lat,
        ]
    }

    /// From values in [`NAMES`] order.
    pub fn from_array(v: [f64; N_DERIVATIVES]) -> Self {
        Self {
            l_b1: v[0],
            m_a1: v[1],
            a_a1: v[2],
            b_b1: v[3],
            a_lon: v[4],
            b_lat: v[5],
        }
    }

    /// Whether the inversion can use these: all finite, the springs and control
    /// sensitivities non-zero (they are divided by).
    pub fn invertible(&self) -> bool {
        let v = self.to_array();
        v.iter().all(|x| x.is_finite())
            && [self.l_b1, self.m_a1, self.a_lon, self.b_lat]
                .iter()
                .all(|x| x.abs() > f64::EPSILON)
    }
}
