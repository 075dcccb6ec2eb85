//! Horizontal stabilizer with stall limit (thesis 2.4.5).

use crate::params::Params;
use crate::saturate::saturate;

/// Stabilizer results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilizerOutput {
    /// Vertical force Z_ht (N); the ẇ equation's "Y_ht" is a misprint for it.
    pub force_z: f64,
    /// Pitching moment M_ht = Z_ht l_ht (N m), eq. 2.64.
    pub pitch_moment: f64,
}

/// Stabilizer force from the forward air speed u_a and the vertical air speed at the
/// stabilizer w_ht (eq. 2.61), both air-relative (m/s).
///
/// Eq. 2.62 with the sign that opposes w_ht (a nose-up rate pushes the tail down into the
/// air, which pushes back up), limited by eq. 2.63 when it stalls.
pub fn stabilizer(p: &Params, u_a: f64, w_ht: f64) -> StabilizerOutput {
    let half_rho_s = 0.5 * p.rho * p.S_ht;
    let lift = -half_rho_s * (p.CLa_ht * u_a.abs() * w_ht + w_ht.abs() * w_ht);
    let limit = half_rho_s * (u_a * u_a + w_ht * w_ht);
    let force_z = saturate(lift, -limit, limit);
    StabilizerOutput {
        force_z,
        pitch_moment: force_z * p.l_ht,
    }
}
